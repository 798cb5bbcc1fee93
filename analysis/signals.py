"""Time series derived from a trajectories frame: per-vehicle columns, speed errors, platoon fuel.

Every function takes the long-format frame of ``trajectories.csv`` (``docs/outputs.md``) and
returns a wide frame indexed by ``time_s`` with one column per vehicle ``index`` (-1 is the HDV,
0 the leader truck, 1.. the followers).
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def by_vehicle(frame: pd.DataFrame, column: str) -> pd.DataFrame:
    """``column`` as a (time_s x vehicle index) table, times ascending, vehicles ascending."""
    try:
        wide = frame.pivot(index="time_s", columns="index", values=column)
    except ValueError:
        raise ValueError("trajectories hold two rows for one vehicle at one time") from None
    wide = wide.sort_index().sort_index(axis=1)
    wide.columns = wide.columns.astype(int)
    wide.columns.name = "index"
    return wide


def speed_error_mps(frame: pd.DataFrame) -> pd.DataFrame:
    """Fig. 4's speed error of each follower: predecessor speed minus own speed [m/s].

    Columns are the follower indices 1..N-1 (the predecessor of follower i is truck i-1).
    """
    speed = by_vehicle(frame, "speed_mps")
    followers = [i for i in speed.columns if i >= 1 and i - 1 in speed.columns]
    return pd.DataFrame({i: speed[i - 1] - speed[i] for i in followers}, index=speed.index)


def step_length_s(frame: pd.DataFrame) -> float:
    """The run's step, the median spacing of its distinct times [s]; NaN for a single step."""
    times = np.unique(frame["time_s"].to_numpy(dtype=float))
    return float(np.median(np.diff(times))) if times.size > 1 else float("nan")


def platoon_fuel_l(frame: pd.DataFrame) -> pd.Series:
    """Cumulative fuel of the whole platoon [L], indexed by the time at the end of each step.

    A row's ``fuel_l`` is the cumulative fuel by the end of its step (``docs/outputs.md``), so the
    series is shifted by one step, and it starts with 0 L at the first step's start.
    """
    fuel = by_vehicle(frame[frame["index"] >= 0], "fuel_l").sum(axis=1, min_count=1)
    dt = step_length_s(frame)
    if not np.isfinite(dt):
        dt = 0.0
    start = float(fuel.index[0]) if len(fuel) else 0.0
    ends = fuel.index.to_numpy(dtype=float) + dt
    series = pd.Series(
        np.concatenate([[0.0], fuel.to_numpy(dtype=float)]),
        index=np.concatenate([[start], ends]),
        name="platoon_fuel_l",
    )
    series.index.name = "time_s"
    return series
