"""A single-lane road without SUMO: vehicles move exactly at the commanded speeds.

It is the controller-only closed loop (tests and benchmarks) and the reference that the SUMO
world is checked against. It cannot drive trucks by itself (no ``sumo`` strategy), has no other
traffic and no lane changes.
"""

from __future__ import annotations

from collections.abc import Sequence

from controllers.road import RoadProfile
from platoon_traci.world import HDV_DECEL_MPS2, SideView, VehicleSnapshot


class IdealRoad:
    """HDV and trucks on one straight lane; positions integrate speeds by the trapezoid rule,
    as SUMO's ballistic update does."""

    def __init__(
        self,
        initial_pos_m: Sequence[float],
        lengths_m: Sequence[float],
        step_length_s: float,
        route_length_m: float = float("inf"),
        truck_decel_mps2: float = 5.0,
        road: RoadProfile | None = None,
    ) -> None:
        if len(initial_pos_m) != len(lengths_m):
            raise ValueError("one length per vehicle")
        self.step_length_s = step_length_s
        self.route_length_m = route_length_m
        self.road = road or RoadProfile.flat()
        self.vehicle_ids = ["hdv"] + [f"truck{i}" for i in range(len(initial_pos_m) - 1)]
        self._pos = [float(p) for p in initial_pos_m]
        self._speed = [0.0] * len(initial_pos_m)
        self._accel = [0.0] * len(initial_pos_m)
        self._target: list[float] | None = None
        self._lengths = [float(x) for x in lengths_m]
        self._decel = [HDV_DECEL_MPS2] + [truck_decel_mps2] * (len(initial_pos_m) - 1)
        self._step = 0
        self._collisions = 0
        self._in_collision: set[int] = set()
        self._incidents: list[tuple[str, str, str]] = []

    def time_s(self) -> float:
        return self._step * self.step_length_s

    def snapshot(self) -> list[VehicleSnapshot]:
        out = []
        for i, pos in enumerate(self._pos):
            ahead = i - 1
            out.append(
                VehicleSnapshot(
                    pos_m=pos,
                    speed_mps=self._speed[i],
                    accel_mps2=self._accel[i],
                    length_m=self._lengths[i],
                    edge_id="road",
                    lane_index=0,
                    x_m=pos,
                    y_m=0.0,
                    leader_id=self.vehicle_ids[ahead] if i > 0 else "",
                    leader_gap_m=(
                        self._pos[ahead] - self._lengths[ahead] - pos if i > 0 else float("nan")
                    ),
                    leader_speed_mps=self._speed[ahead] if i > 0 else float("nan"),
                    leader_decel_mps2=self._decel[ahead] if i > 0 else float("nan"),
                    target_lane_index=0,
                )
            )
        return out

    def side_view(self, index: int, direction: int) -> SideView:
        return SideView(False)

    def spat(self, horizon_s: float) -> None:
        return None  # no lights

    def change_lane(self, index: int, direction: int, sumo_checks_gaps: bool) -> None:
        raise ValueError("the ideal road has a single lane")

    def command(self, hdv_speed_mps: float, truck_speeds_mps: Sequence[float] | None) -> None:
        if truck_speeds_mps is None:
            raise ValueError("IdealRoad cannot drive the trucks itself (no 'sumo' strategy)")
        self._target = [hdv_speed_mps, *truck_speeds_mps]

    def advance(self) -> None:
        if self._target is None:
            raise RuntimeError("call command() before advance()")
        dt = self.step_length_s
        for i, target in enumerate(self._target):
            target = max(0.0, float(target))
            self._pos[i] += 0.5 * (self._speed[i] + target) * dt
            self._accel[i] = (target - self._speed[i]) / dt
            self._speed[i] = target
        for i in range(1, len(self._pos)):
            overlapping = self._pos[i - 1] - self._lengths[i - 1] - self._pos[i] < 0
            if overlapping and i not in self._in_collision:
                self._collisions += 1  # count a collision once, not every step it lasts
                self._incidents.append(
                    (self.vehicle_ids[i], "collision", f"hit {self.vehicle_ids[i - 1]}")
                )
            (self._in_collision.add if overlapping else self._in_collision.discard)(i)
        self._target = None
        self._step += 1

    def take_incidents(self) -> list[tuple[str, str, str]]:
        incidents, self._incidents = self._incidents, []
        return incidents

    @property
    def collisions(self) -> int:
        return self._collisions

    @property
    def teleports(self) -> int:
        return 0

    def close(self) -> None:
        """Nothing to release."""
