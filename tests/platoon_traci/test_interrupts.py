"""SIGINT and SIGTERM: the mechanism in-process, then sent to a real `platoon run`."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import signal
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

import pandas as pd
import pytest

from controllers.platoon import PlatoonParams, build_platoon
from platoon_traci import interrupts
from platoon_traci.cycle import DriveCycle
from platoon_traci.loop import run_loop
from platoon_traci.records import COLUMNS
from platoon_traci.scenario import ScenarioParams
from platoon_traci.simulation import EVENTS, OUTPUTS, SUMMARY, TRAJECTORIES, make_world

EXIT_CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}


def send(signal_number: int) -> None:
    """Deliver the signal to this thread before returning, and run its Python handler.

    ``os.kill`` of our own process may deliver it to another thread (pytest's, faulthandler's),
    after which the handler runs whenever the main thread next checks: a race a sleep hid.
    ``raise_signal`` delivers it to the calling thread, and the handler runs before it returns.
    """
    signal.raise_signal(signal_number)


# --- the mechanism ---------------------------------------------------------------------------


@pytest.mark.parametrize("signal_number", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_outside_a_deferred_block_raises_at_once(signal_number):
    with pytest.raises(interrupts.Interrupted) as raised, interrupts.handling_signals():
        send(signal_number)
        pytest.fail("the signal did not interrupt")
    assert raised.value.signal_number == signal_number
    assert raised.value.exit_code == EXIT_CODES[signal_number]
    assert raised.value.signal_name in str(raised.value)


def test_inside_a_deferred_block_a_signal_is_recorded_for_the_code_to_poll():
    with interrupts.handling_signals():
        with interrupts.deferred():
            assert not interrupts.requested()
            send(signal.SIGTERM)
            assert interrupts.requested()
            send(signal.SIGINT)  # a second one is recorded, not raised
        with pytest.raises(interrupts.Interrupted) as raised:
            interrupts.raise_if_requested("at 3.0 s")
    assert raised.value.signal_number == signal.SIGTERM  # the first one counts
    assert str(raised.value) == "interrupted by SIGTERM at 3.0 s"
    assert not interrupts.requested()  # forgotten with the handlers


def test_the_previous_handlers_come_back():
    before = {s: signal.getsignal(s) for s in interrupts.SIGNALS}
    with interrupts.handling_signals():
        assert all(signal.getsignal(s) is not before[s] for s in interrupts.SIGNALS)
    assert {s: signal.getsignal(s) for s in interrupts.SIGNALS} == before


def test_without_handling_nothing_is_requested_and_nothing_raises():
    assert not interrupts.requested()
    with interrupts.deferred():
        interrupts.raise_if_requested()


def test_interrupted_is_not_an_ordinary_exception():
    """``except Exception`` must not swallow the user's request to stop."""
    assert issubclass(interrupts.Interrupted, KeyboardInterrupt)
    assert not issubclass(interrupts.Interrupted, Exception)


def test_the_loop_stops_before_the_step_at_which_a_stop_is_requested():
    scenario = ScenarioParams(strategy="dmpc", duration_s=30.0)
    params = PlatoonParams()
    cycle = DriveCycle.from_csv(scenario.cycle_path)
    world = make_world("ideal", scenario, params)
    steps = []
    result = run_loop(
        world,
        build_platoon("dmpc", 4, params, road=world.road),
        cycle,
        300,
        params,
        on_step=steps.append,
        should_stop=lambda: len(steps) >= 57,
    )
    assert result.interrupted and not result.truncated
    assert result.steps == result.recorder.steps == 57
    assert result.recorder.to_frame()["fuel_l"].notna().any()


# --- a real `platoon run` --------------------------------------------------------------------

PLATOON = Path(sys.executable).with_name("platoon")


