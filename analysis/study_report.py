"""The report of a scenario study: strategies (and variants of them) on one scenario, for one or
more drive cycles and seeds (`platoon motorway`, `platoon hills`).

``build_study_report`` reads the run folders an index names (columns ``INDEX_COLUMNS``) and
writes into ``out_dir``:

- ``study.csv``: the index with each run's numbers (``METRIC_COLUMNS`` and the per-truck ones);
- ``study_summary.csv``: per cycle and variant, the mean, minimum and maximum over the seeds;
- ``study_savings.csv``: per cycle, seed and variant, the savings against DMPC and IDM, in
  litres and per 100 km;
- ``study_savings_ci.csv``: per cycle, variant and baseline, those savings and the difference
  in fuel per 100 km as means over the paired seeds with their 95 % confidence intervals
  (``analysis.confidence``);
- ``report.md``: the tables by cycle, the findings (``analysis.findings``), the checks and the
  figures; ``study.json``: the same, machine-readable; ``figures/*.png``.

Traffic holds the HDV back differently in each run, so the trucks of two runs do not drive the
same distance in the same time: the fuel per 100 km (``summary.json``'s
``fuel_l_per_100km``) is compared beside the litres.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analysis import figures, paper, signals, strategies, tables
from analysis.confidence import (
    CONFIDENCE_LABEL,
    PairedInterval,
    format_interval,
    paired_difference,
    paired_saving_pct,
)
from analysis.findings import Finding, as_records, render
from analysis.runs import Run, load_run
from controllers.fuel import tractive_power_kw
from controllers.params import FuelParams
from outputs.names import (
    FIGURES_DIR,
    REPORT,
    STUDY_CSV,
    STUDY_JSON,
    STUDY_SAVINGS_CI_CSV,
    STUDY_SAVINGS_CSV,
    STUDY_SUMMARY_CSV,
)
from outputs.writing import jsonable, number, write_csv_atomic, write_json_atomic, write_text_atomic

INDEX_COLUMNS = ("cycle", "seed", "variant", "strategy", "run_dir")
"""Columns of a study's index: the drive cycle's name, the SUMO seed, the variant (a strategy,
or a strategy with other options, e.g. ``eco-no-preview``), its strategy, and the run folder
relative to the study's folder."""
BASELINES = tables.SAVINGS_BASELINES
"""Savings are measured against these strategies' runs of the same cycle and seed."""
SECTIONS = ("traffic", "route")
"""Optional parts of the report: ``traffic`` (lane changes, cut-ins, overrides, the HDV held
back), ``route`` (engine power; the elevation panel of the route figure shows whenever the road
has a grade)."""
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
SPREAD_METRICS = ("fuel_total_l", "distance_km", "fuel_l_per_100km")
"""Metrics whose minimum and maximum over the seeds the report shows beside the mean."""

_HEADERS = {
    "variant": "Strategy",
    "cycle": "Cycle",
    "seed": "Seed",
    "run_dir": "Run folder",
    "duration_s": "Duration [s]",
    "truncated": "Truncated",
    "collisions": "Collisions",
    "teleports": "Teleports",
    "solver_failures": "Solver failures",
    "wall_time_s": "Wall time [s]",
    "fuel_total_l": "Total [L]",
    "distance_km": "Distance [km]",
    "fuel_l_per_100km": "Fuel [L/100 km]",
    "avg_gap_m": "Average gap [m]",
    "leader_gap_max_m": "Leader's largest gap [m]",
    "leader_gap_median_m": "Leader's median gap [m]",
    "leader_ahead_of_hdv_max_m": "Leader ahead of the HDV, max [m]",
    "leader_beyond_band_pct": "Leader beyond the gap band [% of time]",
    "lane_changes": "Lane changes",
    "cut_ins": "Cut-ins",
    "safety_overrides": "Safety overrides",
    "sumo_overrides": "SUMO overrides",
    "time_behind_foreign_s": "Behind foreign vehicles [s]",
    "hdv_behind_cycle_max_m": "HDV behind its cycle, max [m]",
    "peak_power_kw": "Peak power [kW]",
    "power_limit_kw": "Power limit [kW]",
    "power_over_limit_s": "Beyond the limit [truck-s]",
    "traction_energy_kwh": "Traction energy [kWh]",
    "braking_energy_kwh": "Braking energy [kWh]",
    "accel_rms_mps2": "RMS acceleration [m/s²]",
    "sumo_driven": "Driven by",
    "constraint_violation_max_m": "Max soft violation [m]",
    "min_time_gap_platoon_s": "Min. time gap behind the V2V partner [s]",
    "min_time_gap_s": "Min. time gap [s]",
    "min_standstill_gap_m": "Min. standstill gap [m]",
    "moving_close_s": "Moving < 2 m [truck-s]",
    "below_safe_gap_s": "Below the safe gap [truck-s]",
    "min_ttc_s": "Min. TTC (SSM) [s]",
    "overrides_per_truck_10min": "Overrides per truck per 10 min, max",
    "baseline": "Against",
    "seeds": "Seeds (n)",
    "saving_l_pct": "Saving in litres [%]",
    "saving_per_100km_pct": "Saving per 100 km [%]",
    "diff_l_per_100km": "Difference [L/100 km]",
    "per_100km_at_95": "Per 100 km at 95 %",
}
_COUNT_FORMAT = "{:.0f}"
_FORMATS = {
    "duration_s": "{:.1f}",
    "collisions": _COUNT_FORMAT,
    "teleports": _COUNT_FORMAT,
    "solver_failures": _COUNT_FORMAT,
    "wall_time_s": "{:.1f}",
    "seed": "{:.0f}",
    "seeds": "{:.0f}",
    "peak_power_kw": "{:.0f}",
    "power_limit_kw": "{:.0f}",
    "power_over_limit_s": "{:.1f}",
    "traction_energy_kwh": "{:.1f}",
    "braking_energy_kwh": "{:.1f}",
    "accel_rms_mps2": "{:.3f}",
    "constraint_violation_max_m": "{:.3g}",
    "time_behind_foreign_s": "{:.1f}",
    "hdv_behind_cycle_max_m": "{:.1f}",
    "leader_gap_max_m": "{:.1f}",
    "leader_gap_median_m": "{:.1f}",
    "leader_ahead_of_hdv_max_m": "{:.1f}",
    "leader_beyond_band_pct": "{:.1f}",
}


@dataclass(frozen=True)
class StudyReportSpec:
    """What a study's report shows."""

    title: str
    """The report's heading."""
    intro: str = ""
    """Markdown after the heading: what was run and why."""
    sections: tuple[str, ...] = ()
    """Optional parts (``SECTIONS``)."""

    def __post_init__(self) -> None:
        unknown = [s for s in self.sections if s not in SECTIONS]
        if unknown:
            raise ValueError(f"unknown report section(s) {', '.join(unknown)}")


def _truck_number(key: str) -> int:
    digits = "".join(ch for ch in key if ch.isdigit())
    return int(digits) if digits else 10**9


