"""Small hand-made SUMO networks for tests, built with the netconvert of the eclipse-sumo wheel.

Nodes lie on the x axis every 1000 m (``n0`` at 0), ramps 20 m to the right; every edge is
straight, so lane lengths are the node spacing minus what the junctions take.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import sumo


def build_network(folder: Path, name: str, nodes: str, edges: str, connections: str = "") -> Path:
    """Write plain-XML nodes, edges and connections into ``folder`` and netconvert them."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    command = [
        str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"),
        "--node-files",
        str(folder / f"{name}.nod.xml"),
        "--edge-files",
        str(folder / f"{name}.edg.xml"),
        "--output-file",
        str(folder / f"{name}.net.xml"),
        "--no-turnarounds",
        "true",
        "--offset.disable-normalization",
        "true",
        "--no-warnings",
        "true",
    ]
    if connections:
        (folder / f"{name}.con.xml").write_text(f"<connections>{connections}</connections>")
        command += ["--connection-files", str(folder / f"{name}.con.xml")]
    subprocess.run(command, check=True, capture_output=True, timeout=60)
    return folder / f"{name}.net.xml"


def line_nodes(count: int, ramps: dict[str, float] | None = None) -> str:
    """``n0``..``n{count-1}`` every 1000 m on the x axis, plus ramp nodes at (x, -20)."""
    text = "".join(f'<node id="n{i}" x="{1000 * i}" y="0"/>' for i in range(count))
    for name, x in (ramps or {}).items():
        text += f'<node id="{name}" x="{x}" y="-20"/>'
    return text


def edge(edge_id: str, start: str, end: str, lanes: int, extra: str = "") -> str:
    return f'<edge id="{edge_id}" from="{start}" to="{end}" numLanes="{lanes}" speed="30" {extra}/>'


def static_program(
    folder: Path,
    net: Path,
    tls_id: str,
    phases: tuple[tuple[int, str], ...],
    logic_type: str = "static",
) -> Path:
    """An additional file with a fixed-time program of light ``tls_id`` of ``net``: each phase
    (duration [s], one state letter for every link of the light), in order. ``logic_type``
    ``actuated``: SUMO's actuated program instead, each phase between 5 s and twice its
    duration (SUMO places its own detectors)."""
    import sumolib

    links = (
        max(
            c[2]
            for c in sumolib.net.readNet(str(net), withPrograms=True)
            .getTLS(tls_id)
            .getConnections()
        )
        + 1
    )
    limits = (
        (lambda d: f' minDur="5" maxDur="{2 * d}"') if logic_type == "actuated" else (lambda d: "")
    )
    states = "".join(
        f'<phase duration="{duration}"{limits(duration)} state="{letter * links}"/>'
        for duration, letter in phases
    )
    program = folder / "signal.tll.xml"
    program.write_text(
        f'<additional><tlLogic id="{tls_id}" type="{logic_type}" programID="test" offset="0">'
        f"{states}</tlLogic></additional>"
    )
    return program
