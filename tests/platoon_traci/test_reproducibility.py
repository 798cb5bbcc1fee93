"""Reruns are identical: the same inputs and seed give the same trajectories.csv, byte for byte,
apart from the wall-clock column solve_time_ms. Holds whatever the installed versions."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from controllers.params import SolverFaultParams
from controllers.platoon import PlatoonParams
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import SUMMARY, TRAJECTORIES, run_scenario

WALL_CLOCK_COLUMNS = ["solve_time_ms"]
WALL_CLOCK_KEYS = ("wall_time_s", "loop_wall_time_s")


def run_twice(tmp_path: Path, scenario: ScenarioParams, params: PlatoonParams, world: str):
    outs = []
    for name in ("first", "second"):
        run_scenario(scenario, params, tmp_path / name, world_kind=world, quiet=True)
        outs.append(tmp_path / name)
    return outs


def text_without_wall_clock(out: Path) -> pd.DataFrame:
    """The file's cells as written (strings, no float parsing), timing column dropped."""
    frame = pd.read_csv(out / TRAJECTORIES, dtype=str, keep_default_na=False)
    assert set(WALL_CLOCK_COLUMNS) <= set(frame.columns)
    return frame.drop(columns=WALL_CLOCK_COLUMNS)


def summary_without_wall_clock(out: Path) -> dict:
    summary = json.loads((out / SUMMARY).read_text())
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}


def assert_identical(first: Path, second: Path) -> None:
    a, b = text_without_wall_clock(first), text_without_wall_clock(second)
    assert len(a) > 0
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert summary_without_wall_clock(first) == summary_without_wall_clock(second)


def test_an_ideal_rerun_with_forced_solver_failures_is_identical(tmp_path):
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=0.3))
    first, second = run_twice(
        tmp_path, ScenarioParams(strategy="eco", duration_s=60.0), params, "ideal"
    )
    assert_identical(first, second)
    assert (text_without_wall_clock(first)["solver_status"] == "fallback").sum() > 10


@pytest.mark.sumo
def test_a_sumo_rerun_is_identical(tmp_path):
    first, second = run_twice(
        tmp_path, ScenarioParams(strategy="eco", duration_s=60.0), PlatoonParams(), "sumo"
    )
    assert_identical(first, second)
