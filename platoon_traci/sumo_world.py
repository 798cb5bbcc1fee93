"""The SUMO world: the only module that calls libsumo (or TraCI, for sumo-gui and for a SUMO that
someone else started).

SUMO owns the network, the positions and the background traffic. The HDV drives the cycle speed
with SUMO's own checks on (it yields to traffic) and changes lanes where the platoon's lane plan
says, when SUMO finds it safe. Controlled trucks receive their plant's speed every step; SUMO's
checks that stay on for them (speed mode 25) are its safe speed toward vehicles outside the
platoon (its car-following model ignores the platoon's own vehicles, which the safety layer of the
step loop handles with their V2V data), right of way at junctions and red lights; its limits on
acceleration and deceleration are off (the truck plant owns those). Their lane changes come only
from the platoon's lane coordinator.

Per-step state is read with one variable subscription per platoon vehicle.

Vehicle ids. The platoon's vehicles are ``hdv``, ``truck0``, ... in every record, event and
output; SUMO knows them as ``SumoSetup.vehicle_id_prefix`` + that name (``platoon.truck0`` by
default), so that they do not collide with a vehicle of the user's demand
(:func:`check_vehicle_ids` refuses a prefix that does). The world translates every id it reads
from SUMO (leaders, neighbours, collisions, teleports; the SSM device's output with
:meth:`SumoWorld.internal_name`); a vehicle of the demand whose SUMO id is one of the
platoon's names is reported as ``demand:<its id>``.

Three ways to run SUMO. ``libsumo`` (the default: SUMO inside this process), ``sumo-gui`` through
TraCI (``SumoSetup.gui``), or attached as a TraCI client to a SUMO that a user or a co-simulator
started (``SumoSetup.traci_address``). That SUMO must have been started with the options and the
platoon's route file of :func:`sumo_arguments` (``SumoLaunch.arguments``), plus
``--remote-port``; the world checks what must agree (step length, begin time, the route's edges,
the platoon's vehicles) and refuses a mismatch. Closing an attached world closes only its TraCI
connection: SUMO ends when its last client has closed (SUMO's rule), so a co-simulator that is
still connected keeps its simulation.
"""

from __future__ import annotations

import contextlib
import math
import os
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ElementTree
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from platoon_traci import sumo_messages
from platoon_traci.cycle import InputError
from platoon_traci.network import RoutePlan
from platoon_traci.scenario import GuiParams, SumoCarFollowing
from platoon_traci.spat import SpatReader
from platoon_traci.ssm import SsmParams, ssm_param_elements
from platoon_traci.sumo_messages import Captured, capturing_stderr
from platoon_traci.world import HDV_DECEL_MPS2, Neighbor, SideView, VehicleSnapshot

HDV_TYPE = "platoon_hdv"
TRUCK_TYPE = "platoon_truck"
ROUTE_PREFIX = "platoon_traci_route"
LEADER_LOOKAHEAD_M = 500.0
"""How far ahead a platoon vehicle looks for the vehicle in front of it [m]."""
TRUCK_MIN_GAP_M = 1.0
"""SUMO minGap of the trucks [m] (``SumoSetup.truck_min_gap_m`` by default): used by SUMO's own
car-following (``sumo`` strategy) and lane-change checks, and added back to getLeader's gap."""
HDV_MIN_GAP_M = 2.5
"""SUMO minGap of the HDV [m] (SUMO's default)."""

SPEED_MODE_CONTROLLED = 0b011001
"""Bits on: 0 safe speed (toward vehicles the car-following model does not ignore, lane ends),
3 right of way at junctions, 4 brake for red lights; off: 1-2 acceleration and deceleration
limits (the plant's), 5 set means disregard right of way inside junctions (kept clear)."""
SPEED_MODE_OWN_SIGNALS = 0b001001
"""``SPEED_MODE_CONTROLLED`` without bit 4: the trucks' own safety layer stops them at red
lights (``SumoSetup.own_signals``)."""
LANE_CHANGE_MODE_COORDINATED = 0
"""Controlled trucks change lanes only when the coordinator asks, immediately (it checked that
the target lane is free)."""
LANE_CHANGE_MODE_HDV = 0b10_00_00_00_00
"""The HDV changes lanes only where the platoon's lane plan asks (SUMO's own strategy would pick
other lanes), when SUMO finds the gaps safe (it adapts the HDV's speed to them)."""
LANE_CHANGE_MODE_SUMO_CHECKED = LANE_CHANGE_MODE_HDV
"""A controlled truck near the end of its lane: it changes when SUMO finds the gaps safe, and
SUMO adapts its speed to a gap (as it merges its own vehicles there)."""
LANE_CHANGE_MODE_SUMO_DRIVEN = LANE_CHANGE_MODE_HDV
"""Trucks driven by SUMO's models (``sumo``, ``acc``, ``cacc``): as the HDV, only where the
platoon's lane plan asks, when SUMO finds the gaps safe (with SUMO's strategic changes as well,
the two would undo each other's changes, hundreds of times on the motorway)."""
CONTROLLED_TRUCK_ACCEL_CAP_MPS2 = 10.0
"""SUMO accel of controlled trucks [m/s^2], above any acceleration the plant reaches (|u| <= 4)."""
LANE_CHANGE_DURATION_S = 1.0
"""How long a lane-change request stays active [s]."""


