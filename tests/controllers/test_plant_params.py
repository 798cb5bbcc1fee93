"""The plant apart from the model (``PlantParams``): the matched default, what each field changes
(checked against eq. 4 and eq. 11 written out by hand), and the invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.fuel import drag_coefficient, fuel_rate
from controllers.params import FuelParams, PlantParams, VehicleParams
from controllers.plant import TruckPlant
from controllers.platoon import PlatoonParams, plant_fuel, plant_vehicle


def _with_plant(**fields: object) -> PlatoonParams:
    return PlatoonParams(plant=PlantParams(**fields))  # type: ignore[arg-type]


def test_the_default_plant_is_the_model_itself():
    params = PlatoonParams()
    assert params.plant == PlantParams()
    assert plant_vehicle(params) is params.vehicle
    assert plant_fuel(params) is params.fuel


def test_the_plant_changes_what_it_sets_and_the_model_stays():
    params = _with_plant(mass_factor=1.2, drag_factor=0.9, tau_s=0.8, max_power_kw=300.0)
    fuel, vehicle = plant_fuel(params), plant_vehicle(params)
    assert fuel.mass_kg == pytest.approx(1.2 * 29400.0)
    assert fuel.nominal_drag_coeff == pytest.approx(0.9 * 0.570)
    assert (vehicle.tau_s, vehicle.max_power_kw) == (0.8, 300.0)
    # Everything else is the model's, and the controllers' model is untouched.
    assert fuel.psi1_lpkj == params.fuel.psi1_lpkj and vehicle.length_m == params.vehicle.length_m
    assert params.fuel == FuelParams() and params.vehicle == VehicleParams()


def test_the_plants_lag_and_power_default_to_the_models():
    params = PlatoonParams(vehicle=VehicleParams(tau_s=0.3, max_power_kw=343.0))
    assert plant_vehicle(params) is params.vehicle
    only_lag = plant_vehicle(PlatoonParams(vehicle=params.vehicle, plant=PlantParams(tau_s=0.8)))
    assert (only_lag.tau_s, only_lag.max_power_kw) == (0.8, 343.0)


# Eq. 11 written out for the leader (C_d = C_n) at 20 m/s (72 km/h), a = 0, on the flat:
#   aero    = 1.2256 / 25.92 x 0.570 x 0.977 x 10.7 x 72^2            = 1460.602 N
#   rolling = 9.8066 x m x 1.25 / 1000 x (0.0328 x 72 + 4.575)         = 2499.899 N (m = 29400 kg)
#   P       = (aero + rolling) x 72 / (3600 x 0.94)                    = 84.266 kW
# With 20 % more mass the rolling term is 2999.879 N and P = 94.904 kW; eq. 10 then gives
#   psi0 + psi1 P + psi2 P^2 = 8.45655 mL/s (matched), 9.33728 mL/s (heavy): +0.88073 mL/s.
RATE_MATCHED_LPS = 8.45655e-3
RATE_HEAVY_LPS = 9.33728e-3


def _eq11_rate_lps(speed_kmh: float, mass_kg: float, drag_coeff: float) -> float:
    aero = 1.2256 / 25.92 * drag_coeff * 0.977 * 10.7 * speed_kmh**2
    rolling = 9.8066 * mass_kg * 1.25 / 1000.0 * (0.0328 * speed_kmh + 4.575)
    power = (aero + rolling) * speed_kmh / (3600.0 * 0.94)
    return 1.56e-3 + 8.10e-5 * power + 1.00e-8 * power**2


def test_a_heavier_plant_burns_the_fuel_eq_11_gives_by_hand():
    matched = fuel_rate(20.0, 0.0, 0.570, 0.0, plant_fuel(PlatoonParams()))
    heavy = fuel_rate(20.0, 0.0, 0.570, 0.0, plant_fuel(_with_plant(mass_factor=1.2)))
    assert matched == pytest.approx(RATE_MATCHED_LPS, rel=1e-5)
    assert heavy == pytest.approx(RATE_HEAVY_LPS, rel=1e-5)
    assert heavy - matched == pytest.approx(
        _eq11_rate_lps(72.0, 1.2 * 29400.0, 0.570) - _eq11_rate_lps(72.0, 29400.0, 0.570), rel=1e-9
    )


def test_the_drag_factor_scales_every_drag_coefficient_and_the_aero_term():
    fuel = plant_fuel(_with_plant(drag_factor=1.1))
    for position in (0, 1, 2):
        assert drag_coefficient(position, 5.0, fuel) == pytest.approx(
            1.1 * drag_coefficient(position, 5.0, FuelParams()), rel=1e-12
        )
    leader_cd = drag_coefficient(0, math.inf, fuel)
    assert fuel_rate(20.0, 0.0, leader_cd, 0.0, fuel) == pytest.approx(
        _eq11_rate_lps(72.0, 29400.0, 1.1 * 0.570), rel=1e-9
    )


def _step_response(tau_s: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact first-order lag from rest under a unit input held from t = 0: a = 1 - e^(-t/tau),
    v = t - tau (1 - e^(-t/tau))."""
    decay = np.exp(-t / tau_s)
    return t - tau_s * (1.0 - decay), 1.0 - decay


