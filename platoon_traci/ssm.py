"""SUMO's surrogate-safety-measures (SSM) device for chosen vehicles: switch it on, read its output.

SUMO's ``ssm`` device (``src/microsim/devices/MSDevice_SSM.cpp``, documented under
Simulation/Output/SSM_Device) follows every vehicle within ``range`` of its holder along the road
network (upstream and downstream, across junctions) as an *encounter*, and computes per step:

- TTC, time to collision [s]: for a lead/follow situation in the same lane with the follower
  faster, space gap (leader's back to follower's front) / speed difference; undefined otherwise
  (equal speeds, leader faster, vehicle in a neighbouring lane);
- DRAC, deceleration rate to avoid a crash [m/s^2]: 0.5 * speed difference^2 / space gap for the
  same situations;
- PET, post-encroachment time [s]: only for crossing and merging paths (the leading vehicle's exit
  from the conflict area to the other's entry); never for lead/follow situations.

An encounter ends ``extratime`` seconds after the foe stops being a potential conflict (out of
range, another lane, its route leaves the holder's); it is written as a ``<conflict>`` when, over
its whole span, min TTC <= the TTC threshold, max DRAC >= the DRAC threshold or PET <= the PET
threshold. Each conflict carries the extreme values over the whole encounter (``minTTC``,
``maxDRAC``, ``PET``, with time, position, encounter type and the holder's speed), ``NA`` where
a measure was never defined.

This module builds the vehicle (or vType) parameters that give the platoon's vehicles the device
(background traffic stays without it) and reads SUMO's output file into its conflicts
(``platoon_traci.safety_measures.ssm_measures`` makes the run's figures and events of them). It
does not import libsumo: the simulation code writes the parameters into its route
file, and reads the output once the simulation is closed.

What SUMO 1.28 does that the caller must know:

- the file is complete (well formed, ``</SSMLog>`` written) only once the simulation is closed
  (``libsumo.close()``); read it after that;
- times in the file are SUMO's time at the start of the step whose result they describe: a state
  TraCI reads after ``simulationStep()`` at ``getTime() == t`` is written at ``t - step length``;
- values are written with ``--precision`` decimals (2 by default: TTC to 0.01 s);
- a platoon vehicle with the device has its follower as a foe too (encounter type 3, "foe
  follows ego"): with every truck equipped, each gap appears twice, once per truck;
  ``SsmParams.exclude_conflict_types = ("foe",)`` keeps only the conflicts where the holder is
  never the one ahead (SUMO then drops every conflict that had such a type at any step, merges
  where the holder arrives first included).
"""

from __future__ import annotations

import gzip
import math
import os
import xml.etree.ElementTree as ElementTree
from collections.abc import Callable
from dataclasses import dataclass, replace
from xml.sax.saxutils import quoteattr

MEASURES = ("TTC", "DRAC", "PET")
"""The device's measures this module asks for and reads, in SUMO's names."""

ENCOUNTER_TYPES = {
    0: "NOCONFLICT_AHEAD",
    2: "FOLLOWING_FOLLOWER",
    3: "FOLLOWING_LEADER",
    4: "ON_ADJACENT_LANES",
    6: "MERGING_LEADER",
    7: "MERGING_FOLLOWER",
    8: "MERGING_ADJACENT",
    10: "CROSSING_LEADER",
    11: "CROSSING_FOLLOWER",
    12: "EGO_ENTERED_CONFLICT_AREA",
    13: "FOE_ENTERED_CONFLICT_AREA",
    14: "EGO_LEFT_CONFLICT_AREA",
    15: "FOE_LEFT_CONFLICT_AREA",
    17: "BOTH_LEFT_CONFLICT_AREA",
    18: "FOLLOWING_PASSED",
    19: "MERGING_PASSED",
    20: "ONCOMING",
    111: "COLLISION",
}
"""SUMO's encounter type codes as they appear in the output (``type`` attributes), by code. 2:
the holder (ego) follows the foe; 3: the foe follows the holder."""

