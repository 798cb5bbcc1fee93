"""The predictor study's report (`platoon predictors`): fuel, savings and safety of every
predictor of the vehicle ahead x strategy on the paper's highway, the motorway and the
arterial, paired by seed with 95 % confidence intervals; how much of the paper's saving is the
oracle's; which predictor the roads should default to.

It reads each run's summary.json (fuel per 100 km, L-infinity norms, gaps, the ``safety`` and
``ssm`` sections).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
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
    paired_saving_pct,
    t_interval,
)
from analysis.runs import grid_place, safety_metrics
from analysis.sweeps import read_results
from analysis.tables import markdown_table
from controllers.predictors import PREDICTORS
from outputs.names import FIGURES_DIR, RESULTS_PARQUET, SUMMARY
from outputs.writing import write_csv_atomic, write_text_atomic

PREDICTORS_MD = "predictors.md"
PREDICTORS_CSV = "predictors.csv"
PREDICTORS_PNG = "predictors_fuel.png"
ORACLE = "oracle"
BASELINE_STRATEGY = "dmpc"
"""The savings are against the DMPC platoon with the same predictor, as the paper's are."""
STRATEGY_NAMES = {"eco": "Eco-DMPC", "eco-plus": "Eco-DMPC+", "dmpc": "DMPC"}
PAPER_SAVING_PCT = 18.0
"""The paper's saving of Eco-DMPC against DMPC on US06 (its Table III, with the oracle)."""


@dataclass(frozen=True)
class PredictorRun:
    """One run of the predictor study and where it sits in its grid."""

    scenario: str
    seed: int
    strategy: str
    predictor: str
    folder: str
    """Its run folder, relative to the study's folder."""

    @classmethod
    def from_folder(cls, folder: str) -> PredictorRun:
        """The run a folder of the study's grid, ``<scenario>/seed<seed>/<strategy>/<predictor>``,
        stands for.

        Raises
        ------
        RunFormatError
            When the folder is not of that form.
        """
        return cls(*grid_place(folder, "predictor"), folder)


def run_row(run: PredictorRun, folder: Path) -> dict[str, Any]:
    """One run's numbers (the columns of ``predictors.csv``)."""
    summary = json.loads((folder / SUMMARY).read_text())
    linf = [v for v in summary["linf_spacing_error_m"].values() if v is not None]
    return {
        "scenario": run.scenario,
        "seed": run.seed,
        "strategy": run.strategy,
        "predictor": run.predictor,
        "fuel_l_per_100km": summary["fuel_l_per_100km"]["mean"],
        "fuel_l": summary["fuel_l"]["total"],
        "avg_gap_m": summary["avg_gap_m"],
        "max_linf_m": max((v for v in linf if math.isfinite(v)), default=math.nan),
        "collisions": summary["collisions"],
        "safety_overrides": summary["safety_overrides"],
        **safety_metrics(summary),
    }


def predictors_table(runs: Sequence[PredictorRun], runs_dir: Path) -> pd.DataFrame:
    """One row per run, in the study's order."""
    return pd.DataFrame([run_row(run, runs_dir / run.folder) for run in runs])


def _per_seed(table: pd.DataFrame, scenario: str, strategy: str, predictor: str) -> pd.Series:
    rows = table[
        (table["scenario"] == scenario)
        & (table["strategy"] == strategy)
        & (table["predictor"] == predictor)
    ]
    return rows.set_index("seed")["fuel_l_per_100km"]


