"""The report builder and the figures on small stored runs."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from analysis import figures
from analysis.report import COMPARISON, NOTES_BEGIN, NOTES_END, build_report


@pytest.fixture
def sweep_csv(tmp_path):
    path = tmp_path / "sweep.csv"
    pd.DataFrame({"desired_gap_m": [10.0, 5.0, 15.0], "total_fuel_l": [40.6, 40.3, 41.0]}).to_csv(
        path, index=False
    )
    return path


@pytest.mark.slow  # several seconds
def test_report_has_the_tables_the_figures_and_the_json(tmp_path, paper_runs, sweep_csv):
    sensitivity = tmp_path / "sensitivity.csv"
    pd.DataFrame(
        {"parameter": ["tau_s"] * 2, "value": [0.3, 0.7], "total_fuel_l": [40.0, 40.9]}
    ).to_csv(sensitivity, index=False)
    out = tmp_path / "report"
    report = build_report(
        paper_runs(),
        out,
        sweep_csv=sweep_csv,
        sensitivity_csv=sensitivity,
        notes="Our fuel model uses lambda defaults.",
    )
    text = report.read_text()
    for heading in (
        "## Table III",
        "## Table IV",
        "## Table V",
        "## L-infinity",
        "## Differences from the paper",
        "## Notes",
        "## Figures",
    ):
        assert heading in text
    assert "| Eco-DMPC | Leader | 10.47 | 10.47 | +0.00 | +0.0 |" in text
    assert "| Eco-DMPC vs DMPC | Leader |" in text
    assert "| IDM | 77.71 | 77.71 | +0.00 | +0.0 |" in text
    assert "### Numbers beyond the thresholds\n\n- none" in text
    notes = text[text.index(NOTES_BEGIN) : text.index(NOTES_END)]
    assert "Our fuel model uses lambda defaults." in notes

    names = ("fig3_leader", "fig4_followers", "fuel_cumulative", "fig2_fuel_vs_gap", "sensitivity")
    for name in names:
        png = out / "figures" / f"{name}.png"
        assert png.stat().st_size > 1000
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"](figures/{name}.png)" in text  # relative, so the folder can move

    data = json.loads((out / COMPARISON).read_text())
    assert set(data["tables"]) == {
        "fuel_l",
        "improvement_pct",
        "savings_pct",
        "avg_gap_m",
        "linf_spacing_error_m",
        "safety",
        "fuel_vs_desired_gap",
    }
    first = data["tables"]["fuel_l"][0]
    assert first["strategy"] == "eco" and first["ours_l"] == pytest.approx(10.47)
    assert data["tables"]["linf_spacing_error_m"][-1]["paper_m"] is None  # NaN as null
    assert data["flags"] == []
    assert all(c["holds"] for c in data["claims"][:2])
    assert data["tables"]["fuel_vs_desired_gap"][0]["desired_gap_m"] == 5.0  # sorted


def test_differences_are_flagged_from_the_numbers(tmp_path, paper_runs):
    # DMPC 20 % cheaper: Table III off by 20 %, DMPC now beats IDM (sign change in Table IV).
    out = tmp_path / "report"
    build_report(paper_runs(scale={"dmpc": 0.8}), out)
    data = json.loads((out / COMPARISON).read_text())
    flags = "\n".join(data["flags"])
    assert "Table III, DMPC Leader: ours 10.21 L vs paper 12.76 L (-20.0 %)" in flags
    assert "Table IV, DMPC vs IDM, Total" in flags and "opposite sign" in flags
    assert "Table III, IDM" not in flags
    claims = {c["claim"][:20]: c["holds"] for c in data["claims"]}
    assert claims["The IDM platoon burn"] is False
    assert claims["Total fuel grows wit"] is None  # no sweep given
    text = (out / "report.md").read_text()
    assert "_No explanatory notes were given" in text
    assert "fig2_fuel_vs_gap" not in text


def test_run_problems_are_listed(tmp_path, fake_run):
    run = fake_run(
        tmp_path / "eco",
        "eco",
        {f"truck{i}": 10.0 for i in range(4)},
        10.0,
        {"truck1": 2.0, "truck2": 1.0, "truck3": 0.5},
        duration_s=100.0,
        truncated=True,
        solver_failures=3,
        constraint_violation_max_m=0.25,
    )
    out = tmp_path / "report"
    build_report({"eco": run}, out)
    problems = "\n".join(json.loads((out / COMPARISON).read_text())["run_problems"])
    assert "truncated" in problems
    assert "100 s simulated" in problems
    assert "3 control instant(s) with a solver failure" in problems
    assert "up to 0.25 m" in problems
    assert "no run for DMPC, IDM" in problems
    assert "_No data: the runs this table needs were not given._" in (out / "report.md").read_text()


def test_a_mislabelled_run_is_refused(tmp_path, paper_runs):
    runs = paper_runs(strategies=("eco",))
    with pytest.raises(ValueError, match="given as 'dmpc' but its summary says strategy 'eco'"):
        build_report({"dmpc": runs["eco"]}, tmp_path / "report")


def test_sweep_without_its_columns_is_refused(tmp_path):
    bad = tmp_path / "sweep.csv"
    pd.DataFrame({"gap": [5.0], "fuel": [40.0]}).to_csv(bad, index=False)
    with pytest.raises(ValueError, match="desired_gap_m, total_fuel_l"):
        figures.plot_fuel_vs_gap(bad, tmp_path / "fig2.png")
