"""Who each truck follows: its platoon predecessor, a foreign vehicle that cut in, or a lane end.

Pure logic on the world's snapshots (no SUMO calls), so that it can be tested on made-up scenes.

- ``platoon``: the truck follows its platoon predecessor (the HDV for the leader, truck i-1 for
  follower i) with the V2V link: the predecessor is the vehicle actually ahead in the lane, or
  it is in an adjacent lane (during a lane change) and nothing else is closer in the truck's
  lane. The gap is the route-frame difference of the two, exact across edges.
- ``foreign``: another vehicle is between the truck and its platoon predecessor in the truck's
  lane (a cut-in, or a platoon member other than its predecessor): the truck follows it by
  measurement only.
- ``lane_end``: the truck's lane ends (or turns off the route) within the distance it needs to
  stop comfortably there, and nothing in its own lane ahead of the end covers it (a vehicle that
  is itself before the end must stop there too): it must be ready to stop if it cannot change
  lanes in time. Following a platoon predecessor in another lane does not cover it.
- ``signal``: a red or yellow light ahead that the truck stops at (``SignalStops``), within
  the same distance and not covered by a vehicle before its stop
  line: the truck follows the stop line as a standing obstacle, so that its controller plans
  the stop (``SignalParams.knowledge``; otherwise SUMO's own check stops it).
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from controllers.safety import SafeGap
from controllers.signal_approach import (
    APPROACH,
    STOP,
    Approach,
    SignalParams,
    line_closed_on_arrival,
    plan_approach,
)
from platoon_traci.world import SpatSource, VehicleSnapshot

PLATOON = "platoon"
FOREIGN = "foreign"
LANE_END = "lane_end"
SIGNAL = "signal"
DEGRADED = "degraded"
"""Recorded instead of ``PLATOON`` while the truck's V2V link is degraded (its partner's plans
missing or too old): it follows its partner as a vehicle without V2V."""
FOLLOW_MODES = (PLATOON, FOREIGN, LANE_END, SIGNAL, DEGRADED)
STOP_MODES = (LANE_END, SIGNAL)
"""Modes in which the truck follows a point to stop before, not a vehicle."""

RED_STATES = frozenset("ru")
"""SUMO link states of a red light (red; red-yellow before green)."""
STOP_STATES = frozenset("ruyY")
"""SUMO link states a truck stops for when it still can: red and yellow."""

LANE_END_DECEL_MPS2 = 1.5
"""Deceleration a truck plans with toward the end of its lane [m/s^2]: the lane end becomes what
it follows once it is within v^2 / (2 b) plus the unconnected spacing policy's distance."""
LANE_END_MARGIN_M = 20.0
"""... plus this margin [m]."""

GAP_TOLERANCE_M = 0.05
"""A leader whose gap is within this of the platoon predecessor's gap is the predecessor [m]."""


class SignalView(Protocol):
    """What a truck's snapshot says of where it is and of the next light on its way
    (``VehicleSnapshot``, ``FleetSnapshot``)."""

    @property
    def edge_id(self) -> str: ...
    @property
    def speed_mps(self) -> float: ...
    @property
    def signal_id(self) -> str: ...
    @property
    def signal_m(self) -> float: ...
    @property
    def signal_state(self) -> str: ...


@dataclass(frozen=True)
class Followed:
    """What one truck follows at this step."""

    mode: str
    """``platoon``, ``foreign`` or ``lane_end``."""
    gap_m: float
    """Bumper-to-bumper gap to it [m] (to the stop point for ``lane_end``)."""
    speed_mps: float
    """Its speed [m/s] (0 for a lane end)."""
    vehicle_id: str
    """Its id ("" for a lane end)."""
    decel_mps2: float
    """The deceleration it may brake with [m/s^2] (inf for a lane end)."""

    @property
    def connected(self) -> bool:
        """The truck has a V2V link with what it follows."""
        return self.mode == PLATOON


