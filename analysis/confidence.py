"""Paired differences over seeds with their confidence intervals: how sure a saving is.

Two strategies run with the same SUMO seed meet the same traffic, so the per-seed difference
between them leaves out what the seed does to both. The interval is Student's t over those
per-seed values, two-sided: mean +- t_{(1 + c) / 2, n - 1} s / sqrt(n), with s the sample
standard deviation (ddof = 1) and c the confidence (0.95).
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from analysis.tables import improvement_pct

CONFIDENCE = 0.95
"""Two-sided confidence level of the reports' intervals."""
CONFIDENCE_LABEL = f"{CONFIDENCE * 100:g} %"
"""The level as the reports write it."""

PerSeed = Mapping[Hashable, float] | pd.Series
"""Values keyed by seed (a mapping, or a Series indexed by seed)."""


@dataclass(frozen=True)
class PairedInterval:
    """The mean of per-seed values (differences or savings) and its confidence interval."""

    n: int
    """Seeds behind the numbers: those with a finite value on both sides."""
    mean: float
    """Mean of the per-seed values, in their unit (L/100 km for a difference, % for a saving);
    NaN for n = 0."""
    low: float
    """Lower end of the two-sided interval, same unit; NaN for n < 2."""
    high: float
    """Upper end of the two-sided interval, same unit; NaN for n < 2."""
    confidence: float = CONFIDENCE
    """Two-sided confidence level of [low, high]."""

    def __post_init__(self) -> None:
        if self.n < 0:
            raise ValueError(f"n must be >= 0, got {self.n}")
        if not 0.0 < self.confidence < 1.0:
            raise ValueError(f"confidence must be in (0, 1), got {self.confidence}")

    @property
    def sign(self) -> int:
        """+1 when the whole interval is above zero, -1 when below, 0 when it includes zero
        or there is none (n < 2): the sign of the mean at this confidence."""
        if self.low > 0.0:
            return 1
        if self.high < 0.0:
            return -1
        return 0

    @property
    def excludes_zero(self) -> bool:
        """True when the interval lies on one side of zero (the difference is significant)."""
        return self.sign != 0

    def negated(self) -> PairedInterval:
        """The interval of the values' negatives (a saving as a change, and back)."""
        return PairedInterval(self.n, -self.mean, -self.high, -self.low, self.confidence)


def t_interval(values: Iterable[float], confidence: float = CONFIDENCE) -> PairedInterval:
    """Mean of ``values`` (NaNs left out) and its Student's t interval (module docstring)."""
    x = np.asarray([float(v) for v in values], dtype=float)
    x = x[np.isfinite(x)]
    n = int(x.size)
    if n == 0:
        return PairedInterval(0, math.nan, math.nan, math.nan, confidence)
    mean = float(x.mean())
    if n == 1:
        return PairedInterval(1, mean, math.nan, math.nan, confidence)
    half = float(stats.t.ppf(0.5 + confidence / 2.0, n - 1)) * float(x.std(ddof=1)) / math.sqrt(n)
    return PairedInterval(n, mean, mean - half, mean + half, confidence)


def _by_seed(values: PerSeed) -> dict[Hashable, float]:
    if isinstance(values, pd.Series) and not values.index.is_unique:
        raise ValueError("per-seed values must have one value per seed")
    return {seed: float(v) for seed, v in values.items()}


def paired_values(baseline: PerSeed, candidate: PerSeed) -> list[tuple[float, float]]:
    """(baseline, candidate) for every seed with a finite value on both sides, in the
    baseline's order."""
    base, cand = _by_seed(baseline), _by_seed(candidate)
    return [
        (b, cand[seed])
        for seed, b in base.items()
        if seed in cand and math.isfinite(b) and math.isfinite(cand[seed])
    ]


def paired_difference(
    baseline: PerSeed, candidate: PerSeed, confidence: float = CONFIDENCE
) -> PairedInterval:
    """Candidate minus baseline, seed by seed (``paired_values``), and its interval, in the
    values' unit (negative: the candidate burns less)."""
    return t_interval((c - b for b, c in paired_values(baseline, candidate)), confidence)


def paired_saving_pct(
    baseline: PerSeed, candidate: PerSeed, confidence: float = CONFIDENCE
) -> PairedInterval:
    """The candidate's saving, (baseline - candidate) / baseline x 100 seed by seed
    (``analysis.tables.improvement_pct``; a zero baseline is left out), and its interval [%]
    (positive: the candidate burns less)."""
    savings = (improvement_pct(c, b, b) for b, c in paired_values(baseline, candidate))
    return t_interval(savings, confidence)


def format_interval(interval: PairedInterval, pattern: str = "{:+.2f}", with_n: bool = True) -> str:
    """``+5.63 [+2.41, +8.85] (n = 3)``; without an interval (n = 1) ``+5.63 (n = 1)``; with
    no seed ``–``. ``pattern`` formats each number."""
    if interval.n == 0 or not math.isfinite(interval.mean):
        return "–"
    text = pattern.format(interval.mean)
    if math.isfinite(interval.low) and math.isfinite(interval.high):
        text += f" [{pattern.format(interval.low)}, {pattern.format(interval.high)}]"
    return f"{text} (n = {interval.n})" if with_n else text
