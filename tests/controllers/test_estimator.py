"""The Kalman filter of a truck and the vehicle ahead (controllers/estimator.py): its model
against closed forms and a quadrature, its error statistics against injected, seeded noise,
then the restart, the V2V fusion and the parameters' checks."""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest
import scipy.linalg

from controllers.estimator import (
    ACCEL,
    ACCEL_AHEAD,
    GAP,
    SPEED,
    SPEED_AHEAD,
    EstimatorParams,
    KalmanEstimator,
    discretise,
)

PARAMS = EstimatorParams(kind="kalman")
STEP_S = 0.1
"""Filter step of every test (the SUMO step) [s]."""
GAP_STD_M, SPEED_STD_MPS = 0.5, 0.2
"""Injected measurement noise [m], [m/s]."""


def model_from_the_docstring(params: EstimatorParams) -> tuple[np.ndarray, np.ndarray]:
    """(A, Qc) typed in from the module docstring: d' = v_p - v, v' = a, v_p' = a_p, each
    acceleration a Singer process a' = -a / tau + w with E[w w] = 2 sigma^2 / tau."""
    tau, tau_p = params.own_accel_time_s, params.ahead_accel_time_s
    A = np.array(
        [
            [0.0, -1.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0 / tau, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, 0.0, -1.0 / tau_p],
        ]
    )
    Qc = np.diag([0.0, 0.0, 2 * params.own_accel_std_mps2**2 / tau, 0.0, 0.0])
    Qc[4, 4] = 2 * params.ahead_accel_std_mps2**2 / tau_p
    return A, Qc


# --- the discrete model ----------------------------------------------------------------------


def test_transition_matches_the_closed_form_of_the_kinematics():
    F, _ = discretise(PARAMS, STEP_S)
    h, tau, tau_p = STEP_S, PARAMS.own_accel_time_s, PARAMS.ahead_accel_time_s

    def speed_from_accel(tau_s):  # int_0^h exp(-s / tau) ds
        return tau_s * (1 - math.exp(-h / tau_s))

    def gap_from_accel(tau_s):  # int_0^h tau (1 - exp(-s / tau)) ds
        return tau_s * h - tau_s**2 * (1 - math.exp(-h / tau_s))

    expected = np.eye(5)
    expected[GAP, SPEED], expected[GAP, SPEED_AHEAD] = -h, h
    expected[GAP, ACCEL] = -gap_from_accel(tau)
    expected[GAP, ACCEL_AHEAD] = gap_from_accel(tau_p)
    expected[SPEED, ACCEL] = speed_from_accel(tau)
    expected[ACCEL, ACCEL] = math.exp(-h / tau)
    expected[SPEED_AHEAD, ACCEL_AHEAD] = speed_from_accel(tau_p)
    expected[ACCEL_AHEAD, ACCEL_AHEAD] = math.exp(-h / tau_p)
    np.testing.assert_allclose(F, expected, rtol=1e-12, atol=1e-15)


def test_process_noise_of_the_own_vehicle_matches_singers_closed_form():
    # Singer (1970) for (v, a), q = 2 sigma^2 / tau, e = exp(-h / tau), e2 = exp(-2 h / tau).
    _, Q = discretise(PARAMS, STEP_S)
    h, tau, sigma = STEP_S, PARAMS.own_accel_time_s, PARAMS.own_accel_std_mps2
    q, e, e2 = 2 * sigma**2 / tau, math.exp(-h / tau), math.exp(-2 * h / tau)
    assert Q[ACCEL, ACCEL] == pytest.approx(sigma**2 * (1 - e2), rel=1e-12)
    assert Q[SPEED, ACCEL] == pytest.approx(
        q * tau * (tau * (1 - e) - tau / 2 * (1 - e2)), rel=1e-9
    )
    assert Q[SPEED, SPEED] == pytest.approx(
        q * tau**2 * (h - 2 * tau * (1 - e) + tau / 2 * (1 - e2)), rel=1e-7
    )
    # The two vehicles' accelerations are independent: no own-ahead coupling but via the gap.
    assert Q[SPEED, SPEED_AHEAD] == Q[ACCEL, ACCEL_AHEAD] == 0.0


