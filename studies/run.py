"""Running a study: its cases on the sweep engine, then its tables, figures and report.

Every study checks all its cases before the first one runs, runs them on one ``Engine`` (a
local Dask cluster or an existing scheduler), writes the engine's ``results.parquet`` and
``results.csv`` into its folder, and builds its own outputs from that table and the run folders.
A study needs all its runs: if one fails, the others still finish, then ``CasesFailed`` says
which failed and why.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from analysis.explanations import differences_notes
from analysis.report import build_report
from analysis.study_report import build_study_report
from analysis.study_spec import StudyReportSpec
from outputs.names import (
    FIGURES_DIR,
    RESULTS_CSV,
    RUN_LOG,
    SAVINGS_CSV,
    SENSITIVITY_CSV,
    SWEEP_CSV,
)
from outputs.writing import write_csv_atomic
from platoon_sweep.cases import Case
from platoon_sweep.engine import CasesFailed, Engine, OnResult
from platoon_traci.cycle import InputError
from studies.publish import publish_report
from studies.specs import (
    DEFAULT_GAPS_M,
    OPEN_PARAMETERS,
    OpenParameter,
    ScenarioStudy,
    check_strategies,
    compare_cases,
    default_strategies,
    grid_notes,
    scenario_study_cases,
    sensitivity_cases,
    sweep_gap_cases,
)
from studies.tables import sensitivity_frames, sweep_frame

Echo = Callable[[str], None]
Options = Mapping[str, Any]
REPRODUCE_DIRS = {
    "compare": "compare",
    "sweep": "sweep-gap",
    "sensitivity": "sensitivity",
    "report": "report",
}
"""Sub-folders of ``reproduce``'s output folder."""


def progress_lines(out_dir: Path, echo: Echo | None) -> OnResult:
    """One line per finished run (``[3/9] tau_s=0.3/idm: fuel 45.12 L, ...``), or silence."""

    def on_result(done: int, total: int, case: Case, row: Mapping[str, Any]) -> None:
        if echo is None:
            return
        if row["status"] != "ok":
            echo(f"[{done}/{total}] {case.label}: {row['status']}: {row['error']}")
            return
        if row.get("mode") == "fleet":
            echo(
                f"[{done}/{total}] {case.label}: {row['fleet_fuel_l_per_100km']:.2f} L/100 km, "
                f"{100 * row['platoons_platooned_share']:.1f} % platooned, "
                f"{row['duration_s']:.0f} s simulated in {row['wall_time_s']:.1f} s -> "
                f"{out_dir / case.folder}"
            )
            return
        echo(
            f"[{done}/{total}] {case.label}: fuel {row['fuel_total_l']:.2f} L, "
            f"average gap {row['avg_gap_m']:.2f} m, {row['duration_s']:.0f} s simulated in "
            f"{row['wall_time_s']:.1f} s -> {out_dir / case.folder}"
        )

    return on_result


def run_cases(
    engine: Engine, cases: Sequence[Case], out_dir: Path, echo: Echo | None
) -> pd.DataFrame:
    """Run a study's cases (never resumed: a study always recomputes), all of which must succeed.

    Returns
    -------
    DataFrame
        The engine's results table.

    Raises
    ------
    CasesFailed
        When a case did not finish; its error and its ``run.log`` are named.
    """
    outcome = engine.run(cases, out_dir, resume=False, on_result=progress_lines(out_dir, echo))
    table = outcome.table
    bad = table[table["status"] != "ok"]
    if len(bad):
        first = bad.iloc[0]
        label = next(c.label for c in cases if c.case_id == first["case_id"])
        raise CasesFailed(
            f"{len(bad)} of {len(table)} runs failed; {label}: {first['error']} "
            f"(see {out_dir / RESULTS_CSV} and {out_dir / first['run_dir'] / RUN_LOG})"
        )
    return table


def compare(
    base: Options,
    out_dir: Path,
    engine: Engine,
    echo: Echo | None = print,
    strategies: Sequence[str] | None = None,
) -> dict[str, Path]:
    """``strategies`` (default: ``default_strategies`` of the base's world) on the same
    scenario into ``out_dir/<strategy>/``; run folders by strategy."""
    chosen = _strategies(base, strategies)
    cases = compare_cases(base, strategies=chosen)
    run_cases(engine, cases, out_dir, echo)
    return {s: out_dir / c.folder for s, c in zip(chosen, cases, strict=True)}


def _strategies(base: Options, strategies: Sequence[str] | None) -> tuple[str, ...]:
    world = base.get("world", "sumo")
    if strategies is None:
        return default_strategies(world)
    return check_strategies(strategies, world)


def sweep_gap(
    base: Options,
    gaps: Iterable[float],
    out_dir: Path,
    engine: Engine,
    echo: Echo | None = print,
) -> pd.DataFrame:
    """Fig. 2: Eco-DMPC for each desired gap d_s into ``out_dir/gap_<d_s>m/``; writes and returns
    ``sweep.csv``: one row per gap, sorted, ``desired_gap_m`` [m], ``total_fuel_l`` [L],
    ``fuel_<truck>_l`` [L], ``avg_gap_m`` [m]."""
    gap_cases = sweep_gap_cases(base, gaps)
    table = run_cases(engine, [c for _, c in gap_cases], out_dir, echo)
    frame = sweep_frame(gap_cases, table)
    write_csv_atomic(frame, out_dir / SWEEP_CSV)
    return frame