def _fuel_params(run: Run) -> FuelParams:
    """The run's fuel parameters (the scalars of its recorded ``FuelParams``)."""
    recorded = (run.config.get("controllers") or {}).get("fuel") or {}
    known = {k: v for k, v in recorded.items() if isinstance(v, (int, float))}
    try:
        return replace(FuelParams(), **{k: v for k, v in known.items() if hasattr(FuelParams, k)})
    except (TypeError, ValueError):
        return FuelParams()


def _finite_or_nan(value: Any) -> float:
    """A recorded number (``null``, ``"inf"`` allowed) as a float, NaN unless finite."""
    try:
        x = number(value)
    except (TypeError, ValueError):
        return math.nan
    return x if math.isfinite(x) else math.nan


POWER_TOLERANCE_KW = 0.5
"""A step's power counts as beyond the engine's limit when it exceeds it by more than this
[kW] (float rounding of the plant's exact limit)."""


def _step_power_kw(trucks: pd.DataFrame, fuel: FuelParams) -> np.ndarray:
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


def gap_band_max_m(run: Run) -> float:
    """The Eco-NMPC's largest gap to the HDV in the run's configuration [m] (NaN if absent)."""
    return _finite_or_nan(((run.config.get("controllers") or {}).get("eco") or {}).get("gap_max_m"))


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
    limit = vehicle.get("max_power_kw")
    fuel = _fuel_params(run)
    power = _step_power_kw(trucks, fuel)
    over = power > _finite_or_nan(limit) + POWER_TOLERANCE_KW
    dt = signals.step_length_s(frame)
    step_h = dt / 3600.0 if np.isfinite(dt) else math.nan
    accel = trucks["accel_mps2"].to_numpy(float)
    ahead_m = _leader_ahead_of_hdv_max_m(frame)
    row: dict[str, Any] = {
        "duration_s": run.metric("duration_s"),
        "truncated": bool(s.get("truncated") or s.get("interrupted")),
        "fuel_total_l": run.fuel_l[paper.TOTAL],
        "distance_km": float(np.mean([_finite_or_nan(v) for v in distance.values()])) / 1000.0
        if distance
        else math.nan,
        "fuel_l_per_100km": _finite_or_nan(per_km.get("mean")),
        "avg_gap_m": run.avg_gap_m,
        "leader_gap_max_m": float(leader["gap_m"].max()) if len(leader) else math.nan,
        "leader_gap_median_m": float(leader["gap_m"].median()) if len(leader) else math.nan,
        "leader_ahead_of_hdv_max_m": ahead_m,
        "leader_beyond_band_pct": _beyond_band_pct(run, leader),
        # Passed: the leader's rear ahead of the HDV's front (not side by side in a lane change).
        "leader_passed_hdv": bool(ahead_m > _finite_or_nan(vehicle.get("length_m"))),
        "time_behind_foreign_s": float(np.nansum([_finite_or_nan(v) for v in behind.values()])),
        "peak_power_kw": float(np.nanmax(power)) if np.isfinite(power).any() else math.nan,
        "power_limit_kw": _finite_or_nan(limit),
        "power_over_limit_s": float(over.sum() * dt) if np.isfinite(dt) else math.nan,
        "traction_energy_kwh": float(np.nansum(np.clip(power, 0.0, None)) * step_h),
        "braking_energy_kwh": float(
            np.nansum(np.clip(-power, 0.0, None)) * fuel.driveline_efficiency * step_h
        ),
        "accel_rms_mps2": float(np.sqrt(np.nanmean(accel**2))) if accel.size else math.nan,
        "sumo_driven": bool(len(trucks)) and bool(trucks["u_mps2"].isna().all()),
        "elevation_gain_m": _finite_or_nan((s.get("road") or {}).get("elevation_gain_m")),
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
        key=lambda c: (c.startswith("linf"), _truck_number(c)),
    )
    return frame[[*INDEX_COLUMNS, *METRIC_COLUMNS, *per_truck]]


def _numeric(frame: pd.DataFrame) -> list[str]:
    skip = set(INDEX_COLUMNS)
    return [
        c
        for c in frame.columns
        if c not in skip
        and pd.api.types.is_numeric_dtype(frame[c])
        and not pd.api.types.is_bool_dtype(frame[c])
    ]


