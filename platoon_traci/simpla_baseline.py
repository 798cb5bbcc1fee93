"""SUMO's own platoon formation tool, simpla (``tools/simpla`` of SUMO; the traci wheel installs
it as the package ``simpla``), as a baseline: simpla forms platoons of the demand's trucks and
SUMO's car-following drives them.

How it is attached. simpla is a TraCI step listener written against the module ``traci``: each of
its modules calls ``traci.vehicle...`` through its own global name ``traci``. Setting
``LIBSUMO_AS_TRACI`` would make ``import traci`` return libsumo, but only if it is set before the
first ``import traci`` of the process, and for every user of traci at once (the sumo-gui path of
this project needs the real traci). :meth:`SimplaPlatoons.start` instead points simpla's modules
at the simulation the caller runs (libsumo in this process, or traci for sumo-gui), creates its
``PlatoonManager`` and registers it as a step listener of that API: it then runs at the end of
every ``api.simulationStep()``. With ``step_listener=False`` the caller steps it by hand.

What simpla does, and what matters when comparing it with the project's controllers:

- it changes vehicle types, nothing else of the dynamics: a platoon member gets the vType of its
  mode (leader, follower, catch-up, catch-up follower; :func:`write_simpla_files` writes them as
  copies of the original vType, the followers' with a shorter ``tau`` and ``minGap``) and SUMO's
  own car-following model of that vType drives it: no V2V, no feedforward of the leader's
  acceleration; a "follower" is a SUMO driver with a shorter reaction time;
- it sets every managed vehicle's speedFactor: at insertion to the vType's mean speedFactor (a
  speedFactor SUMO drew for the vehicle from ``speedDev`` is lost), in platoon modes to the mode's
  ``speed_factor_*``. Catching up and closing up rely on that factor being larger behind than in
  front, so they fail where the trucks drive at their vType's ``maxSpeed`` (a speed limiter
  above which no speedFactor lifts them): there only trucks slowed by traffic or the road's limit
  form platoons;
- it sets lane-change modes: the modes' ``lc_mode_*``, and 597 once a vehicle falls back to solo
  (simpla's fixed value: SUMO's default 1621 without sublane changes, the same unless the
  sublane model is on); followers are asked every control step to take their leader's lane;
- a mode switch waits until simpla's own safety check passes (braking distances): the platoon
  structure (:meth:`SimplaPlatoons.membership`) can be ahead of the vType a vehicle drives with
  (:meth:`SimplaPlatoons.modes`);
- gaps are the ones ``vehicle.getLeader`` reports: bumper to bumper minus the follower's
  ``minGap``; a platoon splits where a follower's gap stays above the join threshold for
  ``platoon_split_time_s``;
- it subscribes each managed vehicle to its road, lane, lane index and speed (added to any
  subscription of the caller: SUMO merges them) and unsubscribes it entirely, the caller's
  variables included, when it is stopped (:meth:`SimplaPlatoons.close`).

simpla keeps its configuration and counters in module globals: one simulation at a time per
process. :meth:`SimplaPlatoons.start` resets them, so runs one after another in one process are
independent and reproducible (platoon ids count from 0 again).
"""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ElementTree
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace
from typing import Any, ClassVar

# libsumo before simpla: importing libsumo sets SUMO_HOME, without which simpla exits at import.
import libsumo
import simpla
import simpla._config
import simpla._platoon
import simpla._platoonmanager
import simpla._pvehicle
import simpla._reporting
import simpla._utils
import traci
import traci.exceptions
from simpla._platoonmode import PlatoonMode

from platoon_traci.ssm import require_number

MODES = ("leader", "follower", "catchup", "catchupFollower")
"""simpla's platoon modes as its configuration names them (``vTypeMap``, ``lcMode``,
``speedFactor`` attributes); each controlled vType gets one vType per mode."""
ROLES = ("leader", "follower", "catchup", "solo")
"""The roles :meth:`SimplaPlatoons.membership` reports."""
CONFIG_FILE = "simpla.cfg.xml"
TYPES_FILE = "simpla_vtypes.rou.xml"
MODE_COLORS = {
    "leader": "1,0,0",
    "follower": "0,0,1",
    "catchup": "1,1,0",
    "catchupFollower": "0,1,1",
}
"""Colours of the mode vTypes (red, blue, yellow, cyan): the roles are visible in sumo-gui."""
SUMO_DEFAULT_TAU_S = 1.0
SUMO_DEFAULT_MIN_GAP_M = 2.5
"""SUMO's values of ``tau`` and ``minGap`` for a vType that does not set them (cars and trucks)."""
MAX_LC_MODE = 1023
"""simpla ignores (with a warning) a lane-change mode outside [0, 1023]."""
DEMAND_ELEMENTS = ("vehicle", "trip", "flow", "route", "person", "personFlow", "container")
"""Elements :func:`read_vtype_attributes` drops from memory as soon as they are parsed."""

