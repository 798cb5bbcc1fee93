"""State estimation of a truck and the vehicle ahead (``--estimator kalman``).

A linear Kalman filter per truck, run at every simulation step on what its sensors report
(the gap by radar, its own speed by the wheels, its own acceleration by an IMU, the speed of
the vehicle ahead by the radar's range rate), and at control instants also on what the
vehicle ahead broadcasts over V2V (its speed and acceleration), where it does. The state is

    x = (gap d [m], own speed v [m/s], own acceleration a [m/s^2],
         speed ahead v_p [m/s], acceleration ahead a_p [m/s^2])

with d' = v_p - v, v' = a, v_p' = a_p, and each acceleration a Singer process (a first-order
Gauss-Markov process: a' = -a / tau + w, stationary standard deviation sigma). The model is
discretised exactly (Van Loan's method, ``scipy.linalg.expm``) once at construction; the filter
runs at its steady-state gain (``scipy.linalg.solve_discrete_are``), so a step is two small
matrix products. A new vehicle ahead starts the filter's estimate of it from the measurement.

The controllers see the estimates (``PlatoonController.sense``); the logged trajectories and
the safety layer keep the exact state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm, solve_discrete_are

ESTIMATORS = ("none", "kalman")
"""The estimators by name (``EstimatorParams.kind``)."""

GAP, SPEED, ACCEL, SPEED_AHEAD, ACCEL_AHEAD = range(5)
"""Indices of the filter's state."""
AHEAD_ROWS = (GAP, SPEED_AHEAD, ACCEL_AHEAD)
"""The states of what is ahead (NaN while nothing is in sensor range)."""


@dataclass(frozen=True)
class EstimatorParams:
    """The state estimator and its tuning (docs/choices.md, "Knowledge like a real truck's")."""

    kind: str = "none"
    """One of ``ESTIMATORS``: "none" passes the measurements through (raw), "kalman" filters
    them. A run defaults to "kalman" wherever sensor noise is on."""
    own_accel_std_mps2: float = 0.5
    """sigma of the truck's own acceleration as a Singer process [m/s^2]."""
    own_accel_time_s: float = 1.0
    """tau of the truck's own acceleration [s]: its actuation lag's order."""
    ahead_accel_std_mps2: float = 1.5
    """sigma of the acceleration of the vehicle ahead [m/s^2]. OPEN CHOICE: a car on US06
    accelerates within +-3 m/s^2."""
    ahead_accel_time_s: float = 2.0
    """tau of the acceleration of the vehicle ahead [s]: how long it keeps an acceleration."""
    gap_std_floor_m: float = 0.05
    """Smallest measurement noise the filter assumes on the gap [m] (a radar's resolution):
    with the run's noise below it, the filter still has a positive definite R."""
    speed_std_floor_mps: float = 0.02
    """Smallest measurement noise the filter assumes on the speeds [m/s]."""
    accel_std_mps2: float = 0.05
    """Noise of the IMU's acceleration [m/s^2]."""
    v2v_speed_std_mps: float = 0.1
    """Uncertainty of a broadcast speed, shifted to now [m/s]."""
    v2v_accel_std_mps2: float = 0.3
    """Uncertainty of a broadcast acceleration, shifted to now [m/s^2]."""

    def __post_init__(self) -> None:
        if self.kind not in ESTIMATORS:
            raise ValueError(
                f"EstimatorParams.kind must be one of {', '.join(ESTIMATORS)}, got {self.kind!r}"
            )
        for name in (
            "own_accel_std_mps2",
            "own_accel_time_s",
            "ahead_accel_std_mps2",
            "ahead_accel_time_s",
            "gap_std_floor_m",
            "speed_std_floor_mps",
            "accel_std_mps2",
            "v2v_speed_std_mps",
            "v2v_accel_std_mps2",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"EstimatorParams.{name} must be > 0, got {value!r}")

    @property
    def filtering(self) -> bool:
        return self.kind == "kalman"


