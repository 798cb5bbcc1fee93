"""The truck plant of eq. 4 at the simulation step: the input is held, the lag is integrated."""

from __future__ import annotations

import math
from typing import NamedTuple

from controllers.dynamics import discretize_zoh, vehicle_model
from controllers.params import VehicleParams


class PlantState(NamedTuple):
    """Longitudinal state of one truck (a named tuple: one is made for every truck at every
    SUMO step, in half the time of a frozen dataclass)."""

    speed_mps: float
    accel_mps2: float
    distance_m: float = 0.0
    """Distance travelled during the last step [m]."""


class TruckPlant:
    """Exact ZOH integration of s' = v, v' = a, a' = (u - a)/tau over one simulation step.

    The feedback-linearised plant of eq. 4: a low-level controller makes the truck track the
    lagged acceleration a whatever the grade and the resistance, up to what the engine can give
    (``max_accel_mps2``, from the engine's power at the truck's speed and grade, see
    :func:`controllers.fuel.accel_at_power_mps2`). While the engine's limit binds, the truck
    accelerates at that limit over the step and the lag state is held there (anti-windup).
    A truck cannot reverse: when the speed would drop below zero it stops and holds (a = 0).
    """

    def __init__(self, vehicle: VehicleParams, step_length_s: float) -> None:
        self.step_length_s = step_length_s
        self.model = discretize_zoh(vehicle_model(vehicle.tau_s), step_length_s)
        A, B = self.model.A, self.model.B[:, 0]
        # Python floats: this runs for every truck at every SUMO step.
        self._distance = (float(A[0, 1]), float(A[0, 2]), float(B[0]))
        self._speed = (float(A[1, 1]), float(A[1, 2]), float(B[1]))
        self._accel = (float(A[2, 2]), float(B[2]))

    def step(
        self,
        speed_mps: float,
        accel_mps2: float,
        u_mps2: float,
        max_accel_mps2: float = math.inf,
    ) -> PlantState:
        dv, da, du = self._distance
        sv, sa, su = self._speed
        aa, au = self._accel
        dt = self.step_length_s
        speed = sv * speed_mps + sa * accel_mps2 + su * u_mps2
        accel = aa * accel_mps2 + au * u_mps2
        if speed < 0.0:
            return PlantState(0.0, 0.0, max(0.0, 0.5 * speed_mps * dt))
        if (speed - speed_mps) / dt > max_accel_mps2 or accel > max_accel_mps2:
            # The engine's power binds: this step's acceleration is the engine's.
            mean = min((speed - speed_mps) / dt, max_accel_mps2)
            speed = max(0.0, speed_mps + mean * dt)
            return PlantState(speed, min(accel, max_accel_mps2), 0.5 * (speed_mps + speed) * dt)
        return PlantState(speed, accel, dv * speed_mps + da * accel_mps2 + du * u_mps2)
