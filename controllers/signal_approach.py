"""Eco-approach to a traffic light from its signal phase and timing (SPaT).

A truck that knows when the light ahead opens and closes for its lane (``SignalTiming``: the
green windows) decides at every control instant, over the whole range at which SPaT reaches it,
how to meet the light (``plan_approach``):

- ``pass``: the light is green now and at its fastest (``earliest_arrival_s``) the truck
  crosses the stop line before it turns red; nothing in its plan changes.
- ``approach``: the first window it can make opens later. Its plan gets a speed cap
  over the horizon (``Approach.speed_cap_mps``, the advisory speed of GLOSA as a profile): from
  its speed now down at ``approach_decel_mps2`` to a floor, then the floor, so that a truck
  that drives at the cap reaches the stop line when the window opens (plus the time the queue
  already halted there takes to move off, plus a margin), as fast as it can without speeding
  up again (``arrival_cap``). Under the cap its own controller
  chooses how to slow down (coasting where it can) and arrives moving, instead of braking to a
  stand at the line and starting again. The stop line is thereby closed over the horizon until
  the window opens and open after it.
- ``stop``: the cap would have to fall below ``min_approach_speed_mps`` or brake harder than
  ``max_approach_decel_mps2``: the stop line is a standing obstacle, as a reactive truck treats
  a red light, planned as soon as SPaT says so; until it is near enough to be followed, a cap
  down to a stand before it at one deceleration (``stop_approach``) makes the stop a coast.

The stop line bounds the safety layer only where the truck, at its present speed, would cross
it before the light opens (``line_closed_on_arrival``). Pure functions, no SUMO.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SIGNAL_KNOWLEDGE = ("none", "reactive", "spat")
"""What ``SignalParams.knowledge`` may name (``--signals``)."""

PASS = "pass"
APPROACH = "approach"
STOP = "stop"


@dataclass(frozen=True)
class SignalParams:
    """How trucks know and meet traffic lights (``--signals``)."""

    knowledge: str = "none"
    """``none``: SUMO's own red-light check stops the trucks (the paper has no signals);
    ``reactive``: a red or yellow light ahead is a stop point the truck's controller plans
    for, once it shows red or yellow (``platoon_traci.following.SignalStops``); ``spat``: the
    lights' phases and the time to each switch reach the truck within ``range_m``
    (``plan_approach``), reactive beyond it."""
    range_m: float = 500.0
    """Distance to the stop line within which a truck receives the light's SPaT [m]. OPEN
    CHOICE: within a roadside unit's ITS-G5 or C-V2X broadcast (300 m to 1 km; a cellular
    service has no limit), and beyond the 400 m between lights of a city grid, so that a truck
    knows the next light as soon as it has passed one: on the shipped arterial 300 m left half
    of eco-traffic's saving (docs/choices.md)."""
    min_approach_speed_mps: float = 3.0
    """An approach slower than this is planned as a stop at the line instead [m/s]. OPEN
    CHOICE: walking pace; slower, the truck crawls for tens of seconds behind a stop line
    that a stop would wait at anyway."""
    green_margin_s: float = 1.0
    """A truck plans to cross the stop line at least this long after its window opens and
    before it closes [s]: the timing's rounding and the truck's tracking error."""
    queue_headway_s: float = 2.0
    """Time each vehicle already halted before the light takes to move off once it opens [s]
    (the queue's discharge headway; the first vehicle's start-up lost time included)."""
    approach_decel_mps2: float = 1.0
    """How fast an approach's cap falls to its floor [m/s^2]: the faster, the higher the floor
    that still arrives when the window opens, and the less there is to accelerate again after
    the line. OPEN CHOICE: firm braking a loaded truck does without discomfort; the Eco-NMPC
    under the cap decides how to slow down."""
    max_approach_decel_mps2: float = 1.5
    """An approach whose cap decelerates harder than this is planned as a stop [m/s^2]
    (``following.LANE_END_DECEL_MPS2``'s comfortable braking)."""
    accel_mps2: float = 0.5
    """Acceleration a truck assumes when it reckons its earliest arrival at the line [m/s^2]
    (a laden truck's comfortable acceleration)."""
    timing_horizon_s: float = 240.0
    """How far ahead a light's windows are read [s]: more than the longest cycle."""

    def __post_init__(self) -> None:
        if self.knowledge not in SIGNAL_KNOWLEDGE:
            raise ValueError(
                f"SignalParams.knowledge must be one of {', '.join(SIGNAL_KNOWLEDGE)}, "
                f"got {self.knowledge!r}"
            )
        for name in (
            "range_m",
            "approach_decel_mps2",
            "max_approach_decel_mps2",
            "accel_mps2",
            "timing_horizon_s",
        ):
            value = getattr(self, name)
            if not (value > 0 and math.isfinite(value)):
                raise ValueError(f"SignalParams.{name} must be a finite number > 0, got {value!r}")
        for name in ("min_approach_speed_mps", "green_margin_s", "queue_headway_s"):
            value = getattr(self, name)
            if not (value >= 0 and math.isfinite(value)):
                raise ValueError(f"SignalParams.{name} must be a finite number >= 0, got {value!r}")

    @property
    def reads_signals(self) -> bool:
        """The trucks' controllers plan the lights (``reactive`` or ``spat``)."""
        return self.knowledge != "none"

    @property
    def spat(self) -> bool:
        return self.knowledge == "spat"


