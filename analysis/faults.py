"""The fault study's tables, heat maps and report, from the sweep engine's results table.

The run table has one row per run: its seed and fault settings, collisions, safety overrides,
the followers' L-infinity spacing errors and whether they still decrease along the platoon
(string stability), the platoon's fuel and its change against the fault-free run of the same
seed, and what the V2V channel did. The cell table has one row per fault setting: over the
seeds, the fuel change paired by seed with its confidence interval (``analysis.confidence``)
and the worst of the safety figures. With one seed the report shows the run table, with more
the cell table.
"""

from __future__ import annotations

import math
import re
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
    paired_saving_pct,
)
from analysis.runs import RunFormatError
from analysis.sweeps import read_results
from outputs.names import FIGURES_DIR, RESULTS_PARQUET
from outputs.writing import write_csv_atomic, write_text_atomic

FAULTS_MD = "faults.md"
FAULTS_CSV = "faults.csv"
CELLS_CSV = "faults_cells.csv"
HEATMAP_PNG = "faults_heatmap.png"
SETTINGS = ("v2v_delay", "v2v_loss", "gap_noise_std", "speed_noise_std")
SETTING_COLUMNS = ("delay_s", "loss", "gap_noise_std_m", "speed_noise_std_mps")
"""The fault settings as the tables name them (``SETTINGS``, in that order)."""
STRING_TOLERANCE_M = 1e-6
"""L-infinity norms may grow by this much and still count as non-increasing [m]."""
_LINF = re.compile(r"linf_spacing_error_(truck\d+)_m")
_LINF_TRUCK = re.compile(r"linf_truck\d+_m")


@dataclass(frozen=True)
class FaultRun:
    """One run of the fault study: where it sits in the grid."""

    seed: int
    """SUMO seed: the traffic and the draws of the V2V losses and the sensor noise."""
    faults: Mapping[str, float]
    """Its fault settings, `run` options by dest (``SETTINGS``)."""
    folder: str
    """Its run folder, relative to the study's folder."""


def faults_table(cases: Sequence[tuple[FaultRun, Any]], results: pd.DataFrame) -> pd.DataFrame:
    """One row per run, in the grid's order; each seed's first run is its fault-free
    reference."""
    rows = {row["case_id"]: row for row in results.to_dict("records")}
    out = []
    reference: dict[int, float] = {}
    for run, case in cases:
        faults = run.faults
        row = rows[case.case_id]
        linf = {
            f"linf_{m.group(1)}_m": row[c]
            for c in sorted(row)
            if (m := _LINF.fullmatch(c)) is not None
        }
        finite = [v for v in linf.values() if v is not None and math.isfinite(v)]
        fuel = row["fuel_total_l"]
        ref = reference.setdefault(run.seed, fuel)
        out.append(
            {
                "seed": run.seed,
                "delay_s": faults["v2v_delay"],
                "loss": faults["v2v_loss"],
                "gap_noise_std_m": faults["gap_noise_std"],
                "speed_noise_std_mps": faults["speed_noise_std"],
                "collisions": row["collisions"],
                "safety_overrides": row["safety_overrides"],
                "solver_failures": row["solver_failures"],
                "linf_max_m": max(finite) if finite else math.nan,
                "linf_m": " / ".join(f"{v:.2f}" for v in finite),
                **{k: math.nan if v is None else float(v) for k, v in linf.items()},
                "string_stable": bool(np.all(np.diff(finite) <= STRING_TOLERANCE_M)),
                "fuel_total_l": fuel,
                "fuel_change_pct": 100.0 * (fuel - ref) / ref,
                "fuel_l_per_100km": _number(row.get("fuel_l_per_100km_mean")),
                "messages_lost": row.get("v2v_messages_lost", 0),
                "stale_instants": row.get("v2v_stale_instants", 0),
                "max_plan_age_s": row.get("v2v_max_plan_age_s", 0.0),
                "min_time_gap_platoon_s": _per_truck(row, "safety_min_time_gap_platoon_", min),
                "below_safe_gap_s": _per_truck(row, "safety_below_safe_gap_", sum),
                "min_ttc_s": _per_truck(row, "ssm_min_ttc_truck", min, keep_prefix=True),
                "run_dir": row["run_dir"],
            }
        )
    return pd.DataFrame(out)


def _number(value: Any) -> float:
    return math.nan if value is None else float(value)


