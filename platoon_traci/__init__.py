"""The simulation of fuel-economical truck platoons in SUMO, as a library (docs/api.md).

::

    from platoon_traci import RunOptions, run

    result = run(RunOptions(strategy="eco", scenario="highway"))
    print(result.fuel_l["total"], len(result.trajectories))
    result.write("runs/eco")

``RunOptions`` are `platoon run`'s options, typed; ``resolve`` turns them into the scenario,
the controllers' parameters and the world; ``run`` runs one trip in memory; ``Simulation``
runs one step at a time for a controller of your own. The names load on first use, so that
``import platoon_traci`` stays cheap.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "RunOptions": "platoon_traci.options",
    "Resolved": "platoon_traci.options",
    "resolve": "platoon_traci.options",
    "run": "platoon_traci.simulation",
    "RunResult": "platoon_traci.simulation",
    "Simulation": "platoon_traci.simulation",
    "StepView": "platoon_traci.loop",
    "ScenarioParams": "platoon_traci.scenario",
    "InputError": "platoon_traci.cycle",
    "SCENARIOS": "sumo_scenarios.catalog",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'platoon_traci' has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name]), name)


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
