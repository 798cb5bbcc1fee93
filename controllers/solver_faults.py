"""Solver failures: forced ones (to study the fallback), and the counts a run reports.

Every controller with a solver owns a ``FaultInjector`` (from ``SolverFaultParams``) and a
``FailureCounter``; a run adds every command to a ``FallbackTally``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.interface import FALLBACK_INJECTED, STATUS_FALLBACK, Command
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
