"""SUMO's SSM device through platoon_traci.ssm: its parameters, its output read, real near misses.

The hand-written output copies the structure SUMO 1.28 writes with ``device.ssm.trajectories``
false (one ``<minTTC>``, ``<maxDRAC>`` and ``<PET>`` per conflict, ``NA`` where undefined). The
SUMO runs script speeds with speed mode 0 (no checks): a speed set at one step holds from the
next, so between changes every gap changes by a fixed amount per step, the trigger gaps are hit
exactly and the TTC SUMO reports can be computed by hand.
"""

from __future__ import annotations

import gzip
import json
import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import sumo
from networks import build_network, edge, line_nodes

from platoon_traci.safety_measures import ssm_measures
from platoon_traci.ssm import SsmParams, read_ssm_output, ssm_device_params, ssm_param_elements

STEP_S = 0.1
SUMO_DECIMALS_TOL = 0.006
"""SUMO writes the values with 2 decimals (--precision 2): a hand-computed value matches to
half a unit of the last decimal, plus float noise."""

SAMPLE = """<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-01-01 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration>
    <time>
        <step-length value="0.1"/>
    </time>
</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="4.50" end="19.90" ego="truck_1" foe="veh42">
        <minTTC time="8.30" position="228.00,-1.60" type="2" value="1.12" speed="20.00"/>
        <maxDRAC time="8.30" position="228.00,-1.60" type="2" value="4.17" speed="20.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="30.00" end="41.20" ego="truck_1" foe="veh7">
        <minTTC time="33.10" position="530.00,-1.60" type="2" value="2.40" speed="18.00"/>
        <maxDRAC time="34.00" position="540.00,-1.60" type="2" value="5.50" speed="17.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="12.00" end="20.00" ego="truck_2" foe="car_3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="15.20" position="300.00,4.80" type="17" value="1.30" speed="12.00"/>
    </conflict>
    <conflict begin="50.00" end="58.00" ego="truck_2" foe="truck_1">
        <timeSpan values="50.00 50.10 50.20"/>
        <TTCSpan values="2.10 1.90 NA"/>
        <minTTC time="51.00" position="800.00,-1.60" type="2" value="0.95" speed="15.00"/>
        <maxDRAC time="-1" position="NA" type="2" value="-1.00" speed="15.00"/>
    </conflict>
    <globalMeasures ego="truck_1">
        <timeSpan values="0.00 0.10"/>
    </globalMeasures>
</SSMLog>
"""
"""Four conflicts: truck_1 a TTC and DRAC near miss, then a DRAC one (TTC 2.4 s); truck_2 a PET
one with TTC and DRAC NA, then a TTC one with a trajectory, a negative DRAC placeholder and no
PET element (``device.ssm.write-na`` false)."""


# --- parameters ----------------------------------------------------------------------------


def test_device_params_switch_on_ttc_drac_pet_with_extremes_only(tmp_path):
    params = SsmParams(ttc_threshold_s=2.5, drac_threshold_mps2=3.4, range_m=80.0)
    pairs = dict(ssm_device_params(tmp_path / "ssm.xml", params))
    assert pairs == {
        "has.ssm.device": "true",
        "device.ssm.measures": "TTC DRAC PET",
        "device.ssm.thresholds": "2.5 3.4 2.0",
        "device.ssm.range": "80.0",
        "device.ssm.extratime": "5.0",
        "device.ssm.file": str(tmp_path / "ssm.xml"),
        "device.ssm.trajectories": "false",
        "device.ssm.write-na": "true",
    }
    excluded = dict(ssm_device_params("ssm.xml", SsmParams(exclude_conflict_types=("foe", "7"))))
    assert excluded["device.ssm.exclude-conflict-types"] == "foe 7"
    assert Path(excluded["device.ssm.file"]).is_absolute()


def test_param_elements_are_valid_xml_inside_a_vtype(tmp_path):
    awkward = tmp_path / 'a&b "c".xml'
    text = f'<vType id="truck">\n{ssm_param_elements(awkward)}</vType>'
    element = ElementTree.fromstring(text)
    pairs = {p.get("key"): p.get("value") for p in element.findall("param")}
    assert pairs == dict(ssm_device_params(awkward))
    assert pairs["device.ssm.file"] == str(awkward)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"ttc_threshold_s": 0.0},
        {"ttc_threshold_s": -1.0},
        {"drac_threshold_mps2": math.nan},
        {"pet_threshold_s": math.inf},
        {"range_m": 0.0},
        {"extra_time_s": -0.1},
        {"episode_ttc_s": 0.0},
        {"episode_ttc_s": 3.5},
        {"ttc_threshold_s": True},
        {"exclude_conflict_types": ["foe"]},
        {"exclude_conflict_types": ("leader",)},
        {"exclude_conflict_types": ("5",)},
    ],
)
def test_params_reject_bad_values(kwargs):
    with pytest.raises(ValueError, match="SsmParams"):
        SsmParams(**kwargs)