def comparison_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per scenario, strategy and predictor: the fuel per 100 km over the seeds, its change
    against the same strategy with the oracle and the saving against DMPC with the same
    predictor (both paired by seed), and the worst safety figures."""
    rows = []
    for (scenario, strategy, predictor), group in table.groupby(
        ["scenario", "strategy", "predictor"], sort=False
    ):
        fuel = group.set_index("seed")["fuel_l_per_100km"]
        oracle = _per_seed(table, scenario, strategy, ORACLE)
        dmpc = _per_seed(table, scenario, BASELINE_STRATEGY, predictor)
        rows.append(
            {
                "scenario": scenario,
                "strategy": strategy,
                "predictor": predictor,
                "fuel": t_interval(fuel),
                "vs_oracle": paired_saving_pct(oracle, fuel).negated(),
                "vs_dmpc": paired_saving_pct(dmpc, fuel),
                "avg_gap_m": float(group["avg_gap_m"].mean()),
                "max_linf_m": float(group["max_linf_m"].max()),
                "min_time_gap_platoon_s": float(group["min_time_gap_platoon_s"].min()),
                "overrides_per_truck_10min": float(group["overrides_per_truck_10min"].max()),
                "min_ttc_s": float(group["min_ttc_s"].min()),
                "collisions": int(group["collisions"].sum()),
            }
        )
    return pd.DataFrame(rows)


def ranking(comparison: pd.DataFrame) -> pd.DataFrame:
    """The predictors without the oracle on the roads in traffic (every scenario but the paper's
    highway): the mean, over those scenarios and the strategies, of their paired change of the
    fuel per 100 km against the oracle, least first."""
    roads = comparison[(comparison["scenario"] != "highway") & (comparison["predictor"] != ORACLE)]
    rows = []
    for predictor, group in roads.groupby("predictor", sort=False):
        changes = [i.mean for i in group["vs_oracle"] if math.isfinite(i.mean)]
        if not changes:
            continue
        rows.append(
            {
                "predictor": predictor,
                "mean_change_pct": float(np.mean(changes)),
                "worst_change_pct": float(np.max(changes)),
                "collisions": int(group["collisions"].sum()),
                "min_ttc_s": float(group["min_ttc_s"].min()),
            }
        )
    if not rows:
        return pd.DataFrame(columns=["predictor", "mean_change_pct"])
    return pd.DataFrame(rows).sort_values("mean_change_pct", kind="stable").reset_index(drop=True)


def _cell(interval: PairedInterval, pattern: str = "{:+.1f}") -> str:
    return format_interval(interval, pattern, with_n=False)


def _scenario_markdown(comparison: pd.DataFrame, scenario: str) -> str:
    rows = comparison[comparison["scenario"] == scenario]
    shown = pd.DataFrame(
        {
            "strategy": [STRATEGY_NAMES.get(s, s) for s in rows["strategy"]],
            "predictor": list(rows["predictor"]),
            "fuel [L/100 km]": [_cell(i, "{:.2f}") for i in rows["fuel"]],
            "vs its oracle run [%]": [
                "–" if p == ORACLE else _cell(i)
                for p, i in zip(rows["predictor"], rows["vs_oracle"], strict=True)
            ],
            "saving vs DMPC [%]": [
                "–" if s == BASELINE_STRATEGY else _cell(i)
                for s, i in zip(rows["strategy"], rows["vs_dmpc"], strict=True)
            ],
            "mean gap [m]": list(rows["avg_gap_m"]),
            "max. L-inf [m]": list(rows["max_linf_m"]),
            "min. V2V time gap [s]": list(rows["min_time_gap_platoon_s"]),
            "overrides / truck / 10 min": list(rows["overrides_per_truck_10min"]),
            "min. TTC [s]": list(rows["min_ttc_s"]),
            "collisions": list(rows["collisions"]),
        }
    )
    return markdown_table(shown)


def _figure(comparison: pd.DataFrame, path: Path) -> None:
    """The paired change of the fuel per 100 km against the oracle, per predictor, strategy and
    scenario, with the 95 % intervals."""
    scenarios = list(dict.fromkeys(comparison["scenario"]))
    strategies = list(dict.fromkeys(comparison["strategy"]))
    others = [p for p in dict.fromkeys(comparison["predictor"]) if p != ORACLE]
    figure = Figure(figsize=(4.2 * len(scenarios), 3.6))
    FigureCanvasAgg(figure)
    width = 0.8 / max(len(strategies), 1)
    for k, scenario in enumerate(scenarios):
        axes = figure.add_subplot(1, len(scenarios), k + 1)
        for j, strategy in enumerate(strategies):
            rows = comparison[
                (comparison["scenario"] == scenario) & (comparison["strategy"] == strategy)
            ].set_index("predictor")
            intervals = [rows.loc[p, "vs_oracle"] if p in rows.index else None for p in others]
            means = [i.mean if i else math.nan for i in intervals]
            low = [i.mean - i.low if i and math.isfinite(i.low) else 0.0 for i in intervals]
            high = [i.high - i.mean if i and math.isfinite(i.high) else 0.0 for i in intervals]
            x = np.arange(len(others)) + (j - (len(strategies) - 1) / 2) * width
            axes.bar(x, means, width, label=STRATEGY_NAMES.get(strategy, strategy))
            axes.errorbar(x, means, yerr=[low, high], fmt="none", ecolor="black", capsize=2)
        axes.axhline(0.0, color="grey", linewidth=0.8)
        axes.set_xticks(np.arange(len(others)), others, rotation=30, ha="right", fontsize=8)
        axes.set_title(scenario)
        axes.set_ylabel("fuel per 100 km vs the oracle [%]")
        if k == 0:
            axes.legend(fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)


def _findings(comparison: pd.DataFrame, ranks: pd.DataFrame, table: pd.DataFrame) -> str:
    lines = []
    highway = comparison[comparison["scenario"] == "highway"].set_index(["strategy", "predictor"])
    if ("eco", ORACLE) in highway.index:
        with_oracle = highway.loc[("eco", ORACLE), "vs_dmpc"].mean
        best = None
        for predictor in (p for p in PREDICTORS if p != ORACLE):
            if ("eco", predictor) in highway.index:
                saving = highway.loc[("eco", predictor), "vs_dmpc"].mean
                if best is None or saving > best[1]:
                    best = (predictor, saving)
        text = (
            f"**The oracle on the paper's highway.** With the oracle, Eco-DMPC saves "
            f"{with_oracle:+.1f} % against DMPC (the paper: {PAPER_SAVING_PCT:.0f} %)."
        )
        if best is not None:
            predictor, saving = best
            share = (with_oracle - saving) / with_oracle * 100.0 if with_oracle else math.nan
            eco_cost = highway.loc[("eco", predictor), "vs_oracle"].mean
            dmpc_cost = highway.loc[(BASELINE_STRATEGY, predictor), "vs_oracle"].mean
            text += (
                f" Without it, both leaders forecasting the HDV with `{predictor}` (the best "
                f"non-oracle saving), Eco-DMPC saves {saving:+.1f} %: the oracle's share of the "
                f"saving is {share:.0f} % (negative: the saving is larger without it). Not "
                f"knowing the HDV's future costs Eco-DMPC {eco_cost:+.1f} % fuel and DMPC "
                f"{dmpc_cost:+.1f} %: the oracle is worth far more to each platoon than to the "
                "comparison between them."
            )
        lines.append(text)
    if len(ranks):
        first = ranks.iloc[0]
        order = ", ".join(
            f"`{r.predictor}` {r.mean_change_pct:+.1f} %" for r in ranks.itertuples(index=False)
        )
        lines.append(
            f"**The roads' default.** On the roads in traffic, the mean change of the fuel per "
            f"100 km against the oracle, over the scenarios and strategies: {order}. The best, "
            f"`{first['predictor']}`, is the default off the paper's scenario "
            "(`ROAD_PREDICTOR` in controllers/predictors.py; tests/studies/"
            "test_predictors_study.py checks the two agree)."
        )
    lines.append(
        f"**Safety.** {int(table['collisions'].sum())} collisions in {len(table)} runs; the "
        f"smallest TTC of SUMO's SSM device over all runs is "
        f"{table['min_ttc_s'].min():.2f} s."
    )
    return "\n\n".join(lines) + "\n"


def build_predictors_report(
    runs: Sequence[PredictorRun],
    runs_dir: Path,
    report_dir: Path,
    figures_subdir: str,
    stamp: str,
) -> Path:
    """Write ``report_dir/predictors.md`` (and its figure under ``report_dir/figures_subdir``)
    from the runs in ``runs_dir``; ``runs_dir/predictors.csv`` gets one row per run."""
    table = predictors_table(runs, runs_dir)
    write_csv_atomic(table, runs_dir / PREDICTORS_CSV)
    comparison = comparison_table(table)
    ranks = ranking(comparison)
    _figure(comparison, report_dir / figures_subdir / PREDICTORS_PNG)
    sections = []
    for scenario in dict.fromkeys(table["scenario"]):
        seeds = sorted(table.loc[table["scenario"] == scenario, "seed"].unique())
        which = (
            f"seed {seeds[0]}"
            if len(seeds) == 1
            else f"{len(seeds)} seeds, {seeds[0]}-{seeds[-1]}; mean [{CONFIDENCE_LABEL} interval]"
        )
        sections.append(f"## {scenario} ({which})\n\n{_scenario_markdown(comparison, scenario)}")
    ranks_md = markdown_table(
        ranks,
        headers={
            "mean_change_pct": "mean change vs the oracle [%]",
            "worst_change_pct": "worst strategy and road [%]",
            "min_ttc_s": "min. TTC [s]",
        },
        formats={"mean_change_pct": "{:+.2f}", "worst_change_pct": "{:+.2f}"},
    )
    text = f"""# Forecasting the vehicle ahead: the predictors, with and without the oracle

