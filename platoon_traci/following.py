"""Who each truck follows: its platoon predecessor, a foreign vehicle that cut in, or a lane end.

Pure logic on the world's snapshots (no SUMO calls), so that it can be tested on made-up scenes.

- ``platoon``: the truck follows its platoon predecessor (the HDV for the leader, truck i-1 for
  follower i) with the V2V link: the predecessor is the vehicle actually ahead in the lane, or
  it is in an adjacent lane (during a lane change) and nothing else is closer in the truck's
  lane. The gap is the route-frame difference of the two, exact across edges.
- ``foreign``: another vehicle is between the truck and its platoon predecessor in the truck's
  lane (a cut-in, or a platoon member other than its predecessor): the truck follows it by
  measurement only.
- ``lane_end``: the truck's lane ends (or turns off the route) within the distance it needs to
  stop comfortably there, and nothing in its own lane ahead of the end covers it (a vehicle that
  is itself before the end must stop there too): it must be ready to stop if it cannot change
  lanes in time. Following a platoon predecessor in another lane does not cover it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from platoon_traci.world import VehicleSnapshot

PLATOON = "platoon"
FOREIGN = "foreign"
LANE_END = "lane_end"
FOLLOW_MODES = (PLATOON, FOREIGN, LANE_END)

LANE_END_DECEL_MPS2 = 1.5
"""Deceleration a truck plans with toward the end of its lane [m/s^2]: the lane end becomes what
it follows once it is within v^2 / (2 b) plus the unconnected spacing policy's distance."""
LANE_END_MARGIN_M = 20.0
"""... plus this margin [m]."""

GAP_TOLERANCE_M = 0.05
"""A leader whose gap is within this of the platoon predecessor's gap is the predecessor [m]."""


@dataclass(frozen=True)
class Followed:
    """What one truck follows at this step."""

    mode: str
    """``platoon``, ``foreign`` or ``lane_end``."""
    gap_m: float
    """Bumper-to-bumper gap to it [m] (to the stop point for ``lane_end``)."""
    speed_mps: float
    """Its speed [m/s] (0 for a lane end)."""
    vehicle_id: str
    """Its id ("" for a lane end)."""
    decel_mps2: float
    """The deceleration it may brake with [m/s^2] (inf for a lane end)."""

    @property
    def connected(self) -> bool:
        """The truck has a V2V link with what it follows."""
        return self.mode == PLATOON


def platoon_gap_m(snaps: Sequence[VehicleSnapshot], index: int) -> float:
    """Route-frame gap of platoon vehicle ``index`` to platoon vehicle ``index - 1`` [m]."""
    ahead = snaps[index - 1]
    return ahead.pos_m - ahead.length_m - snaps[index].pos_m


def lane_end_horizon_m(speed_mps: float, standstill_gap_m: float, time_gap_s: float) -> float:
    """How far ahead a lane end starts to matter at ``speed_mps`` [m]."""
    v = max(speed_mps, 0.0)
    return (
        v * v / (2.0 * LANE_END_DECEL_MPS2) + standstill_gap_m + time_gap_s * v + LANE_END_MARGIN_M
    )


def _demand_mps2(spacing_error_m: float, relative_speed_mps: float) -> float:
    """The acceleration a simple constant-spacing law asks for [m/s^2]: how restrictive a
    vehicle ahead is, to choose between two (the controllers then do the real work)."""
    return 0.2 * spacing_error_m + 0.8 * relative_speed_mps


def identify(
    vehicle_ids: Sequence[str],
    snaps: Sequence[VehicleSnapshot],
    member_decel_mps2: Sequence[float],
    desired_gap_m: float = 5.0,
    standstill_gap_m: float = 5.0,
    time_gap_s: float = 1.5,
) -> list[Followed]:
    """What each truck follows; index 0 is the HDV, 1.. the trucks in platoon order.

    ``member_decel_mps2[i]`` is the braking assumption for platoon vehicle i; ``desired_gap_m``
    is d_s, and ``standstill_gap_m`` and ``time_gap_s`` the spacing policy behind anything
    without V2V.
    """
    out = []
    for i in range(1, len(snaps)):
        me, ahead = snaps[i], snaps[i - 1]
        gap_platoon = platoon_gap_m(snaps, i)
        followed = Followed(
            PLATOON, gap_platoon, ahead.speed_mps, vehicle_ids[i - 1], member_decel_mps2[i - 1]
        )
        if me.leader_id and me.leader_id != vehicle_ids[i - 1]:
            # Something else is in the truck's lane. It is what the truck follows if it is
            # closer than the platoon predecessor (it stands between them), if the predecessor
            # is no longer ahead, or, with the predecessor in another lane, if it asks for less
            # acceleration than the predecessor does.
            foreign = Followed(
                FOREIGN, me.leader_gap_m, me.leader_speed_mps, me.leader_id, me.leader_decel_mps2
            )
            between = me.leader_gap_m < gap_platoon - GAP_TOLERANCE_M
            more_restrictive = _demand_mps2(
                foreign.gap_m - standstill_gap_m - time_gap_s * me.speed_mps,
                foreign.speed_mps - me.speed_mps,
            ) < _demand_mps2(gap_platoon - desired_gap_m, ahead.speed_mps - me.speed_mps)
            if between or gap_platoon < 0.0 or more_restrictive:
                followed = foreign
        in_lane = followed.mode == FOREIGN or me.leader_id == followed.vehicle_id
        covered = in_lane and followed.gap_m < me.lane_end_m
        horizon = lane_end_horizon_m(me.speed_mps, standstill_gap_m, time_gap_s)
        if not covered and me.lane_end_m < horizon:
            followed = Followed(LANE_END, me.lane_end_m, 0.0, "", math.inf)
        out.append(followed)
    return out
