"""The SUMO world of a fleet: every vehicle of the user's demand whose vType is one of the
platoon vTypes (``--platoon-vtypes``) is a truck of the fleet, from its departure to its arrival,
with its own route; everything else is traffic.

SUMO inserts the trucks where the demand says. On departure a truck is subscribed to (one
variable subscription a truck), its route is planned (``network.plan_route``: its road profile,
cached per route) and, when the step loop drives it, its modes are set: speed mode
``SPEED_MODE_CONTROLLED`` (SUMO's safe speed toward vehicles it does not ignore, right of way,
red lights; no acceleration limits, the plant owns them; without red lights where the trucks'
controllers plan them, ``FleetSetup.own_signals``), SUMO reaction time one step (the
safety layer of the step loop assumes the real one), and a lane-change mode that keeps SUMO's
strategic and cooperative changes (the truck's own route, ramps) without changes for speed; a
platoon follower or joiner changes lanes only where its route needs it. A truck ignores its V2V
predecessor in SUMO's own car-following check (``carFollowModel.ignoreIDs``), which the step
loop's safety layer handles with the predecessor's plan.
"""

from __future__ import annotations

import contextlib
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from controllers.road import RoadProfile
from platoon_traci.cycle import InputError
from platoon_traci.network import RoutePlan, plan_route, read_network
from platoon_traci.scenario import GuiParams
from platoon_traci.spat import SpatReader
from platoon_traci.sumo_world import (
    CONTROLLED_TRUCK_ACCEL_CAP_MPS2,
    SPEED_MODE_CONTROLLED,
    SPEED_MODE_OWN_SIGNALS,
    VIEW_ID,
    Screenshots,
    common_sumo_options,
    start_sumo,
    sumo_api_errors,
    sumo_binary,
)

LANE_CHANGE_MODE_FLEET_FREE = 0b0110_0100_0101
"""A solo truck or a platoon's leader: SUMO's default (1621) without changes for speed gain
(trucks keep their lane and their platoon; strategic, cooperative and keep-right changes stay,
respecting the gaps of others)."""
LANE_CHANGE_MODE_FLEET_MEMBER = 0b0110_0000_0001
"""A platoon follower or joiner: only the changes its route needs (it stays behind its
predecessor otherwise)."""
SIMPLA_MODE_MARK = "_simpla_"
"""What simpla's mode vTypes add to the id of the vType they copy (``simpla_baseline``)."""
FLEET_LOOKAHEAD_M = 500.0
"""How far ahead SUMO looks for the vehicle in front of a truck [m]."""
PLATOON_COLORS = (
    (230, 25, 75),
    (60, 180, 75),
    (255, 225, 25),
    (0, 130, 200),
    (245, 130, 48),
    (145, 30, 180),
    (70, 240, 240),
    (240, 50, 230),
    (210, 245, 60),
    (250, 190, 190),
)
"""sumo-gui colours of the platoons, one after another by platoon id (solo trucks are grey)."""
SOLO_COLOR = (170, 170, 170)


@dataclass(frozen=True)
class FleetSetup:
    """Everything a fleet's SUMO is started with."""

    network_path: str
    route_paths: tuple[str, ...]
    additional_paths: tuple[str, ...]
    step_length_s: float
    begin_s: float
    seed: int
    platoon_vtypes: tuple[str, ...]
    """The vTypes whose vehicles are the fleet's trucks."""
    controlled: bool = True
    """The step loop drives the trucks (else SUMO's car-following: ``sumo``, ``acc``, ``cacc``,
    ``simpla``)."""
    driven_vtypes: tuple[tuple[str, str], ...] = ()
    """(platoon vType, its copy): a truck of that vType drives with the copy from its departure
    (``acc``, ``cacc``: the copy has SUMO's model; ``fleet_run.write_model_vtypes``)."""
    gui: bool = False
    gui_view: GuiParams = field(default_factory=GuiParams)
    gui_track: str = ""
    """The truck sumo-gui follows once it departs ("": the first truck to depart)."""
    truck_decel_mps2: float = 5.0
    """The trucks' braking [m/s^2] (their SUMO decel when controlled)."""
    truck_reaction_s: float | None = None
    """A controlled truck's SUMO tau: the reaction time SUMO's own checks (its safe speed toward
    traffic, the gaps other vehicles' lane changes leave it) assume [s]; None: one step."""
    truck_min_gap_m: float | None = None
    """A controlled truck's SUMO minGap [m]; None: its vType's."""
    own_signals: bool = False
    """The controlled trucks' controllers and safety layer stop them at red lights
    (``SignalParams.knowledge``): SUMO's own red-light check is off for them while the
    loop drives them (speed mode ``SPEED_MODE_OWN_SIGNALS``), so that one owner decides."""


