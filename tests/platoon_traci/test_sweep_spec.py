"""Sweep specs: the grid and the hand-picked cases, content-addressed ids, and every kind of bad
input found before anything runs, on one line that names the key."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from platoon_sweep import cases as cases_module
from platoon_sweep.cases import make_case, options_of, parse_run_args
from platoon_sweep.spec import cases_from_tables, load_spec
from platoon_traci.cycle import InputError
from studies.cli import main

IDEAL = {"world": "ideal", "duration": 10}
EXAMPLE = Path(__file__).resolve().parents[2] / "docs" / "sweep_example.toml"
"""The example spec of docs/sweeps.md."""


def test_grid_is_a_cartesian_product_over_base_plus_the_hand_picked_cases():
    cases = cases_from_tables(
        {
            "base": IDEAL,
            "grid": {"strategy": ["eco", "dmpc"], "gap": [5, 8, 10]},
            "case": [{"strategy": "idm", "tau": 0.8}],
        }
    )
    assert len(cases) == 7
    grid = [(c.options.get("strategy", "eco"), c.options.get("gap", 5.0)) for c in cases[:6]]
    assert grid == [(s, g) for s in ("eco", "dmpc") for g in (5.0, 8.0, 10.0)]
    assert all(c.options["world"] == "ideal" and c.options["duration"] == 10.0 for c in cases)
    assert cases[6].options["tau"] == 0.8 and cases[6].options["strategy"] == "idm"
    assert len({c.case_id for c in cases}) == 7
    assert all(c.folder == f"cases/{c.case_id}" for c in cases)
    assert cases[6].label == "strategy=idm, gap=5.0, tau=0.8"


def test_no_grid_and_no_case_is_one_case_of_base():
    (case,) = cases_from_tables({"base": IDEAL})
    assert case.options == {"duration": 10.0, "world": "ideal"}


def test_ids_ignore_key_order_spelling_number_form_and_defaults():
    a = make_case({"step_length": 0.2, "strategy": "idm", "gap": 5, "seed": 42, **IDEAL})
    b = cases_from_tables(
        {
            "base": {"duration": 10.0, "strategy": "idm", "world": "ideal"},
            "grid": {"step-length": [0.2]},
        }
    )[0]
    assert a.case_id == b.case_id and a.options == b.options
    assert "gap" not in a.options and "seed" not in a.options  # defaults do not count
    assert make_case({**IDEAL, "gap": 5.5}).case_id != a.case_id


def test_ids_and_the_fingerprint_change_with_the_dependencies_versions(monkeypatch):
    """The code fingerprint covers the versions of SUMO, the solvers and the numerics, read
    from the installed distributions: a case run on another CasADi is another case."""
    import casadi
    import numpy

    from platoon_traci import provenance

    versions = provenance.dependency_versions()
    assert set(versions) == {"python", *provenance.RESULT_DEPENDENCIES}
    assert (versions["casadi"], versions["numpy"]) == (casadi.__version__, numpy.__version__)
    assert provenance.code_summary()["dependencies"] == versions
    base, fingerprint = make_case(IDEAL).case_id, provenance.code_fingerprint()
    monkeypatch.setattr(provenance, "dependency_versions", lambda: {**versions, "casadi": "3.0.0"})
    assert provenance.code_fingerprint() != fingerprint
    assert make_case(IDEAL).case_id != base
    monkeypatch.undo()
    assert (make_case(IDEAL).case_id, provenance.code_fingerprint()) == (base, fingerprint)


def test_infinite_values_have_an_id():
    """JSON has no inf: the id is still defined (the default engine power is unlimited), and
    differs from a finite value's; the controllers refuse inf where it has no meaning."""
    unlimited = make_case(IDEAL)
    assert unlimited.case_id != make_case({**IDEAL, "max_power": 1e5}).case_id
    assert len(unlimited.case_id) == 12
    with pytest.raises(InputError, match="gap_max_m must be a finite number"):
        make_case({**IDEAL, "param": {"eco.gap_max_m": "inf"}})


def test_duplicates_collapse_to_one_case():
    cases = cases_from_tables({"base": IDEAL, "grid": {"gap": [5, 5.0]}, "case": [{"gap": 5}, {}]})
    assert len(cases) == 1


@pytest.mark.slow  # several seconds
def test_ids_are_independent_of_the_process():
    """The id of a fixed case is the same in another process (no hash randomisation, no dict
    order, no floating-point formatting dependence)."""
    options = {"strategy": "idm", "duration": 120.0, "param": {"fuel.rolling_lambda0": 1.0}}
    expected = make_case(options).case_id
    code = (
        "from platoon_sweep.cases import make_case; "
        "print(make_case({'param': {'fuel.rolling_lambda0': 1}, 'duration': 120, "
        "'strategy': 'idm'}).case_id)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        env={"PYTHONHASHSEED": "1", "PATH": ""},  # another string hashing than this process's
        check=True,
    ).stdout.strip()
    assert out == expected


