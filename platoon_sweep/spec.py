"""Sweep specs: a TOML file of `platoon run` options, expanded into checked cases.

::

    [base]                  # options every case shares
    world = "ideal"
    duration = 120

    [grid]                  # lists whose cartesian product gives the cases
    strategy = ["eco", "dmpc"]
    seed = [1, 2, 3]
    "fuel.rolling_lambda0" = [1.0, 1.25]     # --param fuel.rolling_lambda0=...

    [[case]]                # hand-picked cases, added to the grid's
    strategy = "idm"

Keys are `platoon run` options by their long names without the leading dashes (``step-length``
or ``step_length``), or dotted controller parameters (``--param``). Every key and every case is
checked with the `run` parser before anything runs; errors name the key. The format is in
``docs/sweeps.md``.
"""

from __future__ import annotations

import argparse
import datetime
import itertools
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from platoon_sweep.cases import (
    ENGINE_DESTS,
    PARAM_DEST,
    Case,
    format_value,
    make_case,
    option_tokens,
    parameter_columns,
    parameter_values,
    parse_run_args,
    run_actions,
)
from platoon_traci.cycle import InputError

TABLES = ("base", "grid", "case")
"""Top-level tables of a spec."""


@dataclass(frozen=True)
class SweepSpec:
    """A loaded spec: its text (copied into the sweep folder) and its cases, duplicates removed."""

    path: Path
    text: str
    cases: list[Case]


def _check_value(key: str, dest: str | None, value: Any) -> None:
    """Types TOML allows but an option cannot take; the parser checks the rest."""
    if isinstance(value, (dict, datetime.date, datetime.time)):
        raise InputError(f"{key}: {type(value).__name__} values are not option values")
    if dest is None:  # a --param path: the field's type decides
        return
    action = run_actions()[dest]
    if action.nargs == 0:
        if not isinstance(value, bool):
            raise InputError(f"{key}: a switch, give true or false, got {value!r}")
        return
    if isinstance(value, bool):
        raise InputError(f"{key}: takes a value, not {str(value).lower()}")
    if isinstance(value, list) and not isinstance(action, argparse._AppendAction):
        raise InputError(f"{key}: takes one value (list the values to sweep in [grid])")


def _entry(key: str) -> tuple[str | None, str]:
    """(dest, path) of a spec key: ``("step_length", "")`` or ``(None, "fuel.rolling_lambda0")``."""
    name = key.strip().replace("-", "_")
    if "." in name:
        return None, name
    if name in ENGINE_DESTS:
        raise InputError(f"{key}: {ENGINE_DESTS[name]}")
    if name == PARAM_DEST:
        raise InputError(
            f'{key}: give each parameter as its own quoted key, e.g. "fuel.rolling_lambda0" = 1.0'
        )
    if name not in run_actions():
        raise InputError(f"unknown key {key!r}: not an option of `platoon run` (see --help)")
    return name, ""


def _checked_entry(key: str, value: Any) -> tuple[str | None, str]:
    """The key resolved and the value parsed alone, so that an error names the key."""
    dest, path = _entry(key)
    _check_value(key, dest, value)
    tokens = (
        option_tokens(PARAM_DEST, {path: value}) if dest is None else option_tokens(dest, value)
    )
    try:
        parse_run_args(tokens)
    except InputError as exc:
        raise InputError(f"{key} = {value!r}: {exc}") from None
    return dest, path


def _merge(options: dict[str, Any], key: str, value: Any) -> None:
    dest, path = _checked_entry(key, value)
    if dest is None:
        options.setdefault(PARAM_DEST, {})[path] = value
    else:
        options[dest] = value


def _table(spec: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    table = spec.get(name, {})
    if not isinstance(table, Mapping):
        raise InputError(f"[{name}] must be a table of options")
    return table


def cases_from_tables(spec: Mapping[str, Any]) -> list[Case]:
    """The cases of a parsed spec (see the module docstring), checked, duplicates removed.

    Raises
    ------
    InputError
        On an unknown table or key, a bad value, or a case `platoon run` would reject; the
        message names the table and the key.
    """
    unknown = [name for name in spec if name not in TABLES]
    if unknown:
        raise InputError(f"unknown table [{unknown[0]}]; a spec has [base], [grid] and [[case]]")
    base: dict[str, Any] = {}
    for key, value in _table(spec, "base").items():
        try:
            _merge(base, key, value)
        except InputError as exc:
            raise InputError(f"[base] {exc}") from None

    axes: list[tuple[str, list[Any]]] = []
    for key, values in _table(spec, "grid").items():
        if isinstance(values, Mapping):
            raise InputError(
                f"[grid.{key}] is a sub-table; give each parameter as its own quoted key of "
                f'[grid], e.g. "fuel.rolling_lambda0" = [1.0, 1.25]'
            )
        if not isinstance(values, list) or not values:
            raise InputError(f"[grid] {key}: must be a non-empty list of values")
        if _entry(key) in {_entry(k) for k in _table(spec, "base")}:
            raise InputError(f"[grid] {key}: also in [base]; give it in one of them")
        for value in values:
            try:
                _checked_entry(key, value)
            except InputError as exc:
                raise InputError(f"[grid] {exc}") from None
        axes.append((key, values))

    extra = spec.get("case", [])
    if not isinstance(extra, list) or not all(isinstance(c, Mapping) for c in extra):
        raise InputError("[[case]] must be an array of tables (one [[case]] header per case)")

    candidates: list[tuple[str, dict[str, Any]]] = []
    if axes or not extra:
        for point in itertools.product(*(values for _, values in axes)):
            options = {k: (dict(v) if k == PARAM_DEST else v) for k, v in base.items()}
            for (key, _), value in zip(axes, point, strict=True):
                _merge(options, key, value)
            where = ", ".join(f"{k} = {v!r}" for (k, _), v in zip(axes, point, strict=True))
            candidates.append((f"[grid] case {where}" if where else "[base]", options))
    for number, table in enumerate(extra, start=1):
        options = {k: (dict(v) if k == PARAM_DEST else v) for k, v in base.items()}
        for key, value in table.items():
            try:
                _merge(options, key, value)
            except InputError as exc:
                raise InputError(f"[[case]] #{number}: {exc}") from None
        candidates.append((f"[[case]] #{number}", options))

    cases: dict[str, Case] = {}
    for where, options in candidates:
        try:
            case = make_case(options)
        except InputError as exc:
            raise InputError(f"{where}: {exc}") from None
        cases.setdefault(case.case_id, case)
    return with_labels(list(cases.values()))


def with_labels(cases: Sequence[Case]) -> list[Case]:
    """The cases labelled by the parameters that vary across them (``seed=2, strategy=idm``)."""
    columns = parameter_columns(cases)
    rows = [parameter_values(c, columns) for c in cases]
    varying = [col for col in columns if len({repr(r[col]) for r in rows}) > 1]
    labelled = []
    for case, row in zip(cases, rows, strict=True):
        label = ", ".join(f"{col}={_short(row[col])}" for col in varying) or case.case_id
        labelled.append(Case(case.options, case.case_id, case.argv, case.folder, label))
    return labelled


def _short(value: Any) -> str:
    return format_value(value) if not isinstance(value, str) else value


def load_spec(path: Path) -> SweepSpec:
    """Read and expand a spec file; ``InputError`` (prefixed with the file name) if it is bad."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"cannot read spec {path}: {exc.strerror or exc}") from None
    try:
        spec = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: not valid TOML: {exc}") from None
    try:
        cases = cases_from_tables(spec)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None
    return SweepSpec(path, text, cases)
