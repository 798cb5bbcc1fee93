"""The safety measures of a run: counted on made-up records with known answers, from SUMO's SSM
output, and in a scripted emergency on the ideal road."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from controllers.params import SAFETY_MODELS
from controllers.platoon import PlatoonParams
from platoon_traci.overrides import apply_assignments
from platoon_traci.safety_measures import episodes, safety_measures, ssm_measures
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from platoon_traci.ssm import SsmConflict, SsmExtremum, SsmParams, SsmReport

DT = 0.1


def test_episodes_are_the_runs_of_true():
    flags = np.array([0, 1, 1, 0, 0, 1, 0, 1, 1, 1], dtype=bool)
    assert episodes(flags) == [(1, 3), (5, 6), (7, 10)]
    assert episodes(np.zeros(4, dtype=bool)) == []


def _records(n: int = 200):
    """HDV and one truck: 20 m/s, 30 m behind the HDV, following it over V2V."""
    time_s = DT * np.arange(n)
    speed = np.full((n, 2), 20.0)
    gap = np.full((n, 2), np.nan)
    gap[:, 1] = 30.0
    safe = np.full((n, 2), np.nan)
    safe[:, 1] = 10.0
    mode = np.full((n, 2), "", dtype=object)
    mode[:, 1] = "platoon"
    ahead = np.full((n, 2), "", dtype=object)
    ahead[:, 1] = "hdv"
    return time_s, speed, gap, safe, mode, ahead


def test_the_counters_count_the_scripted_episodes():
    time_s, speed, gap, safe, mode, ahead = _records()
    gap[20:25, 1] = 5.0  # 0.25 s time gap at 20 m/s for 0.5 s: a short time gap
    speed[60:63, 1] = 4.0  # moving 1.5 m behind (slower than time gaps count): a close gap
    gap[60:63, 1] = 1.5
    gap[100:110, 1] = 1.0  # again, but within 10 s of a cut-in: the cut-in's
    mode[100:110, 1] = "foreign"
    ahead[100:110, 1] = "car"
    speed[150:160, 1] = 0.0  # standing 2.5 m behind
    gap[150:160, 1] = 2.5
    safe[40:45, 1] = 31.0  # 1 m short of the safe gap for 0.5 s
    events = [
        (9.5, "truck0", "cut_in", "car at 1.0 m"),
        (12.0, "truck0", "safety_override", "car ahead at 1.0 m"),
    ]
    summary, found = safety_measures(
        time_s, ["hdv", "truck0"], speed, gap, safe, mode, ahead, events, DT
    )
    assert summary["min_time_gap_platoon_s"]["truck0"] == pytest.approx(5.0 / 20.0)
    assert summary["min_time_gap_s"]["truck0"] == pytest.approx(1.0 / 20.0)  # the cut-in's
    assert summary["min_standstill_gap_m"]["truck0"] == pytest.approx(2.5)
    assert summary["moving_close_s"]["truck0"] == pytest.approx(0.3)
    assert summary["below_safe_gap_s"]["truck0"] == pytest.approx(0.5 + 0.5 + 0.3 + 1.0 + 1.0)
    assert summary["min_safe_gap_margin_m"]["truck0"] == pytest.approx(1.0 - 10.0)
    assert summary["safety_overrides"]["truck0"] == 1
    assert summary["safety_overrides_outside_cut_ins"]["truck0"] == 0  # 2.5 s after it
    # Its stand at 15-16 s is within 10 s of the cut-in at 9.5 s.
    assert summary["min_standstill_gap_outside_cut_ins_m"]["truck0"] is None
    assert summary["safety_overrides_per_10min"]["truck0"] == pytest.approx(600.0 / 20.0)
    kinds = [(round(t, 1), kind) for t, _, kind, _ in found]
    assert kinds == [(2.0, "short_time_gap"), (6.0, "close_gap")]
    assert "0.25 s" in found[0][3] and "0.5 s" in found[0][3]


def test_a_truck_that_never_was_in_a_situation_gets_none():
    time_s, speed, gap, safe, mode, ahead = _records()
    summary, found = safety_measures(
        time_s, ["hdv", "truck0"], speed, gap, safe, mode, ahead, [], DT
    )
    assert summary["min_standstill_gap_m"]["truck0"] is None
    assert found == []


def _conflict(ego, foe, ttc, when, type_code):
    return SsmConflict(
        begin_s=when - 2.0,
        end_s=when + 5.0,
        ego=ego,
        foe=foe,
        min_ttc=SsmExtremum(ttc, when, foe, type_code, 20.0),
        max_drac=SsmExtremum(2.0, when, foe, type_code, 20.0),
        pet=None,
    )


def test_ttc_toward_what_is_ahead_and_outside_cut_ins():
    report = SsmReport(
        "ssm.xml",
        SsmParams(),
        (
            _conflict("truck0", "car", 1.2, 10.0, 2),  # truck0 follows the car: an event
            _conflict("truck0", "truck1", 0.9, 30.0, 3),  # truck1 behind it: its follower's
            _conflict("truck1", "car2", 2.5, 50.0, 2),  # within a cut-in window
            _conflict("truck1", "car3", 1.4, 80.0, 2),  # an event outside it
        ),
    )
    events = [(45.0, "truck1", "cut_in", "car2 at 3 m")]
    section, found = ssm_measures(report, ["truck0", "truck1"], events, time_offset_s=0.1)
    assert section["min_ttc_s"] == {"truck0": 1.2, "truck1": 1.4}
    assert section["min_ttc_outside_cut_ins_s"] == {"truck0": 1.2, "truck1": 1.4}
    assert section["min_ttc_of_follower_s"] == {"truck0": 0.9, "truck1": None}
    assert section["conflicts"] == {"truck0": 2, "truck1": 2}
    assert [(t, v, kind) for t, v, kind, _ in found] == [
        (pytest.approx(10.1), "truck0", "ttc"),
        (pytest.approx(80.1), "truck1", "ttc"),
    ]
    inside = SsmReport("ssm.xml", SsmParams(), (_conflict("truck1", "car2", 1.0, 50.0, 2),))
    section, _ = ssm_measures(inside, ["truck1"], events, time_offset_s=0.0)
    assert section["min_ttc_s"]["truck1"] == 1.0
    assert section["min_ttc_outside_cut_ins_s"]["truck1"] is None


def _emergency_cycle(path) -> str:
    """20 m/s after a launch, then a stop from 20 m/s in one second (20 m/s^2: no car brakes
    so hard, a scripted emergency)."""
    speed = [min(20.0, 2.0 * t) for t in range(40)] + [0.0] * 20
    text = "time_s,speed_mps\n" + "".join(f"{t},{v}\n" for t, v in enumerate(speed))
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize("model", ["road", "paper"])
def test_a_scripted_emergency_is_counted(tmp_path, model):
    """The HDV stops from 20 m/s within a second: the leader's safety layer brakes it (counted
    as an override) and the records fall short of the safe gap; no collision with the road
    model's gaps."""
    # The leader does not see it coming: it assumes the HDV holds its speed.
    params = apply_assignments(
        PlatoonParams(), [*SAFETY_MODELS[model].items(), ("dmpc.use_hdv_preview", False)]
    )
    if model == "road":
        params = apply_assignments(params, [("spacing.policy", "time-gap")])
    scenario = ScenarioParams(
        strategy="dmpc", cycle_path=_emergency_cycle(tmp_path / "stop.csv"), duration_s=60.0
    )
    outcome = run_scenario(scenario, params, tmp_path / model, "ideal", quiet=True)
    summary = outcome.summary
    events = pd.read_csv(tmp_path / model / "events.csv")
    leader = events[events["vehicle_id"] == "truck0"]
    assert (leader["kind"] == "safety_override").sum() >= 1
    assert summary["safety"]["safety_overrides"]["truck0"] >= 1
    assert summary["safety"]["below_safe_gap_s"]["truck0"] > 0.0
    assert summary["safety"]["min_safe_gap_margin_m"]["truck0"] < 0.0
    if model == "road":
        assert summary["collisions"] == 0
        assert summary["safety"]["min_standstill_gap_m"]["truck0"] >= 2.0 - 1e-6
    assert summary["ssm"] is None  # the ideal road has no SSM device
    assert math.isfinite(summary["fuel_l"]["total"])


