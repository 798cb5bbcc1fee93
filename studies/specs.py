"""The paper's studies as sweep cases (Section IV), run by the sweep engine.

- ``compare_cases``: eco, dmpc and idm on one scenario (Tables III-V, Fig. 3-4), into
  ``<strategy>/``.
- ``sweep_gap_cases``: eco for each desired gap d_s (Fig. 2), into ``gap_<d_s>m/``.
- ``sensitivity_cases``: the three strategies as each parameter the paper leaves open moves, one
  at a time, into ``baseline/<strategy>/`` and ``<parameter>=<value>/<strategy>/``.

Each takes the base options (`platoon run` options by dest, as ``cases.options_of`` gives them
from the study's command line) and names its run folders itself, so its outputs keep the layout
they had before the engine.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from analysis import paper
from controllers.platoon import PlatoonParams
from platoon_traci.cases import PARAM_DEST, Case, make_case, run_inputs
from platoon_traci.cycle import InputError
from platoon_traci.scenario import ScenarioParams

COMPARE_STRATEGIES = paper.STRATEGIES
"""Strategies of ``compare`` and ``sensitivity``, in the paper's order: eco, dmpc, idm."""
SWEEP_STRATEGY = "eco"
"""Fig. 2 sweeps the desired gap under Eco-DMPC."""
DEFAULT_GAPS_M = (3.0, 5.0, 8.0, 10.0, 15.0, 20.0)
"""Desired gaps d_s of the Fig. 2 sweep [m]."""
BASELINE_DIR = "baseline"
"""Sensitivity sub-folder of the runs with every parameter at its base value."""

Options = Mapping[str, Any]


def with_option(options: Options, dest: str, value: Any) -> dict[str, Any]:
    """``options`` with a `run` option set, or a ``--param`` path when ``dest`` has a dot."""
    changed = dict(options)
    if "." in dest:
        changed[PARAM_DEST] = {**changed.get(PARAM_DEST, {}), dest: value}
    else:
        changed[dest] = value
    return changed


def compare_cases(base: Options, folder: str = "", label: str = "") -> list[Case]:
    """eco, dmpc and idm with the same options, into ``<folder>/<strategy>``."""
    return [
        make_case(
            with_option(base, "strategy", strategy),
            f"{folder}/{strategy}" if folder else strategy,
            f"{label}/{strategy}" if label else strategy,
        )
        for strategy in COMPARE_STRATEGIES
    ]


def parse_gaps(text: str) -> tuple[float, ...]:
    """``"3,5,8"`` -> (3.0, 5.0, 8.0); finite, >= 0 and distinct, else ``InputError``."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise InputError(
            f"--gaps must be a comma-separated list of gaps in m, e.g. 3,5,8; got {text!r}"
        )
    gaps = []
    for item in items:
        try:
            gaps.append(float(item))
        except ValueError:
            raise InputError(f"--gaps: {item!r} is not a number (in {text!r})") from None
    return check_gaps(gaps)


def check_gaps(gaps: Iterable[float]) -> tuple[float, ...]:
    values = tuple(float(g) for g in gaps)
    if not values:
        raise InputError("--gaps needs at least one desired gap")
    for g in values:
        if not (math.isfinite(g) and g >= 0):
            raise InputError(f"--gaps: every desired gap must be a finite number >= 0 m, got {g:g}")
    if len(set(values)) != len(values):
        raise InputError(f"--gaps: repeated desired gap in {', '.join(f'{g:g}' for g in values)}")
    return values


def gap_folder(gap_m: float) -> str:
    return f"gap_{gap_m:g}m"


GAP_PATH = "dmpc.desired_gap_m"
"""d_s, set as a controller parameter so that it is the value the run uses."""


def sweep_gap_cases(base: Options, gaps: Iterable[float]) -> list[tuple[float, Case]]:
    """Fig. 2: (d_s, case) for each desired gap, Eco-DMPC, into ``gap_<d_s>m``.

    The followers start at rest at gap d_s (the scenario places them from
    ``DmpcParams.desired_gap_m``); the leader's initial gap to the HDV is the scenario's and does
    not change with d_s.
    """
    eco = with_option(base, "strategy", SWEEP_STRATEGY)
    return [
        (g, make_case(with_option(eco, GAP_PATH, g), gap_folder(g), f"d_s={g:g} m"))
        for g in check_gaps(gaps)
    ]


@dataclass(frozen=True)
class OpenParameter:
    """One parameter the paper leaves open, and the values the sensitivity study tries."""

    name: str
    """Name in ``sensitivity.csv``, with its unit suffix."""
    values: tuple[float, ...]
    """Values tried; the base value is always added."""
    option: str
    """The `run` option (dest) or ``--param`` path that sets it."""
    get: Callable[[ScenarioParams, PlatoonParams], float]
    """Its value in a run's inputs."""
    why: str
    """Where the values come from (shown in the report)."""


