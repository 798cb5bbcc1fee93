"""Benchmarks: controller timing, fuel against an IPOPT reference, SUMO overhead, long platoons,
the sweep engine (``sweep_benchmark.py``), fleets of 10 to 200 trucks (``fleet_benchmark.py``).

    .venv/bin/python benchmarks/run_benchmarks.py [--quick] [--only NAME ...]

``--only solvers`` runs the leader-solver comparison of benchmarks/leader_solvers.py (several
minutes: some of CasADi's QP solvers stall on these QPs) and writes its own JSON as well.
``--only fleet`` runs the fleet scale benchmark of benchmarks/fleet_benchmark.py (about 7 minutes
on a busy 2-core VM). Neither runs by default.

Prints a table of figures and writes ``benchmarks/results.json``. Nothing here is asserted:
tests check correctness, this script measures speed on the machine it runs on.
"""

from __future__ import annotations

import argparse
import contextlib
import cProfile
import importlib
import json
import math
import os
import platform
import pstats
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from unittest import mock

import numpy as np
import pandas as pd
from fleet_benchmark import fleet_scale, print_fleet
from performance_table import PERFORMANCE_DOC, write_table
from sweep_benchmark import print_sweep, sweep_engine

from controllers.params import EcoNmpcParams
from controllers.platoon import PlatoonParams
from outputs.names import SUMMARY, TRAJECTORIES
from outputs.writing import jsonable, write_csv_atomic
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from platoon_traci.sumo_world import SumoWorld
from studies.cli import main as cli_main

RESULTS = Path(__file__).with_name("results.json")
REPEATS = 3
"""Repetitions of each timed run; the median is reported."""
LOOP_STRATEGIES = ("eco", "eco-plus", "dmpc")
"""Strategies of the controller-only closed loop."""


def _run(
    strategy: str, world: str, params: PlatoonParams | None = None, **scenario
) -> tuple[dict, pd.DataFrame]:
    with tempfile.TemporaryDirectory() as tmp:
        outcome = run_scenario(
            ScenarioParams(strategy=strategy, **scenario),
            params or PlatoonParams(),
            Path(tmp),
            world,
            quiet=True,
        )
        frame = pd.read_csv(Path(tmp) / TRAJECTORIES)
    return outcome.summary, frame


def _solve_times_ms(frame: pd.DataFrame, index_filter) -> np.ndarray:
    rows = frame[index_filter(frame["index"]) & frame["solver_status"].notna()]
    return rows["solve_time_ms"].to_numpy()


def controller_loop(results: dict) -> None:
    """Controller-only closed loop over US06 (ideal road, no SUMO) for eco, eco-plus and dmpc.

    Timing figures are the median over REPEATS runs of each run's median (or p99): a shared VM
    moves single runs by tens of percent.
    """
    for strategy in LOOP_STRATEGIES:
        figures: dict[str, list[float]] = {}
        for _ in range(REPEATS):
            summary, frame = _run(strategy, "ideal")
            leader = _solve_times_ms(frame, lambda i: i == 0)
            followers = _solve_times_ms(frame, lambda i: i >= 1)
            for name, value in (
                ("leader_solve_ms_median", np.median(leader)),
                ("leader_solve_ms_p99", np.percentile(leader, 99)),
                ("follower_step_us_median", 1e3 * np.median(followers)),
                ("follower_step_us_p99", 1e3 * np.percentile(followers, 99)),
            ):
                figures.setdefault(name, []).append(float(value))
        results[f"loop_{strategy}"] = {
            **{name: float(np.median(values)) for name, values in figures.items()},
            "fuel_l": summary["fuel_l"],
            "linf_spacing_error_m": summary["linf_spacing_error_m"],
            "solver_failures": summary["solver_failures"],
        }


