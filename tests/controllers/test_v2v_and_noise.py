"""The V2V channel (delay, loss, shifted plans) and the sensor noise: known message sequences and
statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.interface import Plan
from controllers.platoon import TruckMeasurement
from controllers.sensors import SensorNoise, SensorNoiseParams
from controllers.v2v import V2VChannel, V2VParams, shift_plan

TS = 1.0


def plan_at(t: float, n: int = 4) -> Plan:
    """A plan whose samples encode when it was made: speed = 10 t + sample index."""
    k = np.arange(n + 1.0)
    return Plan(
        u_mps2=np.arange(n, dtype=float) + t,
        accel_mps2=k + t,
        speed_mps=10 * t + k,
        gap_m=k + 100 * t,
        spacing_error_m=k - t,
    )


def test_shifting_a_plan_drops_its_past_samples_and_holds_the_last():
    shifted = shift_plan(plan_at(0.0), 2)
    np.testing.assert_array_equal(shifted.speed_mps, [2, 3, 4, 4, 4])
    np.testing.assert_array_equal(shifted.u_mps2, [2, 3, 3, 3])
    np.testing.assert_array_equal(shifted.spacing_error_m, [2, 3, 4, 4, 4])
    plan = plan_at(0.0)
    assert shift_plan(plan, 0) is plan


def test_a_perfect_channel_delivers_the_plan_of_the_same_instant():
    channel = V2VChannel(V2VParams(), TS, n_links=1)
    for t in range(5):
        sent = plan_at(t)
        channel.send(0, float(t), sent)
        assert channel.receive(0, float(t)) is sent
    assert (channel.counts.sent, channel.counts.lost, channel.counts.stale) == (5, 0, 0)
    assert channel.counts.max_age_used_s == 0.0


def test_a_delayed_plan_arrives_late_and_is_shifted_to_now():
    channel = V2VChannel(V2VParams(delay_s=2.0), TS, n_links=1)
    received = []
    for t in range(6):
        channel.send(0, float(t), plan_at(t))
        plan = channel.receive(0, float(t))
        received.append(None if plan is None else plan.speed_mps[0])
    # Nothing before t = 2; then the plan made at t - 2, from its sample 2: 10 (t - 2) + 2.
    assert received[:2] == [None, None]
    assert received[2:] == [2.0, 12.0, 22.0, 32.0]
    assert channel.counts.stale == 2 and channel.counts.max_age_used_s == pytest.approx(2.0)


def test_after_losses_the_newest_plan_is_used_until_it_is_too_old():
    # Messages of t = 1..5 are lost (a seeded loss stream is replaced by a scripted one).
    channel = V2VChannel(V2VParams(loss=0.5, max_silence_s=3.0), TS, n_links=1)
    lost = {1, 2, 3, 4, 5}
    channel._rng = _Script([0.0 if t in lost else 1.0 for t in range(8)])
    used = []
    for t in range(8):
        channel.send(0, float(t), plan_at(t))
        used.append(channel.receive(0, float(t)))
    # t = 0 fresh; t = 1..3 the plan of t = 0 (3 s is the limit); t = 4, 5 nothing; t = 6, 7 new.
    assert [u is None for u in used] == [False, False, False, False, True, True, False, False]
    # At t = 3 the plan of t = 0, three samples on: speed 10 * 0 + 3.
    assert used[3].speed_mps[0] == 3.0 and used[6].speed_mps[0] == 60.0
    assert channel.counts.lost == 5 and channel.counts.stale == 2
    assert channel.counts.max_age_used_s == pytest.approx(3.0)


class _Script:
    """Stands in for the channel's random stream: returns the given draws in order."""

    def __init__(self, draws):
        self.draws = list(draws)

    def random(self):
        return self.draws.pop(0)


def test_losses_are_seeded_and_at_the_asked_rate():
    def lost(seed: int) -> list[int]:
        channel = V2VChannel(V2VParams(loss=0.3, seed=seed), TS, n_links=1)
        out = []
        for t in range(4000):
            before = channel.counts.lost
            channel.send(0, float(t), plan_at(0.0))
            out.append(channel.counts.lost - before)
        return out

    first = lost(1)
    assert first == lost(1) and first != lost(2)
    rate = np.mean(first)
    assert rate == pytest.approx(0.3, abs=4 * math.sqrt(0.3 * 0.7 / 4000))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"loss": 1.0}, "v2v-loss"),
        ({"delay_s": -1.0}, "v2v-delay"),
        ({"max_silence_s": -1}, "max_silence_s"),
    ],
)
def test_bad_channels_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        V2VParams(**kwargs)


def test_a_delay_between_control_instants_is_refused():
    with pytest.raises(ValueError, match="whole multiple"):
        V2VChannel(V2VParams(delay_s=0.5), TS, n_links=1)


# --- sensor noise ----------------------------------------------------------------------------


def test_noise_has_the_asked_spread_zero_mean_and_keeps_speeds_non_negative():
    noise = SensorNoise(SensorNoiseParams(gap_std_m=0.5, speed_std_mps=0.2, seed=3))
    truth = TruckMeasurement(gap_m=10.0, speed_mps=20.0, accel_mps2=0.3, predecessor_speed_mps=21)
    samples = [noise.measure(truth) for _ in range(20000)]
    gaps = np.array([m.gap_m for m in samples]) - 10.0
    speeds = np.array([m.speed_mps for m in samples]) - 20.0
    n = len(samples)
    assert abs(gaps.mean()) < 4 * 0.5 / math.sqrt(n)
    assert gaps.std() == pytest.approx(0.5, rel=0.03)
    assert speeds.std() == pytest.approx(0.2, rel=0.03)
    assert np.corrcoef(gaps, speeds)[0, 1] == pytest.approx(0.0, abs=0.03)
    assert all(m.accel_mps2 == 0.3 for m in samples)  # the plant's state is not noised
    stopped = TruckMeasurement(0.5, 0.0, 0.0, 0.0)
    assert min(noise.measure(stopped).speed_mps for _ in range(200)) >= 0.0


def test_silent_noise_changes_nothing_and_noise_is_seeded():
    truth = TruckMeasurement(10.0, 20.0, 0.0, 21.0)
    assert SensorNoise(SensorNoiseParams()).measure(truth) is truth
    a = SensorNoise(SensorNoiseParams(gap_std_m=1.0, seed=5))
    b = SensorNoise(SensorNoiseParams(gap_std_m=1.0, seed=5))
    assert [a.measure(truth) for _ in range(5)] == [b.measure(truth) for _ in range(5)]
