"""`platoon signals`: its grid (six fleet variants and the one platoon's two per seed on the
shipped arterial), the options it refuses in one line before anything runs, the warning on a
reduced configuration, and the study in SUMO on two short seeds."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from analysis.signals_report import FLEET, FLEET_VARIANTS, ONE_PLATOON, VARIANTS
from outputs.names import REPORT, SIGNALS_CSV, SIGNALS_MD, SUMMARY
from platoon_sweep.engine import Engine
from platoon_traci.cycle import InputError
from platoon_traci.strategies import CONTROLLERS, REGISTRY
from studies.cli import main
from studies.signals import (
    DURATION_S,
    FULL_COMMAND,
    SEEDS,
    reduced_note,
    signals_cases,
    signals_study,
    variant_options,
)


def test_the_grid_runs_every_variant_of_both_parts_for_each_seed_on_the_arterial():
    cases = signals_cases({"duration": 60.0}, seeds=(42, 43), one_platoon_duration_s=30.0)
    fleet = [f"fleet/seed{s}/{v.name}" for s in (42, 43) for v in VARIANTS if v.part == FLEET]
    platoon = [
        f"one-platoon/seed{s}/{v.name}" for s in (42, 43) for v in VARIANTS if v.part != FLEET
    ]
    assert [run.folder for run, _ in cases] == fleet + platoon
    assert len({case.case_id for _, case in cases}) == len(cases)
    for run, case in cases:
        options = case.options
        variant = next(v for v in VARIANTS if (v.part, v.name) == (run.part, run.variant))
        assert options["scenario"] == "arterial" and options.get("seed", 42) == run.seed
        assert options.get("strategy", "eco") == variant.strategy
        assert options.get("signals") == variant.signals
        if run.part == FLEET:
            assert options["platoon_vtypes"] == "lorry" and options["duration"] == 60.0
            assert "cycle" not in options
        else:
            assert options["cycle"] == "udds" and options["duration"] == 30.0
            assert "platoon_vtypes" not in options
    assert SEEDS == tuple(range(42, 52)) and DURATION_S == 900.0


def test_the_defaults_are_the_studys_fleet_duration_and_the_whole_cycle():
    cases = signals_cases({}, seeds=(42,))
    durations = {run.part: case.options.get("duration") for run, case in cases}
    assert durations == {FLEET: DURATION_S, ONE_PLATOON: None}
    assert [run.part for run, _ in signals_cases({}, (42,), one_platoon=False)] == [FLEET] * 10


def test_signals_are_given_exactly_to_the_variants_our_controllers_drive():
    # SUMO's Krauss reads no light of ours: `run` refuses --signals for it.
    for variant in VARIANTS:
        driven = REGISTRY[variant.strategy].driver == CONTROLLERS
        assert (variant.signals is not None) == driven, variant
    assert [v.name for v in FLEET_VARIANTS] == [
        "eco-reactive",
        "eco-spat",
        "eco-traffic-reactive",
        "eco-traffic-spat",
        "eco-traffic-solo-reactive",
        "eco-traffic-solo-spat",
        "eco-traffic-actuated-reactive",
        "eco-traffic-actuated-spat",
        "idm",
        "sumo",
    ]
    actuated = [v for v in FLEET_VARIANTS if v.actuated]
    assert len(actuated) == 2
    for v in actuated:
        (program,) = variant_options(v)["additional"]
        assert program.endswith("arterial.actuated.add.xml") and Path(program).is_file()
    solo = [v for v in FLEET_VARIANTS if not v.platooning]
    assert all(variant_options(v)["no_platooning"] for v in solo) and len(solo) == 2


@pytest.mark.parametrize(
    ("base", "named"),
    [
        ({"scenario": "hilly"}, "--scenario"),
        ({"strategy": "idm"}, "--strategy"),
        ({"seed": 7}, "--seeds"),
        ({"signals": "spat"}, "--signals"),
        ({"platoon_vtypes": "car"}, "--platoon-vtypes"),
        ({"cycle": "us06"}, "--cycle"),
    ],
)
def test_what_the_study_chooses_itself_is_refused(base, named):
    with pytest.raises(InputError, match=f"`platoon signals` sets {named} itself"):
        signals_cases(base)


BAD_INPUTS = {
    "a count of no seeds": (["--seeds", "0"], "--seeds: a count of seeds must be at least 1"),
    "its own signals": (["--signals", "none"], "`platoon signals` sets --signals itself"),
    "its own cycle": (["--cycle", "us06"], "`platoon signals` sets --cycle itself"),
    "its own seed": (["--seed", "7"], "`platoon signals` sets --seeds itself"),
    "a negative duration": (["--duration", "-5"], "--duration must be > 0 s, got -5"),
    "a negative platoon duration": (
        ["--one-platoon-duration", "-5"],
        "--one-platoon-duration must be > 0 s, got -5",
    ),
    "a platoon duration not a number": (
        ["--one-platoon-duration", "x"],
        "argument --one-platoon-duration: invalid float value: 'x'",
    ),
    "a fleet option the one platoon refuses": (
        ["--record-every", "2"],
        "the one platoon records every step (in the one platoon's runs; --no-one-platoon runs "
        "the fleet only)",
    ),
}


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, capsys, case):
    args, expected = BAD_INPUTS[case]
    out, docs = tmp_path / "out", tmp_path / "docs"
    try:
        code = main(["signals", *args, "--quiet", "--out", str(out), "--docs", str(docs)])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and ": error: " in err[0] and expected in err[0], err
    assert not out.exists() and not docs.exists()


def test_a_reduced_configuration_is_marked_as_no_result():
    assert reduced_note(SEEDS, DURATION_S, True, None) == ""
    assert reduced_note(SEEDS, 2 * DURATION_S, True, None) == ""
    note = reduced_note((42, 43), 120.0, True, 120.0)
    assert note == (
        "> **Smoke run, not the study's result**: 2 seeds, not 10, fleet runs of 120 s, not "
        "900 s, one-platoon runs of 120 s, not the cycle. It checks the pipeline; "
        f"`{FULL_COMMAND}` runs the study.\n"
    )
    assert "no one platoon" in reduced_note(SEEDS, DURATION_S, False, None)


@pytest.mark.sumo
def test_the_study_in_sumo_on_two_short_seeds(tmp_path, dask_scheduler):
    out, docs = tmp_path / "out", tmp_path / "docs"
    with Engine(scheduler=dask_scheduler, quiet=True) as engine:
        written = signals_study(
            {"duration": 60.0},
            out,
            engine,
            docs,
            "platoon signals --seeds 2 --duration 60 --one-platoon-duration 60",
            echo=None,
            seeds=(42, 43),
            one_platoon_duration_s=60.0,
        )
    assert written == [out / REPORT, docs / SIGNALS_MD]
    table = pd.read_csv(out / SIGNALS_CSV, keep_default_na=False, na_values=[""])
    assert list(zip(table["part"], table["seed"], table["variant"], strict=True)) == [
        (v.part, seed, v.name)
        for part in (FLEET, ONE_PLATOON)
        for seed in (42, 43)
        for v in VARIANTS
        if v.part == part
    ]
    assert (table["duration_s"] == 60.0).all() and (table["collisions"] == 0).all()
    assert (table["fuel_l_per_100km"] > 0).all()
    fleet = table[table["part"] == FLEET]
    assert (fleet["trucks"] > 0).all() and (fleet["truck_km"] > 0).all()
    for row in table.itertuples():
        summary = json.loads((out / row.folder / SUMMARY).read_text())
        assert summary["config"]["scenario"]["seed"] == row.seed
        assert summary["config"]["scenario"]["name"] == "arterial"
        assert summary.get("mode") == ("fleet" if row.part == FLEET else None)
    # The seeds reach SUMO: Krauss drives the same trucks differently in other traffic.
    krauss = fleet[fleet["variant"] == "sumo"].set_index("seed")["fuel_l_per_100km"]
    assert krauss[42] != krauss[43]
    text = (docs / SIGNALS_MD).read_text()
    assert "Generated by `platoon signals --seeds 2 --duration 60" in text
    assert "**Smoke run, not the study's result**" in text and "**Preliminary**" in text
    assert "| fleet | 0 red-light entries | eco-spat |" in text
    assert "| one-platoon | fuel per 100 km at least 5 % below eco-traffic reactive |" in text
    assert text.split("\n", 3)[3] == (out / REPORT).read_text().split("\n", 3)[3]
