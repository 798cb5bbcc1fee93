"""The one atomic writer: files appear whole or not at all, with the user's umask."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pandas as pd
import pytest

from controllers.platoon import PlatoonParams
from outputs.writing import write_csv_atomic, write_json_atomic
from platoon_traci import records
from platoon_traci.cycle import InputError
from platoon_traci.records import RECORD_BYTES_PER_VEHICLE_STEP, check_records_fit, records_bytes
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import SUMMARY, TRAJECTORIES, run_scenario
from studies.cli import main


@pytest.fixture
def umask():
    """Set the process umask for one test, then restore it."""
    saved = os.umask(0o022)
    os.umask(saved)
    yield lambda mask: os.umask(mask)
    os.umask(saved)


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.mark.parametrize(("mask", "expected"), [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_written_files_get_the_users_umask(tmp_path, umask, mask, expected):
    umask(mask)
    write_csv_atomic(pd.DataFrame({"a": [1.0]}), tmp_path / "t.csv")
    write_json_atomic({"a": 1}, tmp_path / "s.json")
    assert mode(tmp_path / "t.csv") == expected
    assert mode(tmp_path / "s.json") == expected
    # What a plain open() would give, the reference for "the user's umask".
    (tmp_path / "plain").write_text("")
    assert mode(tmp_path / "plain") == expected


def test_a_replaced_file_gets_the_umask_too(tmp_path, umask):
    target = tmp_path / "s.json"
    target.write_text("{}")
    target.chmod(0o600)
    umask(0o022)
    write_json_atomic({"a": 2}, target)
    assert mode(target) == 0o644
    assert json.loads(target.read_text()) == {"a": 2}


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "s.json"
    write_json_atomic({"a": 1}, target)
    with pytest.raises(TypeError):
        write_json_atomic({"b": object()}, target)  # fails halfway: not JSON
    assert json.loads(target.read_text()) == {"a": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json"]


def test_run_outputs_get_the_users_umask(tmp_path, umask):
    umask(0o027)
    run_scenario(
        ScenarioParams(strategy="idm", duration_s=5.0), PlatoonParams(), tmp_path, "ideal", True
    )
    assert mode(tmp_path / TRAJECTORIES) == mode(tmp_path / SUMMARY) == 0o640


def test_records_that_do_not_fit_are_refused_before_the_run(monkeypatch):
    """The estimate is linear in vehicles and steps; above the available memory: one line."""
    assert RECORD_BYTES_PER_VEHICLE_STEP == 1024  # 1 KiB, as docs/inputs.md says
    assert records_bytes(5, 6000) == 30_720_000  # 5 vehicles x 6000 steps x 1 KiB
    available = records_bytes(5, 1000)
    memory = type("Memory", (), {"available": available})
    monkeypatch.setattr(records.psutil, "virtual_memory", lambda: memory)
    check_records_fit(5, 1000, 0.1)  # exactly what is available
    with pytest.raises(
        InputError, match=r"1001 steps of 0.1 s .* x 5 vehicles need about 4.89 MiB"
    ):
        check_records_fit(5, 1001, 0.1)


def test_huge_duration_is_refused_on_one_line(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["run", "--world", "ideal", "--quiet", "--duration", "1e12", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--duration" in err[0] and "TiB" in err[0], err
    assert not out.exists()


@pytest.mark.slow  # several seconds
def test_a_duration_beyond_the_cycle_says_what_the_hdv_did(tmp_path, capsys):
    assert (
        main(["run", "--world", "ideal", "--quiet", "--duration", "605", "--out", str(tmp_path)])
        == 0
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "notice: the drive cycle ends at 600 s; the HDV stood still for the remaining 5 s"
    ]
    summary = json.loads((tmp_path / SUMMARY).read_text())
    assert summary["after_cycle_s"] == pytest.approx(5.0) and summary["cycle_final_speed_mps"] == 0
    assert summary["collisions"] == 0
    frame = pd.read_csv(tmp_path / TRAJECTORIES)
    hdv = frame[(frame["role"] == "hdv") & (frame["time_s"] > 600.0)]
    assert len(hdv) and (hdv["speed_mps"] == 0).all()


def test_every_event_kind_and_follow_mode_is_documented():
    """docs/outputs.md names every kind of events.csv in its table and every follow_mode."""
    from pathlib import Path

    from platoon_traci.following import FOLLOW_MODES
    from platoon_traci.records import EVENT_KINDS

    text = (Path(__file__).resolve().parents[2] / "docs" / "outputs.md").read_text()
    missing = [kind for kind in EVENT_KINDS if f"| `{kind}` |" not in text]
    assert missing == []
    follow_row = next(line for line in text.splitlines() if line.startswith("| `follow_mode` |"))
    assert [mode for mode in FOLLOW_MODES if f"`{mode}`" not in follow_row] == []


def test_every_solved_by_value_and_solver_key_is_documented():
    """docs/outputs.md's table of ``solved_by`` has exactly the vocabulary's values, and the
    summary's ``solver`` row names its keys."""
    from pathlib import Path

    from controllers.interface import SOLVED_BY
    from controllers.solver_faults import SolverTally
    from platoon_traci.run_common import solver_health

    text = (Path(__file__).resolve().parents[2] / "docs" / "outputs.md").read_text()
    table = text[text.index("| `solved_by` |") :].split("\n\n")[0]
    documented = [line.split("`")[1] for line in table.splitlines()[2:]]
    assert documented == list(SOLVED_BY)
    solver_row = next(line for line in text.splitlines() if line.startswith("| `solver` |"))
    assert [key for key in solver_health(SolverTally()) if f"`{key}`" not in solver_row] == []
