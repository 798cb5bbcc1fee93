"""Road profile: grade is rise over run, limits are piecewise constant, flat means exactly 0."""

import math

import numpy as np
import pytest

from controllers.road import RoadProfile, positions_ahead_m


def ramp() -> RoadProfile:
    # Flat for 100 m, +3 % for 200 m (6 m up), -5 % for 100 m (5 m down), then flat.
    return RoadProfile(
        np.array([0.0, 100.0, 300.0, 400.0, 500.0]),
        np.array([10.0, 10.0, 16.0, 11.0, 11.0]),
        np.array([0.0, 250.0]),
        np.array([30.0, 22.0]),
    )


def test_grade_is_rise_over_run_on_each_segment():
    road = ramp()
    np.testing.assert_allclose(
        road.grade_at(np.array([50.0, 100.0, 299.9, 300.0, 399.0, 450.0])),
        [0.0, 0.03, 0.03, -0.05, -0.05, 0.0],
        atol=1e-15,
    )
    assert road.grade_at(-10.0) == 0.0 and road.grade_at(1e6) == 0.0
    assert isinstance(road.grade_at(150.0), float)


def test_elevation_gain_loss_and_steepest_grade():
    road = ramp()
    assert road.elevation_gain_m == pytest.approx(6.0)
    assert road.elevation_loss_m == pytest.approx(5.0)
    assert road.max_abs_grade == pytest.approx(0.05)
    assert road.elevation_at(200.0) == pytest.approx(13.0)
    assert not road.is_flat


def test_speed_limit_is_piecewise_constant():
    road = ramp()
    np.testing.assert_array_equal(
        road.speed_limit_at(np.array([-5.0, 0.0, 249.9, 250.0, 9e9])), [30, 30, 30, 22, 22]
    )


def test_flat_road_is_exactly_level_and_unlimited():
    road = RoadProfile.flat(16000.0)
    assert road.is_flat and road.max_abs_grade == 0.0
    np.testing.assert_array_equal(road.grade_at(np.linspace(-1, 2e4, 50)), 0.0)
    assert math.isinf(road.speed_limit_at(100.0))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"position_m": [0.0, 0.0]}, "strictly increasing"),
        ({"elevation_m": [0.0, math.nan]}, "finite"),
        ({"limit_start_m": [5.0]}, "start at 0"),
        ({"speed_limit_mps": [0.0]}, "> 0"),
    ],
)
def test_bad_profiles_are_refused(kwargs, message):
    base = {
        "position_m": [0.0, 10.0],
        "elevation_m": [0.0, 1.0],
        "limit_start_m": [0.0],
        "speed_limit_mps": [30.0],
    }
    base.update(kwargs)
    with pytest.raises(ValueError, match=message):
        RoadProfile(**{k: np.asarray(v) for k, v in base.items()})


def test_positions_ahead_integrate_the_speed_plan_by_the_trapezoid_rule():
    np.testing.assert_allclose(
        positions_ahead_m(100.0, np.array([10.0, 12.0, 12.0]), 1.0), [100.0, 111.0, 123.0]
    )


def test_a_level_road_with_one_limit_reads_the_same_without_lookups():
    """The shortcut for level roads with one limit gives what the lookups give: grade 0 and
    the limit, beyond the profile's end too, for arrays and scalars."""
    level = RoadProfile.flat(500.0, speed_limit_mps=30.0)
    two_equal_limits = RoadProfile(  # the same road, looked up
        np.array([0.0, 500.0]), np.zeros(2), np.array([0.0, 250.0]), np.array([30.0, 30.0])
    )
    positions = np.array([0.0, 250.0, 480.0, 900.0])
    np.testing.assert_array_equal(level.grade_at(positions), np.zeros(4))
    np.testing.assert_array_equal(
        level.speed_limit_at(positions), two_equal_limits.speed_limit_at(positions)
    )
    assert level.grade_at(np.float64(900.0)) == 0.0
    assert level.speed_limit_at(np.float64(900.0)) == 30.0
    graded = RoadProfile(
        np.array([0.0, 100.0]), np.array([0.0, 1.0]), np.array([0.0]), np.array([30.0])
    )
    np.testing.assert_array_equal(graded.grade_at(np.array([50.0, 150.0])), [0.01, 0.0])
    assert level.is_uniform
    assert not two_equal_limits.is_uniform  # two limits: looked up, even when they agree
    assert not graded.is_uniform
    for road in (level, graded):
        assert road.single_speed_limit_mps == road.speed_limit_at(900.0) == 30.0
    assert two_equal_limits.single_speed_limit_mps is None
