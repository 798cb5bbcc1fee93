"""Shared fixtures: short seeded runs, made once per session."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from controllers.platoon import PlatoonParams
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario

SHORT_RUN_S = 120.0


@pytest.fixture(scope="session")
def sumo_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[dict, pd.DataFrame]]:
    """The first 120 s of US06 on the default highway, seed 42, for every strategy."""
    runs = {}
    for strategy in ("eco", "eco-plus", "dmpc", "idm", "sumo"):
        out = tmp_path_factory.mktemp(f"run_{strategy}")
        outcome = run_scenario(
            ScenarioParams(strategy=strategy, duration_s=SHORT_RUN_S),
            PlatoonParams(),
            out,
            world_kind="sumo",
            quiet=True,
        )
        runs[strategy] = (outcome.summary, pd.read_csv(Path(out) / "trajectories.csv"))
    return runs
