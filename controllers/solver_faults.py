"""Solver failures: forced ones (to study the fallback), and the counts a run reports.

Every controller with a solver owns a ``FaultInjector`` (from ``SolverFaultParams``) and a
``FailureCounter``; a run adds every command to a ``FallbackTally`` and, with its truck, to a
``SolverTally``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from controllers.interface import FALLBACK_INJECTED, SOLVED_BY, STATUS_FALLBACK, Command
from controllers.params import SolverFaultParams


class FaultInjector:
    """Decides, once per solve, whether the solve is forced to fail.

    Each controller draws from its own stream of a generator seeded with ``params.seed``
    (``stream``: the truck's index in the platoon and which of its controllers), so a rerun
    fails at the same instants, and one controller's draws do not depend on how often another
    one solved. With ``failure_rate == 0`` nothing is drawn.
    """

    def __init__(
        self, params: SolverFaultParams | None = None, stream: tuple[int, ...] = (0, 0)
    ) -> None:
        self.params = params or SolverFaultParams()
        self.stream = tuple(stream)
        self.reset()

    def reset(self) -> None:
        """Restart the stream: a reset controller fails at the same instants as a fresh one."""
        sequence = np.random.SeedSequence(self.params.seed, spawn_key=self.stream)
        self._rng = np.random.default_rng(sequence)

    def inject(self) -> bool:
        """True when this solve must fail."""
        rate = self.params.failure_rate
        if rate <= 0.0:
            return False
        return bool(self._rng.random() < rate)


class FailureCounter:
    """Consecutive failures of one controller."""

    def __init__(self) -> None:
        self.consecutive = 0

    def reset(self) -> None:
        self.consecutive = 0

    def record(self, failed: bool) -> int:
        """Count one control instant; returns the failures in a row, this one included."""
        self.consecutive = self.consecutive + 1 if failed else 0
        return self.consecutive


@dataclass
class FallbackTally:
    """What a run reports about its fallbacks, over every command of every controller."""

    failures: int = 0
    """Commands that came from the fallback law."""
    injected: int = 0
    """Of these, the failures forced by ``SolverFaultParams``."""
    consecutive_max: int = 0
    """Largest number of consecutive failures of any one controller."""

    def add(self, command: Command) -> None:
        self.failures += command.status == STATUS_FALLBACK
        self.injected += command.fallback_reason == FALLBACK_INJECTED
        self.consecutive_max = max(self.consecutive_max, command.consecutive_failures)


def solve_column(solved_by: str) -> str:
    """The trucks.csv column counting the commands ``solved_by`` answered: ``solves_cold_retry``."""
    return "solves_" + solved_by.replace("-", "_")


SOLVE_COLUMNS = {
    solve_column(value): f"control instants answered by {meaning} [-]"
    for value, meaning in SOLVED_BY.items()
}
"""The per-truck counts of ``SolverTally.columns``, by column name (docs/outputs.md)."""

TOTAL = "total"
"""``SolverTally.summary``'s key of the counts over every truck."""


class SolverTally:
    """How many commands each solver answered (``Command.solved_by``), per truck: how healthy
    the solvers were over a run. ``trucks``: those counted from the start (zeros until they
    get a command)."""

    def __init__(self, trucks: Iterable[str] = ()) -> None:
        self._counts: dict[str, dict[str, int]] = {}
        for truck in trucks:
            self._new(truck)

    def _new(self, truck: str) -> dict[str, int]:
        if truck == TOTAL:
            raise ValueError(f"a truck may not be called {TOTAL!r} (the summary's total)")
        counts = self._counts[truck] = dict.fromkeys(SOLVED_BY, 0)
        return counts

    def add(self, truck: str, command: Command) -> None:
        counts = self._counts.get(truck) or self._new(truck)
        counts[command.solved_by] += 1  # a KeyError: a value outside the closed set

    def counts(self, truck: str) -> dict[str, int]:
        """The truck's count of each ``SOLVED_BY`` value (zeros for a truck never counted)."""
        return dict(self._counts.get(truck) or dict.fromkeys(SOLVED_BY, 0))

    def total(self) -> dict[str, int]:
        """The count of each ``SOLVED_BY`` value over every truck."""
        return {value: sum(c[value] for c in self._counts.values()) for value in SOLVED_BY}

    def summary(self) -> dict[str, dict[str, int]]:
        """summary.json's ``solves``: each truck's counts and their ``total``."""
        return {**{truck: dict(c) for truck, c in self._counts.items()}, TOTAL: self.total()}

    def columns(self, truck: str) -> dict[str, int]:
        """The truck's counts as trucks.csv columns (``SOLVE_COLUMNS``)."""
        return {solve_column(value): n for value, n in self.counts(truck).items()}
