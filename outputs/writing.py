"""Atomic output files (temporary file in the target folder, then rename) and JSON-safe numbers.

A reader never sees a half-written file: an interrupted write leaves the previous file, or none.
"""

from __future__ import annotations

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
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"newline": ""})) as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text_atomic(text: str, path: Path) -> None:
    write_atomic(path, lambda h: h.write(text))


def write_csv_atomic(frame: pd.DataFrame, path: Path) -> None:
    write_atomic(path, lambda h: frame.to_csv(h, index=False, float_format="%.9g"))


def write_json_atomic(data: Any, path: Path) -> None:
    """``data`` through ``jsonable``, indented, NaN never written as a bare ``NaN``."""
    write_text_atomic(json.dumps(jsonable(data), indent=2, allow_nan=False) + "\n", path)


def write_parquet_atomic(frame: pd.DataFrame, path: Path) -> None:
    write_atomic(path, lambda h: frame.to_parquet(h, index=False), binary=True)