def follower_qp_solvers(results: dict) -> None:
    """The DMPC's QP on DAQP (default) and OSQP, closed loop on US06 (ideal road), interleaved:
    follower step medians, and how far the platoons' results are apart."""
    base = PlatoonParams()
    out: dict = {}
    for strategy in ("eco", "dmpc"):
        steps: dict[str, list[float]] = {"daqp": [], "osqp": []}
        summaries = {}
        for _ in range(REPEATS):
            for solver in steps:
                params = replace(base, dmpc=replace(base.dmpc, qp_solver=solver))
                summary, frame = _run(strategy, "ideal", params)
                followers = _solve_times_ms(frame, lambda i: i >= 1)
                steps[solver].append(1e3 * float(np.median(followers)))
                summaries[solver] = summary
        daqp, osqp = summaries["daqp"], summaries["osqp"]
        out[strategy] = {
            "follower_step_us_median": {k: float(np.median(v)) for k, v in steps.items()},
            "fuel_relative_difference_max": max(
                abs(daqp["fuel_l"][k] / osqp["fuel_l"][k] - 1.0) for k in daqp["fuel_l"]
            ),
            "linf_difference_max_m": max(
                abs(daqp["linf_spacing_error_m"][k] - osqp["linf_spacing_error_m"][k])
                for k in daqp["linf_spacing_error_m"]
            ),
            "solver_failures": {k: summaries[k]["solver_failures"] for k in summaries},
        }
    results["follower_qp_solvers"] = out


def ipopt_reference(results: dict) -> None:
    """Closed-loop fuel of the default leader solver against a tightly converged IPOPT."""
    base = PlatoonParams()
    out = {"default_solver": base.eco.solver}
    for solver in ("default", "ipopt"):
        name = base.eco.solver if solver == "default" else solver
        params = replace(base, eco=replace(base.eco, solver=name))
        summary, frame = _run("eco", "ideal", params)
        leader = _solve_times_ms(frame, lambda i: i == 0)
        out[solver] = {
            "leader_fuel_l": summary["fuel_l"]["truck0"],
            "total_fuel_l": summary["fuel_l"]["total"],
            "leader_solve_ms_median": float(np.median(leader)),
            "leader_solve_ms_p99": float(np.percentile(leader, 99)),
        }
    out["leader_fuel_ratio_default_over_ipopt"] = (
        out["default"]["leader_fuel_l"] / out["ipopt"]["leader_fuel_l"]
    )
    out["total_fuel_ratio_default_over_ipopt"] = (
        out["default"]["total_fuel_l"] / out["ipopt"]["total_fuel_l"]
    )
    results["ipopt_reference"] = out


PROFILE_PARTS = {
    "SUMO simulationStep": ("simulation_step", "tottime"),
    "Eco-NMPC leader step": ("eco_nmpc.py", "step"),
    "DMPC follower steps": ("dmpc.py", "step"),
    "reading SUMO (snapshot)": ("sumo_world.py", "snapshot"),
    "commanding SUMO": ("sumo_world.py", "command"),
    "truck plant": ("plant.py", "step"),
    "recording": ("records.py", "record"),
    "fuel model over the record": ("loop.py", "apply_fuel_model"),
}


def _profile_breakdown(stats: pstats.Stats) -> dict[str, float]:
    """Cumulative seconds of the main parts of the step loop."""
    out = {}
    for label, (where, name) in PROFILE_PARTS.items():
        total = 0.0
        for (filename, _, function), (_, _, tottime, cumtime, _) in stats.stats.items():
            if name == "tottime" and where in function:
                total += tottime
            elif filename.endswith(where) and function == name:
                total += cumtime
        out[label] = total
    loop = [
        cum
        for (f, _, fn), (_, _, _, cum, _) in stats.stats.items()
        if f.endswith("loop.py") and fn == "run_loop"
    ]
    out["step loop in total"] = loop[0] if loop else float("nan")
    return out


ACCOUNTED_PARTS = {
    "SUMO step": ("platoon_traci.sumo_world", "SumoWorld", "advance"),
    "reading SUMO (snapshots)": ("platoon_traci.sumo_world", "SumoWorld", "snapshot"),
    "commanding SUMO": ("platoon_traci.sumo_world", "SumoWorld", "command"),
    "controllers (leader + followers)": ("controllers.platoon", "PlatoonController", "step"),
    "safety bound": ("platoon_traci.loop", None, "_safe_speed"),
    "building the controllers": ("platoon_traci.simulation", None, "build_platoon"),
    "writing the CSV files (after the run's wall time)": (
        "platoon_traci.simulation",
        None,
        "write_csv_atomic",
    ),
}
"""Parts of a run timed without a profiler: (module, class or None, function)."""
OUTSIDE_THE_LOOP = ("building the controllers", "writing the CSV files (after the run's wall time)")


