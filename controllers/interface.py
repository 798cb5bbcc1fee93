"""The one controller interface: built once, then ``step(observation) -> Command``.

Every controller (Eco-NMPC, DMPC, IDM, and any future one) takes an :class:`Observation` of its
own truck and its predecessor, and returns the input to hold over the next control period with
the trajectory it predicts for itself, which its follower receives over V2V (Algorithm 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from controllers.safety import SafeGap

STATUS_OK = "ok"
"""Solved; every constraint of the original problem holds."""
STATUS_SOFTENED = "softened"
"""Solved, but a softened state constraint is violated (see ``constraint_violation_m``)."""
STATUS_FALLBACK = "fallback"
"""The solver failed; the command comes from the fallback law. Counts as a solver failure."""
FALLBACK_INJECTED = "injected"
"""``Command.fallback_reason`` of a failure forced by ``SolverFaultParams`` (no solve was run)."""

SOLVED_BY_PRIMARY = "primary"
"""``Command.solved_by``: the controller's own solver, at its first attempt (the leader's SQP warm
started from the previous plan, the DMPC's QP, or whichever ``EcoNmpcParams.solver`` names)."""
SOLVED_BY_COLD_RETRY = "cold-retry"
"""``Command.solved_by``: the leader's SQP (``sqp-daqp``) again from a cold start, after the
warm-started attempt did not converge."""
SOLVED_BY_IPOPT = "ipopt"
"""``Command.solved_by``: IPOPT, the ``sqp-daqp`` leader's backup after both SQP attempts."""
SOLVED_BY_FALLBACK = "fallback"
"""``Command.solved_by``: no solver answered; the fallback law (``STATUS_FALLBACK``)."""
SOLVED_BY_LAW = "law"
"""``Command.solved_by``: a controller without a solver (IDM): its law is the answer."""
SOLVED_BY = {
    SOLVED_BY_PRIMARY: "the controller's own solver at its first attempt",
    SOLVED_BY_COLD_RETRY: "the leader's SQP again from a cold start",
    SOLVED_BY_IPOPT: "IPOPT, the leader's backup after both SQP attempts",
    SOLVED_BY_FALLBACK: "the fallback law (the solver failed or a failure was injected)",
    SOLVED_BY_LAW: "a controller without a solver (IDM)",
}
"""Every value of ``Command.solved_by`` and what it means (docs/outputs.md): one closed set for
every controller."""

SOFT_VIOLATION_TOL_M = 1e-3
"""Violations below this [m or m/s] are solver tolerance, not a softened constraint."""


@dataclass(frozen=True)
class Plan:
    """A controller's predicted trajectory over its horizon N, from the current instant."""

    u_mps2: np.ndarray
    """Predicted inputs u_k .. u_{k+N-1} [m/s^2], shape (N,)."""
    accel_mps2: np.ndarray
    """Predicted accelerations a_k .. a_{k+N} [m/s^2], shape (N+1,)."""
    speed_mps: np.ndarray
    """Predicted speeds v_k .. v_{k+N} [m/s], shape (N+1,)."""
    gap_m: np.ndarray
    """Predicted gaps to the predecessor d_k .. d_{k+N} [m], shape (N+1,)."""
    spacing_error_m: np.ndarray | None = None
    """Predicted spacing errors (followers only) [m], shape (N+1,)."""


