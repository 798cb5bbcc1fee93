"""Typed run options: the parser and docs/inputs.md are generated from ``RunOptions``; values
from Python are checked as the command line's words are; ``resolve`` is the one way from
options to a run, with the shipped scenario's own settings."""

from __future__ import annotations

import argparse
from dataclasses import fields
from pathlib import Path

import pytest

from platoon_traci.cycle import InputError
from platoon_traci.options import (
    INPUTS_BEGIN,
    INPUTS_END,
    RUN_KINDS_BEGIN,
    RunOptions,
    add_run_arguments,
    flag_of,
    options_markdown,
    resolve,
    run_argument_parser,
    run_kinds_markdown,
)
from sumo_scenarios import paths

INPUTS = Path(__file__).resolve().parents[2] / "docs" / "inputs.md"


def test_the_parser_has_one_option_per_field_with_its_default():
    parser = argparse.ArgumentParser()
    add_run_arguments(parser)
    dests = {a.dest: a for a in parser._actions if a.option_strings and a.dest != "help"}
    assert list(dests) == [f.name for f in fields(RunOptions)]
    assert dests["step_length"].option_strings == ["--step-length"]
    assert dests["route_from"].option_strings == ["--from"]
    assert dests["gap"].default == 5.0 and "[m]" in dests["gap"].help
    assert RunOptions.from_namespace(parser.parse_args([])) == RunOptions()


def test_parsed_words_and_python_values_make_the_same_options():
    words = ["--gap=8", "--trucks=3", "--traffic=a.rou.xml", "--param=fuel.mass_kg=30000"]
    parsed = RunOptions.from_namespace(run_argument_parser().parse_args(words))
    given = RunOptions(gap=8, trucks=3, traffic=["a.rou.xml"], param={"fuel.mass_kg": 30000.0})
    assert parsed == given
    assert given.gap == 8.0 and isinstance(given.gap, float)
    assert given.changed() == {
        "gap": 8.0,
        "trucks": 3,
        "traffic": ("a.rou.xml",),
        "param": (("fuel.mass_kg", 30000.0),),
    }


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"trucks": 0}, "--trucks: must be >= 1, got 0"),
        ({"trucks": 101}, "--trucks: must be <= 100, got 101"),
        ({"trucks": 2.5}, "--trucks: invalid literal"),
        ({"gap": "wide"}, "--gap: could not convert string to float: 'wide'"),
        ({"gap": True}, "--gap: takes a value, not True"),
        ({"strategy": "fast"}, "--strategy: invalid choice 'fast'"),
        ({"no_traffic": "yes"}, "--no-traffic: a switch, give True or False"),
        ({"param": ["fuel.mass=1"]}, "--param: fuel.mass: fuel has no field 'mass'"),
        ({"net": 5}, "--net: expected text, got 5"),
    ],
)
def test_python_values_are_checked_as_the_command_line_checks_words(values, message):
    with pytest.raises(InputError) as error:
        RunOptions(**values)
    assert str(error.value).startswith(message)


def test_flags_are_the_long_options():
    assert flag_of("step_length") == "--step-length"
    assert flag_of("route_to") == "--to"


def test_resolve_applies_the_shipped_scenarios_own_settings():
    """The hilly scenario's 343 kW limit comes with the scenario, from Python as from the
    command line; the paper's highway keeps the paper's spacing, safe-gap model and oracle."""
    hilly = resolve(RunOptions(scenario="hilly"))
    assert hilly.controllers.vehicle.max_power_kw == 343.0
    assert hilly.controllers.spacing.policy == "time-gap"
    assert hilly.controllers.predictor.name == "v2v"
    paper = resolve(RunOptions())
    assert paper.controllers.vehicle.max_power_kw == float("inf")
    assert paper.controllers.spacing.policy == "constant"
    assert paper.controllers.predictor.name == "oracle"
    assert paper.scenario.cycle_path == str(paths.us06_cycle())
    assert (
        resolve(RunOptions(scenario="hilly", max_power=300)).controllers.vehicle.max_power_kw == 300
    )


def test_resolve_derives_what_every_run_derives_once():
    """The IDM's v_s is the cycle's top speed (US06: 35.9 m/s) and the random streams take the
    seed; a resolved run is then used as it is."""
    resolved = resolve(RunOptions(seed=7))
    assert resolved.controllers.idm.desired_speed_mps == pytest.approx(35.9, abs=0.05)
    assert resolved.controllers.v2v.seed == resolved.controllers.noise.seed == 7
    assert resolved.controllers.solver_faults.seed == 7


def test_inputs_doc_has_the_generated_table():
    text = INPUTS.read_text()
    start = text.index(INPUTS_BEGIN) + len(INPUTS_BEGIN) + 1
    assert text[start : text.index(INPUTS_END, start)] == options_markdown()


def test_inputs_doc_has_the_generated_matrix_of_run_kinds():
    text = INPUTS.read_text()
    start = text.index(RUN_KINDS_BEGIN) + len(RUN_KINDS_BEGIN) + 1
    assert text[start : text.index(INPUTS_END, start)] == run_kinds_markdown()


def test_every_option_is_in_the_hand_written_table_of_inputs():
    """What each option accepts and what a bad value gets is written by hand: every option
    must be there."""
    text = INPUTS.read_text()
    hand = text[: text.index(INPUTS_BEGIN)]
    missing = [flag_of(f.name) for f in fields(RunOptions) if f"`{flag_of(f.name)}" not in hand]
    assert missing == []


# --- SUMO ids that begin with "-" (OpenStreetMap's reverse edges) ----------------------------


@pytest.mark.parametrize(
    ("words", "field", "value"),
    [
        (["--from", "-30668#0", "--to", "-2#1"], "route_from", "-30668#0"),
        (["--from", "-30668#0", "--to", "-2#1"], "route_to", "-2#1"),
        (["--from=-30668#0"], "route_from", "-30668#0"),
        (["--route-edges", "-1#0 2#0"], "route_edges", "-1#0 2#0"),
        (["--route-edges", "-1#0"], "route_edges", "-1#0"),
        (["--platoon-vtypes", "-lorry,truck"], "platoon_vtypes", "-lorry,truck"),
        (["--vehicle-id-prefix", "-p."], "vehicle_id_prefix", "-p."),
        (["--gui-track", "-t1"], "gui_track", "-t1"),
    ],
)
def test_an_id_that_begins_with_a_dash_is_the_options_value(words, field, value):
    parsed = run_argument_parser().parse_args(words)
    assert getattr(parsed, field) == value


def test_an_option_after_an_id_option_stays_an_option_and_the_error_says_how():
    with pytest.raises(InputError) as raised:
        run_argument_parser().parse_args(["--from", "--to", "e2"])
    assert str(raised.value) == (
        "argument --from: expected one argument (an id that begins with '-' can be given as "
        "--from=-ID)"
    )


def test_platoon_run_takes_a_reverse_edge_as_the_user_types_it():
    from studies.cli import build_parser

    parsed = build_parser().parse_args(
        ["run", "--net", "osm.net.xml", "--from", "-30668#0", "--to", "-30668#2", "--quiet"]
    )
    assert (parsed.route_from, parsed.route_to, parsed.quiet) == ("-30668#0", "-30668#2", True)
