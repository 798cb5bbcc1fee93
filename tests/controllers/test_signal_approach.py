"""The eco-approach to a light from its SPaT (``controllers.signal_approach``), worked by hand on
a single light, then its properties; no SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.signal_approach import (
    APPROACH,
    PASS,
    STOP,
    Approach,
    GreenWindow,
    SignalParams,
    SignalTiming,
    arrival_cap,
    capped_target,
    earliest_arrival_s,
    line_closed_on_arrival,
    plan_approach,
)

PARAMS = SignalParams(knowledge="spat")
RED_FOR_20 = SignalTiming((GreenWindow(20.0, 60.0), GreenWindow(110.0, 150.0)))
"""A light red for 20 s more, then green for 40 s, red for 50 s, green again."""


def _covered_m(approach: Approach, step_s: float = 1e-3) -> float:
    """Distance a truck driving exactly at the cap covers until it plans to arrive [m]."""
    times = np.arange(0.0, approach.arrive_in_s, step_s) + 0.5 * step_s
    return float(approach.speed_cap_mps(times).sum() * step_s)


def test_earliest_arrival_by_hand():
    # At its top speed: distance / speed.
    assert earliest_arrival_s(150.0, 15.0, 15.0, 0.5) == pytest.approx(10.0)
    # From a stand at 0.5 m/s^2 over 100 m: sqrt(2 d / a) = 20 s (top speed not reached).
    assert earliest_arrival_s(100.0, 0.0, 15.0, 0.5) == pytest.approx(20.0)
    # 10 -> 15 m/s takes 10 s and 125 m, then 75 m at 15 m/s: 15 s.
    assert earliest_arrival_s(200.0, 10.0, 15.0, 0.5) == pytest.approx(15.0)


def test_a_truck_early_for_the_green_gets_a_cap_that_arrives_when_it_opens():
    # 200 m before the line at 15 m/s, red for 20 s: at its speed it would arrive in 13.3 s.
    # It plans to cross 1 s (the margin) after the light opens, at 21 s: down at 1 m/s^2
    # (approach_decel_mps2) to the floor f with (v^2 - f^2) / 2 + f (21 - (v - f)) = 200,
    # f = -6 + sqrt(211) = 8.53 m/s, then f: it arrives at 8.5 m/s, not from a stand.
    approach = plan_approach(200.0, 15.0, RED_FOR_20, PARAMS, 15.0)
    assert approach.kind == APPROACH
    assert approach.arrive_in_s == pytest.approx(21.0)
    assert approach.decel_mps2 == 1.0
    assert approach.floor_mps == pytest.approx(-6.0 + math.sqrt(211.0))
    assert _covered_m(approach) == pytest.approx(200.0, abs=0.01)
    # Past the planned crossing the cap is lifted.
    assert approach.speed_cap_mps(np.array([1.0, 20.9, 21.0])).tolist() == [
        14.0,
        pytest.approx(-6.0 + math.sqrt(211.0)),
        math.inf,
    ]


def test_a_cap_decelerates_harder_only_where_it_must():
    # 50 m at 15 m/s with 4 s to go: 1 m/s^2 would not slow it enough; the uniform
    # deceleration 2 (60 - 50) / 16 = 1.25 m/s^2 ends at the line at 2 d / t - v = 10 m/s.
    assert arrival_cap(50.0, 15.0, 4.0, 3.0, 1.0) == (1.25, pytest.approx(10.0))
    # 250 m at 15 m/s with 61 s to go: at 1 m/s^2 the floor would be 2.90 m/s, under the
    # 3 m/s minimum: down to 3 m/s at (15 - 3)^2 / (2 (250 - 183)) = 1.075 m/s^2, then 3 m/s.
    assert arrival_cap(250.0, 15.0, 61.0, 3.0, 1.0) == (pytest.approx(144.0 / 134.0), 3.0)
    # 120 m at 15 m/s with 31 s to go would need (15 - 3)^2 / (2 (120 - 93)) = 2.67 m/s^2,
    # above the 1.5 m/s^2 allowed: a stop is planned.
    red_for_30 = SignalTiming((GreenWindow(30.0, 60.0),))
    stop = plan_approach(120.0, 15.0, red_for_30, PARAMS, 15.0)
    assert stop == Approach(STOP, math.inf, 15.0, 225.0 / 230.0, 0.0)
    # Its cap: from 15 m/s to a stand 5 m before the line at v^2 / (2 (120 - 5)), for good.
    cap = stop.speed_cap_mps(np.array([0.0, 10.0, 100.0]))
    assert cap.tolist() == [15.0, pytest.approx(15.0 - 2250.0 / 230.0), 0.0]


def test_a_truck_that_makes_the_green_passes_and_one_that_does_not_waits_for_the_next():
    green_for_10 = SignalTiming((GreenWindow(0.0, 10.0), GreenWindow(60.0, 100.0)))
    # 100 m at 15 m/s: 6.7 s, before the end less the margin (9 s).
    assert plan_approach(100.0, 15.0, green_for_10, PARAMS, 15.0).kind == PASS
    # 280 m: 18.7 s, too late: the next window opens in 60 s, crossed at 61 s; the cap falls
    # at 1 m/s^2 to -46 + sqrt(46^2 - 15^2 + 560) = 3.51 m/s.
    late = plan_approach(280.0, 15.0, green_for_10, PARAMS, 15.0)
    assert (late.kind, late.arrive_in_s) == (APPROACH, pytest.approx(61.0))
    assert late.floor_mps == pytest.approx(-46.0 + math.sqrt(46.0**2 - 225.0 + 560.0))
    # 150 m would need (15 - 3)^2 / (2 (150 - 183)) < 0: 3 m/s alone arrives early: a stop.
    assert plan_approach(150.0, 15.0, green_for_10, PARAMS, 15.0).kind == STOP
    # Past the point of no return it passes whatever the light.
    assert plan_approach(20.0, 15.0, RED_FOR_20, PARAMS, 15.0, can_stop=False).kind == PASS


def test_the_queue_before_the_line_delays_the_arrival():
    # Four vehicles halted take 4 x 2 s to move off once the light opens.
    approach = plan_approach(200.0, 15.0, RED_FOR_20, PARAMS, 15.0, queued_vehicles=4)
    assert approach.arrive_in_s == pytest.approx(20.0 + 8.0 + 1.0)


def test_a_crawl_is_planned_as_a_stop():
    # 50 m from the line at a stand, red for 60 s: 50 m in 61 s is under the 3 m/s floor.
    timing = SignalTiming((GreenWindow(60.0, 100.0),))
    assert plan_approach(50.0, 0.0, timing, PARAMS, 15.0).kind == STOP
    # No window known: the reactive rule decides.
    assert plan_approach(50.0, 10.0, SignalTiming(()), PARAMS, 15.0) is None


@pytest.mark.parametrize("distance", [60.0, 150.0, 290.0])
@pytest.mark.parametrize("speed", [4.0, 9.0, 17.0])
@pytest.mark.parametrize("opens", [5.0, 25.0, 45.0])
def test_every_cap_arrives_when_planned_and_never_above_the_speed_now(distance, speed, opens):
    timing = SignalTiming((GreenWindow(opens, opens + 30.0),))
    approach = plan_approach(distance, speed, timing, PARAMS, 17.9)
    if approach is None or approach.kind != APPROACH:
        return
    cap = approach.speed_cap_mps(np.linspace(0.0, approach.arrive_in_s - 1e-6, 200))
    assert (np.diff(cap) <= 1e-12).all()  # it never asks to speed up again
    assert approach.decel_mps2 <= PARAMS.max_approach_decel_mps2
    assert approach.floor_mps >= PARAMS.min_approach_speed_mps - 1e-9
    if approach.decel_mps2 > 0:  # an early truck: the cap covers the distance exactly
        assert cap[0] == pytest.approx(speed)
        assert _covered_m(approach) == pytest.approx(distance, abs=0.05)
    else:  # a late one is capped at the mean speed that arrives then
        assert approach.floor_mps * approach.arrive_in_s == pytest.approx(distance)


def test_the_line_bounds_the_layer_only_where_the_truck_would_cross_on_red():
    # 100 m at 10 m/s crosses in 10 s, before the light opens in 20 s.
    assert line_closed_on_arrival(100.0, 10.0, RED_FOR_20)
    # 100 m at 4 m/s crosses in 25 s, after.
    assert not line_closed_on_arrival(100.0, 4.0, RED_FOR_20)
    assert not line_closed_on_arrival(5.0, 15.0, SignalTiming((GreenWindow(0.0, 4.0),)))
    assert line_closed_on_arrival(100.0, 0.0, SignalTiming(()))


def test_a_capped_truck_follows_a_virtual_vehicle_where_what_is_ahead_is_faster():
    cap = np.array([12.0, 11.0, 10.0])
    ahead = np.array([14.0, 14.0, 14.0, 14.0])
    gap, speed, forecast = capped_target(80.0, 14.0, ahead, cap, 40.0)
    assert (gap, speed, forecast.tolist()) == (40.0, 12.0, [12.0, 12.0, 11.0, 10.0])
    slower = np.array([9.0, 8.0, 7.0, 6.0])
    assert capped_target(80.0, 9.0, slower, cap, 40.0)[0] == 80.0  # it keeps to the cap anyway
    assert capped_target(30.0, 14.0, ahead, cap, 40.0)[0] == 30.0  # never farther than it is


def test_params_refuse_what_they_cannot_mean():
    with pytest.raises(ValueError, match="knowledge"):
        SignalParams(knowledge="psychic")
    with pytest.raises(ValueError, match="range_m"):
        SignalParams(range_m=0.0)
    with pytest.raises(ValueError, match="green_margin_s"):
        SignalParams(green_margin_s=-1.0)
