"""Third-order longitudinal truck models (eq. 1-9) and their zero-order-hold discretisation.

Three views of the same feedback-linearised plant a' = (u - a) / tau (eq. 4):

* leader, eq. 5: x = [d_0, v_0, a_0], disturbance v_HDV;
* follower error model, eq. 8: x = [d_i - d_s, v_{i-1} - v_i, a_i], disturbance a_{i-1};
* single vehicle: x = [position, speed, acceleration], no disturbance (the co-simulation plant).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import cont2discrete


@dataclass(frozen=True)
class LinearModel:
    """x' = A x + B u + D w (continuous) or x+ = A x + B u + D w (discrete)."""

    A: np.ndarray
    B: np.ndarray
    D: np.ndarray
    sample_time_s: float | None = None
    """None for a continuous-time model, else the ZOH sample time [s]."""

    def step(self, x: np.ndarray, u: float, w: float = 0.0) -> np.ndarray:
        if self.sample_time_s is None:
            raise ValueError("step() needs a discrete model: call discretize_zoh() first")
        return self.A @ x + self.B[:, 0] * u + self.D[:, 0] * w


def _lag_row(tau_s: float) -> np.ndarray:
    if not tau_s > 0:
        raise ValueError(f"actuation lag tau must be > 0, got {tau_s!r}")
    return np.array([0.0, 0.0, -1.0 / tau_s])


def leader_model(tau_s: float) -> LinearModel:
    """Continuous leader model of eq. 5: d_0' = v_HDV - v_0, v_0' = a_0, a_0' = (u - a_0)/tau."""
    A = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], _lag_row(tau_s)])
    B = np.array([[0.0], [0.0], [1.0 / tau_s]])
    D = np.array([[1.0], [0.0], [0.0]])
    return LinearModel(A, B, D)


def follower_model(tau_s: float, time_headway_s: float = 0.0) -> LinearModel:
    """Continuous follower error model of eq. 8, with a time-headway spacing policy.

    e = d_i - d_s - h v_i: e' = Delta v - h a_i, (Delta v)' = a_{i-1} - a_i,
    a_i' = (u_i - a_i)/tau. h = 0 is eq. 8 as printed.
    """
    if not time_headway_s >= 0:
        raise ValueError(f"time headway must be >= 0, got {time_headway_s!r}")
    A = np.array([[0.0, 1.0, -time_headway_s], [0.0, 0.0, -1.0], _lag_row(tau_s)])
    B = np.array([[0.0], [0.0], [1.0 / tau_s]])
    D = np.array([[0.0], [1.0], [0.0]])
    return LinearModel(A, B, D)


def vehicle_model(tau_s: float) -> LinearModel:
    """Continuous single-vehicle model: s' = v, v' = a, a' = (u - a)/tau."""
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], _lag_row(tau_s)])
    B = np.array([[0.0], [0.0], [1.0 / tau_s]])
    D = np.zeros((3, 1))
    return LinearModel(A, B, D)


_DISCRETE: dict[tuple, LinearModel] = {}
"""Discretisations made so far, by model and sample time (a fleet discretises the same few
models for every truck it builds)."""


def discretize_zoh(model: LinearModel, sample_time_s: float) -> LinearModel:
    """Exact zero-order-hold discretisation (eq. 6 and 9): u and w held over each sample. The
    same model and sample time give the same object, its arrays read-only."""
    if model.sample_time_s is not None:
        raise ValueError("model is already discrete")
    if not sample_time_s > 0:
        raise ValueError(f"sample time must be > 0, got {sample_time_s!r}")
    key = (model.A.tobytes(), model.B.tobytes(), model.D.tobytes(), model.A.shape, sample_time_s)
    discrete = _DISCRETE.get(key)
    if discrete is None:
        inputs = np.hstack([model.B, model.D])
        n = model.A.shape[0]
        Ad, Bd_all, *_ = cont2discrete(
            (model.A, inputs, np.eye(n), np.zeros((n, 2))), sample_time_s, method="zoh"
        )
        discrete = LinearModel(Ad, Bd_all[:, :1], Bd_all[:, 1:], sample_time_s)
        for array in (discrete.A, discrete.B, discrete.D):
            array.setflags(write=False)
        _DISCRETE[key] = discrete
    return discrete


@dataclass(frozen=True)
class PredictionMatrices:
    """Stacked prediction X = Phi x0 + Gamma U + Lambda W over s = 1..N (X is (3N,))."""

    Phi: np.ndarray
    Gamma: np.ndarray
    Lambda: np.ndarray


def prediction_matrices(model: LinearModel, horizon_steps: int) -> PredictionMatrices:
    """Condense a discrete model over the horizon."""
    A, B, D = model.A, model.B, model.D
    n, N = A.shape[0], horizon_steps
    powers = [np.eye(n)]
    for _ in range(N):
        powers.append(A @ powers[-1])
    Phi = np.vstack(powers[1:])
    Gamma = np.zeros((n * N, N))
    Lambda = np.zeros((n * N, N))
    for row in range(N):
        for col in range(row + 1):
            Gamma[n * row : n * row + n, col] = (powers[row - col] @ B)[:, 0]
            Lambda[n * row : n * row + n, col] = (powers[row - col] @ D)[:, 0]
    return PredictionMatrices(Phi, Gamma, Lambda)
