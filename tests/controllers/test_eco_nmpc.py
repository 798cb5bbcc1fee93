"""Leader Eco-NMPC of eq. 14: closed loops behind an HDV, bounds, and SQP vs an IPOPT reference."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from controllers.dynamics import discretize_zoh, leader_model, prediction_matrices
from controllers.eco_nmpc import (
    EcoNmpcLeader,
    leader_nlp,
    platoon_drag,
    previewed_only,
    shifted_stage_inputs,
    stage_layout,
    terminal_value_ml,
)
from controllers.fuel import fuel_rate, tractive_power_kw
from controllers.interface import STATUS_OK, Observation
from controllers.params import EcoNmpcParams, EcoPlusParams, FuelParams, VehicleParams
from controllers.plant import TruckPlant
from controllers.platoon import PlatoonParams

N, TS, TAU = 10, 1.0, 0.5
SUBSTEPS = 10  # plant steps of 0.1 s per control period (the input is held)
GAP_MIN, GAP_MAX = 5.0, 45.0
BOUND_TOL = 1e-5


@pytest.fixture(scope="module")
def leader() -> EcoNmpcLeader:
    return EcoNmpcLeader()


@pytest.fixture(scope="module")
def ipopt_leader() -> EcoNmpcLeader:
    return EcoNmpcLeader(solver="ipopt")


def closed_loop(leader: EcoNmpcLeader, hdv_speed, gap0: float, v0: float, a0: float, steps: int):
    """Leader on a TruckPlant at 0.1 s behind an HDV whose speed is hdv_speed(t) [m/s].

    The HDV's distance is integrated with the trapezoid rule at the plant step, which is exact
    for the piecewise-linear profiles used here.
    """
    plant = TruckPlant(VehicleParams(tau_s=TAU), TS / SUBSTEPS)
    gap, v, a = gap0, v0, a0
    log = []
    leader.reset()
    for k in range(steps):
        preview = hdv_speed(k * TS + TS * np.arange(leader.params.prediction_steps + 1.0))
        obs = Observation(gap, v, a, float(preview[0]), preview_speed_mps=preview)
        command = leader.step(obs)
        log.append((k, gap, v, a, command, preview))
        fuel = 0.0
        for j in range(SUBSTEPS):
            t = k * TS + j * TS / SUBSTEPS
            state = plant.step(v, a, command.u_mps2)
            hdv_distance = 0.5 * (hdv_speed(t) + hdv_speed(t + TS / SUBSTEPS)) * TS / SUBSTEPS
            gap += float(hdv_distance) - state.distance_m
            fuel += float(fuel_rate(v, a, 0.57)) * TS / SUBSTEPS
            v, a = state.speed_mps, state.accel_mps2
        log[-1] += (fuel,)
    return log


def assert_plan_within_bounds(command) -> None:
    plan = command.plan
    assert plan.u_mps2.min() >= -4.0 - BOUND_TOL and plan.u_mps2.max() <= 4.0 + BOUND_TOL
    a = plan.accel_mps2[1:]
    assert a.min() >= -3.0 - BOUND_TOL and a.max() <= 3.0 + BOUND_TOL, a
    v = plan.speed_mps[1:]
    assert v.min() >= 0.0 - 1e-3 and v.max() <= 36.0 + 1e-3, v


def independent_plan_states(discrete_paper_model, x0, u, preview):
    """Eq. 6 by explicit simulation, v_HDV held at the interval mean (trapezoid) speed."""
    Ad, Bd, Dd = discrete_paper_model("leader", TAU, TS)
    v_hdv = 0.5 * (preview[1:] + preview[:-1])
    x, out = np.asarray(x0, float), [np.asarray(x0, float)]
    for k in range(N):
        x = Ad @ x + Bd[:, 0] * u[k] + Dd[:, 0] * v_hdv[k]
        out.append(x)
    return np.array(out)


# --- closed loops ----------------------------------------------------------------------------


def test_cruise_behind_a_constant_speed_hdv(leader):
    # Observed: the leader coasts (P ~ 0) down to ~18.9 m/s for ~9 s, opening the gap, then
    # returns to the HDV's speed: |v - 20| < 0.35 m/s from k = 20 and the gap settles near 40 m.
    log = closed_loop(leader, lambda t: np.full(np.shape(t), 20.0), 25.0, 20.0, 0.0, steps=30)
    speeds = np.array([row[2] for row in log])
    gaps = np.array([row[1] for row in log])
    assert all(row[4].status == STATUS_OK for row in log)
    assert np.all(np.abs(speeds - 20.0) <= 1.5)
    assert np.all(np.abs(speeds[20:] - 20.0) <= 0.5), speeds[20:]
    assert np.all(gaps >= GAP_MIN - 1e-2) and np.all(gaps <= GAP_MAX + 1e-2)
    for row in log:
        assert_plan_within_bounds(row[4])
    # It saves fuel against plain cruising at 20 m/s over the same 30 s.
    cruise = float(fuel_rate(20.0, 0.0, 0.57)) * 30 * TS
    eco = sum(row[6] for row in log)
    assert eco < cruise


def test_braking_hdv_keeps_the_predicted_gap(leader, discrete_paper_model):
    # HDV at 25 m/s brakes at 3 m/s^2 down to 5 m/s; the leader starts 20 m behind at 25 m/s.
    def hdv(t):
        return np.maximum(5.0, 25.0 - 3.0 * np.asarray(t, float))

    log = closed_loop(leader, hdv, 20.0, 25.0, 0.0, steps=20)
    for k, gap, v, a, command, preview, _ in log:
        assert command.status == STATUS_OK, (k, command.status)  # feasible all along
        assert command.plan.gap_m[1:].min() >= GAP_MIN - 1e-3, (k, command.plan.gap_m)
        assert_plan_within_bounds(command)
        states = independent_plan_states(
            discrete_paper_model, [gap, v, a], command.plan.u_mps2, preview
        )
        np.testing.assert_allclose(command.plan.gap_m, states[:, 0], atol=1e-8)
        np.testing.assert_allclose(command.plan.speed_mps, states[:, 1], atol=1e-8)
        np.testing.assert_allclose(command.plan.accel_mps2, states[:, 2], atol=1e-8)
        assert gap >= GAP_MIN - 0.05, (k, gap)  # the real (0.1 s plant) gap as well
    assert min(row[1] for row in log) < GAP_MIN + 0.5  # the gap bound was actually tested


# --- one step against an independent solver --------------------------------------------------

T = np.arange(N + 1.0)
POWERED_STATES = [
    # gap [m], speed [m/s], accel [m/s^2], HDV preview [m/s]: the HDV pulls away near 45 m.
    (43.0, 20.0, 0.5, 20.0 + 0.8 * T),
    (40.0, 25.0, 0.0, 25.0 + 0.5 * T),
    (30.0, 20.0, 0.0, np.full(N + 1, 22.0)),
    (44.5, 30.0, 0.0, np.full(N + 1, 31.0)),
    (44.0, 15.0, 0.0, 15.0 + 1.0 * T),  # a_max active at k+1
]


@pytest.mark.parametrize(("gap", "speed", "accel", "preview"), POWERED_STATES)
def test_sqp_agrees_with_ipopt(leader, ipopt_leader, gap, speed, accel, preview):
    obs = Observation(gap, speed, accel, float(preview[0]), preview_speed_mps=preview)
    leader.reset()
    ipopt_leader.reset()
    sqp, ref = leader.step(obs), ipopt_leader.step(obs)
    assert sqp.status == ref.status == STATUS_OK
    power = tractive_power_kw(sqp.plan.speed_mps[1], sqp.plan.accel_mps2[1], 0.57)
    assert power > 10.0  # non-degenerate: the fuel cost is not flat at psi_0 here
    assert sqp.u_mps2 == pytest.approx(ref.u_mps2, abs=1e-4)  # observed: < 3e-6
    np.testing.assert_allclose(sqp.plan.u_mps2, ref.plan.u_mps2, atol=1e-3)
    assert sqp.info["fuel_ml"] == pytest.approx(ref.info["fuel_ml"], rel=1e-5)
    assert_plan_within_bounds(sqp)
    assert_plan_within_bounds(ref)


@pytest.mark.parametrize(("gap", "speed", "accel", "preview"), POWERED_STATES[:3])
def test_epigraph_cost_is_the_fuel_of_eq_10(leader, gap, speed, accel, preview):
    # At the optimum s_k = max(P_k, 0): the reported cost is the eq. 10 fuel of the plan [mL]
    # plus the tie-break term, and no state bound is softened.
    leader.reset()
    command = leader.step(
        Observation(gap, speed, accel, float(preview[0]), preview_speed_mps=preview)
    )
    plan = command.plan
    fuel_ml = 1000.0 * float(np.sum(fuel_rate(plan.speed_mps[1:], plan.accel_mps2[1:], 0.57)))
    tiebreak = EcoNmpcParams().input_tiebreak_weight * float(np.sum(plan.u_mps2**2))
    assert command.constraint_violation_m <= 1e-6
    assert command.info["fuel_ml"] == pytest.approx(fuel_ml + tiebreak, abs=1e-6)


def test_plan_starts_at_the_measured_state(leader):
    leader.reset()
    preview = np.full(N + 1, 20.0)
    command = leader.step(Observation(25.0, 19.0, 0.3, 20.0, preview_speed_mps=preview))
    plan = command.plan
    assert (plan.gap_m[0], plan.speed_mps[0], plan.accel_mps2[0]) == (25.0, 19.0, 0.3)
    assert plan.u_mps2.shape == (N,) and plan.gap_m.shape == (N + 1,)
    assert command.u_mps2 == plan.u_mps2[0]
    assert plan.spacing_error_m is None


def test_stepping_without_preview_is_refused(leader):
    with pytest.raises(ValueError, match="preview_speed_mps"):
        leader.step(Observation(25.0, 20.0, 0.0, 20.0))


def test_short_preview_is_refused(leader):
    with pytest.raises(ValueError, match="the horizon needs 11"):
        leader.step(Observation(25.0, 20.0, 0.0, 20.0, preview_speed_mps=np.full(5, 20.0)))


def test_solver_choice_from_params():
    assert EcoNmpcLeader(EcoNmpcParams(solver="ipopt")).solver_name == "ipopt"
    assert EcoNmpcLeader().solver_name == EcoNmpcParams().solver


def test_reset_makes_a_step_reproducible(leader):
    obs = Observation(43.0, 20.0, 0.5, 20.0, preview_speed_mps=20.0 + 0.8 * T)
    leader.reset()
    first = leader.step(obs)
    leader.step(Observation(10.0, 25.0, -1.0, 20.0, preview_speed_mps=np.full(N + 1, 18.0)))
    leader.reset()
    again = leader.step(obs)
    # qpOASES keeps its own hot-start data across calls: equal up to round-off (seen 2e-15).
    assert again.iterations == first.iterations
    np.testing.assert_allclose(again.plan.u_mps2, first.plan.u_mps2, atol=1e-9)


# --- unconnected predecessors, grade and the engine's power limit ----------------------------


def test_behind_an_unconnected_vehicle_the_leader_keeps_a_time_gap(leader):
    # A car cut in 30 m ahead at 20 m/s: no preview, no upper gap bound, gap >= 5 + 1.5 v.
    from controllers.params import UnconnectedFollowingParams

    policy = UnconnectedFollowingParams()
    gap, v, a = 30.0, 20.0, 0.0
    plant = TruckPlant(VehicleParams(tau_s=TAU), TS / SUBSTEPS)
    leader.reset()
    gaps, speeds = [], []
    for _ in range(40):
        command = leader.step(Observation(gap, v, a, 20.0, connected=False))
        assert command.status in (STATUS_OK, "softened")
        for _ in range(SUBSTEPS):
            state = plant.step(v, a, command.u_mps2)
            gap += 20.0 * TS / SUBSTEPS - state.distance_m
            v, a = state.speed_mps, state.accel_mps2
        gaps.append(gap)
        speeds.append(v)
    required = policy.standstill_gap_m + policy.time_gap_s * np.array(speeds)
    assert np.all(np.array(gaps[10:]) >= required[10:] - 0.5)
    # The band keeps eq. 14's width on top of the time gap: beyond 45 m, but it keeps up.
    assert np.all(np.array(gaps[10:]) <= required[10:] + 40.0 + 0.5)
    assert gaps[-1] > 45.0 and speeds[-1] > 15.0
    leader.reset()


def climb_road(grade: float):
    from controllers.road import RoadProfile

    return RoadProfile(
        np.array([0.0, 10000.0]),
        np.array([0.0, 10000.0 * grade]),
        np.array([0.0]),
        np.array([40.0]),
    )


def test_the_grade_enters_the_fuel_cost():
    leader = EcoNmpcLeader(road=climb_road(0.02))
    preview = np.full(N + 1, 20.0)
    command = leader.step(
        Observation(30.0, 20.0, 0.0, 20.0, preview_speed_mps=preview, route_position_m=500.0)
    )
    plan = command.plan
    fuel_ml = 1000.0 * float(np.sum(fuel_rate(plan.speed_mps[1:], plan.accel_mps2[1:], 0.57, 0.02)))
    tiebreak = EcoNmpcParams().input_tiebreak_weight * float(np.sum(plan.u_mps2**2))
    assert command.info["fuel_ml"] == pytest.approx(fuel_ml + tiebreak, abs=1e-5)


def test_engine_power_limit_holds_the_planned_power_on_a_climb():
    # The HDV pulls away up a 4 % climb; with 343 kW the leader's planned power stays below it.
    leader = EcoNmpcLeader(vehicle=VehicleParams(max_power_kw=343.0), road=climb_road(0.04))
    preview = 22.0 + 1.0 * T
    obs = Observation(30.0, 22.0, 0.0, 22.0, preview_speed_mps=preview, route_position_m=100.0)
    command = leader.step(obs)
    command = leader.step(obs)  # the second step reads the grade at the planned positions
    plan = command.plan
    power = tractive_power_kw(plan.speed_mps[1:], plan.accel_mps2[1:], 0.57, 0.04)
    assert power.max() <= 343.0 * 1.02
    unlimited = EcoNmpcLeader(road=climb_road(0.04)).step(obs)
    assert (
        tractive_power_kw(
            unlimited.plan.speed_mps[1:], unlimited.plan.accel_mps2[1:], 0.57, 0.04
        ).max()
        > 360.0
    )  # without the limit the plan would exceed it


def test_without_grade_preview_the_current_grade_holds():
    from controllers.road import RoadProfile

    # Level for 200 m, then a 5 % climb: only the preview sees it coming.
    road = RoadProfile(
        np.array([0.0, 200.0, 2000.0]),
        np.array([0.0, 0.0, 90.0]),
        np.array([0.0]),
        np.array([40.0]),
    )
    preview = np.full(N + 1, 20.0)
    obs = Observation(20.0, 20.0, 0.0, 20.0, preview_speed_mps=preview, route_position_m=100.0)
    with_preview = EcoNmpcLeader(road=road)
    blind = EcoNmpcLeader(EcoNmpcParams(grade_preview=False), road=road)
    grade, _, _ = with_preview._road_ahead(obs)
    assert grade[0] == 0.0 and grade[-1] == pytest.approx(0.05)
    grade, _, _ = blind._road_ahead(obs)
    np.testing.assert_array_equal(grade, 0.0)


# --- eco-plus: the additions to eq. 14 -------------------------------------------------------

# Eq. 12-13 at d_s = 5 m, written out: follower 1, then followers 2, 3, ...
CD_FIRST = 0.57 * (0.1522 * 5.0**0.2111 + 0.5260)
CD_LATER = 0.57 * (0.0726 * 5.0**0.2842 + 0.5794)
PSI = (1.56e-3, 8.10e-5, 1.00e-8)


def resistance_at_72_kmh(drag: float) -> float:
    """Eq. 11's R at 20 m/s = 72 km/h on a level road [N], typed in from Table I."""
    aero = 1.2256 / 25.92 * drag * 0.977 * 10.7 * 72.0**2
    rolling = 9.8066 * 29400.0 * 1.25 / 1000.0 * (0.0328 * 72.0 + 4.575)
    return aero + rolling


