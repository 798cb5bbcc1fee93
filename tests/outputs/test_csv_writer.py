"""The CSV writer: the numbers ``DataFrame.to_csv(float_format="%.9g")`` wrote, faster."""

from __future__ import annotations

import io
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from outputs.writing import CSV_SIGNIFICANT_DIGITS, significant, write_csv, write_csv_atomic


def _written(frame: pd.DataFrame) -> str:
    handle = io.BytesIO()
    write_csv(frame, handle)
    return handle.getvalue().decode()


def _nine_digits(x: float) -> float:
    return float(f"{x:.{CSV_SIGNIFICANT_DIGITS}g}")


def test_significant_keeps_nine_digits_of_known_values():
    values = np.array([0.0, -0.0, 1.0, 0.1, 123456789.4, 123456789.6, 1234567891234.0, -2.5e-5])
    expected = [0.0, -0.0, 1.0, 0.1, 123456789.0, 123456790.0, 1234567890000.0, -2.5e-5]
    assert significant(values).tolist() == expected
    assert math.copysign(1.0, significant(np.array([-0.0]))[0]) == -1.0


def test_significant_keeps_non_finite_values_and_the_input():
    values = np.array([math.nan, math.inf, -math.inf, 1.0 / 3.0])
    out = significant(values)
    assert math.isnan(out[0]) and out[1] == math.inf and out[2] == -math.inf
    assert out[3] == 0.333333333 and values[3] == 1.0 / 3.0


def test_significant_handles_magnitudes_beyond_exact_powers_of_ten():
    values = np.array([5e-324, 1.234567891234e-300, 1.7976931348623157e308, 3.3333333333e-20])
    assert significant(values).tolist() == [_nine_digits(v) for v in values]


def test_significant_rounds_near_ties_as_the_text_does():
    # d.ddddddddd5 exactly in decimal: the nearest double and both its neighbours, where one
    # rounding of x * 10^8 may land on the wrong side of the tie.
    rng = np.random.default_rng(3)
    ties = (rng.integers(100_000_000, 999_999_999, 2_000) * 10 + 5) / 1e9
    values = np.concatenate([ties, np.nextafter(ties, np.inf), np.nextafter(ties, -np.inf)])
    assert significant(values).tolist() == [_nine_digits(v) for v in values]


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_significant_reads_back_what_nine_digit_text_reads_back(x):
    assert significant(np.array([x]))[0] == _nine_digits(x)


def test_written_values_read_back_as_the_pandas_writer_wrote_them():
    rng = np.random.default_rng(7)
    frame = pd.DataFrame(
        {
            "time_s": np.arange(200) * 0.1,
            "speed_mps": rng.uniform(0, 40, 200),
            "tiny": rng.standard_normal(200) * 1e-7,
            "gap_m": np.where(rng.random(200) < 0.3, np.nan, rng.uniform(0, 100, 200)),
            "index": np.arange(200) % 5 - 1,
            "vehicle_id": pd.array([f"truck{i % 4}" for i in range(200)], dtype="string"),
            "status": pd.array([None if i % 3 else "ok" for i in range(200)], dtype="string"),
            "flag": np.arange(200) % 2 == 0,
            "limit": np.where(np.arange(200) % 7 == 0, np.inf, 25.0),
            "nullable": pd.array([None if i % 5 == 0 else i / 3 for i in range(200)], "Float64"),
            "maybe": pd.array([None if i % 4 == 0 else i % 3 == 0 for i in range(200)], "boolean"),
        }
    )
    ours = pd.read_csv(io.StringIO(_written(frame)))
    pandas = pd.read_csv(io.StringIO(frame.to_csv(index=False, float_format="%.9g")))
    pd.testing.assert_frame_equal(ours, pandas)


def test_text_is_quoted_only_where_a_value_needs_it():
    plain = pd.DataFrame({"vehicle id": ["hdv", "truck0"], "x": [1.5, 2.0]})
    assert _written(plain) == "vehicle id,x\nhdv,1.5\ntruck0,2\n"
    awkward = pd.DataFrame({"detail": ["a, b", 'say "hi"'], "x": [1.0, 2.0]})
    assert pd.read_csv(io.StringIO(_written(awkward)))["detail"].tolist() == ["a, b", 'say "hi"']


def test_an_empty_frame_is_its_header_and_objects_are_their_text(tmp_path):
    assert _written(pd.DataFrame({"a": pd.Series([], dtype=float), "b": []})) == "a,b\n"
    mixed = pd.DataFrame({"o": [1, "two", None, 3.5]})
    write_csv_atomic(mixed, tmp_path / "m.csv")
    assert (tmp_path / "m.csv").read_text() == "o\n1\ntwo\n\n3.5\n"


@pytest.mark.parametrize("value", [True, False])
def test_booleans_are_written_as_python_spells_them(value):
    assert _written(pd.DataFrame({"b": [value]})) == f"b\n{value}\n"
