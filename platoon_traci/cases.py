"""Cases of a sweep: `platoon run` options, checked, with a content-addressed id.

A case is the set of `platoon run` options whose values differ from the defaults, keyed by their
argparse ``dest`` (``step_length``, ``leader_gap``) and with ``--param`` assignments as a dict
(``{"fuel.rolling_lambda0": 1.0}``). It is parsed by the very parser of `platoon run` and built
with the same functions (``scenario_from_args``, ``controllers_from_args``), so any `run` option,
present or future, is a sweep parameter, and a bad value is found before anything runs.

The case id hashes the canonical JSON of those options (keys sorted, values as parsed), so it is
the same on every machine and run, whatever the order or the spelling (``step-length`` or
``step_length``, ``5`` or ``5.0``) of the spec, and an option set to its default (a ``--param``
that changes nothing) does not count.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controllers.platoon import PlatoonParams
from outputs.names import CASES_DIR
from outputs.writing import jsonable
from platoon_traci.cycle import DriveCycle, InputError
from platoon_traci.loop import steps_per_control
from platoon_traci.scenario import ScenarioParams

PARAM_DEST = "param"
"""The ``--param SECTION.FIELD=VALUE`` option: a dict of assignments in a case."""
ENGINE_DESTS = {
    "out": "set by the sweep (each case writes into its own folder)",
    "quiet": "set by the sweep",
    "gui": "sweeps run headless (use `platoon run --gui` for one case)",
    "help": "not a run option",
}
"""`run` options a case may not set, and why."""
ID_LENGTH = 12
"""Hex digits of a case id (48 bits: a collision needs about 16 million cases)."""


@dataclass(frozen=True, eq=False)
class Case:
    """One `platoon run` of a sweep."""

    options: dict[str, Any]
    """Canonical options: dest -> parsed value, only those that differ from the defaults."""
    case_id: str
    """Content-addressed id: a hash of ``options``."""
    argv: tuple[str, ...]
    """`platoon run` arguments, without ``--out`` and ``--quiet`` (the engine adds them)."""
    folder: str
    """Run folder relative to the sweep's folder, ``cases/<case_id>`` unless a study names it."""
    label: str = ""
    """Short description for progress lines and errors, e.g. ``strategy=idm, gap=10``."""


@functools.cache
def _parser() -> argparse.ArgumentParser:
    from platoon_traci.cli import run_parser  # the cli builds cases for `platoon sweep`

    return run_parser()


def run_actions() -> dict[str, argparse.Action]:
    """The options of `platoon run` by dest, in the parser's order."""
    return {a.dest: a for a in _parser()._actions if a.option_strings}


def option_name(dest: str) -> str:
    """The long option of a dest: ``step_length`` -> ``--step-length``."""
    return max(run_actions()[dest].option_strings, key=len)


def parse_run_args(argv: Sequence[str]) -> argparse.Namespace:
    """``argv`` parsed by the `platoon run` parser; ``InputError`` on bad arguments."""
    return _parser().parse_args(list(argv))


def _canonical(value: Any) -> Any:
    """Tuples as lists, as JSON has them."""
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    return value


def options_of(args: argparse.Namespace) -> dict[str, Any]:
    """The run options of a namespace that differ from the `run` defaults (engine options
    excluded). ``--param`` becomes a dict (the last assignment of a path wins) of the
    assignments that change the parameters the other options give."""
    options: dict[str, Any] = {}
    for dest, action in run_actions().items():
        if dest in ENGINE_DESTS or dest == PARAM_DEST or not hasattr(args, dest):
            continue
        value = getattr(args, dest)
        if value != action.default:
            options[dest] = _canonical(value)
    assignments = dict(getattr(args, PARAM_DEST, None) or ())
    if assignments:
        from platoon_traci.cli import controllers_from_args

        without = controllers_from_args(argparse.Namespace(**{**vars(args), PARAM_DEST: None}))
        changed = {p: _canonical(v) for p, v in assignments.items() if _field(without, p) != v}
        if changed:
            options[PARAM_DEST] = dict(sorted(changed.items()))
    return options


def _field(obj: Any, path: str) -> Any:
    for name in path.split("."):
        obj = getattr(obj, name)
    return obj


