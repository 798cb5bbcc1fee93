"""The safety bound: closed form at a stop point, and no collision in a worst-case simulation."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers.safety import safe_speed_mps, stopping_distance_m

DT = 0.1


def test_before_a_stop_point_the_bound_uses_up_exactly_the_distance():
    gap, v, b, margin = 40.0, 20.0, 5.0, 0.5
    bound = safe_speed_mps(
        gap, v, 0.0, step_s=DT, own_decel_mps2=b, leader_decel_mps2=math.inf, min_gap_m=margin
    )
    travelled = 0.5 * DT * (v + bound) + bound**2 / (2 * b) + b * DT**2 / 8
    assert travelled == pytest.approx(gap - margin, rel=1e-12)
    assert 0 < bound < v  # this one binds: 20 m/s needs 40 m to stop


def test_no_room_left_means_stop():
    assert (
        safe_speed_mps(
            0.2, 10.0, 0.0, step_s=DT, own_decel_mps2=5, leader_decel_mps2=5, min_gap_m=0.5
        )
        == 0.0
    )


def test_a_platoon_member_moving_first_at_the_same_speed_never_binds():
    # Equal braking, the leader's next speed known: any gap above the margin is safe.
    bound = safe_speed_mps(
        0.6,
        30.0,
        30.0,
        step_s=DT,
        own_decel_mps2=5,
        leader_decel_mps2=5,
        min_gap_m=0.5,
        leader_next_speed_mps=30.0,
    )
    assert bound >= 30.0


def test_an_unknown_leader_costs_one_step_of_reaction():
    # Same speeds, same braking, the leader's next speed unknown: the gap must cover v dt.
    kw = dict(step_s=DT, own_decel_mps2=5.0, leader_decel_mps2=5.0, min_gap_m=0.5)
    assert safe_speed_mps(3.6, 30.0, 30.0, **kw) > 30.0
    assert safe_speed_mps(3.4, 30.0, 30.0, **kw) < 30.0


def test_stopping_distance():
    assert stopping_distance_m(20.0, 4.0) == pytest.approx(50.0)


def _braking_travel_m(v: float, decel: float) -> float:
    """Distance to a stop braking at ``decel`` on the test's trapezoid steps [m]."""
    travel = 0.0
    while v > 0.0:
        v_next = max(0.0, v - decel * DT)
        travel += 0.5 * DT * (v + v_next)
        v = v_next
    return travel


@settings(max_examples=300, deadline=None)
@given(
    gap=st.floats(0.0, 80.0),
    v=st.floats(0.0, 40.0),
    v_lead=st.floats(0.0, 40.0),
    b_own=st.floats(2.0, 9.0),
    b_lead=st.floats(2.0, 9.0),
)
def test_closed_loop_against_a_leader_braking_to_a_stop(gap, v, v_lead, b_own, b_lead):
    """The bound applied every step of SUMO's ballistic update, the follower otherwise
    accelerating: from any state where the bound asks for no more than the brakes give, it never
    asks for more later, the vehicles never touch, and they stop at least the margin apart
    (worst case: the leader brakes at b_lead to a stop, travelling exactly v^2 / (2 b) inside
    its last step)."""
    margin = 0.5
    kw = dict(step_s=DT, own_decel_mps2=b_own, leader_decel_mps2=b_lead, min_gap_m=margin)
    if gap < margin or safe_speed_mps(gap, v, v_lead, **kw) < v - b_own * DT:
        return  # already beyond what the brakes can save
    if _braking_travel_m(v, b_own) > gap - margin + v_lead**2 / (2 * b_lead):
        return  # even full braking ends closer than the margin (e.g. at the margin, moving)
    for _ in range(2000):
        wanted = v + 3.0 * DT
        v_next = min(wanted, safe_speed_mps(gap, v, v_lead, **kw))
        assert (v - v_next) / DT <= b_own + 1e-6
        lead_next = max(0.0, v_lead - b_lead * DT)
        if lead_next > 0.0:
            lead_travel = 0.5 * DT * (v_lead + lead_next)
        else:
            lead_travel = v_lead**2 / (2 * b_lead)
        gap += lead_travel - 0.5 * DT * (v + v_next)
        v, v_lead = v_next, lead_next
        assert gap > 0.0
        if v == 0.0 and v_lead == 0.0:
            break
    assert v == 0.0 and v_lead == 0.0
    assert gap >= margin - 1e-9
