"""A scenario study's ``report.md`` (``study_markdown``): the findings, the checks, per cycle the
fuel, savings, gaps, safety, energy, traffic and power tables and the figures, then the runs."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import pandas as pd

from analysis import paper, strategies, tables
from analysis.confidence import CONFIDENCE_LABEL, format_interval
from analysis.findings import Finding, render
from analysis.study_aggregate import AT_95, SAVING_INTERVALS, SPREAD_METRICS, interval_from_row
from analysis.study_metrics import SAFETY_COLUMNS, truck_number
from analysis.study_spec import StudyReportSpec

_HEADERS = {
    "variant": "Strategy",
    "cycle": "Cycle",
    "seed": "Seed",
    "run_dir": "Run folder",
    "duration_s": "Duration [s]",
    "truncated": "Truncated",
    "collisions": "Collisions",
    "teleports": "Teleports",
    "solver_failures": "Solver failures",
    "wall_time_s": "Wall time [s]",
    "fuel_total_l": "Total [L]",
    "distance_km": "Distance [km]",
    "fuel_l_per_100km": "Fuel [L/100 km]",
    "avg_gap_m": "Average gap [m]",
    "leader_gap_max_m": "Leader's largest gap [m]",
    "leader_gap_median_m": "Leader's median gap [m]",
    "leader_ahead_of_hdv_max_m": "Leader ahead of the HDV, max [m]",
    "leader_beyond_band_pct": "Leader beyond the gap band [% of time]",
    "lane_changes": "Lane changes",
    "cut_ins": "Cut-ins",
    "safety_overrides": "Safety overrides",
    "sumo_overrides": "SUMO overrides",
    "time_behind_foreign_s": "Behind foreign vehicles [s]",
    "hdv_behind_cycle_max_m": "HDV behind its cycle, max [m]",
    "peak_power_kw": "Peak power [kW]",
    "power_limit_kw": "Power limit [kW]",
    "power_over_limit_s": "Beyond the limit [truck-s]",
    "traction_energy_kwh": "Traction energy [kWh]",
    "braking_energy_kwh": "Braking energy [kWh]",
    "accel_rms_mps2": "RMS acceleration [m/s²]",
    "sumo_driven": "Driven by",
    "constraint_violation_max_m": "Max soft violation [m]",
    "min_time_gap_platoon_s": "Min. time gap behind the V2V partner [s]",
    "min_time_gap_s": "Min. time gap [s]",
    "min_standstill_gap_m": "Min. standstill gap [m]",
    "moving_close_s": "Moving < 2 m [truck-s]",
    "below_safe_gap_s": "Below the safe gap [truck-s]",
    "min_ttc_s": "Min. TTC (SSM) [s]",
    "overrides_per_truck_10min": "Overrides per truck per 10 min, max",
    "baseline": "Against",
    "seeds": "Seeds (n)",
    "saving_l_pct": "Saving in litres [%]",
    "saving_per_100km_pct": "Saving per 100 km [%]",
    "diff_l_per_100km": "Difference [L/100 km]",
    "per_100km_at_95": "Per 100 km at 95 %",
}
_COUNT_FORMAT = "{:.0f}"
_FORMATS = {
    "duration_s": "{:.1f}",
    "collisions": _COUNT_FORMAT,
    "teleports": _COUNT_FORMAT,
    "solver_failures": _COUNT_FORMAT,
    "wall_time_s": "{:.1f}",
    "seed": "{:.0f}",
    "seeds": "{:.0f}",
    "peak_power_kw": "{:.0f}",
    "power_limit_kw": "{:.0f}",
    "power_over_limit_s": "{:.1f}",
    "traction_energy_kwh": "{:.1f}",
    "braking_energy_kwh": "{:.1f}",
    "accel_rms_mps2": "{:.3f}",
    "constraint_violation_max_m": "{:.3g}",
    "time_behind_foreign_s": "{:.1f}",
    "hdv_behind_cycle_max_m": "{:.1f}",
    "leader_gap_max_m": "{:.1f}",
    "leader_gap_median_m": "{:.1f}",
    "leader_ahead_of_hdv_max_m": "{:.1f}",
    "leader_beyond_band_pct": "{:.1f}",
}


def _spread(mean: float, low: float, high: float, pattern: str = "{:.2f}") -> str:
    if not math.isfinite(mean):
        return "–"
    if math.isfinite(low) and math.isfinite(high) and high > low:
        return f"{pattern.format(mean)} ({pattern.format(low)} to {pattern.format(high)})"
    return pattern.format(mean)


def _md(frame: pd.DataFrame, formats: Mapping[str, str] | None = None) -> str:
    shown = frame.copy()
    if "variant" in shown:
        shown["variant"] = shown["variant"].map(strategies.label)
    if "sumo_driven" in shown:
        shown["sumo_driven"] = shown["sumo_driven"].map(lambda d: "SUMO" if d else "controllers")
    return tables.markdown_table(shown, formats={**_FORMATS, **(formats or {})}, headers=_HEADERS)


def _fuel_md(summary: pd.DataFrame) -> str:
    trucks = sorted(
        (c for c in summary.columns if c.startswith("fuel_truck") and c.endswith("_l")),
        key=truck_number,
    )
    shown = summary[["variant", *trucks]].copy()
    for metric in SPREAD_METRICS:
        if (summary["runs"] > 1).any():
            shown[metric] = [
                _spread(m, lo, hi)
                for m, lo, hi in zip(
                    summary[metric], summary[f"{metric}_min"], summary[f"{metric}_max"], strict=True
                )
            ]
        else:
            shown[metric] = summary[metric]
    headers = {t: paper.truck_label(t[5:-2]) + " [L]" for t in trucks}
    shown = shown.rename(columns=headers)
    return _md(shown)


def _savings_md(intervals: pd.DataFrame) -> str:
    """One row per variant and baseline: n, the savings and the difference, each as the mean
    and its 95 % interval in brackets, and what the interval of the saving per 100 km says."""
    rows = []
    for row in intervals.to_dict("records"):
        shown: dict[str, Any] = {
            "variant": row["variant"],
            "baseline": strategies.label(row["baseline"]),
            "seeds": row["seeds"],
        }
        for stem, unit, _, _ in SAVING_INTERVALS:
            shown[f"{stem}{unit}"] = format_interval(
                interval_from_row(row, stem, unit), with_n=False
            )
        per_km = interval_from_row(row, "saving_per_100km", "_pct")
        shown["per_100km_at_95"] = AT_95[per_km.sign] if per_km.n > 1 else "–"
        rows.append(shown)
    columns = ["variant", "baseline", "seeds", *(f"{s}{u}" for s, u, _, _ in SAVING_INTERVALS)]
    return _md(pd.DataFrame(rows, columns=[*columns, "per_100km_at_95"]))


def _gaps_md(summary: pd.DataFrame) -> str:
    linf = sorted((c for c in summary.columns if c.startswith("linf_truck")), key=truck_number)
    shown = summary[
        [
            "variant",
            "avg_gap_m",
            "leader_gap_median_m",
            "leader_gap_max_m",
            "leader_beyond_band_pct",
            *linf,
        ]
    ]
    headers = {c: f"L-inf {paper.truck_label(c[5:-2])} [m]" for c in linf}
    return _md(shown.rename(columns=headers))


TRAFFIC_COLUMNS = (
    "leader_ahead_of_hdv_max_m",
    "lane_changes",
    "cut_ins",
    "safety_overrides",
    "sumo_overrides",
    "time_behind_foreign_s",
    "hdv_behind_cycle_max_m",
    "collisions",
    "teleports",
)
"""The traffic table's columns (means over the seeds)."""