def case_id(options: Mapping[str, Any]) -> str:
    """Hash of the canonical JSON of ``options`` (see the module docstring)."""
    text = json.dumps(jsonable(options), sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()[:ID_LENGTH]


def format_value(value: Any) -> str:
    """An option value as a command-line token: floats exactly (``repr``), booleans as
    ``true``/``false``, sequences comma-separated."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(format_value(v) for v in value)
    return repr(value) if isinstance(value, float) else str(value)


def option_tokens(dest: str, value: Any) -> list[str]:
    """The `run` arguments that set ``dest`` to ``value`` (``--opt=value`` forms, so that a value
    starting with a dash is not taken for an option)."""
    action = run_actions()[dest]
    name = option_name(dest)
    if dest == PARAM_DEST:
        return [f"{name}={path}={format_value(v)}" for path, v in dict(value).items()]
    if action.nargs == 0:  # store_true / store_false
        return [name] if value != action.default else []
    if isinstance(action, argparse._AppendAction):
        items = value if isinstance(value, (list, tuple)) else [value]
        return [f"{name}={format_value(v)}" for v in items]
    return [f"{name}={format_value(value)}"]


def argv_of(options: Mapping[str, Any]) -> list[str]:
    """`run` arguments for canonical ``options``, in the parser's order."""
    order = list(run_actions())
    argv: list[str] = []
    for dest in sorted(options, key=order.index):
        argv += option_tokens(dest, options[dest])
    return argv


@functools.cache
def _cycle(path: str) -> DriveCycle:
    return DriveCycle.from_csv(path)


def check_run_args(args: argparse.Namespace) -> tuple[ScenarioParams, PlatoonParams]:
    """The scenario and the controllers' parameters, built as `platoon run` builds them, after
    the checks that need no simulation; ``InputError`` otherwise."""
    from platoon_traci.cli import controllers_from_args, scenario_from_args

    for dest, why in ENGINE_DESTS.items():
        action = run_actions().get(dest)
        if action is not None and getattr(args, dest, action.default) != action.default:
            raise InputError(f"{option_name(dest)}: {why}")
    scenario = scenario_from_args(args, args.strategy)
    params = controllers_from_args(args)
    _cycle(scenario.cycle_path)
    try:
        steps_per_control(params.dmpc.sample_time_s, scenario.step_length_s)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    return scenario, params


def run_inputs(case: Case) -> tuple[ScenarioParams, PlatoonParams]:
    """The scenario and the controllers' parameters a case runs with."""
    return check_run_args(parse_run_args(case.argv))


def make_case(options: Mapping[str, Any], folder: str | None = None, label: str = "") -> Case:
    """A checked case from run options (dest -> value, ``param`` as a dict).

    Parameters
    ----------
    options
        Values in any form the `run` parser accepts (``5`` or ``5.0``); defaults may be given.
    folder
        Run folder relative to the sweep folder; default ``cases/<case id>``.
    label
        Description for progress lines and errors.

    Raises
    ------
    InputError
        When `platoon run` would reject the options.
    """
    unknown = [d for d in options if d not in run_actions()]
    if unknown:
        raise InputError(f"unknown run option {unknown[0]!r}")
    args = parse_run_args(argv_of(options))
    check_run_args(args)
    canonical = options_of(args)
    identifier = case_id(canonical)
    return Case(
        canonical,
        identifier,
        tuple(argv_of(canonical)),
        folder if folder is not None else f"{CASES_DIR}/{identifier}",
        label,
    )


def default_value(column: str) -> Any:
    """The value a case has for a parameter column when it does not set it: the `run` default,
    or for a ``--param`` path the ``PlatoonParams`` default."""
    if column in run_actions():
        return run_actions()[column].default
    return _field(PlatoonParams(), column)


ALWAYS_COLUMNS = ("strategy", "world")
"""Parameter columns every results table has, set or not."""


def parameter_columns(cases: Sequence[Case]) -> list[str]:
    """The results table's parameter columns: ``strategy``, ``world`` and every option any case
    sets (``--param`` paths as their own columns), in the parser's order."""
    order = list(run_actions())
    dests = set(ALWAYS_COLUMNS) | {d for c in cases for d in c.options if d != PARAM_DEST}
    paths = sorted({p for c in cases for p in c.options.get(PARAM_DEST, {})})
    return sorted(dests, key=order.index) + paths


def parameter_values(case: Case, columns: Sequence[str]) -> dict[str, Any]:
    """The case's value of each parameter column (defaults filled in; lists space-joined)."""
    params = case.options.get(PARAM_DEST, {})
    row = {}
    for column in columns:
        if column in run_actions():
            value = case.options.get(column, default_value(column))
        else:
            value = params.get(column, default_value(column))
        if isinstance(value, (list, tuple)):
            value = " ".join(format_value(v) for v in value)
        row[column] = value
    return row