def _broadcast_mismatch_mps(tmp_path, model: str) -> tuple[float, int]:
    """Run the scripted emergency recording every plan truck0 sends; return the largest
    difference between the speed its newest plan says for each step and the speed it drove,
    and the number of off-schedule plans."""
    from controllers import v2v

    sent: list[tuple[float, object]] = []
    original = v2v.V2VChannel.send

    def recording(self, link, time_s, plan):
        if link == 0:
            sent.append((time_s, plan))
        return original(self, link, time_s, plan)

    params = apply_assignments(
        PlatoonParams(), [*SAFETY_MODELS[model].items(), ("dmpc.use_hdv_preview", False)]
    )
    scenario = ScenarioParams(
        strategy="dmpc", cycle_path=_emergency_cycle(tmp_path / "stop.csv"), duration_s=50.0
    )
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(v2v.V2VChannel, "send", recording)
        outcome = run_scenario(scenario, params, tmp_path / model, "ideal", quiet=True)
    frame = pd.read_csv(tmp_path / model / "trajectories.csv")
    leader = frame[frame["vehicle_id"] == "truck0"]
    times, starts = leader["time_s"].to_numpy(), np.array([t for t, _ in sent])
    worst = 0.0
    for t, speed in zip(times, leader["speed_mps"].to_numpy(), strict=True):
        if speed < 1.0:
            continue  # a plan's one-second samples cannot tell a stand from a creep
        newest = np.flatnonzero(starts <= t + 1e-9)[-1]
        t0, plan = sent[newest]
        samples = np.arange(plan.speed_mps.size)
        said = np.interp((t - t0) / 1.0, samples, plan.speed_mps)
        worst = max(worst, abs(said - speed))
    return worst, outcome.summary["replans"]


def test_an_overridden_leader_broadcasts_what_it_does(tmp_path):
    """After the safety layer brakes the leader, its plans (sent again from what it actually
    does, with the trucks behind) say its speed to within 0.5 m/s at every step it moves (the
    rest: the linear interpolation between a plan's one-second samples); without re-planning
    the plan it sent before says it cruises on while it brakes to a stop."""
    replanned, replans = _broadcast_mismatch_mps(tmp_path, "road")
    kept, none = _broadcast_mismatch_mps(tmp_path, "paper")
    assert replans > 0 and none == 0
    assert replanned < 0.5
    assert kept > 5.0, kept
