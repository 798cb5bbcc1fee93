"""Follower DMPC of eq. 15-18, a condensed QP solved by OSQP.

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

from controllers.dynamics import LinearModel, discretize_zoh, follower_model, prediction_matrices
from controllers.fuel import accel_at_power_mps2
from controllers.interface import (
    SOFT_VIOLATION_TOL_M,
    STATUS_FALLBACK,
    STATUS_OK,
    STATUS_SOFTENED,
    Command,
    Observation,
    Plan,
)
from controllers.params import DmpcParams, FuelParams, VehicleParams
from controllers.road import RoadProfile, positions_ahead_m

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

    def reset(self) -> None:
        """Forget the iterate, the multipliers and the adapted step size."""
        self._public.update_settings(rho=self._rho0)
        self._public.warm_start(x=np.zeros(self._sizes[0]), y=np.zeros(self._sizes[1]))

    def clip(self, bounds: np.ndarray) -> np.ndarray:
        return np.clip(bounds, -self.infinity, self.infinity)

    def solve(
        self, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, x_warm: np.ndarray | None
    ) -> tuple[np.ndarray, bool, int]:
        """Solution, whether it solved, iterations. ``lower``/``upper`` must be clipped."""
        if self._raw is not None:
            self._raw.update_data_vec(q=q, l=lower, u=upper)
            if x_warm is not None:
                self._raw.warm_start(x_warm, None)
            self._raw.solve()
            info = self._raw.info
            x, status, iterations = np.array(self._raw.solution.x), info.status_val, info.iter
        else:
            self._public.update(q=q, l=lower, u=upper)
            if x_warm is not None:
                self._public.warm_start(x=x_warm)
            result = self._public.solve(raise_error=False)
            x, status, iterations = result.x, result.info.status_val, result.info.iter
        # "Solved inaccurate" is not accepted: its iterate may break the hard bounds.
        return x, status == osqp.SolverStatus.OSQP_SOLVED, int(iterations)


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
    ) -> None:
        self.params = params or DmpcParams()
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
        self.Q = np.diag(p.state_weights)
        self.terminal_Q = terminal_weight(self.model, self.Q, p.input_weight)
        self.prediction = prediction_matrices(self.model, N)
        Gamma = self.prediction.Gamma

        stage_weights = [self.Q] * (N - 1) + [self.Q + self.terminal_Q]
        self._Qbar = scipy.linalg.block_diag(*stage_weights)
        hessian_u = 2.0 * (Gamma.T @ self._Qbar @ Gamma + p.input_weight * np.eye(N))
        # Everything a step needs from (x0, predecessor speeds) is affine in them: one product
        # gives the linear cost, the acceleration and spacing-error offsets, and the free
        # response. The disturbance is the interval-mean acceleration diff(speeds) / Ts.
        differences = (np.eye(N + 1, k=1) - np.eye(N + 1))[:N] / p.sample_time_s
        free_map = np.hstack([self.prediction.Phi, self.prediction.Lambda @ differences])
        self._affine = np.vstack(
            [2.0 * Gamma.T @ self._Qbar @ free_map, free_map[2::3], free_map[0::3], free_map]
        )
        self._affine_input = np.empty(N + 4)
        self._warm = np.zeros(2 * N)
        self._product = np.empty(self._affine.shape[0])

        # z = [U (N), slack (N)]; rows: u bounds, a bounds, error lower, error upper, slack >= 0.
        select_error = Gamma[0::3]
        select_accel = Gamma[2::3]
        eye, zero = np.eye(N), np.zeros((N, N))
        constraint = np.block(
            [
                [eye, zero],
                [select_accel, zero],
                [select_error, eye],
                [select_error, -eye],
                [zero, eye],
            ]
        )
        hessian = scipy.linalg.block_diag(hessian_u, 2.0 * SLACK_QUADRATIC_WEIGHT * np.eye(N))
        settings = dict(
            verbose=False,
            eps_abs=1e-5,
            eps_rel=1e-5,
            polishing=True,
            max_iter=10000,
            warm_starting=True,
        )
        settings.update(osqp_settings or {})
        lim = p.limits
        self._lower = np.concatenate([np.full(N, lim.u_min_mps2), np.zeros(4 * N)])
        self._upper = np.concatenate([np.full(N, lim.u_max_mps2), np.zeros(4 * N)])
        self._q = np.concatenate([np.zeros(N), np.full(N, p.spacing_violation_penalty)])
        self._qp = QpKernel(
            sp.csc_matrix(np.triu(hessian)),
            self._q,
            sp.csc_matrix(constraint),
            self._lower,
            self._upper,
            settings,
            use_osqp_wrapper,
        )
        inf = self._qp.infinity
        # Rows that never change: u bounds, one-sided error rows, slack >= 0.
        self._upper[2 * N : 3 * N] = inf
        self._lower[3 * N : 4 * N] = -inf
        self._upper[4 * N : 5 * N] = inf
        self._previous_u: np.ndarray | None = None
        self._previous_speeds: np.ndarray | None = None
        self._predecessor_error_peak_m = 0.0

    def reset(self) -> None:
        self._predecessor_error_peak_m = 0.0
        self.forget_plan()

    def forget_plan(self) -> None:
        self._previous_u = None
        self._previous_speeds: np.ndarray | None = None
        self._qp.reset()

    def relax_string_bound(self, spacing_error_m: float) -> None:
        """Widen the eq. 18 bound to at least ``|spacing_error_m|`` (a truck rejoining its
        predecessor after a foreign vehicle left starts far from d_s)."""
        self._predecessor_error_peak_m = max(self._predecessor_error_peak_m, abs(spacing_error_m))

    # --- helpers -------------------------------------------------------------------------

    def spacing_error_bounds(self, observation: Observation) -> tuple[float, float]:
        """Bounds of eq. 18 for this step [m]; updates the predecessor's running peak."""
        p = self.params
        if self.spacing_bound is SpacingBound.FIRST_FOLLOWER:
            return -p.first_follower_error_min_m, p.first_follower_error_max_m
        measured = observation.predecessor_spacing_error_m
        if not math.isnan(measured):
            self._predecessor_error_peak_m = max(self._predecessor_error_peak_m, abs(measured))
        peak = self._predecessor_error_peak_m
        plan = observation.predecessor_plan
        if plan is not None and plan.spacing_error_m is not None:
            # Eq. 18 includes the predecessor's predicted error at k+1.
            peak = max(peak, abs(float(plan.spacing_error_m[1])))
        peak = max(peak, p.string_bound_floor_m)
        return -peak, peak

    def state(self, observation: Observation) -> np.ndarray:
        """x_i = [gap - d_s - h v_i, v_{i-1} - v_i, a_i] of eq. 7 (h = 0 in the paper)."""
        p = self.params
        return np.array(
            [
                observation.gap_m - p.desired_gap_m - p.time_headway_s * observation.speed_mps,
                observation.predecessor_speed_mps - observation.speed_mps,
                observation.accel_mps2,
            ]
        )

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
        grade = np.zeros(N)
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
        warm = None
        if self._previous_u is not None:
            warm = self._warm  # the shifted previous inputs; the slacks stay 0
            warm[: N - 1] = self._previous_u[1:]
            warm[N - 1] = self._previous_u[-1]
        x, solved, iterations = self._qp.solve(self._q, lo, hi, warm)

        if solved:
            # np.minimum/np.maximum: np.clip costs several microseconds on short arrays.
            u = np.minimum(np.maximum(x[:N], p.limits.u_min_mps2), p.limits.u_max_mps2)
            violation = float(max(0.0, x[N:].max()))
            status = STATUS_SOFTENED if violation > SOFT_VIOLATION_TOL_M else STATUS_OK
        else:
            u = self._fallback_inputs(x0)
            violation, status = math.nan, STATUS_FALLBACK
        self._previous_u = u
        plan = self._plan(x0, u, free, predecessor_speeds)
        self._previous_speeds = plan.speed_mps
        if not solved:
            violation = float(
                max(
                    0.0,
                    error_min - plan.spacing_error_m[1:].min(),
                    plan.spacing_error_m[1:].max() - error_max,
                )
            )
        return Command(
            float(u[0]),
            plan,
            status,
            time.perf_counter() - started,
            violation,
            iterations,
            {"spacing_error_bounds_m": (error_min, error_max)},
        )

    def _fallback_inputs(self, x0: np.ndarray) -> np.ndarray:
        """Shifted previous plan, else the unconstrained LQR law.

        Clipped to the acceleration bounds: a' = (u - a)/tau moves a monotonically toward a
        held u, so an input inside [a_min, a_max] keeps a inside too.
        """
        N, lim = self.params.horizon_steps, self.params.limits
        if self._previous_u is not None:
            u = np.concatenate([self._previous_u[1:], self._previous_u[-1:]])
        else:
            R = np.array([[self.params.input_weight]])
            B, A, P = self.model.B, self.model.A, self.terminal_Q
            gain = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
            u = np.full(N, -(gain @ x0)[0])
        return np.clip(u, lim.a_min_mps2, lim.a_max_mps2)

    def _plan(
        self, x0: np.ndarray, u: np.ndarray, free: np.ndarray, predecessor_speeds: np.ndarray
    ) -> Plan:
        states = np.empty((self.params.horizon_steps + 1, 3))  # a new array: plans outlive steps
        states[0] = x0
        states[1:] = (free + self.prediction.Gamma @ u).reshape(-1, 3)
        spacing_error = states[:, 0]
        speed = predecessor_speeds - states[:, 1]
        p = self.params
        return Plan(
            u_mps2=u,
            accel_mps2=states[:, 2],
            speed_mps=speed,
            gap_m=spacing_error + p.desired_gap_m + p.time_headway_s * speed,
            spacing_error_m=spacing_error,
        )