@dataclass(frozen=True)
class FleetSnapshot:
    """One truck of the fleet at the current simulation time."""

    truck_id: str
    edge_id: str
    lane_index: int
    route_pos_m: float
    """Front-bumper position along its own route [m] (its ``RoutePlan``)."""
    speed_mps: float
    accel_mps2: float
    """As SUMO reports it [m/s^2]."""
    x_m: float
    y_m: float
    leader_id: str
    """The vehicle directly ahead in its lane ("" when none within ``FLEET_LOOKAHEAD_M``)."""
    leader_gap_m: float
    """Bumper-to-bumper gap to it [m] (NaN without one)."""
    leader_speed_mps: float
    leader_decel_mps2: float
    """How hard it may brake (its vType's decel) [m/s^2]."""
    route_index: int
    """Index of its current edge in its route (-1 on a junction's internal edge)."""
    lane_end_m: float = math.inf
    """Distance to where it must have left its lane to stay on its route [m] (an acceleration
    lane's end, a lane that turns off): inf when the lane continues."""
    signal_id: str = ""
    """The next traffic light on its way and its link, ``"<tls id>:<link index>"``; "" when
    none is ahead (or the network has none)."""
    signal_m: float = math.inf
    """Distance from the front bumper to that light's stop line [m]."""
    signal_state: str = ""
    """That link's state, SUMO's letter (``r`` red, ``y`` yellow, ``G``/``g`` green, ...)."""


