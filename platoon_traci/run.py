"""One run: validate the inputs, build the world and the controllers, loop, write the outputs."""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from tqdm import tqdm

from controllers.platoon import PlatoonParams, build_platoon
from controllers.safety import VEHICLE, SafeGapModel
from outputs.names import EVENTS, OUTPUTS, SUMMARY, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_json_atomic
from platoon_traci import interrupts
from platoon_traci.cycle import DriveCycle, InputError
from platoon_traci.ideal_world import IdealRoad
from platoon_traci.loop import hdv_tracking_rms_mps, run_loop, steps_per_control
from platoon_traci.records import EventLog, check_records_fit, run_safety_measures, summarize
from platoon_traci.safety_measures import ssm_measures
from platoon_traci.scenario import SUMO_DRIVEN, ScenarioParams
from platoon_traci.ssm import SsmParams, read_ssm_output
from platoon_traci.world import World

WORLDS = ("sumo", "ideal")
SSM = SsmParams()
"""The trucks' SSM devices: SUMO's thresholds (TTC 3 s, DRAC 3 m/s^2, PET 2 s, 50 m); conflicts
with a TTC below 1.5 s are ``ttc`` events."""
STEEP_GRADE = 0.15
"""A route grade steeper than this (uphill or down) is probably broken elevation data."""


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
    for name in OUTPUTS:
        (out_dir / name).unlink(missing_ok=True)


def with_idm_cruise_speed(params: PlatoonParams, cycle: DriveCycle) -> PlatoonParams:
    """v_s of the IDM is the maximum HDV speed over the trip (Section IV.A)."""
    return replace(params, idm=replace(params.idm, desired_speed_mps=cycle.max_speed_mps))


def with_run_seed(params: PlatoonParams, scenario: ScenarioParams) -> PlatoonParams:
    """Forced solver failures, V2V losses and sensor noise draw from the run's seed: a rerun
    fails, loses and measures the same."""
    seed = scenario.seed
    return replace(
        params,
        solver_faults=replace(params.solver_faults, seed=seed),
        v2v=replace(params.v2v, seed=seed),
        noise=replace(params.noise, seed=seed),
    )


def make_world(
    world_kind: str, scenario: ScenarioParams, params: PlatoonParams, ssm_file: str = ""
) -> World:
    """The SUMO world on the scenario's network and route, or the ideal road; ``ssm_file``: where
    the trucks' SSM devices write (SUMO only; "": no device)."""
    lengths = [scenario.hdv_length_m] + [params.vehicle.length_m] * scenario.n_trucks
    positions = scenario.initial_positions_m(params.vehicle.length_m, params.platoon_gap_m)
    if world_kind == "ideal":
        if scenario.strategy in SUMO_DRIVEN:
            raise InputError(
                f"the {scenario.strategy!r} strategy needs the SUMO world (--world sumo)"
            )
        return IdealRoad(
            positions,
            lengths,
            scenario.step_length_s,
            truck_decel_mps2=params.vehicle.max_brake_decel_mps2,
        )
    # libsumo and sumolib are loaded only when needed.
    from platoon_traci.network import find_route, plan_route, read_network
    from platoon_traci.sumo_world import PlatoonVehicle, SumoSetup, SumoWorld

    net = read_network(scenario.network_path)
    for path in (*scenario.traffic_paths, *scenario.additional_paths):
        if not Path(path).is_file():
            raise InputError(f"file not found: {path}")
    edges = scenario.route_edges or find_route(
        net, scenario.route_from, scenario.route_to, scenario.network_path
    )
    plan = plan_route(net, edges, scenario.network_path)
    if max(positions) >= plan.length_m - scenario.route_end_margin_m:
        raise InputError(
            f"the route ({plan.length_m:.0f} m) is too short for the platoon's initial layout "
            f"({max(positions) + scenario.route_end_margin_m:.0f} m)"
        )
    ids = ["hdv"] + [f"truck{i}" for i in range(scenario.n_trucks)]
    setup = SumoSetup(
        network_path=scenario.network_path,
        route_paths=scenario.traffic_paths,
        additional_paths=scenario.additional_paths,
        step_length_s=scenario.step_length_s,
        begin_s=scenario.begin_s,
        seed=scenario.seed,
        gui=scenario.gui,
        gui_view=scenario.gui_view,
        controlled=scenario.strategy not in SUMO_DRIVEN,
        truck_model=SUMO_DRIVEN.get(scenario.strategy),
        truck_decel_mps2=params.vehicle.max_brake_decel_mps2,
        lookahead_m=scenario.lane_change.lookahead_m,
        read_signals=bool(net.getTrafficLights()),
        own_signals=params.safety.stop_for_signals,
        ssm_file=ssm_file,
        ssm=SSM,
        **_sumo_checks(params, scenario.step_length_s, scenario.strategy),
    )
    vehicles = [
        PlatoonVehicle(vid, length, pos, scenario.platoon_lane)
        for vid, length, pos in zip(ids, lengths, positions, strict=True)
    ]
    return SumoWorld(setup, plan, vehicles)