def _per_truck(row: Mapping[str, Any], prefix: str, combine, keep_prefix: bool = False) -> float:
    """``combine`` (min, sum) of a safety measure over the trucks, from the results table's
    flattened columns (``safety_min_time_gap_platoon_truck0_s``, ...); NaN where none is
    finite (the measure was never defined, or the run predates it)."""
    stem = prefix if keep_prefix else f"{prefix}truck"
    values = []
    for key, value in row.items():
        if key.startswith(stem) and value is not None:
            x = float(value)
            if math.isfinite(x):
                values.append(x)
    return float(combine(values)) if values else math.nan


WORST: dict[str, str] = {
    "collisions": "max",
    "safety_overrides": "max",
    "solver_failures": "max",
    "linf_max_m": "max",
    "messages_lost": "max",
    "stale_instants": "max",
    "max_plan_age_s": "max",
    "min_time_gap_platoon_s": "min",
    "below_safe_gap_s": "max",
    "min_ttc_s": "min",
}
"""The run table's safety columns and how the cell table takes their worst over the seeds
(the followers' ``linf_truck<k>_m`` too, each its max)."""
CHANGES = (("change", "fuel_l_per_100km"), ("change_l", "fuel_total_l"))
"""The cell table's paired fuel changes: (column stem, run-table metric): per 100 km, and
the platoon's litres."""


def cell_table(table: pd.DataFrame) -> pd.DataFrame:
    """One row per fault setting, in the grid's order, over the seeds of the run table
    (``faults_table``): ``seeds`` (runs), the worst of each safety figure (``WORST``), each
    follower's worst L-inf and ``string_stable`` only when it held in every seed
    (``unstable_seeds``: in how many it did not), the mean fuel, and the change of the fuel
    per 100 km (``change_pct``) and in litres (``change_l_pct``) against the fault-free run
    of the same seed, paired by seed (``analysis.confidence.paired_saving_pct``, negated:
    positive is more fuel) with the ends of the 95 % interval (``_low``, ``_high``; NaN for
    one seed) and the seeds behind it (``change_seeds``, ``change_l_seeds``)."""
    first = table.groupby("seed", sort=False).head(1).set_index("seed")
    followers = [c for c in table.columns if _LINF_TRUCK.fullmatch(c)]
    rows = []
    for setting, group in table.groupby(list(SETTING_COLUMNS), sort=False):
        row: dict[str, Any] = dict(zip(SETTING_COLUMNS, setting, strict=True))
        row["seeds"] = len(group)
        for column, how in WORST.items():
            row[column] = getattr(group[column], how)()
        worst_linf = [group[c].max() for c in followers]
        for column, value in zip(followers, worst_linf, strict=True):
            row[column] = value
        row["linf_m"] = " / ".join(f"{v:.2f}" for v in worst_linf if math.isfinite(v))
        row["unstable_seeds"] = int((~group["string_stable"].astype(bool)).sum())
        row["string_stable"] = row["unstable_seeds"] == 0
        row["fuel_total_l"] = float(group["fuel_total_l"].mean())
        row["fuel_l_per_100km"] = float(group["fuel_l_per_100km"].mean())
        by_seed = group.set_index("seed")
        for stem, metric in CHANGES:
            change = paired_saving_pct(first[metric], by_seed[metric]).negated()
            # + 0.0: the fault-free setting's change is 0, not the -0 of a negated saving
            row[f"{stem}_pct"] = change.mean + 0.0
            row[f"{stem}_low_pct"] = change.low + 0.0
            row[f"{stem}_high_pct"] = change.high + 0.0
            row[f"{stem}_seeds"] = change.n
        rows.append(row)
    return pd.DataFrame(rows)


def _change(row: Mapping[str, Any], stem: str = "change") -> PairedInterval:
    """A paired change of ``cell_table`` back from its row."""
    return PairedInterval(
        int(row[f"{stem}_seeds"]),
        row[f"{stem}_pct"],
        row[f"{stem}_low_pct"],
        row[f"{stem}_high_pct"],
    )