@dataclass(frozen=True)
class Observation:
    """What a truck knows at a control instant: its own state and its predecessor's."""

    gap_m: float
    """Bumper-to-bumper gap to the predecessor [m]."""
    speed_mps: float
    """Own speed [m/s]."""
    accel_mps2: float
    """Own acceleration [m/s^2]."""
    predecessor_speed_mps: float
    """Predecessor's speed [m/s]."""
    predecessor_plan: Plan | None = None
    """The predecessor's plan of this instant (a controlled truck), received over V2V."""
    preview_speed_mps: np.ndarray | None = None
    """Preview of the HDV's speed at k, k+1, .., k+N [m/s] (trucks following the HDV)."""
    predecessor_spacing_error_m: float = math.nan
    """The predecessor's measured spacing error [m] (for the L-infinity bound of eq. 18)."""
    connected: bool = True
    """The predecessor is the truck's V2V partner (its platoon predecessor, or the HDV for the
    leader). False: a vehicle or a stop point the truck knows only from its sensors; it has no
    plan or preview, and the truck keeps a time gap to it (``UnconnectedFollowingParams``)."""
    route_position_m: float = math.nan
    """The truck's position along its route [m] (odometer frame), where its map (a
    ``RoadProfile``) gives the grade and the speed limit ahead."""
    gap_offset_m: float = 0.0
    """How much of the gap the spacing policy does not count yet [m]: a truck switching
    between its platoon gap and the larger gap of a degraded V2V link starts from the gap it has
    (the offset) and moves to the new policy's as the offset ramps to 0. The DMPC's spacing
    error is gap - d - h v - offset; its safe gap is always kept on the whole gap."""
    safe_gap: SafeGap | None = None
    """The safe gap the plan must keep to the predecessor at every stage (``controllers.safety``:
    the assumptions toward what it is); None: the plan keeps none (the paper's controllers)."""
    speed_cap_mps: np.ndarray | None = None
    """A cap on the truck's own speed at steps k+1..k+T [m/s] (inf: none), its eco-approach to
    a light (``controllers.signal_approach``); the Eco-NMPC keeps it like a speed limit, the
    other controllers ignore it. None: no cap."""

    def predecessor_speed_profile(self, horizon_steps: int) -> np.ndarray:
        """Predecessor speeds at k..k+N [m/s]: its V2V plan, else the HDV preview.

        Without either, the predecessor is assumed to hold its speed.
        """
        if self.predecessor_plan is not None:
            profile = self.predecessor_plan.speed_mps
        elif self.preview_speed_mps is not None:
            profile = np.asarray(self.preview_speed_mps, dtype=float)
        else:
            return np.full(horizon_steps + 1, self.predecessor_speed_mps)
        if profile.shape[0] < horizon_steps + 1:
            raise ValueError(
                f"predecessor profile has {profile.shape[0]} samples, "
                f"the horizon needs {horizon_steps + 1}"
            )
        # The measured speed replaces the first sample: the profile is a forecast from k.
        out = np.array(profile[: horizon_steps + 1], dtype=float)
        out[0] = self.predecessor_speed_mps
        return out


@dataclass(frozen=True)
class Command:
    """A controller's answer at one control instant."""

    u_mps2: float
    """Input to hold over the next control period [m/s^2]."""
    plan: Plan
    """Predicted trajectory (sent to the follower)."""
    status: str = STATUS_OK
    """One of ``STATUS_OK``, ``STATUS_SOFTENED``, ``STATUS_FALLBACK``."""
    solve_time_s: float = 0.0
    """Wall time of the whole step, Python overhead included [s]."""
    constraint_violation_m: float = 0.0
    """Largest violation of a softened state bound [m or m/s]."""
    iterations: int = 0
    """Solver iterations (SQP iterations or QP iterations)."""
    info: dict = field(default_factory=dict)
    """Solver-specific diagnostics."""
    fallback_reason: str = ""
    """Why the command comes from the fallback law (``STATUS_FALLBACK``): the solver's own status
    (OSQP's, e.g. ``maximum iterations reached``; CasADi's ``return_status``, e.g.
    ``Maximum_Iterations_Exceeded``), or ``FALLBACK_INJECTED``. Empty when the solver succeeded."""
    consecutive_failures: int = 0
    """Control instants in a row, this one included, at which this controller fell back [-]; 0
    when it solved."""
    solved_by: str = SOLVED_BY_LAW
    """Which solver answered, one of ``SOLVED_BY``: ``SOLVED_BY_FALLBACK`` exactly when
    ``status`` is ``STATUS_FALLBACK``. Every controller with a solver sets it; the default is
    that of a law without one."""


class Controller(Protocol):
    """Anything that can drive one truck."""

    sample_time_s: float
    """Control period [s]: the command is held this long."""

    def step(self, observation: Observation) -> Command: ...

    def reset(self) -> None:
        """Forget warm starts and running maxima (a new trip)."""
        ...

    def forget_plan(self) -> None:
        """Forget the previous plan and warm start, keep running maxima (the controller takes
        over after another one drove the truck)."""
        ...


def interval_mean_speed(speed_profile_mps: np.ndarray) -> np.ndarray:
    """Mean speed over each sample interval (trapezoid) [m/s], shape (len - 1,).

    Used as the held v_HDV of eq. 6: exact distance for a piecewise-linear speed such as a 1 Hz
    drive cycle.
    """
    return 0.5 * (speed_profile_mps[1:] + speed_profile_mps[:-1])