def _sumo_checks(params: PlatoonParams, step_s: float, strategy: str) -> dict[str, Any]:
    """What SUMO's own checks assume about the controlled trucks: on real roads (the plans
    keep the safe gap) the safe-gap model's reaction time toward traffic and its standstill
    gap, so that the lane changes SUMO executes for a truck leave it the gaps the model needs;
    SUMO's defaults of the laboratory otherwise (one step, 1 m). Trucks SUMO drives keep
    their baseline's vType whatever the safety model: the model is ours, not theirs."""
    if not params.safety.in_plans or strategy in SUMO_DRIVEN:
        return {}
    model = SafeGapModel(params.safety, params.vehicle, step_s, params.v2v.delay_s)
    return {
        "truck_reaction_s": model.toward(VEHICLE).delay_s,
        "truck_min_gap_m": params.safety.min_gap_m,
    }


def v2v_summary(platoon, events: EventLog) -> dict[str, Any]:
    """What the V2V channel did: the trucks' plans sent and lost, control instants a follower
    had no plan young enough, the oldest plan used [s], the HDV's messages to the leader sent
    and lost, and the links' degradations and recoveries (zeros for strategies SUMO drives)."""
    counts = platoon.channel.counts if platoon is not None else None
    hdv = platoon.hdv_channel.counts if platoon is not None else None
    return {
        "messages_sent": counts.sent if counts else 0,
        "messages_lost": counts.lost if counts else 0,
        "stale_instants": counts.stale if counts else 0,
        "max_plan_age_s": counts.max_age_used_s if counts else 0.0,
        "hdv_messages_sent": hdv.sent if hdv else 0,
        "hdv_messages_lost": hdv.lost if hdv else 0,
        "degradations": events.count("v2v_degraded"),
        "recoveries": events.count("v2v_restored"),
    }


def road_summary(world: World) -> dict[str, Any]:
    """The route's length and elevation, and a warning when its grades look broken."""
    road = world.road
    plan = getattr(world, "plan", None)
    summary: dict[str, Any] = {
        "route_edges": list(plan.edges) if plan is not None else [],
        "route_length_m": world.route_length_m,
        "elevation_gain_m": road.elevation_gain_m,
        "elevation_loss_m": road.elevation_loss_m,
        "max_abs_grade": road.max_abs_grade,
        "warnings": [],
    }
    if road.max_abs_grade > STEEP_GRADE:
        summary["warnings"].append(
            f"the route has a grade of {100 * road.max_abs_grade:.1f} % (beyond "
            f"{100 * STEEP_GRADE:.0f} %): probably broken elevation data"
        )
    return summary


