"""Atomic output files (temporary file in the target folder, then rename) and JSON-safe numbers.

A reader never sees a half-written file: an interrupted write leaves the previous file, or none.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import secrets
from collections.abc import Callable
from dataclasses import asdict, is_dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pa_csv

CSV_SIGNIFICANT_DIGITS = 9
"""Significant digits of the floats in CSV files (what ``%.9g`` keeps): 1e-9 relative, below
every tolerance the analysis and the tests use (1e-5 m of a 16 km route)."""

_EXACT_POWERS_OF_TEN = 22
"""10^k is exact in binary64 for |k| <= 22: scaling by it rounds once."""


def jsonable(value: Any) -> Any:
    """Dataclasses, tuples, numpy scalars and non-finite floats made JSON-safe: NaN becomes
    ``null``, infinities the strings ``"inf"`` and ``"-inf"``."""
    if is_dataclass(value) and not isinstance(value, type):
        return jsonable(asdict(value))
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return value


def number(value: Any) -> float:
    """A number written by ``jsonable`` read back as a float: ``null`` is NaN, ``"inf"`` and
    ``"-inf"`` are infinite."""
    if value is None:
        return math.nan
    return float(value)


def write_atomic(path: Path, write: Callable[[IO[Any]], object], binary: bool = False) -> None:
    """Call ``write(handle)`` on a temporary file beside ``path``, then rename it to ``path``.

    The parent folder is created if needed; on any error the temporary file is removed and
    ``path`` is left as it was. The file gets the user's umask.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
    # Mode 0o666 and the kernel applies the user's umask, as for any new file (mkstemp would
    # make it 0o600; reading the umask would mean setting it, which is not thread-safe).
    # O_EXCL: never write into a file that is already there.
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666)
    try:
        # Text files without newline translation: the writer's own line ends, on any OS.
        with os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", newline="") as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text_atomic(text: str, path: Path) -> None:
    write_atomic(path, lambda h: h.write(text))


def significant(values: np.ndarray, digits: int = CSV_SIGNIFICANT_DIGITS) -> np.ndarray:
    """``values`` rounded to ``digits`` significant decimal digits, as a new array: the doubles
    ``float(f"{x:.{digits}g}")`` reads back, whose shortest round-trip text has at most
    ``digits`` digits. Zeros, infinities and NaN are kept.

    x is scaled by an exact power of ten (one rounding, within an ulp of x * 10^k) and rounded
    to an integer, which an exact power of ten scales back with one more correctly rounded
    operation. Where the scaled value lies within 1e-6 of a tie, or the power of ten would not be
    exact (magnitudes below ~1e-14 or above ~1e31), the value is formatted on its own.
    """
    x = np.asarray(values, dtype=float)
    out = x.copy()
    nonzero = np.flatnonzero(np.isfinite(x) & (x != 0.0))
    v = x[nonzero]
    k = (digits - 1) - np.floor(np.log10(np.abs(v)))
    exact = np.abs(k) <= _EXACT_POWERS_OF_TEN
    up, down = exact & (k >= 0), exact & (k < 0)
    scaled = np.empty_like(v)
    scaled[up] = v[up] * 10.0 ** k[up]
    scaled[down] = v[down] / 10.0 ** -k[down]
    integer = np.rint(scaled)
    rounded = np.empty_like(v)
    rounded[up] = integer[up] / 10.0 ** k[up]
    rounded[down] = integer[down] * 10.0 ** -k[down]
    alone = ~exact | (np.abs(scaled - np.floor(scaled) - 0.5) < 1e-6)
    rounded[alone] = [float(f"{value:.{digits}g}") for value in v[alone]]
    out[nonzero] = rounded
    return out


def _csv_column(column: pd.Series) -> pa.Array:
    """One column as Arrow writes it the way ``DataFrame.to_csv`` did: floats to
    CSV_SIGNIFICANT_DIGITS digits, booleans as ``True``/``False``, anything that is not a
    number as its text; missing values empty."""
    if pd.api.types.is_bool_dtype(column) and not column.hasnans:
        return pa.array(np.where(column.to_numpy(bool), "True", "False"))
    if pd.api.types.is_float_dtype(column):
        return pa.array(significant(column.to_numpy(float, na_value=np.nan)), from_pandas=True)
    if pd.api.types.is_integer_dtype(column):
        return pa.array(column, from_pandas=True)
    return pa.array(column.astype("string"), type=pa.string(), from_pandas=True)


def write_csv(frame: pd.DataFrame, handle: IO[bytes]) -> None:
    """``frame`` as CSV (no index) to a binary ``handle``, by Arrow's C++ writer (a tenth of
    the time of ``DataFrame.to_csv`` with a float format, which formats every value in Python).

    Text is quoted only when it has to be: when any value holds a comma, a quote or a line
    break, Arrow quotes every text value (still CSV that any reader reads the same).
    """
    names = [str(name) for name in frame.columns]
    header = io.StringIO()
    csv.writer(header, lineterminator="\n").writerow(names)
    handle.write(header.getvalue().encode())
    if frame.empty:
        return
    columns = [_csv_column(frame[name]) for name in frame.columns]
    table = pa.Table.from_arrays(columns, names=[f"c{i}" for i in range(len(columns))])
    needs_quotes = any(
        pc.any(pc.match_substring_regex(column, '[,"\r\n]')).as_py()
        for column in columns
        if pa.types.is_string(column.type)
    )
    options = pa_csv.WriteOptions(
        include_header=False, quoting_style="needed" if needs_quotes else "none"
    )
    pa_csv.write_csv(table, handle, options)


def write_csv_atomic(frame: pd.DataFrame, path: Path) -> None:
    write_atomic(path, lambda h: write_csv(frame, h), binary=True)


def write_json_atomic(data: Any, path: Path) -> None:
    """``data`` through ``jsonable``, indented, NaN never written as a bare ``NaN``."""
    write_text_atomic(json.dumps(jsonable(data), indent=2, allow_nan=False) + "\n", path)


def write_parquet_atomic(frame: pd.DataFrame, path: Path) -> None:
    write_atomic(path, lambda h: frame.to_parquet(h, index=False), binary=True)
