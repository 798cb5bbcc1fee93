"""Truck plant of eq. 4 at the simulation step: exact lag response, and no reversing."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from controllers.params import VehicleParams
from controllers.plant import PlantState, TruckPlant


def exact(t: float, v0: float, a0: float, u: float, tau: float) -> tuple[float, float, float]:
    """Closed form of s' = v, v' = a, a' = (u - a)/tau under a constant u: (s, v, a)."""
    decay = math.exp(-t / tau)
    a = u + (a0 - u) * decay
    v = v0 + u * t + (a0 - u) * tau * (1.0 - decay)
    s = v0 * t + 0.5 * u * t**2 + (a0 - u) * tau * (t - tau * (1.0 - decay))
    return s, v, a


@pytest.mark.parametrize("tau", [0.5, 0.3])
@pytest.mark.parametrize("dt", [0.1, 1.0])
@pytest.mark.parametrize("u", [1.0, 2.5])
def test_step_response_from_rest(tau, dt, u):
    plant = TruckPlant(VehicleParams(tau_s=tau), dt)
    v = a = s = 0.0
    for k in range(1, int(round(5.0 / dt)) + 1):
        state = plant.step(v, a, u)
        v, a, s = state.speed_mps, state.accel_mps2, s + state.distance_m
        t = k * dt
        assert a == pytest.approx(u * (1.0 - math.exp(-t / tau)), rel=1e-10, abs=1e-12)
        assert v == pytest.approx(u * (t - tau * (1.0 - math.exp(-t / tau))), rel=1e-10, abs=1e-12)
        assert s == pytest.approx(
            u * (t**2 / 2 - tau * t + tau**2 * (1.0 - math.exp(-t / tau))), rel=1e-10, abs=1e-12
        )


@pytest.mark.parametrize(
    ("v0", "a0", "u"), [(20.0, 0.5, -1.0), (10.0, -1.0, 2.0), (30.0, 0.0, 0.0)]
)
def test_response_from_a_moving_state(v0, a0, u):
    tau, dt = 0.5, 0.1
    plant = TruckPlant(VehicleParams(tau_s=tau), dt)
    v, a, s = v0, a0, 0.0
    for k in range(1, 31):
        state = plant.step(v, a, u)
        v, a, s = state.speed_mps, state.accel_mps2, s + state.distance_m
        np.testing.assert_allclose((s, v, a), exact(k * dt, v0, a0, u, tau), rtol=1e-10, atol=1e-12)


def test_one_long_step_equals_many_short_ones():
    long_step = TruckPlant(VehicleParams(), 1.0).step(15.0, 0.4, 1.2)
    short = TruckPlant(VehicleParams(), 0.1)
    v, a, s = 15.0, 0.4, 0.0
    for _ in range(10):
        state = short.step(v, a, 1.2)
        v, a, s = state.speed_mps, state.accel_mps2, s + state.distance_m
    np.testing.assert_allclose(
        (long_step.distance_m, long_step.speed_mps, long_step.accel_mps2), (s, v, a), rtol=1e-12
    )


def test_coasting_holds_speed():
    state = TruckPlant(VehicleParams(), 0.1).step(20.0, 0.0, 0.0)
    assert state == PlantState(20.0, 0.0, pytest.approx(2.0, rel=1e-14))


def test_braking_to_a_stop_never_reverses():
    tau, dt = 0.5, 0.1
    plant = TruckPlant(VehicleParams(tau_s=tau), dt)
    v, a, s = 10.0, 0.0, 0.0
    speeds, distances = [], []
    for _ in range(100):  # 10 s of full braking; the truck stops after ~3.8 s
        state = plant.step(v, a, -3.0)
        speeds.append(state.speed_mps)
        distances.append(state.distance_m)
        v, a, s = state.speed_mps, state.accel_mps2, s + state.distance_m
    assert min(speeds) >= 0.0
    assert min(distances) >= 0.0
    assert (v, a) == (0.0, 0.0)  # stopped and holding
    assert speeds[-60:] == [0.0] * 60 and distances[-60:] == [0.0] * 60
    # Total distance within one step's travel of the exact stopping distance.
    t_stop = brentq(lambda t: exact(t, 10.0, 0.0, -3.0, tau)[1], 1.0, 10.0)
    assert s == pytest.approx(exact(t_stop, 10.0, 0.0, -3.0, tau)[0], abs=0.5 * 3.0 * dt)


@pytest.mark.parametrize(("v0", "a0", "u"), [(0.0, 0.0, -4.0), (0.0, -2.0, 0.0), (0.3, -3.0, -4.0)])
def test_a_stopped_or_stopping_truck_does_not_roll_back(v0, a0, u):
    state = TruckPlant(VehicleParams(), 0.1).step(v0, a0, u)
    assert state.speed_mps == 0.0
    assert state.accel_mps2 == 0.0
    assert 0.0 <= state.distance_m <= v0 * 0.1


def test_pulling_away_from_rest_after_a_stop():
    plant = TruckPlant(VehicleParams(), 0.1)
    stopped = plant.step(0.0, 0.0, -4.0)
    moving = plant.step(stopped.speed_mps, stopped.accel_mps2, 1.0)
    assert moving.speed_mps > 0.0 and moving.accel_mps2 > 0.0
    np.testing.assert_allclose(
        (moving.distance_m, moving.speed_mps, moving.accel_mps2),
        exact(0.1, 0.0, 0.0, 1.0, 0.5),
        rtol=1e-10,
    )


def test_outputs_are_python_floats():
    state = TruckPlant(VehicleParams(), 0.1).step(10.0, 0.5, 1.0)
    assert all(type(x) is float for x in (state.speed_mps, state.accel_mps2, state.distance_m))


def test_a_power_limited_truck_settles_at_the_closed_form_climbing_speed():
    """Full throttle up a long 5 % climb with 343 kW: the speed where eq. 11's power is 343 kW
    at zero acceleration (root of the resistance-power balance)."""
    from controllers.fuel import accel_at_power_mps2, tractive_power_kw

    grade, power_kw, drag = 0.05, 343.0, 0.57
    steady = brentq(lambda v: tractive_power_kw(v, 0.0, drag, grade) - power_kw, 1.0, 40.0)
    plant = TruckPlant(VehicleParams(), 0.1)
    v, a = 25.0, 0.0
    for _ in range(3000):
        limit = accel_at_power_mps2(power_kw, v, drag, grade)
        state = plant.step(v, a, 3.0, limit)
        v, a = state.speed_mps, state.accel_mps2
    assert v == pytest.approx(steady, abs=0.02)
    assert 15.0 < steady < 20.0  # a loaded truck climbs 5 % at about 65 km/h
    assert a == pytest.approx(0.0, abs=1e-3)


def test_without_a_binding_limit_the_plant_is_unchanged():
    plant = TruckPlant(VehicleParams(), 0.1)
    free = plant.step(20.0, 0.5, 1.0)
    limited = plant.step(20.0, 0.5, 1.0, max_accel_mps2=2.0)
    assert limited == free
