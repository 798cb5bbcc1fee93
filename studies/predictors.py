"""The predictor study (`platoon predictors`): how the trucks' forecast of the vehicle ahead
decides their fuel, without the oracle of the paper.

Every predictor (``controllers.predictors.PREDICTORS``) x every strategy with a controlled
leader (eco, eco-plus, dmpc) on the paper's highway (US06; its lane is the platoon's, so the
seed changes nothing and one is run), the shipped motorway (US06) and the arterial (UDDS), the
last two over the seeds. The report (``analysis.predictors_report``) pairs the runs by seed;
``--docs`` publishes it as docs/predictors.md.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from analysis.predictors_report import PredictorRun, build_predictors_report
from controllers.predictors import PREDICTORS
from platoon_sweep.cases import Case, make_case
from platoon_sweep.engine import Engine
from studies.publish import generated_stamp
from studies.run import Echo, report_here_and_in_docs, run_cases
from studies.specs import PREDICTOR_SEEDS, SAFETY_STRATEGIES, refuse_own_options, with_option


@dataclass(frozen=True)
class PredictorScenario:
    """A shipped scenario of the study, the cycle its HDV drives, and whether its traffic
    depends on the seed."""

    name: str
    cycle: str
    seeded: bool


SCENARIOS = (
    PredictorScenario("highway", "us06", seeded=False),
    PredictorScenario("motorway", "us06", seeded=True),
    PredictorScenario("arterial", "udds", seeded=True),
)
STRATEGIES = SAFETY_STRATEGIES
"""The strategies whose leader forecasts the vehicle ahead: eco, eco-plus, dmpc."""
SEEDS = PREDICTOR_SEEDS
"""Default seeds of the scenarios in traffic."""


def predictor_cases(
    base: Mapping[str, Any],
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
    scenarios: Sequence[PredictorScenario] = SCENARIOS,
    predictors: Sequence[str] = PREDICTORS,
) -> list[tuple[PredictorRun, Case]]:
    """Every scenario x seed x strategy x predictor, into
    ``<scenario>/seed<seed>/<strategy>/<predictor>``; one seed (the first) where the traffic
    does not depend on it. ``base`` may not set what the study chooses itself."""
    refuse_own_options(
        base,
        (
            ("scenario", "--scenario"),
            ("net", "--net"),
            ("sumocfg", "--sumocfg"),
            ("cycle", "--cycle"),
            ("seed", "--seeds"),
            ("predictor", "--predictor"),
        ),
        "predictors",
        "the study runs every predictor on the paper's highway, the motorway and the arterial",
    )
    out = []
    for scenario in scenarios:
        for seed in seeds if scenario.seeded else seeds[:1]:
            for strategy in strategies:
                for predictor in predictors:
                    options = with_option(base, "scenario", scenario.name)
                    options = with_option(options, "cycle", scenario.cycle)
                    options = with_option(options, "seed", seed)
                    options = with_option(options, "strategy", strategy)
                    options = with_option(options, "predictor", predictor)
                    folder = f"{scenario.name}/seed{seed}/{strategy}/{predictor}"
                    run = PredictorRun(scenario.name, seed, strategy, predictor, folder)
                    out.append((run, make_case(options, folder, folder)))
    return out


def predictors_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    strategies: Sequence[str] = STRATEGIES,
    seeds: Sequence[int] = SEEDS,
) -> list[Path]:
    """Run the cases into ``out_dir``, write ``out_dir/predictors.md`` with its table and
    figure, and with ``docs_dir`` publish them there as ``predictors.md`` and
    ``figures/predictors/``."""
    cases = predictor_cases(base, strategies, seeds)
    run_cases(engine, [case for _, case in cases], out_dir, echo)
    runs = [run for run, _ in cases]
    stamp = generated_stamp(command)

    def build(report_dir: Path, figures: str) -> Path:
        return build_predictors_report(runs, out_dir, report_dir, figures, stamp)

    return report_here_and_in_docs(build, out_dir, docs_dir, "predictors")