{stamp}
A truck without a V2V plan of what it follows (the leader behind the HDV, any truck behind a
vehicle that cut in) forecasts it over its horizon with a predictor (`--predictor`,
`controllers/predictors.py`, docs/choices.md): `oracle` (the drive cycle's preview of the HDV,
the paper's assumption), `constant-speed`, `constant-acceleration` (decaying), `v2v` (the HDV's
CACC message: its speed and acceleration) and `ar` (an autoregression fitted online). Every
predictor drives Eco-DMPC, Eco-DMPC+ and DMPC on the paper's highway (US06; its lane is the
platoon's, so one seed is all it needs), the shipped motorway (US06) and the arterial (UDDS).
Changes and savings are paired by seed: per seed against the same strategy with the oracle, and
against DMPC with the same predictor; in brackets the {CONFIDENCE_LABEL} confidence interval
(Student's t over the paired seeds). The safety columns are the worst over the seeds.

## Findings

{_findings(comparison, ranks, table)}
{chr(10).join(sections)}
## The roads' default

{ranks_md}
![Fuel per 100 km against the oracle, by predictor]({figures_subdir}/{PREDICTORS_PNG})
"""
    path = report_dir / PREDICTORS_MD
    write_text_atomic(text, path)
    return path


def is_predictors_study(folder: str | Path) -> bool:
    """True when a folder holds a predictor study: its ``predictors.csv`` and
    ``results.parquet``."""
    folder = Path(folder)
    return (folder / PREDICTORS_CSV).is_file() and (folder / RESULTS_PARQUET).is_file()


def rebuild_predictors_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_predictors_report`` again from a predictor study's folder, without simulating:
    the runs in the order of its ``results.parquet``, where they sit in the grid from their
    folders; ``predictors.csv`` is written again into the study's folder, the report and its
    figure into ``out_dir``.

    Raises
    ------
    ValueError
        When the results table is missing or a run folder is not of the grid's form.
    """
    folder = Path(folder)
    runs = [PredictorRun.from_folder(d) for d in read_results(folder)["run_dir"]]
    return build_predictors_report(runs, folder, Path(out_dir), FIGURES_DIR, stamp)
