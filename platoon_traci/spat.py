"""Signal phase and timing (SPaT) of SUMO's traffic lights, as a roadside unit broadcasts it.

``SpatReader`` reads, through SUMO's ``trafficlight`` domain, the program a light runs, its
current phase and the time of its next switch, and turns them into the green windows of one
link (``controllers.signal_approach.SignalTiming``): a fixed-time program's are exact; an
actuated one's assume every phase to come lasts its configured duration, and say so
(``SignalTiming.estimated``). It also counts the vehicles halted before a link's stop line
(the queue a truck's sensors and V2I see). Every light is read at most once per step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from controllers.signal_approach import GreenWindow, SignalTiming

GREEN_STATES = frozenset("Gg")
"""SUMO link states in which a vehicle may cross the stop line: green with priority and
green that yields (the conflicting flows it yields to are SUMO's right-of-way, not a light)."""
YELLOW_STATES = frozenset("yY")
"""... and the yellow that follows a green: a window ends where the light turns red. A
vehicle that cannot stop crosses on yellow (SUMO's rule, and the permissive yellow rule of
most road codes); ``SignalParams.green_margin_s`` keeps the crossing before the red."""
TLS_TYPE_STATIC = 0
"""``traci.constants.TRAFFICLIGHT_TYPE_STATIC``: a fixed-time program."""


def green_windows(
    states: Sequence[str],
    durations_s: Sequence[float],
    phase: int,
    remaining_s: float,
    link: int,
    horizon_s: float,
) -> tuple[GreenWindow, ...]:
    """The green windows of ``link`` over the next ``horizon_s`` [s] of a program with phase
    ``states`` and ``durations_s``, now in ``phase`` with ``remaining_s`` of it left: runs of
    consecutive green phases and the yellow after them, merged; the last one open-ended (inf)
    if open at the horizon. A window opens with a green, not with a yellow."""
    if sum(durations_s) <= 0.0:
        green = states[phase][link] in GREEN_STATES
        return (GreenWindow(0.0, math.inf),) if green else ()
    windows: list[GreenWindow] = []
    opened: float | None = None
    t, index, length = 0.0, phase, max(remaining_s, 0.0)
    if states[phase][link] in YELLOW_STATES:
        opened = 0.0  # the yellow of a green that is ending
    while t < horizon_s:
        state = states[index][link]
        green = state in GREEN_STATES or (opened is not None and state in YELLOW_STATES)
        if green and opened is None:
            opened = t
        elif not green and opened is not None:
            windows.append(GreenWindow(opened, t))
            opened = None
        t += length
        index = (index + 1) % len(states)
        length = durations_s[index]
    if opened is not None:
        windows.append(GreenWindow(opened, math.inf))
    return tuple(windows)


class SpatReader:
    """SPaT of the lights of one SUMO run (module docstring); ``api`` is ``traci`` or
    ``libsumo``."""

    def __init__(self, api, horizon_s: float) -> None:
        self.api = api
        self.horizon_s = horizon_s
        self._programs: dict[tuple[str, str], tuple[list[str], list[float], bool]] = {}
        self._links: dict[str, list[str]] = {}
        self._step_time = math.nan
        self._timings: dict[str, SignalTiming] = {}
        self._phases: dict[str, tuple[int, float, tuple[list[str], list[float], bool]]] = {}
        self._halted: dict[str, int] = {}

    def _new_step(self) -> float:
        now = self.api.simulation.getTime()
        if now != self._step_time:
            self._step_time = now
            self._timings.clear()
            self._phases.clear()
            self._halted.clear()
        return now

    def _program(self, tls: str) -> tuple[list[str], list[float], bool]:
        program = self.api.trafficlight.getProgram(tls)
        key = (tls, program)
        known = self._programs.get(key)
        if known is None:
            logic = next(
                (
                    lg
                    for lg in self.api.trafficlight.getAllProgramLogics(tls)
                    if lg.programID == program
                ),
                None,
            )
            if logic is None:  # "off" or a program SUMO made up: nothing to broadcast
                known = ([], [], True)
            else:
                known = (
                    [p.state for p in logic.phases],
                    [float(p.duration) for p in logic.phases],
                    logic.type != TLS_TYPE_STATIC,
                )
            self._programs[key] = known
        return known

    def timing(self, signal_id: str) -> SignalTiming | None:
        """The green windows of link ``"<tls>:<link index>"`` (a snapshot's ``signal_id``) from
        now; None when the light runs no program SUMO can tell (switched off)."""
        now = self._new_step()
        known = self._timings.get(signal_id)
        if known is not None:
            return known
        tls, _, link_text = signal_id.rpartition(":")
        phase_state = self._phases.get(tls)
        if phase_state is None:
            program = self._program(tls)
            phase = self.api.trafficlight.getPhase(tls)
            remaining = self.api.trafficlight.getNextSwitch(tls) - now
            phase_state = self._phases[tls] = (phase, remaining, program)
        phase, remaining, (states, durations, estimated) = phase_state
        if not states:
            return None
        windows = green_windows(states, durations, phase, remaining, int(link_text), self.horizon_s)
        timing = self._timings[signal_id] = SignalTiming(windows, estimated)
        return timing

    def queued(self, signal_id: str) -> int:
        """Vehicles halted on the lane before link ``signal_id``'s stop line (SUMO's
        ``getLastStepHaltingNumber``; the truck asking, if halted there, included)."""
        self._new_step()
        tls, _, link_text = signal_id.rpartition(":")
        lanes = self._links.get(tls)
        if lanes is None:
            lanes = self._links[tls] = [
                links[0][0] if links else ""
                for links in self.api.trafficlight.getControlledLinks(tls)
            ]
        lane = lanes[int(link_text)]
        if not lane:
            return 0
        count = self._halted.get(lane)
        if count is None:
            count = self._halted[lane] = self.api.lane.getLastStepHaltingNumber(lane)
        return count
