"""The signals study's report (``analysis.signals_report``) on synthetic run folders of known
numbers (docs/outputs.md's fleet and one-platoon summaries; no SUMO): the means over the seeds,
the changes paired by seed with their intervals worked by hand, the seeds an interval below
zero would take, each of the issue's goals met or missed, and `platoon report` rebuilding the
report from the study's folder."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.confidence import PairedInterval
from analysis.report_kinds import ReportRequest, report_kind
from analysis.runs import RunFormatError
from analysis.signals_report import (
    FLEET,
    GOALS,
    ONE_PLATOON,
    VARIANT_OF,
    VARIANTS,
    Goal,
    GoalResult,
    SignalsRun,
    SignalsVariant,
    build_signals_report,
    is_signals_study,
    judge,
    paired_change,
    signals_table,
)
from outputs.names import REPORT, RESULTS_PARQUET, SIGNALS_CSV, SUMMARY
from studies.cli import main

SEEDS = (42, 43, 44)
T975 = float(stats.t.ppf(0.975, 2))
"""Student's t of a 95 % interval over three seeds (4.303)."""
HALF_SD2 = T975 * 2.0 / math.sqrt(3.0)
"""Half-width of the interval of three values with standard deviation 2 (4.968)."""

FUEL = {  # L/100 km by variant, seeds 42, 43, 44
    "eco-reactive": (50.0, 50.0, 50.0),
    "eco-spat": (45.0, 44.0, 43.0),  # -10, -12, -14 %
    "eco-traffic-reactive": (40.0, 40.0, 40.0),
    "eco-traffic-spat": (34.0, 44.0, 36.0),  # -15, +10, -10 %: mean -5, the interval spans 0
    "eco-traffic-solo-reactive": (38.0, 38.0, 38.0),
    "eco-traffic-solo-spat": (33.0, 33.0, 33.0),
    "eco-traffic-actuated-reactive": (40.0, 40.0, 40.0),
    "eco-traffic-actuated-spat": (36.0, 36.0, 36.0),
    "idm": (60.0, 60.0, 60.0),
    "sumo": (50.0, 50.0, 50.0),
}
STOPS_PER_KM = {
    "eco-reactive": (1.0, 1.0, 1.0),
    "eco-spat": (0.5, 0.6, 0.6),  # -50, -40, -40 %: -43.3, met
    "eco-traffic-reactive": (1.0, 1.0, 1.0),
    "eco-traffic-spat": (0.8, 0.7, 0.9),  # -20 %: missed
    "eco-traffic-solo-reactive": (1.0, 1.0, 1.0),
    "eco-traffic-solo-spat": (0.3, 0.3, 0.3),
    "eco-traffic-actuated-reactive": (1.0, 1.0, 1.0),
    "eco-traffic-actuated-spat": (0.4, 0.4, 0.4),
    "idm": (1.5, 1.5, 1.5),
    "sumo": (1.2, 1.2, 1.2),
}
TRAVEL_S = {
    "eco-spat": (303.0, 306.0, 309.0),  # +1, +2, +3 % of Krauss: +2, met
    "eco-traffic-spat": (315.0, 312.0, 318.0),  # +5, +4, +6 %: missed
}
RED_LIGHT_ENTRIES = {"eco-traffic-spat": (0, 1, 0)}
OVERRIDE_SHARE = {  # outside junctions
    "eco-spat": (0.002, 0.005, 0.0099),  # under 1 % in every run
    "eco-traffic-spat": (0.01, 0.0, 0.0),  # 1 % once: not under it
}
PLATOON_FUEL = {
    "eco-traffic-reactive": (100.0, 100.0, 100.0),
    "eco-traffic-spat": (90.0, 94.0, 92.0),  # -10, -6, -8 %
}
PLATOON_STOPS = {"eco-traffic-reactive": (4, 6, 5), "eco-traffic-spat": (1, 2, 0)}
RANGE_M = 300.0


