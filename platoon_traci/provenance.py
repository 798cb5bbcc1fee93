"""Where a run's results come from: a fingerprint of the code (with the versions of the
dependencies that decide results) and the content of input files.

Every summary.json records the code's fingerprint and those versions; a sweep identifies its
cases by the fingerprint and by their input files' content (``platoon_sweep.cases``), so results
of other code, other dependencies or other inputs are never taken for this code's.
"""

from __future__ import annotations

import functools
import hashlib
import os
import platform
from importlib import metadata
from pathlib import Path

HASH_LENGTH = 12
"""Hex digits of a fingerprint or a file digest (48 bits)."""
DISTRIBUTION = "sumo-platoon"


CODE_PACKAGES = ("controllers", "platoon_traci", "outputs", "sumo_scenarios")
"""The packages whose source decides what a run computes (``code_fingerprint``)."""

RESULT_DEPENDENCIES = (
    "eclipse-sumo",
    "libsumo",
    "sumolib",
    "traci",
    "casadi",
    "daqp",
    "osqp",
    "numpy",
    "scipy",
    "pandas",
)
"""The installed distributions whose versions decide what a run computes: SUMO (the simulation,
its Python bindings), the solvers and the numerics (``dependency_versions``)."""


@functools.cache
def dependency_versions() -> dict[str, str]:
    """The installed version of each of ``RESULT_DEPENDENCIES`` ("" where it is not installed),
    and Python's: read once per process."""
    versions = {"python": platform.python_version()}
    for name in RESULT_DEPENDENCIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = ""
    return versions


def code_fingerprint() -> str:
    """A hash of the source of ``CODE_PACKAGES`` (every .py file, by path and content) and of
    ``dependency_versions``: what a run records, so that results of other code, or of the same
    code on other versions of SUMO, the solvers or the numerics, are not taken for this code's.
    Files are read again only when one changed (size or time): an edit shows at the next
    call."""
    root = Path(__file__).resolve().parent.parent
    files = [path for package in CODE_PACKAGES for path in sorted((root / package).rglob("*.py"))]
    signature = tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in files)
    dependencies = tuple(sorted(dependency_versions().items()))
    return _fingerprint_of(str(root), signature, dependencies)


@functools.cache
def _fingerprint_of(
    root: str,
    signature: tuple[tuple[str, int, int], ...],
    dependencies: tuple[tuple[str, str], ...],
) -> str:
    digest = hashlib.sha256()
    for path, _, _ in signature:
        digest.update(str(Path(path).relative_to(root)).encode())
        digest.update(Path(path).read_bytes())
    for name, version in dependencies:
        digest.update(f"{name}=={version}\n".encode())
    return digest.hexdigest()[:HASH_LENGTH]


@functools.cache
def _file_digest(path: str, size: int, mtime_ns: int) -> str:
    with open(path, "rb") as handle:
        return hashlib.file_digest(handle, "sha256").hexdigest()[:HASH_LENGTH]


def file_digest(path: str) -> str:
    """The content hash of an input file ("" for no file, "missing:<name>" if absent)."""
    if not path:
        return ""
    try:
        stat = os.stat(path)
    except OSError:
        return f"missing:{Path(path).name}"
    return _file_digest(os.path.realpath(path), stat.st_size, stat.st_mtime_ns)


@functools.cache
def code_version() -> str:
    """The installed package's version ("" when it runs from a checkout without install)."""
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return ""


def code_summary() -> dict[str, object]:
    """summary.json's ``code``: the package version, the fingerprint of its source and of the
    dependencies' versions, and those versions."""
    return {
        "version": code_version(),
        "fingerprint": code_fingerprint(),
        "dependencies": dict(dependency_versions()),
    }
