"""Traffic lights in SUMO: the trucks plan the stop at a red light, stop there at the standstill
gap, never enter on red, split from the HDV that passed and rejoin it after the green."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
import sumolib
from networks import build_network, static_program

from studies.cli import main

pytestmark = pytest.mark.sumo

LIGHT_X_M = 1200.0
GREEN_S, YELLOW_S, RED_S = 50, 4, 80
"""The light's one program: green while the HDV passes, then red when the trucks arrive."""


@pytest.fixture(scope="module")
def signal_road(tmp_path_factory) -> tuple[str, str, float]:
    """A 3 km road with one signalised crossing at 1.2 km; its fixed-time program; where the
    stop line is along the route [m]."""
    folder = tmp_path_factory.mktemp("signal")
    nodes = (
        '<node id="a" x="0" y="0"/>'
        f'<node id="b" x="{LIGHT_X_M}" y="0" type="traffic_light"/>'
        '<node id="c" x="3000" y="0"/>'
        f'<node id="n" x="{LIGHT_X_M}" y="200"/><node id="s" x="{LIGHT_X_M}" y="-200"/>'
    )
    edges = (
        '<edge id="ab" from="a" to="b" numLanes="1" speed="20"/>'
        '<edge id="bc" from="b" to="c" numLanes="1" speed="20"/>'
        '<edge id="nb" from="n" to="b" numLanes="1" speed="14"/>'
        '<edge id="bs" from="b" to="s" numLanes="1" speed="14"/>'
    )
    net_path = build_network(folder, "signal", nodes, edges)
    net = sumolib.net.readNet(str(net_path), withPrograms=True)
    phases = ((GREEN_S, "G"), (YELLOW_S, "y"), (RED_S, "r"), (300, "G"))
    program = static_program(folder, net_path, "b", phases)
    stop_line = net.getEdge("ab").getLane(0).getLength()
    return str(net_path), str(program), stop_line


def _cycle(path) -> str:
    speeds = [min(15.0, float(t)) for t in range(240)]
    path.write_text("time_s,speed_mps\n" + "".join(f"{t},{v}\n" for t, v in enumerate(speeds)))
    return str(path)


def _run(
    tmp_path, signal_road, strategy: str, signals: str | None = None
) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    """One run of the platoon on the signal road (``signals`` None: the default, reactive):
    its summary, events and trajectories."""
    net, program, _ = signal_road
    out = tmp_path / (signals or "default")
    argv = [
        "run",
        "--net",
        net,
        "--route-edges",
        "ab bc",
        "--additional",
        program,
        "--no-traffic",
        "--strategy",
        strategy,
        "--leader-gap",
        "600",
        "--cycle",
        _cycle(tmp_path / "cycle.csv"),
        "--duration",
        "200",
        *(["--signals", signals] if signals else []),
        "--out",
        str(out),
        "--quiet",
    ]
    assert main(argv) == 0
    summary = json.loads((out / "summary.json").read_text())
    return summary, pd.read_csv(out / "events.csv"), pd.read_csv(out / "trajectories.csv")


def test_the_platoon_stops_for_red_at_the_standstill_gap(tmp_path, signal_road):
    stop_line = signal_road[2]
    summary, events, frame = _run(tmp_path, signal_road, "dmpc")
    assert summary["red_light_entries"] == 0 and summary["collisions"] == 0
    # The lead truck stopped for the red light the HDV had passed on green ...
    red_phase = (frame["time_s"] > GREEN_S + YELLOW_S + 10) & (
        frame["time_s"] < GREEN_S + YELLOW_S + RED_S - 5
    )
    standing = frame[red_phase & (frame["vehicle_id"] == "truck0") & (frame["speed_mps"] < 0.01)]
    assert len(standing) > 100
    # ... planned, at the standstill gap of the spacing behind a stop point (5 m) ...
    assert stop_line - standing["pos_m"].max() == pytest.approx(5.0, abs=0.5)
    # ... its followers at theirs (3 m; the safe-gap model's 2 m is the floor).
    for vid in ("truck1", "truck2", "truck3"):
        still = frame[red_phase & (frame["vehicle_id"] == vid) & (frame["speed_mps"] < 0.01)]
        assert still["gap_m"].min() >= 2.0
        assert still["gap_m"].median() == pytest.approx(3.0, abs=0.5)
    splits = events[events["kind"] == "signal_split"]
    assert list(splits["vehicle_id"]) == ["truck0"]
    assert "hdv passed" in splits["detail"].iloc[0]
    rejoin = events[(events["kind"] == "signal_rejoin") & (events["vehicle_id"] == "truck0")]
    assert len(rejoin) == 1 and rejoin["time_s"].iloc[0] >= GREEN_S + YELLOW_S + RED_S
    # The stop was the controller's: neither the safety layer nor SUMO had to brake it.
    assert summary["safety_overrides"] == 0 and summary["sumo_overrides"] == 0
    assert summary["safety"]["min_standstill_gap_m"]["truck1"] >= 2.0
    # SUMO's SSM device rode along on every truck; nothing came close enough for a conflict.
    ssm = summary["ssm"]
    assert set(ssm["min_ttc_s"]) == {"truck0", "truck1", "truck2", "truck3"}
    assert all(ttc is None or ttc >= 1.5 for ttc in ssm["min_ttc_s"].values())
    assert ssm["thresholds"]["ttc_s"] == 3.0