@dataclass(frozen=True)
class GreenWindow:
    """A time during which the light is green for the truck's link, from now [s]."""

    opens_in_s: float
    """0 when it is green now."""
    closes_in_s: float
    """inf when it stays green to the end of what is known."""


@dataclass(frozen=True)
class SignalTiming:
    """What SPaT says of one link of a light: its green windows, soonest first."""

    windows: tuple[GreenWindow, ...]
    estimated: bool = False
    """The program is actuated: the windows assume every phase lasts its configured duration
    (a fixed-time program's are exact)."""

    @property
    def green_now(self) -> bool:
        return bool(self.windows) and self.windows[0].opens_in_s <= 0.0

    def opens_in_s(self) -> float:
        """When the link is next green [s]: 0 when it is now, inf when no window is known."""
        return self.windows[0].opens_in_s if self.windows else math.inf


@dataclass(frozen=True)
class Approach:
    """How a truck meets the next light (module docstring)."""

    kind: str
    """``pass``, ``approach`` or ``stop``."""
    arrive_in_s: float
    """When it plans to cross the stop line [s] (inf for a stop)."""
    speed_mps: float = math.nan
    """``approach`` and ``stop``: the truck's speed when the plan was made, where its cap
    starts [m/s]."""
    decel_mps2: float = 0.0
    """``approach`` and ``stop``: the cap's deceleration [m/s^2]."""
    floor_mps: float = math.nan
    """``approach``: the cap's floor; ``stop``: 0 [m/s]."""

    def speed_cap_mps(self, times_s: np.ndarray) -> np.ndarray:
        """The cap at ``times_s`` from now [m/s]: an approach's, inf once the stop line is
        crossed; a stop's, down to a stand at the line at one deceleration; inf for ``pass``."""
        if self.kind == STOP:
            return np.maximum(0.0, self.speed_mps - self.decel_mps2 * times_s)
        if self.kind != APPROACH:
            return np.full(times_s.shape, math.inf)
        cap = np.maximum(self.floor_mps, self.speed_mps - self.decel_mps2 * times_s)
        return np.where(times_s < self.arrive_in_s, cap, math.inf)


def speed_cap_at_steps(
    approach: Approach | None, sample_time_s: float, steps: int
) -> np.ndarray | None:
    """An approach's or a stop's speed cap at a plan's steps k+1..k+``steps`` (None: no cap,
    for ``pass`` and without a plan for the light)."""
    if approach is None or approach.kind == PASS:
        return None
    return approach.speed_cap_mps(sample_time_s * np.arange(1, steps + 1))