def _config(strategy: str, signals: str | None) -> dict:
    # Every run records its SignalParams, also a run SUMO drives (where none reads them).
    return {
        "scenario": {"strategy": strategy, "name": "arterial"},
        "controllers": {"signals": {"knowledge": signals or "reactive", "range_m": RANGE_M}},
    }


def _fleet_summary(variant: str, k: int) -> dict:
    spec = VARIANT_OF[FLEET, variant]
    km = 100.0 + 10.0 * k
    driven = variant != "sumo"
    return {
        "mode": "fleet",
        "strategy": spec.strategy,
        "platooning": spec.strategy.startswith("eco"),
        "seed": SEEDS[k],
        "duration_s": 900.0,
        "interrupted": False,
        "config": _config(spec.strategy, spec.signals),
        "fleet": {
            "trucks": 30 + k,
            "arrived": 20 + k,
            "truck_km": km,
            "fuel_l": FUEL[variant][k] * km / 100.0,
            "fuel_l_per_100km": FUEL[variant][k],
            "travel_time_s_mean": TRAVEL_S.get(variant, (300.0, 300.0, 300.0))[k],
            "stops": STOPS_PER_KM[variant][k] * km,
            "light_stops": 0.5 * STOPS_PER_KM[variant][k] * km,
            "stops_per_truck_km": STOPS_PER_KM[variant][k],
            "stopped_share": 0.1,
        },
        "platoons": {"platooned_share": 0.2 if spec.strategy.startswith("eco") else 0.0},
        "safety": {
            "collisions": 0,
            "teleports": 0,
            "red_light_entries": RED_LIGHT_ENTRIES.get(variant, (0, 0, 0))[k],
            "sumo_override_share": 0.02 if driven else None,
            "sumo_override_share_outside_junctions": (
                OVERRIDE_SHARE.get(variant, (0.001, 0.001, 0.001))[k] if driven else None
            ),
            "min_time_gap_s": 0.8 + 0.1 * k,
            "safety_override_steps": 10 * k if driven else 0,
        },
        "ssm": {"fleet_min_ttc_s": 1.5 + k},
    }


def _platoon_summary(variant: str, k: int) -> dict:
    spec = VARIANT_OF[ONE_PLATOON, variant]
    fuel = PLATOON_FUEL[variant][k]
    trucks = ("truck0", "truck1")
    stops = PLATOON_STOPS[variant][k]
    return {
        "config": _config(spec.strategy, spec.signals),
        "duration_s": 700.0,
        "truncated": True,
        "interrupted": False,
        "fuel_l": {"truck0": fuel * 0.045, "truck1": fuel * 0.045, "total": fuel * 0.09},
        "distance_m": {t: 4500.0 for t in trucks},
        "fuel_l_per_100km": {"truck0": fuel, "truck1": fuel, "mean": fuel},
        "avg_gap_m": 12.0,
        "linf_spacing_error_m": {"truck1": 1.0},
        "collisions": 0,
        "safety_override_steps": 0,
        "sumo_override_steps": 3,
        "splits": 0,
        "rejoins": 0,
        "red_light_entries": 0,
        "red_light_stops": stops,
        "stops": {"truck0": stops, "truck1": 0},
        "light_stops": {"truck0": stops, "truck1": 0},
        "safety": {"min_time_gap_s": {"truck0": 1.1, "truck1": 0.9 - 0.1 * k}},
        "ssm": {"min_ttc_s": {"truck0": None, "truck1": 2.0 + k}},
    }


def write_study(root: Path) -> list[SignalsRun]:
    """Every part x seed x variant under ``root``, with its results.parquet."""
    runs = []
    for variant in VARIANTS:
        for k, seed in enumerate(SEEDS):
            run = SignalsRun.of(variant.part, variant.name, seed)
            folder = root / run.folder
            folder.mkdir(parents=True)
            summary = (
                _fleet_summary(variant.name, k)
                if variant.part == FLEET
                else _platoon_summary(variant.name, k)
            )
            (folder / SUMMARY).write_text(json.dumps(summary))
            runs.append(run)
    pd.DataFrame(
        {
            "case_id": [f"c{i}" for i in range(len(runs))],
            "status": "ok",
            "run_dir": [r.folder for r in runs],
        }
    ).to_parquet(root / RESULTS_PARQUET, index=False)
    return runs


