"""The robustness study's report (`platoon robustness`): what a plant apart from the controllers'
model (its mass, drag and actuation lag, ``controllers.params.PlantParams``) does to each
strategy's fuel, to the saving of the Eco-NMPC leaders against DMPC, and to the platoon's gaps
and safety.

It reads each run's summary.json (fuel, L-infinity norms, collisions, safety overrides) and
trajectories.csv (the smallest gaps, and how far the trucks' speeds are from the matched
plant's run of the same strategy). The findings are numbers first (``robustness_findings``),
rendered into sentences in one place (``_render_findings``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from analysis import strategies as names
from analysis.sweeps import read_results
from analysis.tables import markdown_table
from controllers.params import PlantParams
from outputs.names import FIGURES_DIR, RESULTS_PARQUET, SUMMARY, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_text_atomic

ROBUSTNESS_MD = "robustness.md"
ROBUSTNESS_CSV = "robustness.csv"
ROBUSTNESS_PNG = "robustness_fuel.png"
BASELINE_STRATEGY = "dmpc"
"""The savings are against the DMPC platoon on the same plant, as the paper's are."""
KINDS = {"plant.mass_factor": "mass", "plant.drag_factor": "drag", "plant.tau_s": "lag"}
"""What each ``plant.*`` parameter of a mismatch changes, as the findings group them."""
SAME_MOTION_MPS = 1e-9
"""Speeds that differ by no more than this from the matched run's are the same driving [m/s]."""


@dataclass(frozen=True)
class RobustnessRun:
    """One run of the robustness study and where it sits in its grid."""

    strategy: str
    mismatch: str
    """The plant's key (``matched``, ``mass+20``, ...)."""
    label: str
    """How the report names the plant."""
    plant: Mapping[str, float] = field(default_factory=dict)
    """Its ``--param plant.FIELD`` assignments; empty: the matched plant."""
    folder: str = ""
    """Its run folder, relative to the study's folder."""


def _finite(values: Any) -> list[float]:
    return [float(v) for v in values if v is not None and math.isfinite(float(v))]


def run_row(run: RobustnessRun, folder: Path) -> tuple[dict[str, Any], np.ndarray]:
    """One run's numbers (the measured columns of ``robustness.csv``) and its trucks' speeds in
    the order of trajectories.csv."""
    summary = json.loads((folder / SUMMARY).read_text())
    frame = pd.read_csv(folder / TRAJECTORIES, usecols=["index", "gap_m", "speed_mps"])
    trucks = frame[frame["index"] >= 0]
    followers = trucks[trucks["index"] >= 1]
    leader = trucks[trucks["index"] == 0]
    scenario = summary["config"]["scenario"]
    row = {
        "scenario": scenario.get("name", "custom"),
        "cycle": Path(str(scenario.get("cycle_path", ""))).stem,
        "seed": scenario.get("seed"),
        "strategy": run.strategy,
        "mismatch": run.mismatch,
        "plant": run.label,
        "fuel_l": summary["fuel_l"]["total"],
        "fuel_l_per_100km": summary["fuel_l_per_100km"]["mean"],
        "max_linf_m": max(_finite(summary["linf_spacing_error_m"].values()), default=math.nan),
        "min_platoon_gap_m": float(followers["gap_m"].min()) if len(followers) else math.nan,
        "min_hdv_gap_m": float(leader["gap_m"].min()) if len(leader) else math.nan,
        "collisions": int(summary["collisions"]),
        "safety_overrides": int(summary["safety_overrides"]),
        "solver_failures": int(summary["solver_failures"]),
    }
    return row, trucks["speed_mps"].to_numpy(float)


def robustness_table(runs: Sequence[RobustnessRun], runs_dir: Path) -> pd.DataFrame:
    """One row per run, in the study's order: its measured numbers (``run_row``) and what the
    matched plant makes of them (``compare_with_matched``)."""
    rows, speeds = [], []
    for run in runs:
        row, speed = run_row(run, runs_dir / run.folder)
        rows.append(row)
        speeds.append(speed)
    return compare_with_matched(pd.DataFrame(rows), runs, speeds)


