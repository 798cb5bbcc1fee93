"""The plant apart from the model in the step loop, on the SUMO-free ideal road: the simulated
truck, its engine limit and the fuel scored follow ``params.plant``, the controllers do not see
it, and the matched plant changes nothing."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from controllers.fuel import tractive_power_kw
from controllers.params import PlantParams, VehicleParams
from controllers.platoon import PlatoonParams
from platoon_sweep.spec import cases_from_tables
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario
from studies.cli import main

DT_S = 0.1
TIMING = "solve_time_ms"
"""The one column that is wall time, not simulation: it differs between any two runs."""


def _steady_cycle(path) -> str:
    """A launch to 20 m/s in 20 s, then 20 m/s."""
    speed = [min(20.0, 1.0 * t) for t in range(121)]
    path.write_text("time_s,speed_mps\n" + "".join(f"{t},{v}\n" for t, v in enumerate(speed)))
    return str(path)


def _run(tmp_path, name: str, params: PlatoonParams, **scenario: object) -> pd.DataFrame:
    out = tmp_path / name
    fields = {"strategy": "dmpc", "n_trucks": 2, "duration_s": 30.0, **scenario}
    run_scenario(ScenarioParams(**fields), params, out, world_kind="ideal", quiet=True)
    return pd.read_csv(out / "trajectories.csv")


def _motion(frame: pd.DataFrame) -> pd.DataFrame:
    return frame[["time_s", "vehicle_id", "pos_m", "speed_mps", "accel_mps2", "u_mps2", "gap_m"]]


def test_the_matched_plant_spelled_out_is_the_default_run(tmp_path):
    """The plant's fields set to the model's own values take the other code path and give the
    same records, bit for bit, but for the solvers' wall times."""
    default = _run(tmp_path, "default", PlatoonParams())
    spelled = PlantParams(mass_factor=1.0, drag_factor=1.0, tau_s=0.5, max_power_kw=math.inf)
    explicit = _run(tmp_path, "explicit", PlatoonParams(plant=spelled))
    pd.testing.assert_frame_equal(default.drop(columns=TIMING), explicit.drop(columns=TIMING))


def test_a_heavier_plant_drives_the_same_and_burns_what_eq_11_says(tmp_path):
    """With no engine limit eq. 4's truck drives the same whatever its mass, and the controllers
    do not know it is heavier: the records match but for the fuel. Over the steady 20 m/s
    stretch the leader (C_d = C_n) burns 9.33728 - 8.45655 = 0.88073 mL/s more, the difference
    eq. 10-11 give by hand (tests/controllers/test_plant_params.py)."""
    cycle = _steady_cycle(tmp_path / "steady.csv")
    matched = _run(tmp_path, "matched", PlatoonParams(), cycle_path=cycle, duration_s=100.0)
    heavy_params = PlatoonParams(plant=PlantParams(mass_factor=1.2))
    heavy = _run(tmp_path, "heavy", heavy_params, cycle_path=cycle, duration_s=100.0)
    pd.testing.assert_frame_equal(_motion(matched), _motion(heavy))
    steady = (matched["time_s"] >= 70.0) & (matched["vehicle_id"] == "truck0")
    assert np.abs(matched.loc[steady, "speed_mps"] - 20.0).max() < 1e-4
    assert np.abs(matched.loc[steady, "accel_mps2"]).max() < 1e-4
    extra = heavy.loc[steady, "fuel_rate_lps"] - matched.loc[steady, "fuel_rate_lps"]
    np.testing.assert_allclose(extra, 9.33728e-3 - 8.45655e-3, rtol=1e-4)
    burnt = heavy.loc[steady, "fuel_l"].iloc[-1] - matched.loc[steady, "fuel_l"].iloc[-1]
    assert burnt > 0.8 * 0.88e-3 * 70.0  # the launch burns more too


