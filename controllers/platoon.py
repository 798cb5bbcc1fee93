"""Serial platoon step (Algorithm 1) and the strategies, by name.

The leader solves first; follower i then receives the plan follower i-1 computed at the same
instant (predecessor-following topology, no communication delay).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from controllers.dmpc import DmpcFollower, SpacingBound
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.idm import IdmDriver
from controllers.interface import Command, Controller, Observation
from controllers.params import DmpcParams, EcoNmpcParams, FuelParams, IdmParams, VehicleParams


@dataclass(frozen=True)
class TruckMeasurement:
    """What the sensors of one truck report at a control instant."""

    gap_m: float
    """Bumper-to-bumper gap to the predecessor [m]."""
    speed_mps: float
    """Own speed [m/s]."""
    accel_mps2: float
    """Own acceleration [m/s^2]."""
    predecessor_speed_mps: float
    """Predecessor's speed [m/s]."""


class PlatoonController:
    """A leader and its followers, stepped serially at the same control instants."""

    def __init__(self, controllers: Sequence[Controller], desired_gap_m: float) -> None:
        if not controllers:
            raise ValueError("a platoon needs at least one truck")
        periods = {c.sample_time_s for c in controllers}
        if len(periods) != 1:
            raise ValueError(f"all trucks must share one control period, got {sorted(periods)}")
        self.controllers = list(controllers)
        self.desired_gap_m = desired_gap_m
        self.sample_time_s = periods.pop()

    def __len__(self) -> int:
        return len(self.controllers)

    def reset(self) -> None:
        for controller in self.controllers:
            controller.reset()

    def step(
        self, measurements: Sequence[TruckMeasurement], hdv_preview_mps: np.ndarray
    ) -> list[Command]:
        """One control instant: ``measurements[0]`` is the leader, ``hdv_preview_mps`` the HDV
        speed at k, k+1, ..., k+N [m/s]."""
        if len(measurements) != len(self.controllers):
            raise ValueError(f"{len(measurements)} measurements for {len(self.controllers)} trucks")
        commands: list[Command] = []
        for i, (controller, m) in enumerate(zip(self.controllers, measurements, strict=True)):
            if i == 0:
                observation = Observation(
                    m.gap_m,
                    m.speed_mps,
                    m.accel_mps2,
                    m.predecessor_speed_mps,
                    preview_speed_mps=hdv_preview_mps,
                )
            else:
                predecessor_error = (
                    measurements[i - 1].gap_m - self.desired_gap_m if i > 1 else math.nan
                )
                observation = Observation(
                    m.gap_m,
                    m.speed_mps,
                    m.accel_mps2,
                    m.predecessor_speed_mps,
                    predecessor_plan=commands[i - 1].plan,
                    predecessor_spacing_error_m=predecessor_error,
                )
            commands.append(controller.step(observation))
        return commands


@dataclass(frozen=True)
class PlatoonParams:
    """Everything the controllers of a platoon are built from."""

    vehicle: VehicleParams = field(default_factory=VehicleParams)
    fuel: FuelParams = field(default_factory=FuelParams)
    eco: EcoNmpcParams = field(default_factory=EcoNmpcParams)
    dmpc: DmpcParams = field(default_factory=DmpcParams)
    idm: IdmParams = field(default_factory=IdmParams)

    def __post_init__(self) -> None:
        periods = {self.eco.sample_time_s, self.dmpc.sample_time_s, self.idm.sample_time_s}
        if len(periods) != 1:
            raise ValueError("eco, dmpc and idm must share one control period (sample_time_s)")
        if self.eco.horizon_steps != self.dmpc.horizon_steps:
            raise ValueError("eco and dmpc must share one horizon (horizon_steps)")


def _dmpc_followers(params: PlatoonParams, n_followers: int) -> list[Controller]:
    bounds = [SpacingBound.FIRST_FOLLOWER] + [SpacingBound.STRING] * (n_followers - 1)
    return [DmpcFollower(params.dmpc, params.vehicle, bound) for bound in bounds[:n_followers]]


def _eco(params: PlatoonParams, n_trucks: int) -> PlatoonController:
    leader = EcoNmpcLeader(params.eco, params.vehicle, params.fuel)
    return PlatoonController(
        [leader, *_dmpc_followers(params, n_trucks - 1)], params.dmpc.desired_gap_m
    )


def _dmpc(params: PlatoonParams, n_trucks: int) -> PlatoonController:
    # The baseline leader is a DMPC "follower" of the HDV with the follower-1 bounds.
    leader = DmpcFollower(params.dmpc, params.vehicle, SpacingBound.FIRST_FOLLOWER)
    return PlatoonController(
        [leader, *_dmpc_followers(params, n_trucks - 1)], params.dmpc.desired_gap_m
    )


def _idm(params: PlatoonParams, n_trucks: int) -> PlatoonController:
    return PlatoonController(
        [IdmDriver(params.idm) for _ in range(n_trucks)], params.dmpc.desired_gap_m
    )


STRATEGIES: dict[str, Callable[[PlatoonParams, int], PlatoonController]] = {
    "eco": _eco,
    "dmpc": _dmpc,
    "idm": _idm,
}
"""Controller strategies by name: Eco-NMPC leader + DMPC followers, DMPC for every truck, IDM."""


def build_platoon(
    strategy: str, n_trucks: int, params: PlatoonParams | None = None
) -> PlatoonController:
    """Build the controllers of ``n_trucks`` trucks for ``strategy`` (a key of STRATEGIES)."""
    if strategy not in STRATEGIES:
        raise ValueError(f"unknown strategy {strategy!r}; choose one of {', '.join(STRATEGIES)}")
    if n_trucks < 1:
        raise ValueError(f"a platoon needs at least one truck, got {n_trucks}")
    return STRATEGIES[strategy](params or PlatoonParams(), n_trucks)
