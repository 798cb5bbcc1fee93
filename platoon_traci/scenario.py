"""Scenario parameters: the road, the traffic, the platoon's initial layout and the clocks."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_scenarios import paths

SUMO_STRATEGY = "sumo"
"""Trucks driven by SUMO's own car-following model (no controllers)."""


@dataclass(frozen=True)
class ScenarioParams:
    """One simulated trip."""

    strategy: str = "eco"
    """Controller strategy: eco, dmpc, idm, or sumo."""
    n_trucks: int = 4
    """Number of trucks: the leader and n_trucks - 1 followers [-]."""
    cycle_path: str = str(paths.us06_cycle())
    """Drive cycle CSV (time_s, speed_mps) that the HDV drives."""
    duration_s: float | None = None
    """Simulated time [s]; None means the cycle's length."""
    step_length_s: float = 0.1
    """SUMO step [s] (the plant clock; the control period is the controllers' sample_time_s)."""
    seed: int = 42
    """SUMO random seed (background traffic)."""
    leader_initial_gap_m: float = 5.0
    """Leader's initial gap to the HDV [m]. OPEN CHOICE: equal to d_s, the DMPC baseline's
    equilibrium and the Eco-NMPC's minimum gap."""
    tail_margin_m: float = 20.0
    """Distance from the route start to the last truck's rear at insertion [m]."""
    route_end_margin_m: float = 50.0
    """The run ends (truncated) when the HDV gets this close to the route's end [m]."""
    network_path: str = str(paths.default_network())
    """SUMO network (.net.xml)."""
    route_edges: tuple[str, ...] = ("e0", "e1", "e2", "e3")
    """Edges of the platoon's route, in order."""
    traffic_paths: tuple[str, ...] = (str(paths.default_traffic()),)
    """Background demand route files."""
    platoon_lane: int = 0
    """Lane index of the platoon on every route edge."""
    hdv_length_m: float = 4.5
    """HDV (passenger car) length [m]."""
    gui: bool = False
    """Run sumo-gui instead of headless SUMO."""

    def __post_init__(self) -> None:
        if self.n_trucks < 1:
            raise ValueError(f"--trucks must be >= 1, got {self.n_trucks}")
        if self.duration_s is not None and not (
            self.duration_s > 0 and math.isfinite(self.duration_s)
        ):
            raise ValueError(f"--duration must be > 0 s, got {self.duration_s:g}")
        if not (self.step_length_s > 0 and math.isfinite(self.step_length_s)):
            raise ValueError(f"--step-length must be > 0 s, got {self.step_length_s:g}")
        if not self.leader_initial_gap_m >= 0:
            raise ValueError(
                f"leader initial gap must be >= 0 m, got {self.leader_initial_gap_m:g}"
            )
        if not self.route_edges:
            raise ValueError("the route needs at least one edge")
        for name in ("tail_margin_m", "route_end_margin_m", "hdv_length_m"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"ScenarioParams.{name} must be >= 0")

    def initial_positions_m(self, truck_length_m: float, desired_gap_m: float) -> list[float]:
        """Front-bumper route positions at insertion, HDV first, every vehicle at rest."""
        trucks = [self.tail_margin_m + truck_length_m]
        for _ in range(self.n_trucks - 1):
            trucks.append(trucks[-1] + desired_gap_m + truck_length_m)
        trucks.reverse()  # truck0 (leader) is the front-most truck
        hdv = trucks[0] + self.leader_initial_gap_m + self.hdv_length_m
        return [hdv, *trucks]

    def steps_for(self, cycle_duration_s: float) -> int:
        duration = cycle_duration_s if self.duration_s is None else self.duration_s
        return int(round(duration / self.step_length_s))
