"""Shared, independent references for the controller tests: the paper's continuous models
(typed in from eq. 5 and 8) and a ZOH discretisation through the matrix exponential."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import scipy.linalg

Matrices = tuple[np.ndarray, np.ndarray, np.ndarray]


def paper_matrices(kind: str, tau_s: float) -> Matrices:
    """(A, B, D) of eq. 5 (leader), eq. 8 (follower) or the single vehicle s' = v, v' = a."""
    B = np.array([[0.0], [0.0], [1.0 / tau_s]])
    if kind == "leader":
        A = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0 / tau_s]])
        D = np.array([[1.0], [0.0], [0.0]])
    elif kind == "follower":
        A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, -1.0 / tau_s]])
        D = np.array([[0.0], [1.0], [0.0]])
    elif kind == "vehicle":
        A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0 / tau_s]])
        D = np.zeros((3, 1))
    else:
        raise KeyError(kind)
    return A, B, D


def expm_zoh(A: np.ndarray, B: np.ndarray, D: np.ndarray, sample_time_s: float) -> Matrices:
    """Exact ZOH: expm(T [[A, B, D], [0, 0, 0]]) = [[Ad, Bd, Dd], [0, I, 0], [0, 0, I]]."""
    n = A.shape[0]
    M = np.zeros((n + 2, n + 2))
    M[:n, :n], M[:n, n : n + 1], M[:n, n + 1 :] = A, B, D
    E = scipy.linalg.expm(M * sample_time_s)
    return E[:n, :n], E[:n, n : n + 1], E[:n, n + 1 :]


@pytest.fixture
def discrete_paper_model() -> Callable[[str, float, float], Matrices]:
    """(kind, tau, Ts) -> (Ad, Bd, Dd), independent of controllers.dynamics."""

    def build(kind: str, tau_s: float, sample_time_s: float) -> Matrices:
        return expm_zoh(*paper_matrices(kind, tau_s), sample_time_s)

    return build


@pytest.fixture
def continuous_paper_model() -> Callable[[str, float], Matrices]:
    """(kind, tau) -> (A, B, D) as printed in the paper."""
    return paper_matrices
