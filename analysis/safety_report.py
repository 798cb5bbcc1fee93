"""The safety study's report (`platoon safety`): the margins of every run before and after the
road model, against the goals of issue 23, with the fuel beside them.

It reads what each run wrote: summary.json (its ``safety`` and ``ssm`` sections, the counts of
events) and, for the drafting the fuel depends on, the followers' drag coefficients in
trajectories.csv.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from analysis.confidence import (
    CONFIDENCE_LABEL,
    PairedInterval,
    format_interval,
    paired_difference,
    paired_saving_pct,
)
from analysis.runs import fuel_numbers, grid_place, safety_metrics, scored_fuel_params
from analysis.sweeps import read_results
from controllers.fuel import tractive_power_kw
from outputs.names import EVENTS, FIGURES_DIR, RESULTS_PARQUET, SUMMARY, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_text_atomic

SAFETY_MD = "safety.md"
SAFETY_CSV = "safety.csv"
SAFETY_PNG = "safety_gaps_fuel.png"
STANDSTILL_TOLERANCE_M = 0.005
"""A standstill gap meets 2 m to the table's two decimals: the layer keeps the model's 2 m to
within the plant's last step (a millimetre)."""


@dataclass(frozen=True)
class SafetyRun:
    """One run of the safety study and where it sits in its grid."""

    scenario: str
    seed: int
    strategy: str
    model: str
    """``before`` (the paper's laboratory on this road) or ``after`` (the road model)."""
    folder: str
    """Its run folder, relative to the study's folder."""

    @classmethod
    def from_folder(cls, folder: str) -> SafetyRun:
        """The run a folder of the study's grid, ``<scenario>/seed<seed>/<strategy>/<model>``,
        stands for.

        Raises
        ------
        RunFormatError
            When the folder is not of that form.
        """
        return cls(*grid_place(folder, "model"), folder)


@dataclass(frozen=True)
class Goal:
    """A goal of issue 23 on one column of the table."""

    column: str
    label: str
    target: str
    check: Any
    """Whether a value meets it."""

    def met(self, value: Any) -> bool:
        """None (or NaN) counts as met: the situation never occurred."""
        if value is None or (isinstance(value, float) and math.isnan(value)):
            return True
        return bool(self.check(value))


GOALS = (
    Goal("collisions", "collisions", "0", lambda v: v == 0),
    Goal(
        "min_time_gap_platoon_s",
        "min. time gap behind the V2V partner above 5 m/s [s]",
        ">= 0.3",
        lambda v: v >= 0.3,
    ),
    Goal(
        "min_standstill_gap_m",
        "min. standstill gap behind anything [m]",
        ">= 2.0",
        lambda v: v >= 2.0 - STANDSTILL_TOLERANCE_M,
    ),
    Goal(
        "moving_close_s",
        "moving with < 2 m, outside the 10 s after a cut-in [s]",
        "0",
        lambda v: v == 0,
    ),
    Goal(
        "min_ttc_outside_cut_ins_s",
        "min. TTC (SUMO's SSM) outside the 10 s after a cut-in [s]",
        ">= 1.5",
        lambda v: v >= 1.5,
    ),
    Goal(
        "overrides_per_truck_10min",
        "safety overrides per truck per 10 min, most of any truck",
        "<= 1",
        lambda v: v <= 1.0 + 1e-9,
    ),
)
INFO_COLUMNS = (
    ("min_standstill_gap_outside_cut_ins_m", "min. standstill gap outside cut-ins [m]"),
    ("overrides_outside_cut_ins_per_truck_10min", "overrides outside cut-ins per truck per 10 min"),
)
"""Beside the goals: the two that cut-ins decide, without the 10 s after a cut-in."""


