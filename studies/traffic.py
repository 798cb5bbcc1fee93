"""The traffic study (`platoon traffic`): eco-traffic against every baseline in real traffic.

For each road (the shipped motorway on US06, the arterial on UDDS, the hilly road on US06 with
the traffic of ``sumo_scenarios/hilly/traffic.rou.xml``) and seed, every strategy runs with the
roads' defaults (the time-gap policy, the road safe-gap model, the road predictor). With
``ablations`` eco-traffic also runs with each of its additions off (``ABLATIONS``): the evidence
that each one is kept. The report (``analysis.traffic_report``) pairs the runs by seed;
``--docs`` publishes it as docs/traffic.md.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from controllers.platoon import ECO_TRAFFIC as CANDIDATE
from platoon_sweep.cases import Case, make_case
from platoon_sweep.engine import Engine
from platoon_traci.cycle import InputError
from studies.publish import generated_stamp
from studies.run import Echo, report_here_and_in_docs, run_cases
from studies.specs import (
    TRAFFIC_SEEDS,
    TRAFFIC_STRATEGIES,
    Variant,
    refuse_own_options,
    with_option,
)
from sumo_scenarios import paths

if TYPE_CHECKING:  # analysis (matplotlib) is imported by the functions that need it
    from analysis.traffic_report import TrafficRun


@dataclass(frozen=True)
class TrafficScenario:
    """A shipped scenario of the study, the cycle its HDV drives and the traffic it adds."""

    name: str
    cycle: str
    traffic: tuple[str, ...] = ()
    """Route files given as ``--traffic`` (empty: the scenario's own)."""


HILLY_TRAFFIC = str(paths.scenario_dir("hilly") / "traffic.rou.xml")
"""The hilly road's traffic (``sumo_scenarios/hilly/make_demand.py``): the scenario itself has
none, and seeds without traffic would all drive the same."""
SCENARIOS = (
    TrafficScenario("motorway", "us06"),
    TrafficScenario("arterial", "udds"),
    TrafficScenario("hilly", "us06", (HILLY_TRAFFIC,)),
)
"""The roads of the study, by name."""
STRATEGIES = TRAFFIC_STRATEGIES
SEEDS = TRAFFIC_SEEDS
ABLATIONS = (
    Variant(f"{CANDIDATE}-narrow", CANDIDATE, (("eco_traffic.band_time_gap_s", 0.0),)),
    Variant(f"{CANDIDATE}-no-gap-charge", CANDIDATE, (("eco_traffic.terminal_gap_weight", 0.0),)),
    Variant(f"{CANDIDATE}-no-ramp", CANDIDATE, (("eco_traffic.cut_in_ramp", False),)),
)
"""eco-traffic with one addition off: eq. 14's band at every speed; no charge on the gap left at
the horizon's end; followers that aim at the new gap at once at a cut-in and a cut-out."""


def parse_scenarios(text: str | None) -> tuple[TrafficScenario, ...]:
    """``--scenarios``: a comma-separated subset of the study's roads (None: all)."""
    if text is None:
        return SCENARIOS
    by_name = {s.name: s for s in SCENARIOS}
    chosen = [item.strip() for item in text.split(",")]
    for name in chosen:
        if name not in by_name:
            raise InputError(
                f"--scenarios: unknown road {name!r}; choose from {', '.join(by_name)}"
            )
    if len(set(chosen)) != len(chosen):
        raise InputError(f"--scenarios: a road is repeated in {text!r}")
    return tuple(by_name[name] for name in chosen)


def require_candidate(strategies: Sequence[str]) -> None:
    """``InputError`` unless eco-traffic is among ``strategies``: the study compares it."""
    if CANDIDATE not in strategies:
        raise InputError(f"--strategies: the traffic study compares {CANDIDATE}; include it")


def traffic_variants(strategies: Sequence[str], ablations: bool) -> list[Variant]:
    """The study's runs per road and seed: each strategy, and with ``ablations`` eco-traffic's
    ablations right after it."""
    variants = []
    for strategy in strategies:
        variants.append(Variant(strategy, strategy))
        if strategy == CANDIDATE and ablations:
            variants.extend(ABLATIONS)
    return variants


def traffic_cases(
    base: Mapping[str, Any],
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
    scenarios: Sequence[TrafficScenario] = SCENARIOS,
    ablations: bool = False,
) -> list[tuple[TrafficRun, Case]]:
    """Every road x seed x variant, into ``<scenario>/seed<seed>/<variant>``. ``base`` may not
    set what the study chooses itself."""
    from analysis.traffic_report import TrafficRun

    refuse_own_options(
        base,
        (
            ("scenario", "--scenarios"),
            ("net", "--net"),
            ("sumocfg", "--sumocfg"),
            ("cycle", "--cycle"),
            ("seed", "--seeds"),
            ("traffic", "--traffic"),
            ("strategy", "--strategies"),
        ),
        "traffic",
        "the study runs every strategy on the motorway, the arterial and the hilly road",
    )
    out = []
    for scenario in scenarios:
        for seed in seeds:
            for variant in traffic_variants(strategies, ablations):
                options = with_option(base, "scenario", scenario.name)
                options = with_option(options, "cycle", scenario.cycle)
                options = with_option(options, "seed", seed)
                options = with_option(options, "strategy", variant.strategy)
                if scenario.traffic:
                    options = with_option(options, "traffic", scenario.traffic)
                for dest, value in variant.options:
                    options = with_option(options, dest, value)
                folder = f"{scenario.name}/seed{seed}/{variant.name}"
                run = TrafficRun(scenario.name, seed, variant.name, folder)
                out.append((run, make_case(options, folder, folder)))
    return out


NOTES = """For each road and seed every strategy runs in the same traffic with the roads' defaults
(the time-gap policy, the road safe-gap model, the `v2v` predictor; docs/choices.md): the shipped
motorway on US06, the arterial on UDDS (11 fixed-time lights), and the hilly road on US06 with
cars and lorries (`sumo_scenarios/hilly/traffic.rou.xml`; the scenario itself has no traffic).
eco-traffic is eco's Eco-NMPC leader whose gap band behind vehicles widens with its speed (8 s
of it above eq. 14's 40 m), with the gap left at its horizon's end charged the fuel of driving
it, and eco's DMPC followers that ramp their gap at cut-ins and cut-outs (docs/choices.md,
Eco-traffic). ACC and CACC are SUMO's models, which know neither the grade nor the engine's
power limit. With `--ablations` eco-traffic also runs with each addition off (`narrow`: eq. 14's
band at every speed; `no-gap-charge`; `no-ramp`).
"""


def traffic_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
    scenarios: Sequence[TrafficScenario] = SCENARIOS,
    ablations: bool = False,
) -> list[Path]:
    """Run the cases into ``out_dir``, write ``out_dir/traffic.md`` with its tables and figure,
    and with ``docs_dir`` publish them there as ``traffic.md`` and ``figures/traffic/``."""
    from analysis.traffic_report import build_traffic_report

    require_candidate(strategies)
    cases = traffic_cases(base, strategies, seeds, scenarios, ablations)
    run_cases(engine, [case for _, case in cases], out_dir, echo)
    runs = [run for run, _ in cases]
    stamp = generated_stamp(command)

    def build(report_dir: Path, figures: str) -> Path:
        return build_traffic_report(runs, out_dir, report_dir, figures, stamp, NOTES)

    return report_here_and_in_docs(build, out_dir, docs_dir, "traffic")
