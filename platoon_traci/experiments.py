"""Experiments of the paper's Section IV: many independent runs, in worker processes.

- ``compare``: eco, dmpc and idm on one scenario (Tables III-V, Fig. 3-4).
- ``sweep_gap``: eco for each desired gap d_s (Fig. 2).
- ``sensitivity``: the three strategies as each parameter the paper leaves open moves, one at a
  time (how robust Tables III and IV are to our choices).

libsumo allows one simulation per process and is not thread-safe, so runs never execute in the
calling process: each goes to a worker of a process pool started with ``spawn`` (a forked child
would inherit the parent's libsumo and CasADi state). With the SUMO world every run gets a fresh
worker (``max_tasks_per_child=1``); the ideal world loads no libsumo, so its workers are reused.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import shutil
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_EXCEPTION, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import pandas as pd

from analysis import paper
from analysis.tables import improvement_from_fuel
from controllers.platoon import PlatoonParams
from platoon_traci.cycle import DriveCycle, InputError
from platoon_traci.loop import steps_per_control
from platoon_traci.records import write_csv_atomic
from platoon_traci.run import WORLDS, prepare_out_dir, run_scenario
from platoon_traci.scenario import ScenarioParams

COMPARE_STRATEGIES = paper.STRATEGIES
"""Strategies of ``compare`` and ``sensitivity``, in the paper's order: eco, dmpc, idm."""
SWEEP_STRATEGY = "eco"
"""Fig. 2 sweeps the desired gap under Eco-DMPC."""
DEFAULT_GAPS_M = (3.0, 5.0, 8.0, 10.0, 15.0, 20.0)
"""Desired gaps d_s of the Fig. 2 sweep [m]."""
DEFAULT_JOBS = 2
"""Worker processes (the reference machine has two cores)."""
SWEEP_CSV = "sweep.csv"
SENSITIVITY_CSV = "sensitivity.csv"
SAVINGS_CSV = "sensitivity_savings.csv"
BASELINE_DIR = "baseline"
"""Sensitivity sub-folder of the runs with every parameter at its base value."""
REPRODUCE_DIRS = {
    "compare": "compare",
    "sweep": "sweep-gap",
    "sensitivity": "sensitivity",
    "report": "report",
}
"""Sub-folders of ``reproduce``'s output folder."""
RESULTS_MD = "results.md"

Echo = Callable[[str], None]


# --- running many scenarios -------------------------------------------------------------------


@dataclass(frozen=True)
class RunSpec:
    """One run to execute in a worker."""

    name: str
    """Label of the run in progress lines, e.g. ``eco`` or ``tau_s=0.3/idm``."""
    scenario: ScenarioParams
    """The scenario, strategy included."""
    params: PlatoonParams
    """The controllers' parameters."""
    out_dir: Path
    """Folder of ``trajectories.csv`` and ``summary.json``."""
    world_kind: str
    """``sumo`` or ``ideal``."""


@dataclass(frozen=True)
class RunResult:
    """A finished run: where it wrote and what its ``summary.json`` says."""

    spec: RunSpec
    summary: dict[str, Any]

    @property
    def out_dir(self) -> Path:
        return self.spec.out_dir

    @property
    def fuel_l(self) -> dict[str, float]:
        return self.summary["fuel_l"]


def _execute(spec: RunSpec) -> dict[str, Any]:
    """Worker body: one run, no progress bar (the parent prints one line per finished run)."""
    return run_scenario(
        spec.scenario, spec.params, spec.out_dir, spec.world_kind, quiet=True
    ).summary


def check_jobs(jobs: int) -> int:
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"--jobs must be an integer >= 1, got {jobs!r}")
    return jobs


def _check_spec(spec: RunSpec, cycles: dict[str, DriveCycle]) -> None:
    """Fail in the parent, before any worker starts, on what can be checked without SUMO."""
    if spec.world_kind not in WORLDS:
        raise InputError(f"unknown world {spec.world_kind!r}; choose one of {', '.join(WORLDS)}")
    if spec.scenario.gui:
        raise InputError(
            "--gui is only for `platoon run` (experiments run several simulations at once)"
        )
    if spec.scenario.cycle_path not in cycles:
        cycles[spec.scenario.cycle_path] = DriveCycle.from_csv(spec.scenario.cycle_path)
    try:
        steps_per_control(spec.params.dmpc.sample_time_s, spec.scenario.step_length_s)
    except ValueError as exc:
        raise InputError(str(exc)) from None


