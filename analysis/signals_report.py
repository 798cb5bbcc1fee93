"""The signals study's report (`platoon signals`, issue 36, "Signals ahead"): trucks that know
the lights' phases and timing (``--signals spat``) against the same trucks that see a light only
once it shows red or yellow (``reactive``), SUMO's Krauss and the IDM, on the shipped arterial
(11 fixed-time lights, a 90 s cycle).

Two parts, each a grid of seeds x variants (``VARIANTS``): a fleet of the demand's lorries
(``--platoon-vtypes lorry``, the headline) and the one platoon behind an HDV on the UDDS cycle.
It reads each run's summary.json (docs/outputs.md: the fleet's and the one platoon's); every
number is a mean over the seeds with its Student's t interval, or a change paired by seed
(``analysis.confidence``), and each goal of the issue is shown met or missed beside the value
it was judged on (``GOALS``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analysis.confidence import (
    CONFIDENCE_LABEL,
    PairedInterval,
    format_interval,
    paired_difference,
    paired_values,
    t_interval,
)
from analysis.corridor_report import (
    DECOMPOSITION_COLUMNS,
    fuel_decomposition,
    per_seed,
    preliminary_note,
    read_fleet_summary,
    variant_means,
)
from analysis.runs import RunFormatError, fuel_numbers, load_run, safety_metrics
from analysis.sweeps import read_results
from analysis.tables import improvement_pct, markdown_table
from analysis.traffic_report import TrafficRun, seeds_to_show
from outputs.names import REPORT, RESULTS_PARQUET, SIGNALS_CSV, SUMMARY
from outputs.writing import number, write_csv_atomic, write_text_atomic

FLEET = "fleet"
"""The part of the study whose runs are fleets of the demand's lorries."""
ONE_PLATOON = "one-platoon"
"""The part of the study whose runs are the one platoon behind the HDV."""
PARTS = (FLEET, ONE_PLATOON)
"""The parts, in the report's order; each is the first folder of its runs."""
REACTIVE = "reactive"
SPAT = "spat"
"""The two ``--signals`` the study compares."""
TWIN = "twin"
"""A pair's or a goal's baseline that stands for the candidate's reactive twin."""


@dataclass(frozen=True)
class SignalsVariant:
    """One run of a part of the study per seed: a strategy and what its trucks know of the
    lights."""

    part: str
    """``FLEET`` or ``ONE_PLATOON``."""
    name: str
    """Its folder and its key in the tables (unique within its part)."""
    strategy: str
    """The `run` strategy its summary.json records."""
    signals: str | None
    """``--signals`` (``REACTIVE`` or ``SPAT``); None where SUMO drives the trucks, which read no
    light (`run` ignores the option for them: SUMO's own red-light check stops them)."""
    label: str
    """What it is, for the report."""
    twin: str | None = None
    """A SPaT variant's reactive twin: the same strategy with ``--signals reactive``."""
    platooning: bool = True
    """Trucks form platoons where the strategy does (False: ``--no-platooning``)."""
    actuated: bool = False
    """The arterial's actuated programs instead of its fixed-time ones (SUMO's detectors
    extend each green; SPaT then estimates, ``sumo_scenarios/arterial/README.md``)."""

    def __post_init__(self) -> None:
        if self.part not in PARTS:
            raise ValueError(f"part must be one of {', '.join(PARTS)}, got {self.part!r}")
        if self.signals not in (REACTIVE, SPAT, None):
            raise ValueError(
                f"signals must be {REACTIVE!r}, {SPAT!r} or None, got {self.signals!r}"
            )
        if self.twin is not None and self.signals != SPAT:
            raise ValueError(f"{self.name}: only a SPaT variant has a reactive twin")


