"""Pass/fail statements on every run of a scenario study (``study_checks``): finished, no
collisions or teleports, the traffic it needs, the fuel comparisons with the 95 % interval of
each saving, the L-infinity norms along the platoon, the power limit and the grade preview."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import pandas as pd

from analysis import strategies
from analysis.confidence import CONFIDENCE_LABEL, format_interval, paired_saving_pct
from analysis.study_aggregate import AT_95, per_seed
from analysis.study_findings import LINF_VARIANTS, NO_PREVIEW_VARIANTS, non_increasing
from analysis.study_metrics import linf_columns


def _interval_detail(table: pd.DataFrame, variant: str, baseline: str, metric: str) -> str:
    """``; saving [%], mean [95 % CI]: us06 +5.63 [+2.41, +8.85] (n = 3), excludes 0, less
    fuel``: per cycle, the variant's saving in ``metric`` against the baseline, paired by
    seed; empty when no cycle has both."""
    parts = []
    for cycle, runs in table.groupby("cycle", sort=False):
        saving = paired_saving_pct(
            per_seed(runs, baseline, metric), per_seed(runs, variant, metric)
        )
        if saving.n == 0:
            continue
        verdict = f", excludes 0, {AT_95[saving.sign]}" if saving.sign else ", includes 0"
        verdict = verdict if saving.n > 1 else ""
        parts.append(f"{cycle} {format_interval(saving)}{verdict}")
    return f"; saving [%], mean [{CONFIDENCE_LABEL} CI]: " + "; ".join(parts) if parts else ""


def study_checks(
    table: pd.DataFrame, savings: pd.DataFrame, sections: Sequence[str] = ()
) -> list[dict[str, Any]]:
    """Pass/fail statements on every run (``check``, ``holds``: True, False or None when not
    evaluable, ``detail``: the counts behind it and, for a comparison of fuel, the 95 %
    interval of the saving per cycle, ``_interval_detail``)."""
    checks: list[dict[str, Any]] = []

    def add(check: str, ok: pd.Series, what: str, detail: str = "") -> None:
        checks.append(
            {
                "check": check,
                "holds": bool(ok.all()) if len(ok) else None,
                "detail": f"{int(ok.sum())} of {len(ok)} {what}{detail}",
            }
        )

    add("every run finishes its cycle (not truncated)", ~table["truncated"], "runs")
    add("no collisions", table["collisions"] == 0, "runs")
    add("no teleports", table["teleports"] == 0, "runs")
    if "traffic" in sections:
        add("at least one lane change in every run", table["lane_changes"] >= 1, "runs")
        add("at least one cut-in in every run", table["cut_ins"] >= 1, "runs")
    eco = savings[savings["variant"] == "eco"]
    if "vs_dmpc_l_pct" in eco and eco["vs_dmpc_l_pct"].notna().any():
        add(
            "Eco-DMPC burns less than DMPC (litres)",
            eco["vs_dmpc_l_pct"].dropna() > 0,
            "cycles and seeds",
            _interval_detail(table, "eco", "dmpc", "fuel_total_l"),
        )
        add(
            "Eco-DMPC burns less than DMPC (per 100 km)",
            eco["vs_dmpc_per_100km_pct"].dropna() > 0,
            "cycles and seeds",
            _interval_detail(table, "eco", "dmpc", "fuel_l_per_100km"),
        )
    by_seed = table.pivot_table(
        index=["cycle", "seed"], columns="variant", values="fuel_l_per_100km"
    )
    if {"eco", "idm"} <= set(by_seed.columns):
        pairs = by_seed[["eco", "idm"]].dropna()
        add(
            "Eco-DMPC burns less than IDM (per 100 km)",
            pairs["eco"] < pairs["idm"],
            "cycles and seeds",
            _interval_detail(table, "eco", "idm", "fuel_l_per_100km"),
        )
    if {"eco", "eco-plus"} <= set(by_seed.columns):
        pairs = by_seed[["eco", "eco-plus"]].dropna()
        add(
            f"{strategies.label('eco-plus')} burns no more than Eco-DMPC (per 100 km)",
            pairs["eco-plus"] <= pairs["eco"],
            "cycles and seeds",
            _interval_detail(table, "eco-plus", "eco", "fuel_l_per_100km"),
        )
    columns = linf_columns(table)
    for variant in LINF_VARIANTS:
        runs = table[table["variant"] == variant]
        if len(columns) > 1 and len(runs):
            add(
                f"{strategies.label(variant)}'s followers' L-inf spacing errors do not grow along "
                "the platoon",
                runs[columns].apply(lambda row: non_increasing(list(row)), axis=1),
                "runs",
            )
    if "route" in sections:
        limited = table[~table["sumo_driven"] & table["power_limit_kw"].notna()]
        add(
            "the trucks our controllers drive stay within the engine's power limit",
            limited["power_over_limit_s"] == 0,
            "runs",
        )
    for strategy, without in NO_PREVIEW_VARIANTS.items():
        if not {strategy, without} <= set(table["variant"]):
            continue
        pairs = table[table["variant"].isin([strategy, without])].pivot_table(
            index=["cycle", "seed"], columns="variant", values="fuel_total_l"
        )
        pairs = pairs.dropna()
        add(
            f"{strategies.label(strategy)} with the grade preview burns less than without it",
            pairs[strategy] < pairs[without],
            "cycles and seeds",
        )
    return checks