class SignalStops:
    """Which traffic lights each truck stops at, decided when a light ahead turns yellow or red
    and kept until the truck has passed it: a stop line the truck can still stop before (the
    safe gap toward a stop point without its standstill gap: the reaction and actuation delay,
    then full braking; ``controllers.safety``) is a stop; one closer it passes, as a driver past
    the point of no return does, and keeps passing while the light turns red. A stop is given
    up only where even full braking (``max_brake_decel_mps2``) no longer stops the truck before
    the line. A light already red when the truck first sees it stopping (it departed just
    before it, or the program has no yellow) is a stop wherever full braking still stops it."""

    def __init__(self, brake_decel_mps2: float) -> None:
        self._decided: dict[Hashable, tuple[str, bool]] = {}
        self._brake_decel = brake_decel_mps2

    def stop_m(self, truck: Hashable, snap: SignalView, safe_gap: SafeGap) -> float:
        """Distance to the stop line ``truck`` (its index or id) stops at [m], inf when it
        passes (or no light is ahead)."""
        state, distance = snap.signal_state, snap.signal_m
        if not snap.signal_id or state not in STOP_STATES or not math.isfinite(distance):
            return math.inf
        v = max(snap.speed_mps, 0.0)
        signal, stopping = self._decided.get(truck, ("", False))
        if signal != snap.signal_id and state in RED_STATES:
            # Red at first sight (a truck that departed before it, a program without yellow):
            # no yellow's dilemma, it stops wherever full braking still stops it.
            stopping = distance >= v * v / (2.0 * self._brake_decel)
        elif signal != snap.signal_id:
            # It can stop before the line: the safe gap's reaction and braking, no standstill
            # gap (the line is not a vehicle that might roll back).
            stopping = distance >= safe_gap.gap_m(v, 0.0) - safe_gap.standstill_gap_m
        elif stopping:
            stopping = distance >= v * v / (2.0 * self._brake_decel)
        self._decided[truck] = (snap.signal_id, stopping)
        return distance if stopping else math.inf

    def forget(self, truck: Hashable) -> None:
        """``truck`` has left the network."""
        self._decided.pop(truck, None)


@dataclass(frozen=True)
class SignalDecision:
    """What one truck does at the next light at this step."""

    stop_m: float = math.inf
    """Distance to the stop line it stops at [m] (inf: it does not), which it follows as a
    standing obstacle."""
    bound_m: float = math.inf
    """Distance to the stop line the safety layer keeps it able to stop before [m] (inf:
    none): the line it stops at, or, on an approach, the line where at its present speed it
    would cross before the light opens (``line_closed_on_arrival``)."""
    approach: Approach | None = None
    """Its plan for the light by SPaT (None: reactive, or no light within range)."""


NO_DECISION = SignalDecision()


class SignalPlanner:
    """Each truck's decision at the next light (``SignalDecision``): reactive
    (``SignalStops``), or by SPaT within its range (``controllers.signal_approach``), reactive
    beyond it, where no window is known, and in a world without SPaT (``spat`` None)."""

    def __init__(
        self, params: SignalParams, brake_decel_mps2: float, spat: SpatSource | None = None
    ) -> None:
        self.params = params
        self._brake_decel = brake_decel_mps2
        self._reactive = SignalStops(brake_decel_mps2)
        self._spat = spat if params.spat else None

    def decide(
        self, truck: Hashable, snap: SignalView, safe_gap: SafeGap, speed_max_mps: float
    ) -> SignalDecision:
        """``truck``'s decision (its index or id); ``speed_max_mps``: the fastest it may drive
        to the light (the road's limit, its own top speed)."""
        reactive = self._reactive.stop_m(truck, snap, safe_gap)
        spat = self._spat
        distance = snap.signal_m
        timing = None
        if spat is not None and snap.signal_id and distance <= self.params.range_m:
            timing = spat.timing(snap.signal_id)
        if spat is None or timing is None:  # no SPaT, beyond range, a light without a program
            return SignalDecision(reactive, reactive)
        v = max(snap.speed_mps, 0.0)
        can_stop = distance >= v * v / (2.0 * self._brake_decel)
        halted = spat.queued(snap.signal_id) - (v < HALTED_MPS)  # not itself
        approach = plan_approach(
            distance, v, timing, self.params, speed_max_mps, max(halted, 0), can_stop
        )
        if approach is None:
            return SignalDecision(reactive, reactive)
        if approach.kind == STOP:
            return SignalDecision(distance, distance, approach)
        closed = line_closed_on_arrival(distance, v, timing) and can_stop
        return SignalDecision(math.inf, distance if closed else math.inf, approach)

    def forget(self, truck: Hashable) -> None:
        """``truck`` has left the network."""
        self._reactive.forget(truck)


SIGNAL_SPLIT = "signal_split"
SIGNAL_REJOIN = "signal_rejoin"


