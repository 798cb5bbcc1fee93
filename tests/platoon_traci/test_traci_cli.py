"""`platoon sumo-args` prints the SUMO a run would start; `platoon run --traci HOST:PORT`
attaches to that SUMO, started by someone else, and writes what the run through libsumo
writes (the SSM device aside: an attached SUMO finishes its file only when it ends)."""

from __future__ import annotations

import json
import shlex
import subprocess

import pandas as pd
import pytest
from sumo_trips import free_port

from outputs.names import EVENTS, SUMMARY, TRAJECTORIES
from studies.cli import main

OPTIONS = ["--duration", "60", "--quiet"]


@pytest.mark.sumo
def test_a_run_attached_to_the_printed_sumo_writes_the_libsumo_run(tmp_path, capsys):
    port = free_port()
    routes = tmp_path / "platoon.rou.xml"
    args = ["sumo-args", "--platoon-routes", str(routes), "--port", str(port), "--duration", "60"]
    assert main(args) == 0
    command = shlex.split(capsys.readouterr().out.strip())
    assert command[-4:] == ["--remote-port", str(port), "--num-clients", "1"]
    assert routes.is_file() and str(routes) in command[command.index("--route-files") + 1]
    with open(tmp_path / "sumo.log", "w") as log:
        sumo = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    try:
        attached = tmp_path / "attached"
        assert main(["run", "--traci", f"127.0.0.1:{port}", "--out", str(attached), *OPTIONS]) == 0
    finally:
        assert sumo.wait(timeout=60) == 0  # its only client left: SUMO ended by itself
    own = tmp_path / "own"
    assert main(["run", "--out", str(own), *OPTIONS]) == 0
    frames = [
        pd.read_csv(folder / TRAJECTORIES).drop(columns=["solve_time_ms"])
        for folder in (attached, own)
    ]
    pd.testing.assert_frame_equal(*frames, check_exact=True)
    events = [pd.read_csv(folder / EVENTS) for folder in (attached, own)]
    pd.testing.assert_frame_equal(*events)
    summaries = [json.loads((folder / SUMMARY).read_text()) for folder in (attached, own)]
    assert summaries[0]["ssm"] is None and summaries[1]["ssm"] is not None
    assert summaries[0]["fuel_l"] == summaries[1]["fuel_l"]


def test_a_bad_traci_address_is_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["run", "--traci", "8813", "--out", str(tmp_path / "x"), *OPTIONS])
    assert exit_info.value.code == 2
    assert "expected HOST:PORT, got '8813'" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