EGO_BEHIND_TYPES = frozenset({2, 7, 11})
"""Encounter types in which the holder is the one behind (following, merging or crossing
after the foe): its TTC and DRAC are toward what is ahead of it."""
EGO_AHEAD_TYPES = frozenset({3, 6, 10})
"""Encounter types in which the foe is behind the holder: the TTC is the foe's toward it."""

CONFLICT_TYPE_SETS = ("ego", "foe")
"""SUMO's names for sets of types in ``device.ssm.exclude-conflict-types``: "foe" is
{3, 7, 11, 13, 15} (the foe behind or yielding), "ego" is {2, 6, 10, 12, 14}."""

_INVALID_ABOVE = 1e300
"""SUMO's placeholder for an undefined value is the largest double (``INVALID_DOUBLE``): anything
this large is no measurement."""


@dataclass(frozen=True)
class SsmParams:
    """How the SSM device is set up, and the thresholds its output is read with.

    The three device thresholds decide which encounters SUMO writes as conflicts. Defaults are
    SUMO's.
    """

    ttc_threshold_s: float = 3.0
    """An encounter whose TTC falls to or below this is a conflict [s]."""
    drac_threshold_mps2: float = 3.0
    """An encounter whose DRAC rises to or above this is a conflict [m/s^2]."""
    pet_threshold_s: float = 2.0
    """An encounter whose PET is at or below this is a conflict [s]."""
    range_m: float = 50.0
    """The device's detection range along the road network [m]: a leader is followed once its
    back is this close to the holder's front."""
    extra_time_s: float = 5.0
    """How long an encounter is still followed after the foe stopped being a potential conflict
    (``device.ssm.extratime``) [s]. Two near misses with the same foe closer in time than this
    (plus the time to leave the range) are one conflict."""
    episode_ttc_s: float = 1.5
    """TTC below which a conflict counts as an event of the run (a ``ttc`` event) [s]; 1.5 s
    is the criticality threshold SUMO's source cites (Van der Horst 1991). At most
    ``ttc_threshold_s``: SUMO writes no conflict with a larger TTC unless DRAC or PET qualify it,
    so a larger value would miss events."""
    exclude_conflict_types: tuple[str, ...] = ()
    """``device.ssm.exclude-conflict-types``: conflicts that had any of these encounter types at
    any step are not written. Codes (``ENCOUNTER_TYPES``) or "ego" / "foe"
    (``CONFLICT_TYPE_SETS``); empty: every conflict is written (SUMO's default)."""

    def __post_init__(self) -> None:
        for name in ("ttc_threshold_s", "drac_threshold_mps2", "pet_threshold_s", "range_m"):
            require_number(f"SsmParams.{name}", getattr(self, name), may_be_zero=False)
        require_number("SsmParams.extra_time_s", self.extra_time_s, may_be_zero=True)
        episode = self.episode_ttc_s
        require_number("SsmParams.episode_ttc_s", episode, may_be_zero=False)
        if episode > self.ttc_threshold_s:
            raise ValueError(
                f"SsmParams.episode_ttc_s ({episode!r} s) must be <= ttc_threshold_s "
                f"({self.ttc_threshold_s!r} s): SUMO writes no conflict above the TTC threshold"
            )
        if not isinstance(self.exclude_conflict_types, tuple):
            raise ValueError(
                "SsmParams.exclude_conflict_types must be a tuple of strings, got "
                f"{self.exclude_conflict_types!r}"
            )
        for item in self.exclude_conflict_types:
            if item not in CONFLICT_TYPE_SETS and not (
                isinstance(item, str)
                and item.isascii()
                and item.isdigit()
                and int(item) in ENCOUNTER_TYPES
            ):
                raise ValueError(
                    f"SsmParams.exclude_conflict_types: {item!r} is neither 'ego', 'foe' nor "
                    f"one of SUMO's encounter type codes {sorted(ENCOUNTER_TYPES)}"
                )

    def thresholds(self) -> dict[str, float]:
        """The thresholds and the device's range and extra time, JSON-ready (units in keys)."""
        return {
            "ttc_s": float(self.ttc_threshold_s),
            "drac_mps2": float(self.drac_threshold_mps2),
            "pet_s": float(self.pet_threshold_s),
            "range_m": float(self.range_m),
            "extra_time_s": float(self.extra_time_s),
            "episode_ttc_s": float(self.episode_ttc_s),
        }