def compare_with_matched(
    measured: pd.DataFrame, runs: Sequence[RobustnessRun], speeds: Sequence[np.ndarray]
) -> pd.DataFrame:
    """``measured`` (a row per run of ``runs``, with ``strategy``, ``mismatch`` and ``fuel_l``)
    with, after ``fuel_l``: the fuel change against the same strategy on the matched plant [%],
    the saving against DMPC on the same plant [%] and its change against the matched plant's
    saving [percentage points], and the largest difference of the trucks' ``speeds`` to the
    matched run of the same strategy at any step [m/s] (NaN where the records differ in
    length)."""
    fuel = measured["fuel_l"].to_numpy(float)
    matched = {run.strategy: k for k, run in enumerate(runs) if not run.plant}
    by_cell = {(run.strategy, run.mismatch): fuel[k] for k, run in enumerate(runs)}
    change, saving, diff = [], [], []
    for k, run in enumerate(runs):
        ref = matched.get(run.strategy)
        ref_fuel = fuel[ref] if ref is not None else math.nan
        change.append(100.0 * (fuel[k] - ref_fuel) / ref_fuel)
        dmpc = by_cell.get((BASELINE_STRATEGY, run.mismatch), math.nan)
        saving.append(100.0 * (dmpc - fuel[k]) / dmpc)
        same_shape = ref is not None and speeds[ref].shape == speeds[k].shape
        diff.append(
            float(np.max(np.abs(speeds[k] - speeds[ref]), initial=0.0)) if same_shape else math.nan
        )
    matched_saving = {run.strategy: saving[k] for k, run in enumerate(runs) if not run.plant}
    change_pp = [
        s - matched_saving.get(r.strategy, math.nan) for s, r in zip(saving, runs, strict=True)
    ]
    table = measured.copy()
    at = list(table.columns).index("fuel_l") + 1
    for offset, (name, values) in enumerate(
        (
            ("fuel_vs_matched_pct", change),
            ("saving_vs_dmpc_pct", saving),
            ("saving_change_pp", change_pp),
            ("max_speed_diff_mps", diff),
        )
    ):
        table.insert(at + offset, name, values)
    return table


def _kind(run: RobustnessRun) -> str:
    return next((KINDS.get(path, path) for path in run.plant), "matched")


def robustness_findings(table: pd.DataFrame, runs: Sequence[RobustnessRun]) -> dict[str, Any]:
    """The findings as numbers: per kind of mismatch (mass, drag, lag) the range over its runs
    of the fuel change, of the savings against DMPC and of the speed difference to the matched
    runs; the matched savings; the gaps and the safety counts."""
    kinds = pd.Series([_kind(run) for run in runs], index=table.index)
    savers = table["strategy"] != BASELINE_STRATEGY
    out: dict[str, Any] = {
        "matched_saving_pct": {
            row.strategy: row.saving_vs_dmpc_pct
            for row in table[(kinds == "matched") & savers].itertuples(index=False)
        },
        "kinds": {},
        "runs": len(table),
        "collisions": int(table["collisions"].sum()),
        "safety_overrides": int(table["safety_overrides"].sum()),
        "solver_failures": int(table["solver_failures"].sum()),
        "min_platoon_gap_m": float(table["min_platoon_gap_m"].min()),
        "min_hdv_gap_m": float(table["min_hdv_gap_m"].min()),
    }
    matched = table[kinds == "matched"]
    out["matched_max_linf_m"] = float(matched["max_linf_m"].max())
    out["matched_safety_overrides"] = int(matched["safety_overrides"].sum())
    out["matched_min_platoon_gap_m"] = float(matched["min_platoon_gap_m"].min())
    for kind in dict.fromkeys(k for k in kinds if k != "matched"):
        rows = table[kinds == kind]
        per_mismatch = {}
        for mismatch, group in rows.groupby("mismatch", sort=False):
            saving = group.loc[group["strategy"] != BASELINE_STRATEGY, "saving_vs_dmpc_pct"]
            per_mismatch[mismatch] = {
                "label": str(group["plant"].iloc[0]),
                "fuel_change_pct": (
                    float(group["fuel_vs_matched_pct"].min()),
                    float(group["fuel_vs_matched_pct"].max()),
                ),
                "saving_pct": {
                    row.strategy: row.saving_vs_dmpc_pct
                    for row in group[group["strategy"] != BASELINE_STRATEGY].itertuples()
                },
                "saving_change_pp": (
                    float(group.loc[saving.index, "saving_change_pp"].min())
                    if len(saving)
                    else math.nan,
                    float(group.loc[saving.index, "saving_change_pp"].max())
                    if len(saving)
                    else math.nan,
                ),
                "max_linf_m": float(group["max_linf_m"].max()),
                "min_platoon_gap_m": float(group["min_platoon_gap_m"].min()),
                "min_hdv_gap_m": float(group["min_hdv_gap_m"].min()),
                "safety_overrides": int(group["safety_overrides"].sum()),
            }
        out["kinds"][kind] = {
            "max_speed_diff_mps": float(rows["max_speed_diff_mps"].max()),
            "mismatches": per_mismatch,
        }
    return out


def _range(low: float, high: float, pattern: str = "{:+.1f}") -> str:
    if pattern.format(low) == pattern.format(high):
        return pattern.format(low)
    return f"{pattern.format(low)} to {pattern.format(high)}"


def _savings(savings: Mapping[str, float]) -> str:
    return ", ".join(f"{names.label(s)} {v:+.1f} %" for s, v in savings.items())


