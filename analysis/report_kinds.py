"""Every report `platoon report` can build from folders that exist, in one table
(``REPORT_KINDS``), and the choice among them (``report_kind``).

A kind declares its name, what it builds, how it recognises its folders and how it builds the
report from them. The folders carry no explicit marker of the study that wrote them (neither
``summary.json`` nor ``study.json`` nor ``results.parquet`` records one), so each kind
recognises its folders by the files its builder left there; the rules live with the builders
(``is_study``, ``is_safety_study``, ...) and the table is tried in its order, the more specific
kinds first: a study's folder also holds the sweep engine's ``results.parquet``, and anything
else is taken for run folders of the paper's comparison.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from analysis import (
    corridor_report,
    faults,
    predictors_report,
    robustness_report,
    safety_report,
    signals_report,
    study_report,
    sweep_report,
    traffic_report,
)
from analysis.explanations import differences_notes
from analysis.report import build_report
from analysis.runs import RunFormatError, load_run, run_folders, runs_by_strategy
from analysis.sweeps import is_sweep
from outputs.names import COMPARISON, CORRIDOR_CSV, FIGURES_DIR, SIGNALS_CSV, STUDY_JSON


@dataclass(frozen=True)
class ReportRequest:
    """What the caller asks for: the folders to report on, where, and the options."""

    folders: tuple[Path, ...]
    """The folders given (`platoon report DIR [DIR ...]`)."""
    out: Path
    """The report's folder."""
    by: tuple[str, ...] = ()
    """Parameters to group a sweep's tables by (``--by``); empty: every varied parameter."""
    sweep_csv: Path | None = None
    """Fig. 2's table for the paper's report (``--sweep``)."""
    sensitivity_csv: Path | None = None
    """A sensitivity table for the paper's report (``--sensitivity``)."""
    notes: str = ""
    """Markdown added to the paper's report's generated notes on the differences."""
    stamp: str = ""
    """The line the reports of the safety, predictor and fault studies open with."""

    @property
    def one_folder(self) -> Path | None:
        """The folder, when exactly one is given."""
        return self.folders[0] if len(self.folders) == 1 else None

    @property
    def paper_inputs(self) -> bool:
        """True when the request gives a table only the paper's report shows."""
        return self.sweep_csv is not None or self.sensitivity_csv is not None


@dataclass(frozen=True)
class ReportKind:
    """A report `platoon report` builds from folders that exist."""

    name: str
    """Its name in messages."""
    recognised_by: str
    """How it recognises its folders, in words (for the message when none does)."""
    recognises: Callable[[ReportRequest], bool]
    """Whether the request's folders and options are its own."""
    build: Callable[[ReportRequest], Path]
    """Write the report into ``request.out``; returns the report's markdown file.

    Raises ``ValueError`` on a folder that is not what it should be, ``OSError`` when it cannot
    write."""
    writes: tuple[str, ...]
    """What ``build`` writes into ``request.out`` beside the report (``figures/`` last)."""

    def wrote(self, report: Path) -> str:
        """``wrote OUT/report.md, OUT/study.json and OUT/figures/``."""
        others = [
            str(report.parent / name.rstrip("/")) + ("/" if name.endswith("/") else "")
            for name in self.writes
        ]
        if len(others) < 2:
            return "wrote " + " and ".join([str(report), *others])
        return f"wrote {report}, " + ", ".join(others[:-1]) + f" and {others[-1]}"


def _single(
    rule: Callable[[Path], bool], takes_by: bool = False
) -> Callable[[ReportRequest], bool]:
    """A rule on one folder, for a request without the paper's tables (nor ``--by``, unless
    ``takes_by``)."""

    def recognises(request: ReportRequest) -> bool:
        folder = request.one_folder
        if folder is None or request.paper_inputs or (request.by and not takes_by):
            return False
        return rule(folder)

    return recognises


def is_strategy_comparison(folder: Path) -> bool:
    """True when a folder is one run, or sub-folders of pairwise different strategies (what
    `platoon compare` writes, with the sweep engine's ``results.parquet``)."""
    strategies = []
    for candidate in run_folders(folder):
        try:
            strategies.append(load_run(candidate).strategy)
        except RunFormatError:
            return True  # let the paper's report say what is wrong with it
    return bool(strategies) and len(set(strategies)) == len(strategies)


