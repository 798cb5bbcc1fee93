"""Each truck's decision at the next light (``following.SignalPlanner``) and its splits
(``following.SignalSplits``), on made-up scenes and a made-up SPaT source: no SUMO."""

from __future__ import annotations

import math
from types import SimpleNamespace

from controllers.safety import SafeGap
from controllers.signal_approach import APPROACH, STOP, GreenWindow, SignalParams, SignalTiming
from platoon_traci.following import (
    NO_DECISION,
    SIGNAL_REJOIN,
    SIGNAL_SPLIT,
    SignalDecision,
    SignalPlanner,
    SignalSplits,
)

TOWARD_STOP = SafeGap(
    delay_s=0.6, own_decel_mps2=5.0, leader_decel_mps2=math.inf, standstill_gap_m=2.0
)
RED_FOR_20 = SignalTiming((GreenWindow(20.0, 60.0),))


class Spat:
    """A SPaT source that knows one light and a queue."""

    def __init__(self, timing: SignalTiming | None, queued: int = 0) -> None:
        self._timing, self._queued = timing, queued

    def timing(self, signal_id: str) -> SignalTiming | None:
        return self._timing

    def queued(self, signal_id: str) -> int:
        return self._queued


def _at(distance_m: float, speed_mps: float, state: str = "r"):
    return SimpleNamespace(
        edge_id="e", speed_mps=speed_mps, signal_id="J1:0", signal_m=distance_m, signal_state=state
    )


def test_beyond_spats_range_and_without_spat_the_reactive_rule_decides():
    spat = SignalPlanner(SignalParams(knowledge="spat"), 5.0, Spat(RED_FOR_20))
    # 600 m away (beyond 500 m), red: the reactive rule stops for it.
    assert spat.decide("t", _at(600.0, 15.0), TOWARD_STOP, 17.9) == SignalDecision(600.0, 600.0)
    reactive = SignalPlanner(SignalParams(knowledge="reactive"), 5.0, Spat(RED_FOR_20))
    assert reactive.decide("t", _at(200.0, 15.0), TOWARD_STOP, 17.9) == SignalDecision(200.0, 200.0)
    assert reactive.decide("u", _at(200.0, 15.0, "G"), TOWARD_STOP, 17.9) == NO_DECISION


def test_within_range_an_approach_follows_no_line_and_the_layer_only_a_closed_one():
    planner = SignalPlanner(SignalParams(knowledge="spat"), 5.0, Spat(RED_FOR_20))
    # 200 m at 15 m/s, red for 20 s: an approach; at 15 m/s it would cross in 13.3 s, before
    # the light opens, so the line bounds the layer.
    decision = planner.decide("t", _at(200.0, 15.0), TOWARD_STOP, 17.9)
    assert decision.approach.kind == APPROACH and decision.stop_m == math.inf
    assert decision.bound_m == 200.0
    # At 8 m/s it would cross in 25 s, after: no bound.
    decision = planner.decide("u", _at(200.0, 8.0), TOWARD_STOP, 17.9)
    assert decision.approach.kind == APPROACH and decision.bound_m == math.inf
    # Red for 90 s more at 100 m: a stop, followed as the line.
    long_red = SignalPlanner(
        SignalParams(knowledge="spat"), 5.0, Spat(SignalTiming((GreenWindow(90.0, 120.0),)))
    )
    decision = long_red.decide("v", _at(100.0, 10.0), TOWARD_STOP, 17.9)
    assert decision.approach.kind == STOP and decision.stop_m == decision.bound_m == 100.0


def test_the_queue_moves_the_arrival_and_a_truck_halted_there_is_not_its_own_queue():
    planner = SignalPlanner(SignalParams(knowledge="spat"), 5.0, Spat(RED_FOR_20, queued=3))
    decision = planner.decide("t", _at(200.0, 15.0), TOWARD_STOP, 17.9)
    assert decision.approach.arrive_in_s == 20.0 + 3 * 2.0 + 1.0
    halted = planner.decide("u", _at(30.0, 0.0), TOWARD_STOP, 17.9)
    assert halted.approach.kind == STOP  # 30 m in 25 s is a crawl: it waits at the line


def test_a_truck_that_waits_where_its_partner_passed_splits_and_rejoins_after_the_light():
    splits = SignalSplits()
    waits = SignalDecision(120.0, 120.0)
    # Both before the same light: no split, even if the truck will stop.
    assert splits.update("t", waits, "J1:0", "J1:0", True) == ""
    # Its partner passed (its next light is J2): a split.
    assert splits.update("t", waits, "J1:0", "J2:0", False) == SIGNAL_SPLIT
    assert splits.update("t", waits, "J1:0", "J2:0", False) == ""
    # Past the light, following its partner again: a rejoin.
    assert splits.update("t", NO_DECISION, "J2:0", "J2:0", False) == ""
    assert splits.update("t", NO_DECISION, "J2:0", "J2:0", True) == SIGNAL_REJOIN
    # A truck that passes with its partner never splits.
    assert splits.update("u", NO_DECISION, "J1:0", "J2:0", True) == ""
