"""The safety measures as the reports read them, and the safety study's goals and fuel."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.runs import SAFETY_METRICS, safety_metrics
from analysis.safety_report import GOALS, fuel_table, goals_table


def test_the_worst_truck_of_a_run():
    summary = {
        "safety": {
            "min_time_gap_platoon_s": {"truck0": 2.1, "truck1": 0.6, "truck2": None},
            "min_time_gap_s": {"truck0": 0.2, "truck1": 0.6},
            "min_standstill_gap_m": {"truck0": None, "truck1": 2.5},
            "min_standstill_gap_outside_cut_ins_m": {"truck0": None, "truck1": None},
            "moving_close_s": {"truck0": 0.3, "truck1": 0.2},
            "below_safe_gap_s": {"truck0": 1.0, "truck1": 0.0},
            "safety_overrides_per_10min": {"truck0": 2.0, "truck1": 4.0},
            "safety_overrides_outside_cut_ins": {"truck0": 1, "truck1": 0},
        },
        "ssm": {"min_ttc_s": {"truck0": 1.2, "truck1": None}, "min_ttc_outside_cut_ins_s": {}},
    }
    metrics = safety_metrics(summary)
    assert list(metrics) == list(SAFETY_METRICS)
    assert metrics["min_time_gap_platoon_s"] == 0.6
    assert metrics["min_time_gap_s"] == 0.2
    assert metrics["min_standstill_gap_m"] == 2.5
    assert math.isnan(metrics["min_standstill_gap_outside_cut_ins_m"])  # never stood
    assert metrics["moving_close_s"] == pytest.approx(0.5)
    assert metrics["overrides_per_truck_10min"] == 4.0
    assert metrics["overrides_outside_cut_ins"] == 1
    assert metrics["min_ttc_s"] == 1.2
    assert math.isnan(metrics["min_ttc_outside_cut_ins_s"])
    # A run from before the safety sections: every measure NaN.
    assert all(math.isnan(v) for v in safety_metrics({}).values())


def _row(seed, model, fuel, time_gap, overrides, ttc=None):
    return {
        "scenario": "motorway",
        "seed": seed,
        "strategy": "eco",
        "model": model,
        "fuel_l_per_100km": fuel,
        "collisions": 0,
        "min_time_gap_platoon_s": time_gap,
        "min_standstill_gap_m": 3.0,
        "moving_close_s": 0.0,
        "min_ttc_outside_cut_ins_s": ttc,
        "overrides_per_truck_10min": overrides,
        "follower_drag_ratio": 0.7,
        "braking_kwh_per_100km": 100.0,
        "mean_truck_gap_m": 10.0,
    }


def test_goals_take_the_worst_seed_and_fuel_pairs_the_seeds():
    table = pd.DataFrame(
        [
            _row(42, "before", 100.0, 0.10, 3.0, 0.9),
            _row(43, "before", 120.0, 0.20, 5.0, 1.2),
            _row(42, "after", 110.0, 0.70, 0.0, None),
            _row(43, "after", 108.0, 0.60, 1.0, 2.0),
        ]
    )
    goals = goals_table(table).set_index("model")
    assert goals.loc["before", "min_time_gap_platoon_s"] == 0.10
    assert goals.loc["before", "overrides_per_truck_10min"] == 5.0
    assert goals.loc["after", "min_ttc_outside_cut_ins_s"] == 2.0  # None: no conflict
    assert goals.loc["before", "goals_met"] == 3  # collisions, standstill, moving close
    assert goals.loc["after", "goals_met"] == len(GOALS)
    fuel = fuel_table(table).iloc[0]
    assert fuel["before_l_per_100km"] == pytest.approx(110.0)
    assert fuel["after_l_per_100km"] == pytest.approx(109.0)
    # Paired by seed: +10 % and -10 % (mean 0, s = 20 / sqrt(2)), +10 and -12 L/100 km (mean
    # -1, s = 22 / sqrt(2)); half-widths t_{0.975, 1} s / sqrt(2), t_{0.975, 1} = 12.706205.
    assert fuel["seeds"] == 2
    assert fuel["change_pct"] == pytest.approx(0.0)
    assert fuel["change_low_pct"] == pytest.approx(-12.706205 * 10.0)
    assert fuel["change_high_pct"] == pytest.approx(12.706205 * 10.0)
    assert fuel["diff_l_per_100km"] == pytest.approx(-1.0)
    assert fuel["diff_high_l_per_100km"] == pytest.approx(-1.0 + 12.706205 * 11.0)
    # One seed after: a mean, no interval.
    one = fuel_table(table.drop(index=3)).iloc[0]
    assert one["seeds"] == 1 and one["change_pct"] == pytest.approx(10.0)
    assert math.isnan(one["change_low_pct"]) and math.isnan(one["diff_high_l_per_100km"])
