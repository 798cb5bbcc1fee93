"""The scenario-study report (`platoon motorway`, `platoon hills`) on small fake run folders:
means and ranges over seeds, savings per seed and their paired 95 % intervals, checks, findings
as data, the elevation."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from analysis import figures, findings
from analysis.study_aggregate import savings_frame, savings_intervals, summary_table
from analysis.study_checks import study_checks
from analysis.study_metrics import INDEX_COLUMNS, study_table
from analysis.study_report import build_study_report, is_study, rebuild_study_report
from analysis.study_spec import StudyReportSpec
from outputs.names import (
    STUDY_CSV,
    STUDY_JSON,
    STUDY_SAVINGS_CI_CSV,
    STUDY_SAVINGS_CSV,
    STUDY_SUMMARY_CSV,
)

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
    # Litres: seed 1 saves 20 %, seed 2 -7.14 %: mean 6.43, half-width t_{0.975,1} x 27.14 / 2.
    assert eco["holds"] is False
    assert eco["detail"] == (
        "1 of 2 cycles and seeds; saving [%], mean [95 % CI]: us06 +6.43 [-166.01, +178.87] "
        "(n = 2), includes 0"
    )
    assert checks["Eco-DMPC burns less than DMPC (per 100 km)"]["holds"] is True


@pytest.mark.slow  # several seconds
def test_report_files_findings_and_rebuild(study):
    root, index = study
    out = root / "report"
    report = build_study_report(index, root, out, StudyReportSpec("A study", "Why.", ("traffic",)))
    text = report.read_text()
    assert text.startswith("# A study\n\nWhy.")
    assert "### Traffic" in text and "### Engine power" not in text
    assert "42.50 (40.00 to 45.00)" in text  # mean and range over the two seeds
    for name in (STUDY_CSV, STUDY_SUMMARY_CSV, STUDY_SAVINGS_CSV, STUDY_SAVINGS_CI_CSV, STUDY_JSON):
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


T_975_2 = 4.302652729749464
"""Student's t quantile for a two-sided 95 % interval over three seeds (two degrees of
freedom), from a table."""


def test_savings_over_three_seeds_with_their_paired_intervals(tmp_path, fake_run):
    """DMPC burns 50 L in every seed, Eco-DMPC 45, 40 and 44 L, all over 10 km: savings of 10,
    20 and 12 % (mean 14, s = sqrt(28)), 12.5, 25 and 15 L/100 km less (mean 17.5,
    s = sqrt(43.75))."""
    rows = []
    for seed, eco in zip((42, 43, 44), (45.0, 40.0, 44.0), strict=True):
        for strategy, fuel in (("eco", eco), ("dmpc", 50.0)):
            folder = f"us06/seed{seed}/{strategy}"
            per_truck = {f"truck{i}": fuel / 4 for i in range(4)}
            fake_run(
                tmp_path / folder,
                strategy,
                per_truck,
                10.0,
                LINF,
                distance_m={t: 10_000.0 for t in per_truck},
                fuel_l_per_100km={"mean": fuel / 4 / 10.0 * 100},
            )
            rows.append(
                {"cycle": "us06", "seed": seed, "variant": strategy, "strategy": strategy}
                | {"run_dir": folder}
            )
    index = pd.DataFrame(rows, columns=list(INDEX_COLUMNS))
    saving_half = T_975_2 * np.sqrt(28.0) / np.sqrt(3.0)
    diff_half = T_975_2 * np.sqrt(43.75) / np.sqrt(3.0)

    intervals = savings_intervals(study_table(index, tmp_path)).set_index(["variant", "baseline"])
    eco = intervals.loc[("eco", "dmpc")]
    assert eco["seeds"] == 3
    assert eco["saving_per_100km_pct"] == pytest.approx(14.0)
    assert eco["saving_per_100km_low_pct"] == pytest.approx(14.0 - saving_half)
    assert eco["saving_l_high_pct"] == pytest.approx(14.0 + saving_half)  # the same distance
    assert eco["diff_l_per_100km"] == pytest.approx(-17.5)
    assert eco["diff_high_l_per_100km"] == pytest.approx(-17.5 + diff_half)
    assert list(intervals.index) == [("eco", "dmpc")]  # no baseline against itself, none IDM

    out = tmp_path / "report"
    text = build_study_report(index, tmp_path, out, StudyReportSpec("Three seeds")).read_text()
    # Strategy, baseline, n, litres, per 100 km, difference, what the interval says.
    row = next(line for line in text.splitlines() if line.startswith("| Eco-DMPC | DMPC |"))
    assert row == (
        "| Eco-DMPC | DMPC | 3 | +14.00 [+0.86, +27.14] | +14.00 [+0.86, +27.14] "
        "| -17.50 [-33.93, -1.07] | less fuel |"
    )
    assert "Student's t with n - 1 degrees of freedom" in text
    assert (out / "figures" / "savings_us06.png").stat().st_size > 1000
    data = json.loads((out / STUDY_JSON).read_text())
    checks = {c["check"]: c for c in data["checks"]}
    assert checks["Eco-DMPC burns less than DMPC (per 100 km)"]["detail"] == (
        "3 of 3 cycles and seeds; saving [%], mean [95 % CI]: us06 +14.00 [+0.86, +27.14] (n = 3), "
        "excludes 0, less fuel"
    )
    found = [findings.Finding(f["key"], f["values"], f["topic"]) for f in data["findings"]]
    (significant,) = findings.values_of(found, "seeds.saving_significant")
    assert significant["per_100km_low_pct"] == pytest.approx(14.0 - saving_half)
    (over_seeds,) = findings.values_of(found, "fuel.saving_over_seeds")
    assert over_seeds["diff_low_l_per_100km"] == pytest.approx(-17.5 - diff_half)
    assert "[95 % CI +0.86, +27.14], -17.50 L/100 km [-33.93, -1.07]" in text
    saved = pd.read_csv(out / STUDY_SAVINGS_CI_CSV)
    assert list(saved.columns[:4]) == ["cycle", "variant", "baseline", "seeds"]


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


def _one_truck_run(tmp_path, speeds, grade, limit_kw=343.0):
    """A run of the HDV and one truck, 0.1 s steps, the truck at ``speeds`` on ``grade``."""
    from analysis.runs import Run

    rows = []
    for k, v in enumerate(speeds):
        t = round(0.1 * k, 10)
        rows.append({"time_s": t, "index": -1, "pos_m": 100.0 + k, "gap_m": np.nan})
        rows.append(
            {
                "time_s": t,
                "index": 0,
                "pos_m": float(k),
                "speed_mps": v,
                "accel_mps2": 0.0,
                "u_mps2": 0.0,
                "gap_m": 10.0,
                "drag_coeff": 0.57,
                "grade": grade,
            }
        )
    summary = {
        "config": {"controllers": {"vehicle": {"max_power_kw": limit_kw}}},
        "fuel_l": {"truck0": 1.0, "total": 1.0},
        "avg_gap_m": 10.0,
        "linf_spacing_error_m": {},
    }
    run = Run(tmp_path, summary)
    run._trajectories = pd.DataFrame(rows).astype({"index": int})
    return run


def _resistance_n(v: float, grade: float) -> float:
    """Eq. 11's resistance by hand from Table I's numbers, at C_D 0.57 [N]: aerodynamic
    1.2256 / 25.92 x 0.57 x 0.977 x 10.7 x (3.6 v)^2 = 3.65151 v^2, rolling 9.8066 x 29400 x
    1.25e-3 x (0.0328 x 3.6 v + 4.575) = 42.5552 v + 1648.80, grade 288 314.04 x grade."""
    return 3.6515055 * v**2 + 42.555152 * v + 1648.7959 + 288_314.04 * grade


def test_energy_and_power_beyond_the_limit_closed_form(tmp_path):
    from analysis.study_metrics import run_metrics

    # 20 m/s held on a 2 % climb for 1 s (10 steps; the last row has no next step):
    # R = 1460.60 + 851.10 + 1648.80 + 5766.28 = 9726.78 N, P = R x 20 / 0.94 = 206.953 kW.
    metrics = run_metrics(_one_truck_run(tmp_path, [20.0] * 11, 0.02))
    power_kw = 206.95281
    assert _resistance_n(20.0, 0.02) * 20.0 / 0.94 / 1e3 == pytest.approx(power_kw)
    assert metrics["peak_power_kw"] == pytest.approx(power_kw, rel=1e-6)
    assert metrics["traction_energy_kwh"] == pytest.approx(power_kw * 1.0 / 3600, rel=1e-6)
    assert metrics["braking_energy_kwh"] == 0.0
    assert metrics["power_over_limit_s"] == 0.0
    assert metrics["power_limit_kw"] == 343.0
    # Braking at 2 m/s² on the flat: the brakes take what the resistance does not, the force
    # R(v) - 1.04 x 29400 x 2 = R(v) - 61 152 N (negative) times v, over 0.1 s per step.
    speeds = [20.0 - 0.2 * k for k in range(11)]
    braking = run_metrics(_one_truck_run(tmp_path, speeds, 0.0))
    force = [_resistance_n(v, 0.0) - 61_152.0 for v in speeds[:-1]]
    expected = -sum(f * v for f, v in zip(force, speeds[:-1], strict=False)) * 0.1 / 3.6e6
    assert braking["braking_energy_kwh"] == pytest.approx(expected, rel=1e-6)
    assert braking["traction_energy_kwh"] == 0.0
    # A limit below the climb's power: every step beyond it counts, 0.1 s each.
    over = run_metrics(_one_truck_run(tmp_path, [20.0] * 11, 0.02, limit_kw=power_kw - 10))
    assert over["power_over_limit_s"] == pytest.approx(1.0)


def _pairs_table(per_seed):
    """A study table of eco and eco-plus runs: seed -> ((eco L/100 km, cut-ins, median gap m),
    (eco-plus ...))."""
    rows = []
    for seed, runs in per_seed.items():
        for variant, (per_km, cuts, gap) in zip(("eco", "eco-plus"), runs, strict=True):
            rows.append(
                {
                    "cycle": "us06",
                    "seed": seed,
                    "variant": variant,
                    "fuel_l_per_100km": per_km,
                    "cut_ins": cuts,
                    "leader_gap_median_m": gap,
                    "safety_overrides": 2 * cuts,
                    "time_behind_foreign_s": 10.0 * cuts,
                    "truncated": False,
                    "collisions": 0,
                    "teleports": 0,
                }
            )
    return pd.DataFrame(rows)


def test_eco_plus_losing_seeds_are_named_with_the_cut_ins_behind_them():
    from analysis.study_findings import _beyond_eco_losses

    table = _pairs_table(
        {42: ((30.0, 6, 20.0), (33.0, 15, 8.0)), 1: ((40.0, 10, 30.0), (30.0, 10, 9.0))}
    )
    found = _beyond_eco_losses("us06", table)
    assert [f.key for f in found] == [
        "fuel.beyond_eco_loses_seed",
        "fuel.beyond_eco_loses_cut_ins",
    ]
    values = found[0].values
    assert (values["lost"], values["seeds"], values["seed_list"]) == (1, 2, "42")
    assert values["excess_min_pct"] == pytest.approx(10.0)
    assert (values["cut_ins"], values["eco_cut_ins"]) == (15, 6)
    assert "in seed 42 (1 of 2 seeds), by 10.00 %:" in findings.sentence(found[0])
    assert "overrides them 30 times (Eco-DMPC 12)" in findings.sentence(found[1])
    # Fewer cut-ins: the loss is stated, the cut-in mechanism is not.
    fewer = _pairs_table({42: ((30.0, 6, 20.0), (33.0, 2, 8.0))})
    assert [f.key for f in _beyond_eco_losses("us06", fewer)] == ["fuel.beyond_eco_loses_seed"]
    both = _pairs_table({1: ((30.0, 6, 20.0), (33.0, 9, 8.0)), 2: ((30.0, 6, 20.0), (36.0, 9, 8))})
    assert "in 2 of 2 seeds (seeds 1, 2), by 10.00 % to 20.00 %" in findings.render(
        _beyond_eco_losses("us06", both)
    )
    assert _beyond_eco_losses("us06", _pairs_table({42: ((30.0, 6, 20.0), (29.0, 6, 8.0))})) == []
    checks = {c["check"]: c for c in study_checks(table, pd.DataFrame({"variant": []}))}
    assert checks["Eco-DMPC+ burns no more than Eco-DMPC (per 100 km)"]["detail"].startswith(
        "1 of 2 cycles and seeds; saving [%], mean [95 % CI]: us06 +7.50 ["  # (30 - 33) / 30, +25 %
    )


def test_strategies_beating_eco_are_said_so_with_the_braking_or_power_behind_it():
    from analysis.study_findings import _energy_findings

    # variant: (L/100 km, traction kWh, braking kWh, truck-s beyond the power limit)
    runs = {
        "eco": (60.0, 110.0, 36.0, 0.0),
        "dmpc": (63.0, 120.0, 42.0, 0.0),
        "idm": (59.0, 112.0, 29.0, 0.0),
        "acc": (58.0, 111.0, 40.0, 300.0),
        "cacc": (64.0, 120.0, 45.0, 350.0),
    }
    table = pd.DataFrame(
        [
            {
                "variant": v,
                "fuel_l_per_100km": f,
                "traction_energy_kwh": t,
                "braking_energy_kwh": b,
                "power_over_limit_s": p,
                "avg_gap_m": 10.0,
                "leader_gap_max_m": 50.0,
                "distance_km": 12.0,
                "leader_passed_hdv": False,
                "leader_ahead_of_hdv_max_m": -5.0,
            }
            for v, (f, t, b, p) in runs.items()
        ]
    )
    found = _energy_findings("hwfet", table, list(runs))
    assert [(f.key, f.values.get("other")) for f in found] == [
        ("fuel.energy", None),
        ("fuel.beats_eco", "IDM"),
        ("fuel.beats_eco_braking_less", "IDM"),
        ("fuel.beats_eco", "ACC (SUMO)"),
        ("fuel.beats_eco_beyond_power", "ACC (SUMO)"),
    ]
    text = findings.render(found)
    assert "Eco-DMPC 110.0 and 36.0, DMPC 120.0 and 42.0, IDM 112.0 and 29.0 kWh" in text
    assert "IDM burns less per 100 km than Eco-DMPC on hwfet (59.0 against 60.0" in text
    assert "for up to 300 truck-seconds" in text
    # A leader that passed the HDV did not drive its cycle: said instead of the power.
    table.loc[table["variant"] == "acc", ["leader_passed_hdv", "leader_ahead_of_hdv_max_m"]] = (
        True,
        3000.0,
    )
    keys = [f.key for f in _energy_findings("hwfet", table, list(runs))]
    assert keys[-2:] == ["fuel.beats_eco", "fuel.beats_eco_passed_hdv"]


def test_linf_along_the_platoon_findings_and_checks():
    from analysis.study_findings import _linf_findings

    rows = [
        {
            "cycle": "c",
            "seed": 1,
            "variant": "eco",
            "cut_ins": 0,
            "linf_truck1_m": 2.0,
            "linf_truck2_m": 1.0,
            "linf_truck3_m": 1.0,
        },
        {
            "cycle": "c",
            "seed": 1,
            "variant": "eco-plus",
            "cut_ins": 3,
            "linf_truck1_m": 1.0,
            "linf_truck2_m": 3.0,
            "linf_truck3_m": 2.0,
        },
        {
            "cycle": "c",
            "seed": 1,
            "variant": "idm",
            "cut_ins": 0,
            "linf_truck1_m": 9.0,
            "linf_truck2_m": 99.0,
            "linf_truck3_m": 1.0,
        },
    ]
    table = pd.DataFrame(rows).assign(
        truncated=False, collisions=0, teleports=0, fuel_l_per_100km=1.0
    )
    found = _linf_findings("c", table)
    assert [(f.key, f.values.get("label")) for f in found] == [
        ("gaps.linf_non_increasing", "Eco-DMPC"),  # equal neighbours do not grow
        ("gaps.linf_grows", "Eco-DMPC+"),
        ("gaps.linf_with_cut_ins", None),
    ]
    assert "(1.00 / 3.00 / 2.00 m) grow somewhere" in findings.render(found)
    checks = {c["check"]: c for c in study_checks(table, pd.DataFrame({"variant": []}))}
    assert checks["Eco-DMPC's followers' L-inf spacing errors do not grow along the platoon"][
        "holds"
    ]
    assert not checks["Eco-DMPC+'s followers' L-inf spacing errors do not grow along the platoon"][
        "holds"
    ]