_SUMO_ERRORS = tuple(
    dict.fromkeys((libsumo.TraCIException, traci.exceptions.TraCIException, traci.TraCIException))
)
"""What libsumo and traci raise for a refused command. Importing libsumo replaces
``traci.exceptions.TraCIException`` with libsumo's class while traci's connection still raises its
own (``traci.TraCIException``): simpla's ``except`` clauses get both."""
_SIMPLA_MODULES = (
    simpla,
    simpla._platoonmanager,
    simpla._pvehicle,
    simpla._reporting,
    simpla._utils,
)
"""simpla's modules that call the simulation through their global name ``traci``."""


@dataclass(frozen=True)
class SimplaParams:
    """simpla's configuration and the follower vTypes' gaps; defaults for trucks on a motorway.

    simpla ignores invalid values with a warning and keeps its own default: they are refused
    here instead. Join and split use a gap and, with ``use_headway``, a time headway as well.
    """

    control_rate_hz: float = 10.0
    """How often simpla decides per second of simulated time [1/s]; at most once per step."""
    max_vehicles: int = 10
    """Largest platoon [vehicles]: a platoon this long takes no more members."""
    max_platoon_gap_m: float = 15.0
    """A vehicle joins the platoon ahead, and a follower stays in it, below this gap [m] (the
    gap of ``vehicle.getLeader``: bumper to bumper minus the follower's minGap). With
    ``use_headway`` the threshold is the larger of this and ``max_platoon_headway_s`` x speed."""
    catchup_dist_m: float = 100.0
    """Without ``use_headway``: a vehicle closes on a platoon ahead within this gap [m]. Also how
    far beyond a vehicle of another type simpla looks for a platoon to catch up with."""
    use_headway: bool = True
    """Join, split and catch-up thresholds in time (``*_headway_s`` x speed) as well as in
    distance: a fixed gap is too short at motorway speed for a follower at its own time gap."""
    max_platoon_headway_s: float = 1.5
    """With ``use_headway``: join and split threshold in time [s]."""
    catchup_headway_s: float = 6.0
    """With ``use_headway``: a vehicle closes on a platoon ahead within this headway [s] (this
    alone: ``catchup_dist_m`` does not apply then)."""
    platoon_split_time_s: float = 3.0
    """A follower whose gap stays above the join threshold (or whose leader is not the one ahead
    of it, or is in another lane) this long leaves the platoon [s]."""
    switch_impatience_factor: float = 0.1
    """While a mode switch waits for simpla's safety check, the vehicle's speedFactor becomes
    the mode's / (1 + this x waiting time [s]) [1/s]; 0 leaves it."""
    edge_look_ahead: int = 3
    """A vehicle follows a leader whose route shares its next this many edges [edges] ..."""
    dist_look_ahead_m: float = 500.0
    """... or its next this many metres [m]."""
    lc_min_dist_m: float = 100.0
    """No lane advice to a follower closer than this to the end of its lane [m]."""
    lc_mode_leader: int = 597
    """SUMO lane-change mode of a platoon leader (simpla's default: SUMO's default 1621 without
    sublane changes)."""
    lc_mode_follower: int = 514
    """Lane-change mode of a follower: no changes of its own but strategic ones (even against
    TraCI), and simpla's advice (a TraCI request) to take the leader's lane where the gaps
    are safe."""
    lc_mode_catchup: int = 514
    """Lane-change mode of a vehicle catching up."""
    lc_mode_catchup_follower: int = 514
    """Lane-change mode of a follower in a platoon that catches up."""
    speed_factor_leader: float = 1.0
    """speedFactor of a platoon leader [-]."""
    speed_factor_follower: float = 1.1
    """speedFactor of a follower [-]: above the leader's, so that a follower closes up to its own
    time gap after joining (at equal factors it stays at the join gap and splits off again)."""
    speed_factor_catchup: float = 1.1
    """speedFactor of a vehicle catching up [-]."""
    speed_factor_catchup_follower: float = 1.2
    """speedFactor of a follower in a platoon that catches up [-]: above its leader's."""
    follower_tau_s: float = 0.6
    """``tau`` of the follower vTypes [s]: the time gap SUMO's car-following keeps (Krauss'
    reaction time, ACC's and CACC's desired time gap); 0.6 s, a 15 m gap at 25 m/s."""
    follower_min_gap_m: float = 2.0
    """``minGap`` of the follower vTypes [m]: the standstill gap."""
    verbosity: int = 1
    """simpla's messages: 0 errors only, 1 warnings (on stderr), 2-4 more and more reports (on
    stdout)."""

    def __post_init__(self) -> None:
        positive = (
            "control_rate_hz",
            "max_platoon_gap_m",
            "catchup_dist_m",
            "max_platoon_headway_s",
            "catchup_headway_s",
            "dist_look_ahead_m",
            "lc_min_dist_m",
            "speed_factor_leader",
            "speed_factor_follower",
            "speed_factor_catchup",
            "speed_factor_catchup_follower",
            "follower_tau_s",
        )
        for name in positive:
            require_number(f"SimplaParams.{name}", getattr(self, name), may_be_zero=False)
        for name in ("platoon_split_time_s", "switch_impatience_factor", "follower_min_gap_m"):
            require_number(f"SimplaParams.{name}", getattr(self, name), may_be_zero=True)
        _require_int("max_vehicles", self.max_vehicles, 2, None)
        _require_int("edge_look_ahead", self.edge_look_ahead, 1, None)
        _require_int("verbosity", self.verbosity, 0, 4)
        for name in (
            "lc_mode_leader",
            "lc_mode_follower",
            "lc_mode_catchup",
            "lc_mode_catchup_follower",
        ):
            _require_int(name, getattr(self, name), 0, MAX_LC_MODE)
        if not isinstance(self.use_headway, bool):
            raise ValueError(f"SimplaParams.use_headway must be a bool, got {self.use_headway!r}")
        _require_above("catchup_dist_m", "max_platoon_gap_m", self)
        _require_above("catchup_headway_s", "max_platoon_headway_s", self)
        _require_above(
            "speed_factor_follower", "speed_factor_leader", self, "followers could not close up"
        )
        _require_above(
            "speed_factor_catchup", "speed_factor_leader", self, "a platoon could not catch up"
        )
        _require_above(
            "speed_factor_catchup_follower",
            "speed_factor_catchup",
            self,
            "followers could not keep up with a leader catching up",
        )
        if self.use_headway and self.follower_tau_s >= self.max_platoon_headway_s:
            raise ValueError(
                f"SimplaParams.follower_tau_s ({self.follower_tau_s!r} s) must be below "
                f"max_platoon_headway_s ({self.max_platoon_headway_s!r} s): followers at their "
                "own time gap would split off"
            )


