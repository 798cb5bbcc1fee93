"""Scenario parameters: the road, the traffic, the platoon's initial layout and the clocks."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from platoon_traci.lanes import LaneChangeParams
from sumo_scenarios import paths

MIN_STEP_LENGTH_S = 1e-3
"""SUMO counts time in milliseconds: the shortest step, and the unit of every step [s]."""
MAX_STEP_LENGTH_S = 60.0
"""Longest SUMO step [s]: the control period (1 s) must be a whole number of steps anyway."""
MAX_LEADER_GAP_M = 10_000.0
"""Largest initial gap of the leader to the HDV [m] (the layout must also fit the route)."""
MAX_SEED = 2**31 - 1
"""SUMO's --seed is a C int; the controllers' streams take any non-negative integer."""

SUMO_ID_FORBIDDEN = " \t\n\r|\\'\";,<>&"
"""Characters SUMO refuses in a vehicle's id ("vehicle cannot be created", SUMO 1.28)."""

SUMO_STRATEGY = "sumo"
"""Trucks driven by SUMO's own car-following model (no controllers)."""


@dataclass(frozen=True)
class SumoCarFollowing:
    """A car-following model of SUMO that drives the trucks itself (no controllers of ours)."""

    model: str
    """SUMO's ``carFollowModel`` name."""
    tau_s: float
    """The vType's tau: Krauss' reaction time, ACC's and CACC's desired time gap [s]."""
    parameters: tuple[tuple[str, float], ...] = ()
    """The model's own vType attributes, by name."""
    description: str = ""

    def vtype_attributes(self) -> dict[str, str]:
        """The vType attributes that give a vehicle this model: tau, carFollowModel and the
        model's own parameters (the one platoon's trucks and a fleet's copies of its vTypes)."""
        return {
            "tau": f"{self.tau_s:g}",
            "carFollowModel": self.model,
            **{name: f"{value:g}" for name, value in self.parameters},
        }


SUMO_DRIVEN: dict[str, SumoCarFollowing] = {
    SUMO_STRATEGY: SumoCarFollowing("Krauss", 1.0, (), "SUMO's default model (timing floor)"),
    # ACC after Milanes and Shladover (2014), as integrated in SUMO: the gains are SUMO's
    # documented defaults (Car-Following-Models/ACC); tau is the desired time gap.
    "acc": SumoCarFollowing(
        "ACC",
        1.0,
        (
            ("speedControlGain", -0.4),
            ("gapClosingControlGainSpeed", 0.8),
            ("gapClosingControlGainSpace", 0.04),
            ("gapControlGainSpeed", 0.07),
            ("gapControlGainSpace", 0.23),
            ("collisionAvoidanceGainSpeed", 0.8),
            ("collisionAvoidanceGainSpace", 0.23),
        ),
        "SUMO's ACC (Milanes & Shladover; Xiao, Wang & van Arem), 1.0 s time gap",
    ),
    # CACC after Milanes and Shladover (2014) and Xiao et al. (2017, 2018), as integrated in
    # SUMO: SUMO's documented default gains (Car-Following-Models/CACC); tau, the desired time
    # gap between CACC trucks, 0.1 s: the followers' mean gap over US06 is then 7.2 m, near the
    # DMPC's 5.0 m (docs/choices.md has the scan); behind the HDV (no CACC) the leader keeps
    # headwayTimeACC.
    "cacc": SumoCarFollowing(
        "CACC",
        0.1,
        (
            ("speedControlGain", -0.4),
            ("gapClosingControlGainGap", 0.005),
            ("gapClosingControlGainGapDot", 0.05),
            ("gapControlGainGap", 0.45),
            ("gapControlGainGapDot", 0.0125),
            ("collisionAvoidanceGainGap", 0.45),
            ("collisionAvoidanceGainGapDot", 0.05),
            ("headwayTimeACC", 1.0),
        ),
        "SUMO's CACC (Milanes & Shladover; Xiao et al.), 0.1 s time gap between trucks",
    ),
}
"""Strategies whose trucks SUMO drives with one of its car-following models, by name."""


