"""SPaT read back from SUMO (``platoon_traci.spat``): the shipped arterial's fixed-time programs
as SUMO runs them equal their XML; the windows' arithmetic on made-up programs."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree

import pytest

from controllers.signal_approach import GreenWindow
from platoon_traci.spat import SpatReader, green_windows
from platoon_traci.sumo_world import sumo_binary
from sumo_scenarios import paths

ARTERIAL = paths._ROOT / "arterial"


def test_windows_of_a_made_up_program_by_hand():
    # green 30, yellow 3, red 27 for link 0; the other link the opposite way.
    states = ["Gr", "yr", "rG"]
    durations = [30.0, 3.0, 27.0]
    # 10 s into the green: open for 20 + 3 s, then red 27 s, then a full 33 s and so on; the
    # last window open at the 120 s horizon is open-ended.
    assert green_windows(states, durations, 0, 20.0, 0, 120.0) == (
        GreenWindow(0.0, 23.0),
        GreenWindow(50.0, 83.0),
        GreenWindow(110.0, math.inf),
    )
    # In the yellow with 1 s left: the window that is ending, then the next.
    assert green_windows(states, durations, 1, 1.0, 0, 70.0)[:2] == (
        GreenWindow(0.0, 1.0),
        GreenWindow(28.0, 61.0),
    )
    # The other link: red during green and yellow, open for the 27 s of phase 2; a window
    # does not open with a yellow.
    assert green_windows(states, durations, 0, 20.0, 1, 120.0) == (
        GreenWindow(23.0, 50.0),
        GreenWindow(83.0, 110.0),
    )
    # Always green; never green.
    assert green_windows(["G"], [0.0], 0, 0.0, 0, 60.0) == (GreenWindow(0.0, math.inf),)
    assert green_windows(["r", "r"], [10.0, 20.0], 0, 5.0, 0, 60.0) == ()


def _programs() -> dict[str, tuple[float, list[tuple[float, str]]]]:
    """The arterial's programs as its XML states them: light -> (offset, [(duration, state)])."""
    root = ElementTree.parse(ARTERIAL / "arterial.tll.xml").getroot()
    return {
        logic.get("id"): (
            float(logic.get("offset")),
            [(float(p.get("duration")), p.get("state")) for p in logic.iter("phase")],
        )
        for logic in root.iter("tlLogic")
    }


def _state_in_xml(offset: float, phases: list[tuple[float, str]], time_s: float, link: int) -> str:
    """The link's state at ``time_s`` by the XML: SUMO runs a program from ``offset`` before
    time 0, so the cycle position at t is (t - offset) mod cycle."""
    cycle = sum(d for d, _ in phases)
    position = (time_s - offset) % cycle
    for duration, state in phases:
        if position < duration:
            return state[link]
        position -= duration
    raise AssertionError("position beyond the cycle")


@pytest.mark.sumo
def test_fixed_time_programs_read_back_from_sumo_equal_their_xml():
    import libsumo

    programs = _programs()
    assert len(programs) == 11
    libsumo.start(
        [sumo_binary(), "-n", str(ARTERIAL / "arterial.net.xml"), "--no-step-log", "true"]
    )
    try:
        reader = SpatReader(libsumo, horizon_s=200.0)
        checked = 0
        for _ in range(3):
            now = libsumo.simulation.getTime()
            for tls, (offset, phases) in programs.items():
                for link in (0, 4, 8):  # eastbound, westbound, a side street's
                    timing = reader.timing(f"{tls}:{link}")
                    assert timing is not None and not timing.estimated
                    for k in range(400):  # every 0.5 s of the horizon, off the switch times
                        tau = 0.25 + 0.5 * k
                        state = _state_in_xml(offset, phases, now + tau, link)
                        inside = any(w.opens_in_s < tau < w.closes_in_s for w in timing.windows)
                        assert inside == (state in "Ggy"), (tls, link, now, tau, state)
                        checked += 1
            for _ in range(373):  # 37.3 s on: a time inside the phases
                libsumo.simulationStep()
        assert checked == 3 * 11 * 3 * 400
    finally:
        libsumo.close()
