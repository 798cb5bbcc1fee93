"""The platoon manager: which trucks of a fleet drive together, and which of them leads.

Pure policy (``FormationParams``): it sees each truck's speed, what is directly ahead of it in its
lane, the fastest it may drive and, through a function it is given, how far two trucks will
still share their road. Once per control instant it updates its platoons, in this order:

1. trucks that entered are platoons of one; a truck that left the road leaves its platoon;
2. a member whose route leaves its predecessor's within ``split_before_exit_m``, or that has
   followed a vehicle of the traffic instead of its predecessor for ``cut_in_split_s``, splits
   off with the trucks behind it;
3. a truck that split off, or gave up a catch-up, close behind the truck it left keeps that
   truck's plans (``opening``) while it opens the gap to the free policy's (``free_gap_m`` +
   ``free_time_gap_s`` x speed) no faster than ``catch_up_speed_margin_mps``;
4. a joiner whose gap to its target is within ``join_gap_tolerance_m`` of the spacing policy
   joins the target's platoon (``join`` for one truck, ``merge`` for a platoon); a joiner whose
   target has not been directly ahead for ``cut_in_split_s`` (a vehicle of the traffic in
   between), whose target's route leaves soon, or that needs more than 1.5 x
   ``max_catch_up_s``, gives up (``join_aborted``);
5. the front truck of a platoon (or a solo truck) directly behind the last truck of another
   starts to catch up (``catch_up``) when both share ``min_shared_route_m`` of road, the two
   together have at most ``max_platoon_size`` trucks, and the gap closes within
   ``max_catch_up_s`` at ``catch_up_speed_margin_mps``; otherwise it is refused once per pair
   (``join_refused``, with the reason).

Events: ``(time_s, truck, kind, detail)`` with the kinds of ``FORMATION_EVENTS``. A split at the
front (the leader leaves and at least two trucks stay together) is a ``leader_handover`` to the
truck behind it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from controllers.params import FormationParams

SOLO, LEADER, FOLLOWER, JOINER, OPENING = "solo", "leader", "follower", "joiner", "opening"
ROLES = (SOLO, LEADER, FOLLOWER, JOINER, OPENING)
"""A truck drives alone, leads a platoon, follows in one, catches up with the platoon ahead (as
the front of its own platoon, or alone), or opens the gap to the truck it has just split from
(or given up catching up with) before it drives on alone behind it."""

FORMATION_EVENTS = {
    "catch_up": "a truck (or the front of a platoon) starts to close the gap to the platoon ahead",
    "join": "a truck driving alone joined the platoon ahead",
    "merge": "a platoon joined the platoon ahead (the detail says how many trucks)",
    "join_aborted": "a catch-up was given up (the target is no longer ahead, or it took too long)",
    "join_refused": "a join was not started (once per pair; the detail gives the reason)",
    "split": "a platoon divided here: this truck and those behind it drive on without the ones "
    "ahead (a route that leaves, a cut-in that stays, a truck that left the road)",
    "leader_handover": "the leader left its platoon and this truck now leads the trucks behind",
}
"""The manager's event kinds (events.csv), documented in docs/outputs.md."""

SharedRoute = Callable[[str, str], float]
"""``shared(ahead, behind)``: how far the two trucks will still drive on the same road, from
where the truck ahead is [m] (0 when their routes have parted)."""


@dataclass(frozen=True)
class FleetTruck:
    """What the manager knows of one truck at an instant."""

    truck_id: str
    speed_mps: float
    """Its speed [m/s]."""
    leader_id: str
    """The vehicle directly ahead in its lane ("" when none is within sensor range)."""
    leader_gap_m: float
    """Bumper-to-bumper gap to ``leader_id`` [m] (NaN without one)."""
    max_speed_mps: float
    """The fastest it may drive here: the road's limit and its own top speed [m/s]."""


@dataclass(frozen=True)
class Role:
    """A truck's place in the fleet."""

    role: str
    """One of ``ROLES``."""
    platoon_id: int
    """Its platoon (a solo truck is a platoon of one) [-]."""
    position: int
    """0 for the front truck, 1 for the truck behind it, ... [-]."""
    size: int
    """Trucks in its platoon [-]."""
    v2v_predecessor: str | None
    """The truck whose plans it receives and follows: its platoon predecessor, or the last
    truck of the platoon it catches up with; None for a leader or a solo truck."""


@dataclass
class _Join:
    target: str
    started_s: float


