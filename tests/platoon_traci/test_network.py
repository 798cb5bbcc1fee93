"""Lane planning on hand-made networks: index shifts, an exit lane, a lane drop, no path."""

from __future__ import annotations

import math
import re

import pytest
from networks import build_network, edge, line_nodes

from platoon_traci.cycle import InputError
from platoon_traci.network import find_route, plan_route, read_network

LOOKAHEAD_M = 1000.0


def connection(src: str, dst: str, from_lane: int, to_lane: int) -> str:
    return f'<connection from="{src}" to="{dst}" fromLane="{from_lane}" toLane="{to_lane}"/>'


@pytest.fixture(scope="module")
def nets(tmp_path_factory):
    folder = tmp_path_factory.mktemp("nets")
    return {
        # An on-ramp r joins e2 as lane 0, which ends at n2: e1's lanes shift up by one on e2.
        "shift": build_network(
            folder,
            "shift",
            line_nodes(4, {"r0": 200.0}),
            edge("e1", "n0", "n1", 2)
            + edge("e2", "n1", "n2", 3)
            + edge("e3", "n2", "n3", 2)
            + edge("r", "r0", "n1", 1),
            connection("e1", "e2", 0, 1)
            + connection("e1", "e2", 1, 2)
            + connection("r", "e2", 0, 0)
            + connection("e2", "e3", 1, 0)
            + connection("e2", "e3", 2, 1),
        ),
        # The right lane of e2 leads to the exit x only.
        "exit": build_network(
            folder,
            "exit",
            line_nodes(4, {"x0": 2800.0}),
            edge("e1", "n0", "n1", 2)
            + edge("e2", "n1", "n2", 2)
            + edge("e3", "n2", "n3", 1)
            + edge("x", "n2", "x0", 1),
            connection("e1", "e2", 0, 0)
            + connection("e1", "e2", 1, 1)
            + connection("e2", "x", 0, 0)
            + connection("e2", "e3", 1, 0),
        ),
        # Three lanes drop to two: the right lane ends at n2.
        "drop": build_network(
            folder,
            "drop",
            line_nodes(4),
            edge("e1", "n0", "n1", 3) + edge("e2", "n1", "n2", 3) + edge("e3", "n2", "n3", 2),
            connection("e1", "e2", 0, 0)
            + connection("e1", "e2", 1, 1)
            + connection("e1", "e2", 2, 2)
            + connection("e2", "e3", 1, 0)
            + connection("e2", "e3", 2, 1),
        ),
        # e2 is closed to trucks: no truck route from e1 to e3.
        "closed": build_network(
            folder,
            "closed",
            line_nodes(4),
            edge("e1", "n0", "n1", 1)
            + edge("e2", "n1", "n2", 1, 'disallow="truck"')
            + edge("e3", "n2", "n3", 1),
        ),
    }


def plan_of(path, edges):
    return plan_route(read_network(path), edges, str(path))


def test_index_shift_follows_the_connections(nets):
    plan = plan_of(nets["shift"], ("e1", "e2", "e3"))
    lanes = {lane_id: lane for lane_id, lane in plan.lanes.items() if not lane.internal}
    end = plan.length_m
    # e1 lane 0 continues on e2 lane 1 and e3 lane 0 to the end; the ramp lane e2_0 ends at n2.
    assert lanes["e1_0"].stays_until_m == pytest.approx(end)
    assert lanes["e2_1"].stays_until_m == pytest.approx(end)
    assert lanes["e2_0"].stays_until_m == pytest.approx(
        plan.edge_start_m["e2"] + lanes["e2_0"].length_m
    )
    # The platoon keeps right but never enters the acceleration lane.
    assert plan.target_index("e1", 0.0, LOOKAHEAD_M) == 0
    assert plan.target_index("e2", 0.0, LOOKAHEAD_M) == 1
    assert plan.target_index("e3", 0.0, LOOKAHEAD_M) == 0
    assert math.isinf(plan.lane_end_m("e2_1", plan.edge_start_m["e2"]))
    # The route length is the lanes' and the junctions' internal lanes' lengths.
    assert end == pytest.approx(
        sum(plan.edge_lanes[e][0].length_m for e in ("e1", "e2", "e3"))
        + plan.edge_start_m["e2"]
        - plan.edge_lanes["e1"][0].length_m
        + plan.edge_start_m["e3"]
        - plan.edge_start_m["e2"]
        - plan.edge_lanes["e2"][0].length_m,
        abs=1e-6,
    )
    assert 2990.0 < end < 3001.0