class SignalSplits:
    """Notices a truck that lets its V2V partner go at a light (``signal_split``): it waits
    there (it stops at the line, or by SPaT plans to arrive in a later window) while its
    partner's next light is no longer that one (the partner passed it). After the light the
    truck rejoins (``signal_rejoin``) once it follows its partner again."""

    def __init__(self) -> None:
        self._split_at: dict[Hashable, str] = {}

    def update(
        self,
        truck: Hashable,
        decision: SignalDecision,
        signal_id: str,
        partner_signal_id: str | None,
        follows_partner: bool,
    ) -> str:
        """``SIGNAL_SPLIT``, ``SIGNAL_REJOIN`` or "" for ``truck`` at this step.
        ``partner_signal_id``: its partner's next light (None: it has no partner)."""
        split_at = self._split_at.get(truck)
        if split_at is None:
            waits = math.isfinite(decision.stop_m) or (
                decision.approach is not None and decision.approach.kind == APPROACH
            )
            if waits and signal_id and partner_signal_id is not None:
                if partner_signal_id != signal_id:
                    self._split_at[truck] = signal_id
                    return SIGNAL_SPLIT
            return ""
        if signal_id != split_at and follows_partner:
            del self._split_at[truck]
            return SIGNAL_REJOIN
        return ""

    def forget(self, truck: Hashable) -> None:
        self._split_at.pop(truck, None)


HALTED_MPS = 0.1
"""SUMO's halting speed [m/s]: a truck this slow at a light counts in its queue."""


MOVING_AGAIN_MPS = 1.0
"""A halted truck has moved off once faster than this [m/s]: a queue's creeping is one stop."""
AT_LIGHT_M = 150.0
"""A truck halting within this of a red or yellow light's stop line stops for that light [m]
(in the queue before it, or at the line)."""


STOPPED = "stopped"
STOPPED_AT_LIGHT = "stopped_at_light"


class LightStops:
    """Counts every truck's stops (halting below SUMO's 0.1 m/s after moving faster than
    ``MOVING_AGAIN_MPS``) and which of them are at a light: its next stop line red or yellow
    within ``AT_LIGHT_M``. A truck departing at a stand has not stopped."""

    def __init__(self) -> None:
        self._halted: dict[Hashable, bool] = {}
        self.stops: dict[Hashable, int] = {}
        """Stops of each truck."""
        self.light_stops: dict[Hashable, int] = {}
        """... of which at a light."""

    def update(self, truck: Hashable, snap: SignalView) -> str:
        """``STOPPED`` if ``truck`` halted at this step, ``STOPPED_AT_LIGHT`` if for a light,
        else ""."""
        v = snap.speed_mps
        halted = self._halted.get(truck)
        if halted is None:  # first seen: a truck departing at a stand has not stopped
            self._halted[truck] = v < HALTED_MPS
            return ""
        if halted:
            self._halted[truck] = v <= MOVING_AGAIN_MPS
            return ""
        if v >= HALTED_MPS:
            return ""
        self._halted[truck] = True
        self.stops[truck] = self.stops.get(truck, 0) + 1
        if snap.signal_state in STOP_STATES and snap.signal_m <= AT_LIGHT_M:
            self.light_stops[truck] = self.light_stops.get(truck, 0) + 1
            return STOPPED_AT_LIGHT
        return STOPPED

    def forget(self, truck: Hashable) -> None:
        """``truck`` has left the network (its counts stay)."""
        self._halted.pop(truck, None)


PASSED_LINE_JUMP_M = 1.0
"""The next light's stop line is farther than the previous step's by more than this [m]: the
truck passed the previous one (a lane change only moves to another link of the same light)."""


class RedLights:
    """Notices a truck entering a junction on red: it passed the stop line of its next light
    (another light is next, none is, or the next stop line is suddenly farther) while that
    light was red. A lane change to another link of the same light is no passing."""

    def __init__(self) -> None:
        self._previous: dict[Hashable, tuple[str, float, str]] = {}

    def entered_on_red(self, truck: Hashable, snap: SignalView) -> str:
        """The light ``truck`` just passed on red ("": none), and remember what it sees now."""
        signal, distance_m, state = self._previous.get(truck, ("", math.inf, ""))
        self._previous[truck] = (snap.signal_id, snap.signal_m, snap.signal_state)
        if not signal or state not in RED_STATES:
            return ""
        same_light = snap.signal_id.rpartition(":")[0] == signal.rpartition(":")[0]
        if same_light and snap.signal_m <= distance_m + PASSED_LINE_JUMP_M:
            return ""
        return signal

    def forget(self, truck: Hashable) -> None:
        self._previous.pop(truck, None)


