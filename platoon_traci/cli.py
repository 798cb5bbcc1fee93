"""`platoon run` (one scenario) and `platoon sweep` (many, on Dask): the simulation commands.

The `platoon` entry point (``studies.cli``) adds the studies and the reports; this module, like
the whole simulation layer, does not depend on the report layer. ``run_parser`` is the very
parser of `platoon run`: the sweep engine builds and checks every case with it, so a new `run`
option works in sweeps without a change there.
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from controllers.params import DmpcParams, VehicleParams
from controllers.platoon import STRATEGIES, PlatoonParams
from outputs.names import SUMMARY, TRAJECTORIES
from platoon_traci.cycle import InputError
from platoon_traci.overrides import apply_assignments, parse_assignment
from platoon_traci.run import WORLDS, run_scenario
from platoon_traci.scenario import SUMO_STRATEGY, ScenarioParams

RUN_STRATEGIES = (*STRATEGIES, SUMO_STRATEGY)


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error on one line, or raises it as ``InputError`` when
    ``raise_errors`` is set (the sweep checks its cases with the `run` parser)."""

    raise_errors = False
    commands: argparse._SubParsersAction | None = None
    """The subcommands, on the top-level parser: `studies.cli` adds its own."""

    def error(self, message: str) -> None:  # type: ignore[override]
        if self.raise_errors:
            raise InputError(message)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def add_scenario_arguments(parser: argparse.ArgumentParser, *, with_gap: bool = True) -> None:
    """Options shared by `run`, `compare`, `sweep-gap`, `sensitivity` and `reproduce`
    (`sweep-gap` sets d_s itself: ``with_gap=False``)."""
    defaults = ScenarioParams()
    parser.add_argument(
        "--cycle",
        default=defaults.cycle_path,
        help="drive cycle CSV with columns time_s, speed_mps ('#' comments)",
    )
    parser.add_argument(
        "--duration", type=float, default=None, help="simulated time [s] (default: the whole cycle)"
    )
    if with_gap:
        parser.add_argument(
            "--gap",
            type=float,
            default=DmpcParams().desired_gap_m,
            help="desired gap d_s between trucks [m]",
        )
    parser.add_argument(
        "--trucks",
        type=_positive_int,
        default=defaults.n_trucks,
        help="number of trucks (leader + followers)",
    )
    parser.add_argument(
        "--net",
        default=None,
        help="SUMO network (default: the 16 km three-lane highway); needs --route-edges",
    )
    parser.add_argument(
        "--route-edges",
        default=None,
        help='space-separated edges of the platoon route, e.g. "e0 e1 e2"',
    )
    parser.add_argument(
        "--traffic",
        action="append",
        default=None,
        metavar="ROUTEFILE",
        help="background demand (repeatable; default: the highway's own "
        "traffic with the default network, none with --net)",
    )
    parser.add_argument("--no-traffic", action="store_true", help="no background traffic")
    parser.add_argument(
        "--lane", type=int, default=defaults.platoon_lane, help="platoon lane index"
    )
    parser.add_argument("--seed", type=int, default=defaults.seed, help="SUMO random seed")
    parser.add_argument(
        "--step-length",
        type=float,
        default=defaults.step_length_s,
        help="SUMO step [s] (the control period stays Ts = 1 s)",
    )
    parser.add_argument(
        "--tau",
        type=float,
        default=VehicleParams().tau_s,
        help="actuation lag tau [s] (not given in the paper)",
    )
    parser.add_argument(
        "--leader-gap",
        type=float,
        default=defaults.leader_initial_gap_m,
        help="leader's initial gap to the HDV [m] (not given in the paper)",
    )
    parser.add_argument(
        "--no-hdv-preview",
        action="store_true",
        help="the DMPC baseline's leader assumes the HDV holds its speed instead of using the "
        "speed preview (the paper does not say which)",
    )
    parser.add_argument(
        "--world",
        choices=WORLDS,
        default="sumo",
        help="'sumo', or 'ideal': a single-lane road without SUMO",
    )
    parser.add_argument(
        "--param",
        action="append",
        type=_assignment,
        default=None,
        metavar="SECTION.FIELD=VALUE",
        help="set any controller parameter (repeatable), e.g. fuel.rolling_lambda0=1.0 or "
        "eco.limits.u_max_mps2=3.5; sections: vehicle, fuel, eco, dmpc, idm "
        "(controllers/params.py); applied after --tau and --gap",
    )
    parser.add_argument("--gui", action="store_true", help="run sumo-gui (needs a display)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _assignment(text: str) -> tuple[str, Any]:
    try:
        return parse_assignment(text)
    except InputError as exc:  # argparse reports ArgumentTypeError's message as it is
        raise argparse.ArgumentTypeError(str(exc)) from None


def scenario_from_args(args: argparse.Namespace, strategy: str) -> ScenarioParams:
    defaults = ScenarioParams()
    if args.net is not None and args.route_edges is None:
        raise InputError("--net needs --route-edges (the edges of the platoon's route)")
    edges = (
        tuple(args.route_edges.split()) if args.route_edges is not None else defaults.route_edges
    )
    if args.no_traffic:
        traffic: tuple[str, ...] = ()
    elif args.traffic is not None:
        traffic = tuple(args.traffic)
    else:
        traffic = defaults.traffic_paths if args.net is None else ()
    return _checked(
        ScenarioParams,
        strategy=strategy,
        n_trucks=args.trucks,
        cycle_path=args.cycle,
        duration_s=args.duration,
        step_length_s=args.step_length,
        seed=args.seed,
        leader_initial_gap_m=args.leader_gap,
        network_path=args.net or defaults.network_path,
        route_edges=edges,
        traffic_paths=traffic,
        platoon_lane=args.lane,
        gui=args.gui,
    )


def controllers_from_args(args: argparse.Namespace) -> PlatoonParams:
    gap = getattr(args, "gap", DmpcParams().desired_gap_m)
    if not gap >= 0:
        raise InputError(f"--gap must be >= 0 m, got {gap:g}")
    if not args.tau > 0:
        raise InputError(f"--tau must be > 0 s, got {args.tau:g}")
    base = PlatoonParams()
    params = _checked(
        replace,
        base,
        vehicle=replace(base.vehicle, tau_s=args.tau),
        dmpc=replace(
            base.dmpc, desired_gap_m=gap, use_hdv_preview=not getattr(args, "no_hdv_preview", False)
        ),
    )
    return apply_assignments(params, getattr(args, "param", None) or ())


def _checked(build, *args, **kwargs):
    """Parameter dataclasses raise ValueError on bad values: report them as input errors."""
    try:
        return build(*args, **kwargs)
    except ValueError as exc:
        raise InputError(str(exc)) from None


def _print_summary(summary: dict, out_dir: Path) -> None:
    fuel = summary["fuel_l"]
    per_truck = ", ".join(f"{k} {v:.2f}" for k, v in fuel.items() if k != "total")
    print(f"fuel [L]: {per_truck}; total {fuel['total']:.2f}")
    print(
        f"average gap {summary['avg_gap_m']:.2f} m; collisions {summary['collisions']}, "
        f"teleports {summary['teleports']}, solver failures {summary['solver_failures']}; "
        f"{summary['duration_s']:.1f} s simulated in {summary['wall_time_s']:.1f} s"
    )
    print(f"wrote {out_dir / TRAJECTORIES} and {out_dir / SUMMARY}")


def cmd_run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args, args.strategy)
    outcome = run_scenario(
        scenario, controllers_from_args(args), Path(args.out), args.world, quiet=args.quiet
    )
    if outcome.summary["truncated"]:
        print(
            f"warning: the route ended before the cycle; stopped at "
            f"{outcome.summary['duration_s']:.1f} s (truncated)",
            file=sys.stderr,
        )
    _print_summary(outcome.summary, outcome.out_dir)
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from platoon_traci.engine import Engine
    from platoon_traci.sweep_spec import load_spec

    spec = load_spec(Path(args.spec))
    out = Path(args.out)
    with Engine(args.workers, args.scheduler, quiet=args.quiet) as engine:
        outcome = engine.run(
            spec.cases, out, resume=True, retry_failed=args.retry_failed, spec_text=spec.text
        )
    print(outcome.describe())
    return 1 if outcome.failed else 0