def cost_and_constraints(params: EcoNmpcParams):
    T = params.prediction_steps
    model = discretize_zoh(leader_model(TAU), TS)
    nlp = leader_nlp(params, FuelParams(), prediction_matrices(model, T))
    return ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]]), T


def cruise_point(params: EcoNmpcParams, T: int, s_kw: float):
    """u = 0, s = s_kw, no slack; at 20 m/s, 20 m behind an HDV at 20 m/s: the state holds."""
    S = params.stage_count
    x = np.concatenate([np.zeros(S), np.full(S, s_kw), np.zeros(2 * S)])
    p = np.concatenate([[20.0, 20.0, 0.0], np.full(T, 20.0), [0.0], np.zeros(T)])
    return x, p


def test_eco_plus_cost_counts_the_platoon_the_tail_and_the_terminal_value():
    params = EcoNmpcParams(
        follower_drag_coeffs=(CD_FIRST, CD_LATER, CD_LATER),
        tail_stages=2,
        tail_stage_steps=3,
        terminal_kinetic_weight=0.5,
        terminal_gap_weight=2.0,
    )
    nlp, T = cost_and_constraints(params)
    assert T == 16 and params.stage_count == 12
    x, p = cruise_point(params, T, 100.0)
    f, g = (np.asarray(v).ravel() for v in nlp(x, p))
    # Four trucks; 10 one-second stages and two of 3 s, at psi_0 + 100 psi_1 + 1e4 psi_2 [L/s].
    stage_fuel_ml = 4 * 1000.0 * (10 + 2 * 3) * (PSI[0] + 100.0 * PSI[1] + 1e4 * PSI[2])
    mean_drag = (0.57 + CD_FIRST + 2 * CD_LATER) / 4
    resistance_n = resistance_at_72_kmh(mean_drag)
    per_kj_ml = 1000.0 * PSI[1] / 0.94
    kinetic_kj = 0.5 * 1.04 * 29400.0 * 20.0**2 / 1000.0
    terminal_ml = 4 * per_kj_ml * (2.0 * resistance_n / 1000.0 * 20.0 - 0.5 * kinetic_kj)
    assert f[0] == pytest.approx(stage_fuel_ml + terminal_ml, rel=1e-9)
    # The epigraph rows s - P use the platoon's mean drag (P in kW, eq. 11).
    power_kw = resistance_n * 72.0 / (3600.0 * 0.94)
    np.testing.assert_allclose(g[:12], 100.0 - power_kw, rtol=1e-9)


