"""What a scenario study's numbers show, as data (``analysis.findings``), cycle by cycle: the
fuel ranking and savings, the L-infinity norms along the platoon, the traffic, the energy, the
grade preview, the HDV running away and the engine power (``study_findings``)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from analysis import strategies, tables
from analysis.confidence import PairedInterval
from analysis.findings import Finding
from analysis.study_aggregate import BASELINES, pair_intervals
from analysis.study_metrics import linf_columns


def _label_list(variants: Sequence[str]) -> str:
    return ", ".join(strategies.label(v) for v in variants)


def study_findings(
    table: pd.DataFrame,
    savings: pd.DataFrame,
    sections: Sequence[str] = (),
    band_max_m: float | None = None,
) -> list[Finding]:
    """What the numbers show, as data (``analysis.findings``), cycle by cycle."""
    found: list[Finding] = []
    for cycle, runs in table.groupby("cycle", sort=False):
        saved = savings[savings["cycle"] == cycle]
        seeds = runs["seed"].nunique()
        if "traffic" in sections:
            found.append(_traffic_finding(cycle, runs))
            ahead = runs[runs["leader_passed_hdv"]]
            if len(ahead):
                found.append(
                    Finding(
                        "traffic.leader_passed_hdv",
                        {
                            "cycle": cycle,
                            "labels": _label_list(list(dict.fromkeys(ahead["variant"]))),
                            "runs": len(ahead),
                            "ahead_m": float(ahead["leader_ahead_of_hdv_max_m"].max()),
                        },
                        "traffic",
                    )
                )
            if seeds > 1 or runs["hdv_behind_cycle_max_m"].max() > 1.0:
                found.append(
                    Finding(
                        "seeds.distance_spread",
                        {
                            "cycle": cycle,
                            "min_km": runs["distance_km"].min(),
                            "max_km": runs["distance_km"].max(),
                            "behind_max_m": runs["hdv_behind_cycle_max_m"].max(),
                        },
                        "seeds",
                    )
                )
        found += _fuel_findings(cycle, runs, saved, seeds)
        found += _linf_findings(cycle, runs)
        found += _preview_findings(cycle, runs, band_max_m if "route" in sections else None)
        if "route" in sections:
            found += _runaway_findings(cycle, runs, band_max_m)
            found += _power_findings(cycle, runs)
    return found


def non_increasing(values: Sequence[float]) -> bool:
    return all(a >= b for a, b in zip(values, values[1:], strict=False))


LINF_VARIANTS = ("eco", "eco-plus")
"""Variants whose followers' L-infinity norms the findings and checks judge along the platoon
(the paper's string-stability claim for Eco-DMPC, issue 12's goal for eco-plus)."""


def _linf_findings(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    """Whether Eco-DMPC's and eco-plus's followers' L-inf spacing errors (means over the seeds)
    shrink along the platoon or grow."""
    columns = linf_columns(runs)
    if len(columns) < 2:
        return []
    means = runs.groupby("variant", sort=False)[columns].mean()
    found = []
    for variant in LINF_VARIANTS:
        if variant not in means.index or means.loc[variant].isna().any():
            continue
        linf = [float(v) for v in means.loc[variant]]
        key = "gaps.linf_non_increasing" if non_increasing(linf) else "gaps.linf_grows"
        values = {
            "cycle": cycle,
            "label": strategies.label(variant),
            "linf": " / ".join(f"{v:.2f}" for v in linf) + " m",
        }
        found.append(Finding(key, values, "gaps"))
    if found and "cut_ins" in runs and runs["cut_ins"].max() > 0:
        found.append(
            Finding(
                "gaps.linf_with_cut_ins",
                {
                    "cycle": cycle,
                    "cut_ins_min": float(runs["cut_ins"].min()),
                    "cut_ins_max": float(runs["cut_ins"].max()),
                },
                "gaps",
            )
        )
    return found


def _traffic_finding(cycle: str, runs: pd.DataFrame) -> Finding:
    return Finding(
        "traffic.events",
        {
            "cycle": cycle,
            "runs": len(runs),
            "lane_changes_min": runs["lane_changes"].min(),
            "lane_changes_max": runs["lane_changes"].max(),
            "cut_ins_min": runs["cut_ins"].min(),
            "cut_ins_max": runs["cut_ins"].max(),
            "safety_min": runs["safety_overrides"].min(),
            "safety_max": runs["safety_overrides"].max(),
            "collisions": runs["collisions"].sum(),
            "teleports": runs["teleports"].sum(),
        },
        "traffic",
    )


HEADLINE_VARIANTS = ("eco", "eco-plus")
"""Variants whose savings against the baselines the findings state (the rest are in the
tables)."""


def _fuel_findings(
    cycle: str, runs: pd.DataFrame, saved: pd.DataFrame, seeds: int
) -> list[Finding]:
    """The ranking per 100 km, the headline variants' savings against the baselines (over
    several seeds with their paired 95 % intervals, how many seeds they win and whether the
    interval excludes zero), eco-plus against eco, and every pair where litres and fuel per
    100 km rank the other way round."""
    means = runs.groupby("variant", sort=False)[["fuel_l_per_100km", "distance_km"]].mean()
    ranking = means["fuel_l_per_100km"].sort_values()
    found = [
        Finding(
            "fuel.ranking",
            {
                "cycle": cycle,
                "ranking": tuple((strategies.label(v), float(x)) for v, x in ranking.items()),
            },
            "fuel",
        )
    ]
    variants = list(dict.fromkeys(runs["variant"]))
    for variant in variants:
        mine = saved[saved["variant"] == variant]
        for b in BASELINES:
            if variant == b or (
                variant in BASELINES and BASELINES.index(variant) > BASELINES.index(b)
            ):
                continue  # each pair of baselines once
            litres = mine[f"vs_{b}_l_pct"].astype(float)
            per_km = mine[f"vs_{b}_per_100km_pct"].astype(float)
            if not litres.notna().any():
                continue
            intervals = pair_intervals(runs, variant, b)
            values = {
                "cycle": cycle,
                "label": strategies.label(variant),
                "baseline": strategies.label(b),
                "saving_l_pct": intervals["saving_l"].mean,
                "saving_per_100km_pct": intervals["saving_per_100km"].mean,
            }
            if variant in HEADLINE_VARIANTS:
                if seeds > 1:
                    found.append(
                        Finding(
                            "seeds.ordering",
                            {
                                "cycle": cycle,
                                "label": values["label"],
                                "baseline": values["baseline"],
                                "wins": int((per_km > 0).sum()),
                                "wins_l": int((litres > 0).sum()),
                                "seeds": seeds,
                            },
                            "seeds",
                        )
                    )
                    found += _interval_findings(values, intervals)
                else:
                    found.append(Finding("fuel.saving", values, "fuel"))
            if np.sign(values["saving_l_pct"]) != np.sign(values["saving_per_100km_pct"]):
                fewer = values["saving_l_pct"] > 0
                found.append(
                    Finding(
                        "fuel.litres_and_distance_disagree",
                        {
                            **values,
                            "fewer": "fewer" if fewer else "more",
                            "more_per_km": "more" if fewer else "less",
                            "distance_km": float(means.loc[variant, "distance_km"]),
                            "baseline_distance_km": float(means.loc[b, "distance_km"]),
                        },
                        "fuel",
                    )
                )
    found += _energy_findings(cycle, runs, variants)
    if {"eco", "eco-plus"} <= set(variants):
        intervals = pair_intervals(runs, "eco-plus", "eco")
        values = {
            "cycle": cycle,
            "label": strategies.label("eco-plus"),
            "baseline": strategies.label("eco"),
            "saving_l_pct": intervals["saving_l"].mean,
            "saving_per_100km_pct": intervals["saving_per_100km"].mean,
        }
        found.append(Finding("fuel.beyond_eco", values, "fuel"))
        if seeds > 1 and intervals["saving_per_100km"].n > 1:
            found.append(_significance(values, intervals["saving_per_100km"]))
        found += _beyond_eco_losses(cycle, runs)
    return found


SIGNIFICANCE_KEYS = {
    1: "seeds.saving_significant",
    -1: "seeds.excess_significant",
    0: "seeds.difference_not_significant",
}
"""The finding on a saving's 95 % interval, by its sign (``PairedInterval.sign``)."""