@dataclass(frozen=True)
class GuiParams:
    """How sumo-gui shows a run (``--gui``)."""

    delay_ms: float | None = None
    """Pause per simulation step [ms]; None: real time (the step length), 0: as fast as
    possible."""
    screenshot_every_s: float | None = None
    """Simulated time between screenshots of the tracked view [s]; None: no screenshots."""
    screenshot_dir: str = ""
    """Folder of the screenshots (``frame_0000.png``, ...)."""
    window_size: tuple[int, int] = (1400, 800)
    """sumo-gui's window [pixels]."""
    screenshot_size: tuple[int, int] = (1400, 360)
    """Screenshots [pixels]: a strip of road around the platoon."""

    def __post_init__(self) -> None:
        if self.delay_ms is not None and not (self.delay_ms >= 0 and math.isfinite(self.delay_ms)):
            raise ValueError(f"--gui-delay must be >= 0 ms, got {self.delay_ms:g}")
        if self.screenshot_every_s is not None:
            if not (self.screenshot_every_s > 0 and math.isfinite(self.screenshot_every_s)):
                raise ValueError(
                    f"--screenshot-every must be > 0 s, got {self.screenshot_every_s:g}"
                )
            if not self.screenshot_dir:
                raise ValueError("--screenshot-every needs a folder for the pictures")


OUTPUT_FORMATS = ("csv", "parquet")
"""File formats of trajectories (``--format``)."""


