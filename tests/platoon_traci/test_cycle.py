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
    ],
)
def test_bad_cycles_are_rejected_with_a_clear_message(tmp_path, text, message):
    path = tmp_path / "cycle.csv"
    path.write_text(text)
    with pytest.raises(InputError, match=message):
        DriveCycle.from_csv(path)


def test_comment_lines_are_allowed(tmp_path):
    path = tmp_path / "cycle.csv"
    path.write_text("# provenance\ntime_s,speed_mps\n0,0\n# mid comment\n1,1\n")
    assert DriveCycle.from_csv(path).distance_m == pytest.approx(0.5)
