"""The controllers of a fleet whose platoons form and dissolve (``controllers.formation``).

Each truck owns its controllers for the whole trip, built once when it enters (solvers set up):

* a leader or a solo truck eco-drives with the Eco-NMPC behind whatever is ahead of it, a vehicle
  it knows only by its sensors (the unconnected time-gap band of eq. 14, the forecast of its
  predictor, never an oracle); with nothing in sensor range it follows a free road, a vehicle
  at ``FormationParams.free_road_speed_mps`` in the middle of that band;
* a follower runs the DMPC behind its platoon predecessor's plan (eq. 15-18: the first follower's
  bound at position 1, the string bound behind), received the same instant;
* a joiner runs the first follower's DMPC behind the plan of the last truck of the platoon it
  catches up with, its spacing error counting a part of the gap (``gap_offset_m``) that shrinks at
  ``catch_up_speed_margin_mps``: it closes the gap no faster than that, and its plan keeps the
  safe gap to the target all the way;
* a follower or a joiner with a vehicle of the traffic between it and its V2V predecessor (a
  cut-in) eco-drives behind that vehicle, as a solo truck would, until it is gone;
* a truck that stops at a red light its predecessor passes (``SignalParams.knowledge``)
  plans the stop behind the stop line, a standing obstacle, as a solo truck.

What drives a leader or a solo truck is the strategy's (``FLEET_DESIGNS``): eco's Eco-NMPC,
eco-plus's (its followers' fuel counted for the platoon it leads) or eco-traffic's (the band that
widens with the speed, the gap left charged); dmpc's DMPC behind whatever is ahead with the time
gap; idm's IDM (eq. 21-22), which never platoons. Followers run the DMPC in every strategy that
platoons, as in the one platoon.

Plans travel on the V2V channel of the one platoon (``controllers.v2v``: ``--v2v-delay``,
``--v2v-loss``), each truck's link keyed by its id; a follower or joiner whose partner's newest
plan is missing or too old degrades (``PartnerLink``) and follows its partner as a vehicle without
V2V, as a solo truck does, until plans have come young enough for ``recover_after_s``; it then
closes up to its platoon gap no faster than the catch-up margin, as a joiner. The sensors' noise
(``--gap-noise-std``, ``--speed-noise-std``) is added to what every truck measures, and with
``--estimator kalman`` each truck's Kalman filter (``controllers.estimator``) runs on every
simulation step's noisy readings and its partner's broadcasts, and its controllers act on the
estimates. Solver faults
(``--solver-fault-rate``) draw from a stream per truck (its order of departure) and controller.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

import numpy as np

from controllers.dmpc import DmpcFollower, SpacingBound
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.estimator import KalmanEstimator
from controllers.formation import (
    FOLLOWER,
    JOINER,
    LEADER,
    OPENING,
    Role,
    catch_up_offset_m,
    v2v_order,
)
from controllers.fuel import drag_coefficient
from controllers.idm import IdmDriver
from controllers.interface import Command, Controller, Observation, Plan
from controllers.partner_link import PartnerLink
from controllers.platoon import PlatoonParams, TruckMeasurement, eco_leader
from controllers.predictors import AheadState, Predictor
from controllers.road import RoadProfile
from controllers.safety import PLATOON_TRUCK, STOP_POINT, VEHICLE, SafeGapModel
from controllers.sensors import SensorNoise
from controllers.signal_approach import capped_following, speed_cap_at_steps
from controllers.v2v import V2VChannel


@dataclass(frozen=True)
class FleetDesign:
    """What drives a fleet truck of one strategy when it leads or drives alone."""

    leader: Callable[
        [PlatoonParams, RoadProfile | None, SafeGapModel | None, int, tuple[int, ...]], Controller
    ]
    """Builds the controller of a leader or solo truck from the parameters, its road, the
    safe-gap model of the plans (None: none), the followers it leads and its solver faults'
    stream."""
    platoons: bool = True
    """Its trucks form platoons (followers run the DMPC)."""
    sized: Callable[[PlatoonParams], bool] = lambda params: False
    """The leader's design depends on the followers it leads (one controller per size)."""
    free_road_at_desired_gap: bool = False
    """On a free road the virtual vehicle ahead is at the leader's desired gap (a gap-keeping
    law then holds the free speed); False: in the middle of the Eco-NMPC's band."""


