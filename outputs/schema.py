"""The columns of ``trajectories.csv``, in the order a run writes them: name, type, unit and a
one-line meaning (the full meaning of each is in docs/outputs.md, whose table lists exactly these
columns; tests/analysis/test_trajectory_schema.py checks both that and the recorder's frame).

The recorder (``platoon_traci.records``) writes these columns, the readers of ``analysis`` and
the test fixtures take them from here.
"""

from __future__ import annotations

from dataclasses import dataclass

DTYPES = ("float", "int", "str")
"""The types a column can have: a float (NaN where it does not apply), an integer, a text (empty
where it does not apply)."""


@dataclass(frozen=True)
class Column:
    """One column of ``trajectories.csv``."""

    name: str
    """Its header, with its unit as the suffix (``_s``, ``_m``, ``_mps``, ...)."""
    dtype: str
    """``float``, ``int`` or ``str`` (``DTYPES``)."""
    unit: str
    """Its unit as docs/outputs.md writes it (``s``, ``m/s^2``, ...); ``-`` for none."""
    meaning: str
    """What it holds, in one line."""

    def __post_init__(self) -> None:
        if self.dtype not in DTYPES:
            raise ValueError(f"column {self.name}: dtype {self.dtype!r} is not one of {DTYPES}")


TRAJECTORY_COLUMNS = (
    Column("time_s", "float", "s", "simulation time at the start of the step"),
    Column("vehicle_id", "str", "-", "SUMO vehicle id (hdv, truck0, truck1, ...)"),
    Column("role", "str", "-", "hdv, leader or follower"),
    Column("index", "int", "-", "-1 for the HDV, 0 for the leader truck, 1.. for followers"),
    Column("edge_id", "str", "-", "SUMO edge the front bumper is on"),
    Column("lane_index", "int", "-", "SUMO lane index on that edge (0 = rightmost)"),
    Column("pos_m", "float", "m", "front-bumper position along the platoon's route"),
    Column("x_m", "float", "m", "network x coordinate of the front bumper"),
    Column("y_m", "float", "m", "network y coordinate of the front bumper"),
    Column("grade", "float", "-", "road grade under the vehicle, rise over run"),
    Column("speed_mps", "float", "m/s", "speed"),
    Column("accel_mps2", "float", "m/s^2", "acceleration"),
    Column("u_mps2", "float", "m/s^2", "control input held over the step"),
    Column("predecessor_id", "str", "-", "the vehicle actually ahead in the lane within 500 m"),
    Column("gap_m", "float", "m", "bumper-to-bumper gap to predecessor_id"),
    Column("safe_gap_m", "float", "m", "the safe gap of the run's safe-gap model"),
    Column("follow_mode", "str", "-", "what the controller follows (platoon, foreign, ...)"),
    Column("spacing_error_m", "float", "m", "gap minus the spacing policy's desired gap"),
    Column("drag_coeff", "float", "-", "drag coefficient of eq. 13"),
    Column("fuel_rate_lps", "float", "L/s", "eq. 10 fuel rate at this state and grade"),
    Column("fuel_l", "float", "L", "cumulative fuel by the end of this step"),
    Column("solve_time_ms", "float", "ms", "wall time of the controller's step"),
    Column("solver_status", "str", "-", "controller status on control instants"),
)
"""The columns of ``trajectories.csv``, in order."""
TRAJECTORY_COLUMN_NAMES = tuple(c.name for c in TRAJECTORY_COLUMNS)
"""Their names, in order."""
TRAJECTORY_TEXT_COLUMNS = tuple(c.name for c in TRAJECTORY_COLUMNS if c.dtype == "str")
"""The text columns (read as text, empty where they do not apply)."""
