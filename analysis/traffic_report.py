"""The traffic study's report (`platoon traffic`): eco-traffic against every baseline on the
shipped motorway, the arterial and the hilly road in traffic, paired by seed with 95 %
confidence intervals, beside the trucks' safety goals (issue 23's) and the platoon's cohesion.

It reads each run's summary.json (fuel per 100 km, the ``safety`` and ``ssm`` sections) and its
trajectories.csv (the followers' ``follow_mode``, the trucks' power).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from scipy import stats

from analysis import strategies as names
from analysis.confidence import (
    CONFIDENCE,
    CONFIDENCE_LABEL,
    PairedInterval,
    format_interval,
    paired_difference,
    paired_saving_pct,
    t_interval,
)
from analysis.runs import (
    RunFormatError,
    fuel_numbers,
    read_summary_json,
    safety_metrics,
    scored_fuel_params,
)
from analysis.safety_report import (
    GOALS,
    INFO_COLUMNS,
    MOMENT_GOALS,
    WORST_CASE_COLUMNS,
    goal_values,
    missed_worst_seed,
    worst_moment_row,
)
from analysis.study_metrics import step_power_kw, traction_and_braking_kwh
from analysis.sweeps import read_results
from analysis.tables import markdown_table
from controllers.platoon import ECO_TRAFFIC
from outputs.names import FIGURES_DIR, RESULTS_PARQUET, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_text_atomic

TRAFFIC_MD = "traffic.md"
TRAFFIC_CSV = "traffic.csv"
TRAFFIC_PNG = "traffic_savings.png"
CANDIDATE = ECO_TRAFFIC
"""The strategy the study is about."""
PLATOON_MODE = "platoon"
"""``follow_mode`` of a truck behind its V2V predecessor (docs/outputs.md)."""
COHESION_GOAL = 0.8
"""Share of the followers' time in platoon mode the candidate must keep (the issue's 80 %)."""


@dataclass(frozen=True)
class TrafficRun:
    """One run of the traffic study and where it sits in its grid."""

    scenario: str
    seed: int
    variant: str
    """The strategy, or an ablation of eco-traffic (``studies.traffic.ABLATIONS``)."""
    folder: str
    """Its run folder, relative to the study's folder: ``<scenario>/seed<seed>/<variant>``."""

    @classmethod
    def from_folder(cls, folder: str) -> TrafficRun:
        """The run a folder of the study's grid stands for; ``RunFormatError`` otherwise."""
        parts = folder.split("/")
        if len(parts) != 3 or not parts[1].startswith("seed") or not parts[1][4:].isdigit():
            raise RunFormatError(f"run folder {folder!r} is not <scenario>/seed<seed>/<variant>")
        return cls(parts[0], int(parts[1][4:]), parts[2], folder)


BUCKETS = ("leader", "follower_platoon", "follower_foreign", "follower_other")
"""Where a truck's fuel is split: the leader, and the followers by what they follow: their V2V
predecessor (``platoon``), a vehicle of the traffic that cut in (``foreign``), anything else (a
lane end, a red light, the predecessor over a degraded link)."""


def _buckets(trucks: pd.DataFrame) -> pd.Series:
    follower = trucks["follow_mode"].map(
        lambda mode: f"follower_{mode}" if mode in (PLATOON_MODE, "foreign") else "follower_other"
    )
    return follower.where(trucks["index"] >= 1, "leader")