def _progress_line(done: int, total: int, result: RunResult) -> str:
    s = result.summary
    return (
        f"[{done}/{total}] {result.spec.name}: fuel {s['fuel_l']['total']:.2f} L, "
        f"average gap {s['avg_gap_m']:.2f} m, {s['duration_s']:.0f} s simulated in "
        f"{s['wall_time_s']:.1f} s -> {result.out_dir}"
    )


def run_all(
    specs: Sequence[RunSpec], jobs: int = DEFAULT_JOBS, echo: Echo | None = print
) -> list[RunResult]:
    """Execute ``specs`` in a pool of at most ``jobs`` spawned worker processes.

    Parameters
    ----------
    specs
        The runs; their output folders must differ.
    jobs
        Maximum number of worker processes [-].
    echo
        Called with one line per finished run; None for silence.

    Returns
    -------
    list of RunResult
        In the order of ``specs``.

    Raises
    ------
    InputError
        On bad input, found before any run starts or reported by a worker; the remaining runs
        are cancelled.
    """
    check_jobs(jobs)
    if not specs:
        return []
    folders = [s.out_dir.resolve() for s in specs]
    if len(set(folders)) != len(folders):
        raise ValueError("two runs would write into the same folder")
    cycles: dict[str, DriveCycle] = {}
    for spec in specs:
        _check_spec(spec, cycles)
    for spec in specs:
        prepare_out_dir(spec.out_dir)

    fresh = any(s.world_kind == "sumo" for s in specs)  # libsumo: one simulation per process
    pool = ProcessPoolExecutor(
        max_workers=min(jobs, len(specs)),
        mp_context=multiprocessing.get_context("spawn"),
        max_tasks_per_child=1 if fresh else None,
    )
    results: dict[int, RunResult] = {}
    try:
        futures: dict[Future, int] = {pool.submit(_execute, s): i for i, s in enumerate(specs)}
        pending = set(futures)
        while pending:
            finished, pending = wait(pending, return_when=FIRST_EXCEPTION)
            for future in finished:
                i = futures[future]
                results[i] = RunResult(specs[i], future.result())  # re-raises a worker's error
                if echo is not None:
                    echo(_progress_line(len(results), len(specs), results[i]))
    except BaseException:
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return [results[i] for i in range(len(specs))]


# --- compare ----------------------------------------------------------------------------------


def _compare_specs(
    scenario_base: ScenarioParams,
    params: PlatoonParams,
    out_dir: Path,
    world_kind: str,
    prefix: str = "",
) -> list[RunSpec]:
    return [
        RunSpec(
            f"{prefix}{strategy}",
            replace(scenario_base, strategy=strategy),
            params,
            out_dir / strategy,
            world_kind,
        )
        for strategy in COMPARE_STRATEGIES
    ]


def compare(
    scenario_base: ScenarioParams,
    params: PlatoonParams,
    out_dir: str | Path,
    world_kind: str = "sumo",
    quiet: bool = False,
    jobs: int = DEFAULT_JOBS,
    echo: Echo = print,
) -> dict[str, RunResult]:
    """Run eco, dmpc and idm on the same scenario into ``out_dir/<strategy>/``.

    Parameters
    ----------
    scenario_base
        The scenario; its ``strategy`` is replaced by each of ``COMPARE_STRATEGIES``.
    params
        The controllers' parameters, shared by the three runs.
    out_dir
        Parent folder of the three run folders.
    world_kind
        ``sumo`` or ``ideal``.
    quiet
        No progress lines.
    jobs
        Worker processes [-].

    Returns
    -------
    dict
        ``RunResult`` by strategy.
    """
    specs = _compare_specs(scenario_base, params, Path(out_dir), world_kind)
    results = run_all(specs, jobs, None if quiet else echo)
    return {spec.scenario.strategy: result for spec, result in zip(specs, results, strict=True)}


# --- Fig. 2: the desired-gap sweep ------------------------------------------------------------


