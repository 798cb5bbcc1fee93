"""A fleet at a traffic light in SUMO: its trucks plan the stop at red (never entering on red),
SUMO's own checks hardly ever lower their commanded speed, and each truck's road is the speed
SUMO lets it drive (the lane's limit times its speed factor)."""

from __future__ import annotations

import pytest

from platoon_traci.options import RunOptions
from platoon_traci.simulation import run
from tests.platoon_traci.networks import build_network, static_program

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

LIGHT_X_M = 1200.0
LANE_SPEED_MPS = 20.0
SPEED_FACTOR = 0.9
GREEN_S, YELLOW_S, RED_S = 20, 4, 60
"""The light's one program: red from 24 s to 84 s, when the first trucks arrive."""


@pytest.fixture(scope="module")
def fleet_at_a_light(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fleet_signal")
    nodes = (
        '<node id="a" x="0" y="0"/>'
        f'<node id="b" x="{LIGHT_X_M}" y="0" type="traffic_light"/>'
        '<node id="c" x="3000" y="0"/>'
        f'<node id="n" x="{LIGHT_X_M}" y="200"/><node id="s" x="{LIGHT_X_M}" y="-200"/>'
    )
    edges = (
        f'<edge id="ab" from="a" to="b" numLanes="1" speed="{LANE_SPEED_MPS}"/>'
        f'<edge id="bc" from="b" to="c" numLanes="1" speed="{LANE_SPEED_MPS}"/>'
        '<edge id="nb" from="n" to="b" numLanes="1" speed="14"/>'
        '<edge id="bs" from="b" to="s" numLanes="1" speed="14"/>'
    )
    net = build_network(folder, "signal", nodes, edges)
    phases = ((GREEN_S, "G"), (YELLOW_S, "y"), (RED_S, "r"), (300, "G"))
    program = static_program(folder, net, "b", phases)
    trucks = "".join(
        f'<vehicle id="truck{k}" type="fleet_truck" route="through" depart="{5 * k}" '
        'departSpeed="15"/>'
        for k in range(3)
    )
    routes = folder / "signal.rou.xml"
    routes.write_text(
        '<routes><vType id="fleet_truck" vClass="truck" length="16.5" minGap="1" accel="1" '
        f'decel="5" maxSpeed="25" sigma="0" speedFactor="{SPEED_FACTOR}" speedDev="0"/>'
        f'<route id="through" edges="ab bc"/>{trucks}</routes>'
    )
    return run(
        RunOptions(
            net=str(net),
            traffic=(str(routes),),
            additional=(str(program),),
            platoon_vtypes="fleet_truck",
            duration=160.0,
            record_every=0.1,
        )
    )


def test_the_trucks_stop_at_red_and_never_enter_on_red(fleet_at_a_light):
    result = fleet_at_a_light
    safety = result.summary["safety"]
    assert safety["red_light_entries"] == 0
    assert (result.events["kind"] == "red_light").sum() == 0
    assert safety["collisions"] == 0
    # No truck crossed before the green, and the first planned its stop down to a crawl.
    traj = result.trajectories
    green_s = GREEN_S + YELLOW_S + RED_S
    for truck in ("truck0", "truck1", "truck2"):
        mine = traj[traj["truck_id"] == truck]
        assert mine[mine["edge_id"] == "bc"]["time_s"].min() >= green_s
    first = traj[(traj["truck_id"] == "truck0") & (traj["time_s"] < green_s)]
    assert first["speed_mps"].min() < 1.0
    # ... and drove on through after the green.
    assert set(traj[traj["time_s"] > 150.0]["edge_id"]) == {"bc"}


def test_the_trucks_plan_the_stop_so_sumo_hardly_lowers_their_speed(fleet_at_a_light):
    safety = fleet_at_a_light.summary["safety"]
    assert safety["sumo_override_share"] < 0.01
    # The stop was planned, not left to the safety layer's last resort.
    assert safety["safety_override_steps"] <= 5


def test_a_truck_drives_its_lane_limit_times_its_speed_factor(fleet_at_a_light):
    traj = fleet_at_a_light.trajectories
    top = SPEED_FACTOR * LANE_SPEED_MPS
    assert traj["speed_mps"].max() <= top + 1e-6
    assert traj["speed_mps"].max() > top - 0.5  # it does reach it
