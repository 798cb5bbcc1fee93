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
from dataclasses import fields
from pathlib import Path
from typing import Any

from controllers.estimator import ESTIMATORS
from controllers.params import (
    SAFETY_MODELS,
    SPACING_POLICIES,
    DmpcParams,
    SolverFaultParams,
    SpacingParams,
    VehicleParams,
)
from controllers.platoon import STRATEGIES, PlatoonParams
from controllers.predictors import PREDICTORS, ROAD_PREDICTOR
from controllers.sensors import SensorNoiseParams
from controllers.v2v import V2VParams
from outputs.names import OUTPUTS
from platoon_traci import interrupts
from platoon_traci.cycle import InputError
from platoon_traci.overrides import apply_assignments, parse_assignment
from platoon_traci.run import WORLDS, run_scenario
from platoon_traci.scenario import SUMO_DRIVEN, GuiParams, ScenarioParams
from platoon_traci.sumocfg import read_sumocfg
from sumo_scenarios import paths
from sumo_scenarios.catalog import DEFAULT_SCENARIO, SCENARIOS

RUN_STRATEGIES = (*STRATEGIES, *SUMO_DRIVEN)


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error on one line, or raises it as ``InputError`` when
    ``raise_errors`` is set (the sweep checks its cases with the `run` parser)."""

    raise_errors = False
    commands: argparse._SubParsersAction | None = None
    """The subcommands, on the top-level parser: `studies.cli` adds its own."""

    def parse_known_args(self, args=None, namespace=None):  # type: ignore[override]
        tokens = sys.argv[1:] if args is None else list(args)
        for token in tokens:
            # argparse (3.11) gives ``--gap=--`` the value [] instead of refusing it.
            if token.startswith("-") and token.endswith("=--"):
                self.error(f"argument {token[:-3]}: expected a value, got '--'")
        return super().parse_known_args(tokens, namespace)

    def error(self, message: str) -> None:  # type: ignore[override]
        if self.raise_errors:
            raise InputError(message)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def _scheduler_address(text: str) -> str:
    """A Dask scheduler address, [PROTOCOL://]HOST:PORT, checked before anything is written
    (whether a scheduler answers there is the engine's check)."""
    _, _, location = text.rpartition("://")
    host, _, port = location.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"expected [tcp://]HOST:PORT, got {text!r}")
    return text


MAX_TRUCKS = 100
"""Most trucks in one platoon: each builds its own solver and the serial DMPC loop grows with
them (the longest platoon studied is 25 trucks, benchmarks/run_benchmarks.py)."""


def _truck_count(text: str) -> int:
    value = _positive_int(text)
    if value > MAX_TRUCKS:
        raise argparse.ArgumentTypeError(f"must be <= {MAX_TRUCKS}, got {value}")
    return value


def output_folder(text: str) -> str:
    """An --out value: any path but the empty one (which would write into the current folder
    unasked)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("is empty; give an output folder")
    return text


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
        help="drive cycle: a shipped one by name (" + ", ".join(paths.CYCLES) + ") or a CSV "
        "with columns time_s, speed_mps ('#' comments)",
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
    spacing = SpacingParams()
    parser.add_argument(
        "--spacing",
        choices=SPACING_POLICIES,
        default=None,
        help="spacing policy: 'constant' (the paper's d_s, --gap) or 'time-gap' (d = "
        "--standstill-gap + --time-gap x speed); default: constant on the paper's highway, "
        "time-gap on every other scenario",
    )
    parser.add_argument(
        "--time-gap",
        type=float,
        default=spacing.time_gap_s,
        metavar="S",
        help="time gap h of the time-gap policy [s]",
    )
    parser.add_argument(
        "--standstill-gap",
        type=float,
        default=spacing.standstill_gap_m,
        metavar="M",
        help="standstill gap d0 of the time-gap policy [m]",
    )
    parser.add_argument(
        "--safety-model",
        choices=tuple(SAFETY_MODELS),
        default=None,
        help="the safe-gap model the plans and the safety layer keep (docs/choices.md): "
        "'paper' (one step of reaction, 0.5 m at standstill, the paper's laboratory) or "
        "'road' (the actuation lag and the V2V latency, other vehicles braking at 8 m/s^2, "
        "2 m at standstill, 2 s behind vehicles without V2V, kept in the plans, signals "
        "planned); default: paper on the paper's highway, road on every other scenario",
    )
    parser.add_argument(
        "--predictor",
        choices=PREDICTORS,
        default=None,
        help="how a truck forecasts what it follows without a V2V plan (the HDV, a vehicle that "
        "cut in): 'oracle' (the drive cycle's preview of the HDV, the paper's assumption), "
        "'constant-speed', 'constant-acceleration' (decaying), 'v2v' (the HDV's CACC message, "
        "a truck's plan), 'ar' (online autoregression); default: oracle on the paper's "
        f"highway, {ROAD_PREDICTOR} (chosen by `platoon predictors`) on every other scenario",
    )
    parser.add_argument(
        "--estimator",
        choices=ESTIMATORS,
        default=None,
        help="state estimator between the sensors and the controllers: 'none' (raw "
        "measurements) or 'kalman' (docs/choices.md); default: kalman wherever "
        "--gap-noise-std or --speed-noise-std is on, else none",
    )
    parser.add_argument(
        "--trucks",
        type=_truck_count,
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
        "--max-power",
        type=float,
        default=None,
        metavar="KW",
        help="engine power limit of the trucks, the P of eq. 11 [kW] (default: none, as in the "
        "paper; the hilly scenario's 343 kW)",
    )
    parser.add_argument(
        "--no-grade-preview",
        action="store_true",
        help="the Eco-NMPC leader assumes the grade under it holds over its horizon instead of "
        "reading the road ahead",
    )
    parser.add_argument(
        "--no-hdv-preview",
        action="store_true",
        help="the DMPC baseline's leader assumes the HDV holds its speed instead of using the "
        "speed preview (the paper does not say which)",
    )
    parser.add_argument(
        "--solver-fault-rate",
        type=float,
        default=SolverFaultParams().failure_rate,
        metavar="P",
        help="probability that each solve of the Eco-NMPC and DMPC controllers is forced to "
        "fail (the truck then drives on its fallback law), drawn from --seed",
    )
    parser.add_argument(
        "--v2v-delay",
        type=float,
        default=V2VParams().delay_s,
        metavar="S",
        help="latency of the trucks' V2V plans [s], a multiple of the control period",
    )
    parser.add_argument(
        "--v2v-loss",
        type=float,
        default=V2VParams().loss,
        metavar="P",
        help="fraction of V2V messages lost (independent, drawn from --seed)",
    )
    parser.add_argument(
        "--gap-noise-std",
        type=float,
        default=SensorNoiseParams().gap_std_m,
        metavar="M",
        help="standard deviation of the noise on the gap the controllers measure [m]",
    )
    parser.add_argument(
        "--speed-noise-std",
        type=float,
        default=SensorNoiseParams().speed_std_mps,
        metavar="MPS",
        help="standard deviation of the noise on the speeds the controllers measure [m/s]",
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
        "eco.limits.u_max_mps2=3.5; sections: "
        + ", ".join(f.name for f in fields(PlatoonParams))
        + " (controllers/params.py); applied after the dedicated options (--tau, --gap, ...)",
    )
    parser.add_argument(
        "--gui",
        action="store_true",
        help="run sumo-gui (needs a display): it follows the platoon, coloured by role",
    )
    parser.add_argument(
        "--gui-delay",
        type=float,
        default=None,
        metavar="MS",
        help="pause per simulation step in sumo-gui [ms] (default: real time; 0: as fast as "
        "possible)",
    )
    parser.add_argument(
        "--screenshot-every",
        nargs=2,
        default=None,
        metavar=("S", "DIR"),
        help="with --gui: a PNG of the tracked view every S simulated seconds into DIR",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _assignment(text: str) -> tuple[str, Any]:
    try:
        return parse_assignment(text)
    except InputError as exc:  # argparse reports ArgumentTypeError's message as it is
        raise argparse.ArgumentTypeError(str(exc)) from None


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
    cycle = str(paths.cycle(args.cycle)) if args.cycle in paths.CYCLES else args.cycle
    return _checked(
        ScenarioParams,
        strategy=strategy,
        n_trucks=args.trucks,
        cycle_path=cycle,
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
        gui_view=_gui_view(args),
        name=name,
        sumocfg_path=cfg_path,
    )


def _gui_view(args: argparse.Namespace) -> GuiParams:
    every, folder = None, ""
    if args.screenshot_every is not None:
        text, folder = args.screenshot_every
        try:
            every = float(text)
        except ValueError:
            raise InputError(f"--screenshot-every: {text!r} is not a number of seconds") from None
    return _checked(
        GuiParams, delay_ms=args.gui_delay, screenshot_every_s=every, screenshot_dir=folder
    )


def laboratory(args: argparse.Namespace) -> bool:
    """The options run the paper's scenario (its shipped highway, no own network)."""
    if getattr(args, "net", None) is not None or getattr(args, "sumocfg", None) is not None:
        return False
    return SCENARIOS[getattr(args, "scenario", None) or DEFAULT_SCENARIO].laboratory


def _spacing_and_safety(args: argparse.Namespace) -> list[tuple[str, str, Any]]:
    """The assignments of ``--spacing``, ``--time-gap``, ``--standstill-gap`` and
    ``--safety-model``, with the scenario's defaults (the paper's on its highway, the real
    roads' elsewhere)."""
    paper = laboratory(args)
    policy = getattr(args, "spacing", None) or ("constant" if paper else "time-gap")
    defaults = SpacingParams()
    time_gap = getattr(args, "time_gap", defaults.time_gap_s)
    standstill = getattr(args, "standstill_gap", defaults.standstill_gap_m)
    if policy == "constant":
        for option, value, default in (
            ("--time-gap", time_gap, defaults.time_gap_s),
            ("--standstill-gap", standstill, defaults.standstill_gap_m),
        ):
            if value != default:
                raise InputError(
                    f"{option} needs --spacing time-gap (the constant spacing is --gap)"
                )
    elif hasattr(args, "gap") and args.gap != DmpcParams().desired_gap_m:
        raise InputError(
            "--gap sets the constant spacing d_s; the time-gap policy keeps --standstill-gap + "
            "--time-gap x speed (or give --spacing constant)"
        )
    model = getattr(args, "safety_model", None) or ("paper" if paper else "road")
    assignments = [
        ("--spacing", "spacing.policy", policy),
        ("--time-gap", "spacing.time_gap_s", time_gap),
        ("--standstill-gap", "spacing.standstill_gap_m", standstill),
    ]
    return assignments + [("--safety-model", path, v) for path, v in SAFETY_MODELS[model].items()]


def _knowledge(args: argparse.Namespace) -> list[tuple[str, str, Any]]:
    """The assignments of ``--predictor`` and ``--estimator`` with their defaults: the oracle
    on the paper's highway, ``ROAD_PREDICTOR`` elsewhere; the Kalman filter where there is
    sensor noise."""
    predictor = getattr(args, "predictor", None) or (
        "oracle" if laboratory(args) else ROAD_PREDICTOR
    )
    noisy = bool(getattr(args, "gap_noise_std", 0.0) or getattr(args, "speed_noise_std", 0.0))
    estimator = getattr(args, "estimator", None) or ("kalman" if noisy else "none")
    return [
        ("--predictor", "predictor.name", predictor),
        ("--estimator", "estimator.kind", estimator),
    ]


def controllers_from_args(args: argparse.Namespace) -> PlatoonParams:
    """The controllers' parameters of the options: the dedicated options (``--tau``, ``--gap``,
    ``--spacing``, ``--safety-model``, ...) first, then ``--param``, applied at once, so that
    the dataclasses check the final values (``--gap 0.3 --param safety.min_gap_m=0.2`` is a
    valid pair)."""
    options: list[tuple[str, str, Any]] = [("--tau", "vehicle.tau_s", args.tau)]
    shipped = SCENARIOS.get(getattr(args, "scenario", None) or "")
    if shipped is not None:
        options += [
            ("--scenario", f"vehicle.{name}", v) for name, v in shipped.vehicle_overrides.items()
        ]
    options += _spacing_and_safety(args)
    options += _knowledge(args)
    if getattr(args, "max_power", None) is not None:
        options.append(("--max-power", "vehicle.max_power_kw", args.max_power))
    if hasattr(args, "gap"):
        options.append(("--gap", "dmpc.desired_gap_m", args.gap))
    options += [
        ("--no-grade-preview", "eco.grade_preview", not getattr(args, "no_grade_preview", False)),
        ("--no-hdv-preview", "dmpc.use_hdv_preview", not getattr(args, "no_hdv_preview", False)),
        ("--solver-fault-rate", "solver_faults.failure_rate", args.solver_fault_rate),
        ("--v2v-delay", "v2v.delay_s", args.v2v_delay),
        ("--v2v-loss", "v2v.loss", args.v2v_loss),
        ("--gap-noise-std", "noise.gap_std_m", args.gap_noise_std),
        ("--speed-noise-std", "noise.speed_std_mps", args.speed_noise_std),
    ]
    params = getattr(args, "param", None) or ()
    given = {path for path, _ in params}
    labels = {path: option for option, path, _ in options if path not in given}
    assignments = [(path, value) for _, path, value in options]
    return apply_assignments(PlatoonParams(), [*assignments, *params], labels)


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


def after_cycle_notice(summary: dict) -> str:
    """One line: what the HDV did after the drive cycle ended (``--duration`` beyond it)."""
    speed = summary["cycle_final_speed_mps"]
    held = "stood still" if speed == 0 else f"drove on at the cycle's last speed, {speed:g} m/s,"
    return (
        f"notice: the drive cycle ends at {summary['cycle_duration_s']:g} s; the HDV {held} "
        f"for the remaining {summary['after_cycle_s']:g} s"
    )


def cmd_run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args, args.strategy)
    with interrupts.handling_signals():
        try:
            outcome = run_scenario(
                scenario, controllers_from_args(args), Path(args.out), args.world, args.quiet
            )
        except interrupts.Interrupted as exc:
            if exc.detail:  # the run wrote its outputs and says how far it got
                raise
            raise interrupts.Interrupted(
                exc.signal_number, "before the run wrote outputs"
            ) from None
    if outcome.summary["truncated"]:
        print(
            f"warning: the route ended before the cycle; stopped at "
            f"{outcome.summary['duration_s']:.1f} s (truncated)",
            file=sys.stderr,
        )
    if outcome.summary["after_cycle_s"] > 0:
        print(after_cycle_notice(outcome.summary), file=sys.stderr)
    _print_summary(outcome.summary, outcome.out_dir)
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
        type=_scheduler_address,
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
        help="eco: Eco-NMPC leader + DMPC followers; eco-plus: the Eco-NMPC leader with a "
        "30 s preview and its followers' fuel in its cost + DMPC followers; dmpc: DMPC for "
        "every truck; idm: IDM drivers; sumo, acc, cacc: SUMO drives the trucks with its "
        "Krauss, ACC or CACC car-following model",
    )
    run.add_argument("--out", type=output_folder, default="runs/us06-eco", help="output folder")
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
    sweep.add_argument(
        "--out", type=output_folder, required=True, help="output folder of the sweep"
    )
    sweep.add_argument(
        "--retry-failed", action="store_true", help="rerun the cases that failed last time"
    )
    add_engine_arguments(sweep)
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")
    sweep.set_defaults(handler=cmd_sweep)

    edges = add_subcommand(
        commands,
        "edges",
        "list the edges trucks may drive (id, name, lanes, length, speed limit, end points), "
        "to choose --from and --to",
    )
    source = edges.add_mutually_exclusive_group(required=True)
    source.add_argument("--net", default=None, help="SUMO network")
    source.add_argument("--sumocfg", default=None, metavar="FILE", help="a SUMO configuration")
    edges.set_defaults(handler=cmd_edges)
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
    except interrupts.Interrupted as exc:
        print(f"platoon: {exc}", file=sys.stderr)
        return exc.exit_code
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