# --- switching the device on ---------------------------------------------------------------


def ssm_device_params(
    output_path: str | os.PathLike[str], params: SsmParams | None = None
) -> tuple[tuple[str, str], ...]:
    """The generic parameters that give a vehicle (or every vehicle of a vType) the SSM device.

    They must be in the vehicle's or vType's definition when SUMO inserts the vehicle (the
    device is built at insertion; ``vehicle.setParameter(id, "has.ssm.device", "true")`` later
    raises: SUMO cannot add an ssm device to a running vehicle). Every setting is
    per vehicle, so no SUMO command-line option is needed and vehicles without these parameters
    get no device. They override SUMO's global ``--device.ssm.*`` options.

    Parameters
    ----------
    output_path
        The output file; made absolute here (from the current directory), so that SUMO and the
        reader agree on it. Several vehicles may share one file. A name ending in ``.gz`` makes
        SUMO write it gzip-compressed.
    params
        Thresholds, range and extra time; SUMO's defaults if None.

    Returns
    -------
    tuple of (key, value)
        In the order of SUMO's documentation.
    """
    params = params or SsmParams()
    thresholds = (params.ttc_threshold_s, params.drac_threshold_mps2, params.pet_threshold_s)
    pairs = [
        ("has.ssm.device", "true"),
        ("device.ssm.measures", " ".join(MEASURES)),
        ("device.ssm.thresholds", " ".join(repr(float(t)) for t in thresholds)),
        ("device.ssm.range", repr(float(params.range_m))),
        ("device.ssm.extratime", repr(float(params.extra_time_s))),
        ("device.ssm.file", os.path.abspath(os.fspath(output_path))),
        # Extreme values only (minTTC, maxDRAC, PET per conflict), not every step's values:
        # the file stays small, and the extremes are all the reader needs.
        ("device.ssm.trajectories", "false"),
        # A measure that was never defined in a conflict is written as NA (SUMO's default; said
        # here so that a global --device.ssm.write-na false cannot drop the elements).
        ("device.ssm.write-na", "true"),
    ]
    if params.exclude_conflict_types:
        pairs.append(("device.ssm.exclude-conflict-types", " ".join(params.exclude_conflict_types)))
    return tuple(pairs)


def ssm_param_elements(
    output_path: str | os.PathLike[str], params: SsmParams | None = None, indent: str = "    "
) -> str:
    """:func:`ssm_device_params` as ``<param key=... value=.../>`` lines, to put inside a
    ``<vehicle>`` or ``<vType>`` element (values XML-escaped; each line ends with a newline)."""
    return "".join(
        f"{indent}<param key={quoteattr(key)} value={quoteattr(value)}/>\n"
        for key, value in ssm_device_params(output_path, params)
    )


# --- reading the output --------------------------------------------------------------------


@dataclass(frozen=True)
class SsmExtremum:
    """The extreme value of one measure over one conflict (or over all of a vehicle's)."""

    value: float
    """TTC [s], DRAC [m/s^2] or PET [s]."""
    time_s: float | None
    """SUMO's simulation time of the value [s] (the start of the step whose result it is; see
    the module's notes); None if SUMO wrote none."""
    foe: str
    """The other vehicle of the conflict."""
    type_code: int | None
    """SUMO's encounter type at that time (``ENCOUNTER_TYPES``), None if not written."""
    speed_mps: float | None
    """The holder's speed at that time [m/s], None if not written."""


