"""The safety study (`platoon safety`): the platoon's margins on real roads before and after the
safe-gap model, the spacing policy and the signal handling of issue 23.

For each scenario (the shipped motorway on US06, the arterial on UDDS) and seed, each strategy
with a controlled leader (eco, eco-plus, dmpc) runs twice: ``before``, with the paper's
laboratory on these roads (``--safety-model paper --spacing constant``: the constant 5 m
spacing, a safety layer that reacts one step late and keeps 0.5 m, no safe gap in the plans,
SUMO stopping the trucks at red lights), and ``after``, with the roads' defaults. The report
(``analysis.safety_report``) reads the runs' summaries; ``--docs`` publishes it as
docs/safety.md.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from analysis.safety_report import SafetyRun, build_safety_report
from platoon_sweep.cases import Case, make_case
from platoon_sweep.engine import Engine
from studies.publish import generated_stamp
from studies.run import Echo, report_here_and_in_docs, run_cases
from studies.specs import SAFETY_SEEDS, SAFETY_STRATEGIES, refuse_own_options, with_option


@dataclass(frozen=True)
class SafetyScenario:
    """A shipped scenario of the study and the cycle its HDV drives."""

    name: str
    cycle: str


SCENARIOS = (SafetyScenario("motorway", "us06"), SafetyScenario("arterial", "udds"))
"""The roads of the study, each with the cycle it is driven on."""
STRATEGIES = SAFETY_STRATEGIES
SEEDS = SAFETY_SEEDS
MODELS: dict[str, tuple[tuple[str, Any], ...]] = {
    "before": (("safety_model", "paper"), ("spacing", "constant")),
    "after": (),
}
"""The two settings compared, as `platoon run` options: the paper's laboratory on these roads,
and the roads' defaults."""


def safety_cases(
    base: Mapping[str, Any],
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
    scenarios: Sequence[SafetyScenario] = SCENARIOS,
) -> list[tuple[SafetyRun, Case]]:
    """Every scenario x seed x strategy x model, into ``<scenario>/seed<seed>/<strategy>/<model>``.

    ``base`` may not set what the study chooses itself."""
    refuse_own_options(
        base,
        (
            ("scenario", "--scenario"),
            ("net", "--net"),
            ("sumocfg", "--sumocfg"),
            ("cycle", "--cycle"),
            ("seed", "--seeds"),
            ("safety_model", "--safety-model"),
            ("spacing", "--spacing"),
        ),
        "safety",
        "the study compares the motorway and the arterial, each before and after the road model",
    )
    out = []
    for scenario in scenarios:
        for seed in seeds:
            for strategy in strategies:
                for model, settings in MODELS.items():
                    options = with_option(base, "scenario", scenario.name)
                    options = with_option(options, "cycle", scenario.cycle)
                    options = with_option(options, "seed", seed)
                    options = with_option(options, "strategy", strategy)
                    for dest, value in settings:
                        options = with_option(options, dest, value)
                    folder = f"{scenario.name}/seed{seed}/{strategy}/{model}"
                    run = SafetyRun(scenario.name, seed, strategy, model, folder)
                    out.append((run, make_case(options, folder, folder)))
    return out


def safety_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
) -> list[Path]:
    """Run the cases into ``out_dir``, write ``out_dir/safety.md`` with its tables and figure,
    and with ``docs_dir`` publish them there as ``safety.md`` and ``figures/safety/``."""
    cases = safety_cases(base, strategies, seeds)
    run_cases(engine, [case for _, case in cases], out_dir, echo)
    runs = [run for run, _ in cases]
    stamp = generated_stamp(command)

    def build(report_dir: Path, figures: str) -> Path:
        return build_safety_report(runs, out_dir, report_dir, figures, stamp)

    return report_here_and_in_docs(build, out_dir, docs_dir, "safety")
