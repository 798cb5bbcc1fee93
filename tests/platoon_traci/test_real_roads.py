"""Real roads in SUMO: a scripted cut-in, the safety layer, the collision counter, user networks
through --sumocfg and --from/--to, and the shipped motorway."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from controllers.interface import Command, Observation, Plan
from controllers.platoon import PlatoonController, PlatoonParams
from platoon_traci import sumo_world
from platoon_traci.cycle import DriveCycle
from platoon_traci.loop import run_loop
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world, run_scenario
from studies.cli import main
from sumo_scenarios import paths

pytestmark = pytest.mark.sumo
MERGE = paths.scenario_dir("merge_3km")


# --- a car cuts in between two trucks, then leaves ----------------------------------------------


CUT_IN_AT_S, CUT_OUT_AT_S = 40.0, 70.0


def test_a_car_cutting_in_is_followed_and_then_left(tmp_path, monkeypatch):
    """DMPC platoon with d_s = 40 m on the empty highway; at 40 s a car is put into the gap
    between truck1 and truck2 at their speed, at 70 s it moves to the next lane."""
    original = sumo_world.SumoWorld.advance

    def advance(self):
        original(self)
        t = self.time_s()
        api = self.api
        if abs(t - CUT_IN_AT_S) < 1e-6:
            r = self._results
            tc = self._tc
            front = r["truck2"][tc.VAR_LANEPOSITION] + 18.0  # 18 m ahead of truck2's front
            api.vehicletype.copy("DEFAULT_VEHTYPE", "intruder_type")
            api.vehicletype.setTau("intruder_type", 0.5)
            api.vehicletype.setMinGap("intruder_type", 1.0)
            api.vehicle.add(
                "intruder",
                f"{sumo_world.ROUTE_PREFIX}_0",
                "intruder_type",
                depart="now",
                departLane="0",
                departPos=f"{front:.2f}",
                departSpeed=f"{r['truck2'][tc.VAR_SPEED]:.3f}",
            )
            api.vehicle.setLaneChangeMode("intruder", 0)
        if abs(t - CUT_OUT_AT_S) < 1e-6:
            api.vehicle.changeLane("intruder", 1, 5.0)

    monkeypatch.setattr(sumo_world.SumoWorld, "advance", advance)
    scenario = ScenarioParams(strategy="dmpc", duration_s=100.0, traffic_paths=())
    params = PlatoonParams()
    params = replace(params, dmpc=replace(params.dmpc, desired_gap_m=40.0))
    outcome = run_scenario(scenario, params, tmp_path, quiet=True)
    summary = outcome.summary
    frame = pd.read_csv(tmp_path / "trajectories.csv", dtype={"predecessor_id": str})
    events = pd.read_csv(tmp_path / "events.csv")
    truck2 = frame[frame["vehicle_id"] == "truck2"].set_index("time_s")
    during = truck2.loc[CUT_IN_AT_S + 1.0 : CUT_OUT_AT_S - 1.0]
    assert (during["predecessor_id"] == "intruder").all()
    assert (during["follow_mode"] == "foreign").all()
    after = truck2.loc[CUT_OUT_AT_S + 10.0 :]
    assert (after["predecessor_id"] == "truck1").all() and (after["follow_mode"] == "platoon").all()
    # Behind the car truck2 opened a time gap (US06 stops near 50 s: the gap shrinks to the
    # standstill distance there) and never came close.
    assert during["gap_m"].min() > 3.0
    assert during["gap_m"].iloc[-1] > 20.0
    kinds = events[events["vehicle_id"] == "truck2"]["kind"].tolist()
    assert kinds.count("cut_in") == 1 and kinds.count("cut_out") == 1
    assert summary["cut_ins"] == 1 and summary["collisions"] == 0
    assert summary["time_behind_foreign_s"]["truck2"] == pytest.approx(30.0, abs=1.5)
    # The other trucks never lost their predecessors.
    others = frame[frame["vehicle_id"].isin(["truck1", "truck3"])]
    assert set(others["follow_mode"]) == {"platoon"}


# --- the safety layer against a reckless controller ---------------------------------------------


class FullThrottle:
    """A deliberately unsafe controller: +3 m/s^2 whatever is ahead."""

    sample_time_s = 1.0

    def reset(self) -> None:
        pass

    def forget_plan(self) -> None:
        pass

    def step(self, observation: Observation) -> Command:
        n = 10
        plan = Plan(
            np.full(n, 3.0),
            np.full(n + 1, 3.0),
            observation.speed_mps + 3.0 * np.arange(n + 1.0),
            np.full(n + 1, observation.gap_m),
        )
        return Command(3.0, plan)


def reckless_run(safety_layer: bool) -> tuple[int, int, float]:
    """Collisions, safety overrides and the smallest truck gap of 60 s of full throttle."""
    scenario = ScenarioParams(strategy="dmpc", duration_s=60.0, traffic_paths=())
    params = PlatoonParams()
    world = make_world("sumo", scenario, params)
    cycle = DriveCycle.from_csv(scenario.cycle_path)
    platoon = PlatoonController([FullThrottle() for _ in range(4)], 5.0)
    try:
        result = run_loop(
            world,
            platoon,
            cycle,
            600,
            params,
            unsafe_without_safety_layer=not safety_layer,
        )
        collisions = world.collisions
    finally:
        world.close()
    frame = result.recorder.to_frame()
    smallest = float(frame[frame["index"] >= 0]["gap_m"].min())
    return collisions, result.events.count("safety_override"), smallest


def test_the_safety_layer_overrides_an_unsafe_controller():
    collisions, overrides, smallest_gap = reckless_run(safety_layer=True)
    assert collisions == 0
    assert overrides >= 1
    assert smallest_gap >= PlatoonParams().safety.min_gap_m - 0.05


def test_without_the_safety_layer_the_collision_counter_counts():
    collisions, overrides, smallest_gap = reckless_run(safety_layer=False)
    assert collisions >= 1 and overrides == 0
    assert smallest_gap < 0.0 or math.isnan(smallest_gap)


# --- user networks --------------------------------------------------------------------------


def run_cli(args: list[str], out: Path) -> dict:
    assert main(["run", "--quiet", "--out", str(out), *args]) == 0
    return json.loads((out / "summary.json").read_text())


def test_a_sumocfg_gives_the_network_demand_and_clocks(tmp_path):
    cfg = tmp_path / "merge.sumocfg"
    cfg.write_text(
        "<configuration><input>"
        f'<net-file value="{MERGE / "merge.net.xml"}"/>'
        f'<route-files value="{MERGE / "demand.rou.xml"}"/>'
        '</input><time><begin value="30"/><step-length value="0.2"/></time></configuration>'
    )
    summary = run_cli(
        ["--sumocfg", str(cfg), "--route-edges", "m0 m1 m2 m3 m4 m5", "--duration", "30"],
        tmp_path / "out",
    )
    scenario = summary["config"]["scenario"]
    assert scenario["step_length_s"] == 0.2 and scenario["begin_s"] == 30.0
    assert scenario["traffic_paths"] == [str(MERGE / "demand.rou.xml")]
    assert summary["collisions"] == 0 and summary["duration_s"] == pytest.approx(30.0)


def test_from_and_to_find_the_truck_route(tmp_path):
    summary = run_cli(
        ["--net", str(MERGE / "merge.net.xml"), "--from", "m0", "--to", "m5", "--duration", "20"],
        tmp_path / "out",
    )
    assert summary["road"]["route_edges"] == ["m0", "m1", "m2", "m3", "m4", "m5"]
    assert summary["road"]["route_length_m"] == pytest.approx(3000.5, abs=0.1)


# --- the shipped motorway -------------------------------------------------------------------


@pytest.mark.slow
def test_motorway_lane_changes_and_traffic_without_collisions(tmp_path):
    """The first 300 s of US06 on the motorway: the lane drop at 5 km forces lane changes."""
    summary = run_cli(["--scenario", "motorway", "--duration", "300"], tmp_path / "out")
    events = pd.read_csv(tmp_path / "out" / "events.csv")
    assert summary["collisions"] == 0 and summary["teleports"] == 0
    truck_changes = events[(events["kind"] == "lane_change") & (events["vehicle_id"] != "hdv")]
    assert len(truck_changes) >= 4  # every truck left the dropped lane
    assert summary["lane_changes"] == int((events["kind"] == "lane_change").sum())
    frame = pd.read_csv(tmp_path / "out" / "trajectories.csv", dtype={"predecessor_id": str})
    trucks = frame[frame["index"] >= 0]
    # Foreign vehicles were ahead of the trucks at times, and the gaps never closed.
    assert (trucks["predecessor_id"].fillna("").str.startswith("bg_")).any()
    assert trucks["gap_m"].min() > 0.0
    # The HDV's lag behind its cycle is the largest distance its odometer trails the cycle's.
    hdv = frame[frame["vehicle_id"] == "hdv"]
    cycle = DriveCycle.from_csv(paths.cycle("us06"))
    driven = hdv["pos_m"].to_numpy() - hdv["pos_m"].iloc[0]
    lag = cycle.distance_at(hdv["time_s"].to_numpy()) - driven
    assert summary["hdv_behind_cycle_max_m"] == pytest.approx(max(lag.max(), 0.0), abs=1e-3)


# --- hills ----------------------------------------------------------------------------------


def test_on_the_hilly_road_the_engine_limits_the_trucks_and_the_grade_is_logged(tmp_path):
    """HWFET over the first climb (+3 % from 2 km): eq. 11's power of every truck stays within
    343 kW, the logged grade is the road's, and the leader falls behind the HDV on the climb."""
    from controllers.fuel import tractive_power_kw

    summary = run_cli(
        ["--scenario", "hilly", "--cycle", "hwfet", "--duration", "200"], tmp_path / "out"
    )
    assert summary["config"]["controllers"]["vehicle"]["max_power_kw"] == 343.0
    assert summary["road"]["elevation_gain_m"] == pytest.approx(115.0, abs=0.5)
    frame = pd.read_csv(tmp_path / "out" / "trajectories.csv")
    trucks = frame[frame["index"] >= 0]
    power = tractive_power_kw(
        trucks["speed_mps"], trucks["accel_mps2"], trucks["drag_coeff"], trucks["grade"]
    )
    assert power.max() <= 343.0 * 1.01
    climbing = trucks[(trucks["pos_m"] > 2100) & (trucks["pos_m"] < 3400)]
    assert len(climbing) > 0 and np.allclose(climbing["grade"], 0.03, atol=1e-9)
    assert (trucks[trucks["pos_m"] < 1900]["grade"] == 0.0).all()
    assert summary["collisions"] == 0
