"""Intelligent Driver Model of eq. 21-22: closed form, equilibrium, and a settling closed loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.idm import IdmDriver, idm_acceleration, idm_equilibrium_gap_m
from controllers.interface import STATUS_OK, Observation
from controllers.params import IdmParams, VehicleParams
from controllers.plant import TruckPlant

A_MAX, B, T_HW, S0, DELTA, V_S = 1.14, 2.29, 2.0, 13.6, 4.0, 35.897312


def test_acceleration_matches_eq_21_by_hand():
    v, gap, v_lead = 20.0, 50.0, 18.0
    desired = S0 + T_HW * v + v * (v - v_lead) / (2.0 * math.sqrt(A_MAX * B))
    expected = A_MAX * (1.0 - (v / V_S) ** DELTA - (desired / gap) ** 2)
    assert idm_acceleration(v, gap, v_lead) == pytest.approx(expected, rel=1e-12)


def test_free_road_and_standstill():
    assert idm_acceleration(10.0, math.inf, 10.0) == pytest.approx(
        A_MAX * (1.0 - (10.0 / V_S) ** 4), rel=1e-12
    )
    assert idm_acceleration(0.0, math.inf, 0.0) == A_MAX
    assert idm_acceleration(V_S, math.inf, V_S) == pytest.approx(0.0, abs=1e-12)


def test_closing_in_brakes_harder():
    closing, steady, opening = (idm_acceleration(20.0, 50.0, v) for v in (15.0, 20.0, 25.0))
    assert closing < steady < opening


@pytest.mark.parametrize("gap", [0.0, -1.0, -100.0])
def test_non_positive_gap_brakes_at_the_floor(gap):
    assert idm_acceleration(20.0, gap, 20.0) == -IdmParams().max_decel_mps2
    custom = IdmParams(max_decel_mps2=6.0)
    assert idm_acceleration(20.0, gap, 20.0, custom) == -6.0


def test_tiny_gap_is_floored():
    assert idm_acceleration(20.0, 0.1, 20.0) == -9.0


@pytest.mark.parametrize("speed", [0.0, 5.0, 10.0, 20.0, 30.0, 35.0])
def test_equilibrium_gap_formula(speed):
    expected = (S0 + speed * T_HW) / math.sqrt(1.0 - (speed / V_S) ** 4)
    gap = idm_equilibrium_gap_m(speed)
    assert gap == pytest.approx(expected, rel=1e-12)
    assert idm_acceleration(speed, gap, speed) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("speed", [3.0, 5.0, 8.0])
def test_equilibrium_gap_is_about_s0_plus_vt_at_low_speed(speed):
    # (v / v_s)^4 < 2.5e-3 here: the correction is below 0.13 %.
    assert idm_equilibrium_gap_m(speed) == pytest.approx(S0 + speed * T_HW, rel=2e-3)
    assert idm_equilibrium_gap_m(speed) > S0 + speed * T_HW


@pytest.mark.parametrize(
    ("leader_speed", "gap0", "speed0"),
    [(15.0, +10.0, 15.0), (10.0, -5.0, 12.0), (25.0, +3.0, 23.0)],
)
def test_closed_loop_settles_at_the_equilibrium_gap(leader_speed, gap0, speed0):
    dt = 0.1
    driver = IdmDriver(IdmParams(sample_time_s=dt))
    plant = TruckPlant(VehicleParams(), dt)
    target = idm_equilibrium_gap_m(leader_speed)
    gap, v, a = target + gap0, speed0, 0.0  # starts 3-10 m away from the equilibrium
    for _ in range(int(200 / dt)):
        u = driver.step(Observation(gap, v, a, leader_speed)).u_mps2
        state = plant.step(v, a, u)
        gap += leader_speed * dt - state.distance_m
        v, a = state.speed_mps, state.accel_mps2
    assert gap == pytest.approx(target, abs=0.1)
    assert v == pytest.approx(leader_speed, abs=1e-2)


def test_driver_step_returns_the_idm_input_and_a_one_step_plan():
    driver = IdmDriver()
    obs = Observation(40.0, 20.0, 0.2, 19.0)
    command = driver.step(obs)
    # Eq. 21 by hand: s* = 13.6 + 2 * 20 + 20 * 1 / (2 sqrt(1.14 * 2.29)) = 59.789 m, and
    # u = 1.14 (1 - (20 / 35.897312)^4 - (59.789 / 40)^2) = -1.5168 m/s^2.
    desired = S0 + T_HW * 20.0 + 20.0 * 1.0 / (2.0 * math.sqrt(A_MAX * B))
    u = A_MAX * (1.0 - (20.0 / V_S) ** DELTA - (desired / 40.0) ** 2)
    assert u == pytest.approx(-1.5168, abs=1e-4)
    assert command.u_mps2 == pytest.approx(u, rel=1e-12)
    assert command.status == STATUS_OK
    plan = command.plan
    np.testing.assert_allclose(plan.u_mps2, [u], rtol=1e-12)
    np.testing.assert_allclose(plan.speed_mps, [20.0, max(0.0, 20.0 + u)], rtol=1e-12)
    np.testing.assert_allclose(plan.accel_mps2, [0.2, u], rtol=1e-12)
    assert plan.gap_m[0] == 40.0
    assert plan.gap_m[1] == pytest.approx(40.0 + 19.0 - 0.5 * (20.0 + plan.speed_mps[1]), rel=1e-14)
    assert driver.sample_time_s == 1.0
    driver.reset()  # no memory: a no-op that must exist


def test_no_equilibrium_at_or_above_the_desired_speed():
    params = IdmParams()
    assert idm_equilibrium_gap_m(params.desired_speed_mps, params) == math.inf
    assert idm_equilibrium_gap_m(params.desired_speed_mps + 1.0, params) == math.inf