@contextlib.contextmanager
def _accounting(totals: dict[str, float]):
    """Wrap each part of ACCOUNTED_PARTS with a wall-clock counter for the duration."""
    restore = []
    for label, (module_name, class_name, name) in ACCOUNTED_PARTS.items():
        owner = importlib.import_module(module_name)
        if class_name is not None:
            owner = getattr(owner, class_name)
        original = getattr(owner, name)

        def counted(*args, _original=original, _label=label, **kwargs):
            started = time.perf_counter()
            try:
                return _original(*args, **kwargs)
            finally:
                totals[_label] += time.perf_counter() - started

        setattr(owner, name, counted)
        restore.append((owner, name, original))
        totals.setdefault(label, 0.0)
    try:
        yield totals
    finally:
        for owner, name, original in restore:
            setattr(owner, name, original)


def _unrelated_work(seconds: float) -> None:
    """Python and numpy work that touches other memory than SUMO's, for ``seconds``."""
    end = time.perf_counter() + seconds
    k = 0
    while time.perf_counter() < end:
        matrix = _BUSY_MATRICES[k % len(_BUSY_MATRICES)]
        matrix @ matrix
        sum(_BUSY_LISTS[(97 * k) % len(_BUSY_LISTS)])
        k += 1


_BUSY_MATRICES = [np.random.default_rng(k).standard_normal((60, 60)) for k in range(20)]
_BUSY_LISTS = [[float(k)] * 50 for k in range(5000)]


def _accounted_run(strategy: str, busy_s_per_step: float = 0.0) -> dict[str, float]:
    """Where a default run's wall time goes, part by part [s] (one run, no profiler).

    ``busy_s_per_step``: that much unrelated work (``_unrelated_work``) before every SUMO step,
    outside every part's timing.
    """
    totals: dict[str, float] = {}
    with _accounting(totals):
        timed_advance = SumoWorld.advance

        def busy_advance(world):
            _unrelated_work(busy_s_per_step)
            return timed_advance(world)

        patch = mock.patch.object(SumoWorld, "advance", busy_advance)
        with patch if busy_s_per_step > 0 else contextlib.nullcontext():
            summary, _ = _run(strategy, "sumo")
    loop_s = summary["loop_wall_time_s"]
    in_loop = sum(v for k, v in totals.items() if k not in OUTSIDE_THE_LOOP)
    totals["rest of the step loop (plant, following, events, records)"] = loop_s - in_loop
    totals["rest outside the loop (SUMO start, summary)"] = (
        summary["wall_time_s"] - loop_s - totals["building the controllers"]
    )
    totals["whole run"] = summary["wall_time_s"]
    return totals


OVERHEAD_PAIRS = 5
"""sumo / eco run pairs of the overhead figure: this VM moves single runs by 10-20 %."""
RTI = "sqp-daqp-rti"
RTI_VARIANT = f"eco, {RTI}"
"""The overhead figure's eco run with the leader as a real-time iteration."""


