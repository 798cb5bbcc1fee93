"""Reading run folders and the derived signals."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from analysis import signals
from analysis.runs import RunFormatError, load_run, number


def test_load_run_reads_the_summary_and_defers_the_trajectories(paper_runs):
    folder = paper_runs(strategies=("eco",))["eco"]
    run = load_run(folder)
    assert run.strategy == "eco" and run.world == "ideal"
    assert run.fuel_l["total"] == pytest.approx(40.28)
    assert run.trucks == ("truck0", "truck1", "truck2", "truck3")
    (folder / "trajectories.csv").unlink()  # not read yet, so the summary still serves
    assert run.avg_gap_m == pytest.approx(10.56)
    with pytest.raises(RunFormatError, match="no trajectories.csv"):
        _ = run.trajectories


def test_trajectories_are_cached_and_typed(paper_runs):
    run = load_run(paper_runs(strategies=("dmpc",))["dmpc"])
    frame = run.trajectories
    assert frame is run.trajectories
    assert frame["solver_status"].iloc[0] == ""  # the HDV's empty status stays a string
    assert pd.api.types.is_float_dtype(frame["u_mps2"])


def test_load_run_errors_say_what_is_wrong(tmp_path):
    with pytest.raises(RunFormatError, match="not a run folder"):
        load_run(tmp_path)
    (tmp_path / "summary.json").write_text("{not json")
    with pytest.raises(RunFormatError, match="not valid JSON"):
        load_run(tmp_path)
    (tmp_path / "summary.json").write_text(json.dumps({"fuel_l": {"total": 1.0}}))
    with pytest.raises(RunFormatError, match="avg_gap_m, linf_spacing_error_m"):
        load_run(tmp_path)


def test_missing_trajectory_columns_are_named(paper_runs):
    folder = paper_runs(strategies=("idm",))["idm"]
    frame = pd.read_csv(folder / "trajectories.csv").drop(columns=["fuel_l"])
    frame.to_csv(folder / "trajectories.csv", index=False)
    with pytest.raises(RunFormatError, match="lacks column.*fuel_l"):
        _ = load_run(folder).trajectories


def test_summary_numbers_follow_the_json_conventions():
    assert math.isnan(number(None))
    assert number("inf") == math.inf and number("-inf") == -math.inf
    assert number(3) == 3.0


def _frame(rows):
    return pd.DataFrame(rows, columns=["time_s", "index", "speed_mps", "fuel_l"])


def test_speed_error_is_predecessor_minus_own_speed():
    frame = _frame(
        [
            (0.0, -1, 10.0, math.nan),
            (0.0, 0, 9.0, 0.1),
            (0.0, 1, 8.5, 0.1),
            (1.0, -1, 12.0, math.nan),
            (1.0, 0, 11.0, 0.2),
            (1.0, 1, 11.5, 0.3),
        ]
    )
    errors = signals.speed_error_mps(frame)
    assert list(errors.columns) == [1]
    assert errors[1].to_numpy() == pytest.approx([0.5, -0.5])


def test_platoon_fuel_starts_at_zero_and_ends_at_the_total():
    frame = _frame(
        [
            (0.0, -1, 1.0, math.nan),
            (0.0, 0, 1.0, 0.1),
            (0.0, 1, 1.0, 0.2),
            (0.5, -1, 1.0, math.nan),
            (0.5, 0, 1.0, 0.3),
            (0.5, 1, 1.0, 0.5),
        ]
    )
    fuel = signals.platoon_fuel_l(frame)
    assert list(fuel.index) == pytest.approx([0.0, 0.5, 1.0])  # end-of-step times
    assert fuel.to_numpy() == pytest.approx([0.0, 0.3, 0.8])
