"""A sweep's results table (``results.parquet``, ``docs/outputs.md``): its parameters and
summary tables grouped by any of them.

The parameter columns are those between ``case_id`` and ``status``; the metrics are summarised
over the cases that finished (``status == "ok"``). With a ``seed`` axis, the cases of each other
parameter's values are also paired by seed against the parameter's first value
(``paired_by_seed``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from os import PathLike
from pathlib import Path

import pandas as pd

from analysis.confidence import paired_difference
from outputs.names import RESULTS_PARQUET

SPREAD_METRICS = ("fuel_total_l", "avg_gap_m")
"""Metrics summarised by mean, minimum and maximum."""
COUNT_METRICS = ("collisions", "teleports", "solver_failures")
"""Metrics summarised by their sum."""
SEED_AXIS = "seed"
"""The parameter whose values pair the cases (the SUMO seed: the same traffic)."""
PAIRED_METRIC = "fuel_l_per_100km_mean"
"""The metric compared pair by pair: ``summary.json``'s ``fuel_l_per_100km.mean`` [L/100 km]."""
PAIRED_COLUMNS = (
    "baseline",
    "pairs",
    "diff_l_per_100km",
    "diff_low_l_per_100km",
    "diff_high_l_per_100km",
)
"""Columns ``paired_by_seed`` adds to a summary by parameter."""


class SweepFormatError(ValueError):
    """A folder has no readable results table."""


def is_sweep(folder: str | PathLike[str]) -> bool:
    return (Path(folder) / RESULTS_PARQUET).is_file()


def read_results(folder: str | PathLike[str]) -> pd.DataFrame:
    """``folder/results.parquet``, checked to have ``case_id`` and ``status``."""
    path = Path(folder) / RESULTS_PARQUET
    try:
        frame = pd.read_parquet(path)
    except (OSError, ValueError) as exc:
        raise SweepFormatError(f"cannot read {path}: {exc}") from None
    for column in ("case_id", "status"):
        if column not in frame.columns:
            raise SweepFormatError(f"{path} has no {column} column (see docs/outputs.md)")
    return frame


def parameter_columns(frame: pd.DataFrame) -> list[str]:
    """The parameter columns: those between ``case_id`` and ``status``."""
    columns = list(frame.columns)
    return columns[columns.index("case_id") + 1 : columns.index("status")]


def varied_parameters(frame: pd.DataFrame) -> list[str]:
    """Parameters with more than one value across the cases."""
    return [c for c in parameter_columns(frame) if frame[c].astype(str).nunique() > 1]


def is_numeric_axis(frame: pd.DataFrame, parameter: str) -> bool:
    """True for a varied parameter whose values are all numbers (not booleans)."""
    values = frame[parameter].dropna()
    return (
        parameter in varied_parameters(frame)
        and len(values) == len(frame)
        and pd.api.types.is_numeric_dtype(values)
        and not pd.api.types.is_bool_dtype(values)
    )


def paired_by_seed(frame: pd.DataFrame, parameter: str) -> dict[str, dict[str, object]]:
    """Each value of ``parameter`` against its first value in the table (the baseline), by value
    (as text): ``PAIRED_COLUMNS``, the difference of ``PAIRED_METRIC`` (value - baseline
    [L/100 km], negative: less fuel) over the pairs of finished cases with the same seed and the
    same other parameters, its mean and 95 % interval (``analysis.confidence``). Empty without a
    varied seed axis or the metric, and for the seed axis itself."""
    if (
        parameter == SEED_AXIS
        or SEED_AXIS not in varied_parameters(frame)
        or PAIRED_METRIC not in frame
    ):
        return {}
    ok = frame[frame["status"] == "ok"]
    if ok.empty:
        return {}
    others = [p for p in parameter_columns(frame) if p != parameter]  # the seed among them
    keys = ok[others].astype(str).apply(tuple, axis=1)
    values = ok[parameter].astype(str)
    metric = ok[PAIRED_METRIC].astype(float)
    order = list(dict.fromkeys(frame[parameter].astype(str)))
    baseline = order[0]

    def by_key(value: str) -> pd.Series:
        chosen = values == value
        return pd.Series(metric[chosen].to_numpy(), index=keys[chosen].to_numpy())

    out: dict[str, dict[str, object]] = {
        baseline: {"baseline": baseline, **dict.fromkeys(PAIRED_COLUMNS[1:], math.nan)}
    }
    for value in order[1:]:
        diff = paired_difference(by_key(baseline), by_key(value))
        out[value] = {
            "baseline": baseline,
            "pairs": diff.n,
            "diff_l_per_100km": diff.mean,
            "diff_low_l_per_100km": diff.low,
            "diff_high_l_per_100km": diff.high,
        }
    return out


def summary_by(frame: pd.DataFrame, parameter: str) -> pd.DataFrame:
    """One row per value of ``parameter``: ``cases``, ``ok``, then for the finished cases the
    mean, minimum and maximum of each spread metric, the sum of each count metric and, with a
    seed axis, the paired difference against the first value (``paired_by_seed``)."""
    paired = paired_by_seed(frame, parameter)
    rows = []
    for key, group in frame.groupby(frame[parameter].astype(str), sort=False):
        ok = group[group["status"] == "ok"]
        row: dict[str, object] = {parameter: group[parameter].iloc[0], "cases": len(group)}
        row["ok"] = len(ok)
        for metric in SPREAD_METRICS:
            if metric in ok:
                row[f"{metric}_mean"] = ok[metric].mean()
                row[f"{metric}_min"] = ok[metric].min()
                row[f"{metric}_max"] = ok[metric].max()
        for metric in COUNT_METRICS:
            if metric in ok:
                row[f"{metric}_sum"] = ok[metric].sum()
        row.update(paired.get(str(key), {}))
        rows.append(row)
    table = pd.DataFrame(rows)
    try:
        return table.sort_values(parameter, kind="stable").reset_index(drop=True)
    except TypeError:  # values of mixed types: keep the table's order
        return table


def summaries(frame: pd.DataFrame, by: Sequence[str] | None = None) -> pd.DataFrame:
    """``summary_by`` for each parameter of ``by`` (default: every varied one), stacked in long
    form: ``parameter, value, cases, ok, <metric>_mean, ...``."""
    parameters = list(by) if by else varied_parameters(frame)
    unknown = [p for p in parameters if p not in parameter_columns(frame)]
    if unknown:
        raise SweepFormatError(
            f"no parameter {unknown[0]!r}; the sweep's are {', '.join(parameter_columns(frame))}"
        )
    parts = []
    for parameter in parameters:
        table = summary_by(frame, parameter).rename(columns={parameter: "value"})
        table.insert(0, "parameter", parameter)
        table["value"] = table["value"].astype(str)
        parts.append(table)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()
