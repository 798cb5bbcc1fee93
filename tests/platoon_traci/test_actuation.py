"""The one actuation of the one platoon and fleets (``platoon_traci.actuation``), the red-light
watch and stops (``following.RedLights``, ``SignalStops``), on made-up numbers: no SUMO."""

from __future__ import annotations

import math

import pytest

from controllers.params import SafetyParams
from controllers.platoon import PlatoonParams
from controllers.safety import PLATOON_TRUCK, STOP_POINT, SafeGapModel
from platoon_traci.actuation import (
    JUNCTION_APPROACH_M,
    RED_LIGHT,
    Actuation,
    Ahead,
    at_junction,
    lowered_by_sumo,
)
from platoon_traci.following import RedLights, SignalStops
from platoon_traci.world import VehicleSnapshot

DT = 0.1


@pytest.fixture
def actuation() -> Actuation:
    return Actuation(PlatoonParams(), DT)


def test_a_free_truck_follows_its_plant_and_its_governor(actuation):
    free = actuation.step(20.0, 0.0, 1.0)
    expected = actuation.plant.step(20.0, 0.0, 1.0)
    assert (free.speed_mps, free.accel_mps2) == (expected.speed_mps, expected.accel_mps2)
    assert not free.overridden
    governed = actuation.step(20.0, 1.0, 1.0, speed_limit_mps=20.0)
    # The governor holds the limit: the speed stays, the acceleration is what it took.
    assert governed.speed_mps == 20.0 and governed.accel_mps2 == 0.0


def test_the_safety_layer_stops_a_truck_before_a_red_light():
    # At 20 m/s, 10 m before a stop line: no truck stops there; the bound brakes fully.
    actuation = Actuation(PlatoonParams(safety=SafetyParams(brake_limited=True)), DT)
    acted = actuation.step(20.0, 0.0, 0.0, signal_stop_m=10.0)
    assert acted.overridden and acted.brake_limited
    assert acted.cause == (RED_LIGHT, 10.0)
    assert acted.cause_text() == "red light in 10.0 m"
    floor = PlatoonParams().vehicle.max_brake_decel_mps2 * DT
    assert acted.speed_mps == pytest.approx(20.0 - floor)
    assert acted.accel_mps2 == pytest.approx(-floor / DT)


def test_far_from_a_light_or_a_lane_end_nothing_is_lowered(actuation):
    acted = actuation.step(20.0, 0.0, 0.0, signal_stop_m=500.0, lane_end_m=600.0)
    assert not acted.overridden


def test_the_lane_end_is_the_cause_where_it_is_the_nearer_stop(actuation):
    acted = actuation.step(20.0, 0.0, 0.0, signal_stop_m=30.0, lane_end_m=12.0)
    assert acted.overridden and acted.cause == ("", 12.0)
    assert acted.cause_text() == "lane end in 12.0 m"


def test_a_known_next_speed_of_the_truck_ahead_lets_it_follow_closer(actuation):
    # 8 m behind a truck at the same 20 m/s: unsafe if the truck ahead may brake fully now,
    # safe when its next speed is known to stay at 20 m/s (V2V without latency).
    unknown = Ahead("t0", 8.0, 20.0, 5.0, PLATOON_TRUCK)
    known = Ahead("t0", 8.0, 20.0, 5.0, PLATOON_TRUCK, next_speed_mps=20.0)
    assert actuation.safe_speed_mps(20.0, known)[0] > actuation.safe_speed_mps(20.0, unknown)[0]
    assert actuation.safe_speed_mps(20.0, known)[1] == ("t0", 8.0)


def test_without_the_brake_floor_the_bound_is_the_bound():
    params = PlatoonParams()  # the paper's model: no brake floor
    acted = Actuation(params, DT).step(20.0, 0.0, 0.0, signal_stop_m=10.0)
    assert acted.overridden and not acted.brake_limited
    assert acted.speed_mps < 20.0 - params.vehicle.max_brake_decel_mps2 * DT


