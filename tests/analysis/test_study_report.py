"""The scenario-study report (`platoon motorway`, `platoon hills`) on small fake run folders:
means and ranges over seeds, savings per seed, checks, findings as data, the elevation."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from analysis import figures, findings
from analysis.study_report import (
    INDEX_COLUMNS,
    StudyReportSpec,
    build_study_report,
    is_study,
    rebuild_study_report,
    savings_frame,
    study_checks,
    study_table,
    summary_table,
)
from outputs.names import STUDY_CSV, STUDY_JSON, STUDY_SAVINGS_CSV, STUDY_SUMMARY_CSV

LINF = {"truck1": 2.0, "truck2": 1.0, "truck3": 0.5}
# (seed, strategy) -> (platoon fuel [L], distance per truck [km], lane changes, cut-ins)
RUNS = {
    (1, "eco"): (40.0, 10.0, 2, 1),
    (1, "dmpc"): (50.0, 10.0, 3, 0),
    (1, "idm"): (44.0, 8.0, 1, 2),
    (2, "eco"): (45.0, 9.0, 1, 1),
    (2, "dmpc"): (42.0, 7.0, 2, 1),
    (2, "idm"): (48.0, 9.0, 4, 3),
}


@pytest.fixture
def study(tmp_path, fake_run):
    rows = []
    for (seed, strategy), (fuel, km, lanes, cuts) in RUNS.items():
        folder = f"us06/seed{seed}/{strategy}"
        per_truck = {f"truck{i}": fuel / 4 for i in range(4)}
        fake_run(
            tmp_path / folder,
            strategy,
            per_truck,
            10.0,
            LINF,
            distance_m={t: km * 1000.0 for t in per_truck},
            fuel_l_per_100km={"mean": fuel / 4 / km * 100},
            lane_changes=lanes,
            cut_ins=cuts,
        )
        rows.append(
            {
                "cycle": "us06",
                "seed": seed,
                "variant": strategy,
                "strategy": strategy,
                "run_dir": folder,
            }
        )
    return tmp_path, pd.DataFrame(rows, columns=list(INDEX_COLUMNS))


def test_summary_means_and_ranges_over_seeds(study):
    root, index = study
    summary = summary_table(study_table(index, root)).set_index("variant")
    assert summary.loc["eco", "runs"] == 2
    assert summary.loc["eco", "fuel_total_l"] == pytest.approx(42.5)
    assert summary.loc["eco", "fuel_total_l_min"] == 40.0
    assert summary.loc["eco", "fuel_total_l_max"] == 45.0
    assert summary.loc["idm", "distance_km"] == pytest.approx(8.5)
    assert summary.loc["dmpc", "fuel_l_per_100km"] == pytest.approx((125.0 + 150.0) / 2)


def test_savings_per_seed_against_the_same_seeds_baseline(study):
    root, index = study
    savings = savings_frame(study_table(index, root)).set_index(["seed", "variant"])
    assert savings.loc[(1, "eco"), "vs_dmpc_l_pct"] == pytest.approx(20.0)  # (50 - 40) / 50
    assert savings.loc[(2, "eco"), "vs_dmpc_l_pct"] == pytest.approx((42 - 45) / 42 * 100)
    # Per 100 km: seed 2, eco 125 L/100 km against DMPC's 150.
    assert savings.loc[(2, "eco"), "vs_dmpc_per_100km_pct"] == pytest.approx(100 / 6)
    assert np.isnan(savings.loc[(1, "dmpc"), "vs_dmpc_l_pct"])


def test_checks_count_what_holds(study):
    root, index = study
    table = study_table(index, root)
    checks = {c["check"]: c for c in study_checks(table, savings_frame(table), ("traffic",))}
    assert checks["no collisions"]["holds"] is True
    assert checks["at least one cut-in in every run"]["holds"] is False
    assert checks["at least one cut-in in every run"]["detail"] == "5 of 6 runs"
    eco = checks["Eco-DMPC burns less than DMPC (litres)"]
    assert eco["holds"] is False and eco["detail"] == "1 of 2 cycles and seeds"
    assert checks["Eco-DMPC burns less than DMPC (per 100 km)"]["holds"] is True


def test_report_files_findings_and_rebuild(study):
    root, index = study
    out = root / "report"
    report = build_study_report(index, root, out, StudyReportSpec("A study", "Why.", ("traffic",)))
    text = report.read_text()
    assert text.startswith("# A study\n\nWhy.")
    assert "### Traffic" in text and "### Engine power" not in text
    assert "42.50 (40.00 to 45.00)" in text  # mean and range over the two seeds
    for name in (STUDY_CSV, STUDY_SUMMARY_CSV, STUDY_SAVINGS_CSV, STUDY_JSON):
        assert (out / name).is_file()
    assert (out / "figures" / "route_us06.png").stat().st_size > 1000
    assert (out / "figures" / "fuel_us06.png").stat().st_size > 1000
    data = json.loads((out / STUDY_JSON).read_text())
    found = [
        findings.Finding(f["key"], f["values"], f["topic"], f["subject"]) for f in data["findings"]
    ]
    ordering = findings.values_of(found, "seeds.ordering")
    eco_vs_dmpc = next(v for v in ordering if v["baseline"] == "DMPC")
    assert (eco_vs_dmpc["wins"], eco_vs_dmpc["wins_l"], eco_vs_dmpc["seeds"]) == (2, 1, 2)
    (ranking,) = findings.values_of(found, "fuel.ranking")
    assert [name for name, _ in ranking["ranking"]] == ["Eco-DMPC", "IDM", "DMPC"]
    assert findings.render(found) in text
    # Rebuilt from the study's own files, without the index or the spec.
    assert is_study(out)
    again = rebuild_study_report(out, root / "again")
    assert again.read_text() == text
    assert pd.read_csv(root / "again" / STUDY_CSV).equals(pd.read_csv(out / STUDY_CSV))


def test_rebuild_refuses_a_folder_without_a_study(tmp_path):
    (tmp_path / STUDY_CSV).write_text("a,b\n1,2\n")
    (tmp_path / STUDY_JSON).write_text("{}")
    with pytest.raises(ValueError, match="not a study folder"):
        rebuild_study_report(tmp_path, tmp_path / "out")


def test_elevation_integrates_the_grade_over_the_position():
    pos = np.arange(0.0, 501.0, 10.0)
    constant = pd.DataFrame({"time_s": pos / 10, "pos_m": pos, "grade": 0.04})
    assert figures.elevation_m(constant).iloc[-1] == pytest.approx(20.0)
    ramp = pd.DataFrame({"time_s": pos, "pos_m": pos, "grade": 1e-4 * pos})  # z = 5e-5 s^2
    z = figures.elevation_m(ramp)
    assert z.to_numpy() == pytest.approx(5e-5 * pos**2)
    assert z.index[0] == 0.0 and z.iloc[0] == 0.0


def test_unknown_section_is_refused():
    with pytest.raises(ValueError, match="unknown report section"):
        StudyReportSpec("t", sections=("weather",))
