"""One run: build the world and the controllers from resolved options, step the loop, gather
the result; ``run`` to the end in memory, ``Simulation`` one step at a time, ``run_to_folder``
as `platoon run` does."""

from __future__ import annotations

import math
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from controllers.platoon import PlatoonParams, build_platoon
from outputs.names import EVENTS, OUTPUTS, SUMMARY, TRAJECTORIES
from outputs.writing import write_csv_atomic, write_json_atomic
from platoon_traci import interrupts
from platoon_traci.cycle import DriveCycle, InputError
from platoon_traci.ideal_world import IdealRoad
from platoon_traci.loop import (
    LoopResult,
    StepView,
    hdv_tracking_rms_mps,
    loop_steps,
    steps_per_control,
)
from platoon_traci.options import WORLDS, Resolved, RunOptions, derived_from_run, resolve
from platoon_traci.provenance import code_summary
from platoon_traci.records import check_records_fit, run_safety_measures, summarize
from platoon_traci.run_common import prepare_out_dir, solver_health, sumo_checks, v2v_summary
from platoon_traci.safety_measures import ssm_measures
from platoon_traci.scenario import SUMO_DRIVEN, ScenarioParams
from platoon_traci.ssm import SSM, read_ssm_output
from platoon_traci.stepped import SteppedRun, progress_bar
from platoon_traci.world import World

if TYPE_CHECKING:
    from platoon_traci.fleet_run import FleetRunResult

STEEP_GRADE = 0.15
"""A route grade steeper than this (uphill or down) is probably broken elevation data."""


def make_world(
    world_kind: str,
    scenario: ScenarioParams,
    params: PlatoonParams,
    ssm_file: str = "",
    connect: bool = True,
) -> Any:  # World, or sumo_world.SumoLaunch with connect=False
    """The SUMO world on the scenario's network and route, or the ideal road; ``ssm_file``: where
    the trucks' SSM devices write (SUMO only; "": no device).

    ``connect=False`` (SUMO only): what the world is made of, SUMO not started; its
    ``arguments(platoon_file)`` are SUMO's options for it (start ``sumo`` with them and
    ``--remote-port`` to attach with ``ScenarioParams.traci_address``)."""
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
    from platoon_traci.sumo_world import (
        PlatoonVehicle,
        SumoLaunch,
        SumoSetup,
        check_vehicle_ids,
        read_demand_ids,
    )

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
    attached = bool(scenario.traci_address)
    if attached and ssm_file:
        raise InputError(
            "the SSM device's file is complete only once SUMO ends, which an attached client "
            "does not decide: run without it (ssm_file) when attaching"
        )
    if not attached:  # an attached SUMO has loaded its demand: it would have refused a clash
        demand = read_demand_ids((*scenario.traffic_paths, *scenario.additional_paths))
        check_vehicle_ids(scenario.vehicle_id_prefix, ids, demand)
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
        own_signals=params.signals.reads_signals,
        ssm_file=ssm_file,
        ssm=SSM,
        vehicle_id_prefix=scenario.vehicle_id_prefix,
        traci_address=scenario.traci_address,
        traci_order=scenario.traci_order,
        **sumo_checks(params, scenario.step_length_s, scenario.strategy),
    )
    vehicles = tuple(
        PlatoonVehicle(vid, length, pos, scenario.platoon_lane)
        for vid, length, pos in zip(ids, lengths, positions, strict=True)
    )
    launch = SumoLaunch(setup, plan, vehicles)
    return launch.start() if connect else launch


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


class RunResult:
    """What one run produced, in memory: ``write(folder)`` puts it on disk as `platoon run`
    does (``trajectories.csv``, ``events.csv``, ``summary.json``; docs/outputs.md)."""

    def __init__(self, summary: dict[str, Any], trajectories: pd.DataFrame, events: pd.DataFrame):
        self.summary = summary
        """summary.json's content: the resolved configuration, fuel, gaps, safety measures."""
        self.trajectories = trajectories
        """One row per vehicle and step (trajectories.csv's columns)."""
        self.events = events
        """One row per event (events.csv's columns: time_s, vehicle_id, kind, detail)."""
        self.out_dir: Path | None = None
        """Where ``write`` put the files last (None: not written)."""

    @property
    def fuel_l(self) -> dict[str, float]:
        """Fuel burnt per truck and in total [L]."""
        return self.summary["fuel_l"]

    def write(self, folder: str | Path) -> Path:
        """Write the three output files into ``folder`` (created; this tool's stale outputs
        there removed), each whole or not at all."""
        folder = Path(folder)
        prepare_out_dir(folder)
        self._write(folder)
        return folder

    def _write(self, folder: Path) -> None:
        self.out_dir = folder
        with interrupts.deferred():  # every file, whole, or none
            write_csv_atomic(self.trajectories, folder / TRAJECTORIES)
            write_csv_atomic(self.events, folder / EVENTS)
            write_json_atomic(self.summary, folder / SUMMARY)


