"""Attaching to a SUMO that someone else started (``ScenarioParams.traci_address``): the same trip
as through libsumo, and one clear line for a SUMO that does not match the scenario."""

from __future__ import annotations

import contextlib
from dataclasses import replace

import pandas as pd
import pytest
from sumo_trips import serve_sumo, trip

from controllers.platoon import PlatoonParams
from platoon_traci.cycle import InputError
from platoon_traci.options import derived_from_run
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world
from platoon_traci.sumo_world import SumoLaunch, parse_traci_address

TRIP_S = 60.0


def _launch(scenario: ScenarioParams) -> SumoLaunch:
    return make_world("sumo", scenario, derived_from_run(PlatoonParams(), scenario), connect=False)


@pytest.mark.sumo
def test_an_attached_trip_equals_the_libsumo_trip_exactly(tmp_path):
    """60 s of the default scenario (US06 on the highway, its traffic): TraCI sends doubles, so
    every value of every step is equal, bit for bit (tolerance 0)."""
    scenario = ScenarioParams(duration_s=TRIP_S)
    arguments = _launch(scenario).arguments(tmp_path / "platoon.rou.xml")
    sumo = serve_sumo(arguments, tmp_path / "sumo.log")
    try:
        attached, attached_events, attached_collisions = trip(
            replace(scenario, traci_address=sumo.address)
        )
    finally:
        # The only client closed: SUMO ends by itself, cleanly.
        code = sumo.stop()
    assert code == 0, (tmp_path / "sumo.log").read_text()
    own, own_events, own_collisions = trip(scenario)
    assert len(own) == (scenario.n_trucks + 1) * round(TRIP_S / scenario.step_length_s)
    pd.testing.assert_frame_equal(attached, own, check_exact=True)
    assert attached_events == own_events and attached_collisions == own_collisions
    assert set(own["vehicle_id"]) == {"hdv", "truck0", "truck1", "truck2", "truck3"}


def _replaced(arguments: list[str], option: str, value: str) -> list[str]:
    arguments = list(arguments)
    arguments[arguments.index(option) + 1] = value
    return arguments


@pytest.mark.sumo
@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            lambda a: _replaced(a, "--step-length", "0.2"),
            r"runs steps of 0\.2 s, the scenario 0\.1 s \(--step-length\)",
        ),
        (
            lambda a: _replaced(a, "--begin", "10"),
            r"is at time 10 s, the scenario begins at 0 s",
        ),
        (
            lambda a: _replaced(a, "--route-files", a[a.index("--route-files") + 1].split(",")[1]),
            r"has not loaded the platoon's route file \(no 'platoon_hdv'\)",
        ),
    ],
    ids=["step-length", "begin", "no-platoon"],
)
def test_a_sumo_that_does_not_match_is_refused_naming_the_mismatch(tmp_path, change, message):
    scenario = ScenarioParams(duration_s=TRIP_S)
    arguments = change(_launch(scenario).arguments(tmp_path / "platoon.rou.xml"))
    sumo = serve_sumo(arguments, tmp_path / "sumo.log")
    try:
        with pytest.raises(InputError, match=message) as refused:
            make_world(
                "sumo",
                replace(scenario, traci_address=sumo.address),
                derived_from_run(PlatoonParams(), scenario),
            )
        assert "\n" not in str(refused.value)
        assert str(refused.value).startswith(f"SUMO at {sumo.address} ")
    finally:
        # The refused client closed its connection: SUMO ends without waiting for it.
        with contextlib.suppress(Exception):
            sumo.stop()


def test_nobody_listening_is_one_line(monkeypatch):
    monkeypatch.setattr("platoon_traci.sumo_world.ATTACH_RETRIES", 0)
    from sumo_trips import free_port

    scenario = ScenarioParams(duration_s=TRIP_S, traci_address=f"127.0.0.1:{free_port()}")
    with pytest.raises(InputError, match=r"cannot attach to SUMO at 127\.0\.0\.1:\d+: Could not"):
        make_world("sumo", scenario, derived_from_run(PlatoonParams(), scenario))


@pytest.mark.parametrize(
    ("address", "expected"),
    [("localhost:8813", ("localhost", 8813)), ("[::1]:9000", ("::1", 9000))],
)
def test_traci_addresses_are_host_and_port(address, expected):
    assert parse_traci_address(address) == expected


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"traci_address": "8813"}, "--traci must be HOST:PORT"),
        ({"traci_address": "localhost:0"}, "--traci must be HOST:PORT"),
        ({"traci_address": "localhost:1", "gui": True}, "cannot be combined with"),
        ({"traci_order": 1.5}, "--traci-order must be an integer"),
    ],
)
def test_scenario_refuses_bad_traci_settings(kwargs, message):
    with pytest.raises(ValueError, match=message):
        ScenarioParams(**kwargs)


def test_attaching_with_the_ssm_device_is_refused_before_connecting(tmp_path):
    scenario = ScenarioParams(duration_s=TRIP_S, traci_address="127.0.0.1:1")
    with pytest.raises(InputError, match="SSM device's file is complete only once SUMO ends"):
        make_world(
            "sumo",
            scenario,
            derived_from_run(PlatoonParams(), scenario),
            ssm_file=str(tmp_path / "ssm.xml"),
        )