FOREIGN_MARK = "demand:"
"""Put before the id of a demand vehicle whose SUMO id is one of the platoon's internal names."""
DEMAND_ELEMENTS = ("vehicle", "trip", "person", "container")
"""Demand elements whose ``id`` is the id of one simulated object."""
FLOW_ELEMENTS = ("flow", "personFlow", "containerFlow")
"""Demand elements whose objects SUMO names ``<flow id>.<n>``."""
ATTACH_RETRIES = 10
"""Connection attempts to a running SUMO, one second apart (it may still be loading)."""
INSERTION_TOLERANCE_M = 2e-3
"""How far an attached SUMO may have inserted a platoon vehicle from its position [m]."""
BEGIN_TOLERANCE_S = 5e-4
"""Half of SUMO's time resolution (1 ms): times closer than this are equal [s]."""


def sumo_api_errors() -> tuple[type[Exception], ...]:
    """The exceptions libsumo and TraCI raise for what SUMO refuses (a bad file, an unknown id,
    a lost connection): libsumo's and traci's ``TraCIException`` and ``FatalTraCIError``."""
    import libsumo
    import traci.exceptions

    return tuple(
        {
            libsumo.TraCIException,
            libsumo.FatalTraCIError,
            traci.exceptions.TraCIException,
            traci.exceptions.FatalTraCIError,
        }
    )


def sumo_binary(gui: bool = False) -> str:
    """The ``sumo`` (or ``sumo-gui``) binary of the eclipse-sumo wheel, else the one on PATH."""
    import sumo  # type: ignore[import-untyped]  # the eclipse-sumo wheel: binaries without a system install

    name = "sumo-gui" if gui else "sumo"
    candidate = Path(sumo.SUMO_HOME) / "bin" / name
    return str(candidate) if candidate.exists() else (shutil.which(name) or name)


@dataclass(frozen=True)
class PlatoonVehicle:
    """How one platoon vehicle enters the simulation."""

    vehicle_id: str
    """Its name in the records (``hdv``, ``truck0``, ...); SUMO's id adds the setup's prefix."""
    length_m: float
    route_position_m: float
    """Front-bumper route position at insertion [m]."""
    lane_index: int | None
    """Insertion lane on its edge; None: the plan's lane there."""


@dataclass(frozen=True)
class SumoSetup:
    """Everything SUMO is started with."""

    network_path: str
    route_paths: tuple[str, ...]
    additional_paths: tuple[str, ...]
    step_length_s: float
    begin_s: float
    seed: int
    gui: bool
    gui_view: GuiParams
    controlled: bool
    """The trucks are driven by the step loop (else by SUMO's car-following, the ``sumo``
    strategy)."""
    truck_decel_mps2: float
    """The trucks' emergency deceleration (their SUMO decel when controlled) [m/s^2]."""
    lookahead_m: float
    """The lane plan's lookahead (``platoon_traci.lanes.LaneChangeParams``) [m]."""
    truck_model: SumoCarFollowing | None = None
    """SUMO's car-following model for trucks SUMO drives (None when controlled)."""
    read_signals: bool = False
    """Read the next traffic light ahead of every truck at every step (``VehicleSnapshot``'s
    ``signal_*``)."""
    truck_min_gap_m: float = TRUCK_MIN_GAP_M
    """SUMO minGap of the trucks [m]: the gap SUMO's own checks keep at standstill."""
    truck_reaction_s: float | None = None
    """The controlled trucks' SUMO tau, the reaction time SUMO's own checks (its safe speed
    toward traffic, the gaps of the lane changes it executes) assume [s]; None: one step (the
    safety layer acts at every step)."""
    ssm_file: str = ""
    """Where the trucks' SSM devices write their conflicts (``platoon_traci.ssm``, complete once
    the simulation is closed); "": no device."""
    ssm: SsmParams | None = None
    """The SSM devices' thresholds (None: SUMO's)."""
    own_signals: bool = False
    """The controlled trucks' controllers and safety layer stop them at red lights
    (``SignalParams.knowledge``): SUMO's own red-light check is off for them (speed mode
    ``SPEED_MODE_OWN_SIGNALS``), so that one owner decides."""
    vehicle_id_prefix: str = ""
    """Put before the platoon's names (``hdv``, ``truck0``, ...) to make the ids SUMO knows them
    by (``ScenarioParams.vehicle_id_prefix``, checked with :func:`check_vehicle_ids`)."""
    traci_address: str = ""
    """``HOST:PORT`` of a running SUMO to attach to as a TraCI client (started with
    :func:`sumo_arguments`); "": start SUMO here (libsumo, or sumo-gui through TraCI)."""
    traci_order: int = 1
    """This client's TraCI order (``setOrder``) when attached: with several clients, SUMO runs
    a step once every client has asked for it, their commands in this order."""

    def sumo_id(self, name: str) -> str:
        """The SUMO id of the platoon vehicle called ``name`` in the records."""
        return f"{self.vehicle_id_prefix}{name}"


# --- the demand's ids --------------------------------------------------------------------------


@dataclass(frozen=True)
class DemandIds:
    """The ids of what a route or additional file makes SUMO simulate."""

    objects: dict[str, str]
    """Vehicles, trips, persons and containers: id -> where (``file: <element>``)."""
    flows: dict[str, str]
    """Flows (of vehicles, persons, containers), whose objects are ``<flow id>.<n>``: flow id ->
    where."""

    def clash(self, sumo_id: str) -> str:
        """Where the demand has an object of id ``sumo_id``; "" when it has none."""
        if sumo_id in self.objects:
            return self.objects[sumo_id]
        flow, dot, number = sumo_id.rpartition(".")
        if dot and number.isdigit() and flow in self.flows:
            return self.flows[flow]
        return ""


