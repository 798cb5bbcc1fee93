"""Fake but schema-correct run folders (docs/outputs.md) for the analysis tests.

``write_fake_run`` writes a few steps of trajectories whose last cumulative fuel, average gap and
spacing-error norms are exactly the numbers asked for, and a summary computed from them, so a
test can choose what the tables must show.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analysis import paper
from outputs.schema import TRAJECTORY_COLUMN_NAMES

COLUMNS = TRAJECTORY_COLUMN_NAMES
"""The fake trajectories' columns: the schema the recorder writes (``outputs.schema``)."""


def write_fake_run(
    folder: Path,
    strategy: str,
    fuel_l: Mapping[str, float],
    avg_gap_m: float,
    linf_m: Mapping[str, float],
    n_steps: int = 4,
    duration_s: float = 600.0,
    **summary_overrides: object,
) -> Path:
    """Write ``folder/trajectories.csv`` and ``folder/summary.json`` for ``n_steps`` steps.

    ``fuel_l`` holds one entry per truck (``truck0``...), ``linf_m`` one per follower. Every
    truck's gap is ``avg_gap_m`` except the followers' spacing errors, which alternate
    between +linf and -linf around d_s = 5 m and average out in the leader's gap.
    """
    trucks = sorted(fuel_l, key=lambda k: int(k[5:]))
    dt = duration_s / n_steps
    times = np.arange(n_steps) * dt
    rows = []
    d_s = paper.DESIRED_GAP_M
    for k, t in enumerate(times):
        hdv_speed = 10.0 + k
        rows.append(
            {
                "time_s": t,
                "vehicle_id": "hdv",
                "role": "hdv",
                "index": -1,
                "edge_id": "road",
                "lane_index": 0,
                "pos_m": 1000.0 + 10 * k,
                "x_m": 1000.0 + 10 * k,
                "y_m": 0.0,
                "grade": 0.0,
                "speed_mps": hdv_speed,
                "accel_mps2": 1.0 / dt,
                "predecessor_id": "",
                "follow_mode": "",
                "solver_status": "",
            }
        )
        follower_gaps = []
        for i, vid in enumerate(trucks):
            if i == 0:
                gap = np.nan  # set below so that the mean gap over all trucks is avg_gap_m
                error = np.nan
            else:
                error = linf_m[vid] * (1 if k % 2 == 0 else -1)
                gap = d_s + error
                follower_gaps.append(gap)
            rows.append(
                {
                    "time_s": t,
                    "vehicle_id": vid,
                    "role": "leader" if i == 0 else "follower",
                    "index": i,
                    "edge_id": "road",
                    "lane_index": 0,
                    "pos_m": 900.0 - 25 * i + 10 * k,
                    "x_m": 900.0 - 25 * i + 10 * k,
                    "y_m": 0.0,
                    "grade": 0.0,
                    "speed_mps": hdv_speed - 0.5 * (i + 1),
                    "accel_mps2": 0.1 * i,
                    "u_mps2": 0.1 * i,
                    "predecessor_id": "hdv" if i == 0 else trucks[i - 1],
                    "gap_m": gap,
                    "safe_gap_m": 2.0,
                    "follow_mode": "platoon",
                    "spacing_error_m": error,
                    "drag_coeff": 0.57,
                    "fuel_rate_lps": 0.01,
                    "fuel_l": fuel_l[vid] * (k + 1) / n_steps,
                    "solve_time_ms": 1.0,
                    "solver_status": "ok",
                }
            )
        leader_row = rows[-len(trucks)]
        leader_row["gap_m"] = avg_gap_m * len(trucks) - sum(follower_gaps)
    unknown = sorted({key for row in rows for key in row} - set(COLUMNS))
    assert not unknown, f"fake trajectories with columns outside the schema: {unknown}"
    frame = pd.DataFrame(rows, columns=list(COLUMNS))
    folder.mkdir(parents=True, exist_ok=True)
    frame.to_csv(folder / "trajectories.csv", index=False)
    truck_rows = frame[frame["index"] >= 0]
    summary = {
        "config": {
            "scenario": {"strategy": strategy, "n_trucks": len(trucks)},
            "controllers": {},
            "world": "ideal",
        },
        "duration_s": duration_s,
        "truncated": False,
        "fuel_l": {
            **{v: float(fuel_l[v]) for v in trucks},
            "total": float(sum(fuel_l[v] for v in trucks)),
        },
        "avg_gap_m": float(truck_rows["gap_m"].mean()),
        "linf_spacing_error_m": {v: float(linf_m[v]) for v in trucks[1:]},
        "collisions": 0,
        "teleports": 0,
        "solver_failures": 0,
        "constraint_violation_max_m": 0.0,
        "hdv_tracking_rms_mps": 0.0,
        "wall_time_s": 0.01,
    }
    summary.update(summary_overrides)
    (folder / "summary.json").write_text(json.dumps(summary, indent=2))
    return folder


def paper_fuel(strategy: str, scale: float = 1.0) -> dict[str, float]:
    """The paper's Table III fuel of one strategy, per truck, times ``scale``."""
    return {t: paper.TABLE_III_FUEL_L[strategy][t] * scale for t in paper.TRUCKS}


def paper_linf(strategy: str) -> dict[str, float]:
    """The paper's L-inf norms for Eco-DMPC; made-up small ones for the baselines."""
    if strategy == "eco":
        return dict(paper.LINF_SPACING_ERROR_M)
    return {"truck1": 1.0, "truck2": 0.9, "truck3": 0.8}


@pytest.fixture
def paper_runs(tmp_path: Path) -> Callable[..., dict[str, Path]]:
    """Factory: run folders of eco, dmpc and idm whose numbers are the paper's.

    ``paper_runs(scale={"dmpc": 1.2})`` multiplies a strategy's fuel.
    """

    def make(
        scale: Mapping[str, float] | None = None, strategies: tuple[str, ...] = paper.STRATEGIES
    ) -> dict[str, Path]:
        scale = scale or {}
        return {
            s: write_fake_run(
                tmp_path / "runs" / s,
                s,
                paper_fuel(s, scale.get(s, 1.0)),
                paper.TABLE_V_AVG_GAP_M[s],
                paper_linf(s),
            )
            for s in strategies
        }

    return make


@pytest.fixture
def fake_run() -> Callable[..., Path]:
    """``write_fake_run`` itself, for tests that need other numbers than the paper's."""
    return write_fake_run
