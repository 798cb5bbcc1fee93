"""The SUMO world: the only module that calls libsumo (or TraCI, for sumo-gui).

SUMO owns the network, the positions and the background traffic. The HDV drives the cycle speed
with SUMO's safety checks on (it yields to traffic); the controlled trucks receive their plant's
speed every step with every check off (speed mode 32) and lane changes off.
"""

from __future__ import annotations

import math
import os
import shutil
from collections.abc import Sequence
from pathlib import Path

import sumolib

from platoon_traci.cycle import InputError
from platoon_traci.scenario import SUMO_STRATEGY, ScenarioParams
from platoon_traci.world import VehicleSnapshot

HDV_TYPE = "platoon_hdv"
TRUCK_TYPE = "platoon_truck"
ROUTE_ID = "platoon_traci_route"
SPEED_MODE_ALL_CHECKS_OFF = 32
LANE_CHANGE_MODE_NONE = 0
LEADER_LOOKAHEAD_M = 5000.0
TRUCK_MIN_GAP_M = 1.0
"""SUMO minGap of the trucks [m]: used by SUMO's own car-following (``sumo`` strategy) and
added back to getLeader's gap for the cross-check."""


def _sumo_binary(gui: bool) -> str:
    import sumo  # the eclipse-sumo wheel: binaries without a system install

    name = "sumo-gui" if gui else "sumo"
    candidate = Path(sumo.SUMO_HOME) / "bin" / name
    return str(candidate) if candidate.exists() else (shutil.which(name) or name)


def validate_network(scenario: ScenarioParams) -> float:
    """Check the network, the route and the platoon lane; return the route length [m].

    The length follows lane ``platoon_lane`` through the junctions' internal lanes, as the
    vehicles' odometers do.
    """
    net_path = Path(scenario.network_path)
    if not net_path.is_file():
        raise InputError(f"network file not found: {net_path}")
    try:
        net = sumolib.net.readNet(str(net_path), withInternal=True)
    except Exception as exc:  # sumolib raises whatever its XML parser raises
        raise InputError(f"network {net_path} cannot be read: {exc}") from None
    for path in scenario.traffic_paths:
        if not Path(path).is_file():
            raise InputError(f"traffic file not found: {path}")
    edges = []
    for edge_id in scenario.route_edges:
        if not net.hasEdge(edge_id):
            raise InputError(f"route edge {edge_id!r} is not in network {net_path}")
        edges.append(net.getEdge(edge_id))
    length = 0.0
    for i, edge in enumerate(edges):
        if scenario.platoon_lane >= edge.getLaneNumber():
            raise InputError(f"edge {edge.getID()!r} has no lane {scenario.platoon_lane}")
        lane = edge.getLane(scenario.platoon_lane)
        for vclass in ("passenger", "truck"):
            if not lane.allows(vclass):
                raise InputError(f"lane {lane.getID()!r} does not allow {vclass} vehicles")
        length += lane.getLength()
        if i + 1 < len(edges):
            nxt = edges[i + 1]
            if nxt not in edge.getOutgoing():
                raise InputError(
                    f"route is disconnected: no connection from {edge.getID()!r} to {nxt.getID()!r}"
                )
            links = [
                c
                for c in edge.getOutgoing()[nxt]
                if c.getFromLane().getIndex() == scenario.platoon_lane
            ]
            if not links or links[0].getToLane().getIndex() != scenario.platoon_lane:
                raise InputError(
                    f"lane {scenario.platoon_lane} of {edge.getID()!r} does not "
                    f"continue on lane {scenario.platoon_lane} of {nxt.getID()!r}"
                )
            via = links[0].getViaLaneID()
            if via:
                length += net.getLane(via).getLength()
    return length


