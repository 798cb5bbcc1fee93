"""The case server without Dask: each case a forked `platoon run`, its failure reported with its
own error line, a stop request ending it, and no process left behind."""

from __future__ import annotations

import json
import os
import threading

import pytest

from outputs.names import RUN_LOG, SUMMARY
from platoon_sweep.case_process import CaseServer, code_fingerprint

pytestmark = pytest.mark.usefixtures("watchdog")


@pytest.fixture(scope="module")
def server():
    """One server for the module; closing it must end its process."""
    started = CaseServer(code_fingerprint())
    yield started
    started.close()
    assert started.process.poll() is not None and not _alive(started.process.pid)


def _request(run_dir, *argv):
    return {
        "argv": list(argv),
        "run_dir": str(run_dir),
        "cwd": os.getcwd(),
        "log": str(run_dir / RUN_LOG),
    }


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_a_case_runs_in_a_child_and_writes_its_run_folder(server, tmp_path):
    outcome = server.run(_request(tmp_path, "--world=ideal", "--duration=5"), lambda: False)
    assert outcome["status"] == "ok" and outcome["error"] is None and outcome["run_time_s"] > 0
    summary = json.loads((tmp_path / SUMMARY).read_text())
    assert summary["config"]["world"] == "ideal" and summary["duration_s"] == pytest.approx(5)
    assert "fuel [L]" in (tmp_path / RUN_LOG).read_text()  # the run's console output


def test_a_failing_case_reports_its_error_line_and_the_server_goes_on(server, tmp_path):
    outcome = server.run(
        _request(tmp_path / "bad", "--world=ideal", "--strategy=sumo", "--duration=5"),
        lambda: False,
    )
    assert outcome["status"] == "failed"
    assert outcome["error"] == "the 'sumo' strategy needs the SUMO world (--world sumo)"
    assert not (tmp_path / "bad" / SUMMARY).exists()
    again = server.run(_request(tmp_path / "ok", "--world=ideal", "--duration=2"), lambda: False)
    assert again["status"] == "ok" and server.alive()


def test_a_stop_request_ends_the_running_case(server, tmp_path):
    stop = threading.Event()
    threading.Timer(1.0, stop.set).start()
    # The whole US06 with 25 trucks: several seconds (4 trucks' take about one).
    outcome = server.run(_request(tmp_path, "--world=ideal", "--trucks=25"), stop.is_set)
    assert outcome["status"] == "interrupted"
    # The 600 s trip did not finish: the run either wrote nothing yet or the steps so far,
    # marked interrupted (platoon_traci.interrupts).
    summary = tmp_path / SUMMARY
    assert not summary.exists() or json.loads(summary.read_text())["interrupted"] is True
    assert server.alive()