def plot_heatmaps(table: pd.DataFrame, path: Path, seeds: int = 1) -> Path:
    """Fuel change and the largest L-infinity norm over V2V delay x loss (perfect sensors);
    cells where string stability is lost are marked. ``table``: the run table of one seed, or
    for ``seeds`` > 1 the cell table (the mean paired change per 100 km, the worst L-inf)."""
    grid = table[(table["gap_noise_std_m"] == 0) & (table["speed_noise_std_mps"] == 0)]
    delays = sorted(grid["delay_s"].unique())
    losses = sorted(grid["loss"].unique())
    fig = Figure(figsize=(10, 4))
    FigureCanvasAgg(fig)
    panels = (
        ("fuel_change_pct", "platoon fuel vs fault-free", "%"),
        ("linf_max_m", "largest follower L-inf spacing error", "m"),
    )
    if seeds > 1:
        panels = (
            ("change_pct", f"fuel per 100 km vs fault-free, mean of {seeds} seeds", "%"),
            ("linf_max_m", f"largest follower L-inf spacing error, worst of {seeds} seeds", "m"),
        )
    for k, (column, title, unit) in enumerate(panels):
        ax = fig.add_subplot(1, 2, k + 1)
        values = np.full((len(delays), len(losses)), np.nan)
        stable = np.ones_like(values, dtype=bool)
        for row in grid.to_dict("records"):
            i, j = delays.index(row["delay_s"]), losses.index(row["loss"])
            values[i, j] = row[column]
            stable[i, j] = row["string_stable"]
        image = ax.imshow(values, origin="lower", cmap="viridis", aspect="auto")
        fig.colorbar(image, ax=ax, label=unit)
        for i in range(len(delays)):
            for j in range(len(losses)):
                mark = "" if stable[i, j] else " *"
                ax.text(
                    j,
                    i,
                    f"{values[i, j]:.1f}{mark}",
                    ha="center",
                    va="center",
                    color="white",
                    fontsize=8,
                )
        ax.set_xticks(range(len(losses)), [f"{100 * x:.0f}" for x in losses])
        ax.set_yticks(range(len(delays)), [f"{d:g}" for d in delays])
        ax.set_xlabel("V2V messages lost [%]")
        ax.set_ylabel("V2V delay [s]")
        ax.set_title(title, fontsize=10)
    mark = "along the platoon" + (" in some seed" if seeds > 1 else "")
    fig.suptitle(f"Eco-DMPC under V2V faults (* = L-inf no longer decreasing {mark})", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    return path


COLUMNS = {
    "delay_s": "V2V delay [s]",
    "loss": "loss [%]",
    "gap_noise_std_m": "gap noise [m]",
    "speed_noise_std_mps": "speed noise [m/s]",
    "collisions": "collisions",
    "safety_overrides": "safety overrides",
    "solver_failures": "solver failures",
    "linf_m": "L-inf FT1 / FT2 / FT3 [m]",
    "string_stable": "L-inf decreasing",
    "fuel_total_l": "fuel [L]",
    "fuel_change_pct": "vs fault-free [%]",
    "messages_lost": "messages lost",
    "stale_instants": "stale instants",
    "max_plan_age_s": "oldest plan used [s]",
    "min_time_gap_platoon_s": "min. time gap behind the V2V partner [s]",
    "below_safe_gap_s": "below the safe gap [truck-s]",
    "min_ttc_s": "min. TTC (SSM) [s]",
}
"""The report's table of one seed: run-table column -> header."""
CELL_COLUMNS = {
    "delay_s": "V2V delay [s]",
    "loss": "loss [%]",
    "gap_noise_std_m": "gap noise [m]",
    "speed_noise_std_mps": "speed noise [m/s]",
    "seeds": "seeds (n)",
    "collisions": "collisions (worst)",
    "safety_overrides": "safety overrides (worst)",
    "solver_failures": "solver failures (worst)",
    "linf_m": "L-inf FT1 / FT2 / FT3, worst [m]",
    "stable_text": "L-inf decreasing in every seed",
    "fuel_l_per_100km": "fuel [L/100 km], mean",
    "change_text": f"vs fault-free per 100 km, paired [%] ({CONFIDENCE_LABEL} CI)",
    "change_l_text": f"vs fault-free in litres, paired [%] ({CONFIDENCE_LABEL} CI)",
    "max_plan_age_s": "oldest plan used [s]",
    "min_time_gap_platoon_s": "min. time gap behind the V2V partner [s]",
    "below_safe_gap_s": "below the safe gap, worst run [truck-s]",
    "min_ttc_s": "min. TTC (SSM) [s]",
}
"""The report's table over several seeds: cell-table column (or its text) -> header."""
_TWO_DIGITS = (
    "fuel_total_l",
    "fuel_l_per_100km",
    "max_plan_age_s",
    "min_time_gap_platoon_s",
    "below_safe_gap_s",
    "min_ttc_s",
)


def _markdown(table: pd.DataFrame, columns: Mapping[str, str] = COLUMNS) -> str:
    lines = ["| " + " | ".join(columns.values()) + " |", "|" + "---|" * len(columns)]
    for row in table.to_dict("records"):
        cells = []
        for key in columns:
            value = row[key]
            if key == "loss":
                cells.append(f"{100 * value:.0f}")
            elif key in (*_TWO_DIGITS, "fuel_change_pct"):
                if isinstance(value, float) and math.isnan(value):
                    cells.append("-")
                else:
                    cells.append(f"{value:+.1f}" if key == "fuel_change_pct" else f"{value:.2f}")
            elif key == "string_stable":
                cells.append("yes" if value else "**no**")
            elif isinstance(value, float) and value.is_integer():
                cells.append(f"{value:g}")
            else:
                cells.append(str(value))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _cells_shown(cells: pd.DataFrame) -> pd.DataFrame:
    """``cell_table`` with its string stability and paired changes as text."""
    shown = cells.copy()
    records = cells.to_dict("records")
    shown["stable_text"] = [
        "yes" if r["string_stable"] else f"**no** ({r['unstable_seeds']} of {r['seeds']})"
        for r in records
    ]
    for stem in ("change", "change_l"):
        shown[f"{stem}_text"] = [
            format_interval(_change(r, stem), "{:+.1f}", with_n=False) for r in records
        ]
    return shown


def _setting(row: Mapping[str, Any]) -> str:
    if row["gap_noise_std_m"] == 0 and row["speed_noise_std_mps"] == 0:
        return f"delay {row['delay_s']:g} s / loss {100 * row['loss']:.0f} %"
    return f"noise {row['gap_noise_std_m']:g} m / {row['speed_noise_std_mps']:g} m/s"


def findings(table: pd.DataFrame) -> list[str]:
    """What the run table of one seed shows, as sentences rendered from its numbers."""
    out = [
        f"{len(table)} runs, {int(table['collisions'].sum())} collisions in all"
        + (" (the goal is none)." if table["collisions"].sum() else ".")
    ]
    unstable = table[~table["string_stable"]]
    if len(unstable):
        settings = ", ".join(_setting(r) for r in unstable.to_dict("records"))
        out.append(f"String stability (L-inf decreasing along the platoon) is lost at: {settings}.")
    else:
        out.append("The L-inf norms decrease along the platoon in every run.")
    worst = table.loc[table["fuel_change_pct"].idxmax()]
    out.append(
        f"The largest fuel penalty is {worst['fuel_change_pct']:+.1f} % (delay "
        f"{worst['delay_s']:g} s, loss {100 * worst['loss']:.0f} %, gap noise "
        f"{worst['gap_noise_std_m']:g} m); safety overrides in all runs: "
        f"{int(table['safety_overrides'].sum())}."
    )
    return out


def cell_findings(table: pd.DataFrame, cells: pd.DataFrame) -> list[str]:
    """What the cell table over several seeds shows, as sentences rendered from its numbers
    (``table``: the run table it comes from)."""
    collisions = int(table["collisions"].sum())
    out = [
        f"{len(table)} runs ({len(cells)} settings x {table['seed'].nunique()} seeds), "
        f"{collisions} collisions in all" + (" (the goal is none)." if collisions else ".")
    ]
    unstable = cells[~cells["string_stable"]]
    if len(unstable):
        settings = ", ".join(
            f"{_setting(r)} ({r['unstable_seeds']} of {r['seeds']} seeds)"
            for r in unstable.to_dict("records")
        )
        out.append(
            "String stability (L-inf decreasing along the platoon) is lost in at least one "
            f"seed at: {settings}."
        )
    else:
        out.append("The L-inf norms decrease along the platoon in every run of every seed.")
    faulty = cells.iloc[1:]
    changes = [_change(r) for r in faulty.to_dict("records")]
    signs = [c.sign for c in changes if c.n > 1]
    worst = faulty.loc[faulty["change_pct"].idxmax()] if len(faulty) else None
    if worst is not None:
        out.append(
            "The largest mean fuel penalty per 100 km is "
            f"{format_interval(_change(worst), '{:+.1f}', with_n=False)} % ({_setting(worst)}, "
            f"{CONFIDENCE_LABEL} interval over {_change(worst).n} seeds); the "
            f"{CONFIDENCE_LABEL} interval lies above zero at {signs.count(1)}, below zero at "
            f"{signs.count(-1)} and includes zero at {signs.count(0)} of the {len(signs)} "
            "faulty settings."
        )
    out.append(
        f"Safety overrides in all runs: {int(table['safety_overrides'].sum())}, at most "
        f"{int(table['safety_overrides'].max())} in one run."
    )
    return out


def _seeds_text(seeds: Sequence[int]) -> str:
    consecutive = list(seeds) == list(range(seeds[0], seeds[0] + len(seeds)))
    return f"{seeds[0]}-{seeds[-1]}" if consecutive else ", ".join(str(s) for s in seeds)


def build_faults_report(
    cases: Sequence[tuple[FaultRun, Any]],
    results: pd.DataFrame,
    out_dir: Path,
    figures_dir: Path,
    stamp: str = "",
) -> Path:
    """``out_dir/faults.csv`` (the run table), ``out_dir/faults_cells.csv`` (the cell
    table), ``figures_dir/faults_heatmap.png`` and ``out_dir/faults.md``: with one seed the
    run table, with more the cell table."""
    table = faults_table(cases, results)
    cells = cell_table(table)
    write_csv_atomic(table, out_dir / FAULTS_CSV)
    write_csv_atomic(cells, out_dir / CELLS_CSV)
    seeds = list(dict.fromkeys(table["seed"]))
    if len(seeds) == 1:
        figure = plot_heatmaps(table, figures_dir / HEATMAP_PNG)
        about = (
            "Every run: the command's scenario (the paper's US06 highway by default), Eco-DMPC, "
            f"seeded losses and noise (seed {seeds[0]}, `--seeds`); fuel against the fault-free "
            "run (first row). The V2V channel and the noise model are described in "
            "docs/choices.md (Faults)."
        )
        lines, body = findings(table), _markdown(table)
    else:
        figure = plot_heatmaps(cells, figures_dir / HEATMAP_PNG, len(seeds))
        about = (
            "Every run: the command's scenario (the paper's US06 highway by default), Eco-DMPC; "
            f"n = {len(seeds)} seeds ({_seeds_text(seeds)}, `--seeds`): SUMO's traffic and the "
            "draws of the V2V losses and the sensor noise. Each setting's fuel is paired by "
            "seed with the fault-free run (first row) of the same seed: the mean of the "
            "per-seed changes (positive: more fuel) with its two-sided "
            f"{CONFIDENCE_LABEL} confidence interval, Student's t over the n paired seeds "
            "(analysis/confidence.py). Collisions, overrides, solver failures, each "
            "follower's L-inf, the plan age and the safety margins are the worst over the "
            "seeds; L-inf decreasing must hold in every seed. One row per run: faults.csv. "
            "The V2V channel and the noise model are described in docs/choices.md (Faults)."
        )
        lines, body = cell_findings(table, cells), _markdown(_cells_shown(cells), CELL_COLUMNS)
    relative = Path(figures_dir.name) / figure.name
    text = "\n".join(
        [
            "# Eco-DMPC under V2V faults and sensor noise",
            "",
            stamp,
            about,
            "",
            *(f"- {line}" for line in lines),
            "",
            body,
            "",
            f"![Fuel change and L-inf over V2V delay and loss]({relative})",
            "",
        ]
    )
    target = out_dir / FAULTS_MD
    write_text_atomic(text, target)
    return target


def is_faults_study(folder: str | Path) -> bool:
    """True when a folder holds a fault study: its ``faults.csv`` and ``results.parquet``."""
    return (Path(folder) / FAULTS_CSV).is_file() and (Path(folder) / RESULTS_PARQUET).is_file()


@dataclass(frozen=True)
class _Case:
    """What ``faults_table`` needs of a case: its id in the results table."""

    case_id: str


def _seed_of(folder: str) -> int:
    """The seed of a run folder of the grid, ``seed<seed>/<setting>``."""
    first = folder.split("/")[0]
    if not first.startswith("seed") or not first[4:].isdigit() or "/" not in folder:
        raise RunFormatError(f"run folder {folder!r} is not seed<seed>/<setting>")
    return int(first[4:])


def rebuild_faults_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_faults_report`` again from a fault study's folder, without simulating: the runs
    in the order of its ``results.parquet`` (each seed's fault-free run first), their seeds
    from their folders and their settings from the table's columns (0 where a setting is not
    a column: the sweep did not vary it); the tables, the report and ``figures/`` into
    ``out_dir``.

    Raises
    ------
    ValueError
        When the results table is missing or a run folder is not of the grid's form.
    """
    results = read_results(folder)
    cases = []
    for row in results.to_dict("records"):
        faults = {s: _number(row.get(s, 0.0)) for s in SETTINGS}
        faults = {s: 0.0 if math.isnan(v) else v for s, v in faults.items()}
        run = FaultRun(_seed_of(row["run_dir"]), faults, row["run_dir"])
        cases.append((run, _Case(row["case_id"])))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return build_faults_report(cases, results, out, out / FIGURES_DIR, stamp)
