"""Short trips driven through the SUMO world directly (``make_world`` and the step loop), without
the SSM device: the same trip through libsumo and through a TraCI connection compares the worlds
themselves."""

from __future__ import annotations

import socket
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from controllers.platoon import PlatoonParams, build_platoon
from platoon_traci.loop import run_loop
from platoon_traci.options import derived_from_run, read_cycle
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world
from platoon_traci.sumo_world import sumo_binary

WALL_CLOCK_COLUMNS = ("solve_time_ms",)
"""Columns of trajectories.csv that measure the computer, not the trip."""


def trip(scenario: ScenarioParams) -> tuple[pd.DataFrame, list[tuple], int]:
    """The trip's trajectories (without wall-clock columns), events and collisions."""
    params = derived_from_run(PlatoonParams(), scenario)
    cycle = read_cycle(scenario.cycle_path)
    world = make_world("sumo", scenario, params)
    try:
        platoon = build_platoon(
            scenario.strategy,
            scenario.n_trucks,
            params,
            road=world.road,
            step_s=scenario.step_length_s,
        )
        result = run_loop(
            world,
            platoon,
            cycle,
            scenario.steps_for(cycle.duration_s),
            params,
            scenario.route_end_margin_m,
            lane_change=scenario.lane_change,
        )
        collisions = world.collisions
    finally:
        world.close()
    frame = result.recorder.to_frame().drop(columns=list(WALL_CLOCK_COLUMNS))
    return frame, list(result.events.rows), collisions


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class ServedSumo:
    """A ``sumo`` process listening for one TraCI client on ``port``."""

    process: subprocess.Popen
    port: int

    @property
    def address(self) -> str:
        return f"127.0.0.1:{self.port}"

    def stop(self) -> int:
        """Wait for SUMO to end (it ends when its last client closes); kill it after 30 s."""
        try:
            return self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait(timeout=30)
            raise


def serve_sumo(arguments: list[str], log: Path) -> ServedSumo:
    """Start the wheel's ``sumo`` with ``arguments`` as a TraCI server for one client."""
    port = free_port()
    with open(log, "w") as out:
        process = subprocess.Popen(
            [sumo_binary(), *arguments, "--remote-port", str(port), "--num-clients", "1"],
            stdout=out,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
        )
    return ServedSumo(process, port)
