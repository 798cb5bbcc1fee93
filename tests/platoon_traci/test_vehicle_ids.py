"""The platoon's SUMO ids cannot collide with the user's demand: a prefix (``platoon.`` by
default) that records and outputs never show, checked against the demand's ids."""

from __future__ import annotations

import pytest
from networks import build_network, edge, line_nodes

from controllers.platoon import PlatoonParams
from platoon_traci.cycle import InputError
from platoon_traci.options import Resolved, derived_from_run
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world, run
from platoon_traci.sumo_world import check_vehicle_ids, read_demand_ids
from platoon_traci.sumocfg import read_sumocfg

NAMES = ("hdv", "truck0", "truck1")

DEMAND = """<routes>
    <vType id="slow_truck" vClass="truck" length="12" maxSpeed="4"/>
    <route id="ahead" edges="e0 e1 e2"/>
    <route id="later" edges="e1 e2"/>
    <vehicle id="truck0" type="slow_truck" route="ahead" depart="0" departLane="0"
             departPos="300" departSpeed="0"/>
    <flow id="f" route="later" begin="0" end="60" period="6" departLane="1" departSpeed="max"/>
</routes>
"""


@pytest.fixture(scope="module")
def user_config(tmp_path_factory):
    """A user's sumocfg on a 3 km, two-lane line whose demand names a slow truck ``truck0``
    (as osmWebWizard does) 300 m ahead of the platoon in its lane, and a flow ``f``."""
    folder = tmp_path_factory.mktemp("user")
    edges = "".join(edge(f"e{i}", f"n{i}", f"n{i + 1}", 2) for i in range(3))
    build_network(folder, "line", line_nodes(4), edges)
    (folder / "demand.rou.xml").write_text(DEMAND)
    (folder / "user.sumocfg").write_text(
        "<configuration><input>"
        '<net-file value="line.net.xml"/><route-files value="demand.rou.xml"/>'
        '</input><time><end value="100"/></time></configuration>'
    )
    return read_sumocfg(folder / "user.sumocfg")


def _scenario(config, **kwargs) -> ScenarioParams:
    return ScenarioParams(
        duration_s=60.0,
        network_path=config.network_path,
        route_edges=("e0", "e1", "e2"),
        traffic_paths=config.route_paths,
        n_trucks=2,
        **kwargs,
    )


def test_demand_ids_are_vehicles_trips_persons_containers_and_flows(tmp_path):
    path = tmp_path / "d.rou.xml"
    path.write_text(
        '<routes><vehicle id="truck0" depart="0"/><trip id="t" depart="0"/>'
        '<person id="p" depart="0"/><container id="c" depart="0"/>'
        '<flow id="f" begin="0" end="9" number="3"/><personFlow id="pf" begin="0"/></routes>'
    )
    demand = read_demand_ids([str(path)])
    for sumo_id in ("truck0", "t", "p", "c", "f.0", "f.17", "pf.2"):
        assert demand.clash(sumo_id).startswith(f"{path}: <"), sumo_id
    assert demand.clash("truck0") == f"{path}: <vehicle>"
    assert demand.clash("f.1") == f"{path}: <flow>"
    for free in ("hdv", "f", "f.x", "f.", "platoon.truck0", "pf"):
        assert demand.clash(free) == "", free


def test_an_unparsable_demand_file_is_left_to_sumos_message(tmp_path):
    path = tmp_path / "broken.rou.xml"
    path.write_text('<routes><vehicle id="truck0" depart="0"/><vehicle id="x"')
    assert read_demand_ids([str(path)]).clash("truck0")  # what came before the fault
    assert not read_demand_ids([str(tmp_path / "missing.rou.xml")]).objects


def test_a_prefix_that_clashes_is_refused_naming_the_id_and_the_file(tmp_path):
    path = tmp_path / "d.rou.xml"
    path.write_text('<routes><vehicle id="p_truck1" depart="0"/></routes>')
    demand = read_demand_ids([str(path)])
    check_vehicle_ids("", NAMES, demand)
    with pytest.raises(InputError) as refused:
        check_vehicle_ids("p_", NAMES, demand)
    assert str(refused.value) == (
        f"the platoon's vehicle id 'p_truck1' is already in the demand ({path}: <vehicle>): "
        "choose another --vehicle-id-prefix than 'p_'"
    )


@pytest.mark.parametrize("prefix", ["a b", "x|", "a,b", 'q"'])
def test_a_prefix_with_a_character_sumo_refuses_is_refused(prefix):
    with pytest.raises(ValueError, match="--vehicle-id-prefix .* has a character SUMO does not"):
        ScenarioParams(vehicle_id_prefix=prefix)


@pytest.mark.sumo
def test_a_demand_with_its_own_truck0_runs_and_the_records_keep_the_names(user_config):
    scenario = _scenario(user_config)
    assert scenario.vehicle_id_prefix == "platoon."
    result = run(Resolved(scenario, derived_from_run(PlatoonParams(), scenario), "sumo"))
    frame = result.trajectories
    assert set(frame["vehicle_id"]) == set(NAMES)
    assert len(frame) == len(NAMES) * 600
    hdv = frame[frame["vehicle_id"] == "hdv"]
    # The demand's truck0 is ahead of the HDV: its id in the records says it is the demand's.
    assert "demand:truck0" in set(hdv["predecessor_id"])
    leader = frame[frame["vehicle_id"] == "truck0"]
    assert set(leader["predecessor_id"].dropna()) == {"hdv"}
    assert result.summary["collisions"] == 0 and result.summary["teleports"] == 0
    assert set(result.summary["ssm"]["conflicts"]) == {"truck0", "truck1"}


@pytest.mark.sumo
def test_the_same_demand_without_a_prefix_is_refused_before_sumo_starts(user_config):
    scenario = _scenario(user_config, vehicle_id_prefix="")
    with pytest.raises(InputError, match=r"vehicle id 'truck0' is already in the demand \(.*"):
        make_world("sumo", scenario, derived_from_run(PlatoonParams(), scenario))


def test_the_users_sumocfg_says_which_keys_are_ignored(user_config):
    assert user_config.ignored == ("end",)
    assert user_config.warnings == (
        f"warning: {user_config.path}: end is ignored "
        "(the run lasts the drive cycle or --duration)",
    )