def _is_sweep_report(request: ReportRequest) -> bool:
    folder = request.one_folder
    if folder is None or request.paper_inputs or not is_sweep(folder):
        return False
    return bool(request.by) or not is_strategy_comparison(folder)


def _build_paper(request: ReportRequest) -> Path:
    runs = runs_by_strategy(request.folders)
    notes = differences_notes(runs, request.sensitivity_csv) + request.notes
    return build_report(
        runs,
        request.out,
        sweep_csv=request.sweep_csv,
        sensitivity_csv=request.sensitivity_csv,
        notes=notes,
    )


FIGURES = f"{FIGURES_DIR}/"

REPORT_KINDS: tuple[ReportKind, ...] = (
    ReportKind(
        "study",
        "a scenario study's study.csv and study.json",
        _single(study_report.is_study),
        lambda r: study_report.rebuild_study_report(r.folders[0], r.out),
        (STUDY_JSON, FIGURES),
    ),
    ReportKind(
        "safety",
        f"a safety study's {safety_report.SAFETY_CSV} and results.parquet",
        _single(safety_report.is_safety_study),
        lambda r: safety_report.rebuild_safety_report(r.folders[0], r.out, r.stamp),
        (FIGURES,),
    ),
    ReportKind(
        "predictors",
        f"a predictor study's {predictors_report.PREDICTORS_CSV} and results.parquet",
        _single(predictors_report.is_predictors_study),
        lambda r: predictors_report.rebuild_predictors_report(r.folders[0], r.out, r.stamp),
        (FIGURES,),
    ),
    ReportKind(
        "traffic",
        f"a traffic study's {traffic_report.TRAFFIC_CSV} and results.parquet",
        _single(traffic_report.is_traffic_study),
        lambda r: traffic_report.rebuild_traffic_report(r.folders[0], r.out, r.stamp),
        (FIGURES,),
    ),
    ReportKind(
        "faults",
        f"a fault study's {faults.FAULTS_CSV} and results.parquet",
        _single(faults.is_faults_study),
        lambda r: faults.rebuild_faults_report(r.folders[0], r.out, r.stamp),
        (faults.FAULTS_CSV, faults.CELLS_CSV, FIGURES),
    ),
    ReportKind(
        "robustness",
        f"a robustness study's {robustness_report.ROBUSTNESS_CSV} and results.parquet",
        _single(robustness_report.is_robustness_study),
        lambda r: robustness_report.rebuild_robustness_report(r.folders[0], r.out, r.stamp),
        (FIGURES,),
    ),
    ReportKind(
        "corridor",
        f"a corridor study's {CORRIDOR_CSV} and results.parquet",
        _single(corridor_report.is_corridor_study),
        lambda r: corridor_report.rebuild_corridor_report(r.folders[0], r.out, r.stamp),
        (FIGURES,),
    ),
    ReportKind(
        "signals",
        f"a signals study's {SIGNALS_CSV} and results.parquet",
        _single(signals_report.is_signals_study),
        lambda r: signals_report.rebuild_signals_report(r.folders[0], r.out, r.stamp),
        (),
    ),
    ReportKind(
        "sweep",
        "one folder with results.parquet (with --by, or not one run per strategy)",
        _is_sweep_report,
        lambda r: sweep_report.build_sweep_report(r.folders[0], r.out, r.by or None),
        (sweep_report.SUMMARY_CSV, FIGURES),
    ),
    ReportKind(
        "paper",
        "run folders (summary.json in them or in their sub-folders), one per strategy, "
        "without --by",
        lambda r: not r.by,
        _build_paper,
        (COMPARISON, FIGURES),
    ),
)
"""The kinds, tried in this order (``report_kind``)."""


def report_kind(request: ReportRequest, kinds: Sequence[ReportKind] = REPORT_KINDS) -> ReportKind:
    """The first kind that recognises the request.

    Raises
    ------
    ValueError
        When none does, naming each known kind and what it recognises.
    """
    for kind in kinds:
        if kind.recognises(request):
            return kind
    given = ", ".join(str(f) for f in request.folders) + (" with --by" if request.by else "")
    known = "; ".join(f"{k.name}: {k.recognised_by}" for k in kinds)
    raise ValueError(f"no report for {given}; the known kinds are {known}")


def build(request: ReportRequest) -> tuple[ReportKind, Path]:
    """Build the report the request's kind builds; returns the kind and the report."""
    kind = report_kind(request)
    return kind, kind.build(request)