def test_ids_change_with_the_code_the_resolved_parameters_and_the_input_files(
    monkeypatch, tmp_path
):
    """A case is its resolved run and the code: another fingerprint, another default or an
    edited input file is another case (a resumed sweep runs it again, never relabels)."""
    base = make_case(IDEAL).case_id
    monkeypatch.setattr(cases_module, "code_fingerprint", lambda: "another-code")
    assert make_case(IDEAL).case_id != base
    monkeypatch.undo()
    assert make_case(IDEAL).case_id == base
    # Every resolved parameter counts, defaults too: a changed default is another case.
    identity = cases_module.resolved_identity(
        cases_module.check_run_args(parse_run_args(make_case(IDEAL).argv))
    )
    assert identity["controllers"]["dmpc"]["horizon_steps"] == 10
    assert identity["scenario"]["cycle_path"] != str(EXAMPLE)  # a digest, not a path
    cycle = tmp_path / "cycle.csv"
    cycle.write_text("time_s,speed_mps\n0,0\n20,10\n")
    first = make_case({**IDEAL, "cycle": str(cycle)}).case_id
    cycle.write_text("time_s,speed_mps\n0,0\n20,11\n")
    assert make_case({**IDEAL, "cycle": str(cycle)}).case_id != first
    # The same content under another name is the same run.
    copy = tmp_path / "copy.csv"
    copy.write_text(cycle.read_text())
    assert (
        make_case({**IDEAL, "cycle": str(copy)}).case_id
        == make_case({**IDEAL, "cycle": str(cycle)}).case_id
    )


def test_a_changed_default_is_another_case(monkeypatch):
    """The same spec after a default changed (here the roads' predictor) resolves to another
    run, so it is another case: a resumed sweep runs it (test_sweep.py) instead of reusing the
    old default's row under the same options."""
    from platoon_traci import options as options_module

    spec = {"scenario": "motorway", "world": "ideal", "duration": 10}
    before = make_case(spec)
    monkeypatch.setattr(options_module, "ROAD_PREDICTOR", "constant-speed")
    after = make_case(spec)
    assert after.options == before.options  # the same options as given
    assert after.case_id != before.case_id


def test_argv_round_trips_through_the_run_parser():
    case = make_case(
        {
            **IDEAL,
            "traffic": ["a.rou.xml", "b.rou.xml"],
            "no_hdv_preview": True,
            "route_edges": "-e0 e1",
            "param": {"dmpc.state_weights": [2, 1, 1], "eco.solver": "ipopt"},
        }
    )
    assert options_of(parse_run_args(case.argv)) == case.options
    assert case.options["param"]["dmpc.state_weights"] == [2.0, 1.0, 1.0]


def test_dotted_keys_are_controller_parameters():
    cases = cases_from_tables({"base": IDEAL, "grid": {"fuel.rolling_lambda0": [1.0, 1.25]}})
    assert [c.options.get("param") for c in cases] == [{"fuel.rolling_lambda0": 1.0}, None]
    kept = make_case({**IDEAL, "tau": 0.3, "param": {"vehicle.tau_s": 0.5}})  # not a no-op
    assert kept.options["param"] == {"vehicle.tau_s": 0.5}
    assert cases[0].label == "fuel.rolling_lambda0=1.0"


@pytest.mark.parametrize(
    ("spec", "expected"),
    [
        ({"bsae": {}}, "unknown table [bsae]"),
        ({"base": {"gapp": 5}}, "[base] unknown key 'gapp'"),
        ({"grid": {"gap": 5}}, "[grid] gap: must be a non-empty list"),
        ({"grid": {"gap": []}}, "[grid] gap: must be a non-empty list"),
        ({"grid": {"fuel": {"mass_kg": [3e4]}}}, "[grid.fuel] is a sub-table"),
        ({"grid": {"gap": [5, "x"]}}, "[grid] gap = 'x': argument --gap: invalid float"),
        ({"base": {"world": "mars"}}, "[base] world = 'mars': argument --world: invalid choice"),
        ({"base": {"no_traffic": 1}}, "[base] no_traffic: a switch, give true or false"),
        ({"base": {"gap": True}}, "[base] gap: takes a value, not true"),
        ({"base": {"gap": [5, 8]}}, "[base] gap: takes one value (list the values"),
        ({"base": {"gui": True}}, "[base] gui: sweeps run headless"),
        ({"base": {"out": "x"}}, "[base] out: set by the sweep"),
        ({"base": {"fuel.lambda0": 1}}, "[base] fuel.lambda0 = 1: argument --param"),
        ({"base": {"gap": 5}, "grid": {"gap": [8]}}, "[grid] gap: also in [base]"),
        ({"case": [{"duration": 0}]}, "[[case]] #1: --duration must be > 0 s"),
        ({"base": {"net": "x.net.xml"}}, "needs the platoon's route: --route-edges or --from"),
        ({"base": {"cycle": "nope.csv"}}, "nope.csv"),
        ({"case": {"gap": 5}}, "[[case]] must be an array of tables"),
        ({"base": {"duration": {"s": 1}}}, "[base] duration: dict values"),
    ],
)
def test_bad_specs_name_the_key(spec, expected):
    with pytest.raises(InputError) as raised:
        cases_from_tables(spec)
    message = str(raised.value)
    assert expected in message and "\n" not in message


def test_load_spec_reads_toml_and_names_the_file(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text('[base]\nworld = "ideal"\n[grid]\n"step-length" = [0.1, 0.2]\n')
    loaded = load_spec(spec)
    assert loaded.text == spec.read_text() and len(loaded.cases) == 2
    spec.write_text("[base\n")
    with pytest.raises(InputError, match=r"spec.toml: not valid TOML"):
        load_spec(spec)
    with pytest.raises(InputError, match="cannot read spec"):
        load_spec(tmp_path / "nope.toml")


def test_the_example_spec_is_valid():
    assert len(load_spec(EXAMPLE).cases) >= 2


@pytest.mark.parametrize(
    "text",
    ["[base]\ngapp = 5\n", '[grid]\nseed = ["x"]\n', "not toml ]"],
)
def test_sweep_cli_rejects_a_bad_spec_on_one_line_and_writes_nothing(tmp_path, capsys, text):
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("platoon: error:") and str(spec) in err[0], err
    assert not out.exists()
