"""One run: validate the inputs, build the world and the controllers, loop, write the outputs."""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from tqdm import tqdm

from controllers.platoon import PlatoonParams, build_platoon
from outputs.names import SUMMARY, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_json_atomic
from platoon_traci.cycle import DriveCycle, InputError
from platoon_traci.ideal_world import IdealRoad
from platoon_traci.loop import hdv_tracking_rms_mps, run_loop, steps_per_control
from platoon_traci.records import summarize
from platoon_traci.scenario import SUMO_STRATEGY, ScenarioParams
from platoon_traci.world import World

WORLDS = ("sumo", "ideal")


@dataclass(frozen=True)
class RunOutcome:
    summary: dict[str, Any]
    out_dir: Path


def prepare_out_dir(out_dir: Path) -> None:
    """Create ``out_dir`` and prove it writable; remove this tool's stale outputs there."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise InputError(
            f"cannot write to output folder {out_dir}: {exc.strerror or exc}"
        ) from None
    for name in (TRAJECTORIES, SUMMARY):
        (out_dir / name).unlink(missing_ok=True)


def with_idm_cruise_speed(params: PlatoonParams, cycle: DriveCycle) -> PlatoonParams:
    """v_s of the IDM is the maximum HDV speed over the trip (Section IV.A)."""
    return replace(params, idm=replace(params.idm, desired_speed_mps=cycle.max_speed_mps))


def make_world(world_kind: str, scenario: ScenarioParams, params: PlatoonParams) -> World:
    lengths = [scenario.hdv_length_m] + [params.vehicle.length_m] * scenario.n_trucks
    positions = scenario.initial_positions_m(params.vehicle.length_m, params.dmpc.desired_gap_m)
    if world_kind == "ideal":
        if scenario.strategy == SUMO_STRATEGY:
            raise InputError("the 'sumo' strategy needs the SUMO world (--world sumo)")
        return IdealRoad(positions, lengths, scenario.step_length_s)
    from platoon_traci.sumo_world import SumoWorld  # libsumo is loaded only when needed

    return SumoWorld(scenario, positions, lengths)


def run_scenario(
    scenario: ScenarioParams,
    params: PlatoonParams,
    out_dir: Path,
    world_kind: str = "sumo",
    quiet: bool = False,
) -> RunOutcome:
    """Run one trip and write ``trajectories.csv`` and ``summary.json`` into ``out_dir``."""
    if world_kind not in WORLDS:
        raise InputError(f"unknown world {world_kind!r}; choose one of {', '.join(WORLDS)}")
    cycle = DriveCycle.from_csv(scenario.cycle_path)
    params = with_idm_cruise_speed(params, cycle)
    try:
        steps_per_control(params.dmpc.sample_time_s, scenario.step_length_s)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    platoon = (
        None
        if scenario.strategy == SUMO_STRATEGY
        else build_platoon(scenario.strategy, scenario.n_trucks, params)
    )
    n_steps = scenario.steps_for(cycle.duration_s)

    started = time.perf_counter()
    world = make_world(world_kind, scenario, params)
    try:
        prepare_out_dir(out_dir)
    except BaseException:
        world.close()
        raise
    bar = tqdm(
        total=n_steps,
        unit="step",
        desc=f"{scenario.strategy}",
        leave=False,
        disable=True if quiet else None,
        mininterval=0.5,
    )
    try:
        result = run_loop(
            world,
            platoon,
            cycle,
            n_steps,
            params,
            scenario.route_end_margin_m,
            on_step=lambda _: bar.update(),
        )
        collisions, teleports = world.collisions, world.teleports
    finally:
        bar.close()
        world.close()
    frame = result.recorder.to_frame()
    duration = result.steps * scenario.step_length_s
    summary = {
        "config": {"scenario": scenario, "controllers": params, "world": world_kind},
        "duration_s": duration,
        "truncated": result.truncated,
        **summarize(frame),
        "collisions": collisions,
        "teleports": teleports,
        "solver_failures": result.solver_failures,
        "constraint_violation_max_m": result.constraint_violation_max_m,
        "gap_cross_check_mismatches": result.gap_mismatches,
        "hdv_tracking_rms_mps": hdv_tracking_rms_mps(result.recorder),
        "wall_time_s": time.perf_counter() - started,
        "loop_wall_time_s": result.wall_time_s,
    }
    write_csv_atomic(frame, out_dir / TRAJECTORIES)
    write_json_atomic(summary, out_dir / SUMMARY)
    return RunOutcome(summary, out_dir)