@pytest.fixture
def study(tmp_path):
    root = tmp_path / "study"
    return root, write_study(root)


def test_a_run_is_read_from_its_folder_in_the_grid():
    assert SignalsRun.from_folder("fleet/seed42/eco-spat") == SignalsRun(
        FLEET, "eco-spat", 42, "fleet/seed42/eco-spat"
    )
    assert SignalsRun.from_folder("one-platoon/seed7/eco-traffic-spat").seed == 7
    for bad in ("fleet/42/eco-spat", "one-platoon/seed42/sumo", "fleet/seed42", "x/seed1/idm"):
        with pytest.raises(RunFormatError, match="is not <part>/seed<seed>/<variant>"):
            SignalsRun.from_folder(bad)


def test_the_table_holds_each_runs_numbers(study):
    root, runs = study
    table = signals_table(runs, root)
    assert len(table) == len(VARIANTS) * len(SEEDS)
    fleet = table[(table["part"] == FLEET) & (table["variant"] == "eco-spat")]
    assert fleet["fuel_l_per_100km"].tolist() == list(FUEL["eco-spat"])
    assert fleet["light_stops_per_truck_km"].tolist() == pytest.approx(
        [0.5 * s for s in STOPS_PER_KM["eco-spat"]]
    )
    assert fleet["ssm_min_ttc_s"].tolist() == [1.5, 2.5, 3.5]
    sumo = table[table["variant"] == "sumo"]
    assert sumo["sumo_override_share_outside_junctions"].isna().all()
    assert (sumo["signals"] == "").all()
    platoon = table[(table["part"] == ONE_PLATOON) & (table["variant"] == "eco-traffic-spat")]
    assert platoon["fuel_l_per_100km"].tolist() == list(PLATOON_FUEL["eco-traffic-spat"])
    assert platoon["stops"].tolist() == list(PLATOON_STOPS["eco-traffic-spat"])
    assert platoon["min_time_gap_s"].tolist() == pytest.approx([0.9, 0.8, 0.7])  # the worst
    assert platoon["ssm_min_ttc_s"].tolist() == [2.0, 3.0, 4.0]
    assert platoon["distance_km"].tolist() == [4.5] * 3
    assert platoon["truncated"].all() and not fleet["truncated"].any()


def test_a_change_is_paired_by_seed_with_its_interval(study):
    root, runs = study
    table = signals_table(runs, root)
    change = paired_change(table, FLEET, "eco-spat", "eco-reactive", "fuel_l_per_100km")
    assert change.change.n == 3
    assert change.change.mean == pytest.approx(-12.0)  # -10, -12, -14 %
    assert change.change.low == pytest.approx(-12.0 - HALF_SD2)
    assert change.change.high == pytest.approx(-12.0 + HALF_SD2)
    assert change.difference.mean == pytest.approx(-6.0)  # -5, -6, -7 L/100 km
    assert change.change_sd_pct == pytest.approx(2.0)
    # The one platoon's names repeat the fleet's: each part pairs its own runs.
    platoon = paired_change(
        table, ONE_PLATOON, "eco-traffic-spat", "eco-traffic-reactive", "fuel_l_per_100km"
    )
    assert platoon.change.mean == pytest.approx(-8.0)  # -10, -6, -8 %


def test_where_the_interval_spans_zero_the_seeds_it_would_take_are_given(study):
    root, runs = study
    table = signals_table(runs, root)
    change = paired_change(
        table, FLEET, "eco-traffic-spat", "eco-traffic-reactive", "fuel_l_per_100km"
    )
    assert change.change.mean == pytest.approx(-5.0) and not change.change.excludes_zero
    assert change.change_sd_pct == pytest.approx(math.sqrt(175.0))  # -15, +10, -10
    # The least n with t_{0.975, n-1} sqrt(175) / sqrt(n) < 5: 30 (29 gives 5.03).
    assert change.seeds_needed == 30
    worse = paired_change(table, FLEET, "idm", "sumo", "fuel_l_per_100km")
    assert worse.change.mean == pytest.approx(20.0) and worse.seeds_needed is None


