"""Runs with forced solver failures (--solver-fault-rate): no collision, and counts that agree
with the trajectories."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from controllers import leader_sqp
from controllers.interface import SOLVED_BY, STATUS_FALLBACK
from controllers.leader_sqp import CompileFallbackWarning
from controllers.params import DmpcParams, SolverFaultParams
from controllers.platoon import PlatoonParams, build_platoon
from platoon_traci.cycle import DriveCycle
from platoon_traci.loop import run_loop
from platoon_traci.options import RunOptions, controllers_of
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world, run_scenario
from studies.cli import main

NONE = dict.fromkeys(SOLVED_BY, 0)


def faulty_run(out: Path, strategy: str, rate: float, world: str, duration_s: float, seed=42):
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=rate))
    outcome = run_scenario(
        ScenarioParams(strategy=strategy, duration_s=duration_s, seed=seed),
        params,
        out,
        world_kind=world,
        quiet=True,
    )
    frame = pd.read_csv(out / "trajectories.csv")
    frame["solver_status"] = frame["solver_status"].fillna("")
    return outcome.summary, frame


def longest_fallback_run(frame: pd.DataFrame) -> int:
    """Largest number of consecutive control instants on the fallback of any one truck."""
    instants = frame[(frame["index"] >= 0) & (frame["solver_status"] != "")]
    longest = 0
    for _, truck in instants.groupby("vehicle_id"):
        for failed, run in itertools.groupby(truck["solver_status"] == STATUS_FALLBACK):
            if failed:
                longest = max(longest, len(list(run)))
    return longest


def fallback_only_run(strategy: str, rate: float, params: PlatoonParams | None = None, seed=42):
    """The whole trip on the ideal road without the safety layer: whatever keeps the trucks
    apart is their controllers, here their fallback laws. Returns (collisions, smallest gap)."""
    scenario = ScenarioParams(strategy=strategy, seed=seed)
    params = params or PlatoonParams(solver_faults=SolverFaultParams(rate, seed))
    world = make_world("ideal", scenario, params)
    cycle = DriveCycle.from_csv(scenario.cycle_path)
    result = run_loop(
        world,
        build_platoon(strategy, scenario.n_trucks, params, road=world.road),
        cycle,
        scenario.steps_for(cycle.duration_s),
        params,
        unsafe_without_safety_layer=True,
    )
    return world.collisions, float(np.nanmin(result.recorder.column("gap_m")[:, 1:]))


def test_without_the_safety_layer_the_ideal_road_counts_collisions():
    """Precondition of the test below: the DMPC leader without the HDV preview runs into the
    HDV in US06's first hard braking (35 s), so a count of 0 there means something."""
    params = PlatoonParams(dmpc=DmpcParams(use_hdv_preview=False))
    collisions, smallest_gap = fallback_only_run("dmpc", 0.0, params)
    assert collisions > 0 and smallest_gap < 0.0


@pytest.mark.slow
@pytest.mark.parametrize("strategy", ["eco", "dmpc"])
@pytest.mark.parametrize("rate", [0.5, 1.0])
def test_the_fallback_alone_keeps_the_platoon_apart(strategy, rate):
    """Half or all of the solves fail over the whole US06 trip, and no safety layer steps in."""
    collisions, smallest_gap = fallback_only_run(strategy, rate)
    assert collisions == 0
    assert smallest_gap > 1.5, smallest_gap  # measured: 1.97 m (eco, 0.5), 3.48-3.84 m else


@pytest.mark.parametrize("strategy", ["eco", "dmpc"])
@pytest.mark.parametrize("rate", [0.5, 1.0])
def test_fallback_counts_agree_with_the_trajectories(tmp_path, strategy, rate):
    summary, frame = faulty_run(tmp_path, strategy, rate, "ideal", 120.0)
    assert summary["collisions"] == 0
    trucks = frame[frame["index"] >= 0]
    fallbacks = int((trucks["solver_status"] == STATUS_FALLBACK).sum())
    assert summary["solver_failures"] == summary["solver_faults_injected"] == fallbacks
    assert summary["solver_failures_consecutive_max"] == longest_fallback_run(frame)
    if rate == 1.0:
        assert summary["solver_failures_consecutive_max"] == 120  # every control instant
    else:
        assert 2 <= summary["solver_failures_consecutive_max"] < 120
        assert 0.4 < fallbacks / (4 * 120) < 0.6
    # Which solver answered, per truck: the fallbacks are its fallback rows, the rest its own
    # solver's first attempts (nothing here makes the leader's SQP retry).
    solves = summary["solver"]["solves"]
    instants = trucks[trucks["solver_status"] != ""]
    for truck, rows in instants.groupby("vehicle_id"):
        failed = int((rows["solver_status"] == STATUS_FALLBACK).sum())
        assert solves[truck] == {**NONE, "fallback": failed, "primary": len(rows) - failed}
    assert solves["total"]["fallback"] == fallbacks
    assert set(solves) == {*instants["vehicle_id"], "total"}
    assert summary["solver"]["compiled_functions"] is True