def sumo_overhead(results: dict) -> None:
    """Whole default run (US06, background traffic, 0.1 s): eco against the sumo strategy."""
    # The leader as a real-time iteration too (one SQP iteration per control instant), the
    # fastest option whose fuel matches: what the default's converged solves cost on top.
    variants = {
        "sumo": ("sumo", None),
        RTI_VARIANT: ("eco", replace(PlatoonParams(), eco=replace(EcoNmpcParams(), solver=RTI))),
        "eco": ("eco", None),  # last: its trajectories are the pair's eco_trajectories
    }
    runs: dict[str, list[float]] = {name: [] for name in variants}
    # The controllers' steps in the eco runs, and on the ideal road right after each pair: the
    # same code, with and without SUMO's step between two control instants.
    controller_steps: dict[str, dict[str, list[float]]] = {
        world: {"leader_ms": [], "follower_us": []} for world in ("sumo", "ideal")
    }

    def record_steps(world: str, frame: pd.DataFrame) -> None:
        leader = _solve_times_ms(frame, lambda i: i == 0)
        followers = _solve_times_ms(frame, lambda i: i > 0)
        controller_steps[world]["leader_ms"].append(float(np.median(leader)))
        controller_steps[world]["follower_us"].append(1e3 * float(np.median(followers)))

    for _ in range(OVERHEAD_PAIRS):  # alternate, so that machine noise hits both alike
        for name, (strategy, params) in variants.items():
            summary, frame = _run(strategy, "sumo", params)
            runs[name].append(summary["wall_time_s"])
        record_steps("sumo", frame)
        eco_trajectories, steps = frame, summary["steps"]  # the last pair's eco run
        record_steps("ideal", _run("eco", "ideal")[1])
    walls = {strategy: float(np.median(times)) for strategy, times in runs.items()}
    pair_ratios = [eco / sumo for sumo, eco in zip(runs["sumo"], runs["eco"], strict=True)]
    profiler = cProfile.Profile()
    profiler.enable()
    _run("eco", "sumo")
    profiler.disable()
    breakdown = _profile_breakdown(pstats.Stats(profiler))
    accounting = {strategy: _accounted_run(strategy) for strategy in ("sumo", "eco")}
    # SUMO's step is longer in the eco run. Is it SUMO's work for the commanded trucks, or the
    # caches the controllers' Python leaves cold? The sumo strategy once more, with as much
    # unrelated work before every step as eco adds per step.
    added_s = accounting["eco"]["whole run"] - accounting["sumo"]["whole run"]
    busy_s = max(added_s, 0.0) / steps
    busy = _accounted_run("sumo", busy_s)
    results["sumo_overhead"] = {
        "pairs": OVERHEAD_PAIRS,
        "wall_s": walls,
        "ratio_eco_over_sumo": walls["eco"] / walls["sumo"],
        "ratio_eco_rti_over_sumo": walls[RTI_VARIANT] / walls["sumo"],
        "pair_ratios": pair_ratios,
        "controller_steps_median": {
            world: {name: float(np.median(values)) for name, values in figures.items()}
            for world, figures in controller_steps.items()
        },
        "profile_s": breakdown,
        "accounting_s": accounting,
        "sumo_step_after_unrelated_work": {
            "work_per_step_us": 1e6 * busy_s,
            "steps": steps,
            "sumo_step_s": {
                "sumo": accounting["sumo"]["SUMO step"],
                "sumo with the work": busy["SUMO step"],
                "eco": accounting["eco"]["SUMO step"],
            },
        },
        "csv_writer_s": _csv_writer_times(eco_trajectories),
    }


def _csv_writer_times(frame: pd.DataFrame) -> dict[str, float]:
    """Writing a default eco run's trajectories (``frame``): our writer against
    ``DataFrame.to_csv`` with the same 9 digits, best of REPEATS [s]."""
    with tempfile.TemporaryDirectory() as tmp:
        writers = {
            "write_csv (pyarrow)": lambda: write_csv_atomic(frame, Path(tmp) / "ours.csv"),
            "DataFrame.to_csv(float_format='%.9g')": lambda: frame.to_csv(
                Path(tmp) / "pandas.csv", index=False, float_format="%.9g"
            ),
        }
        times = {}
        for name, write in writers.items():
            best = math.inf
            for _ in range(REPEATS):
                started = time.perf_counter()
                write()
                best = min(best, time.perf_counter() - started)
            times[name] = best
    return {"rows": len(frame), **times}


def _cli_run(args: list[str]) -> tuple[dict, pd.DataFrame]:
    """One `platoon run` with ARGS (a shipped scenario, say): its summary and trajectories."""
    with tempfile.TemporaryDirectory() as tmp:
        code = cli_main(["run", "--quiet", "--out", tmp, *args])
        if code != 0:
            raise RuntimeError(f"platoon run {' '.join(args)} exited with {code}")
        summary = json.loads((Path(tmp) / SUMMARY).read_text())
        frame = pd.read_csv(Path(tmp) / TRAJECTORIES)
    return summary, frame


def motorway_overhead(results: dict) -> None:
    """The shipped motorway (300+ vehicles, ramps, lane drop): eco against the sumo strategy."""
    runs: dict[str, list[float]] = {"sumo": [], "eco": []}
    for _ in range(REPEATS):
        for strategy in runs:
            summary, _ = _cli_run(["--scenario", "motorway", "--strategy", strategy])
            runs[strategy].append(summary["wall_time_s"])
    walls = {strategy: float(np.median(times)) for strategy, times in runs.items()}
    results["motorway_overhead"] = {
        "wall_s": walls,
        "ratio_eco_over_sumo": walls["eco"] / walls["sumo"],
    }