def test_each_goal_is_met_or_missed_as_worked_by_hand(study):
    root, runs = study
    results = judge(signals_table(runs, root))
    assert len(results) == 4 * 7 + 1  # the fleet's 7 goals for four SPaT variants, 1 for one
    solo = {r.goal.stated: r.met for r in results if r.candidate == "eco-traffic-solo-spat"}
    # 33 against 38 L/100 km in every seed: -13.2 %; against Krauss's 50: -34 %.
    assert solo["fuel per 100 km at least 10 % below the same trucks reactive"]
    assert solo["fuel per 100 km at least 10 % below Krauss"]
    met = {
        (r.goal.stated, r.candidate): r.met
        for r in results
        if r.candidate not in ("eco-traffic-solo-spat", "eco-traffic-actuated-spat")
    }
    expected = {
        ("fuel per 100 km at least 10 % below the same trucks reactive", "eco-spat"): True,
        # -5 % on average, and an interval that spans zero.
        ("fuel per 100 km at least 10 % below the same trucks reactive", "eco-traffic-spat"): (
            False
        ),
        ("fuel per 100 km at least 10 % below Krauss", "eco-spat"): True,
        # -32, -12, -28 %: a mean of -24 %, but an interval that reaches above zero (+2.3).
        ("fuel per 100 km at least 10 % below Krauss", "eco-traffic-spat"): False,
        ("stops per truck-km at least 40 % fewer than the same trucks reactive", "eco-spat"): (
            True
        ),
        (
            "stops per truck-km at least 40 % fewer than the same trucks reactive",
            "eco-traffic-spat",
        ): False,
        ("stops per truck-km at least 40 % fewer than Krauss", "eco-spat"): True,
        ("stops per truck-km at least 40 % fewer than Krauss", "eco-traffic-spat"): False,
        ("mean travel time within +3 % of Krauss", "eco-spat"): True,
        ("mean travel time within +3 % of Krauss", "eco-traffic-spat"): False,
        ("0 red-light entries", "eco-spat"): True,
        ("0 red-light entries", "eco-traffic-spat"): False,
        ("SUMO overrides under 1 % of the truck-steps outside junctions", "eco-spat"): True,
        # 1 % in one run is not under 1 %.
        ("SUMO overrides under 1 % of the truck-steps outside junctions", "eco-traffic-spat"): (
            False
        ),
        ("fuel per 100 km at least 5 % below eco-traffic reactive", "eco-traffic-spat"): True,
    }
    assert met == expected


def test_a_fuel_goal_needs_its_interval_below_zero_and_a_goal_without_a_value_is_missed():
    fuel = next(g for g in GOALS if g.part == ONE_PLATOON)

    def met(mean: float, low: float, high: float, n: int = 3) -> bool:
        return GoalResult(
            fuel, "eco-traffic-spat", "eco-traffic-reactive", PairedInterval(n, mean, low, high)
        ).met

    assert met(-8.0, -13.0, -3.0)
    assert not met(-8.0, -20.0, 4.0)  # a mean beyond the limit, an interval above zero
    assert not met(-8.0, math.nan, math.nan, n=1)  # one seed: no interval, no claim
    assert not met(-4.0, -5.0, -3.0)  # below zero, but not by 5 %
    share = next(g for g in GOALS if g.column == "sumo_override_share_outside_junctions")
    nothing = PairedInterval(0, math.nan, math.nan, math.nan)
    assert not GoalResult(share, "eco-spat", None, nothing).met


