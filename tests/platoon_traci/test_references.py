"""Short seeded runs against stored references (regenerate: make_references.py)."""

from __future__ import annotations

import importlib.util
import re
import tomllib
from importlib import metadata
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
# Deterministic runs (seed 42, the locked solvers): any change to the models, the controllers or
# the step loop moves these by far more than 1e-5 relative.
RTOL, ATOL = 1e-5, 1e-7
# The references hold for the versions of requirements-lock.txt only: another CasADi, OSQP,
# NumPy or SUMO release may move the numbers by more than RTOL with no change of ours. With other
# versions installed these tests are skipped (the reason names them); the invariant tests
# (ideal road vs SUMO, fuel vs the rate, determinism) run whatever the versions.
LOCK_MISMATCHES = make_references.lock_mismatches()


def _case(world: str, strategy: str) -> None:
    if LOCK_MISMATCHES:
        pytest.skip(
            "stored references hold for requirements-lock.txt; installed: "
            + ", ".join(LOCK_MISMATCHES)
        )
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


# --- the lock file ---------------------------------------------------------------------------


def _name(requirement: str) -> str:
    return re.match(r"[A-Za-z0-9][A-Za-z0-9._-]*", requirement).group(0).lower().replace("_", "-")


def test_the_lock_pins_every_dependency_of_pyproject():
    """A dependency added to pyproject.toml needs the lock regenerated (README, "Dependencies")."""
    project = tomllib.loads((make_references.LOCK.parent / "pyproject.toml").read_text())
    wanted = (
        project["project"]["dependencies"] + project["project"]["optional-dependencies"]["test"]
    )
    missing = set(map(_name, wanted)) - set(make_references.locked_versions())
    assert not missing, f"not in requirements-lock.txt (regenerate it): {sorted(missing)}"


def test_lock_mismatches_names_the_packages_that_differ(tmp_path):
    lock = tmp_path / "lock.txt"
    casadi = metadata.version("casadi")
    lock.write_text(
        f"casadi=={casadi}\n    # via x\nnumpy==0.0.1\nosqp==1.0 ; python_version<'4'\n"
    )
    assert make_references.locked_versions(lock) == {
        "casadi": casadi,
        "numpy": "0.0.1",
        "osqp": "1.0",
    }
    differ = make_references.lock_mismatches(("casadi", "numpy", "scipy"), lock)
    assert differ == [
        f"numpy {metadata.version('numpy')} (lock 0.0.1)",
        f"scipy {metadata.version('scipy')} (lock none)",
    ]


def test_the_quick_start_commands_and_ci_install_the_lock():
    root = make_references.LOCK.parent
    quick_start = [
        line
        for line in (root / "README.md").read_text().splitlines()
        if line.startswith("python3 -m venv .venv && ")
    ]
    assert len(quick_start) == 2
    assert all(" install -c requirements-lock.txt -e " in line for line in quick_start)
    ci_command = (root / ".ci" / "run").read_text().strip().splitlines()[-1]
    assert ci_command == quick_start[1]
