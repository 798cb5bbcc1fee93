"""Serial platoon step (Algorithm 1) and the strategies, by name.

The leader solves first; follower i then receives the plan follower i-1 computed at the same
instant (predecessor-following topology, no communication delay).

Each truck has two controllers: one for following its V2V partner (the HDV for the leader, its
platoon predecessor otherwise), and one for following a predecessor it knows only from its own
sensors (a vehicle that cut in, or a lane end), which keeps a time gap
(``UnconnectedFollowingParams``). The measurement says which applies; the V2V plan of a
predecessor that is not the one actually followed is never used.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from controllers.dmpc import DmpcFollower, SpacingBound
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.fuel import drag_coefficient
from controllers.idm import IdmDriver
from controllers.interface import Command, Controller, Observation
from controllers.params import (
    DmpcParams,
    EcoNmpcParams,
    EcoPlusParams,
    FuelParams,
    IdmParams,
    SafetyParams,
    SolverFaultParams,
    UnconnectedFollowingParams,
    VehicleParams,
)
from controllers.road import RoadProfile
from controllers.sensors import SensorNoise, SensorNoiseParams
from controllers.v2v import V2VChannel, V2VParams


@dataclass(frozen=True)
class TruckMeasurement:
    """What the sensors of one truck report at a control instant."""

    gap_m: float
    """Bumper-to-bumper gap to what the truck follows [m]."""
    speed_mps: float
    """Own speed [m/s]."""
    accel_mps2: float
    """Own acceleration [m/s^2]."""
    predecessor_speed_mps: float
    """Speed of what the truck follows [m/s]."""
    connected: bool = True
    """The truck follows its V2V partner (else a vehicle or stop point known by sensors only)."""
    route_position_m: float = math.nan
    """Own position along the route [m], for the map (grade, speed limits)."""


def spacing_error_m(
    index: int,
    gap_m: float,
    speed_mps: float,
    connected: bool,
    desired_gap_m: float,
    unconnected: UnconnectedFollowingParams,
) -> float:
    """Spacing error of truck ``index`` (0 = leader) under the policy that applies to it [m]:
    gap - d_s behind its V2V partner, gap - (standstill gap + h v) behind anything else; NaN
    for the leader behind the HDV (eq. 14 bounds its gap instead)."""
    if not connected:
        return gap_m - unconnected.standstill_gap_m - unconnected.time_gap_s * speed_mps
    return math.nan if index == 0 else gap_m - desired_gap_m


@dataclass(frozen=True)
class TruckControl:
    """The two controllers of one truck (the same object where one law covers both)."""

    connected: Controller
    """Follows the truck's V2V partner."""
    unconnected: Controller
    """Follows a predecessor known only by measurement, with a time gap."""