FLEET_VARIANTS = (
    SignalsVariant(
        FLEET, "eco-reactive", "eco", REACTIVE, "Eco-NMPC leaders, DMPC followers, reactive"
    ),
    SignalsVariant(
        FLEET, "eco-spat", "eco", SPAT, "Eco-NMPC leaders, DMPC followers, SPaT", "eco-reactive"
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-reactive",
        "eco-traffic",
        REACTIVE,
        "the Eco-NMPC leaders for traffic, DMPC followers, reactive",
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-spat",
        "eco-traffic",
        SPAT,
        "the Eco-NMPC leaders for traffic, DMPC followers, SPaT",
        "eco-traffic-reactive",
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-solo-reactive",
        "eco-traffic",
        REACTIVE,
        "the Eco-NMPC for traffic on every truck, no platoons, reactive",
        platooning=False,
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-solo-spat",
        "eco-traffic",
        SPAT,
        "the Eco-NMPC for traffic on every truck, no platoons, SPaT",
        "eco-traffic-solo-reactive",
        platooning=False,
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-actuated-reactive",
        "eco-traffic",
        REACTIVE,
        "the Eco-NMPC leaders for traffic, DMPC followers, actuated lights, reactive",
        actuated=True,
    ),
    SignalsVariant(
        FLEET,
        "eco-traffic-actuated-spat",
        "eco-traffic",
        SPAT,
        "the Eco-NMPC leaders for traffic, DMPC followers, actuated lights, SPaT (estimated)",
        "eco-traffic-actuated-reactive",
        actuated=True,
    ),
    SignalsVariant(FLEET, "idm", "idm", REACTIVE, "the IDM per truck, no platoons, reactive"),
    SignalsVariant(
        FLEET, "sumo", "sumo", None, "SUMO's Krauss drives the trucks (SUMO's red-light check)"
    ),
)
"""The fleet's runs per seed, in the report's order."""
ONE_PLATOON_VARIANTS = (
    SignalsVariant(
        ONE_PLATOON,
        "eco-traffic-reactive",
        "eco-traffic",
        REACTIVE,
        "the Eco-NMPC leader for traffic, DMPC followers, reactive",
    ),
    SignalsVariant(
        ONE_PLATOON,
        "eco-traffic-spat",
        "eco-traffic",
        SPAT,
        "the Eco-NMPC leader for traffic, DMPC followers, SPaT",
        "eco-traffic-reactive",
    ),
)
"""The one platoon's runs per seed."""
VARIANTS = FLEET_VARIANTS + ONE_PLATOON_VARIANTS
VARIANT_OF = {(v.part, v.name): v for v in VARIANTS}
"""Each variant by (part, name)."""
KRAUSS = "sumo"
IDM = "idm"
FUEL_PAIRS = {
    FLEET: tuple(
        (v.name, against)
        for against in (TWIN, KRAUSS, IDM)
        for v in FLEET_VARIANTS
        if v.signals == SPAT
    ),
    ONE_PLATOON: tuple((v.name, TWIN) for v in ONE_PLATOON_VARIANTS if v.signals == SPAT),
}
"""(candidate, baseline) of the paired fuel table per part; ``twin``: the candidate's reactive
twin."""
STOP_BASELINES = (TWIN, KRAUSS, IDM)
"""Each SPaT variant's stops and travel time are paired with these."""


def spat_variants(part: str) -> list[SignalsVariant]:
    """The SPaT variants of a part, the candidates of every pair and goal."""
    return [v for v in VARIANTS if v.part == part and v.signals == SPAT]


def baseline_of(part: str, candidate: str, against: str) -> str | None:
    """The variant a pair compares ``candidate`` with: ``against``, or for ``twin`` the
    candidate's reactive twin."""
    return VARIANT_OF[part, candidate].twin if against == TWIN else against


@dataclass(frozen=True)
class SignalsRun:
    """One run of the signals study and where it sits in its grid."""

    part: str
    variant: str
    seed: int
    folder: str
    """Its run folder relative to the study's folder, ``<part>/seed<seed>/<variant>``."""

    @classmethod
    def of(cls, part: str, variant: str, seed: int) -> SignalsRun:
        return cls(part, variant, seed, f"{part}/seed{seed}/{variant}")

    @classmethod
    def from_folder(cls, folder: str) -> SignalsRun:
        """The run a folder of the grid, ``<part>/seed<seed>/<variant>``, stands for.

        Raises
        ------
        RunFormatError
            When the folder is not of that form or names no variant of ``VARIANTS``.
        """
        try:  # the traffic study's grid has the same shape, a road where a part stands
            place: TrafficRun | None = TrafficRun.from_folder(str(folder))
        except RunFormatError:
            place = None
        if place is None or (place.scenario, place.variant) not in VARIANT_OF:
            raise RunFormatError(
                f"run folder {folder!r} is not <part>/seed<seed>/<variant> with a part and "
                "variant of " + ", ".join(f"{p}/{n}" for p, n in VARIANT_OF)
            )
        return cls(place.scenario, place.variant, place.seed, str(folder))


def signals_params(summary: Mapping[str, Any]) -> Mapping[str, Any]:
    """A run's ``config.controllers.signals`` (``SignalParams``; empty when it has none)."""
    return ((summary.get("config") or {}).get("controllers") or {}).get("signals") or {}


def signals_knowledge(summary: Mapping[str, Any]) -> str | None:
    """What a run's trucks knew of the lights (``SignalParams.knowledge``)."""
    return signals_params(summary).get("knowledge")


def _check_variant(
    path: Path, variant: SignalsVariant, strategy: Any, summary: Mapping[str, Any]
) -> None:
    knowledge = signals_knowledge(summary)
    if strategy != variant.strategy or (
        variant.signals is not None and knowledge != variant.signals
    ):
        raise RunFormatError(
            f"{path} records strategy {strategy!r} with signals {knowledge!r}, not variant "
            f"{variant.part}/{variant.name} ({variant.strategy!r} with {variant.signals!r})"
        )