def _render_findings(findings: Mapping[str, Any]) -> str:
    """The findings' sentences (the only prose built from numbers in this module)."""
    lines = [
        "**On the matched plant** the savings against DMPC are "
        f"{_savings(findings['matched_saving_pct'])}; the followers' largest L-infinity "
        f"spacing error is {findings['matched_max_linf_m']:.2f} m and the smallest gap in the "
        f"platoon {findings['matched_min_platoon_gap_m']:.2f} m; the safety layer overrides "
        f"{findings['matched_safety_overrides']} times over the strategies."
    ]
    for kind, data in findings["kinds"].items():
        motion = data["max_speed_diff_mps"]
        if motion <= SAME_MOTION_MPS:
            driving = (
                "the trucks drive exactly as on the matched plant (their speeds equal at every "
                "step): eq. 4's truck tracks its acceleration whatever its "
                f"{kind}, and no engine limit binds here, so only the fuel scored changes"
            )
        else:
            driving = f"the trucks' speeds differ from the matched runs' by up to {motion:.2f} m/s"
        parts = []
        for data_m in data["mismatches"].values():
            fuel = _range(*data_m["fuel_change_pct"], "{:+.2f}")
            points = _range(*data_m["saving_change_pp"], "{:+.2f}")
            parts.append(
                f"{data_m['label']}: fuel {fuel} % against the matched plant, savings "
                f"{_savings(data_m['saving_pct'])} ({points} points against the matched "
                f"plant's), max. L-inf {data_m['max_linf_m']:.2f} m, min. gap in the platoon "
                f"{data_m['min_platoon_gap_m']:.2f} m, {data_m['safety_overrides']} safety "
                "overrides"
            )
        lines.append(f"**{kind.capitalize()}.** {driving.capitalize()}. " + "; ".join(parts) + ".")
    lines.append(
        f"**Safety.** {findings['collisions']} collisions, {findings['safety_overrides']} safety "
        f"overrides and {findings['solver_failures']} solver failures in {findings['runs']} "
        f"runs; the smallest gap between trucks is {findings['min_platoon_gap_m']:.2f} m, to "
        f"the HDV {findings['min_hdv_gap_m']:.2f} m."
    )
    return "\n\n".join(lines) + "\n"


def _figure(table: pd.DataFrame, path: Path) -> None:
    """Per mismatch: each strategy's fuel change against its matched run, and each Eco-NMPC
    leader's saving against DMPC on the same plant."""
    mismatches = list(dict.fromkeys(table["mismatch"]))
    strategies = list(dict.fromkeys(table["strategy"]))
    labels = [table.loc[table["mismatch"] == m, "plant"].iloc[0] for m in mismatches]
    figure = Figure(figsize=(11.0, 3.8))
    FigureCanvasAgg(figure)
    panels = (
        ("fuel_vs_matched_pct", strategies, "fuel vs the matched plant [%]"),
        (
            "saving_vs_dmpc_pct",
            [s for s in strategies if s != BASELINE_STRATEGY],
            "saving vs DMPC, same plant [%]",
        ),
    )
    x = np.arange(len(mismatches))
    for k, (column, shown, ylabel) in enumerate(panels):
        axes = figure.add_subplot(1, 2, k + 1)
        width = 0.8 / max(len(shown), 1)
        for j, strategy in enumerate(shown):
            values = (
                table[table["strategy"] == strategy]
                .set_index("mismatch")[column]
                .reindex(mismatches)
                .to_numpy(float)
            )
            offset = (j - (len(shown) - 1) / 2) * width
            axes.bar(
                x + offset,
                values,
                width,
                label=names.label(strategy),
                color=names.color(strategy, j),
            )
        axes.axhline(0.0, color="grey", linewidth=0.8)
        axes.set_xticks(x, labels, rotation=30, ha="right", fontsize=8)
        axes.set_ylabel(ylabel)
        axes.legend(fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)


HEADERS = {
    "plant": "plant",
    "fuel_l": "fuel [L]",
    "fuel_vs_matched_pct": "vs matched [%]",
    "saving_vs_dmpc_pct": "saving vs DMPC [%]",
    "saving_change_pp": "saving vs matched's [points]",
    "max_linf_m": "max. L-inf [m]",
    "min_platoon_gap_m": "min. gap, trucks [m]",
    "min_hdv_gap_m": "min. gap to HDV [m]",
    "max_speed_diff_mps": "max. speed diff. vs matched [m/s]",
    "collisions": "collisions",
    "safety_overrides": "safety overrides",
}
"""The columns of a strategy's table, and how the report names them."""


