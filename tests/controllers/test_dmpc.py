"""Follower DMPC of eq. 15-18: Riccati terminal weight, LQR equivalence, bounds, softening."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import linprog

from controllers.dmpc import DmpcFollower, SpacingBound, terminal_weight
from controllers.dynamics import discretize_zoh, follower_model
from controllers.interface import STATUS_FALLBACK, STATUS_OK, STATUS_SOFTENED, Observation, Plan
from controllers.params import DMPC_QP_SOLVERS, DmpcParams, VehicleParams

OSQP = DmpcParams(qp_solver="osqp")

TAU, TS, N = 0.5, 1.0, 10
D_S = 5.0
V_PRED = 20.0
BOUND_TOL = 1e-5


def predecessor_plan(
    accel_mps2: float,
    spacing_error_m: np.ndarray | None = None,
    v0: float = V_PRED,
    horizon: int = N,
) -> Plan:
    """A predecessor that accelerates at a constant rate from v0 (and stops at zero)."""
    speeds = np.maximum(0.0, v0 + accel_mps2 * TS * np.arange(horizon + 1.0))
    return Plan(
        u_mps2=np.zeros(horizon),
        accel_mps2=np.r_[0.0, np.diff(speeds) / TS],
        speed_mps=speeds,
        gap_m=np.full(horizon + 1, D_S),
        spacing_error_m=spacing_error_m,
    )


def observation(x0, plan: Plan | None = None, predecessor_error: float = math.nan) -> Observation:
    """Observation whose error state x_i = [gap - d_s, v_{i-1} - v_i, a_i] is x0."""
    e, dv, a = x0
    return Observation(
        gap_m=D_S + e,
        speed_mps=V_PRED - dv,
        accel_mps2=a,
        predecessor_speed_mps=V_PRED,
        predecessor_plan=plan,
        predecessor_spacing_error_m=predecessor_error,
    )


class IndependentPrediction:
    """Condensed eq. 9 over the horizon, built from expm and explicit simulation."""

    def __init__(self, discrete_paper_model, horizon: int = N) -> None:
        self.Ad, self.Bd, self.Dd = discrete_paper_model("follower", TAU, TS)
        self.N = horizon

    def simulate(self, x0, u, w) -> np.ndarray:
        x, out = np.asarray(x0, float), []
        for k in range(self.N):
            x = self.Ad @ x + self.Bd[:, 0] * u[k] + self.Dd[:, 0] * w[k]
            out.append(x)
        return np.array(out)  # (N, 3), states at s = 1..N

    def affine(self, x0, w):
        free = self.simulate(x0, np.zeros(self.N), w)
        gain = np.stack(
            [
                self.simulate(np.zeros(3), np.eye(self.N)[j], np.zeros(self.N))
                for j in range(self.N)
            ],
            axis=-1,
        )  # (N, 3, N)
        return free, gain

    def hard_margin(self, x0, w, error_min: float, error_max: float) -> float:
        """Largest t such that the hard eq. 17 holds with the spacing bounds tightened by t.

        t >= 0 means the hard problem (no slack) is feasible; -t is then the smallest possible
        worst-case violation of the spacing bounds. u and a bounds are never relaxed.
        """
        free, gain = self.affine(x0, w)
        ge, ga = gain[:, 0, :], gain[:, 2, :]
        zero, one = np.zeros((self.N, 1)), np.ones((self.N, 1))
        rows = [np.hstack([ga, zero]), np.hstack([-ga, zero]), np.hstack([-ge, one])]
        rhs = [3.0 - free[:, 2], 3.0 + free[:, 2], free[:, 0] - error_min]
        if math.isfinite(error_max):
            rows.append(np.hstack([ge, one]))
            rhs.append(error_max - free[:, 0])
        res = linprog(
            np.r_[np.zeros(self.N), -1.0],
            A_ub=np.vstack(rows),
            b_ub=np.concatenate(rhs),
            bounds=[(-4.0, 4.0)] * self.N + [(None, 10.0)],
            method="highs",
        )
        assert res.status == 0, res.message
        return -res.fun


# --- eq. 16 ----------------------------------------------------------------------------------


def dare_residual(P, Ad, Bd, Q, W) -> float:
    """Relative residual of P = Q + A'PA - A'PB (W + B'PB)^-1 B'PA (eq. 16, R = W)."""
    gain_term = Ad.T @ P @ Bd @ np.linalg.solve(W + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
    return float(np.linalg.norm(Q + Ad.T @ P @ Ad - gain_term - P) / np.linalg.norm(P))


def test_terminal_weight_solves_the_dare(discrete_paper_model):
    Ad, Bd, _ = discrete_paper_model("follower", TAU, TS)
    Q, W = np.eye(3), 2.0
    P = terminal_weight(discretize_zoh(follower_model(TAU), TS), Q, W)
    # The standard DARE with R = W (eq. 16 with its printed Q_P in the inverse corrected to W).
    assert dare_residual(P, Ad, Bd, Q, W) < 1e-8
    np.testing.assert_allclose(P, P.T, atol=1e-10)
    assert np.linalg.eigvalsh(P).min() > 0


def test_follower_uses_the_dare_weight(discrete_paper_model):
    """The default follower's Q_P is the DARE solution of the paper's follower model (eq. 8
    discretised by expm, tau = 0.5 s, Ts = 1 s) with Q = I and W = 2, the defaults typed in."""
    Ad, Bd, _ = discrete_paper_model("follower", 0.5, 1.0)
    P = DmpcFollower().terminal_Q
    assert dare_residual(P, Ad, Bd, np.eye(3), 2.0) < 1e-8
    # The residual would also vanish for the DARE's other, non-stabilising solutions.
    closed_loop = Ad - Bd @ np.linalg.solve(2.0 + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
    assert np.abs(np.linalg.eigvals(closed_loop)).max() < 1.0
    assert np.linalg.eigvalsh(0.5 * (P + P.T)).min() > 0


# --- unconstrained: the DMPC is a finite-horizon LQR -------------------------------------------


def finite_horizon_lqr_gain(Ad, Bd, Q, W, QP, horizon):
    """First-stage gain of min sum_{s=1..N} x_s' Q x_s + W u_{s-1}^2 + x_N' QP x_N."""
    S = Q + QP
    for _ in range(horizon):
        K = np.linalg.solve(W + Bd.T @ S @ Bd, Bd.T @ S @ Ad)
        S = Q + Ad.T @ S @ Ad - Ad.T @ S @ Bd @ K  # S_{s} from S_{s+1}
    return K


@pytest.mark.parametrize(
    ("weights", "input_weight", "horizon", "x0"),
    [
        ((1.0, 1.0, 1.0), 2.0, 10, (0.1, 0.05, 0.0)),
        ((1.0, 1.0, 1.0), 2.0, 10, (-0.2, 0.1, 0.05)),
        ((2.0, 0.5, 1.0), 3.0, 5, (0.1, -0.05, 0.02)),
    ],
)
def test_inactive_constraints_give_the_lqr_input(
    weights, input_weight, horizon, x0, discrete_paper_model
):
    params = DmpcParams(state_weights=weights, input_weight=input_weight, horizon_steps=horizon)
    follower = DmpcFollower(params, VehicleParams(tau_s=TAU))
    Ad, Bd, _ = discrete_paper_model("follower", TAU, TS)
    Q = np.diag(weights)
    QP = scipy.linalg.solve_discrete_are(Ad, Bd, Q, np.array([[input_weight]]))
    K = finite_horizon_lqr_gain(Ad, Bd, Q, input_weight, QP, horizon)
    expected = -(K @ np.asarray(x0))[0]
    # Predecessor at constant speed: no disturbance.
    command = follower.step(observation(x0))
    assert command.status == STATUS_OK
    assert command.constraint_violation_m <= 1e-6
    assert command.u_mps2 == pytest.approx(expected, abs=1e-4)
    assert abs(expected) > 1e-2  # the check is not trivially 0 == 0


def test_equilibrium_needs_no_input():
    command = DmpcFollower().step(observation((0.0, 0.0, 0.0)))
    assert command.status == STATUS_OK
    assert command.u_mps2 == pytest.approx(0.0, abs=1e-6)
    np.testing.assert_allclose(command.plan.spacing_error_m, 0.0, atol=1e-6)


# --- the plan --------------------------------------------------------------------------------


def test_plan_is_consistent_with_the_model(discrete_paper_model):
    pred = IndependentPrediction(discrete_paper_model)
    plan_in = predecessor_plan(-1.0)
    x0 = np.array([1.0, -0.5, 0.3])
    command = DmpcFollower().step(observation(x0, plan_in))
    plan = command.plan
    w = np.diff(plan_in.speed_mps) / TS  # interval-mean accelerations of the predecessor
    states = pred.simulate(x0, plan.u_mps2, w)
    np.testing.assert_allclose(plan.spacing_error_m, np.r_[x0[0], states[:, 0]], atol=1e-9)
    np.testing.assert_allclose(plan.accel_mps2, np.r_[x0[2], states[:, 2]], atol=1e-9)
    np.testing.assert_allclose(plan.gap_m, plan.spacing_error_m + D_S, atol=1e-12)
    np.testing.assert_allclose(
        plan.speed_mps, plan_in.speed_mps - np.r_[x0[1], states[:, 1]], atol=1e-9
    )
    assert plan.u_mps2[0] == command.u_mps2
    assert plan.u_mps2.shape == (N,)
    assert plan.speed_mps.shape == plan.accel_mps2.shape == plan.gap_m.shape == (N + 1,)


def test_short_predecessor_plan_is_refused():
    with pytest.raises(ValueError, match="the horizon needs 11"):
        DmpcFollower().step(observation((0.0, 0.0, 0.0), predecessor_plan(0.0, horizon=5)))


# --- bounds of eq. 17 on random states -------------------------------------------------------


def describe(kind, x0, accel_pred, peak, margin, command) -> str:
    plan = command.plan
    return (
        f"{kind}: x0={np.round(x0, 4).tolist()} a_pred={accel_pred:.4f} peak={peak:.4f} "
        f"margin={margin:.4g} status={command.status} iters={command.iterations} "
        f"violation={command.constraint_violation_m:.4g} "
        f"u=[{plan.u_mps2.min():.6f}, {plan.u_mps2.max():.6f}] "
        f"a=[{plan.accel_mps2[1:].min():.6f}, {plan.accel_mps2[1:].max():.6f}]"
    )


def random_states(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        x0 = np.array([rng.uniform(-3.0, 6.0), rng.uniform(-6.0, 3.0), rng.uniform(-3.0, 3.0)])
        yield x0, rng.uniform(-3.0, 1.0), rng.uniform(0.0, 3.0)


RANDOM_SEED, RANDOM_COUNT = 777, 60
BOUNDS = [SpacingBound.FIRST_FOLLOWER, SpacingBound.STRING]

# Random states on which ADMM is slow; pinned by a regression test below and left out of the
# sweeps.
KNOWN_DEFECT_STATES = {
    # About 4500 OSQP iterations; at max_iter 4000 "solved inaccurate" broke a >= -3 by 1.7e-5.
    (SpacingBound.STRING, (-1.0215, -1.5918, -1.0612), -2.5871, 2.4797),
}


def is_known_defect(bound, x0, accel_pred, peak) -> bool:
    return any(
        b is bound
        and np.allclose(x0, x, atol=1e-4)
        and abs(accel_pred - ap) < 1e-4
        and abs(peak - pk) < 1e-4
        for b, x, ap, pk in KNOWN_DEFECT_STATES
    )


@pytest.fixture(scope="module")
def fresh_solutions():
    """Each random state solved by a newly built follower: {bound: [(x0, a_pred, peak, plan,
    command)]}. Spacing error in [-3, 6] m, speed error in [-6, 3] m/s, a in [-3, 3] m/s^2, the
    predecessor at 20 m/s accelerating at [-3, 1] m/s^2, its error peak in [0, 3] m."""
    out = {}
    for bound in BOUNDS:
        rows = []
        for x0, accel_pred, peak in random_states(RANDOM_SEED, RANDOM_COUNT):
            if is_known_defect(bound, x0, accel_pred, peak):
                continue
            plan_in = predecessor_plan(accel_pred)
            command = DmpcFollower(spacing_bound=bound).step(observation(x0, plan_in, peak))
            rows.append((x0, accel_pred, peak, plan_in, command))
        out[bound] = rows
    return out


@pytest.mark.parametrize("bound", BOUNDS)
def test_predicted_inputs_and_accelerations_respect_their_bounds(bound, fresh_solutions):
    failures = []
    for x0, accel_pred, peak, _, command in fresh_solutions[bound]:
        u, a = command.plan.u_mps2, command.plan.accel_mps2[1:]
        if (
            u.min() < -4 - BOUND_TOL
            or u.max() > 4 + BOUND_TOL
            or a.min() < -3 - BOUND_TOL
            or a.max() > 3 + BOUND_TOL
        ):
            failures.append(describe("bounds", x0, accel_pred, peak, math.nan, command))
    assert not failures, "\n".join(failures)


def classify(bound, rows, discrete_paper_model):
    """Hard-problem margin of each row (>= 0: feasible without slack), from the LP."""
    pred = IndependentPrediction(discrete_paper_model)
    margins = []
    for x0, _, peak, plan_in, command in rows:
        error_min, error_max = command.info["spacing_error_bounds_m"]
        half_width = max(peak, DmpcParams().string_bound_floor_m)
        expected = (
            (-3.0, math.inf) if bound is SpacingBound.FIRST_FOLLOWER else (-half_width, half_width)
        )
        assert (error_min, error_max) == pytest.approx(expected, abs=1e-12)
        margins.append(pred.hard_margin(x0, np.diff(plan_in.speed_mps) / TS, error_min, error_max))
    return margins


@pytest.mark.parametrize("bound", BOUNDS)
def test_spacing_slack_is_zero_whenever_the_hard_problem_is_feasible(
    bound, fresh_solutions, discrete_paper_model
):
    rows = fresh_solutions[bound]
    margins = classify(bound, rows, discrete_paper_model)
    failures = [
        describe("feasible", x0, a_pred, peak, margin, command)
        for (x0, a_pred, peak, _, command), margin in zip(rows, margins, strict=True)
        if margin >= 0.0 and (command.status != STATUS_OK or command.constraint_violation_m > 1e-4)
    ]
    assert not failures, "\n".join(failures)
    feasible = sum(m >= 0.0 for m in margins)
    assert feasible >= 10 and len(margins) - feasible >= 10, feasible  # both cases exercised


@pytest.mark.parametrize("bound", BOUNDS)
def test_infeasible_states_are_softened_minimally(bound, fresh_solutions, discrete_paper_model):
    rows = fresh_solutions[bound]
    margins = classify(bound, rows, discrete_paper_model)
    failures = []
    for (x0, a_pred, peak, _, command), margin in zip(rows, margins, strict=True):
        if margin >= 0.0:
            continue
        # The softened QP is always feasible, so it must be solved, not fall back; and no plan
        # within the u and a bounds violates the spacing bounds by less than the LP's -margin.
        if (command.status != STATUS_SOFTENED and -margin > 2e-3) or (
            command.constraint_violation_m < -margin - 1e-4
        ):
            failures.append(describe("infeasible", x0, a_pred, peak, margin, command))
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("bound", BOUNDS)
def test_daqp_and_osqp_give_the_same_steps(bound):
    """Two solvers of the same strictly convex QP: DAQP's exact solution and OSQP's polished
    one agree to round-off, including where the slack is active."""
    daqp_follower = DmpcFollower(spacing_bound=bound)
    osqp_follower = DmpcFollower(OSQP, spacing_bound=bound)
    softened = 0
    for x0, accel_pred, peak in random_states(seed=5, count=40):
        obs = observation(x0, predecessor_plan(accel_pred), peak)
        a, b = daqp_follower.step(obs), osqp_follower.step(obs)
        assert a.status == b.status != STATUS_FALLBACK
        softened += a.status == STATUS_SOFTENED
        np.testing.assert_allclose(a.plan.u_mps2, b.plan.u_mps2, atol=1e-8)
        np.testing.assert_allclose(a.plan.gap_m, b.plan.gap_m, atol=1e-8)
    assert softened > 0  # the comparison covers the penalised slack too


def test_osqp_options_need_osqp():
    with pytest.raises(ValueError, match="qp_solver='osqp'"):
        DmpcFollower(osqp_settings={"max_iter": 1})
    with pytest.raises(ValueError, match="qp_solver must be one of daqp, osqp"):
        DmpcParams(qp_solver="qpoases")
    assert DMPC_QP_SOLVERS[0] == DmpcParams().qp_solver == "daqp"


def test_predicted_errors_respect_the_bounds_when_feasible(discrete_paper_model):
    # Predecessor faster by 0.3 m/s: unconstrained, the error would overshoot a +-0.5 m bound.
    pred = IndependentPrediction(discrete_paper_model)
    x0 = np.array([0.4, 0.3, 0.0])
    assert pred.hard_margin(x0, np.zeros(N), -0.5, 0.5) >= 0.0
    free = DmpcFollower().step(observation(x0))
    assert free.plan.spacing_error_m.max() > 0.5 + 1e-3  # the bound is active below
    follower = DmpcFollower(spacing_bound=SpacingBound.STRING)
    command = follower.step(observation(x0, predecessor_plan(0.0), predecessor_error=0.5))
    assert command.status == STATUS_OK
    assert command.plan.spacing_error_m[1:].max() <= 0.5 + 1e-4
    assert command.plan.spacing_error_m[1:].min() >= -0.5 - 1e-4


def test_infeasible_start_is_softened_and_reported(discrete_paper_model):
    # Eq. 18 at the start of a trip: the predecessor's peak is 0, the error is not.
    x0 = np.array([0.5, 0.0, 0.0])
    least = -IndependentPrediction(discrete_paper_model).hard_margin(x0, np.zeros(N), 0.0, 0.0)
    assert least > 0.1  # the hard problem is infeasible
    # Eq. 18 as printed: no floor, so the bound is (0, 0).
    params = DmpcParams(string_bound_floor_m=0.0)
    follower = DmpcFollower(params, spacing_bound=SpacingBound.STRING)
    command = follower.step(observation(x0, predecessor_plan(0.0), 0.0))
    assert command.info["spacing_error_bounds_m"] == (0.0, 0.0)
    assert command.status == STATUS_SOFTENED
    assert command.constraint_violation_m >= least - 1e-4
    assert command.constraint_violation_m <= 0.5 + 1e-4  # no worse than doing nothing


# --- eq. 18: the string bound ----------------------------------------------------------------


def test_string_bound_is_the_running_max_of_the_predecessor_error():
    # Eq. 18 as printed (no floor), so that the running maximum is seen from 0.
    follower = DmpcFollower(DmpcParams(string_bound_floor_m=0.0), spacing_bound=SpacingBound.STRING)

    def bounds(measured: float, predicted_next: float | None):
        errors = (
            None if predicted_next is None else np.r_[measured, predicted_next, np.zeros(N - 1)]
        )
        plan = predecessor_plan(0.0, errors)
        return follower.step(observation((0.0, 0.0, 0.0), plan, measured)).info[
            "spacing_error_bounds_m"
        ]

    assert bounds(0.5, 0.8) == pytest.approx((-0.8, 0.8))  # predicted k+1 counts
    assert bounds(-0.6, -0.2) == pytest.approx((-0.6, 0.6))  # |measured| so far; old forecast not
    assert bounds(0.3, -1.5) == pytest.approx((-1.5, 1.5))
    assert bounds(0.1, None) == pytest.approx((-0.6, 0.6))  # no plan: measured history only
    assert bounds(math.nan, 0.2) == pytest.approx((-0.6, 0.6))  # nan measurement is skipped
    follower.reset()
    assert bounds(0.2, 0.1) == pytest.approx((-0.2, 0.2))  # a new trip forgets the peak


def test_string_bound_direct_call_matches_the_running_max():
    follower = DmpcFollower(DmpcParams(string_bound_floor_m=0.0), spacing_bound=SpacingBound.STRING)
    rng = np.random.default_rng(5)
    measured = rng.normal(scale=1.0, size=25)
    predicted = rng.normal(scale=1.0, size=25)
    for k in range(25):
        plan = predecessor_plan(0.0, np.r_[measured[k], predicted[k], np.zeros(N - 1)])
        low, high = follower.spacing_error_bounds(observation((0, 0, 0), plan, measured[k]))
        expected = max(np.abs(measured[: k + 1]).max(), abs(predicted[k]))
        assert (low, high) == pytest.approx((-expected, expected), abs=1e-15)


def test_first_follower_bound_ignores_the_predecessor_error():
    follower = DmpcFollower(spacing_bound=SpacingBound.FIRST_FOLLOWER)
    plan = predecessor_plan(0.0, np.full(N + 1, 2.0))
    assert follower.spacing_error_bounds(observation((0, 0, 0), plan, 1.7)) == (-3.0, math.inf)
    custom = DmpcFollower(
        DmpcParams(first_follower_error_min_m=2.0, first_follower_error_max_m=4.0)
    )
    assert custom.spacing_error_bounds(observation((0, 0, 0))) == (-2.0, 4.0)


@pytest.mark.parametrize(
    ("x0", "accel_pred", "least_margin"),
    [((-2.89, -0.07, 2.13), 0.36, 0.4), ((-0.7504630, -3.0323560, 0.1267872), 0.1490318, 0.009)],
)
def test_feasible_states_that_once_fell_back_are_solved(
    x0, accel_pred, least_margin, discrete_paper_model
):
    # Regression: with spacing_violation_penalty = 1e4, OSQP hit max_iter on these feasible
    # states and the follower fell back; they must be solved with zero slack.
    plan_in = predecessor_plan(accel_pred)
    margin = IndependentPrediction(discrete_paper_model).hard_margin(
        np.array(x0), np.diff(plan_in.speed_mps) / TS, -3.0, math.inf
    )
    assert margin > least_margin
    command = DmpcFollower().step(observation(x0, plan_in))
    assert command.status == STATUS_OK, (command.status, command.iterations)
    assert command.constraint_violation_m <= 1e-4


# --- former defects, kept as regression tests ---


@pytest.mark.parametrize("solver", DMPC_QP_SOLVERS)
@pytest.mark.parametrize(
    ("bound", "x0", "accel_pred", "peak"), sorted(KNOWN_DEFECT_STATES, key=str)
)
def test_slow_admm_states_are_solved_accurately(bound, x0, accel_pred, peak, solver):
    """ADMM needs about 4500 iterations here; "solved inaccurate" used to be accepted."""
    command = DmpcFollower(DmpcParams(qp_solver=solver), spacing_bound=bound).step(
        observation(x0, predecessor_plan(accel_pred), peak)
    )
    a = command.plan.accel_mps2[1:]
    assert command.status != STATUS_FALLBACK, describe(
        "slow", x0, accel_pred, peak, math.nan, command
    )
    assert a.min() >= -3 - BOUND_TOL and a.max() <= 3 + BOUND_TOL, a


def test_fallback_plan_respects_the_acceleration_bounds():
    # OSQP's max_iter = 1 forces the fallback; LQR wants a hard brake (closing at 5 m/s, 3 m
    # short).
    follower = DmpcFollower(OSQP, osqp_settings={"max_iter": 1})
    command = follower.step(observation((-3.0, -5.0, 0.0)))
    assert command.status == STATUS_FALLBACK
    assert command.plan.accel_mps2.min() >= -3.0 - BOUND_TOL, command.plan.accel_mps2


def test_reset_forgets_the_solver_warm_start():
    fresh = DmpcFollower().step(observation((0.1, 0.05, 0.0)))
    follower = DmpcFollower()
    follower.step(observation((3.0, -2.0, 1.0), predecessor_plan(-1.0)))
    follower.reset()
    again = follower.step(observation((0.1, 0.05, 0.0)))
    assert (again.iterations, again.u_mps2) == (fresh.iterations, fresh.u_mps2)


@pytest.mark.parametrize("bound", BOUNDS)
def test_reset_follower_solves_like_a_fresh_one(bound, fresh_solutions):
    follower = DmpcFollower(spacing_bound=bound)
    differences = []
    for x0, accel_pred, peak, plan_in, fresh in fresh_solutions[bound]:
        follower.reset()
        again = follower.step(observation(x0, plan_in, peak))
        if again.status != fresh.status or abs(again.u_mps2 - fresh.u_mps2) > 1e-4:
            differences.append(
                describe("reset", x0, accel_pred, peak, math.nan, again)
                + f" | fresh: status={fresh.status} u0={fresh.u_mps2:.6f}"
            )
    assert not differences, "\n".join(differences)


@pytest.mark.parametrize("bound", BOUNDS)
def test_direct_osqp_kernel_matches_the_public_wrapper(bound):
    """The fast path (compiled solver called directly) gives the reference solutions exactly:
    same iterates, so the tolerance is 1e-12."""
    fast = DmpcFollower(OSQP, spacing_bound=bound)
    reference = DmpcFollower(OSQP, spacing_bound=bound, use_osqp_wrapper=True)
    for x0, accel_pred, peak in random_states(seed=99, count=40):
        obs = observation(x0, predecessor_plan(accel_pred), peak)
        a, b = fast.step(obs), reference.step(obs)
        assert a.status == b.status
        np.testing.assert_allclose(a.plan.u_mps2, b.plan.u_mps2, atol=1e-12)


def test_string_bound_floor_applies_while_the_predecessor_peak_is_smaller():
    floor = DmpcParams().string_bound_floor_m
    follower = DmpcFollower(spacing_bound=SpacingBound.STRING)
    command = follower.step(observation((0.0, 0.0, 0.0), predecessor_plan(0.0), 0.05))
    assert command.info["spacing_error_bounds_m"] == (-floor, floor)
    command = follower.step(observation((0.0, 0.0, 0.0), predecessor_plan(0.0), 2 * floor))
    assert command.info["spacing_error_bounds_m"] == (-2 * floor, 2 * floor)


def test_without_hdv_preview_the_leader_assumes_the_hdv_holds_its_speed():
    accelerating = Observation(
        gap_m=D_S,
        speed_mps=V_PRED,
        accel_mps2=0.0,
        predecessor_speed_mps=V_PRED,
        preview_speed_mps=V_PRED + 1.0 * TS * np.arange(N + 1.0),
    )
    steady = Observation(gap_m=D_S, speed_mps=V_PRED, accel_mps2=0.0, predecessor_speed_mps=V_PRED)
    with_preview = DmpcFollower().step(accelerating)
    blind = DmpcFollower(DmpcParams(use_hdv_preview=False)).step(accelerating)
    assert with_preview.u_mps2 > 0.1  # it anticipates the HDV's acceleration
    assert blind.u_mps2 == pytest.approx(DmpcFollower().step(steady).u_mps2, abs=1e-9)


# --- time-headway policy and the engine's power limit -----------------------------------------


def test_time_headway_equilibrium_is_d_s_plus_h_v():
    h = 1.5
    follower = DmpcFollower(DmpcParams(time_headway_s=h))
    obs = Observation(
        gap_m=D_S + h * V_PRED, speed_mps=V_PRED, accel_mps2=0.0, predecessor_speed_mps=V_PRED
    )
    command = follower.step(obs)
    assert command.status == STATUS_OK
    assert command.u_mps2 == pytest.approx(0.0, abs=1e-6)
    np.testing.assert_allclose(command.plan.gap_m, D_S + h * V_PRED, atol=1e-6)
    # Closer than the policy's gap: it brakes.
    closer = follower.step(
        Observation(gap_m=D_S + 5.0, speed_mps=V_PRED, accel_mps2=0.0, predecessor_speed_mps=V_PRED)
    )
    assert closer.u_mps2 < -0.1


def test_engine_power_bounds_the_planned_acceleration_on_a_climb():
    from controllers.fuel import accel_at_power_mps2
    from controllers.road import RoadProfile

    climb = RoadProfile(
        np.array([0.0, 5000.0]), np.array([0.0, 250.0]), np.array([0.0]), np.array([40.0])
    )
    vehicle = VehicleParams(max_power_kw=343.0)
    follower = DmpcFollower(vehicle=vehicle, road=climb)
    # The predecessor pulls away at 1 m/s^2: unconstrained, the follower would accelerate.
    plan_in = predecessor_plan(1.0, v0=22.0)
    obs = Observation(
        gap_m=D_S + 3.0,
        speed_mps=22.0,
        accel_mps2=0.0,
        predecessor_speed_mps=22.0,
        predecessor_plan=plan_in,
        route_position_m=100.0,
    )
    command = follower.step(obs)
    assert command.status in (STATUS_OK, STATUS_SOFTENED)
    bound = follower.engine_accel_bounds(obs)
    assert bound is not None and bound.max() < 0.4  # 5 % at 22 m/s leaves little
    assert np.all(command.plan.accel_mps2[1:] <= bound + 1e-4)
    flat = DmpcFollower(vehicle=vehicle).step(obs)
    assert flat.plan.accel_mps2[1:].max() > bound.max() + 0.1  # the climb is what binds
    expected = accel_at_power_mps2(343.0, 22.0, 0.57, 0.05)
    assert DmpcFollower(vehicle=vehicle, road=climb).engine_accel_bounds(obs)[0] == (
        pytest.approx(expected)
    )


def test_without_a_power_limit_there_is_no_engine_bound():
    assert DmpcFollower().engine_accel_bounds(observation((0.0, 0.0, 0.0))) is None
