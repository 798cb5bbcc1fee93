"""The signals study (`platoon signals`, issue 36, "Signals ahead"): trucks that know the
lights' phases and timing (``--signals spat``) against the same trucks reactive to what a light
shows, SUMO's Krauss and the IDM, on the shipped arterial (11 fixed-time lights, 90 s cycle).

For each seed, two parts (``analysis.signals_report.VARIANTS``), into
``<part>/seed<seed>/<variant>/``:

- ``fleet`` (the headline): the demand's lorries as a fleet (``--platoon-vtypes lorry``),
  ``DURATION_S`` each: eco and eco-traffic, each reactive and with SPaT, eco-traffic without
  platoons and at the arterial's actuated lights, the IDM (reactive) and SUMO's Krauss, which
  reads no light of ours (`run` refuses ``--signals`` for it).
- ``one-platoon``: the one platoon behind the HDV on UDDS, eco-traffic reactive and with SPaT,
  over the whole cycle unless ``one_platoon_duration_s`` (``--no-one-platoon`` skips it).

The report (``analysis.signals_report``) pairs the runs by seed and judges the issue's goals;
``--docs`` publishes it as docs/signals.md. The CLI reads this module's defaults when it builds
its parser, so the analysis (matplotlib) is imported only by the functions that need it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from outputs.names import REPORT, SIGNALS_MD
from platoon_sweep.cases import Case, make_case
from platoon_traci.cycle import InputError
from studies.specs import TRAFFIC_SEED_COUNT, refuse_own_options, seed_range, with_option
from sumo_scenarios import paths

if TYPE_CHECKING:
    from analysis.signals_report import SignalsRun, SignalsVariant
    from platoon_sweep.engine import Engine
    from studies.run import Echo

SCENARIO = "arterial"
"""The shipped scenario every run drives."""
FLEET_VTYPES = "lorry"
"""The demand's vType whose vehicles are the fleet's trucks."""
CYCLE = "udds"
"""The drive cycle of the one platoon's HDV."""
SEEDS = seed_range(TRAFFIC_SEED_COUNT)
"""Default SUMO seeds (42 to 51): each is another draw of the traffic and the demand."""
DURATION_S = 900.0
"""Default simulated time of a fleet run [s]: ten of the lights' 90 s cycles."""
FULL_COMMAND = "platoon signals --out runs/signals --docs docs"
"""The study at its defaults, as the report of a reduced configuration names it."""
OWN_OPTIONS = (
    ("scenario", "--scenario"),
    ("net", "--net"),
    ("sumocfg", "--sumocfg"),
    ("strategy", "--strategy"),
    ("seed", "--seeds"),
    ("signals", "--signals"),
    ("platoon_vtypes", "--platoon-vtypes"),
    ("cycle", "--cycle"),
    ("no_platooning", "--no-platooning"),
    ("additional", "--additional"),
)
"""The `run` options (dest, option) the study sets itself."""
ACTUATED_PROGRAMS = paths.scenario_dir(SCENARIO) / "arterial.actuated.add.xml"
"""The arterial's actuated programs (``sumo_scenarios/arterial/make_network.py``)."""


def variant_options(variant: SignalsVariant) -> dict[str, Any]:
    """The `run` options that make a variant: its strategy, ``--signals`` where our
    controllers drive, and its part's kind of run (the fleet's vTypes, the HDV's cycle)."""
    from analysis.signals_report import FLEET

    options: dict[str, Any] = {"strategy": variant.strategy}
    if variant.signals is not None:
        options["signals"] = variant.signals
    if variant.part == FLEET:
        options["platoon_vtypes"] = FLEET_VTYPES
        if not variant.platooning:
            options["no_platooning"] = True
        if variant.actuated:
            options["additional"] = (str(ACTUATED_PROGRAMS),)
    else:
        options["cycle"] = CYCLE
    return options