def platoon_gap_m(snaps: Sequence[VehicleSnapshot], index: int) -> float:
    """Route-frame gap of platoon vehicle ``index`` to platoon vehicle ``index - 1`` [m]."""
    ahead = snaps[index - 1]
    return ahead.pos_m - ahead.length_m - snaps[index].pos_m


def lane_end_horizon_m(speed_mps: float, standstill_gap_m: float, time_gap_s: float) -> float:
    """How far ahead a lane end starts to matter at ``speed_mps`` [m]."""
    v = max(speed_mps, 0.0)
    return (
        v * v / (2.0 * LANE_END_DECEL_MPS2) + standstill_gap_m + time_gap_s * v + LANE_END_MARGIN_M
    )


def _demand_mps2(spacing_error_m: float, relative_speed_mps: float) -> float:
    """The acceleration a simple constant-spacing law asks for [m/s^2]: how restrictive a
    vehicle ahead is, to choose between two (the controllers then do the real work)."""
    return 0.2 * spacing_error_m + 0.8 * relative_speed_mps


SUMO_STOP_LINE_GAP_M = 1.0
"""Where SUMO's vehicles stop before a red light's stop line [m] (its ``jmStoplineGap``)."""


def stops_for_signal(snap: VehicleSnapshot, decel_mps2: float) -> bool:
    """A vehicle SUMO drives stops for its next light: red or yellow, and farther from the stop
    line than it needs to brake at its ``decel_mps2`` (SUMO's rule, ``MSVehicle``'s
    ``canBrake``)."""
    v = max(snap.speed_mps, 0.0)
    return snap.signal_state in STOP_STATES and snap.signal_m >= v * v / (2.0 * decel_mps2)


def stopping_for_signal(
    speeds_mps: np.ndarray, snap: VehicleSnapshot, period_s: float, decel_mps2: float
) -> np.ndarray:
    """A forecast of a vehicle's speeds at k, k+1, .. (every ``period_s``) capped by its stop at
    the light ahead, where it stops for it (``stops_for_signal``): it brakes uniformly to a
    stand ``SUMO_STOP_LINE_GAP_M`` before the stop line, and is assumed to wait there to the
    forecast's end (when the light turns green is not known)."""
    if not stops_for_signal(snap, decel_mps2):
        return speeds_mps
    v = max(snap.speed_mps, 0.0)
    room = snap.signal_m - SUMO_STOP_LINE_GAP_M
    if v <= 0.0 or room <= 0.0:
        stop = np.zeros(speeds_mps.shape)
    else:
        decel = v * v / (2.0 * room)
        stop = np.maximum(0.0, v - decel * period_s * np.arange(speeds_mps.shape[0]))
    return np.minimum(speeds_mps, stop)


def _stops_there_too(
    snaps, vehicle_ids, index: int, followed: Followed, stops_m, stop_m: float
) -> bool:
    """What truck ``index`` follows stops before the same stop line: a platoon member that
    stops at the same light (``stops_m``), or a vehicle of the traffic that does
    (``traffic_stops_before``)."""
    if followed.mode not in (PLATOON, FOREIGN):
        return False
    me = snaps[index]
    if followed.vehicle_id in vehicle_ids:
        j = vehicle_ids.index(followed.vehicle_id)
        return snaps[j].signal_id == me.signal_id and math.isfinite(stops_m[j])
    return traffic_stops_before(followed, stop_m, me.leader_length_m)


def traffic_stops_before(followed: Followed, stop_m: float, length_m: float) -> bool:
    """A vehicle of the traffic ``followed.gap_m`` ahead (``length_m`` long, NaN: unknown)
    stops before a stop line ``stop_m`` ahead: its front is before the line and it can still
    brake for it at its decel (SUMO's rule for its vehicles)."""
    length = length_m if math.isfinite(length_m) else 0.0
    room = stop_m - followed.gap_m - length
    v = max(followed.speed_mps, 0.0)
    decel = followed.decel_mps2 if followed.decel_mps2 > 0 else math.inf
    return room > 0.0 and room >= v * v / (2.0 * decel)


