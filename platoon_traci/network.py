"""The platoon's route through a SUMO network: which lanes stay on it, where they end, its length,
and its road profile (elevation and speed limits), read once with sumolib before SUMO starts.

Positions along the route (the "route frame", ``pos_m`` in the records) are measured from the
start of the first route edge along the route's lanes: a vehicle on a route edge is at
``edge_start_m[edge] + lane position``, on a junction's internal lane at the position where that
internal lane starts. All lanes of an edge share its length in SUMO, so a lane change keeps the
route position; junction internal lanes of different lanes can differ by centimetres, which the
next edge resets.
"""

from __future__ import annotations

import math
import xml.sax
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib

from controllers.road import RoadProfile
from platoon_traci.cycle import InputError, input_file

NETWORK_READ_ERRORS = (OSError, EOFError, xml.sax.SAXException, ValueError)
"""What ``sumolib.net.readNet`` raises for a file that is no readable network (besides
``KeyError``): unreadable or cut-short gzip (``OSError``, ``EOFError``), not well-formed XML
(its SAX parser's ``SAXParseException``), a malformed number or shape (``ValueError``)."""
PLATOON_CLASSES = ("passenger", "truck")
"""vClasses that the platoon's lanes must allow: the HDV (a car) and the trucks."""


@dataclass(frozen=True)
class RouteLane:
    """One lane of a route edge or of a junction between two route edges."""

    lane_id: str
    edge_id: str
    index: int
    """SUMO lane index on its edge (0 = rightmost)."""
    start_m: float
    """Route position of the lane's start [m]."""
    length_m: float
    usable: bool
    """It admits the HDV and the trucks."""
    stays_until_m: float
    """Route position up to which a vehicle can stay in this lane and its continuations without
    changing lanes [m]: the route's end, or where the lane ends or turns off the route."""
    internal: bool = False


@dataclass(frozen=True)
class RoutePlan:
    """The route's lanes, its length and its road profile.

    Build it with :func:`plan_route`.
    """

    edges: tuple[str, ...]
    """Route edges, in order."""
    edge_start_m: dict[str, float]
    """Route position of the start of each route edge and of each internal edge between them."""
    lanes: dict[str, RouteLane]
    """Every lane of the route edges and of the internal edges between them, by lane id."""
    edge_lanes: dict[str, tuple[RouteLane, ...]]
    """Lanes of each route edge, by index."""
    length_m: float
    """Length of the route along its reference lanes [m]."""
    road: RoadProfile
    """Elevation and speed limits along the reference lanes."""

    def position_m(self, edge_id: str, lane_position_m: float) -> float:
        """Route position of a vehicle on ``edge_id`` at ``lane_position_m`` [m] (NaN when the
        edge is not on the route)."""
        start = self.edge_start_m.get(edge_id)
        return math.nan if start is None else start + lane_position_m

    def target_index(self, edge_id: str, lane_position_m: float, lookahead_m: float) -> int | None:
        """The lane a platoon on ``edge_id`` should drive in: the rightmost usable lane that
        stays on the route for ``lookahead_m`` ahead (or to the route's end); None on internal
        edges and edges off the route (no lane changes there)."""
        lanes = self.edge_lanes.get(edge_id)
        if not lanes:
            return None
        here = self.edge_start_m[edge_id] + lane_position_m
        needed = min(here + lookahead_m, self.length_m - 1e-6)
        usable = [lane for lane in lanes if lane.usable]
        if not usable:
            return None
        for lane in usable:
            if lane.stays_until_m >= needed:
                return lane.index
        return max(usable, key=lambda lane: (lane.stays_until_m, -lane.index)).index

    def lane_end_m(self, lane_id: str, route_position_m: float) -> float:
        """Distance from ``route_position_m`` to where a vehicle in ``lane_id`` must have left
        it [m]; inf when the lane continues to the route's end (or is not a route lane)."""
        lane = self.lanes.get(lane_id)
        if lane is None or lane.stays_until_m >= self.length_m - 1e-6:
            return math.inf
        return lane.stays_until_m - route_position_m


def read_network(path: str | Path) -> sumolib.net.Net:
    """The network at ``path`` with its internal lanes; ``InputError`` when it cannot be read."""
    net_path = input_file(path, "network file")
    try:
        return sumolib.net.readNet(str(net_path), withInternal=True)
    except KeyError as exc:  # sumolib's reader looks attributes and ids up by key
        detail = (
            f"an element lacks the attribute, or names no element, {exc} (is it a SUMO network?)"
        )
        raise InputError(f"network {net_path} cannot be read: {detail}") from None
    except NETWORK_READ_ERRORS as exc:
        detail = " ".join(str(exc).split()) or type(exc).__name__
        raise InputError(f"network {net_path} cannot be read: {detail}") from None