def sensitivity(
    base: Options,
    out_dir: Path,
    engine: Engine,
    echo: Echo | None = print,
    open_parameters: Sequence[OpenParameter] = OPEN_PARAMETERS,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Table III totals and Table IV savings as each open parameter moves alone.

    The base setting runs once, into ``out_dir/baseline/<strategy>/``; every other value of a
    parameter runs the three strategies into ``out_dir/<parameter>=<value>/<strategy>/``.
    Writes ``sensitivity.csv`` and ``sensitivity_savings.csv`` (columns in docs/outputs.md).
    """
    cases, cells = sensitivity_cases(base, open_parameters)
    table = run_cases(engine, cases, out_dir, echo)
    long, savings = sensitivity_frames(cells, table)
    write_csv_atomic(long, out_dir / SENSITIVITY_CSV)
    write_csv_atomic(savings, out_dir / SAVINGS_CSV)
    return long, savings


def write_report(
    run_dirs: Mapping[str, Path],
    out_dir: Path,
    sweep_csv: Path | None = None,
    sensitivity_csv: Path | None = None,
) -> Path:
    """``report.md``, ``comparison.json`` and ``figures/`` from run folders keyed by strategy,
    with the generated notes of ``analysis.explanations`` on why our numbers differ."""
    notes = differences_notes(run_dirs, sensitivity_csv)
    if sensitivity_csv is not None:
        notes += "\n" + grid_notes(pd.read_csv(sensitivity_csv)["parameter"].unique())
    return build_report(
        run_dirs, out_dir, sweep_csv=sweep_csv, sensitivity_csv=sensitivity_csv, notes=notes
    )


def reproduce(
    base: Options,
    out_dir: Path,
    docs_dir: Path,
    engine: Engine,
    command: str = "platoon reproduce",
    echo: Echo | None = print,
    strategies: Sequence[str] | None = None,
) -> Path:
    """Everything the paper's Section IV needs, then ``docs_dir/results.md``.

    Runs the compare cases of ``strategies`` (default: every registered strategy, the paper's
    three and those beyond it), the sweep-gap (``DEFAULT_GAPS_M``) and the sensitivity cases
    (the paper's three strategies) into ``out_dir/{compare,sweep-gap,sensitivity}/`` on one
    engine, builds the report in ``out_dir/report/`` and publishes it with ``publish_report``.
    """
    chosen = _strategies(base, strategies)
    _docs_folder(docs_dir)
    # Every case is checked before the first runs; the cluster is sized for the largest phase.
    engine.expected_cases = max(
        len(compare_cases(base, strategies=chosen)),
        len(sweep_gap_cases(base, DEFAULT_GAPS_M)),
        len(sensitivity_cases(base)[0]),
    )
    clock = time.perf_counter()

    def phase_done(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        if echo is not None:
            echo(f"{name} done in {now - clock:.0f} s")
        clock = now

    runs = compare(base, out_dir / REPRODUCE_DIRS["compare"], engine, echo, chosen)
    phase_done("compare")
    sweep_dir = out_dir / REPRODUCE_DIRS["sweep"]
    sweep_gap(base, DEFAULT_GAPS_M, sweep_dir, engine, echo)
    phase_done("sweep-gap")
    sens_dir = out_dir / REPRODUCE_DIRS["sensitivity"]
    sensitivity(base, sens_dir, engine, echo)
    phase_done("sensitivity")
    report_dir = out_dir / REPRODUCE_DIRS["report"]
    write_report(
        runs,
        report_dir,
        sweep_csv=sweep_dir / SWEEP_CSV,
        sensitivity_csv=sens_dir / SENSITIVITY_CSV,
    )
    results = publish_report(report_dir, docs_dir, command)
    phase_done("report")
    return results


def _docs_folder(docs_dir: Path) -> None:
    try:
        docs_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot write to docs folder {docs_dir}: {exc.strerror or exc}") from None


def scenario_study(
    base: Options,
    study: ScenarioStudy,
    out_dir: Path,
    engine: Engine,
    *,
    strategies: Sequence[str] | None = None,
    cycles: Sequence[str] | None = None,
    seeds: Sequence[int] | None = None,
    docs_dir: Path | None = None,
    command: str = "",
    echo: Echo | None = print,
) -> Path:
    """A scenario study (`platoon motorway`, `platoon hills`): every cycle x seed x variant into
    ``out_dir/<cycle>/seed<seed>/<variant>/``, then its report in ``out_dir``
    (``analysis.study_report``), published as ``docs_dir/<study.name>.md`` when ``docs_dir``
    is given.

    Returns
    -------
    Path
        The published report, or ``out_dir/report.md`` without ``docs_dir``.
    """
    chosen = _strategies(base, strategies)
    cases = scenario_study_cases(base, study, chosen, cycles or study.cycles, seeds or study.seeds)
    if docs_dir is not None:
        _docs_folder(docs_dir)
    run_cases(engine, [c.case for c in cases], out_dir, echo)
    index = pd.DataFrame(
        {
            "cycle": [c.cycle for c in cases],
            "seed": [c.seed for c in cases],
            "variant": [c.variant.name for c in cases],
            "strategy": [c.variant.strategy for c in cases],
            "run_dir": [c.case.folder for c in cases],
        }
    )
    spec = StudyReportSpec(study.title, study.about, study.sections)
    report = build_study_report(index, out_dir, out_dir, spec)
    if docs_dir is None:
        return report
    return publish_report(out_dir, docs_dir, command or f"platoon {study.name}", f"{study.name}.md")


def report_here_and_in_docs(
    build: Callable[[Path, str], Path], out_dir: Path, docs_dir: Path | None, name: str
) -> list[Path]:
    """``build(report_dir, figures_subdir)`` into ``out_dir`` (figures under ``figures/``) and,
    with ``docs_dir``, into it as well (figures under ``figures/<name>/``)."""
    written = [build(out_dir, FIGURES_DIR)]
    if docs_dir is not None:
        written.append(build(docs_dir, f"{FIGURES_DIR}/{name}"))
    return written