def _require_int(name: str, value: Any, low: int, high: int | None) -> None:
    if (
        isinstance(value, bool)
        or not isinstance(value, int)
        or value < low
        or (high is not None and value > high)
    ):
        span = f"in [{low}, {high}]" if high is not None else f">= {low}"
        raise ValueError(f"SimplaParams.{name} must be an integer {span}, got {value!r}")


def _require_above(name: str, other: str, params: SimplaParams, why: str = "") -> None:
    value, bound = getattr(params, name), getattr(params, other)
    if value <= bound:
        reason = f": {why}" if why else ""
        raise ValueError(
            f"SimplaParams.{name} ({value!r}) must be above {other} ({bound!r}){reason}"
        )


# --- files -----------------------------------------------------------------------------------


def mode_vtype_id(vtype_id: str, mode: str) -> str:
    """The id of ``vtype_id``'s vType for one of simpla's ``MODES`` (``fleet_truck_simpla_leader``
    ...): it contains the original id, so simpla's vehicle selector (a substring) matches it."""
    if mode not in MODES:
        raise ValueError(f"simpla mode must be one of {MODES}, got {mode!r}")
    return f"{vtype_id}_simpla_{mode}"


def read_vtype_attributes(
    route_files: str | os.PathLike[str] | Iterable[str | os.PathLike[str]], vtype_id: str
) -> dict[str, str]:
    """The attributes (but ``id``) of the first vType ``vtype_id`` in the route or additional
    files (plain or gzipped XML), as SUMO would load them.

    The mode vTypes are copies of these attributes. A vType's ``<param>`` children are not
    copied (SUMO builds a vehicle's devices from its type at insertion: a later type switch
    keeps them); car-following given as a child element (the old ``<carFollowing-...>`` form) is
    refused, since the copies would silently lose it.
    """
    if isinstance(route_files, str | os.PathLike):
        route_files = [route_files]
    for path in map(Path, route_files):
        opener = gzip.open if path.suffix == ".gz" else open
        with opener(path, "rb") as stream:
            try:
                for _, element in ElementTree.iterparse(stream, events=("end",)):
                    if element.tag == "vType" and element.get("id") == vtype_id:
                        children = {child.tag for child in element} - {"param"}
                        if children:
                            raise ValueError(
                                f"vType {vtype_id!r} in {path} has child elements "
                                f"{sorted(children)}: give its car-following as attributes"
                            )
                        return {k: v for k, v in element.attrib.items() if k != "id"}
                    if element.tag in DEMAND_ELEMENTS:
                        element.clear()
            except ElementTree.ParseError as error:
                raise ValueError(f"{path} cannot be read: {error}") from None
    names = ", ".join(str(p) for p in map(Path, route_files))
    raise ValueError(f"vType {vtype_id!r} is not defined in {names}")


