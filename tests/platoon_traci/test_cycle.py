import numpy as np
import pytest

from platoon_traci.cycle import DriveCycle, InputError
from sumo_scenarios import paths


def test_us06_shipped_copy_matches_the_published_schedule():
    cycle = DriveCycle.from_csv(paths.us06_cycle())
    assert cycle.duration_s == 600
    assert cycle.distance_m == pytest.approx(12887.6, abs=0.1)
    assert cycle.max_speed_mps == pytest.approx(35.897312)


def test_preview_interpolates_and_holds_after_the_end():
    cycle = DriveCycle(np.array([0.0, 10.0]), np.array([0.0, 10.0]))
    np.testing.assert_allclose(cycle.preview(8.5, 3, 1.0), [8.5, 9.5, 10.0, 10.0])


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("time_s,speed_mps\n0,1\n1,nan\n", "NaN"),
        ("time_s,speed_mps\n0,1\n1,-2\n", "negative speed"),
        ("time_s,speed_mps\n0,1\n1,2\n1,3\n", "must increase"),
        ("time_s,speed\n0,1\n1,2\n", "lacks column"),
        ("time_s,speed_mps\n0,1\n1,abc\n", "non-numeric"),
        ("time_s,speed_mps\n0,0\n1,130\n", "above 100 m/s"),
        ("time_s,speed_mps\n0,0\n600,0\n", "never moves"),
        ("", "not a readable CSV"),
    ],
)
def test_bad_cycles_are_rejected_with_a_clear_message(tmp_path, text, message):
    path = tmp_path / "cycle.csv"
    path.write_text(text)
    with pytest.raises(InputError, match=message):
        DriveCycle.from_csv(path)


def test_a_folder_or_nothing_is_no_cycle(tmp_path):
    with pytest.raises(InputError, match="is a directory"):
        DriveCycle.from_csv(tmp_path)
    with pytest.raises(InputError, match="--cycle is empty"):
        DriveCycle.from_csv("")


def test_comment_lines_are_allowed(tmp_path):
    path = tmp_path / "cycle.csv"
    path.write_text("# provenance\ntime_s,speed_mps\n0,0\n# mid comment\n1,1\n")
    assert DriveCycle.from_csv(path).distance_m == pytest.approx(0.5)


def test_distance_at_integrates_the_linear_trace_and_holds_after_the_end():
    cycle = DriveCycle(np.array([0.0, 10.0, 20.0]), np.array([0.0, 10.0, 10.0]))
    np.testing.assert_allclose(
        cycle.distance_at(np.array([0.0, 5.0, 10.0, 15.0, 20.0, 30.0])),
        [0.0, 12.5, 50.0, 100.0, 150.0, 250.0],
    )
    full = DriveCycle.from_csv(paths.us06_cycle())
    assert full.distance_at(600.0) == pytest.approx(full.distance_m)


def test_preview_behind_is_the_cycle_while_the_hdv_drives_it():
    cycle = DriveCycle(np.array([0.0, 100.0]), np.array([20.0, 20.0]))
    np.testing.assert_array_equal(
        cycle.preview_behind(10.0, 20.0, 4, 1.0, 5.0), cycle.preview(10.0, 4, 1.0)
    )


def test_preview_behind_starts_from_the_held_back_hdv_and_returns_at_its_acceleration():
    cycle = DriveCycle(np.array([0.0, 100.0]), np.array([20.0, 20.0]))
    np.testing.assert_allclose(
        cycle.preview_behind(10.0, 8.0, 4, 1.0, 5.0), [8.0, 13.0, 18.0, 20.0, 20.0]
    )
