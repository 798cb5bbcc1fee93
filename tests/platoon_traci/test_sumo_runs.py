"""Short seeded SUMO runs of every strategy (the first 120 s of US06, default highway)."""

import numpy as np
import pandas as pd
import pytest

from controllers.params import VehicleParams
from controllers.platoon import PlatoonParams
from platoon_traci.cycle import DriveCycle
from platoon_traci.records import COLUMNS
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from sumo_scenarios import paths

pytestmark = pytest.mark.sumo
STRATEGIES = ("eco", "eco-plus", "dmpc", "idm", "sumo")
TRUCK_LENGTH_M = VehicleParams().length_m


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_columns_and_units_present(sumo_runs, strategy):
    _, frame = sumo_runs[strategy]
    assert tuple(frame.columns) == COLUMNS
    assert set(frame["role"]) == {"hdv", "leader", "follower"}
    assert sorted(frame["index"].unique()) == [-1, 0, 1, 2, 3]


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_hdv_follows_the_cycle(sumo_runs, strategy):
    summary, frame = sumo_runs[strategy]
    hdv = frame[frame["role"] == "hdv"]
    cycle = DriveCycle.from_csv(paths.us06_cycle())
    np.testing.assert_allclose(hdv["speed_mps"], cycle.speed_at(hdv["time_s"]), atol=1e-6)
    assert summary["hdv_tracking_rms_mps"] < 1e-6


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_no_collisions_or_teleports(sumo_runs, strategy):
    summary, _ = sumo_runs[strategy]
    assert summary["collisions"] == 0
    assert summary["teleports"] == 0
    assert summary["gap_cross_check_mismatches"] == 0


IDLE_LPS = 1.56e-3
"""psi_0 of Table I [L/s], typed in: eq. 10 at P <= 0, and P = 0 at standstill (eq. 11)."""


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_fuel_is_idle_fuel_by_hand_at_rest_and_at_least_idle_fuel_moving(sumo_runs, strategy):
    """At rest from t = 0 a truck has burnt (t + 0.1) s of psi_0 by the end of the row at t;
    every 0.1 s step adds at least psi_0 x 0.1 s (eq. 10 is smallest at P <= 0)."""
    summary, frame = sumo_runs[strategy]
    for vid, truck in frame[frame["index"] >= 0].groupby("vehicle_id"):
        t, v, fuel = (truck[c].to_numpy() for c in ("time_s", "speed_mps", "fuel_l"))
        at_rest = np.cumprod(v == 0.0).astype(bool)  # from the start until it first moves
        assert at_rest[0], vid
        np.testing.assert_allclose(fuel[at_rest], (t[at_rest] + 0.1) * IDLE_LPS, rtol=1e-8)
        burnt = np.diff(fuel)  # the CSV keeps 9 significant digits: 1e-8 L at 10 L
        assert burnt.min() >= 0.1 * IDLE_LPS - 1e-8, vid
        np.testing.assert_allclose(burnt[v[1:] == 0.0], 0.1 * IDLE_LPS, atol=1e-8)
        assert summary["fuel_l"][vid] == pytest.approx(fuel[-1], rel=1e-8)
    total = sum(v for k, v in summary["fuel_l"].items() if k != "total")
    assert summary["fuel_l"]["total"] == pytest.approx(total, rel=1e-12)


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_gaps_consistent_with_positions_and_lengths(sumo_runs, strategy):
    _, frame = sumo_runs[strategy]
    pos = frame.pivot(index="time_s", columns="index", values="pos_m")
    gap = frame.pivot(index="time_s", columns="index", values="gap_m")
    lengths = {
        -1: ScenarioParams().hdv_length_m,
        0: TRUCK_LENGTH_M,
        1: TRUCK_LENGTH_M,
        2: TRUCK_LENGTH_M,
    }
    for i in range(0, 4):
        expected = pos[i - 1] - lengths[i - 1] - pos[i]
        # The CSV keeps 9 significant digits: 1e-5 m at 16 km.
        np.testing.assert_allclose(gap[i], expected, atol=1e-4)
    assert (gap[[0, 1, 2, 3]] > 0).all().all()


def test_controlled_trucks_stay_in_the_platoon_lane(sumo_runs):
    for strategy in STRATEGIES:
        _, frame = sumo_runs[strategy]
        assert (frame["lane_index"] == 0).all()


@pytest.mark.parametrize("strategy", ["eco", "eco-plus"])
def test_eco_keeps_the_leader_gap_within_its_bounds(sumo_runs, strategy):
    summary, frame = sumo_runs[strategy]
    leader = frame[frame["index"] == 0]
    at_control_instants = leader.loc[leader["solver_status"].notna(), "gap_m"]
    assert at_control_instants.min() > 5.0 - 0.05
    assert at_control_instants.max() < 45.0 + 0.05
    # Eq. 14 bounds the gap at the samples only; the actuator lag lets it dip in between.
    assert leader["gap_m"].min() > 4.0
    assert summary["solver_failures"] == 0


def test_multi_edge_network_with_its_own_demand(tmp_path):
    """merge_3km: six edges, internal junction lanes, an on-ramp with its own traffic."""
    scenario_dir = paths.scenario_dir("merge_3km")
    scenario = ScenarioParams(
        strategy="eco",
        duration_s=150.0,
        network_path=str(scenario_dir / "merge.net.xml"),
        route_edges=("m0", "m1", "m2", "m3", "m4", "m5"),
        traffic_paths=(str(scenario_dir / "demand.rou.xml"),),
    )
    outcome = run_scenario(scenario, PlatoonParams(), tmp_path, world_kind="sumo", quiet=True)
    frame = pd.read_csv(tmp_path / "trajectories.csv")
    summary = outcome.summary
    assert summary["collisions"] == 0 and summary["teleports"] == 0
    assert summary["gap_cross_check_mismatches"] == 0
    leader_edges = frame.loc[frame["index"] == 0, "edge_id"].unique()
    assert len([e for e in leader_edges if not e.startswith(":")]) >= 3
    # The odometer position grows smoothly across junctions.
    leader = frame[frame["index"] == 0]
    step_distance = np.diff(leader["pos_m"].to_numpy())
    assert step_distance.min() >= -1e-9
    assert step_distance.max() <= 0.1 * 40.0


def test_short_route_truncates_cleanly(tmp_path):
    """US06 needs 12.9 km; two edges of the highway give 8 km."""
    scenario = ScenarioParams(strategy="idm", route_edges=("e0", "e1"))
    outcome = run_scenario(scenario, PlatoonParams(), tmp_path, world_kind="sumo", quiet=True)
    summary = outcome.summary
    assert summary["truncated"] is True
    assert 100.0 < summary["duration_s"] < 600.0
    frame = pd.read_csv(tmp_path / "trajectories.csv")
    assert frame["time_s"].max() == pytest.approx(summary["duration_s"] - 0.1)
    hdv_end = frame.loc[frame["role"] == "hdv", "pos_m"].max()
    assert hdv_end < 8000.1