def read_demand_ids(paths: Iterable[str]) -> DemandIds:
    """The ids of the vehicles, trips, persons, containers and flows in route or additional files.

    A file that cannot be read or parsed contributes the ids before the fault: SUMO refuses it
    when it loads it, with a message naming the file and the position (``sumo_messages``).
    """
    import sumolib

    objects: dict[str, str] = {}
    flows: dict[str, str] = {}
    names = DEMAND_ELEMENTS + FLOW_ELEMENTS
    for path in paths:
        # Left to SUMO: not readable, not XML, not UTF-8, a cut-short gzip.
        with contextlib.suppress(OSError, ElementTree.ParseError, UnicodeDecodeError, EOFError):
            for element in sumolib.xml.parse(path, names, {name: ["id"] for name in names}):
                if element.id is not None:
                    found = flows if element.name in FLOW_ELEMENTS else objects
                    found.setdefault(element.id, f"{path}: <{element.name}>")
    return DemandIds(objects, flows)


def check_vehicle_ids(prefix: str, names: Sequence[str], demand: DemandIds) -> None:
    """Refuse a prefix under which a platoon vehicle's SUMO id is already in the demand (SUMO
    would refuse the second vehicle of that id).

    Parameters
    ----------
    prefix
        ``ScenarioParams.vehicle_id_prefix``.
    names
        The platoon's names (``hdv``, ``truck0``, ...).
    demand
        The ids of the demand SUMO loads besides the platoon (:func:`read_demand_ids`).

    Raises
    ------
    InputError
        One line naming the id, where the demand has it, and what to do.
    """
    for name in names:
        where = demand.clash(prefix + name)
        if where:
            raise InputError(
                f"the platoon's vehicle id {prefix + name!r} is already in the demand "
                f"({where}): choose another --vehicle-id-prefix than {prefix!r}"
            )


# --- SUMO's command line ---------------------------------------------------------------------


def _edge_at(plan: RoutePlan, route_position_m: float) -> tuple[int, float]:
    """Index of the route edge holding ``route_position_m`` and the lane position there."""
    for k in range(len(plan.edges) - 1, -1, -1):
        start = plan.edge_start_m[plan.edges[k]]
        if route_position_m >= start:
            length = plan.edge_lanes[plan.edges[k]][0].length_m
            return k, min(route_position_m - start, length)
    return 0, route_position_m


def platoon_routes(setup: SumoSetup, plan: RoutePlan, vehicles: Sequence[PlatoonVehicle]) -> str:
    """A route file with the platoon's vehicle types and vehicles.

    Loading the platoon from a file lets it be inserted exactly where it is asked to be
    (``insertionChecks="none"`` on these vehicles only), while every other vehicle keeps
    SUMO's insertion checks. The types spell out SUMO's default type (``DEFAULT_VEHTYPE``)
    where nothing else is asked: a vClass alone would bring its own defaults.
    """
    common = 'sigma="0.5" speedFactor="1" speedDev="0"'
    truck_length = vehicles[1].length_m if len(vehicles) > 1 else 16.5
    if setup.controlled:
        # What SUMO's checks assume about a controlled truck: it brakes as hard as its
        # brakes allow, and it reacts within one step (its safety layer runs every step),
        # or within the safe-gap model's reaction time toward traffic (the road model).
        # Its acceleration is the plant's: SUMO's cap (applied with the safe-speed check
        # on) is lifted above anything the plant commands.
        b = setup.truck_decel_mps2
        tau = setup.step_length_s if setup.truck_reaction_s is None else setup.truck_reaction_s
        truck_dynamics = (
            f'accel="{CONTROLLED_TRUCK_ACCEL_CAP_MPS2:g}" decel="{b:g}" '
            f'emergencyDecel="{b:g}" apparentDecel="{b:g}" tau="{tau:g}" '
            'carFollowModel="Krauss"'
        )
    else:
        model = setup.truck_model or SumoCarFollowing("Krauss", 1.0)
        attributes = " ".join(f'{k}="{v}"' for k, v in model.vtype_attributes().items())
        truck_dynamics = f'accel="2.6" decel="4.5" emergencyDecel="9" {attributes}'
    lines = [
        "<routes>",
        f'  <vType id="{HDV_TYPE}" vClass="passenger" length="{vehicles[0].length_m:g}" '
        f'minGap="{HDV_MIN_GAP_M:g}" accel="5" decel="{HDV_DECEL_MPS2:g}" '
        'carFollowModel="Krauss" '
        f'emergencyDecel="9" tau="1" maxSpeed="60" color="{ROLE_COLORS["hdv"]}" {common}/>',
        f'  <vType id="{TRUCK_TYPE}" vClass="truck" guiShape="truck/semitrailer" '
        f'length="{truck_length:g}" minGap="{setup.truck_min_gap_m:g}" width="2.55" '
        f'maxSpeed="40" color="{ROLE_COLORS["follower"]}" {truck_dynamics} {common}'
        + (
            f">\n{ssm_param_elements(setup.ssm_file, setup.ssm, indent='    ')}  </vType>"
            if setup.ssm_file
            else "/>"
        ),
    ]
    routes: dict[int, str] = {}
    for i, vehicle in enumerate(vehicles):
        edge_index, lane_position = _edge_at(plan, vehicle.route_position_m)
        if edge_index not in routes:
            routes[edge_index] = f"{ROUTE_PREFIX}_{edge_index}"
            edges = " ".join(plan.edges[edge_index:])
            lines.append(f'  <route id="{routes[edge_index]}" edges="{edges}"/>')
        edge_id = plan.edges[edge_index]
        lane = vehicle.lane_index
        if lane is None:
            lane = plan.target_index(edge_id, lane_position, setup.lookahead_m)
        lanes = plan.edge_lanes[edge_id]
        if lane is None or not 0 <= lane < len(lanes) or not lanes[lane].usable:
            raise InputError(f"edge {edge_id!r} has no lane {lane} for the platoon (choose --lane)")
        color = f' color="{ROLE_COLORS["leader"]}"' if i == 1 else ""
        lines.append(
            f"  <vehicle id={quoteattr(setup.sumo_id(vehicle.vehicle_id))}"
            f' type="{HDV_TYPE if i == 0 else TRUCK_TYPE}"'
            f' route="{routes[edge_index]}" depart="{setup.begin_s:g}" departLane="{lane}"'
            f' departPos="{lane_position:.3f}" departSpeed="0" insertionChecks="none"{color}/>'
        )
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def sumo_arguments(
    setup: SumoSetup,
    plan: RoutePlan,
    vehicles: Sequence[PlatoonVehicle],
    platoon_file: str | os.PathLike[str],
    log_path: str | os.PathLike[str] | None = None,
) -> list[str]:
    """SUMO's command-line options for this world (without the binary), and the platoon's route
    file written to ``platoon_file``.

    The world starts SUMO with exactly these (plus sumo-gui's window options). To attach to a
    SUMO of one's own (``SumoSetup.traci_address``), start ``sumo`` with them and
    ``--remote-port PORT`` (``--num-clients N`` for several clients); a co-simulator's SUMO needs
    the same options and the platoon's route file first among its route files.
    """
    arguments = common_sumo_options(
        setup.network_path, setup.step_length_s, setup.begin_s, setup.seed
    )
    Path(platoon_file).write_text(platoon_routes(setup, plan, vehicles))
    # The platoon's file first: its vehicles are inserted before any other at the start.
    arguments += ["--route-files", ",".join([str(platoon_file), *setup.route_paths])]
    if setup.additional_paths:
        arguments += ["--additional-files", ",".join(setup.additional_paths)]
    if log_path is not None:
        arguments += ["--log", str(log_path)]
    return arguments