def run_row(run: SafetyRun, folder: Path) -> dict[str, Any]:
    """One run's numbers (the columns of ``safety.csv``)."""
    summary = json.loads((folder / SUMMARY).read_text())
    trucks = list(summary["fuel_l"])[:-1]
    columns = ["index", "drag_coeff", "gap_m", "speed_mps", "accel_mps2", "grade", "pos_m"]
    frame = pd.read_csv(folder / TRAJECTORIES, usecols=columns)
    followers = frame[frame["index"] >= 1]
    nominal = float(frame.loc[frame["index"] == 0, "drag_coeff"].median())
    trucks_frame = frame[frame["index"] >= 0]
    power = tractive_power_kw(
        trucks_frame["speed_mps"].to_numpy(),
        trucks_frame["accel_mps2"].to_numpy(),
        trucks_frame["drag_coeff"].to_numpy(),
        trucks_frame["grade"].to_numpy(),
        scored_fuel_params(summary["config"]),
    )
    step_s = summary["duration_s"] / max(summary["steps"], 1)
    braked_kwh = float(np.maximum(-power, 0.0).sum()) * step_s / 3600.0
    travelled_km = float(sum(summary["distance_m"].values())) / 1000.0
    return {
        "scenario": run.scenario,
        "seed": run.seed,
        "strategy": run.strategy,
        "model": run.model,
        **fuel_numbers(summary),
        "collisions": summary["collisions"],
        **safety_metrics(summary),
        "safety_overrides": summary["safety_overrides"],
        "brake_limited_steps": summary["brake_limited_steps"],
        "cut_ins": summary["cut_ins"],
        "replans": summary["replans"],
        "sumo_overrides": summary["sumo_overrides"],
        "red_light_entries": summary["red_light_entries"],
        "splits": summary["splits"],
        "rejoins": summary["rejoins"],
        "follower_drag_ratio": float(followers["drag_coeff"].mean()) / nominal,
        "braking_kwh_per_100km": 100.0 * braked_kwh / travelled_km if travelled_km else math.nan,
        "mean_truck_gap_m": float(frame.loc[frame["index"] >= 0, "gap_m"].mean()),
        "trucks": len(trucks),  # fuel_l lists the trucks, then "total"
    }


def safety_table(runs: Sequence[SafetyRun], runs_dir: Path) -> pd.DataFrame:
    """One row per run, in the study's order."""
    return pd.DataFrame([run_row(run, runs_dir / run.folder) for run in runs])


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, str):
        return value
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer):
        return str(int(value))
    return f"{value:.{digits}f}"


def worst_over_seeds(group: pd.DataFrame, column: str) -> Any:
    """A group's worst value of a goal's column: the least of a minimum, the most otherwise."""
    if column not in group:
        return None
    values = [v for v in group[column] if v is not None and not pd.isna(v)]
    if not values:
        return None
    return min(values) if column.startswith("min_") else max(values)


def goals_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per scenario, strategy and model: each goal's worst value over the seeds."""
    rows = []
    for (scenario, strategy, model), group in table.groupby(
        ["scenario", "strategy", "model"], sort=False
    ):
        row: dict[str, Any] = {"scenario": scenario, "strategy": strategy, "model": model}
        if "collisions" in group:
            row["collisions"] = int(group["collisions"].sum())
        row.update(goal_values(group, row.get("collisions")))
        rows.append(row)
    return pd.DataFrame(rows)


def goal_values(group: pd.DataFrame, collisions: Any) -> dict[str, Any]:
    """A group of runs' worst value over the seeds of each goal but collisions (given), the
    goals met of ``GOALS``, and the worst of each of ``INFO_COLUMNS``."""
    values = {goal.column: worst_over_seeds(group, goal.column) for goal in GOALS[1:]}
    values["goals_met"] = sum(
        bool(goal.met(collisions if goal.column == "collisions" else values[goal.column]))
        for goal in GOALS
    )
    values.update({column: worst_over_seeds(group, column) for column, _ in INFO_COLUMNS})
    return values


def missed_worst_seed(group: pd.DataFrame, goal: Goal) -> int | None:
    """The seed of a group's worst value of ``goal`` where that value misses it (None: met)."""
    worst = worst_over_seeds(group, goal.column)
    if goal.met(worst):
        return None
    row = group.loc[group[goal.column].astype(float).sub(float(worst)).abs().idxmin()]
    return int(row["seed"])


