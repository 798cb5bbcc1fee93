"""The robustness study (`platoon robustness`): the controllers on a truck that is not what they
believe, the plant apart from their model (``controllers.params.PlantParams``).

Each strategy with a controlled leader (eco, eco-plus, dmpc) drives the matched plant (the
truck its controllers' model describes) and each mismatch of ``MISMATCHES`` (mass -20 %, +20 %,
drag -10 %, +10 %, an actuation lag of 0.3 s and 0.8 s against the model's 0.5 s) on the
command's scenario, by default the paper's US06 highway (its lane is the platoon's: no traffic,
one run per case). The report (``analysis.robustness_report``) reads the runs' summaries and
trajectories; ``--docs`` publishes it as docs/robustness.md.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from analysis.robustness_report import RobustnessRun, build_robustness_report
from platoon_sweep.cases import PARAM_DEST, Case, make_case
from platoon_sweep.engine import Engine
from platoon_traci.cycle import InputError
from studies.publish import generated_stamp
from studies.run import Echo, report_here_and_in_docs, run_cases
from studies.specs import SAFETY_STRATEGIES, refuse_own_options, with_option

PLANT_SECTION = "plant."
"""The ``--param`` paths the study sets itself."""


@dataclass(frozen=True)
class Mismatch:
    """One plant of the study: how the truck differs from the controllers' model."""

    name: str
    """Its folder and its key in the tables."""
    label: str
    """How the report names it."""
    plant: Mapping[str, float] = field(default_factory=dict)
    """Its ``--param plant.FIELD`` assignments; empty: the matched plant."""


MISMATCHES = (
    Mismatch("matched", "matched (the model)"),
    Mismatch("mass-20", "mass -20 %", {"plant.mass_factor": 0.8}),
    Mismatch("mass+20", "mass +20 %", {"plant.mass_factor": 1.2}),
    Mismatch("drag-10", "drag -10 %", {"plant.drag_factor": 0.9}),
    Mismatch("drag+10", "drag +10 %", {"plant.drag_factor": 1.1}),
    Mismatch("tau=0.3s", "lag 0.3 s (model 0.5 s)", {"plant.tau_s": 0.3}),
    Mismatch("tau=0.8s", "lag 0.8 s (model 0.5 s)", {"plant.tau_s": 0.8}),
)
"""The plants, the matched one first (``VehicleParams.tau_s`` is the model's 0.5 s lag)."""
STRATEGIES = SAFETY_STRATEGIES
"""The strategies whose trucks the project's controllers drive: eco, eco-plus, dmpc."""


def _check_base(base: Mapping[str, Any]) -> None:
    why = "the study runs each strategy on the matched plant and on each mismatch"
    refuse_own_options(base, (("strategy", "--strategies"),), "robustness", why)
    owned = [path for path in base.get(PARAM_DEST, {}) if path.startswith(PLANT_SECTION)]
    if owned:
        raise InputError(f"`platoon robustness` sets --param {owned[0]} itself ({why})")


def robustness_cases(
    base: Mapping[str, Any],
    strategies: Sequence[str] = STRATEGIES,
    mismatches: Sequence[Mismatch] = MISMATCHES,
) -> list[tuple[RobustnessRun, Case]]:
    """Every strategy x plant, into ``<strategy>/<mismatch>``. ``base`` may set neither the
    strategy nor a ``plant.*`` parameter."""
    _check_base(base)
    out = []
    for strategy in strategies:
        for mismatch in mismatches:
            options = with_option(base, "strategy", strategy)
            for path, value in mismatch.plant.items():
                options = with_option(options, path, value)
            folder = f"{strategy}/{mismatch.name}"
            run = RobustnessRun(
                strategy, mismatch.name, mismatch.label, dict(mismatch.plant), folder
            )
            out.append((run, make_case(options, folder, folder)))
    return out


def robustness_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    strategies: Sequence[str] = STRATEGIES,
) -> list[Path]:
    """Run the cases into ``out_dir``, write ``out_dir/robustness.md`` with its table and
    figure, and with ``docs_dir`` publish them there as ``robustness.md`` and
    ``figures/robustness/``."""
    cases = robustness_cases(base, strategies)
    run_cases(engine, [case for _, case in cases], out_dir, echo)
    runs = [run for run, _ in cases]
    stamp = generated_stamp(command)

    def build(report_dir: Path, figures: str) -> Path:
        return build_robustness_report(runs, out_dir, report_dir, figures, stamp)

    return report_here_and_in_docs(build, out_dir, docs_dir, "robustness")
