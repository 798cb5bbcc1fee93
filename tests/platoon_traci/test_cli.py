"""The user's view of `platoon run`: bad input gets one line on stderr and no output."""

import subprocess
import sys
from pathlib import Path

import pytest

from studies.cli import main
from sumo_scenarios import paths

HIGHWAY = str(paths.default_network())
MERGE_NET = str(paths.scenario_dir("merge_3km") / "merge.net.xml")

INPUT_FILES = {
    "broken.net.xml": "<net><edge id='x'",
    "nan.csv": "time_s,speed_mps\n0,0\n1,nan\n",
    "neg.csv": "time_s,speed_mps\n0,0\n1,-1\n",
    "t.csv": "time_s,speed_mps\n0,0\n0,1\n",
    "kmh.csv": "time_s,speed_mps\n0,0\n1,130\n",
    "broken.sumocfg": "<configuration><input>",
    "nonet.sumocfg": "<configuration><input/></configuration>",
    "begin.sumocfg": (
        f'<configuration><input><net-file value="{HIGHWAY}"/></input>'
        '<time><begin value="0.25"/></time></configuration>'
    ),
}
"""The bad input files, written by the ``inputs`` fixture (never at collection)."""

BAD_INPUTS: dict[str, tuple[list[str], str]] = {
    # case: (the options after `platoon run --quiet --out OUT`, what the error line must name);
    # "{dir}" stands for the folder of INPUT_FILES. The expected parts are today's messages.
    "missing cycle": (["--cycle", "{dir}/nope.csv"], "cycle file not found: {dir}/nope.csv"),
    "NaN in cycle": (["--cycle", "{dir}/nan.csv"], "{dir}/nan.csv: time_s and speed_mps"),
    "negative speed": (["--cycle", "{dir}/neg.csv"], "{dir}/neg.csv: negative speed -1 m/s"),
    "time not increasing": (["--cycle", "{dir}/t.csv"], "{dir}/t.csv: time_s must increase"),
    "missing network": (
        ["--net", "{dir}/nope.net.xml", "--route-edges", "e0"],
        "network file not found: {dir}/nope.net.xml",
    ),
    "broken network": (
        ["--net", "{dir}/broken.net.xml", "--route-edges", "e0"],
        "network {dir}/broken.net.xml cannot be read",
    ),
    "unknown edge": (["--net", HIGHWAY, "--route-edges", "e0 e9"], "route edge 'e9' is not in"),
    "disconnected route": (
        ["--net", HIGHWAY, "--route-edges", "e0 e2"],
        "no connection from 'e0' to 'e2'",
    ),
    "unknown from edge": (
        ["--net", MERGE_NET, "--from", "nope", "--to", "m5"],
        "route edge 'nope' is not in",
    ),
    "no truck path": (
        ["--net", MERGE_NET, "--from", "m5", "--to", "m0"],
        "from edge 'm5' to edge 'm0'",
    ),
    "from without to": (["--net", MERGE_NET, "--from", "m0"], "--from and --to go together"),
    "net without a route": (["--net", MERGE_NET], "--route-edges or --from/--to"),
    "scenario and net": (
        ["--scenario", "motorway", "--net", MERGE_NET, "--from", "m0"],
        "--scenario cannot be combined with --net",
    ),
    "edges and from": (
        ["--route-edges", "e0", "--from", "e0", "--to", "e1"],
        "either --route-edges or --from/--to, not both",
    ),
    "missing sumocfg": (
        ["--sumocfg", "{dir}/nope.sumocfg", "--route-edges", "e0"],
        "SUMO configuration not found: {dir}/nope.sumocfg",
    ),
    "broken sumocfg": (
        ["--sumocfg", "{dir}/broken.sumocfg", "--route-edges", "e0"],
        "{dir}/broken.sumocfg is not a readable SUMO configuration",
    ),
    "sumocfg without net": (
        ["--sumocfg", "{dir}/nonet.sumocfg", "--route-edges", "e0"],
        "{dir}/nonet.sumocfg must name exactly one net-file, found 0",
    ),
    "route shorter than the platoon": (
        ["--net", MERGE_NET, "--route-edges", "m5", "--trucks", "40"],
        "the route (500 m) is too short for the platoon's initial layout (856 m)",
    ),
    "missing traffic file": (
        ["--traffic", "{dir}/none.rou.xml"],
        "file not found: {dir}/none.rou.xml",
    ),
    "v2v delay between instants": (["--v2v-delay", "0.5"], "--v2v-delay: v2v.delay_s (0.5 s)"),
    "v2v loss of one": (["--v2v-loss", "1"], "--v2v-loss: V2VParams.loss must be in [0, 1), got 1"),
    "negative noise": (["--gap-noise-std", "-0.1"], "--gap-noise-std: SensorNoiseParams.gap_std_m"),
    "negative gap": (["--gap", "-1"], "--gap: DmpcParams.desired_gap_m must be >= 0 m, got -1"),
    "zero gap": (["--gap", "0"], "--gap: dmpc.desired_gap_m = 0 m is below"),
    "gap below the safety floor": (["--gap", "0.3"], "--gap: dmpc.desired_gap_m = 0.3 m is below"),
    "NaN gap": (["--gap", "nan"], "--gap: DmpcParams.desired_gap_m is NaN"),
    "infinite tau": (
        ["--tau", "inf"],
        "--tau: VehicleParams.tau_s must be a finite number, got inf",
    ),
    "input limits in the wrong order": (
        ["--param", "dmpc.limits.u_min_mps2=5"],
        "--param dmpc.limits.u_min_mps2: ActuationLimits: u_min_mps2 (5.0)",
    ),
    "acceleration bounds outside the input bounds": (
        ["--param", "eco.limits.a_max_mps2=9"],
        "ActuationLimits: the input bounds must contain the acceleration bounds",
    ),
    "zero duration": (["--duration", "0"], "--duration must be > 0 s, got 0"),
    "duration shorter than a step": (["--duration", "0.01"], "--duration 0.01 s is shorter"),
    "step below SUMO's resolution": (
        ["--step-length", "0.0001"],
        "--step-length must be in [0.001, 60] s",
    ),
    "step between milliseconds": (
        ["--step-length", "0.1005"],
        "--step-length must be a whole number of milliseconds",
    ),
    "negative seed": (["--seed", "-1"], "--seed must be in [0, 2147483647]"),
    "seed beyond SUMO's int": (["--seed", str(2**31)], "--seed must be in [0, 2147483647]"),
    "NaN leader gap": (["--leader-gap", "nan"], "--leader-gap must be in [0, 10000] m, got nan"),
    "solver fault rate above 1": (
        ["--solver-fault-rate", "1.5"],
        "--solver-fault-rate: SolverFaultParams.failure_rate must be in [0, 1], got 1.5",
    ),
    "unknown strategy": (["--strategy", "cruise"], "argument --strategy: invalid choice: 'cruise'"),
    "too many trucks": (["--trucks", "1000000"], "argument --trucks: must be <= 100, got 1000000"),
    "tau too small for the discretisation": (
        ["--tau", "1e-60"],
        "--tau: VehicleParams.tau_s must be in [0.01, 10] s, got 1e-60",
    ),
    "tau too large for the Riccati equation": (
        ["--tau", "1e26"],
        "--tau: VehicleParams.tau_s must be in [0.01, 10] s, got 1e+26",
    ),
    "leader gap that overflows": (
        ["--leader-gap", "1e308"],
        "--leader-gap must be in [0, 10000] m, got 1e+308",
    ),
    "noise that overflows": (
        ["--speed-noise-std", "1e308"],
        "--speed-noise-std: SensorNoiseParams.speed_std_mps must be in [0, 100], got 1e+308",
    ),
    "an hour-old plan": (
        ["--v2v-delay", "7200"],
        "--v2v-delay: V2VParams.delay_s must be in [0, 3600] s, got 7200",
    ),
    "a double dash as the value": (["--gap=--"], "argument --gap: expected a value, got '--'"),
    "begin between steps": (
        ["--sumocfg", "{dir}/begin.sumocfg", "--route-edges", "e0"],
        "the begin time (0.25 s) must be a whole number of steps",
    ),
    "huge gap": (
        ["--gap", "1e308"],
        "--gap: DmpcParams.desired_gap_m must be <= 1000 m, got 1e+308",
    ),
    "cycle in km/h": (["--cycle", "{dir}/kmh.csv"], "{dir}/kmh.csv: speed 130 m/s at t = 1 s"),
    "empty cycle name": (["--cycle", ""], "--cycle is empty"),
    "cycle is a folder": (["--cycle", "{dir}"], "cycle file {dir} is a directory"),
}


