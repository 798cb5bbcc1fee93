"""Per-step records of every vehicle and the run summary.

Columns and keys are documented in ``docs/outputs.md``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
import psutil

from outputs.schema import TRAJECTORY_COLUMN_NAMES
from platoon_traci.cycle import InputError
from platoon_traci.safety_measures import safety_measures
from platoon_traci.world import VehicleSnapshot

NUMERIC_COLUMNS = (
    "pos_m",
    "x_m",
    "y_m",
    "grade",
    "speed_mps",
    "accel_mps2",
    "u_mps2",
    "gap_m",
    "safe_gap_m",
    "spacing_error_m",
    "drag_coeff",
    "fuel_rate_lps",
    "fuel_l",
    "solve_time_ms",
)
TEXT_COLUMNS = ("edge_id", "predecessor_id", "follow_mode", "solver_status")
COLUMNS = TRAJECTORY_COLUMN_NAMES
"""Columns of trajectories.csv, in order (``outputs.schema``)."""
EVENT_COLUMNS = ("time_s", "vehicle_id", "kind", "detail")
EVENT_KINDS = (
    "lane_change",
    "cut_in",
    "cut_out",
    "split",
    "signal_split",
    "signal_rejoin",
    "red_light",
    "red_light_stop",
    "short_time_gap",
    "close_gap",
    "ttc",
    "safety_override",
    "sumo_override",
    "solver_fallback",
    "v2v_degraded",
    "v2v_restored",
    "collision",
    "teleport",
    # A fleet's platoon manager (controllers.formation.FORMATION_EVENTS); "split" is above.
    "catch_up",
    "join",
    "merge",
    "join_aborted",
    "join_refused",
    "leader_handover",
    "sumo_lane_change",
)
"""Kinds of ``events.csv`` rows, documented in docs/outputs.md."""


RECORD_BYTES_PER_VEHICLE_STEP = 1024
"""Peak memory a run's records take per recorded vehicle and step [B]: the recorder's arrays,
the long trajectories frame and the summary's copies of it. Measured: about 300 B per vehicle
and step (ideal world, 600 s and 300 s of US06, tracemalloc); rounded up for what pandas and
the CSV writer add."""


def records_bytes(n_vehicles: int, n_steps: int) -> int:
    """Memory the records of ``n_steps`` steps of ``n_vehicles`` vehicles need [B]."""
    return RECORD_BYTES_PER_VEHICLE_STEP * n_vehicles * n_steps


def check_records_fit(n_vehicles: int, n_steps: int, step_length_s: float) -> None:
    """Raise ``InputError`` (before anything runs) when the records of the run would not fit
    in the memory available now.

    Raises
    ------
    InputError
        Naming the steps, the memory needed and the memory available.
    """
    needed = records_bytes(n_vehicles, n_steps)
    available = psutil.virtual_memory().available
    if needed > available:
        raise InputError(
            f"{n_steps} steps of {step_length_s:g} s ({n_steps * step_length_s:g} s simulated) "
            f"x {n_vehicles} vehicles need about {_size(needed)} of memory for the records, "
            f"{_size(available)} are available: shorten --duration or lengthen --step-length"
        )


def _size(n_bytes: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if n_bytes < 1024 or unit == "TiB":
            return f"{n_bytes:.3g} {unit}" if unit != "B" else f"{n_bytes:.0f} B"
        n_bytes /= 1024
    raise AssertionError  # unreachable


def role_of(index: int) -> str:
    return "hdv" if index < 0 else "leader" if index == 0 else "follower"


class Recorder:
    """Column arrays of shape (steps, vehicles), filled in place; vehicle 0 is the HDV."""

    def __init__(self, vehicle_ids: Sequence[str], max_steps: int) -> None:
        self.vehicle_ids = list(vehicle_ids)
        n = len(self.vehicle_ids)
        self._numeric = {c: np.full((max_steps, n), np.nan) for c in NUMERIC_COLUMNS}
        self._text = {c: np.full((max_steps, n), "", dtype=object) for c in TEXT_COLUMNS}
        self._time = np.full(max_steps, np.nan)
        self._cycle_speed = np.full(max_steps, np.nan)
        self._lane = np.zeros((max_steps, n), dtype=np.int16)
        self.steps = 0

    def record(
        self,
        time_s: float,
        snaps: Sequence[VehicleSnapshot],
        gaps: Sequence[float],
        *,
        safe_gaps: Sequence[float],
        grade: Sequence[float],
        accel: Sequence[float],
        u: Sequence[float],
        spacing_error: Sequence[float],
        solve_ms: Sequence[float],
        status: Sequence[str],
        predecessor: Sequence[str],
        follow_mode: Sequence[str],
        cycle_speed: float,
    ) -> None:
        """One step; the fuel columns are filled afterwards over the whole record."""
        k = self.steps
        self._time[k] = time_s
        self._cycle_speed[k] = cycle_speed
        columns = self._numeric
        edge = self._text["edge_id"]
        for j, snap in enumerate(snaps):
            columns["pos_m"][k, j] = snap.pos_m
            columns["x_m"][k, j] = snap.x_m
            columns["y_m"][k, j] = snap.y_m
            columns["speed_mps"][k, j] = snap.speed_mps
            self._lane[k, j] = snap.lane_index
            edge[k, j] = snap.edge_id
        for name, values in (
            ("grade", grade),
            ("accel_mps2", accel),
            ("u_mps2", u),
            ("gap_m", gaps),
            ("safe_gap_m", safe_gaps),
            ("spacing_error_m", spacing_error),
            ("solve_time_ms", solve_ms),
        ):
            columns[name][k, :] = values
        self._text["solver_status"][k, :] = status
        self._text["predecessor_id"][k, :] = predecessor
        self._text["follow_mode"][k, :] = follow_mode
        self.steps += 1

    def column(self, name: str) -> np.ndarray:
        return self._numeric[name][: self.steps]

    def text_column(self, name: str) -> np.ndarray:
        return self._text[name][: self.steps]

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
            "role": np.tile([role_of(int(i)) for i in index], k),
            "index": np.tile(index, k),
            "lane_index": self._lane[:k].ravel(),
        }
        for name in NUMERIC_COLUMNS:
            data[name] = self._numeric[name][:k].ravel()
        for name in TEXT_COLUMNS:
            data[name] = self._text[name][:k].ravel()
        return pd.DataFrame(data, columns=list(COLUMNS))


class EventLog:
    """Events of a run (``EVENT_KINDS``), in the order they happened."""

    def __init__(self) -> None:
        self.rows: list[tuple[float, str, str, str]] = []

    def add(self, time_s: float, vehicle_id: str, kind: str, detail: str = "") -> None:
        if kind not in EVENT_KINDS:
            raise ValueError(f"unknown event kind {kind!r}")
        self.rows.append((time_s, vehicle_id, kind, detail))

    def count(self, kind: str) -> int:
        return sum(1 for row in self.rows if row[2] == kind)

    def extend(self, rows: Sequence[tuple[float, str, str, str]]) -> None:
        """Add events found after the run; every row stays in time order (ties keep the order
        they were added in)."""
        for _, _, kind, _ in rows:
            if kind not in EVENT_KINDS:
                raise ValueError(f"unknown event kind {kind!r}")
        self.rows = sorted([*self.rows, *rows], key=lambda row: row[0])

    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows, columns=list(EVENT_COLUMNS))


def summarize(frame: pd.DataFrame) -> dict[str, Any]:
    """Fuel per truck, average gap, L-infinity spacing errors from a trajectories frame.

    The L-infinity norms are over the steps where a follower follows its platoon predecessor
    (``follow_mode`` ``platoon``, or ``degraded``: with the time gap of a vehicle without V2V,
    its error to that policy): behind a foreign vehicle its error is to another policy.
    """
    trucks = frame[frame["index"] >= 0]
    last = trucks.groupby("vehicle_id", sort=False)["fuel_l"].last()
    fuel = {vid: float(v) for vid, v in last.items()}
    fuel["total"] = float(sum(fuel.values()))
    followers = trucks[trucks["index"] >= 1]
    in_platoon = followers[followers["follow_mode"].isin(("platoon", "degraded", ""))]
    linf = {
        vid: float(group["spacing_error_m"].abs().max()) if len(group) else math.nan
        for vid, group in in_platoon.groupby("vehicle_id", sort=False)
    }
    for vid in followers["vehicle_id"].unique():
        linf.setdefault(vid, math.nan)
    positions = trucks.groupby("vehicle_id", sort=False)["pos_m"]
    distance = {vid: float(v) for vid, v in (positions.last() - positions.first()).items()}
    per_100km = {vid: 1e5 * fuel[vid] / d if d > 0 else math.nan for vid, d in distance.items()}
    if per_100km:
        per_100km["mean"] = float(np.mean(list(per_100km.values())))
    return {
        "fuel_l": fuel,
        "distance_m": distance,
        "fuel_l_per_100km": per_100km,
        "avg_gap_m": float(trucks["gap_m"].mean()),
        "linf_spacing_error_m": linf,
    }


def run_safety_measures(
    recorder: Recorder, events: EventLog, step_s: float
) -> tuple[dict[str, Any], list[tuple[float, str, str, str]]]:
    """The ``safety`` section of a run's summary and its episode events, from its records
    (``platoon_traci.safety_measures``)."""
    return safety_measures(
        recorder.time_s,
        recorder.vehicle_ids,
        recorder.column("speed_mps"),
        recorder.column("gap_m"),
        recorder.column("safe_gap_m"),
        recorder.text_column("follow_mode"),
        recorder.text_column("predecessor_id"),
        events.rows,
        step_s,
    )
