"""docs/api.md: every Python example on the page runs, in order, and prints what it says."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
API_DOC = ROOT / "docs" / "api.md"
BLOCK = re.compile(r"```python\n(.*?)```", re.DOTALL)


def examples() -> list[str]:
    return BLOCK.findall(API_DOC.read_text())


def test_the_page_has_the_promised_examples():
    blocks = examples()
    assert len(blocks) >= 6
    first = [line for line in blocks[0].splitlines() if line.strip()]
    assert len(first) <= 5  # the default scenario in five lines
    controller = next(b for b in blocks if "Simulation(" in b)
    assert len([line for line in controller.splitlines() if line.strip()]) <= 20


@pytest.mark.sumo
@pytest.mark.slow
def test_every_example_runs_and_prints_what_the_page_says(tmp_path, monkeypatch):
    (tmp_path / "sumo_scenarios").symlink_to(ROOT / "sumo_scenarios")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    printed = []
    for block in examples():
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(block, str(API_DOC), "exec"), namespace)  # noqa: S102
        printed.append(out.getvalue())
    # The comments of the page that state an output.
    assert printed[0].strip() == "36.74 L"
    assert printed[1].strip() == "--trucks: must be >= 1, got 0"
    resolved_lines = printed[5].splitlines()
    assert resolved_lines[0] == "343.0" and resolved_lines[1] == "time-gap v2v"
    assert resolved_lines[2] == "True"
    assert (tmp_path / "runs" / "us06-eco" / "summary.json").is_file()
    fuel, overrides, collisions = printed[6].split()
    assert float(fuel) > 0 and int(collisions) == 0
    # The summary's count is the events the run logged (the safety layer acts on our inputs).
    events = namespace["mine"].events
    assert int(overrides) == int((events["kind"] == "safety_override").sum())
    assert printed[7].split() == ["True", "True", "3"]  # a fleet's result