def common_sumo_options(network_path: str, step_length_s: float, begin_s: float, seed: int):
    """The options every SUMO of this project starts with (without route files): ballistic
    steps, collisions reported and never resolved by teleports, eager insertion, quiet logs."""
    return [
        "--net-file",
        network_path,
        "--step-length",
        f"{step_length_s:g}",
        "--begin",
        f"{begin_s:g}",
        "--step-method.ballistic",
        "true",
        "--seed",
        str(seed),
        "--collision.action",
        "warn",
        "--collision.mingap-factor",
        "0",
        "--time-to-teleport",
        "-1",
        # US rules: lane 0 may pass slower traffic on the left (SUMO's default forbids
        # it above 60 km/h, which would slow the HDV and SUMO-driven trucks).
        "--lanechange.overtake-right",
        "true",
        # Insert each vehicle that fits, not only until the first one on an edge does not.
        "--eager-insert",
        "true",
        "--no-step-log",
        "true",
        "--duration-log.disable",
        "true",
        "--no-warnings",
        "true",
    ]


def start_sumo(api, command: list[str], gui: bool, view: GuiParams, step_length_s: float) -> None:
    """Start ``command`` (the binary and its options) with ``api`` (libsumo, or traci for
    sumo-gui, whose window options are added here); ``InputError`` in one line when SUMO
    refuses the files. What SUMO says on a successful start still reaches stderr."""
    if gui:
        delay = 1000.0 * step_length_s if view.delay_ms is None else view.delay_ms
        width, height = view.window_size
        command = [*command, "--start", "true", "--quit-on-end", "true", "--delay", f"{delay:g}"]
        command += ["--window-size", f"{width},{height}"]
    # libsumo writes its load errors to stderr as well: one line from both (sumo-gui, a
    # process of its own that outlives the start, keeps the terminal's stderr).
    capture = contextlib.nullcontext(Captured()) if gui else capturing_stderr()
    refusals: tuple[type[BaseException], ...] = (*sumo_api_errors(), OSError)
    try:
        with capture as sumo_stderr:
            api.start(command)
    except refusals as exc:  # SUMO refused the files; no sumo-gui
        message = sumo_messages.one_line(exc, sumo_stderr.text)
        raise InputError(f"SUMO could not load the scenario: {message}") from None
    if sumo_stderr.text:
        sys.stderr.write(sumo_stderr.text)


@dataclass(frozen=True)
class SumoLaunch:
    """What a SUMO world is made of, before SUMO runs (``run.make_world(..., connect=False)``)."""

    setup: SumoSetup
    plan: RoutePlan
    vehicles: tuple[PlatoonVehicle, ...]

    def arguments(self, platoon_file: str | os.PathLike[str]) -> list[str]:
        """:func:`sumo_arguments`: SUMO's options, the platoon's route file written."""
        return sumo_arguments(self.setup, self.plan, self.vehicles, platoon_file)

    def command(self, platoon_file: str | os.PathLike[str]) -> list[str]:
        """The ``sumo`` binary and :meth:`arguments`."""
        return [sumo_binary(False), *self.arguments(platoon_file)]

    def start(self) -> SumoWorld:
        """The world: SUMO started (or attached to)."""
        return SumoWorld(self.setup, self.plan, self.vehicles)


