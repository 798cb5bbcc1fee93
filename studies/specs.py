"""The paper's studies as sweep cases (Section IV), run by the sweep engine.

- ``compare_cases``: the strategies to compare on one scenario (Tables III-V, Fig. 3-4), into
  ``<strategy>/``; by default every registered strategy (``default_strategies``).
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
from pathlib import Path
from typing import Any

from analysis import paper
from controllers.platoon import STRATEGIES, PlatoonParams
from platoon_sweep.cases import PARAM_DEST, Case, make_case, run_inputs
from platoon_traci.cycle import InputError
from platoon_traci.scenario import SUMO_DRIVEN, SUMO_STRATEGY, ScenarioParams

COMPARE_STRATEGIES = paper.STRATEGIES
"""The paper's strategies, in its order (eco, dmpc, idm): those ``sensitivity`` runs."""
IDEAL_WORLD = "ideal"
"""The `run` world without SUMO, where the SUMO-driven strategies cannot run."""


def registered_strategies() -> tuple[str, ...]:
    """Every strategy `platoon run` knows but ``sumo`` (SUMO's Krauss, the timing floor): the
    paper's three first, then the other controller strategies (``controllers.platoon.
    STRATEGIES``, e.g. eco-plus), then the SUMO-driven ones (``SUMO_DRIVEN``: acc, cacc)."""
    others = [s for s in STRATEGIES if s not in COMPARE_STRATEGIES]
    driven = [s for s in SUMO_DRIVEN if s != SUMO_STRATEGY]
    return (*[s for s in COMPARE_STRATEGIES if s in STRATEGIES], *others, *driven)


def default_strategies(world: str = "sumo") -> tuple[str, ...]:
    """The strategies a comparison runs by default: ``registered_strategies``, without the
    SUMO-driven ones on the ideal road."""
    return tuple(s for s in registered_strategies() if world != IDEAL_WORLD or s not in SUMO_DRIVEN)


def check_strategies(strategies: Iterable[str], world: str = "sumo") -> tuple[str, ...]:
    """``strategies`` if each is a `run` strategy, distinct and able to run in ``world``;
    ``InputError`` otherwise."""
    chosen = tuple(strategies)
    known = (*STRATEGIES, *SUMO_DRIVEN)
    if not chosen:
        raise InputError("--strategies needs at least one strategy")
    for strategy in chosen:
        if strategy not in known:
            raise InputError(
                f"--strategies: unknown strategy {strategy!r}; choose from {', '.join(known)}"
            )
        if world == IDEAL_WORLD and strategy in SUMO_DRIVEN:
            raise InputError(
                f"--strategies: {strategy!r} is driven by SUMO and needs the SUMO world "
                "(--world sumo)"
            )
    if len(set(chosen)) != len(chosen):
        raise InputError(f"--strategies: a strategy is repeated in {', '.join(chosen)}")
    return chosen


def parse_strategies(text: str | None, world: str = "sumo") -> tuple[str, ...]:
    """``"eco,acc"`` -> ("eco", "acc"), checked (``check_strategies``); None: the defaults."""
    if text is None:
        return default_strategies(world)
    return check_strategies((item.strip() for item in text.split(",")), world)


SWEEP_STRATEGY = "eco"
"""Fig. 2 sweeps the desired gap under Eco-DMPC."""
DEFAULT_GAPS_M = (3.0, 5.0, 8.0, 10.0, 15.0, 20.0)
"""Desired gaps d_s of the Fig. 2 sweep [m]."""
BASELINE_DIR = "baseline"
"""Sensitivity sub-folder of the runs with every parameter at its base value."""

Options = Mapping[str, Any]


def refuse_own_options(
    base: Options, owned: Sequence[tuple[str, str]], study: str, why: str
) -> None:
    """``InputError`` (one line) when ``base`` sets an option the study sets itself: ``owned``
    lists (dest, option) pairs, ``why`` says what the study does with them."""
    for dest, option in owned:
        if dest in base:
            raise InputError(f"`platoon {study}` sets {option} itself ({why})")


def with_option(options: Options, dest: str, value: Any) -> dict[str, Any]:
    """``options`` with a `run` option set, or a ``--param`` path when ``dest`` has a dot."""
    changed = dict(options)
    if "." in dest:
        changed[PARAM_DEST] = {**changed.get(PARAM_DEST, {}), dest: value}
    else:
        changed[dest] = value
    return changed