OPEN_PARAMETERS: tuple[OpenParameter, ...] = (
    OpenParameter(
        "tau_s",
        (0.3, 0.5, 0.8),
        "vehicle.tau_s",
        lambda s, p: p.vehicle.tau_s,
        "actuation lag of eq. 4, not given in the paper: a fast, a typical and a slow heavy truck",
    ),
    OpenParameter(
        "rolling_lambda0",
        (1.0, 1.25, 1.75),
        "fuel.rolling_lambda0",
        lambda s, p: p.fuel.rolling_lambda0,
        "road-surface factor lambda_0 of the VT-CPFM rolling resistance (lambda_1, lambda_2 = "
        "0.0328, 4.575, the radial-tyre constants, stay): 1.25 is the heavy-duty default, 1.75 "
        "the light-duty VT-CPFM default, 1.0 a smoother road",
    ),
    OpenParameter(
        "leader_initial_gap_m",
        (5.0, 15.0, 30.0),
        "leader_gap",
        lambda s, p: s.leader_initial_gap_m,
        "leader's gap to the HDV at rest at t = 0, not given in the paper: d_s, and two larger "
        "gaps inside the Eco-NMPC's 5-45 m band",
    ),
    OpenParameter(
        "step_length_s",
        (0.1, 0.2),
        "step_length",
        lambda s, p: s.step_length_s,
        "SUMO step (plant clock; the control period stays Ts = 1 s): how finely the lagged plant "
        "is integrated between control instants",
    ),
)
"""The sensitivity grid: each parameter moves alone, the others stay at their base values."""


@dataclass(frozen=True)
class SensitivityCell:
    """One setting of the sensitivity grid and its three cases, by strategy."""

    parameter: str
    value: float
    baseline: bool
    cases: dict[str, Case]


def value_folder(name: str, value: float) -> str:
    return f"{name}={value:g}"


def sensitivity_cases(
    base: Options, open_parameters: Sequence[OpenParameter] = OPEN_PARAMETERS
) -> tuple[list[Case], list[SensitivityCell]]:
    """The cases (the base setting once, then every other value of each parameter) and the grid
    cells that refer to them."""
    baseline = compare_cases(base, BASELINE_DIR, BASELINE_DIR)
    scenario, params = run_inputs(baseline[0])
    cases = list(baseline)
    by_strategy = dict(zip(COMPARE_STRATEGIES, baseline, strict=True))
    cells = []
    for parameter in open_parameters:
        base_value = parameter.get(scenario, params)
        for value in sorted(set(parameter.values) | {base_value}):
            if value == base_value:
                cells.append(SensitivityCell(parameter.name, value, True, by_strategy))
                continue
            folder = value_folder(parameter.name, value)
            varied = compare_cases(with_option(base, parameter.option, value), folder, folder)
            cases += varied
            strategies = dict(zip(COMPARE_STRATEGIES, varied, strict=True))
            cells.append(SensitivityCell(parameter.name, value, False, strategies))
    return cases, cells


def grid_notes(names: Iterable[str]) -> str:
    """Markdown list: the values tried for each open parameter in ``names``, and why."""
    lines = []
    for parameter in OPEN_PARAMETERS:
        if parameter.name in set(names):
            values = ", ".join(f"{v:g}" for v in parameter.values)
            lines.append(f"- `{parameter.name}` in {{{values}}}: {parameter.why}.")
    return ("Sensitivity grid:\n\n" + "\n".join(lines) + "\n") if lines else ""
