"""Reading run folders: ``summary.json`` at once, ``trajectories.csv`` when first needed.

The formats are documented in ``docs/outputs.md``. This module reads files only; it never imports
the simulator or the controllers, so any run folder, from any machine, can be analysed.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from os import PathLike
from pathlib import Path
from typing import Any

import pandas as pd

from analysis.strategies import ordered
from controllers.params import FuelParams, PlantParams
from outputs.names import SUMMARY, TRAJECTORIES
from outputs.schema import TRAJECTORY_TEXT_COLUMNS
from outputs.writing import number

REQUIRED_SUMMARY_KEYS = ("fuel_l", "avg_gap_m", "linf_spacing_error_m")
"""Summary keys every table needs."""

REQUIRED_COLUMNS = (
    "time_s",
    "vehicle_id",
    "index",
    "speed_mps",
    "accel_mps2",
    "gap_m",
    "spacing_error_m",
    "fuel_l",
)
"""Trajectory columns the figures need (of ``outputs.schema.TRAJECTORY_COLUMNS``)."""

_TEXT_COLUMNS = {name: str for name in TRAJECTORY_TEXT_COLUMNS}
"""The schema's text columns, read as text (empty where they do not apply)."""


class RunFormatError(ValueError):
    """A run folder is missing a file, or a file does not follow ``docs/outputs.md``."""


class Run:
    """One run folder: its summary (read at construction) and its trajectories (read lazily).

    Parameters
    ----------
    path
        The run folder.
    summary
        The parsed ``summary.json``.
    """

    def __init__(self, path: Path, summary: dict[str, Any]) -> None:
        self.path = path
        self.summary = summary
        self._trajectories: pd.DataFrame | None = None

    def __repr__(self) -> str:
        return f"Run({str(self.path)!r}, strategy={self.strategy!r})"

    @property
    def trajectories(self) -> pd.DataFrame:
        """``trajectories.csv`` as a DataFrame, read on first access and then cached."""
        if self._trajectories is None:
            self._trajectories = read_trajectories(self.path / TRAJECTORIES)
        return self._trajectories

    @property
    def config(self) -> dict[str, Any]:
        return self.summary.get("config") or {}

    @property
    def strategy(self) -> str | None:
        """The strategy recorded in the run's configuration, None if absent."""
        return (self.config.get("scenario") or {}).get("strategy")

    @property
    def world(self) -> str | None:
        """``sumo`` or ``ideal``, as recorded in the configuration; None if absent."""
        return self.config.get("world")

    @property
    def fuel_l(self) -> dict[str, float]:
        """Trip fuel per truck and ``total`` [L]."""
        return {k: number(v) for k, v in self.summary["fuel_l"].items()}

    @property
    def trucks(self) -> tuple[str, ...]:
        """Truck keys of the fuel summary, leader first (``total`` excluded)."""
        keys = [k for k in self.summary["fuel_l"] if k != "total"]
        return tuple(sorted(keys, key=_truck_order))

    @property
    def avg_gap_m(self) -> float:
        return number(self.summary["avg_gap_m"])

    @property
    def linf_spacing_error_m(self) -> dict[str, float]:
        values = self.summary["linf_spacing_error_m"]
        return {k: number(values[k]) for k in sorted(values, key=_truck_order)}

    def metric(self, key: str) -> float:
        """A scalar summary entry as a float, NaN when the run did not record it."""
        value = self.summary.get(key)
        if isinstance(value, bool):
            return float(value)
        return number(value) if value is None or isinstance(value, (int, float, str)) else math.nan

    def safety(self) -> dict[str, float]:
        """The run's safety measures, the worst truck's (``safety_metrics``)."""
        return safety_metrics(self.summary)


SAFETY_METRICS = (
    "min_time_gap_platoon_s",
    "min_time_gap_s",
    "min_standstill_gap_m",
    "min_standstill_gap_outside_cut_ins_m",
    "moving_close_s",
    "below_safe_gap_s",
    "min_ttc_s",
    "min_ttc_outside_cut_ins_s",
    "overrides_per_truck_10min",
    "overrides_outside_cut_ins",
    "overrides_outside_cut_ins_per_truck_10min",
)
"""The worst truck's safety measures of a run (``safety_metrics``), units in their names."""
_LEAST = {
    "min_time_gap_platoon_s": ("safety", "min_time_gap_platoon_s"),
    "min_time_gap_s": ("safety", "min_time_gap_s"),
    "min_standstill_gap_m": ("safety", "min_standstill_gap_m"),
    "min_standstill_gap_outside_cut_ins_m": ("safety", "min_standstill_gap_outside_cut_ins_m"),
    "min_ttc_s": ("ssm", "min_ttc_s"),
    "min_ttc_outside_cut_ins_s": ("ssm", "min_ttc_outside_cut_ins_s"),
}
_SUMMED = {
    "moving_close_s": "moving_close_s",
    "below_safe_gap_s": "below_safe_gap_s",
    "overrides_outside_cut_ins": "safety_overrides_outside_cut_ins",
}


