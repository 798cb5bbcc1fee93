"""A controlled truck acting at one simulation step, for the one platoon and for fleets alike:
its plant (eq. 4) with the engine's power limit, its speed governor, and the safety layer.

The step loops decide what each truck follows and what it commands; this module turns a held
input into the speed the truck reaches at the end of the step. The safety layer caps that speed
so that the truck can stop behind what is actually ahead of it (its V2V predecessor by that
truck's decided next speed, anything else as the safe-gap model assumes it may brake), before
its lane's end and before the stop line of a red light it stops at (``controllers.safety``).
It is a last resort: every step it lowers a speed is counted, and the loops turn the start of
each episode into a ``safety_override`` event.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from controllers.fuel import accel_at_power_mps2, drag_coefficient
from controllers.plant import TruckPlant
from controllers.platoon import PlatoonParams, plant_fuel, plant_vehicle
from controllers.safety import STOP_POINT, SafeGapModel
from platoon_traci.following import SignalView

OVERRIDE_TOL_MPS = 1e-6
"""A speed lowered by less than this is not an override [m/s] (SUMO's and the safety layer's)."""
RED_LIGHT = "red light"
"""The cause of an override toward a red light's stop line (``Override.ahead_id``)."""


@dataclass(frozen=True)
class Ahead:
    """What is directly ahead of a truck in its lane, as the safety layer bounds it."""

    vehicle_id: str
    gap_m: float
    """Bumper-to-bumper gap [m]."""
    speed_mps: float
    decel_mps2: float
    """How hard it may brake (its vehicle type's decel) [m/s^2]."""
    kind: str
    """``controllers.safety.PLATOON_TRUCK`` (its V2V predecessor) or ``VEHICLE``."""
    next_speed_mps: float | None = None
    """Its speed at the end of this step where it is known (a truck decided before this one,
    an HDV on its cycle) [m/s]; None: it may brake as the safe-gap model assumes."""


@dataclass(frozen=True)
class Actuated:
    """A truck's speed at the end of the step and what the safety layer did to it."""

    speed_mps: float
    accel_mps2: float
    """The plant's acceleration state after the step [m/s^2]."""
    overridden: bool = False
    """The safety layer lowered the speed."""
    brake_limited: bool = False
    """... by more than the brakes give in a step: the truck brakes fully
    (``SafetyParams.brake_limited``)."""
    cause: tuple[str, float] | None = None
    """What bound the speed: the vehicle ahead and its gap [m], ``RED_LIGHT`` and the distance
    to the stop line, or "" and the distance to the lane's end."""

    def cause_text(self) -> str:
        """The ``safety_override`` event's detail."""
        if self.cause is None:
            return ""
        ahead, distance_m = self.cause
        if ahead == RED_LIGHT:
            return f"red light in {distance_m:.1f} m"
        if ahead:
            return f"{ahead} ahead at {distance_m:.1f} m"
        return f"lane end in {distance_m:.1f} m"