STOP_SHORT_M = 5.0
"""A stop's cap brings the truck to a stand this far before the line [m] (the standstill gap
toward a stop point), where it then follows the line itself."""


def stop_approach(distance_m: float, speed_mps: float) -> Approach:
    """A stop planned by SPaT: a cap from the truck's speed down to a stand ``STOP_SHORT_M``
    before the line at one deceleration, v^2 / (2 d), so that a stop seen far ahead is a long
    coast, not a late brake (within the stop's reach the line itself is followed)."""
    v = max(speed_mps, 0.0)
    room = max(distance_m - STOP_SHORT_M, 1.0)
    return Approach(STOP, math.inf, v, v * v / (2.0 * room), 0.0)


def earliest_arrival_s(
    distance_m: float, speed_mps: float, speed_max_mps: float, accel_mps2: float
) -> float:
    """When a truck at ``speed_mps`` that accelerates at ``accel_mps2`` up to ``speed_max_mps``
    (and holds it) has covered ``distance_m`` [s]."""
    if distance_m <= 0.0:
        return 0.0
    v = min(max(speed_mps, 0.0), speed_max_mps)
    to_top_s = (speed_max_mps - v) / accel_mps2
    to_top_m = v * to_top_s + 0.5 * accel_mps2 * to_top_s**2
    if distance_m >= to_top_m:
        return to_top_s + (distance_m - to_top_m) / speed_max_mps
    # d = v t + a t^2 / 2
    return (-v + math.sqrt(v * v + 2.0 * accel_mps2 * distance_m)) / accel_mps2


def arrival_cap(
    distance_m: float,
    speed_mps: float,
    arrive_in_s: float,
    floor_min_mps: float,
    decel_mps2: float,
) -> tuple[float, float] | None:
    """(deceleration [m/s^2], floor [m/s]) of the cap that covers ``distance_m`` in exactly
    ``arrive_in_s`` from ``speed_mps``: down at ``decel_mps2`` to the floor that makes it,
    then the floor, so that the truck arrives as fast as it can without speeding up again;
    at the uniform deceleration that ends at the line where ``decel_mps2`` would not slow it
    enough; to ``floor_min_mps`` at whatever deceleration that takes where the floor would be
    lower. A truck slower than the mean speed that arrives then gets that mean as its cap (0
    deceleration). None where even ``floor_min_mps`` alone covers more (a stop is needed)."""
    v, d, t = max(speed_mps, 0.0), distance_m, arrive_in_s
    if v * t <= d:
        mean = d / t
        return None if mean < floor_min_mps else (0.0, mean)
    uniform = 2.0 * (v * t - d) / (t * t)  # from v to 2 d / t - v over t
    b = max(decel_mps2, uniform)
    # (v^2 - f^2) / (2 b) + f (t - (v - f) / b) = d, the root with t1 = (v - f) / b <= t
    floor = (v - b * t) + math.sqrt(max((v - b * t) ** 2 - v * v + 2.0 * b * d, 0.0))
    if floor >= floor_min_mps:
        return b, floor
    if d <= floor_min_mps * t:
        return None  # even the floor alone arrives early
    # (v^2 - f^2) / (2 b) + f (t - (v - f) / b) = d  ->  b = (v - f)^2 / (2 (d - f t))
    return (v - floor_min_mps) ** 2 / (2.0 * (d - floor_min_mps * t)), floor_min_mps