def compare_cases(
    base: Options,
    folder: str = "",
    label: str = "",
    strategies: Sequence[str] = COMPARE_STRATEGIES,
) -> list[Case]:
    """``strategies`` with the same options, into ``<folder>/<strategy>``."""
    return [
        make_case(
            with_option(base, "strategy", strategy),
            f"{folder}/{strategy}" if folder else strategy,
            f"{label}/{strategy}" if label else strategy,
        )
        for strategy in strategies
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


@dataclass(frozen=True)
class Variant:
    """A run of a scenario study: a strategy, possibly with other `run` options."""

    name: str
    """Its key in the report and its folder: the strategy, or e.g. ``eco-no-preview``."""
    strategy: str
    """The `run` strategy."""
    options: tuple[tuple[str, Any], ...] = ()
    """Further `run` options (dest, value) that make the variant."""


NO_GRADE_PREVIEW = {
    strategy: Variant(f"{strategy}-no-preview", strategy, (("no_grade_preview", True),))
    for strategy in ("eco", "eco-plus")
}
"""The variant of each strategy with an Eco-NMPC leader whose leader assumes the grade under it
holds (``--no-grade-preview``), by strategy."""


FIRST_SEED = 42
"""The studies' first SUMO seed: their default seeds, and the count form of ``--seeds``, start
here."""
TRAFFIC_SEED_COUNT = 10
"""Default number of seeds of a study in traffic: each seed is other traffic, and the savings'
confidence intervals (Student's t over the paired seeds) narrow with their number."""


def seed_range(count: int, first: int = FIRST_SEED) -> tuple[int, ...]:
    """``count`` consecutive SUMO seeds from ``first`` on: (42, 43, ...)."""
    return tuple(range(first, first + count))


@dataclass(frozen=True)
class ScenarioStudy:
    """Strategies compared on one shipped scenario, for drive cycles and seeds (a grid)."""

    name: str
    """The command (`platoon <name>`) and the published report ``<docs>/<name>.md``."""
    scenario: str
    """The shipped scenario it runs unless the user gives ``--scenario``, ``--net`` or
    ``--sumocfg``."""
    cycles: tuple[str, ...]
    """Default drive cycles (shipped names or CSV files)."""
    seeds: tuple[int, ...]
    """Default SUMO seeds (the background traffic); the count form of ``--seeds`` starts at
    the first."""
    grade_preview_variant: bool
    """Add Eco-DMPC without the grade preview beside Eco-DMPC."""
    sections: tuple[str, ...]
    """Optional report sections (``analysis.study_spec.SECTIONS``)."""
    title: str
    """The report's heading."""
    about: str
    """Why the study exists and what to read in it (the report's first paragraph)."""


SCENARIO_STUDIES: dict[str, ScenarioStudy] = {
    "motorway": ScenarioStudy(
        "motorway",
        "motorway",
        ("us06",),
        seed_range(TRAFFIC_SEED_COUNT),
        grade_preview_variant=False,
        sections=("traffic",),
        title="The strategies on the motorway, in traffic",
        about="Issue 8's shipped motorway (`sumo_scenarios/motorway/README.md`): 17 km with "
        "on-ramps merging into the platoon's lane, a lane drop, a lane gain and an exit, "
        "300-480 cars and trucks in every lane. Traffic holds the HDV back where it must and "
        "cuts in between the trucks, differently with every seed, so the trucks of two runs do "
        "not drive the same distance: compare the fuel per 100 km beside the litres, and the "
        "spread over the seeds. The trucks keep the real roads' defaults: the time-gap policy "
        "and the road safe-gap model (docs/choices.md); docs/safety.md compares them with the "
        "paper's laboratory on this road.",
    ),
    "hills": ScenarioStudy(
        "hills",
        "hilly",
        ("us06", "hwfet"),
        (FIRST_SEED,),  # no traffic: every seed drives the same
        grade_preview_variant=True,
        sections=("route",),
        title="The strategies on hills, with and without grade preview",
        about="Issue 9's hilly road: 18 km over three hills, grades from -3 % to +4 %, no "
        "traffic, the trucks limited to 343 kW. Two drive cycles: US06, the paper's, whose "
        "accelerations the loaded trucks cannot follow uphill, and HWFET, a highway cycle they "
        "can nearly follow. Eco-DMPC and Eco-DMPC+ run with the grade preview (their leader "
        "reads the road ahead over its horizon) and without it (`--no-grade-preview`: it "
        "assumes the grade under it holds). The trucks keep the real roads' defaults: the "
        "time-gap policy and the road safe-gap model (docs/choices.md).",
    ),
}
"""The scenario studies by command name."""


def study_variants(study: ScenarioStudy, strategies: Sequence[str]) -> list[Variant]:
    """The study's runs per cycle and seed: each strategy, and, when the study has the
    grade-preview variants, each Eco-NMPC leader's strategy without the grade preview right
    after it."""
    variants = []
    for strategy in strategies:
        variants.append(Variant(strategy, strategy))
        if strategy in NO_GRADE_PREVIEW and study.grade_preview_variant:
            variants.append(NO_GRADE_PREVIEW[strategy])
    return variants


def cycle_name(cycle: str) -> str:
    """A cycle's name in folders and reports: the shipped name, or the CSV file's stem."""
    from sumo_scenarios.paths import CYCLES

    return cycle if cycle in CYCLES else Path(cycle).stem


def parse_seeds(text: str, first: int = FIRST_SEED) -> tuple[int, ...]:
    """``--seeds``: a count, ``"3"`` -> (first, first + 1, first + 2) (``seed_range``), or a
    comma-separated list of distinct integers, ``"42,44"`` -> (42, 44), a trailing comma
    allowed (one seed: ``"42,"`` -> (42,)); else ``InputError``."""
    stripped = text.strip()
    if stripped and "," not in stripped:
        try:
            count = int(stripped)
        except ValueError:
            raise InputError(
                f"--seeds must be a count of seeds (e.g. 10) or a comma-separated list of "
                f"seeds (e.g. 42,43; one seed: 42,); got {text!r}"
            ) from None
        if count < 1:
            raise InputError(
                f"--seeds: a count of seeds must be at least 1, got {count} (one seed is a "
                "list with a comma, e.g. 42,)"
            )
        return seed_range(count, first)
    items = [item.strip() for item in stripped.removesuffix(",").split(",")]
    if any(not item for item in items):
        raise InputError(
            f"--seeds must be a count of seeds (e.g. 10) or a comma-separated list of seeds "
            f"(e.g. 42,43; one seed: 42,); got {text!r}"
        )
    try:
        seeds = tuple(int(item) for item in items)
    except ValueError:
        raise InputError(f"--seeds: not an integer in {text!r}") from None
    if len(set(seeds)) != len(seeds):
        raise InputError(f"--seeds: a seed is repeated in {text!r}")
    return seeds


def parse_cycles(text: str) -> tuple[str, ...]:
    """``"us06,hwfet"`` -> ("us06", "hwfet"): shipped names or CSV files, distinct by name."""
    items = tuple(item.strip() for item in text.split(","))
    if not text.strip() or any(not item for item in items):
        raise InputError(f"--cycles must be a comma-separated list of cycles; got {text!r}")
    names = [cycle_name(c) for c in items]
    if len(set(names)) != len(names):
        raise InputError(f"--cycles: two cycles share the name in {text!r}")
    return items


@dataclass(frozen=True)
class StudyCase:
    """One run of a scenario study and where it sits in the study's grid."""

    cycle: str
    """The cycle's name (``cycle_name``)."""
    seed: int
    variant: Variant
    case: Case


def scenario_study_cases(
    base: Options,
    study: ScenarioStudy,
    strategies: Sequence[str],
    cycles: Sequence[str],
    seeds: Sequence[int],
) -> list[StudyCase]:
    """Every cycle x seed x variant, into ``<cycle>/seed<seed>/<variant>``, checked.

    ``base`` may not set what the study varies itself: the cycle, the seed, and with the
    grade-preview variant the preview."""
    for dest, option in (("cycle", "--cycles"), ("seed", "--seeds")):
        if dest in base:
            raise InputError(f"`platoon {study.name}` takes {option}, not --{dest}")
    if study.grade_preview_variant and base.get("no_grade_preview"):
        raise InputError(
            f"`platoon {study.name}` runs Eco-DMPC with and without the grade preview itself; "
            "drop --no-grade-preview"
        )
    chosen = dict(base)
    if not any(k in chosen for k in ("scenario", "net", "sumocfg")):
        chosen["scenario"] = study.scenario
    out = []
    for cycle in cycles:
        name = cycle_name(cycle)
        for seed in seeds:
            for variant in study_variants(study, strategies):
                options = with_option(with_option(chosen, "cycle", cycle), "seed", seed)
                options = with_option(options, "strategy", variant.strategy)
                for dest, value in variant.options:
                    options = with_option(options, dest, value)
                folder = f"{name}/seed{seed}/{variant.name}"
                out.append(StudyCase(name, seed, variant, make_case(options, folder, folder)))
    return out


TRAFFIC_STRATEGIES = ("eco-traffic", "idm", "dmpc", "acc", "cacc", "eco", "eco-plus")
"""`platoon traffic`'s default strategies: eco-traffic first, then every baseline the issue
names."""
TRAFFIC_SEEDS = seed_range(TRAFFIC_SEED_COUNT)
"""`platoon traffic`'s default SUMO seeds."""
SAFETY_STRATEGIES = ("eco", "eco-plus", "dmpc")
"""What `platoon safety` compares: the strategies whose leader and followers are the project's
controllers."""
SAFETY_SEEDS = seed_range(TRAFFIC_SEED_COUNT)
"""`platoon safety`'s default SUMO seeds (the traffic of the motorway and the arterial)."""
PREDICTOR_SEEDS = seed_range(TRAFFIC_SEED_COUNT)
"""`platoon predictors`' default SUMO seeds (the traffic of the motorway and the arterial)."""
FAULT_HIGHWAY_SEEDS = (FIRST_SEED,)
"""`platoon faults`' default seeds on the paper's highway: its platoon lane is reserved, so no
traffic reaches the trucks and the seed only redraws the V2V losses and the sensor noise."""
FAULT_TRAFFIC_SEEDS = seed_range(TRAFFIC_SEED_COUNT)
"""`platoon faults`' default seeds on any other scenario or an own network (``--net``,
``--sumocfg``): each seed is other traffic."""
