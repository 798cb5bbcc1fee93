"""The Eco-NMPC leader's NLP solvers side by side, in closed loop on the same problems.

    .venv/bin/python benchmarks/leader_solvers.py [--repeats 3] [--solvers NAME ...] [--no-sumo]
        [--merge]

Two stages. First every solver of ``controllers.leader_solvers.SOLVERS`` drives the leader of the
default platoon over US06 on the ideal road (``run_scenario(ScenarioParams("eco"), ...,
"ideal")``, the paper's problem); the runs of the solvers are interleaved and repeated, and the
step times are the median over the repeats of each run's median (p99). Fuel, failures and
iterations come from the first run (the runs are deterministic). Then the solvers whose fuel is
within ``FUEL_TOLERANCE`` of IPOPT's and that never fail there, and IPOPT, drive every shipped
scenario with every shipped cycle (``platoon run --scenario S --cycle C``, SUMO) for every
strategy that uses the Eco-NMPC, once each, interleaved: failures (steps on the controller's
fallback), the solves a solver's own backup answered (``Command.solved_by``) and fuel
against IPOPT's on the same run. The fastest of the solvers that never fail anywhere and whose
followers' L-infinity spacing errors on the ideal road are within ``SPACING_TOLERANCE`` of
IPOPT's is the one ``EcoNmpcParams.solver`` should default to; the table says which. Last, the
default solver's step is split into its parts (CasADi evaluations, QP, the SQP's own Python, the
controller around it) on a replay of the recorded leader observations, which the other
qualified solvers replay too (interleaved).

Writes ``benchmarks/leader_solvers.json`` (``--merge``: adds the solvers run to the rows
already there, e.g. the slow ``sqpmethod-qrqp`` and ``sqpmethod-osqp`` run once on their own,
which take minutes a run); ``run_benchmarks.py --only solvers`` runs it too.
Nothing here is asserted: tests check correctness, this script measures.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from unittest import mock

import numpy as np

import controllers.platoon as platoon_module
from controllers import leader_sqp
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.interface import SOLVED_BY_COLD_RETRY, SOLVED_BY_IPOPT, STATUS_FALLBACK
from controllers.leader_solvers import SOLVERS, DaqpLeaderSolver
from controllers.params import EcoNmpcParams
from controllers.platoon import STRATEGIES, PlatoonParams
from outputs.writing import jsonable
from platoon_traci.options import RunOptions, controllers_of, scenario_of
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from sumo_scenarios import paths
from sumo_scenarios.catalog import SCENARIOS

RESULTS = Path(__file__).with_name("leader_solvers.json")
FUEL_TOLERANCE = 1e-3
"""A solver qualifies when its leader and platoon fuel are within 0.1 % of IPOPT's..."""
SPACING_TOLERANCE = 1e-2
"""... and every follower's L-infinity spacing error (Table V) within 1 % of IPOPT's: the
default must reproduce the paper's tables, not only its fuel."""
REFERENCE = "ipopt"
SLOW_STEP_MS = 20.0
"""Solvers whose first run has a median step above this are not repeated (minutes a run)."""
ECO_STRATEGIES = tuple(name for name in STRATEGIES if name.startswith("eco"))
"""The strategies whose leader is the Eco-NMPC (``eco``, and ``eco-plus`` where it exists)."""
BACKUPS = (SOLVED_BY_COLD_RETRY, SOLVED_BY_IPOPT)
"""``Command.solved_by`` of a solve that a solver's own backup answered."""


class _Recorded:
    """Patches the platoon's EcoNmpcLeader so that every step's command and stats are kept."""

    def __init__(self) -> None:
        self.steps: list[dict] = []
        self.observations: list = []
        steps, observations = self.steps, self.observations

        class RecordingLeader(EcoNmpcLeader):
            def step(self, observation):
                command = super().step(observation)
                stats = self._solver.stats()
                observations.append(observation)
                steps.append(
                    {
                        "step_ms": 1e3 * command.solve_time_s,
                        "iterations": command.iterations,
                        "status": command.status,
                        "return_status": str(stats.get("return_status", "")),
                        "solved_by": command.solved_by,
                    }
                )
                return command

        self._patch = mock.patch.object(platoon_module, "EcoNmpcLeader", RecordingLeader)

    def __enter__(self) -> _Recorded:
        self._patch.start()
        return self

    def __exit__(self, *exc) -> None:
        self._patch.stop()


