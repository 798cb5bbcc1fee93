"""`--param SECTION.FIELD=VALUE`: every controller parameter settable, typed, checked."""

from __future__ import annotations

import json
from dataclasses import fields, is_dataclass

import pytest

from controllers.platoon import PlatoonParams
from platoon_sweep.cases import format_value
from platoon_traci.cycle import InputError
from platoon_traci.overrides import NOT_INPUTS, apply_assignments, parse_assignment
from studies.cli import main


def _leaf_paths(obj: object, prefix: str = "") -> list[str]:
    paths = []
    for f in fields(obj):  # type: ignore[arg-type]
        value = getattr(obj, f.name)
        path = f"{prefix}{f.name}"
        paths += _leaf_paths(value, f"{path}.") if is_dataclass(value) else [path]
    return paths


LEAVES = [p for p in _leaf_paths(PlatoonParams()) if p not in NOT_INPUTS]


def _value(path: str) -> object:
    value: object = PlatoonParams()
    for name in path.split("."):
        value = getattr(value, name)
    return value


@pytest.mark.parametrize("path", LEAVES)
def test_every_leaf_field_round_trips_its_default(path):
    """Each parameter, written as the sweep writes it, parses back to itself and its type."""
    default = _value(path)
    parsed_path, parsed = parse_assignment(f"{path}={format_value(default)}")
    assert parsed_path == path and parsed == default and type(parsed) is type(default)
    assert apply_assignments(PlatoonParams(), [(path, parsed)]) == PlatoonParams()


def test_values_are_typed_and_set():
    params = apply_assignments(
        PlatoonParams(),
        [
            parse_assignment("fuel.rolling_lambda0=1"),
            parse_assignment("eco.limits.u_max_mps2=3.5"),
            parse_assignment("dmpc.use_hdv_preview=false"),
            parse_assignment("dmpc.state_weights=2, 1, 1"),
            parse_assignment("eco.solver=ipopt"),
            parse_assignment("vehicle.tau_s=0.3"),
            parse_assignment("vehicle.tau_s=0.8"),  # the last one wins
        ],
    )
    assert params.fuel.rolling_lambda0 == 1.0 and isinstance(params.fuel.rolling_lambda0, float)
    assert params.eco.limits.u_max_mps2 == 3.5 and params.dmpc.limits.u_max_mps2 == 4.0
    assert params.dmpc.use_hdv_preview is False
    assert params.dmpc.state_weights == (2.0, 1.0, 1.0)
    assert params.eco.solver == "ipopt" and params.vehicle.tau_s == 0.8


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("fuel.rolling_lambda=1", "did you mean .*rolling_lambda0"),
        ("engine.power=1", "has no field 'engine'"),
        ("eco.limits=1", "a group of parameters"),
        ("fuel.rolling_lambda0=abc", "'abc' is not a number"),
        ("eco.horizon_steps=1.5", "not an integer"),
        ("dmpc.use_hdv_preview=maybe", "not true or false"),
        ("dmpc.state_weights=1,2", "needs 3 comma-separated values"),
        ("fuel.rolling_lambda0", "expected SECTION.FIELD=VALUE"),
        ("tau_s=0.3", "expected SECTION.FIELD=VALUE"),
        ("idm.desired_speed_mps=30", "drive cycle's maximum speed"),
        ("vehicle.tau_s=nan", "NaN"),
    ],
)
def test_bad_assignments_say_what_is_wrong(text, expected):
    with pytest.raises(InputError, match=expected):
        parse_assignment(text)


@pytest.mark.parametrize(
    ("texts", "expected"),
    [
        (["vehicle.tau_s=-1"], "--param vehicle.tau_s: VehicleParams.tau_s must be > 0"),
        (["eco.horizon_steps=8"], "must cover the DMPC horizon"),
    ],
)
def test_invariants_of_the_dataclasses_are_checked(texts, expected):
    with pytest.raises(InputError, match=expected):
        apply_assignments(PlatoonParams(), [parse_assignment(t) for t in texts])


def test_run_records_the_parameter(tmp_path):
    args = ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)]
    assert main([*args, "--param", "fuel.rolling_lambda0=1.0", "--tau", "0.4"]) == 0
    config = json.loads((tmp_path / "summary.json").read_text())["config"]["controllers"]
    assert config["fuel"]["rolling_lambda0"] == 1.0 and config["vehicle"]["tau_s"] == 0.4


@pytest.mark.parametrize(
    "param", ["fuel.rolling_lambda=1", "vehicle.tau_s=-1", "fuel.rolling_lambda0=x"]
)
def test_run_rejects_a_bad_parameter_on_one_line(tmp_path, capsys, param):
    args = ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)]
    try:
        code = main([*args, "--param", param])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and param.split("=")[0] in err[0], err
    assert not (tmp_path / "summary.json").exists()


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["--gap", "0"], "--gap: dmpc.desired_gap_m = 0 m is below"),
        (["--tau", "-1"], "--tau: VehicleParams.tau_s must be > 0"),
        (["--v2v-delay", "0.5"], "--v2v-delay: v2v.delay_s (0.5 s) must be a whole multiple"),
        (["--gap", "nan"], "--gap: DmpcParams.desired_gap_m is NaN"),
        (["--tau", "1", "--param", "vehicle.tau_s=0"], "--param vehicle.tau_s: "),
    ],
)
def test_errors_name_the_option_the_user_gave(tmp_path, capsys, args, named):
    code = main(
        ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)] + args
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and named in err[0], err
    assert not (tmp_path / "summary.json").exists()


def test_options_and_params_are_checked_together(tmp_path):
    """A gap below the default safety floor is valid with a lower floor."""
    args = ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)]
    assert main([*args, "--gap", "0.3", "--param", "safety.min_gap_m=0.2"]) == 0
