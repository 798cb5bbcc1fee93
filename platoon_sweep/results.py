"""The results table of a sweep: one row per case, ``results.parquet`` and ``results.csv``.

Columns, in order (documented in ``docs/outputs.md``): ``case_id``; the parameter columns
(``cases.parameter_columns``); ``status`` and ``error``; the run's summary numbers, flattened
(``fuel_l: {"truck0": ...}`` becomes ``fuel_truck0_l``, every scalar key stays as it is, so a key a
run adds later becomes a column by itself); ``case_wall_time_s``; ``run_dir``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from outputs.names import RESULTS_CSV, RESULTS_PARQUET
from outputs.writing import number, write_csv_atomic, write_parquet_atomic
from platoon_sweep.cases import Case, parameter_values
from platoon_traci.cycle import InputError

STATUSES = ("ok", "failed", "interrupted")
"""A case's status: finished, failed (``error`` says why), or not finished when the sweep
stopped (rerunning the sweep runs it)."""
UNIT_SUFFIXES = ("_mps2", "_mps", "_pct", "_ms", "_l", "_m", "_s")
"""Unit suffixes kept last when a summary dict is flattened (``fuel_l`` -> ``fuel_truck0_l``)."""
ENGINE_COLUMNS = ("case_wall_time_s", "run_dir")
"""Columns the engine adds after the summary's."""


def _scalar(value: Any) -> Any:
    if value in ("inf", "-inf"):  # how summary.json writes infinities
        return number(value)
    return value


def _flatten(prefix: str, key: str, value: Any, columns: dict[str, Any], depth: int) -> None:
    if isinstance(value, Mapping):
        if depth == 0:
            return
        suffix = next((s for s in UNIT_SUFFIXES if key.endswith(s)), "")
        stem = f"{prefix}{key.removesuffix(suffix) if suffix else key}"
        for sub, item in value.items():
            if isinstance(item, Mapping):
                _flatten(f"{stem}_", str(sub), item, columns, depth - 1)
            elif item is None or isinstance(item, (bool, int, float, str)):
                columns[f"{stem}_{sub}{suffix}"] = _scalar(item)
    elif value is None or isinstance(value, (bool, int, float, str)):
        columns[f"{prefix}{key}"] = _scalar(value)


def flatten_summary(summary: Mapping[str, Any]) -> dict[str, Any]:
    """The summary's numbers as columns: scalars as they are, dicts of scalars as
    ``<stem>_<key><unit suffix>``, and the sections of dicts (``safety``, ``ssm``) one level
    deeper (``safety: {"min_time_gap_s": {"truck0": ...}}`` becomes
    ``safety_min_time_gap_truck0_s``); ``config``, ``case_id`` (the row's own, checked by the
    case's process) and deeper values are left out."""
    columns: dict[str, Any] = {}
    for key, value in summary.items():
        if key not in ("config", "case_id"):
            _flatten("", key, value, columns, depth=2)
    return columns


def result_row(
    case: Case,
    parameters: Sequence[str],
    status: str,
    error: str | None = None,
    summary: Mapping[str, Any] | None = None,
    case_wall_time_s: float | None = None,
) -> dict[str, Any]:
    """One row of the table (see the module docstring)."""
    if status not in STATUSES:
        raise ValueError(f"unknown status {status!r}")
    row: dict[str, Any] = {"case_id": case.case_id, **parameter_values(case, parameters)}
    row["status"] = status
    row["error"] = error
    row.update(flatten_summary(summary or {}))
    row["case_wall_time_s"] = case_wall_time_s
    row["run_dir"] = case.folder
    return row


def results_frame(rows: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    """The table, engine columns last; boolean columns with gaps stay boolean (nullable)."""
    frame = pd.DataFrame(list(rows))
    if frame.empty:
        return pd.DataFrame(columns=["case_id", "status", "error", *ENGINE_COLUMNS])
    frame = frame[[c for c in frame.columns if c not in ENGINE_COLUMNS] + list(ENGINE_COLUMNS)]
    for column in frame.columns:
        if frame[column].dtype == object and _inferred(frame[column]) == "boolean":
            frame[column] = frame[column].astype("boolean")
    return frame


def _inferred(column: pd.Series) -> str:
    return pd.api.types.infer_dtype(column, skipna=True)


def write_results(frame: pd.DataFrame, out_dir: Path) -> tuple[Path, Path]:
    """``results.parquet`` and ``results.csv`` in ``out_dir``, each atomically."""
    parquet, csv = out_dir / RESULTS_PARQUET, out_dir / RESULTS_CSV
    write_parquet_atomic(frame, parquet)
    write_csv_atomic(frame, csv)
    return parquet, csv


def read_results(out_dir: Path) -> dict[str, dict[str, Any]]:
    """The outcome columns (``status`` and those after it) of the rows an earlier run of the
    sweep wrote, by case id; empty when there is none."""
    path = out_dir / RESULTS_PARQUET
    if not path.is_file():
        return {}
    try:
        frame = pd.read_parquet(path)
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read {path} ({exc}); delete it to start the sweep over") from None
    if "case_id" not in frame.columns or "status" not in frame.columns:
        raise InputError(
            f"{path} is not a sweep's results table; delete it or choose another --out"
        )
    outcome = list(frame.columns[list(frame.columns).index("status") :])
    return {
        case_id: dict(zip(outcome, values, strict=True))
        for case_id, values in zip(
            frame["case_id"], frame[outcome].itertuples(index=False), strict=True
        )
    }
