"""Per-step records of every vehicle and the run summary.

Columns and keys are documented in ``docs/outputs.md``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from platoon_traci.world import VehicleSnapshot

NUMERIC_COLUMNS = (
    "pos_m",
    "x_m",
    "y_m",
    "speed_mps",
    "accel_mps2",
    "u_mps2",
    "gap_m",
    "spacing_error_m",
    "drag_coeff",
    "fuel_rate_lps",
    "fuel_l",
    "solve_time_ms",
)
COLUMNS = (
    "time_s",
    "vehicle_id",
    "role",
    "index",
    "edge_id",
    "lane_index",
    *NUMERIC_COLUMNS,
    "solver_status",
)


def role_of(index: int) -> str:
    return "hdv" if index < 0 else "leader" if index == 0 else "follower"


class Recorder:
    """Column arrays of shape (steps, vehicles), filled in place; vehicle 0 is the HDV."""

    def __init__(self, vehicle_ids: Sequence[str], max_steps: int) -> None:
        self.vehicle_ids = list(vehicle_ids)
        n = len(self.vehicle_ids)
        self._numeric = {c: np.full((max_steps, n), np.nan) for c in NUMERIC_COLUMNS}
        self._time = np.full(max_steps, np.nan)
        self._cycle_speed = np.full(max_steps, np.nan)
        self._lane = np.zeros((max_steps, n), dtype=np.int16)
        self._edge = np.empty((max_steps, n), dtype=object)
        self._status = np.empty((max_steps, n), dtype=object)
        self.steps = 0

    def record(
        self,
        time_s: float,
        snaps: Sequence[VehicleSnapshot],
        gaps: Sequence[float],
        *,
        accel: Sequence[float],
        u: Sequence[float],
        spacing_error: Sequence[float],
        solve_ms: Sequence[float],
        status: Sequence[str],
        cycle_speed: float,
    ) -> None:
        """One step; the fuel columns are filled afterwards over the whole record."""
        k = self.steps
        self._time[k] = time_s
        self._cycle_speed[k] = cycle_speed
        columns = self._numeric
        for j, snap in enumerate(snaps):
            columns["pos_m"][k, j] = snap.pos_m
            columns["x_m"][k, j] = snap.x_m
            columns["y_m"][k, j] = snap.y_m
            columns["speed_mps"][k, j] = snap.speed_mps
            self._lane[k, j] = snap.lane_index
            self._edge[k, j] = snap.edge_id
        for name, values in (
            ("accel_mps2", accel),
            ("u_mps2", u),
            ("gap_m", gaps),
            ("spacing_error_m", spacing_error),
            ("solve_time_ms", solve_ms),
        ):
            columns[name][k, :] = values
        self._status[k, :] = status
        self.steps += 1

    def column(self, name: str) -> np.ndarray:
        return self._numeric[name][: self.steps]

    @property
    def time_s(self) -> np.ndarray:
        return self._time[: self.steps]

    @property
    def cycle_speed(self) -> np.ndarray:
        return self._cycle_speed[: self.steps]

    def to_frame(self) -> pd.DataFrame:
        """Long format: one row per vehicle per step, ordered by time then vehicle."""
        k, n = self.steps, len(self.vehicle_ids)
        index = np.arange(n) - 1
        data: dict[str, Any] = {
            "time_s": np.repeat(self.time_s, n),
            "vehicle_id": np.tile(self.vehicle_ids, k),
            "role": np.tile([role_of(i) for i in index], k),
            "index": np.tile(index, k),
            "edge_id": self._edge[:k].ravel(),
            "lane_index": self._lane[:k].ravel(),
        }
        for name in NUMERIC_COLUMNS:
            data[name] = self._numeric[name][:k].ravel()
        data["solver_status"] = self._status[:k].ravel()
        return pd.DataFrame(data, columns=list(COLUMNS))


def summarize(frame: pd.DataFrame) -> dict[str, Any]:
    """Fuel per truck, average gap, L-infinity spacing errors from a trajectories frame."""
    trucks = frame[frame["index"] >= 0]
    last = trucks.groupby("vehicle_id", sort=False)["fuel_l"].last()
    fuel = {vid: float(v) for vid, v in last.items()}
    fuel["total"] = float(sum(fuel.values()))
    followers = trucks[trucks["index"] >= 1]
    linf = followers.groupby("vehicle_id", sort=False)["spacing_error_m"].apply(
        lambda s: float(s.abs().max())
    )
    return {
        "fuel_l": fuel,
        "avg_gap_m": float(trucks["gap_m"].mean()),
        "linf_spacing_error_m": {vid: float(v) for vid, v in linf.items()},
    }