def add_engine_arguments(parser: argparse.ArgumentParser) -> None:
    """Where the cases of a sweep or a study run: `--workers`/`--jobs`, `--scheduler`."""
    from platoon_traci.engine import DEFAULT_WORKERS

    parser.add_argument(
        "--workers",
        "--jobs",
        dest="workers",
        type=_positive_int,
        default=DEFAULT_WORKERS,
        help="worker processes of the local Dask cluster (one per core); each case runs in a "
        "fresh process",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="tcp://HOST:PORT",
        help="run the cases on an existing Dask cluster (`dask scheduler`, `dask worker`) "
        "instead of a local one; the workers must see the output folder",
    )


def add_subcommand(
    commands: argparse._SubParsersAction, name: str, help_text: str
) -> argparse.ArgumentParser:
    return commands.add_parser(
        name,
        help=help_text,
        description=help_text,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )


def build_parser() -> argparse.ArgumentParser:
    """`platoon run` and `platoon sweep`; ``parser.commands`` takes further subcommands."""
    parser = _Parser(
        prog="platoon", description=__doc__, formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    parser.commands = commands
    run = commands.add_parser(
        "run",
        help="run one strategy on one scenario",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    run.add_argument(
        "--strategy",
        choices=RUN_STRATEGIES,
        default="eco",
        help="eco: Eco-NMPC leader + DMPC followers; dmpc: DMPC for every truck; "
        "idm: IDM drivers; sumo: SUMO's own car-following",
    )
    run.add_argument("--out", default="runs/us06-eco", help="output folder")
    add_scenario_arguments(run)
    run.set_defaults(handler=cmd_run)

    sweep = add_subcommand(
        commands,
        "sweep",
        "run every case of a TOML spec ([base], [grid], [[case]]: `platoon run` options by "
        "their long names) on Dask; OUT/results.parquet, OUT/results.csv, OUT/cases/<id>/. "
        "Rerunning resumes: finished cases are skipped",
    )
    sweep.add_argument("spec", metavar="SPEC.toml", help="the sweep spec (docs/sweeps.md)")
    sweep.add_argument("--out", required=True, help="output folder of the sweep")
    sweep.add_argument(
        "--retry-failed", action="store_true", help="rerun the cases that failed last time"
    )
    add_engine_arguments(sweep)
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")
    sweep.set_defaults(handler=cmd_sweep)
    return parser


def run_parser() -> argparse.ArgumentParser:
    """The parser of `platoon run`, raising ``InputError`` on bad arguments."""
    commands = build_parser().commands
    assert commands is not None
    parser = commands.choices["run"]
    parser.raise_errors = True
    return parser


def main(argv: Sequence[str] | None = None, parser: argparse.ArgumentParser | None = None) -> int:
    """Run a `platoon` command; bad input: one line on stderr and exit code 2."""
    from platoon_traci.engine import CasesFailed, SweepInterrupted

    parser = parser or build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    args.argv = argv
    try:
        return args.handler(args)
    except InputError as exc:
        print(f"platoon: error: {exc}", file=sys.stderr)
        return 2
    except CasesFailed as exc:
        print(f"platoon: error: {exc}", file=sys.stderr)
        return 1
    except SweepInterrupted as exc:
        print(f"platoon: {exc}", file=sys.stderr)
        return 128 + exc.signum
    except KeyboardInterrupt:
        print("platoon: interrupted; unfinished runs wrote no output", file=sys.stderr)
        return 128 + signal.SIGINT


if __name__ == "__main__":
    sys.exit(main())