def run_scenario(
    scenario: ScenarioParams,
    params: PlatoonParams,
    out_dir: Path,
    world_kind: str = "sumo",
    quiet: bool = False,
) -> RunOutcome:
    """Run one trip and write ``trajectories.csv``, ``events.csv`` and ``summary.json`` into
    ``out_dir``.

    Within ``interrupts.handling_signals()``, SIGINT or SIGTERM ends the trip at the next step;
    the steps so far are written (``"interrupted": true``), then ``Interrupted`` is raised."""
    if world_kind not in WORLDS:
        raise InputError(f"unknown world {world_kind!r}; choose one of {', '.join(WORLDS)}")
    cycle = DriveCycle.from_csv(scenario.cycle_path)
    params = with_run_seed(with_idm_cruise_speed(params, cycle), scenario)
    try:
        steps_per_control(params.dmpc.sample_time_s, scenario.step_length_s)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    n_steps = scenario.steps_for(cycle.duration_s)
    check_records_fit(scenario.n_trucks + 1, n_steps, scenario.step_length_s)

    started = time.perf_counter()
    ssm_dir = tempfile.TemporaryDirectory(prefix="platoon-ssm-")
    ssm_file = str(Path(ssm_dir.name) / "ssm.xml") if world_kind == "sumo" else ""
    try:
        world = make_world(world_kind, scenario, params, ssm_file)
    except BaseException:
        ssm_dir.cleanup()
        raise
    try:
        platoon = (
            None
            if scenario.strategy in SUMO_DRIVEN
            else build_platoon(
                scenario.strategy,
                scenario.n_trucks,
                params,
                road=world.road,
                step_s=scenario.step_length_s,
            )
        )
        prepare_out_dir(out_dir)
    except BaseException:
        world.close()
        ssm_dir.cleanup()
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
        with interrupts.deferred():
            result = run_loop(
                world,
                platoon,
                cycle,
                n_steps,
                params,
                scenario.route_end_margin_m,
                on_step=lambda _: bar.update(),
                lane_change=scenario.lane_change,
                should_stop=interrupts.requested,
            )
        collisions, teleports = world.collisions, world.teleports
        road = road_summary(world)
        start_time_s = getattr(world, "start_time_s", 0.0)
    finally:
        bar.close()
        world.close()
    try:
        # SUMO has finished the SSM file now that the simulation is closed.
        report = read_ssm_output(ssm_file, SSM) if ssm_file else None
    finally:
        ssm_dir.cleanup()
    events = result.events
    safety, found = run_safety_measures(result.recorder, events, scenario.step_length_s)
    ssm = None
    if report is not None:
        offset = scenario.step_length_s - start_time_s
        ssm, ttc_events = ssm_measures(report, result.recorder.vehicle_ids[1:], events.rows, offset)
        found += ttc_events
    events.extend(found)
    frame = result.recorder.to_frame()
    duration = result.steps * scenario.step_length_s
    summary = {
        "config": {"scenario": scenario, "controllers": params, "world": world_kind},
        "duration_s": duration,
        "steps": result.steps,
        "truncated": result.truncated,
        "cycle_duration_s": cycle.duration_s,
        "after_cycle_s": max(0.0, duration - cycle.duration_s),
        "cycle_final_speed_mps": float(cycle.speed_mps[-1]),
        "interrupted": result.interrupted,
        **summarize(frame),
        "collisions": collisions,
        "teleports": teleports,
        "solver_failures": result.fallbacks.failures,
        "solver_failures_consecutive_max": result.fallbacks.consecutive_max,
        "solver_faults_injected": result.fallbacks.injected,
        "constraint_violation_max_m": result.constraint_violation_max_m,
        "gap_cross_check_mismatches": result.gap_mismatches,
        "lane_changes": events.count("lane_change"),
        "cut_ins": events.count("cut_in"),
        "safety_overrides": events.count("safety_override"),
        "safety_override_steps": result.safety_override_steps,
        "replans": result.replans,
        "brake_limited_steps": result.brake_limited_steps,
        "splits": events.count("split"),
        "rejoins": events.count("rejoin"),
        "red_light_entries": events.count("red_light"),
        "safety": safety,
        "ssm": ssm,
        "sumo_overrides": events.count("sumo_override"),
        "sumo_override_steps": result.sumo_override_steps,
        "time_behind_foreign_s": result.foreign_time_s,
        "hdv_tracking_rms_mps": hdv_tracking_rms_mps(result.recorder),
        "hdv_behind_cycle_max_m": result.hdv_behind_cycle_max_m,
        "hdv_behind_cycle_final_m": result.hdv_behind_cycle_final_m,
        "v2v": v2v_summary(platoon, events),
        "road": road,
        "wall_time_s": time.perf_counter() - started,
        "loop_wall_time_s": result.wall_time_s,
    }
    with interrupts.deferred():  # every file, whole, or none
        write_csv_atomic(frame, out_dir / TRAJECTORIES)
        write_csv_atomic(events.to_frame(), out_dir / EVENTS)
        write_json_atomic(summary, out_dir / SUMMARY)
    written = ", ".join(OUTPUTS)
    interrupts.raise_if_requested(
        f"at {duration:.1f} s simulated ({result.steps} steps); wrote the steps so far to "
        f"{out_dir} ({written})"
        if result.interrupted
        else f"after the run finished; wrote {out_dir} ({written})"
    )
    return RunOutcome(summary, out_dir)
