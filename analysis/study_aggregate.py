"""A scenario study's table aggregated: means and ranges over the seeds (``summary_table``),
each run's savings against the baselines of the same cycle and seed (``savings_frame``), and
those savings paired by seed with their 95 % confidence intervals (``savings_intervals``,
``analysis.confidence``)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import pandas as pd

from analysis import tables
from analysis.confidence import PairedInterval, paired_difference, paired_saving_pct
from analysis.study_metrics import INDEX_COLUMNS

BASELINES = tables.SAVINGS_BASELINES
"""Savings are measured against these strategies' runs of the same cycle and seed."""


SPREAD_METRICS = ("fuel_total_l", "distance_km", "fuel_l_per_100km")
"""Metrics whose minimum and maximum over the seeds the report shows beside the mean."""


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


def per_seed(runs: pd.DataFrame, variant: str, metric: str) -> pd.Series:
    """One cycle's ``metric`` of ``variant``, indexed by seed."""
    rows = runs[runs["variant"] == variant]
    return pd.Series(rows[metric].to_numpy(dtype=float), index=rows["seed"].to_numpy())


def pair_intervals(runs: pd.DataFrame, variant: str, baseline: str) -> dict[str, PairedInterval]:
    """One cycle's intervals of ``variant`` against ``baseline`` over the seeds both ran, by
    column stem (``SAVING_INTERVALS``)."""
    return {
        stem: interval(per_seed(runs, baseline, metric), per_seed(runs, variant, metric))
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


def interval_from_row(row: Mapping[str, Any], stem: str, unit: str) -> PairedInterval:
    """An interval back from a row of ``savings_intervals``."""
    return PairedInterval(
        int(row["seeds"]), row[f"{stem}{unit}"], row[f"{stem}_low{unit}"], row[f"{stem}_high{unit}"]
    )


AT_95 = {1: "less fuel", -1: "more fuel", 0: "no difference shown"}
"""What the interval of a saving says, by its sign (``PairedInterval.sign``)."""
