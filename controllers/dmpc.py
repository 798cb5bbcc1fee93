"""Follower DMPC of eq. 15-18, a condensed QP solved by DAQP (or OSQP).

The QP's Hessian and constraint matrix do not depend on the state, so they are built and
factored once; each step only updates the linear cost and the bounds, and warm-starts.
"""

from __future__ import annotations

import math
import time
from enum import Enum

import numpy as np
import osqp
import scipy.linalg
import scipy.sparse as sp

from controllers.daqp_kernel import DaqpKernel
from controllers.dynamics import LinearModel, discretize_zoh, follower_model, prediction_matrices
from controllers.fuel import accel_at_power_mps2
from controllers.interface import (
    FALLBACK_INJECTED,
    SOFT_VIOLATION_TOL_M,
    SOLVED_BY_FALLBACK,
    SOLVED_BY_PRIMARY,
    STATUS_FALLBACK,
    STATUS_OK,
    STATUS_SOFTENED,
    Command,
    Observation,
    Plan,
)
from controllers.params import (
    ActuationLimits,
    DmpcParams,
    FuelParams,
    SolverFaultParams,
    VehicleParams,
)
from controllers.road import RoadProfile, positions_ahead_m
from controllers.safety import SafeGap
from controllers.solver_faults import FailureCounter, FaultInjector

SAFE_GAP_TOL_M = 0.05
"""A plan may fall short of the safe gap at its own speeds by this much before the step solves
again with the safe-gap rows' tangent at those speeds [m]."""
SAFE_GAP_PASSES = 3
"""Most QP solves of one step when the safe-gap rows are linearised again [-]."""

SLACK_QUADRATIC_WEIGHT = 1000.0
"""Quadratic weight on the spacing slack, beside the exact L1 penalty: it does not change the
solution while the hard problem is feasible (the slack is then zero) and it makes ADMM converge in
far fewer iterations when the slack is active."""


DEFAULT_RHO = 0.1
"""OSQP's default initial ADMM step size."""


class QpKernel:
    """OSQP reduced to what a step needs: update the vectors, warm-start, solve.

    The compiled solver behind ``osqp.OSQP`` is called directly when it is there: the public
    wrapper rebuilds an info namespace and clips the bounds on every call, which costs as much
    as solving this QP. ``use_wrapper=True`` forces the public API (the reference path).
    """

    def __init__(
        self,
        P: sp.csc_matrix,
        q: np.ndarray,
        A: sp.csc_matrix,
        lower: np.ndarray,
        upper: np.ndarray,
        settings: dict,
        use_wrapper: bool = False,
    ) -> None:
        self.infinity = float(osqp.constant("OSQP_INFTY"))
        self._public = osqp.OSQP()
        # OSQP scales the cost from P and q at setup: q must carry its constant part (the
        # slack penalty) here, or the scaling is off and ADMM stalls on near-equality bounds.
        self._public.setup(P=P, q=q, A=A, l=self.clip(lower), u=self.clip(upper), **settings)
        self._raw = None if use_wrapper else getattr(self._public, "_solver", None)
        self._rho0 = float(settings.get("rho", DEFAULT_RHO))
        self._sizes = (P.shape[0], A.shape[0])
        self._A = A.toarray()
        # A's sparsity pattern is fixed at setup: rows that ``update_rows`` rewrites keep every
        # entry of theirs that may become nonzero (their whole lower-triangular part).
        self._pattern = A.tocsc()
        self._pattern_rows = self._pattern.indices
        self._pattern_cols = np.repeat(np.arange(A.shape[1]), np.diff(self._pattern.indptr))

    def update_rows(self, rows: np.ndarray, values: np.ndarray) -> None:
        """Replace rows ``rows`` of the constraint matrix with ``values`` (within its sparsity
        pattern)."""
        self._A[rows] = values
        self._public.update(Ax=self._A[self._pattern_rows, self._pattern_cols])

    def reset(self) -> None:
        """Forget the iterate, the multipliers and the adapted step size."""
        self._public.update_settings(rho=self._rho0)
        self._public.warm_start(x=np.zeros(self._sizes[0]), y=np.zeros(self._sizes[1]))

    def clip(self, bounds: np.ndarray) -> np.ndarray:
        return np.clip(bounds, -self.infinity, self.infinity)

    def solve(
        self, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, x_warm: np.ndarray | None
    ) -> tuple[np.ndarray, bool, int, str]:
        """Solution, whether it solved, iterations, OSQP's status text. ``lower``/``upper``
        must be clipped; ``x_warm=None`` starts from OSQP's current iterate."""
        if self._raw is not None:
            self._raw.update_data_vec(q=q, l=lower, u=upper)
            if x_warm is not None:
                self._raw.warm_start(x_warm, None)
            self._raw.solve()
            info = self._raw.info
            x = np.array(self._raw.solution.x)
        else:
            self._public.update(q=q, l=lower, u=upper)
            if x_warm is not None:
                self._public.warm_start(x=x_warm)
            result = self._public.solve(raise_error=False)
            x, info = result.x, result.info
        # "Solved inaccurate" is not accepted: its iterate may break the hard bounds.
        solved = info.status_val == osqp.SolverStatus.OSQP_SOLVED
        return x, solved, int(info.iter), str(info.status)