def with_solver(params: PlatoonParams, solver: str) -> PlatoonParams:
    """Both Eco-NMPC leaders (eco's and eco-plus's) on ``solver``."""
    return replace(
        params,
        eco=replace(params.eco, solver=solver),
        eco_plus=replace(params.eco_plus, solver=solver),
    )


def closed_loop(scenario: ScenarioParams, params: PlatoonParams, world: str) -> dict:
    """One run with the Eco-NMPC leader's steps recorded."""
    with tempfile.TemporaryDirectory() as tmp, _Recorded() as recorded:
        started = time.perf_counter()
        summary = run_scenario(scenario, params, Path(tmp), world, quiet=True).summary
        wall_s = time.perf_counter() - started
    steps = recorded.steps
    step_ms = np.array([s["step_ms"] for s in steps])
    iterations = np.array([s["iterations"] for s in steps])
    return {
        "leader_fuel_l": summary["fuel_l"]["truck0"],
        "total_fuel_l": summary["fuel_l"]["total"],
        "linf_spacing_error_m": summary["linf_spacing_error_m"],
        "steps": len(steps),
        "failures": int(sum(s["status"] == STATUS_FALLBACK for s in steps)),
        "backup_solves": int(sum(s["solved_by"] in BACKUPS for s in steps)),
        "loop_solver_failures": summary["solver_failures"],
        "step_ms_median": float(np.median(step_ms)),
        "step_ms_p99": float(np.percentile(step_ms, 99)),
        "iterations_mean": float(iterations.mean()),
        "iterations_max": int(iterations.max()),
        "run_wall_s": wall_s,
        "observations": recorded.observations,
    }


def ideal_road(solver: str) -> dict:
    """The paper's problem: the default eco run (US06) on the ideal road."""
    return closed_loop(
        ScenarioParams(strategy="eco"), with_solver(PlatoonParams(), solver), "ideal"
    )


def shipped_run(solver: str, strategy: str, scenario: str, cycle: str) -> dict:
    """``platoon run --strategy strategy --scenario scenario --cycle cycle`` (SUMO), as the CLI
    builds it (any option the CLI adds is picked up with its default)."""
    options = RunOptions(scenario=scenario, cycle=cycle)
    params = with_solver(controllers_of(options), solver)
    return closed_loop(scenario_of(options, strategy), params, "sumo")


def matrix_keys() -> list[tuple[str, str, str]]:
    """(strategy, scenario, cycle) of every shipped combination."""
    return [(st, sc, cy) for st in ECO_STRATEGIES for sc in SCENARIOS for cy in paths.CYCLES]


def _key(strategy: str, scenario: str, cycle: str) -> str:
    return f"{strategy}/{scenario}/{cycle}"


def compare(
    solvers: list[str], repeats: int, sumo: bool, progress=print
) -> tuple[dict, list | None]:
    """The comparison table: one entry per solver, plus the choice of the default."""
    runs: dict[str, list[dict]] = {name: [] for name in solvers}
    observations = None
    for repeat in range(repeats):
        for name in solvers:  # interleaved, so that machine noise hits every solver alike
            if repeat > 0 and runs[name][0]["step_ms_median"] > SLOW_STEP_MS:
                continue
            run = ideal_road(name)
            if name == EcoNmpcParams().solver and observations is None:
                observations = run["observations"]
            del run["observations"]
            runs[name].append(run)
            progress(
                f"  {name:<16} run {repeat + 1}: step median {run['step_ms_median']:.3f} ms, "
                f"fuel {run['leader_fuel_l']:.5f} L, {run['failures']} failures"
            )
    table: dict[str, dict] = {}
    for name, results in runs.items():
        first = results[0]
        table[name] = {
            **{k: v for k, v in first.items() if k not in ("step_ms_median", "step_ms_p99")},
            "description": SOLVERS[name].description,
            "runs": len(results),
            "step_ms_median": float(np.median([r["step_ms_median"] for r in results])),
            "step_ms_p99": float(np.median([r["step_ms_p99"] for r in results])),
        }
    reference = table.get(REFERENCE)
    candidates = []
    for name, row in table.items():
        if reference is None:
            break
        row["leader_fuel_ratio"] = row["leader_fuel_l"] / reference["leader_fuel_l"]
        row["total_fuel_ratio"] = row["total_fuel_l"] / reference["total_fuel_l"]
        row["fuel_within_tolerance"] = bool(
            abs(row["leader_fuel_ratio"] - 1) <= FUEL_TOLERANCE
            and abs(row["total_fuel_ratio"] - 1) <= FUEL_TOLERANCE
        )
        row["spacing_deviation"] = spacing_deviation(row, reference)
        row["spacing_within_tolerance"] = bool(row["spacing_deviation"] <= SPACING_TOLERANCE)
        row["qualifies"] = bool(
            row["fuel_within_tolerance"]
            and row["spacing_within_tolerance"]
            and row["failures"] == 0
        )
        if row["fuel_within_tolerance"] and row["failures"] == 0:
            candidates.append(name)  # the shipped runs show its failures, whatever its spacing
    if sumo and reference is not None:
        shipped_matrix({**{n: table[n] for n in candidates}, REFERENCE: reference}, progress)
    return {"solvers": table, "fastest_qualified": fastest_qualified(table)}, observations