def parse_gaps(text: str) -> tuple[float, ...]:
    """``"3,5,8"`` -> (3.0, 5.0, 8.0); finite, >= 0 and distinct, else ``InputError``."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise InputError(
            f"--gaps must be a comma-separated list of gaps in m, e.g. 3,5,8; got {text!r}"
        )
    gaps = []
    for item in items:
        try:
            gaps.append(float(item))
        except ValueError:
            raise InputError(f"--gaps: {item!r} is not a number (in {text!r})") from None
    return check_gaps(gaps)


def check_gaps(gaps: Iterable[float]) -> tuple[float, ...]:
    values = tuple(float(g) for g in gaps)
    if not values:
        raise InputError("--gaps needs at least one desired gap")
    for g in values:
        if not (math.isfinite(g) and g >= 0):
            raise InputError(f"--gaps: every desired gap must be a finite number >= 0 m, got {g:g}")
    if len(set(values)) != len(values):
        raise InputError(f"--gaps: repeated desired gap in {', '.join(f'{g:g}' for g in values)}")
    return values


def gap_run_dir(out_dir: Path, gap_m: float) -> Path:
    return out_dir / f"gap_{gap_m:g}m"


def sweep_frame(gaps: Sequence[float], results: Sequence[RunResult]) -> pd.DataFrame:
    """The sweep table: ``desired_gap_m, total_fuel_l, fuel_truck0_l, .., avg_gap_m``."""
    rows = []
    for gap, result in zip(gaps, results, strict=True):
        fuel = result.fuel_l
        row: dict[str, float] = {"desired_gap_m": gap, "total_fuel_l": fuel["total"]}
        row.update({f"fuel_{truck}_l": value for truck, value in fuel.items() if truck != "total"})
        row["avg_gap_m"] = result.summary["avg_gap_m"]
        rows.append(row)
    return pd.DataFrame(rows).sort_values("desired_gap_m").reset_index(drop=True)


def sweep_gap(
    gaps: Iterable[float],
    scenario_base: ScenarioParams,
    params: PlatoonParams,
    out_dir: str | Path,
    world_kind: str = "sumo",
    quiet: bool = False,
    jobs: int = DEFAULT_JOBS,
    echo: Echo = print,
) -> pd.DataFrame:
    """Fig. 2: Eco-DMPC for each desired gap d_s; writes ``out_dir/sweep.csv``.

    Each run goes to ``out_dir/gap_<d_s>m/``. The followers start at rest at gap d_s (the
    scenario places them from ``DmpcParams.desired_gap_m``); the leader's initial gap to the HDV
    is the scenario's and does not change with d_s.

    Returns
    -------
    DataFrame
        One row per gap, sorted by gap: ``desired_gap_m`` [m], ``total_fuel_l`` [L],
        ``fuel_<truck>_l`` [L] per truck, ``avg_gap_m`` [m].
    """
    values = check_gaps(gaps)
    out = Path(out_dir)
    scenario = replace(scenario_base, strategy=SWEEP_STRATEGY)
    specs = [
        RunSpec(
            f"d_s={g:g} m",
            scenario,
            replace(params, dmpc=_checked(replace, params.dmpc, desired_gap_m=g)),
            gap_run_dir(out, g),
            world_kind,
        )
        for g in values
    ]
    results = run_all(specs, jobs, None if quiet else echo)
    frame = sweep_frame(values, results)
    write_csv_atomic(frame, out / SWEEP_CSV)
    return frame


# --- sensitivity to the open parameters -------------------------------------------------------


Setting = tuple[ScenarioParams, PlatoonParams]


@dataclass(frozen=True)
class OpenParameter:
    """One parameter the paper leaves open, and the values the sensitivity study tries."""

    name: str
    """Name in ``sensitivity.csv``, with its unit suffix."""
    values: tuple[float, ...]
    """Values tried; the base value is always added."""
    get: Callable[[ScenarioParams, PlatoonParams], float]
    """Its value in a setting."""
    set: Callable[[ScenarioParams, PlatoonParams, float], Setting]
    """The setting with the parameter changed."""
    why: str
    """Where the values come from (shown in the report)."""


def _checked(build: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    try:
        return build(*args, **kwargs)
    except ValueError as exc:
        raise InputError(str(exc)) from None


OPEN_PARAMETERS: tuple[OpenParameter, ...] = (
    OpenParameter(
        "tau_s",
        (0.3, 0.5, 0.8),
        lambda s, p: p.vehicle.tau_s,
        lambda s, p, v: (s, replace(p, vehicle=_checked(replace, p.vehicle, tau_s=v))),
        "actuation lag of eq. 4, not given in the paper: a fast, a typical and a slow heavy truck",
    ),
    OpenParameter(
        "rolling_lambda0",
        (1.0, 1.25, 1.75),
        lambda s, p: p.fuel.rolling_lambda0,
        lambda s, p, v: (s, replace(p, fuel=_checked(replace, p.fuel, rolling_lambda0=v))),
        "road-surface factor lambda_0 of the VT-CPFM rolling resistance (lambda_1, lambda_2 = "
        "0.0328, 4.575, the radial-tyre constants, stay): 1.25 is the heavy-duty default, 1.75 "
        "the light-duty VT-CPFM default, 1.0 a smoother road",
    ),
    OpenParameter(
        "leader_initial_gap_m",
        (5.0, 15.0, 30.0),
        lambda s, p: s.leader_initial_gap_m,
        lambda s, p, v: (_checked(replace, s, leader_initial_gap_m=v), p),
        "leader's gap to the HDV at rest at t = 0, not given in the paper: d_s, and two larger "
        "gaps inside the Eco-NMPC's 5-45 m band",
    ),
    OpenParameter(
        "step_length_s",
        (0.1, 0.2),
        lambda s, p: s.step_length_s,
        lambda s, p, v: (_checked(replace, s, step_length_s=v), p),
        "SUMO step (plant clock; the control period stays Ts = 1 s): how finely the lagged plant "
        "is integrated between control instants",
    ),
)
"""The sensitivity grid: each parameter moves alone, the others stay at their base values."""


def _value_dir(name: str, value: float) -> str:
    return f"{name}={value:g}"


def sensitivity(
    scenario_base: ScenarioParams,
    params: PlatoonParams,
    out_dir: str | Path,
    world_kind: str = "sumo",
    quiet: bool = False,
    jobs: int = DEFAULT_JOBS,
    open_parameters: Sequence[OpenParameter] = OPEN_PARAMETERS,
    echo: Echo = print,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Table III totals and Table IV savings as each open parameter moves alone.

    The base setting runs once, into ``out_dir/baseline/<strategy>/``; every other value of a
    parameter runs the three strategies into ``out_dir/<parameter>=<value>/<strategy>/``.
    Writes ``out_dir/sensitivity.csv`` and ``out_dir/sensitivity_savings.csv``.

    Returns
    -------
    (DataFrame, DataFrame)
        The totals: ``parameter, value, baseline, strategy, total_fuel_l`` [L], ``avg_gap_m``
        [m]; and the savings: ``parameter, value, baseline`` and one ``<a>_vs_<b>_pct`` column
        per Table IV comparison [%] (positive when a burns less).
    """
    out = Path(out_dir)
    specs = _compare_specs(
        scenario_base, params, out / BASELINE_DIR, world_kind, prefix=f"{BASELINE_DIR}/"
    )
    cells: list[tuple[str, float, bool, int]] = []  # parameter, value, baseline, first spec
    for parameter in open_parameters:
        base_value = parameter.get(scenario_base, params)
        for value in sorted(set(parameter.values) | {base_value}):
            if value == base_value:
                cells.append((parameter.name, value, True, 0))
                continue
            scenario, varied = parameter.set(scenario_base, params, value)
            folder = _value_dir(parameter.name, value)
            cells.append((parameter.name, value, False, len(specs)))
            specs += _compare_specs(scenario, varied, out / folder, world_kind, prefix=f"{folder}/")
    results = run_all(specs, jobs, None if quiet else echo)

    rows, savings = [], []
    for name, value, is_base, first in cells:
        runs = dict(
            zip(COMPARE_STRATEGIES, results[first : first + len(COMPARE_STRATEGIES)], strict=True)
        )
        for strategy, result in runs.items():
            rows.append(
                {
                    "parameter": name,
                    "value": value,
                    "baseline": is_base,
                    "strategy": strategy,
                    "total_fuel_l": result.fuel_l["total"],
                    "avg_gap_m": result.summary["avg_gap_m"],
                }
            )
        improvement = improvement_from_fuel({k: r.fuel_l for k, r in runs.items()})
        totals = improvement[improvement["truck"] == paper.TOTAL]
        row: dict[str, Any] = {"parameter": name, "value": value, "baseline": is_base}
        row.update(
            {
                f"{c}_pct": v
                for c, v in zip(totals["comparison"], totals["improvement_pct"], strict=True)
            }
        )
        savings.append(row)
    table, savings_table = pd.DataFrame(rows), pd.DataFrame(savings)
    write_csv_atomic(table, out / SENSITIVITY_CSV)
    write_csv_atomic(savings_table, out / SAVINGS_CSV)
    return table, savings_table


