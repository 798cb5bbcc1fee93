"""How one truck follows its V2V partner, for the one platoon and for fleets alike: the link's
degradation and recovery, and the gap ramp between spacing policies.

A truck whose partner's newest plan is missing or older than ``V2VParams.degrade_after_s``
follows the partner as a vehicle without V2V (the way a CACC falls back to ACC), and back once
plans have come young enough for ``recover_after_s`` (hysteresis); each switch is an event. On a
switch of spacing policy the truck does not jump to the new policy's gap: the part of its gap the
new policy does not count yet (its gap offset) ramps to 0 at ``gap_ramp_mps``.
"""

from __future__ import annotations

import math

from controllers.params import UnconnectedFollowingParams
from controllers.v2v import V2VParams

_TOLERANCE_S = 1e-9


class PartnerLink:
    """One truck's view of its V2V link and the gap offset it keeps (module docstring)."""

    def __init__(
        self,
        v2v: V2VParams,
        unconnected: UnconnectedFollowingParams,
        desired_gap_m: float,
        time_gap_s: float,
    ) -> None:
        self.v2v = v2v
        self.unconnected = unconnected
        self.desired_gap_m = desired_gap_m
        """d_s, or d0 of the time-gap policy, behind the V2V partner [m]."""
        self.time_gap_s = time_gap_s
        """h of the spacing policy behind the V2V partner [s]."""
        self.reset()

    def reset(self) -> None:
        self.degraded = False
        """The partner's plans are missing or too old: it follows the partner as a vehicle."""
        self.gap_offset_m = 0.0
        """The part of its gap its spacing policy does not count yet [m]
        (``Observation.gap_offset_m``)."""
        self._fresh_since = math.nan
        self._mode: object = None
        self._offset_time = math.nan
        self.fused_made_s = math.nan
        """When the newest V2V message the estimator fused was made [s] (each once)."""

    def degrade(self, time_s: float, plan: object | None, age_s: float) -> tuple[bool, str, str]:
        """The link's mode at ``time_s`` given the partner's newest plan (None: none) and its
        age [s]: (degraded, event kind, detail), the kind "" when the mode did not switch."""
        p = self.v2v
        fresh = plan is not None and age_s <= p.degrade_after_s + _TOLERANCE_S
        if not fresh:
            self._fresh_since = math.nan
            if not self.degraded:
                self.degraded = True
                why = "no plan" if plan is None else f"plan {age_s:.1f} s old"
                return True, "v2v_degraded", why
            return True, "", ""
        if math.isnan(self._fresh_since):
            self._fresh_since = time_s
        recovered = time_s - self._fresh_since >= p.recover_after_s - _TOLERANCE_S
        if self.degraded and recovered:
            self.degraded = False
            detail = f"plans {age_s:.1f} s old for {p.recover_after_s:g} s"
            return False, "v2v_restored", detail
        return self.degraded, "", ""

    def ramp(self, time_s: float, gap_m: float, speed_mps: float, mode: object) -> float:
        """The gap offset at ``time_s`` [m]. ``mode`` is what the truck follows by which policy:
        False its partner over V2V, True its partner degraded, any other value a vehicle of its
        own (a cut-in, ramped like a degradation), None anything else (no offset). On a switch
        between two modes the offset is the gap it has minus the new policy's, then it ramps to
        0 at ``V2VParams.gap_ramp_mps``."""
        previous, self._mode = self._mode, mode
        offset = self.gap_offset_m
        if mode is None:
            offset = 0.0
        elif previous is not None and previous != mode:
            if mode is not False:
                wanted = self.unconnected.standstill_gap_m + self.unconnected.time_gap_s * speed_mps
            else:
                wanted = self.desired_gap_m + self.time_gap_s * speed_mps
            offset = gap_m - wanted
        elif offset != 0.0:
            step = self.v2v.gap_ramp_mps * (time_s - self._offset_time)
            offset = math.copysign(max(0.0, abs(offset) - step), offset)
        self._offset_time = time_s
        self.gap_offset_m = offset
        return offset