def _values(per_truck: Any) -> list[float]:
    if not isinstance(per_truck, Mapping):
        return []
    values = [number(v) for v in per_truck.values() if v is not None]
    return [v for v in values if math.isfinite(v)]


def safety_metrics(summary: Mapping[str, Any]) -> dict[str, float]:
    """The worst truck's safety measures of a run, from summary.json's ``safety`` and ``ssm``
    sections (docs/outputs.md): the least of each ``min_*`` over the trucks, the sum of the
    times and of the overrides outside cut-ins, the most overrides per truck per 10 minutes (all,
    and those outside cut-ins);
    NaN where the run has no such section (an older run, the ideal road's SSM) or no truck was
    ever in the situation."""
    sections = {name: summary.get(name) or {} for name in ("safety", "ssm")}
    out: dict[str, float] = {}
    for key, (section, field) in _LEAST.items():
        values = _values(sections[section].get(field))
        out[key] = min(values) if values else math.nan
    for key, field in _SUMMED.items():
        per_truck = sections["safety"].get(field)
        out[key] = float(sum(_values(per_truck))) if per_truck is not None else math.nan
    rates = _values(sections["safety"].get("safety_overrides_per_10min"))
    out["overrides_per_truck_10min"] = max(rates) if rates else math.nan
    outside = _values(sections["safety"].get("safety_overrides_outside_cut_ins"))
    duration = number(summary.get("duration_s", math.nan))
    out["overrides_outside_cut_ins_per_truck_10min"] = (
        600.0 * max(outside) / duration if outside and duration > 0 else math.nan
    )
    return {key: out[key] for key in SAFETY_METRICS}


def _truck_order(key: str) -> tuple[int, str]:
    digits = "".join(ch for ch in key if ch.isdigit())
    return (int(digits) if digits else 10**9, key)


def fuel_numbers(summary: Mapping[str, Any]) -> dict[str, float]:
    """A run's platoon fuel from its summary.json: the mean over the trucks of their fuel per
    100 km [L/100 km], the litres of all trucks [L] and the trucks' mean distance [km]."""
    distances = list(summary["distance_m"].values())
    return {
        "fuel_l_per_100km": summary["fuel_l_per_100km"]["mean"],
        "fuel_l": summary["fuel_l"]["total"],
        "distance_km": float(sum(distances) / len(distances)) / 1000.0,
    }


def read_summary_json(folder: Path) -> dict[str, Any]:
    """``folder/summary.json`` as a dict; ``RunFormatError`` when it is missing, not JSON or
    not an object."""
    summary_path = folder / SUMMARY
    if not summary_path.is_file():
        raise RunFormatError(f"{folder} is not a run folder: no {SUMMARY} in it")
    try:
        summary = json.loads(summary_path.read_text())
    except json.JSONDecodeError as exc:
        raise RunFormatError(f"{summary_path} is not valid JSON: {exc}") from None
    if not isinstance(summary, dict):
        raise RunFormatError(f"{summary_path} must hold a JSON object")
    return summary


def load_run(path: str | PathLike[str]) -> Run:
    """Read ``path/summary.json`` and check that it has the keys the tables need.

    ``trajectories.csv`` is read only when ``Run.trajectories`` is first used.

    Raises
    ------
    RunFormatError
        When the folder or its summary is missing or malformed.
    """
    folder = Path(path)
    summary_path = folder / SUMMARY
    summary = read_summary_json(folder)
    missing = [k for k in REQUIRED_SUMMARY_KEYS if k not in summary]
    if missing:
        raise RunFormatError(f"{summary_path} lacks {', '.join(missing)} (see docs/outputs.md)")
    if "total" not in summary["fuel_l"]:
        raise RunFormatError(f"{summary_path}: fuel_l has no 'total'")
    return Run(folder, summary)


def load_runs(runs: Mapping[str, str | PathLike[str] | Run]) -> dict[str, Run]:
    """``load_run`` on each value that is not already a ``Run``; keys are kept in order."""
    return {
        key: value if isinstance(value, Run) else load_run(value) for key, value in runs.items()
    }


