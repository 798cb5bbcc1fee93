"""A scenario study's figures (``study_figures``), per cycle: along the route for the first
seed, the fuel per 100 km by strategy and, with baselines, the savings with their 95 %
confidence intervals."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from analysis import figures, strategies
from analysis.confidence import CONFIDENCE_LABEL
from analysis.runs import load_run
from outputs.names import FIGURES_DIR


def study_figures(
    table: pd.DataFrame,
    summary: pd.DataFrame,
    intervals: pd.DataFrame,
    root: Path,
    out: Path,
) -> dict[str, dict[str, str]]:
    """Plot each cycle's figures into ``out/figures/``.

    Parameters
    ----------
    table, summary, intervals
        The study's ``study_table``, ``summary_table`` and ``savings_intervals``.
    root
        The folder the table's ``run_dir`` are relative to.
    out
        The report's folder.

    Returns
    -------
    dict
        By cycle: ``route``, ``fuel`` and (with baselines) ``savings``, paths relative to
        ``out``, and ``seed``, the seed the route figure shows.
    """
    fig_dir = out / FIGURES_DIR
    fig_dir.mkdir(parents=True, exist_ok=True)
    figs: dict[str, dict[str, str]] = {}
    for cycle, runs in table.groupby("cycle", sort=False):
        first_seed = runs["seed"].iloc[0]
        shown = runs[runs["seed"] == first_seed]
        loaded = {
            v: load_run(root / d) for v, d in zip(shown["variant"], shown["run_dir"], strict=True)
        }
        route = figures.plot_route_profile(
            loaded,
            fig_dir / f"route_{cycle}.png",
            title=f"Along the route, {cycle} (seed {first_seed})",
            label=strategies.label,
        )
        fuel = figures.plot_fuel_per_distance(
            summary[summary["cycle"] == cycle],
            fig_dir / f"fuel_{cycle}.png",
            title=f"Fuel per 100 km, {cycle}",
            label=strategies.label,
        )
        figs[str(cycle)] = {
            "route": route.relative_to(out).as_posix(),
            "fuel": fuel.relative_to(out).as_posix(),
            "seed": str(first_seed),
        }
        saved = intervals[intervals["cycle"] == cycle]
        if len(saved):
            plotted = figures.plot_savings(
                saved,
                fig_dir / f"savings_{cycle}.png",
                title=f"Saving per 100 km, {cycle} (whiskers: {CONFIDENCE_LABEL} confidence "
                "interval over the paired seeds)",
                label=strategies.label,
            )
            figs[str(cycle)]["savings"] = plotted.relative_to(out).as_posix()
    return figs
