"""The platoon manager's policy, decision by decision (no simulation): joins, merges, splits
before an exit, leader handovers, the maximum size, refusals, cut-ins."""

from __future__ import annotations

import math

import pytest

from controllers.formation import (
    FOLLOWER,
    JOINER,
    LEADER,
    OPENING,
    SOLO,
    FleetTruck,
    PlatoonManager,
    catch_up_offset_m,
    v2v_order,
)
from controllers.params import FormationParams

GAP_M, TIME_GAP_S = 3.0, 0.6
SPEED = 24.0
DESIRED = GAP_M + TIME_GAP_S * SPEED  # 17.4 m


def truck(name, leader="", gap=math.nan, speed=SPEED, max_speed=25.0):
    return FleetTruck(name, speed, leader, gap, max_speed)


def manager(**policy):
    return PlatoonManager(FormationParams(**policy), GAP_M, TIME_GAP_S)


def far_apart(_a, _b):
    return 50_000.0


def kinds(m):
    return [(vid, kind) for _, vid, kind, _ in m.take_events()]


def test_a_solo_truck_catches_up_then_joins_at_the_policy_gap():
    m = manager()
    m.update(0.0, {"a": truck("a"), "b": truck("b", "a", 100.0)}, far_apart)
    assert kinds(m) == [("b", "catch_up")]
    assert m.role("b").role == JOINER and m.role("b").v2v_predecessor == "a"
    assert m.role("a").role == SOLO
    # Not yet: 17.4 + 1.5 m is the most a joined truck may be off.
    m.update(1.0, {"a": truck("a"), "b": truck("b", "a", DESIRED + 1.6)}, far_apart)
    assert kinds(m) == []
    m.update(2.0, {"a": truck("a"), "b": truck("b", "a", DESIRED + 1.4)}, far_apart)
    assert kinds(m) == [("b", "join")]
    assert m.role("a").role == LEADER and m.role("a").size == 2
    b = m.role("b")
    assert (b.role, b.position, b.v2v_predecessor, b.platoon_id) == (FOLLOWER, 1, "a", 0)


def test_a_platoon_behind_a_platoon_merges_and_keeps_its_order():
    m = manager()
    trucks = {"a": truck("a"), "b": truck("b", "a", 200.0)}
    m.update(0.0, trucks, far_apart)
    trucks = {"a": truck("a"), "b": truck("b", "a", 200.0), "c": truck("c", "b", DESIRED)}
    m.update(1.0, trucks, far_apart)  # c joins b at once: b's platoon [b, c] catches up with a
    events = kinds(m)
    assert ("c", "join") in events
    assert m.role("b").role == JOINER and m.role("c").role == FOLLOWER
    trucks["b"] = truck("b", "a", DESIRED)
    m.update(2.0, trucks, far_apart)
    assert kinds(m) == [("b", "merge")]
    assert [m.role(t).position for t in "abc"] == [0, 1, 2]
    assert {m.role(t).platoon_id for t in "abc"} == {m.role("a").platoon_id}


def test_a_member_splits_before_its_exit_and_opens_the_gap_first():
    m = manager(split_before_exit_m=1500.0)
    shared = {("a", "b"): 50_000.0}
    trucks = {"a": truck("a"), "b": truck("b", "a", DESIRED)}
    m.update(0.0, trucks, lambda x, y: shared[(x, y)])
    assert kinds(m) == [("b", "join")]
    shared[("a", "b")] = 1400.0  # b's route leaves a's in 1.4 km
    m.update(1.0, trucks, lambda x, y: shared[(x, y)])
    assert kinds(m) == [("b", "split")]
    b = m.role("b")
    assert b.role == OPENING and b.v2v_predecessor == "a" and b.size == 1
    # Once the gap is the free policy's (5 m + 2 s x 24 m/s = 53 m), b drives on alone.
    trucks["b"] = truck("b", "a", 53.5)
    m.update(2.0, trucks, lambda x, y: shared[(x, y)])
    assert m.role("b").role == SOLO and m.role("a").role == SOLO
    # Its route leaves soon: it is not let back in (refused once, with the reason).
    assert kinds(m) == [("b", "join_refused")]


def test_the_leader_leaving_hands_the_platoon_over_to_the_truck_behind():
    m = manager(split_before_exit_m=1500.0)
    shared = {("a", "b"): 50_000.0, ("b", "c"): 50_000.0}
    trucks = {"a": truck("a"), "b": truck("b", "a", DESIRED), "c": truck("c", "b", DESIRED)}
    m.update(0.0, trucks, lambda x, y: shared[(x, y)])
    kinds(m)
    assert m.role("c").position == 2
    shared[("a", "b")] = 900.0  # a exits: b and c drive on together
    m.update(1.0, trucks, lambda x, y: shared[(x, y)])
    assert kinds(m) == [("b", "leader_handover")]
    assert m.role("b").role == OPENING and m.role("b").size == 2
    assert m.role("c").role == FOLLOWER and m.role("c").v2v_predecessor == "b"
    assert m.role("a").role == SOLO


def test_a_leader_that_leaves_the_road_hands_over_too():
    m = manager()
    trucks = {"a": truck("a"), "b": truck("b", "a", DESIRED), "c": truck("c", "b", DESIRED)}
    m.update(0.0, trucks, far_apart)
    kinds(m)
    del trucks["a"]
    trucks["b"] = truck("b")
    m.update(1.0, trucks, far_apart)
    assert kinds(m) == [("b", "leader_handover")]
    assert m.role("b").role == LEADER and m.role("c").role == FOLLOWER