def parse_traci_address(address: str) -> tuple[str, int]:
    """``HOST:PORT`` as (host, port); ``InputError`` naming the address otherwise."""
    host, colon, port = address.strip().rpartition(":")
    if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise InputError(f"TraCI address {address!r} is not HOST:PORT (e.g. localhost:8813)")
    return host.strip("[]"), int(port)


class SumoWorld:
    """One SUMO simulation with the HDV and the trucks inserted at rest."""

    def __init__(
        self,
        setup: SumoSetup,
        plan: RoutePlan,
        vehicles: Sequence[PlatoonVehicle],
        log_path: Path | None = None,
    ) -> None:
        attached = bool(setup.traci_address)
        if setup.gui and attached:
            raise InputError("--gui starts its own sumo-gui: it cannot attach to a running SUMO")
        if setup.gui and not os.environ.get("DISPLAY"):
            raise InputError("--gui needs a display (DISPLAY is not set)")
        import traci.constants as tc

        self._tc = tc
        self.setup = setup
        self.plan = plan
        self.road = plan.road
        self.route_length_m = plan.length_m
        self.step_length_s = setup.step_length_s
        self.vehicle_ids = [v.vehicle_id for v in vehicles]
        """The platoon's names in the records (``hdv``, ``truck0``, ...)."""
        self._members = set(self.vehicle_ids)
        self._sumo_ids = [setup.sumo_id(v) for v in self.vehicle_ids]
        """The same vehicles' ids in SUMO."""
        self._names = dict(zip(self._sumo_ids, self.vehicle_ids, strict=True))
        self._sumo_members = set(self._sumo_ids)
        self._lengths = [v.length_m for v in vehicles]
        self._insertion_m = [v.route_position_m for v in vehicles]
        self._min_gaps = [HDV_MIN_GAP_M] + [setup.truck_min_gap_m] * (len(vehicles) - 1)
        self._decel_cache: dict[str, float] = {}
        self._length_cache: dict[str, float] = {}
        self._lane_change_modes: dict[str, int] = {}
        """Lane-change mode of each controlled truck (the only ones whose mode changes)."""
        self._collision_pairs: set[tuple[str, str]] = set()
        self._collisions = 0
        self._teleports = 0
        self._incidents: list[tuple[str, str, str]] = []
        self._start_time = 0.0
        self._platoon_file: Path | None = None
        self._view: PlatoonView | None = None
        self._typed_parameters = True
        """TraCI encodes a subscription's parameter with its type; libsumo takes the value."""
        if attached:
            self.api = self._attach()
        else:
            self.api = self._start(vehicles, log_path)
        try:
            self._insert_platoon()
        except BaseException:
            self.close()
            raise

    # --- set-up ---------------------------------------------------------------------------

    def _start(self, vehicles: Sequence[PlatoonVehicle], log_path: Path | None):
        """SUMO started here: libsumo, or sumo-gui through TraCI."""
        setup = self.setup
        if setup.gui:
            import traci as api
        else:
            import libsumo as api

            self._typed_parameters = False
        platoon_file = tempfile.NamedTemporaryFile(
            "w", prefix="platoon-", suffix=".rou.xml", delete=False
        )
        platoon_file.close()
        self._platoon_file = Path(platoon_file.name)
        try:
            command = [sumo_binary(setup.gui)]
            command += sumo_arguments(setup, self.plan, vehicles, self._platoon_file, log_path)
        except BaseException:
            self._platoon_file.unlink(missing_ok=True)
            raise
        try:
            start_sumo(api, command, setup.gui, setup.gui_view, setup.step_length_s)
        except BaseException:
            self._platoon_file.unlink(missing_ok=True)
            raise
        return api

    def _attach(self):
        """A TraCI connection to the SUMO at ``traci_address``, checked against the setup."""
        import traci

        setup = self.setup
        host, port = parse_traci_address(setup.traci_address)
        where = f"SUMO at {setup.traci_address}"
        try:
            connection = traci.connect(port, numRetries=ATTACH_RETRIES, host=host)
        except sumo_api_errors() as exc:
            raise InputError(f"cannot attach to {where}: {exc}") from None
        try:
            connection.setOrder(setup.traci_order)
            self._check_attached(connection, where)
        except BaseException:
            with contextlib.suppress(*sumo_api_errors(), OSError):
                connection.close()
            raise
        return connection

    def _check_attached(self, api, where: str) -> None:
        """What a SUMO someone else started must agree on: ``InputError`` naming a mismatch."""
        setup = self.setup
        hint = "start SUMO with the options of platoon_traci.sumo_world.sumo_arguments"
        try:
            step_s = api.simulation.getDeltaT()
            time_s = api.simulation.getTime()
            edges = set(api.edge.getIDList())
            types = set(api.vehicletype.getIDList())
            loaded = set(api.simulation.getLoadedIDList()) | set(api.vehicle.getIDList())
            loaded |= set(api.simulation.getPendingVehicles())
        except sumo_api_errors() as exc:
            raise InputError(f"{where} does not answer: {exc}") from None
        if abs(step_s - setup.step_length_s) > BEGIN_TOLERANCE_S:
            raise InputError(
                f"{where} runs steps of {step_s:g} s, the scenario {setup.step_length_s:g} s "
                f"(--step-length): {hint}"
            )
        if abs(time_s - setup.begin_s) > BEGIN_TOLERANCE_S:
            raise InputError(
                f"{where} is at time {time_s:g} s, the scenario begins at {setup.begin_s:g} s "
                f"(attach before its first step, started with --begin {setup.begin_s:g})"
            )
        missing = [e for e in self.plan.edges if e not in edges]
        if missing:
            raise InputError(
                f"{where} has another network: no edge {missing[0]!r} of the route "
                f"(the scenario's network is {setup.network_path})"
            )
        absent = [t for t in (HDV_TYPE, TRUCK_TYPE) if t not in types]
        absent += [v for v in self._sumo_ids if v not in loaded]
        if absent:
            raise InputError(
                f"{where} has not loaded the platoon's route file (no {absent[0]!r}): {hint}"
            )

    def _configure_platoon(self) -> None:
        """Speed and lane-change modes of the platoon's vehicles, once SUMO has them."""
        api = self.api
        for i, vid in enumerate(self._sumo_ids):
            # speedFactor 1: the HDV drives the cycle speed exactly where the limit allows.
            api.vehicle.setSpeedFactor(vid, 1.0)
            if i > 0 and self.setup.controlled:
                own = self.setup.own_signals
                mode = SPEED_MODE_OWN_SIGNALS if own else SPEED_MODE_CONTROLLED
                api.vehicle.setSpeedMode(vid, mode)
                api.vehicle.setLaneChangeMode(vid, LANE_CHANGE_MODE_COORDINATED)
                self._lane_change_modes[vid] = LANE_CHANGE_MODE_COORDINATED
                others = " ".join(v for v in self._sumo_ids if v != vid)
                api.vehicle.setParameter(vid, "carFollowModel.ignoreIDs", others)
            elif i > 0:
                api.vehicle.setLaneChangeMode(vid, LANE_CHANGE_MODE_SUMO_DRIVEN)
            else:
                api.vehicle.setLaneChangeMode(vid, LANE_CHANGE_MODE_HDV)

    def _insert_platoon(self) -> None:
        api = self.api
        api.simulationStep()
        self._start_time = api.simulation.getTime()
        present = set(api.vehicle.getIDList())
        missing = [self._names[v] for v in self._sumo_ids if v not in present]
        if missing:
            raise InputError(
                f"SUMO did not insert {', '.join(missing)} at the requested positions "
                f"(is the lane blocked?)"
            )
        self._configure_platoon()
        tc = self._tc
        variables = [
            tc.VAR_ROAD_ID,
            tc.VAR_LANE_ID,
            tc.VAR_LANE_INDEX,
            tc.VAR_LANEPOSITION,
            tc.VAR_SPEED,
            tc.VAR_ACCELERATION,
            tc.VAR_POSITION,
            tc.VAR_LEADER,
        ]
        lookahead = ("d", LEADER_LOOKAHEAD_M) if self._typed_parameters else LEADER_LOOKAHEAD_M
        for vid in self._sumo_ids:
            api.vehicle.subscribe(vid, variables, parameters={tc.VAR_LEADER: lookahead})
        self._results = self._by_name(api.vehicle.getAllSubscriptionResults())
        if self.setup.traci_address:
            self._check_insertion()
        if self.setup.gui:
            self._view = PlatoonView(api, self.setup, self.vehicle_ids, self._sumo_ids)

    def _by_name(self, results: dict) -> dict:
        """Subscription results keyed by the platoon's names (another client's are left out)."""
        return {name: results[vid] for vid, name in self._names.items() if vid in results}

    def _check_insertion(self) -> None:
        """An attached SUMO loaded the platoon's route file of this scenario: its vehicles
        stand where this scenario puts them (the file rounds positions to the millimetre)."""
        tc = self._tc
        for name, expected in zip(self.vehicle_ids, self._insertion_m, strict=True):
            r = self._results[name]
            here = self.plan.position_m(r[tc.VAR_ROAD_ID], r[tc.VAR_LANEPOSITION])
            if not abs(here - expected) <= INSERTION_TOLERANCE_M:
                raise InputError(
                    f"SUMO at {self.setup.traci_address} inserted {name} at {here:.3f} m of the "
                    f"route, this scenario at {expected:.3f} m: start SUMO with the platoon's "
                    "route file of this scenario (sumo_arguments)"
                )

    # --- reading --------------------------------------------------------------------------

    def internal_name(self, sumo_id: str) -> str:
        """The name in the records of the vehicle SUMO calls ``sumo_id``: a platoon vehicle's
        (``hdv``, ``truck0``, ...), a demand vehicle's own id, or ``demand:<id>`` where that id
        is one of the platoon's names."""
        name = self._names.get(sumo_id)
        if name is not None:
            return name
        return f"{FOREIGN_MARK}{sumo_id}" if sumo_id in self._members else sumo_id

    def time_s(self) -> float:
        return self.api.simulation.getTime() - self._start_time

    @property
    def start_time_s(self) -> float:
        """SUMO's time when the platoon was inserted: the run's time 0 [s]."""
        return self._start_time

    def _decel(self, vehicle_id: str) -> float:
        decel = self._decel_cache.get(vehicle_id)
        if decel is None:
            decel = self._decel_cache[vehicle_id] = self.api.vehicle.getDecel(vehicle_id)
        return decel

    def _length(self, vehicle_id: str) -> float:
        length = self._length_cache.get(vehicle_id)
        if length is None:
            length = self._length_cache[vehicle_id] = self.api.vehicle.getLength(vehicle_id)
        return length

    def snapshot(self) -> list[VehicleSnapshot]:
        tc, plan, results = self._tc, self.plan, self._results
        lookahead = self.setup.lookahead_m
        out = []
        for i, (name, vid) in enumerate(zip(self.vehicle_ids, self._sumo_ids, strict=True)):
            r = results[name]
            edge, lane_id, lane_position = (
                r[tc.VAR_ROAD_ID],
                r[tc.VAR_LANE_ID],
                r[tc.VAR_LANEPOSITION],
            )
            pos = plan.position_m(edge, lane_position)
            leader = r[tc.VAR_LEADER]
            leader_id, leader_gap = "", math.nan
            leader_speed = leader_decel = leader_length = math.nan
            if leader and leader[0]:
                sumo_leader = leader[0]
                leader_id = self.internal_name(sumo_leader)
                # getLeader's gap excludes the follower's minGap.
                leader_gap = leader[1] + self._min_gaps[i]
                if sumo_leader in self._sumo_members:
                    leader_speed = results[leader_id][tc.VAR_SPEED]
                    leader_decel = (
                        HDV_DECEL_MPS2
                        if sumo_leader == self._sumo_ids[0]
                        else self.setup.truck_decel_mps2
                    )
                    leader_length = self._lengths[self._sumo_ids.index(sumo_leader)]
                else:
                    leader_speed = self.api.vehicle.getSpeed(sumo_leader)
                    leader_decel = self._decel(sumo_leader)
                    leader_length = self._length(sumo_leader)
            x, y = r[tc.VAR_POSITION][:2]
            signal_id, signal_m, signal_state = "", math.inf, ""
            if self.setup.read_signals:
                # A compound value: libsumo's subscriptions do not decode it, the getter does.
                upcoming = self.api.vehicle.getNextTLS(vid)
                if upcoming:
                    tls, link, signal_m, signal_state = upcoming[0]
                    signal_id = f"{tls}:{link}"
            out.append(
                VehicleSnapshot(
                    pos_m=pos,
                    speed_mps=r[tc.VAR_SPEED],
                    accel_mps2=r[tc.VAR_ACCELERATION],
                    length_m=self._lengths[i],
                    edge_id=edge,
                    lane_index=r[tc.VAR_LANE_INDEX],
                    x_m=x,
                    y_m=y,
                    leader_id=leader_id,
                    leader_gap_m=leader_gap,
                    leader_speed_mps=leader_speed,
                    leader_decel_mps2=leader_decel,
                    leader_length_m=leader_length,
                    lane_end_m=plan.lane_end_m(lane_id, pos),
                    target_lane_index=plan.target_index(edge, lane_position, lookahead),
                    signal_id=signal_id,
                    signal_m=signal_m,
                    signal_state=signal_state,
                )
            )
        return out

    def spat(self, horizon_s: float) -> SpatReader | None:
        """The SPaT of the network's lights (None where it has none or signals are not read)."""
        if not self.setup.read_signals or self.api.trafficlight.getIDCount() == 0:
            return None
        return SpatReader(self.api, horizon_s)

    def side_view(self, index: int, direction: int) -> SideView:
        """The closest vehicles ahead and behind in the lane one step to the left (+1) or
        right (-1) of platoon vehicle ``index``."""
        api, tc = self.api, self._tc
        vid = self._sumo_ids[index]
        r = self._results[self.vehicle_ids[index]]
        lanes = self.plan.edge_lanes.get(r[tc.VAR_ROAD_ID], ())
        target = r[tc.VAR_LANE_INDEX] + direction
        if not 0 <= target < len(lanes) or not lanes[target].usable:
            return SideView(False)
        side = 0 if direction > 0 else 1  # getNeighbors: bit 0 set = right
        leaders = api.vehicle.getNeighbors(vid, side | 0b010)
        followers = api.vehicle.getNeighbors(vid, side)
        leader = follower = None
        if leaders:
            other, dist = leaders[0]
            leader = Neighbor(
                self.internal_name(other),
                dist + self._min_gaps[index],
                api.vehicle.getSpeed(other),
                self._decel(other),
            )
        if followers:
            other, dist = followers[0]
            speed = api.vehicle.getSpeed(other)
            own_speed = r[tc.VAR_SPEED]
            follower = Neighbor(
                self.internal_name(other),
                dist + api.vehicle.getMinGap(other),
                speed,
                self._decel(other),
                secure_gap_m=api.vehicle.getSecureGap(
                    other, speed, own_speed, self.setup.truck_decel_mps2, vid
                ),
            )
        return SideView(True, leader, follower)

    # --- acting ---------------------------------------------------------------------------

    def change_lane(self, index: int, direction: int, sumo_checks_gaps: bool) -> None:
        vid = self._sumo_ids[index]
        if index > 0 and self.setup.controlled:
            mode = (
                LANE_CHANGE_MODE_SUMO_CHECKED if sumo_checks_gaps else LANE_CHANGE_MODE_COORDINATED
            )
            if self._lane_change_modes[vid] != mode:
                self.api.vehicle.setLaneChangeMode(vid, mode)
                self._lane_change_modes[vid] = mode
        self.api.vehicle.changeLaneRelative(vid, direction, LANE_CHANGE_DURATION_S)

    def command(self, hdv_speed_mps: float, truck_speeds_mps: Sequence[float] | None) -> None:
        vehicle = self.api.vehicle
        vehicle.setSpeed(self._sumo_ids[0], hdv_speed_mps)
        if truck_speeds_mps is not None:
            for vid, speed in zip(self._sumo_ids[1:], truck_speeds_mps, strict=True):
                vehicle.setSpeed(vid, speed)

    def advance(self) -> None:
        api = self.api
        api.simulationStep()
        for collision in api.simulation.getCollisions():
            pair = (collision.collider, collision.victim)
            if pair not in self._collision_pairs:
                self._collision_pairs.add(pair)
                self._collisions += 1
                involved = next((v for v in pair if v in self._sumo_members), pair[0])
                collider, victim = (self.internal_name(v) for v in pair)
                self._incidents.append(
                    (self.internal_name(involved), "collision", f"{collider} hit {victim}")
                )
        teleports = api.simulation.getStartingTeleportIDList()
        self._teleports += len(teleports)
        for vid in teleports:
            self._incidents.append(
                (self.internal_name(vid), "teleport", "SUMO teleported the vehicle")
            )
        self._results = self._by_name(api.vehicle.getAllSubscriptionResults())
        gone = [v for v in self.vehicle_ids if v not in self._results]
        if gone:
            raise RuntimeError(f"{', '.join(gone)} left the simulation before the run ended")
        if self._view is not None:
            self._view.update(self.time_s(), self._results, self._tc)

    def take_incidents(self) -> list[tuple[str, str, str]]:
        incidents, self._incidents = self._incidents, []
        return incidents

    @property
    def collisions(self) -> int:
        return self._collisions

    @property
    def teleports(self) -> int:
        return self._teleports

    def close(self) -> None:
        """End the simulation (libsumo, sumo-gui), or, attached, close this client's connection
        only: SUMO ends once its last client has closed, so a co-simulator still connected
        keeps its simulation (and SUMO finishes its outputs, the SSM file too, when it ends)."""
        # Already closed, or SUMO died (the connection is lost): nothing left to release.
        with contextlib.suppress(*sumo_api_errors(), OSError):
            self.api.close()
        if self._platoon_file is not None:
            self._platoon_file.unlink(missing_ok=True)