class PlatoonController:
    """A leader and its followers, stepped serially at the same control instants."""

    def __init__(
        self,
        trucks: Sequence[TruckControl | Controller],
        desired_gap_m: float,
        unconnected: UnconnectedFollowingParams | None = None,
        v2v: V2VParams | None = None,
        noise: SensorNoiseParams | None = None,
    ) -> None:
        if not trucks:
            raise ValueError("a platoon needs at least one truck")
        self.trucks = [t if isinstance(t, TruckControl) else TruckControl(t, t) for t in trucks]
        periods = {c.sample_time_s for t in self.trucks for c in (t.connected, t.unconnected)}
        if len(periods) != 1:
            raise ValueError(f"all trucks must share one control period, got {sorted(periods)}")
        self.desired_gap_m = desired_gap_m
        self.unconnected = unconnected or UnconnectedFollowingParams()
        self.sample_time_s = periods.pop()
        self._was_connected = [True] * len(self.trucks)
        self.channel = V2VChannel(v2v or V2VParams(), self.sample_time_s, len(self.trucks))
        self.noise = SensorNoise(noise or SensorNoiseParams())

    @property
    def controllers(self) -> list[Controller]:
        """The V2V controllers, leader first."""
        return [t.connected for t in self.trucks]

    def __len__(self) -> int:
        return len(self.trucks)

    def reset(self) -> None:
        for truck in self.trucks:
            truck.connected.reset()
            if truck.unconnected is not truck.connected:
                truck.unconnected.reset()
        self._was_connected = [True] * len(self.trucks)
        self.channel.reset()
        self.noise.reset()

    def spacing_error_m(self, index: int, m: TruckMeasurement) -> float:
        """Truck ``index``'s spacing error under the policy that applies to it [m]."""
        return spacing_error_m(
            index, m.gap_m, m.speed_mps, m.connected, self.desired_gap_m, self.unconnected
        )

    def _switch(self, index: int, m: TruckMeasurement) -> Controller:
        """The controller for this step; a controller taking over forgets its stale plan, and
        a follower rejoining its predecessor starts with a relaxed eq. 18 bound."""
        truck = self.trucks[index]
        controller = truck.connected if m.connected else truck.unconnected
        if m.connected != self._was_connected[index] and truck.connected is not truck.unconnected:
            controller.forget_plan()
            if m.connected and isinstance(controller, DmpcFollower):
                controller.relax_string_bound(self.spacing_error_m(index, m))
        self._was_connected[index] = m.connected
        return controller

    def step(
        self,
        measurements: Sequence[TruckMeasurement],
        hdv_preview_mps: np.ndarray,
        time_s: float = 0.0,
    ) -> list[Command]:
        """One control instant at ``time_s``: ``measurements[0]`` is the leader,
        ``hdv_preview_mps`` the HDV speed at k, k+1, ..., k+N [m/s].

        The measurements pass through the sensor noise; follower i receives its predecessor's
        plan through the V2V channel; without a plan young enough it predicts its predecessor at
        its measured speed."""
        if len(measurements) != len(self.trucks):
            raise ValueError(f"{len(measurements)} measurements for {len(self.trucks)} trucks")
        measurements = [self.noise.measure(m) for m in measurements]
        commands: list[Command] = []
        for i, m in enumerate(measurements):
            # None when no plan is young enough: the follower keeps its controller and predicts
            # its predecessor from measurements (Observation.predecessor_speed_profile).
            plan = self.channel.receive(i - 1, time_s) if i > 0 and m.connected else None
            controller = self._switch(i, m)
            common = dict(
                gap_m=m.gap_m,
                speed_mps=m.speed_mps,
                accel_mps2=m.accel_mps2,
                predecessor_speed_mps=m.predecessor_speed_mps,
                connected=m.connected,
                route_position_m=m.route_position_m,
            )
            if not m.connected:
                observation = Observation(**common)
            elif i == 0:
                observation = Observation(**common, preview_speed_mps=hdv_preview_mps)
            else:
                previous = measurements[i - 1]
                observation = Observation(
                    **common,
                    predecessor_plan=plan,
                    predecessor_spacing_error_m=(
                        self.spacing_error_m(i - 1, previous) if i > 1 else math.nan
                    ),
                )
            command = controller.step(observation)
            commands.append(command)
            if i + 1 < len(self.trucks):
                self.channel.send(i, time_s, command.plan)
        return commands


@dataclass(frozen=True)
class PlatoonParams:
    """Everything the controllers of a platoon are built from."""

    vehicle: VehicleParams = field(default_factory=VehicleParams)
    fuel: FuelParams = field(default_factory=FuelParams)
    eco: EcoNmpcParams = field(default_factory=EcoNmpcParams)
    dmpc: DmpcParams = field(default_factory=DmpcParams)
    idm: IdmParams = field(default_factory=IdmParams)
    unconnected: UnconnectedFollowingParams = field(default_factory=UnconnectedFollowingParams)
    safety: SafetyParams = field(default_factory=SafetyParams)
    solver_faults: SolverFaultParams = field(default_factory=SolverFaultParams)
    """Forced solver failures of the Eco-NMPC and DMPC controllers (none by default)."""
    v2v: V2VParams = field(default_factory=V2VParams)
    """The V2V channel between consecutive trucks (perfect by default, as in the paper)."""
    noise: SensorNoiseParams = field(default_factory=SensorNoiseParams)
    """Noise on what the controllers measure (none by default)."""
    eco_plus: EcoPlusParams = field(default_factory=EcoPlusParams)

    def __post_init__(self) -> None:
        periods = {self.eco.sample_time_s, self.dmpc.sample_time_s, self.idm.sample_time_s}
        if len(periods) != 1:
            raise ValueError("eco, dmpc and idm must share one control period (sample_time_s)")
        # Followers read the first N + 1 samples of their predecessor's plan.
        if self.eco.prediction_steps < self.dmpc.horizon_steps:
            raise ValueError("the leader's plan (eco.prediction_steps) must cover the DMPC horizon")

    @property
    def preview_steps(self) -> int:
        """Samples of the HDV preview the controllers need beyond the current one [-]."""
        return max(
            self.eco.prediction_steps,
            self.eco_plus_leader(0).prediction_steps,
            self.dmpc.horizon_steps,
        )

    def eco_plus_leader(self, n_followers: int) -> EcoNmpcParams:
        """The eco-plus leader's design: eco's, with the additions of ``eco_plus`` switched on
        and the drag coefficients of ``n_followers`` followers at d_s (eq. 12-13)."""
        plus = self.eco_plus
        drags = tuple(
            float(drag_coefficient(i, self.dmpc.desired_gap_m, self.fuel))
            for i in range(1, n_followers + 1)
        )
        return replace(
            self.eco,
            follower_drag_coeffs=drags if plus.follower_fuel else (),
            terminal_kinetic_weight=plus.terminal_kinetic_weight,
            terminal_gap_weight=plus.terminal_gap_weight,
            tail_stages=plus.tail_stages,
            tail_stage_steps=plus.tail_stage_steps,
            hdv_preview_steps=plus.hdv_preview_steps,
            indefinite_qp=plus.indefinite_qp,
            solver=plus.solver,
        )

    def unconnected_dmpc(self) -> DmpcParams:
        """The DMPC behind a predecessor without V2V: time-headway spacing."""
        return replace(
            self.dmpc,
            desired_gap_m=self.unconnected.standstill_gap_m,
            time_headway_s=self.unconnected.time_gap_s,
        )