def plan_approach(
    distance_m: float,
    speed_mps: float,
    timing: SignalTiming,
    params: SignalParams,
    speed_max_mps: float,
    queued_vehicles: int = 0,
    can_stop: bool = True,
) -> Approach | None:
    """How a truck ``distance_m`` before the stop line meets the light (module docstring); None
    when no green window it can make is known (the reactive rule decides). ``speed_max_mps``:
    the fastest it may drive there; ``queued_vehicles``: the vehicles halted before the line;
    ``can_stop``: it can still stop before the line (False: past the point of no return, it
    passes)."""
    if not can_stop:
        return Approach(PASS, distance_m / max(speed_mps, 1e-3))
    fastest_s = earliest_arrival_s(distance_m, speed_mps, speed_max_mps, params.accel_mps2)
    margin, queue_s = params.green_margin_s, queued_vehicles * params.queue_headway_s
    for window in timing.windows:
        if fastest_s > window.closes_in_s - margin:
            continue  # too late for this one
        if window.opens_in_s <= 0.0:
            return Approach(PASS, fastest_s)  # open now, and open when it gets there
        # A window to come: never there before it opens (plus the queue's moving off and the
        # margin), however fast the truck's controller would accelerate; a truck that cannot
        # be early is capped at the mean speed that arrives then, no lower than its speed.
        opens_s = window.opens_in_s + queue_s + margin
        cap = arrival_cap(
            distance_m,
            speed_mps,
            opens_s,
            params.min_approach_speed_mps,
            params.approach_decel_mps2,
        )
        if cap is None or cap[0] > params.max_approach_decel_mps2:
            return stop_approach(distance_m, speed_mps)
        decel, floor = cap
        return Approach(APPROACH, opens_s, max(speed_mps, 0.0), decel, floor)
    return None


def line_closed_on_arrival(distance_m: float, speed_mps: float, timing: SignalTiming) -> bool:
    """At its present speed the truck would reach the stop line before the light opens (or
    no green is known): the line bounds the safety layer."""
    if timing.green_now:
        return False
    v = max(speed_mps, 0.0)
    crossing_s = distance_m / v if v > 0 else math.inf
    return not timing.windows or crossing_s < timing.opens_in_s()


def capped_target(
    gap_m: float,
    speed_mps: float,
    forecast_mps: np.ndarray,
    cap_mps: np.ndarray | None,
    kept_gap_m: float,
) -> tuple[float, float, np.ndarray]:
    """What a capped truck follows (gap [m], speed [m/s], forecast at k..k+N [m/s]): where
    what it follows would drive faster than its cap (``cap_mps`` at k+1..k+N), a virtual
    vehicle that keeps to the cap, no farther than the gap the truck keeps (``kept_gap_m``)
    nor than what it follows; otherwise what it follows. A gap band behind a vehicle pulling
    away would otherwise draw the truck past its cap."""
    steps = forecast_mps.shape[0] - 1
    if cap_mps is None or not (forecast_mps[1:] > cap_mps[:steps] + CAP_TOL_MPS).any():
        return gap_m, speed_mps, forecast_mps
    capped = np.minimum(forecast_mps[1:], cap_mps[:steps])
    speed = min(speed_mps, float(capped[0]))
    return min(gap_m, kept_gap_m), speed, np.concatenate([[speed], capped])


def capped_following(
    gap_m: float,
    speed_mps: float,
    forecast_mps: np.ndarray,
    cap_mps: np.ndarray | None,
    policy_gap_m: float,
    offset_m: float,
    band_width_m: float,
) -> tuple[float, float, np.ndarray, float]:
    """(gap, speed, forecast, gap offset) a capped truck's plan follows: behind a faster one,
    a virtual vehicle at the cap in the middle of the band (``capped_target``); the offset
    raised so that the band's upper bound does not draw the truck up to a vehicle it lags
    (the gap it has counts as the band's top). ``policy_gap_m``: the spacing policy's gap at
    the truck's speed [m]; ``offset_m``: the offset it has (``Observation.gap_offset_m``);
    ``band_width_m``: the band's width [m]. Unchanged without a cap."""
    if cap_mps is None:
        return gap_m, speed_mps, forecast_mps, offset_m
    middle = policy_gap_m + offset_m + 0.5 * band_width_m
    gap, speed, forecast = capped_target(gap_m, speed_mps, forecast_mps, cap_mps, middle)
    return gap, speed, forecast, max(offset_m, gap - policy_gap_m - band_width_m)


CAP_TOL_MPS = 0.01
"""A forecast this little above the cap keeps to it [m/s]."""
