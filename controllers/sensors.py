"""Sensor noise on what the controllers measure (``--gap-noise-std``, ``--speed-noise-std``).

Zero-mean Gaussian noise, independent at every control instant and for every quantity, from a
seeded stream: the gap to what a truck follows, its own speed and its predecessor's speed (its
acceleration is the plant's state, not noised). The logged trajectories and the safety layer
keep the exact state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

STREAM = 5087
"""Random stream of the noise (beside the run's seed)."""


MAX_NOISE_STD = 100.0
"""Largest standard deviation of a measurement's noise [m, m/s]: beyond it there is no sensor
left to study (and 1e308 overflows)."""


@dataclass(frozen=True)
class SensorNoiseParams:
    """Standard deviations of the measurement noise."""

    gap_std_m: float = 0.0
    """Of the measured gap [m]."""
    speed_std_mps: float = 0.0
    """Of the measured own and predecessor speeds [m/s]."""
    seed: int = 0
    """Seed of the noise [-]; a run sets it to its scenario's seed (``--seed``)."""

    def __post_init__(self) -> None:
        for name in ("gap_std_m", "speed_std_mps"):
            value = getattr(self, name)
            if not (0 <= value <= MAX_NOISE_STD):
                raise ValueError(
                    f"SensorNoiseParams.{name} must be in [0, {MAX_NOISE_STD:g}], got {value!r}"
                )

    @property
    def silent(self) -> bool:
        return self.gap_std_m == 0.0 and self.speed_std_mps == 0.0


class SensorNoise:
    """Adds the noise to measurements (dataclasses with ``gap_m``, ``speed_mps`` and
    ``predecessor_speed_mps`` fields); speeds stay >= 0."""

    def __init__(self, params: SensorNoiseParams) -> None:
        self.params = params
        self.reset()

    def reset(self) -> None:
        self._rng = np.random.default_rng([self.params.seed, STREAM])

    def draws(self, n: int) -> np.ndarray:
        """Standard normal draws for ``n`` measurements at once, shape (n, 3): (gap, own speed,
        predecessor speed) each; the same stream as ``n`` calls of ``measure``."""
        return self._rng.standard_normal((n, 3))

    def noisy(
        self, gap_m: float, speed_mps: float, predecessor_speed_mps: float, draw
    ) -> tuple[float, float, float]:
        """The gap [m], own speed and predecessor speed [m/s] with the noise of one ``draws``
        row; speeds stay >= 0, and nothing measured (NaN: no vehicle in sensor range) stays
        NaN."""
        p = self.params
        gap, own, other = draw
        ahead = predecessor_speed_mps + p.speed_std_mps * other
        return (
            gap_m + p.gap_std_m * gap,
            max(0.0, speed_mps + p.speed_std_mps * own),
            ahead if math.isnan(ahead) else max(0.0, ahead),
        )

    def measure(self, measurement):
        if self.params.silent:
            return measurement
        gap, speed, predecessor = self.noisy(
            measurement.gap_m,
            measurement.speed_mps,
            measurement.predecessor_speed_mps,
            self._rng.standard_normal(3),
        )
        return replace(measurement, gap_m=gap, speed_mps=speed, predecessor_speed_mps=predecessor)
