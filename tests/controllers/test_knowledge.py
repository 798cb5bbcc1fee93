"""What a truck knows in the serial step: its predictor of what it follows, its estimator, and a
V2V link that degrades to a vehicle without V2V when plans stop arriving, and recovers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.estimator import EstimatorParams
from controllers.interface import Command, Observation, Plan
from controllers.params import UnconnectedFollowingParams
from controllers.platoon import PlatoonController, PlatoonParams, TruckControl, TruckMeasurement
from controllers.predictors import PredictorParams
from controllers.sensors import SensorNoiseParams
from controllers.v2v import V2VParams

N = 10


class Fake:
    """Holds its speed; remembers what it observed."""

    sample_time_s = 1.0

    def __init__(self, speed_mps: float = 20.0) -> None:
        self.speed_mps = speed_mps
        self.observations: list[Observation] = []
        self.forgotten = 0

    def step(self, observation: Observation) -> Command:
        self.observations.append(observation)
        plan = Plan(
            u_mps2=np.zeros(N),
            accel_mps2=np.zeros(N + 1),
            speed_mps=np.full(N + 1, self.speed_mps),
            gap_m=np.full(N + 1, observation.gap_m),
        )
        return Command(0.0, plan)

    def reset(self) -> None:
        self.observations.clear()

    def forget_plan(self) -> None:
        self.forgotten += 1

    def relax_string_bound(self, error_m: float) -> None:
        pass


def two_trucks(v2v: V2VParams, **kwargs) -> tuple[PlatoonController, Fake, Fake]:
    leader, connected, unconnected = Fake(), Fake(), Fake()
    platoon = PlatoonController(
        [TruckControl(leader, leader), TruckControl(connected, unconnected)],
        5.0,
        UnconnectedFollowingParams(time_gap_s=1.5, standstill_gap_m=5.0),
        v2v,
        **kwargs,
    )
    return platoon, connected, unconnected


def at(speed_mps: float = 20.0, gap_m: float = 5.0) -> list[TruckMeasurement]:
    return [
        TruckMeasurement(30.0, speed_mps, 0.0, speed_mps, ahead_id="hdv"),
        TruckMeasurement(gap_m, speed_mps, 0.0, speed_mps, ahead_id="truck0"),
    ]


PREVIEW = np.full(N + 1, 20.0)


def test_a_latency_above_the_threshold_degrades_the_link_at_once_and_for_good():
    """3 s old plans: the follower drives its unconnected controller, with an event."""
    platoon, connected, unconnected = two_trucks(V2VParams(delay_s=3.0))
    for t in range(20):
        platoon.step(at(), PREVIEW, float(t))
    assert platoon.degraded == [False, True]
    assert not connected.observations and len(unconnected.observations) == 20
    assert all(not o.connected and o.predecessor_plan is None for o in unconnected.observations)
    events = platoon.take_channel_events()
    assert [(t, k, kind) for t, k, kind, _ in events] == [(0.0, 1, "v2v_degraded")]
    assert events[0][3] == "no plan"
    assert platoon.take_channel_events() == []


def test_a_lossy_channel_degrades_and_recovers_with_hysteresis():
    """Messages lost at 3..5 s: the plan gets 3 s old at 5 s (> 1.5 s), the link degrades; plans
    arrive again from 6 s, and after recover_after_s = 4 s of them it recovers at 10 s."""
    params = V2VParams(degrade_after_s=1.5, recover_after_s=4.0)
    platoon, connected, unconnected = two_trucks(params)
    modes = []
    for t in range(14):
        if 3 <= t <= 5:
            platoon.channel.params = V2VParams(loss=0.999999, degrade_after_s=1.5)
            platoon.channel._rng = np.random.default_rng(0)
        else:
            platoon.channel.params = params
        platoon.step(at(), PREVIEW, float(t))
        modes.append(platoon.degraded[1])
    # 3 s: the 2 s plan (1 s old), 4 s: 2 s old: degraded at 4 s.
    assert modes == [False] * 4 + [True] * 6 + [False] * 4
    kinds = [(t, kind) for t, _, kind, _ in platoon.take_channel_events()]
    assert kinds == [(4.0, "v2v_degraded"), (10.0, "v2v_restored")]
    # While degraded the follower keeps the time gap of a vehicle without V2V.
    assert len(unconnected.observations) == 6 and len(connected.observations) == 8


def test_the_switch_of_spacing_policy_is_a_ramp_of_the_gap_offset():
    """Degrading at 20 m/s with 5 m: the new policy wants 5 + 1.5 x 20 = 35 m; the offset starts
    at 5 - 35 = -30 m (the spacing error the controller sees is 0) and ramps to 0 at
    gap_ramp_mps; on recovery with 35 m, it starts at 35 - 5 = +30 m."""
    params = V2VParams(delay_s=0.0, degrade_after_s=1.5, recover_after_s=2.0, gap_ramp_mps=2.0)
    platoon, connected, unconnected = two_trucks(params)
    platoon.step(at(), PREVIEW, 0.0)
    assert platoon.gap_offsets == [0.0, 0.0]
    platoon.channel.params = V2VParams(delay_s=3.0)  # plans stop arriving young enough
    platoon.channel._queues[0].clear()
    platoon.channel._newest[0] = None
    platoon.step(at(), PREVIEW, 1.0)
    assert platoon.degraded[1]
    assert platoon.gap_offsets[1] == pytest.approx(-30.0)
    assert unconnected.observations[-1].gap_offset_m == pytest.approx(-30.0)
    platoon.step(at(), PREVIEW, 2.0)
    platoon.step(at(), PREVIEW, 3.0)
    assert platoon.gap_offsets[1] == pytest.approx(-26.0)  # 2 m/s for 2 s
    platoon.channel.params = params
    for t in (4.0, 5.0, 6.0):
        platoon.step(at(gap_m=35.0), PREVIEW, t)
    assert not platoon.degraded[1]
    assert platoon.gap_offsets[1] == pytest.approx(30.0)
    assert connected.observations[-1].gap_offset_m == pytest.approx(30.0)


def test_a_perfect_channel_never_degrades():
    platoon, connected, unconnected = two_trucks(V2VParams())
    for t in range(10):
        platoon.step(at(), PREVIEW, float(t))
    assert platoon.degraded == [False, False] and platoon.take_channel_events() == []
    assert not unconnected.observations
    assert all(o.gap_offset_m == 0.0 for o in connected.observations)


def test_without_the_oracle_the_leader_forecasts_from_what_it_measures():
    """constant-speed: the leader sees its measured HDV speed held, not the cycle's preview."""
    platoon, _, _ = two_trucks(V2VParams(), predictor=PredictorParams(name="constant-speed"))
    leader = platoon.trucks[0].connected
    platoon.step(at(speed_mps=12.0), np.linspace(20.0, 25.0, N + 1), 0.0)
    np.testing.assert_array_equal(leader.observations[0].preview_speed_mps, 12.0)


