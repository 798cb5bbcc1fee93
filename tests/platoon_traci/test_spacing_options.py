"""The spacing policy and the safe-gap model a run gets: the paper's on its highway, the real
roads' everywhere else, and the options that change them."""

from __future__ import annotations

import pytest

from controllers.params import SAFETY_MODELS, SafetyParams, UnconnectedFollowingParams
from controllers.platoon import PlatoonParams
from platoon_sweep.cases import parse_run_args
from platoon_traci.cycle import InputError
from platoon_traci.options import RunOptions, controllers_of
from sumo_scenarios import paths

MERGE_NET = str(paths.scenario_dir("merge_3km") / "merge.net.xml")


def params_of(*argv: str) -> PlatoonParams:
    return controllers_of(RunOptions.from_namespace(parse_run_args(list(argv))))


def test_the_papers_highway_keeps_the_papers_spacing_and_laboratory():
    params = params_of()
    assert params == PlatoonParams()  # every default: Table I and II, the laboratory
    assert params.spacing.policy == "constant"
    assert params.safety == SafetyParams()
    assert params.platoon_gap_m == 5.0 and params.platoon_time_gap_s == 0.0


@pytest.mark.parametrize(
    "argv",
    [
        ("--scenario", "motorway"),
        ("--scenario", "arterial"),
        ("--scenario", "hilly"),
        ("--net", MERGE_NET, "--route-edges", "m0 m1 m2"),
    ],
)
def test_every_other_road_gets_the_time_gap_policy_and_the_road_model(argv):
    params = params_of(*argv)
    assert params.spacing.policy == "time-gap"
    road = SAFETY_MODELS["road"]
    assert params.safety.min_gap_m == road["safety.min_gap_m"] == 2.0
    assert params.safety.in_plans and params.safety.lag_and_latency
    assert params.signals.knowledge == "reactive" and params.safety.replan_on_events
    assert params.unconnected.time_gap_s == 2.0
    # Between trucks d0 + h v; behind the HDV (a car) the time gap kept behind traffic.
    assert (params.platoon_gap_m, params.platoon_time_gap_s) == (3.0, 0.6)
    leader = params.leader_dmpc()
    assert (leader.desired_gap_m, leader.time_headway_s) == (5.0, 2.0)
    follower = params.connected_dmpc()
    assert (follower.desired_gap_m, follower.time_headway_s) == (3.0, 0.6)
    assert (params.eco_leader().gap_min_m, params.eco_leader().gap_max_m) == (5.0, 45.0)
    assert params.hdv_time_gap_s == 2.0


def test_the_options_choose_either_on_any_road():
    lab = params_of("--scenario", "motorway", "--spacing", "constant", "--safety-model", "paper")
    assert lab.spacing.policy == "constant" and lab.safety == SafetyParams()
    assert lab.unconnected == UnconnectedFollowingParams()
    road = params_of("--spacing", "time-gap", "--time-gap", "0.8", "--standstill-gap", "4")
    assert (road.platoon_gap_m, road.platoon_time_gap_s) == (4.0, 0.8)
    assert road.safety == SafetyParams()  # the paper's highway keeps its laboratory model
    tuned = params_of("--scenario", "motorway", "--param", "safety.min_gap_m=1.5")
    assert tuned.safety.min_gap_m == 1.5  # --param after the model


@pytest.mark.parametrize(
    "argv, message",
    [
        (("--scenario", "motorway", "--gap", "10"), "--gap sets the constant spacing"),
        (("--time-gap", "1.0"), "--time-gap needs --spacing time-gap"),
        (("--standstill-gap", "4"), "--standstill-gap needs --spacing time-gap"),
        (
            ("--scenario", "motorway", "--standstill-gap", "1"),
            "spacing.standstill_gap_m = 1 m is below the safety layer's standstill gap",
        ),
        (("--spacing", "time-gap", "--time-gap", "-1"), "--time-gap: SpacingParams.time_gap_s"),
    ],
)
def test_contradicting_spacing_options_are_refused_with_a_reason(argv, message):
    with pytest.raises(InputError, match=message):
        params_of(*argv)


@pytest.mark.sumo
@pytest.mark.parametrize(("strategy", "min_gap_m"), [("dmpc", 2.0), ("cacc", 1.0), ("acc", 1.0)])
def test_sumo_checks_take_the_road_model_only_for_the_trucks_we_control(strategy, min_gap_m):
    """The road model's standstill gap and reaction time become SUMO's minGap and tau of the
    trucks our controllers drive; the trucks SUMO drives keep their baseline's vType."""
    from platoon_traci.scenario import ScenarioParams
    from platoon_traci.simulation import make_world

    params = params_of("--scenario", "motorway")
    scenario = ScenarioParams(
        strategy=strategy,
        network_path=str(paths.scenario_dir("motorway") / "motorway.net.xml"),
        route_edges=("m1", "m2"),
        traffic_paths=(),
    )
    setup = make_world("sumo", scenario, params).setup
    assert setup.truck_min_gap_m == min_gap_m
    assert (setup.truck_reaction_s is None) == (strategy != "dmpc")