class Simulation(SteppedRun[StepView, RunResult]):
    """One run, one step at a time: for a controller of the user's (``observe``, then
    ``step`` with the inputs that replace the controllers'), or to the end (``run``).

    Parameters
    ----------
    resolved
        The scenario, the controllers' parameters and the world (``options.resolve``), used as
        given; or ``RunOptions``, resolved here.
    quiet
        No progress bar.
    observing
        Build the ``StepView`` that ``observe`` returns at every step (off: a little faster).
    before_loop
        Called once the world and the controllers are built, before the first step (the CLI
        prepares its output folder there, so that a run that cannot start writes nothing).
    """

    _resolved_early: Resolved | None = None

    def __new__(cls, resolved: Resolved | RunOptions, **kwargs: Any) -> Simulation:
        """A fleet's options make a ``fleet_run.FleetSimulation`` (the same methods, trucks
        by their SUMO ids)."""
        early = resolved if isinstance(resolved, Resolved) else resolve(resolved)
        if early.scenario.fleet:
            from platoon_traci.fleet_run import FleetSimulation

            return FleetSimulation(early, **kwargs)  # type: ignore[return-value]
        instance = super().__new__(cls)
        instance._resolved_early = early  # resolved once
        return instance

    def __init__(
        self,
        resolved: Resolved | RunOptions,
        *,
        quiet: bool = True,
        observing: bool = True,
        before_loop: Callable[[], None] | None = None,
    ) -> None:
        resolved = getattr(self, "_resolved_early", None) or (
            resolved if isinstance(resolved, Resolved) else resolve(resolved)
        )
        scenario, params, world_kind = resolved.scenario, resolved.controllers, resolved.world
        if world_kind not in WORLDS:
            raise InputError(f"unknown world {world_kind!r}; choose one of {', '.join(WORLDS)}")
        self.resolved = resolved
        self.cycle = cycle = DriveCycle.from_csv(scenario.cycle_path)
        try:
            steps_per_control(params.dmpc.sample_time_s, scenario.step_length_s)
        except ValueError as exc:
            raise InputError(str(exc)) from None
        self.n_steps = n_steps = scenario.steps_for(cycle.duration_s)
        check_records_fit(scenario.n_trucks + 1, n_steps, scenario.step_length_s)
        self._started = time.perf_counter()
        self._ssm_dir = tempfile.TemporaryDirectory(prefix="platoon-ssm-")
        # An attached SUMO ends when its last client leaves: its SSM file is not ours to finish.
        own_sumo = world_kind == "sumo" and not scenario.traci_address
        self._ssm_file = str(Path(self._ssm_dir.name) / "ssm.xml") if own_sumo else ""
        try:
            self.world = make_world(world_kind, scenario, params, self._ssm_file)
        except BaseException:
            self._ssm_dir.cleanup()
            raise
        try:
            self.platoon = (
                None
                if scenario.strategy in SUMO_DRIVEN
                else build_platoon(
                    scenario.strategy,
                    scenario.n_trucks,
                    params,
                    road=self.world.road,
                    step_s=scenario.step_length_s,
                )
            )
            if before_loop is not None:
                before_loop()
        except BaseException:
            self.world.close()
            self._ssm_dir.cleanup()
            raise
        self._bar = progress_bar(n_steps, scenario.strategy, quiet)
        self._steps = loop_steps(
            self.world,
            self.platoon,
            cycle,
            n_steps,
            params,
            scenario.route_end_margin_m,
            on_step=lambda _: self._bar.update(),
            lane_change=scenario.lane_change,
            should_stop=interrupts.requested,
            observing=observing,
        )
        self._closed = False
        self._start()

    @property
    def truck_ids(self) -> tuple[str, ...]:
        """The trucks' ids, the leader first (``truck0``, ``truck1``, ...)."""
        return tuple(self.world.vehicle_ids[1:])

    def _checked_inputs(self, inputs: Mapping[str | int, float]) -> dict[int, float]:
        """``inputs`` by truck id (``"truck0"``) or index (0: the leader), each checked
        (``ValueError`` before anything moves)."""
        if self.platoon is None:
            raise ValueError("the trucks of a strategy SUMO drives take no inputs")
        index = {vid: k for k, vid in enumerate(self.truck_ids)}
        checked = {}
        for key, u_mps2 in inputs.items():
            k = index.get(key) if isinstance(key, str) else key
            if not isinstance(k, int) or not 0 <= k < len(index):
                raise ValueError(f"no truck {key!r}; the trucks: {', '.join(self.truck_ids)}")
            value = float(u_mps2)
            if not math.isfinite(value):
                raise ValueError(f"{self.truck_ids[k]}: the input must be finite, got {u_mps2}")
            checked[k] = value
        return checked

    def close(self) -> None:
        """End SUMO and free what the run holds (the result stays)."""
        if self._closed:
            return
        self._closed = True
        self._bar.close()
        self.world.close()
        self._ssm_dir.cleanup()

    def _finish(self, result: LoopResult) -> RunResult:
        scenario, params = self.resolved.scenario, self.resolved.controllers
        world, cycle = self.world, self.cycle
        collisions, teleports = world.collisions, world.teleports
        road = road_summary(world)
        start_time_s = getattr(world, "start_time_s", 0.0)
        self._bar.close()
        world.close()
        self._closed = True
        try:
            # SUMO has finished the SSM file now that the simulation is closed.
            report = read_ssm_output(self._ssm_file, SSM) if self._ssm_file else None
        finally:
            self._ssm_dir.cleanup()
        events = result.events
        safety, found = run_safety_measures(result.recorder, events, scenario.step_length_s)
        ssm = None
        if report is not None:
            offset = scenario.step_length_s - start_time_s
            ssm, ttc_events = ssm_measures(
                report.renamed(world.internal_name),
                result.recorder.vehicle_ids[1:],
                events.rows,
                offset,
            )
            found += ttc_events
        events.extend(found)
        frame = result.recorder.to_frame()
        duration = result.steps * scenario.step_length_s
        summary = {
            "config": {
                "scenario": scenario,
                "controllers": params,
                "world": self.resolved.world,
            },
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
            "solver": solver_health(result.solves),
            "constraint_violation_max_m": result.constraint_violation_max_m,
            "gap_cross_check_mismatches": result.gap_mismatches,
            "lane_changes": events.count("lane_change"),
            "cut_ins": events.count("cut_in"),
            "safety_overrides": events.count("safety_override"),
            "safety_override_steps": result.safety_override_steps,
            "replans": result.replans,
            "brake_limited_steps": result.brake_limited_steps,
            "splits": events.count("signal_split"),
            "rejoins": events.count("signal_rejoin"),
            "red_light_entries": events.count("red_light"),
            "red_light_stops": events.count("red_light_stop"),
            "stops": result.stops,
            "light_stops": result.light_stops,
            "safety": safety,
            "ssm": ssm,
            "sumo_overrides": events.count("sumo_override"),
            "sumo_override_steps": result.sumo_override_steps,
            "sumo_junction_override_steps": result.sumo_junction_override_steps,
            "time_behind_foreign_s": result.foreign_time_s,
            "hdv_tracking_rms_mps": hdv_tracking_rms_mps(result.recorder),
            "hdv_behind_cycle_max_m": result.hdv_behind_cycle_max_m,
            "hdv_behind_cycle_final_m": result.hdv_behind_cycle_final_m,
            "v2v": v2v_summary(
                None if self.platoon is None else self.platoon.channel.counts,
                None if self.platoon is None else self.platoon.hdv_channel.counts,
                events,
            ),
            "road": road,
            "wall_time_s": time.perf_counter() - self._started,
            "loop_wall_time_s": result.wall_time_s,
            "code": code_summary(),
        }
        return RunResult(summary, frame, events.to_frame())


