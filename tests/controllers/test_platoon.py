"""Serial platoon step (Algorithm 1) and the strategy registry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.dmpc import DmpcFollower, SpacingBound
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.idm import IdmDriver
from controllers.interface import STATUS_OK, Command, Observation, Plan
from controllers.params import (
    DmpcParams,
    EcoNmpcParams,
    EcoPlusParams,
    IdmParams,
    SafetyParams,
    UnconnectedFollowingParams,
)
from controllers.platoon import (
    STRATEGIES,
    PlatoonController,
    PlatoonParams,
    TruckMeasurement,
    build_platoon,
)
from controllers.v2v import V2VParams

N = 10


class RecordingController:
    """Fake controller: remembers what it observed, answers with a plan of its own."""

    def __init__(self, name: str, calls: list, sample_time_s: float = 1.0) -> None:
        self.name, self.calls, self.sample_time_s = name, calls, sample_time_s
        self.observations: list[Observation] = []
        self.plans: list[Plan] = []
        self.resets = 0

    def step(self, observation: Observation) -> Command:
        self.calls.append(self.name)
        self.observations.append(observation)
        k = len(self.plans)
        plan = Plan(
            u_mps2=np.full(N, k),
            accel_mps2=np.zeros(N + 1),
            speed_mps=np.full(N + 1, 10.0 + k),
            gap_m=np.full(N + 1, 5.0),
            spacing_error_m=np.full(N + 1, 0.1 * k),
        )
        self.plans.append(plan)
        return Command(u_mps2=float(k), plan=plan)

    def reset(self) -> None:
        self.resets += 1


def measurements(n: int, leader_gap: float = 25.0, gap: float = 5.0, speed: float = 20.0):
    return [
        TruckMeasurement(
            leader_gap if i == 0 else gap + 0.5 * i,
            speed - 0.1 * i,
            0.01 * i,
            speed - 0.1 * (i - 1) if i else speed,
        )
        for i in range(n)
    ]


# --- registry --------------------------------------------------------------------------------


def test_registry_names():
    assert set(STRATEGIES) == {"eco", "eco-plus", "eco-traffic", "dmpc", "idm"}


@pytest.mark.parametrize("n_trucks", [1, 2, 4])
def test_build_eco(n_trucks):
    platoon = build_platoon("eco", n_trucks)
    assert len(platoon) == n_trucks
    assert isinstance(platoon.controllers[0], EcoNmpcLeader)
    followers = platoon.controllers[1:]
    assert all(isinstance(c, DmpcFollower) for c in followers)
    assert [c.spacing_bound for c in followers] == (
        [SpacingBound.FIRST_FOLLOWER] + [SpacingBound.STRING] * (n_trucks - 2)
    )[: n_trucks - 1]
    assert platoon.sample_time_s == 1.0
    assert platoon.desired_gap_m == 5.0


@pytest.mark.parametrize("n_trucks", [1, 2, 4])
def test_build_dmpc(n_trucks):
    platoon = build_platoon("dmpc", n_trucks)
    assert len(platoon) == n_trucks
    assert all(isinstance(c, DmpcFollower) for c in platoon.controllers)
    # The baseline leader follows the HDV with the follower-1 bound (-d_m).
    expected = [SpacingBound.FIRST_FOLLOWER] * min(n_trucks, 2) + [SpacingBound.STRING] * (
        n_trucks - 2
    )
    assert [c.spacing_bound for c in platoon.controllers] == expected


@pytest.mark.parametrize("n_trucks", [1, 2, 4])
def test_build_idm(n_trucks):
    platoon = build_platoon("idm", n_trucks)
    assert len(platoon) == n_trucks
    assert all(isinstance(c, IdmDriver) for c in platoon.controllers)
    assert len({id(c) for c in platoon.controllers}) == n_trucks  # one driver per truck


@pytest.mark.parametrize("n_trucks", [1, 2, 4])
def test_build_eco_plus(n_trucks):
    platoon = build_platoon("eco-plus", n_trucks)
    leader = platoon.controllers[0]
    assert isinstance(leader, EcoNmpcLeader)
    assert all(isinstance(c, DmpcFollower) for c in platoon.controllers[1:])
    # Its followers' drag at d_s = 5 m (eq. 12-13), written out: follower 1, then 2, 3, ...
    first = 0.57 * (0.1522 * 5.0**0.2111 + 0.5260)
    later = 0.57 * (0.0726 * 5.0**0.2842 + 0.5794)
    expected = (first, later, later)[: n_trucks - 1]
    np.testing.assert_allclose(leader.params.follower_drag_coeffs, expected, rtol=1e-12)
    # The rest of its design is eco's: the same bounds, limits, Ts and solver.
    eco = PlatoonParams().eco
    assert (leader.params.gap_min_m, leader.params.gap_max_m) == (eco.gap_min_m, eco.gap_max_m)
    assert leader.params.limits == eco.limits and leader.sample_time_s == eco.sample_time_s


def test_eco_plus_plan_is_longer_and_feeds_the_followers():
    platoon = build_platoon("eco-plus", 3)
    preview = np.full(PlatoonParams().preview_steps + 1, 20.0)
    ms = [TruckMeasurement(25.0, 20.0, 0.0, 20.0)] + [
        TruckMeasurement(5.0, 20.0, 0.0, 20.0) for _ in range(2)
    ]
    commands = platoon.step(ms, preview)
    assert commands[0].plan.speed_mps.shape == (31,)  # 10 + 4 x 5 control periods
    assert [c.plan.speed_mps.shape for c in commands[1:]] == [(N + 1,)] * 2
    assert all(c.status == STATUS_OK for c in commands)


@pytest.mark.parametrize("strategy", ["eco", "eco-plus", "eco-traffic", "dmpc", "idm"])
@pytest.mark.parametrize("n_trucks", [1, 2, 4])
def test_built_platoons_step_at_equilibrium(strategy, n_trucks):
    platoon = build_platoon(strategy, n_trucks)
    gap = 5.0 if strategy != "idm" else 53.6  # IDM: s0 + vT at 20 m/s
    ms = [
        TruckMeasurement(25.0 if i == 0 and strategy.startswith("eco") else gap, 20.0, 0.0, 20.0)
        for i in range(n_trucks)
    ]
    commands = platoon.step(ms, np.full(PlatoonParams().preview_steps + 1, 20.0))
    assert len(commands) == n_trucks
    assert all(c.status == STATUS_OK for c in commands)
    assert all(np.isfinite(c.u_mps2) and -4.0 <= c.u_mps2 <= 4.0 for c in commands)


def test_params_reach_the_controllers():
    params = PlatoonParams(
        dmpc=DmpcParams(desired_gap_m=8.0, input_weight=3.0), idm=IdmParams(time_headway_s=1.5)
    )
    dmpc = build_platoon("dmpc", 2, params)
    assert dmpc.desired_gap_m == 8.0
    assert all(c.params.input_weight == 3.0 for c in dmpc.controllers)
    assert build_platoon("idm", 2, params).controllers[1].params.time_headway_s == 1.5


def test_unknown_strategy_names_the_choices():
    choices = r"eco, eco-plus, eco-traffic, dmpc, idm"
    with pytest.raises(ValueError, match=r"unknown strategy 'ecoo'.*" + choices):
        build_platoon("ecoo", 2)


@pytest.mark.parametrize("n_trucks", [0, -1])
def test_empty_platoon_is_refused(n_trucks):
    with pytest.raises(ValueError, match="at least one truck"):
        build_platoon("idm", n_trucks)


def test_platoon_params_must_share_period_and_cover_the_dmpc_horizon():
    with pytest.raises(ValueError, match="one control period"):
        PlatoonParams(idm=IdmParams(sample_time_s=0.5))
    with pytest.raises(ValueError, match="must cover the DMPC horizon"):
        PlatoonParams(eco=EcoNmpcParams(horizon_steps=8))
    # A longer leader plan is fine: followers read its first N + 1 samples.
    assert PlatoonParams().preview_steps == 10 + 4 * 5  # eco-plus's plan, the longest
    # Eco-plus keeps eco's design and adds its tail to eco's horizon.
    assert PlatoonParams(eco=EcoNmpcParams(horizon_steps=15)).preview_steps == 15 + 4 * 5
    assert PlatoonParams(eco_plus=EcoPlusParams(tail_stages=0)).preview_steps == 10


@pytest.mark.parametrize(
    ("changes", "named"),
    [
        ({"dmpc": DmpcParams(desired_gap_m=0.0)}, "dmpc.desired_gap_m = 0 m"),
        ({"dmpc": DmpcParams(desired_gap_m=0.4)}, "dmpc.desired_gap_m = 0.4 m"),
        ({"eco": EcoNmpcParams(gap_min_m=0.1)}, "eco.gap_min_m = 0.1 m"),
        ({"idm": IdmParams(jam_distance_m=0.0)}, "idm.jam_distance_m = 0 m"),
        (
            {"unconnected": UnconnectedFollowingParams(standstill_gap_m=0.2)},
            "unconnected.standstill_gap_m = 0.2 m",
        ),
    ],
)
def test_standstill_gaps_below_the_safety_floor_are_refused(changes, named):
    """A gap a controller aims at must be one the safety layer lets a truck keep."""
    with pytest.raises(ValueError, match=rf"{named} is below .* safety.min_gap_m = 0.5 m"):
        PlatoonParams(**changes)
    # The same gap is fine once the floor is below it.
    PlatoonParams(**changes, safety=SafetyParams(min_gap_m=0.0))


@pytest.mark.parametrize("delay_s", [0.5, 1.25, 2.999])
def test_v2v_delay_between_control_instants_is_refused(delay_s):
    with pytest.raises(ValueError, match="whole multiple of the control period"):
        PlatoonParams(v2v=V2VParams(delay_s=delay_s))
    PlatoonParams(v2v=V2VParams(delay_s=3.0))


def observation_at_rest() -> Observation:
    return Observation(gap_m=5.0, speed_mps=0.0, accel_mps2=0.0, predecessor_speed_mps=0.0)


def test_dmpc_never_plans_a_gap_below_the_safety_floor():
    """d_s = 3 m with d_m = 3 m would let the first follower plan a zero gap: the lower
    spacing-error bound is raised to min_gap - d_s; the string bound likewise."""
    params = PlatoonParams(dmpc=DmpcParams(desired_gap_m=3.0))
    controller = build_platoon("eco", 3, params)
    first, second = (truck.connected for truck in controller.trucks[1:])
    assert first.spacing_error_bounds(observation_at_rest())[0] == pytest.approx(0.5 - 3.0)
    wide = DmpcParams(desired_gap_m=3.0, string_bound_floor_m=10.0)
    string = DmpcFollower(wide, spacing_bound=SpacingBound.STRING, min_gap_m=0.5)
    assert string.spacing_error_bounds(observation_at_rest()) == pytest.approx((-2.5, 10.0))
    # The paper's d_s = 5 m, d_m = 3 m: the floor (-4.5 m) is below -d_m, nothing moves.
    default = build_platoon("eco", 2, PlatoonParams()).trucks[1].connected
    assert default.spacing_error_bounds(observation_at_rest()) == (-3.0, math.inf)
    with pytest.raises(ValueError, match="min_gap_m"):
        DmpcFollower(DmpcParams(desired_gap_m=3.0), min_gap_m=4.0)


# --- the serial step -------------------------------------------------------------------------


def test_serial_step_passes_each_plan_to_the_next_truck():
    calls: list[str] = []
    fakes = [RecordingController(f"truck{i}", calls) for i in range(4)]
    platoon = PlatoonController(fakes, desired_gap_m=5.0)
    ms = measurements(4)
    preview = np.linspace(20.0, 21.0, N + 1)
    commands = platoon.step(ms, preview)

    assert calls == ["truck0", "truck1", "truck2", "truck3"]  # leader first, then in order
    assert [c.plan for c in commands] == [f.plans[0] for f in fakes]

    leader_obs = fakes[0].observations[0]
    assert leader_obs.predecessor_plan is None
    np.testing.assert_array_equal(leader_obs.preview_speed_mps, preview)  # the oracle
    assert math.isnan(leader_obs.predecessor_spacing_error_m)

    for i in range(1, 4):
        obs = fakes[i].observations[0]
        assert obs.predecessor_plan is commands[i - 1].plan  # follower i-1's plan of this instant
        assert obs.preview_speed_mps is None
        assert (obs.gap_m, obs.speed_mps, obs.accel_mps2, obs.predecessor_speed_mps) == (
            ms[i].gap_m,
            ms[i].speed_mps,
            ms[i].accel_mps2,
            ms[i].predecessor_speed_mps,
        )
        if i == 1:
            assert math.isnan(obs.predecessor_spacing_error_m)  # the leader has no spacing error
        else:
            assert obs.predecessor_spacing_error_m == pytest.approx(ms[i - 1].gap_m - 5.0)


def test_plans_of_the_same_instant_are_used_over_several_steps():
    calls: list[str] = []
    fakes = [RecordingController(f"truck{i}", calls) for i in range(3)]
    platoon = PlatoonController(fakes, desired_gap_m=5.0)
    for _ in range(3):
        platoon.step(measurements(3), np.full(N + 1, 20.0))
    for k in range(3):
        for i in (1, 2):
            assert fakes[i].observations[k].predecessor_plan is fakes[i - 1].plans[k]


def test_reset_resets_every_truck():
    fakes = [RecordingController(f"truck{i}", []) for i in range(3)]
    PlatoonController(fakes, desired_gap_m=5.0).reset()
    assert [f.resets for f in fakes] == [1, 1, 1]


def test_measurement_count_must_match():
    platoon = PlatoonController([RecordingController("a", []), RecordingController("b", [])], 5.0)
    with pytest.raises(ValueError, match="3 measurements for 2 trucks"):
        platoon.step(measurements(3), np.full(N + 1, 20.0))


def test_trucks_must_share_the_control_period():
    with pytest.raises(ValueError, match="one control period"):
        PlatoonController(
            [RecordingController("a", [], 1.0), RecordingController("b", [], 0.5)], 5.0
        )


def test_empty_controller_list_is_refused():
    with pytest.raises(ValueError, match="at least one truck"):
        PlatoonController([], 5.0)