def stop_line_first(
    speed_mps: float,
    followed: Followed,
    vehicle_gap_m: float,
    stop_m: float,
    standstill_gap_m: float,
    time_gap_s: float,
    desired_gap_m: float,
    platoon_time_gap_s: float,
) -> bool:
    """A truck that stops at a light which what it follows passes follows the stop line
    instead where the line is closer than the vehicle's rear (``vehicle_gap_m``, inf where it
    is not in the truck's lane) or asks for less acceleration."""
    line_demand = _demand_mps2(stop_m - standstill_gap_m - time_gap_s * speed_mps, -speed_mps)
    vehicle_demand = _demand_mps2(
        followed.gap_m - desired_gap_m - platoon_time_gap_s * speed_mps,
        followed.speed_mps - speed_mps,
    )
    return stop_m < vehicle_gap_m or line_demand < vehicle_demand


def identify(
    vehicle_ids: Sequence[str],
    snaps: Sequence[VehicleSnapshot],
    member_decel_mps2: Sequence[float],
    desired_gap_m: float = 5.0,
    standstill_gap_m: float = 5.0,
    time_gap_s: float = 1.5,
    platoon_time_gap_s: float = 0.0,
    signal_stops_m: Sequence[float] | None = None,
) -> list[Followed]:
    """What each truck follows; index 0 is the HDV, 1.. the trucks in platoon order.

    ``member_decel_mps2[i]`` is the braking assumption for platoon vehicle i; ``desired_gap_m``
    and ``platoon_time_gap_s`` the spacing policy behind the V2V partner (d_s + h v, h = 0 for
    the paper's constant gap), and ``standstill_gap_m`` and ``time_gap_s`` the one behind
    anything without V2V. ``signal_stops_m[i]`` is the distance to the stop line platoon
    vehicle i stops at (``SignalStops`` for the trucks, ``stops_for_signal`` for the HDV; inf:
    none); None: signals are not followed.
    """
    out = []
    for i in range(1, len(snaps)):
        me, ahead = snaps[i], snaps[i - 1]
        gap_platoon = platoon_gap_m(snaps, i)
        followed = Followed(
            PLATOON, gap_platoon, ahead.speed_mps, vehicle_ids[i - 1], member_decel_mps2[i - 1]
        )
        if me.leader_id and me.leader_id != vehicle_ids[i - 1]:
            # Something else is in the truck's lane. It is what the truck follows if it is
            # closer than the platoon predecessor (it stands between them), if the predecessor
            # is no longer ahead, or, with the predecessor in another lane, if it asks for less
            # acceleration than the predecessor does.
            foreign = Followed(
                FOREIGN, me.leader_gap_m, me.leader_speed_mps, me.leader_id, me.leader_decel_mps2
            )
            between = me.leader_gap_m < gap_platoon - GAP_TOLERANCE_M
            more_restrictive = _demand_mps2(
                foreign.gap_m - standstill_gap_m - time_gap_s * me.speed_mps,
                foreign.speed_mps - me.speed_mps,
            ) < _demand_mps2(
                gap_platoon - desired_gap_m - platoon_time_gap_s * me.speed_mps,
                ahead.speed_mps - me.speed_mps,
            )
            if between or gap_platoon < 0.0 or more_restrictive:
                followed = foreign
        in_lane = followed.mode == FOREIGN or me.leader_id == followed.vehicle_id
        vehicle_gap = followed.gap_m if in_lane else math.inf
        horizon = lane_end_horizon_m(me.speed_mps, standstill_gap_m, time_gap_s)
        if vehicle_gap >= me.lane_end_m and me.lane_end_m < horizon:
            followed = Followed(LANE_END, me.lane_end_m, 0.0, "", math.inf)
        stop = math.inf if signal_stops_m is None else signal_stops_m[i]
        if (
            stop < me.lane_end_m
            and stop < horizon
            and followed.mode != LANE_END
            and not _stops_there_too(snaps, vehicle_ids, i, followed, signal_stops_m, stop)
        ):
            if stop_line_first(
                me.speed_mps,
                followed,
                vehicle_gap,
                stop,
                standstill_gap_m,
                time_gap_s,
                desired_gap_m,
                platoon_time_gap_s,
            ):
                followed = Followed(SIGNAL, stop, 0.0, "", math.inf)
        out.append(followed)
    return out