def test_process_noise_matches_a_quadrature_of_the_continuous_model():
    # Q = int_0^h expm(A s) Qc expm(A s)^T ds by 20-point Gauss-Legendre, not Van Loan: the
    # integrand is a sum of exponentials of rates <= 2 / tau, so for h <= 1 s the rule is exact
    # to rounding.
    A, Qc = model_from_the_docstring(PARAMS)
    nodes, weights = np.polynomial.legendre.leggauss(20)
    for h in (0.1, 1.0):
        reference = np.zeros((5, 5))
        for node, weight in zip(nodes, weights, strict=True):
            phi = scipy.linalg.expm(A * h * (node + 1) / 2)
            reference += weight * h / 2 * phi @ Qc @ phi.T
        F, Q = discretise(PARAMS, h)
        np.testing.assert_allclose(F, scipy.linalg.expm(A * h), rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(Q, reference, rtol=1e-9, atol=1e-15)


def test_process_noise_is_symmetric_positive_semidefinite():
    for h in (1e-3, 0.1, 1.0, 10.0):
        _, Q = discretise(PARAMS, h)
        np.testing.assert_allclose(Q, Q.T, rtol=0, atol=1e-12 * np.abs(Q).max())
        assert np.linalg.eigvalsh((Q + Q.T) / 2).min() >= -1e-12 * np.abs(Q).max()


def test_process_noise_vanishes_as_the_step_shrinks():
    _, Qc = model_from_the_docstring(PARAMS)
    norms = [np.abs(discretise(PARAMS, h)[1]).max() for h in (1e-1, 1e-2, 1e-3, 1e-4)]
    assert all(later < earlier for earlier, later in zip(norms, norms[1:], strict=False))
    # To first order Q = Qc h (the white noise's own intensity), the rest is O(h^2).
    h = 1e-5
    np.testing.assert_allclose(discretise(PARAMS, h)[1] / h, Qc, atol=1e-4 * Qc.max())
    F0, Q0 = discretise(PARAMS, 0.0)
    np.testing.assert_array_equal(F0, np.eye(5))
    np.testing.assert_array_equal(Q0, np.zeros((5, 5)))


# --- error statistics ------------------------------------------------------------------------


def two_vehicles(duration_s: float = 300.0) -> tuple[np.ndarray, np.ndarray]:
    """Times [s] and the exact states (gap, v, a, v_p, a_p) of a truck at
    v = 20 + 1.5 sin(0.2 t - 0.5) behind a vehicle at v_p = 20 + 2 sin(0.2 t), the gap
    integrated in closed form from 30 m."""
    t = STEP_S * np.arange(int(round(duration_s / STEP_S)) + 1)
    v_p, a_p = 20 + 2 * np.sin(0.2 * t), 0.4 * np.cos(0.2 * t)
    v, a = 20 + 1.5 * np.sin(0.2 * t - 0.5), 0.3 * np.cos(0.2 * t - 0.5)
    gap = 30 + 10 * (1 - np.cos(0.2 * t)) - 7.5 * (math.cos(0.5) - np.cos(0.2 * t - 0.5))
    return t, np.stack([gap, v, a, v_p, a_p], axis=1)


def measured(truth: np.ndarray, seed: int) -> np.ndarray:
    """(gap, v, a, v_p) with seeded Gaussian noise on the gap and speeds, the IMU exact."""
    rng = np.random.default_rng(seed)
    noise = rng.standard_normal((truth.shape[0], 4)) * [GAP_STD_M, SPEED_STD_MPS, 0, SPEED_STD_MPS]
    return truth[:, [GAP, SPEED, ACCEL, SPEED_AHEAD]] + noise


def filtered(z: np.ndarray, broadcasts=None, every: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """Estimates after each step; with ``broadcasts`` (v_p, a_p rows) fused every ``every``
    steps, also the estimates just before each fusion (NaN elsewhere)."""
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    out, before = np.empty((z.shape[0], 5)), np.full((z.shape[0], 5), np.nan)
    for k, row in enumerate(z):
        estimator.update(*row, key="hdv")
        if broadcasts is not None and k % every == 0:
            before[k] = estimator.estimate()
            estimator.fuse_broadcast(*broadcasts[k])
        out[k] = estimator.estimate()
    return out, before


BURN_IN_S = 20.0


@pytest.fixture(scope="module")
def noisy_run() -> dict[str, np.ndarray]:
    t, truth = two_vehicles()
    z = measured(truth, seed=2024)
    estimates, _ = filtered(z)
    error = (estimates - truth)[t >= BURN_IN_S]
    return {
        "rms": np.sqrt(np.mean(error**2, axis=0)),
        "bias": error.mean(axis=0),
        "raw_rms": np.sqrt(np.mean(((z - truth[:, :4])[t >= BURN_IN_S]) ** 2, axis=0)),
        "estimates": estimates[t >= BURN_IN_S],
        "truth": truth[t >= BURN_IN_S],
    }


def test_the_injected_noise_has_the_stated_statistics(noisy_run):
    # 2800 samples: the sample std is within ~3 % (3 sigma of sqrt(1 / 2N)) of the true one.
    np.testing.assert_allclose(
        noisy_run["raw_rms"][[GAP, SPEED, SPEED_AHEAD]],
        [GAP_STD_M, SPEED_STD_MPS, SPEED_STD_MPS],
        rtol=0.05,
    )


def test_filtered_gap_and_own_speed_errors_are_a_fraction_of_the_noise(noisy_run):
    # Measured (seed 2024; seeds 0-7 in brackets): gap RMS 0.112 m [0.097-0.117], 0.22 of the
    # 0.5 m noise; own speed 0.027 m/s [0.023-0.031], 0.13 of 0.2 m/s. Bounds: 0.3 and 0.2 of
    # the noise std (>= 28 % margin over the worst seed).
    rms = noisy_run["rms"]
    assert rms[GAP] < 0.3 * GAP_STD_M
    assert rms[SPEED] < 0.2 * SPEED_STD_MPS


def test_filtered_speed_ahead_error_is_below_the_noise(noisy_run):
    # Measured: 0.120 m/s [0.120-0.129], i.e. 0.60-0.64 of the 0.2 m/s noise, not below half
    # of it: the default ahead_accel_std (1.5 m/s^2 over 2 s) lets the speed ahead move fast,
    # so the filter leans on the radar. Bound 0.75 of the noise std (>= 16 % margin), and the
    # filter's own steady-state posterior std (0.137 m/s: a smooth truth is no harder than the
    # model's).
    assert noisy_run["rms"][SPEED_AHEAD] < 0.75 * SPEED_STD_MPS
    assert noisy_run["rms"][SPEED_AHEAD] < 0.137


def test_filtered_errors_have_little_bias(noisy_run):
    # Measured: gap -0.014 m [|mean| <= 0.023], speeds <= 0.007 m/s, accel ahead <= 0.0012
    # m/s^2; the errors are correlated over ~1 s, so 2800 samples give a standard error of
    # ~0.01 m on the gap. Bounds ~2x the worst seed.
    bias = noisy_run["bias"]
    assert abs(bias[GAP]) < 0.05
    assert abs(bias[SPEED]) < 0.025
    assert abs(bias[SPEED_AHEAD]) < 0.025
    assert abs(bias[ACCEL_AHEAD]) < 0.02


def test_the_acceleration_ahead_is_estimated_far_better_than_by_differencing(noisy_run):
    # Differencing speeds with 0.2 m/s noise over 0.1 s: RMS 0.2 sqrt(2) / 0.1 = 2.83 m/s^2.
    # Measured: 0.343 m/s^2 [0.343-0.368] (the filter's posterior std says 0.70), more than
    # the true signal's own RMS, 0.28: the default tuning makes the raw estimate noisy. Bound
    # 0.45. Its 1 s centred mean tracks the true 0.4 cos(0.2 t) within 0.112 [0.105-0.120];
    # bound 0.2.
    estimate, truth = noisy_run["estimates"][:, ACCEL_AHEAD], noisy_run["truth"][:, ACCEL_AHEAD]
    assert noisy_run["rms"][ACCEL_AHEAD] < 0.45
    smoothed = np.convolve(estimate, np.ones(10) / 10, mode="valid")
    centred_truth = truth[4:-5]
    assert np.sqrt(np.mean((smoothed - centred_truth) ** 2)) < 0.2


def test_without_noise_the_filter_tracks_the_smooth_motion_closely():
    # The model's only mismatch is the accelerations' decay toward 0. Measured max errors after
    # 20 s: gap 0.0008 m, speeds 0.0009 and 0.0066 m/s, accel ahead 0.050 m/s^2.
    t, truth = two_vehicles(60.0)
    estimates, _ = filtered(truth[:, [GAP, SPEED, ACCEL, SPEED_AHEAD]])
    error = np.abs(estimates - truth)[t >= BURN_IN_S].max(axis=0)
    np.testing.assert_array_less(error, [0.005, 0.005, 0.005, 0.02, 0.1])


def test_error_covariance_matches_the_steady_state_posterior_on_its_own_model():
    # Simulated from (F, Q) itself, with the R the filter assumes, the error covariance must be
    # the DARE's posterior. Measured over seeds 0-7 (10000 steps): ratios 0.93-1.15 (the gap's
    # error is the slowest, so the noisiest); bounds 0.75-1.3.
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    F, Q = estimator.F, estimator.Q
    eigenvalues, vectors = np.linalg.eigh(Q)
    root_q = vectors * np.sqrt(np.clip(eigenvalues, 0.0, None))
    r_std = np.array([GAP_STD_M, SPEED_STD_MPS, PARAMS.accel_std_mps2, SPEED_STD_MPS])
    rng = np.random.default_rng(3)
    steps = 10_000
    w = rng.standard_normal((steps, 5)) @ root_q.T
    v = rng.standard_normal((steps, 4)) * r_std
    # Linear filter: the error does not depend on the state; speeds start at 1000 m/s so their
    # random walk (std sqrt(2 sigma^2 tau t) = 95 m/s ahead over 1000 s) never reaches
    # estimate()'s clip at 0.
    x = np.array([30.0, 1000.0, 0.0, 1000.0, 0.0])
    errors = np.empty((steps, 5))
    for k in range(steps):
        x = F @ x + w[k]
        estimator.update(*(x[[GAP, SPEED, ACCEL, SPEED_AHEAD]] + v[k]))
        errors[k] = estimator.estimate() - x
    H = np.eye(5)[[GAP, SPEED, ACCEL, SPEED_AHEAD]]
    # The posterior from the prior by the textbook formula, not through the gain's code.
    P = estimator.prior_covariance
    S = H @ P @ H.T + np.diag(r_std**2)
    posterior = P - P @ H.T @ np.linalg.inv(S) @ H @ P
    ratio = np.mean(errors[100:] ** 2, axis=0) / np.diag(posterior)
    assert np.all((ratio > 0.75) & (ratio < 1.3)), ratio


def test_the_prior_covariance_solves_the_filter_riccati_equation():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    F, Q, P = estimator.F, estimator.Q, estimator.prior_covariance
    H = np.eye(5)[[GAP, SPEED, ACCEL, SPEED_AHEAD]]
    R = np.diag([GAP_STD_M**2, SPEED_STD_MPS**2, PARAMS.accel_std_mps2**2, SPEED_STD_MPS**2])
    # One more predict-update cycle of the covariance returns it unchanged.
    posterior = P - P @ H.T @ np.linalg.solve(H @ P @ H.T + R, H @ P)
    np.testing.assert_allclose(F @ posterior @ F.T + Q, P, rtol=1e-8, atol=1e-12)
    # The steady-state error dynamics (I - K H) F are stable.
    closed_loop = (np.eye(5) - estimator.sensor_gain @ H) @ F
    assert np.max(np.abs(np.linalg.eigvals(closed_loop))) < 1.0


def test_the_broadcast_gain_weighs_the_broadcast_against_the_posterior():
    # A broadcast comes after the step's sensor update, so it is weighed against the posterior
    # (not the prior) covariance, with the V2V uncertainties as R.
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    P = estimator.prior_covariance
    H = np.eye(5)[[GAP, SPEED, ACCEL, SPEED_AHEAD]]
    R = np.diag([GAP_STD_M**2, SPEED_STD_MPS**2, PARAMS.accel_std_mps2**2, SPEED_STD_MPS**2])
    posterior = P - P @ H.T @ np.linalg.inv(H @ P @ H.T + R) @ H @ P
    Hb = np.eye(5)[[SPEED_AHEAD, ACCEL_AHEAD]]
    Rb = np.diag([PARAMS.v2v_speed_std_mps**2, PARAMS.v2v_accel_std_mps2**2])
    expected = posterior @ Hb.T @ np.linalg.inv(Hb @ posterior @ Hb.T + Rb)
    np.testing.assert_allclose(estimator.broadcast_gain, expected, rtol=1e-9, atol=1e-15)


def test_measurement_noise_below_the_floors_is_raised_to_them():
    floor = KalmanEstimator(PARAMS, STEP_S, PARAMS.gap_std_floor_m, PARAMS.speed_std_floor_mps)
    below = KalmanEstimator(PARAMS, STEP_S, 0.0, 0.0)
    np.testing.assert_array_equal(below.sensor_gain, floor.sensor_gain)
    above = KalmanEstimator(PARAMS, STEP_S, 2 * PARAMS.gap_std_floor_m, 0.0)
    assert above.sensor_gain[GAP, 0] < floor.sensor_gain[GAP, 0]


# --- first update, restart, clipping ---------------------------------------------------------


def test_the_first_update_starts_the_estimate_at_the_measurement():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    assert not estimator.ready
    estimator.update(31.0, 19.0, 0.2, 21.0, key="car")
    assert estimator.ready
    np.testing.assert_array_equal(estimator.estimate(), [31.0, 19.0, 0.2, 21.0, 0.0])


def steady(estimator: KalmanEstimator, steps: int = 200, key: object = "car") -> None:
    """Both vehicles at 20 m/s, 30 m apart, measured without noise."""
    for _ in range(steps):
        estimator.update(30.0, 20.0, 0.0, 20.0, key=key)


def test_a_new_vehicle_ahead_restarts_its_part_of_the_estimate_from_the_measurement():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    steady(estimator)
    estimator.update(10.0, 20.0, 0.0, 15.0, key="van")  # a cut-in, 10 m ahead at 15 m/s
    # The own part's innovations are 0, so nothing moves the restarted part off the measurement.
    np.testing.assert_allclose(estimator.estimate(), [10.0, 20.0, 0.0, 15.0, 0.0], atol=1e-9)
    # The same measurement under the old key is only weighed in: the gap stays near 30 m.
    same_key = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    steady(same_key)
    same_key.update(10.0, 20.0, 0.0, 15.0, key="car")
    assert same_key.estimate()[GAP] > 25.0


def test_a_restart_under_noise_lands_within_the_own_speeds_leak_of_the_measured_gap():
    # The gain's gap row takes ~0.04 of the own speed's innovation (0.2 m/s noise): measured
    # max |gap - measured gap| over 30 restarts 0.023 m (std 0.009; seeds 0-3: <= 0.023);
    # bound 0.06, against the 10 m jump that each restart makes. The speed ahead: <= 0.0003.
    t, truth = two_vehicles()
    z = measured(truth, seed=11)
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    deviations = []
    for k, row in enumerate(z):
        key = k // 100  # a different vehicle every 10 s, alternately 10 m further away
        gap = row[0] + 10.0 * (key % 2)
        estimator.update(gap, *row[1:], key=key)
        if k > 0 and k % 100 == 0:
            deviations.append(estimator.estimate()[GAP] - gap)
            assert estimator.estimate()[SPEED_AHEAD] == pytest.approx(row[3], abs=0.005)
    assert len(deviations) == 30
    assert np.max(np.abs(deviations)) < 0.06


def test_estimated_speeds_are_never_negative():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    estimator.update(5.0, -0.3, 0.0, -0.4)
    assert estimator.estimate()[SPEED] == 0.0 and estimator.estimate()[SPEED_AHEAD] == 0.0
    rng = np.random.default_rng(5)
    for _ in range(300):  # both stopped, the radar and wheels noisy around 0
        noise = rng.standard_normal(3)
        estimator.update(5.0 + 0.5 * noise[0], 0.2 * noise[1], 0.0, 0.2 * noise[2])
        assert estimator.estimate()[SPEED] >= 0.0
        assert estimator.estimate()[SPEED_AHEAD] >= 0.0


def test_estimate_before_the_first_update_says_what_to_call():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    with pytest.raises(RuntimeError, match="before the first update"):
        estimator.estimate()
    estimator.fuse_broadcast(20.0, 0.0)  # nothing to fuse into yet: ignored
    assert not estimator.ready
    estimator.update(30.0, 20.0, 0.0, 20.0)
    estimator.reset()
    with pytest.raises(RuntimeError, match="before the first update"):
        estimator.estimate()


# --- V2V fusion ------------------------------------------------------------------------------


def test_a_broadcast_pulls_the_speed_ahead_toward_it():
    estimator = KalmanEstimator(PARAMS, STEP_S, GAP_STD_M, SPEED_STD_MPS)
    steady(estimator)
    estimator.fuse_broadcast(21.0, 0.0)
    once = estimator.estimate()
    assert 20.0 < once[SPEED_AHEAD] < 21.0
    # (A speed above the estimate also raises the acceleration ahead: its gain row is 0.41.)
    assert once[ACCEL_AHEAD] > 0.0
    estimator.reset()
    steady(estimator)
    estimator.fuse_broadcast(20.0, 0.5)
    assert 0.0 < estimator.estimate()[ACCEL_AHEAD] < 0.5
    estimator.fuse_broadcast(21.0, 0.5)
    # Fused again and again (no time passing), the estimate converges to what is broadcast.
    for _ in range(100):
        estimator.fuse_broadcast(21.0, 0.5)
    np.testing.assert_allclose(estimator.estimate()[[SPEED_AHEAD, ACCEL_AHEAD]], [21.0, 0.5])


def test_exact_broadcasts_cut_the_ahead_errors_at_the_fusion_instants():
    # Broadcasts of the exact speed and acceleration ahead at 1 Hz. Measured (seed 2024 noise):
    # speed ahead RMS 0.122 -> 0.043 m/s, accel ahead 0.346 -> 0.044 m/s^2 across a fusion
    # (seeds 0-7: after/before <= 0.37 and <= 0.14); bound: at most half.
    t, truth = two_vehicles()
    z = measured(truth, seed=2024)
    estimates, before = filtered(z, broadcasts=truth[:, [SPEED_AHEAD, ACCEL_AHEAD]], every=10)
    fused = (t >= BURN_IN_S) & ~np.isnan(before[:, 0])
    rms_before = np.sqrt(np.mean((before - truth)[fused] ** 2, axis=0))
    rms_after = np.sqrt(np.mean((estimates - truth)[fused] ** 2, axis=0))
    assert rms_after[SPEED_AHEAD] < 0.5 * rms_before[SPEED_AHEAD]
    assert rms_after[ACCEL_AHEAD] < 0.5 * rms_before[ACCEL_AHEAD]


# --- parameters ------------------------------------------------------------------------------

POSITIVE_FIELDS = [f.name for f in fields(EstimatorParams) if f.name != "kind"]


def test_every_positive_field_is_checked():
    assert len(POSITIVE_FIELDS) == 9


@pytest.mark.parametrize("name", POSITIVE_FIELDS)
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf])
def test_bad_estimator_params_are_refused_with_the_field_named(name, value):
    with pytest.raises(ValueError, match=f"EstimatorParams.{name} must be > 0"):
        EstimatorParams(**{name: value})


def test_an_unknown_estimator_is_refused():
    with pytest.raises(ValueError, match="EstimatorParams.kind must be one of none, kalman"):
        EstimatorParams(kind="ekf")
    assert EstimatorParams(kind="kalman").filtering and not EstimatorParams().filtering