class SpacingBound(Enum):
    """Which spacing-error bound of eq. 18 applies."""

    FIRST_FOLLOWER = "first"
    """-d_m <= error <= first_follower_error_max_m (follower 1, and the DMPC-baseline leader)."""
    STRING = "string"
    """|error| <= running max of the predecessor's |error| (followers i > 1)."""


def terminal_weight(model: LinearModel, Q: np.ndarray, input_weight: float) -> np.ndarray:
    """Q_P of eq. 16: the DARE solution with input weight W.

    Eq. 16 prints (Q_P + B'^T Q_P B') inside the inverse; the Riccati equation it cites has
    (W + B'^T Q_P B'), which is what is solved here.
    """
    return scipy.linalg.solve_discrete_are(model.A, model.B, Q, np.array([[input_weight]]))


class GapKeepingLaw:
    """The DMPC's cost (eq. 15-16) without its constraints, minimised in closed form.

    Condensed over the horizon, the cost is U'HU/2 + (L z)'U + const in the inputs U, with
    z = [x0, v_pred(k..k+N)] the error state and the predecessor's predicted speeds (its
    acceleration is their interval mean). H and L are built once, and the unconstrained
    minimiser is linear in z: its first input is the finite-horizon LQR law u = -K x0 (K within
    1e-4 of the DARE's infinite-horizon gain) when the predecessor holds its speed, plus the
    optimal feedforward of the predecessor's predicted speeds otherwise.

    It is the DMPC's QP cost, and the fallback of the MPC controllers when a solve fails: closed
    loop on the measured x0, the inputs clipped into the acceleration bounds (a' = (u - a)/tau
    moves a monotonically toward a held u, so an input inside [a_min, a_max] keeps a inside).

    Parameters
    ----------
    model : discrete error model x+ = A x + B u + D w of eq. 9 (w the predecessor's acceleration)
    state_weights : diagonal of Q on (spacing error [m], speed error [m/s], acceleration [m/s^2])
    input_weight : W [(m/s^2)^-2]
    horizon_steps : N [steps]
    limits : actuation bounds [m/s^2]
    """

    def __init__(
        self,
        model: LinearModel,
        state_weights: tuple[float, float, float],
        input_weight: float,
        horizon_steps: int,
        limits: ActuationLimits,
    ) -> None:
        N = horizon_steps
        self.limits = limits
        self.Q = np.diag(state_weights)
        self.terminal_Q = terminal_weight(model, self.Q, input_weight)
        self.prediction = prediction_matrices(model, N)
        Gamma = self.prediction.Gamma
        stage_weights = [self.Q] * (N - 1) + [self.Q + self.terminal_Q]
        Qbar = scipy.linalg.block_diag(*stage_weights)
        self.hessian = 2.0 * (Gamma.T @ Qbar @ Gamma + input_weight * np.eye(N))
        """H [(m/s^2)^-2]."""
        # The states with U = 0 are affine in z; the disturbance is diff(speeds) / Ts.
        if model.sample_time_s is None:
            raise ValueError("the DMPC's prediction needs a discrete model (discretize_zoh)")
        differences = (np.eye(N + 1, k=1) - np.eye(N + 1))[:N] / model.sample_time_s
        self.free_map = np.hstack([self.prediction.Phi, self.prediction.Lambda @ differences])
        """Free response: the stacked states x_{k+1}..x_{k+N} with U = 0 are free_map @ z."""
        self.linear_map = 2.0 * Gamma.T @ Qbar @ self.free_map
        """L: the linear cost of U is linear_map @ z."""
        self._minimiser = -np.linalg.solve(self.hessian, self.linear_map)
        self.gain = -self._minimiser[0, :3]
        """K of the first input u_k = -K x_k + (feedforward), shape (3,)."""

    def inputs(
        self,
        state: np.ndarray,
        predecessor_speeds_mps: np.ndarray,
        accel_max_mps2: np.ndarray | None = None,
    ) -> np.ndarray:
        """Inputs u_k..u_{k+N-1} [m/s^2] clipped to [a_min, a_max] (and ``accel_max_mps2``).

        Parameters
        ----------
        state : error state x_k [m, m/s, m/s^2]
        predecessor_speeds_mps : the predecessor's predicted speeds at k..k+N [m/s]
        accel_max_mps2 : upper acceleration bounds per step (the engine), shape (N,) or None
        """
        u = self._minimiser @ np.concatenate([state, predecessor_speeds_mps])
        upper = self.limits.a_max_mps2
        if accel_max_mps2 is not None:
            upper = np.minimum(accel_max_mps2, upper)
        return np.minimum(np.maximum(u, self.limits.a_min_mps2), upper)


