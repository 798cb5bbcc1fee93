"""Names of every file and folder the tools write, in one table (formats: docs/outputs.md)."""

from __future__ import annotations

# One run (`platoon run --out DIR`).
TRAJECTORIES = "trajectories.csv"
"""Per-step records of every vehicle."""
EVENTS = "events.csv"
"""Events of the run: lane changes, cut-ins, safety overrides, ..."""
SUMMARY = "summary.json"
"""The run's configuration and summary numbers."""
OUTPUTS = (TRAJECTORIES, EVENTS, SUMMARY)
"""Files a run writes, in the order it writes them (the summary last)."""
TRAJECTORIES_PARQUET = "trajectories.parquet"
"""The same records as Parquet (``platoon run --format parquet``)."""
FLEET_TRUCKS = "trucks.csv"
"""A fleet run (``--platoon-vtypes``): one row per truck of the fleet, its trip and its fuel."""
RUN_LOG = "run.log"
"""Console output of a run executed by the sweep engine."""

# A sweep (`platoon sweep SPEC --out DIR`).
RESULTS_PARQUET = "results.parquet"
"""One row per case."""
RESULTS_CSV = "results.csv"
"""The same table as CSV."""
CASES_DIR = "cases"
"""Parent of the case run folders ``cases/<case id>/``."""
SPEC_COPY = "spec.toml"
"""Copy of the spec the sweep was last run with."""

# Studies.
SWEEP_CSV = "sweep.csv"
"""Fig. 2 table of `platoon sweep-gap`."""
FIG2_PNG = "fig2_fuel_vs_gap.png"
SENSITIVITY_CSV = "sensitivity.csv"
"""Long sensitivity table of `platoon sensitivity`."""
SAVINGS_CSV = "sensitivity_savings.csv"
"""Table IV savings per sensitivity setting."""
SENSITIVITY_PNG = "sensitivity.png"
STUDY_CSV = "study.csv"
"""A scenario study's runs (`platoon motorway`, `platoon hills`): index and numbers, one row
per run."""
STUDY_SUMMARY_CSV = "study_summary.csv"
"""A scenario study's means and ranges over the seeds, per cycle and strategy."""
STUDY_SAVINGS_CSV = "study_savings.csv"
"""A scenario study's savings against DMPC and IDM, per cycle, seed and strategy."""
STUDY_SAVINGS_CI_CSV = "study_savings_ci.csv"
"""A scenario study's savings against DMPC and IDM over the paired seeds, with their 95 %
confidence intervals, per cycle, strategy and baseline."""
STUDY_JSON = "study.json"
"""A scenario study's tables, findings and checks, machine-readable."""
CORRIDOR_CSV = "corridor.csv"
"""The corridor study's runs (`platoon corridor`): one row per variant and seed, the numbers of
its summary.json."""
CORRIDOR_TRUCKS_CSV = "corridor_trucks.csv"
"""The corridor study's per-truck pairs: each truck that arrived in the ``platoon`` and the
``solo`` run of a seed, its fuel and travel time in both."""
CORRIDOR_MD = "corridor.md"
"""The corridor study's published report, ``docs/corridor.md``."""
CORRIDOR_SPACE_TIME_PNG = "corridor_space_time_{variant}.png"
"""The corridor study's space-time figure of a variant's run of the first seed."""
SIGNALS_CSV = "signals.csv"
"""The signals study's runs (`platoon signals`): one row per part, variant and seed, the numbers
of its summary.json."""
SIGNALS_MD = "signals.md"
"""The signals study's published report, ``docs/signals.md``."""

# Reports.
REPORT = "report.md"
COMPARISON = "comparison.json"
FIGURES_DIR = "figures"
RESULTS_MD = "results.md"
"""The published reproduction report, ``docs/results.md``."""
PUBLISHED_FIGURES = {RESULTS_MD: FIGURES_DIR}
"""Folder of a published report's figures, relative to the docs folder; any other report
``<name>.md`` keeps its figures in ``figures/<name>/`` (``published_figures_dir``)."""


def published_figures_dir(report_name: str) -> str:
    """``results.md`` -> ``figures``, ``hills.md`` -> ``figures/hills``."""
    return PUBLISHED_FIGURES.get(report_name, f"{FIGURES_DIR}/{report_name.removesuffix('.md')}")