# --- the report and docs/results.md -----------------------------------------------------------


def write_report(
    run_dirs: dict[str, Path],
    out_dir: str | Path,
    sweep_csv: str | Path | None = None,
    sensitivity_csv: str | Path | None = None,
) -> Path:
    """``report.md``, ``comparison.json`` and ``figures/`` from run folders keyed by strategy,
    with the generated notes of ``analysis.explanations`` on why our numbers differ."""
    # matplotlib is imported here, not at module level: workers import this module.
    from analysis.explanations import differences_notes
    from analysis.report import build_report

    notes = differences_notes(run_dirs, sensitivity_csv)
    if sensitivity_csv is not None:
        notes += "\n" + grid_notes(pd.read_csv(sensitivity_csv)["parameter"].unique())
    return build_report(
        run_dirs, out_dir, sweep_csv=sweep_csv, sensitivity_csv=sensitivity_csv, notes=notes
    )


def grid_notes(names: Iterable[str]) -> str:
    """Markdown list: the values tried for each open parameter in ``names``, and why."""
    lines = []
    for parameter in OPEN_PARAMETERS:
        if parameter.name in set(names):
            values = ", ".join(f"{v:g}" for v in parameter.values)
            lines.append(f"- `{parameter.name}` in {{{values}}}: {parameter.why}.")
    return ("Sensitivity grid:\n\n" + "\n".join(lines) + "\n") if lines else ""