def grade_preview(results: dict) -> None:
    """Leader solve time on the hilly scenario (HWFET, 343 kW), with and without grade preview."""
    out = {}
    for label, extra in (("preview", []), ("no_preview", ["--no-grade-preview"])):
        figures: dict[str, list[float]] = {}
        for _ in range(REPEATS):
            summary, frame = _cli_run(["--scenario", "hilly", "--cycle", "hwfet", *extra])
            leader = _solve_times_ms(frame, lambda i: i == 0)
            figures.setdefault("leader_solve_ms_median", []).append(float(np.median(leader)))
            figures.setdefault("leader_solve_ms_p99", []).append(float(np.percentile(leader, 99)))
        out[label] = {
            **{name: float(np.median(values)) for name, values in figures.items()},
            "fuel_l_total": summary["fuel_l"]["total"],
            "solver_failures": summary["solver_failures"],
        }
    results["grade_preview"] = out


def long_platoons(results: dict, sizes: tuple[int, ...], duration_s: float) -> None:
    """Time per control step and string stability for long platoons (ideal road)."""
    rows = {}
    for n in sizes:
        summary, frame = _run("eco", "ideal", n_trucks=n, duration_s=duration_s)
        solved = frame[(frame["index"] >= 0) & frame["solver_status"].notna()]
        per_instant = solved.groupby("time_s")["solve_time_ms"].sum()
        linf = list(summary["linf_spacing_error_m"].values())
        rows[n] = {
            "control_step_ms_median": float(per_instant.median()),
            "control_step_ms_max": float(per_instant.max()),
            "linf_nonincreasing": bool(np.all(np.diff(linf) <= 1e-6)),
            "linf_max_m": float(max(linf)) if linf else 0.0,
        }
        if n == 25:
            rows[n]["linf_spacing_error_m"] = summary["linf_spacing_error_m"]
    results["long_platoons"] = rows
    # The same 25 trucks with a 1 mm floor on the eq. 18 bound (almost eq. 18 as printed).
    base = PlatoonParams()
    tight = replace(base, dmpc=replace(base.dmpc, string_bound_floor_m=1e-3))
    summary, _ = _run("eco", "ideal", tight, n_trucks=25, duration_s=duration_s)
    linf = list(summary["linf_spacing_error_m"].values())
    results["long_platoons_tight_string_bound"] = {
        "string_bound_floor_m": 1e-3,
        "linf_nonincreasing": bool(np.all(np.diff(linf) <= 1e-6)),
        "linf_spacing_error_m": summary["linf_spacing_error_m"],
    }


MEASURE_PEAK_RSS = """
import sys
from studies.cli import main
main(["run", "--quiet", "--out", sys.argv[1]])
# VmHWM: the peak resident set of this program (reset by exec, unlike ru_maxrss).
status = open("/proc/self/status").read().split("VmHWM:")[1].split()
print(int(status[0]))
"""