def _trajectory_numbers(folder: Path, summary: dict[str, Any]) -> dict[str, float]:
    """The followers' share of time in platoon mode, the trucks' traction and braking energy
    per 100 km (``analysis.study_metrics``: eq. 11's P at each step's start speed with the
    step's mean acceleration), their mean speed, and the
    fuel per 100 km and share of the distance of each of ``BUCKETS``."""
    columns = ["time_s", "vehicle_id", "index", "follow_mode", "speed_mps", "drag_coeff"]
    frame = pd.read_csv(folder / TRAJECTORIES, usecols=[*columns, "grade", "fuel_l"])
    trucks = frame[frame["index"] >= 0]
    followers = trucks[trucks["index"] >= 1]
    share = float((followers["follow_mode"] == PLATOON_MODE).mean()) if len(followers) else 1.0
    fuel = scored_fuel_params(summary["config"])
    step_s = summary["duration_s"] / max(summary["steps"], 1)
    traction_kwh, braking_kwh = traction_and_braking_kwh(step_power_kw(trucks, fuel), step_s, fuel)
    travelled_km = float(sum(summary["distance_m"].values())) / 1000.0
    per_100km = 100.0 / travelled_km if travelled_km else math.nan
    split = (
        pd.DataFrame(
            {
                "bucket": _buckets(trucks),
                # What each step burnt: the step's rise of the truck's cumulative fuel.
                "fuel_l": trucks.groupby("vehicle_id")["fuel_l"].diff().fillna(trucks["fuel_l"]),
                "km": trucks["speed_mps"] * step_s / 1000.0,
            }
        )
        .groupby("bucket")[["fuel_l", "km"]]
        .sum()
    )
    total_km = float(split["km"].sum())
    by_bucket: dict[str, float] = {}
    for bucket in BUCKETS:
        km = float(split["km"].get(bucket, 0.0))
        litres = float(split["fuel_l"].get(bucket, 0.0))
        by_bucket[f"fuel_l_per_100km_{bucket}"] = 100.0 * litres / km if km > 0 else math.nan
        by_bucket[f"distance_share_{bucket}"] = km / total_km if total_km > 0 else math.nan
    return {
        "platoon_share": share,
        "traction_kwh_per_100km": traction_kwh * per_100km,
        "braking_kwh_per_100km": braking_kwh * per_100km,
        "mean_speed_mps": float(trucks["speed_mps"].mean()),
        **by_bucket,
    }


def run_row(run: TrafficRun, folder: Path) -> dict[str, Any]:
    """One run's numbers (the columns of ``traffic.csv``)."""
    summary = read_summary_json(folder)
    return {
        "scenario": run.scenario,
        "seed": run.seed,
        "variant": run.variant,
        **fuel_numbers(summary),
        "collisions": summary["collisions"],
        "teleports": summary["teleports"],
        "cut_ins": summary["cut_ins"],
        "safety_overrides": summary["safety_overrides"],
        **safety_metrics(summary),
        **_trajectory_numbers(folder, summary),
    }


def traffic_table(runs: Sequence[TrafficRun], runs_dir: Path) -> pd.DataFrame:
    """One row per run, in the study's order."""
    return pd.DataFrame([run_row(run, runs_dir / run.folder) for run in runs])


def _per_seed(table: pd.DataFrame, scenario: str, variant: str, column: str) -> pd.Series:
    rows = table[(table["scenario"] == scenario) & (table["variant"] == variant)]
    return rows.set_index("seed")[column]