class SumoWorld:
    """One SUMO simulation with the HDV and the trucks inserted at rest in the platoon lane."""

    def __init__(
        self,
        scenario: ScenarioParams,
        initial_pos_m: Sequence[float],
        lengths_m: Sequence[float],
        log_path: Path | None = None,
    ) -> None:
        self.route_length_m = validate_network(scenario)
        if scenario.gui and not os.environ.get("DISPLAY"):
            raise InputError("--gui needs a display (DISPLAY is not set)")
        if max(initial_pos_m) >= self.route_length_m - scenario.route_end_margin_m:
            raise InputError(
                f"the route ({self.route_length_m:.0f} m) is too short for the "
                f"platoon's initial layout"
            )
        if scenario.gui:
            import traci as api
        else:
            import libsumo as api
        self.api = api
        self.step_length_s = scenario.step_length_s
        self.n_trucks = len(initial_pos_m) - 1
        self.vehicle_ids = ["hdv"] + [f"truck{i}" for i in range(self.n_trucks)]
        self._lengths = [float(x) for x in lengths_m]
        self._depart_pos = [float(p) for p in initial_pos_m]
        self._controlled = scenario.strategy != SUMO_STRATEGY
        self._collision_pairs: set[tuple[str, str]] = set()
        self._collisions = 0
        self._teleports = 0
        command = [
            _sumo_binary(scenario.gui),
            "--net-file",
            scenario.network_path,
            "--step-length",
            f"{scenario.step_length_s:g}",
            "--step-method.ballistic",
            "true",
            "--seed",
            str(scenario.seed),
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--time-to-teleport",
            "-1",
            # The platoon is inserted at exact positions; background vehicles keep their checks.
            "--insertion-checks",
            "none",
            # US rules: lane 0 may pass slower traffic on the left (SUMO's default forbids
            # it above 60 km/h, which would slow the HDV and SUMO-driven trucks).
            "--lanechange.overtake-right",
            "true",
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
            "--no-warnings",
            "true",
        ]
        if scenario.traffic_paths:
            command += ["--route-files", ",".join(scenario.traffic_paths)]
        if log_path is not None:
            command += ["--log", str(log_path)]
        if scenario.gui:
            command += ["--start", "true", "--quit-on-end", "true"]
        try:
            api.start(command)
        except Exception as exc:  # libsumo raises a bare TraCIException / FatalTraCIError
            raise InputError(f"SUMO could not load the scenario: {exc}") from None
        try:
            self._insert_platoon(scenario)
        except BaseException:
            api.close()
            raise

    def _insert_platoon(self, scenario: ScenarioParams) -> None:
        api = self.api
        api.route.add(ROUTE_ID, list(scenario.route_edges))
        api.vehicletype.copy("DEFAULT_VEHTYPE", HDV_TYPE)
        api.vehicletype.setVehicleClass(HDV_TYPE, "passenger")
        api.vehicletype.setLength(HDV_TYPE, self._lengths[0])
        api.vehicletype.setAccel(HDV_TYPE, 5.0)
        api.vehicletype.setDecel(HDV_TYPE, 5.0)
        api.vehicletype.setEmergencyDecel(HDV_TYPE, 9.0)
        api.vehicletype.setMaxSpeed(HDV_TYPE, 60.0)
        api.vehicletype.setColor(HDV_TYPE, (230, 230, 230, 255))
        api.vehicletype.copy("DEFAULT_VEHTYPE", TRUCK_TYPE)
        api.vehicletype.setVehicleClass(TRUCK_TYPE, "truck")
        api.vehicletype.setShapeClass(TRUCK_TYPE, "truck/semitrailer")
        api.vehicletype.setLength(TRUCK_TYPE, self._lengths[1] if self.n_trucks else 16.5)
        api.vehicletype.setMinGap(TRUCK_TYPE, TRUCK_MIN_GAP_M)
        api.vehicletype.setWidth(TRUCK_TYPE, 2.55)
        api.vehicletype.setMaxSpeed(TRUCK_TYPE, 40.0)
        api.vehicletype.setColor(TRUCK_TYPE, (30, 120, 220, 255))
        for i, vid in enumerate(self.vehicle_ids):
            api.vehicle.add(
                vid,
                ROUTE_ID,
                HDV_TYPE if i == 0 else TRUCK_TYPE,
                depart="now",
                departLane=str(scenario.platoon_lane),
                departPos=f"{self._depart_pos[i]:.3f}",
                departSpeed="0",
            )
            api.vehicle.setLaneChangeMode(vid, LANE_CHANGE_MODE_NONE)
            # speedFactor 1: the HDV drives the cycle speed exactly where the limit allows.
            api.vehicle.setSpeedFactor(vid, 1.0)
            if i > 0 and self._controlled:
                api.vehicle.setSpeedMode(vid, SPEED_MODE_ALL_CHECKS_OFF)
        api.simulationStep()
        self._start_time = api.simulation.getTime()
        missing = [v for v in self.vehicle_ids if v not in set(api.vehicle.getIDList())]
        if missing:
            raise InputError(
                f"SUMO did not insert {', '.join(missing)} at the requested "
                f"positions (is lane {scenario.platoon_lane} blocked?)"
            )

    def time_s(self) -> float:
        return self.api.simulation.getTime() - self._start_time

    def snapshot(self) -> list[VehicleSnapshot]:
        vehicle = self.api.vehicle
        out = []
        for i, vid in enumerate(self.vehicle_ids):
            x, y = vehicle.getPosition(vid)
            leader_gap = math.nan
            if i > 0:
                leader = vehicle.getLeader(vid, LEADER_LOOKAHEAD_M)
                # getLeader's gap excludes the follower's minGap.
                if leader and leader[0] == self.vehicle_ids[i - 1]:
                    leader_gap = leader[1] + vehicle.getMinGap(vid)
            out.append(
                VehicleSnapshot(
                    pos_m=self._depart_pos[i] + vehicle.getDistance(vid),
                    speed_mps=vehicle.getSpeed(vid),
                    accel_mps2=vehicle.getAcceleration(vid),
                    length_m=self._lengths[i],
                    edge_id=vehicle.getRoadID(vid),
                    lane_index=vehicle.getLaneIndex(vid),
                    x_m=x,
                    y_m=y,
                    leader_gap_m=leader_gap,
                )
            )
        return out

    def command(self, hdv_speed_mps: float, truck_speeds_mps: Sequence[float] | None) -> None:
        vehicle = self.api.vehicle
        vehicle.setSpeed(self.vehicle_ids[0], hdv_speed_mps)
        if truck_speeds_mps is not None:
            for vid, speed in zip(self.vehicle_ids[1:], truck_speeds_mps, strict=True):
                vehicle.setSpeed(vid, speed)

    def advance(self) -> None:
        api = self.api
        api.simulationStep()
        for collision in api.simulation.getCollisions():
            pair = (collision.collider, collision.victim)
            if pair not in self._collision_pairs:
                self._collision_pairs.add(pair)
                self._collisions += 1
        self._teleports += api.simulation.getStartingTeleportNumber()

    @property
    def collisions(self) -> int:
        return self._collisions

    @property
    def teleports(self) -> int:
        return self._teleports

    def close(self) -> None:
        try:
            self.api.close()
        except Exception:  # already closed, or SUMO died: nothing left to release
            pass