ROLE_COLORS = {"hdv": "40,200,60", "leader": "240,120,20", "follower": "30,120,220"}
"""sumo-gui colours of the platoon's vehicles by role (R,G,B); background traffic keeps its own."""
VIEW_ID = "View #0"
VIEW_MARGIN_M = 60.0
"""Road shown around the platoon in sumo-gui [m]."""
VIEW_MIN_WIDTH_M = 160.0
"""Narrowest view [m]: the HDV and four trucks at 5 m gaps span about 90 m."""


class Screenshots:
    """Screenshots of sumo-gui's view at a fixed interval of simulated time
    (``GuiParams.screenshot_every_s``; none when it is None), ``frame_0000.png``, ... in
    ``GuiParams.screenshot_dir``: for the one platoon's view and a fleet's alike."""

    def __init__(self, api, view: GuiParams) -> None:
        self.api, self.view = api, view
        self._next_shot = 0.0
        self.taken = 0
        if view.screenshot_every_s is not None:
            Path(view.screenshot_dir).mkdir(parents=True, exist_ok=True)

    def update(self, time_s: float) -> None:
        """Take the screenshot that is due at ``time_s`` [s], if one is."""
        every = self.view.screenshot_every_s
        if every is not None and time_s + 1e-9 >= self._next_shot:
            width_px, height_px = self.view.screenshot_size
            name = Path(self.view.screenshot_dir) / f"frame_{self.taken:04d}.png"
            self.api.gui.screenshot(VIEW_ID, str(name), width_px, height_px)
            self.taken += 1
            self._next_shot += every


