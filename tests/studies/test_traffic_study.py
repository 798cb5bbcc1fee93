"""`platoon traffic`: its grid (every strategy on three roads and seeds, the hilly road with its
traffic, the ablations on request), the options it refuses, the report's pairing and its
acceptance, and a short study end to end."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.confidence import PairedInterval
from analysis.traffic_report import (
    BUCKETS,
    TRAFFIC_CSV,
    TRAFFIC_MD,
    TRAFFIC_PNG,
    TrafficRun,
    acceptance,
    seeds_to_show,
    strategies_table,
    versus_table,
)
from platoon_traci.cycle import InputError
from studies.cli import main
from studies.traffic import (
    ABLATIONS,
    HILLY_TRAFFIC,
    SCENARIOS,
    STRATEGIES,
    parse_scenarios,
    traffic_cases,
)

pytestmark = pytest.mark.usefixtures("watchdog")


def test_the_grid_runs_every_strategy_on_each_road_and_seed():
    cases = traffic_cases({}, seeds=(42, 43))
    assert len(cases) == len(SCENARIOS) * 2 * len(STRATEGIES)
    assert len({case.folder for _, case in cases}) == len(cases)
    for run, case in cases:
        options = case.options
        assert options["scenario"] == run.scenario and options.get("seed", 42) == run.seed
        assert options.get("strategy", "eco") == run.variant
        assert (
            options["cycle"]
            == {"motorway": "us06", "arterial": "udds", "hilly": "us06"}[run.scenario]
        )
        # Only the hilly road gets traffic of its own; the others keep their scenario's.
        assert (list(options.get("traffic", ())) == [HILLY_TRAFFIC]) == (run.scenario == "hilly")
        assert TrafficRun.from_folder(case.folder) == run


def test_the_ablations_follow_eco_traffic_with_one_addition_off():
    cases = traffic_cases({}, strategies=("eco-traffic", "idm"), seeds=(42,), ablations=True)
    motorway = [run.variant for run, _ in cases if run.scenario == "motorway"]
    assert motorway == ["eco-traffic", *(a.name for a in ABLATIONS), "idm"]
    by_variant = {run.variant: case.options for run, case in cases if run.scenario == "hilly"}
    assert by_variant["eco-traffic-narrow"]["param"] == {"eco_traffic.band_time_gap_s": 0.0}
    assert by_variant["eco-traffic-no-ramp"]["param"] == {"eco_traffic.cut_in_ramp": False}
    assert by_variant["eco-traffic-no-gap-charge"]["param"] == {
        "eco_traffic.terminal_gap_weight": 0.0
    }
    assert "param" not in by_variant["eco-traffic"]


@pytest.mark.parametrize("dest", ["scenario", "cycle", "seed", "traffic", "strategy", "net"])
def test_what_the_study_chooses_itself_is_refused(dest):
    with pytest.raises(InputError, match="`platoon traffic` sets"):
        traffic_cases({dest: "x"})


def test_roads_are_chosen_by_name():
    assert [s.name for s in parse_scenarios("hilly,motorway")] == ["hilly", "motorway"]
    assert parse_scenarios(None) == SCENARIOS
    with pytest.raises(InputError, match="unknown road 'moon'"):
        parse_scenarios("moon")
    with pytest.raises(InputError, match="repeated"):
        parse_scenarios("hilly,hilly")


def _table(rows):
    return pd.DataFrame(
        [
            {
                "scenario": "motorway",
                "seed": seed,
                "variant": variant,
                "fuel_l_per_100km": fuel,
                "distance_km": 12.0,
                "platoon_share": share,
                "traction_kwh_per_100km": 1.0,
                "braking_kwh_per_100km": 1.0,
                "collisions": 0,
                "teleports": 0,
                "min_time_gap_platoon_s": 0.6,
                "min_standstill_gap_m": 2.5,
                "moving_close_s": 0.0,
                "min_ttc_outside_cut_ins_s": 2.0,
                "overrides_per_truck_10min": 0.5,
            }
            for seed, variant, fuel, share in rows
        ]
    )


def test_the_candidate_is_paired_by_seed_and_accepted_only_below_zero():
    """Against idm: -10 and -12 L/100 km (interval below zero); against eco: -1 and +1 (the
    interval includes zero); eco-traffic's followers 90 % and 80 % in platoon mode."""
    table = _table(
        [
            (42, "eco-traffic", 90.0, 0.9),
            (42, "idm", 100.0, 0.5),
            (42, "eco", 91.0, 0.7),
            (43, "eco-traffic", 88.0, 0.8),
            (43, "idm", 100.0, 0.5),
            (43, "eco", 87.0, 0.7),
        ]
    )
    versus = versus_table(table).set_index("against")
    idm = versus.loc["idm", "difference"]
    assert isinstance(idm, PairedInterval) and idm.n == 2 and idm.mean == pytest.approx(-11.0)
    # t(0.975, 1) = 12.7062, sd 1.414: half-width 12.7062 x 1.414 / sqrt(2) = 12.71.
    assert idm.high == pytest.approx(-11.0 + 12.7062, rel=1e-4)
    assert not versus.loc["idm", "beats"]  # two seeds cannot show it
    assert versus.loc["idm", "saving"].mean == pytest.approx(11.0)
    assert versus.loc["eco", "difference"].mean == pytest.approx(0.0)
    accepted = acceptance(strategies_table(table), versus_table(table)).iloc[0]
    assert not accepted["beats_every_baseline"]
    assert accepted["platoon_share"] == pytest.approx(0.85) and accepted["cohesion_met"]
    assert accepted["safety_goals_met"] == "6 of 6"


