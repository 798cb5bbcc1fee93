"""A fleet truck's cut-ins, standstill and close gaps and overrides outside cut-ins, counted step
by step as the loop does (``fleet_loop._gap_measures``, ``_after_cut_in``), on made-up scenes:
no SUMO."""

from __future__ import annotations

import math
from types import SimpleNamespace

from controllers.formation import Role
from platoon_traci.fleet_loop import _after_cut_in, _gap_measures, _Spacing, _Truck
from platoon_traci.records import EventLog
from platoon_traci.safety_measures import SafetyMeasureParams

SPACING = _Spacing(standstill_gap_m=5.0, time_gap_s=2.0, platoon_gap_m=5.0, platoon_time_gap_s=1.0)
MEASURES = SafetyMeasureParams()
SOLO = Role("solo", 0, 0, 1, None)


def _scene(leader: str, gap_m: float, speed_mps: float, lane: int = 0):
    return SimpleNamespace(
        edge_id="e", lane_index=lane, leader_id=leader, leader_gap_m=gap_m, speed_mps=speed_mps
    )


def _truck() -> _Truck:
    return _Truck(depart_s=0.0, start_pos_m=0.0, road=None, route=("e",))


def test_a_vehicle_cutting_in_is_counted_and_opens_its_window():
    truck, events, state = _truck(), EventLog(), {}
    state["t"] = truck
    steps = [
        (0.0, _scene("car1", 60.0, 15.0)),  # the first sight: no cut-in
        (1.0, _scene("car2", 20.0, 15.0)),  # 20 m < 5 + 2 x 15: a cut-in
        (2.0, _scene("car3", 50.0, 15.0, lane=1)),  # the truck changed lanes: none
        (3.0, _scene("car4", 50.0, 15.0, lane=1)),  # farther than the time gap: none
        (5.0, _scene("car4", 1.5, 3.0, lane=1)),  # moving close, inside the cut-in's window
        (12.0, _scene("car4", 1.5, 3.0, lane=1)),  # ... and outside it, 11 s after
        (13.0, _scene("car4", 2.5, 0.0, lane=1)),  # at a stand, 2.5 m
    ]
    for t, scene in steps:
        _gap_measures(t, 1.0, "t", scene, SOLO, truck, state, SPACING, MEASURES, events)
    assert [(row[1], row[2], row[3]) for row in events.rows] == [("t", "cut_in", "car2 at 20.0 m")]
    assert (truck.cut_ins, truck.cut_in_s) == (1, 1.0)
    assert truck.moving_close_s == 1.0  # the 12 s step only
    assert truck.min_standstill_gap_m == truck.min_standstill_gap_outside_cut_ins_m == 2.5
    # An override 5 s after the cut-in is the cut-in's; one 11 s after is not.
    assert _after_cut_in(6.0, "t", SOLO, state, MEASURES)
    assert not _after_cut_in(12.0, "t", SOLO, state, MEASURES)


def test_a_cut_in_ahead_of_the_v2v_predecessor_is_the_followers_too():
    leader, follower = _truck(), _truck()
    state = {"a": leader, "b": follower}
    leader.cut_in_s = 100.0
    behind_a = Role("follower", 0, 1, 2, "a")
    assert _after_cut_in(105.0, "b", behind_a, state, MEASURES)
    assert not _after_cut_in(105.0, "b", SOLO, state, MEASURES)
    # The V2V predecessor appearing ahead is no cut-in.
    events = EventLog()
    follower.leader_id, follower.lane = "x", ("e", 0)
    _gap_measures(
        106.0,
        0.1,
        "b",
        _scene("a", 10.0, 20.0),
        behind_a,
        follower,
        state,
        SPACING,
        MEASURES,
        events,
    )
    assert events.rows == [] and follower.cut_ins == 0
    assert math.isinf(follower.min_standstill_gap_m)