def test_a_run_without_a_c_compiler_says_so_in_its_summary(tmp_path, monkeypatch):
    monkeypatch.setattr(leader_sqp, "_INTERPRETED", set())
    monkeypatch.setenv("CC", "no-such-compiler-here")
    with pytest.warns(CompileFallbackWarning, match="no C compiler"):
        summary, frame = faulty_run(tmp_path, "eco", 0.0, "ideal", 10.0)
    assert summary["solver"]["compiled_functions"] is False
    assert summary["solver"]["solves"]["total"]["primary"] == 4 * 10  # slower, but solved


def test_an_idm_run_counts_its_laws(tmp_path):
    summary, _ = faulty_run(tmp_path, "idm", 0.5, "ideal", 10.0)
    assert summary["solver"]["solves"]["total"] == {**NONE, "law": 4 * 10}


def test_no_fault_rate_no_fallback(tmp_path):
    summary, _ = faulty_run(tmp_path, "eco", 0.0, "ideal", 60.0)
    assert summary["solver_failures"] == summary["solver_faults_injected"] == 0
    assert summary["solver_failures_consecutive_max"] == 0


def test_the_run_seed_moves_the_failures(tmp_path):
    _, first = faulty_run(tmp_path / "a", "dmpc", 0.3, "ideal", 30.0, seed=1)
    _, again = faulty_run(tmp_path / "b", "dmpc", 0.3, "ideal", 30.0, seed=1)
    _, other = faulty_run(tmp_path / "c", "dmpc", 0.3, "ideal", 30.0, seed=2)
    status = "solver_status"
    assert first[status].tolist() == again[status].tolist()
    assert first[status].tolist() != other[status].tolist()


@pytest.mark.sumo
def test_frequent_solver_failures_cause_no_collision_in_sumo(tmp_path):
    summary, frame = faulty_run(tmp_path, "eco", 0.5, "sumo", 60.0)
    assert summary["collisions"] == 0 and summary["teleports"] == 0
    assert summary["solver_faults_injected"] > 50
    assert frame[frame["index"] >= 0]["gap_m"].min() > 2.0


def test_the_option_reaches_the_controllers(tmp_path, capsys):
    options = RunOptions(solver_fault_rate=0.25)
    assert controllers_of(options).solver_faults.failure_rate == 0.25
    code = main(
        [
            "run",
            "--world",
            "ideal",
            "--duration",
            "20",
            "--quiet",
            "--solver-fault-rate",
            "1",
            "--out",
            str(tmp_path),
        ]
    )
    assert code == 0
    assert "solver failures 80" in capsys.readouterr().out


@pytest.mark.parametrize(
    "options",
    [
        ["--v2v-delay", "2", "--v2v-loss", "0.4"],
        ["--gap-noise-std", "0.5", "--speed-noise-std", "0.3"],
    ],
)
@pytest.mark.slow  # several seconds
def test_a_faulty_channel_or_noisy_sensors_cause_no_collision_and_are_counted(tmp_path, options):
    """US06 on the ideal road with a lossy, delayed channel or noisy sensors: the safety layer
    and the controllers keep every truck clear; the summary counts the channel's messages."""
    import json

    from studies.cli import main

    out = tmp_path / "run"
    assert main(["run", "--quiet", "--world", "ideal", "--out", str(out), *options]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions"] == 0
    v2v = summary["v2v"]
    assert v2v["messages_sent"] == 3 * 600  # three links, one message per control instant
    if "--v2v-loss" in options:
        assert 0.3 < v2v["messages_lost"] / v2v["messages_sent"] < 0.5
        assert v2v["max_plan_age_s"] >= 2.0 and v2v["stale_instants"] > 0
        noise = summary["config"]["controllers"]["v2v"]
        assert noise["delay_s"] == 2.0 and noise["seed"] == summary["config"]["scenario"]["seed"]
    else:
        assert v2v["messages_lost"] == 0 and v2v["max_plan_age_s"] == 0.0
        assert summary["config"]["controllers"]["noise"]["gap_std_m"] == 0.5