def _significance(values: Mapping[str, Any], per_km: PairedInterval) -> Finding:
    """Whether the 95 % interval of a saving per 100 km excludes zero, and on which side."""
    stated = {
        **values,
        "seeds": per_km.n,
        "confidence_pct": per_km.confidence * 100.0,
        "per_100km_low_pct": per_km.low,
        "per_100km_high_pct": per_km.high,
    }
    return Finding(SIGNIFICANCE_KEYS[per_km.sign], stated, "seeds")


def _interval_findings(
    values: Mapping[str, Any], intervals: Mapping[str, PairedInterval]
) -> list[Finding]:
    """A headline saving over several seeds: the means with their paired 95 % intervals, and
    whether the interval of the saving per 100 km excludes zero (no interval for one pair)."""
    per_km, diff = intervals["saving_per_100km"], intervals["diff"]
    if per_km.n < 2:
        return [Finding("fuel.saving", values, "fuel")]
    significance = _significance(values, per_km)
    stated = {
        **significance.values,
        "diff_l_per_100km": diff.mean,
        "diff_low_l_per_100km": diff.low,
        "diff_high_l_per_100km": diff.high,
    }
    return [Finding("fuel.saving_over_seeds", stated, "fuel"), significance]


def _beyond_eco_losses(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    """The seeds in which eco-plus burns more per 100 km than Eco-DMPC, by how much, and, where
    its leader rode closer to the vehicle ahead and more vehicles cut in, that mechanism."""
    pair = runs[runs["variant"].isin(["eco", "eco-plus"])]
    per_seed = pair.pivot_table(
        index="seed",
        columns="variant",
        values=[
            "fuel_l_per_100km",
            "cut_ins",
            "leader_gap_median_m",
            "safety_overrides",
            "time_behind_foreign_s",
        ],
        dropna=False,  # keep the columns of counts that are NaN (no traffic, no SUMO)
    )
    if {"eco", "eco-plus"} - set(per_seed["fuel_l_per_100km"].columns):
        return []
    per_seed = per_seed[per_seed["fuel_l_per_100km"].notna().all(axis=1)]
    if per_seed.empty:
        return []
    fuel = per_seed["fuel_l_per_100km"]
    excess = (fuel["eco-plus"] - fuel["eco"]) / fuel["eco"] * 100.0
    lost = per_seed[excess > 0]
    if lost.empty:
        return []
    values = {
        "cycle": cycle,
        "label": strategies.label("eco-plus"),
        "lost": len(lost),
        "seeds": len(per_seed),
        "seed_list": ", ".join(str(int(seed)) for seed in lost.index),
        "excess_min_pct": float(excess[lost.index].min()),
        "excess_max_pct": float(excess[lost.index].max()),
        "cut_ins": float(lost[("cut_ins", "eco-plus")].sum()),
        "eco_cut_ins": float(lost[("cut_ins", "eco")].sum()),
        "gap_median_m": float(lost[("leader_gap_median_m", "eco-plus")].median()),
        "eco_gap_median_m": float(lost[("leader_gap_median_m", "eco")].median()),
        "overrides": float(lost[("safety_overrides", "eco-plus")].sum()),
        "eco_overrides": float(lost[("safety_overrides", "eco")].sum()),
        "behind_s": float(lost[("time_behind_foreign_s", "eco-plus")].sum()),
        "eco_behind_s": float(lost[("time_behind_foreign_s", "eco")].sum()),
    }
    key = "fuel.beyond_eco_loses" if len(lost) > 1 else "fuel.beyond_eco_loses_seed"
    found = [Finding(key, values, "fuel")]
    if (
        values["cut_ins"] > values["eco_cut_ins"]
        and values["gap_median_m"] < values["eco_gap_median_m"]
    ):
        found.append(Finding("fuel.beyond_eco_loses_cut_ins", values, "fuel"))
    return found


def _energy_findings(cycle: str, runs: pd.DataFrame, variants: Sequence[str]) -> list[Finding]:
    """The traction and braking energy of Eco-DMPC, the baselines and Eco-DMPC without the
    preview; and every strategy but eco-plus (its own findings) that burns less per 100 km than
    Eco-DMPC, with how its gaps moved and why that may be: its leader passed the HDV, its trucks
    went beyond the power limit, or (a hypothesis) they brake away less."""
    if "eco" not in variants:
        return []
    means = runs.groupby("variant", sort=False)[
        [
            "traction_energy_kwh",
            "braking_energy_kwh",
            "fuel_l_per_100km",
            "avg_gap_m",
            "distance_km",
        ]
    ].mean()
    largest_gap = runs.groupby("variant", sort=False)["leader_gap_max_m"].max()
    eco = means.loc["eco"]
    shown = [v for v in ("eco", *BASELINES, NO_PREVIEW_VARIANTS["eco"]) if v in variants]
    found = [
        Finding(
            "fuel.energy",
            {
                "cycle": cycle,
                "energies": tuple(
                    (
                        strategies.label(v),
                        float(means.loc[v, "traction_energy_kwh"]),
                        float(means.loc[v, "braking_energy_kwh"]),
                    )
                    for v in shown
                ),
            },
            "energy",
        )
    ]
    for other in variants:
        if other in ("eco", "eco-plus", *NO_PREVIEW_VARIANTS.values()):
            continue
        theirs = means.loc[other]
        if not theirs["fuel_l_per_100km"] < eco["fuel_l_per_100km"]:
            continue
        values = {
            "cycle": cycle,
            "other": strategies.label(other),
            "per_100km": float(theirs["fuel_l_per_100km"]),
            "eco_per_100km": float(eco["fuel_l_per_100km"]),
            "avg_gap_m": float(theirs["avg_gap_m"]),
            "gap_max_m": float(largest_gap[other]),
            "eco_avg_gap_m": float(eco["avg_gap_m"]),
            "braking_kwh": float(eco["braking_energy_kwh"]),
            "other_braking_kwh": float(theirs["braking_energy_kwh"]),
        }
        found.append(Finding("fuel.beats_eco", values, "energy"))
        theirs_runs = runs[runs["variant"] == other]
        passed = theirs_runs[theirs_runs["leader_passed_hdv"].astype(bool)]
        over_s = float(theirs_runs["power_over_limit_s"].max())
        if len(passed):  # it did not drive the HDV's cycle
            found.append(
                Finding(
                    "fuel.beats_eco_passed_hdv",
                    {
                        **values,
                        "passed": len(passed),
                        "runs": len(theirs_runs),
                        "ahead_m": float(passed["leader_ahead_of_hdv_max_m"].max()),
                        "distance_km": float(means.loc[other, "distance_km"]),
                        "eco_distance_km": float(eco["distance_km"]),
                    },
                    "energy",
                )
            )
        elif over_s > 0:  # SUMO's models know no power limit: not a like-for-like win
            found.append(
                Finding("fuel.beats_eco_beyond_power", {**values, "over_s": over_s}, "energy")
            )
        elif values["other_braking_kwh"] < values["braking_kwh"]:
            found.append(Finding("fuel.beats_eco_braking_less", values, "energy"))
    return found


NO_PREVIEW_VARIANTS = {"eco": "eco-no-preview", "eco-plus": "eco-plus-no-preview"}
"""The variant without the grade preview (``--no-grade-preview``) of each strategy whose
leader previews the grade (``studies.specs.NO_GRADE_PREVIEW``)."""
PREVIEW_EFFECT_PCT = 0.005
"""A grade preview that changes the fuel by less than this [%] has no effect (the rounding of
the report's two decimals)."""


PREVIEW_MASKED_PCT = 1.0
"""A grade preview changing the fuel by less than this [%] while the HDV runs away is
explained (as a hypothesis) by the runaway."""


def _preview_findings(
    cycle: str, runs: pd.DataFrame, band_max_m: float | None = None
) -> list[Finding]:
    """For each strategy run with and without the grade preview: what the preview changes,
    and, where it changes little while the HDV runs away, why that may be."""
    variants = set(runs["variant"])
    found = []
    for strategy, without in NO_PREVIEW_VARIANTS.items():
        if not {strategy, without} <= variants:
            continue
        mine = runs[runs["variant"] == strategy]
        theirs = runs[runs["variant"] == without]
        with_l, without_l = mine["fuel_total_l"].mean(), theirs["fuel_total_l"].mean()
        with_km, without_km = mine["fuel_l_per_100km"].mean(), theirs["fuel_l_per_100km"].mean()
        saving = tables.improvement_pct(with_l, without_l, without_l)
        values = {
            "cycle": cycle,
            "label": strategies.label(strategy),
            "with_l": with_l,
            "without_l": without_l,
            "saving_l_pct": saving,
            "increase_l_pct": -saving,
            "saving_per_100km_pct": tables.improvement_pct(with_km, without_km, without_km),
        }
        if abs(saving) < PREVIEW_EFFECT_PCT:
            key = "preview.no_effect"
        else:
            key = "preview.saves" if saving > 0 else "preview.costs"
        found.append(Finding(key, values, "preview"))
        share = float(mine["leader_beyond_band_pct"].mean())
        masked = share >= RUNAWAY_SHARE_PCT and abs(saving) < PREVIEW_MASKED_PCT
        if band_max_m is not None and masked:
            found.append(
                Finding(
                    "preview.masked_by_runaway",
                    {"cycle": cycle, "share_pct": share, "band_max_m": band_max_m, **values},
                    "preview",
                )
            )
    return found


RUNAWAY_SHARE_PCT = 50.0
"""The HDV has run away when the leader is beyond the Eco-NMPC's gap band for at least this
share of the trip [%]."""


def _runaway_findings(cycle: str, runs: pd.DataFrame, band_max_m: float | None) -> list[Finding]:
    eco = runs[runs["variant"] == "eco"]
    if eco.empty or band_max_m is None:
        return []
    share = float(eco["leader_beyond_band_pct"].mean())
    values = {
        "cycle": cycle,
        "label": strategies.label("eco"),
        "gap_max_m": float(eco["leader_gap_max_m"].max()),
        "band_max_m": band_max_m,
        "share_pct": share,
        "violation_m": float(eco["constraint_violation_max_m"].max()),
    }
    if share >= RUNAWAY_SHARE_PCT:
        key = "runaway.hdv_pulls_away"
    elif share > 0:
        key = "runaway.hdv_ahead_at_times"
    else:
        key = "runaway.hdv_followed"
    return [Finding(key, values, "runaway")]


def _power_findings(cycle: str, runs: pd.DataFrame) -> list[Finding]:
    driven = runs[runs["sumo_driven"]]
    limit = runs["power_limit_kw"].max()
    if driven.empty or not math.isfinite(limit):
        return []
    values = {
        "cycle": cycle,
        "labels": _label_list(list(dict.fromkeys(driven["variant"]))),
        "peak_kw": float(driven["peak_power_kw"].max()),
        "limit_kw": float(limit),
        "over_s": float(driven["power_over_limit_s"].max()),
    }
    key = "power.sumo_driven_exceed" if values["over_s"] > 0 else "power.sumo_driven_within"
    return [Finding(key, values, "power")]