def spacing_deviation(row: dict, reference: dict) -> float:
    """Largest relative deviation of a follower's L-infinity spacing error from IPOPT's [-]."""
    ours, theirs = row["linf_spacing_error_m"], reference["linf_spacing_error_m"]
    return max(abs(ours[truck] / theirs[truck] - 1.0) for truck in theirs)


def shipped_matrix(rows: dict[str, dict], progress=print) -> None:
    """Every shipped strategy x scenario x cycle once for each solver of ``rows`` (which holds
    IPOPT), interleaved; fills each row's ``matrix`` and updates ``qualifies``."""
    for name in rows:
        rows[name]["matrix"] = {}
    for strategy, scenario, cycle in matrix_keys():
        key = _key(strategy, scenario, cycle)
        for name, row in rows.items():
            run = shipped_run(name, strategy, scenario, cycle)
            del run["observations"]
            row["matrix"][key] = run
            progress(
                f"  {name:<16} {key:<24} {run['failures']} failures, "
                f"{run['backup_solves']} backup solves, step median "
                f"{run['step_ms_median']:.3f} ms"
            )
        reference = rows[REFERENCE]["matrix"][key]
        for row in rows.values():
            run = row["matrix"][key]
            run["leader_fuel_ratio"] = run["leader_fuel_l"] / reference["leader_fuel_l"]
            run["total_fuel_ratio"] = run["total_fuel_l"] / reference["total_fuel_l"]
    for row in rows.values():
        matrix = row["matrix"].values()
        row["matrix_failures"] = int(sum(r["failures"] for r in matrix))
        row["matrix_backup_solves"] = int(sum(r["backup_solves"] for r in matrix))
        row["qualifies"] = bool(row["qualifies"] and row["matrix_failures"] == 0)


def fastest_qualified(table: dict) -> str | None:
    """The fastest solver within the fuel and spacing tolerances of IPOPT that never failed."""
    qualified = [n for n, r in table.items() if r.get("qualifies") and n != REFERENCE]
    return min(qualified, key=lambda n: table[n]["step_ms_median"]) if qualified else None