def test_a_clear_win_passes_and_ablations_are_no_baselines():
    rows = [(s, "eco-traffic", 90.0 + 0.1 * k, 0.9) for k, s in enumerate(range(42, 47))]
    rows += [(s, "idm", 100.0 + 0.3 * k, 0.5) for k, s in enumerate(range(42, 47))]
    rows += [(s, "eco-traffic-narrow", 89.0, 0.9) for s in range(42, 47)]
    table = _table(rows)
    versus = versus_table(table).set_index("against")
    assert versus.loc["idm", "beats"] and versus.loc["idm", "less_in_seeds"] == 5
    accepted = acceptance(strategies_table(table), versus_table(table)).iloc[0]
    assert accepted["beats_every_baseline"] and accepted["not_beaten"] == "-"
    assert math.isclose(accepted["platoon_share"], 0.9)


def test_a_short_study_writes_its_report_table_and_docs(tmp_path, dask_scheduler):
    out, docs = tmp_path / "out", tmp_path / "docs"
    args = ["traffic", "--duration", "20", "--seeds", "42,", "--strategies", "eco-traffic,idm"]
    args += ["--scenarios", "arterial,hilly"]
    args += ["--quiet", "--scheduler", dask_scheduler, "--out", str(out), "--docs", str(docs)]
    assert main(args) == 0
    table = pd.read_csv(out / TRAFFIC_CSV)
    assert set(table["scenario"]) == {"arterial", "hilly"}
    assert set(table["variant"]) == {"eco-traffic", "idm"}
    assert (table["collisions"] == 0).all()
    # The fuel split by what each truck follows adds up to the platoon's fuel and distance
    # (of the runs whose trucks moved: UDDS starts with 20 s at rest).
    table = table[table["distance_km"] > 0.05]
    assert set(table["scenario"]) == {"hilly"}
    shares = table[[f"distance_share_{b}" for b in BUCKETS]].sum(axis=1)
    assert shares.to_numpy() == pytest.approx(1.0, abs=1e-9)
    split = sum(
        table[f"distance_share_{b}"] * table[f"fuel_l_per_100km_{b}"].fillna(0.0) for b in BUCKETS
    )
    pooled = 100.0 * table["fuel_l"] / (4 * table["distance_km"])
    assert split.to_numpy() == pytest.approx(pooled.to_numpy(), rel=0.02)
    text = (docs / TRAFFIC_MD).read_text()
    assert "Generated by `platoon traffic" in text and "## Acceptance" in text
    assert (docs / "figures" / "traffic" / TRAFFIC_PNG).stat().st_size > 0


def test_the_study_needs_eco_traffic(tmp_path, capsys):
    assert main(["traffic", "--strategies", "idm,eco", "--out", str(tmp_path / "o")]) == 2
    assert "include it" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_the_seeds_an_interval_below_zero_would_take():
    """n = 2: t(0.975, 1) = 12.706 and 12.706 x 1 / sqrt(2) = 8.98 < 10; a mean of -4 with a
    spread of 14 needs the n with t(0.975, n - 1) x 14 / sqrt(n) < 4: 50 (2.0096 x 14 / 7.07 =
    3.98), not 49 (4.02)."""
    assert seeds_to_show(-10.0, 1.0) == 2
    assert seeds_to_show(-4.0, 14.0) == 50
    assert seeds_to_show(1.0, 3.0) is None and seeds_to_show(0.0, 3.0) is None