def test_eco_nlp_is_eq_14_at_the_same_point():
    nlp, T = cost_and_constraints(EcoNmpcParams())
    x, p = cruise_point(EcoNmpcParams(), T, 100.0)
    f, g = (np.asarray(v).ravel() for v in nlp(x, p))
    assert T == N
    assert f[0] == pytest.approx(1000.0 * N * (PSI[0] + 100.0 * PSI[1] + 1e4 * PSI[2]), rel=1e-9)
    power_kw = resistance_at_72_kmh(0.57) * 72.0 / (3600.0 * 0.94)
    np.testing.assert_allclose(g[:N], 100.0 - power_kw, rtol=1e-9)


def test_platoon_drag_is_the_mean_over_the_trucks():
    fuel = FuelParams()
    assert platoon_drag(EcoNmpcParams(), fuel) == (0.57, 1)
    drag, trucks = platoon_drag(EcoNmpcParams(follower_drag_coeffs=(0.4, 0.3)), fuel)
    assert (drag, trucks) == (pytest.approx((0.57 + 0.4 + 0.3) / 3), 3)


def test_terminal_value_credits_kinetic_energy_and_charges_the_gap():
    fuel = FuelParams()
    per_kj_ml = 1000.0 * PSI[1] / 0.94
    kinetic = EcoNmpcParams(terminal_kinetic_weight=1.0)
    # 30 m/s: 1/2 1.04 m v^2 = 13 759.2 kJ.
    value = terminal_value_ml(kinetic, fuel, 40.0, 30.0, 30.0, 0.0)
    assert value == pytest.approx(-per_kj_ml * 0.5 * 1.04 * 29400.0 * 900.0 / 1000.0)
    gap = EcoNmpcParams(terminal_gap_weight=1.0)
    assert terminal_value_ml(gap, fuel, 10.0, 20.0, 20.0, 0.0) == pytest.approx(
        per_kj_ml * resistance_at_72_kmh(0.57) / 1000.0 * 10.0
    )