class PlatoonManager:
    """Forms, merges and splits platoons of trucks (see the module docstring).

    ``gap_m`` and ``time_gap_s`` are the spacing policy behind a platoon predecessor (d0 + h v):
    a joiner has joined within ``join_gap_tolerance_m`` of it. ``free_gap_m`` and
    ``free_time_gap_s`` are the smallest gap a truck keeps behind anything else (its
    Eco-NMPC's band starts there). ``enabled=False`` keeps every truck solo
    (``--no-platooning``).
    """

    def __init__(
        self,
        params: FormationParams,
        gap_m: float,
        time_gap_s: float = 0.0,
        enabled: bool = True,
        *,
        free_gap_m: float = 5.0,
        free_time_gap_s: float = 2.0,
    ) -> None:
        self.params = params
        self.gap_m = gap_m
        self.time_gap_s = time_gap_s
        self.free_gap_m = free_gap_m
        self.free_time_gap_s = free_time_gap_s
        self.enabled = enabled
        self._opening: dict[str, str] = {}
        """Truck -> the truck ahead it opens the gap to."""
        self.platoons: dict[int, list[str]] = {}
        """Platoon id -> its trucks, front first."""
        self._of: dict[str, int] = {}
        self._joins: dict[str, _Join] = {}
        """Front truck of a catching-up platoon -> its target."""
        self._foreign_since: dict[str, float] = {}
        self._refused: set[tuple[str, str]] = set()
        self._next_id = 0
        self.events: list[tuple[float, str, str, str]] = []

    # --- reading --------------------------------------------------------------------------

    def role(self, truck_id: str) -> Role:
        pid = self._of[truck_id]
        members = self.platoons[pid]
        position = members.index(truck_id)
        size = len(members)
        if position > 0:
            return Role(FOLLOWER, pid, position, size, members[position - 1])
        join = self._joins.get(truck_id)
        if join is not None:
            return Role(JOINER, pid, 0, size, join.target)
        ahead = self._opening.get(truck_id)
        if ahead is not None:
            return Role(OPENING, pid, 0, size, ahead)
        return Role(LEADER if size > 1 else SOLO, pid, 0, size, None)

    def roles(self) -> dict[str, Role]:
        return {truck: self.role(truck) for truck in self._of}

    def take_events(self) -> list[tuple[float, str, str, str]]:
        events, self.events = self.events, []
        return events

    # --- updating -------------------------------------------------------------------------

    def update(self, time_s: float, trucks: Mapping[str, FleetTruck], shared: SharedRoute) -> None:
        """One decision instant (module docstring); events go to ``events``."""
        self._enter_and_leave(time_s, trucks)
        if not self.enabled:
            return
        self._split(time_s, trucks, shared)
        self._finish_joins(time_s, trucks, shared)
        self._open(trucks)
        self._start_joins(time_s, trucks, shared)

    def _new_platoon(self, members: list[str]) -> int:
        pid = self._next_id
        self._next_id += 1
        self.platoons[pid] = members
        for truck in members:
            self._of[truck] = pid
        return pid

    def _enter_and_leave(self, time_s: float, trucks: Mapping[str, FleetTruck]) -> None:
        for truck in trucks:
            if truck not in self._of:
                self._new_platoon([truck])
        for pid, members in list(self.platoons.items()):
            if all(m in trucks for m in members):
                continue
            breaks = {k for k in range(1, len(members)) if members[k - 1] not in trucks}
            for m in members:
                if m not in trucks:
                    del self._of[m]
                    self._joins.pop(m, None)
                    self._foreign_since.pop(m, None)
                    self._opening.pop(m, None)
            del self.platoons[pid]
            segments = _segments(members, breaks)
            for segment in segments:
                alive = [m for m in segment if m in trucks]
                if alive:
                    self._new_platoon(alive)
            self._left_events(time_s, members, trucks)
        for front, join in list(self._joins.items()):
            if join.target not in trucks:
                self._abort(time_s, front, f"{join.target} left the road")

    def _left_events(self, time_s: float, members: list[str], trucks: Mapping) -> None:
        """Events for the trucks behind one that left the road."""
        for k in range(1, len(members)):
            gone, behind = members[k - 1], members[k]
            if gone in trucks or behind not in trucks:
                continue
            stays = self.platoons[self._of[behind]]
            if k == 1 and len(stays) >= 2:
                self._event(time_s, behind, "leader_handover", f"{gone} left the road")
            elif len(members) > 1:
                self._event(time_s, behind, "split", f"predecessor {gone} left the road")

    def _split(self, time_s: float, trucks: Mapping[str, FleetTruck], shared: SharedRoute) -> None:
        p = self.params
        for pid, members in list(self.platoons.items()):
            if len(members) < 2:
                continue
            reasons: dict[int, str] = {}
            for k in range(1, len(members)):
                ahead, me = members[k - 1], members[k]
                together = shared(ahead, me)
                if together < p.split_before_exit_m:
                    reasons[k] = f"route leaves {ahead}'s in {together:.0f} m"
                    continue
                view = trucks[me]
                if view.leader_id == ahead:
                    self._foreign_since.pop(me, None)
                    continue
                since = self._foreign_since.setdefault(me, time_s)
                if time_s - since >= p.cut_in_split_s - 1e-9:
                    what = view.leader_id or "nothing in range"
                    reasons[k] = f"followed {what} instead of {ahead} for {time_s - since:.0f} s"
            if not reasons:
                continue
            del self.platoons[pid]
            segments = _segments(members, set(reasons))
            for segment in segments:
                self._new_platoon(segment)
            start = 0
            for segment in segments[:-1]:
                start += len(segment)
                follower = members[start]
                self._foreign_since.pop(follower, None)
                self._opening[follower] = members[start - 1]
                rest = self.platoons[self._of[follower]]
                if start == 1 and len(rest) >= 2 and segment == [members[0]]:
                    detail = f"{members[0]} leaves: {reasons[start]}"
                    self._event(time_s, follower, "leader_handover", detail)
                else:
                    self._event(time_s, follower, "split", reasons[start])
            # A joiner that split off its own platoon's front stays a joiner only as the front.
            for front in list(self._joins):
                if self.platoons[self._of[front]][0] != front:
                    self._abort(time_s, front, "its platoon split")

    def desired_gap_m(self, speed_mps: float) -> float:
        """The platoon's spacing policy at ``speed_mps`` [m]."""
        return self.gap_m + self.time_gap_s * max(speed_mps, 0.0)

    def _finish_joins(
        self, time_s: float, trucks: Mapping[str, FleetTruck], shared: SharedRoute
    ) -> None:
        p = self.params
        for front, join in list(self._joins.items()):
            view, target = trucks[front], join.target
            group = self.platoons[self._of[front]]
            ahead = self.platoons[self._of[target]]
            hidden = view.leader_id != target
            if hidden:
                since = self._foreign_since.setdefault(front, time_s)
            else:
                self._foreign_since.pop(front, None)
            if hidden and time_s - since >= p.cut_in_split_s - 1e-9:
                why = f"{target} not directly ahead for {time_s - since:.0f} s"
                self._abort(time_s, front, why)
            elif hidden:
                continue  # a vehicle of the traffic in between: ridden out as by a member
            elif shared(target, front) < max(p.split_before_exit_m, 1.0):
                self._abort(time_s, front, f"{target}'s route leaves soon")
            elif ahead[-1] != target:
                self._abort(time_s, front, f"{target} is no longer the last truck of its platoon")
            elif len(ahead) + len(group) > p.max_platoon_size:
                self._abort(time_s, front, f"{len(ahead) + len(group)} trucks > the maximum")
            elif view.leader_gap_m <= self.desired_gap_m(view.speed_mps) + p.join_gap_tolerance_m:
                self._combine(time_s, front, target, time_s - join.started_s)
            elif time_s - join.started_s > 1.5 * p.max_catch_up_s:
                self._abort(time_s, front, f"not joined after {time_s - join.started_s:.0f} s")

    def _start_joins(
        self, time_s: float, trucks: Mapping[str, FleetTruck], shared: SharedRoute
    ) -> None:
        p = self.params
        for pid, group in list(self.platoons.items()):
            front = group[0]
            if front in self._joins or front in self._opening or pid not in self.platoons:
                continue
            view = trucks[front]
            target = view.leader_id
            if target not in self._of or not view.leader_gap_m <= p.join_range_m:
                continue
            ahead = self.platoons[self._of[target]]
            if ahead[-1] != target or ahead is group:
                continue
            pair = (front, target)
            reason = self._refusal(view, trucks[target], group, ahead, shared)
            if reason:
                if pair not in self._refused:
                    self._refused.add(pair)
                    self._event(time_s, front, "join_refused", f"{target}: {reason}")
                continue
            needed = view.leader_gap_m - self.desired_gap_m(view.speed_mps)
            if needed <= p.join_gap_tolerance_m:
                self._combine(time_s, front, target, 0.0)
                continue
            self._joins[front] = _Join(target, time_s)
            self._event(time_s, front, "catch_up", f"{target} at {view.leader_gap_m:.0f} m")

    def _refusal(
        self,
        view: FleetTruck,
        target: FleetTruck,
        group: list[str],
        ahead: list[str],
        shared: SharedRoute,
    ) -> str:
        """Why ``group`` may not catch up with ``ahead`` now ("" when it may)."""
        p = self.params
        if len(group) + len(ahead) > p.max_platoon_size:
            return f"{len(group) + len(ahead)} trucks > the maximum of {p.max_platoon_size}"
        together = min(shared(target.truck_id, m) for m in group)
        if together < p.min_shared_route_m:
            return f"routes share {together:.0f} m < {p.min_shared_route_m:.0f} m"
        needed = view.leader_gap_m - self.desired_gap_m(target.speed_mps)
        if needed <= p.join_gap_tolerance_m:
            return ""
        # The platoon ahead eases off while it is caught up with (cooperative catch-up).
        faster = view.max_speed_mps - target.speed_mps + p.cooperative_ease_off_mps
        closing = min(p.catch_up_speed_margin_mps, faster)
        if closing <= 0.05 * p.catch_up_speed_margin_mps:
            return f"cannot drive faster than {target.truck_id} here"
        if needed / closing > p.max_catch_up_s:
            return f"catching up takes {needed / closing:.0f} s > {p.max_catch_up_s:.0f} s"
        return ""

    def _combine(self, time_s: float, front: str, target: str, took_s: float) -> None:
        group = self.platoons.pop(self._of[front])
        pid = self._of[target]
        self.platoons[pid].extend(group)
        for truck in group:
            self._of[truck] = pid
        self._joins.pop(front, None)
        size = len(self.platoons[pid])
        if len(group) == 1:
            self._event(time_s, front, "join", f"behind {target} after {took_s:.0f} s: {size}")
        else:
            self._event(
                time_s,
                front,
                "merge",
                f"{len(group)} trucks behind {target} after {took_s:.0f} s: {size}",
            )

    def _abort(self, time_s: float, front: str, why: str) -> None:
        join = self._joins.pop(front, None)
        if join is not None:
            self._event(time_s, front, "join_aborted", why)
            self._opening[front] = join.target
            self._foreign_since.pop(front, None)

    def free_gap_at(self, speed_mps: float) -> float:
        """The smallest gap a truck keeps behind anything but its V2V predecessor [m]."""
        return self.free_gap_m + self.free_time_gap_s * max(speed_mps, 0.0)

    def _open(self, trucks: Mapping[str, FleetTruck]) -> None:
        """Opening ends once the gap is the free policy's, or the truck left is not ahead."""
        for truck, ahead in list(self._opening.items()):
            view = trucks.get(truck)
            done = (
                view is None
                or ahead not in trucks
                or view.leader_id != ahead
                or view.leader_gap_m >= self.free_gap_at(view.speed_mps)
            )
            if done or self.platoons[self._of[truck]][0] != truck or truck in self._joins:
                del self._opening[truck]

    def _event(self, time_s: float, truck: str, kind: str, detail: str) -> None:
        self.events.append((time_s, truck, kind, detail))


