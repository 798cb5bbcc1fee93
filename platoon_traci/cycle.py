"""Drive cycles: a speed trace (time_s, speed_mps) that the HDV drives, with its preview."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd


class InputError(ValueError):
    """Bad user input: the CLI prints the message on one line and exits non-zero."""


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

    @classmethod
    def from_csv(cls, path: str | Path) -> DriveCycle:
        """Read a CSV with columns time_s, speed_mps; lines starting with '#' are comments."""
        path = Path(path)
        if not path.is_file():
            raise InputError(f"cycle file not found: {path}")
        try:
            frame = pd.read_csv(path, comment="#")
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