@dataclass(frozen=True)
class SsmConflict:
    """One ``<conflict>`` of the output: an encounter that crossed a device threshold."""

    begin_s: float
    """Start of the encounter (the foe came within range) [s]."""
    end_s: float
    """Its end, including the extra time; the last step if the simulation closed first [s]."""
    ego: str
    """The vehicle with the device."""
    foe: str
    min_ttc: SsmExtremum | None
    """Smallest TTC of the encounter; None if TTC was never defined."""
    max_drac: SsmExtremum | None
    """Largest DRAC [m/s^2]; None if never defined."""
    pet: SsmExtremum | None
    """PET [s] (crossing and merging paths only); None if not defined."""


@dataclass(frozen=True)
class SsmReport:
    """What an SSM output file says: its conflicts."""

    path: str
    """The file read."""
    params: SsmParams
    """The device's settings and thresholds (``episode_ttc_s`` among them) the file is read
    with."""
    conflicts: tuple[SsmConflict, ...]
    """Every conflict, in the file's order: each vehicle's by begin time, vehicles interleaved
    as SUMO flushed them (at the close, one vehicle after the other)."""

    def renamed(self, name: Callable[[str], str]) -> SsmReport:
        """The same conflicts with every vehicle id (ego, foes) replaced by ``name(id)``: SUMO's
        ids to the names of the records (``SumoWorld.internal_name``)."""

        def extremum(value: SsmExtremum | None) -> SsmExtremum | None:
            return None if value is None else replace(value, foe=name(value.foe))

        conflicts = tuple(
            replace(
                c,
                ego=name(c.ego),
                foe=name(c.foe),
                min_ttc=extremum(c.min_ttc),
                max_drac=extremum(c.max_drac),
                pet=extremum(c.pet),
            )
            for c in self.conflicts
        )
        return replace(self, conflicts=conflicts)


def read_ssm_output(path: str | os.PathLike[str], params: SsmParams | None = None) -> SsmReport:
    """Read an output file of SUMO's SSM device (``<SSMLog>`` with ``<conflict>`` elements).

    The file is read incrementally (it can be large), gzip-compressed if its name ends in
    ``.gz``. Trajectory elements (``TTCSpan`` etc.) and ``<globalMeasures>`` are skipped. ``NA``,
    empty, non-finite, negative and placeholder (about 1.8e308) values become None, never 0.

    Parameters
    ----------
    path
        The file SUMO wrote, after the simulation closed.
    params
        The settings the device ran with; SUMO's defaults if None.

    Raises
    ------
    FileNotFoundError
        No such file (no vehicle with the device was ever inserted, or another path).
    ValueError
        The file is not complete SSM output (naming it): not XML, another root element, a
        malformed number, or cut short (SUMO finishes it when the simulation closes).
    """
    params = params or SsmParams()
    name = os.fspath(path)
    conflicts: list[SsmConflict] = []
    opener = gzip.open if name.endswith(".gz") else open
    try:
        with opener(name, "rb") as stream:
            root: ElementTree.Element | None = None
            for event, element in ElementTree.iterparse(stream, events=("start", "end")):
                if root is None:
                    root = element
                    if element.tag != "SSMLog":
                        raise ValueError(
                            f"{name} is not SUMO SSM output: its root element is "
                            f"<{element.tag}>, not <SSMLog>"
                        )
                elif event == "end" and element.tag in ("conflict", "globalMeasures"):
                    if element.tag == "conflict":
                        conflicts.append(_conflict(element, name))
                    # Drop what has been read: memory stays flat however long the file is.
                    root.clear()
    except (ElementTree.ParseError, gzip.BadGzipFile, EOFError) as exc:
        raise ValueError(
            f"{name} is not complete SUMO SSM output ({exc}); SUMO finishes the file when the "
            "simulation is closed"
        ) from None
    return SsmReport(path=name, params=params, conflicts=tuple(conflicts))


# --- helpers -------------------------------------------------------------------------------


def require_number(name: str, value: object, may_be_zero: bool) -> None:
    """``ValueError`` naming ``name`` unless ``value`` is a finite number > 0 (or >= 0)."""
    ok = (
        isinstance(value, int | float)
        and not isinstance(value, bool)
        and math.isfinite(value)
        and (value >= 0 if may_be_zero else value > 0)
    )
    if not ok:
        bound = ">= 0" if may_be_zero else "> 0"
        raise ValueError(f"{name} must be a finite number {bound}, got {value!r}")