def fuel_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and strategy: fuel per 100 km before and after (means over the seeds), and
    after against before paired by seed (``analysis.confidence``): the change [%] (minus the
    saving, positive: more fuel after) and the difference [L/100 km], each the mean over the
    ``seeds`` both ran with the ends of its 95 % interval (``_low``, ``_high``; NaN for one
    seed)."""
    rows = []
    for (scenario, strategy), group in table.groupby(["scenario", "strategy"], sort=False):
        before = group[group["model"] == "before"].set_index("seed")
        after = group[group["model"] == "after"].set_index("seed")
        change = paired_saving_pct(before["fuel_l_per_100km"], after["fuel_l_per_100km"]).negated()
        diff = paired_difference(before["fuel_l_per_100km"], after["fuel_l_per_100km"])
        rows.append(
            {
                "scenario": scenario,
                "strategy": strategy,
                "before_l_per_100km": float(before["fuel_l_per_100km"].mean()),
                "after_l_per_100km": float(after["fuel_l_per_100km"].mean()),
                "change_pct": change.mean,
                "change_low_pct": change.low,
                "change_high_pct": change.high,
                "diff_l_per_100km": diff.mean,
                "diff_low_l_per_100km": diff.low,
                "diff_high_l_per_100km": diff.high,
                "before_drag_ratio": float(before["follower_drag_ratio"].mean()),
                "after_drag_ratio": float(after["follower_drag_ratio"].mean()),
                "before_braking_kwh": float(before["braking_kwh_per_100km"].mean()),
                "after_braking_kwh": float(after["braking_kwh_per_100km"].mean()),
                "before_gap_m": float(before["mean_truck_gap_m"].mean()),
                "after_gap_m": float(after["mean_truck_gap_m"].mean()),
                "seeds": change.n,
            }
        )
    return pd.DataFrame(rows)


def _interval(row: Mapping[str, Any], stem: str, unit: str) -> PairedInterval:
    """An interval of ``fuel_table`` back from its row."""
    return PairedInterval(
        int(row["seeds"]), row[f"{stem}{unit}"], row[f"{stem}_low{unit}"], row[f"{stem}_high{unit}"]
    )


def _fuel_shown(fuel: pd.DataFrame) -> pd.DataFrame:
    """``fuel_table`` with the change and the difference as text: mean [low, high]."""
    shown = fuel.copy()
    records = fuel.to_dict("records")
    shown["change"] = [
        format_interval(_interval(r, "change", "_pct"), with_n=False) for r in records
    ]
    shown["diff"] = [
        format_interval(_interval(r, "diff", "_l_per_100km"), with_n=False) for r in records
    ]
    return shown


def _markdown(frame: pd.DataFrame, columns: Sequence[tuple[str, str]], digits: int = 2) -> str:
    header = "| " + " | ".join(label for _, label in columns) + " |"
    rule = "|" + "---|" * len(columns)
    lines = [header, rule]
    for row in frame.to_dict("records"):
        lines.append("| " + " | ".join(_fmt(row[c], digits) for c, _ in columns) + " |")
    return "\n".join(lines)


def _figure(table: pd.DataFrame, path: Path) -> None:
    figure = Figure(figsize=(10, 4))
    FigureCanvasAgg(figure)
    gaps, fuel = figure.add_subplot(1, 2, 1), figure.add_subplot(1, 2, 2)
    labels = []
    for k, ((scenario, strategy), group) in enumerate(
        table.groupby(["scenario", "strategy"], sort=False)
    ):
        labels.append(f"{scenario}\n{strategy}")
        for model, color, shift in (("before", "tab:red", -0.12), ("after", "tab:green", 0.12)):
            rows = group[group["model"] == model]
            gaps.scatter(
                np.full(len(rows), k + shift),
                rows["min_time_gap_platoon_s"].astype(float),
                color=color,
                label=model if k == 0 else None,
            )
            fuel.scatter(
                np.full(len(rows), k + shift),
                rows["fuel_l_per_100km"],
                color=color,
                label=model if k == 0 else None,
            )
    gaps.axhline(0.3, color="black", linestyle="--", linewidth=0.8)
    gaps.set_ylabel("min. time gap behind the V2V partner [s]")
    fuel.set_ylabel("platoon fuel [L/100 km]")
    for axes in (gaps, fuel):
        axes.set_xticks(range(len(labels)))
        axes.set_xticklabels(labels, fontsize=7)
        axes.legend(fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)


GOAL_COLUMNS = [
    ("scenario", "scenario"),
    ("strategy", "strategy"),
    ("model", "model"),
    *[(goal.column, f"{goal.label} ({goal.target})") for goal in GOALS],
    ("goals_met", f"goals met (of {len(GOALS)})"),
    *INFO_COLUMNS,
]
FUEL_COLUMNS = [
    ("scenario", "scenario"),
    ("strategy", "strategy"),
    ("before_l_per_100km", "before [L/100 km]"),
    ("after_l_per_100km", "after [L/100 km]"),
    ("seeds", "paired seeds (n)"),
    ("change", f"change, paired by seed [%] ({CONFIDENCE_LABEL} CI)"),
    ("diff", f"after - before [L/100 km] ({CONFIDENCE_LABEL} CI)"),
    ("before_drag_ratio", "followers' C_d/C_n before"),
    ("after_drag_ratio", "after"),
    ("before_braking_kwh", "braked before [kWh/100 km]"),
    ("after_braking_kwh", "after"),
    ("before_gap_m", "mean gap before [m]"),
    ("after_gap_m", "after [m]"),
]
CAUSE_COLUMNS = [
    ("scenario", "scenario"),
    ("seed", "seed"),
    ("strategy", "strategy"),
    ("model", "model"),
    ("safety_overrides", "overrides"),
    ("overrides_outside_cut_ins", "of them outside cut-ins"),
    ("cut_ins", "cut-ins"),
    ("brake_limited_steps", "steps braked at the brakes' limit"),
    ("below_safe_gap_s", "truck-s below the safe gap"),
    ("min_standstill_gap_outside_cut_ins_m", "min. standstill gap outside cut-ins [m]"),
    ("min_ttc_s", "min. TTC [s]"),
    ("replans", "plans off the schedule"),
    ("sumo_overrides", "SUMO overrides"),
    ("red_light_entries", "entries on red"),
    ("splits", "splits"),
    ("rejoins", "rejoins"),
]


def _findings(goals: pd.DataFrame, fuel: pd.DataFrame, table: pd.DataFrame) -> str:
    after, before = goals[goals["model"] == "after"], goals[goals["model"] == "before"]
    n = len(GOALS)
    lines = [
        f"- Goals met, of {n} per scenario and strategy: before "
        + ", ".join(f"{r.scenario}/{r.strategy} {r.goals_met}" for r in before.itertuples())
        + "; after "
        + ", ".join(f"{r.scenario}/{r.strategy} {r.goals_met}" for r in after.itertuples())
        + ".",
    ]
    for goal in GOALS:
        missed = [
            f"{r.scenario}/{r.strategy}"
            for r in after.itertuples()
            if not goal.met(getattr(r, goal.column))
        ]
        if missed:
            lines.append(f"- After, missed: {goal.label} ({goal.target}) on {', '.join(missed)}.")
    rows = table[table["model"] == "after"]
    total, outside = rows["safety_overrides"].sum(), rows["overrides_outside_cut_ins"].sum()
    if total:
        lines.append(
            f"- After, {int(total)} safety overrides over {len(rows)} runs, {int(outside)} of them "
            "outside "
            "the 10 s after a cut-in ahead of the truck or of a truck ahead of it."
        )
    change = fuel["change_pct"]
    braked_before, braked_after = (
        fuel["before_braking_kwh"].mean(),
        fuel["after_braking_kwh"].mean(),
    )
    changes = [_interval(r, "change", "_pct") for r in fuel.to_dict("records")]
    signs = [c.sign for c in changes if c.n > 1]
    confidence = (
        f"; the {CONFIDENCE_LABEL} confidence interval over the paired seeds (Student's t) "
        f"lies above zero for {signs.count(1)}, below zero for {signs.count(-1)} and includes "
        f"zero for {signs.count(0)} of {len(signs)}"
        if signs
        else ""
    )
    lines.append(
        f"- Fuel per 100 km after against before, paired by seed: {change.mean():+.1f} % on "
        f"average ({change.min():+.1f} % to {change.max():+.1f} % over scenarios and "
        f"strategies{confidence}). "
        "Two effects pull apart: the followers draft less at the larger gaps (their mean "
        f"C_d/C_n {fuel['before_drag_ratio'].mean():.3f} before, "
        f"{fuel['after_drag_ratio'].mean():.3f} after), and the trucks brake away "
        f"{braked_before:.0f} kWh per 100 km before, {braked_after:.0f} after (the energy of "
        "eq. 11's negative power, every truck)."
    )
    return "\n".join(lines)


CONTEXT_S = 10.0
"""The worst case of a missed goal is shown with the events of this long before it [s]."""
EVENT_CONTEXT_KINDS = (
    "cut_in",
    "cut_out",
    "lane_change",
    "split",
    "rejoin",
    "safety_override",
    "sumo_override",
    "red_light",
)
"""The events that say what a truck was doing before its worst moment."""


def _worst_moment(folder: Path, column: str) -> tuple[str, float, float] | None:
    """The truck, time [s] and value of a run's worst moment on a goal's column, read from its
    trajectories (time gaps, standstill gaps) or events (SUMO's TTC conflicts)."""
    frame = pd.read_csv(
        folder / TRAJECTORIES,
        usecols=["time_s", "vehicle_id", "index", "speed_mps", "gap_m", "predecessor_id"]
        + ["follow_mode"],
    )
    trucks = frame[frame["index"] >= 0]
    if column == "min_time_gap_platoon_s":
        partner = trucks["vehicle_id"].map(
            lambda v: "hdv" if v == "truck0" else f"truck{int(v[5:]) - 1}"
        )
        rows = trucks[
            (trucks["speed_mps"] > 5.0)
            & (trucks["follow_mode"] == "platoon")
            & (trucks["predecessor_id"] == partner)
        ]
        values = rows["gap_m"] / rows["speed_mps"]
    elif column == "min_standstill_gap_m":
        rows = trucks[trucks["speed_mps"] < 0.1]
        values = rows["gap_m"]
    elif column == "min_ttc_outside_cut_ins_s":
        events = pd.read_csv(folder / EVENTS)
        ttc = events[events["kind"] == "ttc"]
        if ttc.empty:
            return None
        values = ttc["detail"].str.extract(r"TTC ([0-9.]+) s")[0].astype(float)
        best = values.idxmin()
        row = ttc.loc[best]
        return str(row["vehicle_id"]), float(row["time_s"]), float(values.loc[best])
    else:
        return None
    values = values.dropna()
    if values.empty:
        return None
    best = values.idxmin()
    return str(rows.loc[best, "vehicle_id"]), float(rows.loc[best, "time_s"]), float(values[best])


MOMENT_GOALS = ("min_time_gap_platoon_s", "min_standstill_gap_m", "min_ttc_outside_cut_ins_s")
"""The goals whose worst moment a run's files locate (``worst_moment_row``)."""


def worst_moment_row(goal: Goal, folder: Path, run_name: str) -> dict[str, Any] | None:
    """Where a run (its ``folder``, named ``run_name``) has its worst value of ``goal``: the
    truck, the time and the value, and the events of the truck and of its V2V partner ahead in
    the ``CONTEXT_S`` before it; None where the files do not locate it."""
    moment = _worst_moment(folder, goal.column)
    if moment is None:
        return None
    truck, time_s, value = moment
    events = pd.read_csv(folder / EVENTS)
    ahead = "hdv" if truck == "truck0" else f"truck{int(truck[5:]) - 1}"
    before = events[
        events["vehicle_id"].isin((truck, ahead))
        & (events["time_s"] > time_s - CONTEXT_S)
        & (events["time_s"] <= time_s + 0.05)
        & events["kind"].isin(EVENT_CONTEXT_KINDS)
    ]
    context = "; ".join(
        f"{t:.1f} s {vid} {kind} ({detail})"
        for t, vid, kind, detail in zip(
            before["time_s"],
            before["vehicle_id"],
            before["kind"],
            before["detail"],
            strict=True,
        )
    )
    return {
        "goal": f"{goal.label} ({goal.target})",
        "run": run_name,
        "truck": truck,
        "time_s": time_s,
        "value": value,
        "before": context or "none",
    }


WORST_CASE_COLUMNS = ["goal", "run", "truck", "time_s", "value", "before"]


def worst_cases(table: pd.DataFrame, runs: Sequence[SafetyRun], runs_dir: Path) -> pd.DataFrame:
    """For every goal the road model misses on a scenario and strategy: the run, truck and time
    of the worst value, and the events of the truck and of its V2V partner ahead in the
    ``CONTEXT_S`` before it."""
    by_key = {(r.scenario, r.seed, r.strategy, r.model): r for r in runs}
    after = table[table["model"] == "after"]
    out = []
    for goal in GOALS:
        if goal.column not in MOMENT_GOALS:
            continue
        for (scenario, strategy), group in after.groupby(["scenario", "strategy"], sort=False):
            seed = missed_worst_seed(group, goal)
            if seed is None:
                continue
            run = by_key[(scenario, seed, strategy, "after")]
            found = worst_moment_row(goal, runs_dir / run.folder, run.folder)
            if found is not None:
                out.append(found)
    return pd.DataFrame(out, columns=WORST_CASE_COLUMNS)


WORST_COLUMNS = [
    ("goal", "goal missed"),
    ("run", "run"),
    ("truck", "truck"),
    ("time_s", "time [s]"),
    ("value", "value"),
    ("before", f"its and its V2V partner's events in the {CONTEXT_S:g} s before"),
]


def build_safety_report(
    runs: Sequence[SafetyRun],
    runs_dir: Path,
    report_dir: Path,
    figures_subdir: str,
    stamp: str,
) -> Path:
    """Write ``report_dir/safety.md`` (and its figure under ``report_dir/figures_subdir``) from
    the runs in ``runs_dir``; ``runs_dir/safety.csv`` gets one row per run."""
    table = safety_table(runs, runs_dir)
    write_csv_atomic(table, runs_dir / SAFETY_CSV)
    goals, fuel = goals_table(table), fuel_table(table)
    _figure(table, report_dir / figures_subdir / SAFETY_PNG)
    seeds = sorted(table["seed"].unique())
    figure = f"{figures_subdir}/{SAFETY_PNG}"
    text = f"""# Safety on real roads: before and after the safe-gap model

{stamp}
The platoon on the shipped motorway (US06) and the arterial (UDDS, a light every 400 m), seeds
{", ".join(str(s) for s in seeds)}, each strategy with the project's controllers twice:
**before**, with the paper's laboratory on these roads (`--safety-model paper --spacing
constant`: 5 m between the trucks and 5-45 m behind the HDV, a safety layer that reacts one step
late and keeps 0.5 m at standstill, no safe gap in the plans, SUMO stopping the trucks at red
lights), and **after**, with the roads' defaults (the time-gap policy, 3 m + 0.6 s v between
trucks and 5 m + 2 s v behind anything else, and the safe-gap model of `controllers/safety.py`
kept by the plans and by the safety layer; docs/choices.md). The goals are issue 23's; a goal
column shows the worst value over the seeds. "-": the situation never occurred.

## Goals

{_markdown(goals, GOAL_COLUMNS)}

## Fuel

{_markdown(_fuel_shown(fuel), FUEL_COLUMNS, digits=3)}

![Minimum time gaps behind the V2V partner and fuel per run, before and after]({figure})

## What the numbers say

{_findings(goals, fuel, table)}

## Where the missed goals come from

Each goal the road model misses, at its worst moment over the seeds: the run, the truck, the
time, and the events of that truck and of its V2V partner ahead in the {CONTEXT_S:g} s before
(`events.csv`). A cut-in is a
vehicle of the traffic that changed into the gap ahead of the truck; a `sumo_override` is SUMO's
own check (its right of way at a junction, or its lane-change merge at a lane end).

{_markdown(worst_cases(table, runs, runs_dir), WORST_COLUMNS)}

## Every run

{_markdown(table, CAUSE_COLUMNS)}

Columns: what `summary.json` of each run says (`safety`, `ssm` and the event counts,
docs/outputs.md), summed over its trucks where it counts; the whole table, with the fuel and the
drag, is `safety.csv` in the study's folder.
"""
    target = report_dir / SAFETY_MD
    write_text_atomic(text, target)
    return target


def is_safety_study(folder: str | Path) -> bool:
    """True when a folder holds a safety study: its ``safety.csv`` and ``results.parquet``."""
    return (Path(folder) / SAFETY_CSV).is_file() and (Path(folder) / RESULTS_PARQUET).is_file()


def rebuild_safety_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_safety_report`` again from a safety study's folder, without simulating: the runs
    in the order of its ``results.parquet``, where they sit in the grid from their folders;
    ``safety.csv`` is written again into the study's folder, the report and its figure into
    ``out_dir``.

    Raises
    ------
    ValueError
        When the results table is missing or a run folder is not of the grid's form.
    """
    folder = Path(folder)
    runs = [SafetyRun.from_folder(d) for d in read_results(folder)["run_dir"]]
    return build_safety_report(runs, folder, Path(out_dir), FIGURES_DIR, stamp)
