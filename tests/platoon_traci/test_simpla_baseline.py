"""simpla as a baseline: three trucks of the demand's vType on a straight motorway form one
platoon in libsumo, in this process, and drive it in simpla's mode vTypes."""

from __future__ import annotations

from pathlib import Path

import libsumo
import pytest
import sumo
from networks import build_network

from platoon_traci.simpla_baseline import (
    SimplaParams,
    SimplaPlatoons,
    mode_vtype_id,
    read_vtype_attributes,
    write_simpla_files,
)

STEP_S = 0.1
RUN_S = 110.0
"""The first truck reaches the end of the 3 km road at about 120 s."""
TRUCK = (
    '<vType id="fleet_truck" vClass="truck" length="16.5" minGap="2.5" accel="1.0" decel="4.0" '
    'tau="1.0" maxSpeed="30" speedDev="0"/>'
)
"""Faster than the road (25 m/s): simpla's speedFactors above 1 let trucks catch up."""


def _scenario(folder: Path) -> tuple[Path, Path, Path, Path]:
    """A straight two-lane 3 km road, three trucks 5 s apart in lane 0, simpla's files."""
    net = build_network(
        folder,
        "road",
        '<node id="n0" x="0" y="0"/><node id="n1" x="3000" y="0"/>',
        '<edge id="road" from="n0" to="n1" numLanes="2" speed="25"/>',
    )
    trucks = "".join(
        f'<vehicle id="t{i}" type="fleet_truck" route="r" depart="{5 * i}" departLane="0" '
        'departSpeed="max"/>'
        for i in range(3)
    )
    demand = folder / "demand.rou.xml"
    demand.write_text(f'<routes>{TRUCK}<route id="r" edges="road"/>{trucks}</routes>')
    attributes = {"fleet_truck": read_vtype_attributes([demand], "fleet_truck")}
    config, types = write_simpla_files(folder, ["fleet_truck"], SimplaParams(), attributes)
    return net, demand, config, types


def _run(folder: Path, step_listener: bool) -> tuple[list, dict[str, str], SimplaPlatoons]:
    """Membership after every step until ``RUN_S``, and each truck's vType at the end."""
    net, demand, config, types = _scenario(folder)
    libsumo.start(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "sumo"),
            *("--net-file", str(net), "--route-files", f"{types},{demand}"),
            *("--step-length", f"{STEP_S:g}", "--seed", "42", "--no-step-log", "true"),
        ]
    )
    platoons = SimplaPlatoons()
    try:
        platoons.start(libsumo, config, step_listener=step_listener)
        history = []
        while libsumo.simulation.getTime() < RUN_S - STEP_S / 2:
            libsumo.simulationStep()
            if not step_listener:
                platoons.step()
            history.append(platoons.membership())
        vtypes = {v: libsumo.vehicle.getTypeID(v) for v in libsumo.vehicle.getIDList()}
        follower = mode_vtype_id("fleet_truck", "follower")
        vtypes["follower tau, minGap"] = (
            libsumo.vehicletype.getTau(follower),
            libsumo.vehicletype.getMinGap(follower),
        )
        platoons.close()
        vtypes["t1 after close"] = libsumo.vehicle.getTypeID("t1")
    finally:
        platoons.close()
        libsumo.close()
    return history, vtypes, platoons


@pytest.mark.sumo
def test_three_trucks_form_one_platoon_in_follower_vtypes(tmp_path):
    history, vtypes, _ = _run(tmp_path, step_listener=True)
    final = history[-1]
    assert set(final) == {"t0", "t1", "t2"}
    (platoon_id,) = {membership[0] for membership in final.values()}
    assert final == {
        "t0": (platoon_id, "leader", 0),
        "t1": (platoon_id, "follower", 1),
        "t2": (platoon_id, "follower", 2),
    }
    # The trucks first drove alone and caught up.
    assert history[0]["t0"][1] == "solo"
    assert any(m.get("t2", (0, ""))[1] == "catchup" for m in history)
    assert vtypes["t0"] == "fleet_truck_simpla_leader"
    assert vtypes["t1"] == vtypes["t2"] == "fleet_truck_simpla_follower"
    assert vtypes["follower tau, minGap"] == pytest.approx((0.6, 2.0))
    # Detached, simpla gives the trucks their own vType back.
    assert vtypes["t1 after close"] == "fleet_truck"


@pytest.mark.sumo
def test_runs_one_after_another_are_equal_with_or_without_the_step_listener(tmp_path):
    first, _, platoons = _run(tmp_path / "a", step_listener=True)
    second, _, _ = _run(tmp_path / "b", step_listener=False)
    assert first == second  # simpla's globals (platoon ids included) start afresh
    with pytest.raises(RuntimeError, match="not attached"):
        platoons.membership()


@pytest.mark.sumo
def test_simpla_is_attached_once_at_a_time(tmp_path):
    net, demand, config, types = _scenario(tmp_path)
    libsumo.start(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "sumo"),
            *("--net-file", str(net), "--route-files", f"{types},{demand}", "--no-step-log"),
        ]
    )
    try:
        with SimplaPlatoons() as first:
            first.start(libsumo, config)
            with pytest.raises(RuntimeError, match="already attached"):
                SimplaPlatoons().start(libsumo, config)
        # Without the mode vTypes SUMO loaded, simpla refuses to start, in one line.
        good = config.read_text()
        config.write_text(good.replace("fleet_truck_simpla_leader", "missing"))
        with pytest.raises(ValueError, match="vType 'missing' is unknown") as refused:
            SimplaPlatoons().start(libsumo, config)
        assert "\n" not in str(refused.value)
        config.write_text(good)
        with SimplaPlatoons() as again:  # the refused start left simpla free
            again.start(libsumo, config)
    finally:
        libsumo.close()


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"max_platoon_gap_m": -1.0}, "max_platoon_gap_m"),
        ({"control_rate_hz": 0.0}, "control_rate_hz"),
        ({"platoon_split_time_s": float("nan")}, "platoon_split_time_s"),
        ({"catchup_dist_m": 10.0}, "catchup_dist_m"),
        ({"follower_tau_s": 1.5}, "follower_tau_s"),
        ({"speed_factor_follower": 1.0}, "speed_factor_follower"),
        ({"max_vehicles": 1}, "max_vehicles"),
        ({"lc_mode_follower": 2048}, "lc_mode_follower"),
        ({"verbosity": 7}, "verbosity"),
        ({"use_headway": "yes"}, "use_headway"),
    ],
)
def test_bad_params_are_refused_in_one_line_naming_the_field(changes, field):
    with pytest.raises(ValueError, match=f"SimplaParams.{field} ") as refused:
        SimplaParams(**changes)
    assert "\n" not in str(refused.value)


def test_a_solo_time_gap_too_long_to_join_is_refused(tmp_path):
    attributes = {"slow_truck": {"tau": "2.0", "length": "16.5"}}
    with pytest.raises(ValueError, match="'slow_truck'.s tau .2.0 s. must be below"):
        write_simpla_files(tmp_path, ["slow_truck"], SimplaParams(), attributes)
    demand = tmp_path / "d.rou.xml"
    demand.write_text(f"<routes>{TRUCK}</routes>")
    with pytest.raises(ValueError, match="vType 'other' is not defined in"):
        read_vtype_attributes(demand, "other")
