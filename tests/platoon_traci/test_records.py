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
from platoon_traci.run import SUMMARY, TRAJECTORIES, run_scenario
from platoon_traci.scenario import ScenarioParams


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