def _unconnected_dmpc(
    params: PlatoonParams, road, safe_gap, n_followers: int, stream: tuple[int, ...]
) -> DmpcFollower:
    del n_followers
    return DmpcFollower(
        params.unconnected_dmpc(),
        spacing_bound=SpacingBound.FIRST_FOLLOWER,
        drag_coeff=params.fuel.nominal_drag_coeff,
        vehicle=params.vehicle,
        road=road,
        fuel=params.fuel,
        min_gap_m=params.safety.min_gap_m,
        safe_gap_rows=safe_gap is not None,
        solver_faults=params.solver_faults,
        fault_stream=stream,
    )


def _free_idm(
    params: PlatoonParams, road, safe_gap, n_followers: int, stream: tuple[int, ...]
) -> IdmDriver:
    del road, safe_gap, n_followers, stream
    return IdmDriver(replace(params.idm, desired_speed_mps=params.formation.free_road_speed_mps))


FLEET_DESIGNS: dict[str, FleetDesign] = {
    "eco": FleetDesign(lambda p, road, safe, n, s: eco_leader(p, p.eco_leader(), road, safe, s)),
    "eco-plus": FleetDesign(
        lambda p, road, safe, n, s: eco_leader(p, p.eco_plus_leader(n), road, safe, s),
        sized=lambda p: p.eco_plus.follower_fuel,
    ),
    "eco-traffic": FleetDesign(
        lambda p, road, safe, n, s: eco_leader(p, p.eco_traffic_leader(n), road, safe, s),
        sized=lambda p: p.eco_traffic.follower_fuel,
    ),
    "dmpc": FleetDesign(_unconnected_dmpc, free_road_at_desired_gap=True),
    "idm": FleetDesign(_free_idm, platoons=False),
}
"""The strategies whose trucks the fleet's controllers drive, by name (``sumo``, ``acc``,
``cacc`` and ``simpla`` are SUMO's car-following)."""
FLEET_STRATEGIES = tuple(FLEET_DESIGNS)


PULLING_AWAY_TOL_MPS = 0.1
"""A vehicle ahead this much below a truck's free-road speed still pulls away [m/s] (the
speeds SUMO reports round to its step's precision)."""