def _per_km(count: float, km: float) -> float:
    return count / km if km > 0 else math.nan


def fleet_row(folder: Path, variant: SignalsVariant) -> dict[str, Any]:
    """A fleet run's numbers (its summary.json's ``fleet``, ``platoons``, ``safety`` and
    ``ssm``; missing values NaN)."""
    summary = read_fleet_summary(folder)
    _check_variant(folder / SUMMARY, variant, summary.get("strategy"), summary)
    fleet, safety = summary["fleet"], summary["safety"]
    row = {key: number(fleet.get(key)) for key in FLEET_KEYS}
    row.update({key: number(safety.get(key)) for key in FLEET_SAFETY_KEYS})
    row["platooned_share"] = number(summary["platoons"].get("platooned_share"))
    row["ssm_min_ttc_s"] = number((summary.get("ssm") or {}).get("fleet_min_ttc_s"))
    row["light_stops_per_truck_km"] = _per_km(row["light_stops"], row["truck_km"])
    row.update(fuel_decomposition(folder))
    row.update(_common(summary))
    row["truncated"] = False  # a fleet has no cycle to run out of
    return row


def _common(summary: Mapping[str, Any]) -> dict[str, Any]:
    """What both kinds of run record alike: the simulated time, an interruption, the range of
    the lights' SPaT."""
    return {
        "duration_s": number(summary.get("duration_s")),
        "interrupted": bool(summary.get("interrupted", False)),
        "signals_range_m": number(signals_params(summary).get("range_m")),
        "code_fingerprint": str((summary.get("code") or {}).get("fingerprint", "")),
    }


FLEET_KEYS = (
    "trucks",
    "arrived",
    "truck_km",
    "fuel_l_per_100km",
    "travel_time_s_mean",
    "stops",
    "light_stops",
    "stops_per_truck_km",
    "stopped_share",
)
"""What a fleet row takes of summary.json's ``fleet``."""
FLEET_SAFETY_KEYS = (
    "collisions",
    "teleports",
    "red_light_entries",
    "sumo_override_share",
    "sumo_override_share_outside_junctions",
    "min_time_gap_s",
    "safety_override_steps",
)
"""What a fleet row takes of summary.json's ``safety``."""


def _total(per_truck: Mapping[str, Any] | None) -> float:
    """A per-truck count summed over the trucks (NaN where the run has none)."""
    return float(sum(number(v) for v in per_truck.values())) if per_truck else math.nan


def platoon_row(folder: Path, variant: SignalsVariant) -> dict[str, Any]:
    """The one platoon's numbers: its trucks' mean fuel per 100 km and their mean distance, the
    stops of all its trucks, its signal counters and the worst truck's safety measures."""
    run = load_run(folder)
    summary = run.summary
    _check_variant(folder / SUMMARY, variant, run.strategy, summary)
    fuel = fuel_numbers(summary)
    worst = safety_metrics(summary)
    return {
        "trucks": float(len(run.trucks)),
        "distance_km": fuel["distance_km"],
        "fuel_l_per_100km": number(fuel["fuel_l_per_100km"]),
        "stops": _total(summary.get("stops")),
        "light_stops": _total(summary.get("light_stops")),
        "red_light_stops": number(summary.get("red_light_stops")),
        "red_light_entries": number(summary.get("red_light_entries")),
        "splits": number(summary.get("splits")),
        "rejoins": number(summary.get("rejoins")),
        "collisions": number(summary.get("collisions")),
        "min_time_gap_s": worst["min_time_gap_s"],
        "ssm_min_ttc_s": worst["min_ttc_s"],
        "safety_override_steps": number(summary.get("safety_override_steps")),
        "sumo_override_steps": number(summary.get("sumo_override_steps")),
        **_common(summary),
        "truncated": bool(summary.get("truncated", False)),
    }


def run_row(run: SignalsRun, folder: Path) -> dict[str, Any]:
    """One run's row of ``signals.csv``: where it sits, then its part's numbers."""
    variant = VARIANT_OF[run.part, run.variant]
    numbers = fleet_row(folder, variant) if run.part == FLEET else platoon_row(folder, variant)
    return {
        "part": run.part,
        "variant": run.variant,
        "seed": run.seed,
        "strategy": variant.strategy,
        "signals": variant.signals or "",
        **numbers,
        "folder": run.folder,
    }


def signals_table(runs: Sequence[SignalsRun], runs_dir: Path) -> pd.DataFrame:
    """One row per run (``run_row``), in the study's order.

    Raises
    ------
    ValueError
        When two runs are of the same part, variant and seed.
    """
    seen = set()
    for run in runs:
        key = (run.part, run.variant, run.seed)
        if key in seen:
            raise ValueError(f"two runs of {run.part}/{run.variant} with seed {run.seed}")
        seen.add(key)
    return pd.DataFrame([run_row(run, runs_dir / run.folder) for run in runs])


