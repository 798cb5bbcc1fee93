"""Regenerate the stored references of test_references.py.

    .venv/bin/python tests/platoon_traci/make_references.py

Run it only when a change is meant to move the numbers, and say so in the commit.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import pandas as pd

from controllers.platoon import PlatoonParams
from outputs.writing import write_csv_atomic
from platoon_traci.run import run_scenario
from platoon_traci.scenario import ScenarioParams

REFERENCE = Path(__file__).with_name("references") / "short_runs.csv"
DURATION_S = 120.0
CASES = [("ideal", s) for s in ("eco", "dmpc", "idm")] + [
    ("sumo", s) for s in ("eco", "dmpc", "idm", "sumo")
]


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
    rows = [row for world, strategy in CASES for row in summarize_case(world, strategy)]
    write_csv_atomic(pd.DataFrame(rows), REFERENCE)
    print(f"wrote {REFERENCE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
