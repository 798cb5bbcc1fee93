"""The headline table of docs/performance.md, generated from benchmarks/results.json.

    .venv/bin/python benchmarks/performance_table.py      # rebuild it from results.json

``run_benchmarks.py`` calls ``write_table`` after every run, so the table always shows the
figures results.json holds, each with the date of the section that measured it, and the
machine, the commit and the load average of the latest run (the machine may be shared).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results.json"
PERFORMANCE_DOC = HERE.parent / "docs" / "performance.md"
BEGIN = "<!-- BEGIN GENERATED from benchmarks/results.json (benchmarks/performance_table.py) -->"
END = "<!-- END GENERATED -->"

Row = tuple[str, str, str, Callable[[dict], str]]
"""(figure, target, section of results.json's ``sections_run``, the measured value's text)."""

ROWS: tuple[Row, ...] = (
    (
        "Eco-NMPC leader step (`sqp-daqp`), ideal road, median / p99",
        "<= 0.25 / 3 ms",
        "loop",
        lambda r: (
            f"{r['loop_eco']['leader_solve_ms_median']:.3f} / "
            f"{r['loop_eco']['leader_solve_ms_p99']:.2f} ms"
        ),
    ),
    (
        "Eco-plus leader step (14 stages), median / p99",
        "<= 1 ms median",
        "loop",
        lambda r: (
            f"{r['loop_eco-plus']['leader_solve_ms_median']:.3f} / "
            f"{r['loop_eco-plus']['leader_solve_ms_p99']:.2f} ms"
        ),
    ),
    (
        "DMPC follower step (DAQP + Python), Eco-DMPC platoon, median",
        "<= 60 us",
        "loop",
        lambda r: f"{r['loop_eco']['follower_step_us_median']:.0f} us",
    ),
    (
        "Closed-loop leader fuel, default solver / IPOPT (tol 1e-10)",
        "within 0.1 %",
        "ipopt",
        lambda r: f"{r['ipopt_reference']['leader_fuel_ratio_default_over_ipopt']:.5f}",
    ),
    (
        "Default `eco` run / `sumo` run, wall time, median of pairs",
        "<= 1.25",
        "sumo",
        lambda r: (
            f"{r['sumo_overhead']['wall_s']['eco']:.2f} s / "
            f"{r['sumo_overhead']['wall_s']['sumo']:.2f} s = "
            f"{r['sumo_overhead']['ratio_eco_over_sumo']:.2f}"
        ),
    ),
    (
        "Shipped motorway, `eco` / `sumo` wall time",
        "<= 1.5",
        "motorway",
        lambda r: (
            f"{r['motorway_overhead']['wall_s']['eco']:.2f} s / "
            f"{r['motorway_overhead']['wall_s']['sumo']:.2f} s = "
            f"{r['motorway_overhead']['ratio_eco_over_sumo']:.2f}"
        ),
    ),
    (
        "Control step of 100 trucks, median",
        "< 1 s, about linear in N",
        "long",
        lambda r: f"{r['long_platoons']['100']['control_step_ms_median']:.1f} ms",
    ),
    (
        "Peak RSS of the default run",
        "<= 500 MB",
        "memory",
        lambda r: f"{r['memory']['default_run_peak_rss_mb']:.0f} MB",
    ),
    (
        "Sweep of 8 cases, throughput on 2 workers / 1 worker",
        ">= 1.7",
        "sweep",
        lambda r: f"{r['sweep']['throughput_ratio_2_over_1']:.2f}",
    ),
    (
        "Fleet of 100 trucks, `eco` / `sumo` wall time",
        "<= 3",
        "fleet",
        lambda r: (
            f"{r['fleet']['sizes']['100']['eco_wall_s']:.1f} s / "
            f"{r['fleet']['sizes']['100']['sumo_wall_s']:.1f} s = "
            f"{r['fleet']['sizes']['100']['ratio_eco_over_sumo']:.2f}"
        ),
    ),
)


def _loads(results: dict, key: str) -> str:
    loads = results.get(key)
    return " / ".join(f"{load:.2f}" for load in loads) if loads else "not recorded"


def table_markdown(results: dict) -> str:
    """The stamp and the table, from results.json's content."""
    dated = results.get("sections_run", {})
    lines = [
        f"Latest run: {results.get('date', '?')} UTC on {results.get('machine', '?')}, commit "
        f"`{results.get('commit', 'not recorded')}`; load average (1, 5, 15 min) before "
        f"{_loads(results, 'load_average_before')}, after {_loads(results, 'load_average_after')} "
        "on 2 cores. A section not rerun keeps the figures and the date of the run that measured "
        "it.",
        "",
        "| figure | target | measured | section, measured on |",
        "|---|---|---|---|",
    ]
    for figure, target, section, value in ROWS:
        try:
            measured = value(results)
        except KeyError:
            measured = "not measured"
        when = dated.get(section, "-")
        lines.append(f"| {figure} | {target} | {measured} | `{section}`, {when} |")
    return "\n".join(lines)


def write_table(results: dict, doc: Path = PERFORMANCE_DOC) -> None:
    """Replace the generated part of ``doc`` with the table of ``results``."""
    text = doc.read_text()
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    doc.write_text(f"{head}{BEGIN}\n{table_markdown(results)}\n{END}{tail}")


def main() -> int:
    write_table(json.loads(RESULTS.read_text()))
    print(f"wrote {PERFORMANCE_DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
