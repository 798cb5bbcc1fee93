"""Short seeded runs against stored references (regenerate: make_references.py)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

_spec = importlib.util.spec_from_file_location(
    "make_references", Path(__file__).with_name("make_references.py")
)
make_references = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_references)

REFERENCE = pd.read_csv(make_references.REFERENCE)
# Deterministic runs (seed 42, same solvers): any change to the models, the controllers or the
# step loop moves these by far more than 1e-5 relative.
RTOL, ATOL = 1e-5, 1e-7


def _case(world: str, strategy: str) -> None:
    expected = REFERENCE[(REFERENCE["world"] == world) & (REFERENCE["strategy"] == strategy)]
    assert len(expected) > 0, f"no reference for {world}/{strategy}"
    actual = pd.DataFrame(make_references.summarize_case(world, strategy))
    for column in ("fuel_l", "linf_spacing_error_m", "avg_gap_m"):
        np.testing.assert_allclose(
            actual[column].to_numpy(),
            expected[column].to_numpy(),
            rtol=RTOL,
            atol=ATOL,
            err_msg=f"{world}/{strategy} {column}",
        )


@pytest.mark.parametrize("strategy", ["eco", "dmpc", "idm"])
def test_ideal_road_matches_the_reference(strategy):
    _case("ideal", strategy)


@pytest.mark.sumo
@pytest.mark.parametrize("strategy", ["eco", "dmpc", "idm", "sumo"])
def test_sumo_run_matches_the_reference(strategy):
    _case("sumo", strategy)
