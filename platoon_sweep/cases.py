"""Cases of a sweep: `platoon run` options, checked, with an id from what they resolve to.

A case is the set of run options (``platoon_traci.options.RunOptions`` fields) whose values
differ from the defaults, keyed by field name (``step_length``, ``leader_gap``) and with
``--param`` assignments as a dict (``{"fuel.rolling_lambda0": 1.0}``). It is parsed by the
parser generated from ``RunOptions`` and resolved by ``options.resolve``, as `platoon run`
resolves its options, so any `run` option, present or future, is a sweep parameter, and a bad
value is found before anything runs.

The case id hashes the fully resolved run (the scenario, the controllers' parameters, the
world; every input file by its content, not its path) together with the code's fingerprint
(``code_fingerprint``: the source and the versions of the dependencies that decide results,
SUMO's, the solvers' and the numerics'). So a case is the same on every machine with those
versions and whatever the spelling of the spec; and after a changed default, a changed input
file, changed code or another version of SUMO or a solver, a resumed sweep finds no finished
case of that id and runs it again: old results are never relabelled.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, is_dataclass
from typing import Any

from controllers.platoon import PlatoonParams
from outputs.names import CASES_DIR
from outputs.writing import jsonable
from platoon_traci.cycle import InputError
from platoon_traci.options import (
    Resolved,
    RunOptions,
    controllers_of,
    resolve,
    run_argument_parser,
)
from platoon_traci.provenance import code_fingerprint, file_digest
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
    """A hash of the resolved run and the code's fingerprint (``resolved_id``)."""
    argv: tuple[str, ...]
    """`platoon run` arguments, without ``--out`` and ``--quiet`` (the engine adds them)."""
    folder: str
    """Run folder relative to the sweep's folder, ``cases/<case_id>`` unless a study names it."""
    label: str = ""
    """Short description for progress lines and errors, e.g. ``strategy=idm, gap=10``."""


def _parser() -> argparse.ArgumentParser:
    return run_argument_parser()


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
        without = controllers_of(RunOptions.from_mapping({**vars(args), PARAM_DEST: None}))
        changed = {p: _canonical(v) for p, v in assignments.items() if _field(without, p) != v}
        if changed:
            options[PARAM_DEST] = dict(sorted(changed.items()))
    return options


def _field(obj: Any, path: str) -> Any:
    for name in path.split("."):
        obj = getattr(obj, name)
    return obj


PATH_FIELDS = ("cycle_path", "network_path", "traffic_paths", "additional_paths", "sumocfg_path")
"""``ScenarioParams`` fields that name input files: identified by their content."""


def _identity(value: Any) -> Any:
    """A dataclass tree as plain data, for hashing."""
    if is_dataclass(value):
        return {f.name: _identity(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, (list, tuple)):
        return [_identity(v) for v in value]
    return value


def resolved_identity(resolved: Resolved) -> dict[str, Any]:
    """What a run computes from, as plain data: the resolved scenario (input files by their
    content), the controllers' parameters, the world and the code's fingerprint (with the
    dependencies' versions)."""
    scenario = _identity(resolved.scenario)
    for name in PATH_FIELDS:
        value = scenario[name]
        scenario[name] = (
            [file_digest(v) for v in value] if isinstance(value, list) else file_digest(value)
        )
    return {
        "scenario": scenario,
        "controllers": _identity(resolved.controllers),
        "world": resolved.world,
        "code": code_fingerprint(),
    }


def resolved_id(resolved: Resolved) -> str:
    """The case id: a hash of ``resolved_identity`` (see the module docstring)."""
    text = json.dumps(jsonable(resolved_identity(resolved)), sort_keys=True, separators=(",", ":"))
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


def check_run_args(args: argparse.Namespace) -> Resolved:
    """The run, resolved as `platoon run` resolves it, after the checks that need no
    simulation; ``InputError`` otherwise."""
    for dest, why in ENGINE_DESTS.items():
        action = run_actions().get(dest)
        if action is not None and getattr(args, dest, action.default) != action.default:
            raise InputError(f"{option_name(dest)}: {why}")
    return resolve(RunOptions.from_namespace(args))


def run_inputs(case: Case) -> tuple[ScenarioParams, PlatoonParams]:
    """The scenario and the controllers' parameters a case runs with."""
    resolved = check_run_args(parse_run_args(case.argv))
    return resolved.scenario, resolved.controllers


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
    resolved = check_run_args(args)
    canonical = options_of(args)
    identifier = resolved_id(resolved)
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