def signals_cases(
    base: Mapping[str, Any],
    seeds: Sequence[int] = SEEDS,
    one_platoon: bool = True,
    one_platoon_duration_s: float | None = None,
) -> list[tuple[SignalsRun, Case]]:
    """Every seed x variant of the fleet and, with ``one_platoon``, of the one platoon, into
    ``<part>/seed<seed>/<variant>``, on the shipped arterial; ``base`` may not set what the
    study chooses itself. The fleet's runs last ``base``'s duration (default ``DURATION_S``); the
    one platoon's drop it for ``one_platoon_duration_s`` (None: the whole cycle)."""
    from analysis.signals_report import FLEET, FLEET_VARIANTS, ONE_PLATOON_VARIANTS, SignalsRun

    refuse_own_options(
        base,
        OWN_OPTIONS,
        "signals",
        "the study runs every variant on the shipped arterial for each seed",
    )
    if one_platoon_duration_s is not None and not (
        math.isfinite(one_platoon_duration_s) and one_platoon_duration_s > 0
    ):
        raise InputError(f"--one-platoon-duration must be > 0 s, got {one_platoon_duration_s:g}")
    fleet_base = {"duration": DURATION_S, **base}
    platoon_base = {k: v for k, v in base.items() if k != "duration"}
    if one_platoon_duration_s is not None:
        platoon_base["duration"] = one_platoon_duration_s
    parts = [(fleet_base, FLEET_VARIANTS)]
    if one_platoon:
        parts.append((platoon_base, ONE_PLATOON_VARIANTS))
    out = []
    for part_base, variants in parts:
        for seed in seeds:
            for variant in variants:
                options = with_option(part_base, "scenario", SCENARIO)
                options = with_option(options, "seed", seed)
                for dest, value in variant_options(variant).items():
                    options = with_option(options, dest, value)
                run = SignalsRun.of(variant.part, variant.name, seed)
                try:
                    case = make_case(options, run.folder, run.folder)
                except InputError as exc:
                    if variant.part == FLEET:
                        raise
                    raise InputError(
                        f"{exc} (in the one platoon's runs; --no-one-platoon runs the fleet only)"
                    ) from None
                out.append((run, case))
    return out


def reduced_note(
    seeds: Sequence[int],
    duration_s: float,
    one_platoon: bool,
    one_platoon_duration_s: float | None,
) -> str:
    """The report's warning when the study ran fewer seeds, shorter runs or fewer parts than
    its defaults ("" at the defaults): such a report checks the pipeline, it is no result."""
    differences = []
    if len(seeds) < len(SEEDS):
        differences.append(f"{len(seeds)} seeds, not {len(SEEDS)}")
    if duration_s < DURATION_S:
        differences.append(f"fleet runs of {duration_s:g} s, not {DURATION_S:g} s")
    if not one_platoon:
        differences.append("no one platoon")
    elif one_platoon_duration_s is not None:
        differences.append(f"one-platoon runs of {one_platoon_duration_s:g} s, not the cycle")
    if not differences:
        return ""
    return (
        f"> **Smoke run, not the study's result**: {', '.join(differences)}. It checks the "
        f"pipeline; `{FULL_COMMAND}` runs the study.\n"
    )


def signals_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    seeds: Sequence[int] = SEEDS,
    one_platoon: bool = True,
    one_platoon_duration_s: float | None = None,
) -> list[Path]:
    """Run the cases into ``out_dir``, write ``out_dir/report.md`` (and ``signals.csv``), and
    with ``docs_dir`` publish the report there as ``signals.md``."""
    from analysis.signals_report import build_signals_report
    from studies.publish import generated_stamp
    from studies.run import run_cases

    cases = signals_cases(base, seeds, one_platoon, one_platoon_duration_s)
    run_cases(engine, [case for _, case in cases], out_dir, echo)
    runs = [run for run, _ in cases]
    stamp = generated_stamp(command)
    duration_s = float(base.get("duration", DURATION_S))
    notes = reduced_note(seeds, duration_s, one_platoon, one_platoon_duration_s)
    written = [build_signals_report(runs, out_dir, out_dir, stamp, REPORT, notes)]
    if docs_dir is not None:
        written.append(build_signals_report(runs, out_dir, docs_dir, stamp, SIGNALS_MD, notes))
    return written
