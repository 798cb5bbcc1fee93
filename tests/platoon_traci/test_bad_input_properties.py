"""Bad input, generated: mutations of valid `platoon run` argument lists and malformed cycle,
sumocfg and sweep-spec files thrown at the CLI in this process (``main(argv)``; libsumo runs
one simulation at a time, and these run one after another).

Whatever is thrown: exit code 0 or 2, never a traceback, exactly one line on stderr for an
error and no output files then, and no collision on any run that is accepted (docs/inputs.md).
Accepted runs are kept short (a few simulated seconds, a handful of trucks).
"""

from __future__ import annotations

import contextlib
import io
import json
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from platoon_sweep.spec import load_spec
from platoon_traci.cycle import InputError
from studies.cli import main
from sumo_scenarios import paths

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

SETTINGS = dict(
    deadline=None,
    derandomize=True,  # the same examples on every run: a failure reproduces
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
HIGHWAY = str(paths.default_network())

BAD_TEXTS = ["nan", "NaN", "inf", "-inf", "-1", "0", "-0", "1e308", "-1e308", "1e-9", "", " "]
BAD_TEXTS += ["x", "1,5", "0x10", "1e", "--", "5 m"]


def numbers(low: float | None = None, high: float | None = None) -> st.SearchStrategy[str]:
    """Text of a number: a known troublemaker, any float (NaN and inf included), or one in
    [low, high] (the values that keep an accepted run cheap)."""
    options = [st.sampled_from(BAD_TEXTS)]
    if low is None:
        options.append(st.floats(allow_nan=True, allow_infinity=True).map(repr))
    else:
        options.append(st.floats(low, high).map(repr))
    return st.one_of(*options)


def integers(low: int, high: int) -> st.SearchStrategy[str]:
    return st.one_of(st.sampled_from(BAD_TEXTS), st.integers(low, high).map(str))


def good(low: float, high: float, *extra: str) -> st.SearchStrategy[str]:
    """Text of a valid value (accepted runs must happen too: their collisions are checked)."""
    return st.one_of(st.floats(low, high).map(repr), *(st.just(e) for e in extra))


def either(valid: st.SearchStrategy[str], bad: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    return st.one_of(valid, bad)


OPTIONS: dict[str, st.SearchStrategy[str]] = {
    "--duration": either(good(0.5, 4.0), st.sampled_from(["1e9", "1e12", "0.01", *BAD_TEXTS])),
    "--gap": either(good(0.5, 50.0), numbers()),
    "--trucks": either(st.integers(1, 5).map(str), integers(-2, 200)),
    "--seed": either(st.integers(0, 2**31 - 1).map(str), integers(-(2**40), 2**40)),
    "--lane": either(st.sampled_from(["0", "1", "2"]), integers(-2, 9)),
    "--step-length": either(
        st.sampled_from(["0.05", "0.1", "0.2", "0.25", "0.5", "1"]), numbers(0.0, 1.5)
    ),
    "--tau": either(good(0.05, 5.0), numbers()),
    "--leader-gap": either(good(0.0, 200.0), numbers()),
    "--max-power": either(good(50.0, 1000.0, "inf"), numbers()),
    "--solver-fault-rate": either(good(0.0, 1.0), numbers()),
    "--v2v-delay": either(st.sampled_from(["0", "1", "2", "3"]), numbers()),
    "--v2v-loss": either(good(0.0, 0.99), numbers()),
    "--gap-noise-std": either(good(0.0, 2.0), numbers()),
    "--speed-noise-std": either(good(0.0, 2.0), numbers()),
    "--gui-delay": numbers(),  # never valid without --gui
}
PARAMS: dict[str, st.SearchStrategy[str]] = {
    "dmpc.limits.u_min_mps2": either(good(-8.0, -3.0), numbers()),
    "eco.limits.a_max_mps2": either(good(0.5, 4.0), numbers()),
    "safety.min_gap_m": either(good(0.0, 0.5), numbers()),
    "eco.gap_min_m": either(good(0.5, 40.0), numbers()),
    "eco.gap_max_m": either(good(10.0, 200.0), numbers()),
    "idm.jam_distance_m": either(good(0.5, 20.0), numbers()),
    "dmpc.first_follower_error_min_m": either(good(0.0, 10.0), numbers()),
    "dmpc.first_follower_error_max_m": either(good(0.0, 10.0, "inf"), numbers()),
    "vehicle.max_brake_decel_mps2": either(good(1.0, 10.0), numbers()),
    "fuel.rolling_lambda0": either(good(0.5, 2.0), numbers()),
    "eco.horizon_steps": integers(-2, 12),
    "dmpc.horizon_steps": integers(-2, 12),
    "dmpc.state_weights": st.sampled_from(["1,1", "1,1,nan", "1,1,1", "", "-1,1,1", "2,1,0.5"]),
}


@st.composite
def run_arguments(draw: st.DrawFn) -> list[str]:
    """A valid, short `platoon run` (its world and strategy drawn), with one to three options
    and zero to two `--param` set to generated text."""
    args = [
        "--world",
        draw(st.sampled_from(["ideal", "ideal", "sumo"])),
        "--strategy",
        draw(st.sampled_from(["eco", "dmpc", "idm"])),
        "--duration",
        "3",
    ]
    for option in draw(st.lists(st.sampled_from(sorted(OPTIONS)), min_size=1, max_size=3)):
        args += [option, draw(OPTIONS[option])]
    for path in draw(st.lists(st.sampled_from(sorted(PARAMS)), max_size=2)):
        args += ["--param", f"{path}={draw(PARAMS[path])}"]
    return args


def run_cli(argv: list[str]) -> tuple[int, str]:
    """``main(argv)`` as the console script runs it: its exit code and its stderr."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's own usage errors
            code = exc.code
    return code, err.getvalue()


def check_outcome(code: int, err: str, out: Path) -> None:
    event(f"exit code {code}")
    assert code in (0, 2), (code, err)
    assert "Traceback" not in err, err
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "error" in lines[0], err
        assert not out.exists() or not any(out.iterdir()), list(out.iterdir())
    else:
        assert json.loads((out / "summary.json").read_text())["collisions"] == 0


def check_run(args: list[str]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        code, err = run_cli(["run", "--quiet", "--out", str(out), *args])
        check_outcome(code, err, out)


@settings(max_examples=60, **SETTINGS)
@given(run_arguments())
def test_generated_run_arguments(args):
    check_run(args)


BAD_ROW = st.tuples(numbers(), numbers()).map(",".join)
BREAKAGES = ["none", "none", "none", "header", "noise", "row", "start"]


@settings(max_examples=25, **SETTINGS)
@given(
    speeds=st.lists(st.floats(0.0, 40.0), max_size=4),
    breakage=st.sampled_from(BREAKAGES),
    header=st.sampled_from(["speed_mps,time_s", "t,v", "", "time_s"]),
    bad_row=BAD_ROW,
    noise=st.sampled_from([b"\x00\xff", b'"', b",,,\n", b"\xef\xbb\xbf", b"#\n#\n"]),
)
def test_generated_cycle_files(speeds, breakage, header, bad_row, noise):
    """A valid cycle CSV, or one with one thing broken: its header, a row, its first samples,
    or bytes before it."""
    rows = ["0,0", "1,2", "2,3.5", *(f"{3 + i},{v!r}" for i, v in enumerate(speeds))]
    if breakage == "row":
        rows.insert(len(rows) // 2, bad_row)
    if breakage == "start":
        rows = rows[1:]
    text = "\n".join(["time_s,speed_mps" if breakage != "header" else header, *rows]) + "\n"
    with tempfile.TemporaryDirectory() as tmp:
        cycle = Path(tmp) / "cycle.csv"
        cycle.write_bytes((noise if breakage == "noise" else b"") + text.encode())
        out = Path(tmp) / "out"
        argv = ["run", "--quiet", "--world", "ideal", "--duration", "2", "--out", str(out)]
        code, err = run_cli([*argv, "--cycle", str(cycle)])
        check_outcome(code, err, out)


SUMOCFG_TEMPLATES = [
    '<configuration><input><net-file value="{net}"/></input>'
    '<time><begin value="{a}"/><step-length value="{b}"/></time></configuration>',
    '<configuration><input><net-file value="{net}"/></input>'
    '<time><begin value="{a}"/><step-length value="{b}"/></time></configuration>',
    '<configuration><input><net-file value="{net}"/><route-files value="{a}"/></input>'
    "</configuration>",
    '<configuration><input><net-file value="{a}"/></input></configuration>',
    '<configuration><input><net-file value="{net}"/><net-file value="{net}"/></input>',
    "<configuration><input>{a}</input></configuration>",
    "{a}{b}",
]


@settings(max_examples=20, **SETTINGS)
@given(
    template=st.sampled_from(SUMOCFG_TEMPLATES),
    a=st.one_of(
        good(0.0, 100.0),
        good(0.0, 100.0),
        numbers(),
        st.sampled_from(["nope.rou.xml", ".", "<x>", "&", "'"]),
    ),
    b=st.one_of(st.sampled_from(["0.1", "0.5", "1"]), st.sampled_from(["0.1", "0.2"]), numbers()),
)
def test_generated_sumocfg_files(template, a, b):
    with tempfile.TemporaryDirectory() as tmp:
        cfg = Path(tmp) / "s.sumocfg"
        cfg.write_text(template.format(net=HIGHWAY, a=a, b=b))
        out = Path(tmp) / "out"
        argv = ["run", "--quiet", "--duration", "2", "--out", str(out), "--sumocfg", str(cfg)]
        code, err = run_cli([*argv, "--route-edges", "e0 e1"])
        check_outcome(code, err, out)


SPEC_KEYS = ["gap", "duration", "trucks", "strategy", "world", "nope", "param", "v2v_loss"]


@settings(max_examples=30, **SETTINGS)
@given(
    table=st.sampled_from(["base", "grid", "case", "nope"]),
    key=st.sampled_from(SPEC_KEYS),
    value=st.one_of(
        numbers().map(lambda t: f'"{t}"'),
        st.sampled_from(["0", "-1", "nan", "inf", "[]", "[0, 5]", "{}", '"x"', "1e9", "true"]),
    ),
    broken=st.sampled_from(["", "[", "= 1", "[grid]\n[grid]", "\x00"]),
)
def test_generated_sweep_specs(table, key, value, broken):
    """A spec loads or is refused with one line; a refused one exits 2 before any case runs
    (a spec that loads would start Dask: `platoon sweep` itself is tested in test_sweep.py)."""
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "spec.toml"
        header = f"[[{table}]]" if table == "case" else f"[{table}]"
        spec.write_text(f"{header}\n{key} = {value}\nworld = 'ideal'\n{broken}\n")
        try:
            load_spec(spec)
            event("spec loads")
        except InputError as exc:
            event("spec refused")
            assert "\n" not in str(exc)
            out = Path(tmp) / "out"
            code, err = run_cli(["sweep", str(spec), "--out", str(out), "--quiet"])
            assert code == 2 and len(err.strip().splitlines()) == 1, err
            assert not out.exists() or not any(out.iterdir())
