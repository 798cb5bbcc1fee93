"""The report on a sweep's results table: summary tables by any parameter, a figure per numeric
parameter, from a hand-made ``results.parquet`` whose numbers the test chooses."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analysis import sweeps
from analysis.sweep_report import SUMMARY_CSV, build_sweep_report
from outputs.names import FIGURES_DIR, REPORT, RESULTS_PARQUET
from studies.cli import main


def _results(folder: Path) -> pd.DataFrame:
    """2 strategies x 3 gaps x 2 seeds; fuel = 10 + gap + (1 for dmpc) + seed / 10; one case
    failed."""
    rows = []
    for strategy in ("eco", "dmpc"):
        for gap in (5.0, 8.0, 10.0):
            for seed in (1, 2):
                rows.append(
                    {
                        "case_id": f"{strategy}{gap:g}s{seed}",
                        "strategy": strategy,
                        "gap": gap,
                        "seed": seed,
                        "world": "ideal",
                        "status": "ok",
                        "error": None,
                        "fuel_total_l": 10 + gap + (strategy == "dmpc") + seed / 10,
                        "avg_gap_m": gap + 1,
                        "collisions": 0,
                        "case_wall_time_s": 1.0,
                        "run_dir": f"cases/{strategy}{gap:g}s{seed}",
                    }
                )
    rows[-1].update(status="failed", error="boom", fuel_total_l=np.nan, avg_gap_m=np.nan)
    frame = pd.DataFrame(rows)
    folder.mkdir(parents=True, exist_ok=True)
    frame.to_parquet(folder / RESULTS_PARQUET, index=False)
    return frame


def test_parameters_are_the_columns_between_case_id_and_status(tmp_path):
    frame = _results(tmp_path)
    assert sweeps.parameter_columns(frame) == ["strategy", "gap", "seed", "world"]
    assert sweeps.varied_parameters(frame) == ["strategy", "gap", "seed"]
    assert sweeps.is_numeric_axis(frame, "gap") and not sweeps.is_numeric_axis(frame, "strategy")
    assert not sweeps.is_numeric_axis(frame, "world")


def test_summary_by_a_parameter_is_over_the_finished_cases(tmp_path):
    table = sweeps.summary_by(_results(tmp_path), "gap").set_index("gap")
    assert list(table.index) == [5.0, 8.0, 10.0]
    assert table.loc[5.0, "cases"] == 4 and table.loc[5.0, "ok"] == 4
    assert table.loc[10.0, "ok"] == 3  # the failed case is left out of the numbers
    assert table.loc[5.0, "fuel_total_l_mean"] == pytest.approx(np.mean([15.1, 15.2, 16.1, 16.2]))
    assert table.loc[5.0, "fuel_total_l_min"] == pytest.approx(15.1)
    assert table.loc[10.0, "fuel_total_l_max"] == pytest.approx(21.1)
    assert table.loc[8.0, "collisions_sum"] == 0


def test_report_has_a_table_per_parameter_and_a_figure_per_numeric_one(tmp_path):
    _results(tmp_path / "sweep")
    report = build_sweep_report(tmp_path / "sweep", tmp_path / "out")
    text = report.read_text()
    for heading in ("## By `strategy`", "## By `gap`", "## By `seed`", "## Cases that did not"):
        assert heading in text
    assert "boom" in text
    figures = sorted(p.name for p in (tmp_path / "out" / FIGURES_DIR).iterdir())
    assert figures == ["fuel_vs_gap.png", "fuel_vs_seed.png"]
    summary = pd.read_csv(tmp_path / "out" / SUMMARY_CSV)
    assert set(summary["parameter"]) == {"strategy", "gap", "seed"}
    only = build_sweep_report(tmp_path / "sweep", tmp_path / "by", by=["strategy"])
    assert "## By `gap`" not in only.read_text()


def test_platoon_report_on_a_sweep_folder(tmp_path, capsys):
    _results(tmp_path / "sweep")
    assert main(["report", str(tmp_path / "sweep"), "--by", "gap"]) == 0
    assert (tmp_path / "sweep" / "report" / REPORT).is_file()
    assert "summary_by_parameter.csv" in capsys.readouterr().out
    assert main(["report", str(tmp_path / "sweep"), "--by", "gapp"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no parameter 'gapp'" in err[0]


def test_a_seed_axis_pairs_each_value_with_the_first_by_seed(tmp_path):
    """Fuel per 100 km = 100 + gap + seed x (1 for dmpc): dmpc - eco is the seed at each gap,
    paired with the case of the same seed and gap; gap 8 - gap 5 is 3 in every pair. The
    failed case (dmpc, gap 10, seed 2) pairs with nothing."""
    frame = _results(tmp_path / "sweep")
    frame["fuel_l_per_100km_mean"] = (
        100 + frame["gap"] + frame["seed"] * (frame["strategy"] == "dmpc")
    ).where(frame["status"] == "ok")
    frame.to_parquet(tmp_path / "sweep" / RESULTS_PARQUET, index=False)

    by_strategy = sweeps.summary_by(frame, "strategy").set_index("strategy")
    eco, dmpc = by_strategy.loc["eco"], by_strategy.loc["dmpc"]
    assert eco["baseline"] == "eco" and np.isnan(eco["pairs"]) and np.isnan(eco["diff_l_per_100km"])
    assert dmpc["pairs"] == 5  # 3 gaps x 2 seeds, less the failed case
    assert dmpc["diff_l_per_100km"] == pytest.approx((1 + 2 + 1 + 2 + 1) / 5)
    # Five differences 1, 2, 1, 2, 1: s = sqrt(1.2 / 4), t_{0.975, 4} = 2.776445 from a table.
    half = 2.776445105 * np.sqrt(1.2 / 4) / np.sqrt(5)
    assert dmpc["diff_low_l_per_100km"] == pytest.approx(1.4 - half)
    gap = sweeps.summary_by(frame, "gap").set_index("gap")
    assert gap.loc[8.0, "diff_l_per_100km"] == pytest.approx(3.0)
    assert gap.loc[8.0, "diff_high_l_per_100km"] == pytest.approx(3.0)  # no spread
    assert gap.loc[10.0, "pairs"] == 3
    assert "baseline" not in sweeps.summary_by(frame, "seed")

    text = build_sweep_report(tmp_path / "sweep", tmp_path / "out").read_text()
    assert "Against strategy = eco: fuel per 100 km difference [L/100 km] (95 % CI)" in text
    assert f"| 5 | +1.40 [{1.4 - half:+.2f}, {1.4 + half:+.2f}] |" in text
    assert "| +3.00 [+3.00, +3.00] |" in text
    summary = pd.read_csv(tmp_path / "out" / SUMMARY_CSV)
    assert set(sweeps.PAIRED_COLUMNS) <= set(summary.columns)
    # `platoon report DIR` on the sweep's folder writes the same.
    assert main(["report", str(tmp_path / "sweep")]) == 0
    assert (tmp_path / "sweep" / "report" / REPORT).read_text() == text


def test_without_a_seed_axis_nothing_is_paired(tmp_path):
    frame = _results(tmp_path / "sweep")
    frame = frame[frame["seed"] == 1].assign(fuel_l_per_100km_mean=100.0)
    assert "baseline" not in sweeps.summary_by(frame, "strategy")