def test_the_drag_factor_is_the_drag_recorded_and_scored(tmp_path):
    frame = _run(tmp_path, "draggy", PlatoonParams(plant=PlantParams(drag_factor=0.9)))
    leader = frame[frame["vehicle_id"] == "truck0"]
    np.testing.assert_allclose(leader["drag_coeff"], 0.9 * 0.570, rtol=1e-12)


@pytest.mark.parametrize("plant_tau_s", [0.3, 0.8])
def test_the_trucks_lag_is_the_plants_not_the_models(tmp_path, plant_tau_s):
    """a(t + dt) = e^(-dt/tau) a(t) + (1 - e^(-dt/tau)) u(t) with the plant's tau; the model's
    0.5 s misses the records by a lot (the controllers still believe it)."""
    frame = _run(tmp_path, "lag", PlatoonParams(plant=PlantParams(tau_s=plant_tau_s)))
    residuals = {}
    for tau in (plant_tau_s, VehicleParams().tau_s):
        decay = math.exp(-DT_S / tau)
        worst = 0.0
        for _, truck in frame[frame["index"] >= 0].groupby("vehicle_id"):
            a, u = truck["accel_mps2"].to_numpy(), truck["u_mps2"].to_numpy()
            moving = truck["speed_mps"].to_numpy()[1:] > 0.0  # the plant holds a = 0 at rest
            expected = decay * a[:-1] + (1.0 - decay) * u[:-1]
            worst = max(worst, float(np.abs(a[1:] - expected)[moving].max()))
        residuals[tau] = worst
    assert residuals[plant_tau_s] < 1e-6
    assert residuals[VehicleParams().tau_s] > 1e-2


def test_the_engine_limit_is_the_plants(tmp_path):
    """A 150 kW plant behind controllers that believe in an unlimited engine: no step's mean
    acceleration takes more than 150 kW of eq. 11 (at the plant's drag); the matched run does."""
    power_kw = 150.0

    def worst_power(frame: pd.DataFrame) -> float:
        worst = -math.inf
        for _, truck in frame[frame["index"] >= 0].groupby("vehicle_id"):
            speed = truck["speed_mps"].to_numpy()
            mean_accel = np.diff(speed) / DT_S
            power = tractive_power_kw(
                speed[:-1], mean_accel, truck["drag_coeff"].to_numpy()[:-1], 0.0
            )
            worst = max(worst, float(np.max(power)))
        return worst

    weak = PlatoonParams(plant=PlantParams(max_power_kw=power_kw))
    assert worst_power(_run(tmp_path, "weak", weak, duration_s=60.0)) <= power_kw + 0.5
    assert worst_power(_run(tmp_path, "strong", PlatoonParams(), duration_s=60.0)) > 200.0


def test_param_plant_fields_work_from_the_command_line(tmp_path):
    args = ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)]
    assert main([*args, "--param", "plant.mass_factor=1.2", "--param", "plant.tau_s=0.8"]) == 0
    config = json.loads((tmp_path / "summary.json").read_text())["config"]["controllers"]
    assert config["plant"]["mass_factor"] == 1.2 and config["plant"]["tau_s"] == 0.8
    assert config["vehicle"]["tau_s"] == 0.5  # the controllers' model is untouched


def test_a_bad_plant_parameter_is_one_line_naming_it(tmp_path, capsys):
    args = ["run", "--world", "ideal", "--duration", "3", "--quiet", "--out", str(tmp_path)]
    assert main([*args, "--param", "plant.mass_factor=0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--param plant.mass_factor" in err[0] and "[0.1, 10]" in err[0]
    assert not (tmp_path / "summary.json").exists()


def test_plant_fields_are_sweep_keys():
    cases = cases_from_tables(
        {"base": {"world": "ideal", "duration": 10}, "grid": {"plant.mass_factor": [0.8, 1.0]}}
    )
    assert [c.options.get("param") for c in cases] == [{"plant.mass_factor": 0.8}, None]
