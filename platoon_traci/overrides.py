"""``--param SECTION.FIELD=VALUE``: set any field of the controllers' parameter dataclasses.

The sections are the fields of ``PlatoonParams`` (``vehicle``, ``fuel``, ``eco``, ``dmpc``,
``idm``); a field that is itself a dataclass takes one more dot (``eco.limits.u_max_mps2``). The
value is parsed by the field's annotated type (float, int, bool, str, a tuple as comma-separated
items), and the dataclasses' own ``__post_init__`` checks the result, so every parameter a
researcher may want to sweep is reachable without a dedicated option.
"""

from __future__ import annotations

import difflib
import math
import types
from collections.abc import Iterable
from dataclasses import fields, is_dataclass, replace
from typing import Any, Union, get_args, get_origin, get_type_hints

from controllers.platoon import PlatoonParams
from platoon_traci.cycle import InputError

NOT_INPUTS = {
    "idm.desired_speed_mps": "set by every run to the drive cycle's maximum speed (Section IV.A)",
}
"""Fields a run derives itself: overriding them would be silently undone."""

_TRUE = {"true", "1", "yes", "on"}
_FALSE = {"false", "0", "no", "off"}


def _field_types(cls: type) -> dict[str, Any]:
    hints = get_type_hints(cls)
    return {f.name: hints[f.name] for f in fields(cls)}


def _leaf_type(path: str) -> Any:
    """The annotated type of the field at dotted ``path`` below ``PlatoonParams``."""
    cls: Any = PlatoonParams
    parts = path.split(".")
    for depth, name in enumerate(parts):
        known = _field_types(cls)
        if name not in known:
            where = ".".join(parts[:depth]) or "the section"
            close = difflib.get_close_matches(name, known, n=3)
            hint = (
                f"; did you mean {' or '.join(close)}?" if close else f"; one of {', '.join(known)}"
            )
            raise InputError(f"{path}: {where} has no field {name!r}{hint}")
        cls = known[name]
        if depth < len(parts) - 1 and not is_dataclass(cls):
            raise InputError(f"{path}: {'.'.join(parts[: depth + 1])} is not a group")
    if is_dataclass(cls):
        names = ", ".join(f.name for f in fields(cls))
        raise InputError(f"{path}: a group of parameters; set one of its fields ({names})")
    return cls


def _parse(text: str, kind: Any, path: str) -> Any:
    origin = get_origin(kind)
    if origin in (Union, types.UnionType):
        options = [a for a in get_args(kind) if a is not type(None)]
        if text.strip().lower() == "none" and len(options) < len(get_args(kind)):
            return None
        return _parse(text, options[0], path) if len(options) == 1 else text
    if origin is tuple:
        items = [item.strip() for item in text.split(",")]
        args = get_args(kind)
        if len(args) == 2 and args[1] is Ellipsis:
            if not text.strip():
                return ()  # an empty list, as format_value writes it
            return tuple(_parse(item, args[0], path) for item in items)
        if len(items) != len(args):
            raise InputError(f"{path}: needs {len(args)} comma-separated values, got {text!r}")
        return tuple(_parse(item, a, path) for item, a in zip(items, args, strict=True))
    text = text.strip()
    if kind is bool:
        if text.lower() in _TRUE | _FALSE:
            return text.lower() in _TRUE
        raise InputError(f"{path}: {text!r} is not true or false")
    if kind is int:
        try:
            return int(text)
        except ValueError:
            raise InputError(f"{path}: {text!r} is not an integer") from None
    if kind is float:
        try:
            value = float(text)
        except ValueError:
            raise InputError(f"{path}: {text!r} is not a number") from None
        if math.isnan(value):
            raise InputError(f"{path}: NaN is not a value")
        return value
    if kind is str:
        return text
    raise InputError(f"{path}: fields of type {kind} cannot be set from the command line")


def parse_assignment(text: str) -> tuple[str, Any]:
    """``"fuel.rolling_lambda0=1.0"`` -> ``("fuel.rolling_lambda0", 1.0)``, typed by the field.

    Raises
    ------
    InputError
        On a malformed assignment, an unknown field, a group, a derived field or a value that
        does not parse as the field's type.
    """
    path, sep, value = text.partition("=")
    path = path.strip()
    if not sep or not path or "." not in path:
        raise InputError(
            f"expected SECTION.FIELD=VALUE (e.g. fuel.rolling_lambda0=1.0), got {text!r}"
        )
    if path in NOT_INPUTS:
        raise InputError(f"{path}: {NOT_INPUTS[path]}, not an input")
    return path, _parse(value, _leaf_type(path), path)


def _apply(obj: Any, tree: dict[str, Any], prefix: str) -> Any:
    changes = {
        name: _apply(getattr(obj, name), value, f"{prefix}{name}.")
        if isinstance(value, dict)
        else value
        for name, value in tree.items()
    }
    try:
        return replace(obj, **changes)
    except ValueError as exc:
        given = ", ".join(f"{prefix}{name}" for name in tree)
        raise InputError(f"--param {given}: {exc}") from None


def apply_assignments(
    params: PlatoonParams, assignments: Iterable[tuple[str, Any]]
) -> PlatoonParams:
    """``params`` with each ``(path, value)`` of ``parse_assignment`` set; a later assignment of
    the same path wins. The dataclasses' checks run once, on the final values."""
    tree: dict[str, Any] = {}
    for path, value in assignments:
        *groups, leaf = path.split(".")
        node = tree
        for name in groups:
            node = node.setdefault(name, {})
        node[leaf] = value
    return _apply(params, tree, "") if tree else params