def test_an_exit_lane_is_left_a_lookahead_before_it_turns_off(nets):
    plan = plan_of(nets["exit"], ("e1", "e2", "e3"))
    diverge = plan.lanes["e2_0"].stays_until_m
    assert diverge == pytest.approx(plan.edge_start_m["e2"] + plan.lanes["e2_0"].length_m)
    assert plan.lanes["e1_0"].stays_until_m == pytest.approx(diverge)
    # Lane 0 is fine while it stays on the route for the lookahead, then lane 1.
    assert plan.target_index("e1", 100.0, LOOKAHEAD_M) == 0
    leave_at = diverge - LOOKAHEAD_M
    assert plan.target_index("e1", leave_at - 10.0, LOOKAHEAD_M) == 0
    assert plan.target_index("e1", leave_at + 10.0, LOOKAHEAD_M) == 1
    assert plan.lane_end_m("e2_0", diverge - 250.0) == pytest.approx(250.0)


def test_a_dropped_lane_ends_where_it_has_no_continuation(nets):
    plan = plan_of(nets["drop"], ("e1", "e2", "e3"))
    drop = plan.lanes["e2_0"].stays_until_m
    assert drop == pytest.approx(plan.edge_start_m["e2"] + plan.lanes["e2_0"].length_m)
    assert plan.lanes["e1_0"].stays_until_m == pytest.approx(drop)
    assert plan.lanes["e2_1"].stays_until_m == pytest.approx(plan.length_m)
    assert plan.target_index("e2", plan.lanes["e2_0"].length_m - 500.0, LOOKAHEAD_M) == 1
    assert plan.target_index("e3", 0.0, LOOKAHEAD_M) == 0


def test_flat_networks_have_a_level_road_profile(nets):
    plan = plan_of(nets["drop"], ("e1", "e2", "e3"))
    assert plan.road.is_flat and plan.road.max_abs_grade == 0.0
    assert plan.road.speed_limit_at(10.0) == pytest.approx(30.0)


def test_shortest_truck_route_and_no_path(nets):
    net = read_network(nets["shift"])
    assert find_route(net, "e1", "e3", "shift") == ("e1", "e2", "e3")
    with pytest.raises(InputError, match="no route for trucks from edge 'e1' to edge 'e3'"):
        find_route(read_network(nets["closed"]), "e1", "e3", "closed")
    with pytest.raises(InputError, match="'nope' is not in network"):
        find_route(net, "e1", "nope", "shift")


@pytest.mark.parametrize(
    ("edges", "message"),
    [
        (("e1", "e3"), "no connection from 'e1' to 'e3'"),
        (("e1", "e9"), "'e9' is not in network"),
        ((":n1_0",), "internal"),
        ((), "at least one edge"),
    ],
)
def test_bad_routes_are_refused(nets, edges, message):
    with pytest.raises(InputError, match=message):
        plan_of(nets["shift"], edges)


def test_a_route_through_a_lane_closed_to_trucks_is_refused(nets):
    with pytest.raises(InputError, match="'e2' has no lane that allows"):
        plan_of(nets["closed"], ("e1", "e2", "e3"))


def test_unreadable_network(tmp_path):
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='x'")
    with pytest.raises(InputError, match="cannot be read"):
        read_network(broken)
    with pytest.raises(InputError, match="not found"):
        read_network(tmp_path / "none.net.xml")


def test_the_motorway_demand_generator_knows_the_network():
    """make_demand.py places vehicles by route position: its table must match the network."""
    import importlib.util

    from sumo_scenarios import paths

    folder = paths.scenario_dir("motorway")
    spec = importlib.util.spec_from_file_location("make_demand", folder / "make_demand.py")
    make_demand = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_demand)
    plan = plan_of(folder / "motorway.net.xml", tuple(make_demand.MAIN))
    for edge_id, start in make_demand.MAIN_START_M.items():
        assert plan.edge_start_m[edge_id] == pytest.approx(start, abs=0.05)
        assert len(plan.edge_lanes[edge_id]) == make_demand.MAIN_LANES[edge_id]
    assert plan.length_m == pytest.approx(17000.0, abs=1.0)