def truck_edges(net: sumolib.net.Net) -> list[tuple]:
    """Normal edges with a lane for the platoon, west to east: (id, name, lanes, length [m],
    speed limit [m/s], from (x, y), to (x, y)), coordinates rounded to the metre."""
    rows = []
    for edge in net.getEdges():
        if edge.isSpecial() or not any(_usable(lane) for lane in edge.getLanes()):
            continue
        start, end = edge.getFromNode().getCoord(), edge.getToNode().getCoord()
        rows.append(
            (
                edge.getID(),
                edge.getName() or "-",
                edge.getLaneNumber(),
                round(edge.getLength(), 1),
                round(edge.getSpeed(), 2),
                f"{start[0]:.0f},{start[1]:.0f}",
                f"{end[0]:.0f},{end[1]:.0f}",
            )
        )
    return sorted(rows, key=lambda row: tuple(float(v) for v in row[5].split(",")))


def _usable(lane: sumolib.net.lane.Lane) -> bool:
    return all(lane.allows(vclass) for vclass in PLATOON_CLASSES)


def _edge(net: sumolib.net.Net, edge_id: str, net_path: str) -> sumolib.net.edge.Edge:
    if not net.hasEdge(edge_id):
        raise InputError(f"route edge {edge_id!r} is not in network {net_path}")
    edge = net.getEdge(edge_id)
    if edge.isSpecial():
        raise InputError(f"route edge {edge_id!r} is an internal (junction) edge")
    return edge


def find_route(
    net: sumolib.net.Net, from_edge: str, to_edge: str, net_path: str
) -> tuple[str, ...]:
    """Shortest route for trucks from ``from_edge`` to ``to_edge`` (both included)."""
    start, end = _edge(net, from_edge, net_path), _edge(net, to_edge, net_path)
    path, _ = net.getShortestPath(start, end, vClass="truck")
    if not path:
        raise InputError(f"no route for trucks from edge {from_edge!r} to edge {to_edge!r}")
    return tuple(edge.getID() for edge in path)


def _connections(edge, next_edge) -> list:
    """Connections from ``edge`` to ``next_edge`` between lanes the platoon may use."""
    return [
        c
        for c in edge.getOutgoing().get(next_edge, [])
        if _usable(c.getFromLane()) and _usable(c.getToLane())
    ]


def _via_chain(net: sumolib.net.Net, connection) -> list:
    """The internal lanes a connection drives through, in order (empty without junction lanes).

    A junction with internal junctions splits a connection's internal lane in two; the first
    part's own connection names the second as its ``via``.
    """
    chain: list[sumolib.net.lane.Lane] = []
    via = connection.getViaLaneID()
    while via and len(chain) < 10:
        lane = net.getLane(via)
        chain.append(lane)
        onward = lane.getOutgoing()
        via = onward[0].getViaLaneID() if onward else ""
    return chain


def plan_route(net: sumolib.net.Net, edge_ids: Sequence[str], net_path: str) -> RoutePlan:
    """Check that the route is drivable by the platoon and plan its lanes.

    Raises ``InputError`` for an unknown or internal edge, an edge without a lane for the HDV
    and the trucks, or two consecutive edges without a connection between such lanes.
    """
    if not edge_ids:
        raise InputError("the route needs at least one edge")
    edges = [_edge(net, e, net_path) for e in edge_ids]
    for edge in edges:
        if not any(_usable(lane) for lane in edge.getLanes()):
            raise InputError(
                f"edge {edge.getID()!r} has no lane that allows both passenger cars and trucks"
            )
    links = []
    for edge, nxt in zip(edges[:-1], edges[1:], strict=True):
        connections = _connections(edge, nxt)
        if not connections:
            raise InputError(
                f"route is disconnected for trucks: no connection from {edge.getID()!r} "
                f"to {nxt.getID()!r}"
            )
        links.append(connections)

    # Backward pass: how far each lane carries a vehicle without a lane change, in metres from
    # the lane's start (edge-relative; converted to route positions once offsets are known).
    reach: dict[str, float] = {}
    last = edges[-1]
    for lane in last.getLanes():
        reach[lane.getID()] = lane.getLength() if _usable(lane) else 0.0
    for k in range(len(edges) - 2, -1, -1):
        for lane in edges[k].getLanes():
            best = lane.getLength() if _usable(lane) else 0.0
            for c in links[k]:
                if c.getFromLane() is lane:
                    via = sum(v.getLength() for v in _via_chain(net, c))
                    best = max(best, lane.getLength() + via + reach[c.getToLane().getID()])
            reach[lane.getID()] = best

    # Forward pass: route offsets along reference lanes (the rightmost lane that reaches
    # furthest at each edge's start), the lanes, and the road profile.
    edge_start: dict[str, float] = {}
    lanes: dict[str, RouteLane] = {}
    edge_lanes: dict[str, tuple[RouteLane, ...]] = {}
    knots_s: list[float] = []
    knots_z: list[float] = []
    grades: list[float] = []
    limit_starts: list[float] = []
    limits: list[float] = []
    offset = 0.0
    for k, edge in enumerate(edges):
        edge_start[edge.getID()] = offset
        route_lanes = []
        for lane in edge.getLanes():
            info = RouteLane(
                lane.getID(),
                edge.getID(),
                lane.getIndex(),
                offset,
                lane.getLength(),
                _usable(lane),
                offset + reach[lane.getID()],
            )
            lanes[lane.getID()] = info
            route_lanes.append(info)
        edge_lanes[edge.getID()] = tuple(route_lanes)
        reference = max(
            (lane for lane in edge.getLanes() if _usable(lane)),
            key=lambda lane: (round(reach[lane.getID()], 3), -lane.getIndex()),
        )
        _add_lane_geometry(reference, offset, knots_s, knots_z, grades)
        _add_limit(reference.getSpeed(), offset, limit_starts, limits)
        offset += reference.getLength()
        if k + 1 < len(edges):
            connections = links[k]
            own = [c for c in connections if c.getFromLane() is reference]
            chosen = (own or sorted(connections, key=lambda c: c.getFromLane().getIndex()))[0]
            junction_start = offset
            for c in connections:
                position = junction_start
                for via in _via_chain(net, c):
                    edge_start.setdefault(via.getEdge().getID(), position)
                    lanes[via.getID()] = RouteLane(
                        via.getID(),
                        via.getEdge().getID(),
                        via.getIndex(),
                        position,
                        via.getLength(),
                        True,
                        lanes[c.getFromLane().getID()].stays_until_m,
                        internal=True,
                    )
                    position += via.getLength()
            for via in _via_chain(net, chosen):
                _add_lane_geometry(via, offset, knots_s, knots_z, grades)
                offset += via.getLength()
    road = _road_profile(knots_s, knots_z, grades, limit_starts, limits, offset)
    # Internal lanes stay as long as the lane they lead to.
    for lane_id, info in list(lanes.items()):
        if info.internal:
            lanes[lane_id] = RouteLane(
                info.lane_id,
                info.edge_id,
                info.index,
                info.start_m,
                info.length_m,
                info.usable,
                _internal_reach(net, lane_id, lanes, info.stays_until_m),
                internal=True,
            )
    return RoutePlan(tuple(edge_ids), edge_start, lanes, edge_lanes, offset, road)