def test_stage_layout_of_a_tail():
    layout = stage_layout(EcoNmpcParams(horizon_steps=2, tail_stages=2, tail_stage_steps=2))
    assert list(layout.end_steps) == [1, 2, 4, 6] and layout.prediction_steps == 6
    assert not layout.uniform
    np.testing.assert_array_equal(layout.expand(np.array([1.0, 2.0, 3.0, 4.0])), [1, 2, 3, 3, 4, 4])
    # Moved one period on, each stage takes the input at its first period: [2, 3, 3, 4].
    np.testing.assert_array_equal(
        shifted_stage_inputs(layout, np.array([1.0, 2.0, 3.0, 4.0])), [2.0, 3.0, 3.0, 4.0]
    )
    np.testing.assert_array_equal(layout.at_stages(np.arange(1.0, 7.0)), [1.0, 2.0, 4.0, 6.0])
    assert stage_layout(EcoNmpcParams()).uniform


def test_preview_beyond_its_length_holds_the_last_speed():
    np.testing.assert_array_equal(
        previewed_only(np.array([1.0, 2.0, 3.0, 4.0, 5.0]), 2), [1.0, 2.0, 3.0, 3.0, 3.0]
    )
    profile = np.array([1.0, 2.0, 3.0])
    assert previewed_only(profile, None) is profile