def knowledge(results: dict) -> None:
    """What a truck's knowledge costs: the Kalman filter's update and the predictors' forecasts
    (median of 2000 calls each, after 100 to warm up), and the eco run on the ideal road with
    noise through the filter against the same noise raw, and with the v2v predictor against the
    oracle (median of REPEATS runs of each, interleaved)."""
    from controllers.estimator import EstimatorParams, KalmanEstimator
    from controllers.predictors import AheadState, Predictor, PredictorParams
    from controllers.sensors import SensorNoiseParams

    def per_call_us(call) -> float:
        for _ in range(100):
            call()
        times = []
        for _ in range(2000):
            started = time.perf_counter()
            call()
            times.append(time.perf_counter() - started)
        return 1e6 * float(np.median(times))

    estimator = KalmanEstimator(EstimatorParams(kind="kalman"), 0.1, 0.5, 0.2)
    estimator.update(5.0, 20.0, 0.0, 20.0, "ahead")
    figures = {
        "kalman_update_us": per_call_us(lambda: estimator.update(5.1, 20, 0.1, 20.2, "ahead"))
    }
    horizon = PlatoonParams().preview_steps
    for name in ("constant-acceleration", "v2v", "ar"):
        predictor = Predictor(PredictorParams(name=name), 1.0)
        clock = iter(range(10**6))

        def forecast(predictor=predictor, clock=clock) -> None:
            t = float(next(clock))
            predictor.forecast(AheadState(t, 20.0 + 3.0 * math.sin(0.3 * t)), horizon)

        figures[f"forecast_{name}_us"] = per_call_us(forecast)
    noisy = SensorNoiseParams(gap_std_m=0.5, speed_std_mps=0.2)
    runs = {
        "eco_noise_kalman": PlatoonParams(noise=noisy, estimator=EstimatorParams(kind="kalman")),
        "eco_noise_raw": PlatoonParams(noise=noisy),
        "eco_v2v": PlatoonParams(predictor=PredictorParams(name="v2v")),
        "eco_oracle": PlatoonParams(),
    }
    walls: dict[str, list[float]] = {name: [] for name in runs}
    for _ in range(REPEATS):
        for name, params in runs.items():
            summary, _ = _run("eco", "ideal", params)
            walls[name].append(summary["loop_wall_time_s"])
    for name, values in walls.items():
        figures[f"{name}_loop_s"] = float(np.median(values))
    results["knowledge"] = figures


def memory(results: dict) -> None:
    """Peak RSS of the default `platoon run` (US06, SUMO, eco) in a child process."""
    with tempfile.TemporaryDirectory() as tmp:
        child = subprocess.run(
            [sys.executable, "-c", MEASURE_PEAK_RSS, tmp],
            check=True,
            capture_output=True,
            text=True,
        )
    peak_kb = int(child.stdout.strip().splitlines()[-1])
    results["memory"] = {"default_run_peak_rss_mb": peak_kb / 1024.0}


