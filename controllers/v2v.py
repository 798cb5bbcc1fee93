"""The V2V channel between consecutive trucks: delayed and lossy delivery of predicted plans.

Each truck broadcasts its plan at every control instant (Algorithm 1). A message is lost with
probability ``loss`` (independently, from a seeded stream), and the others arrive ``delay_s``
later. A follower uses the newest plan it has received, shifted to the current instant (the plan
of ``age`` seconds ago, from its sample ``age / Ts`` on, its last sample held beyond its end).
When the newest plan is older than the delay plus ``max_silence_s``, or none has arrived yet, the
follower has no V2V information: it keeps its controller and predicts its predecessor from
measurements (the stated assumption: the predecessor holds its measured speed over the horizon).
With no delay and no loss a follower receives the plan its predecessor computed at the same
instant, as in the paper.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Hashable
from dataclasses import dataclass, replace

import numpy as np

from controllers.interface import Plan

STREAM = 7131
"""Random stream of the channel's losses (beside the run's seed)."""
HDV_STREAM = 7132
"""Random stream of the losses of the HDV's messages to the leader."""


MAX_DELAY_S = 3600.0
"""Longest V2V latency [s]: an hour-old plan is no plan."""


@dataclass(frozen=True)
class V2VParams:
    """The V2V channel (``--v2v-delay``, ``--v2v-loss``)."""

    delay_s: float = 0.0
    """Latency of every message [s], a whole multiple of the control period."""
    loss: float = 0.0
    """Probability that a message is lost [-], 0 <= loss < 1."""
    max_silence_s: float = 3.0
    """How long after the newest plan should have been followed by another one a follower still
    uses it [s]: a plan older than delay + this is not used. OPEN CHOICE: three lost messages in
    a row; a 10 s plan then still covers several seconds ahead."""
    degrade_after_s: float = 0.5
    """A follower whose partner's newest plan is older than this [s] (or that has none)
    degrades: it follows the partner as a vehicle without V2V, with the time gap of
    ``UnconnectedFollowingParams``, as a CACC falls back to ACC. OPEN CHOICE: a plan from an
    earlier control instant is stale (CACC needs latencies of a tenth of a second); 1.5 s,
    which bridges one lost plan, left the platoon string unstable at a 1 s latency
    (docs/choices.md)."""
    recover_after_s: float = 30.0
    """A degraded follower returns to its platoon gap after plans young enough arrived for this
    long [s] (hysteresis). OPEN CHOICE: every switch moves the gap by tens of metres; with 5 s
    a channel losing 10 % of the messages switched 94 times in 600 s of US06 and cost 17 % more
    fuel than with 30 s (docs/choices.md)."""
    gap_ramp_mps: float = 1.0
    """How fast a follower moves from one spacing policy's gap to the other's when its link
    degrades or recovers [m/s]: the change of policy is a ramp, not a step of tens of metres
    (``Observation.gap_offset_m``). OPEN CHOICE: opening 40 m takes 40 s at 1 m/s, a gentle
    0.1 m/s^2 for a second or two."""
    seed: int = 0
    """Seed of the losses [-]; a run sets it to its scenario's seed (``--seed``)."""

    def __post_init__(self) -> None:
        if not 0 <= self.delay_s <= MAX_DELAY_S:
            raise ValueError(
                f"V2VParams.delay_s must be in [0, {MAX_DELAY_S:g}] s, got {self.delay_s!r}"
            )
        if not 0.0 <= self.loss < 1.0:
            raise ValueError(f"V2VParams.loss must be in [0, 1), got {self.loss!r}")
        if not (self.max_silence_s >= 0 and math.isfinite(self.max_silence_s)):
            raise ValueError("V2VParams.max_silence_s must be a finite number >= 0 s")
        for name in ("degrade_after_s", "recover_after_s", "gap_ramp_mps"):
            value = getattr(self, name)
            if not (value >= 0 and math.isfinite(value)):
                raise ValueError(f"V2VParams.{name} must be a finite number >= 0, got {value!r}")

    @property
    def perfect(self) -> bool:
        return self.delay_s == 0.0 and self.loss == 0.0


