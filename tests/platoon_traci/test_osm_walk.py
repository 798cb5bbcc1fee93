"""docs/networks.md, walked: an OSM extract -> network and demand -> a route -> a run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from studies.cli import main
from sumo_scenarios import osm

pytestmark = pytest.mark.sumo
EXTRACT = Path(__file__).with_name("data") / "small_motorway.osm"


def test_from_an_osm_extract_to_a_run(tmp_path, capsys):
    network = osm.import_osm(EXTRACT, tmp_path)
    trips = osm.random_trips(network, tmp_path, period_s=2.0, seed=1, end_s=120.0)
    assert "<trip" in trips.read_text()
    # Choose the route: the motorway's first and last edges, as `platoon edges` lists them.
    capsys.readouterr()
    assert main(["edges", "--net", str(network)]) == 0
    listed = [line.split("\t") for line in capsys.readouterr().out.splitlines()[1:]]
    motorway = [row[0] for row in listed if row[1] == "Testautobahn"]
    first, last = motorway[0], motorway[-1]
    out = tmp_path / "run"
    args = ["run", "--quiet", "--net", str(network), "--from", first, "--to", last]
    assert main([*args, "--traffic", str(trips), "--duration", "60", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions"] == 0 and summary["teleports"] == 0
    assert summary["road"]["route_edges"][0] == first
    assert summary["road"]["route_edges"][-1] == last
    # The extract's ele tags give the road a grade: 12 m up over 3 km.
    assert summary["road"]["elevation_gain_m"] == pytest.approx(12.0, abs=1.5)
    assert summary["road"]["warnings"] == []