def test_the_test_only_switch_leaves_the_speed_alone():
    acted = Actuation(PlatoonParams(), DT, safety_layer=False).step(
        20.0, 0.0, 0.0, signal_stop_m=1.0
    )
    assert not acted.overridden and acted.speed_mps > 19.9


def test_sumo_lowering_a_commanded_speed_is_an_override_beyond_the_tolerance():
    assert lowered_by_sumo(10.0, 9.9)
    assert not lowered_by_sumo(10.0, 10.0 - 1e-9)
    assert not lowered_by_sumo(None, 0.0)


def _at(signal_id: str, distance_m: float, state: str) -> VehicleSnapshot:
    return VehicleSnapshot(
        0.0, 10.0, 0.0, 16.5, signal_id=signal_id, signal_m=distance_m, signal_state=state
    )


def test_passing_a_red_stop_line_is_an_entry_on_red():
    lights = RedLights()
    assert lights.entered_on_red("t", _at("J1:0", 2.0, "r")) == ""
    assert lights.entered_on_red("t", _at("J2:3", 300.0, "G")) == "J1:0"


def test_passing_on_green_or_with_no_light_after_is_no_entry():
    lights = RedLights()
    lights.entered_on_red("t", _at("J1:0", 2.0, "G"))
    assert lights.entered_on_red("t", _at("", math.inf, "")) == ""
    lights.entered_on_red("u", _at("J1:0", 2.0, "r"))
    assert lights.entered_on_red("u", _at("", math.inf, "")) == "J1:0"


def test_a_lane_change_to_another_link_of_the_same_red_light_is_no_entry():
    lights = RedLights()
    lights.entered_on_red("t", _at("J5:0", 59.3, "r"))
    assert lights.entered_on_red("t", _at("J5:2", 58.0, "r")) == ""
    # Past the line of a light that also controls the next junction: the line jumps away.
    assert lights.entered_on_red("t", _at("J5:4", 250.0, "G")) == "J5:2"


def _approaching(distance_m: float, state: str, speed_mps: float = 19.0) -> VehicleSnapshot:
    return VehicleSnapshot(
        0.0, speed_mps, 0.0, 16.5, signal_id="J1:0", signal_m=distance_m, signal_state=state
    )


def test_red_at_first_sight_is_a_stop_wherever_full_braking_still_stops_the_truck():
    params = PlatoonParams()
    brake = params.vehicle.max_brake_decel_mps2
    toward_stop = SafeGapModel(params.safety, params.vehicle, DT).toward(STOP_POINT)
    # 19 m/s stops in 19^2 / (2 b) at full braking; the comfortable criterion needs more.
    full = 19.0**2 / (2.0 * brake)
    comfortable = toward_stop.gap_m(19.0, 0.0) - toward_stop.standstill_gap_m
    between = 0.5 * (full + comfortable)
    assert full < between < comfortable
    assert SignalStops(brake).stop_m("t", _approaching(between, "r"), toward_stop) == between
    # Yellow there: past the point of no return, it passes.
    assert SignalStops(brake).stop_m("t", _approaching(between, "y"), toward_stop) == math.inf
    # Closer than full braking allows, even red is passed (the event counts it).
    closer = 0.9 * full
    assert SignalStops(brake).stop_m("t", _approaching(closer, "r"), toward_stop) == math.inf


def test_a_junction_is_its_internal_edges_and_the_stop_line_of_a_green_light():
    assert at_junction(VehicleSnapshot(0.0, 5.0, 0.0, 16.5, edge_id=":J2_13"))
    assert at_junction(_approaching(JUNCTION_APPROACH_M - 1.0, "g"))
    assert not at_junction(_approaching(JUNCTION_APPROACH_M + 1.0, "G"))
    assert not at_junction(_approaching(10.0, "r"))