def _dmpc_truck(
    params: PlatoonParams, position: int, bound: SpacingBound, road: RoadProfile | None
) -> TruckControl:
    drag = float(drag_coefficient(position, params.dmpc.desired_gap_m, params.fuel))
    common = dict(vehicle=params.vehicle, road=road, fuel=params.fuel)
    # Forced failures: each controller of each truck draws from its own stream.
    faults = params.solver_faults
    return TruckControl(
        DmpcFollower(
            params.dmpc,
            spacing_bound=bound,
            drag_coeff=drag,
            solver_faults=faults,
            fault_stream=(position, 0),
            **common,
        ),
        DmpcFollower(
            params.unconnected_dmpc(),
            spacing_bound=SpacingBound.FIRST_FOLLOWER,
            drag_coeff=params.fuel.nominal_drag_coeff,
            solver_faults=faults,
            fault_stream=(position, 1),
            **common,
        ),
    )


def _dmpc_followers(
    params: PlatoonParams, n_followers: int, road: RoadProfile | None
) -> list[TruckControl]:
    bounds = [SpacingBound.FIRST_FOLLOWER] + [SpacingBound.STRING] * (n_followers - 1)
    return [_dmpc_truck(params, i + 1, bound, road) for i, bound in enumerate(bounds[:n_followers])]


def _eco(params: PlatoonParams, n_trucks: int, road: RoadProfile | None) -> PlatoonController:
    leader = EcoNmpcLeader(
        params.eco,
        params.vehicle,
        params.fuel,
        road=road,
        unconnected=params.unconnected,
        solver_faults=params.solver_faults,
        fault_stream=(0, 0),
    )
    return PlatoonController(
        [TruckControl(leader, leader), *_dmpc_followers(params, n_trucks - 1, road)],
        params.dmpc.desired_gap_m,
        params.unconnected,
        params.v2v,
        params.noise,
    )


def _eco_plus(params: PlatoonParams, n_trucks: int, road: RoadProfile | None) -> PlatoonController:
    leader = EcoNmpcLeader(
        params.eco_plus_leader(n_trucks - 1),
        params.vehicle,
        params.fuel,
        road=road,
        unconnected=params.unconnected,
    )
    return PlatoonController(
        [TruckControl(leader, leader), *_dmpc_followers(params, n_trucks - 1, road)],
        params.dmpc.desired_gap_m,
        params.unconnected,
    )


def _dmpc(params: PlatoonParams, n_trucks: int, road: RoadProfile | None) -> PlatoonController:
    # The baseline leader is a DMPC "follower" of the HDV with the follower-1 bounds.
    leader = _dmpc_truck(params, 0, SpacingBound.FIRST_FOLLOWER, road)
    return PlatoonController(
        [leader, *_dmpc_followers(params, n_trucks - 1, road)],
        params.dmpc.desired_gap_m,
        params.unconnected,
        params.v2v,
        params.noise,
    )


def _idm(params: PlatoonParams, n_trucks: int, road: RoadProfile | None) -> PlatoonController:
    # A human driver follows whatever is ahead the same way.
    return PlatoonController(
        [IdmDriver(params.idm) for _ in range(n_trucks)],
        params.dmpc.desired_gap_m,
        params.unconnected,
        params.v2v,
        params.noise,
    )


STRATEGIES: dict[str, Callable[[PlatoonParams, int, RoadProfile | None], PlatoonController]] = {
    "eco": _eco,
    "eco-plus": _eco_plus,
    "dmpc": _dmpc,
    "idm": _idm,
}
"""Controller strategies by name: Eco-NMPC leader + DMPC followers, the eco-plus leader + DMPC
followers, DMPC for every truck, IDM."""


def build_platoon(
    strategy: str,
    n_trucks: int,
    params: PlatoonParams | None = None,
    road: RoadProfile | None = None,
) -> PlatoonController:
    """Build the controllers of ``n_trucks`` trucks for ``strategy`` (a key of STRATEGIES).

    ``road`` is the route's map (grade, speed limits); None is a level road without limits.
    """
    if strategy not in STRATEGIES:
        raise ValueError(f"unknown strategy {strategy!r}; choose one of {', '.join(STRATEGIES)}")
    if n_trucks < 1:
        raise ValueError(f"a platoon needs at least one truck, got {n_trucks}")
    return STRATEGIES[strategy](params or PlatoonParams(), n_trucks, road)
