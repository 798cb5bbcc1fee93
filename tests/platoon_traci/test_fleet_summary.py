"""A fleet's summary.json records its resolved configuration as the one platoon's does, and a
fleet stopped by a signal writes the steps so far (``"interrupted": true``)."""

from __future__ import annotations

import json
import signal

import pytest

from platoon_traci import interrupts
from platoon_traci.fleet_run import run_fleet_to_folder
from platoon_traci.fleet_world import FleetWorld
from platoon_traci.options import RunOptions, resolve
from tests.platoon_traci.test_fleet_runs import THREE, demand
from tests.platoon_traci.test_fleet_runs import road as road  # noqa: F401 (the fixture)

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


@pytest.fixture
def fleet_options(road) -> RunOptions:
    folder, net = road
    return RunOptions(
        net=str(net),
        traffic=(str(demand(folder, "three", THREE)),),
        platoon_vtypes="fleet_truck,slow_truck",
        duration=60.0,
        param=(("formation.min_shared_route_m", 3000.0), ("fuel.rolling_lambda0", 1.1)),
    )


def test_the_summary_records_the_resolved_configuration(fleet_options, tmp_path):
    run_fleet_to_folder(resolve(fleet_options), tmp_path, quiet=True)
    summary = json.loads((tmp_path / "summary.json").read_text())
    config = summary["config"]
    assert config["controllers"]["fuel"]["rolling_lambda0"] == 1.1
    assert config["controllers"]["formation"]["min_shared_route_m"] == 3000.0
    assert config["scenario"]["platoon_vtypes"] == ["fleet_truck", "slow_truck"]
    assert summary["code"]


def test_a_signal_ends_the_fleet_with_the_steps_so_far_written(
    fleet_options, tmp_path, monkeypatch
):
    advance = FleetWorld.advance
    steps = {"n": 0}

    def advance_then_sigterm(world) -> None:
        # A real SIGTERM to this process after the 100th step (no sleep: it is delivered at
        # once, in the main thread, to the handler of ``handling_signals``).
        advance(world)
        steps["n"] += 1
        if steps["n"] == 100:
            signal.raise_signal(signal.SIGTERM)

    monkeypatch.setattr(FleetWorld, "advance", advance_then_sigterm)
    with interrupts.handling_signals():
        with pytest.raises(interrupts.Interrupted, match="wrote the steps so far"):
            run_fleet_to_folder(resolve(fleet_options), tmp_path, quiet=True)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["interrupted"] is True
    assert summary["steps"] == 100
    for name in ("trajectories.csv", "trucks.csv", "events.csv"):
        assert (tmp_path / name).stat().st_size > 0