class FleetTruckControl:
    """The controllers of one truck of a fleet, built once (module docstring)."""

    def __init__(
        self,
        params: PlatoonParams,
        road: RoadProfile | None,
        safe_gap: SafeGapModel | None,
        strategy: str = "eco",
        ordinal: int = 0,
    ) -> None:
        """``ordinal``: the truck's place in the order of departure (its solver faults'
        stream)."""
        if strategy not in FLEET_DESIGNS:
            raise ValueError(f"unknown fleet strategy {strategy!r}; choose {FLEET_STRATEGIES}")
        self.params = params
        self.road = road
        self.safe_gap = safe_gap
        self.strategy = strategy
        self.ordinal = ordinal
        self.design = FLEET_DESIGNS[strategy]
        self.sample_time_s = params.dmpc.sample_time_s
        self.horizon_steps = params.preview_steps
        self._sized = self.design.sized(params)
        self._leaders: dict[int, Controller] = {}
        self._free = self._leader(0)
        self._followers: dict[SpacingBound, DmpcFollower] = {}
        self.predictor = Predictor(params.predictor, self.sample_time_s)
        self._active: Controller | None = None
        self.plan: Plan | None = None
        """The plan of its latest command (what its V2V follower receives)."""
        self.spacing_error_m = math.nan
        """Its spacing error behind its V2V predecessor at the latest instant [m]."""
        self.gap_offset_m = 0.0
        self._offset_target: tuple[str, bool] = ("", False)
        self._offset_time = math.nan
        self.link = PartnerLink(
            params.v2v, params.unconnected, params.platoon_gap_m, params.platoon_time_gap_s
        )
        """Its V2V link to its partner (degradation and recovery)."""
        self._partner: str | None = None
        self._rejoining = False
        self._virtual_time_s = math.nan
        self._virtual_offset = 0.0
        self.easing_off = False
        """It leads a platoon that a truck behind is catching up with (``FleetController``)."""
        self._cut_in_ahead = ""
        self._cut_in_offset = 0.0
        self._cut_in_time_s = math.nan
        self.link_events: list[tuple[float, str, str]] = []
        """(time [s], kind, detail) of its link's degradations and recoveries, for the loop."""

    def _leader(self, n_followers: int) -> Controller:
        """The controller of a leader of ``n_followers`` (0: solo), built the first time; one for
        every size only where the strategy's design depends on it."""
        key = n_followers if self._sized else 0
        controller = self._leaders.get(key)
        if controller is None:
            stream = (self.ordinal, 0, key)
            controller = self.design.leader(self.params, self.road, self.safe_gap, key, stream)
            self._leaders[key] = controller
        return controller

    def _follower(self, bound: SpacingBound) -> DmpcFollower:
        """The DMPC of this bound, built the first time the truck follows that way."""
        controller = self._followers.get(bound)
        if controller is None:
            p = self.params
            position = 1 if bound is SpacingBound.FIRST_FOLLOWER else 2
            controller = DmpcFollower(
                p.connected_dmpc(),
                spacing_bound=bound,
                drag_coeff=float(drag_coefficient(position, p.drafting_gap_m, p.fuel)),
                vehicle=p.vehicle,
                road=self.road,
                fuel=p.fuel,
                min_gap_m=p.safety.min_gap_m,
                safe_gap_rows=p.safety.in_plans,
                solver_faults=p.solver_faults,
                fault_stream=(self.ordinal, 1, position),
            )
            self._followers[bound] = controller
        return controller

    def _switch(self, controller: Controller, spacing_error_m: float = math.nan) -> Controller:
        if controller is not self._active:
            controller.forget_plan()
            if isinstance(controller, DmpcFollower) and math.isfinite(spacing_error_m):
                controller.relax_string_bound(spacing_error_m)
            self._active = controller
        return controller

    def _desired_gap_m(self, speed_mps: float) -> float:
        return self.params.platoon_gap_m + self.params.platoon_time_gap_s * speed_mps

    def step(
        self,
        time_s: float,
        m: TruckMeasurement,
        role: Role,
        predecessor_plan: Plan | None,
        predecessor_error_m: float,
        plan_age_s: float = 0.0,
    ) -> Command:
        """One control instant. ``m.connected``: the vehicle directly ahead is the truck's V2V
        predecessor (``role.v2v_predecessor``), whose newest plan received is
        ``predecessor_plan`` (shifted to this instant), ``plan_age_s`` old."""
        ahead = AheadState(time_s, m.predecessor_speed_mps, key=m.ahead_id)
        follows = self.design.platoons and role.role in (FOLLOWER, JOINER, OPENING) and m.connected
        if follows and self._degraded(time_s, role, predecessor_plan, plan_age_s):
            follows = False  # the partner as a vehicle without V2V, as a CACC falls back to ACC
        if follows and predecessor_plan is None:
            follows = False
        if follows:
            self.predictor.observe(ahead)
            offset = self._offset(time_s, m, role)
            error = m.gap_m - self._desired_gap_m(m.speed_mps) - offset
            bound = SpacingBound.STRING if role.position >= 2 else SpacingBound.FIRST_FOLLOWER
            controller = self._switch(self._follower(bound), error)
            observation = Observation(
                gap_m=m.gap_m,
                speed_mps=m.speed_mps,
                accel_mps2=m.accel_mps2,
                predecessor_speed_mps=m.predecessor_speed_mps,
                predecessor_plan=predecessor_plan,
                predecessor_spacing_error_m=predecessor_error_m,
                route_position_m=m.route_position_m,
                gap_offset_m=offset,
                safe_gap=None if self.safe_gap is None else self.safe_gap.for_plans(PLATOON_TRUCK),
            )
            self.spacing_error_m = error
        else:
            self._offset_target = ("", False)
            self.gap_offset_m = 0.0
            self.spacing_error_m = math.nan
            leading = role.size - 1 if role.role == LEADER else 0
            self._free = self._leader(leading)
            controller = self._switch(self._free)
            observation = self._free_observation(time_s, m, ahead)
        command = controller.step(observation)
        self.plan = command.plan
        return command

    def _degraded(self, time_s: float, role: Role, plan: Plan | None, age_s: float) -> bool:
        """Its link's mode behind its partner (``PartnerLink.degrade``); a new partner starts a
        new link. A link that recovers makes the gap it has the start of a catch-up."""
        if role.v2v_predecessor != self._partner:
            self._partner = role.v2v_predecessor
            self.link.reset()
        was = self.link.degraded
        degraded, kind, detail = self.link.degrade(time_s, plan, age_s)
        if kind:
            self.link_events.append((time_s, kind, detail))
        if was and not degraded:
            self._offset_target = ("", False)
            self._rejoining = True
        return degraded

    def _offset(self, time_s: float, m: TruckMeasurement, role: Role) -> float:
        """The joiner's gap offset (``catch_up_offset_m``); a follower's ramps out the same way."""
        target = (role.v2v_predecessor or "", role.role == OPENING)
        p = self.params
        if target != self._offset_target:
            self._offset_target = target
            offset = m.gap_m - self._desired_gap_m(m.speed_mps)
            closing = role.role in (JOINER, OPENING) or self._rejoining
            self.gap_offset_m = offset if closing else 0.0
            self._rejoining = False
        elif role.role == OPENING:
            # Opens to the free policy's gap no faster than the margin.
            elapsed = time_s - self._offset_time
            free = p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps
            most = free - self._desired_gap_m(m.speed_mps)
            step = p.formation.catch_up_speed_margin_mps * elapsed
            self.gap_offset_m = min(most, self.gap_offset_m + step)
        else:
            # No faster than the margin, nor than the road and the truck allow behind the target.
            elapsed = time_s - self._offset_time
            margin = p.formation.catch_up_speed_margin_mps
            if self.road is not None and math.isfinite(m.route_position_m):
                limit = float(self.road.speed_limit_at(m.route_position_m))
                margin = min(margin, max(0.1 * margin, limit - m.predecessor_speed_mps))
            self.gap_offset_m = catch_up_offset_m(self.gap_offset_m, elapsed, margin)
        self._offset_time = time_s
        return self.gap_offset_m

    def _virtual_offset_m(self, time_s: float, speed_mps: float, free_speed_mps: float) -> float:
        """Where the free road's virtual vehicle is within the Eco-NMPC's band [m], above the
        band's lower end. It starts in the middle of the band; with
        ``FormationParams.free_road_virtual_vehicle_moves`` it then drives on at the free-road
        speed, so that a truck cruising slower falls back in the band and is drawn back to that
        speed (a virtual vehicle put back in the middle at every instant lets the truck cruise
        as slowly as the band's soft bounds allow), within the band's ends."""
        # The band of the leader design driving it (eco-traffic's widens with the speed).
        design = self._free.params if isinstance(self._free, EcoNmpcLeader) else None
        eco = design or self.params.eco_leader()
        band = eco.gap_max_m - eco.gap_min_m + eco.band_time_gap_s * speed_mps
        if (
            math.isnan(self._virtual_time_s)
            or not self.params.formation.free_road_virtual_vehicle_moves
        ):
            self._virtual_offset = 0.5 * band
        else:
            elapsed = time_s - self._virtual_time_s
            moved = self._virtual_offset + (free_speed_mps - speed_mps) * elapsed
            self._virtual_offset = min(max(moved, 0.0), band)
        self._virtual_time_s = time_s
        return self._virtual_offset

    def _free_speed_mps(self, m: TruckMeasurement) -> float:
        """The speed it cruises at on a free road: the free-road speed, within its road's limit
        (the lane's limit times its speed factor, at most its top speed), less
        ``FormationParams.cooperative_ease_off_mps`` while a truck catches up with the platoon
        it leads (``easing_off``) [m/s]."""
        limit = math.inf
        if self.road is not None and math.isfinite(m.route_position_m):
            limit = float(self.road.speed_limit_at(m.route_position_m))
        speed = min(self.params.formation.free_road_speed_mps, limit)
        if self.easing_off:
            speed = max(0.0, speed - self.params.formation.cooperative_ease_off_mps)
        return speed

    def _pulling_away(self, m: TruckMeasurement) -> bool:
        """The vehicle ahead drives at least the truck's free-road speed from at least the gap
        the truck would keep to it: the truck cannot close up, so its road counts as free
        (``FormationParams.free_road_when_pulling_away``)."""
        p = self.params
        if not p.formation.free_road_when_pulling_away:
            return False
        kept = p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps
        faster = m.predecessor_speed_mps >= self._free_speed_mps(m) - PULLING_AWAY_TOL_MPS
        return faster and m.gap_m >= kept

    def _free_observation(self, time_s: float, m: TruckMeasurement, ahead: AheadState):
        """Behind a vehicle known by the sensors, or a free road (module docstring)."""
        p = self.params
        safe = None if self.safe_gap is None else self.safe_gap.for_plans(VEHICLE)
        free = False
        offset = 0.0
        if m.stop_point:
            # The stop line of a red light: a standing obstacle (``TruckMeasurement``).
            gap, speed = m.gap_m, 0.0
            forecast = np.zeros(self.horizon_steps + 1)
            safe = None if self.safe_gap is None else self.safe_gap.for_plans(STOP_POINT)
        elif m.ahead_id and not self._pulling_away(m):
            gap, speed = m.gap_m, m.predecessor_speed_mps
            forecast = self.predictor.forecast(ahead, self.horizon_steps)
            offset = self._cut_in_offset_m(time_s, m)
        else:
            speed = self._free_speed_mps(m)
            if isinstance(self._free, IdmDriver):
                gap = p.formation.sensor_range_m
            elif self.design.free_road_at_desired_gap:
                gap = p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps
            else:
                gap = p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps
                gap += self._virtual_offset_m(time_s, m.speed_mps, speed)
            forecast = np.full(self.horizon_steps + 1, speed)
            safe = None  # nothing to keep a gap to
            free = True
        if not free:
            self._virtual_time_s = math.nan
        if not m.ahead_id or m.stop_point or free:
            self._cut_in_ahead = ""  # the next vehicle ahead is new
        cap = speed_cap_at_steps(m.signal_approach, self.sample_time_s, self.horizon_steps)
        if not m.stop_point:
            # Approaching a light: the band neither draws the truck past its cap nor up to a
            # vehicle it lags.
            gap, speed, forecast, offset = capped_following(
                gap,
                speed,
                forecast,
                cap,
                p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps,
                offset,
                p.eco.gap_max_m - p.eco.gap_min_m,
            )
        return Observation(
            gap_m=gap,
            speed_mps=m.speed_mps,
            accel_mps2=m.accel_mps2,
            predecessor_speed_mps=speed,
            preview_speed_mps=forecast,
            connected=False,
            route_position_m=m.route_position_m,
            safe_gap=safe,
            gap_offset_m=offset,
            speed_cap_mps=cap,
        )

    def _cut_in_offset_m(self, time_s: float, m: TruckMeasurement) -> float:
        """The gap offset of a leader or solo truck behind a vehicle of the traffic [m]: a new
        vehicle ahead nearer than the unconnected time gap (a cut-in) starts it at the gap it
        has minus that gap; it ramps to 0 at ``V2VParams.gap_ramp_mps``, as a follower's gap
        does at a cut-in, instead of a brake to open the time gap at once; the plan keeps the
        safe gap throughout (``FormationParams.leader_cut_in_ramp``; False: always 0)."""
        p = self.params
        if not p.formation.leader_cut_in_ramp:
            return 0.0
        if m.ahead_id != self._cut_in_ahead:
            self._cut_in_ahead = m.ahead_id
            wanted = p.unconnected.standstill_gap_m + p.unconnected.time_gap_s * m.speed_mps
            self._cut_in_offset = min(0.0, m.gap_m - wanted)
        elif self._cut_in_offset:
            step = p.v2v.gap_ramp_mps * (time_s - self._cut_in_time_s)
            self._cut_in_offset = min(0.0, self._cut_in_offset + step)
        self._cut_in_time_s = time_s
        return self._cut_in_offset


