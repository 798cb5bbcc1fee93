"""A fleet's V2V channel, link degradation and solver-fault streams (controllers.fleet), without
SUMO: two trucks of one platoon driven at the control instants by hand."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from controllers.fleet import FleetController
from controllers.formation import FOLLOWER, LEADER, Role
from controllers.params import SolverFaultParams
from controllers.platoon import PlatoonParams, TruckMeasurement
from controllers.v2v import V2VParams

LEAD = Role(LEADER, 0, 0, 2, None)
FOLLOW = Role(FOLLOWER, 0, 1, 2, "lead")
ROLES = {"lead": LEAD, "back": FOLLOW}


def _measurements(gap_m: float = 20.0, speed_mps: float = 20.0) -> dict[str, TruckMeasurement]:
    return {
        "lead": TruckMeasurement(np.nan, speed_mps, 0.0, np.nan, connected=False, ahead_id=""),
        "back": TruckMeasurement(gap_m, speed_mps, 0.0, speed_mps, True, ahead_id="lead"),
    }


def _fleet(**v2v) -> FleetController:
    params = replace(PlatoonParams(), v2v=V2VParams(**v2v))
    fleet = FleetController(params, None, "eco")
    fleet.add("lead", None)
    fleet.add("back", None)
    return fleet


def test_a_perfect_channel_gives_the_follower_its_predecessor_plan_of_the_same_instant():
    fleet = _fleet()
    commands = fleet.step(0.0, _measurements(), ROLES)
    back = fleet.trucks["back"]
    assert back._active in back._followers.values()  # the DMPC behind the plan
    assert fleet.take_link_events() == []
    assert fleet.channel.counts.sent == 2 and fleet.channel.counts.lost == 0
    assert commands["back"].plan is not None


def test_a_delayed_channel_degrades_the_link_then_restores_it_after_recover_after_s():
    # 1 s latency: no plan at the first instant (degraded), then plans 1 s old, within the
    # degrade threshold of 1.5 s here, for recover_after_s = 3 s.
    fleet = _fleet(delay_s=1.0, degrade_after_s=1.5, recover_after_s=3.0)
    kinds, offsets = [], []
    for t in range(6):
        fleet.step(float(t), _measurements(gap_m=60.0), ROLES)
        back = fleet.trucks["back"]
        following_plan = back._active in back._followers.values()
        kinds += [(when, kind) for when, _, kind, _ in fleet.take_link_events()]
        assert following_plan == (t >= 4), t
        offsets.append(back.gap_offset_m)
    assert kinds == [(0.0, "v2v_degraded"), (4.0, "v2v_restored")]
    # Restored with a gap of 60 m: it closes up from there as a joiner, at the catch-up margin,
    # not in one step.
    back = fleet.trucks["back"]
    margin = back.params.formation.catch_up_speed_margin_mps
    assert offsets[4] == pytest.approx(60.0 - back._desired_gap_m(20.0))
    assert offsets[5] == pytest.approx(offsets[4] - margin * 1.0)


def test_a_lost_plan_is_counted_and_a_truck_that_leaves_takes_its_link_along():
    fleet = _fleet(loss=0.5, seed=3)
    for t in range(20):
        fleet.step(float(t), _measurements(), ROLES)
    assert 0 < fleet.channel.counts.lost < fleet.channel.counts.sent == 40
    fleet.remove("lead")
    assert "lead" not in fleet.channel._queues


def test_each_truck_draws_its_solver_faults_from_its_own_stream():
    params = replace(PlatoonParams(), solver_faults=SolverFaultParams(failure_rate=0.5, seed=1))
    fleet = FleetController(params, None, "eco")
    for truck in ("a", "b"):
        fleet.add(truck, None)
    solo = {truck: Role("solo", i, 0, 1, None) for i, truck in enumerate(("a", "b"))}
    m = TruckMeasurement(np.nan, 20.0, 0.0, np.nan, connected=False)
    failed = {"a": [], "b": []}
    for t in range(30):
        for truck, command in fleet.step(float(t), {"a": m, "b": m}, solo).items():
            failed[truck].append(command.solved_by == "fallback")
    assert 0 < sum(failed["a"]) < 30 and 0 < sum(failed["b"]) < 30
    assert failed["a"] != failed["b"]  # one stream each, not the same draws


def test_every_truck_acts_on_noisy_measurements_and_nothing_measured_stays_nothing(monkeypatch):
    from controllers.fleet import FleetTruckControl
    from controllers.sensors import SensorNoiseParams

    params = replace(PlatoonParams(), noise=SensorNoiseParams(gap_std_m=1.0, speed_std_mps=0.5))
    fleet = FleetController(params, None, "eco")
    fleet.add("lead", None)
    fleet.add("back", None)
    seen = {}
    original = FleetTruckControl.step

    def step(control, time_s, m, *rest):
        seen[control.ordinal] = m
        return original(control, time_s, m, *rest)

    monkeypatch.setattr(FleetTruckControl, "step", step)
    exact = _measurements(gap_m=30.0)
    fleet.step(0.0, exact, ROLES)
    lead, back = seen[0], seen[1]
    assert np.isnan(lead.gap_m) and np.isnan(lead.predecessor_speed_mps)  # a free road
    assert lead.speed_mps != exact["lead"].speed_mps
    assert back.gap_m != 30.0 and abs(back.gap_m - 30.0) < 6.0


def test_the_estimator_tracks_its_own_states_with_nothing_ahead_and_restarts_on_a_vehicle():
    from controllers.estimator import EstimatorParams, KalmanEstimator

    estimator = KalmanEstimator(EstimatorParams(kind="kalman"), 0.1, 0.5, 0.2)
    for _ in range(50):
        estimator.update(np.nan, 20.0, 0.0, np.nan, key=("", False, False))
    gap, speed, accel, ahead, ahead_accel = estimator.estimate()
    assert np.isnan(gap) and np.isnan(ahead) and np.isnan(ahead_accel)
    assert speed == pytest.approx(20.0) and accel == pytest.approx(0.0, abs=1e-9)
    estimator.fuse_broadcast(22.0, 0.0)  # nothing ahead to fuse it with: ignored
    assert np.isnan(estimator.estimate()[3])
    estimator.update(40.0, 20.0, 0.0, 21.0, key=("car", False, False))
    gap, speed, _, ahead, _ = estimator.estimate()
    assert gap == pytest.approx(40.0, abs=0.5) and ahead == pytest.approx(21.0, abs=0.3)
    assert speed == pytest.approx(20.0, abs=0.05)


def test_a_fleet_with_the_estimator_acts_on_each_trucks_estimates():
    from controllers.estimator import EstimatorParams
    from controllers.sensors import SensorNoiseParams

    params = replace(
        PlatoonParams(),
        noise=SensorNoiseParams(gap_std_m=1.0, speed_std_mps=0.3, seed=2),
        estimator=EstimatorParams(kind="kalman"),
    )
    fleet = FleetController(params, None, "eco")
    assert fleet.senses_every_step
    for truck in ("lead", "back"):
        fleet.add(truck, None, 0.1)
    exact = _measurements(gap_m=30.0)
    for _ in range(30):
        fleet.sense(exact)
    seen = {truck: fleet._measured(truck, m, None) for truck, m in exact.items()}
    # Filtered: far nearer the exact gap than one noisy reading's 1 m, and not exactly it.
    assert seen["back"].gap_m != 30.0 and abs(seen["back"].gap_m - 30.0) < 0.5
    assert np.isnan(seen["lead"].gap_m)
    commands = fleet.step(3.0, exact, ROLES)
    assert set(commands) == {"lead", "back"}
    fleet.remove("back")
    assert "back" not in fleet.estimators