def eco_plus_off() -> EcoNmpcParams:
    off = EcoPlusParams(
        tail_stages=0,
        tail_stage_steps=1,
        follower_fuel=False,
        indefinite_qp=False,
        solver=EcoNmpcParams().solver,
    )
    return PlatoonParams(eco_plus=off).eco_plus_leader(3)


def stop_and_go(t):
    """20 m/s, braking to 8 m/s at 2 m/s^2 from t = 10 s, back to 20 m/s at 1 m/s^2 from 25 s."""
    t = np.asarray(t, float)
    braking = np.clip(20.0 - 2.0 * (t - 10.0), 8.0, 20.0)
    return np.where(t < 25.0, braking, np.minimum(20.0, 8.0 + (t - 25.0)))


def test_eco_plus_with_its_additions_off_is_eco():
    assert eco_plus_off() == EcoNmpcParams()
    eco = closed_loop(EcoNmpcLeader(), stop_and_go, 25.0, 20.0, 0.0, steps=45)
    plus = closed_loop(EcoNmpcLeader(eco_plus_off()), stop_and_go, 25.0, 20.0, 0.0, steps=45)
    np.testing.assert_allclose(
        [row[4].u_mps2 for row in plus], [row[4].u_mps2 for row in eco], atol=1e-6
    )


