"""`platoon` command line: run one scenario, compare strategies, sweep the gap, rebuild reports."""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from controllers.params import DmpcParams, VehicleParams
from controllers.platoon import STRATEGIES, PlatoonParams
from platoon_traci import experiments
from platoon_traci.cycle import InputError
from platoon_traci.run import OUTPUTS, SUMMARY, WORLDS, run_scenario
from platoon_traci.scenario import SUMO_STRATEGY, ScenarioParams
from platoon_traci.sumocfg import read_sumocfg
from sumo_scenarios.catalog import DEFAULT_SCENARIO, SCENARIOS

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


def add_scenario_arguments(parser: argparse.ArgumentParser, *, with_gap: bool = True) -> None:
    """Options shared by `run`, `compare`, `sweep-gap`, `sensitivity` and `reproduce`
    (`sweep-gap` sets d_s itself: ``with_gap=False``)."""
    defaults = ScenarioParams()
    parser.add_argument(
        "--scenario",
        choices=tuple(SCENARIOS),
        default=None,
        help="a shipped scenario (network, route, traffic); default: "
        f"{DEFAULT_SCENARIO} unless --net or --sumocfg is given",
    )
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
        "--sumocfg",
        default=None,
        metavar="FILE",
        help="a SUMO configuration: its net-file, route-files, additional-files, begin and "
        "step-length (explicit options win where they conflict)",
    )
    parser.add_argument(
        "--net",
        default=None,
        help="SUMO network; the route comes from --route-edges or --from/--to",
    )
    parser.add_argument(
        "--route-edges",
        default=None,
        help='space-separated edges of the platoon route, e.g. "e0 e1 e2"',
    )
    parser.add_argument(
        "--from",
        dest="route_from",
        default=None,
        metavar="EDGE",
        help="first edge of the route (with --to: the shortest route for trucks)",
    )
    parser.add_argument(
        "--to", dest="route_to", default=None, metavar="EDGE", help="last edge of the route"
    )
    parser.add_argument(
        "--traffic",
        action="append",
        default=None,
        metavar="ROUTEFILE",
        help="background demand (repeatable; default: the scenario's or the sumocfg's own "
        "traffic, none with --net)",
    )
    parser.add_argument(
        "--additional",
        action="append",
        default=None,
        metavar="FILE",
        help="SUMO additional file (repeatable; default: the sumocfg's)",
    )
    parser.add_argument("--no-traffic", action="store_true", help="no background traffic")
    parser.add_argument(
        "--lane",
        type=int,
        default=None,
        help="lane index the platoon starts in (default: the rightmost lane that stays on the "
        "route); afterwards the lane plan decides",
    )
    parser.add_argument("--seed", type=int, default=defaults.seed, help="SUMO random seed")
    parser.add_argument(
        "--step-length",
        type=float,
        default=None,
        help=f"SUMO step [s] (default {defaults.step_length_s:g}, or the sumocfg's; the control "
        "period stays Ts = 1 s)",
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
    parser.add_argument("--gui", action="store_true", help="run sumo-gui (needs a display)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def scenario_from_args(args: argparse.Namespace, strategy: str) -> ScenarioParams:
    """The scenario of the options: a shipped scenario, a sumocfg, or a network and a route."""
    defaults = ScenarioParams()
    custom = args.net is not None or args.sumocfg is not None
    if args.scenario is not None and custom:
        raise InputError("--scenario cannot be combined with --net or --sumocfg")
    if args.net is not None and args.sumocfg is not None:
        raise InputError("give either --net or --sumocfg, not both")
    has_edges = args.route_edges is not None
    has_ends = args.route_from is not None or args.route_to is not None
    if has_edges and has_ends:
        raise InputError("give either --route-edges or --from/--to, not both")
    if has_ends and not (args.route_from and args.route_to):
        raise InputError("--from and --to go together")
    shipped = SCENARIOS[args.scenario or DEFAULT_SCENARIO]
    name, network = shipped.name, shipped.network
    edges: tuple[str, ...] = shipped.route_edges
    traffic, additional = shipped.traffic, ()
    begin, step = defaults.begin_s, defaults.step_length_s
    cfg_path = ""
    if custom:
        name, edges, traffic = "custom", (), ()
        if args.sumocfg is not None:
            cfg = read_sumocfg(args.sumocfg)
            cfg_path, network = cfg.path, cfg.network_path
            traffic, additional = cfg.route_paths, cfg.additional_paths
            begin = cfg.begin_s if cfg.begin_s is not None else begin
            if cfg.step_length_s is not None:
                if args.step_length is not None and args.step_length != cfg.step_length_s:
                    raise InputError(
                        f"--step-length {args.step_length:g} conflicts with step-length "
                        f"{cfg.step_length_s:g} of {cfg.path}"
                    )
                step = cfg.step_length_s
        else:
            network = args.net
        if not (has_edges or has_ends):
            raise InputError(
                "a custom network needs the platoon's route: --route-edges or --from/--to"
            )
    if has_edges:
        edges = tuple(args.route_edges.split())
        if not edges:
            raise InputError("--route-edges is empty")
    elif has_ends:
        edges = ()
    if args.step_length is not None:
        step = args.step_length
    if args.no_traffic:
        traffic = ()
    elif args.traffic is not None:
        traffic = tuple(args.traffic)
    if args.additional is not None:
        additional = tuple(args.additional)
    return _checked(
        ScenarioParams,
        strategy=strategy,
        n_trucks=args.trucks,
        cycle_path=args.cycle,
        duration_s=args.duration,
        step_length_s=step,
        seed=args.seed,
        leader_initial_gap_m=args.leader_gap,
        network_path=network,
        route_edges=edges,
        route_from=args.route_from or "",
        route_to=args.route_to or "",
        traffic_paths=traffic,
        additional_paths=additional,
        begin_s=begin,
        platoon_lane=args.lane,
        gui=args.gui,
        name=name,
        sumocfg_path=cfg_path,
    )


def controllers_from_args(args: argparse.Namespace) -> PlatoonParams:
    gap = getattr(args, "gap", DmpcParams().desired_gap_m)
    if not gap >= 0:
        raise InputError(f"--gap must be >= 0 m, got {gap:g}")
    if not args.tau > 0:
        raise InputError(f"--tau must be > 0 s, got {args.tau:g}")
    base = PlatoonParams()
    return _checked(
        replace,
        base,
        vehicle=replace(base.vehicle, tau_s=args.tau),
        dmpc=replace(
            base.dmpc, desired_gap_m=gap, use_hdv_preview=not getattr(args, "no_hdv_preview", False)
        ),
    )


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
    print(
        f"lane changes {summary['lane_changes']}, cut-ins {summary['cut_ins']}, safety "
        f"overrides {summary['safety_overrides']}"
    )
    print(f"wrote {', '.join(str(out_dir / name) for name in OUTPUTS)}")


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


def _experiment_inputs(args: argparse.Namespace) -> tuple[ScenarioParams, PlatoonParams]:
    if args.gui:
        raise InputError(
            "--gui is only for `platoon run` (experiments run several simulations at once)"
        )
    experiments.check_jobs(args.jobs)
    return scenario_from_args(args, "eco"), controllers_from_args(args)


def _echo(args: argparse.Namespace):
    return (lambda _: None) if args.quiet else (lambda line: print(line, flush=True))


def _print_report(report: Path) -> None:
    print(f"wrote {report}, {report.with_name('comparison.json')} and {report.parent / 'figures'}/")


def cmd_compare(args: argparse.Namespace) -> int:
    scenario, params = _experiment_inputs(args)
    out = Path(args.out)
    runs = experiments.compare(
        scenario, params, out, args.world, args.quiet, args.jobs, echo=_echo(args)
    )
    _print_report(experiments.write_report({k: r.out_dir for k, r in runs.items()}, out))
    return 0


def cmd_sweep_gap(args: argparse.Namespace) -> int:
    from analysis.figures import plot_fuel_vs_gap

    gaps = experiments.parse_gaps(args.gaps)
    scenario, params = _experiment_inputs(args)
    out = Path(args.out)
    frame = experiments.sweep_gap(
        gaps, scenario, params, out, args.world, args.quiet, args.jobs, echo=_echo(args)
    )
    figure = plot_fuel_vs_gap(frame, out / "fig2_fuel_vs_gap.png")
    print(
        "d_s [m] -> platoon fuel [L]: "
        + ", ".join(
            f"{g:g} -> {f:.2f}"
            for g, f in zip(frame["desired_gap_m"], frame["total_fuel_l"], strict=True)
        )
    )
    print(f"wrote {out / experiments.SWEEP_CSV} and {figure}")
    return 0


def cmd_sensitivity(args: argparse.Namespace) -> int:
    from analysis.figures import plot_sensitivity

    scenario, params = _experiment_inputs(args)
    out = Path(args.out)
    table, savings = experiments.sensitivity(
        scenario, params, out, args.world, args.quiet, args.jobs, echo=_echo(args)
    )
    figure = plot_sensitivity(table, out / "sensitivity.png")
    for row in savings.to_dict("records"):
        print(
            f"{row['parameter']} = {row['value']:g}{' (base)' if row['baseline'] else ''}: "
            f"Eco vs DMPC {row['eco_vs_dmpc_pct']:+.2f} %, "
            f"Eco vs IDM {row['eco_vs_idm_pct']:+.2f} %, "
            f"DMPC vs IDM {row['dmpc_vs_idm_pct']:+.2f} %"
        )
    print(
        f"wrote {out / experiments.SENSITIVITY_CSV}, {out / experiments.SAVINGS_CSV} and {figure}"
    )
    return 0


def _runs_by_strategy(folders: Sequence[str]) -> dict[str, Path]:
    """Run folders keyed by the strategy their ``summary.json`` records; a folder without a
    summary stands for its sub-folders that have one (the output of `platoon compare`)."""
    from analysis.paper import STRATEGIES as PAPER_ORDER
    from analysis.runs import RunFormatError, load_run

    found: dict[str, Path] = {}
    for name in folders:
        folder = Path(name)
        if not folder.is_dir():
            raise InputError(f"{folder} is not a run folder: no such directory")
        candidates = (
            [folder]
            if (folder / SUMMARY).is_file()
            else sorted(p.parent for p in folder.glob(f"*/{SUMMARY}"))
        )
        if not candidates:
            raise InputError(
                f"{folder} is not a run folder: no {SUMMARY} in it or in its sub-folders"
            )
        for candidate in candidates:
            try:
                run = load_run(candidate)
            except RunFormatError as exc:
                raise InputError(str(exc)) from None
            if run.strategy is None:
                raise InputError(
                    f"{candidate / SUMMARY} records no strategy (config.scenario.strategy)"
                )
            if run.strategy in found:
                raise InputError(
                    f"two runs of strategy {run.strategy!r}: {found[run.strategy]} and {candidate}"
                )
            found[run.strategy] = candidate
    return dict(
        sorted(
            found.items(),
            key=lambda kv: (
                PAPER_ORDER.index(kv[0]) if kv[0] in PAPER_ORDER else len(PAPER_ORDER),
                kv[0],
            ),
        )
    )


def _table_file(name: str | None, option: str, columns: Sequence[str]) -> Path | None:
    """A CSV given on the command line, checked to be readable and to have ``columns``."""
    import pandas as pd

    if name is None:
        return None
    path = Path(name)
    if not path.is_file():
        raise InputError(f"{option}: no such file {path}")
    try:
        header = pd.read_csv(path, nrows=1)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{option} {path}: not a CSV table ({str(exc).splitlines()[0]})") from None
    missing = [c for c in columns if c not in header.columns]
    if missing:
        raise InputError(f"{option} {path}: lacks column(s) {', '.join(missing)}")
    return path


def cmd_report(args: argparse.Namespace) -> int:
    from analysis.figures import SENSITIVITY_COLUMNS, SWEEP_COLUMNS

    sweep = _table_file(args.sweep, "--sweep", SWEEP_COLUMNS)
    sens = _table_file(args.sensitivity, "--sensitivity", (*SENSITIVITY_COLUMNS, "strategy"))
    runs = _runs_by_strategy(args.run_dirs)
    try:
        report = experiments.write_report(runs, Path(args.out), sweep, sens)
    except OSError as exc:
        raise InputError(f"cannot write the report to {args.out}: {exc.strerror or exc}") from None
    except ValueError as exc:  # a malformed run, sweep or sensitivity file
        raise InputError(str(exc).splitlines()[0]) from None
    _print_report(report)
    return 0


def cmd_reproduce(args: argparse.Namespace) -> int:
    scenario, params = _experiment_inputs(args)
    command = "platoon " + " ".join(shlex.quote(a) for a in args.argv)
    results = experiments.reproduce(
        scenario,
        params,
        Path(args.out),
        Path(args.docs),
        args.world,
        args.quiet,
        args.jobs,
        command=command,
        echo=_echo(args),
    )
    print(f"wrote {results} and {results.parent / 'figures'}/ (runs and report under {args.out})")
    return 0


def cmd_edges(args: argparse.Namespace) -> int:
    """The network's edges that trucks may drive, west to east: candidates for --from/--to."""
    from platoon_traci.network import read_network, truck_edges

    net_path = args.net if args.net else read_sumocfg(args.sumocfg).network_path
    rows = truck_edges(read_network(net_path))
    print("edge\tname\tlanes\tlength_m\tspeed_mps\tfrom_xy\tto_xy")
    for row in rows:
        print("\t".join(str(v) for v in row))
    return 0


def _add_jobs(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--jobs",
        type=_positive_int,
        default=experiments.DEFAULT_JOBS,
        help="worker processes (each run in its own process)",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="platoon", description=__doc__, formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    run = commands.add_parser(
        "run",
        help="run one strategy on one scenario",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    run.add_argument(
        "--strategy",
        choices=RUN_STRATEGIES,
        default="eco",
        help="eco: Eco-NMPC leader + DMPC followers; eco-plus: the Eco-NMPC leader with a "
        "30 s preview and its followers' fuel in its cost + DMPC followers; dmpc: DMPC for "
        "every truck; idm: IDM drivers; sumo: SUMO's own car-following",
    )
    run.add_argument("--out", default="runs/us06-eco", help="output folder")
    add_scenario_arguments(run)
    run.set_defaults(handler=cmd_run)

    def sub(name: str, help_text: str) -> argparse.ArgumentParser:
        return commands.add_parser(
            name,
            help=help_text,
            description=help_text,
            formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        )

    edges = sub(
        "edges",
        "list the edges trucks may drive (id, name, lanes, length, speed limit, end points), "
        "to choose --from and --to",
    )
    source = edges.add_mutually_exclusive_group(required=True)
    source.add_argument("--net", default=None, help="SUMO network")
    source.add_argument("--sumocfg", default=None, metavar="FILE", help="a SUMO configuration")
    edges.set_defaults(handler=cmd_edges)

    compare = sub(
        "compare",
        "run eco, dmpc and idm on one scenario into OUT/<strategy>/, then "
        "OUT/report.md, OUT/comparison.json and OUT/figures/",
    )
    compare.add_argument("--out", default="runs/compare", help="output folder")
    add_scenario_arguments(compare)
    _add_jobs(compare)
    compare.set_defaults(handler=cmd_compare)

    sweep = sub(
        "sweep-gap",
        "Fig. 2: Eco-DMPC for each desired gap d_s; OUT/sweep.csv and OUT/fig2_fuel_vs_gap.png",
    )
    sweep.add_argument(
        "--gaps",
        default=",".join(f"{g:g}" for g in experiments.DEFAULT_GAPS_M),
        help="comma-separated desired gaps d_s [m]",
    )
    sweep.add_argument("--out", default="runs/sweep-gap", help="output folder")
    add_scenario_arguments(sweep, with_gap=False)
    _add_jobs(sweep)
    sweep.set_defaults(handler=cmd_sweep_gap)

    sens = sub(
        "sensitivity",
        "Table III totals and Table IV savings as tau, lambda_0, the "
        "leader's initial gap and the SUMO step move one at a time; "
        "OUT/sensitivity.csv, OUT/sensitivity_savings.csv, "
        "OUT/sensitivity.png",
    )
    sens.add_argument("--out", default="runs/sensitivity", help="output folder")
    add_scenario_arguments(sens)
    _add_jobs(sens)
    sens.set_defaults(handler=cmd_sensitivity)

    report = sub(
        "report",
        "rebuild report.md, comparison.json and figures/ from existing run "
        "folders, without simulating",
    )
    report.add_argument(
        "run_dirs",
        nargs="+",
        metavar="RUN_DIR",
        help="run folders (recognised by the strategy in their summary.json), "
        "or a folder written by `platoon compare`",
    )
    report.add_argument("--out", required=True, help="output folder of the report")
    report.add_argument(
        "--sweep",
        default=None,
        metavar="CSV",
        help="Fig. 2 sweep (sweep.csv of `platoon sweep-gap`)",
    )
    report.add_argument(
        "--sensitivity",
        default=None,
        metavar="CSV",
        help="sensitivity.csv of `platoon sensitivity`",
    )
    report.set_defaults(handler=cmd_report)

    repro = sub(
        "reproduce",
        "compare + sweep-gap + sensitivity + report on one scenario, then "
        "DOCS/results.md and DOCS/figures/",
    )
    repro.add_argument("--out", default="runs/paper", help="folder of the runs and the report")
    repro.add_argument("--docs", default="docs", help="folder of results.md and figures/")
    add_scenario_arguments(repro)
    _add_jobs(repro)
    repro.set_defaults(handler=cmd_reproduce)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    args.argv = argv
    try:
        return args.handler(args)
    except InputError as exc:
        print(f"platoon: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("platoon: interrupted; unfinished runs wrote no output", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
