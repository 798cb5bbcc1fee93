"""The registry of strategies (``platoon_traci.strategies``): it names the strategies that their
drivers build, and every strategy runs in every kind of run or is refused there in one line
with the registry's reason."""

from __future__ import annotations

import re

import pytest

from controllers.fleet import FLEET_DESIGNS
from controllers.platoon import STRATEGIES as PLATOON_BUILDERS
from platoon_traci.cycle import InputError
from platoon_traci.options import RunOptions, resolve
from platoon_traci.scenario import SUMO_DRIVEN
from platoon_traci.simulation import run
from platoon_traci.strategies import (
    CONTROLLERS,
    FLEET,
    ONE_PLATOON,
    REGISTRY,
    SIMPLA,
    SUMO,
    driven_by,
    strategies_in,
    strategy_help,
)
from tests.platoon_traci.test_fleet_runs import THREE, demand
from tests.platoon_traci.test_fleet_runs import road as road  # noqa: F401 (the fixture)


def test_the_registry_names_what_the_drivers_build():
    ours = set(driven_by(CONTROLLERS))
    assert set(PLATOON_BUILDERS) == ours & set(strategies_in(ONE_PLATOON))
    assert set(FLEET_DESIGNS) == ours & set(strategies_in(FLEET))
    assert set(SUMO_DRIVEN) == set(driven_by(SUMO))
    assert driven_by(SIMPLA) == ("simpla",)


def test_every_strategy_runs_somewhere_and_says_why_not_elsewhere():
    assert [part.split(": ")[0] for part in strategy_help().split("; ")] == list(REGISTRY)
    for name, entry in REGISTRY.items():
        kinds = [kind for kind in (ONE_PLATOON, FLEET) if not entry.refusal(kind)]
        assert kinds, f"{name} runs in no kind of run"
        for kind, why in entry.refused:
            assert kind in (ONE_PLATOON, FLEET) and why


def _options(kind: str, strategy: str, road) -> RunOptions:
    if kind == ONE_PLATOON:
        return RunOptions(strategy=strategy, duration=15.0)
    folder, net = road
    return RunOptions(
        strategy=strategy,
        net=str(net),
        traffic=(str(demand(folder, "three", THREE)),),
        platoon_vtypes="fleet_truck,slow_truck",
        duration=30.0,
        param=(("formation.min_shared_route_m", 3000.0),),
    )


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("kind", [ONE_PLATOON, FLEET])
@pytest.mark.parametrize("strategy", list(REGISTRY))
def test_every_strategy_runs_in_both_kinds_of_run_or_is_refused_with_its_reason(
    strategy, kind, road
):
    options = _options(kind, strategy, road)
    why = REGISTRY[strategy].refusal(kind)
    if why:
        with pytest.raises(InputError, match=f"--strategy {strategy}.*: {re.escape(why)}"):
            resolve(options)
        return
    result = run(options)
    safety = result.summary["safety"]
    assert safety["collisions"] == 0 if kind == FLEET else result.summary["collisions"] == 0
    assert 0.0 < result.fuel_l["total"] < 50.0