class PlatoonView:
    """sumo-gui follows the leader, zoomed so that the HDV and every truck are in view (wider
    as they spread), and takes screenshots at a fixed interval of simulated time."""

    def __init__(
        self, api, setup: SumoSetup, vehicle_ids: Sequence[str], sumo_ids: Sequence[str]
    ) -> None:
        self.api, self.view, self.ids = api, setup.gui_view, list(vehicle_ids)
        leader = sumo_ids[1] if len(sumo_ids) > 1 else sumo_ids[0]
        api.gui.trackVehicle(VIEW_ID, leader)
        # The visible width at a reference zoom: the width scales with 1 / zoom.
        api.gui.setZoom(VIEW_ID, 100.0)
        (x0, _), (x1, _) = api.gui.getBoundary(VIEW_ID)
        self._width_at_100 = max(x1 - x0, 1.0)
        self._width = 0.0
        self.screenshots = Screenshots(api, self.view)

    def update(self, time_s: float, results: dict, tc) -> None:
        xs = [results[v][tc.VAR_POSITION][0] for v in self.ids]
        ys = [results[v][tc.VAR_POSITION][1] for v in self.ids]
        spread = max(max(xs) - min(xs), max(ys) - min(ys))
        width = max(VIEW_MIN_WIDTH_M, spread + 2.0 * VIEW_MARGIN_M)
        if abs(width - self._width) > 0.1 * self._width:  # widen or narrow by steps
            self._width = width
            self.api.gui.setZoom(VIEW_ID, 100.0 * self._width_at_100 / width)
        self.screenshots.update(time_s)