def part_of(table: pd.DataFrame, part: str) -> pd.DataFrame:
    """The rows of one part (the variants' names repeat across parts)."""
    return table[table["part"] == part] if len(table) else table


@dataclass(frozen=True)
class PairedChange:
    """A candidate against a baseline on one column, paired by seed."""

    part: str
    candidate: str
    baseline: str
    column: str
    difference: PairedInterval
    """Candidate minus baseline, in the column's unit."""
    change: PairedInterval
    """The difference as a share of the baseline [%] (negative: the candidate has less)."""
    change_sd_pct: float
    """Standard deviation of the per-seed changes [%] (ddof = 1; NaN below two seeds)."""

    @property
    def seeds_needed(self) -> int | None:
        """Seeds an interval of the change below zero would take at this mean and spread
        (``analysis.traffic_report.seeds_to_show``; None for a mean at or above zero)."""
        return seeds_to_show(self.change.mean, self.change_sd_pct)


def paired_change(
    table: pd.DataFrame, part: str, candidate: str, baseline: str, column: str
) -> PairedChange:
    """``candidate`` against ``baseline`` on ``column``, seed by seed; a seed whose baseline is
    zero has no change (``analysis.tables.improvement_pct``)."""
    rows = part_of(table, part)
    base, cand = per_seed(rows, baseline, column), per_seed(rows, candidate, column)
    changes = [-improvement_pct(c, b, b) for b, c in paired_values(base, cand)]
    finite = np.asarray([c for c in changes if math.isfinite(c)], dtype=float)
    return PairedChange(
        part,
        candidate,
        baseline,
        column,
        paired_difference(base, cand),
        t_interval(finite),
        float(finite.std(ddof=1)) if finite.size >= 2 else math.nan,
    )


def pairs_of(
    table: pd.DataFrame, part: str, pairs: Sequence[tuple[str, str]], column: str
) -> list[PairedChange]:
    """``paired_change`` of each (candidate, ``twin`` or baseline) whose two variants ran."""
    present = set(part_of(table, part)["variant"]) if len(table) else set()
    out = []
    for candidate, against in pairs:
        baseline = baseline_of(part, candidate, against)
        if baseline is not None and {candidate, baseline} <= present:
            out.append(paired_change(table, part, candidate, baseline, column))
    return out


@dataclass(frozen=True)
class Goal:
    """One of the issue's goals for the SPaT variants of a part."""

    part: str
    text: str
    """The goal as the report states it, ``{limit}`` standing for ``shown_limit``."""
    column: str
    against: str | None
    """A change against this variant (``twin``: the candidate's reactive twin); None: the
    largest value over the candidate's runs."""
    limit: float
    """The change [%] or the largest value may be at most this (below it, ``strict``)."""
    below_zero: bool = False
    """The change's interval must also end below zero."""
    strict: bool = False
    scale: float = 1.0
    """Display scale of a value goal's value and limit (100: a share shown in %)."""
    pattern: str = "{:.0f}"
    """Display format of a value goal's value, with its unit."""

    def __post_init__(self) -> None:
        if self.part not in PARTS:
            raise ValueError(f"part must be one of {', '.join(PARTS)}, got {self.part!r}")
        if self.below_zero and self.against is None:
            raise ValueError(f"{self.text!r}: only a change has an interval to end below zero")

    @property
    def shown_limit(self) -> str:
        """The limit as the goal's text gives it: a change's size, a value in its unit."""
        return f"{abs(self.scale * self.limit):g}"

    @property
    def stated(self) -> str:
        return self.text.format(limit=self.shown_limit)


GOALS = (
    Goal(
        FLEET,
        "fuel per 100 km at least {limit} % below the same trucks reactive",
        "fuel_l_per_100km",
        TWIN,
        -10.0,
        below_zero=True,
    ),
    Goal(
        FLEET,
        "fuel per 100 km at least {limit} % below Krauss",
        "fuel_l_per_100km",
        KRAUSS,
        -10.0,
        below_zero=True,
    ),
    Goal(
        FLEET,
        "stops per truck-km at least {limit} % fewer than the same trucks reactive",
        "stops_per_truck_km",
        TWIN,
        -40.0,
    ),
    Goal(
        FLEET,
        "stops per truck-km at least {limit} % fewer than Krauss",
        "stops_per_truck_km",
        KRAUSS,
        -40.0,
    ),
    Goal(FLEET, "mean travel time within +{limit} % of Krauss", "travel_time_s_mean", KRAUSS, 3.0),
    Goal(FLEET, "{limit} red-light entries", "red_light_entries", None, 0.0),
    Goal(
        FLEET,
        "SUMO overrides under {limit} % of the truck-steps outside junctions",
        "sumo_override_share_outside_junctions",
        None,
        0.01,
        strict=True,
        scale=100.0,
        pattern="{:.2f} %",
    ),
    Goal(
        ONE_PLATOON,
        "fuel per 100 km at least {limit} % below eco-traffic reactive",
        "fuel_l_per_100km",
        TWIN,
        -5.0,
        below_zero=True,
    ),
)
"""Issue 36's goals. A change goal is met when the mean change over the paired seeds is at
most its limit (and, for the fuel, the interval's upper end is below zero); a value goal when
the largest value over the candidate's runs (every seed) is."""