def discretise(params: EstimatorParams, step_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Transition F and process noise Q of the filter's model over one step (Van Loan)."""
    A = np.zeros((5, 5))
    A[GAP, SPEED], A[GAP, SPEED_AHEAD] = -1.0, 1.0
    A[SPEED, ACCEL] = 1.0
    A[ACCEL, ACCEL] = -1.0 / params.own_accel_time_s
    A[SPEED_AHEAD, ACCEL_AHEAD] = 1.0
    A[ACCEL_AHEAD, ACCEL_AHEAD] = -1.0 / params.ahead_accel_time_s
    Qc = np.zeros((5, 5))
    Qc[ACCEL, ACCEL] = 2.0 * params.own_accel_std_mps2**2 / params.own_accel_time_s
    Qc[ACCEL_AHEAD, ACCEL_AHEAD] = 2.0 * params.ahead_accel_std_mps2**2 / params.ahead_accel_time_s
    M = np.zeros((10, 10))
    M[:5, :5], M[:5, 5:], M[5:, 5:] = -A, Qc, A.T
    E = expm(M * step_s)
    F = E[5:, 5:].T
    return F, F @ E[:5, 5:]


SENSOR_ROWS = (GAP, SPEED, ACCEL, SPEED_AHEAD)
"""What the sensors measure, in the order of ``KalmanEstimator.update``'s arguments."""
BROADCAST_ROWS = (SPEED_AHEAD, ACCEL_AHEAD)
"""What a V2V broadcast tells: the speed and acceleration of the vehicle ahead."""


def _gain(P: np.ndarray, rows: tuple[int, ...], R: np.ndarray) -> np.ndarray:
    H = np.eye(5)[list(rows)]
    S = H @ P @ H.T + R
    return np.linalg.solve(S, H @ P).T


class KalmanEstimator:
    """One truck's filter, at a fixed step; ``update`` every step, ``estimate`` any time."""

    def __init__(
        self, params: EstimatorParams, step_s: float, gap_std_m: float, speed_std_mps: float
    ) -> None:
        self.params = params
        self.step_s = step_s
        self.F, self.Q = discretise(params, step_s)
        gap_std = max(gap_std_m, params.gap_std_floor_m)
        speed_std = max(speed_std_mps, params.speed_std_floor_mps)
        R = np.diag([gap_std**2, speed_std**2, params.accel_std_mps2**2, speed_std**2])
        H = np.eye(5)[list(SENSOR_ROWS)]
        # Steady-state prior covariance of the filter (the DARE of the dual problem).
        self.prior_covariance = solve_discrete_are(self.F.T, H.T, self.Q, R)
        self.sensor_gain = _gain(self.prior_covariance, SENSOR_ROWS, R)
        posterior = (np.eye(5) - self.sensor_gain @ H) @ self.prior_covariance
        broadcast_R = np.diag([params.v2v_speed_std_mps**2, params.v2v_accel_std_mps2**2])
        self.broadcast_gain = _gain(posterior, BROADCAST_ROWS, broadcast_R)
        self.reset()

    def reset(self) -> None:
        self._x: np.ndarray | None = None
        self._key: object = None
        self._innovation = np.empty(len(SENSOR_ROWS))

    def update(
        self,
        gap_m: float,
        speed_mps: float,
        accel_mps2: float,
        speed_ahead_mps: float,
        key: object = None,
    ) -> None:
        """One step's measurements; ``key`` names what is ahead (a new one restarts its part of
        the estimate from this measurement). A gap or speed ahead of NaN (nothing in sensor
        range) leaves the estimate of what is ahead NaN and updates the truck's own states on
        their measurements alone."""
        nothing_ahead = math.isnan(gap_m) or math.isnan(speed_ahead_mps)
        if self._x is None:
            self._x = np.array([gap_m, speed_mps, accel_mps2, speed_ahead_mps, 0.0])
            if nothing_ahead:
                self._x[list(AHEAD_ROWS)] = math.nan
            self._key = key
            return
        previous = self._x
        if nothing_ahead or math.isnan(previous[GAP]):
            previous = np.nan_to_num(previous)  # 0 * NaN would spread to the own states
        x = self.F @ previous
        if key != self._key:
            x[GAP], x[SPEED_AHEAD], x[ACCEL_AHEAD] = gap_m, speed_ahead_mps, 0.0
            self._key = key
        innovation = self._innovation
        innovation[0] = gap_m - x[GAP]
        innovation[1] = speed_mps - x[SPEED]
        innovation[2] = accel_mps2 - x[ACCEL]
        innovation[3] = speed_ahead_mps - x[SPEED_AHEAD]
        if nothing_ahead:
            innovation[0] = innovation[3] = 0.0
        self._x = x + self.sensor_gain @ innovation
        if nothing_ahead:
            self._x[list(AHEAD_ROWS)] = math.nan

    def fuse_broadcast(self, speed_ahead_mps: float, accel_ahead_mps2: float) -> None:
        """What the vehicle ahead broadcast (shifted to now), after this step's ``update``."""
        if self._x is None or math.isnan(self._x[SPEED_AHEAD]):
            return  # nothing ahead in sensor range to fuse it with
        z = np.array([speed_ahead_mps, accel_ahead_mps2])
        self._x = self._x + self.broadcast_gain @ (z - self._x[list(BROADCAST_ROWS)])

    @property
    def ready(self) -> bool:
        return self._x is not None

    def estimate(self) -> np.ndarray:
        """(gap [m], speed [m/s], acceleration [m/s^2], speed ahead [m/s], acceleration ahead
        [m/s^2]), speeds never below 0."""
        if self._x is None:
            raise RuntimeError("KalmanEstimator.estimate before the first update")
        x = self._x.copy()
        x[SPEED] = max(x[SPEED], 0.0)
        if not math.isnan(x[SPEED_AHEAD]):
            x[SPEED_AHEAD] = max(x[SPEED_AHEAD], 0.0)
        return x