class Actuation:
    """The plant, governor and safety layer of every controlled truck of a run, built once: the
    truck as it is (``params.plant``), not as its controllers believe (``params.vehicle``)."""

    def __init__(
        self, params: PlatoonParams, step_length_s: float, *, safety_layer: bool = True
    ) -> None:
        self.step_length_s = step_length_s
        self.vehicle = plant_vehicle(params)
        self.fuel = plant_fuel(params)
        self.plant = TruckPlant(self.vehicle, step_length_s)
        self.power_limited = math.isfinite(self.vehicle.max_power_kw)
        safety = params.safety
        self.safe_gaps = SafeGapModel(safety, params.vehicle, step_length_s, params.v2v.delay_s)
        self.safety_layer = safety_layer
        """False only for the test-only ``unsafe_without_safety_layer`` of the loops."""
        self.brake_floor_mps = (
            params.vehicle.max_brake_decel_mps2 * step_length_s if safety.brake_limited else None
        )
        """The most speed an override may take in one step [m/s] (None: any)."""
        self._toward_stop = self.safe_gaps.toward(STOP_POINT)

    def engine_limit_mps2(
        self, speed_mps: float, draft_position: int, draft_gap_m: float, grade: float
    ) -> float:
        """The most acceleration the engine gives at this speed and grade [m/s^2], drafting at
        ``draft_position`` (0: none) ``draft_gap_m`` behind a truck (eq. 12-13)."""
        if not self.power_limited:
            return math.inf
        drag = drag_coefficient(draft_position, draft_gap_m, self.fuel)
        return accel_at_power_mps2(self.vehicle.max_power_kw, speed_mps, drag, grade, self.fuel)

    def safe_speed_mps(
        self,
        speed_mps: float,
        ahead: Ahead | None,
        lane_end_m: float = math.inf,
        signal_stop_m: float = math.inf,
    ) -> tuple[float, tuple[str, float] | None]:
        """The safety layer's bound on the truck's next speed and its cause (``Actuated``)."""
        dt = self.step_length_s
        bound, cause = math.inf, None
        if ahead is not None:
            known = ahead.next_speed_mps if self.safe_gaps.knows_next_speeds else None
            bound = self.safe_gaps.toward(ahead.kind, ahead.decel_mps2).speed_bound_mps(
                ahead.gap_m, speed_mps, ahead.speed_mps, dt, known
            )
            cause = (ahead.vehicle_id, ahead.gap_m)
        stop = min(lane_end_m, signal_stop_m)
        if math.isfinite(stop):
            at_stop = self._toward_stop.speed_bound_mps(stop, speed_mps, 0.0, dt)
            if at_stop < bound:
                bound = at_stop
                cause = ("", lane_end_m) if stop == lane_end_m else (RED_LIGHT, stop)
        return bound, cause

    def step(
        self,
        speed_mps: float,
        plant_accel_mps2: float,
        u_mps2: float,
        *,
        engine_limit_mps2: float = math.inf,
        speed_limit_mps: float = math.inf,
        ahead: Ahead | None = None,
        lane_end_m: float = math.inf,
        signal_stop_m: float = math.inf,
    ) -> Actuated:
        """The truck's next speed from its held input ``u_mps2``: the plant, then the governor
        (the road's limit, which SUMO would cap it at), then the safety layer."""
        dt = self.step_length_s
        state = self.plant.step(speed_mps, plant_accel_mps2, u_mps2, engine_limit_mps2)
        speed, accel = state.speed_mps, state.accel_mps2
        if speed > speed_limit_mps:
            speed = max(speed_limit_mps, min(speed_mps, speed))
            accel = (speed - speed_mps) / dt
        if not self.safety_layer:
            return Actuated(speed, accel)
        bound, cause = self.safe_speed_mps(speed_mps, ahead, lane_end_m, signal_stop_m)
        if not speed > bound + OVERRIDE_TOL_MPS:
            return Actuated(speed, accel, cause=cause)
        floor = self.brake_floor_mps
        brake_limited = False
        if floor is not None and bound < speed_mps - floor:
            # More than the brakes give: brake fully, and count the step.
            brake_limited = True
            bound = max(0.0, speed_mps - floor)
        return Actuated(bound, (bound - speed_mps) / dt, True, brake_limited, cause)


JUNCTION_APPROACH_M = 50.0
"""A truck this close to a green light's stop line is at the junction it controls [m]."""
GREEN_STATES = frozenset("Gg")
"""SUMO link states of a green light (with priority; without: yield to the foes)."""


def at_junction(snap: SignalView) -> bool:
    """The truck is inside a junction (on an internal edge) or at the stop line of a green
    light: where SUMO's right-of-way lowers a speed that our controllers do not plan (they plan
    red lights, not the yielding to crossing traffic)."""
    if snap.edge_id.startswith(":"):
        return True
    return snap.signal_m <= JUNCTION_APPROACH_M and snap.signal_state in GREEN_STATES


def lowered_by_sumo(commanded_mps: float | None, actual_mps: float) -> bool:
    """SUMO's own checks (junctions, red lights, vehicles) lowered a commanded speed."""
    return commanded_mps is not None and actual_mps < commanded_mps - OVERRIDE_TOL_MPS
