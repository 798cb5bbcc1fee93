"""The user's view of `platoon run`: bad input gets one line on stderr and no output."""

import subprocess
import sys
from pathlib import Path

import pytest

from platoon_traci.cli import main
from sumo_scenarios import paths

HIGHWAY = str(paths.default_network())
MERGE_NET = str(paths.scenario_dir("merge_3km") / "merge.net.xml")


def _write(path: Path, text: str) -> str:
    path.write_text(text)
    return str(path)


def bad_inputs(tmp: Path) -> dict[str, list[str]]:
    broken_net = _write(tmp / "broken.net.xml", "<net><edge id='x'")
    return {
        "missing cycle": ["--cycle", str(tmp / "nope.csv")],
        "NaN in cycle": ["--cycle", _write(tmp / "nan.csv", "time_s,speed_mps\n0,0\n1,nan\n")],
        "negative speed": ["--cycle", _write(tmp / "neg.csv", "time_s,speed_mps\n0,0\n1,-1\n")],
        "time not increasing": ["--cycle", _write(tmp / "t.csv", "time_s,speed_mps\n0,0\n0,1\n")],
        "missing network": ["--net", str(tmp / "nope.net.xml"), "--route-edges", "e0"],
        "broken network": ["--net", broken_net, "--route-edges", "e0"],
        "unknown edge": ["--net", HIGHWAY, "--route-edges", "e0 e9"],
        "disconnected route": ["--net", HIGHWAY, "--route-edges", "e0 e2"],
        "unknown from edge": ["--net", MERGE_NET, "--from", "nope", "--to", "m5"],
        "no truck path": ["--net", MERGE_NET, "--from", "m5", "--to", "m0"],
        "from without to": ["--net", MERGE_NET, "--from", "m0"],
        "net without a route": ["--net", MERGE_NET],
        "scenario and net": ["--scenario", "motorway", "--net", MERGE_NET, "--from", "m0"],
        "edges and from": ["--route-edges", "e0", "--from", "e0", "--to", "e1"],
        "missing sumocfg": ["--sumocfg", str(tmp / "nope.sumocfg"), "--route-edges", "e0"],
        "broken sumocfg": [
            "--sumocfg",
            _write(tmp / "broken.sumocfg", "<configuration><input>"),
            "--route-edges",
            "e0",
        ],
        "sumocfg without net": [
            "--sumocfg",
            _write(tmp / "nonet.sumocfg", "<configuration><input/></configuration>"),
            "--route-edges",
            "e0",
        ],
        "route shorter than the platoon": [
            "--net",
            MERGE_NET,
            "--route-edges",
            "m5",
            "--trucks",
            "40",
        ],
        "missing traffic file": ["--traffic", str(tmp / "none.rou.xml")],
        "v2v delay between instants": ["--v2v-delay", "0.5"],
        "v2v loss of one": ["--v2v-loss", "1"],
        "negative noise": ["--gap-noise-std", "-0.1"],
        "negative gap": ["--gap", "-1"],
        "zero gap": ["--gap", "0"],
        "gap below the safety floor": ["--gap", "0.3"],
        "NaN gap": ["--gap", "nan"],
        "infinite tau": ["--tau", "inf"],
        "input limits in the wrong order": ["--param", "dmpc.limits.u_min_mps2=5"],
        "acceleration bounds outside the input bounds": ["--param", "eco.limits.a_max_mps2=9"],
        "zero duration": ["--duration", "0"],
        "duration shorter than a step": ["--duration", "0.01"],
        "step below SUMO's resolution": ["--step-length", "0.0001"],
        "step between milliseconds": ["--step-length", "0.1005"],
        "negative seed": ["--seed", "-1"],
        "seed beyond SUMO's int": ["--seed", str(2**31)],
        "NaN leader gap": ["--leader-gap", "nan"],
        "solver fault rate above 1": ["--solver-fault-rate", "1.5"],
        "unknown strategy": ["--strategy", "cruise"],
        "too many trucks": ["--trucks", "1000000"],
        "tau too small for the discretisation": ["--tau", "1e-60"],
        "tau too large for the Riccati equation": ["--tau", "1e26"],
        "leader gap that overflows": ["--leader-gap", "1e308"],
        "noise that overflows": ["--speed-noise-std", "1e308"],
        "an hour-old plan": ["--v2v-delay", "7200"],
        "a double dash as the value": ["--gap=--"],
        "begin between steps": [
            "--sumocfg",
            _write(
                tmp / "begin.sumocfg",
                f'<configuration><input><net-file value="{HIGHWAY}"/></input>'
                '<time><begin value="0.25"/></time></configuration>',
            ),
            "--route-edges",
            "e0",
        ],
        "huge gap": ["--gap", "1e308"],
        "cycle in km/h": ["--cycle", _write(tmp / "kmh.csv", "time_s,speed_mps\n0,0\n1,130\n")],
        "empty cycle name": ["--cycle", ""],
        "cycle is a folder": ["--cycle", str(tmp)],
    }


@pytest.mark.parametrize("case", list(bad_inputs(Path("/tmp"))))
def test_bad_input_one_line_nonzero_exit_no_output(tmp_path, capsys, case):
    out = tmp_path / "out"
    args = bad_inputs(tmp_path)[case]
    try:
        code = main(["run", "--quiet", "--out", str(out), *args])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    captured = capsys.readouterr()
    assert code != 0
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert "error" in lines[0] and "Traceback" not in captured.err
    assert not (out / "trajectories.csv").exists()
    assert not (out / "summary.json").exists()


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