@pytest.fixture(scope="module")
def ramp_net(tmp_path_factory):
    """Flat for 1 km, then 30 m up over 1 km (3 %), then 20 m down over 1 km (-2 %)."""
    nodes = (
        '<node id="n0" x="0" y="0" z="10"/><node id="n1" x="1000" y="0" z="10"/>'
        '<node id="n2" x="2000" y="0" z="40"/><node id="n3" x="3000" y="0" z="20"/>'
    )
    return build_network(
        tmp_path_factory.mktemp("ramp"),
        "ramp",
        nodes,
        edge("e1", "n0", "n1", 1) + edge("e2", "n1", "n2", 1) + edge("e3", "n2", "n3", 1),
    )


def test_the_grade_is_rise_over_run_of_the_lanes(ramp_net):
    plan = plan_of(ramp_net, ("e1", "e2", "e3"))
    road = plan.road
    middle = {e: plan.edge_start_m[e] + 0.5 * plan.edge_lanes[e][0].length_m for e in plan.edges}
    assert road.grade_at(middle["e1"]) == 0.0
    assert road.grade_at(middle["e2"]) == pytest.approx(0.03, rel=1e-12)
    assert road.grade_at(middle["e3"]) == pytest.approx(-0.02, rel=1e-12)
    assert road.elevation_gain_m == pytest.approx(30.0, abs=0.01)
    assert road.elevation_loss_m == pytest.approx(20.0, abs=0.01)


def test_the_arterial_demand_is_its_generators_and_the_network_has_its_lights():
    """demand.rou.xml is what make_demand.py writes with its defaults, and the platoon's route
    crosses the 11 signalised junctions every 400 m."""
    import importlib.util

    import sumolib

    from sumo_scenarios import paths
    from sumo_scenarios.catalog import SCENARIOS

    folder = paths.scenario_dir("arterial")
    spec = importlib.util.spec_from_file_location("arterial_demand", folder / "make_demand.py")
    generator = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generator)
    text = generator.demand(11, 700.0, 180.0, 300.0, 0.06, 8.0, 2000.0)
    assert text == (folder / "demand.rou.xml").read_text()
    ids = _vehicle_ids(text)
    assert ids and not any(v == "hdv" or v.startswith("truck") for v in ids)  # the tool's own
    net = sumolib.net.readNet(str(folder / "arterial.net.xml"))
    assert len(net.getTrafficLights()) == 11
    plan = plan_of(folder / "arterial.net.xml", SCENARIOS["arterial"].route_edges)
    assert plan.length_m == pytest.approx(4800.0, abs=1.0)


def _vehicle_ids(routes_xml: str) -> list[str]:
    import re

    return re.findall(r'<(?:vehicle|flow) id="([^"]+)"', routes_xml)


def test_the_hilly_traffic_is_its_generators_and_knows_the_network():
    """traffic.rou.xml is what make_demand.py writes with its defaults; its edge lengths are the
    network's, and no vehicle stands where the platoon is inserted."""
    import importlib.util

    from sumo_scenarios import paths
    from sumo_scenarios.catalog import SCENARIOS

    folder = paths.scenario_dir("hilly")
    spec = importlib.util.spec_from_file_location("hilly_demand", folder / "make_demand.py")
    generator = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generator)
    text = generator.demand(7, 6.0, 1200.0, 3600.0)
    assert text == (folder / "traffic.rou.xml").read_text()
    plan = plan_of(folder / "hilly.net.xml", SCENARIOS["hilly"].route_edges)
    for edge_id, length in zip(generator.EDGES, generator.EDGE_LENGTHS_M, strict=True):
        assert plan.edge_lanes[edge_id][0].length_m == pytest.approx(length, abs=0.01)
        assert len(plan.edge_lanes[edge_id]) == generator.LANES
    ids = _vehicle_ids(text)
    assert ids and not any(v == "hdv" or v.startswith("truck") for v in ids)
    starts = [float(p) for p in re.findall(r'route="bg_route_0"[^>]*departPos="([\d.]+)"', text)]
    assert starts and min(starts) >= generator.PLATOON_CLEAR_M