@pytest.mark.parametrize("plant_tau_s", [0.3, 0.8])
def test_a_plant_lag_apart_from_the_models_gives_its_own_step_response(plant_tau_s):
    """The model believes tau = 0.5 s; the plant follows the exact first-order solution with its
    own lag, which differs from the model's by far more than the integration's rounding."""
    params = _with_plant(tau_s=plant_tau_s)
    plant = TruckPlant(plant_vehicle(params), 0.1)
    speed, accel, speeds, accels = 5.0, 0.0, [], []
    for _ in range(30):
        state = plant.step(speed, accel, 1.0)
        speed, accel = state.speed_mps, state.accel_mps2
        speeds.append(speed)
        accels.append(accel)
    t = 0.1 * np.arange(1, 31)
    v, a = _step_response(plant_tau_s, t)
    np.testing.assert_allclose(accels, a, atol=1e-12)
    np.testing.assert_allclose(speeds, 5.0 + v, atol=1e-12)
    v_model, a_model = _step_response(VehicleParams().tau_s, t)
    # At t = 1 s: a = 1 - e^(-1/tau): 0.9643 (0.3 s), 0.8647 (the model's 0.5 s), 0.7135 (0.8 s).
    assert abs(accels[9] - a_model[9]) == pytest.approx(
        abs(math.exp(-1.0 / plant_tau_s) - math.exp(-2.0)), rel=1e-9
    )
    assert abs(accels[9] - a_model[9]) > 0.09


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"mass_factor": 0.0}, r"mass_factor must be in \[0.1, 10\]"),
        ({"mass_factor": -1.2}, r"mass_factor must be in \[0.1, 10\]"),
        ({"mass_factor": 10.5}, r"mass_factor must be in \[0.1, 10\]"),
        ({"mass_factor": math.nan}, "mass_factor is NaN"),
        ({"mass_factor": math.inf}, "mass_factor must be a finite number"),
        ({"drag_factor": 0.05}, r"drag_factor must be in \[0.1, 10\]"),
        ({"drag_factor": -math.inf}, "drag_factor must be a finite number"),
        ({"tau_s": 0.0}, r"tau_s must be None or in \[0.01, 10\] s"),
        ({"tau_s": 11.0}, r"tau_s must be None or in \[0.01, 10\] s"),
        ({"tau_s": math.inf}, "tau_s must be a finite number"),
        ({"max_power_kw": 0.0}, r"max_power_kw must be None, in \(0, 100000\] kW or inf"),
        ({"max_power_kw": -300.0}, r"max_power_kw must be None, in \(0, 100000\] kW or inf"),
        ({"max_power_kw": 2.0e5}, r"max_power_kw must be None, in \(0, 100000\] kW or inf"),
        ({"max_power_kw": math.nan}, "max_power_kw is NaN"),
    ],
)
def test_invariants_are_checked(fields, message):
    with pytest.raises(ValueError, match=f"PlantParams.{message}"):
        PlantParams(**fields)


@pytest.mark.parametrize(
    "fields",
    [
        {"mass_factor": 0.1, "drag_factor": 10.0},
        {"tau_s": 0.01},
        {"tau_s": 10.0},
        {"max_power_kw": math.inf},
        {"max_power_kw": 1.0e5},
    ],
)
def test_the_bounds_themselves_are_accepted(fields):
    params = _with_plant(**fields)
    plant_vehicle(params), plant_fuel(params)  # the plant's own dataclasses accept them too
