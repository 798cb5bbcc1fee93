"""Plant models of eq. 5, 8 and the single vehicle: ZOH discretisation and condensed prediction."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from controllers.dynamics import (
    LinearModel,
    discretize_zoh,
    follower_model,
    leader_model,
    prediction_matrices,
    vehicle_model,
)

MODELS = {"leader": leader_model, "follower": follower_model, "vehicle": vehicle_model}


@pytest.mark.parametrize("kind", list(MODELS))
def test_continuous_matrices_are_the_papers(kind, continuous_paper_model):
    model = MODELS[kind](0.5)
    A, B, D = continuous_paper_model(kind, 0.5)
    np.testing.assert_array_equal(model.A, A)
    np.testing.assert_array_equal(model.B, B)
    np.testing.assert_array_equal(model.D, D)
    assert model.sample_time_s is None


@pytest.mark.parametrize("kind", list(MODELS))
@pytest.mark.parametrize("sample_time_s", [1.0, 0.1])
@pytest.mark.parametrize("tau_s", [0.5, 0.3])
def test_zoh_matches_the_matrix_exponential(kind, sample_time_s, tau_s, discrete_paper_model):
    Ad, Bd, Dd = discrete_paper_model(kind, tau_s, sample_time_s)
    model = discretize_zoh(MODELS[kind](tau_s), sample_time_s)
    assert model.sample_time_s == sample_time_s
    np.testing.assert_allclose(model.A, Ad, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(model.B, Bd, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(model.D, Dd, rtol=1e-10, atol=1e-12)


def test_zoh_closed_form_of_the_lag():
    # a+ = e^{-T/tau} a + (1 - e^{-T/tau}) u; from rest, v+ = u (T - tau (1 - e^{-T/tau})).
    tau, T = 0.5, 1.0
    model = discretize_zoh(vehicle_model(tau), T)
    decay = np.exp(-T / tau)
    assert model.A[2, 2] == pytest.approx(decay, rel=1e-12)
    assert model.B[2, 0] == pytest.approx(1.0 - decay, rel=1e-12)
    assert model.B[1, 0] == pytest.approx(T - tau * (1.0 - decay), rel=1e-12)
    assert model.B[0, 0] == pytest.approx(T**2 / 2 - tau * T + tau**2 * (1.0 - decay), rel=1e-12)


def test_leader_disturbance_is_the_hdv_distance():
    # A held v_HDV adds v_HDV * T to the gap and nothing else.
    model = discretize_zoh(leader_model(0.5), 1.0)
    np.testing.assert_allclose(model.D[:, 0], [1.0, 0.0, 0.0], atol=1e-14)


@pytest.mark.parametrize("kind", list(MODELS))
@pytest.mark.parametrize("sample_time_s", [1.0, 0.1])
def test_prediction_matrices_match_repeated_steps(kind, sample_time_s):
    model = discretize_zoh(MODELS[kind](0.5), sample_time_s)
    N = 10
    pred = prediction_matrices(model, N)
    assert pred.Phi.shape == (3 * N, 3)
    assert pred.Gamma.shape == (3 * N, N)
    assert pred.Lambda.shape == (3 * N, N)
    rng = np.random.default_rng(3)
    for _ in range(5):
        x0, U, W = rng.normal(size=3), rng.normal(size=N), rng.normal(size=N)
        x, simulated = x0, []
        for k in range(N):
            x = model.step(x, U[k], W[k])
            simulated.append(x)
        condensed = pred.Phi @ x0 + pred.Gamma @ U + pred.Lambda @ W
        np.testing.assert_allclose(condensed, np.concatenate(simulated), rtol=1e-10, atol=1e-12)


def test_prediction_matrices_are_block_lower_triangular():
    pred = prediction_matrices(discretize_zoh(follower_model(0.5), 1.0), 6)
    for row in range(6):
        for col in range(row + 1, 6):
            assert not pred.Gamma[3 * row : 3 * row + 3, col].any()
            assert not pred.Lambda[3 * row : 3 * row + 3, col].any()


def test_step_applies_the_discrete_equation():
    model = discretize_zoh(follower_model(0.5), 1.0)
    x, u, w = np.array([1.0, -0.5, 0.2]), 0.7, -0.3
    np.testing.assert_allclose(
        model.step(x, u, w), model.A @ x + model.B[:, 0] * u + model.D[:, 0] * w, rtol=1e-15
    )


def test_stepping_a_continuous_model_is_refused():
    with pytest.raises(ValueError, match="discretize_zoh"):
        leader_model(0.5).step(np.zeros(3), 0.0)


def test_discretizing_twice_is_refused():
    with pytest.raises(ValueError, match="already discrete"):
        discretize_zoh(discretize_zoh(leader_model(0.5), 1.0), 1.0)


@pytest.mark.parametrize("sample_time_s", [0.0, -1.0])
def test_non_positive_sample_time_is_refused(sample_time_s):
    with pytest.raises(ValueError, match="sample time must be > 0"):
        discretize_zoh(leader_model(0.5), sample_time_s)


@pytest.mark.parametrize("factory", list(MODELS.values()))
@pytest.mark.parametrize("tau_s", [0.0, -0.5])
def test_non_positive_lag_is_refused(factory, tau_s):
    with pytest.raises(ValueError, match="tau must be > 0"):
        factory(tau_s)


def test_linear_model_is_frozen():
    model = LinearModel(np.eye(3), np.zeros((3, 1)), np.zeros((3, 1)), 1.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.sample_time_s = 2.0  # type: ignore[misc]


def test_time_headway_follower_model_adds_minus_h_a_to_the_error_rate():
    # e = d - d_s - h v_i: e' = (v_{i-1} - v_i) - h a_i.
    model = follower_model(0.5, time_headway_s=1.5)
    np.testing.assert_array_equal(model.A[0], [0.0, 1.0, -1.5])
    np.testing.assert_array_equal(model.A[1:], follower_model(0.5).A[1:])
    with pytest.raises(ValueError, match="time headway"):
        follower_model(0.5, time_headway_s=-1.0)
