"""Intelligent Driver Model of eq. 21-22: the human-driven truck baseline."""

from __future__ import annotations

import math
import time

import numpy as np

from controllers.interface import SOLVED_BY_LAW, Command, Observation, Plan
from controllers.params import IdmParams


def idm_acceleration(
    speed_mps: float, gap_m: float, predecessor_speed_mps: float, params: IdmParams | None = None
) -> float:
    """IDM acceleration of eq. 21 [m/s^2], floored at ``-params.max_decel_mps2``.

    ``Delta v`` of eq. 22 is the approach rate v_i - v_{i-1}; a gap <= 0 brakes at the floor.
    """
    p = params or IdmParams()
    if gap_m <= 0.0:
        return -p.max_decel_mps2
    approach_rate = speed_mps - predecessor_speed_mps
    desired_gap = (
        p.jam_distance_m
        + p.time_headway_s * speed_mps
        + speed_mps * approach_rate / (2.0 * math.sqrt(p.max_accel_mps2 * p.comfortable_decel_mps2))
    )
    free_road = (max(speed_mps, 0.0) / p.desired_speed_mps) ** p.accel_exponent
    accel = p.max_accel_mps2 * (1.0 - free_road - (desired_gap / gap_m) ** 2)
    return max(accel, -p.max_decel_mps2)


def idm_equilibrium_gap_m(speed_mps: float, params: IdmParams | None = None) -> float:
    """Gap at which eq. 21 gives zero acceleration behind a leader at the same speed [m]:
    (s0 + v T) / sqrt(1 - (v / v_s)^delta); infinite at and above v_s (no equilibrium)."""
    p = params or IdmParams()
    free_road = (speed_mps / p.desired_speed_mps) ** p.accel_exponent
    if free_road >= 1.0:
        return math.inf
    return (p.jam_distance_m + p.time_headway_s * speed_mps) / math.sqrt(1.0 - free_road)


class IdmDriver:
    """IDM as a controller: the IDM acceleration is the input u, held over the period."""

    def __init__(self, params: IdmParams | None = None) -> None:
        self.params = params or IdmParams()
        self.sample_time_s = self.params.sample_time_s

    def reset(self) -> None:
        """IDM keeps no memory."""

    def forget_plan(self) -> None:
        """IDM keeps no plan."""

    def step(self, observation: Observation) -> Command:
        started = time.perf_counter()
        u = idm_acceleration(
            observation.speed_mps, observation.gap_m, observation.predecessor_speed_mps, self.params
        )
        # A driver announces nothing; the plan holds the current input for one period.
        speed_next = max(0.0, observation.speed_mps + u * self.sample_time_s)
        gap_next = observation.gap_m + self.sample_time_s * (
            observation.predecessor_speed_mps - 0.5 * (observation.speed_mps + speed_next)
        )
        plan = Plan(
            u_mps2=np.array([u]),
            accel_mps2=np.array([observation.accel_mps2, u]),
            speed_mps=np.array([observation.speed_mps, speed_next]),
            gap_m=np.array([observation.gap_m, gap_next]),
        )
        return Command(u, plan, solve_time_s=time.perf_counter() - started, solved_by=SOLVED_BY_LAW)
