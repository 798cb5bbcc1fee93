"""What the step loop needs from a simulated world: SUMO through libsumo, or an ideal road."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol


@dataclass(frozen=True)
class VehicleSnapshot:
    """One vehicle at the current simulation time."""

    pos_m: float
    """Front-bumper distance along the shared route [m]."""
    speed_mps: float
    accel_mps2: float
    """Acceleration as the world reports it [m/s^2]."""
    length_m: float
    edge_id: str = ""
    lane_index: int = 0
    x_m: float = math.nan
    y_m: float = math.nan
    leader_gap_m: float = math.nan
    """Bumper-to-bumper gap to the vehicle ahead in the lane, as the world's own query reports it
    (a cross-check of the odometer gap) [m]."""


class World(Protocol):
    """A road with one HDV (index 0 of every list) and the trucks behind it."""

    step_length_s: float
    """Simulation step [s]."""
    route_length_m: float
    """Length of the shared route [m]."""
    vehicle_ids: list[str]
    """HDV first, then truck 0 (leader), truck 1, ..."""

    def time_s(self) -> float: ...

    def snapshot(self) -> list[VehicleSnapshot]: ...

    def command(self, hdv_speed_mps: float, truck_speeds_mps: Sequence[float] | None) -> None:
        """Speeds to reach at the end of the next step; ``None`` lets the world drive the trucks."""
        ...

    def advance(self) -> None:
        """Run one simulation step."""
        ...

    @property
    def collisions(self) -> int: ...

    @property
    def teleports(self) -> int: ...

    def close(self) -> None: ...
