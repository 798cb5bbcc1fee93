"""One run of a scenario study as a row of numbers (``run_metrics``), and the study's index
with them (``study_table``, ``study.csv``): fuel, distance, gaps, power and energy from a run
folder's ``summary.json`` and ``trajectories.csv`` (units in ``docs/outputs.md``)."""

from __future__ import annotations

import math
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analysis import paper, signals
from analysis.runs import Run, load_run, plant_power_limit_kw, scored_fuel_params
from controllers.fuel import tractive_power_kw
from controllers.params import FuelParams
from outputs.writing import number

INDEX_COLUMNS = ("cycle", "seed", "variant", "strategy", "run_dir")
"""Columns of a study's index: the drive cycle's name, the SUMO seed, the variant (a strategy,
or a strategy with other options, e.g. ``eco-no-preview``), its strategy, and the run folder
relative to the study's folder."""


SUMMARY_COUNTERS = (
    "collisions",
    "teleports",
    "solver_failures",
    "constraint_violation_max_m",
    "lane_changes",
    "cut_ins",
    "safety_overrides",
    "sumo_overrides",
)
"""Summary keys a run's row takes as they are."""
SAFETY_COLUMNS = (
    "min_time_gap_platoon_s",
    "min_time_gap_s",
    "min_standstill_gap_m",
    "moving_close_s",
    "below_safe_gap_s",
    "min_ttc_s",
    "overrides_per_truck_10min",
)
"""The safety table's columns (the worst truck of each run, means over the seeds)."""
METRIC_COLUMNS = (
    "duration_s",
    "truncated",
    "fuel_total_l",
    "distance_km",
    "fuel_l_per_100km",
    "avg_gap_m",
    "leader_gap_max_m",
    "leader_gap_median_m",
    "leader_ahead_of_hdv_max_m",
    "leader_beyond_band_pct",
    "leader_passed_hdv",
    *SUMMARY_COUNTERS,
    "time_behind_foreign_s",
    "hdv_behind_cycle_max_m",
    "hdv_tracking_rms_mps",
    "peak_power_kw",
    "power_limit_kw",
    "power_over_limit_s",
    "traction_energy_kwh",
    "braking_energy_kwh",
    "accel_rms_mps2",
    "sumo_driven",
    "elevation_gain_m",
    *SAFETY_COLUMNS,
    "wall_time_s",
)
"""Numbers of each run in ``study.csv`` (with ``fuel_<truck>_l`` and ``linf_<truck>_m``), units
in ``docs/outputs.md``."""


def truck_number(key: str) -> int:
    digits = "".join(ch for ch in key if ch.isdigit())
    return int(digits) if digits else 10**9


def finite_or_nan(value: Any) -> float:
    """A recorded number (``null``, ``"inf"`` allowed) as a float, NaN unless finite."""
    try:
        x = number(value)
    except (TypeError, ValueError):
        return math.nan
    return x if math.isfinite(x) else math.nan


POWER_TOLERANCE_KW = 0.5
"""A step's power counts as beyond the engine's limit when it exceeds it by more than this
[kW] (float rounding of the plant's exact limit)."""


