"""The fault study's report over seeds: paired fuel changes with their intervals, worst safety
figures; with one seed the table of today. Results tables are built by the engine's own code
(``platoon_sweep.results``) from hand-written summaries."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from analysis.faults import CELLS_CSV, FAULTS_CSV, FAULTS_MD, FaultRun, build_faults_report
from platoon_sweep.cases import Case
from platoon_sweep.results import result_row, results_frame

DOCS = Path(__file__).resolve().parents[2] / "docs"
FREE = {"v2v_delay": 0.0, "v2v_loss": 0.0, "gap_noise_std": 0.0, "speed_noise_std": 0.0}
LOSSY = {**FREE, "v2v_loss": 0.5}
NOISY = {**FREE, "gap_noise_std": 0.5, "speed_noise_std": 0.2}


def _summary(litres, per_100km, linf, collisions=0, overrides=0):
    return {
        "fuel_l": {"truck0": litres / 2, "truck1": litres / 2, "total": litres},
        "fuel_l_per_100km": {"truck0": per_100km, "mean": per_100km},
        "linf_spacing_error_m": dict(zip(("truck1", "truck2", "truck3"), linf, strict=True)),
        "collisions": collisions,
        "safety_overrides": overrides,
        "solver_failures": 0,
        "v2v": {"messages_lost": 10, "stale_instants": 1, "max_plan_age_s": 2.0},
        "safety": {"min_time_gap_platoon_s": {"truck0": 0.8, "truck1": 0.5}},
        "ssm": {"min_ttc_s": {"truck0": 3.0, "truck1": None}},
    }


RUNS = {
    # seed: (fault-free, 50 % loss, noise), each (litres, L/100 km, L-inf FT1-FT3, ...)
    42: (
        (36.0, 40.0, (1.0, 0.8, 0.5)),
        (37.8, 44.0, (3.0, 2.0, 1.0), 0, 3),  # +5 % in litres, +10 % per 100 km
        (36.0, 40.0, (1.0, 0.8, 0.5)),
    ),
    43: (
        (40.0, 50.0, (1.0, 0.8, 0.5)),
        (42.0, 52.5, (2.5, 4.0, 1.5), 1, 7),  # +5 %, +5 %; L-inf grows along the platoon
        (40.0, 50.0, (1.0, 0.8, 0.5)),
    ),
}


def _study(seeds):
    cases, rows = [], []
    for seed in seeds:
        for faults, numbers in zip((FREE, LOSSY, NOISY), RUNS[seed], strict=True):
            folder = f"seed{seed}/{len(cases)}"
            case = Case({}, f"case{len(cases)}", (), folder)
            cases.append((FaultRun(seed, faults, folder), case))
            rows.append(result_row(case, [], "ok", summary=_summary(*numbers)))
    return cases, results_frame(rows)


def _table_rows(text):
    return [line for line in text.splitlines() if line.startswith("|")]


def test_two_seeds_pair_each_setting_with_the_fault_free_run_of_its_seed(tmp_path):
    cases, results = _study((42, 43))
    text = build_faults_report(cases, results, tmp_path, tmp_path / "figures").read_text()
    header, _, free, lossy, noisy = _table_rows(text)
    assert "seeds (n)" in header and "95 % CI" in header
    assert "n = 2 seeds (42-43" in text and "Student's t" in text
    # Per 100 km: +10 % and +5 %: mean 7.5, s = 3.536, t(0.975, 1) = 12.706, half width 31.77.
    assert "| +7.5 [-24.3, +39.3] |" in lossy
    # In litres: +5 % in both seeds, no spread.
    assert "| +5.0 [+5.0, +5.0] |" in lossy
    assert "| +0.0 [+0.0, +0.0] |" in free and "-0.0" not in free
    cells = lossy.split(" | ")
    assert cells[4:10] == ["2", "1", "7", "0", "3.00 / 4.00 / 1.50", "**no** (1 of 2)"]
    assert "| yes |" in noisy
    assert "1 collisions in all (the goal is none)" in text
    table = pd.read_csv(tmp_path / FAULTS_CSV)
    assert list(table["seed"]) == [42, 42, 42, 43, 43, 43]
    assert list(table["fuel_change_pct"].round(6)) == [0.0, 5.0, 0.0, 0.0, 5.0, 0.0]
    cell = pd.read_csv(tmp_path / CELLS_CSV).iloc[1]
    assert cell["change_pct"] == pytest.approx(7.5)
    assert cell["change_low_pct"] == pytest.approx(7.5 - 12.7062047 * 2.5)
    assert cell["change_l_pct"] == pytest.approx(5.0) and cell["change_seeds"] == 2
    assert (tmp_path / "figures" / "faults_heatmap.png").stat().st_size > 0


def test_one_seed_keeps_the_table_of_the_published_report(tmp_path):
    cases, results = _study((43,))
    text = build_faults_report(cases, results, tmp_path, tmp_path / "figures").read_text()
    published = _table_rows((DOCS / FAULTS_MD).read_text())
    header, rule, free, lossy, _ = _table_rows(text)
    assert (header, rule) == tuple(published[:2])
    assert "CI" not in text and "(seed 43, `--seeds`)" in text
    assert "| 2.50 / 4.00 / 1.50 | **no** | 42.00 | +5.0 |" in lossy
