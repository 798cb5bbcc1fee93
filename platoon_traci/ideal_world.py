"""A single-lane road without SUMO: vehicles move exactly at the commanded speeds.

It is the controller-only closed loop (tests and benchmarks) and the reference that the SUMO
world is checked against. It cannot drive trucks by itself (no ``sumo`` strategy).
"""

from __future__ import annotations

from collections.abc import Sequence

from platoon_traci.world import VehicleSnapshot


class IdealRoad:
    """HDV and trucks on one straight lane; positions integrate speeds by the trapezoid rule,
    as SUMO's ballistic update does."""

    def __init__(
        self,
        initial_pos_m: Sequence[float],
        lengths_m: Sequence[float],
        step_length_s: float,
        route_length_m: float = float("inf"),
    ) -> None:
        if len(initial_pos_m) != len(lengths_m):
            raise ValueError("one length per vehicle")
        self.step_length_s = step_length_s
        self.route_length_m = route_length_m
        self.vehicle_ids = ["hdv"] + [f"truck{i}" for i in range(len(initial_pos_m) - 1)]
        self._pos = [float(p) for p in initial_pos_m]
        self._speed = [0.0] * len(initial_pos_m)
        self._accel = [0.0] * len(initial_pos_m)
        self._target: list[float] | None = None
        self._lengths = [float(x) for x in lengths_m]
        self._step = 0
        self._collisions = 0
        self._in_collision: set[int] = set()

    def time_s(self) -> float:
        return self._step * self.step_length_s

    def snapshot(self) -> list[VehicleSnapshot]:
        out = []
        for i, pos in enumerate(self._pos):
            gap = (self._pos[i - 1] - self._lengths[i - 1] - pos) if i > 0 else float("nan")
            out.append(
                VehicleSnapshot(
                    pos, self._speed[i], self._accel[i], self._lengths[i], "road", 0, pos, 0.0, gap
                )
            )
        return out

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
            (self._in_collision.add if overlapping else self._in_collision.discard)(i)
        self._target = None
        self._step += 1

    @property
    def collisions(self) -> int:
        return self._collisions

    @property
    def teleports(self) -> int:
        return 0

    def close(self) -> None:
        """Nothing to release."""
