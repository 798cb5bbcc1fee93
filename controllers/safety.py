"""The safety layer: the largest speed a truck may take next so that it can always stop in time.

Whatever a controller commands, the step loop caps each truck's next speed with these bounds
before the speed goes to SUMO, at every simulation step. The argument is a braking one on SUMO's
ballistic update (position advances by the mean of the old and new speed over a step dt):

- the truck holds its next speed v' for one step (it reacts one step late), then brakes at
  b_f = min(its emergency deceleration, b_l): it needs dt (v + v') / 2 + v'^2 / (2 b_f). (A
  follower that brakes harder than its leader can stop far enough behind it and still touch it
  on the way; with b_f <= b_l the gap is smallest at standstill, so the bound is sufficient.);
- the vehicle ahead brakes at b_l from now on and needs v_l^2 / (2 b_l); when its next speed
  v_l' is already known (a platoon member that moves before the truck in the serial loop), it
  needs dt (v_l + v_l') / 2 + v_l'^2 / (2 b_l);
- the gap left when both have stopped must be at least ``min_gap_m``; braking in whole steps
  travels up to b_f dt^2 / 8 more than the continuous v'^2 / (2 b_f), which is added.

A stop point (the end of a lane that does not continue on the route) is a vehicle standing
still (``leader_decel_mps2 = inf``). The bound is the positive root of a quadratic in v'; when
even v' = 0 cannot keep the gap, the answer is 0 (the layer then asks for more than the brakes
give: counted, never hidden).
"""

from __future__ import annotations

import math


def safe_speed_mps(
    gap_m: float,
    speed_mps: float,
    leader_speed_mps: float,
    *,
    step_s: float,
    own_decel_mps2: float,
    leader_decel_mps2: float,
    min_gap_m: float,
    leader_next_speed_mps: float | None = None,
) -> float:
    """Largest next speed [m/s] from which the truck can still stop behind the vehicle ahead.

    Parameters
    ----------
    gap_m : bumper-to-bumper gap now [m]
    speed_mps : the truck's speed now [m/s]
    leader_speed_mps : the speed of the vehicle ahead now [m/s] (0 for a stop point)
    step_s : simulation step dt [s]
    own_decel_mps2 : the truck's emergency deceleration b_f [m/s^2]
    leader_decel_mps2 : the deceleration b_l the vehicle ahead may brake with [m/s^2] (inf for a
        stop point)
    min_gap_m : gap to keep after both have stopped [m]
    leader_next_speed_mps : the leader's speed at the end of this step, when it is known [m/s]
    """
    v_l = max(leader_speed_mps, 0.0)
    if leader_next_speed_mps is None:
        leader_travel = v_l * v_l / (2.0 * leader_decel_mps2)
    else:
        v_next = max(leader_next_speed_mps, 0.0)
        leader_travel = 0.5 * step_s * (v_l + v_next) + v_next * v_next / (2.0 * leader_decel_mps2)
    # Planning to brake harder than the vehicle ahead would only keep the gap at standstill,
    # not on the way there: the truck counts on no more than the leader's deceleration.
    b = min(own_decel_mps2, leader_decel_mps2)
    # Braking in whole steps overshoots v'^2 / (2 b) by at most b dt^2 / 8 (in the last step).
    budget = (
        gap_m
        - min_gap_m
        + leader_travel
        - 0.5 * step_s * max(speed_mps, 0.0)
        - 0.125 * b * step_s * step_s
    )
    if budget <= 0.0:
        return 0.0
    # v'^2 / (2 b) + v' dt / 2 = budget
    half = 0.5 * b * step_s
    return -half + math.sqrt(half * half + 2.0 * b * budget)


def stopping_distance_m(speed_mps: float, decel_mps2: float) -> float:
    """Distance to stop from ``speed_mps`` at a constant ``decel_mps2`` [m]."""
    return max(speed_mps, 0.0) ** 2 / (2.0 * decel_mps2)