def test_params_defaults_are_sumos():
    assert SsmParams().thresholds() == {
        "ttc_s": 3.0,
        "drac_mps2": 3.0,
        "pet_s": 2.0,
        "range_m": 50.0,
        "extra_time_s": 5.0,
        "episode_ttc_s": 1.5,
    }
    assert SsmParams(extra_time_s=0.0).extra_time_s == 0.0


# --- reading -------------------------------------------------------------------------------


@pytest.fixture()
def sample(tmp_path) -> Path:
    path = tmp_path / "ssm.xml"
    path.write_text(SAMPLE)
    return path


def test_reads_conflicts_with_na_as_none(sample):
    report = read_ssm_output(sample)
    assert report.path == str(sample)
    assert [(c.ego, c.foe) for c in report.conflicts] == [
        ("truck_1", "veh42"),
        ("truck_1", "veh7"),
        ("truck_2", "car_3"),
        ("truck_2", "truck_1"),
    ]
    first, _, pet_only, placeholder = report.conflicts
    assert (first.begin_s, first.end_s) == (4.5, 19.9)
    assert first.min_ttc is not None and first.min_ttc.value == 1.12
    assert (first.min_ttc.time_s, first.min_ttc.type_code, first.min_ttc.speed_mps) == (
        8.3,
        2,
        20.0,
    )
    assert first.pet is None
    assert pet_only.min_ttc is None and pet_only.max_drac is None
    assert pet_only.pet is not None and (pet_only.pet.value, pet_only.pet.type_code) == (1.3, 17)
    assert placeholder.max_drac is None, "a negative placeholder is no DRAC of 0 or less"
    assert placeholder.pet is None, "no PET element (write-na false) is no PET"


def test_the_runs_figures_per_truck_are_the_extremes_of_its_conflicts(sample):
    summary, _ = ssm_measures(read_ssm_output(sample), ["truck_1", "truck_2", "truck_3"], [], 0.0)
    assert summary == {
        "min_ttc_s": {"truck_1": 1.12, "truck_2": 0.95, "truck_3": None},
        "min_ttc_outside_cut_ins_s": {"truck_1": 1.12, "truck_2": 0.95, "truck_3": None},
        "max_drac_mps2": {"truck_1": 5.5, "truck_2": None, "truck_3": None},
        "min_ttc_of_follower_s": {"truck_1": None, "truck_2": None, "truck_3": None},
        "min_pet_s": {"truck_1": None, "truck_2": 1.3, "truck_3": None},
        "conflicts": {"truck_1": 2, "truck_2": 2, "truck_3": 0},
        "thresholds": SsmParams().thresholds(),
    }
    assert json.loads(json.dumps(summary, allow_nan=False)) == summary


def test_one_ttc_event_per_conflict_below_the_episode_threshold(sample):
    trucks = ["truck_1", "truck_2"]
    _, events = ssm_measures(read_ssm_output(sample), trucks, [], 0.0)
    assert events == [
        (8.3, "truck_1", "ttc", "TTC 1.12 s to veh42"),
        (51.0, "truck_2", "ttc", "TTC 0.95 s to truck_1"),
    ]
    stricter = read_ssm_output(sample, SsmParams(episode_ttc_s=1.12))
    assert ssm_measures(stricter, trucks, [], 0.0)[1] == [
        (51.0, "truck_2", "ttc", "TTC 0.95 s to truck_1")
    ]
    wider = read_ssm_output(sample, SsmParams(episode_ttc_s=3.0))
    _, shifted = ssm_measures(wider, trucks, [], 0.1 - 4.0)
    assert [e[0] for e in shifted] == pytest.approx([4.4, 29.2, 47.1])