def test_with_spat_the_platoon_lets_the_hdv_go_early_and_arrives_on_green(tmp_path, signal_road):
    # The HDV passes on green; the light then stays red for 80 s while the platoon, 600 m
    # behind, is still 370 m away. Reactive, the leader follows the HDV until the light turns
    # yellow, brakes at up to 4.2 m/s^2 and the platoon waits at the line; with SPaT (500 m
    # range) it lets the HDV go while the light is still green, slows down under its cap and
    # crosses the line moving, after the red: no truck stops, none brakes hard.
    reactive, reactive_events, _ = _run(tmp_path, signal_road, "eco-traffic", "reactive")
    spat, events, frame = _run(tmp_path, signal_road, "eco-traffic", "spat")
    assert reactive["red_light_stops"] == 4 and spat["red_light_stops"] == 0
    assert spat["stops"] == {"truck0": 0, "truck1": 0, "truck2": 0, "truck3": 0}
    assert spat["red_light_entries"] == 0 and spat["collisions"] == 0
    assert spat["safety_overrides"] == 0 and spat["sumo_overrides"] == 0
    split = events[events["kind"] == "signal_split"]
    assert list(split["vehicle_id"]) == ["truck0"] and "hdv passed" in split["detail"].iloc[0]
    reactive_split = reactive_events[reactive_events["kind"] == "signal_split"]
    assert split["time_s"].iloc[0] < GREEN_S <= reactive_split["time_s"].iloc[0]
    rejoin = events[events["kind"] == "signal_rejoin"]
    assert list(rejoin["vehicle_id"]) == ["truck0"]
    assert rejoin["time_s"].iloc[0] >= GREEN_S + YELLOW_S + RED_S
    trucks = frame[frame["vehicle_id"] != "hdv"]
    assert trucks["accel_mps2"].min() >= -1.6  # the cap's 1 m/s^2, and the lag's overshoot
    # Less fuel for every truck (measured 4.0-4.9 % less).
    for truck, litres in spat["fuel_l"].items():
        assert litres < 0.97 * reactive["fuel_l"][truck], truck


def test_an_actuated_light_is_read_as_an_estimate_and_still_never_entered_on_red(
    tmp_path, signal_road
):
    import libsumo

    from platoon_traci.spat import SpatReader
    from platoon_traci.sumo_world import sumo_binary

    net = signal_road[0]
    phases = ((GREEN_S, "G"), (YELLOW_S, "y"), (RED_S, "r"), (300, "G"))
    actuated = static_program(tmp_path, Path(net), "b", phases, logic_type="actuated")
    libsumo.start([sumo_binary(), "-n", net, "-a", str(actuated), "--no-step-log", "true"])
    try:
        timing = SpatReader(libsumo, horizon_s=200.0).timing("b:0")
    finally:
        libsumo.close()
    # Its windows assume every phase lasts its configured duration: an estimate, so named.
    assert timing is not None and timing.estimated
    assert timing.windows[0].opens_in_s == 0.0
    # SPaT that may be wrong: where the light stays red longer than estimated, the line still
    # bounds the truck (it would cross before the light opens) and the reactive rule stops it.
    summary, _, _ = _run(tmp_path, (net, str(actuated), signal_road[2]), "eco-traffic", "spat")
    assert summary["red_light_entries"] == 0 and summary["collisions"] == 0
