"""Regenerate the stored references of test_references.py.

    .venv/bin/python tests/platoon_traci/make_references.py

Run it only when a change is meant to move the numbers, and say so in the commit. The
references hold for the versions of requirements-lock.txt: it refuses to run with others.
"""

from __future__ import annotations

import re
import sys
import tempfile
from importlib import metadata
from pathlib import Path

import pandas as pd

from controllers.platoon import PlatoonParams
from outputs.writing import write_csv_atomic
from platoon_traci.provenance import RESULT_DEPENDENCIES
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import run_scenario

REFERENCE = Path(__file__).with_name("references") / "short_runs.csv"
LOCK = Path(__file__).resolve().parents[2] / "requirements-lock.txt"
NUMERIC_PACKAGES = RESULT_DEPENDENCIES
"""The dependencies whose version can move the numbers: solvers, linear algebra, SUMO (those
the code fingerprint covers)."""
DURATION_S = 120.0
CASES = [("ideal", s) for s in ("eco", "dmpc", "idm")] + [
    ("sumo", s) for s in ("eco", "dmpc", "idm", "sumo")
]


def locked_versions(lock: Path = LOCK) -> dict[str, str]:
    """``{name: version}`` of the ``name==version`` lines of a pip-compile lock file."""
    pins = re.findall(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)", lock.read_text(), re.M)
    return {name.lower().replace("_", "-"): version for name, version in pins}


def lock_mismatches(packages=NUMERIC_PACKAGES, lock: Path = LOCK) -> list[str]:
    """``"name installed (lock locked)"`` for every package whose installed version differs."""
    locked = locked_versions(lock)
    differ = []
    for name in packages:
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = "missing"
        if installed != locked.get(name, "unlocked"):
            differ.append(f"{name} {installed} (lock {locked.get(name, 'none')})")
    return differ


def summarize_case(world: str, strategy: str) -> list[dict]:
    """One row per truck (and one for the platoon) of a 120 s US06 run, seed 42."""
    with tempfile.TemporaryDirectory() as tmp:
        summary = run_scenario(
            ScenarioParams(strategy=strategy, duration_s=DURATION_S),
            PlatoonParams(),
            Path(tmp),
            world,
            quiet=True,
        ).summary
    rows = []
    for vehicle, fuel in summary["fuel_l"].items():
        rows.append(
            {
                "world": world,
                "strategy": strategy,
                "vehicle_id": vehicle,
                "fuel_l": fuel,
                "linf_spacing_error_m": summary["linf_spacing_error_m"].get(vehicle, float("nan")),
                "avg_gap_m": summary["avg_gap_m"] if vehicle == "total" else float("nan"),
            }
        )
    return rows


def main() -> int:
    if differ := lock_mismatches():
        print(
            f"refusing to store references made with unlocked versions: {', '.join(differ)}; "
            f"install {LOCK.name} first",
            file=sys.stderr,
        )
        return 1
    rows = [row for world, strategy in CASES for row in summarize_case(world, strategy)]
    write_csv_atomic(pd.DataFrame(rows), REFERENCE)
    print(f"wrote {REFERENCE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