def test_reads_gzip(tmp_path):
    path = tmp_path / "ssm.xml.gz"
    with gzip.open(path, "wt") as stream:
        stream.write(SAMPLE)
    assert len(read_ssm_output(path).conflicts) == 4


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "not complete"),
        (SAMPLE.replace("</SSMLog>", ""), "not complete"),
        ('<?xml version="1.0"?>\n<routes/>', "<routes>, not <SSMLog>"),
        (SAMPLE.replace('value="1.12"', 'value="fast"'), "not a number: 'fast'"),
        (SAMPLE.replace(' ego="truck_1" foe="veh42"', ""), "without ego or foe"),
    ],
)
def test_bad_files_raise_value_error_naming_the_file(tmp_path, text, message):
    path = tmp_path / "broken.xml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message) as caught:
        read_ssm_output(path)
    assert str(path) in str(caught.value)


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_ssm_output(tmp_path / "none.xml")


# --- real SUMO runs ------------------------------------------------------------------------


@dataclass
class Pair:
    """A vehicle with the device behind a leader without, on a road of their own."""

    ego: str
    lead: str
    triggers: list[tuple[float, float, float]]
    """(TraCI time [s], gap [m], ego minus leader speed [m/s]) where the ego slowed down."""


def _start(net: Path, routes: Path) -> Any:
    import libsumo

    libsumo.start(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "sumo"),
            "--net-file",
            str(net),
            "--route-files",
            str(routes),
            "--step-length",
            f"{STEP_S:g}",
            "--no-step-log",
            "true",
            # The scripted speed drops are emergency braking to SUMO: no warnings about them.
            "--no-warnings",
            "true",
        ]
    )
    return libsumo


def _gap(api, ego: str, lead: str) -> float:
    """Bumper-to-bumper gap on a shared lane [m] (positions are front bumpers)."""
    lead_back = api.vehicle.getLanePosition(lead) - api.vehicle.getLength(lead)
    return lead_back - api.vehicle.getLanePosition(ego)


@pytest.fixture(scope="module")
def near_misses(tmp_path_factory):
    """Three independent one-lane roads, a device-carrying ego behind a leader on each:

    - a: leader at 10 m/s, ego at 20 m/s from 95 m behind; at a gap of 12 m the ego drops to
      10 m/s (TTC 12 / 10 = 1.20 s), falls back at 0 m/s to a 90 m gap (out of the 50 m range
      for 4 s, longer than the 2 s extra time: a new encounter), then closes at 25 m/s and drops
      to 10 m/s at a 12 m gap again (TTC 12 / 15 = 0.80 s): two conflicts;
    - b: stopped leader, ego at 20 m/s from 95 m; it stops at a gap of 15 m (TTC 15 / 20 =
      0.75 s, DRAC 0.5 * 20^2 / 15 = 13.33 m/s^2);
    - c: as a but the ego slows at 20 m (TTC 2.00 s, DRAC 2.5 m/s^2): a conflict for SUMO (TTC
      <= 3 s), no TTC event at 1.5 s.

    Gaps change by whole multiples of 1 m (10 m/s), 1.5 m (15 m/s) and 2 m (20 m/s) per step
    from 95 m and 90 m, so each trigger gap is hit exactly.
    """
    folder = tmp_path_factory.mktemp("ssm_near_misses")
    nodes = "".join(
        f'<node id="{r}0" x="0" y="{y}"/><node id="{r}1" x="1000" y="{y}"/>'
        for r, y in (("a", 0), ("b", 100), ("c", 200))
    )
    net = build_network(
        folder, "roads", nodes, "".join(edge(r, f"{r}0", f"{r}1", 1) for r in "abc")
    )
    params = SsmParams(extra_time_s=2.0)
    output = folder / "ssm.xml"
    routes = folder / "pairs.rou.xml"
    routes.write_text(
        "<routes>\n"
        '  <vType id="plain" length="5" sigma="0"/>\n'
        f'  <vType id="equipped" length="5" sigma="0">\n{ssm_param_elements(output, params)}'
        "  </vType>\n"
        + "".join(
            f'  <route id="{r}" edges="{r}"/>\n'
            f'  <vehicle id="lead_{r}" type="plain" route="{r}" depart="0" departPos="150" '
            f'departSpeed="{0 if r == "b" else 10}"/>\n'
            f'  <vehicle id="ego_{r}" type="equipped" route="{r}" depart="0" departPos="50" '
            'departSpeed="20"/>\n'
            for r in "abc"
        )
        + "</routes>\n"
    )
    pairs = {r: Pair(f"ego_{r}", f"lead_{r}", []) for r in "abc"}
    api = _start(net, routes)
    try:
        api.simulationStep()  # inserts everyone
        for r, pair in pairs.items():
            for vid, speed in ((pair.lead, 0.0 if r == "b" else 10.0), (pair.ego, 20.0)):
                api.vehicle.setSpeedMode(vid, 0)
                api.vehicle.setSpeed(vid, speed)
        trigger_gap = {"a": 12.0, "b": 15.0, "c": 20.0}
        phase_a, hold_until = "approach", math.inf
        while api.simulation.getTime() < 25.0 - 1e-9:
            api.simulationStep()
            t = api.simulation.getTime()
            for r, pair in pairs.items():
                gap = _gap(api, pair.ego, pair.lead)
                dv = api.vehicle.getSpeed(pair.ego) - api.vehicle.getSpeed(pair.lead)
                if r == "a" and phase_a == "hold" and t >= hold_until - 1e-9:
                    api.vehicle.setSpeed(pair.ego, 0.0)
                    phase_a = "fall_back"
                elif r == "a" and phase_a == "fall_back" and gap >= 90.0 - 1e-6:
                    api.vehicle.setSpeed(pair.ego, 25.0)
                    phase_a = "approach"
                elif dv > 0 and gap <= trigger_gap[r] + 1e-6:
                    pair.triggers.append((t, gap, dv))
                    api.vehicle.setSpeed(pair.ego, 0.0 if r == "b" else 10.0)
                    if r == "a" and len(pair.triggers) == 1:
                        phase_a, hold_until = "hold", t + 1.0
        end_time = api.simulation.getTime()
    finally:
        api.close()  # SUMO completes the output file only now
    return read_ssm_output(output, params), pairs, end_time