def _segments(members: list[str], breaks: Iterable[int]) -> list[list[str]]:
    """``members`` cut before each index of ``breaks``."""
    cuts = [0, *sorted(breaks), len(members)]
    return [members[a:b] for a, b in zip(cuts, cuts[1:], strict=False) if b > a]


def v2v_order(roles: Mapping[str, Role]) -> list[str]:
    """The trucks in an order where each comes after the truck whose plan it follows."""
    depth: dict[str, int] = {}

    def depth_of(truck: str) -> int:
        seen = []
        while truck not in depth:
            ahead = roles[truck].v2v_predecessor
            if ahead is None or ahead not in roles:
                depth[truck] = 0
                break
            seen.append(truck)
            truck = ahead
            if len(seen) > len(roles):
                raise ValueError("the V2V predecessors form a cycle")
        base = depth[truck]
        for k, t in enumerate(reversed(seen), start=1):
            depth[t] = base + k
        return depth[seen[0]] if seen else depth[truck]

    for truck in roles:
        depth_of(truck)
    return sorted(roles, key=lambda t: depth[t])


def catch_up_offset_m(
    offset_m: float, elapsed_s: float, margin_mps: float, tolerance_m: float = 0.0
) -> float:
    """The part of a joiner's gap its spacing policy does not count yet, after ``elapsed_s``
    more seconds of closing at ``margin_mps`` [m]: the joiner aims at a gap that shrinks no
    faster than the catch-up margin (its DMPC's spacing error is gap - d0 - h v - offset)."""
    if not math.isfinite(offset_m) or offset_m <= tolerance_m:
        return 0.0
    return max(0.0, offset_m - margin_mps * elapsed_s)
