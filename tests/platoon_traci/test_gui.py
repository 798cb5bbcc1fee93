"""--gui never changes the numbers; screenshots of the tracked view.

sumo-gui draws on the display it is given or, without one, on a virtual display of its own
(``xvfb-run``; README's test command installs xvfb); with neither the GUI test is skipped.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

pytestmark = pytest.mark.sumo
DISPLAY = os.environ.get("DISPLAY", "")
needs_a_display = pytest.mark.skipif(
    not DISPLAY and shutil.which("xvfb-run") is None,
    reason="needs a display: DISPLAY is not set and xvfb-run (Debian package xvfb) is missing",
)
PLATOON = str(Path(sys.executable).with_name("platoon"))
RUN = ["run", "--quiet", "--duration", "40", "--strategy", "eco"]


def run_with_screenshots(arguments: list[str], every_s: int, shots: Path):
    """`platoon ARGUMENTS` in sumo-gui (on a virtual display where there is none), with a
    screenshot every ``every_s`` simulated seconds into ``shots``."""
    display = [] if DISPLAY else ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24"]
    gui = ["--gui", "--gui-delay", "0", "--screenshot-every", str(every_s), str(shots)]
    return subprocess.run(
        [*display, PLATOON, *arguments, *gui], capture_output=True, text=True, timeout=300
    )


@needs_a_display
def test_gui_and_headless_runs_give_the_same_trajectories(tmp_path):
    shots = tmp_path / "shots"
    gui = run_with_screenshots([*RUN, "--out", str(tmp_path / "gui")], 20, shots)
    assert gui.returncode == 0, gui.stderr
    headless = subprocess.run(
        [PLATOON, *RUN, "--out", str(tmp_path / "headless")],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert headless.returncode == 0, headless.stderr
    a = pd.read_csv(tmp_path / "gui" / "trajectories.csv").drop(columns="solve_time_ms")
    b = pd.read_csv(tmp_path / "headless" / "trajectories.csv").drop(columns="solve_time_ms")
    pd.testing.assert_frame_equal(a, b, rtol=1e-9, atol=1e-9)
    fuel_gui = json.loads((tmp_path / "gui" / "summary.json").read_text())["fuel_l"]
    fuel = json.loads((tmp_path / "headless" / "summary.json").read_text())["fuel_l"]
    assert fuel_gui == pytest.approx(fuel, rel=1e-9)
    pictures = sorted(shots.glob("frame_*.png"))
    assert len(pictures) == 2 and all(p.stat().st_size > 1000 for p in pictures)


def test_screenshots_need_the_gui(tmp_path):
    from studies.cli import main

    code = main([*RUN, "--screenshot-every", "5", str(tmp_path), "--out", str(tmp_path / "o")])
    assert code == 2


@needs_a_display
def test_a_fleet_takes_screenshots_of_the_truck_it_follows(tmp_path):
    shots = tmp_path / "shots"
    fleet = ["run", "--quiet", "--scenario", "corridor", "--duration", "25"]
    done = run_with_screenshots([*fleet, "--out", str(tmp_path / "fleet")], 10, shots)
    assert done.returncode == 0, done.stderr
    pictures = sorted(shots.glob("frame_*.png"))
    assert [p.name for p in pictures] == ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
    assert all(p.stat().st_size > 1000 for p in pictures)