@dataclass(frozen=True)
class GoalResult:
    """A goal judged for one SPaT variant."""

    goal: Goal
    candidate: str
    baseline: str | None
    value: PairedInterval
    """The change [%] (a change goal), or the largest value over the runs as ``mean`` with
    ``n`` the runs (a value goal)."""

    @property
    def met(self) -> bool:
        """The value is within the limit (and its interval below zero where asked); a goal
        without a value is missed."""
        value = self.value.mean
        if self.value.n == 0 or not math.isfinite(value):
            return False
        within = value < self.goal.limit if self.goal.strict else value <= self.goal.limit
        return within and (not self.goal.below_zero or self.value.high < 0.0)


def judge(table: pd.DataFrame, goals: Sequence[Goal] = GOALS) -> list[GoalResult]:
    """Each goal for each SPaT variant of its part that ran (and its baseline, for a change)."""
    results = []
    for goal in goals:
        rows = part_of(table, goal.part)
        present = set(rows["variant"]) if len(rows) else set()
        for variant in spat_variants(goal.part):
            if variant.name not in present:
                continue
            if goal.against is None:
                values = per_seed(rows, variant.name, goal.column)
                finite = values[np.isfinite(values)]
                largest = float(finite.max()) if len(finite) else math.nan
                value = PairedInterval(len(finite), largest, math.nan, math.nan)
                results.append(GoalResult(goal, variant.name, None, value))
                continue
            baseline = baseline_of(goal.part, variant.name, goal.against)
            if baseline is None or baseline not in present:
                continue
            change = paired_change(table, goal.part, variant.name, baseline, goal.column).change
            results.append(GoalResult(goal, variant.name, baseline, change))
    return results


def _seeds(n: int) -> str:
    return f"{n} seed" + ("" if n == 1 else "s")


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def _goals_markdown(results: Sequence[GoalResult]) -> str:
    if not results:
        return "No SPaT variant ran with what its goals compare it with.\n"
    measured = []
    for r in results:
        if not math.isfinite(r.value.mean):
            text = "–"
        elif r.goal.against is None:
            value = r.goal.pattern.format(r.goal.scale * r.value.mean)
            text = f"{value}, the most of {r.value.n} runs"
        else:
            text = format_interval(r.value, "{:+.1f}", with_n=False) + " %"
        measured.append(text)
    shown = pd.DataFrame(
        {
            "part": [r.goal.part for r in results],
            "goal": [r.goal.stated for r in results],
            "variant": [r.candidate for r in results],
            "against": [r.baseline or "–" for r in results],
            "seeds": [r.value.n for r in results],
            "measured": measured,
            "met": ["**met**" if r.met else "missed" for r in results],
        }
    )
    return markdown_table(shown)


def _pairs_markdown(changes: Sequence[PairedChange], unit: str, pattern: str) -> str:
    """Difference and change with their intervals, whether the change's upper end is below
    zero and, where its interval includes zero, the seeds one below zero would take."""
    if not changes:
        return "No pair of variants ran.\n"

    def needed(c: PairedChange) -> str:
        if c.change.n < 2 or c.change.excludes_zero:
            return "–"
        n = c.seeds_needed
        return f"about {n}" if n else "none (the mean is not below zero)"

    shown = pd.DataFrame(
        {
            "variant": [c.candidate for c in changes],
            "against": [c.baseline for c in changes],
            "seeds": [c.change.n for c in changes],
            f"difference [{unit}]": [
                format_interval(c.difference, pattern, with_n=False) for c in changes
            ],
            "change [%]": [format_interval(c.change, "{:+.1f}", with_n=False) for c in changes],
            "upper end below zero": [
                _yes(c.change.n >= 2 and c.change.high < 0.0) for c in changes
            ],
            "seeds for an interval below zero": [needed(c) for c in changes],
        }
    )
    return markdown_table(shown)


