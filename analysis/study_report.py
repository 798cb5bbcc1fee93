"""The report of a scenario study: strategies (and variants of them) on one scenario, for one or
more drive cycles and seeds (`platoon motorway`, `platoon hills`).

``build_study_report`` reads the run folders an index names (columns
``analysis.study_metrics.INDEX_COLUMNS``) and writes into ``out_dir``:

- ``study.csv``: the index with each run's numbers (``analysis.study_metrics``);
- ``study_summary.csv``: per cycle and variant, the mean, minimum and maximum over the seeds;
- ``study_savings.csv``: per cycle, seed and variant, the savings against DMPC and IDM, in
  litres and per 100 km;
- ``study_savings_ci.csv``: per cycle, variant and baseline, those savings and the difference
  in fuel per 100 km as means over the paired seeds with their 95 % confidence intervals
  (those three: ``analysis.study_aggregate``);
- ``report.md``: the tables by cycle (``analysis.study_markdown``), the findings
  (``analysis.study_findings``), the checks (``analysis.study_checks``) and the figures
  (``analysis.study_figures``); ``study.json``: the same, machine-readable; ``figures/*.png``.

Traffic holds the HDV back differently in each run, so the trucks of two runs do not drive the
same distance in the same time: the fuel per 100 km (``summary.json``'s
``fuel_l_per_100km``) is compared beside the litres.
"""

from __future__ import annotations

import json
import os
from os import PathLike
from pathlib import Path

import pandas as pd

from analysis.confidence import CONFIDENCE_LABEL
from analysis.findings import as_records
from analysis.study_aggregate import BASELINES, savings_frame, savings_intervals, summary_table
from analysis.study_checks import study_checks
from analysis.study_figures import study_figures
from analysis.study_findings import study_findings
from analysis.study_markdown import study_markdown
from analysis.study_metrics import INDEX_COLUMNS, eco_band_max_m, study_table
from analysis.study_spec import StudyReportSpec
from outputs.names import (
    REPORT,
    STUDY_CSV,
    STUDY_JSON,
    STUDY_SAVINGS_CI_CSV,
    STUDY_SAVINGS_CSV,
    STUDY_SUMMARY_CSV,
)
from outputs.writing import jsonable, write_csv_atomic, write_json_atomic, write_text_atomic


def build_study_report(
    index: pd.DataFrame,
    root: str | PathLike[str],
    out_dir: str | PathLike[str],
    spec: StudyReportSpec,
) -> Path:
    """Write the study's tables, ``report.md``, ``study.json`` and ``figures/`` into
    ``out_dir`` from the run folders of ``index`` (``INDEX_COLUMNS``, run folders relative to
    ``root``).

    Returns
    -------
    Path
        The written ``report.md``.
    """
    root, out = Path(root), Path(out_dir)
    table = study_table(index, root)
    summary = summary_table(table)
    savings = savings_frame(table)
    intervals = savings_intervals(table)
    findings = study_findings(table, savings, spec.sections, eco_band_max_m(root, index))
    checks = study_checks(table, savings, spec.sections)

    figs = study_figures(table, summary, intervals, root, out)

    write_csv_atomic(table, out / STUDY_CSV)
    write_csv_atomic(summary, out / STUDY_SUMMARY_CSV)
    write_csv_atomic(savings, out / STUDY_SAVINGS_CSV)
    write_csv_atomic(intervals, out / STUDY_SAVINGS_CI_CSV)
    text = study_markdown(spec, table, summary, intervals, findings, checks, figs)
    report = out / REPORT
    write_text_atomic(text, report)
    write_json_atomic(
        {
            "runs": jsonable(table.to_dict("records")),
            "summary": jsonable(summary.to_dict("records")),
            "savings": jsonable(savings.to_dict("records")),
            "savings_intervals": jsonable(intervals.to_dict("records")),
            "savings_convention": {
                "formula": "(fuel_baseline - fuel) / fuel_baseline * 100, same cycle and seed",
                "baselines": list(BASELINES),
                "interval": f"two-sided {CONFIDENCE_LABEL}, Student's t over the seeds both ran "
                "(mean +- t(n - 1) * sd / sqrt(n), sd with ddof 1); none for one seed",
            },
            "findings": as_records(findings),
            "checks": checks,
            "figures": figs,
            "spec": {"title": spec.title, "intro": spec.intro, "sections": list(spec.sections)},
            "root": os.path.relpath(root, out),
        },
        out / STUDY_JSON,
    )
    return report


def is_study(folder: str | PathLike[str]) -> bool:
    """True when a folder holds a scenario study's ``study.csv`` and ``study.json``."""
    return (Path(folder) / STUDY_CSV).is_file() and (Path(folder) / STUDY_JSON).is_file()


def rebuild_study_report(folder: str | PathLike[str], out_dir: str | PathLike[str]) -> Path:
    """``build_study_report`` again from a study's folder (its ``study.csv`` names the runs,
    its ``study.json`` the report's title, intro and sections), without simulating.

    Raises
    ------
    ValueError
        When the folder's study files are missing or malformed.
    """
    folder = Path(folder)
    try:
        meta = json.loads((folder / STUDY_JSON).read_text())
        spec = StudyReportSpec(
            meta["spec"]["title"], meta["spec"]["intro"], tuple(meta["spec"]["sections"])
        )
        index = pd.read_csv(folder / STUDY_CSV, usecols=list(INDEX_COLUMNS), dtype={"cycle": str})
    except (OSError, KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{folder} is not a study folder: {exc}") from None
    return build_study_report(index, folder / meta.get("root", "."), out_dir, spec)