ENERGY_COLUMNS = ("traction_energy_kwh", "braking_energy_kwh", "accel_rms_mps2")
"""The energy table's columns (means over the seeds)."""


POWER_COLUMNS = (
    "sumo_driven",
    "peak_power_kw",
    "power_limit_kw",
    "power_over_limit_s",
    "solver_failures",
    "constraint_violation_max_m",
)
"""The power table's columns."""


def _counts_formats(seeds: int) -> dict[str, str]:
    """Means of counts over several seeds keep one decimal."""
    pattern = "{:.1f}" if seeds > 1 else "{:.0f}"
    return {c: pattern for c in ("lane_changes", "cut_ins", "safety_overrides", "sumo_overrides")}


def study_markdown(
    spec: StudyReportSpec,
    table: pd.DataFrame,
    summary: pd.DataFrame,
    intervals: pd.DataFrame,
    findings: list[Finding],
    checks: list[dict[str, Any]],
    figs: Mapping[str, Mapping[str, str]],
) -> str:
    marks = {True: "yes", False: "**no**", None: "not evaluated"}
    seeds = table["seed"].nunique()
    out: list[str] = [f"# {spec.title}\n"]
    if spec.intro.strip():
        out.append(spec.intro.strip() + "\n")
    out.append(
        "Generated by `analysis.study_report.build_study_report` from the run folders below; "
        "every number is read from their `summary.json` and `trajectories.csv`. Savings are "
        "(fuel_baseline - fuel) / fuel_baseline x 100 against the baseline's run of the same "
        "cycle and seed, positive when the strategy burns less"
        + (
            f"; with {seeds} seeds, a fuel cell shows the mean over the seeds and, in "
            "brackets, their range, and a saving or difference the mean over the n seeds both "
            f"strategies ran and, in square brackets, its two-sided {CONFIDENCE_LABEL} confidence "
            "interval: Student's t with n - 1 degrees of freedom over the per-seed values, "
            "paired by seed (mean +- t x sd / sqrt(n))"
            if seeds > 1
            else ""
        )
        + ".\n"
    )
    out += ["## Findings\n", render(findings) or "- none\n"]
    out += [
        "## Checks\n",
        tables.markdown_table(
            pd.DataFrame(
                {
                    "Check": [c["check"] for c in checks],
                    "Holds": [marks[c["holds"]] for c in checks],
                    "Detail": [c["detail"] for c in checks],
                }
            )
        ),
    ]
    for cycle, part in summary.groupby("cycle", sort=False):
        saved = intervals[intervals["cycle"] == cycle]
        out.append(f"## Cycle {cycle}\n")
        out += ["### Fuel\n", _fuel_md(part)]
        out += [
            "### Savings against DMPC and IDM\n",
            "Each strategy against each baseline over the n seeds both ran: the saving in "
            "platoon litres and per 100 km (positive: less fuel) and the difference of the fuel "
            "per 100 km (strategy - baseline, negative: less fuel), each the mean over the "
            f"seeds with its {CONFIDENCE_LABEL} confidence interval in brackets (Student's t over "
            "the paired seeds; none for one seed). The last column: whether the interval of "
            "the saving per 100 km excludes zero.\n",
            _savings_md(saved),
        ]
        out += [
            "### Gaps and L-infinity norms of the spacing errors\n",
            "Average gap: over time and all trucks, the leader's included; the leader's "
            "largest gap is to whatever is ahead of it; L-inf: the largest |spacing error| of "
            "each follower over the steps it follows its platoon predecessor.\n",
            _gaps_md(part),
        ]
        out += [
            "### Safety\n",
            "The worst truck of each run (means over the seeds): the smallest time gap above "
            "5 m/s behind its V2V partner and behind anything, the smallest gap at standstill, "
            "the time moving with less than 2 m outside the 10 s after a cut-in, the time below "
            "the run's safe gap (`safe_gap_m`), the smallest TTC of SUMO's SSM device, and the "
            "safety overrides per truck per 10 minutes (docs/outputs.md, `safety` and `ssm`; "
            "docs/safety.md has the goals).\n",
            _md(part[["variant", *SAFETY_COLUMNS]]),
        ]
        out += [
            "### Energy\n",
            "Summed over the trucks and the steps: the traction energy (eq. 11's P where it is "
            "positive, at the step's mean acceleration), what the trucks brake away (-P x the "
            "driveline efficiency where P is negative: brakes and engine braking), and the "
            "trucks' RMS acceleration. The fuel of eq. 10 grows with the traction energy.\n",
            _md(part[["variant", *ENERGY_COLUMNS]]),
        ]
        if "traffic" in spec.sections:
            out += [
                "### Traffic\n",
                "Events per run (means over the seeds), the time the trucks spent behind "
                "foreign vehicles (summed over the trucks) and how far traffic held the HDV "
                "behind its cycle.\n",
                _md(part[["variant", *TRAFFIC_COLUMNS]], _counts_formats(seeds)),
            ]
        if "route" in spec.sections:
            out += [
                "### Engine power\n",
                "Peak tractive power of any truck by eq. 11 over a step, at its speed, drag "
                "and grade with the step's mean acceleration, and the truck-seconds beyond the "
                "limit, the trucks' `max_power_kw`, which our plant enforces and SUMO's "
                "car-following models do not know.\n",
                _md(part[["variant", *POWER_COLUMNS]]),
            ]
        fig = figs.get(str(cycle))
        if fig:
            caption = (
                f"Along the route ({cycle}, seed {fig['seed']}): elevation (integrated from the "
                "grade under the leader) where the road has a grade, the HDV's and each "
                "leader's speed, the leader's gap and the followers' mean gap."
            )
            out.append(f"![{caption}]({fig['route']})\n")
            out.append(
                f"![Fuel per 100 km by strategy ({cycle}; whiskers: range over the "
                f"seeds)]({fig['fuel']})\n"
            )
            if "savings" in fig:
                out.append(
                    f"![Saving per 100 km against DMPC and IDM by strategy ({cycle}; whiskers: "
                    f"{CONFIDENCE_LABEL} confidence interval over the paired seeds)]"
                    f"({fig['savings']})\n"
                )
    out += [
        "## Runs\n",
        _md(
            table[
                [
                    "cycle",
                    "seed",
                    "variant",
                    "run_dir",
                    "duration_s",
                    "truncated",
                    "collisions",
                    "teleports",
                    "solver_failures",
                    "wall_time_s",
                ]
            ]
        ),
    ]
    text = "\n".join(part.strip("\n") + "\n" for part in out)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return text
