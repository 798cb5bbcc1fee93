"""Session fixtures shared by the sweep and study tests: an external Dask cluster on 127.0.0.1.

The cluster is what `dask scheduler` and `dask worker` give a user, started by the tests
themselves and stopped at the end of the session. Every wait has a timeout, and ``watchdog``
ends a test that hangs (with the stacks of all threads) instead of blocking CI.
"""

from __future__ import annotations

import contextlib
import faulthandler
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import psutil
import pytest
from hypothesis import settings

# Property tests draw the same examples on every run: CI fails on a change, not on a draw.
settings.register_profile("repeatable", derandomize=True, print_blob=True)
settings.load_profile("repeatable")

START_TIMEOUT_S = 120.0
"""Longest wait for the scheduler and its workers (a loaded 2-core machine is slow)."""
STOP_TIMEOUT_S = 30.0
WATCHDOG_S = 300.0
"""A test that uses a cluster and runs longer than this is stuck: the process ends."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=STOP_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=STOP_TIMEOUT_S)


def _wait_for_workers(address: str, n: int, processes: list[subprocess.Popen]) -> None:
    """Poll the scheduler (in a subprocess: no Dask client lingers in the test process)."""
    probe = (
        "import sys; from distributed import Client\n"
        f"with Client({address!r}, timeout=10) as c:\n"
        f"    sys.exit(0 if len(c.scheduler_info()['workers']) >= {n} else 1)\n"
    )
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        if any(p.poll() is not None for p in processes):
            raise RuntimeError("the Dask scheduler or worker exited at start")
        with contextlib.suppress(subprocess.TimeoutExpired):
            done = subprocess.run([sys.executable, "-c", probe], capture_output=True, timeout=60)
            if done.returncode == 0:
                return
        time.sleep(1.0)
    raise RuntimeError(f"no {n} Dask workers at {address} after {START_TIMEOUT_S:g} s")


@dataclass(frozen=True)
class Cluster:
    address: str
    """``tcp://127.0.0.1:PORT``."""
    scheduler: subprocess.Popen
    worker: subprocess.Popen
    """The `dask worker` process (its nanny; the workers are its children)."""


@contextlib.contextmanager
def external_cluster(log_dir: Path, workers: int = 2) -> Iterator[Cluster]:
    """`dask scheduler` and `dask worker` subprocesses on 127.0.0.1, stopped on exit."""
    dask = str(Path(sys.executable).with_name("dask"))
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    log_dir.mkdir(parents=True, exist_ok=True)
    processes: list[subprocess.Popen] = []
    with open(log_dir / "scheduler.log", "w") as s_log, open(log_dir / "worker.log", "w") as w_log:
        try:
            processes.append(
                subprocess.Popen(
                    [dask, "scheduler", "--host", "127.0.0.1", "--port", str(port)]
                    + ["--dashboard-address", "127.0.0.1:0"],
                    stdout=s_log,
                    stderr=subprocess.STDOUT,
                    stdin=subprocess.DEVNULL,
                )
            )
            processes.append(
                subprocess.Popen(
                    [dask, "worker", address, "--nworkers", str(workers), "--nthreads", "1"]
                    + ["--host", "127.0.0.1", "--dashboard-address", "127.0.0.1:0"]
                    + ["--local-directory", str(log_dir / "dask-worker-space")],
                    stdout=w_log,
                    stderr=subprocess.STDOUT,
                    stdin=subprocess.DEVNULL,
                )
            )
            _wait_for_workers(address, workers, processes)
            yield Cluster(address, *processes)
        finally:
            for process in reversed(processes):
                _stop(process)


def _case_servers(cluster: Cluster) -> list[psutil.Process]:
    try:
        children = psutil.Process(cluster.worker.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    found = []
    for child in children:
        with contextlib.suppress(psutil.Error):
            if "platoon_sweep.case_process" in " ".join(child.cmdline()):
                found.append(child)
    return found


@pytest.fixture(scope="session")
def dask_scheduler(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """Address of a 2-worker external Dask cluster, shared by the tests of a session.

    At the end, the cluster is stopped, and the case servers its workers started must have
    ended with them (no process is left behind).
    """
    with external_cluster(tmp_path_factory.mktemp("dask")) as cluster:
        yield cluster.address
        servers = _case_servers(cluster)
    _, alive = psutil.wait_procs(servers, timeout=STOP_TIMEOUT_S)
    for process in alive:
        process.kill()
    assert not alive, f"case servers outlived their Dask workers: {alive}"


@pytest.fixture()
def start_external_cluster():
    """``external_cluster`` for a test that starts and stops its own cluster."""
    return external_cluster


@pytest.fixture()
def watchdog() -> Iterator[None]:
    """End the test process, with every thread's stack, if the test hangs."""
    faulthandler.dump_traceback_later(WATCHDOG_S, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


# --- the fast loop: `pytest -m "not slow"` --------------------------------------------------

SLOW_FIXTURES = frozenset({"dask_scheduler", "start_external_cluster", "watchdog", "sumo_runs"})
"""Fixtures that start a Dask cluster, a study, or SUMO runs: their tests are slow."""
SLOW_MARKS = ("sumo", "runs_platoon")
"""A test with one of these marks is slow too: it starts SUMO, or a `platoon` process."""


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark slow every test that starts SUMO, a `platoon` process, a Dask cluster or a study,
    so that `pytest -m "not slow"` is the contributor's fast loop (CONTRIBUTING.md)."""
    for item in items:
        uses_slow_fixture = not SLOW_FIXTURES.isdisjoint(getattr(item, "fixturenames", ()))
        if uses_slow_fixture or any(item.get_closest_marker(mark) for mark in SLOW_MARKS):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(autouse=True)
def sumo_starts_only_where_marked(
    request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A test that starts SUMO without the `sumo` mark fails, naming the mark it needs: the
    fast loop stays fast as tests are added."""
    if request.node.get_closest_marker("sumo"):
        return
    import libsumo
    import traci

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError(f"{request.node.nodeid} starts SUMO: mark it pytest.mark.sumo")

    monkeypatch.setattr(libsumo, "start", refuse)
    monkeypatch.setattr(traci, "start", refuse)
