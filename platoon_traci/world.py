"""What the step loop needs from a simulated world: SUMO through libsumo, or an ideal road."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from controllers.road import RoadProfile
from controllers.signal_approach import SignalTiming

HDV_DECEL_MPS2 = 5.0
"""Deceleration of the HDV [m/s^2]: its SUMO decel, and what the trucks assume it may brake
with."""


@dataclass(frozen=True)
class VehicleSnapshot:
    """One platoon vehicle (the HDV or a truck) at the current simulation time."""

    pos_m: float
    """Front-bumper position along the shared route [m] (the route frame of
    ``platoon_traci.network``)."""
    speed_mps: float
    accel_mps2: float
    """Acceleration as the world reports it [m/s^2]."""
    length_m: float
    edge_id: str = ""
    lane_index: int = 0
    x_m: float = math.nan
    y_m: float = math.nan
    leader_id: str = ""
    """The vehicle actually ahead in the lane (platoon member or not), "" if none in range."""
    leader_gap_m: float = math.nan
    """Bumper-to-bumper gap to ``leader_id`` as the world measures it [m]."""
    leader_speed_mps: float = math.nan
    """Speed of ``leader_id`` [m/s]."""
    leader_decel_mps2: float = math.nan
    """Deceleration ``leader_id`` may brake with (its vehicle type's decel) [m/s^2]."""
    leader_length_m: float = math.nan
    """Length of ``leader_id`` [m] (NaN where the world does not know it)."""
    lane_end_m: float = math.inf
    """Distance from the front bumper to where the vehicle must have left its lane [m]: the
    lane ends or turns off the route there; inf when it continues to the route's end."""
    target_lane_index: int | None = None
    """The lane index the platoon should drive in here (the rightmost lane that stays on the
    route), None where no lane change is possible (junctions)."""
    signal_id: str = ""
    """The next traffic light on the vehicle's way and its link, ``"<tls id>:<link index>"``;
    "" when none is ahead (or signals are not read)."""
    signal_m: float = math.inf
    """Distance from the front bumper to that light's stop line [m]."""
    signal_state: str = ""
    """That link's state, SUMO's letter (``r`` red, ``y`` yellow, ``G``/``g`` green, ...)."""


@dataclass(frozen=True)
class Neighbor:
    """The closest vehicle ahead of or behind a truck in an adjacent lane."""

    vehicle_id: str
    gap_m: float
    """Bumper-to-bumper gap, negative when the two overlap [m]."""
    speed_mps: float
    decel_mps2: float
    """Deceleration the vehicle may brake with [m/s^2]."""
    secure_gap_m: float = 0.0
    """For a vehicle behind: the gap its own car-following model needs behind the truck [m]."""


@dataclass(frozen=True)
class SideView:
    """What a truck sees in the lane it wants to change into."""

    exists: bool
    """The lane exists and admits the platoon."""
    leader: Neighbor | None = None
    follower: Neighbor | None = None


class SpatSource(Protocol):
    """Where the trucks' SPaT comes from (``platoon_traci.spat.SpatReader``)."""

    def timing(self, signal_id: str) -> SignalTiming | None:
        """The green windows of link ``signal_id`` ("<tls>:<link index>") from now."""
        ...

    def queued(self, signal_id: str) -> int:
        """Vehicles halted before link ``signal_id``'s stop line."""
        ...


class World(Protocol):
    """A road with one HDV (index 0 of every list) and the trucks behind it."""

    step_length_s: float
    """Simulation step [s]."""
    route_length_m: float
    """Length of the shared route [m]."""
    road: RoadProfile
    """Elevation and speed limits along the route."""
    vehicle_ids: list[str]
    """HDV first, then truck 0 (leader), truck 1, ..."""

    def time_s(self) -> float: ...

    def snapshot(self) -> list[VehicleSnapshot]: ...

    def side_view(self, index: int, direction: int) -> SideView:
        """What platoon vehicle ``index`` sees in the adjacent lane (+1 left, -1 right)."""
        ...

    def change_lane(self, index: int, direction: int, sumo_checks_gaps: bool) -> None:
        """Move platoon vehicle ``index`` one lane (+1 left, -1 right): in the next step, or,
        with ``sumo_checks_gaps``, once the world's own gap checks allow (request it again
        every step until it happens)."""
        ...

    def command(self, hdv_speed_mps: float, truck_speeds_mps: Sequence[float] | None) -> None:
        """Speeds to reach at the end of the next step; ``None`` lets the world drive the trucks."""
        ...

    def advance(self) -> None:
        """Run one simulation step."""
        ...

    def spat(self, horizon_s: float) -> SpatSource | None:
        """The SPaT of the world's lights, read ``horizon_s`` ahead (None: it has none)."""
        ...

    def take_incidents(self) -> list[tuple[str, str, str]]:
        """Collisions and teleports of platoon vehicles since the last call:
        (vehicle_id, kind, detail)."""
        ...

    @property
    def collisions(self) -> int: ...

    @property
    def teleports(self) -> int: ...

    def close(self) -> None: ...