def start_run(out: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [str(PLATOON), "run", "--quiet", "--out", str(out)],  # the default scenario, in SUMO
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def catches(pid: int, signal_number: int) -> bool:
    """The process has installed a handler for ``signal_number`` (SigCgt of /proc)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("SigCgt:"):
            return bool(int(line.split()[1], 16) >> (signal_number - 1) & 1)
    return False


def wait_for(condition, proc: subprocess.Popen, timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert proc.poll() is None, f"the run ended first: {proc.communicate()}"
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.01)


PROGRESS = re.compile(r"(\d+)/\d+ \[")
"""tqdm's count of steps done, in the progress bar a run draws on a terminal."""


class TerminalRun:
    """A default `platoon run` with its stderr on a pseudo-terminal, so that it draws its
    progress bar: the test sees how many steps the loop has done, without guessing a time."""

    def __init__(self, out: Path) -> None:
        primary, secondary = pty.openpty()
        # A terminal of 24 x 120: tqdm draws nothing on one without columns.
        fcntl.ioctl(secondary, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
        self.proc = subprocess.Popen(
            [str(PLATOON), "run", "--out", str(out)],
            stdout=subprocess.DEVNULL,
            stderr=secondary,
            text=True,
        )
        os.close(secondary)
        self._primary = primary
        self.output = ""

    def _read(self, timeout_s: float) -> bool:
        """Append what the run wrote within ``timeout_s``; False once it closed its stderr."""
        ready, _, _ = select.select([self._primary], [], [], timeout_s)
        if not ready:
            return True
        try:
            chunk = os.read(self._primary, 65536)
        except OSError:  # EIO: the run exited and the terminal closed
            return False
        self.output += chunk.decode(errors="replace")
        return bool(chunk)

    def wait_for_steps(self, steps: int, timeout_s: float = 120.0) -> None:
        deadline = time.monotonic() + timeout_s
        while max(map(int, PROGRESS.findall(self.output)), default=0) < steps:
            assert self.proc.poll() is None, f"the run ended first: {self.output}"
            assert time.monotonic() < deadline, f"timed out: {self.output}"
            self._read(0.1)

    def finish(self, timeout_s: float = 60.0) -> list[str]:
        """Wait for the exit; the lines of stderr that are not the progress bar."""
        deadline = time.monotonic() + timeout_s
        while self._read(1.0):
            assert time.monotonic() < deadline, f"timed out: {self.output}"
        os.close(self._primary)
        self.proc.wait(timeout=timeout_s)
        text = re.sub(r"\x1b\[[0-9;]*[A-Za-z]", "", self.output)
        pieces = (piece.strip() for piece in re.split(r"[\r\n]+", text))
        return [piece for piece in pieces if piece and not PROGRESS.search(piece)]


def stray_files(out: Path) -> list[str]:
    return sorted(p.name for p in out.iterdir() if p.name not in OUTPUTS)


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("signal_number", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_during_the_run_leaves_the_steps_so_far(tmp_path, signal_number):
    out = tmp_path / "run"
    out.mkdir()
    (out / TRAJECTORIES).write_text("stale output of an earlier run\n")
    run = TerminalRun(out)
    run.wait_for_steps(10)  # the loop is running: its bar counts the steps done
    assert not (out / TRAJECTORIES).exists()  # stale outputs went before the loop started
    run.proc.send_signal(signal_number)
    lines = run.finish()

    assert run.proc.returncode == EXIT_CODES[signal_number], run.output
    assert len(lines) == 1, lines
    assert f"interrupted by {signal.Signals(signal_number).name}" in lines[0]
    summary = json.loads((out / SUMMARY).read_text())
    frame = pd.read_csv(out / TRAJECTORIES)
    assert summary["interrupted"] is True and summary["truncated"] is False
    assert 10 <= summary["steps"] < 6000
    assert summary["duration_s"] == pytest.approx(summary["steps"] * 0.1)
    assert f"({summary['steps']} steps)" in lines[0]
    assert tuple(frame.columns) == COLUMNS
    assert len(frame) == 5 * summary["steps"]  # every step so far, for every vehicle
    assert frame["time_s"].max() == pytest.approx((summary["steps"] - 1) * 0.1)
    assert summary["fuel_l"]["total"] == pytest.approx(
        frame.groupby("vehicle_id")["fuel_l"].last().sum()
    )
    events = pd.read_csv(out / EVENTS)  # parses, possibly with no event yet
    assert (events["time_s"].astype(float) < summary["steps"] * 0.1).all()
    assert stray_files(out) == []


@pytest.mark.sumo
@pytest.mark.slow
def test_a_signal_while_the_run_starts_leaves_no_outputs(tmp_path):
    out = tmp_path / "run"
    proc = start_run(out)
    # As soon as the command handles SIGTERM: it is still loading its modules.
    wait_for(lambda: catches(proc.pid, signal.SIGTERM), proc)
    proc.send_signal(signal.SIGTERM)
    _, stderr = proc.communicate(timeout=60)

    assert proc.returncode == 143, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and "interrupted by SIGTERM" in lines[0], stderr
    assert "Traceback" not in stderr
    written = sorted(p.name for p in out.iterdir()) if out.exists() else []
    assert written == []
