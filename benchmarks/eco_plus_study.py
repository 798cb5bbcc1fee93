"""Eco-plus: what each design choice buys, and eco-plus against eco and DMPC on each scenario.

    .venv/bin/python benchmarks/eco_plus_study.py choices [--jobs 2]
    .venv/bin/python benchmarks/eco_plus_study.py scenarios [--only NAME ...] [--jobs 2]
    .venv/bin/python benchmarks/eco_plus_study.py scenario NAME -- [platoon run options]

``choices`` runs US06 on the ideal road (controllers only; fuel, L-infinity norms and failures
are deterministic, timings are not) for eco-plus with its additions switched on one at a time,
and writes ``benchmarks/eco_plus_choices.json``: the numbers of docs/choices.md. ``scenarios``
runs dmpc, eco and eco-plus through ``platoon run`` on every shipped scenario
(``sumo_scenarios.catalog``; each run in its own process) and checks eco-plus's goals there:
at most eco's fuel, the followers' L-infinity spacing errors non-increasing along the platoon,
no collision. ``scenario NAME -- OPTIONS`` does the same for any ``platoon run`` options
(another cycle, a network of one's own). Nothing is asserted; the exit code is 1 when a goal
is missed.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd

from controllers.params import EcoPlusParams
from controllers.platoon import PlatoonParams
from outputs.names import SUMMARY, TRAJECTORIES
from outputs.writing import jsonable
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from sumo_scenarios import catalog

CHOICES_JSON = Path(__file__).with_name("eco_plus_choices.json")
STRATEGIES = ("dmpc", "eco", "eco-plus")

SCENARIOS: dict[str, list[str]] = {name: ["--scenario", name] for name in catalog.SCENARIOS}
"""Every shipped scenario (``platoon run --scenario NAME``), US06 on each: new ones join by
themselves. Short routes (merge) end before the cycle does."""

_OFF = {"tail_stages": 0, "follower_fuel": False}
_INDEFINITE = {"indefinite_qp": True, "solver": "sqpmethod"}
"""qpOASES on the exact, indefinite Hessian (eco-plus's solver before sqp-daqp)."""


@dataclass(frozen=True)
class Variant:
    label: str
    """What is switched on, relative to eq. 14."""
    plus: EcoPlusParams | None
    """The eco-plus design; None runs ``strategy`` itself."""
    strategy: str = "eco-plus"


VARIANTS = (
    Variant("DMPC platoon", None, "dmpc"),
    Variant("eco (eq. 14, N = 10)", None, "eco"),
    Variant("eco-plus, every addition off", EcoPlusParams(**_OFF)),
    Variant("+ followers' fuel", EcoPlusParams(**{**_OFF, "follower_fuel": True})),
    Variant(
        "+ terminal kinetic-energy credit 0.3",
        EcoPlusParams(**{**_OFF, "terminal_kinetic_weight": 0.3}),
    ),
    Variant(
        "+ terminal kinetic-energy credit 1.0",
        EcoPlusParams(**{**_OFF, "terminal_kinetic_weight": 1.0}),
    ),
    Variant("+ terminal gap charge 1.0", EcoPlusParams(**{**_OFF, "terminal_gap_weight": 1.0})),
    Variant("+ indefinite QP (sqpmethod)", EcoPlusParams(**_OFF, **_INDEFINITE)),
    Variant("N = 15 (uniform)", EcoPlusParams(**{**_OFF, "tail_stages": 5, "tail_stage_steps": 1})),
    Variant(
        "N = 20 (uniform)", EcoPlusParams(**{**_OFF, "tail_stages": 10, "tail_stage_steps": 1})
    ),
    Variant(
        "N = 20 (uniform), sqpmethod + indefinite QP",
        EcoPlusParams(tail_stages=10, tail_stage_steps=1, follower_fuel=False, **_INDEFINITE),
    ),
    Variant(
        "10 + 2 x 5 s tail (20 s, 12 stages)",
        EcoPlusParams(tail_stages=2, tail_stage_steps=5, follower_fuel=False),
    ),
    Variant(
        "10 + 5 x 4 s tail (30 s, 15 stages)",
        EcoPlusParams(tail_stages=5, tail_stage_steps=4, follower_fuel=False),
    ),
    Variant(
        "10 + 5 x 4 s tail (30 s, 15 stages), sqpmethod with eigen-clip",
        EcoPlusParams(tail_stages=5, tail_stage_steps=4, follower_fuel=False, solver="sqpmethod"),
    ),
    Variant(
        "10 + 5 x 4 s tail (30 s, 15 stages), sqpmethod + indefinite QP",
        EcoPlusParams(tail_stages=5, tail_stage_steps=4, follower_fuel=False, **_INDEFINITE),
    ),
    Variant(
        "10 + 10 x 2 s tail (30 s, 20 stages)",
        EcoPlusParams(tail_stages=10, tail_stage_steps=2, follower_fuel=False),
    ),
    Variant("10 + 4 x 5 s tail (30 s, 14 stages)", EcoPlusParams(follower_fuel=False)),
    Variant(
        "10 + 5 x 6 s tail (40 s, 15 stages)",
        EcoPlusParams(tail_stages=5, tail_stage_steps=6, follower_fuel=False),
    ),
    Variant(
        "10 + 5 x 4 s tail (30 s, 15 stages), followers' fuel",
        EcoPlusParams(tail_stages=5, tail_stage_steps=4),
    ),
    Variant("eco-plus (10 + 4 x 5 s, followers' fuel, sqp-daqp)", EcoPlusParams()),
    Variant("eco-plus on sqpmethod + indefinite QP", EcoPlusParams(**_INDEFINITE)),
    Variant("eco-plus, 10 + 2 x 5 s tail (20 s)", EcoPlusParams(tail_stages=2)),
    Variant("eco-plus, 10 + 3 x 5 s tail (25 s)", EcoPlusParams(tail_stages=3)),
    Variant("eco-plus, 10 + 5 x 5 s tail (35 s)", EcoPlusParams(tail_stages=5)),
    Variant(
        "eco-plus + terminal kinetic-energy credit 0.3", EcoPlusParams(terminal_kinetic_weight=0.3)
    ),
    Variant("eco-plus + terminal gap charge 1.0", EcoPlusParams(terminal_gap_weight=1.0)),
    Variant("eco-plus, HDV previewed 20 s only", EcoPlusParams(hdv_preview_steps=20)),
    Variant("eco-plus, HDV previewed 10 s only", EcoPlusParams(hdv_preview_steps=10)),
    Variant(
        "eco-plus at N = 10, HDV previewed 10 s (followers' fuel, KE credit 0.3)",
        EcoPlusParams(tail_stages=0, terminal_kinetic_weight=0.3),
    ),
)
"""Design choices, each measured on its own (docs/choices.md)."""


def _figures(summary: dict, frame: pd.DataFrame) -> dict:
    leader = frame[(frame["index"] == 0) & frame["solver_status"].notna()]["solve_time_ms"]
    fuel = summary["fuel_l"]
    return {
        "fuel_l": fuel,
        "linf_spacing_error_m": summary["linf_spacing_error_m"],
        "avg_gap_m": summary["avg_gap_m"],
        "collisions": summary["collisions"],
        "solver_failures": summary["solver_failures"],
        "truncated": summary["truncated"],
        "duration_s": summary["duration_s"],
        "leader_solve_ms_median": float(np.median(leader)),
        "leader_solve_ms_p99": float(np.percentile(leader, 99)),
    }


def _run_variant(variant: Variant) -> dict:
    params = PlatoonParams()
    if variant.plus is not None:
        params = replace(params, eco_plus=variant.plus)
    with tempfile.TemporaryDirectory() as tmp:
        outcome = run_scenario(
            ScenarioParams(strategy=variant.strategy), params, Path(tmp), "ideal", quiet=True
        )
        frame = pd.read_csv(Path(tmp) / TRAJECTORIES)
    return {"label": variant.label, **_figures(outcome.summary, frame)}


def _pool(jobs: int) -> ProcessPoolExecutor:
    # A fresh process per run: CasADi and libsumo state never carries over.
    return ProcessPoolExecutor(
        jobs, mp_context=multiprocessing.get_context("spawn"), max_tasks_per_child=1
    )


def _savings(rows: list[dict], dmpc: float, eco: float) -> None:
    for row in rows:
        total = row["fuel_l"]["total"]
        row["saving_vs_dmpc_pct"] = 100.0 * (1.0 - total / dmpc)
        row["saving_vs_eco_pct"] = 100.0 * (1.0 - total / eco)


def _table(rows: list[dict], first: str) -> str:
    head = (
        f"| {first} | fuel per truck [L] | total [L] | vs DMPC | vs eco | L-inf [m] | "
        "failures | collisions | leader solve median / p99 [ms] |"
    )
    lines = [head, "|" + "---|" * 9]
    for r in rows:
        trucks = ", ".join(f"{v:.2f}" for k, v in r["fuel_l"].items() if k != "total")
        linf = ", ".join(f"{v:.2f}" for v in r["linf_spacing_error_m"].values())
        lines.append(
            f"| {r['label']} | {trucks} | {r['fuel_l']['total']:.2f} | "
            f"{r['saving_vs_dmpc_pct']:+.1f} % | {r['saving_vs_eco_pct']:+.2f} % | {linf} | "
            f"{r['solver_failures']} | {r['collisions']} | "
            f"{r['leader_solve_ms_median']:.2f} / {r['leader_solve_ms_p99']:.1f} |"
        )
    return "\n".join(lines)


def cmd_choices(args: argparse.Namespace) -> int:
    with _pool(args.jobs) as pool:
        rows = list(pool.map(_run_variant, VARIANTS))
    _savings(rows, rows[0]["fuel_l"]["total"], rows[1]["fuel_l"]["total"])
    print("US06, ideal road, 600 s (timings are wall time on a shared machine: indicative)")
    print(_table(rows, "design"))
    args.out.write_text(json.dumps(jsonable(rows), indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


def _platoon_run(job: tuple[str, list[str], Path]) -> Path:
    strategy, options, out = job
    command = [sys.executable, "-m", "studies", "run", "--strategy", strategy]
    subprocess.run([*command, "--out", str(out), "--quiet", *options], check=True)
    return out


def goals(rows: dict[str, dict]) -> dict[str, bool]:
    """Eco-plus's goals on one scenario, from its dmpc, eco and eco-plus rows."""
    plus, eco = rows["eco-plus"], rows["eco"]
    linf = list(plus["linf_spacing_error_m"].values())
    return {
        "no_more_fuel_than_eco": plus["fuel_l"]["total"] <= eco["fuel_l"]["total"],
        "linf_nonincreasing": bool(np.all(np.diff(linf) <= 1e-6)),
        "no_collisions": all(r["collisions"] == 0 for r in rows.values()),
    }


def _scenarios(names: dict[str, list[str]], out: Path, jobs: int) -> int:
    jobs_list = [
        (strategy, options, out / name / strategy)
        for name, options in names.items()
        for strategy in STRATEGIES
    ]
    with ThreadPoolExecutor(jobs) as pool:  # each job is a `platoon run` process
        list(pool.map(_platoon_run, jobs_list))
    report, missed = {}, False
    for name in names:
        rows = {}
        for strategy in STRATEGIES:
            folder = out / name / strategy
            summary = json.loads((folder / SUMMARY).read_text())
            frame = pd.read_csv(folder / TRAJECTORIES)
            rows[strategy] = {"label": strategy, **_figures(summary, frame)}
        _savings(
            list(rows.values()), rows["dmpc"]["fuel_l"]["total"], rows["eco"]["fuel_l"]["total"]
        )
        checks = goals(rows)
        missed |= not all(checks.values())
        duration = rows["eco-plus"]["duration_s"]
        print(f"\n{name} ({duration:.0f} s{', truncated' if rows['eco']['truncated'] else ''}):")
        print(_table(list(rows.values()), "strategy"))
        print("goals: " + ", ".join(f"{k} {'yes' if v else 'NO'}" for k, v in checks.items()))
        report[name] = {"runs": rows, "goals": checks}
    (out / "eco_plus_scenarios.json").write_text(json.dumps(jsonable(report), indent=2) + "\n")
    print(f"\nwrote {out / 'eco_plus_scenarios.json'}")
    return 1 if missed else 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    names = {n: SCENARIOS[n] for n in (args.only or SCENARIOS)}
    return _scenarios(names, args.out, args.jobs)


def cmd_scenario(args: argparse.Namespace) -> int:
    return _scenarios({args.name: args.options}, args.out, args.jobs)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    commands = parser.add_subparsers(dest="command", required=True)
    choices = commands.add_parser("choices", help="each design choice on US06, ideal road")
    choices.add_argument("--out", type=Path, default=CHOICES_JSON)
    scenarios = commands.add_parser("scenarios", help="dmpc, eco, eco-plus on each scenario")
    scenarios.add_argument("--only", nargs="+", choices=SCENARIOS)
    scenarios.add_argument("--out", type=Path, default=Path("runs/eco-plus"))
    one = commands.add_parser("scenario", help="dmpc, eco, eco-plus with platoon run options")
    one.add_argument("name", help="folder name under --out; platoon run options follow --")
    one.add_argument("--out", type=Path, default=Path("runs/eco-plus"))
    for sub in (choices, scenarios, one):
        sub.add_argument("--jobs", type=int, default=2, help="runs at once")
    argv = list(sys.argv[1:] if argv is None else argv)
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    args.options = argv[split + 1 :]
    handler = {"choices": cmd_choices, "scenarios": cmd_scenarios, "scenario": cmd_scenario}
    return handler[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