def test_a_tail_of_one_period_stages_is_a_longer_horizon():
    tail = EcoNmpcParams(tail_stages=5, tail_stage_steps=1)
    longer = EcoNmpcParams(horizon_steps=15)
    a = closed_loop(EcoNmpcLeader(tail), stop_and_go, 25.0, 20.0, 0.0, steps=30)
    b = closed_loop(EcoNmpcLeader(longer), stop_and_go, 25.0, 20.0, 0.0, steps=30)
    np.testing.assert_allclose([r[4].u_mps2 for r in a], [r[4].u_mps2 for r in b], atol=1e-9)


@pytest.fixture(scope="module")
def eco_plus_leader() -> EcoNmpcLeader:
    return EcoNmpcLeader(PlatoonParams().eco_plus_leader(3))


@pytest.fixture(scope="module")
def eco_plus_indefinite_leader() -> EcoNmpcLeader:
    """Eco-plus on qpOASES with the indefinite Hessian (``sqpmethod``)."""
    indefinite = EcoPlusParams(indefinite_qp=True, solver="sqpmethod")
    return EcoNmpcLeader(PlatoonParams(eco_plus=indefinite).eco_plus_leader(3))


def test_eco_plus_leader_in_a_closed_loop(eco_plus_leader):
    log = closed_loop(eco_plus_leader, stop_and_go, 25.0, 20.0, 0.0, steps=45)
    for k, gap, _, _, command, _, _ in log:
        assert command.status == STATUS_OK, (k, command.status, command.info)
        assert command.plan.u_mps2.shape == (30,) and command.plan.speed_mps.shape == (31,)
        assert_plan_within_bounds(command)
        # The fully constrained first 10 s keep the gap bounds.
        assert command.plan.gap_m[1 : N + 1].min() >= GAP_MIN - 1e-3
        assert command.plan.gap_m[1 : N + 1].max() <= GAP_MAX + 1e-3
        assert GAP_MIN - 0.05 <= gap <= GAP_MAX + 0.05, (k, gap)
    # The tail holds each input over its 5 s.
    u = log[-1][4].plan.u_mps2
    np.testing.assert_array_equal(u[10:].reshape(4, 5), np.repeat(u[10::5], 5).reshape(4, 5))


def test_a_result_with_zero_multipliers_is_no_kkt_point(eco_plus_indefinite_leader):
    # A failed indefinite QP returns d = 0 and multipliers of zero; the guard must see it.
    eco_plus_leader = eco_plus_indefinite_leader
    eco_plus_leader.reset()
    preview = 20.0 + 0.5 * np.arange(31.0)
    command = eco_plus_leader.step(Observation(40.0, 20.0, 0.0, 20.0, preview_speed_mps=preview))
    assert command.status == STATUS_OK
    solver = eco_plus_leader._solver
    result = solver(
        p=eco_plus_leader._parameters,
        x0=eco_plus_leader._warm["x"],
        **eco_plus_leader._bounds,
    )
    assert eco_plus_leader._stationary(result)
    zeroed = {**result, "lam_g": 0 * result["lam_g"], "lam_x": 0 * result["lam_x"]}
    assert not eco_plus_leader._stationary(zeroed)