def summary_lines(summary: Mapping[str, Any], out_dir: Path) -> tuple[list[str], list[str]]:
    """What `platoon run` prints after a run: (warnings and notices for stderr, the summary for
    stdout)."""
    if summary.get("mode") == "fleet":
        from platoon_traci.fleet_run import fleet_summary_lines

        return [], fleet_summary_lines(summary, out_dir)
    notices = []
    if summary["truncated"]:
        notices.append(
            f"warning: the route ended before the cycle; stopped at "
            f"{summary['duration_s']:.1f} s (truncated)"
        )
    if summary["after_cycle_s"] > 0:
        speed = summary["cycle_final_speed_mps"]
        held = (
            "stood still" if speed == 0 else f"drove on at the cycle's last speed, {speed:g} m/s,"
        )
        notices.append(
            f"notice: the drive cycle ends at {summary['cycle_duration_s']:g} s; the HDV {held} "
            f"for the remaining {summary['after_cycle_s']:g} s"
        )
    fuel = summary["fuel_l"]
    per_truck = ", ".join(f"{k} {v:.2f}" for k, v in fuel.items() if k != "total")
    lines = [
        f"fuel [L]: {per_truck}; total {fuel['total']:.2f}",
        f"average gap {summary['avg_gap_m']:.2f} m; collisions {summary['collisions']}, "
        f"teleports {summary['teleports']}, solver failures {summary['solver_failures']}; "
        f"{summary['duration_s']:.1f} s simulated in {summary['wall_time_s']:.1f} s",
        f"lane changes {summary['lane_changes']}, cut-ins {summary['cut_ins']}, safety "
        f"overrides {summary['safety_overrides']}",
        f"wrote {', '.join(str(out_dir / name) for name in OUTPUTS)}",
    ]
    return notices, lines