def _git(root: Path, *args: str) -> str:
    return subprocess.run(
        ["git", *args], cwd=root, capture_output=True, text=True, timeout=10, check=True
    ).stdout


def _code_version() -> str:
    """``git <short hash>`` of the source tree, ``+ uncommitted changes`` when dirty."""
    root = Path(__file__).resolve().parent.parent
    try:
        head = _git(root, "rev-parse", "--short", "HEAD")
        dirty = _git(root, "status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return "an unknown revision (no git)"
    return f"git {head.strip()}" + (" + uncommitted changes" if dirty.strip() else "")


def publish_report(report_dir: Path, docs_dir: Path, command: str) -> Path:
    """Copy ``report_dir/report.md`` to ``docs_dir/results.md`` and its figures to
    ``docs_dir/figures/`` (the report's relative links then work from ``docs_dir``)."""
    from analysis.report import FIGURES_DIR, REPORT

    text = (report_dir / REPORT).read_text()
    heading, _, body = text.partition("\n")
    stamp = (
        f"> Generated by `{command}` from {_code_version()}. Do not edit by hand: rerun "
        f"the command. Run folders named below are under the command's `--out`.\n"
    )
    figures = docs_dir / FIGURES_DIR
    figures.mkdir(parents=True, exist_ok=True)
    for png in sorted((report_dir / FIGURES_DIR).glob("*.png")):
        shutil.copy2(png, figures / png.name)
    target = docs_dir / RESULTS_MD
    fd, tmp = tempfile.mkstemp(dir=docs_dir, prefix=f".{RESULTS_MD}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as handle:
            handle.write(f"{heading}\n\n{stamp}{body}")
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def reproduce(
    scenario_base: ScenarioParams,
    params: PlatoonParams,
    out_dir: str | Path,
    docs_dir: str | Path,
    world_kind: str = "sumo",
    quiet: bool = False,
    jobs: int = DEFAULT_JOBS,
    command: str = "platoon reproduce",
    echo: Echo = print,
) -> Path:
    """Everything the paper's Section IV needs, then ``docs_dir/results.md``.

    Runs ``compare``, ``sweep_gap`` over ``DEFAULT_GAPS_M`` and ``sensitivity`` into
    ``out_dir/{compare,sweep-gap,sensitivity}/``, builds the report in ``out_dir/report/`` and
    publishes it with ``publish_report``.

    Returns
    -------
    Path
        The written ``results.md``.
    """
    out, docs = Path(out_dir), Path(docs_dir)
    try:
        docs.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot write to docs folder {docs}: {exc.strerror or exc}") from None
    say = (lambda _: None) if quiet else echo
    clock = time.perf_counter()

    def phase_done(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        say(f"{name} done in {now - clock:.0f} s")
        clock = now

    runs = compare(
        scenario_base, params, out / REPRODUCE_DIRS["compare"], world_kind, quiet, jobs, echo
    )
    phase_done("compare")
    sweep_dir = out / REPRODUCE_DIRS["sweep"]
    sweep_gap(DEFAULT_GAPS_M, scenario_base, params, sweep_dir, world_kind, quiet, jobs, echo)
    phase_done("sweep-gap")
    sens_dir = out / REPRODUCE_DIRS["sensitivity"]
    sensitivity(scenario_base, params, sens_dir, world_kind, quiet, jobs, echo=echo)
    phase_done("sensitivity")
    report_dir = out / REPRODUCE_DIRS["report"]
    write_report(
        {k: r.out_dir for k, r in runs.items()},
        report_dir,
        sweep_csv=sweep_dir / SWEEP_CSV,
        sensitivity_csv=sens_dir / SENSITIVITY_CSV,
    )
    results = publish_report(report_dir, docs, command)
    phase_done("report")
    return results