def _with_seeds(table: pd.DataFrame, means: pd.DataFrame, column: str) -> pd.DataFrame:
    """``means`` with the seeds each variant's row rests on (finite values of ``column``)."""
    counts = [int(np.isfinite(per_seed(table, v, column)).sum()) for v in means["variant"]]
    means.insert(1, "seeds", counts)
    return means


def _fleet_worst(fleet: pd.DataFrame, variants: Sequence[str]) -> pd.DataFrame:
    """Per variant: the red-light entries over all its runs and the most in one; the largest
    SUMO override share outside junctions; the smallest time gap and SSM TTC of any run."""

    def over(variant: str, column: str, how: str, pattern: str, scale: float = 1.0) -> str:
        values = per_seed(fleet, variant, column)
        finite = values[np.isfinite(values)]
        if not len(finite):
            return "–"
        value = {"sum": finite.sum, "max": finite.max, "min": finite.min}[how]()
        return pattern.format(scale * float(value))

    return pd.DataFrame(
        {
            "variant": list(variants),
            "seeds": [
                int(np.isfinite(per_seed(fleet, v, "fuel_l_per_100km")).sum()) for v in variants
            ],
            "red-light entries, all runs": [
                over(v, "red_light_entries", "sum", "{:.0f}") for v in variants
            ],
            "SUMO overrides outside junctions, largest [% of truck-steps]": [
                over(v, "sumo_override_share_outside_junctions", "max", "{:.2f}", 100.0)
                for v in variants
            ],
            "min. time gap, smallest [s]": [
                over(v, "min_time_gap_s", "min", "{:.2f}") for v in variants
            ],
            "SSM min. TTC, smallest [s]": [
                over(v, "ssm_min_ttc_s", "min", "{:.2f}") for v in variants
            ],
            "collisions, all runs": [over(v, "collisions", "sum", "{:.0f}") for v in variants],
            "teleports, all runs": [over(v, "teleports", "sum", "{:.0f}") for v in variants],
        }
    )


FLEET_COLUMNS = (
    ("fuel_l_per_100km", "fuel [L/100 km]", "{:.2f}", 1.0),
    ("trucks", "trucks departed", "{:.0f}", 1.0),
    ("arrived", "arrived", "{:.0f}", 1.0),
    ("truck_km", "truck-km", "{:.0f}", 1.0),
    ("platooned_share", "platooned [% of truck-km]", "{:.1f}", 100.0),
)
"""The fleet's table: column, header, format, scale (``corridor_report.variant_means``)."""
STOP_COLUMNS = (
    ("stops_per_truck_km", "stops per truck-km", "{:.3f}", 1.0),
    ("light_stops", "light stops per run", "{:.1f}", 1.0),
    ("light_stops_per_truck_km", "light stops per truck-km", "{:.3f}", 1.0),
    ("stopped_share", "stopped [% of truck-time]", "{:.1f}", 100.0),
    ("travel_time_s_mean", "travel time, arrived [s]", "{:.1f}", 1.0),
)
FLEET_SAFETY_COLUMNS = (
    ("red_light_entries", "red-light entries per run", "{:.1f}", 1.0),
    (
        "sumo_override_share_outside_junctions",
        "SUMO overrides outside junctions [%]",
        "{:.2f}",
        100.0,
    ),
    ("sumo_override_share", "SUMO overrides, all [%]", "{:.2f}", 100.0),
    ("min_time_gap_s", "min. time gap [s]", "{:.2f}", 1.0),
    ("ssm_min_ttc_s", "SSM min. TTC [s]", "{:.2f}", 1.0),
    ("safety_override_steps", "safety-override steps", "{:.0f}", 1.0),
)
PLATOON_COLUMNS = (
    ("fuel_l_per_100km", "fuel [L/100 km]", "{:.2f}", 1.0),
    ("distance_km", "distance [km]", "{:.2f}", 1.0),
    ("stops", "stops, all trucks", "{:.1f}", 1.0),
    ("red_light_stops", "red-light stops", "{:.1f}", 1.0),
    ("red_light_entries", "red-light entries", "{:.1f}", 1.0),
    ("splits", "signal splits", "{:.1f}", 1.0),
    ("min_time_gap_s", "min. time gap [s]", "{:.2f}", 1.0),
    ("ssm_min_ttc_s", "SSM min. TTC [s]", "{:.2f}", 1.0),
    ("safety_override_steps", "safety-override steps", "{:.0f}", 1.0),
)


def _variants_in(table: pd.DataFrame, part: str) -> list[str]:
    present = set(part_of(table, part)["variant"]) if len(table) else set()
    return [v.name for v in VARIANTS if v.part == part and v.name in present]


def _variant_list(part: str, variants: Sequence[str]) -> str:
    lines = []
    for name in variants:
        v = VARIANT_OF[part, name]
        option = f"--strategy {v.strategy}" + (f" --signals {v.signals}" if v.signals else "")
        lines.append(f"- `{v.name}`: {v.label} (`{option}`).")
    return "\n".join(lines)