def step_power_kw(trucks: pd.DataFrame, fuel: FuelParams) -> np.ndarray:
    """Tractive power of eq. 11 over each truck-step [kW]: at the step's start speed, drag and
    grade, with the step's mean acceleration (the speed change to the next row over the step),
    as the plant limits it; NaN on each truck's last step."""
    ordered = trucks.sort_values(["index", "time_s"])
    speed = ordered["speed_mps"].to_numpy(float)
    following = ordered.groupby("index")["speed_mps"].shift(-1).to_numpy(float)
    dt = np.diff(ordered["time_s"].to_numpy(float), append=np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        accel = (following - speed) / dt
    grade = ordered["grade"].to_numpy(float) if "grade" in ordered else 0.0
    return np.asarray(
        tractive_power_kw(speed, accel, ordered["drag_coeff"].to_numpy(float), grade, fuel)
    )


def traction_and_braking_kwh(power_kw: np.ndarray, step_s: float, fuel: FuelParams) -> tuple:
    """The traction energy, sum of max(P, 0), and what is braked away, sum of max(-P, 0) x the
    driveline efficiency, over the truck-steps of ``power_kw`` (``step_power_kw``) [kWh]."""
    step_h = step_s / 3600.0 if np.isfinite(step_s) else math.nan
    traction = float(np.nansum(np.clip(power_kw, 0.0, None)) * step_h)
    braking = float(np.nansum(np.clip(-power_kw, 0.0, None)) * fuel.driveline_efficiency * step_h)
    return traction, braking


def gap_band_max_m(run: Run) -> float:
    """The Eco-NMPC's largest gap to the HDV in the run's configuration [m] (NaN if absent)."""
    return finite_or_nan(((run.config.get("controllers") or {}).get("eco") or {}).get("gap_max_m"))


def _beyond_band_pct(run: Run, leader: pd.DataFrame) -> float:
    """Share of the steps in which the leader's gap exceeds the Eco-NMPC's gap band [%]."""
    band = gap_band_max_m(run)
    gaps = leader["gap_m"].to_numpy(float)
    if not math.isfinite(band) or not gaps.size:
        return math.nan
    return float(np.mean(gaps > band) * 100.0)


def _leader_ahead_of_hdv_max_m(frame: pd.DataFrame) -> float:
    """Largest distance by which the leader truck's front was ahead of the HDV's along the
    route [m]; negative when it always stayed behind (then it is minus the smallest lag)."""
    pos = frame[frame["index"].isin((-1, 0))].pivot(index="time_s", columns="index", values="pos_m")
    if -1 not in pos or 0 not in pos:
        return math.nan
    return float((pos[0] - pos[-1]).max())


def run_metrics(run: Run) -> dict[str, Any]:
    """One run's numbers for ``study.csv``, from its summary and trajectories (units in
    ``docs/outputs.md``)."""
    s = run.summary
    frame = run.trajectories
    trucks = frame[frame["index"] >= 0]
    leader = frame[frame["index"] == 0]
    distance = s.get("distance_m") or {}
    per_km = s.get("fuel_l_per_100km") or {}
    behind = s.get("time_behind_foreign_s") or {}
    vehicle = (run.config.get("controllers") or {}).get("vehicle") or {}
    limit = plant_power_limit_kw(run.config)
    fuel = scored_fuel_params(run.config)
    power = step_power_kw(trucks, fuel)
    over = power > finite_or_nan(limit) + POWER_TOLERANCE_KW
    dt = signals.step_length_s(frame)
    traction_kwh, braking_kwh = traction_and_braking_kwh(power, dt, fuel)
    accel = trucks["accel_mps2"].to_numpy(float)
    ahead_m = _leader_ahead_of_hdv_max_m(frame)
    row: dict[str, Any] = {
        "duration_s": run.metric("duration_s"),
        "truncated": bool(s.get("truncated") or s.get("interrupted")),
        "fuel_total_l": run.fuel_l[paper.TOTAL],
        "distance_km": float(np.mean([finite_or_nan(v) for v in distance.values()])) / 1000.0
        if distance
        else math.nan,
        "fuel_l_per_100km": finite_or_nan(per_km.get("mean")),
        "avg_gap_m": run.avg_gap_m,
        "leader_gap_max_m": float(leader["gap_m"].max()) if len(leader) else math.nan,
        "leader_gap_median_m": float(leader["gap_m"].median()) if len(leader) else math.nan,
        "leader_ahead_of_hdv_max_m": ahead_m,
        "leader_beyond_band_pct": _beyond_band_pct(run, leader),
        # Passed: the leader's rear ahead of the HDV's front (not side by side in a lane change).
        "leader_passed_hdv": bool(ahead_m > finite_or_nan(vehicle.get("length_m"))),
        "time_behind_foreign_s": float(np.nansum([finite_or_nan(v) for v in behind.values()])),
        "peak_power_kw": float(np.nanmax(power)) if np.isfinite(power).any() else math.nan,
        "power_limit_kw": finite_or_nan(limit),
        "power_over_limit_s": float(over.sum() * dt) if np.isfinite(dt) else math.nan,
        "traction_energy_kwh": traction_kwh,
        "braking_energy_kwh": braking_kwh,
        "accel_rms_mps2": float(np.sqrt(np.nanmean(accel**2))) if accel.size else math.nan,
        "sumo_driven": bool(len(trucks)) and bool(trucks["u_mps2"].isna().all()),
        "elevation_gain_m": finite_or_nan((s.get("road") or {}).get("elevation_gain_m")),
    }
    for key in (
        *SUMMARY_COUNTERS,
        "hdv_behind_cycle_max_m",
        "hdv_tracking_rms_mps",
        "wall_time_s",
    ):
        row[key] = run.metric(key)
    safety = run.safety()
    row.update({key: safety[key] for key in SAFETY_COLUMNS})
    for truck in run.trucks:
        row[f"fuel_{truck}_l"] = run.fuel_l[truck]
    for truck, value in run.linf_spacing_error_m.items():
        row[f"linf_{truck}_m"] = value
    return row


def study_table(index: pd.DataFrame, root: str | PathLike[str]) -> pd.DataFrame:
    """The index with each run's ``run_metrics``, one row per run, in the index's order."""
    missing = [c for c in INDEX_COLUMNS if c not in index.columns]
    if missing:
        raise ValueError(f"study index lacks column(s) {', '.join(missing)}")
    rows = []
    for entry in index.to_dict("records"):
        run = load_run(Path(root) / entry["run_dir"])
        rows.append({**{c: entry[c] for c in INDEX_COLUMNS}, **run_metrics(run)})
    frame = pd.DataFrame(rows)
    per_truck = sorted(
        (c for c in frame.columns if c.startswith(("fuel_truck", "linf_truck"))),
        key=lambda c: (c.startswith("linf"), truck_number(c)),
    )
    return frame[[*INDEX_COLUMNS, *METRIC_COLUMNS, *per_truck]]


def linf_columns(table: pd.DataFrame) -> list[str]:
    return sorted((c for c in table.columns if c.startswith("linf_truck")), key=truck_number)


def eco_band_max_m(root: Path, index: pd.DataFrame) -> float | None:
    """The Eco-NMPC's largest gap to the HDV, from an eco run's configuration [m]."""
    eco = index[index["strategy"] == "eco"]
    if eco.empty:
        return None
    band = gap_band_max_m(load_run(root / eco["run_dir"].iloc[0]))
    return band if math.isfinite(band) else None
