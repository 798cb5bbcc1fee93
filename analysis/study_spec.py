"""What a scenario study's report shows (``StudyReportSpec``): its title, introduction and
optional sections."""

from __future__ import annotations

from dataclasses import dataclass

SECTIONS = ("traffic", "route")
"""Optional parts of the report: ``traffic`` (lane changes, cut-ins, overrides, the HDV held
back), ``route`` (engine power; the elevation panel of the route figure shows whenever the road
has a grade)."""


@dataclass(frozen=True)
class StudyReportSpec:
    """What a study's report shows."""

    title: str
    """The report's heading."""
    intro: str = ""
    """Markdown after the heading: what was run and why."""
    sections: tuple[str, ...] = ()
    """Optional parts (``SECTIONS``)."""

    def __post_init__(self) -> None:
        unknown = [s for s in self.sections if s not in SECTIONS]
        if unknown:
            raise ValueError(f"unknown report section(s) {', '.join(unknown)}")