def summary_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per cycle and variant (in the table's order): ``runs``, the mean of every numeric metric
    (``<metric>``), ``<metric>_min`` and ``<metric>_max`` of ``SPREAD_METRICS``, and
    ``sumo_driven`` / ``truncated`` (any run)."""
    rows = []
    for (cycle, variant), group in table.groupby(["cycle", "variant"], sort=False):
        row: dict[str, Any] = {
            "cycle": cycle,
            "variant": variant,
            "strategy": group["strategy"].iloc[0],
            "runs": len(group),
        }
        for column in _numeric(table):
            if column == "seed":
                continue
            values = group[column].astype(float)
            row[column] = float(values.mean()) if values.notna().any() else math.nan
            if column in SPREAD_METRICS:
                row[f"{column}_min"] = float(values.min())
                row[f"{column}_max"] = float(values.max())
        row["sumo_driven"] = bool(group["sumo_driven"].any())
        row["leader_passed_hdv"] = int(group["leader_passed_hdv"].sum())
        row["truncated"] = bool(group["truncated"].any())
        rows.append(row)
    return pd.DataFrame(rows)


def savings_frame(table: pd.DataFrame, baselines: Sequence[str] = BASELINES) -> pd.DataFrame:
    """Per cycle, seed and variant, each variant's saving against each baseline run of the same
    cycle and seed: ``vs_<b>_l_pct`` (platoon litres) and ``vs_<b>_per_100km_pct`` (fuel per
    100 km), (fuel_b - fuel) / fuel_b x 100, positive when the variant burns less."""
    rows = []
    for (cycle, seed), group in table.groupby(["cycle", "seed"], sort=False):
        by_strategy = {
            r["variant"]: r for r in group.to_dict("records") if r["variant"] == r["strategy"]
        }
        for record in group.to_dict("records"):
            row: dict[str, Any] = {"cycle": cycle, "seed": seed, "variant": record["variant"]}
            for b in baselines:
                base = by_strategy.get(b)
                for metric, suffix in (("fuel_total_l", "l"), ("fuel_l_per_100km", "per_100km")):
                    ref = base[metric] if base is not None else math.nan
                    row[f"vs_{b}_{suffix}_pct"] = (
                        tables.improvement_pct(record[metric], ref, ref)
                        if base is not None and record["variant"] != b
                        else math.nan
                    )
            rows.append(row)
    return pd.DataFrame(rows)


SAVING_INTERVALS = (
    ("saving_l", "_pct", "fuel_total_l", paired_saving_pct),
    ("saving_per_100km", "_pct", "fuel_l_per_100km", paired_saving_pct),
    ("diff", "_l_per_100km", "fuel_l_per_100km", paired_difference),
)
"""The intervals of a variant against a baseline: (column stem, unit suffix, ``study.csv``
metric, ``analysis.confidence`` function): the saving in platoon litres and per 100 km, and
the difference in fuel per 100 km (variant - baseline)."""
INTERVAL_COLUMNS = (
    "cycle",
    "variant",
    "baseline",
    "seeds",
    *(
        f"{stem}{end}{unit}"
        for stem, unit, _, _ in SAVING_INTERVALS
        for end in ("", "_low", "_high")
    ),
)
"""Columns of ``study_savings_ci.csv`` (``savings_intervals``)."""


def _per_seed(runs: pd.DataFrame, variant: str, metric: str) -> pd.Series:
    """One cycle's ``metric`` of ``variant``, indexed by seed."""
    rows = runs[runs["variant"] == variant]
    return pd.Series(rows[metric].to_numpy(dtype=float), index=rows["seed"].to_numpy())


def pair_intervals(runs: pd.DataFrame, variant: str, baseline: str) -> dict[str, PairedInterval]:
    """One cycle's intervals of ``variant`` against ``baseline`` over the seeds both ran, by
    column stem (``SAVING_INTERVALS``)."""
    return {
        stem: interval(_per_seed(runs, baseline, metric), _per_seed(runs, variant, metric))
        for stem, _, metric, interval in SAVING_INTERVALS
    }


def savings_intervals(table: pd.DataFrame, baselines: Sequence[str] = BASELINES) -> pd.DataFrame:
    """Per cycle, variant and baseline run in the cycle (not against itself), in the table's
    order: ``seeds`` (n, those of the saving per 100 km) and, for each of ``SAVING_INTERVALS``,
    the mean over the paired seeds and the ends of its 95 % confidence interval (Student's t,
    ``analysis.confidence``; NaN for one seed): ``saving_l_pct``, ``saving_l_low_pct``,
    ``saving_l_high_pct``, ``saving_per_100km_pct``, ..., ``diff_l_per_100km``,
    ``diff_low_l_per_100km``, ``diff_high_l_per_100km``."""
    rows = []
    for cycle, runs in table.groupby("cycle", sort=False):
        variants = list(dict.fromkeys(runs["variant"]))
        for variant in variants:
            for b in baselines:
                if b == variant or b not in variants:
                    continue
                intervals = pair_intervals(runs, variant, b)
                row: dict[str, Any] = {
                    "cycle": cycle,
                    "variant": variant,
                    "baseline": b,
                    "seeds": intervals["saving_per_100km"].n,
                }
                for stem, unit, _, _ in SAVING_INTERVALS:
                    found = intervals[stem]
                    row[f"{stem}{unit}"] = found.mean
                    row[f"{stem}_low{unit}"] = found.low
                    row[f"{stem}_high{unit}"] = found.high
                rows.append(row)
    return pd.DataFrame(rows, columns=list(INTERVAL_COLUMNS))


def _interval(row: Mapping[str, Any], stem: str, unit: str) -> PairedInterval:
    """An interval back from a row of ``savings_intervals``."""
    return PairedInterval(
        int(row["seeds"]), row[f"{stem}{unit}"], row[f"{stem}_low{unit}"], row[f"{stem}_high{unit}"]
    )


AT_95 = {1: "less fuel", -1: "more fuel", 0: "no difference shown"}
"""What the interval of a saving says, by its sign (``PairedInterval.sign``)."""


def _variant_label(variant: str) -> str:
    return strategies.label(variant)


def _spread(mean: float, low: float, high: float, pattern: str = "{:.2f}") -> str:
    if not math.isfinite(mean):
        return "–"
    if math.isfinite(low) and math.isfinite(high) and high > low:
        return f"{pattern.format(mean)} ({pattern.format(low)} to {pattern.format(high)})"
    return pattern.format(mean)


def _md(frame: pd.DataFrame, formats: Mapping[str, str] | None = None) -> str:
    shown = frame.copy()
    if "variant" in shown:
        shown["variant"] = shown["variant"].map(_variant_label)
    if "sumo_driven" in shown:
        shown["sumo_driven"] = shown["sumo_driven"].map(lambda d: "SUMO" if d else "controllers")
    return tables.markdown_table(shown, formats={**_FORMATS, **(formats or {})}, headers=_HEADERS)


def _fuel_md(summary: pd.DataFrame) -> str:
    trucks = sorted(
        (c for c in summary.columns if c.startswith("fuel_truck") and c.endswith("_l")),
        key=_truck_number,
    )
    shown = summary[["variant", *trucks]].copy()
    for metric in SPREAD_METRICS:
        if (summary["runs"] > 1).any():
            shown[metric] = [
                _spread(m, lo, hi)
                for m, lo, hi in zip(
                    summary[metric], summary[f"{metric}_min"], summary[f"{metric}_max"], strict=True
                )
            ]
        else:
            shown[metric] = summary[metric]
    headers = {t: paper.truck_label(t[5:-2]) + " [L]" for t in trucks}
    shown = shown.rename(columns=headers)
    return _md(shown)


def _savings_md(intervals: pd.DataFrame) -> str:
    """One row per variant and baseline: n, the savings and the difference, each as the mean
    and its 95 % interval in brackets, and what the interval of the saving per 100 km says."""
    rows = []
    for row in intervals.to_dict("records"):
        shown: dict[str, Any] = {
            "variant": row["variant"],
            "baseline": strategies.label(row["baseline"]),
            "seeds": row["seeds"],
        }
        for stem, unit, _, _ in SAVING_INTERVALS:
            shown[f"{stem}{unit}"] = format_interval(_interval(row, stem, unit), with_n=False)
        per_km = _interval(row, "saving_per_100km", "_pct")
        shown["per_100km_at_95"] = AT_95[per_km.sign] if per_km.n > 1 else "–"
        rows.append(shown)
    columns = ["variant", "baseline", "seeds", *(f"{s}{u}" for s, u, _, _ in SAVING_INTERVALS)]
    return _md(pd.DataFrame(rows, columns=[*columns, "per_100km_at_95"]))


def _gaps_md(summary: pd.DataFrame) -> str:
    linf = sorted((c for c in summary.columns if c.startswith("linf_truck")), key=_truck_number)
    shown = summary[
        [
            "variant",
            "avg_gap_m",
            "leader_gap_median_m",
            "leader_gap_max_m",
            "leader_beyond_band_pct",
            *linf,
        ]
    ]
    headers = {c: f"L-inf {paper.truck_label(c[5:-2])} [m]" for c in linf}
    return _md(shown.rename(columns=headers))


TRAFFIC_COLUMNS = (
    "leader_ahead_of_hdv_max_m",
    "lane_changes",
    "cut_ins",
    "safety_overrides",
    "sumo_overrides",
    "time_behind_foreign_s",
    "hdv_behind_cycle_max_m",
    "collisions",
    "teleports",
)
"""The traffic table's columns (means over the seeds)."""
ENERGY_COLUMNS = ("traction_energy_kwh", "braking_energy_kwh", "accel_rms_mps2")

"""The energy table's columns (means over the seeds)."""
POWER_COLUMNS = (
    "sumo_driven",
    "peak_power_kw",
    "power_limit_kw",
    "power_over_limit_s",
    "solver_failures",
    "constraint_violation_max_m",
)
"""The power table's columns."""


def _counts_formats(seeds: int) -> dict[str, str]:
    """Means of counts over several seeds keep one decimal."""
    pattern = "{:.1f}" if seeds > 1 else "{:.0f}"
    return {c: pattern for c in ("lane_changes", "cut_ins", "safety_overrides", "sumo_overrides")}


def _label_list(variants: Sequence[str]) -> str:
    return ", ".join(_variant_label(v) for v in variants)


def study_findings(
    table: pd.DataFrame,
    savings: pd.DataFrame,
    sections: Sequence[str] = (),
    band_max_m: float | None = None,
) -> list[Finding]:
    """What the numbers show, as data (``analysis.findings``), cycle by cycle."""
    found: list[Finding] = []
    for cycle, runs in table.groupby("cycle", sort=False):
        saved = savings[savings["cycle"] == cycle]
        seeds = runs["seed"].nunique()
        if "traffic" in sections:
            found.append(_traffic_finding(cycle, runs))
            ahead = runs[runs["leader_passed_hdv"]]
            if len(ahead):
                found.append(
                    Finding(
                        "traffic.leader_passed_hdv",
                        {
                            "cycle": cycle,
                            "labels": _label_list(list(dict.fromkeys(ahead["variant"]))),
                            "runs": len(ahead),
                            "ahead_m": float(ahead["leader_ahead_of_hdv_max_m"].max()),
                        },
                        "traffic",
                    )
                )
            if seeds > 1 or runs["hdv_behind_cycle_max_m"].max() > 1.0:
                found.append(
                    Finding(
                        "seeds.distance_spread",
                        {
                            "cycle": cycle,
                            "min_km": runs["distance_km"].min(),
                            "max_km": runs["distance_km"].max(),
                            "behind_max_m": runs["hdv_behind_cycle_max_m"].max(),
                        },
                        "seeds",
                    )
                )
        found += _fuel_findings(cycle, runs, saved, seeds)
        found += _linf_findings(cycle, runs)
        found += _preview_findings(cycle, runs, band_max_m if "route" in sections else None)
        if "route" in sections:
            found += _runaway_findings(cycle, runs, band_max_m)
            found += _power_findings(cycle, runs)
    return found


def _linf_columns(table: pd.DataFrame) -> list[str]:
    return sorted((c for c in table.columns if c.startswith("linf_truck")), key=_truck_number)


def _non_increasing(values: Sequence[float]) -> bool:
    return all(a >= b for a, b in zip(values, values[1:], strict=False))


LINF_VARIANTS = ("eco", "eco-plus")
"""Variants whose followers' L-infinity norms the findings and checks judge along the platoon
(the paper's string-stability claim for Eco-DMPC, issue 12's goal for eco-plus)."""


def _linf_findings(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    """Whether Eco-DMPC's and eco-plus's followers' L-inf spacing errors (means over the seeds)
    shrink along the platoon or grow."""
    columns = _linf_columns(runs)
    if len(columns) < 2:
        return []
    means = runs.groupby("variant", sort=False)[columns].mean()
    found = []
    for variant in LINF_VARIANTS:
        if variant not in means.index or means.loc[variant].isna().any():
            continue
        linf = [float(v) for v in means.loc[variant]]
        key = "gaps.linf_non_increasing" if _non_increasing(linf) else "gaps.linf_grows"
        values = {
            "cycle": cycle,
            "label": _variant_label(variant),
            "linf": " / ".join(f"{v:.2f}" for v in linf) + " m",
        }
        found.append(Finding(key, values, "gaps"))
    if found and "cut_ins" in runs and runs["cut_ins"].max() > 0:
        found.append(
            Finding(
                "gaps.linf_with_cut_ins",
                {
                    "cycle": cycle,
                    "cut_ins_min": float(runs["cut_ins"].min()),
                    "cut_ins_max": float(runs["cut_ins"].max()),
                },
                "gaps",
            )
        )
    return found


def _traffic_finding(cycle: str, runs: pd.DataFrame) -> Finding:
    return Finding(
        "traffic.events",
        {
            "cycle": cycle,
            "runs": len(runs),
            "lane_changes_min": runs["lane_changes"].min(),
            "lane_changes_max": runs["lane_changes"].max(),
            "cut_ins_min": runs["cut_ins"].min(),
            "cut_ins_max": runs["cut_ins"].max(),
            "safety_min": runs["safety_overrides"].min(),
            "safety_max": runs["safety_overrides"].max(),
            "collisions": runs["collisions"].sum(),
            "teleports": runs["teleports"].sum(),
        },
        "traffic",
    )


HEADLINE_VARIANTS = ("eco", "eco-plus")
"""Variants whose savings against the baselines the findings state (the rest are in the
tables)."""


def _fuel_findings(
    cycle: str, runs: pd.DataFrame, saved: pd.DataFrame, seeds: int
) -> list[Finding]:
    """The ranking per 100 km, the headline variants' savings against the baselines (over
    several seeds with their paired 95 % intervals, how many seeds they win and whether the
    interval excludes zero), eco-plus against eco, and every pair where litres and fuel per
    100 km rank the other way round."""
    means = runs.groupby("variant", sort=False)[["fuel_l_per_100km", "distance_km"]].mean()
    ranking = means["fuel_l_per_100km"].sort_values()
    found = [
        Finding(
            "fuel.ranking",
            {
                "cycle": cycle,
                "ranking": tuple((_variant_label(v), float(x)) for v, x in ranking.items()),
            },
            "fuel",
        )
    ]
    variants = list(dict.fromkeys(runs["variant"]))
    for variant in variants:
        mine = saved[saved["variant"] == variant]
        for b in BASELINES:
            if variant == b or (
                variant in BASELINES and BASELINES.index(variant) > BASELINES.index(b)
            ):
                continue  # each pair of baselines once
            litres = mine[f"vs_{b}_l_pct"].astype(float)
            per_km = mine[f"vs_{b}_per_100km_pct"].astype(float)
            if not litres.notna().any():
                continue
            intervals = pair_intervals(runs, variant, b)
            values = {
                "cycle": cycle,
                "label": _variant_label(variant),
                "baseline": strategies.label(b),
                "saving_l_pct": intervals["saving_l"].mean,
                "saving_per_100km_pct": intervals["saving_per_100km"].mean,
            }
            if variant in HEADLINE_VARIANTS:
                if seeds > 1:
                    found.append(
                        Finding(
                            "seeds.ordering",
                            {
                                "cycle": cycle,
                                "label": values["label"],
                                "baseline": values["baseline"],
                                "wins": int((per_km > 0).sum()),
                                "wins_l": int((litres > 0).sum()),
                                "seeds": seeds,
                            },
                            "seeds",
                        )
                    )
                    found += _interval_findings(values, intervals)
                else:
                    found.append(Finding("fuel.saving", values, "fuel"))
            if np.sign(values["saving_l_pct"]) != np.sign(values["saving_per_100km_pct"]):
                fewer = values["saving_l_pct"] > 0
                found.append(
                    Finding(
                        "fuel.litres_and_distance_disagree",
                        {
                            **values,
                            "fewer": "fewer" if fewer else "more",
                            "more_per_km": "more" if fewer else "less",
                            "distance_km": float(means.loc[variant, "distance_km"]),
                            "baseline_distance_km": float(means.loc[b, "distance_km"]),
                        },
                        "fuel",
                    )
                )
    found += _energy_findings(cycle, runs, variants)
    if {"eco", "eco-plus"} <= set(variants):
        intervals = pair_intervals(runs, "eco-plus", "eco")
        values = {
            "cycle": cycle,
            "label": _variant_label("eco-plus"),
            "baseline": strategies.label("eco"),
            "saving_l_pct": intervals["saving_l"].mean,
            "saving_per_100km_pct": intervals["saving_per_100km"].mean,
        }
        found.append(Finding("fuel.beyond_eco", values, "fuel"))
        if seeds > 1 and intervals["saving_per_100km"].n > 1:
            found.append(_significance(values, intervals["saving_per_100km"]))
        found += _beyond_eco_losses(cycle, runs)
    return found


SIGNIFICANCE_KEYS = {
    1: "seeds.saving_significant",
    -1: "seeds.excess_significant",
    0: "seeds.difference_not_significant",
}
"""The finding on a saving's 95 % interval, by its sign (``PairedInterval.sign``)."""


def _significance(values: Mapping[str, Any], per_km: PairedInterval) -> Finding:
    """Whether the 95 % interval of a saving per 100 km excludes zero, and on which side."""
    stated = {
        **values,
        "seeds": per_km.n,
        "confidence_pct": per_km.confidence * 100.0,
        "per_100km_low_pct": per_km.low,
        "per_100km_high_pct": per_km.high,
    }
    return Finding(SIGNIFICANCE_KEYS[per_km.sign], stated, "seeds")


def _interval_findings(
    values: Mapping[str, Any], intervals: Mapping[str, PairedInterval]
) -> list[Finding]:
    """A headline saving over several seeds: the means with their paired 95 % intervals, and
    whether the interval of the saving per 100 km excludes zero (no interval for one pair)."""
    per_km, diff = intervals["saving_per_100km"], intervals["diff"]
    if per_km.n < 2:
        return [Finding("fuel.saving", values, "fuel")]
    significance = _significance(values, per_km)
    stated = {
        **significance.values,
        "diff_l_per_100km": diff.mean,
        "diff_low_l_per_100km": diff.low,
        "diff_high_l_per_100km": diff.high,
    }
    return [Finding("fuel.saving_over_seeds", stated, "fuel"), significance]


def _beyond_eco_losses(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    """The seeds in which eco-plus burns more per 100 km than Eco-DMPC, by how much, and, where
    its leader rode closer to the vehicle ahead and more vehicles cut in, that mechanism."""
    pair = runs[runs["variant"].isin(["eco", "eco-plus"])]
    per_seed = pair.pivot_table(
        index="seed",
        columns="variant",
        values=[
            "fuel_l_per_100km",
            "cut_ins",
            "leader_gap_median_m",
            "safety_overrides",
            "time_behind_foreign_s",
        ],
        dropna=False,  # keep the columns of counts that are NaN (no traffic, no SUMO)
    )
    if {"eco", "eco-plus"} - set(per_seed["fuel_l_per_100km"].columns):
        return []
    per_seed = per_seed[per_seed["fuel_l_per_100km"].notna().all(axis=1)]
    if per_seed.empty:
        return []
    fuel = per_seed["fuel_l_per_100km"]
    excess = (fuel["eco-plus"] - fuel["eco"]) / fuel["eco"] * 100.0
    lost = per_seed[excess > 0]
    if lost.empty:
        return []
    values = {
        "cycle": cycle,
        "label": _variant_label("eco-plus"),
        "lost": len(lost),
        "seeds": len(per_seed),
        "seed_list": ", ".join(str(int(seed)) for seed in lost.index),
        "excess_min_pct": float(excess[lost.index].min()),
        "excess_max_pct": float(excess[lost.index].max()),
        "cut_ins": float(lost[("cut_ins", "eco-plus")].sum()),
        "eco_cut_ins": float(lost[("cut_ins", "eco")].sum()),
        "gap_median_m": float(lost[("leader_gap_median_m", "eco-plus")].median()),
        "eco_gap_median_m": float(lost[("leader_gap_median_m", "eco")].median()),
        "overrides": float(lost[("safety_overrides", "eco-plus")].sum()),
        "eco_overrides": float(lost[("safety_overrides", "eco")].sum()),
        "behind_s": float(lost[("time_behind_foreign_s", "eco-plus")].sum()),
        "eco_behind_s": float(lost[("time_behind_foreign_s", "eco")].sum()),
    }
    key = "fuel.beyond_eco_loses" if len(lost) > 1 else "fuel.beyond_eco_loses_seed"
    found = [Finding(key, values, "fuel")]
    if (
        values["cut_ins"] > values["eco_cut_ins"]
        and values["gap_median_m"] < values["eco_gap_median_m"]
    ):
        found.append(Finding("fuel.beyond_eco_loses_cut_ins", values, "fuel"))
    return found


def _energy_findings(cycle: str, runs: pd.DataFrame, variants: Sequence[str]) -> list[Finding]:
    """The traction and braking energy of Eco-DMPC, the baselines and Eco-DMPC without the
    preview; and every strategy but eco-plus (its own findings) that burns less per 100 km than
    Eco-DMPC, with how its gaps moved and why that may be: its leader passed the HDV, its trucks
    went beyond the power limit, or (a hypothesis) they brake away less."""
    if "eco" not in variants:
        return []
    means = runs.groupby("variant", sort=False)[
        [
            "traction_energy_kwh",
            "braking_energy_kwh",
            "fuel_l_per_100km",
            "avg_gap_m",
            "distance_km",
        ]
    ].mean()
    largest_gap = runs.groupby("variant", sort=False)["leader_gap_max_m"].max()
    eco = means.loc["eco"]
    shown = [v for v in ("eco", *BASELINES, NO_PREVIEW_VARIANTS["eco"]) if v in variants]
    found = [
        Finding(
            "fuel.energy",
            {
                "cycle": cycle,
                "energies": tuple(
                    (
                        _variant_label(v),
                        float(means.loc[v, "traction_energy_kwh"]),
                        float(means.loc[v, "braking_energy_kwh"]),
                    )
                    for v in shown
                ),
            },
            "energy",
        )
    ]
    for other in variants:
        if other in ("eco", "eco-plus", *NO_PREVIEW_VARIANTS.values()):
            continue
        theirs = means.loc[other]
        if not theirs["fuel_l_per_100km"] < eco["fuel_l_per_100km"]:
            continue
        values = {
            "cycle": cycle,
            "other": _variant_label(other),
            "per_100km": float(theirs["fuel_l_per_100km"]),
            "eco_per_100km": float(eco["fuel_l_per_100km"]),
            "avg_gap_m": float(theirs["avg_gap_m"]),
            "gap_max_m": float(largest_gap[other]),
            "eco_avg_gap_m": float(eco["avg_gap_m"]),
            "braking_kwh": float(eco["braking_energy_kwh"]),
            "other_braking_kwh": float(theirs["braking_energy_kwh"]),
        }
        found.append(Finding("fuel.beats_eco", values, "energy"))
        theirs_runs = runs[runs["variant"] == other]
        passed = theirs_runs[theirs_runs["leader_passed_hdv"].astype(bool)]
        over_s = float(theirs_runs["power_over_limit_s"].max())
        if len(passed):  # it did not drive the HDV's cycle
            found.append(
                Finding(
                    "fuel.beats_eco_passed_hdv",
                    {
                        **values,
                        "passed": len(passed),
                        "runs": len(theirs_runs),
                        "ahead_m": float(passed["leader_ahead_of_hdv_max_m"].max()),
                        "distance_km": float(means.loc[other, "distance_km"]),
                        "eco_distance_km": float(eco["distance_km"]),
                    },
                    "energy",
                )
            )
        elif over_s > 0:  # SUMO's models know no power limit: not a like-for-like win
            found.append(
                Finding("fuel.beats_eco_beyond_power", {**values, "over_s": over_s}, "energy")
            )
        elif values["other_braking_kwh"] < values["braking_kwh"]:
            found.append(Finding("fuel.beats_eco_braking_less", values, "energy"))
    return found


NO_PREVIEW_VARIANTS = {"eco": "eco-no-preview", "eco-plus": "eco-plus-no-preview"}
"""The variant without the grade preview (``--no-grade-preview``) of each strategy whose
leader previews the grade (``studies.specs.NO_GRADE_PREVIEW``)."""
PREVIEW_EFFECT_PCT = 0.005
"""A grade preview that changes the fuel by less than this [%] has no effect (the rounding of
the report's two decimals)."""


PREVIEW_MASKED_PCT = 1.0
"""A grade preview changing the fuel by less than this [%] while the HDV runs away is
explained (as a hypothesis) by the runaway."""


def _preview_findings(
    cycle: str, runs: pd.DataFrame, band_max_m: float | None = None
) -> list[Finding]:
    """For each strategy run with and without the grade preview: what the preview changes,
    and, where it changes little while the HDV runs away, why that may be."""
    variants = set(runs["variant"])
    found = []
    for strategy, without in NO_PREVIEW_VARIANTS.items():
        if not {strategy, without} <= variants:
            continue
        mine = runs[runs["variant"] == strategy]
        theirs = runs[runs["variant"] == without]
        with_l, without_l = mine["fuel_total_l"].mean(), theirs["fuel_total_l"].mean()
        with_km, without_km = mine["fuel_l_per_100km"].mean(), theirs["fuel_l_per_100km"].mean()
        saving = tables.improvement_pct(with_l, without_l, without_l)
        values = {
            "cycle": cycle,
            "label": _variant_label(strategy),
            "with_l": with_l,
            "without_l": without_l,
            "saving_l_pct": saving,
            "increase_l_pct": -saving,
            "saving_per_100km_pct": tables.improvement_pct(with_km, without_km, without_km),
        }
        if abs(saving) < PREVIEW_EFFECT_PCT:
            key = "preview.no_effect"
        else:
            key = "preview.saves" if saving > 0 else "preview.costs"
        found.append(Finding(key, values, "preview"))
        share = float(mine["leader_beyond_band_pct"].mean())
        masked = share >= RUNAWAY_SHARE_PCT and abs(saving) < PREVIEW_MASKED_PCT
        if band_max_m is not None and masked:
            found.append(
                Finding(
                    "preview.masked_by_runaway",
                    {"cycle": cycle, "share_pct": share, "band_max_m": band_max_m, **values},
                    "preview",
                )
            )
    return found


RUNAWAY_SHARE_PCT = 50.0
"""The HDV has run away when the leader is beyond the Eco-NMPC's gap band for at least this
share of the trip [%]."""


def _runaway_findings(cycle: str, runs: pd.DataFrame, band_max_m: float | None) -> list[Finding]:
    eco = runs[runs["variant"] == "eco"]
    if eco.empty or band_max_m is None:
        return []
    share = float(eco["leader_beyond_band_pct"].mean())
    values = {
        "cycle": cycle,
        "label": strategies.label("eco"),
        "gap_max_m": float(eco["leader_gap_max_m"].max()),
        "band_max_m": band_max_m,
        "share_pct": share,
        "violation_m": float(eco["constraint_violation_max_m"].max()),
    }
    if share >= RUNAWAY_SHARE_PCT:
        key = "runaway.hdv_pulls_away"
    elif share > 0:
        key = "runaway.hdv_ahead_at_times"
    else:
        key = "runaway.hdv_followed"
    return [Finding(key, values, "runaway")]


def _power_findings(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    driven = runs[runs["sumo_driven"]]
    limit = runs["power_limit_kw"].max()
    if driven.empty or not math.isfinite(limit):
        return []
    values = {
        "cycle": cycle,
        "labels": _label_list(list(dict.fromkeys(driven["variant"]))),
        "peak_kw": float(driven["peak_power_kw"].max()),
        "limit_kw": float(limit),
        "over_s": float(driven["power_over_limit_s"].max()),
    }
    key = "power.sumo_driven_exceed" if values["over_s"] > 0 else "power.sumo_driven_within"
    return [Finding(key, values, "power")]


def _interval_detail(table: pd.DataFrame, variant: str, baseline: str, metric: str) -> str:
    """``; saving [%], mean [95 % CI]: us06 +5.63 [+2.41, +8.85] (n = 3), excludes 0, less
    fuel``: per cycle, the variant's saving in ``metric`` against the baseline, paired by
    seed; empty when no cycle has both."""
    parts = []
    for cycle, runs in table.groupby("cycle", sort=False):
        saving = paired_saving_pct(
            _per_seed(runs, baseline, metric), _per_seed(runs, variant, metric)
        )
        if saving.n == 0:
            continue
        verdict = f", excludes 0, {AT_95[saving.sign]}" if saving.sign else ", includes 0"
        verdict = verdict if saving.n > 1 else ""
        parts.append(f"{cycle} {format_interval(saving)}{verdict}")
    return f"; saving [%], mean [{CONFIDENCE_LABEL} CI]: " + "; ".join(parts) if parts else ""


def study_checks(
    table: pd.DataFrame, savings: pd.DataFrame, sections: Sequence[str] = ()
) -> list[dict[str, Any]]:
    """Pass/fail statements on every run (``check``, ``holds``: True, False or None when not
    evaluable, ``detail``: the counts behind it and, for a comparison of fuel, the 95 %
    interval of the saving per cycle, ``_interval_detail``)."""
    checks: list[dict[str, Any]] = []

    def add(check: str, ok: pd.Series, what: str, detail: str = "") -> None:
        checks.append(
            {
                "check": check,
                "holds": bool(ok.all()) if len(ok) else None,
                "detail": f"{int(ok.sum())} of {len(ok)} {what}{detail}",
            }
        )

    add("every run finishes its cycle (not truncated)", ~table["truncated"], "runs")
    add("no collisions", table["collisions"] == 0, "runs")
    add("no teleports", table["teleports"] == 0, "runs")
    if "traffic" in sections:
        add("at least one lane change in every run", table["lane_changes"] >= 1, "runs")
        add("at least one cut-in in every run", table["cut_ins"] >= 1, "runs")
    eco = savings[savings["variant"] == "eco"]
    if "vs_dmpc_l_pct" in eco and eco["vs_dmpc_l_pct"].notna().any():
        add(
            "Eco-DMPC burns less than DMPC (litres)",
            eco["vs_dmpc_l_pct"].dropna() > 0,
            "cycles and seeds",
            _interval_detail(table, "eco", "dmpc", "fuel_total_l"),
        )
        add(
            "Eco-DMPC burns less than DMPC (per 100 km)",
            eco["vs_dmpc_per_100km_pct"].dropna() > 0,
            "cycles and seeds",
            _interval_detail(table, "eco", "dmpc", "fuel_l_per_100km"),
        )
    by_seed = table.pivot_table(
        index=["cycle", "seed"], columns="variant", values="fuel_l_per_100km"
    )
    if {"eco", "idm"} <= set(by_seed.columns):
        pairs = by_seed[["eco", "idm"]].dropna()
        add(
            "Eco-DMPC burns less than IDM (per 100 km)",
            pairs["eco"] < pairs["idm"],
            "cycles and seeds",
            _interval_detail(table, "eco", "idm", "fuel_l_per_100km"),
        )
    if {"eco", "eco-plus"} <= set(by_seed.columns):
        pairs = by_seed[["eco", "eco-plus"]].dropna()
        add(
            f"{_variant_label('eco-plus')} burns no more than Eco-DMPC (per 100 km)",
            pairs["eco-plus"] <= pairs["eco"],
            "cycles and seeds",
            _interval_detail(table, "eco-plus", "eco", "fuel_l_per_100km"),
        )
    columns = _linf_columns(table)
    for variant in LINF_VARIANTS:
        runs = table[table["variant"] == variant]
        if len(columns) > 1 and len(runs):
            add(
                f"{_variant_label(variant)}'s followers' L-inf spacing errors do not grow along "
                "the platoon",
                runs[columns].apply(lambda row: _non_increasing(list(row)), axis=1),
                "runs",
            )
    if "route" in sections:
        limited = table[~table["sumo_driven"] & table["power_limit_kw"].notna()]
        add(
            "the trucks our controllers drive stay within the engine's power limit",
            limited["power_over_limit_s"] == 0,
            "runs",
        )
    for strategy, without in NO_PREVIEW_VARIANTS.items():
        if not {strategy, without} <= set(table["variant"]):
            continue
        pairs = table[table["variant"].isin([strategy, without])].pivot_table(
            index=["cycle", "seed"], columns="variant", values="fuel_total_l"
        )
        pairs = pairs.dropna()
        add(
            f"{_variant_label(strategy)} with the grade preview burns less than without it",
            pairs[strategy] < pairs[without],
            "cycles and seeds",
        )
    return checks


def _band_max_m(root: Path, index: pd.DataFrame) -> float | None:
    """The Eco-NMPC's largest gap to the HDV, from an eco run's configuration [m]."""
    eco = index[index["strategy"] == "eco"]
    if eco.empty:
        return None
    band = gap_band_max_m(load_run(root / eco["run_dir"].iloc[0]))
    return band if math.isfinite(band) else None


def build_study_report(
    index: pd.DataFrame,
    root: str | PathLike[str],
    out_dir: str | PathLike[str],
    spec: StudyReportSpec,
) -> Path:
    """Write the study's tables, ``report.md``, ``study.json`` and ``figures/`` into
    ``out_dir`` from the run folders of ``index`` (``INDEX_COLUMNS``, run folders relative to
    ``root``).

    Returns
    -------
    Path
        The written ``report.md``.
    """
    root, out = Path(root), Path(out_dir)
    table = study_table(index, root)
    summary = summary_table(table)
    savings = savings_frame(table)
    intervals = savings_intervals(table)
    findings = study_findings(table, savings, spec.sections, _band_max_m(root, index))
    checks = study_checks(table, savings, spec.sections)

    fig_dir = out / FIGURES_DIR
    fig_dir.mkdir(parents=True, exist_ok=True)
    figs: dict[str, dict[str, str]] = {}
    for cycle, runs in table.groupby("cycle", sort=False):
        first_seed = runs["seed"].iloc[0]
        shown = runs[runs["seed"] == first_seed]
        loaded = {
            v: load_run(root / d) for v, d in zip(shown["variant"], shown["run_dir"], strict=True)
        }
        route = figures.plot_route_profile(
            loaded,
            fig_dir / f"route_{cycle}.png",
            title=f"Along the route, {cycle} (seed {first_seed})",
            label=_variant_label,
        )
        fuel = figures.plot_fuel_per_distance(
            summary[summary["cycle"] == cycle],
            fig_dir / f"fuel_{cycle}.png",
            title=f"Fuel per 100 km, {cycle}",
            label=_variant_label,
        )
        figs[str(cycle)] = {
            "route": route.relative_to(out).as_posix(),
            "fuel": fuel.relative_to(out).as_posix(),
            "seed": str(first_seed),
        }
        saved = intervals[intervals["cycle"] == cycle]
        if len(saved):
            plotted = figures.plot_savings(
                saved,
                fig_dir / f"savings_{cycle}.png",
                title=f"Saving per 100 km, {cycle} (whiskers: {CONFIDENCE_LABEL} confidence "
                "interval over the paired seeds)",
                label=_variant_label,
            )
            figs[str(cycle)]["savings"] = plotted.relative_to(out).as_posix()

    write_csv_atomic(table, out / STUDY_CSV)
    write_csv_atomic(summary, out / STUDY_SUMMARY_CSV)
    write_csv_atomic(savings, out / STUDY_SAVINGS_CSV)
    write_csv_atomic(intervals, out / STUDY_SAVINGS_CI_CSV)
    text = _markdown(spec, table, summary, intervals, findings, checks, figs)
    report = out / REPORT
    write_text_atomic(text, report)
    write_json_atomic(
        {
            "runs": jsonable(table.to_dict("records")),
            "summary": jsonable(summary.to_dict("records")),
            "savings": jsonable(savings.to_dict("records")),
            "savings_intervals": jsonable(intervals.to_dict("records")),
            "savings_convention": {
                "formula": "(fuel_baseline - fuel) / fuel_baseline * 100, same cycle and seed",
                "baselines": list(BASELINES),
                "interval": f"two-sided {CONFIDENCE_LABEL}, Student's t over the seeds both ran "
                "(mean +- t(n - 1) * sd / sqrt(n), sd with ddof 1); none for one seed",
            },
            "findings": as_records(findings),
            "checks": checks,
            "figures": figs,
            "spec": {"title": spec.title, "intro": spec.intro, "sections": list(spec.sections)},
            "root": os.path.relpath(root, out),
        },
        out / STUDY_JSON,
    )
    return report


def is_study(folder: str | PathLike[str]) -> bool:
    """True when a folder holds a scenario study's ``study.csv`` and ``study.json``."""
    return (Path(folder) / STUDY_CSV).is_file() and (Path(folder) / STUDY_JSON).is_file()


def rebuild_study_report(folder: str | PathLike[str], out_dir: str | PathLike[str]) -> Path:
    """``build_study_report`` again from a study's folder (its ``study.csv`` names the runs,
    its ``study.json`` the report's title, intro and sections), without simulating.

    Raises
    ------
    ValueError
        When the folder's study files are missing or malformed.
    """
    folder = Path(folder)
    try:
        meta = json.loads((folder / STUDY_JSON).read_text())
        spec = StudyReportSpec(
            meta["spec"]["title"], meta["spec"]["intro"], tuple(meta["spec"]["sections"])
        )
        index = pd.read_csv(folder / STUDY_CSV, usecols=list(INDEX_COLUMNS), dtype={"cycle": str})
    except (OSError, KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{folder} is not a study folder: {exc}") from None
    return build_study_report(index, folder / meta.get("root", "."), out_dir, spec)


def _markdown(
    spec: StudyReportSpec,
    table: pd.DataFrame,
    summary: pd.DataFrame,
    intervals: pd.DataFrame,
    findings: list[Finding],
    checks: list[dict[str, Any]],
    figs: Mapping[str, Mapping[str, str]],
) -> str:
    marks = {True: "yes", False: "**no**", None: "not evaluated"}
    seeds = table["seed"].nunique()
    out: list[str] = [f"# {spec.title}\n"]
    if spec.intro.strip():
        out.append(spec.intro.strip() + "\n")
    out.append(
        "Generated by `analysis.study_report.build_study_report` from the run folders below; "
        "every number is read from their `summary.json` and `trajectories.csv`. Savings are "
        "(fuel_baseline - fuel) / fuel_baseline x 100 against the baseline's run of the same "
        "cycle and seed, positive when the strategy burns less"
        + (
            f"; with {seeds} seeds, a fuel cell shows the mean over the seeds and, in "
            "brackets, their range, and a saving or difference the mean over the n seeds both "
            f"strategies ran and, in square brackets, its two-sided {CONFIDENCE_LABEL} confidence "
            "interval: Student's t with n - 1 degrees of freedom over the per-seed values, "
            "paired by seed (mean +- t x sd / sqrt(n))"
            if seeds > 1
            else ""
        )
        + ".\n"
    )
    out += ["## Findings\n", render(findings) or "- none\n"]
    out += [
        "## Checks\n",
        tables.markdown_table(
            pd.DataFrame(
                {
                    "Check": [c["check"] for c in checks],
                    "Holds": [marks[c["holds"]] for c in checks],
                    "Detail": [c["detail"] for c in checks],
                }
            )
        ),
    ]
    for cycle, part in summary.groupby("cycle", sort=False):
        saved = intervals[intervals["cycle"] == cycle]
        out.append(f"## Cycle {cycle}\n")
        out += ["### Fuel\n", _fuel_md(part)]
        out += [
            "### Savings against DMPC and IDM\n",
            "Each strategy against each baseline over the n seeds both ran: the saving in "
            "platoon litres and per 100 km (positive: less fuel) and the difference of the fuel "
            "per 100 km (strategy - baseline, negative: less fuel), each the mean over the "
            f"seeds with its {CONFIDENCE_LABEL} confidence interval in brackets (Student's t over "
            "the paired seeds; none for one seed). The last column: whether the interval of "
            "the saving per 100 km excludes zero.\n",
            _savings_md(saved),
        ]
        out += [
            "### Gaps and L-infinity norms of the spacing errors\n",
            "Average gap: over time and all trucks, the leader's included; the leader's "
            "largest gap is to whatever is ahead of it; L-inf: the largest |spacing error| of "
            "each follower over the steps it follows its platoon predecessor.\n",
            _gaps_md(part),
        ]
        out += [
            "### Safety\n",
            "The worst truck of each run (means over the seeds): the smallest time gap above "
            "5 m/s behind its V2V partner and behind anything, the smallest gap at standstill, "
            "the time moving with less than 2 m outside the 10 s after a cut-in, the time below "
            "the run's safe gap (`safe_gap_m`), the smallest TTC of SUMO's SSM device, and the "
            "safety overrides per truck per 10 minutes (docs/outputs.md, `safety` and `ssm`; "
            "docs/safety.md has the goals).\n",
            _md(part[["variant", *SAFETY_COLUMNS]]),
        ]
        out += [
            "### Energy\n",
            "Summed over the trucks and the steps: the traction energy (eq. 11's P where it is "
            "positive, at the step's mean acceleration), what the trucks brake away (-P x the "
            "driveline efficiency where P is negative: brakes and engine braking), and the "
            "trucks' RMS acceleration. The fuel of eq. 10 grows with the traction energy.\n",
            _md(part[["variant", *ENERGY_COLUMNS]]),
        ]
        if "traffic" in spec.sections:
            out += [
                "### Traffic\n",
                "Events per run (means over the seeds), the time the trucks spent behind "
                "foreign vehicles (summed over the trucks) and how far traffic held the HDV "
                "behind its cycle.\n",
                _md(part[["variant", *TRAFFIC_COLUMNS]], _counts_formats(seeds)),
            ]
        if "route" in spec.sections:
            out += [
                "### Engine power\n",
                "Peak tractive power of any truck by eq. 11 over a step, at its speed, drag "
                "and grade with the step's mean acceleration, and the truck-seconds beyond the "
                "limit, the trucks' `max_power_kw`, which our plant enforces and SUMO's "
                "car-following models do not know.\n",
                _md(part[["variant", *POWER_COLUMNS]]),
            ]
        fig = figs.get(str(cycle))
        if fig:
            caption = (
                f"Along the route ({cycle}, seed {fig['seed']}): elevation (integrated from the "
                "grade under the leader) where the road has a grade, the HDV's and each "
                "leader's speed, the leader's gap and the followers' mean gap."
            )
            out.append(f"![{caption}]({fig['route']})\n")
            out.append(
                f"![Fuel per 100 km by strategy ({cycle}; whiskers: range over the "
                f"seeds)]({fig['fuel']})\n"
            )
            if "savings" in fig:
                out.append(
                    f"![Saving per 100 km against DMPC and IDM by strategy ({cycle}; whiskers: "
                    f"{CONFIDENCE_LABEL} confidence interval over the paired seeds)]"
                    f"({fig['savings']})\n"
                )
    out += [
        "## Runs\n",
        _md(
            table[
                [
                    "cycle",
                    "seed",
                    "variant",
                    "run_dir",
                    "duration_s",
                    "truncated",
                    "collisions",
                    "teleports",
                    "solver_failures",
                    "wall_time_s",
                ]
            ]
        ),
    ]
    text = "\n".join(part.strip("\n") + "\n" for part in out)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return text
