"""``Simulation``: one step at a time, it is the run ``run`` makes; a user's inputs replace the
controllers' for their step and meet the same plant and safety layer; bad inputs are refused
before anything moves."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from platoon_traci import RunOptions, Simulation, resolve, run

IDEAL = RunOptions(world="ideal", duration=20.0, strategy="idm")
WALL_CLOCK = ["solve_time_ms"]


def test_stepping_without_inputs_is_the_run():
    whole = run(IDEAL)
    with Simulation(IDEAL) as simulation:
        steps = 0
        while simulation.step():
            steps += 1
        stepped = simulation.result()
    assert steps + 1 == whole.summary["steps"] == 200
    pd.testing.assert_frame_equal(
        stepped.trajectories.drop(columns=WALL_CLOCK),
        whole.trajectories.drop(columns=WALL_CLOCK),
        check_exact=True,
    )
    assert stepped.fuel_l == whole.fuel_l


def test_observe_reports_every_truck_at_the_current_step():
    with Simulation(resolve(IDEAL)) as simulation:
        first = simulation.observe()
        simulation.step()
        second = simulation.observe()
    assert simulation.truck_ids == ("truck0", "truck1", "truck2", "truck3")
    assert len(first.measurements) == 4 and len(first.vehicles) == 5
    assert first.step == 0 and second.step == 1
    assert second.time_s == pytest.approx(first.time_s + 0.1)
    # At rest at the start, 5 m behind each other (the paper's d_s).
    assert [m.gap_m for m in first.measurements[1:]] == pytest.approx([5.0, 5.0, 5.0])


def test_an_input_replaces_the_controllers_for_its_step_and_meets_the_safety_layer():
    """The leader asked to accelerate at 3 m/s^2 behind the HDV standing 5 m ahead: the plant
    takes the input, and the safety layer keeps the truck from hitting the HDV."""
    with Simulation(IDEAL) as simulation:
        for _ in range(60):
            simulation.step({"truck0": 3.0, 1: -0.5})
        while simulation.step():
            pass
        result = simulation.result()
    frame = result.trajectories
    leader = frame[frame["vehicle_id"] == "truck0"]
    follower = frame[frame["vehicle_id"] == "truck1"]
    assert (leader["u_mps2"].iloc[:60] == 3.0).all()
    assert (follower["u_mps2"].iloc[:60] == -0.5).all()
    assert leader["u_mps2"].iloc[100] != 3.0  # its own controller again
    assert result.summary["collisions"] == 0
    assert result.summary["safety_override_steps"] > 0
    assert (frame.loc[frame["index"] >= 0, "gap_m"] > 0).all()


@pytest.mark.parametrize(
    ("inputs", "message"),
    [
        ({"truck9": 1.0}, "no truck 'truck9'"),
        ({7: 1.0}, "no truck 7"),
        ({"truck1": math.nan}, "truck1: the input must be finite"),
    ],
)
def test_a_bad_input_is_refused_and_the_run_goes_on(inputs, message):
    with Simulation(IDEAL) as simulation:
        with pytest.raises(ValueError, match=message):
            simulation.step(inputs)
        assert simulation.observe().step == 0  # nothing moved
        assert simulation.step() is True


def test_the_result_needs_the_trip_to_end():
    with Simulation(IDEAL) as simulation:
        with pytest.raises(RuntimeError, match="the trip has not ended"):
            simulation.result()
        while simulation.step():
            pass
        assert simulation.done and simulation.step() is False
        assert simulation.result().summary["steps"] == 200
        with pytest.raises(RuntimeError, match="the run has ended"):
            simulation.observe()


@pytest.mark.sumo
def test_trucks_sumo_drives_take_no_inputs():
    with Simulation(RunOptions(strategy="acc", duration=2.0)) as simulation:
        with pytest.raises(ValueError, match="the trucks of a strategy SUMO drives"):
            simulation.step({"truck0": 1.0})
        assert simulation.step() is True
