"""`platoon` command line: run one scenario, compare strategies, sweep the gap, rebuild reports."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from controllers.params import DmpcParams, VehicleParams
from controllers.platoon import STRATEGIES, PlatoonParams
from platoon_traci.cycle import InputError
from platoon_traci.run import WORLDS, run_scenario
from platoon_traci.scenario import SUMO_STRATEGY, ScenarioParams

RUN_STRATEGIES = (*STRATEGIES, SUMO_STRATEGY)


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error on one line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def add_scenario_arguments(parser: argparse.ArgumentParser) -> None:
    """Options shared by `run`, `compare` and `sweep-gap`."""
    defaults = ScenarioParams()
    parser.add_argument("--cycle", default=defaults.cycle_path,
                        help="drive cycle CSV with columns time_s, speed_mps ('#' comments)")
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated time [s] (default: the whole cycle)")
    parser.add_argument("--gap", type=float, default=DmpcParams().desired_gap_m,
                        help="desired gap d_s between trucks [m]")
    parser.add_argument("--trucks", type=_positive_int, default=defaults.n_trucks,
                        help="number of trucks (leader + followers)")
    parser.add_argument("--net", default=None,
                        help="SUMO network (default: the 16 km three-lane highway); "
                             "needs --route-edges")
    parser.add_argument("--route-edges", default=None,
                        help='space-separated edges of the platoon route, e.g. "e0 e1 e2"')
    parser.add_argument("--traffic", action="append", default=None, metavar="ROUTEFILE",
                        help="background demand (repeatable; default: the highway's own "
                             "traffic with the default network, none with --net)")
    parser.add_argument("--no-traffic", action="store_true", help="no background traffic")
    parser.add_argument("--lane", type=int, default=defaults.platoon_lane,
                        help="platoon lane index")
    parser.add_argument("--seed", type=int, default=defaults.seed, help="SUMO random seed")
    parser.add_argument("--step-length", type=float, default=defaults.step_length_s,
                        help="SUMO step [s] (the control period stays Ts = 1 s)")
    parser.add_argument("--tau", type=float, default=VehicleParams().tau_s,
                        help="actuation lag tau [s] (not given in the paper)")
    parser.add_argument("--leader-gap", type=float, default=defaults.leader_initial_gap_m,
                        help="leader's initial gap to the HDV [m] (not given in the paper)")
    parser.add_argument("--world", choices=WORLDS, default="sumo",
                        help="'sumo', or 'ideal': a single-lane road without SUMO")
    parser.add_argument("--gui", action="store_true", help="run sumo-gui (needs a display)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def scenario_from_args(args: argparse.Namespace, strategy: str) -> ScenarioParams:
    defaults = ScenarioParams()
    if args.net is not None and args.route_edges is None:
        raise InputError("--net needs --route-edges (the edges of the platoon's route)")
    edges = tuple(args.route_edges.split()) if args.route_edges is not None else defaults.route_edges
    if args.no_traffic:
        traffic: tuple[str, ...] = ()
    elif args.traffic is not None:
        traffic = tuple(args.traffic)
    else:
        traffic = defaults.traffic_paths if args.net is None else ()
    return _checked(ScenarioParams,
        strategy=strategy, n_trucks=args.trucks, cycle_path=args.cycle,
        duration_s=args.duration, step_length_s=args.step_length, seed=args.seed,
        leader_initial_gap_m=args.leader_gap, network_path=args.net or defaults.network_path,
        route_edges=edges, traffic_paths=traffic, platoon_lane=args.lane, gui=args.gui,
    )


def controllers_from_args(args: argparse.Namespace) -> PlatoonParams:
    if not args.gap >= 0:
        raise InputError(f"--gap must be >= 0 m, got {args.gap:g}")
    if not args.tau > 0:
        raise InputError(f"--tau must be > 0 s, got {args.tau:g}")
    base = PlatoonParams()
    return _checked(replace, base, vehicle=replace(base.vehicle, tau_s=args.tau),
                    dmpc=replace(base.dmpc, desired_gap_m=args.gap))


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
    print(f"average gap {summary['avg_gap_m']:.2f} m; collisions {summary['collisions']}, "
          f"teleports {summary['teleports']}, solver failures {summary['solver_failures']}; "
          f"{summary['duration_s']:.1f} s simulated in {summary['wall_time_s']:.1f} s")
    print(f"wrote {out_dir / 'trajectories.csv'} and {out_dir / 'summary.json'}")


def cmd_run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args, args.strategy)
    outcome = run_scenario(scenario, controllers_from_args(args), Path(args.out), args.world,
                           quiet=args.quiet)
    if outcome.summary["truncated"]:
        print(f"warning: the route ended before the cycle; stopped at "
              f"{outcome.summary['duration_s']:.1f} s (truncated)", file=sys.stderr)
    _print_summary(outcome.summary, outcome.out_dir)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="platoon", description=__doc__,
                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    run = commands.add_parser("run", help="run one strategy on one scenario",
                              formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    run.add_argument("--strategy", choices=RUN_STRATEGIES, default="eco",
                     help="eco: Eco-NMPC leader + DMPC followers; dmpc: DMPC for every truck; "
                          "idm: IDM drivers; sumo: SUMO's own car-following")
    run.add_argument("--out", default="runs/us06-eco", help="output folder")
    add_scenario_arguments(run)
    run.set_defaults(handler=cmd_run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except InputError as exc:
        print(f"platoon: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("platoon: interrupted; no output was written", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