def run(options: RunOptions | Resolved, *, quiet: bool = True) -> RunResult | FleetRunResult:
    """One run to the end, in memory (``RunResult.write(folder)`` puts it on disk)."""
    resolved = options if isinstance(options, Resolved) else resolve(options)
    if resolved.scenario.fleet:
        from platoon_traci.fleet_run import run_fleet_to_folder

        return run_fleet_to_folder(resolved, None, quiet)
    with Simulation(resolved, quiet=quiet, observing=False) as simulation:
        return simulation.run()


def run_to_folder(
    resolved: Resolved,
    out_dir: Path,
    quiet: bool = False,
    provenance: Mapping[str, Any] | None = None,
) -> RunResult | FleetRunResult:
    """One run written into ``out_dir``, as `platoon run` does: nothing is written when the
    run cannot start. ``provenance``: entries added to summary.json (a sweep's ``case_id``).

    Within ``interrupts.handling_signals()``, SIGINT or SIGTERM ends the trip at the next step;
    the steps so far are written (``"interrupted": true``), then ``Interrupted`` is raised.
    A fleet (``ScenarioParams.fleet``) runs ``fleet_run.run_fleet_to_folder``."""
    if resolved.scenario.fleet:
        from platoon_traci.fleet_run import run_fleet_to_folder

        return run_fleet_to_folder(resolved, out_dir, quiet, provenance)
    simulation = Simulation(
        resolved, quiet=quiet, observing=False, before_loop=lambda: prepare_out_dir(out_dir)
    )
    with simulation:
        result = simulation.run()
    result.summary.update(provenance or {})
    result._write(out_dir)
    summary = result.summary
    written = ", ".join(OUTPUTS)
    interrupts.raise_if_requested(
        f"at {summary['duration_s']:.1f} s simulated ({summary['steps']} steps); wrote the steps "
        f"so far to {out_dir} ({written})"
        if summary["interrupted"]
        else f"after the run finished; wrote {out_dir} ({written})"
    )
    return result


def run_scenario(
    scenario: ScenarioParams,
    params: PlatoonParams,
    out_dir: Path,
    world_kind: str = "sumo",
    quiet: bool = False,
) -> RunResult | FleetRunResult:
    """``run_to_folder`` with the controllers' parameters completed as ``resolve`` does (the
    IDM's v_s from the cycle, the random streams from the scenario's seed)."""
    resolved = Resolved(scenario, derived_from_run(params, scenario), world_kind)
    return run_to_folder(resolved, Path(out_dir), quiet)