def _where(table: pd.DataFrame, part: str) -> str:
    rows = part_of(table, part)
    seeds = sorted(set(rows["seed"]))
    durations = ", ".join(f"{d:g}" for d in sorted(set(rows["duration_s"].dropna())))
    text = f"{_seeds(len(seeds))} ({', '.join(str(s) for s in seeds)}), {durations} s simulated"
    for column, what in (("interrupted", "interrupted"), ("truncated", "route ended first")):
        marked = rows[rows[column].astype(bool)]
        if len(marked):
            text += f" ({what}: {', '.join(marked['folder'])})"
    return text


def _spat_range(table: pd.DataFrame) -> str:
    """``, within 300 m``: the SPaT runs' range, as they recorded it ("" without one)."""
    spat = table[table["signals"] == SPAT] if len(table) else table
    ranges = sorted({float(r) for r in spat.get("signals_range_m", []) if math.isfinite(r)})
    return f", within {' or '.join(f'{r:g}' for r in ranges)} m" if ranges else ""


def _fingerprints(table: pd.DataFrame) -> str:
    """Which code made the runs (their summaries' ``code.fingerprint``), so that a report
    rebuilt later still says what it reports on."""
    prints = sorted({p for p in table.get("code_fingerprint", pd.Series(dtype=str)) if p})
    if not prints:
        return ""
    return f"The runs' code fingerprint: {', '.join(f'`{p}`' for p in prints)}.\n\n"


def _fleet_section(table: pd.DataFrame) -> str:
    fleet = part_of(table, FLEET)
    variants = _variants_in(table, FLEET)
    if not variants:
        return "The fleet did not run.\n"
    fuel = pairs_of(table, FLEET, FUEL_PAIRS[FLEET], "fuel_l_per_100km")
    stop_pairs = [(v.name, b) for b in STOP_BASELINES for v in spat_variants(FLEET)]
    stops = pairs_of(table, FLEET, stop_pairs, "stops_per_truck_km")
    light = pairs_of(table, FLEET, stop_pairs, "light_stops_per_truck_km")
    time = pairs_of(table, FLEET, stop_pairs, "travel_time_s_mean")
    fuel_means = _with_seeds(
        fleet, variant_means(fleet, FLEET_COLUMNS, variants), "fuel_l_per_100km"
    )
    stop_means = _with_seeds(fleet, variant_means(fleet, STOP_COLUMNS, variants), "stops")
    safety_means = _with_seeds(
        fleet, variant_means(fleet, FLEET_SAFETY_COLUMNS, variants), "min_time_gap_s"
    )
    where_means = _with_seeds(
        fleet, variant_means(fleet, DECOMPOSITION_COLUMNS[:5], variants), "behind_share"
    )
    return f"""## The fleet

The demand's lorries drive their own routes through the arterial as controlled trucks (fleet
mode, `--platoon-vtypes lorry`); {_where(table, FLEET)} per run; the runs of a seed share its
SUMO seed, hence its traffic and its demand.

{_variant_list(FLEET, variants)}

### Fuel

{markdown_table(fuel_means)}
Paired by seed: each SPaT variant minus its reactive twin, Krauss and the IDM; the change is
the difference as a share of the other's fuel. Where the interval includes zero, the last
column gives the seeds an interval below zero would take, were the per-seed changes to keep
their mean and spread.

{_pairs_markdown(fuel, "L/100 km", "{:+.2f}")}
### Stops and travel time

A stop: a truck that halted after moving; a light stop: one before a red or yellow light
(`stops` and `light_stops` of docs/outputs.md's `trucks.csv`). Per truck-km, because the
variants' trucks drive different distances in the same time. Travel time: the mean over the
trucks that arrived (which trucks arrive differs between variants).

{markdown_table(stop_means)}
Stops per truck-km, paired by seed:

{_pairs_markdown(stops, "1/km", "{:+.3f}")}
Light stops per truck-km, paired by seed:

{_pairs_markdown(light, "1/km", "{:+.3f}")}
Mean travel time of the arrived trucks, paired by seed:

{_pairs_markdown(time, "s", "{:+.1f}")}
### Where the fuel goes

From the trajectories (one sample a second): the share of the truck-km driven with a vehicle
within 250 m ahead (the trucks' sensor range), the fuel per 100 km there and on a free road,
and the mean positive acceleration in each: the speed changes that SPaT can remove are the
lights'; those behind traffic it cannot (`analysis.corridor_report.fuel_decomposition`).

{markdown_table(where_means)}
### Safety

Means over the seeds (docs/outputs.md's fleet `summary.json`): red-light entries (a truck that
entered a junction on red), SUMO's overrides (truck-steps at which SUMO drove a truck slower
than commanded, as a share of the truck-steps the loop drove; outside junctions: without those
where SUMO has the right of way, in a junction or just before a green light), the smallest time
gap, SUMO's SSM time to collision, safety-override steps (the safety layer capped a command).
Krauss has no commands to override.

{markdown_table(safety_means)}
The worst of every run:

{markdown_table(_fleet_worst(fleet, variants))}"""