_LAWS: dict[tuple, GapKeepingLaw] = {}
"""Gap-keeping laws built so far, by everything they are built from (a fleet builds the same
law for every truck: its DARE and its condensed matrices once)."""


def gap_keeping_law(
    model: LinearModel,
    state_weights: tuple[float, float, float],
    input_weight: float,
    horizon_steps: int,
    limits: ActuationLimits,
) -> GapKeepingLaw:
    """``GapKeepingLaw(...)``, shared: the same arguments give the same object, whose arrays
    are read-only (a controller that builds on them copies)."""
    key = (
        model.A.tobytes(),
        model.B.tobytes(),
        model.D.tobytes(),
        model.sample_time_s,
        tuple(state_weights),
        input_weight,
        horizon_steps,
        limits,
    )
    law = _LAWS.get(key)
    if law is None:
        law = GapKeepingLaw(model, state_weights, input_weight, horizon_steps, limits)
        for value in vars(law).values():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
        _LAWS[key] = law
    return law


class DmpcFollower:
    """Local MPC of one truck keeping a constant gap to its predecessor (eq. 15-18).

    Parameters
    ----------
    params : controller design (Table II)
    vehicle : plant parameters (tau)
    spacing_bound : which bound of eq. 18 applies to this truck
    road : the route's grade, for the engine's power limit (None: a level road)
    fuel : the fuel model's resistance terms, for the power limit
    drag_coeff : the truck's drag coefficient at its desired gap, for the power limit [-]
    solver_faults : forced solver failures (None: none)
    fault_stream : (truck index in the platoon, controller of the truck): the stream of forced
        failures
    min_gap_m : smallest gap any spacing-error bound admits [m] (the safety layer's standstill
        gap): the lower bound is at least ``min_gap_m - d_s``, so that no bound lets the gap
        reach zero (d_s = 3 m with d_m = 3 m would)
    safe_gap_rows : the QP has a row per stage that keeps the safe gap of
        ``Observation.safe_gap`` (``controllers.safety``), softened with the spacing error's
        slack; a step without a safe gap leaves the rows inactive. The safe gap grows with the
        square of the truck's own speed: each row is its tangent at the previous plan's speeds,
        and a step whose plan moves the speeds so far that the true safe gap is missed by more
        than ``SAFE_GAP_TOL_M`` solves again at the new speeds (an SQP on that one term, at
        most ``SAFE_GAP_PASSES`` QPs). Its plans then also never reverse: speeds below zero are
        broadcast as a stand, as the plant stops
    """

    def __init__(
        self,
        params: DmpcParams | None = None,
        vehicle: VehicleParams | None = None,
        spacing_bound: SpacingBound = SpacingBound.FIRST_FOLLOWER,
        osqp_settings: dict | None = None,
        use_osqp_wrapper: bool = False,
        road: RoadProfile | None = None,
        fuel: FuelParams | None = None,
        drag_coeff: float | None = None,
        solver_faults: SolverFaultParams | None = None,
        fault_stream: tuple[int, ...] = (0, 0),
        min_gap_m: float = 0.0,
        safe_gap_rows: bool = False,
    ) -> None:
        self.params = params or DmpcParams()
        self.safe_gap_rows = safe_gap_rows
        if not 0.0 <= min_gap_m <= self.params.desired_gap_m:
            raise ValueError(
                f"min_gap_m ({min_gap_m:g} m) must be in [0, d_s = {self.params.desired_gap_m:g} m]"
            )
        self.min_gap_m = min_gap_m
        self.vehicle = vehicle or VehicleParams()
        self.spacing_bound = spacing_bound
        self.road = road
        self.fuel = fuel or FuelParams()
        self.drag_coeff = self.fuel.nominal_drag_coeff if drag_coeff is None else drag_coeff
        self.sample_time_s = self.params.sample_time_s
        p, N = self.params, self.params.horizon_steps
        self.model = discretize_zoh(
            follower_model(self.vehicle.tau_s, p.time_headway_s), p.sample_time_s
        )
        # The QP's cost, and the fallback law when a solve fails.
        self.law = gap_keeping_law(self.model, p.state_weights, p.input_weight, N, p.limits)
        self.Q = self.law.Q
        self.terminal_Q = self.law.terminal_Q
        self.prediction = self.law.prediction
        self._faults = FaultInjector(solver_faults, fault_stream)
        self._failures = FailureCounter()
        Gamma = self.prediction.Gamma
        hessian_u = self.law.hessian
        # Everything a step needs from (x0, predecessor speeds) is affine in them: one product
        # gives the linear cost, the acceleration and spacing-error offsets, and the free
        # response.
        free_map = self.law.free_map
        self._affine = np.vstack([self.law.linear_map, free_map[2::3], free_map[0::3], free_map])
        self._affine_input = np.empty(N + 4)
        self._warm = np.zeros(2 * N)
        self._product = np.empty(self._affine.shape[0])

        # z = [U (N), slack (N)]; rows: u bounds, a bounds, error lower, error upper, slack >= 0,
        # and with the safe gap its rows (error + c speed error + slack, c set at every step).
        select_error = Gamma[0::3]
        select_accel = Gamma[2::3]
        self._select_error, self._select_speed_error = select_error, Gamma[1::3]
        eye, zero = np.eye(N), np.zeros((N, N))
        blocks = [
            [eye, zero],
            [select_accel, zero],
            [select_error, eye],
            [select_error, -eye],
            [zero, eye],
        ]
        if safe_gap_rows:
            blocks.append([select_error, eye])
        constraint = np.block(blocks)
        self._n_rows = constraint.shape[0]
        hessian = scipy.linalg.block_diag(hessian_u, 2.0 * SLACK_QUADRATIC_WEIGHT * np.eye(N))
        lim = p.limits
        self._lower = np.concatenate([np.full(N, lim.u_min_mps2), np.zeros(self._n_rows - N)])
        self._upper = np.concatenate([np.full(N, lim.u_max_mps2), np.zeros(self._n_rows - N)])
        self._q = np.concatenate([np.zeros(N), np.full(N, p.spacing_violation_penalty)])
        self._qp: DaqpKernel | QpKernel
        if p.qp_solver == "daqp":
            if osqp_settings or use_osqp_wrapper:
                raise ValueError("osqp_settings and use_osqp_wrapper need qp_solver='osqp'")
            # The u bounds and slack >= 0 bound one variable each, in the variables' order.
            simple_rows = np.concatenate([np.arange(N), np.arange(4 * N, 5 * N)])
            self._qp = DaqpKernel(hessian, constraint, simple_rows)
        else:
            settings = dict(
                verbose=False,
                eps_abs=1e-5,
                eps_rel=1e-5,
                polishing=True,
                max_iter=10000,
                warm_starting=True,
            )
            settings.update(osqp_settings or {})
            pattern = sp.csc_matrix(constraint)
            if safe_gap_rows:
                # Explicit zeros where the safe-gap rows' slopes may put values.
                mask = constraint != 0
                mask[5 * N :, :N] = np.tril(np.ones((N, N), dtype=bool))
                rows, cols = np.nonzero(mask)
                pattern = sp.csc_matrix(
                    (constraint[rows, cols], (rows, cols)), shape=constraint.shape
                )
            self._qp = QpKernel(
                sp.csc_matrix(np.triu(hessian)),
                self._q,
                pattern,
                self._lower,
                self._upper,
                settings,
                use_osqp_wrapper,
            )
        inf = self._qp.infinity
        # Rows that never change: u bounds, one-sided error rows, slack >= 0, safe-gap rows.
        self._upper[2 * N : 3 * N] = inf
        self._lower[3 * N : 4 * N] = -inf
        self._upper[4 * N : 5 * N] = inf
        self._upper[5 * N :] = inf
        self._lower[5 * N :] = -inf
        self._safe_rows = np.arange(5 * N, self._n_rows)
        self._safe_slopes = np.zeros(N)
        self._safe_block = np.hstack([np.zeros((N, N)), np.eye(N)])
        self._previous_u: np.ndarray | None = None
        self._previous_speeds: np.ndarray | None = None
        self._predecessor_error_peak_m = 0.0
        self._gap_offset_m = 0.0

    def reset(self) -> None:
        self._predecessor_error_peak_m = 0.0
        self._faults.reset()
        self._failures.reset()
        self.forget_plan()

    def forget_plan(self) -> None:
        self._previous_u = None
        self._previous_speeds = None
        self._qp.reset()

    def relax_string_bound(self, spacing_error_m: float) -> None:
        """Widen the eq. 18 bound to at least ``|spacing_error_m|`` (a truck rejoining its
        predecessor after a foreign vehicle left starts far from d_s)."""
        self._predecessor_error_peak_m = max(self._predecessor_error_peak_m, abs(spacing_error_m))

    # --- helpers -------------------------------------------------------------------------

    def spacing_error_bounds(self, observation: Observation) -> tuple[float, float]:
        """Bounds of eq. 18 for this step [m]; updates the predecessor's running peak."""
        p = self.params
        # The gap never planned below min_gap_m (without h v: a margin while the speed falls).
        lowest = self.min_gap_m - p.desired_gap_m
        if observation.gap_offset_m:
            # gap = e + d + h v + offset: at the current speed, exact.
            lowest -= observation.gap_offset_m + p.time_headway_s * observation.speed_mps
        if self.spacing_bound is SpacingBound.FIRST_FOLLOWER:
            return max(-p.first_follower_error_min_m, lowest), p.first_follower_error_max_m
        measured = observation.predecessor_spacing_error_m
        if not math.isnan(measured):
            self._predecessor_error_peak_m = max(self._predecessor_error_peak_m, abs(measured))
        peak = self._predecessor_error_peak_m
        plan = observation.predecessor_plan
        if plan is not None and plan.spacing_error_m is not None:
            # Eq. 18 includes the predecessor's predicted error at k+1.
            peak = max(peak, abs(float(plan.spacing_error_m[1])))
        peak = max(peak, p.string_bound_floor_m)
        return max(-peak, lowest), peak

    def state(self, observation: Observation) -> np.ndarray:
        """x_i = [gap - d_s - h v_i, v_{i-1} - v_i, a_i] of eq. 7 (h = 0 in the paper)."""
        p = self.params
        return np.array(
            [
                observation.gap_m
                - p.desired_gap_m
                - p.time_headway_s * observation.speed_mps
                - observation.gap_offset_m,
                observation.predecessor_speed_mps - observation.speed_mps,
                observation.accel_mps2,
            ]
        )

    def safe_gap_tangent(
        self, safe: SafeGap, speeds_mps: np.ndarray, predecessor_speeds_mps: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The safe-gap rows at k+1..k+N as e + c e_v >= bound, tangent at own speeds
        ``speeds_mps`` behind the predecessor's ``predecessor_speeds_mps`` (both k+1..k+N):
        the slopes c [s] and the bounds [m].

        With e = gap - d - h v, e_v = v_pred - v and v^2 ~ 2 v' v - v'^2 at v', the safe gap
        gap >= s0 + rho v + v^2 / (2 b_f) - v_pred^2 / (2 b_l) becomes
        e + c e_v >= s0 - d - v'^2 / (2 b_f) - v_pred^2 / (2 b_l) + c v_pred with
        c = rho - h + v' / b_f. The tangent lies below v^2, so a plan at other speeds can miss
        the safe gap by (v - v')^2 / (2 b_f): the step then solves again at its plan's speeds."""
        p = self.params
        b = safe.braking_mps2
        v = np.maximum(speeds_mps, 0.0)
        slope = safe.delay_s - p.time_headway_s + v / b
        bound = (
            safe.standstill_gap_m
            - p.desired_gap_m
            - self._gap_offset_m
            - v * v / (2.0 * b)
            - safe.leader_stop_m(predecessor_speeds_mps)
            + slope * predecessor_speeds_mps
        )
        return slope, bound

    def _set_safe_gap_rows(
        self,
        safe: SafeGap | None,
        speeds_mps: np.ndarray | None,
        predecessor_speeds_mps: np.ndarray,
        error_free: np.ndarray,
        speed_error_free: np.ndarray,
    ) -> None:
        """The safe-gap rows' matrix and lower bounds, tangent at ``speeds_mps``; inactive
        (zero slopes, no bound) for ``safe`` None."""
        N = self.params.horizon_steps
        if safe is None:
            slope, bound = np.zeros(N), np.full(N, -self._qp.infinity)
        else:
            assert speeds_mps is not None, "safe-gap rows are tangent at the own speeds"
            slope, bound = self.safe_gap_tangent(safe, speeds_mps, predecessor_speeds_mps)
            bound = bound - (error_free + slope * speed_error_free)
        if not np.array_equal(slope, self._safe_slopes):
            # [error + slope x speed error | I], the slack's identity block written once.
            block = self._safe_block
            np.multiply(slope[:, None], self._select_speed_error, out=block[:, :N])
            block[:, :N] += self._select_error
            self._qp.update_rows(self._safe_rows, block)
            self._safe_slopes = slope
        self._lower[5 * N :] = bound

    def _predicted_speeds(self, observation: Observation) -> np.ndarray:
        """Own speeds at k+1..k+N from the previous plan shifted by one step (the current speed
        held on the first call) [m/s]."""
        N = self.params.horizon_steps
        if self._previous_speeds is None:
            return np.full(N, observation.speed_mps)
        return np.concatenate([self._previous_speeds[2:], self._previous_speeds[-1:]])

    def engine_accel_bounds(self, observation: Observation) -> np.ndarray | None:
        """Upper bounds on a_{k+1}..a_{k+N} from the engine's power [m/s^2], None without a
        power limit. Speeds and positions come from the previous plan shifted by one step."""
        if not math.isfinite(self.vehicle.max_power_kw):
            return None
        p, N = self.params, self.params.horizon_steps
        v0 = observation.speed_mps
        if self._previous_speeds is None:
            speeds = np.full(N + 1, v0)
        else:
            speeds = np.concatenate([[v0], self._previous_speeds[2:], self._previous_speeds[-1:]])
        grade: float | np.ndarray = np.zeros(N)
        if self.road is not None and math.isfinite(observation.route_position_m):
            ahead = positions_ahead_m(observation.route_position_m, speeds, p.sample_time_s)
            grade = self.road.grade_at(ahead[1:])
        engine = accel_at_power_mps2(
            self.vehicle.max_power_kw, speeds[1:], self.drag_coeff, grade, self.fuel
        )
        lim = p.limits
        return np.clip(engine, lim.a_min_mps2 + 1e-3, lim.a_max_mps2)

    # --- the step ------------------------------------------------------------------------

    def step(self, observation: Observation) -> Command:
        started = time.perf_counter()
        p, N = self.params, self.params.horizon_steps
        lim, inf = p.limits, self._qp.infinity
        self._gap_offset_m = observation.gap_offset_m
        x0 = self.state(observation)
        if observation.predecessor_plan is None and not p.use_hdv_preview:
            predecessor_speeds = np.full(N + 1, observation.predecessor_speed_mps)
        else:
            predecessor_speeds = observation.predecessor_speed_profile(N)
        error_min, error_max = self.spacing_error_bounds(observation)

        z = self._affine_input
        z[:3], z[3:] = x0, predecessor_speeds
        product = np.dot(self._affine, z, out=self._product)
        self._q[:N] = product[:N]
        accel_free, error_free, free = product[N : 2 * N], product[2 * N : 3 * N], product[3 * N :]
        lo, hi = self._lower, self._upper
        lo[N : 2 * N] = lim.a_min_mps2 - accel_free
        engine = self.engine_accel_bounds(observation)
        hi[N : 2 * N] = (lim.a_max_mps2 if engine is None else engine) - accel_free
        lo[2 * N : 3 * N] = max(error_min, -inf) - error_free
        hi[3 * N : 4 * N] = min(error_max, inf) - error_free
        ahead = predecessor_speeds[1:]
        safe = observation.safe_gap if self.safe_gap_rows else None
        if safe is not None:
            speeds = self._predicted_speeds(observation)
            self._set_safe_gap_rows(safe, speeds, ahead, error_free, free[1::3])
        elif self.safe_gap_rows and self._safe_slopes.any():
            self._set_safe_gap_rows(None, None, ahead, error_free, free[1::3])
        warm = None
        if self._previous_u is not None:
            warm = self._warm  # the shifted previous inputs; the slacks stay 0
            warm[: N - 1] = self._previous_u[1:]
            warm[N - 1] = self._previous_u[-1]
        if self._faults.inject():
            solved, iterations, reason = False, 0, FALLBACK_INJECTED
        else:
            x, solved, iterations, reason = self._qp.solve(self._q, lo, hi, warm)
            for _ in range(SAFE_GAP_PASSES - 1):
                if safe is None or not solved:
                    break
                # The true safe gap at the speeds this plan drives; solve again where the
                # tangent let the plan fall short of it.
                states = free + self.prediction.Gamma @ x[:N]
                speeds = ahead - states[1::3]
                gap = states[0::3] + p.desired_gap_m + p.time_headway_s * speeds
                gap += self._gap_offset_m
                if np.all(gap + x[N:] >= safe.gap_m(speeds, ahead) - SAFE_GAP_TOL_M):
                    break
                self._set_safe_gap_rows(safe, speeds, ahead, error_free, free[1::3])
                x, solved, more, reason = self._qp.solve(self._q, lo, hi, None)
                iterations += more

        if solved:
            # np.minimum/np.maximum: np.clip costs several microseconds on short arrays.
            u = np.minimum(np.maximum(x[:N], p.limits.u_min_mps2), p.limits.u_max_mps2)
            violation = float(max(0.0, x[N:].max()))
            status = STATUS_SOFTENED if violation > SOFT_VIOLATION_TOL_M else STATUS_OK
            reason = ""
            self._previous_u = u
        else:
            u = self.law.inputs(x0, predecessor_speeds, engine)
            violation, status = math.nan, STATUS_FALLBACK
            # Never warm-start from a fallback, nor from the failed iterate: the next solve
            # starts cold.
            self._previous_u = None
            self._qp.reset()
        failures = self._failures.record(not solved)
        plan = self._plan(x0, u, free, predecessor_speeds)
        self._previous_speeds = plan.speed_mps
        if not solved:
            errors = plan.spacing_error_m
            assert errors is not None, "a follower's plan has its spacing errors"
            violation = float(max(0.0, error_min - errors[1:].min(), errors[1:].max() - error_max))
        return Command(
            float(u[0]),
            plan,
            status,
            time.perf_counter() - started,
            violation,
            iterations,
            {"spacing_error_bounds_m": (error_min, error_max)},
            reason,
            failures,
            SOLVED_BY_PRIMARY if solved else SOLVED_BY_FALLBACK,
        )

    def _plan(
        self, x0: np.ndarray, u: np.ndarray, free: np.ndarray, predecessor_speeds: np.ndarray
    ) -> Plan:
        states = np.empty((self.params.horizon_steps + 1, 3))  # a new array: plans outlive steps
        states[0] = x0
        states[1:] = (free + self.prediction.Gamma @ u).reshape(-1, 3)
        spacing_error = states[:, 0]
        speed = predecessor_speeds - states[:, 1]
        p = self.params
        accel = states[:, 2]
        if self.safe_gap_rows and speed.min() < 0.0:
            # The truck stops and stands where the linear model would reverse: the plan it
            # broadcasts says so (the gaps stay the model's).
            reverse = speed < 0.0
            speed = np.where(reverse, 0.0, speed)
            accel = np.where(reverse, 0.0, accel)
        return Plan(
            u_mps2=u,
            accel_mps2=accel,
            speed_mps=speed,
            gap_m=spacing_error + p.desired_gap_m + p.time_headway_s * speed + self._gap_offset_m,
            spacing_error_m=spacing_error,
        )