class _TimedSolver:
    """A leader solver whose calls are timed from outside."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.last_call_s = 0.0

    def __call__(self, **arguments) -> dict:
        started = time.perf_counter()
        out = self.inner(**arguments)
        self.last_call_s = time.perf_counter() - started
        return out

    def __getattr__(self, name):  # bounds, stats, reset
        return getattr(self.inner, name)


class _SqpTimers:
    """Times the DAQP SQP's compiled-function evaluations and its QPs (update and solve) from
    outside, patched in for the replay only: the controller's own step carries no timers. The
    wrappers add a fraction of a microsecond to each of the parts they time."""

    def __init__(self) -> None:
        self.evaluations_s = self.qp_s = 0.0
        timers, evaluate, solve_qp = self, leader_sqp._Bound.__call__, leader_sqp.DaqpSqp._solve_qp

        def timed_evaluate(bound) -> None:
            started = time.perf_counter()
            evaluate(bound)
            timers.evaluations_s += time.perf_counter() - started

        def timed_qp(sqp):
            started = time.perf_counter()
            try:
                return solve_qp(sqp)
            finally:
                timers.qp_s += time.perf_counter() - started

        self._patches = [
            mock.patch.object(leader_sqp._Bound, "__call__", timed_evaluate),
            mock.patch.object(leader_sqp.DaqpSqp, "_solve_qp", timed_qp),
        ]

    def __enter__(self) -> _SqpTimers:
        for patch in self._patches:
            patch.start()
        return self

    def __exit__(self, *exc) -> None:
        for patch in self._patches:
            patch.stop()


def step_breakdown(observations: list, solver: str, repeats: int) -> dict:
    """Where a solver's step goes, replaying the leader's recorded observations [us].

    Medians over the steps (then over the repeats) of: the whole step, the solver call, the
    compiled evaluations and the QP inside it (``sqp-daqp`` and ``sqp-daqp-rti``, timed by
    ``_SqpTimers``; NaN for the others); the SQP's own Python is the call less those two, the
    controller's share the step less the call.
    """
    leader = EcoNmpcLeader(solver=solver)
    timed = _TimedSolver(leader._solver)
    leader._solver = timed
    ours = isinstance(timed.inner, DaqpLeaderSolver)
    parts: dict[str, list[float]] = {}
    timers = _SqpTimers()
    with timers:  # patched in for the whole replay
        for _ in range(repeats):
            leader.reset()
            rows = []
            for observation in observations:
                timers.evaluations_s = timers.qp_s = 0.0
                command = leader.step(observation)
                evaluations = timers.evaluations_s if ours else np.nan
                qp = timers.qp_s if ours else np.nan
                call = timed.last_call_s
                rows.append(
                    (
                        command.solve_time_s,
                        call,
                        evaluations,
                        qp,
                        call - evaluations - qp,
                        command.solve_time_s - call,
                    )
                )
            medians = 1e6 * np.median(np.array(rows), axis=0)
            for key, value in zip(
                (
                    "step_us",
                    "solver_call_us",
                    "evaluations_us",
                    "qp_us",
                    "sqp_python_us",
                    "controller_us",
                ),
                medians,
                strict=True,
            ):
                parts.setdefault(key, []).append(float(value))
    return {"solver": solver, **{k: float(np.median(v)) for k, v in parts.items()}}


def print_table(results: dict) -> None:
    print(f"machine: {results['machine']}")
    print(
        "Eco-NMPC leader solvers, closed loop on US06 (ideal road), "
        f"{results['repeats']} interleaved runs:"
    )
    header = (
        f"  {'solver':<16} {'step med':>9} {'p99':>8} {'iter':>5} {'fail':>4} "
        f"{'leader/IPOPT':>12} {'platoon/IPOPT':>13} {'L-inf dev':>9} {'shipped fail':>12}"
    )
    print(header)
    for name, row in results["solvers"].items():
        shipped = row.get("matrix_failures", "-")
        print(
            f"  {name:<16} {row['step_ms_median']:>7.3f}ms {row['step_ms_p99']:>6.2f}ms "
            f"{row['iterations_mean']:>5.2f} {row['failures']:>4} "
            f"{row.get('leader_fuel_ratio', float('nan')):>12.6f} "
            f"{row.get('total_fuel_ratio', float('nan')):>13.6f} "
            f"{row.get('spacing_deviation', float('nan')):>9.2%} "
            f"{shipped:>12}"
        )
    matrix = {n: r["matrix"] for n, r in results["solvers"].items() if "matrix" in r}
    if matrix:
        print(
            "shipped scenarios x cycles (SUMO), one run each: failures / backup solves, "
            "leader fuel vs IPOPT, step median / p99 [ms]:"
        )
        for name, runs in matrix.items():
            for key, run in runs.items():
                print(
                    f"  {name:<16} {key:<24} {run['failures']:>4} / {run['backup_solves']:<4} "
                    f"{run.get('leader_fuel_ratio', float('nan')):>10.6f} "
                    f"{run['step_ms_median']:>7.3f} / {run['step_ms_p99']:.2f}"
                )
    print(
        f"  fastest within {FUEL_TOLERANCE:.1%} of IPOPT's fuel and {SPACING_TOLERANCE:.0%} of "
        "its spacing errors, no failures: "
        f"{results['fastest_qualified']}"
    )
    for name, replay in results.get("replays", {}).items():
        print(f"replay of the recorded observations, {name}: step {replay['step_us']:.0f} us")
    b = results.get("breakdown")
    if b:
        print(f"where the step of {b['solver']} goes (replay, medians over steps) [us]:")
        for key, label in (
            ("step_us", "whole controller step"),
            ("solver_call_us", "solver call"),
            ("evaluations_us", "  CasADi evaluations"),
            ("qp_us", "  DAQP update + solve"),
            ("sqp_python_us", "  SQP Python (QP data, line search)"),
            ("controller_us", "controller around the solver"),
        ):
            print(f"  {label:<36} {b[key]:8.1f}")


def run(
    solvers: list[str] | None = None, repeats: int = 3, sumo: bool = True, progress=print
) -> dict:
    """The whole comparison; returns what it writes to ``leader_solvers.json``."""
    names = list(solvers or SOLVERS)
    if REFERENCE not in names:
        names.append(REFERENCE)
    results: dict = {
        "machine": f"{platform.node()} {platform.processor() or platform.machine()}, "
        f"Python {platform.python_version()}",
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "repeats": repeats,
        "fuel_tolerance": FUEL_TOLERANCE,
        "shipped": [_key(*k) for k in matrix_keys()] if sumo else [],
    }
    table, observations = compare(names, repeats, sumo, progress)
    results.update(table)
    default = EcoNmpcParams().solver
    results["default_solver"] = default
    if observations is not None:
        # The default and every other qualified solver on the same replay, interleaved.
        qualified = [n for n, r in results["solvers"].items() if r.get("qualifies")]
        names = [default] + [n for n in qualified if n not in (default, REFERENCE)]
        replays: dict[str, list[dict]] = {name: [] for name in names}
        for _ in range(repeats):
            for name in names:
                replays[name].append(step_breakdown(observations, name, 1))
        results["replays"] = {
            name: {
                "solver": name,
                **{k: float(np.median([r[k] for r in rows])) for k in rows[0] if k != "solver"},
            }
            for name, rows in replays.items()
        }
        results["breakdown"] = results["replays"][default]
    return results


def merged(previous: dict, results: dict) -> dict:
    """``results``' solver rows added to ``previous``'s (the IPOPT reference kept)."""
    rows = {**previous["solvers"], **jsonable(results["solvers"])}
    for name, row in rows.items():  # a row run without SUMO keeps the earlier shipped runs
        earlier = previous["solvers"].get(name, {})
        if "matrix" not in row and "matrix" in earlier:
            for key in ("matrix", "matrix_failures", "matrix_backup_solves"):
                row[key] = earlier[key]
            row["qualifies"] = bool(
                row.get("fuel_within_tolerance")
                and row.get("spacing_within_tolerance")
                and row["failures"] == 0
                and earlier["matrix_failures"] == 0
            )
    if REFERENCE in previous["solvers"]:  # keep one IPOPT reference for every ratio
        rows[REFERENCE] = previous["solvers"][REFERENCE]
        ref = rows[REFERENCE]
        for name in results["solvers"]:
            row = rows[name]
            row["leader_fuel_ratio"] = row["leader_fuel_l"] / ref["leader_fuel_l"]
            row["total_fuel_ratio"] = row["total_fuel_l"] / ref["total_fuel_l"]
    previous["solvers"] = rows
    previous["fastest_qualified"] = fastest_qualified(rows)
    previous.setdefault("merged_runs", []).append(
        {
            "date": results["date"],
            "solvers": list(results["solvers"]),
            "repeats": results["repeats"],
        }
    )
    return previous


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--solvers", nargs="+", choices=list(SOLVERS), default=None)
    parser.add_argument("--repeats", type=int, default=3, help="interleaved runs per solver")
    parser.add_argument(
        "--no-sumo", action="store_true", help="skip the shipped scenarios (SUMO runs)"
    )
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument(
        "--merge", action="store_true", help="add these solvers' rows to the existing --out file"
    )
    parser.add_argument(
        "--merge-from",
        type=Path,
        default=None,
        help="with --merge: take the rows from this file (an earlier run) instead of running",
    )
    args = parser.parse_args(argv)
    if args.merge_from is not None:
        results = json.loads(args.merge_from.read_text())
        results["solvers"] = {k: v for k, v in results["solvers"].items() if k != REFERENCE}
    else:
        results = run(args.solvers, args.repeats, not args.no_sumo)
    if args.merge and args.out.exists():
        results = merged(json.loads(args.out.read_text()), results)
    print_table(results)
    args.out.write_text(json.dumps(jsonable(results), indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