@dataclass(frozen=True)
class ScenarioParams:
    """One simulated trip."""

    strategy: str = "eco"
    """Strategy: a controller strategy (eco, dmpc, idm, ...) or one that SUMO drives with its
    own car-following model (sumo, acc, cacc: ``SUMO_DRIVEN``)."""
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
    """Edges of the platoon's route, in order; empty: the shortest truck route from
    ``route_from`` to ``route_to``."""
    route_from: str = ""
    """First edge of the route when ``route_edges`` is empty."""
    route_to: str = ""
    """Last edge of the route when ``route_edges`` is empty."""
    traffic_paths: tuple[str, ...] = (str(paths.default_traffic()),)
    """Background demand route files."""
    additional_paths: tuple[str, ...] = ()
    """SUMO additional files (detectors, traffic-light programs, vTypes, ...)."""
    begin_s: float = 0.0
    """SUMO time at which the simulation begins and the platoon is inserted [s]."""
    platoon_lane: int | None = None
    """Lane index the platoon starts in; None: the lane plan's lane at the start (the rightmost
    lane that stays on the route). After the start the lane plan decides."""
    hdv_length_m: float = 4.5
    """HDV (passenger car) length [m]."""
    lane_change: LaneChangeParams = field(default_factory=LaneChangeParams)
    """When and how the platoon changes lanes."""
    gui: bool = False
    """Run sumo-gui instead of headless SUMO."""
    gui_view: GuiParams = field(default_factory=GuiParams)
    """How sumo-gui shows the run."""
    name: str = "highway"
    """Name of the shipped scenario these settings started from ("custom" otherwise)."""
    sumocfg_path: str = ""
    """The SUMO configuration the network, demand and clocks were read from, if any."""
    vehicle_id_prefix: str = "platoon."
    """Put before the platoon's names (``hdv``, ``truck0``, ...) to make the ids SUMO knows its
    vehicles by, so that they cannot collide with the demand's (SUMO refuses a second vehicle of
    an id); records and outputs keep the names. "": SUMO's ids are the names. A prefix that
    still collides with the demand's ids is refused. The prefix does not change the results: the
    shipped motorway, highway, hilly, arterial and merge runs are identical with and without it
    (every column of trajectories.csv but the wall-clock ``solve_time_ms``, and events.csv)."""
    traci_address: str = ""
    """``HOST:PORT`` of a running SUMO to attach to as a TraCI client (a co-simulator's, or one
    started with the arguments of ``platoon_traci.sumo_world.sumo_arguments``); "": start SUMO
    in this process (libsumo)."""
    traci_order: int = 1
    """This client's TraCI order (``setOrder``) when attached: every client of a SUMO needs its
    own; with several, SUMO runs their commands of a step in this order."""
    platoon_vtypes: tuple[str, ...] = ()
    """The vTypes of the demand whose vehicles are a fleet of controlled trucks, each on its own
    route (``platoon_traci.fleet_loop``); empty: the one platoon behind the HDV."""
    platooning: bool = True
    """A fleet's trucks form platoons (False: every truck drives solo, ``--no-platooning``)."""
    output_format: str = "csv"
    """The trajectories' file format: ``csv`` or ``parquet``."""
    gui_track: str = ""
    """The vehicle sumo-gui follows in a fleet run ("": the first truck to depart)."""
    record_every_s: float = 1.0
    """A fleet's trajectories are recorded this often [s] (the fuel is integrated at every
    step)."""

    @property
    def fleet(self) -> bool:
        """A fleet of trucks from the demand, not the one platoon behind the HDV."""
        return bool(self.platoon_vtypes)

    def __post_init__(self) -> None:
        if self.n_trucks < 1:
            raise ValueError(f"--trucks must be >= 1, got {self.n_trucks}")
        if self.duration_s is not None and not (
            self.duration_s > 0 and math.isfinite(self.duration_s)
        ):
            raise ValueError(f"--duration must be > 0 s, got {self.duration_s:g}")
        if not MIN_STEP_LENGTH_S <= self.step_length_s <= MAX_STEP_LENGTH_S:
            raise ValueError(
                f"--step-length must be in [{MIN_STEP_LENGTH_S:g}, {MAX_STEP_LENGTH_S:g}] s "
                f"(SUMO's time resolution; the control period is a whole number of steps), "
                f"got {self.step_length_s:g}"
            )
        milliseconds = self.step_length_s / MIN_STEP_LENGTH_S
        if abs(milliseconds - round(milliseconds)) > 1e-6:
            raise ValueError(
                f"--step-length must be a whole number of milliseconds (SUMO's time "
                f"resolution), got {self.step_length_s:g}"
            )
        if self.duration_s is not None and self.duration_s < self.step_length_s:
            raise ValueError(
                f"--duration {self.duration_s:g} s is shorter than one step "
                f"(--step-length {self.step_length_s:g} s)"
            )
        if not 0 <= self.seed <= MAX_SEED:
            raise ValueError(f"--seed must be in [0, {MAX_SEED}] (SUMO's range), got {self.seed}")
        if not 0 <= self.leader_initial_gap_m <= MAX_LEADER_GAP_M:
            raise ValueError(
                f"--leader-gap must be in [0, {MAX_LEADER_GAP_M:g}] m, "
                f"got {self.leader_initial_gap_m:g}"
            )
        if not self.fleet and not self.route_edges and not (self.route_from and self.route_to):
            raise ValueError("the route needs its edges, or a first and a last edge")
        if self.output_format not in OUTPUT_FORMATS:
            raise ValueError(
                f"--format must be one of {', '.join(OUTPUT_FORMATS)}, got {self.output_format!r}"
            )
        steps = self.record_every_s / self.step_length_s
        if not (self.record_every_s > 0 and abs(steps - round(steps)) < 1e-6):
            raise ValueError(
                f"--record-every must be a whole number of steps (--step-length "
                f"{self.step_length_s:g} s), got {self.record_every_s:g}"
            )
        if self.gui_track and not self.gui:
            raise ValueError("--gui-track needs --gui")
        if self.platoon_lane is not None and self.platoon_lane < 0:
            raise ValueError(f"--lane must be >= 0, got {self.platoon_lane}")
        if not (self.begin_s >= 0 and math.isfinite(self.begin_s)):
            raise ValueError(f"the begin time must be >= 0 s, got {self.begin_s:g}")
        steps = self.begin_s / self.step_length_s
        if abs(steps - round(steps)) > 1e-6:
            raise ValueError(
                f"the begin time ({self.begin_s:g} s) must be a whole number of steps "
                f"(--step-length {self.step_length_s:g} s)"
            )
        if not self.gui and (
            self.gui_view.screenshot_every_s is not None or self.gui_view.delay_ms is not None
        ):
            raise ValueError("--gui-delay and --screenshot-every need --gui")
        for name in ("tail_margin_m", "route_end_margin_m", "hdv_length_m"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"ScenarioParams.{name} must be >= 0")
        bad = sorted(set(self.vehicle_id_prefix) & set(SUMO_ID_FORBIDDEN))
        if bad:
            raise ValueError(
                f"--vehicle-id-prefix {self.vehicle_id_prefix!r} has a character SUMO does not "
                f"allow in ids: {' '.join(repr(c) for c in bad)}"
            )
        if self.traci_address:
            host, colon, port = self.traci_address.rpartition(":")
            if not (host and colon and port.isdigit() and 0 < int(port) < 65536):
                raise ValueError(
                    f"--traci must be HOST:PORT (e.g. localhost:8813), got {self.traci_address!r}"
                )
            if self.gui:
                raise ValueError(
                    "--gui starts its own sumo-gui: it cannot be combined with --traci"
                )
        if isinstance(self.traci_order, bool) or not isinstance(self.traci_order, int):
            raise ValueError(f"--traci-order must be an integer, got {self.traci_order!r}")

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