def _where(table: pd.DataFrame) -> str:
    """Where the runs drove: the scenario, the cycle and the seed of each, once."""
    places = dict.fromkeys(zip(table["scenario"], table["cycle"], table["seed"], strict=True))
    text = ", ".join(f"scenario `{s}`, cycle {c}, seed {n}" for s, c, n in places)
    if [s for s, _, _ in places] == ["highway"]:
        text += " (the paper's highway; its lane is the platoon's, so the seed changes nothing)"
    return text


def _markdown(table: pd.DataFrame) -> str:
    shown = table.copy()
    baseline = table["strategy"] == BASELINE_STRATEGY
    shown.loc[baseline, ["saving_vs_dmpc_pct", "saving_change_pp"]] = math.nan
    shown = shown[list(HEADERS)]
    return markdown_table(
        shown,
        headers=HEADERS,
        formats={
            "fuel_vs_matched_pct": "{:+.2f}",
            "saving_vs_dmpc_pct": "{:+.2f}",
            "saving_change_pp": "{:+.2f}",
            "max_speed_diff_mps": "{:.3g}",
        },
    )


def build_robustness_report(
    runs: Sequence[RobustnessRun],
    runs_dir: Path,
    report_dir: Path,
    figures_subdir: str,
    stamp: str,
) -> Path:
    """Write ``report_dir/robustness.md`` (and its figure under ``report_dir/figures_subdir``)
    from the runs in ``runs_dir``; ``runs_dir/robustness.csv`` gets one row per run."""
    table = robustness_table(runs, runs_dir)
    write_csv_atomic(table, runs_dir / ROBUSTNESS_CSV)
    findings = robustness_findings(table, runs)
    _figure(table, report_dir / figures_subdir / ROBUSTNESS_PNG)
    sections = []
    for strategy in dict.fromkeys(table["strategy"]):
        rows = table[table["strategy"] == strategy]
        sections.append(f"## {names.label(strategy)}\n\n{_markdown(rows)}")
    figure = f"{figures_subdir}/{ROBUSTNESS_PNG}"
    text = f"""# Robustness: the truck is not what its controllers believe

{stamp}
The controllers plan with their model of the truck (`vehicle` and `fuel` of `PlatoonParams`,
Table I); the simulated truck, its engine's power limit and the fuel the runs are scored with
follow the plant (`plant` of `PlatoonParams`, `controllers/params.py`: `--param
plant.mass_factor`, `plant.drag_factor`, `plant.tau_s`, `plant.max_power_kw`), which by default
is the model (docs/choices.md, "Plant apart from the model"). Each strategy drives the matched
plant and each mismatch: mass -20 % and +20 % (the inertia, rolling and grade terms of eq. 11),
drag -10 % and +10 % (every C_d of eq. 12-13), an actuation lag of 0.3 s and 0.8 s against the
model's 0.5 s (eq. 4). "vs matched" is the fuel change against the same strategy on the matched
plant; "saving vs DMPC" is against DMPC on the same plant, and its change against the matched
plant's saving is in percentage points. One run per case: {_where(table)}.

## Findings

{_render_findings(findings)}
{chr(10).join(sections)}
![Fuel against the matched plant, and the savings against DMPC, by plant]({figure})
"""
    path = report_dir / ROBUSTNESS_MD
    write_text_atomic(text, path)
    return path


def is_robustness_study(folder: str | Path) -> bool:
    """True when a folder holds a robustness study: its ``robustness.csv`` and
    ``results.parquet``."""
    folder = Path(folder)
    return (folder / ROBUSTNESS_CSV).is_file() and (folder / RESULTS_PARQUET).is_file()


def rebuild_robustness_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_robustness_report`` again from a robustness study's folder, without simulating:
    the runs in the order of its ``results.parquet`` (folders ``<strategy>/<mismatch>``), each
    plant as its summary.json records it, the plants' names from the study's
    ``robustness.csv``; the report and its figure into ``out_dir``.

    Raises
    ------
    ValueError
        When a run folder is not of the grid's form or not in ``robustness.csv``.
    """
    folder = Path(folder)
    labels = {
        (row["strategy"], row["mismatch"]): row["plant"]
        for row in pd.read_csv(folder / ROBUSTNESS_CSV).to_dict("records")
    }
    matched = PlantParams()
    runs = []
    for run_dir in read_results(folder)["run_dir"]:
        strategy, _, mismatch = str(run_dir).partition("/")
        if (strategy, mismatch) not in labels:
            raise ValueError(f"run folder {run_dir!r} is not <strategy>/<mismatch> of the study")
        recorded = json.loads((folder / run_dir / SUMMARY).read_text())["config"]["controllers"]
        plant = {
            f"plant.{name}": value
            for name, value in (recorded.get("plant") or {}).items()
            if value != getattr(matched, name)
        }
        runs.append(
            RobustnessRun(strategy, mismatch, labels[strategy, mismatch], plant, str(run_dir))
        )
    return build_robustness_report(runs, folder, Path(out_dir), FIGURES_DIR, stamp)
