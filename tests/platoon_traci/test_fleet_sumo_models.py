"""Fleets driven by SUMO's ACC and CACC (``--strategy acc``/``cacc`` with ``--platoon-vtypes``),
on the hand-made road of ``test_fleet_runs``: every truck switches at its departure to a copy of
its vType with the one platoon's model (``SUMO_DRIVEN``), its other attributes kept; a CACC truck
keeps CACC's time gap behind another CACC truck and ACC's behind traffic.

The time gaps are measured on a one-lane copy of that road: on two lanes SUMO's lane-change
model lets ``mid`` and ``tail`` pass the slower ``lead`` (as it does under ``sumo``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from platoon_traci.fleet_run import write_model_vtypes
from platoon_traci.fleet_world import FleetWorld
from platoon_traci.options import RunOptions
from platoon_traci.scenario import SUMO_DRIVEN
from platoon_traci.simpla_baseline import read_vtype_attributes
from platoon_traci.simulation import run
from tests.platoon_traci.networks import build_network, edge, line_nodes
from tests.platoon_traci.test_fleet_runs import THREE, demand, fleet_run, road  # noqa: F401

pytestmark = [pytest.mark.sumo, pytest.mark.slow]
STEADY_FROM_S = 230.0
"""On one lane ``mid`` has caught up with ``lead`` (22 m/s) and ``tail`` with ``mid`` by then;
``lead`` leaves at 8 km, after 300 s [s]."""


@pytest.fixture(scope="module")
def one_lane(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fleet_one_lane")
    edges = "".join(edge(f"e{i}", f"n{i}", f"n{i + 1}", 1) for i in range(12))
    edges += edge("x", "n8", "x8", 1)
    return folder, build_network(folder, "line1", line_nodes(13, {"x8": 8500}), edges)


@pytest.fixture(scope="module")
def runs(road):  # noqa: F811
    """acc and cacc fleets of THREE, with the vType and tau of every present truck read from
    SUMO after every step."""
    folder, net = road
    routes = demand(folder, "models", THREE)
    seen: dict[str, set[tuple[str, float]]] = {}
    advance = FleetWorld.advance

    def watched(world):
        advance(world)
        for vid in world.present:
            seen.setdefault(vid, set()).add(
                (world.api.vehicle.getTypeID(vid), world.api.vehicle.getTau(vid))
            )

    out = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(FleetWorld, "advance", watched)
        for strategy in ("acc", "cacc"):
            seen.clear()
            out[strategy] = (fleet_run(net, routes, duration=200.0, strategy=strategy), dict(seen))
    return out


def one_lane_run(one_lane, strategy: str, vtypes: str = "fleet_truck,slow_truck"):
    folder, net = one_lane
    routes = demand(folder, "one_lane", THREE)
    result = run(
        RunOptions(
            net=str(net),
            traffic=(str(routes),),
            platoon_vtypes=vtypes,
            duration=300.0,
            strategy=strategy,
        )
    )
    assert result.summary["safety"]["collisions"] == 0
    return result


def steady_time_gaps(result, truck: str, leader: str):
    rows = result.trajectories
    rows = rows[
        (rows["truck_id"] == truck)
        & (rows["leader_id"] == leader)
        & (rows["time_s"] >= STEADY_FROM_S)
    ]
    assert len(rows) > 40 and (rows["speed_mps"] > 20.0).all()
    return rows["gap_m"] / rows["speed_mps"]


@pytest.mark.parametrize("strategy", ["acc", "cacc"])
def test_every_truck_drives_with_the_copy_of_its_vtype_under_the_model(runs, strategy):
    result, seen = runs[strategy]
    assert set(result.trucks["truck_id"]) == {"lead", "mid", "tail"}
    tau = SUMO_DRIVEN[strategy].tau_s
    kinds = {"lead": "slow_truck", "mid": "fleet_truck", "tail": "fleet_truck"}
    assert seen == {vid: {(f"{kind}_{strategy}", tau)} for vid, kind in kinds.items()}
    # SUMO drives: no controller input, solo roles (no platoon manager), no platooning.
    rows = result.trajectories
    assert rows["u_mps2"].isna().all() and set(rows["role"]) == {"solo"}
    assert result.summary["strategy"] == strategy and not result.summary["platooning"]


@pytest.mark.parametrize("strategy", ["acc", "cacc"])
def test_no_collision_and_the_fuel_is_integrated_for_every_truck(runs, strategy):
    result, _ = runs[strategy]
    safety = result.summary["safety"]
    assert safety["collisions"] == 0 and safety["teleports"] == 0
    trucks = result.trucks.set_index("truck_id")
    assert np.isfinite(trucks["fuel_l"]).all() and (trucks["fuel_l"] > 0).all()
    assert ((trucks["fuel_l_per_100km"] > 20) & (trucks["fuel_l_per_100km"] < 80)).all()
    for vid, rows in result.trajectories.groupby("truck_id"):
        # Integrated every step: never decreasing; the last record (1 s before the end at most)
        # within two seconds of the largest recorded rate of the total.
        assert (rows["fuel_l"].diff().dropna() >= 0).all()
        last = rows["fuel_l"].iloc[-1]
        assert last <= trucks.loc[vid, "fuel_l"] <= last + 2.0 * rows["fuel_rate_lps"].max()
    assert result.summary["fleet"]["fuel_l"] == pytest.approx(trucks["fuel_l"].sum())


def test_cacc_keeps_a_shorter_time_gap_behind_a_cacc_truck_than_acc(one_lane):
    acc = steady_time_gaps(one_lane_run(one_lane, "acc"), "tail", "mid")
    cacc = steady_time_gaps(one_lane_run(one_lane, "cacc"), "tail", "mid")
    # At 22 m/s, bumper to bumper: ACC's 1.0 s + the 1 m minGap (1.05 s); CACC's 0.1 s (0.15 s).
    assert acc.median() == pytest.approx(1.05, abs=0.05)
    assert cacc.median() == pytest.approx(0.15, abs=0.05)


def test_a_cacc_truck_behind_traffic_keeps_acc_time_gap(one_lane):
    """Only ``fleet_truck`` is the fleet: ``lead`` (a ``slow_truck``) is traffic, on Krauss.
    ``mid`` behind it falls back to ACC's mode (``headwayTimeACC`` 1.0 s); ``tail`` behind
    ``mid`` keeps CACC's 0.1 s."""
    result = one_lane_run(one_lane, "cacc", vtypes="fleet_truck")
    assert set(result.trucks["truck_id"]) == {"mid", "tail"}
    assert steady_time_gaps(result, "mid", "lead").median() == pytest.approx(1.05, abs=0.05)
    assert steady_time_gaps(result, "tail", "mid").median() == pytest.approx(0.15, abs=0.05)


def test_the_copies_keep_the_vtype_and_take_the_model(road, tmp_path):  # noqa: F811
    folder, _ = road
    routes = (str(demand(folder, "copies", THREE)),)
    path, pairs = write_model_vtypes(tmp_path, routes, ("fleet_truck", "slow_truck"), "cacc")
    assert pairs == (("fleet_truck", "fleet_truck_cacc"), ("slow_truck", "slow_truck_cacc"))
    original = read_vtype_attributes(routes, "slow_truck")
    copy = read_vtype_attributes(path, "slow_truck_cacc")
    model = SUMO_DRIVEN["cacc"]
    assert copy["carFollowModel"] == "CACC" and float(copy["tau"]) == model.tau_s
    for name, value in model.parameters:
        assert float(copy[name]) == value
    kept = {k: v for k, v in copy.items() if k not in model.vtype_attributes()}
    assert kept == {k: v for k, v in original.items() if k not in ("tau", "carFollowModel")}
    assert math.isclose(float(copy["maxSpeed"]), 22.0)
