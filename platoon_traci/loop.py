"""The step loop: world -> measurements -> controllers (every control period) -> plant -> world.

Two clocks: the world (SUMO) steps every ``step_length_s``; the controllers are stepped every
``sample_time_s`` and their inputs held in between, while the truck plant with its actuator lag
(eq. 4) is integrated at the world step. Every step is recorded for every vehicle.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from controllers.fuel import drag_coefficient, fuel_rate
from controllers.interface import STATUS_FALLBACK
from controllers.plant import TruckPlant
from controllers.platoon import PlatoonController, PlatoonParams, TruckMeasurement
from platoon_traci.cycle import DriveCycle
from platoon_traci.records import Recorder
from platoon_traci.world import World

GAP_CROSS_CHECK_TOL_M = 0.05
"""Odometer gap and the world's own leader gap may differ by this much [m]: they agree to
1e-12 m in SUMO, but insertion positions are passed to SUMO with millimetre precision."""


@dataclass
class LoopResult:
    recorder: Recorder
    steps: int
    truncated: bool
    solver_failures: int
    constraint_violation_max_m: float
    gap_mismatches: int
    wall_time_s: float


def steps_per_control(sample_time_s: float, step_length_s: float) -> int:
    ratio = sample_time_s / step_length_s
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ValueError(
            f"the control period ({sample_time_s:g} s) must be a whole multiple "
            f"of the step length ({step_length_s:g} s)"
        )
    return int(round(ratio))


def run_loop(
    world: World,
    platoon: PlatoonController | None,
    cycle: DriveCycle,
    n_steps: int,
    params: PlatoonParams,
    route_end_margin_m: float = 50.0,
    on_step: Callable[[int], None] | None = None,
) -> LoopResult:
    """Drive ``world`` for ``n_steps``; ``platoon=None`` leaves the trucks to the world."""
    started = time.perf_counter()
    dt = world.step_length_s
    n_trucks = len(world.vehicle_ids) - 1
    desired_gap = params.dmpc.desired_gap_m
    horizon = params.dmpc.horizon_steps
    sample_time = platoon.sample_time_s if platoon else params.dmpc.sample_time_s
    period = steps_per_control(sample_time, dt)
    plant = TruckPlant(params.vehicle, dt)
    recorder = Recorder(world.vehicle_ids, n_steps)

    held_u = [0.0] * n_trucks
    plant_accel = [0.0] * n_trucks
    failures, violation_max, mismatches = 0, 0.0, 0
    truncated = False
    step = 0
    for step in range(n_steps):
        t = world.time_s()
        snaps = world.snapshot()
        hdv = snaps[0]
        if hdv.pos_m > world.route_length_m - route_end_margin_m:
            truncated = True
            break
        gaps = [math.nan] + [
            snaps[i - 1].pos_m - snaps[i - 1].length_m - snaps[i].pos_m
            for i in range(1, n_trucks + 1)
        ]
        # A missing leader (NaN) counts too: something else is ahead of the truck.
        mismatches += sum(
            1
            for i in range(1, n_trucks + 1)
            if not abs(gaps[i] - snaps[i].leader_gap_m) <= GAP_CROSS_CHECK_TOL_M
        )
        # A copy: the plant below advances plant_accel to the end of the step.
        accel = [s.accel_mps2 for s in snaps[1:]] if platoon is None else list(plant_accel)

        solve_ms = [math.nan] * n_trucks
        status = [""] * n_trucks
        if platoon is not None and step % period == 0:
            measurements = [
                TruckMeasurement(gaps[i + 1], snaps[i + 1].speed_mps, accel[i], snaps[i].speed_mps)
                for i in range(n_trucks)
            ]
            commands = platoon.step(measurements, cycle.preview(t, horizon, sample_time))
            for i, command in enumerate(commands):
                held_u[i] = command.u_mps2
                solve_ms[i] = 1e3 * command.solve_time_s
                status[i] = command.status
                failures += command.status == STATUS_FALLBACK
                if math.isfinite(command.constraint_violation_m):
                    violation_max = max(violation_max, command.constraint_violation_m)

        next_speeds: list[float] | None = None
        if platoon is not None:
            next_speeds = []
            for i in range(n_trucks):
                state = plant.step(snaps[i + 1].speed_mps, plant_accel[i], held_u[i])
                plant_accel[i] = state.accel_mps2
                next_speeds.append(state.speed_mps)

        recorder.record(
            t,
            snaps,
            gaps,
            accel=[hdv.accel_mps2, *accel],
            u=[math.nan, *(held_u if platoon is not None else [math.nan] * n_trucks)],
            spacing_error=[math.nan, math.nan, *[g - desired_gap for g in gaps[2:]]],
            solve_ms=[math.nan, *solve_ms],
            status=["", *status],
            cycle_speed=float(cycle.speed_at(t)),
        )
        world.command(float(cycle.speed_at(t + dt)), next_speeds)
        world.advance()
        if on_step is not None:
            on_step(step)
    else:
        step = n_steps
    apply_fuel_model(recorder, params, dt)
    return LoopResult(
        recorder,
        step,
        truncated,
        failures,
        violation_max,
        mismatches,
        time.perf_counter() - started,
    )


def apply_fuel_model(recorder: Recorder, params: PlatoonParams, step_length_s: float) -> None:
    """Drag coefficient (eq. 13), fuel rate (eq. 10-11) and cumulative fuel of every truck.

    Fuel does not feed back into control, so it is evaluated once over the whole record, with
    the same functions the Eco-NMPC cost uses. ``fuel_l`` is the fuel burnt by the end of each
    step (left Riemann sum of the rate).
    """
    speed, accel, gap = (recorder.column(c) for c in ("speed_mps", "accel_mps2", "gap_m"))
    drag = recorder.column("drag_coeff")
    rate = recorder.column("fuel_rate_lps")
    fuel = recorder.column("fuel_l")
    for j in range(1, speed.shape[1]):
        drag[:, j] = drag_coefficient(j - 1, gap[:, j], params.fuel)
        rate[:, j] = fuel_rate(speed[:, j], accel[:, j], drag[:, j], 0.0, params.fuel)
        fuel[:, j] = np.cumsum(rate[:, j]) * step_length_s


def hdv_tracking_rms_mps(recorder: Recorder) -> float:
    """RMS of the HDV speed minus the cycle speed over the recorded steps [m/s]."""
    error = recorder.column("speed_mps")[:, 0] - recorder.cycle_speed
    return float(np.sqrt(np.mean(error**2))) if error.size else math.nan
