"""`platoon run` (one scenario) and `platoon sweep` (many, on Dask): the simulation commands.

The `platoon` entry point (``studies.cli``) adds the studies and the reports. The options of
`platoon run` are generated from ``platoon_traci.options.RunOptions``, whose parser the sweep
engine checks its cases with, so a new `run` option works in sweeps without a change there.
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Sequence
from pathlib import Path

from platoon_traci import interrupts
from platoon_traci.cycle import InputError
from platoon_traci.options import (
    OptionParser,
    RunOptions,
    add_run_arguments,
    positive_int,
    resolve,
)
from platoon_traci.provenance import code_version
from platoon_traci.simulation import run_to_folder, summary_lines
from platoon_traci.sumocfg import read_sumocfg


def _scheduler_address(text: str) -> str:
    """A Dask scheduler address, [PROTOCOL://]HOST:PORT, checked before anything is written
    (whether a scheduler answers there is the engine's check)."""
    _, _, location = text.rpartition("://")
    host, _, port = location.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"expected [tcp://]HOST:PORT, got {text!r}")
    return text


def output_folder(text: str) -> str:
    """An --out value: any path but the empty one (which would write into the current folder
    unasked)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("is empty; give an output folder")
    return text


def add_scenario_arguments(parser: argparse.ArgumentParser, *, with_gap: bool = True) -> None:
    """The scenario options of ``RunOptions``, shared by `run` and the studies (`sweep-gap`
    sets d_s itself: ``with_gap=False``), and --quiet."""
    add_run_arguments(parser, groups=("scenario",), exclude=() if with_gap else ("gap",))
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def cmd_run(args: argparse.Namespace) -> int:
    resolved = resolve(RunOptions.from_namespace(args))
    for line in resolved.warnings:
        print(line, file=sys.stderr)
    with interrupts.handling_signals():
        try:
            outcome = run_to_folder(resolved, Path(args.out), args.quiet)
        except interrupts.Interrupted as exc:
            if exc.detail:  # the run wrote its outputs and says how far it got
                raise
            raise interrupts.Interrupted(
                exc.signal_number, "before the run wrote outputs"
            ) from None
    notices, lines = summary_lines(outcome.summary, Path(args.out))
    for line in notices:
        print(line, file=sys.stderr)
    print("\n".join(lines))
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


def cmd_sumo_args(args: argparse.Namespace) -> int:
    """The SUMO command line a run of these options would start, for a SUMO that `platoon run
    --traci HOST:PORT` then attaches to; the platoon's own route file written."""
    import shlex

    from platoon_traci.simulation import make_world

    if args.world != "sumo":
        raise InputError("sumo-args needs the SUMO world (--world sumo)")
    resolved = resolve(RunOptions.from_namespace(args))
    for line in resolved.warnings:
        print(line, file=sys.stderr)
    launch = make_world("sumo", resolved.scenario, resolved.controllers, connect=False)
    command = launch.command(Path(args.platoon_routes).resolve())
    print(shlex.join([*command, "--remote-port", str(args.port), "--num-clients", "1"]))
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from platoon_sweep.engine import Engine
    from platoon_sweep.spec import load_spec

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
    from platoon_sweep.engine import DEFAULT_WORKERS

    parser.add_argument(
        "--workers",
        "--jobs",
        dest="workers",
        type=positive_int,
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
    parser = OptionParser(
        prog="platoon", description=__doc__, formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    parser.add_argument(
        "--version", action="version", version=f"platoon {code_version() or 'not installed'}"
    )
    commands = parser.add_subparsers(dest="command", required=True, parser_class=OptionParser)
    parser.commands = commands
    run = commands.add_parser(
        "run",
        help="run one strategy on one scenario",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    add_run_arguments(run, groups=("run",))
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

    sumo_args = add_subcommand(
        commands,
        "sumo-args",
        "print the sumo command line that a `platoon run` with these options would start, "
        "listening on --port, and write the platoon's route file it loads: start that SUMO "
        "(or give its options to a co-simulator), then `platoon run --traci HOST:PORT` with "
        "the same options attaches to it",
    )
    add_run_arguments(sumo_args, groups=("run",))
    add_run_arguments(sumo_args, groups=("scenario",), exclude=("traci", "traci_order"))
    sumo_args.add_argument(
        "--platoon-routes",
        required=True,
        metavar="FILE",
        help="where to write the platoon's route file (the HDV and the trucks)",
    )
    sumo_args.add_argument(
        "--port", type=positive_int, default=8813, help="SUMO's TraCI port (--remote-port)"
    )
    sumo_args.set_defaults(handler=cmd_sumo_args)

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


def main(argv: Sequence[str] | None = None, parser: argparse.ArgumentParser | None = None) -> int:
    """Run a `platoon` command; bad input: one line on stderr and exit code 2."""
    from platoon_sweep.engine import CasesFailed, SweepInterrupted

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
