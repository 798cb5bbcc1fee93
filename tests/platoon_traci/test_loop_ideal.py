"""The step loop on the SUMO-free ideal road: bookkeeping checks that need no SUMO."""

import numpy as np
import pandas as pd
import pytest

from controllers.params import EcoNmpcParams, EcoPlusParams, VehicleParams
from controllers.platoon import PlatoonParams
from platoon_traci.records import COLUMNS
from platoon_traci.run import run_scenario
from platoon_traci.scenario import ScenarioParams


@pytest.fixture(scope="module", params=["eco", "eco-plus", "dmpc", "idm"])
def ideal_run(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(f"ideal_{request.param}")
    outcome = run_scenario(
        ScenarioParams(strategy=request.param, duration_s=60.0),
        PlatoonParams(),
        out,
        world_kind="ideal",
        quiet=True,
    )
    return outcome.summary, pd.read_csv(out / "trajectories.csv")


def test_columns_and_row_count(ideal_run):
    summary, frame = ideal_run
    assert tuple(frame.columns) == COLUMNS
    assert len(frame) == 600 * 5
    assert summary["duration_s"] == pytest.approx(60.0)


def test_fuel_is_the_integral_of_the_rate(ideal_run):
    summary, frame = ideal_run
    for vid, truck in frame[frame["index"] >= 0].groupby("vehicle_id"):
        integral = np.cumsum(truck["fuel_rate_lps"].to_numpy() * 0.1)
        np.testing.assert_allclose(truck["fuel_l"], integral, rtol=1e-6)
        assert summary["fuel_l"][vid] == pytest.approx(integral[-1], rel=1e-6)


def test_control_instants_every_second(ideal_run):
    _, frame = ideal_run
    leader = frame[frame["index"] == 0]
    solved_at = leader.loc[leader["solver_status"].notna(), "time_s"].to_numpy()
    np.testing.assert_allclose(solved_at, np.arange(60.0))
    # The input is held between control instants.
    u = leader["u_mps2"].to_numpy().reshape(60, 10)
    assert np.all(u == u[:, :1])


def test_recorded_acceleration_is_the_state_at_the_start_of_the_step(ideal_run):
    """a(t + dt) = e^(-dt/tau) a(t) + (1 - e^(-dt/tau)) u(t): the lag of eq. 4, held input."""
    _, frame = ideal_run
    decay = np.exp(-0.1 / VehicleParams().tau_s)
    for _, truck in frame[frame["index"] >= 0].groupby("vehicle_id"):
        a, u = truck["accel_mps2"].to_numpy(), truck["u_mps2"].to_numpy()
        stopped = truck["speed_mps"].to_numpy()[1:] == 0.0  # the plant holds a = 0 at rest
        expected = decay * a[:-1] + (1.0 - decay) * u[:-1]
        np.testing.assert_allclose(a[1:][~stopped], expected[~stopped], atol=1e-6)


def _ideal_frame(strategy: str, params: PlatoonParams, out, duration_s: float) -> pd.DataFrame:
    run_scenario(
        ScenarioParams(strategy=strategy, duration_s=duration_s), params, out, "ideal", quiet=True
    )
    return pd.read_csv(out / "trajectories.csv")


def test_eco_plus_with_its_additions_off_commands_what_eco_does(tmp_path):
    """The same commands to 1e-6 for every truck over the first 120 s of US06."""
    off = EcoPlusParams(
        tail_stages=0, follower_fuel=False, indefinite_qp=False, solver=EcoNmpcParams().solver
    )
    eco = _ideal_frame("eco", PlatoonParams(), tmp_path / "eco", 120.0)
    plus = _ideal_frame("eco-plus", PlatoonParams(eco_plus=off), tmp_path / "plus", 120.0)
    trucks = eco["index"] >= 0
    assert np.abs(eco.loc[trucks, "u_mps2"]).max() > 1.0  # the platoon did move
    np.testing.assert_allclose(plus.loc[trucks, "u_mps2"], eco.loc[trucks, "u_mps2"], atol=1e-6)


def test_spacing_errors_do_not_grow_along_the_platoon(ideal_run):
    summary, _ = ideal_run
    linf = list(summary["linf_spacing_error_m"].values())
    assert summary["collisions"] == 0
    assert np.all(np.diff(linf) <= 1e-9), linf
