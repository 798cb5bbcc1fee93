"""The studies' tables (``sweep.csv``, ``sensitivity.csv``, ``sensitivity_savings.csv``), built
from a sweep's results table (columns in ``docs/outputs.md``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import pandas as pd

from analysis.explanations import sensitivity_savings
from platoon_sweep.cases import Case
from studies.specs import SensitivityCell


def _rows(table: pd.DataFrame) -> dict[str, dict[str, Any]]:
    return {row["case_id"]: row for row in table.to_dict("records")}


def _truck_fuel_columns(row: dict[str, Any]) -> list[str]:
    return [c for c in row if c.startswith("fuel_truck") and c.endswith("_l")]


def sweep_frame(gap_cases: Sequence[tuple[float, Case]], table: pd.DataFrame) -> pd.DataFrame:
    """Fig. 2's table: ``desired_gap_m, total_fuel_l, fuel_truck0_l, .., avg_gap_m``, by gap."""
    rows = _rows(table)
    out = []
    for gap, case in gap_cases:
        row = rows[case.case_id]
        line: dict[str, float] = {"desired_gap_m": gap, "total_fuel_l": row["fuel_total_l"]}
        line.update({c: row[c] for c in _truck_fuel_columns(row) if pd.notna(row[c])})
        line["avg_gap_m"] = row["avg_gap_m"]
        out.append(line)
    return pd.DataFrame(out).sort_values("desired_gap_m").reset_index(drop=True)


def sensitivity_frames(
    cells: Sequence[SensitivityCell], table: pd.DataFrame
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The long table (``parameter, value, baseline, strategy, total_fuel_l, avg_gap_m``) and
    the Table IV savings of the platoon totals per setting (``parameter, value, baseline``,
    ``<a>_vs_<b>_pct``)."""
    rows = _rows(table)
    long = pd.DataFrame(
        [
            {
                "parameter": cell.parameter,
                "value": cell.value,
                "baseline": cell.baseline,
                "strategy": strategy,
                "total_fuel_l": rows[case.case_id]["fuel_total_l"],
                "avg_gap_m": rows[case.case_id]["avg_gap_m"],
            }
            for cell in cells
            for strategy, case in cell.cases.items()
        ]
    )
    savings = sensitivity_savings(long)
    savings.insert(2, "baseline", [cell.baseline for cell in cells])
    return long, savings[[c for c in savings.columns if not c.endswith("_total_l")]]
