"""Paired differences over seeds and their Student's t intervals, against numbers worked out by
hand (the t quantiles from a table: t_{0.975, 1} = 12.706205, t_{0.975, 3} = 3.182446)."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.confidence import (
    PairedInterval,
    format_interval,
    paired_difference,
    paired_saving_pct,
    paired_values,
    t_interval,
)

T_975_1 = 12.706204736174698
T_975_3 = 3.182446305284263


def test_the_interval_of_a_hand_worked_sample():
    # Differences 1, 2, 3, 6: mean 3, squared deviations 4 + 1 + 0 + 9 = 14, s = sqrt(14 / 3).
    found = t_interval([1.0, 2.0, 3.0, 6.0])
    half = T_975_3 * math.sqrt(14.0 / 3.0) / 2.0  # t s / sqrt(n), n = 4
    assert half == pytest.approx(3.4374, abs=1e-4)
    assert found.n == 4 and found.mean == pytest.approx(3.0)
    assert found.low == pytest.approx(3.0 - half) and found.high == pytest.approx(3.0 + half)
    assert found.sign == 0 and not found.excludes_zero  # 3 - 3.44 < 0 < 3 + 3.44
    assert found.confidence == 0.95
    # Shifted by 4 (the same spread), the interval is above zero; negated, below.
    assert t_interval([5.0, 6.0, 7.0, 10.0]).low == pytest.approx(7.0 - half)
    assert t_interval([5.0, 6.0, 7.0, 10.0]).sign == 1
    assert t_interval([-5.0, -6.0, -7.0, -10.0]).sign == -1


def test_pairing_keeps_only_the_seeds_both_sides_ran():
    baseline = {1: 10.0, 2: 12.0, 3: 11.0, 4: 9.0, 6: math.nan}
    candidate = pd.Series({2: 11.0, 3: 13.0, 4: 3.0, 5: 7.0, 6: 8.0})
    assert paired_values(baseline, candidate) == [(12.0, 11.0), (11.0, 13.0), (9.0, 3.0)]
    diff = paired_difference(baseline, candidate)  # candidate - baseline: -1, +2, -6
    assert diff.n == 3 and diff.mean == pytest.approx(-5.0 / 3.0)
    assert diff.sign == 0 and not diff.excludes_zero  # the interval straddles zero


def test_the_saving_is_paired_per_seed_then_averaged():
    # Seed 1 saves 10 %, seed 2 saves 5 %: mean 7.5, s = 5 / sqrt(2), half = t 5 / 2.
    found = paired_saving_pct({1: 100.0, 2: 200.0}, {1: 90.0, 2: 190.0})
    assert found.n == 2 and found.mean == pytest.approx(7.5)
    assert found.high - found.mean == pytest.approx(T_975_1 * 2.5)
    change = found.negated()  # after against before: minus the saving
    assert (change.mean, change.low, change.high) == (-found.mean, -found.high, -found.low)


def test_one_seed_has_a_mean_but_no_interval():
    found = paired_difference({42: 100.0, 43: 90.0}, {42: 95.0})
    assert found.n == 1 and found.mean == pytest.approx(-5.0)
    assert math.isnan(found.low) and math.isnan(found.high)
    assert found.sign == 0 and not found.excludes_zero
    none = paired_difference({42: 1.0}, {43: 1.0})
    assert none.n == 0 and math.isnan(none.mean)


def test_a_zero_baseline_has_no_saving():
    assert paired_saving_pct({1: 0.0, 2: 10.0}, {1: 1.0, 2: 9.0}).n == 1


def test_two_values_for_one_seed_are_refused():
    with pytest.raises(ValueError, match="one value per seed"):
        paired_difference(pd.Series([1.0, 2.0], index=[42, 42]), {42: 1.0})


def test_the_formatter():
    assert format_interval(PairedInterval(3, 5.634, 2.41, 8.849)) == "+5.63 [+2.41, +8.85] (n = 3)"
    assert format_interval(PairedInterval(3, -1.0, -2.0, 0.5), "{:.1f}", with_n=False) == (
        "-1.0 [-2.0, 0.5]"
    )
    assert format_interval(PairedInterval(1, 5.0, math.nan, math.nan)) == "+5.00 (n = 1)"
    assert format_interval(PairedInterval(0, math.nan, math.nan, math.nan)) == "–"


def test_bad_intervals_are_refused():
    with pytest.raises(ValueError, match="confidence"):
        PairedInterval(2, 0.0, -1.0, 1.0, confidence=1.5)
    with pytest.raises(ValueError, match="n must be"):
        PairedInterval(-1, 0.0, -1.0, 1.0)