def run_folders(folder: Path) -> list[Path]:
    """The run folders a folder stands for: itself, or its sub-folders with a summary (the
    output of `platoon compare`)."""
    if (folder / SUMMARY).is_file():
        return [folder]
    return sorted(p.parent for p in folder.glob(f"*/{SUMMARY}"))


def runs_by_strategy(folders: Sequence[str | PathLike[str]]) -> dict[str, Path]:
    """Run folders keyed by the strategy their ``summary.json`` records (``run_folders`` of
    each folder), in the order of ``analysis.strategies.ordered``.

    Raises
    ------
    RunFormatError
        When a folder does not exist or holds no run, a run is malformed or records no
        strategy, or two runs have the same strategy.
    """
    found: dict[str, Path] = {}
    for name in folders:
        folder = Path(name)
        if not folder.is_dir():
            raise RunFormatError(f"{folder} is not a run folder: no such directory")
        candidates = run_folders(folder)
        if not candidates:
            raise RunFormatError(
                f"{folder} is not a run folder: no {SUMMARY} in it or in its sub-folders"
            )
        for candidate in candidates:
            run = load_run(candidate)
            if run.strategy is None:
                raise RunFormatError(
                    f"{candidate / SUMMARY} records no strategy (config.scenario.strategy)"
                )
            if run.strategy in found:
                raise RunFormatError(
                    f"two runs of strategy {run.strategy!r}: {found[run.strategy]} and {candidate}"
                )
            found[run.strategy] = candidate
    return {key: found[key] for key in ordered(sorted(found))}


def read_trajectories(path: Path) -> pd.DataFrame:
    """Read a ``trajectories.csv`` and check the columns the figures use."""
    if not path.is_file():
        raise RunFormatError(f"no {path.name} in {path.parent} (a failed run writes none)")
    try:
        frame = pd.read_csv(path, dtype=_TEXT_COLUMNS)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, ValueError) as exc:
        raise RunFormatError(f"cannot read {path}: {exc}") from None
    missing = [c for c in REQUIRED_COLUMNS if c not in frame.columns]
    if missing:
        raise RunFormatError(f"{path} lacks column(s) {', '.join(missing)} (see docs/outputs.md)")
    for column in frame.columns:
        if column in _TEXT_COLUMNS:
            frame[column] = frame[column].fillna("")
        elif frame[column].dtype == object:
            raise RunFormatError(f"{path}: column {column} is not numeric")
    return frame


def _recorded(cls: type, recorded: Mapping[str, Any] | None) -> Any:
    """``cls`` with the recorded values of its scalar fields (others: the defaults)."""
    known = {
        k: number(v) if isinstance(v, str) and v in ("inf", "-inf") else v
        for k, v in (recorded or {}).items()
        if k in cls.__dataclass_fields__ and (v is None or isinstance(v, (int, float, str)))
    }
    try:
        return cls(**known)
    except (TypeError, ValueError):
        return cls()


def scored_fuel_params(config: Mapping[str, Any]) -> FuelParams:
    """The fuel model a run scored its fuel with: its recorded model (``controllers.fuel``) as
    its recorded plant (``controllers.plant``) scales it."""
    controllers = config.get("controllers") or {}
    model = _recorded(FuelParams, controllers.get("fuel"))
    return _recorded(PlantParams, controllers.get("plant")).fuel_of(model)


def plant_power_limit_kw(config: Mapping[str, Any]) -> float:
    """The engine power the run's trucks had [kW]: the plant's where it sets one, else the
    model's (inf: no limit; NaN where the run recorded none)."""
    controllers = config.get("controllers") or {}
    plant = (controllers.get("plant") or {}).get("max_power_kw")
    limit = plant if plant is not None else (controllers.get("vehicle") or {}).get("max_power_kw")
    try:
        return float(number(limit)) if limit is not None else math.nan
    except (TypeError, ValueError):
        return math.nan


def grid_place(folder: str, last: str) -> tuple[str, int, str, str]:
    """The parts of a study's run folder ``<scenario>/seed<seed>/<strategy>/<last>``: (scenario,
    seed, strategy, its ``last`` part); ``RunFormatError`` when the folder is not of that form."""
    parts = folder.split("/")
    if len(parts) != 4 or not parts[1].startswith("seed") or not parts[1][4:].isdigit():
        raise RunFormatError(
            f"run folder {folder!r} is not <scenario>/seed<seed>/<strategy>/<{last}>"
        )
    return parts[0], int(parts[1][4:]), parts[2], parts[3]
