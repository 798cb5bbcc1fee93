"""The package as others depend on it: one version, its licence, its changelog, its type
information, and the checkers CI runs (ruff, ruff format, mypy) as tests, so that the one test
command of `.ci/run` runs them all."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
TYPED_PACKAGES = ("controllers", "platoon_traci", "platoon_sweep")


def checker(*args: str) -> subprocess.CompletedProcess[str]:
    """A checker run as `python -m ...` from the repository root, as a contributor runs it."""
    return subprocess.run(
        [sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True, timeout=600
    )


def test_platoon_version_prints_the_one_version_of_pyproject(capsys):
    from studies.cli import build_parser

    with pytest.raises(SystemExit) as exited:
        build_parser().parse_args(["--version"])
    assert exited.value.code == 0
    assert capsys.readouterr().out.strip() == f"platoon {PYPROJECT['project']['version']}"


def test_the_changelog_has_the_version_and_every_release_before_it():
    releases = re.findall(r"^## \[(\d+\.\d+\.\d+)\]", (ROOT / "CHANGELOG.md").read_text(), re.M)
    assert releases[0] == PYPROJECT["project"]["version"]
    assert releases == sorted(releases, key=lambda v: tuple(map(int, v.split("."))), reverse=True)
    assert releases[-1] == "0.1.0"


def test_the_licence_file_is_the_licence_pyproject_states():
    assert PYPROJECT["project"]["license"] == "MIT"
    assert PYPROJECT["project"]["license-files"] == ["LICENSE"]
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")


@pytest.mark.parametrize("package", TYPED_PACKAGES)
def test_typed_packages_ship_py_typed(package):
    assert (ROOT / package / "py.typed").is_file()
    assert "py.typed" in PYPROJECT["tool"]["setuptools"]["package-data"][package]
    assert package in PYPROJECT["tool"]["mypy"]["files"]


def test_ruff_check_passes():
    done = checker("ruff", "check", ".")
    assert done.returncode == 0, done.stdout + done.stderr


def test_ruff_format_check_passes():
    done = checker("ruff", "format", "--check", ".")
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.slow
def test_mypy_passes_on_the_typed_packages():
    done = checker("mypy")
    assert done.returncode == 0, done.stdout + done.stderr


def test_no_tracked_text_file_holds_a_merge_conflict_marker():
    # A marker once landed in docs/outputs.md through a merge; Markdown renders it silently.
    tracked = subprocess.run(
        ["git", "ls-files", "*.py", "*.md", "*.toml", "*.yml", "*.txt", "*.xml", "*.cfg"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    if tracked.returncode != 0:
        pytest.skip("not a git checkout")
    marker = re.compile(r"^(<{7} |>{7} |={7}$)", re.MULTILINE)
    found = [
        name
        for name in tracked.stdout.split()
        if (ROOT / name).is_file() and marker.search((ROOT / name).read_text(errors="replace"))
    ]
    assert found == []
