"""The trajectory schema (``outputs.schema``) is the one the recorder writes, docs/outputs.md
documents, the analysis reads and the fixtures fake."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analysis.runs import REQUIRED_COLUMNS, read_trajectories
from outputs.schema import (
    TRAJECTORY_COLUMN_NAMES,
    TRAJECTORY_COLUMNS,
    TRAJECTORY_TEXT_COLUMNS,
    Column,
)
from platoon_traci.records import Recorder
from platoon_traci.world import VehicleSnapshot

DOCS = Path(__file__).resolve().parents[2] / "docs" / "outputs.md"


def _documented() -> list[tuple[str, str]]:
    """(column, unit) of each row of the ``trajectories.csv`` table in docs/outputs.md, a row
    naming several columns (`` `x_m`, `y_m` ``) giving each of them."""
    section = DOCS.read_text().split("## `trajectories.csv`", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| `")]
    out = []
    for row in rows:
        names, unit = (cell.strip() for cell in row.strip("|").split("|")[:2])
        out += [(name, unit) for name in re.findall(r"`([^`]+)`", names)]
    return out


def test_docs_list_exactly_the_schema_in_its_order_with_its_units():
    assert _documented() == [(c.name, c.unit) for c in TRAJECTORY_COLUMNS]


def _recorded_frame() -> pd.DataFrame:
    """Two steps of a real ``Recorder`` with the HDV and one truck."""
    recorder = Recorder(["hdv", "truck0"], max_steps=2)
    for k in range(2):
        snaps = [
            VehicleSnapshot(110.0 + k, 10.0, 0.0, 16.5, "road", 0, 110.0 + k, 0.0),
            VehicleSnapshot(100.0 + k, 9.0, 0.5, 16.5, "road", 1, 100.0 + k, 0.0),
        ]
        recorder.record(
            0.1 * k,
            snaps,
            [np.nan, 5.0],
            safe_gaps=[np.nan, 2.0],
            grade=[0.0, 0.01],
            accel=[0.0, 0.5],
            u=[np.nan, 0.5],
            spacing_error=[np.nan, np.nan],
            solve_ms=[np.nan, 1.0],
            status=["", "ok"],
            predecessor=["", "hdv"],
            follow_mode=["", "platoon"],
            cycle_speed=10.0,
        )
    return recorder.to_frame()


def test_the_recorder_writes_exactly_the_schema_in_its_order_with_its_types():
    frame = _recorded_frame()
    assert tuple(frame.columns) == TRAJECTORY_COLUMN_NAMES
    kinds = {
        "float": pd.api.types.is_float_dtype,
        "int": pd.api.types.is_integer_dtype,
        "str": lambda s: not pd.api.types.is_numeric_dtype(s),
    }
    wrong = [c.name for c in TRAJECTORY_COLUMNS if not kinds[c.dtype](frame[c.name])]
    assert wrong == []


def test_a_recorded_frame_reads_back_with_the_schema(tmp_path):
    """What the recorder writes, the analysis reads: the text columns as text, the HDV's empty
    ones as empty strings, the numbers as numbers."""
    path = tmp_path / "trajectories.csv"
    _recorded_frame().to_csv(path, index=False)
    frame = read_trajectories(path)
    assert tuple(frame.columns) == TRAJECTORY_COLUMN_NAMES
    hdv = frame[frame["index"] == -1].iloc[0]
    assert [hdv[c] for c in ("predecessor_id", "follow_mode", "solver_status")] == ["", "", ""]
    truck = frame[frame["index"] == 0].iloc[0]
    assert (truck["predecessor_id"], truck["follow_mode"], truck["gap_m"]) == (
        "hdv",
        "platoon",
        5.0,
    )


def test_the_readers_and_the_fixture_take_their_columns_from_the_schema(tmp_path, fake_run):
    assert set(REQUIRED_COLUMNS) <= set(TRAJECTORY_COLUMN_NAMES)
    assert set(TRAJECTORY_TEXT_COLUMNS) == {
        "vehicle_id",
        "role",
        "edge_id",
        "predecessor_id",
        "follow_mode",
        "solver_status",
    }
    folder = fake_run(tmp_path / "run", "eco", {"truck0": 1.0, "truck1": 1.0}, 5.0, {"truck1": 0.5})
    header = pd.read_csv(folder / "trajectories.csv", nrows=0)
    assert tuple(header.columns) == TRAJECTORY_COLUMN_NAMES


def test_a_column_of_an_unknown_type_is_refused():
    with pytest.raises(ValueError, match="dtype 'bool' is not one of"):
        Column("flag", "bool", "-", "a flag")
