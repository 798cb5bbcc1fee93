"""Only what SUMO, TraCI and sumolib raise for bad input becomes an ``InputError``: a bug in
between (any other exception) reaches the user as itself."""

from __future__ import annotations

import pytest

from controllers.platoon import PlatoonParams
from platoon_traci.cycle import InputError
from platoon_traci.network import read_network
from platoon_traci.options import derived_from_run
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import make_world


class Bug(Exception):
    """Stands for a programming error."""


def _raise(*args, **kwargs):
    raise Bug("a bug")


def test_a_bug_in_reading_the_network_is_not_bad_input(tmp_path, monkeypatch):
    path = tmp_path / "n.net.xml"
    path.write_text("<net/>")
    monkeypatch.setattr("sumolib.net.readNet", _raise)
    with pytest.raises(Bug):
        read_network(path)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("<net><edge id='x'", "lacks the attribute, or names no element, 'version'"),
        ("not xml", "syntax error"),
        (
            "<net version='1.20'><edge id='e' from='a' to='b'><lane id='e_0' index='0' "
            "speed='fast' length='1' shape='0,0 1,0'/></edge></net>",
            "could not convert string to float: 'fast'",
        ),
    ],
)
def test_what_sumolib_raises_for_a_bad_network_is_one_line(tmp_path, text, message):
    path = tmp_path / "n.net.xml"
    path.write_text(text)
    with pytest.raises(InputError, match=f"network {path} cannot be read: .*{message}"):
        read_network(path)


@pytest.mark.sumo
def test_a_bug_in_starting_sumo_is_not_bad_input(monkeypatch):
    monkeypatch.setattr("libsumo.start", _raise)
    scenario = ScenarioParams(duration_s=10.0)
    with pytest.raises(Bug):
        make_world("sumo", scenario, derived_from_run(PlatoonParams(), scenario))


@pytest.mark.sumo
def test_what_sumo_refuses_at_start_is_one_line(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><vehicle id="x" route="nope" depart="0"/></routes>')
    scenario = ScenarioParams(duration_s=10.0, traffic_paths=(str(bad),))
    with pytest.raises(InputError, match="SUMO could not load the scenario: .*'nope'"):
        make_world("sumo", scenario, derived_from_run(PlatoonParams(), scenario))