class FleetController:
    """Every truck's controllers, stepped at one control instant in V2V order (each truck after
    the truck whose plan it follows)."""

    def __init__(self, params: PlatoonParams, safe_gap: SafeGapModel | None, strategy: str):
        self.params = params
        self.safe_gap = safe_gap
        self.strategy = strategy
        self.trucks: dict[str, FleetTruckControl] = {}
        self.sample_time_s = params.dmpc.sample_time_s
        self.channel = V2VChannel(params.v2v, self.sample_time_s)
        """The trucks' V2V channel, a link per sending truck (its id)."""
        self.noise = SensorNoise(params.noise)
        """What every truck's sensors add to what they measure (``--gap-noise-std``,
        ``--speed-noise-std``), one stream drawn in V2V order, or in the order ``sense`` gets
        the trucks."""
        self.estimators: dict[str, KalmanEstimator] = {}
        """Per truck, with ``--estimator kalman``: its filter, run on every simulation step's
        readings (``sense``); the controllers get its estimates."""
        self._departed = 0

    @property
    def senses_every_step(self) -> bool:
        """The estimator wants every simulation step's measurements (``sense``)."""
        return self.params.estimator.filtering

    def add(self, truck_id: str, road: RoadProfile | None, step_s: float = 0.1) -> None:
        """A truck that entered; ``step_s``: the simulation's step, at which ``sense`` runs."""
        self.trucks[truck_id] = FleetTruckControl(
            self.params, road, self.safe_gap, self.strategy, self._departed
        )
        self._departed += 1
        if self.senses_every_step:
            noise = self.params.noise
            self.estimators[truck_id] = KalmanEstimator(
                self.params.estimator, step_s, noise.gap_std_m, noise.speed_std_mps
            )

    def remove(self, truck_id: str) -> None:
        self.trucks.pop(truck_id, None)
        self.estimators.pop(truck_id, None)
        self.channel.forget(truck_id)

    def sense(self, measurements: Mapping[str, TruckMeasurement]) -> None:
        """One simulation step's sensor readings of the trucks, with the sensors' noise, for
        their estimators."""
        for truck, m in measurements.items():
            estimator = self.estimators.get(truck)
            if estimator is None:
                continue
            noisy = self.noise.measure(m)
            key = (m.ahead_id, m.connected, m.stop_point)
            estimator.update(
                noisy.gap_m, noisy.speed_mps, m.accel_mps2, noisy.predecessor_speed_mps, key
            )

    def _measured(self, truck: str, m: TruckMeasurement, plan: Plan | None) -> TruckMeasurement:
        """What the truck's controllers get of ``m``: the measurement with the sensors' noise,
        or its estimator's estimate, a broadcast it has not fused yet fused first."""
        estimator = self.estimators.get(truck)
        if estimator is None:
            return self.noise.measure(m)
        if not estimator.ready:
            self.sense({truck: m})  # a caller that did not sense this step
        link = self.trucks[truck].link
        made = self.channel.last_made_s if plan is not None else math.nan
        if plan is not None and made != link.fused_made_s:
            link.fused_made_s = made  # each message once
            estimator.fuse_broadcast(float(plan.speed_mps[0]), float(plan.accel_mps2[0]))
        gap, speed, accel, speed_ahead, _ = estimator.estimate()
        return replace(
            m, gap_m=gap, speed_mps=speed, accel_mps2=accel, predecessor_speed_mps=speed_ahead
        )

    def take_link_events(self) -> list[tuple[float, str, str, str]]:
        """(time [s], truck, kind, detail) of the links' degradations and recoveries since the
        last call."""
        events = []
        for truck_id, control in self.trucks.items():
            events += [(when, truck_id, kind, detail) for when, kind, detail in control.link_events]
            control.link_events = []
        return sorted(events)

    def step(
        self,
        time_s: float,
        measurements: Mapping[str, TruckMeasurement],
        roles: Mapping[str, Role],
    ) -> dict[str, Command]:
        commands: dict[str, Command] = {}
        targets = [role.v2v_predecessor for role in roles.values() if role.role == JOINER]
        caught_up = {roles[t].platoon_id for t in targets if t is not None and t in roles}
        for truck, control in self.trucks.items():
            role = roles.get(truck)
            control.easing_off = (
                role is not None and role.position == 0 and role.platoon_id in caught_up
            )
        for truck in v2v_order(roles):
            if truck not in measurements:
                continue
            role = roles[truck]
            ahead = role.v2v_predecessor
            plan, error, age = None, math.nan, math.nan
            if ahead is not None:
                plan = self.channel.receive(ahead, time_s)
                age = self.channel.last_age_s
                if ahead in self.trucks:
                    error = self.trucks[ahead].spacing_error_m
            measured = self._measured(truck, measurements[truck], plan)
            command = self.trucks[truck].step(time_s, measured, role, plan, error, age)
            commands[truck] = command
            self.channel.send(truck, time_s, command.plan)
        return commands