def shift_plan(plan: Plan, steps: float) -> Plan:
    """The plan as seen ``steps`` samples after it was made: samples from ``steps`` on, the last
    one held beyond the plan's end; between two samples (a plan made off the control schedule,
    after an override) linearly interpolated. ``steps = 0`` returns the plan itself."""
    if steps <= 0:
        return plan
    whole = round(steps)
    fractional = abs(steps - whole) > 1e-9

    def shifted(values: np.ndarray) -> np.ndarray:
        n = values.shape[0]
        if not fractional:
            return values[np.minimum(np.arange(whole, whole + n), n - 1)]
        where = np.minimum(np.arange(n) + steps, n - 1)
        return np.interp(where, np.arange(n), values)

    return replace(
        plan,
        u_mps2=shifted(plan.u_mps2),
        accel_mps2=shifted(plan.accel_mps2),
        speed_mps=shifted(plan.speed_mps),
        gap_m=shifted(plan.gap_m),
        spacing_error_m=None if plan.spacing_error_m is None else shifted(plan.spacing_error_m),
    )


@dataclass
class ChannelCounts:
    """What the channel did over a run."""

    sent: int = 0
    lost: int = 0
    stale: int = 0
    """Control instants at which a follower had no plan young enough."""
    max_age_used_s: float = 0.0
    """The oldest plan a follower used [s]."""


class V2VChannel:
    """Links keyed by the sending truck: in the one platoon link i carries truck i's plans to
    truck i + 1 (``n_links``), in a fleet a truck's id keys its link (made on its first send)."""

    def __init__(
        self, params: V2VParams, sample_time_s: float, n_links: int = 0, stream: int = STREAM
    ) -> None:
        steps = params.delay_s / sample_time_s
        if abs(steps - round(steps)) > 1e-9:
            raise ValueError(
                f"--v2v-delay ({params.delay_s:g} s) must be a whole multiple of the control "
                f"period ({sample_time_s:g} s)"
            )
        self.params = params
        self.sample_time_s = sample_time_s
        self.counts = ChannelCounts()
        self._stream = stream
        self._rng = np.random.default_rng([params.seed, stream])
        self._queues: dict[Hashable, deque[tuple[float, Plan]]] = {
            link: deque() for link in range(n_links)
        }
        self._newest: dict[Hashable, tuple[float, Plan] | None] = dict.fromkeys(self._queues)
        self.last_age_s = math.nan
        """Age of the plan the last ``receive`` returned [s] (NaN: it returned none)."""
        self.last_made_s = math.nan
        """When the plan the last ``receive`` returned was made [s] (NaN: it returned none)."""

    def reset(self) -> None:
        self.counts = ChannelCounts()
        self._rng = np.random.default_rng([self.params.seed, self._stream])
        self._queues = {link: deque() for link in self._queues}
        self._newest = dict.fromkeys(self._queues)
        self.last_age_s = self.last_made_s = math.nan

    def send(self, link: Hashable, time_s: float, plan: Plan) -> None:
        """Truck ``link`` broadcasts ``plan``, computed at ``time_s``."""
        self.counts.sent += 1
        if self.params.loss > 0.0 and self._rng.random() < self.params.loss:
            self.counts.lost += 1
            return
        self._queues.setdefault(link, deque()).append((time_s, plan))

    def forget(self, link: Hashable) -> None:
        """Truck ``link`` has left: its link goes."""
        self._queues.pop(link, None)
        self._newest.pop(link, None)

    def receive(self, link: Hashable, time_s: float) -> Plan | None:
        """The newest plan on ``link`` that has arrived by ``time_s``, shifted to ``time_s``;
        None when there is none young enough."""
        queue, tolerance = self._queues.setdefault(link, deque()), 1e-9
        while queue and queue[0][0] + self.params.delay_s <= time_s + tolerance:
            self._newest[link] = queue.popleft()
        newest = self._newest.get(link)
        too_old = self.params.delay_s + self.params.max_silence_s + tolerance
        if newest is None or time_s - newest[0] > too_old:
            self.counts.stale += 1
            self.last_age_s = self.last_made_s = math.nan
            return None
        self.last_made_s = newest[0]
        age = self.last_age_s = time_s - newest[0]
        self.counts.max_age_used_s = max(self.counts.max_age_used_s, age)
        return shift_plan(newest[1], age / self.sample_time_s)