def _internal_reach(net, lane_id: str, lanes: dict[str, RouteLane], default: float) -> float:
    """An internal lane carries a vehicle as far as the normal lane it leads into."""
    lane = net.getLane(lane_id)
    for c in lane.getOutgoing():
        target = c.getToLane()
        if target is not None and not target.getEdge().isSpecial():
            info = lanes.get(target.getID())
            if info is not None:
                return info.stays_until_m
    return default


def _add_lane_geometry(
    lane, offset_m: float, knots_s: list[float], knots_z: list[float], grades: list[float]
) -> None:
    """Elevation knots of a lane's shape at route positions (SUMO scales the 3D shape to the
    lane's length), and each segment's rise over its horizontal run."""
    shape = np.asarray(lane.getShape3D(), dtype=float)
    if shape.shape[0] < 2:
        return
    deltas = np.diff(shape, axis=0)
    steps = np.linalg.norm(deltas, axis=1)
    runs = np.linalg.norm(deltas[:, :2], axis=1)
    total = float(steps.sum())
    scale = lane.getLength() / total if total > 0 else 0.0
    positions = offset_m + scale * np.concatenate([[0.0], np.cumsum(steps)])
    for k, (s, z) in enumerate(zip(positions, shape[:, 2], strict=True)):
        if knots_s and s <= knots_s[-1] + 1e-9:
            if abs(z - knots_z[-1]) < 1e-9:
                continue
            s = knots_s[-1] + 1e-6  # a step in z at a junction: keep it, a hair later
        if knots_s:
            rise = z - knots_z[-1]
            run = float(runs[k - 1]) if k > 0 and runs[k - 1] > 0 else s - knots_s[-1]
            grades.append(rise / run if rise else 0.0)
        knots_s.append(float(s))
        knots_z.append(float(z))


def _add_limit(speed_mps: float, offset_m: float, starts: list[float], limits: list[float]) -> None:
    if limits and abs(limits[-1] - speed_mps) < 1e-9:
        return
    if starts and offset_m <= starts[-1] + 1e-9:
        limits[-1] = speed_mps
        return
    starts.append(0.0 if not starts else offset_m)
    limits.append(speed_mps)


def _road_profile(
    knots_s: list[float],
    knots_z: list[float],
    grades: list[float],
    starts: list[float],
    limits: list[float],
    length_m: float,
) -> RoadProfile:
    if len(knots_s) < 2:
        knots_s, knots_z, grades = [0.0, max(length_m, 1.0)], [0.0, 0.0], [0.0]
    return RoadProfile(
        np.asarray(knots_s),
        np.asarray(knots_z),
        np.asarray(starts),
        np.asarray(limits),
        segment_grade=np.asarray(grades),
    )