class FleetWorld:
    """One SUMO simulation with a fleet of trucks from the demand (module docstring)."""

    def __init__(self, setup: FleetSetup) -> None:
        if setup.gui and not os.environ.get("DISPLAY"):
            raise InputError("--gui needs a display (DISPLAY is not set)")
        import traci.constants as tc

        self._tc = tc
        self.setup = setup
        self.step_length_s = setup.step_length_s
        self._net = read_network(setup.network_path)
        self._types = frozenset(setup.platoon_vtypes)
        self._driven_types = dict(setup.driven_vtypes)
        self._plans: dict[tuple[str, ...], RoutePlan] = {}
        self._ends: dict[tuple[str, ...], dict[str, float]] = {}
        self.routes: dict[str, tuple[str, ...]] = {}
        """Each present truck's route edges."""
        self.present: list[str] = []
        """Trucks in the network, in the order they departed."""
        self._results: dict = {}
        self._decel: dict[str, float] = {}
        self._min_gap: dict[str, float] = {}
        self._lc_mode: dict[str, int] = {}
        self._ignored: dict[str, str] = {}
        self._colors: dict[str, tuple[int, int, int]] = {}
        self._last_pos: dict[str, float] = {}
        self._top_speed: dict[str, float] = {}
        self._speed_factor: dict[str, float] = {}
        self._accel: dict[str, float] = {}
        self._roads: dict[tuple[tuple[str, ...], float, float], RoadProfile] = {}
        self._collision_pairs: set[tuple[str, str]] = set()
        self._incidents: list[tuple[str, str, str]] = []
        self.collisions = 0
        self.teleports = 0
        self.entered: list[str] = []
        self.left: list[str] = []
        self._tracking = ""
        self.api = self._start()
        self._start_time = self.api.simulation.getTime()
        self._screenshots = Screenshots(self.api, setup.gui_view) if setup.gui else None
        self.read_signals = self.api.trafficlight.getIDCount() > 0
        """The network has traffic lights: every snapshot reads the next one of every truck."""
        self._speed_mode = SPEED_MODE_OWN_SIGNALS if setup.own_signals else SPEED_MODE_CONTROLLED

    def _start(self):
        setup = self.setup
        if setup.gui:
            import traci as api
        else:
            import libsumo as api
        command = [sumo_binary(setup.gui)]
        command += common_sumo_options(
            setup.network_path, setup.step_length_s, setup.begin_s, setup.seed
        )
        if setup.route_paths:
            command += ["--route-files", ",".join(setup.route_paths)]
        if setup.additional_paths:
            command += ["--additional-files", ",".join(setup.additional_paths)]
        start_sumo(api, command, setup.gui, setup.gui_view, setup.step_length_s)
        loaded = set(api.vehicletype.getIDList())
        missing = [t for t in setup.platoon_vtypes if t not in loaded]
        if missing:
            with contextlib.suppress(*sumo_api_errors()):
                api.close()
            raise InputError(
                f"--platoon-vtypes: the demand defines no vType {missing[0]!r} "
                f"(it has {', '.join(sorted(loaded)) or 'none'})"
            )
        return api

    # --- trucks entering and leaving ------------------------------------------------------

    def spat(self, horizon_s: float) -> SpatReader | None:
        """The SPaT of the network's lights (None where it has none)."""
        return SpatReader(self.api, horizon_s) if self.read_signals else None

    def time_s(self) -> float:
        return self.api.simulation.getTime() - self._start_time

    def plan_of(self, truck: str) -> RoutePlan:
        return self._plans[self.routes[truck]]

    def road_of(self, truck: str) -> RoadProfile:
        """The road profile of the truck's route with the speeds SUMO lets it drive: each
        lane's limit times the truck's own speed factor, at most its top speed (its vType's
        maxSpeed and speedFactor, which SUMO enforces on a commanded speed)."""
        route, top = self.routes[truck], self._top_speed[truck]
        factor = self._speed_factor[truck]
        road = self._roads.get((route, top, factor))
        if road is None:
            plain = self._plans[route].road
            capped = np.minimum(plain.speed_limit_mps * factor, top)
            road = self._roads[(route, top, factor)] = replace(plain, speed_limit_mps=capped)
        return road

    def _plan(self, route: tuple[str, ...]) -> RoutePlan:
        plan = self._plans.get(route)
        if plan is None:
            plan = self._plans[route] = plan_route(self._net, route, self.setup.network_path)
            ends, starts = {}, plan.edge_start_m
            for k, edge in enumerate(route):
                after = starts[route[k + 1]] if k + 1 < len(route) else plan.length_m
                ends[edge] = after
            self._ends[route] = ends
        return plan

    def _enter(self, vid: str) -> None:
        api, tc = self.api, self._tc
        if self._driven_types:
            # After its insertion, as simpla switches types: the truck keeps the devices SUMO
            # built from its own vType, and SUMO makes the new model's per-vehicle state.
            api.vehicle.setType(vid, self._driven_types[api.vehicle.getTypeID(vid)])
        route = tuple(api.vehicle.getRoute(vid))
        self._plan(route)
        self.routes[vid] = route
        self.present.append(vid)
        self._decel[vid] = api.vehicle.getDecel(vid)
        self._min_gap[vid] = api.vehicle.getMinGap(vid)
        self._top_speed[vid] = api.vehicle.getMaxSpeed(vid)
        self._speed_factor[vid] = api.vehicle.getSpeedFactor(vid)
        self._accel[vid] = api.vehicle.getAccel(vid)
        variables = [
            tc.VAR_ROAD_ID,
            tc.VAR_LANE_INDEX,
            tc.VAR_LANEPOSITION,
            tc.VAR_SPEED,
            tc.VAR_ACCELERATION,
            tc.VAR_POSITION,
            tc.VAR_LEADER,
            tc.VAR_ROUTE_INDEX,
            tc.VAR_LANE_ID,
        ]
        lookahead = ("d", FLEET_LOOKAHEAD_M) if self.setup.gui else FLEET_LOOKAHEAD_M
        api.vehicle.subscribe(vid, variables, parameters={tc.VAR_LEADER: lookahead})
        if self.setup.controlled:
            api.vehicle.setSpeedMode(vid, self._speed_mode)
            reaction = self.setup.truck_reaction_s
            api.vehicle.setTau(vid, self.setup.step_length_s if reaction is None else reaction)
            if self.setup.truck_min_gap_m is not None:
                api.vehicle.setMinGap(vid, self.setup.truck_min_gap_m)
                self._min_gap[vid] = self.setup.truck_min_gap_m
            api.vehicle.setAccel(vid, CONTROLLED_TRUCK_ACCEL_CAP_MPS2)
            api.vehicle.setDecel(vid, self.setup.truck_decel_mps2)
            self.lane_change_mode(vid, member=False)
        if self.setup.gui and not self._tracking:
            wanted = self.setup.gui_track
            if not wanted or wanted == vid:
                api.gui.trackVehicle(VIEW_ID, vid)
                self._tracking = vid

    def _leave(self, vid: str) -> None:
        self.present.remove(vid)
        tables = (self.routes, self._lc_mode, self._ignored, self._colors, self._last_pos)
        for table in (*tables, self._top_speed, self._speed_factor, self._accel):
            table.pop(vid, None)

    # --- reading --------------------------------------------------------------------------

    def snapshot(self) -> dict[str, FleetSnapshot]:
        tc, results, api = self._tc, self._results, self.api
        out = {}
        for vid in self.present:
            r = results[vid]
            edge = r[tc.VAR_ROAD_ID]
            route = self.routes[vid]
            plan = self._plans[route]
            pos = plan.position_m(edge, r[tc.VAR_LANEPOSITION])
            if math.isfinite(pos):
                self._last_pos[vid] = pos
            else:  # an internal edge the plan does not list: where it was a step ago
                pos = self._last_pos.get(vid, 0.0)
            leader = r[tc.VAR_LEADER]
            leader_id, gap, speed, decel = "", math.nan, math.nan, math.nan
            if leader and leader[0]:
                leader_id = leader[0]
                gap = leader[1] + self._min_gap[vid]  # getLeader's gap leaves out the minGap
                other = results.get(leader_id)
                if other is not None:
                    speed = other[tc.VAR_SPEED]
                    decel = self._decel[leader_id]
                else:
                    speed = api.vehicle.getSpeed(leader_id)
                    known = self._decel.get(leader_id)
                    if known is None:
                        known = self._decel[leader_id] = api.vehicle.getDecel(leader_id)
                    decel = known
            x, y = r[tc.VAR_POSITION][:2]
            signal_id, signal_m, signal_state = "", math.inf, ""
            if self.read_signals:
                # A compound value: libsumo's subscriptions do not decode it, the getter does.
                upcoming = api.vehicle.getNextTLS(vid)
                if upcoming:
                    tls, link, signal_m, signal_state = upcoming[0]
                    signal_id = f"{tls}:{link}"
            out[vid] = FleetSnapshot(
                vid,
                edge,
                r[tc.VAR_LANE_INDEX],
                pos,
                r[tc.VAR_SPEED],
                r[tc.VAR_ACCELERATION],
                x,
                y,
                leader_id,
                gap,
                speed,
                decel,
                r[tc.VAR_ROUTE_INDEX],
                plan.lane_end_m(r[tc.VAR_LANE_ID], pos),
                signal_id,
                signal_m,
                signal_state,
            )
        return out

    def shared_route_m(self, ahead: str, behind: str) -> float:
        """How far ``ahead`` and ``behind`` still drive on the same edges, from where ``ahead``
        is [m] (0 once their routes have parted)."""
        route_a, route_b = self.routes[ahead], self.routes[behind]
        ra, rb = self._results[ahead], self._results[behind]
        tc = self._tc
        ia, ib = ra[tc.VAR_ROUTE_INDEX], rb[tc.VAR_ROUTE_INDEX]
        if ia < 0 or ib < 0:
            return math.inf  # on a junction: decided again a step later
        edge = route_a[ia]
        try:
            j = route_b.index(edge, ib)
        except ValueError:
            return 0.0
        last = ia
        while last + 1 < len(route_a) and j + 1 < len(route_b):
            if route_a[last + 1] != route_b[j + 1]:
                break
            last, j = last + 1, j + 1
        plan = self._plans[route_a]
        here = plan.position_m(ra[tc.VAR_ROAD_ID], ra[tc.VAR_LANEPOSITION])
        return max(0.0, self._ends[route_a][route_a[last]] - here)

    # --- acting ---------------------------------------------------------------------------

    def lane_change_mode(self, vid: str, member: bool) -> None:
        mode = LANE_CHANGE_MODE_FLEET_MEMBER if member else LANE_CHANGE_MODE_FLEET_FREE
        if self._lc_mode.get(vid) != mode:
            self.api.vehicle.setLaneChangeMode(vid, mode)
            self._lc_mode[vid] = mode

    def ignore(self, vid: str, predecessor: str) -> None:
        """SUMO's car-following check of ``vid`` ignores ``predecessor`` ("" : none)."""
        if self._ignored.get(vid, "") != predecessor:
            self.api.vehicle.setParameter(vid, "carFollowModel.ignoreIDs", predecessor)
            self._ignored[vid] = predecessor

    def color(self, vid: str, platoon_id: int | None) -> None:
        """Colour ``vid`` by its platoon (None: solo), in sumo-gui only."""
        if not self.setup.gui:
            return
        rgb = SOLO_COLOR if platoon_id is None else PLATOON_COLORS[platoon_id % len(PLATOON_COLORS)]
        if self._colors.get(vid) != rgb:
            self.api.vehicle.setColor(vid, (*rgb, 255))
            self._colors[vid] = rgb

    def release(self, vid: str) -> None:
        """SUMO drives the truck from the next step (its lane ends: SUMO's lane-change model
        adapts the speed to the gap it merges into), with its vType's acceleration."""
        self.api.vehicle.setSpeed(vid, -1.0)
        self.api.vehicle.setAccel(vid, self._accel[vid])
        if self.setup.own_signals:
            self.api.vehicle.setSpeedMode(vid, SPEED_MODE_CONTROLLED)  # SUMO stops it at lights

    def take_over(self, vid: str) -> None:
        """The step loop drives the truck again (after ``release``)."""
        self.api.vehicle.setAccel(vid, CONTROLLED_TRUCK_ACCEL_CAP_MPS2)
        if self.setup.own_signals:
            self.api.vehicle.setSpeedMode(vid, self._speed_mode)

    def command(self, speeds_mps: Mapping[str, float]) -> None:
        set_speed = self.api.vehicle.setSpeed
        for vid, speed in speeds_mps.items():
            set_speed(vid, speed)

    def advance(self) -> None:
        """One SUMO step; afterwards ``entered`` and ``left`` list the trucks that departed and
        arrived in it."""
        api = self.api
        api.simulationStep()
        if self._screenshots is not None:
            self._screenshots.update(self.time_s())
        for collision in api.simulation.getCollisions():
            pair = (collision.collider, collision.victim)
            if pair not in self._collision_pairs:
                self._collision_pairs.add(pair)
                if pair[0] in self.routes or pair[1] in self.routes:
                    self.collisions += 1
                    involved = pair[0] if pair[0] in self.routes else pair[1]
                    self._incidents.append((involved, "collision", f"{pair[0]} hit {pair[1]}"))
        for vid in api.simulation.getStartingTeleportIDList():
            if vid in self.routes:
                self.teleports += 1
                self._incidents.append((vid, "teleport", "SUMO teleported the vehicle"))
        self.left = [v for v in api.simulation.getArrivedIDList() if v in self.routes]
        for vid in self.left:
            self._leave(vid)
        # simpla (a step listener) may already have switched a new truck to a mode vType.
        self.entered = [
            v
            for v in api.simulation.getDepartedIDList()
            if api.vehicle.getTypeID(v).split(SIMPLA_MODE_MARK)[0] in self._types
        ]
        for vid in self.entered:
            self._enter(vid)
        self._results = api.vehicle.getAllSubscriptionResults()

    def take_incidents(self) -> list[tuple[str, str, str]]:
        incidents, self._incidents = self._incidents, []
        return incidents

    def vehicle_count(self) -> int:
        """Vehicles in the network now, traffic included."""
        return self.api.vehicle.getIDCount()

    def close(self) -> None:
        with contextlib.suppress(*sumo_api_errors(), OSError):
            self.api.close()


def read_platoon_vtypes(text: str) -> tuple[str, ...]:
    """``--platoon-vtypes A,B`` as a tuple; ``InputError`` for an empty name."""
    names = tuple(t.strip() for t in text.split(","))
    if not names or any(not t for t in names):
        raise InputError(f"--platoon-vtypes: {text!r} is not a comma-separated list of vType ids")
    return names
