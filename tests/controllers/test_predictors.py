"""Forecasts of the vehicle ahead (controllers/predictors.py): synthetic lead vehicles whose
future is known in closed form, then the history's bookkeeping and the parameters' checks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.predictors import (
    AheadState,
    Predictor,
    PredictorParams,
    constant_acceleration,
    constant_speed,
    fit_autoregression,
)

TS = 1.0
"""Control period of every test [s]."""


def fed(predictor: Predictor, times_s, speeds_mps, horizon_steps: int = 5, **kwargs) -> np.ndarray:
    """Feeds the predictor one vehicle's (time, speed) samples; the last instant's forecast."""
    out = None
    for t, v in zip(times_s, speeds_mps, strict=True):
        out = predictor.forecast(AheadState(float(t), float(v), **kwargs), horizon_steps)
    return out


def cacc_predictor(**kwargs) -> Predictor:
    """constant-acceleration with the decay made irrelevant over a few seconds: tau = 1e6 s
    bends v0 + a0 t by a0 t^2 / (2 tau) <= 1e-4 m/s for |a0| <= 8, t <= 5 s."""
    return Predictor(PredictorParams(name="constant-acceleration", accel_decay_s=1e6, **kwargs), TS)


# --- closed forms ----------------------------------------------------------------------------


def test_constant_speed_holds_the_measured_speed_over_t_plus_one_samples():
    np.testing.assert_array_equal(constant_speed(20.0, 7), np.full(8, 20.0))
    np.testing.assert_array_equal(constant_speed(-0.3, 2), [0.0, 0.0, 0.0])


def test_constant_acceleration_matches_the_decayed_closed_form_by_hand():
    # v0 = 10, a0 = 2, tau = 3: v(t) = 10 + 6 (1 - exp(-t / 3)), typed in from a calculator.
    speeds = constant_acceleration(10.0, 2.0, 3, 1.0, 3.0)
    np.testing.assert_allclose(
        speeds, [10.0, 11.700812136557, 12.919497285804, 13.792723352971], rtol=1e-12
    )


def test_a_braking_vehicle_stops_and_stays_stopped():
    # v0 = 5, a0 = -4, tau = 3: 5 - 12 (1 - exp(-t / 3)) crosses 0 at t = 3 ln(12 / 7) = 1.617 s.
    speeds = constant_acceleration(5.0, -4.0, 8, 1.0, 3.0)
    assert speeds[0] == 5.0 and 0.0 < speeds[1] < 5.0
    np.testing.assert_array_equal(speeds[2:], 0.0)
    assert np.all(np.diff(speeds) <= 0.0)


def test_constant_acceleration_without_decay_tends_to_v0_plus_a0_t():
    t = np.arange(11.0)
    slow = constant_acceleration(12.0, 0.5, 10, 1.0, 1e6)
    # Deviation a0 t^2 / (2 tau) = 0.5 * 100 / 2e6 = 2.5e-5 at t = 10 s.
    np.testing.assert_allclose(slow, 12.0 + 0.5 * t, atol=1e-4)
    # ... and it is an approach from below: a finite decay always extrapolates less.
    fast = constant_acceleration(12.0, 0.5, 10, 1.0, 3.0)
    assert np.all(fast[1:] < slow[1:])


# --- Predictor: constant-acceleration, oracle, v2v --------------------------------------------


def test_constant_acceleration_differences_the_last_two_speeds_without_an_estimate():
    # A vehicle at exactly 1 m/s^2: v = 10 + t, sampled each 1 s, accel not estimated (NaN).
    out = fed(cacc_predictor(), range(5), [10.0 + t for t in range(5)], horizon_steps=5)
    np.testing.assert_allclose(out, 14.0 + np.arange(6.0), atol=1e-3)


def test_constant_acceleration_prefers_the_estimated_acceleration_to_differencing():
    # The speeds say +1 m/s^2, the estimate says -2 m/s^2: the estimate wins.
    out = fed(cacc_predictor(), range(3), [10.0, 11.0, 12.0], horizon_steps=3, accel_mps2=-2.0)
    np.testing.assert_allclose(out, [12.0, 10.0, 8.0, 6.0], atol=1e-3)


def test_the_extrapolated_acceleration_is_clipped_at_its_limits():
    # +5 m/s^2 is clipped to max_accel 3, -10 m/s^2 to max_decel 8 (then the vehicle stops).
    up = fed(cacc_predictor(), range(5), [10.0 + 5 * t for t in range(5)], horizon_steps=3)
    np.testing.assert_allclose(up, [30.0, 33.0, 36.0, 39.0], atol=1e-3)
    down = fed(cacc_predictor(), range(4), [50.0 - 10 * t for t in range(4)], horizon_steps=4)
    np.testing.assert_allclose(down, [20.0, 12.0, 4.0, 0.0, 0.0], atol=1e-3)
    tight = cacc_predictor(max_accel_mps2=0.5, max_decel_mps2=1.0)
    out = fed(tight, range(3), [10.0, 12.0, 14.0], horizon_steps=2)
    np.testing.assert_allclose(out, [14.0, 14.5, 15.0], atol=1e-3)


def test_oracle_returns_the_preview_and_constant_speed_without_one():
    predictor = Predictor(PredictorParams(name="oracle"), TS)
    preview = np.array([20.0, 21.0, 22.5, 23.0, 23.0, 22.0, 21.0])
    out = predictor.forecast(AheadState(0.0, 19.0), 4, oracle_mps=preview)
    np.testing.assert_array_equal(out, preview[:5])  # the preview as is, not the measurement
    np.testing.assert_array_equal(predictor.forecast(AheadState(1.0, 19.0), 4), np.full(5, 19.0))


def test_v2v_uses_the_plan_with_the_measured_speed_first_and_its_end_held():
    predictor = Predictor(PredictorParams(name="v2v"), TS)
    plan = np.array([18.0, 19.0, 20.0, 21.0])
    out = predictor.forecast(AheadState(0.0, 17.5, accel_mps2=-3.0), 6, plan_speed_mps=plan)
    np.testing.assert_array_equal(out, [17.5, 19.0, 20.0, 21.0, 21.0, 21.0, 21.0])


def test_v2v_without_a_plan_extrapolates_the_broadcast_acceleration():
    predictor = Predictor(PredictorParams(name="v2v", accel_decay_s=1e6), TS)
    # The estimate says -2 m/s^2, the broadcast +1 m/s^2: the broadcast wins.
    ahead = AheadState(0.0, 15.0, accel_mps2=-2.0, broadcast_accel_mps2=1.0)
    np.testing.assert_allclose(predictor.forecast(ahead, 3), [15.0, 16.0, 17.0, 18.0], atol=1e-3)


def test_v2v_without_any_broadcast_falls_back_to_differencing():
    v2v = Predictor(PredictorParams(name="v2v", accel_decay_s=1e6), TS)
    out = fed(v2v, range(4), [20.0, 19.5, 19.0, 18.5], horizon_steps=3)
    np.testing.assert_allclose(out, [18.5, 18.0, 17.5, 17.0], atol=1e-3)


def test_constant_acceleration_ignores_broadcasts():
    predictor = cacc_predictor()
    ahead = AheadState(0.0, 15.0, broadcast_accel_mps2=2.0)
    out = predictor.forecast(ahead, 3, plan_speed_mps=np.array([30.0, 30.0]))
    np.testing.assert_allclose(out, 15.0, atol=1e-12)  # one sample, no estimate: accel 0


# --- Predictor: the history ------------------------------------------------------------------


def test_a_new_vehicle_ahead_starts_a_new_history():
    predictor = cacc_predictor()
    fed(predictor, range(3), [10.0, 11.0, 12.0], key="car")
    out = predictor.forecast(AheadState(3.0, 20.0, key="van"), 3)
    np.testing.assert_allclose(out, 20.0, atol=1e-12)  # not (20 - 12) / 1 = 8 m/s^2 -> 3


def test_a_jump_in_time_beyond_two_and_a_half_periods_starts_a_new_history():
    # 2.4 periods after the last sample: still differenced, (13.4 - 11) / 2.4 = 1 m/s^2.
    kept = fed(cacc_predictor(), [0.0, 1.0, 3.4], [10.0, 11.0, 13.4], horizon_steps=2)
    np.testing.assert_allclose(kept, [13.4, 14.4, 15.4], atol=1e-3)
    # 2.6 periods: a new history of one sample, no acceleration.
    reset = fed(cacc_predictor(), [0.0, 1.0, 3.6], [10.0, 11.0, 13.6], horizon_steps=2)
    np.testing.assert_allclose(reset, 13.6, atol=1e-12)


def test_an_off_schedule_instant_leaves_the_history_on_the_schedule():
    # At 2.2 s (0.2 periods after 2 s) the forecast starts from 13 m/s with the acceleration of
    # the schedule's samples, (12 - 11) / 1 = 1 m/s^2; the 2.2 s sample is not kept.
    out = fed(cacc_predictor(), [0.0, 1.0, 2.0, 2.2], [10.0, 11.0, 12.0, 13.0], horizon_steps=3)
    np.testing.assert_allclose(out, 13.0 + np.arange(4.0), atol=1e-3)
    # The next on-schedule instant differences against the 2 s sample: (14.6 - 12) / 1.
    predictor = cacc_predictor()
    fed(predictor, [0.0, 1.0, 2.0, 2.2], [10.0, 11.0, 12.0, 13.0])
    out = predictor.forecast(AheadState(3.0, 14.6), 1)
    np.testing.assert_allclose(out, [14.6, 14.6 + 2.6], atol=1e-3)


def test_time_going_back_starts_a_new_history():
    predictor = cacc_predictor()
    for t in range(11):
        predictor.forecast(AheadState(float(t), 10.0 + t), 3)
    np.testing.assert_allclose(predictor.forecast(AheadState(0.0, 10.0), 3), 10.0)


def test_the_oracle_is_held_at_its_end_and_copied():
    predictor = Predictor(PredictorParams(name="oracle"), 1.0)
    preview = np.array([20.0, 21.0, 22.0])
    out = predictor.forecast(AheadState(0.0, 19.0), 5, oracle_mps=preview)
    np.testing.assert_array_equal(out, [20, 21, 22, 22, 22, 22])
    out[0] = 0.0
    assert preview[0] == 20.0


# --- Predictor: ar ---------------------------------------------------------------------------

OMEGA = 0.3
"""Angular frequency of the sinusoidal vehicle ahead [rad/s]."""


def sinusoid_speed(t_s):
    """v = 20 + 3 sin(0.3 t) [m/s]: its 1 s speed differences a_i are a sampled sinusoid, so
    a_{i+1} = 2 cos(0.3) a_i - a_{i-1} exactly (an AR(2) with both roots on the unit circle)."""
    return 20.0 + 3.0 * np.sin(OMEGA * np.asarray(t_s, dtype=float))


def ar_predictor(**kwargs) -> Predictor:
    return Predictor(PredictorParams(name="ar", ar_order=2, ridge=1e-6, **kwargs), TS)


def test_fit_autoregression_recovers_the_recurrence_shrunk_inside_radius_095():
    accels = np.diff(sinusoid_speed(np.arange(31.0)))
    phi = fit_autoregression(accels, 2, 1e-6)
    # Exact fit: roots exp(+-0.3 i), radius 1, shrunk by s = 0.95: phi_j -> phi_j s^j.
    np.testing.assert_allclose(phi, [0.95 * 2 * math.cos(OMEGA), -(0.95**2)], atol=1e-4)
    companion = np.array([phi, [1.0, 0.0]])
    assert np.max(np.abs(np.linalg.eigvals(companion))) <= 0.95 + 1e-9


def test_fit_autoregression_leaves_a_stable_model_alone():
    # a_{i+1} = 0.5 a_i - 0.2 a_{i-1} (roots of radius sqrt(0.2) = 0.45), driven by seeded noise.
    rng = np.random.default_rng(7)
    a = np.zeros(400)
    for i in range(2, a.size):
        a[i] = 0.5 * a[i - 1] - 0.2 * a[i - 2] + rng.standard_normal()
    # Least squares on 400 samples: standard error ~ 1 / sqrt(400) = 0.05 per coefficient.
    np.testing.assert_allclose(fit_autoregression(a, 2, 1e-6), [0.5, -0.2], atol=0.15)


def test_fit_autoregression_with_too_few_samples_returns_zeros():
    accels = np.diff(sinusoid_speed(np.arange(6.0)))  # 5 accelerations
    # order 2 needs order + 1 = 3 regression rows, i.e. 2 * order + 1 = 5 samples.
    np.testing.assert_array_equal(fit_autoregression(accels[:4], 2, 1e-6), [0.0, 0.0])
    assert np.all(fit_autoregression(accels, 2, 1e-6) != 0.0)
    np.testing.assert_array_equal(fit_autoregression(accels, 3, 1e-6), np.zeros(3))


def test_ar_forecast_of_an_ar2_vehicle_beats_constant_speed():
    # 30 s of history (t = 0..30), forecast t = 30..35; truth rises from 21.2 to 23.9 m/s.
    out = fed(ar_predictor(), range(31), sinusoid_speed(range(31)), horizon_steps=5)
    truth = sinusoid_speed(30.0 + np.arange(6.0))
    ar_error = np.max(np.abs(out - truth))
    cs_error = np.max(np.abs(constant_speed(float(truth[0]), 5) - truth))
    # Measured: ar 0.218 m/s (the 0.95 shrink damps it), constant speed 3.875 m/s, both at 5 s.
    assert out[0] == pytest.approx(truth[0], abs=1e-12)
    assert ar_error < 0.4
    assert cs_error > 3.5
    assert ar_error < 0.1 * cs_error


def test_ar_with_fewer_accelerations_than_its_order_holds_the_speed():
    predictor = ar_predictor()
    np.testing.assert_array_equal(fed(predictor, [0.0], [15.0], horizon_steps=3), 15.0)
    # 2 accelerations >= order but too few to fit: zero coefficients, the speed held too.
    out = fed(predictor, [1.0, 2.0], [16.0, 18.0], horizon_steps=3)
    np.testing.assert_allclose(out, 18.0, atol=1e-12)


def test_ar_history_restarts_for_a_new_vehicle_ahead():
    predictor = ar_predictor()
    fed(predictor, range(31), sinusoid_speed(range(31)), key="car")
    out = predictor.forecast(AheadState(31.0, 22.0, key="van"), 5)
    np.testing.assert_array_equal(out, np.full(6, 22.0))


def test_ar_history_restarts_after_a_jump_in_time():
    predictor = ar_predictor()
    fed(predictor, range(31), sinusoid_speed(range(31)))
    out = predictor.forecast(AheadState(34.0, 22.0), 5)  # 3 periods after the last sample
    np.testing.assert_array_equal(out, np.full(6, 22.0))


# --- parameters ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"name": "kalman"}, "PredictorParams.name must be one of"),
        ({"accel_decay_s": 0.0}, "accel_decay_s must be > 0"),
        ({"accel_decay_s": -1.0}, "accel_decay_s must be > 0"),
        ({"accel_decay_s": math.nan}, "accel_decay_s must be > 0"),
        ({"ridge": 0.0}, "ridge must be > 0"),
        ({"max_accel_mps2": math.inf}, "max_accel_mps2 must be > 0"),
        ({"max_decel_mps2": 0.0}, "max_decel_mps2 must be > 0"),
        ({"ar_order": 0}, r"ar_order must be in \[1, 20\]"),
        ({"ar_order": 21, "history_s": 100.0}, r"ar_order must be in \[1, 20\]"),
        ({"ar_order": 3, "history_s": 11.0}, "history_s must hold at least"),
    ],
)
def test_bad_predictor_params_are_refused_with_the_field_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        PredictorParams(**kwargs)


def test_the_shortest_history_for_an_order_is_accepted():
    assert PredictorParams(ar_order=3, history_s=12.0).history_s == 12.0


def test_an_off_schedule_instant_does_not_spoil_the_ar_forecast():
    # A replan at 10.3 s once raised the error of the forecast made at 30 s from 0.22 to 1.03
    # m/s (the history's samples were no longer 1 s apart).
    def forecast(replan: bool) -> np.ndarray:
        predictor = Predictor(PredictorParams(name="ar", ar_order=2, ridge=1e-6), 1.0)
        for t in range(11):
            predictor.forecast(AheadState(float(t), float(sinusoid_speed(t))), 5)
        if replan:
            predictor.forecast(AheadState(10.3, float(sinusoid_speed(10.3))), 5)
        for t in range(11, 31):
            out = predictor.forecast(AheadState(float(t), float(sinusoid_speed(t))), 5)
        return out

    truth = sinusoid_speed(30 + np.arange(6.0))
    np.testing.assert_allclose(forecast(True), forecast(False), atol=1e-12)
    assert np.max(np.abs(forecast(True) - truth)) < 0.4