def _print_table(results: dict) -> None:
    def line(name: str, value: str) -> None:
        print(f"  {name:<58} {value}")

    print(f"machine: {results['machine']}")
    for strategy in LOOP_STRATEGIES:
        r = results.get(f"loop_{strategy}")
        if r:
            print(f"controller-only closed loop, US06, strategy {strategy}:")
            line(
                "leader solve median / p99 [ms]",
                f"{r['leader_solve_ms_median']:.3f} / {r['leader_solve_ms_p99']:.3f}",
            )
            line(
                "follower step (QP + Python) median / p99 [us]",
                f"{r['follower_step_us_median']:.0f} / {r['follower_step_us_p99']:.0f}",
            )
            line("fuel per truck [L]", ", ".join(f"{k} {v:.3f}" for k, v in r["fuel_l"].items()))
            line(
                "follower L-inf spacing error [m]",
                ", ".join(f"{k} {v:.3f}" for k, v in r["linf_spacing_error_m"].items()),
            )
            line("solver failures", str(r["solver_failures"]))
    r = results.get("knowledge")
    if r:
        print("what a truck knows (estimator, predictors), ideal road, eco on US06:")
        line("Kalman filter update, one truck and step [us]", f"{r['kalman_update_us']:.1f}")
        for name in ("constant-acceleration", "v2v", "ar"):
            line(f"forecast {name}, horizon 30 s [us]", f"{r[f'forecast_{name}_us']:.1f}")
        line(
            "loop with noise 0.5 m / 0.2 m/s: filtered / raw [s]",
            f"{r['eco_noise_kalman_loop_s']:.2f} / {r['eco_noise_raw_loop_s']:.2f}",
        )
        line(
            "loop with the v2v predictor / the oracle [s]",
            f"{r['eco_v2v_loop_s']:.2f} / {r['eco_oracle_loop_s']:.2f}",
        )
    r = results.get("follower_qp_solvers")
    if r:
        print(f"DMPC followers' QP, DAQP against OSQP, closed loop on US06, median of {REPEATS}:")
        for strategy, row in r.items():
            us = row["follower_step_us_median"]
            line(
                f"{strategy}: follower step daqp / osqp [us]",
                f"{us['daqp']:.0f} / {us['osqp']:.0f}",
            )
            line(
                f"{strategy}: largest fuel difference, L-inf difference [m]",
                f"{row['fuel_relative_difference_max']:.1e}, {row['linf_difference_max_m']:.1e}",
            )
    r = results.get("ipopt_reference")
    if r:
        print(f"Eco-NMPC {r['default_solver']} against IPOPT (tol 1e-10), closed loop on US06:")
        for solver in ("default", "ipopt"):
            line(
                f"{solver}: leader fuel [L], solve median / p99 [ms]",
                f"{r[solver]['leader_fuel_l']:.4f}, {r[solver]['leader_solve_ms_median']:.3f} / "
                f"{r[solver]['leader_solve_ms_p99']:.3f}",
            )
        line(
            "leader fuel ratio default / IPOPT", f"{r['leader_fuel_ratio_default_over_ipopt']:.5f}"
        )
        line(
            "platoon fuel ratio default / IPOPT", f"{r['total_fuel_ratio_default_over_ipopt']:.5f}"
        )
    r = results.get("sumo_overhead")
    if r:
        print(
            f"whole default run in SUMO (US06, background traffic, step 0.1 s), "
            f"median of {r.get('pairs', REPEATS)}:"
        )
        line("wall time sumo / eco [s]", f"{r['wall_s']['sumo']:.2f} / {r['wall_s']['eco']:.2f}")
        line("ratio eco / sumo", f"{r['ratio_eco_over_sumo']:.2f}")
        if "ratio_eco_rti_over_sumo" in r:
            line(f"ratio eco ({RTI}) / sumo", f"{r['ratio_eco_rti_over_sumo']:.2f}")
        if "pair_ratios" in r:
            line("ratio of each pair", " ".join(f"{x:.2f}" for x in r["pair_ratios"]))
        steps = r.get("controller_steps_median")
        if steps:
            print(
                "  controller steps, medians, in the eco runs / on the ideal road after each pair:"
            )
            line(
                "  leader [ms]",
                f"{steps['sumo']['leader_ms']:.3f} / {steps['ideal']['leader_ms']:.3f}",
            )
            line(
                "  follower [us]",
                f"{steps['sumo']['follower_us']:.0f} / {steps['ideal']['follower_us']:.0f}",
            )
        print("  where the time goes in the eco run (cProfile, cumulative seconds):")
        for part, seconds in r["profile_s"].items():
            line(f"  {part}", f"{seconds:.2f}")
        accounting = r.get("accounting_s")
        if accounting:
            print("  where the time goes, one run each, no profiler: sumo / eco [s]")
            for part in accounting["eco"]:
                line(
                    f"  {part}",
                    f"{accounting['sumo'].get(part, 0.0):.2f} / {accounting['eco'][part]:.2f}",
                )
        cold = r.get("sumo_step_after_unrelated_work")
        if cold:
            print(
                f"  SUMO's step in all, with {cold['work_per_step_us']:.0f} us of unrelated work "
                "before every step of the sumo strategy [s]:"
            )
            for label, seconds in cold["sumo_step_s"].items():
                line(f"  {label}", f"{seconds:.2f}")
        writer = r.get("csv_writer_s")
        if writer:
            print(
                f"  writing the eco run's trajectories ({writer['rows']} rows), "
                f"best of {REPEATS} [s]:"
            )
            for label, seconds in writer.items():
                if label != "rows":
                    line(f"  {label}", f"{seconds:.3f}")
    r = results.get("motorway_overhead")
    if r:
        print(f"shipped motorway in traffic (US06, step 0.1 s), median of {REPEATS}:")
        line("wall time sumo / eco [s]", f"{r['wall_s']['sumo']:.2f} / {r['wall_s']['eco']:.2f}")
        line("ratio eco / sumo", f"{r['ratio_eco_over_sumo']:.2f}")
    r = results.get("grade_preview")
    if r:
        print(f"Eco-NMPC leader on the hilly scenario (HWFET, 343 kW), median of {REPEATS}:")
        for label in ("preview", "no_preview"):
            row = r[label]
            line(
                f"{label}: solve median / p99 [ms], platoon fuel [L]",
                f"{row['leader_solve_ms_median']:.3f} / {row['leader_solve_ms_p99']:.3f}, "
                f"{row['fuel_l_total']:.2f}",
            )
    r = results.get("long_platoons")
    if r:
        print("long platoons (eco, ideal road):")
        for n, row in r.items():
            line(
                f"N = {n}: control step median / max [ms], L-inf non-increasing",
                f"{row['control_step_ms_median']:.1f} / {row['control_step_ms_max']:.1f}, "
                f"{row['linf_nonincreasing']}",
            )
        if 25 in r:
            values = list(r[25]["linf_spacing_error_m"].values())
            line("N = 25: L-inf per follower [m]", " ".join(f"{v:.3f}" for v in values))
        tight = results.get("long_platoons_tight_string_bound")
        if tight:
            values = list(tight["linf_spacing_error_m"].values())
            line(
                "N = 25, 1 mm eq. 18 floor: L-inf non-increasing, per follower [m]",
                f"{tight['linf_nonincreasing']}: " + " ".join(f"{v:.3f}" for v in values),
            )
    r = results.get("memory")
    if r:
        line("default run peak RSS [MB]", f"{r['default_run_peak_rss_mb']:.0f}")
    print_sweep(results)
    print_fleet(results)