def test_the_hdv_broadcast_reaches_the_v2v_predictor_through_the_channel():
    """The HDV broadcasts 2 m/s^2; with a 1 s latency the leader hears it from 1 s on."""
    predictor = PredictorParams(name="v2v", accel_decay_s=1e6)
    platoon, _, _ = two_trucks(V2VParams(delay_s=1.0), predictor=predictor)
    leader = platoon.trucks[0].connected
    for t in (0.0, 1.0):
        platoon.broadcast_hdv(t, 20.0, 2.0)
        platoon.step(at(), PREVIEW, t)
    # At 0 s no message yet and one speed sample: no acceleration.
    np.testing.assert_allclose(leader.observations[0].preview_speed_mps, 20.0)
    np.testing.assert_allclose(
        leader.observations[1].preview_speed_mps[:3], [20, 22, 24], atol=1e-4
    )
    assert platoon.hdv_channel.counts.sent == 2 and platoon.channel.counts.sent == 2


def test_with_the_estimator_the_controllers_see_filtered_measurements():
    """Noisy gaps at every step: the estimate the controller gets is closer to the truth than
    the raw measurements are, over 60 s of control instants."""
    noise = SensorNoiseParams(gap_std_m=1.0, speed_std_mps=0.5, seed=3)
    platoon, connected, _ = two_trucks(
        V2VParams(), noise=noise, estimator=EstimatorParams(kind="kalman"), step_s=0.1
    )
    assert platoon.senses_every_step and platoon.hears_hdv
    raw, _, _ = two_trucks(V2VParams(), noise=noise)
    for step in range(600):
        platoon.sense(at())
        if step % 10 == 0:
            platoon.broadcast_hdv(step / 10, 20.0, 0.0)
            platoon.step(at(), PREVIEW, step / 10)
            raw.step(at(), PREVIEW, step / 10)
    filtered = np.array([o.gap_m for o in connected.observations[10:]])
    noisy = np.array([o.gap_m for o in raw.trucks[1].connected.observations[10:]])
    filtered_rms = math.sqrt(np.mean((filtered - 5.0) ** 2))
    noisy_rms = math.sqrt(np.mean((noisy - 5.0) ** 2))
    assert noisy_rms == pytest.approx(1.0, rel=0.3)
    assert filtered_rms < 0.3 * noisy_rms


def test_platoon_params_carry_the_knowledge_sections():
    params = PlatoonParams()
    assert params.predictor.uses_oracle and not params.estimator.filtering
    with pytest.raises(ValueError, match="PredictorParams.name"):
        PredictorParams(name="crystal-ball")
    with pytest.raises(ValueError, match="EstimatorParams.kind"):
        EstimatorParams(kind="particle")
    with pytest.raises(ValueError, match="V2VParams.recover_after_s"):
        V2VParams(recover_after_s=-1.0)