def write_vtype_file(path: str | os.PathLike[str], vtypes: Mapping[str, Mapping[str, str]]) -> Path:
    """A route file of vTypes, by id with their attributes (copies of the demand's,
    :func:`read_vtype_attributes`), for SUMO to load next to the demand; returns its path."""
    routes = ElementTree.Element("routes")
    for vtype_id, attributes in vtypes.items():
        ElementTree.SubElement(routes, "vType", {"id": vtype_id, **attributes})
    path = Path(path)
    _write_xml(routes, path)
    return path


def write_simpla_files(
    folder: str | os.PathLike[str],
    vtype_ids: Sequence[str],
    params: SimplaParams,
    vtype_attributes: Mapping[str, Mapping[str, str]],
) -> tuple[Path, Path]:
    """Write simpla's configuration and the mode vTypes of the controlled ``vtype_ids``.

    ``vtype_attributes`` maps each controlled vType id to its attributes
    (:func:`read_vtype_attributes`). Returns (config path, vType route file); SUMO must load the
    route file at start-up (``--route-files`` or ``--additional-files``, next to the demand):
    simpla refuses vTypes SUMO does not know when it starts.

    Each mode vType copies the original's attributes, so length and decelerations, which simpla
    wants equal, are; the follower and catch-up follower types take ``follower_tau_s`` and
    ``follower_min_gap_m``. Refused: a follower type with a longer time gap or minGap than the
    original, and (with ``use_headway``) an original ``tau`` at or above
    ``max_platoon_headway_s``, at which a vehicle catching up (in the original's car-following)
    would never come close enough to join.
    """
    if not vtype_ids:
        raise ValueError("simpla needs at least one vType to control")
    if len(set(vtype_ids)) != len(vtype_ids):
        raise ValueError(f"vType ids repeat: {list(vtype_ids)}")
    for vtype_id in vtype_ids:
        if not vtype_id or "," in vtype_id or vtype_id != vtype_id.strip():
            raise ValueError(
                f"vType id {vtype_id!r} cannot be a simpla selector (empty, a comma or spaces)"
            )
        if vtype_id not in vtype_attributes:
            raise ValueError(f"no attributes given for vType {vtype_id!r}")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)

    types: dict[str, dict[str, str]] = {}
    for vtype_id in vtype_ids:
        original = dict(vtype_attributes[vtype_id])
        original.pop("id", None)
        _check_original(vtype_id, original, params)
        follower = {"tau": repr(params.follower_tau_s), "minGap": repr(params.follower_min_gap_m)}
        changes = {"leader": {}, "follower": follower, "catchup": {}, "catchupFollower": follower}
        for mode in MODES:
            attributes = {**original, **changes[mode], "color": MODE_COLORS[mode]}
            types[mode_vtype_id(vtype_id, mode)] = attributes
    types_path = write_vtype_file(folder / TYPES_FILE, types)

    config = ElementTree.Element("configuration")
    values = {
        "verbosity": params.verbosity,
        "controlRate": params.control_rate_hz,
        "vehicleSelectors": ",".join(vtype_ids),
        "maxVehicles": params.max_vehicles,
        "maxPlatoonGap": params.max_platoon_gap_m,
        "catchupDist": params.catchup_dist_m,
        "useHeadway": "true" if params.use_headway else "false",
        "maxPlatoonHeadway": params.max_platoon_headway_s,
        "catchupHeadway": params.catchup_headway_s,
        "switchImpatienceFactor": params.switch_impatience_factor,
        "platoonSplitTime": params.platoon_split_time_s,
        "edgeLookAhead": params.edge_look_ahead,
        "distLookAhead": params.dist_look_ahead_m,
        "lcMinDist": params.lc_min_dist_m,
    }
    for tag, value in values.items():
        # simpla reads the first attribute of each element, whatever its name.
        ElementTree.SubElement(
            config, tag, {"value": value if isinstance(value, str) else repr(value)}
        )
    lc_modes = (
        params.lc_mode_leader,
        params.lc_mode_follower,
        params.lc_mode_catchup,
        params.lc_mode_catchup_follower,
    )
    speed_factors = (
        params.speed_factor_leader,
        params.speed_factor_follower,
        params.speed_factor_catchup,
        params.speed_factor_catchup_follower,
    )
    # No "original" lane-change mode: simpla's vehicles use 597 when solo whatever it says. No
    # "original" speedFactor: solo vehicles keep their vType's.
    ElementTree.SubElement(
        config, "lcMode", {m: str(v) for m, v in zip(MODES, lc_modes, strict=True)}
    )
    ElementTree.SubElement(
        config, "speedFactor", {m: repr(v) for m, v in zip(MODES, speed_factors, strict=True)}
    )
    for vtype_id in vtype_ids:
        mapping = {mode: mode_vtype_id(vtype_id, mode) for mode in MODES}
        ElementTree.SubElement(config, "vTypeMap", {"original": vtype_id, **mapping})
    config_path = folder / CONFIG_FILE
    _write_xml(config, config_path)
    return config_path, types_path