SECTIONS = (
    "loop",
    "ipopt",
    "sumo",
    "motorway",
    "grade",
    "long",
    "knowledge",
    "memory",
    "sweep",
    "fleet",
    "solvers",
)
DEFAULT_SECTIONS = tuple(section for section in SECTIONS if section not in ("solvers", "fleet"))
"""``solvers`` (the leader-solver comparison) and ``fleet`` (10 to 200 trucks) run only when asked
for: they take long."""


def _git_commit() -> str:
    """The checkout's commit, with ``+dirty`` when its tracked files differ from it."""
    root = Path(__file__).resolve().parents[1]
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True, text=True
        ).stdout.strip()
        dirty = subprocess.run(["git", "diff", "--quiet", "HEAD"], cwd=root).returncode != 0
    except OSError:
        return "unknown"
    return f"{commit}+dirty" if dirty and commit else commit or "unknown"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--quick", action="store_true", help="long platoons up to N = 25 over 120 s only"
    )
    parser.add_argument("--only", nargs="+", choices=SECTIONS, default=list(DEFAULT_SECTIONS))
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    results: dict = {
        "machine": f"{platform.node()} {platform.processor() or platform.machine()}, "
        f"Python {platform.python_version()}",
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "commit": _git_commit(),
        # The machine may be shared: the load before the run says how far to trust its times.
        "load_average_before": [round(load, 2) for load in os.getloadavg()],
    }
    if "loop" in args.only:
        controller_loop(results)
        follower_qp_solvers(results)
    if "ipopt" in args.only:
        ipopt_reference(results)
    if "sumo" in args.only:
        sumo_overhead(results)
    if "motorway" in args.only:
        motorway_overhead(results)
    if "grade" in args.only:
        grade_preview(results)
    if "long" in args.only:
        sizes = (4, 10, 25) if args.quick else (4, 10, 25, 50, 100)
        long_platoons(results, sizes, 120.0 if args.quick else 600.0)
    if "knowledge" in args.only:
        knowledge(results)
    if "memory" in args.only:
        memory(results)
    if "sweep" in args.only:
        sweep_engine(results)
    if "fleet" in args.only:
        fleet_scale(results)
    if "solvers" in args.only:
        import leader_solvers  # benchmarks/ is on sys.path when this script runs

        comparison = leader_solvers.run()
        leader_solvers.RESULTS.write_text(json.dumps(jsonable(comparison), indent=2) + "\n")
        results["leader_solvers"] = {
            "fastest_qualified": comparison["fastest_qualified"],
            "file": leader_solvers.RESULTS.name,
        }
        leader_solvers.print_table(comparison)
    results["load_average_after"] = [round(load, 2) for load in os.getloadavg()]
    _print_table(results)
    # Sections not run this time keep their figures; "sections_run" dates each one.
    previous = json.loads(args.out.read_text()) if args.out.exists() else {}
    dated = {**previous.get("sections_run", {}), **dict.fromkeys(args.only, results["date"])}
    merged = {**previous, **results, "sections_run": dated}
    args.out.write_text(json.dumps(jsonable(merged), indent=2) + "\n")
    print(f"wrote {args.out}")
    if args.out == RESULTS:  # the published figures: docs/performance.md's table follows them
        write_table(json.loads(args.out.read_text()))
        print(f"wrote {PERFORMANCE_DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