def test_no_join_beyond_the_maximum_size():
    m = manager(max_platoon_size=2)
    trucks = {"a": truck("a"), "b": truck("b", "a", DESIRED)}
    m.update(0.0, trucks, far_apart)
    trucks["c"] = truck("c", "b", 60.0)
    m.update(1.0, trucks, far_apart)
    events = m.take_events()
    assert [(e[1], e[2]) for e in events] == [("b", "join"), ("c", "join_refused")]
    assert "3 trucks > the maximum of 2" in events[-1][3]
    assert m.role("c").role == SOLO
    m.update(2.0, trucks, far_apart)
    assert m.take_events() == []  # refused once per pair


def test_a_join_is_refused_when_the_routes_part_soon():
    m = manager(min_shared_route_m=5000.0)
    m.update(0.0, {"a": truck("a"), "b": truck("b", "a", 80.0)}, lambda x, y: 3000.0)
    (event,) = m.take_events()
    assert event[1:3] == ("b", "join_refused")
    assert "routes share 3000 m < 5000 m" in event[3]


def test_a_join_is_refused_when_it_cannot_close_the_gap_in_time():
    # 80 m - 17.4 m at 0.5 m/s (25.0 - 24.5) takes 125 s > 100 s, the platoon ahead driving on.
    m = manager(max_catch_up_s=100.0, cooperative_ease_off_mps=0.0)
    trucks = {"a": truck("a", speed=24.5), "b": truck("b", "a", 80.0)}
    m.update(0.0, trucks, far_apart)
    (event,) = m.take_events()
    assert event[2] == "join_refused" and "takes 125 s > 100 s" in event[3]


def test_a_platoon_that_eases_off_lets_a_truck_at_the_same_top_speed_catch_up():
    # Both at their 25 m/s: alone b cannot close up; with a easing off by 1.5 m/s, 62.6 m take
    # 42 s at 1.5 m/s.
    trucks = {"a": truck("a", speed=25.0), "b": truck("b", "a", 80.0, speed=25.0)}
    alone = manager(cooperative_ease_off_mps=0.0)
    alone.update(0.0, trucks, far_apart)
    (event,) = alone.take_events()
    assert event[2] == "join_refused" and "cannot drive faster than a" in event[3]
    eased = manager(cooperative_ease_off_mps=1.5)
    eased.update(0.0, trucks, far_apart)
    assert [e[2] for e in eased.take_events()] == ["catch_up"]
    assert eased.role("b").role == JOINER and eased.role("b").v2v_predecessor == "a"


def test_a_catch_up_rides_out_a_short_cut_in_and_gives_up_after_a_long_one():
    m = manager(cut_in_split_s=30.0)
    m.update(0.0, {"a": truck("a"), "b": truck("b", "a", 100.0)}, far_apart)
    kinds(m)
    hidden = {"a": truck("a"), "b": truck("b", "car", 30.0)}
    for t in range(1, 30):
        m.update(float(t), hidden, far_apart)
    assert kinds(m) == [] and m.role("b").role == JOINER  # 29 s behind the car
    m.update(31.0, hidden, far_apart)
    events = m.take_events()
    assert [(e[1], e[2]) for e in events] == [("b", "join_aborted")]
    assert "a not directly ahead for 30 s" in events[0][3]
    assert m.role("b").role == SOLO  # the car is ahead: nothing to open to


def test_a_cut_in_that_stays_splits_the_platoon():
    m = manager(cut_in_split_s=30.0)
    trucks = {"a": truck("a"), "b": truck("b", "a", DESIRED)}
    m.update(0.0, trucks, far_apart)
    kinds(m)
    trucks["b"] = truck("b", "car7", 10.0)
    for t in range(1, 30):
        m.update(float(t), trucks, far_apart)
    assert kinds(m) == [] and m.role("b").role == FOLLOWER  # ridden out for 29 s
    m.update(31.0, trucks, far_apart)
    events = m.take_events()
    assert [(e[1], e[2]) for e in events] == [("b", "split")]
    assert "followed car7 instead of a for 30 s" in events[0][3]


def test_no_platooning_keeps_every_truck_solo():
    m = PlatoonManager(FormationParams(), GAP_M, TIME_GAP_S, enabled=False)
    m.update(0.0, {"a": truck("a"), "b": truck("b", "a", DESIRED)}, far_apart)
    assert m.take_events() == [] and m.role("b").role == SOLO


def test_each_truck_comes_after_the_truck_whose_plan_it_follows():
    m = manager()
    trucks = {
        "c": truck("c", "b", DESIRED),
        "b": truck("b", "a", 200.0),
        "a": truck("a"),
    }
    m.update(0.0, trucks, far_apart)
    order = v2v_order(m.roles())
    assert order.index("a") < order.index("b") < order.index("c")


def test_the_catch_up_offset_shrinks_at_the_margin():
    assert catch_up_offset_m(40.0, 5.0, 2.0) == 30.0
    assert catch_up_offset_m(4.0, 5.0, 2.0) == 0.0
    assert catch_up_offset_m(math.nan, 1.0, 2.0) == 0.0


@pytest.mark.parametrize(
    ("field", "value", "words"),
    [
        ("max_platoon_size", 0, "max_platoon_size must be an integer >= 1"),
        ("join_range_m", 0.0, "join_range_m must be > 0"),
        ("split_before_exit_m", -1.0, "split_before_exit_m must be >= 0"),
        ("catch_up_speed_margin_mps", math.nan, "is NaN"),
    ],
)
def test_bad_policy_values_are_refused_in_one_line(field, value, words):
    with pytest.raises(ValueError, match=words) as error:
        FormationParams(**{field: value})
    assert "\n" not in str(error.value)