def _check_original(vtype_id: str, original: Mapping[str, str], params: SimplaParams) -> None:
    """Refuse an original vType the mode vTypes would not make a platoon of."""
    try:
        tau = float(original.get("tau", SUMO_DEFAULT_TAU_S))
        min_gap = float(original.get("minGap", SUMO_DEFAULT_MIN_GAP_M))
    except ValueError:
        raise ValueError(f"vType {vtype_id!r}: tau and minGap must be numbers") from None
    if params.follower_tau_s > tau:
        raise ValueError(
            f"SimplaParams.follower_tau_s ({params.follower_tau_s!r} s) is above vType "
            f"{vtype_id!r}'s tau ({tau!r} s): followers would keep longer time gaps than solos"
        )
    if params.follower_min_gap_m > min_gap:
        raise ValueError(
            f"SimplaParams.follower_min_gap_m ({params.follower_min_gap_m!r} m) is above vType "
            f"{vtype_id!r}'s minGap ({min_gap!r} m): followers would stop farther back than solos"
        )
    if params.use_headway and tau >= params.max_platoon_headway_s:
        raise ValueError(
            f"vType {vtype_id!r}'s tau ({tau!r} s) must be below SimplaParams."
            f"max_platoon_headway_s ({params.max_platoon_headway_s!r} s): a truck catching up "
            "would never come close enough to join"
        )


def _write_xml(root: ElementTree.Element, path: Path) -> None:
    ElementTree.indent(root)
    ElementTree.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


# --- the platoon manager -------------------------------------------------------------------


class _SimplaApi:
    """The simulation's API as simpla's modules see it under the name ``traci``: every attribute
    of ``api``, but ``exceptions.TraCIException`` catches what libsumo and traci raise."""

    def __init__(self, api: Any) -> None:
        self._api = api
        self.exceptions = SimpleNamespace(TraCIException=_SUMO_ERRORS)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._api, name)


@dataclass(frozen=True)
class _Attached:
    api: Any
    manager: simpla._platoonmanager.PlatoonManager
    listener_id: int | None
    """The manager's step-listener id in ``api``; None: stepped by hand."""


