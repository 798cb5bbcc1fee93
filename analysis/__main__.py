"""``python -m analysis``: build the reproduction report from run folders.

Example::

    python -m analysis --eco runs/eco --dmpc runs/dmpc --idm runs/idm --out report
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from analysis import paper
from analysis.report import build_report
from analysis.runs import RunFormatError


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m analysis",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        description="Compare run folders with the paper: report.md, comparison.json, figures/.",
    )
    for strategy in paper.STRATEGIES:
        p.add_argument(
            f"--{strategy}",
            type=Path,
            default=None,
            metavar="DIR",
            help=f"run folder of the {paper.strategy_label(strategy)} strategy",
        )
    p.add_argument("--out", type=Path, required=True, help="output folder of the report")
    p.add_argument(
        "--sweep",
        type=Path,
        default=None,
        metavar="CSV",
        help="Fig. 2 sweep with columns desired_gap_m,total_fuel_l",
    )
    p.add_argument(
        "--sensitivity",
        type=Path,
        default=None,
        metavar="CSV",
        help="sensitivity table (plotted if it has parameter,value,total_fuel_l)",
    )
    p.add_argument(
        "--notes",
        type=Path,
        default=None,
        metavar="FILE",
        help="markdown file with explanatory notes for the report",
    )
    p.add_argument(
        "--rel-threshold",
        type=float,
        default=10.0,
        metavar="PCT",
        help="flag Tables III, V and L-inf numbers beyond this relative difference [%%]",
    )
    p.add_argument(
        "--improvement-threshold",
        type=float,
        default=5.0,
        metavar="PP",
        help="flag Table IV numbers beyond this difference [percentage points]",
    )
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    runs = {s: getattr(args, s) for s in paper.STRATEGIES if getattr(args, s) is not None}
    if not runs:
        print("error: give at least one run folder (--eco, --dmpc, --idm)", file=sys.stderr)
        return 2
    try:
        notes = args.notes.read_text() if args.notes is not None else ""
        report = build_report(
            runs,
            args.out,
            sweep_csv=args.sweep,
            sensitivity_csv=args.sensitivity,
            notes=notes,
            rel_threshold_pct=args.rel_threshold,
            improvement_threshold_pp=args.improvement_threshold,
        )
    except (RunFormatError, ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(report)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
