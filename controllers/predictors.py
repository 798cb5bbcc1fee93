"""Forecasts of the vehicle ahead over a truck's horizon (``--predictor``).

A truck that has no V2V plan of what it follows (the leader behind the HDV, any truck behind a
vehicle that cut in, a follower whose predecessor's plans stopped arriving) needs that
vehicle's speed at k, k+1, .., k+T. Every leader strategy (eco, eco-plus, dmpc) takes it from
one of these predictors, through ``Observation.preview_speed_mps``:

- ``oracle``: the drive cycle's own preview of the HDV, the paper's assumption (a truck knows
  the HDV's future exactly); anything else (a vehicle that cut in, a predecessor whose plans
  stopped arriving) as ``constant-acceleration``;
- ``constant-speed``: the vehicle ahead holds its measured speed;
- ``constant-acceleration``: it keeps its acceleration, decaying with time constant
  ``accel_decay_s`` (the lead-vehicle extrapolation of production longitudinal MPCs), until
  it stops;
- ``v2v``: what the vehicle ahead broadcasts: a platoon truck's plan; the HDV's CACC message
  (its speed and acceleration), extrapolated as ``constant-acceleration``; without a broadcast,
  ``constant-acceleration`` on the measurements;
- ``ar``: an autoregressive model of the vehicle ahead's accelerations, fitted online by ridge
  regression over its last ``history_s`` seconds, iterated over the horizon.

The predictors are pure: numpy in, numpy out, no SUMO. Each truck owns one, fed at its control
instants with what it measures (or estimates) of the vehicle ahead.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

PREDICTORS = ("oracle", "constant-speed", "constant-acceleration", "v2v", "ar")
"""The predictors by name (``PredictorParams.name``)."""
ROAD_PREDICTOR = "v2v"
"""The default off the paper's scenario: the predictor without the oracle that burnt least per
100 km against the oracle over the motorway and the arterial in ``platoon predictors``
(docs/predictors.md: +2.3 %, constant-acceleration +3.7 %, constant-speed and ar +5.0 %)."""


@dataclass(frozen=True)
class PredictorParams:
    """How a truck forecasts the vehicle ahead (``--predictor``)."""

    name: str = "oracle"
    """One of ``PREDICTORS``."""
    accel_decay_s: float = 3.0
    """Time constant of the acceleration's decay in ``constant-acceleration`` and ``v2v`` [s].
    OPEN CHOICE: lead-vehicle models of ACC MPCs decay the measured acceleration over 1-5 s;
    ``platoon predictors`` measures the choice."""
    history_s: float = 30.0
    """``ar``: the window of past samples the regression is fitted on [s]."""
    ar_order: int = 3
    """``ar``: number of past accelerations each one is regressed on [-]."""
    ridge: float = 1.0
    """``ar``: ridge penalty on the coefficients [(m/s^2)^2 per coefficient]: the larger, the
    closer the forecast stays to ``constant-speed``."""
    max_accel_mps2: float = 3.0
    """Largest acceleration a forecast extrapolates [m/s^2] (a car's, not a race car's)."""
    max_decel_mps2: float = 8.0
    """Largest deceleration a forecast extrapolates [m/s^2] (the safe-gap model's vehicle)."""

    def __post_init__(self) -> None:
        if self.name not in PREDICTORS:
            raise ValueError(
                f"PredictorParams.name must be one of {', '.join(PREDICTORS)}, got {self.name!r}"
            )
        for field_name in ("accel_decay_s", "history_s", "ridge", "max_accel_mps2"):
            value = getattr(self, field_name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"PredictorParams.{field_name} must be > 0, got {value!r}")
        if not (math.isfinite(self.max_decel_mps2) and self.max_decel_mps2 > 0):
            raise ValueError("PredictorParams.max_decel_mps2 must be > 0")
        if not 1 <= self.ar_order <= 20:
            raise ValueError(f"PredictorParams.ar_order must be in [1, 20], got {self.ar_order!r}")
        if self.history_s < 3 * (self.ar_order + 1):
            raise ValueError(
                "PredictorParams.history_s must hold at least three times ar_order + 1 samples "
                f"of 1 s, got {self.history_s!r} s for order {self.ar_order}"
            )

    @property
    def uses_oracle(self) -> bool:
        return self.name == "oracle"


def constant_speed(speed_mps: float, horizon_steps: int) -> np.ndarray:
    """Speeds at k..k+T [m/s]: the measured one held."""
    return np.full(horizon_steps + 1, max(speed_mps, 0.0))


def constant_acceleration(
    speed_mps: float,
    accel_mps2: float,
    horizon_steps: int,
    sample_time_s: float,
    decay_s: float,
) -> np.ndarray:
    """Speeds at k..k+T [m/s] of a vehicle whose acceleration a0 decays as a0 exp(-t / decay):
    v(t) = v0 + a0 decay (1 - exp(-t / decay)), never below 0 (a vehicle that stops stays)."""
    t = sample_time_s * np.arange(horizon_steps + 1)
    speeds = speed_mps + accel_mps2 * decay_s * (1.0 - np.exp(-t / decay_s))
    return np.maximum(speeds, 0.0)


def fit_autoregression(accels: np.ndarray, order: int, ridge: float) -> np.ndarray:
    """Coefficients phi of a_{i+1} = sum_j phi_j a_{i-j} by ridge regression [-], shape
    (order,); zeros (no regression) when there are too few samples. A fitted model whose
    companion matrix has a root outside 0.95 is shrunk inside it: the forecast decays."""
    n = accels.size - order
    if n < order + 1:
        return np.zeros(order)
    # Row i: a_{i+order-1}, .., a_i (newest first); target a_{i+order}.
    rows = np.lib.stride_tricks.sliding_window_view(accels[:-1], order)[:, ::-1]
    target = accels[order:]
    phi = np.linalg.solve(rows.T @ rows + ridge * np.eye(order), rows.T @ target)
    companion = np.zeros((order, order))
    companion[0] = phi
    companion[1:, :-1] = np.eye(order - 1)
    radius = float(np.max(np.abs(np.linalg.eigvals(companion))))
    if radius > 0.95:
        # Scaling phi_j by s^(j+1) scales every root by s.
        phi = phi * (0.95 / radius) ** np.arange(1, order + 1)
    return phi


def autoregressive_forecast(
    speed_mps: float,
    recent_accels: np.ndarray,
    phi: np.ndarray,
    horizon_steps: int,
    sample_time_s: float,
    accel_range: tuple[float, float],
) -> np.ndarray:
    """Speeds at k..k+T [m/s] from the fitted model, started from the newest accelerations
    (``recent_accels``, oldest first, at least ``phi.size`` of them) [m/s^2]."""
    order = phi.size
    window = list(recent_accels[-order:][::-1])  # newest first
    speeds = np.empty(horizon_steps + 1)
    speeds[0] = max(speed_mps, 0.0)
    low, high = accel_range
    for j in range(horizon_steps):
        accel = float(np.clip(np.dot(phi, window), low, high))
        speeds[j + 1] = max(speeds[j] + accel * sample_time_s, 0.0)
        window = [accel, *window[:-1]]
    return speeds


@dataclass(frozen=True)
class AheadState:
    """What a truck knows of the vehicle ahead at a control instant."""

    time_s: float
    """The instant [s]."""
    speed_mps: float
    """Its measured (or estimated) speed [m/s]."""
    accel_mps2: float = math.nan
    """Its estimated acceleration [m/s^2]; NaN: not estimated (the predictors difference the
    speeds)."""
    broadcast_accel_mps2: float = math.nan
    """The acceleration it broadcasts over V2V (the HDV's CACC message) [m/s^2]; NaN: none."""
    key: str = ""
    """Which vehicle it is: a new key starts a new history."""


class Predictor:
    """One truck's forecaster of the vehicle ahead: ``forecast`` at every control instant.

    The history (for differencing and the regression) is kept per vehicle ahead at the control
    period; a new vehicle ahead, or a gap in time, starts it again."""

    def __init__(self, params: PredictorParams, sample_time_s: float) -> None:
        self.params = params
        self.sample_time_s = sample_time_s
        self._capacity = int(round(params.history_s / sample_time_s)) + 1
        self._decay_shapes: dict[int, np.ndarray] = {}
        self.reset()

    def _decay_shape(self, horizon_steps: int) -> np.ndarray:
        """1 - exp(-t / decay) at t = 0, Ts, .., T Ts [-] (``constant_acceleration``),
        computed once per horizon."""
        shape = self._decay_shapes.get(horizon_steps)
        if shape is None:
            decay = self.params.accel_decay_s
            t = self.sample_time_s * np.arange(horizon_steps + 1)
            shape = self._decay_shapes[horizon_steps] = 1.0 - np.exp(-t / decay)
        return shape

    def reset(self) -> None:
        self._key: str | None = None
        self._times: deque[float] = deque(maxlen=self._capacity)
        self._speeds: deque[float] = deque(maxlen=self._capacity)

    def observe(self, ahead: AheadState) -> None:
        """Remember the vehicle ahead at a control instant without forecasting it (a truck
        that has its plan this time)."""
        self._remember(ahead)

    def _remember(self, ahead: AheadState) -> None:
        since = ahead.time_s - self._times[-1] if self._times else math.inf
        if (
            ahead.key != self._key
            or since < 0
            or (math.isfinite(since) and since > 2.5 * self.sample_time_s)
        ):
            self.reset()
            self._key = ahead.key
            since = math.inf
        if since < 0.5 * self.sample_time_s:
            # An off-schedule instant (a replan): the history stays on the control schedule;
            # the forecast starts from this instant's speed.
            return
        self._times.append(ahead.time_s)
        self._speeds.append(ahead.speed_mps)

    def _differenced_accel(self) -> float:
        if len(self._times) < 2:
            return 0.0
        return (self._speeds[-1] - self._speeds[-2]) / (self._times[-1] - self._times[-2])

    def _clip(self, accel_mps2: float) -> float:
        p = self.params
        return min(max(accel_mps2, -p.max_decel_mps2), p.max_accel_mps2)

    def forecast(
        self,
        ahead: AheadState,
        horizon_steps: int,
        oracle_mps: np.ndarray | None = None,
        plan_speed_mps: np.ndarray | None = None,
    ) -> np.ndarray:
        """The vehicle ahead's speeds at k..k+T [m/s], T = ``horizon_steps``.

        ``oracle_mps``: the drive cycle's preview (the HDV only); ``plan_speed_mps``: the
        vehicle ahead's broadcast plan, shifted to now (a platoon truck)."""
        self._remember(ahead)
        p, ts = self.params, self.sample_time_s
        if p.name == "oracle" and oracle_mps is not None:
            return _held(oracle_mps, horizon_steps)
        if p.name == "constant-speed":
            return constant_speed(ahead.speed_mps, horizon_steps)
        if p.name == "v2v" and plan_speed_mps is not None and len(plan_speed_mps):
            out = _held(plan_speed_mps, horizon_steps)
            out[0] = max(ahead.speed_mps, 0.0)
            return out
        if p.name in ("oracle", "constant-acceleration", "v2v"):
            accel = ahead.accel_mps2
            if p.name == "v2v" and math.isfinite(ahead.broadcast_accel_mps2):
                accel = ahead.broadcast_accel_mps2
            if not math.isfinite(accel):
                accel = self._differenced_accel()
            # constant_acceleration, its time shape computed once (the same arithmetic).
            shape = self._decay_shape(horizon_steps)
            speeds = ahead.speed_mps + self._clip(accel) * p.accel_decay_s * shape
            return np.maximum(speeds, 0.0)
        speeds = np.asarray(self._speeds)
        accels = np.diff(speeds) / ts
        phi = fit_autoregression(accels, p.ar_order, p.ridge)
        if accels.size < p.ar_order:
            return constant_speed(ahead.speed_mps, horizon_steps)
        return autoregressive_forecast(
            ahead.speed_mps, accels, phi, horizon_steps, ts, (-p.max_decel_mps2, p.max_accel_mps2)
        )


def _held(profile: np.ndarray, horizon_steps: int) -> np.ndarray:
    """The first T + 1 samples of ``profile`` (a copy), its last one held beyond its end."""
    profile = np.asarray(profile, dtype=float)
    return profile[np.minimum(np.arange(horizon_steps + 1), profile.shape[0] - 1)]