class SimplaPlatoons:
    """simpla's platoon manager on one running simulation; at most one per process (simpla keeps
    its configuration in module globals)."""

    _current: ClassVar[SimplaPlatoons | None] = None
    """The instance simpla is attached for."""

    def __init__(self) -> None:
        self._attached: _Attached | None = None

    def __enter__(self) -> SimplaPlatoons:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def start(
        self, api: Any, config_path: str | os.PathLike[str], step_listener: bool = True
    ) -> None:
        """Attach simpla to the simulation ``api`` runs (the libsumo or traci module, already
        started with the mode vTypes of :func:`write_simpla_files` loaded) with the
        configuration at ``config_path``.

        With ``step_listener`` simpla runs at the end of every ``api.simulationStep()`` (both
        libsumo and traci call their step listeners there), which is what the project's loop
        calls. Without, the caller calls :meth:`step` once after every simulation step: when its
        loop steps SUMO another way (a traci connection object, ``simulation.step`` of traci)
        or must place simpla's decisions itself. Vehicles already in the simulation are taken
        over; simpla keeps its global state until :meth:`close`.
        """
        if SimplaPlatoons._current is not None:
            raise RuntimeError(
                "simpla is already attached to a simulation in this process: close() it first"
            )
        SimplaPlatoons._current = self
        try:
            _reset_simpla(_SimplaApi(api))
            simpla._config.load(os.fspath(config_path))
            try:
                manager = simpla._platoonmanager.PlatoonManager()
            except simpla.SimplaException as error:
                raise ValueError(f"simpla cannot start: {error}".replace("\n", " ")) from None
            listener_id = None
            if step_listener:
                listener_id = api.addStepListener(manager)
                if listener_id is None:
                    raise RuntimeError(f"{api!r} refused simpla's step listener")
            self._attached = _Attached(api, manager, listener_id)
        except BaseException:
            _reset_simpla(traci)
            SimplaPlatoons._current = None
            raise

    def step(self) -> None:
        """Run simpla for the step just simulated (only when started without a step listener):
        it reads the step's departed and arrived vehicles, so no step may be skipped."""
        attached = self._require_attached()
        if attached.listener_id is not None:
            raise RuntimeError("simpla runs as a step listener: step() would run it twice")
        attached.manager.step()

    def membership(self) -> dict[str, tuple[int, str, int]]:
        """Each managed vehicle's (platoon id, role, position) as of simpla's last decision.

        Position 0 is the platoon's first vehicle, counting back. Role: ``"follower"`` at
        position > 0; the first vehicle is ``"catchup"`` if its platoon is closing on one ahead
        (simpla's CATCHUP mode, whatever the platoon's size), else ``"solo"`` alone, else
        ``"leader"``. Platoon ids are simpla's: every vehicle starts in a platoon of its own
        (a new id), a platoon that joins the one ahead takes that one's id, one split off gets
        a new id.
        """
        attached = self._require_attached()
        result = {}
        for vehicle_id, vehicle in attached.manager._connectedVehicles.items():
            platoon = vehicle.getPlatoon()
            members = platoon.getVehicles()
            position = members.index(vehicle)
            if position > 0:
                role = "follower"
            elif platoon.getMode() == PlatoonMode.CATCHUP:
                role = "catchup"
            else:
                role = "solo" if len(members) == 1 else "leader"
            result[vehicle_id] = (platoon.getID(), role, position)
        return result

    def modes(self) -> dict[str, str]:
        """Each managed vehicle's mode as it drives now (its vType): ``"none"`` (its original
        vType), ``"leader"``, ``"follower"``, ``"catchup"`` or ``"catchup_follower"``; it lags
        :meth:`membership` while simpla's safety check holds a switch back."""
        attached = self._require_attached()
        return {
            vehicle_id: vehicle.getCurrentPlatoonMode().name.lower()
            for vehicle_id, vehicle in attached.manager._connectedVehicles.items()
        }

    def close(self) -> None:
        """Detach simpla. While the simulation is still loaded, its vehicles get their original
        vType back (and lose their variable subscriptions: simpla unsubscribes them). Then
        another simulation of the process may use simpla. Closing twice does nothing."""
        attached = self._attached
        if attached is None:
            return
        self._attached = None
        try:
            if attached.listener_id is not None:
                attached.api.removeStepListener(attached.listener_id)
            if attached.api.isLoaded():
                attached.manager.stop()
        finally:
            _reset_simpla(traci)
            SimplaPlatoons._current = None

    def _require_attached(self) -> _Attached:
        if self._attached is None:
            raise RuntimeError("simpla is not attached: call start() first")
        return self._attached


def _reset_simpla(api: Any) -> None:
    """simpla's global state as at import (configuration, messages, vType table, platoon ids),
    its modules calling ``api`` as ``traci``."""
    for module in _SIMPLA_MODULES:
        module.traci = api
    simpla._platoonmanager.TraCIException = _SUMO_ERRORS
    simpla._config.initDefaults()
    simpla._reporting.initDefaults()
    simpla._pvehicle.vTypeParameters.clear()
    for mode in PlatoonMode:
        simpla._pvehicle.WARNED_DEFAULT[mode] = False
    simpla._platoon.Platoon._nextID = 0