@pytest.mark.sumo
def test_scripted_near_misses_give_the_hand_computed_ttc(near_misses):
    report, pairs, _ = near_misses
    assert [len(p.triggers) for p in pairs.values()] == [2, 1, 1], "the script ran as planned"
    expected_ttc = {"a": [1.20, 0.80], "b": [0.75], "c": [2.00]}
    expected_drac = {"a": [4.17, 9.375], "b": [13.333], "c": [2.5]}
    for r, pair in pairs.items():
        conflicts = [c for c in report.conflicts if c.ego == pair.ego]
        assert [c.foe for c in conflicts] == [pair.lead] * len(pair.triggers)
        for conflict, (t, gap, dv), ttc, drac in zip(
            conflicts, pair.triggers, expected_ttc[r], expected_drac[r], strict=True
        ):
            assert gap / dv == pytest.approx(ttc, abs=1e-6), "the script hit its gap"
            assert conflict.min_ttc is not None and conflict.max_drac is not None
            assert conflict.min_ttc.value == pytest.approx(ttc, abs=SUMO_DECIMALS_TOL)
            assert conflict.max_drac.value == pytest.approx(drac, abs=SUMO_DECIMALS_TOL)
            assert conflict.min_ttc.type_code == 2, "ego follows foe"
            assert conflict.pet is None, "no PET in a lead/follow situation"
            # SUMO stamps the result of a step with the time at its start.
            assert conflict.min_ttc.time_s == pytest.approx(t - STEP_S, abs=1e-6)
    summary, _ = ssm_measures(report, ["ego_a"], [], STEP_S)
    assert summary["conflicts"]["ego_a"] == 2
    assert summary["min_ttc_s"]["ego_a"] == pytest.approx(0.80, abs=0.006)
    first, second = (c for c in report.conflicts if c.ego == "ego_a")
    assert first.end_s < second.begin_s
    assert {c.ego for c in report.conflicts} == {"ego_a", "ego_b", "ego_c"}, "leaders: no device"


@pytest.mark.sumo
def test_ttc_events_count_the_scripted_near_misses(near_misses):
    report, pairs, end_time = near_misses
    summary, events = ssm_measures(report, ["ego_a", "ego_b", "ego_c", "lead_a"], [], STEP_S)
    assert [(ego, detail) for _, ego, _, detail in events] == [
        ("ego_b", "TTC 0.75 s to lead_b"),
        ("ego_a", "TTC 1.20 s to lead_a"),
        ("ego_a", "TTC 0.80 s to lead_a"),
    ]
    trigger_times = sorted(t for r in "ab" for t, _, _ in pairs[r].triggers)
    assert [e[0] for e in events] == pytest.approx(trigger_times, abs=1e-6)
    # ego_b stays behind its stopped leader: its encounter is closed by the end of the run.
    (conflict_b,) = (c for c in report.conflicts if c.ego == "ego_b")
    assert conflict_b.end_s == pytest.approx(end_time - STEP_S, abs=1e-6)
    assert summary["conflicts"] == {"ego_a": 2, "ego_b": 1, "ego_c": 1, "lead_a": 0}
    assert summary["min_ttc_s"]["ego_c"] == pytest.approx(2.0, abs=SUMO_DECIMALS_TOL)
    assert summary["min_ttc_s"]["lead_a"] is None