@pytest.fixture(scope="module")
def inputs(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder holding INPUT_FILES, written once for this module's tests."""
    folder = tmp_path_factory.mktemp("bad_inputs")
    for name, text in INPUT_FILES.items():
        (folder / name).write_text(text)
    return folder


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_input_one_line_exit_2_naming_the_input_no_output(tmp_path, capsys, inputs, case):
    out = tmp_path / "out"
    options, expected = BAD_INPUTS[case]
    args = [option.replace("{dir}", str(inputs)) for option in options]
    try:
        code = main(["run", "--quiet", "--out", str(out), *args])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.endswith("\n") and err.count("\n") == 1, err  # exactly one line
    assert ": error: " in err and "Traceback" not in err, err
    assert expected.replace("{dir}", str(inputs)) in err, err
    assert not out.exists()  # nothing written, not even the folder


def test_unwritable_output_folder(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code = main(
        ["run", "--quiet", "--duration", "1", "--world", "ideal", "--out", str(blocker / "sub")]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code != 0 and len(err) == 1 and "cannot write" in err[0]


@pytest.mark.sumo
def test_entry_point_runs_and_reports(tmp_path):
    """The installed console script, as a user runs it (a separate process)."""
    exe = Path(sys.executable).with_name("platoon")
    result = subprocess.run(
        [str(exe), "run", "--duration", "20", "--quiet", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert "total" in result.stdout and "qpOASES" not in result.stdout
    assert (tmp_path / "trajectories.csv").is_file() and (tmp_path / "summary.json").is_file()


@pytest.mark.runs_platoon
def test_a_reader_that_closes_the_pipe_early_gets_no_traceback(tmp_path):
    """``platoon run ... | head -1``: the reader has gone when the command prints its summary."""
    exe = Path(sys.executable).with_name("platoon")
    command = ["run", "--world", "ideal", "--duration", "2", "--quiet", "--out", str(tmp_path)]
    process = subprocess.Popen([str(exe), *command], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()  # before the command has written anything
    _, err = process.communicate(timeout=120)
    assert process.returncode == 1
    assert b"Traceback" not in err and b"BrokenPipeError" not in err, err.decode()
    assert (tmp_path / "summary.json").is_file()  # the run itself finished
