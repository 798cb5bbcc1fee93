"""Sweep engine benchmark: throughput on 1 and 2 workers, the engine's overhead per case, and
the alternatives to a fork server for running each case in a fresh process.

    .venv/bin/python benchmarks/sweep_benchmark.py        # or run_benchmarks.py --only sweep

Eight cases of 120 s of US06 in SUMO (strategy eco, seeds 1-8: the background traffic differs).

- ``in_process_s``: the eight runs one after the other in this process (``run_scenario``, as the
  test suite's fixtures do): the work itself, without any engine.
- ``sweep_s[w]``: the same eight cases on a local cluster of ``w`` workers, once the cluster and
  its case servers are up (median of REPEATS sweeps); ``startup_s[w]`` is that start-up, paid
  once per sweep command.
- ``throughput_ratio_2_over_1`` = sweep_s[1] / sweep_s[2] (target >= 1.7 on 2 cores).
- ``two_processes_s``: the machine's own ceiling, without any engine: the eight runs split over
  two plain processes side by side (four each, in process, started together once warm);
  ``two_processes_ratio`` = in_process_s / two_processes_s is what two cores give this work.
- ``overhead_per_case_s`` = (sweep_s[1] - in_process_s) / 8: everything the engine adds to a case
  on one worker (scheduling, the fork, the fresh process's first use of CasADi and libsumo, the
  log and the summary sent back) (target < 1 s); ``scheduling_gap_per_case_s``, the part of it
  during which no case ran (Dask's dispatch and the results table).
- ``alternatives``: what a case would cost on top of its run with a new Python process per case
  (``subprocess_per_case_s``) or with a Dask worker restart per case (``worker_restart_s``, to
  which the new worker's imports of the run modules would add ``subprocess_per_case_s`` again).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from platoon_sweep.cases import make_case, parse_run_args, run_inputs
from platoon_sweep.engine import Engine
from platoon_traci.simulation import run_scenario

N_CASES = 8
DURATION_S = 120.0
REPEATS = 3
"""Sweeps timed per worker count; the median is reported."""


def _cases() -> list:
    return [make_case({"duration": DURATION_S, "seed": seed}) for seed in range(1, N_CASES + 1)]


def _in_process(cases: list, folder: Path) -> float:
    started = time.perf_counter()
    for case in cases:
        scenario, params = run_inputs(case)
        world = parse_run_args(case.argv).world
        run_scenario(scenario, params, folder / case.case_id, world, quiet=True)
    return time.perf_counter() - started


def _half(cases: list, folder: Path, ready) -> None:
    """One of the two plain processes: warm up, wait for the other, run its cases."""
    _in_process([make_case({"world": "ideal", "duration": 1.0, "seed": 1})], folder / "warm")
    ready.wait()
    _in_process(cases, folder)


def _two_processes(cases: list, folder: Path) -> float:
    """The cases split over two processes started together, each once warm [s]."""
    spawn = multiprocessing.get_context("spawn")  # a fresh libsumo per process
    ready = spawn.Barrier(3)
    halves = [cases[0::2], cases[1::2]]
    processes = [
        spawn.Process(target=_half, args=(half, folder / f"p{i}", ready))
        for i, half in enumerate(halves)
    ]
    for process in processes:
        process.start()
    ready.wait()
    started = time.perf_counter()
    for process in processes:
        process.join()
        if process.exitcode != 0:
            raise RuntimeError(f"a plain process exited with {process.exitcode}")
    return time.perf_counter() - started


def _subprocess_overhead(case, folder: Path) -> float:
    """A fresh `platoon run` process for one case, minus the same run in this process."""
    command = [sys.executable, "-m", "studies", "run", *case.argv, "--quiet"]
    started = time.perf_counter()
    subprocess.run([*command, f"--out={folder / 'sub'}"], check=True, capture_output=True)
    fresh = time.perf_counter() - started
    return fresh - _in_process([case], folder / "inproc")


def _worker_restart_s() -> float:
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address="127.0.0.1:0") as c:
        with Client(c) as client:
            started = time.perf_counter()
            client.restart()
            return time.perf_counter() - started


def sweep_engine(results: dict) -> None:
    """The figures of the module docstring. The in-process runs and the sweeps on 1 and 2
    workers alternate, repeat after repeat, so that a change of the machine's load over the
    benchmark weighs on all three alike."""
    cases = _cases()
    with tempfile.TemporaryDirectory() as tmp, contextlib.ExitStack() as stack:
        root = Path(tmp)
        _in_process(cases[:1], root / "warm")  # imports and caches, as a warm server has them
        engines, startup_s = {}, {}
        for workers in (1, 2):
            engine = stack.enter_context(Engine(workers, quiet=True))
            engine.expected_cases = N_CASES
            warm = [make_case({"world": "ideal", "duration": 1.0, "seed": s}) for s in (1, 2)]
            started = time.perf_counter()
            engine.run(warm[:workers], root / f"warm{workers}", resume=False)
            startup_s[workers] = time.perf_counter() - started
            engines[workers] = engine
        times: dict[str, list[float]] = {"in_process": [], "two": [], "1": [], "2": []}
        gaps = []
        for i in range(REPEATS):
            times["in_process"].append(_in_process(cases, root / f"seq{i}"))
            times["two"].append(_two_processes(cases, root / f"two{i}"))
            for workers, engine in engines.items():
                started = time.perf_counter()
                outcome = engine.run(cases, root / f"w{workers}-{i}", resume=False)
                times[str(workers)].append(time.perf_counter() - started)
                assert outcome.count("ok") == N_CASES, outcome.describe()
                if workers == 1:  # the time no case was running: Dask's share
                    busy = outcome.table["case_wall_time_s"].sum()
                    gaps.append((times["1"][-1] - busy) / N_CASES)
        subprocess_overhead = statistics.median(
            _subprocess_overhead(cases[0], root / f"sub{i}") for i in range(REPEATS)
        )
    in_process = statistics.median(times["in_process"])
    two_processes = statistics.median(times["two"])
    sweep_s = {w: statistics.median(times[str(w)]) for w in (1, 2)}
    results["sweep"] = {
        "cases": N_CASES,
        "case_duration_s": DURATION_S,
        "in_process_s": in_process,
        "sweep_s": sweep_s,
        "startup_s": startup_s,
        "throughput_ratio_2_over_1": sweep_s[1] / sweep_s[2],
        "two_processes_s": two_processes,
        "two_processes_ratio": in_process / two_processes,
        "overhead_per_case_s": (sweep_s[1] - in_process) / N_CASES,
        "scheduling_gap_per_case_s": statistics.median(gaps),
        "alternatives": {
            "subprocess_per_case_s": subprocess_overhead,
            "worker_restart_s": _worker_restart_s(),
        },
        "load_average_1min": os.getloadavg()[0],
    }


def print_sweep(results: dict) -> None:
    r = results.get("sweep")
    if not r:
        return
    print(
        f"sweep engine: {r['cases']} cases of {r['case_duration_s']:g} s in SUMO (eco), "
        f"load average {r['load_average_1min']:.1f} at the end:"
    )
    rows = [
        ("in one process, one after the other [s]", f"{r['in_process_s']:.2f}"),
        ("sweep on 1 / 2 workers [s]", f"{r['sweep_s'][1]:.2f} / {r['sweep_s'][2]:.2f}"),
        ("throughput 2 workers / 1 worker", f"{r['throughput_ratio_2_over_1']:.2f}"),
        (
            "no engine: 2 plain processes [s], throughput vs one",
            f"{r['two_processes_s']:.2f}, {r['two_processes_ratio']:.2f}",
        ),
        ("engine overhead per case [s]", f"{r['overhead_per_case_s']:.3f}"),
        ("  of which no case running (1 worker) [s]", f"{r['scheduling_gap_per_case_s']:.3f}"),
        (
            "start-up: cluster + case servers, 1 / 2 workers [s]",
            f"{r['startup_s'][1]:.1f} / {r['startup_s'][2]:.1f}",
        ),
        (
            "per case instead: a new process / a worker restart [s]",
            f"{r['alternatives']['subprocess_per_case_s']:.2f} / "
            f"{r['alternatives']['worker_restart_s']:.2f}",
        ),
    ]
    for label, value in rows:
        print(f"  {label:<58} {value}")


if __name__ == "__main__":
    results: dict = {}
    sweep_engine(results)
    print_sweep(results)