@pytest.mark.sumo
def test_no_conflict_gives_none_and_zero(tmp_path):
    """Same speed 25 m behind a leader (in range, TTC undefined) and passing a slower car in
    the next lane (no TTC across lanes): the device follows both, and writes no conflict."""
    net = build_network(tmp_path, "two_lanes", line_nodes(2), edge("e", "n0", "n1", 2))
    output = tmp_path / "ssm.xml.gz"  # SUMO compresses by the name
    routes = tmp_path / "calm.rou.xml"
    routes.write_text(
        "<routes>\n"
        '  <vType id="plain" length="5" sigma="0"/>\n'
        f'  <vType id="equipped" length="5" sigma="0">\n{ssm_param_elements(output)}'
        "  </vType>\n"
        '  <route id="r" edges="e"/>\n'
        '  <vehicle id="lead" type="plain" route="r" depart="0" departPos="80" departLane="0" '
        'departSpeed="15"/>\n'
        '  <vehicle id="side" type="plain" route="r" depart="0" departPos="90" departLane="1" '
        'departSpeed="5"/>\n'
        '  <vehicle id="ego" type="equipped" route="r" depart="0" departPos="50" '
        'departLane="0" departSpeed="15"/>\n'
        "</routes>\n"
    )
    api = _start(net, routes)
    try:
        api.simulationStep()
        for vid, speed in (("lead", 15.0), ("side", 5.0), ("ego", 15.0)):
            api.vehicle.setSpeedMode(vid, 0)
            api.vehicle.setLaneChangeMode(vid, 0)
            api.vehicle.setSpeed(vid, speed)
        passed = False
        while api.simulation.getTime() < 10.0 - 1e-9:
            api.simulationStep()
            assert _gap(api, "ego", "lead") == pytest.approx(25.0, abs=1e-6)
            passed |= api.vehicle.getLanePosition("ego") > api.vehicle.getLanePosition("side")
    finally:
        api.close()
    assert passed, "the ego passed the car in the next lane"
    with gzip.open(output, "rt") as stream:
        assert "<SSMLog>" in stream.read()
    report = read_ssm_output(output)
    assert report.conflicts == ()
    summary, events = ssm_measures(report, ["ego", "lead"], [], STEP_S)
    assert events == []
    assert summary["min_ttc_s"] == {"ego": None, "lead": None}
    assert summary["max_drac_mps2"] == {"ego": None, "lead": None}
    assert summary["min_pet_s"] == {"ego": None, "lead": None}
    assert summary["conflicts"] == {"ego": 0, "lead": 0}


def test_with_ssm_devices_copies_only_the_files_that_define_the_vtypes(tmp_path):
    from platoon_traci.ssm import with_ssm_devices

    trucks = tmp_path / "trucks.rou.xml"
    trucks.write_text(
        '<routes><vType id="lorry" length="16.5"><param key="device.ssm.range" value="80"/>'
        '</vType><vType id="car"/></routes>'
    )
    cars = tmp_path / "cars.rou.xml"
    cars.write_text('<routes><vType id="car"/></routes>')
    out = tmp_path / "out"
    out.mkdir()
    paths = with_ssm_devices((str(trucks), str(cars)), ("lorry",), out, "ssm.xml")
    assert paths[1] == str(cars) and paths[0].startswith(str(out))
    copy = ElementTree.parse(paths[0]).getroot()
    lorry = {p.get("key"): p.get("value") for p in copy.find("vType[@id='lorry']")}
    expected = dict(ssm_device_params("ssm.xml"))
    assert lorry.pop("device.ssm.range") == "80"  # the demand's own setting is kept
    assert lorry == {k: v for k, v in expected.items() if k != "device.ssm.range"}
    assert copy.find("vType[@id='car']").findall("param") == []