def strategies_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and variant: the fuel per 100 km over the seeds, the distance, the
    followers' share in platoon mode, the energies and each safety goal's worst value."""
    rows = []
    for (scenario, variant), group in table.groupby(["scenario", "variant"], sort=False):
        row: dict[str, Any] = {
            "scenario": scenario,
            "variant": variant,
            "seeds": len(group),
            "fuel": t_interval(group["fuel_l_per_100km"]),
            "distance_km": float(group["distance_km"].mean()),
            "platoon_share": float(group["platoon_share"].mean()),
            "traction_kwh_per_100km": float(group["traction_kwh_per_100km"].mean()),
            "braking_kwh_per_100km": float(group["braking_kwh_per_100km"].mean()),
            **{
                column: float(group[column].mean()) if column in group else math.nan
                for bucket in BUCKETS
                for column in (f"fuel_l_per_100km_{bucket}", f"distance_share_{bucket}")
            },
            "collisions": int(group["collisions"].sum()),
            "teleports": int(group["teleports"].sum()),
        }
        row.update(goal_values(group, row["collisions"]))
        rows.append(row)
    return pd.DataFrame(rows)


def versus_table(table: pd.DataFrame, candidate: str = CANDIDATE) -> pd.DataFrame:
    """Per scenario, the candidate against every other variant, paired by seed: the difference
    of the fuel per 100 km (candidate - other, negative: the candidate burns less) and the
    saving in % (positive: less), each with its interval; ``beats`` when the difference's whole
    interval is below zero."""
    rows = []
    for scenario in dict.fromkeys(table["scenario"]):
        mine = _per_seed(table, scenario, candidate, "fuel_l_per_100km")
        if mine.empty:
            continue
        variants = table.loc[table["scenario"] == scenario, "variant"]
        for other in dict.fromkeys(variants):
            if other == candidate:
                continue
            theirs = _per_seed(table, scenario, other, "fuel_l_per_100km")
            difference = paired_difference(theirs, mine)
            per_seed = (mine - theirs).dropna()
            rows.append(
                {
                    "scenario": scenario,
                    "against": other,
                    "difference": difference,
                    "spread": float(per_seed.std(ddof=1)) if len(per_seed) > 1 else math.nan,
                    "saving": paired_saving_pct(theirs, mine),
                    "beats": difference.n >= 2 and difference.high < 0.0,
                    "less_in_seeds": int(((mine - theirs).dropna() < 0).sum()),
                }
            )
    return pd.DataFrame(rows)


def seeds_to_show(mean: float, spread: float, confidence: float = CONFIDENCE) -> int | None:
    """Seeds a paired interval needs to lie on one side of zero when the per-seed differences
    have this mean and standard deviation: the least n with t_{(1 + c) / 2, n - 1} s / sqrt(n)
    < |mean| (None for a mean of zero or the wrong sign: no number of seeds shows a saving)."""
    if not mean < 0.0 or not math.isfinite(spread):
        return None
    for n in range(2, 100_000):
        if stats.t.ppf(0.5 + confidence / 2.0, n - 1) * spread / math.sqrt(n) < -mean:
            return n
    return None


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer):
        return str(int(value))
    return f"{value:.{digits}f}"


def _cell(interval: PairedInterval, pattern: str = "{:+.2f}") -> str:
    return format_interval(interval, pattern, with_n=False)


def _strategies_markdown(strategies: pd.DataFrame, scenario: str) -> str:
    rows = strategies[strategies["scenario"] == scenario]
    shown = pd.DataFrame(
        {
            "strategy": [names.label(v) for v in rows["variant"]],
            "fuel [L/100 km]": [_cell(i, "{:.2f}") for i in rows["fuel"]],
            "distance [km]": [_fmt(v) for v in rows["distance_km"]],
            "followers in platoon mode [%]": [_fmt(100 * v, 1) for v in rows["platoon_share"]],
            "traction [kWh/100 km]": [_fmt(v, 1) for v in rows["traction_kwh_per_100km"]],
            "braked [kWh/100 km]": [_fmt(v, 1) for v in rows["braking_kwh_per_100km"]],
            **{
                f"{goal.label} ({goal.target})": [_fmt(v) for v in rows[goal.column]]
                for goal in GOALS[1:]
            },
            "collisions": [_fmt(v) for v in rows["collisions"]],
            f"safety goals met (of {len(GOALS)})": [_fmt(v) for v in rows["goals_met"]],
            **{label: [_fmt(v) for v in rows[column]] for column, label in INFO_COLUMNS},
        }
    )
    return markdown_table(shown)


BUCKET_LABELS = {
    "leader": "leader",
    "follower_platoon": "followers behind their V2V predecessor",
    "follower_foreign": "followers behind a vehicle that cut in",
    "follower_other": "followers behind anything else (lane end, red light, degraded link)",
}


def _buckets_markdown(strategies: pd.DataFrame, scenario: str) -> str:
    rows = strategies[strategies["scenario"] == scenario]
    shown = pd.DataFrame(
        {
            "strategy": [names.label(v) for v in rows["variant"]],
            **{
                f"{label} [L/100 km (share of the distance)]": [
                    "-" if math.isnan(fuel) else f"{fuel:.1f} ({100 * share:.0f} %)"
                    for fuel, share in zip(
                        rows[f"fuel_l_per_100km_{bucket}"],
                        rows[f"distance_share_{bucket}"],
                        strict=True,
                    )
                ]
                for bucket, label in BUCKET_LABELS.items()
            },
        }
    )
    return markdown_table(shown)


def safety_misses(
    table: pd.DataFrame, runs: Sequence[TrafficRun], runs_dir: Path, candidate: str = CANDIDATE
) -> pd.DataFrame:
    """For every safety goal the candidate misses on a road: its worst run's truck, time and
    value, and the events before (``analysis.safety_report.worst_moment_row``)."""
    by_key = {(r.scenario, r.seed, r.variant): r for r in runs}
    out = []
    for scenario, group in table[table["variant"] == candidate].groupby("scenario", sort=False):
        for goal in GOALS:
            if goal.column not in MOMENT_GOALS:
                continue
            seed = missed_worst_seed(group, goal)
            if seed is None:
                continue
            run = by_key[(scenario, seed, candidate)]
            found = worst_moment_row(goal, runs_dir / run.folder, run.folder)
            if found is not None:
                out.append(found)
    return pd.DataFrame(out, columns=WORST_CASE_COLUMNS)


def _misses_markdown(misses: pd.DataFrame) -> str:
    if misses.empty:
        return "Eco-traffic meets every safety goal whose moment a run's files locate.\n"
    shown = misses.assign(
        time_s=[f"{t:.1f}" for t in misses["time_s"]],
        value=[f"{v:.2f}" for v in misses["value"]],
    )
    return markdown_table(
        shown,
        headers={
            "time_s": "time [s]",
            "before": "its and its V2V partner's events in the 10 s before",
        },
    )


def _versus_markdown(versus: pd.DataFrame, scenario: str) -> str:
    rows = versus[versus["scenario"] == scenario]
    shown = pd.DataFrame(
        {
            "against": [names.label(v) for v in rows["against"]],
            "difference [L/100 km]": [_cell(i) for i in rows["difference"]],
            "saving [%]": [_cell(i, "{:+.1f}") for i in rows["saving"]],
            "seeds with less fuel": [
                f"{k} of {i.n}"
                for k, i in zip(rows["less_in_seeds"], rows["difference"], strict=True)
            ],
            f"less at {CONFIDENCE_LABEL}": [_fmt(bool(v)) for v in rows["beats"]],
        }
    )
    return markdown_table(shown)


def _figure(versus: pd.DataFrame, path: Path) -> None:
    """The candidate's paired saving per 100 km against each baseline, per scenario, with the
    95 % intervals."""
    scenarios = list(dict.fromkeys(versus["scenario"]))
    figure = Figure(figsize=(4.0 * max(len(scenarios), 1), 3.6))
    FigureCanvasAgg(figure)
    for k, scenario in enumerate(scenarios):
        axes = figure.add_subplot(1, len(scenarios), k + 1)
        rows = versus[versus["scenario"] == scenario]
        savings = list(rows["saving"])
        means = [i.mean for i in savings]
        low = [i.mean - i.low if math.isfinite(i.low) else 0.0 for i in savings]
        high = [i.high - i.mean if math.isfinite(i.high) else 0.0 for i in savings]
        x = np.arange(len(savings))
        colors = [names.color(v, j) for j, v in enumerate(rows["against"])]
        axes.bar(x, means, 0.7, color=colors)
        axes.errorbar(x, means, yerr=[low, high], fmt="none", ecolor="black", capsize=3)
        axes.axhline(0.0, color="grey", linewidth=0.8)
        labels = [names.label(v) for v in rows["against"]]
        axes.set_xticks(x, labels, rotation=35, ha="right", fontsize=8)
        axes.set_title(scenario)
        axes.set_ylabel(f"{names.label(CANDIDATE)}'s saving per 100 km [%]")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)


def acceptance(strategies: pd.DataFrame, versus: pd.DataFrame) -> pd.DataFrame:
    """Per scenario, the issue's acceptance for the candidate: less fuel than every baseline at
    95 % (which it misses against; its own ablations are no baselines), the safety goals, the
    cohesion."""
    rows = []
    for scenario in dict.fromkeys(versus["scenario"]):
        against = versus[
            (versus["scenario"] == scenario) & ~versus["against"].str.startswith(CANDIDATE)
        ]
        me = strategies[
            (strategies["scenario"] == scenario) & (strategies["variant"] == CANDIDATE)
        ].iloc[0]
        missed = [
            names.label(v)
            for v, b in zip(against["against"], against["beats"], strict=True)
            if not b
        ]
        rows.append(
            {
                "scenario": scenario,
                "beats_every_baseline": not missed,
                "not_beaten": ", ".join(missed) or "-",
                "safety_goals_met": f"{me['goals_met']} of {len(GOALS)}",
                "platoon_share": me["platoon_share"],
                "cohesion_met": me["platoon_share"] >= COHESION_GOAL,
            }
        )
    return pd.DataFrame(rows)


def _acceptance_markdown(accepted: pd.DataFrame) -> str:
    shown = pd.DataFrame(
        {
            "scenario": list(accepted["scenario"]),
            f"less fuel than every other strategy at {CONFIDENCE_LABEL}": [
                _fmt(bool(v)) for v in accepted["beats_every_baseline"]
            ],
            "not shown against": list(accepted["not_beaten"]),
            "safety goals met": list(accepted["safety_goals_met"]),
            "followers in platoon mode [%] (>= 80)": [
                _fmt(100 * v, 1) for v in accepted["platoon_share"]
            ],
            "cohesion met": [_fmt(bool(v)) for v in accepted["cohesion_met"]],
        }
    )
    return markdown_table(shown)


def _findings(strategies: pd.DataFrame, versus: pd.DataFrame) -> str:
    lines = []
    for scenario in dict.fromkeys(strategies["scenario"]):
        rows = strategies[strategies["scenario"] == scenario]
        order = sorted(zip(rows["variant"], rows["fuel"], strict=True), key=lambda r: r[1].mean)
        ranking = ", ".join(f"{names.label(v)} {i.mean:.1f}" for v, i in order)
        text = f"**{scenario}.** Mean fuel per 100 km over the seeds, from the least: {ranking}."
        against = versus[versus["scenario"] == scenario]
        if len(against):
            beaten = [
                names.label(v)
                for v, b in zip(against["against"], against["beats"], strict=True)
                if b
            ]
            open_ = [
                f"{names.label(v)} ({_cell(i)} L/100 km)"
                for v, i, b in zip(
                    against["against"], against["difference"], against["beats"], strict=True
                )
                if not b
            ]
            text += (
                f" {names.label(CANDIDATE)} burns less at {CONFIDENCE_LABEL} than: "
                f"{', '.join(beaten) or 'none'}"
            )
            text += f"; not shown against: {', '.join(open_)}." if open_ else "."
            for v, i, spread in zip(
                against["against"], against["difference"], against["spread"], strict=True
            ):
                if v.startswith(CANDIDATE) or i.n < 2 or i.high < 0.0:
                    continue
                needed = seeds_to_show(i.mean, spread)
                text += (
                    f" Against {names.label(v)} the per-seed differences spread by "
                    f"{spread:.1f} L/100 km (standard deviation over {i.n} seeds): "
                    + (
                        f"at the mean difference of {i.mean:+.2f} L/100 km an interval below zero "
                        f"would take about {needed} seeds."
                        if needed
                        else "eco-traffic does not burn less on average."
                    )
                )
        lines.append(text)
    return "\n\n".join(lines) + "\n"


def build_traffic_report(
    runs: Sequence[TrafficRun],
    runs_dir: Path,
    report_dir: Path,
    figures_subdir: str,
    stamp: str,
    notes: str = "",
) -> Path:
    """Write ``report_dir/traffic.md`` (and its figure under ``report_dir/figures_subdir``) from
    the runs in ``runs_dir``; ``runs_dir/traffic.csv`` gets one row per run. ``notes``: the
    study's own paragraph (what it ran, on which roads)."""
    table = traffic_table(runs, runs_dir)
    write_csv_atomic(table, runs_dir / TRAFFIC_CSV)
    strategies = strategies_table(table)
    versus = versus_table(table)
    _figure(versus, report_dir / figures_subdir / TRAFFIC_PNG)
    sections = []
    for scenario in dict.fromkeys(table["scenario"]):
        seeds = sorted(table.loc[table["scenario"] == scenario, "seed"].unique())
        sections.append(
            f"## {scenario} ({len(seeds)} seeds, {seeds[0]}-{seeds[-1]})\n\n"
            f"{_strategies_markdown(strategies, scenario)}\n"
            f"{names.label(CANDIDATE)} against each, paired by seed:\n\n"
            f"{_versus_markdown(versus, scenario)}\n"
            "Where the fuel goes: the trucks' fuel per 100 km split by what each truck follows "
            "(means over the seeds; in brackets the share of the trucks' distance):\n\n"
            f"{_buckets_markdown(strategies, scenario)}"
        )
    accepted = acceptance(strategies, versus) if len(versus) else pd.DataFrame()
    misses = safety_misses(table, runs, runs_dir)
    text = f"""# Winning in real traffic: eco-traffic against every baseline

{stamp}
{notes}
Fuel cells: the mean over the seeds and, in brackets, its {CONFIDENCE_LABEL} confidence
interval (Student's t). Differences and savings are paired by seed (the same traffic): per
seed, eco-traffic's fuel per 100 km minus the other's (negative: eco-traffic burns less), and
the saving (other - eco-traffic) / other x 100 %. The safety columns are the worst over the
seeds, against issue 23's goals (docs/safety.md); followers in platoon mode is the share of the
followers' recorded steps with `follow_mode` = platoon (behind their V2V predecessor).

## Acceptance

{_acceptance_markdown(accepted) if len(accepted) else "No eco-traffic runs."}
## Where eco-traffic misses a safety goal

Each safety goal eco-traffic misses on a road, at its worst moment over the seeds:

{_misses_markdown(misses)}
## Findings

{_findings(strategies, versus)}
![eco-traffic's saving per 100 km against each strategy]({figures_subdir}/{TRAFFIC_PNG})

{chr(10).join(sections)}"""
    path = report_dir / TRAFFIC_MD
    write_text_atomic(text, path)
    return path


def is_traffic_study(folder: str | Path) -> bool:
    """True when a folder holds a traffic study: its ``traffic.csv`` and ``results.parquet``."""
    folder = Path(folder)
    return (folder / TRAFFIC_CSV).is_file() and (folder / RESULTS_PARQUET).is_file()


def rebuild_traffic_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_traffic_report`` again from a traffic study's folder, without simulating: the
    runs in the order of its ``results.parquet``; ``traffic.csv`` is written again into the
    study's folder, the report and its figure into ``out_dir``."""
    folder = Path(folder)
    runs = [TrafficRun.from_folder(d) for d in read_results(folder)["run_dir"]]
    return build_traffic_report(runs, folder, Path(out_dir), FIGURES_DIR, stamp)
