"""Fallback when a solve fails: closed-loop laws, no warm start from a fallback, failure counts."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import scipy.linalg

from controllers.dmpc import DmpcFollower
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.interface import (
    FALLBACK_INJECTED,
    SOLVED_BY_FALLBACK,
    SOLVED_BY_PRIMARY,
    STATUS_FALLBACK,
    STATUS_OK,
    Command,
    Observation,
    Plan,
)
from controllers.params import DmpcParams, EcoNmpcParams, SolverFaultParams, VehicleParams
from controllers.plant import TruckPlant
from controllers.solver_faults import FaultInjector

N, TS, TAU, D_S = 10, 1.0, 0.5, 5.0
SUBSTEPS = 10  # plant steps of 0.1 s per control period
ALWAYS_FAIL = SolverFaultParams(failure_rate=1.0)

SpeedProfile = Callable[[np.ndarray], np.ndarray]


def constant(speed_mps: float) -> SpeedProfile:
    return lambda t: np.full_like(np.asarray(t, dtype=float), speed_mps)


def braking(speed_mps: float, decel_mps2: float, from_s: float) -> SpeedProfile:
    """Holds ``speed_mps``, then brakes at ``decel_mps2`` from ``from_s`` to a standstill."""
    return lambda t: np.maximum(
        0.0, speed_mps - decel_mps2 * np.maximum(np.asarray(t, dtype=float) - from_s, 0.0)
    )


def follower_observation(gap, v, a, preview) -> Observation:
    """A follower that receives its predecessor's plan (the predecessor's true future)."""
    plan = Plan(np.zeros(N), np.r_[0.0, np.diff(preview)], preview, np.full(N + 1, D_S))
    return Observation(gap, v, a, float(preview[0]), predecessor_plan=plan)


def leader_observation(gap, v, a, preview) -> Observation:
    return Observation(gap, v, a, float(preview[0]), preview_speed_mps=preview)


def closed_loop(controller, predecessor: SpeedProfile, observe, gap0, v0, steps):
    """The truck on a TruckPlant at 0.1 s behind a predecessor whose speed is predecessor(t);
    the predecessor's distance is integrated with the trapezoid rule (exact here).

    Returns the gaps at every plant step [m], the final speed [m/s] and the commands.
    """
    plant = TruckPlant(VehicleParams(tau_s=TAU), TS / SUBSTEPS)
    gap, v, a = gap0, v0, 0.0
    gaps, commands = [gap0], []
    for k in range(steps):
        preview = predecessor(k * TS + TS * np.arange(N + 1.0))
        command = controller.step(observe(gap, v, a, preview))
        commands.append(command)
        for j in range(SUBSTEPS):
            t = k * TS + j * TS / SUBSTEPS
            state = plant.step(v, a, command.u_mps2)
            ahead = 0.5 * (predecessor(t) + predecessor(t + TS / SUBSTEPS)) * TS / SUBSTEPS
            gap += float(ahead) - state.distance_m
            v, a = state.speed_mps, state.accel_mps2
            gaps.append(gap)
    return np.array(gaps), v, commands


def lqr_gain(tau_s: float, time_gap_s: float = 0.0) -> np.ndarray:
    """Independent first-stage gain (Q = I, W = 2, N = 10, terminal Q + the DARE solution) of
    eq. 8 with a time gap, through expm and a backward Riccati recursion."""
    A = np.array([[0.0, 1.0, -time_gap_s], [0.0, 0.0, -1.0], [0.0, 0.0, -1.0 / tau_s]])
    B = np.array([[0.0], [0.0], [1.0 / tau_s]])
    M = np.zeros((4, 4))
    M[:3, :3], M[:3, 3:] = A, B
    E = scipy.linalg.expm(M * TS)
    Ad, Bd, Q, W = E[:3, :3], E[:3, 3:], np.eye(3), 2.0
    S = Q + scipy.linalg.solve_discrete_are(Ad, Bd, Q, np.array([[W]]))
    for _ in range(N):
        K = np.linalg.solve(W + Bd.T @ S @ Bd, Bd.T @ S @ Ad)
        S = Q + Ad.T @ S @ Ad - Ad.T @ S @ Bd @ K
    return K[0]


def seed_with_pattern(rate: float, pattern: list[bool], stream=(0, 0)) -> int:
    """A seed whose first forced failures follow ``pattern``."""
    for seed in range(10_000):
        injector = FaultInjector(SolverFaultParams(rate, seed), stream)
        if [injector.inject() for _ in pattern] == pattern:
            return seed
    raise AssertionError(f"no seed gives {pattern}")


# --- the law --------------------------------------------------------------------------------


def test_the_law_gain_is_the_finite_horizon_lqr_gain():
    np.testing.assert_allclose(DmpcFollower().law.gain, lqr_gain(TAU), rtol=1e-9)
    leader = EcoNmpcLeader()
    np.testing.assert_allclose(leader.fallback_connected.gain, lqr_gain(TAU), rtol=1e-9)
    np.testing.assert_allclose(leader.fallback_unconnected.gain, lqr_gain(TAU, 1.5), rtol=1e-9)


@pytest.mark.parametrize("x0", [(2.0, -1.0, 0.5), (-1.5, 0.8, -0.2), (0.3, 0.0, 0.0)])
def test_fallback_behind_a_constant_speed_predecessor_is_the_lqr_law(x0):
    """Closed form: the unconstrained optimum's first input is the finite-horizon LQR law -K x0
    when the predecessor holds its speed."""
    follower = DmpcFollower(solver_faults=ALWAYS_FAIL)
    e, dv, a = x0
    command = follower.step(Observation(D_S + e, 20.0 - dv, a, 20.0))
    assert command.status == STATUS_FALLBACK
    expected = float(np.clip(-lqr_gain(TAU) @ np.array(x0), -3.0, 3.0))
    assert command.u_mps2 == pytest.approx(expected, abs=1e-9)


def test_fallback_equals_the_solved_qp_when_no_constraint_is_active():
    """The law is the DMPC's own cost without constraints: where none is active, the QP's
    solution (OSQP, to its tolerance) and the law agree, predecessor feedforward included."""
    preview = braking(20.0, 0.5, 2.0)(TS * np.arange(N + 1.0))
    obs = follower_observation(D_S + 0.4, 19.8, 0.1, preview)
    solved = DmpcFollower().step(obs)
    fallback = DmpcFollower(solver_faults=ALWAYS_FAIL).step(obs)
    assert (solved.status, fallback.status) == (STATUS_OK, STATUS_FALLBACK)
    np.testing.assert_allclose(fallback.plan.u_mps2, solved.plan.u_mps2, atol=1e-3)


def test_fallback_inputs_stay_inside_the_acceleration_bounds():
    follower = DmpcFollower(solver_faults=ALWAYS_FAIL)
    command = follower.step(Observation(D_S - 3.0, 25.0, 0.0, 20.0))  # closing at 5 m/s
    assert command.u_mps2 == pytest.approx(-3.0)
    assert command.plan.u_mps2.min() >= -3.0 and command.plan.u_mps2.max() <= 3.0
    assert command.plan.accel_mps2.min() >= -3.0 - 1e-9


# --- closed loops on the fallback alone -------------------------------------------------------


def test_follower_on_the_fallback_converges_to_d_s_behind_a_constant_speed_predecessor():
    follower = DmpcFollower(solver_faults=ALWAYS_FAIL)
    gaps, v, commands = closed_loop(
        follower, constant(20.0), follower_observation, gap0=8.0, v0=17.0, steps=60
    )
    assert all(c.status == STATUS_FALLBACK for c in commands)
    assert gaps.min() > 4.5, gaps.min()  # never closer than 0.5 m short of d_s
    assert gaps[-1] == pytest.approx(D_S, abs=1e-3)
    assert v == pytest.approx(20.0, abs=1e-3)


@pytest.mark.parametrize("gap0", [D_S, 8.0])
def test_follower_on_the_fallback_keeps_its_gap_behind_a_braking_predecessor(gap0):
    """The review's case: 5 m behind a predecessor that brakes at the trucks' limit to a stop,
    with every solve failing. The spacing error stays within d_m = 3 m."""
    follower = DmpcFollower(solver_faults=ALWAYS_FAIL)
    gaps, v, _ = closed_loop(
        follower, braking(20.0, 3.0, 5.0), follower_observation, gap0, v0=20.0, steps=30
    )
    assert gaps.min() > D_S - 3.0, gaps.min()
    assert v == 0.0


@pytest.mark.parametrize("gap0", [5.0, 25.0, 45.0])
def test_leader_on_the_fallback_keeps_a_safe_gap_behind_a_braking_hdv(gap0):
    leader = EcoNmpcLeader(solver_faults=ALWAYS_FAIL)
    gaps, v, commands = closed_loop(
        leader, braking(20.0, 3.0, 5.0), leader_observation, gap0, v0=20.0, steps=40
    )
    assert all(c.fallback_reason == FALLBACK_INJECTED for c in commands)
    assert gaps.min() >= EcoNmpcParams().gap_min_m - 0.01, gaps.min()
    assert v == 0.0


def test_leader_on_the_fallback_steers_to_mid_range_behind_a_constant_speed_hdv():
    leader = EcoNmpcLeader(solver_faults=ALWAYS_FAIL)
    gaps, v, _ = closed_loop(leader, constant(20.0), leader_observation, 5.0, 20.0, steps=60)
    assert gaps.min() >= 5.0 - 0.01
    assert gaps[-1] == pytest.approx(25.0, abs=1e-2)


def test_leader_on_the_fallback_keeps_the_middle_of_the_time_gap_band_behind_an_unconnected_car():
    leader = EcoNmpcLeader(solver_faults=ALWAYS_FAIL)

    def unconnected(gap, v, a, preview):
        return Observation(gap, v, a, float(preview[0]), connected=False)

    gaps, v, _ = closed_loop(leader, constant(15.0), unconnected, 30.0, 15.0, steps=80)
    # standstill gap + half of eq. 14's band width + time gap x speed
    assert gaps[-1] == pytest.approx(5.0 + 20.0 + 1.5 * 15.0, abs=1e-2)
    assert gaps.min() > 30.0 - 1e-6


# --- warm starts -----------------------------------------------------------------------------


OBS_SOLVED = Observation(D_S + 0.5, 19.5, 0.2, 20.0)
OBS_FAILED = Observation(D_S - 1.0, 21.0, -0.5, 20.0)
OBS_NEXT = Observation(D_S + 0.2, 20.3, 0.4, 20.0)


def test_the_dmpc_does_not_warm_start_from_a_fallback():
    """After a failure the next solve starts cold: it is the solve of a fresh follower."""
    seed = seed_with_pattern(0.5, [False, True, False], stream=(1, 0))
    follower = DmpcFollower(solver_faults=SolverFaultParams(0.5, seed), fault_stream=(1, 0))
    first, failed, after = (follower.step(o) for o in (OBS_SOLVED, OBS_FAILED, OBS_NEXT))
    assert [c.status for c in (first, failed, after)] == [STATUS_OK, STATUS_FALLBACK, STATUS_OK]
    fresh = DmpcFollower().step(OBS_NEXT)
    assert (after.iterations, after.u_mps2) == (fresh.iterations, fresh.u_mps2)
    # Without the failure, the same solve is warm-started (and takes other iterations).
    warm = DmpcFollower()
    warm.step(OBS_SOLVED)
    warm.step(OBS_FAILED)
    assert warm.step(OBS_NEXT).iterations != fresh.iterations


def test_the_eco_nmpc_does_not_warm_start_from_a_fallback():
    preview = np.full(N + 1, 20.0)
    observations = [leader_observation(g, 20.0, 0.0, preview) for g in (10.0, 6.0, 12.0)]
    seed = seed_with_pattern(0.5, [False, True, False])
    leader = EcoNmpcLeader(solver_faults=SolverFaultParams(0.5, seed))
    commands = [leader.step(o) for o in observations]
    assert [c.status for c in commands] == [STATUS_OK, STATUS_FALLBACK, STATUS_OK]
    fresh = EcoNmpcLeader().step(observations[-1])
    assert (commands[-1].iterations, commands[-1].u_mps2) == (fresh.iterations, fresh.u_mps2)


# --- counts and reasons ----------------------------------------------------------------------


def injected_pattern(params: SolverFaultParams, stream, steps: int) -> list[bool]:
    injector = FaultInjector(params, stream)
    return [injector.inject() for _ in range(steps)]


def expected_runs(pattern: list[bool]) -> list[int]:
    runs, count = [], 0
    for failed in pattern:
        count = count + 1 if failed else 0
        runs.append(count)
    return runs


@pytest.mark.parametrize("make", [DmpcFollower, EcoNmpcLeader], ids=["dmpc", "eco"])
def test_commands_count_consecutive_failures_and_give_their_reason(make):
    params = SolverFaultParams(failure_rate=0.6, seed=3)
    pattern = injected_pattern(params, (0, 0), 12)
    assert max(expected_runs(pattern)) >= 2 and not all(pattern)  # a sequence worth checking
    controller = make(solver_faults=params)
    preview = np.full(N + 1, 20.0)
    commands: list[Command] = [
        controller.step(leader_observation(D_S + 1.0, 20.0, 0.0, preview)) for _ in pattern
    ]
    assert [c.consecutive_failures for c in commands] == expected_runs(pattern)
    assert [c.fallback_reason for c in commands] == [
        FALLBACK_INJECTED if failed else "" for failed in pattern
    ]
    assert [c.status == STATUS_FALLBACK for c in commands] == pattern
    controller.reset()  # a new trip: the same failures again, counted from zero
    again = [controller.step(leader_observation(D_S + 1.0, 20.0, 0.0, preview)) for _ in pattern]
    assert [c.consecutive_failures for c in again] == expected_runs(pattern)


def test_a_solver_failure_carries_the_solvers_status():
    follower = DmpcFollower(DmpcParams(qp_solver="osqp"), osqp_settings={"max_iter": 1})
    first = follower.step(Observation(D_S - 3.0, 25.0, 0.0, 20.0))
    second = follower.step(Observation(D_S - 3.0, 25.0, 0.0, 20.0))
    assert (first.status, first.fallback_reason) == (STATUS_FALLBACK, "maximum iterations reached")
    assert first.solved_by == SOLVED_BY_FALLBACK  # the solver's own failure, not an injected one
    assert (first.consecutive_failures, second.consecutive_failures) == (1, 2)

    # sqpmethod: sqp-daqp would hand the failed step to its IPOPT backup
    leader = EcoNmpcLeader(EcoNmpcParams(max_sqp_iterations=1, solver="sqpmethod"))
    command = leader.step(leader_observation(30.0, 10.0, 0.0, np.linspace(10.0, 25.0, N + 1)))
    assert (command.status, command.solved_by) == (STATUS_FALLBACK, SOLVED_BY_FALLBACK)
    assert command.fallback_reason == command.info["return_status"] != ""
    assert command.fallback_reason != FALLBACK_INJECTED


def test_solved_commands_have_no_reason_and_no_failures():
    command = DmpcFollower().step(OBS_SOLVED)
    assert command.solved_by == SOLVED_BY_PRIMARY
    assert (command.status, command.fallback_reason, command.consecutive_failures) == (
        STATUS_OK,
        "",
        0,
    )