def _platoon_section(table: pd.DataFrame) -> str:
    platoon = part_of(table, ONE_PLATOON)
    variants = _variants_in(table, ONE_PLATOON)
    if not variants:
        return "## The one platoon\n\nThe one platoon did not run (`--no-one-platoon`).\n"
    fuel = pairs_of(table, ONE_PLATOON, FUEL_PAIRS[ONE_PLATOON], "fuel_l_per_100km")
    stops = pairs_of(table, ONE_PLATOON, FUEL_PAIRS[ONE_PLATOON], "stops")
    means = variant_means(platoon, PLATOON_COLUMNS, variants)
    return f"""## The one platoon

An HDV drives the UDDS cycle along the arterial (`--cycle udds`), the platoon follows it;
{_where(table, ONE_PLATOON)} per run. Fuel: the trucks' mean fuel per 100 km; stops: the
halts of all its trucks.

{_variant_list(ONE_PLATOON, variants)}

{markdown_table(_with_seeds(platoon, means, "fuel_l_per_100km"))}
Fuel per 100 km, paired by seed:

{_pairs_markdown(fuel, "L/100 km", "{:+.2f}")}
Stops of all trucks, paired by seed:

{_pairs_markdown(stops, "stops", "{:+.1f}")}"""


def build_signals_report(
    runs: Sequence[SignalsRun],
    runs_dir: Path,
    report_dir: Path,
    stamp: str,
    name: str = REPORT,
    notes: str = "",
) -> Path:
    """Write ``report_dir/<name>`` from the runs in ``runs_dir``; ``runs_dir`` gets
    ``signals.csv`` (a row per run). ``notes``: lines under the stamp (the study's warning
    when it ran fewer seeds or shorter runs than its defaults)."""
    table = signals_table(runs, runs_dir)
    write_csv_atomic(table, runs_dir / SIGNALS_CSV)
    n_seeds = len(dict.fromkeys(run.seed for run in runs))
    text = f"""# Signals ahead: trucks that know the lights

{stamp}{notes}{preliminary_note(table, n_seeds)}
Issue 36: a truck that knows a light's signal phase and timing (SPaT: its phases and the time
to each switch{_spat_range(table)}, `--signals spat`) plans to arrive on green under a speed cap,
and stops early where the green cannot take it; a reactive truck (`--signals reactive`) plans a
stop once a light ahead shows red or yellow. Both on the shipped arterial (`--scenario
arterial`: its fixed-time lights and its traffic in `sumo_scenarios/arterial/README.md`),
against SUMO's Krauss driving the same trucks and the IDM. Run folders:
`<part>/seed<seed>/<variant>/`; the numbers per run are in `{SIGNALS_CSV}`, the definitions of
each in docs/outputs.md.

{_fingerprints(table)}Tables give the mean over the seeds and, in brackets, its
{CONFIDENCE_LABEL} confidence interval (Student's t); `seeds` is how many seeds a row rests
on. Changes are paired by seed (the same traffic): the candidate minus the other, as a share of
the other (negative: the candidate has less). `–`: no finite value (no interval from one
seed).

## Goals

Each of the issue's goals for each SPaT variant, beside the value it is judged on: a change
goal is met when the mean change is within its limit (the fuel's also when its interval's upper
end is below zero), a value goal when the largest value over every seed's run is.

{_goals_markdown(judge(table))}
{_fleet_section(table)}
{_platoon_section(table)}"""
    path = report_dir / name
    write_text_atomic(text, path)
    return path


def is_signals_study(folder: str | Path) -> bool:
    """True when a folder holds a signals study: its ``signals.csv`` and ``results.parquet``."""
    folder = Path(folder)
    return (folder / SIGNALS_CSV).is_file() and (folder / RESULTS_PARQUET).is_file()


def rebuild_signals_report(folder: str | Path, out_dir: str | Path, stamp: str = "") -> Path:
    """``build_signals_report`` again from a signals study's folder, without simulating: the
    runs in the order of its ``results.parquet``, where they sit in the grid from their folders;
    ``signals.csv`` is written again into the study's folder, ``report.md`` into ``out_dir``."""
    folder = Path(folder)
    runs = [SignalsRun.from_folder(d) for d in read_results(folder)["run_dir"]]
    if not runs:
        raise RunFormatError(f"{folder / RESULTS_PARQUET} lists no run")
    return build_signals_report(runs, folder, Path(out_dir), stamp)