def test_the_report_shows_the_goals_the_means_and_the_pairs(study, tmp_path):
    root, runs = study
    report = build_signals_report(runs, root, tmp_path / "out", "> stamp\n", REPORT)
    text = report.read_text()
    assert text.startswith("# Signals ahead: trucks that know the lights\n\n> stamp\n")
    assert "Preliminary" in text  # three seeds
    assert f"within {RANGE_M:g} m" in text
    low, high = -12.0 - HALF_SD2, -12.0 + HALF_SD2
    assert (
        "| fleet | fuel per 100 km at least 10 % below the same trucks reactive | eco-spat | "
        f"eco-reactive | 3 | -12.0 [{low:+.1f}, {high:+.1f}] % | **met** |"
    ) in text
    assert (
        "| fleet | 0 red-light entries | eco-traffic-spat | – | 3 | 1, the most of 3 runs | "
        "missed |"
    ) in text
    assert (
        "| fleet | SUMO overrides under 1 % of the truck-steps outside junctions | eco-spat | – | "
        "3 | 0.99 %, the most of 3 runs | **met** |"
    ) in text
    # The fuel table: means with their intervals and the seeds they rest on.
    assert "| eco-spat | 3 | 44.00 [41.52, 46.48] |" in text  # 44 +- 4.303 x 1 / sqrt(3)
    assert "| sumo | 3 | 50.00 [50.00, 50.00] |" in text
    # The pairs: the upper end below zero, or the seeds an interval below zero would take.
    assert f"| eco-spat | eco-reactive | 3 | -6.00 [{-6 - T975 / math.sqrt(3):+.2f}, " in text
    assert "| -5.0 [" in text and "| no | about 30 |" in text
    assert "| idm | 3 |" in text and "| sumo | 3 |" in text
    assert "## The one platoon" in text and "route ended first" in text
    assert np.isfinite(pd.read_csv(root / SIGNALS_CSV)["fuel_l_per_100km"]).all()


def test_a_run_that_is_not_its_variant_is_refused(study):
    root, runs = study
    folder = root / "fleet/seed42/eco-spat"
    summary = json.loads((folder / SUMMARY).read_text())
    summary["config"]["controllers"]["signals"]["knowledge"] = "reactive"
    (folder / SUMMARY).write_text(json.dumps(summary))
    with pytest.raises(RunFormatError, match="not variant fleet/eco-spat"):
        signals_table(runs, root)


def test_two_runs_of_one_cell_are_refused(study):
    root, runs = study
    with pytest.raises(ValueError, match="two runs of fleet/idm with seed 42"):
        signals_table([*runs, SignalsRun.of(FLEET, "idm", 42)], root)


def test_platoon_report_rebuilds_a_signals_study_from_its_folder(study, tmp_path, capsys):
    root, runs = study
    assert not is_signals_study(root)  # the study's table is written with the report
    build_signals_report(runs, root, root, "> stamp\n")
    assert is_signals_study(root)
    assert report_kind(ReportRequest((root,), tmp_path / "r")).name == "signals"
    rebuilt = tmp_path / "rebuilt"
    assert main(["report", str(root), "--out", str(rebuilt)]) == 0
    assert capsys.readouterr().out.strip() == f"wrote {rebuilt / REPORT}"
    text = (rebuilt / REPORT).read_text()
    assert "Generated by `platoon report " in text
    body = (root / REPORT).read_text().split("\n", 3)[3]
    assert text.split("\n", 3)[3] == body


def test_a_variant_or_goal_that_cannot_be_is_refused_when_made():
    with pytest.raises(ValueError, match="part must be one of fleet, one-platoon"):
        SignalsVariant("corridor", "x", "eco", "spat", "")
    with pytest.raises(ValueError, match="only a SPaT variant has a reactive twin"):
        SignalsVariant(FLEET, "x", "eco", "reactive", "", twin="eco-reactive")
    with pytest.raises(ValueError, match="signals must be 'reactive', 'spat' or None"):
        SignalsVariant(FLEET, "x", "eco", "none", "")
    with pytest.raises(ValueError, match="only a change has an interval"):
        Goal(FLEET, "no entry", "red_light_entries", None, 0.0, below_zero=True)