def _number(text: str | None, what: str, path: str) -> float | None:
    """A measurement from SUMO's text; None where SUMO marks it undefined."""
    if text is None:
        return None
    text = text.strip()
    if text in ("", "NA", "-"):
        return None
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{path}: {what} is not a number: {text!r}") from None
    # Negative values and SUMO's placeholders (+-DBL_MAX, inf) stand for "undefined": none of
    # TTC, DRAC, PET, times or speeds is negative when it is measured.
    if not math.isfinite(value) or value < 0 or value >= _INVALID_ABOVE:
        return None
    return value


def _extremum(element: ElementTree.Element | None, foe: str, path: str) -> SsmExtremum | None:
    if element is None:
        return None
    tag = element.tag
    value = _number(element.get("value"), f"<{tag}> value", path)
    if value is None:
        return None
    code = element.get("type")
    type_code = int(code) if code is not None and code.strip().isdigit() else None
    return SsmExtremum(
        value=value,
        time_s=_number(element.get("time"), f"<{tag}> time", path),
        foe=foe,
        type_code=type_code,
        speed_mps=_number(element.get("speed"), f"<{tag}> speed", path),
    )


def _conflict(element: ElementTree.Element, path: str) -> SsmConflict:
    ego, foe = element.get("ego"), element.get("foe")
    if not ego or not foe:
        raise ValueError(f"{path}: a <conflict> without ego or foe: {element.attrib!r}")
    begin = _number(element.get("begin"), "<conflict> begin", path)
    end = _number(element.get("end"), "<conflict> end", path)
    if begin is None or end is None:
        raise ValueError(f"{path}: a <conflict> of {ego!r} without begin or end time")
    return SsmConflict(
        begin_s=begin,
        end_s=end,
        ego=ego,
        foe=foe,
        min_ttc=_extremum(element.find("minTTC"), foe, path),
        max_drac=_extremum(element.find("maxDRAC"), foe, path),
        pet=_extremum(element.find("PET"), foe, path),
    )


def with_ssm_devices(
    paths: tuple[str, ...],
    vtypes: tuple[str, ...],
    folder: str | os.PathLike[str],
    output_path: str | os.PathLike[str],
    params: SsmParams | None = None,
) -> tuple[str, ...]:
    """``paths`` (route or additional files) with every vType of ``vtypes`` given the SSM
    device (``ssm_device_params``): a file that defines one of them is copied into ``folder``
    with the parameters added to those vTypes (a parameter they set already is kept); the
    others are returned as they are. Every vehicle of those vTypes gets the device when SUMO
    inserts it (a fleet's trucks, whose ids are known only then)."""
    pairs = ssm_device_params(output_path, params)
    wanted = set(vtypes)
    out = []
    for index, path in enumerate(paths):
        opener = gzip.open if str(path).endswith(".gz") else open
        with opener(path, "rb") as stream:
            tree = ElementTree.parse(stream)
        changed = False
        for vtype in tree.getroot().iter("vType"):
            if vtype.get("id") not in wanted:
                continue
            present = {p.get("key") for p in vtype.findall("param")}
            for key, value in pairs:
                if key not in present:
                    ElementTree.SubElement(vtype, "param", key=key, value=value)
            changed = True
        if not changed:
            out.append(str(path))
            continue
        copy = os.path.join(os.fspath(folder), f"ssm{index}_{os.path.basename(str(path))}")
        copy = copy.removesuffix(".gz")
        tree.write(copy, encoding="utf-8", xml_declaration=True)
        out.append(copy)
    return tuple(out)


SSM = SsmParams()
"""The trucks' SSM devices in every run, the one platoon's and a fleet's: SUMO's thresholds
(TTC 3 s, DRAC 3 m/s^2, PET 2 s, 50 m); conflicts with a TTC below 1.5 s are ``ttc`` events."""
