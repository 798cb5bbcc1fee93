"""Drive cycles: a speed trace (time_s, speed_mps) that the HDV drives, with its preview."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd


class InputError(ValueError):
    """Bad user input: the CLI prints the message on one line and exits non-zero."""


def input_file(path: str | Path, what: str) -> Path:
    """``path`` as a Path when it names a file; else ``InputError`` saying that ``what`` (e.g.
    "cycle file") is a directory or is not found."""
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{what} {path} is a directory, not a file")
    if not path.is_file():
        raise InputError(f"{what} not found: {path}")
    return path


MAX_CYCLE_SPEED_MPS = 100.0
"""Fastest speed a drive cycle may ask of the HDV [m/s] (360 km/h: above any road vehicle's;
a larger value is a unit mistake)."""


@dataclass(frozen=True)
class DriveCycle:
    """A speed trace, linearly interpolated between samples and held after its end."""

    time_s: np.ndarray
    """Sample times [s], strictly increasing, starting at 0."""
    speed_mps: np.ndarray
    """Speeds [m/s], finite and >= 0."""
    name: str = "cycle"

    def __post_init__(self) -> None:
        t, v = self.time_s, self.speed_mps
        if t.ndim != 1 or t.shape != v.shape or t.size < 2:
            raise InputError(f"{self.name}: needs at least two (time_s, speed_mps) samples")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise InputError(
                f"{self.name}: time_s and speed_mps must be numbers (found NaN or inf)"
            )
        if np.any(v < 0):
            raise InputError(
                f"{self.name}: negative speed {v.min():g} m/s at t = {t[np.argmin(v)]:g} s"
            )
        if np.any(np.diff(t) <= 0):
            bad = int(np.argmax(np.diff(t) <= 0))
            raise InputError(
                f"{self.name}: time_s must increase (row {bad + 2}: {t[bad]:g} then {t[bad + 1]:g})"
            )
        if t[0] != 0:
            raise InputError(f"{self.name}: time_s must start at 0, starts at {t[0]:g}")
        if v.max() > MAX_CYCLE_SPEED_MPS:
            raise InputError(
                f"{self.name}: speed {v.max():g} m/s at t = {t[np.argmax(v)]:g} s is above "
                f"{MAX_CYCLE_SPEED_MPS:g} m/s (is the column in km/h?)"
            )
        if v.max() == 0:
            raise InputError(f"{self.name}: the HDV never moves (every speed is 0)")

    @classmethod
    def from_csv(cls, path: str | Path) -> DriveCycle:
        """Read a CSV with columns time_s, speed_mps; lines starting with '#' are comments."""
        if not str(path).strip():
            raise InputError("--cycle is empty: give a shipped cycle's name or a CSV file")
        path = input_file(path, "cycle file")
        try:
            frame = pd.read_csv(path, comment="#")
        except OSError as exc:
            raise InputError(f"cycle file {path} cannot be read: {exc.strerror}") from None
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
            raise InputError(f"cycle file {path} is not a readable CSV: {exc}") from None
        missing = {"time_s", "speed_mps"} - set(frame.columns)
        if missing:
            raise InputError(f"cycle file {path} lacks column(s) {', '.join(sorted(missing))}")
        try:
            t = frame["time_s"].to_numpy(dtype=float)
            v = frame["speed_mps"].to_numpy(dtype=float)
        except ValueError as exc:
            raise InputError(f"cycle file {path} has a non-numeric value: {exc}") from None
        return cls(t, v, name=str(path))

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1])

    @property
    def max_speed_mps(self) -> float:
        return float(self.speed_mps.max())

    @property
    def distance_m(self) -> float:
        """Distance covered over the whole cycle (trapezoid, exact for linear interpolation)."""
        return float(np.trapezoid(self.speed_mps, self.time_s))

    def speed_at(self, time_s: float | np.ndarray) -> np.ndarray | float:
        return np.interp(time_s, self.time_s, self.speed_mps)

    def preview(self, time_s: float, horizon_steps: int, sample_time_s: float) -> np.ndarray:
        """Speeds at t, t + Ts, ..., t + N Ts [m/s] (held after the end of the cycle)."""
        return np.interp(
            time_s + sample_time_s * np.arange(horizon_steps + 1), self.time_s, self.speed_mps
        )

    def preview_behind(
        self,
        time_s: float,
        measured_speed_mps: float,
        horizon_steps: int,
        sample_time_s: float,
        recovery_accel_mps2: float,
        tolerance_mps: float = 1e-3,
    ) -> np.ndarray:
        """The HDV's speeds at t, t + Ts, ..., t + N Ts as the leader expects them [m/s].

        While the HDV drives its cycle this is :meth:`preview`. When traffic holds it below the
        cycle's speed, the preview starts from its measured speed and returns to the cycle at
        ``recovery_accel_mps2`` (the stated assumption: the HDV catches up with its cycle at its
        maximum acceleration as soon as traffic lets it; it does not make up lost distance).
        """
        preview = self.preview(time_s, horizon_steps, sample_time_s)
        if measured_speed_mps >= preview[0] - tolerance_mps:
            return preview
        recovery = measured_speed_mps + recovery_accel_mps2 * sample_time_s * np.arange(
            horizon_steps + 1
        )
        return np.minimum(preview, recovery)

    def distance_at(self, time_s: float | np.ndarray) -> np.ndarray | float:
        """Distance the cycle covers from 0 to ``time_s`` [m] (exact for linear interpolation,
        the last speed held after the end)."""
        t = np.asarray(time_s, dtype=float)
        knots = np.concatenate(
            [
                [0.0],
                np.cumsum(np.diff(self.time_s) * 0.5 * (self.speed_mps[1:] + self.speed_mps[:-1])),
            ]
        )
        inside = np.clip(t, 0.0, self.duration_s)
        k = np.clip(np.searchsorted(self.time_s, inside, side="right") - 1, 0, self.time_s.size - 2)
        t0, v0 = self.time_s[k], self.speed_mps[k]
        v = np.interp(inside, self.time_s, self.speed_mps)
        distance = knots[k] + 0.5 * (v0 + v) * (inside - t0)
        distance = distance + self.speed_mps[-1] * np.maximum(t - self.duration_s, 0.0)
        return float(distance) if distance.ndim == 0 else distance
