"""Who each truck follows: its platoon predecessor, a foreign vehicle that cut in, or a lane end.

Pure logic on the world's snapshots (no SUMO calls), so that it can be tested on made-up scenes.

- ``platoon``: the truck follows its platoon predecessor (the HDV for the leader, truck i-1 for
  follower i) with the V2V link: the predecessor is the vehicle actually ahead in the lane, or
  it is in an adjacent lane (during a lane change) and nothing else is closer in the truck's
  lane. The gap is the route-frame difference of the two, exact across edges.
- ``foreign``: another vehicle is between the truck and its platoon predecessor in the truck's
  lane (a cut-in, or a platoon member other than its predecessor): the truck follows it by
  measurement only.
- ``lane_end``: the truck's lane ends (or turns off the route) closer than what it follows and
  within ``lane_end_range_m``: it must be ready to stop there if it cannot change lanes.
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

LANE_END_RANGE_M = 400.0
"""A lane end farther than this is not something to follow yet [m]: a truck at 36 m/s braking at
2 m/s^2 needs 324 m."""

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


def identify(
    vehicle_ids: Sequence[str],
    snaps: Sequence[VehicleSnapshot],
    member_decel_mps2: Sequence[float],
    lane_end_range_m: float = LANE_END_RANGE_M,
) -> list[Followed]:
    """What each truck follows; index 0 is the HDV, 1.. the trucks in platoon order.

    ``member_decel_mps2[i]`` is the braking assumption for platoon vehicle i.
    """
    out = []
    for i in range(1, len(snaps)):
        me, ahead = snaps[i], snaps[i - 1]
        gap_platoon = platoon_gap_m(snaps, i)
        followed = Followed(
            PLATOON, gap_platoon, ahead.speed_mps, vehicle_ids[i - 1], member_decel_mps2[i - 1]
        )
        if me.leader_id and me.leader_id != vehicle_ids[i - 1]:
            # Something else is in the truck's lane: it is what the truck follows if it is
            # closer than the platoon predecessor, or if the predecessor is no longer ahead.
            if me.leader_gap_m < gap_platoon - GAP_TOLERANCE_M or gap_platoon < 0.0:
                followed = Followed(
                    FOREIGN,
                    me.leader_gap_m,
                    me.leader_speed_mps,
                    me.leader_id,
                    me.leader_decel_mps2,
                )
        if me.lane_end_m < min(followed.gap_m, lane_end_range_m):
            followed = Followed(LANE_END, me.lane_end_m, 0.0, "", math.inf)
        out.append(followed)
    return out
