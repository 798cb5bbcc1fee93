"""The road along a truck's route as its map knows it: elevation (hence grade) and speed limit.

A :class:`RoadProfile` is a function of the route position s [m], the distance along the
platoon's route in the same frame as the vehicles' odometers (``pos_m`` in the records). It is
pure data: the SUMO layer builds it from the network's lane geometry (``platoon_traci.network``),
the controllers read the grade and the speed limit ahead of their predicted positions, and the
plant and the logger read the grade under each truck.

Sign convention: the grade G is rise over run (dimensionless), positive uphill; eq. 11 adds
``m g G`` to the resistance force (the small-angle form of ``m g sin(theta)``).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np


def _as_float_array(values: object, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim != 1:
        raise ValueError(f"RoadProfile.{name} must be one-dimensional")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"RoadProfile.{name} must be finite")
    return array


@dataclass(frozen=True)
class RoadProfile:
    """Elevation and speed limit along the route.

    The elevation is piecewise linear between ``position_m`` knots, so the grade is piecewise
    constant; before the first and after the last knot the road is flat. The speed limit is
    piecewise constant, ``speed_limit_mps[i]`` from ``limit_start_m[i]`` on.
    """

    position_m: np.ndarray
    """Knots of the elevation profile along the route [m], strictly increasing."""
    elevation_m: np.ndarray
    """Elevation z at each knot [m]."""
    limit_start_m: np.ndarray
    """Route positions where a speed limit begins [m], strictly increasing, the first one 0."""
    speed_limit_mps: np.ndarray
    """Speed limit from each ``limit_start_m`` on [m/s], > 0."""
    segment_grade: np.ndarray | None = None
    """Grade of each segment between knots [-]; None: rise over the segment's length along the
    route. (SUMO measures lane positions along the 3D shape, so rise over run is the rise over
    the segment's horizontal length, which the network reader passes here.)"""

    # Derived in __post_init__, for the lookups.
    _grades: np.ndarray = field(init=False, repr=False, compare=False)
    _level: bool = field(init=False, repr=False, compare=False)
    _knots: list[float] = field(init=False, repr=False, compare=False)
    _grade_list: list[float] = field(init=False, repr=False, compare=False)
    _starts: list[float] = field(init=False, repr=False, compare=False)
    _limits: list[float] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        s = _as_float_array(self.position_m, "position_m")
        z = _as_float_array(self.elevation_m, "elevation_m")
        starts = _as_float_array(self.limit_start_m, "limit_start_m")
        limits = np.asarray(self.speed_limit_mps, dtype=float)
        if s.size < 2 or s.shape != z.shape:
            raise ValueError("RoadProfile needs at least two (position_m, elevation_m) knots")
        if np.any(np.diff(s) <= 0):
            raise ValueError("RoadProfile.position_m must be strictly increasing")
        if starts.size < 1 or starts.shape != limits.shape or starts[0] != 0:
            raise ValueError("RoadProfile: limit_start_m must start at 0, one limit per start")
        if np.any(np.diff(starts) <= 0):
            raise ValueError("RoadProfile.limit_start_m must be strictly increasing")
        if not np.all(limits > 0):
            raise ValueError("RoadProfile.speed_limit_mps must be > 0 (inf means no limit)")
        object.__setattr__(self, "position_m", s)
        object.__setattr__(self, "elevation_m", z)
        object.__setattr__(self, "limit_start_m", starts)
        object.__setattr__(self, "speed_limit_mps", limits)
        grades = np.diff(z) / np.diff(s)
        if self.segment_grade is not None:
            grades = _as_float_array(self.segment_grade, "segment_grade")
            if grades.shape != (s.size - 1,):
                raise ValueError("RoadProfile.segment_grade needs one grade per segment")
        object.__setattr__(self, "_grades", grades)
        # Array lookups the Eco-NMPC makes at every step are skipped where the road is the same
        # everywhere (the paper's highway, the ideal road).
        object.__setattr__(self, "_level", not np.any(grades))
        # Python lists for the scalar lookups of the step loop (numpy is slow on scalars).
        object.__setattr__(self, "_knots", s.tolist())
        object.__setattr__(self, "_grade_list", self._grades.tolist())
        object.__setattr__(self, "_starts", starts.tolist())
        object.__setattr__(self, "_limits", limits.tolist())

    @classmethod
    def flat(cls, length_m: float = 1.0, speed_limit_mps: float = math.inf) -> RoadProfile:
        """A level road with one speed limit (the ideal road, and flat networks)."""
        return cls(
            np.array([0.0, max(length_m, 1.0)]),
            np.zeros(2),
            np.array([0.0]),
            np.array([speed_limit_mps]),
        )

    @property
    def is_flat(self) -> bool:
        return bool(np.all(self.elevation_m == self.elevation_m[0]))

    @property
    def is_uniform(self) -> bool:
        """Level everywhere (outside the profile too) with one speed limit: every lookup
        answers the same, wherever it is made."""
        return self._level and len(self._limits) == 1

    @property
    def single_speed_limit_mps(self) -> float | None:
        """The speed limit of the whole route (outside the profile too) [m/s], None where the
        limit changes along it."""
        return self._limits[0] if len(self._limits) == 1 else None

    def grade_at(self, position_m: float | np.ndarray) -> float | np.ndarray:
        """Grade (rise over run, positive uphill) at ``position_m`` [-]; 0 outside the profile.

        At a knot the grade of the segment that starts there applies.
        """
        if isinstance(position_m, float | int):
            segment = bisect.bisect_right(self._knots, position_m) - 1
            if 0 <= segment < len(self._grade_list):
                return self._grade_list[segment]
            return 0.0
        s = np.asarray(position_m, dtype=float)
        if self._level:  # 0 everywhere, outside the profile too: no lookup
            return 0.0 if s.ndim == 0 else np.zeros(s.shape)
        segments = np.searchsorted(self.position_m, s, side="right") - 1
        inside = (segments >= 0) & (segments < self._grades.size)
        grade = np.where(inside, self._grades[np.clip(segments, 0, self._grades.size - 1)], 0.0)
        return float(grade) if grade.ndim == 0 else grade

    def elevation_at(self, position_m: float | np.ndarray) -> float | np.ndarray:
        """Elevation at ``position_m`` [m], held beyond the ends."""
        z = np.interp(position_m, self.position_m, self.elevation_m)
        return float(z) if np.ndim(z) == 0 else z

    def speed_limit_at(self, position_m: float | np.ndarray) -> float | np.ndarray:
        """Speed limit at ``position_m`` [m/s] (the first limit before 0)."""
        if isinstance(position_m, float | int):
            return self._limits[max(bisect.bisect_right(self._starts, position_m) - 1, 0)]
        s = np.asarray(position_m, dtype=float)
        if len(self._limits) == 1:  # one limit everywhere: no lookup
            return self._limits[0] if s.ndim == 0 else np.full(s.shape, self._limits[0])
        index = np.clip(np.searchsorted(self.limit_start_m, s, side="right") - 1, 0, None)
        limit = self.speed_limit_mps[index]
        return float(limit) if limit.ndim == 0 else limit

    @property
    def elevation_gain_m(self) -> float:
        """Sum of the rises along the route [m]."""
        return float(np.clip(np.diff(self.elevation_m), 0.0, None).sum())

    @property
    def elevation_loss_m(self) -> float:
        """Sum of the drops along the route [m] (a positive number)."""
        return float(np.clip(-np.diff(self.elevation_m), 0.0, None).sum())

    @property
    def max_abs_grade(self) -> float:
        """Steepest grade along the route, uphill or downhill [-]."""
        return float(np.abs(self._grades).max(initial=0.0))


def positions_ahead_m(
    position_m: float, speeds_mps: np.ndarray, sample_time_s: float
) -> np.ndarray:
    """Positions at the samples of a speed plan v_0..v_N [m], trapezoid rule: s_0..s_N."""
    steps = 0.5 * (speeds_mps[1:] + speeds_mps[:-1]) * sample_time_s
    return position_m + np.concatenate([[0.0], np.cumsum(steps)])
