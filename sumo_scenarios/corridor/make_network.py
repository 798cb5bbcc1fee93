"""Write the corridor's plain XML files and convert them into ``corridor.net.xml``.

    .venv/bin/python sumo_scenarios/corridor/make_network.py [--netconvert PATH]

A 64 km motorway, one direction of travel (+x), two lanes, with five on-ramps ``r1``..``r5``
and five off-ramps ``x1``..``x5``, alternating (r1 x1 r2 x2 ... r5 x5), and long grades from
-3 % to +3 %. The main line is straight along the x axis (y = 0; x is the corridor position
in metres, the first node at x = 0); the ramps lie 25 m to its right (y < 0). An on-ramp joins
as an acceleration lane that ends (``ACCEL_LANE_M``); an off-ramp leaves from an exit lane
(``DECEL_LANE_M``) added on the right of the main line. The grades come from the main-line
nodes' z (``PROFILE``, linear between its points); the ramps lie on level stretches.

Every number of the layout is a constant below; the script writes ``corridor.nod.xml``,
``corridor.edg.xml`` and ``corridor.con.xml`` (every lane connection), then runs the
``eclipse-sumo`` wheel's netconvert on them. The plain files are byte-identical for identical
constants; the network differs only in the timestamp of netconvert's header comment.
See README.md.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
LENGTH_M = 64000.0
"""x of the main line's last node [m] (the first is at x = 0)."""
MAIN_LANES = 2
MAIN_SPEED_MPS = 36.11
RAMP_SPEED_MPS = 22.22
RAMP_LENGTH_M = 500.0
"""Extent of a ramp along x [m] (the ramp edge is about 500.6 m long)."""
RAMP_OFFSET_M = 25.0
"""How far to the right of the main line a ramp's outer end lies [m]."""
ACCEL_LANE_M = 400.0
"""Length of an on-ramp's acceleration lane, from the ramp's junction to where it ends [m]."""
DECEL_LANE_M = 300.0
"""Length of an off-ramp's exit lane, from where it begins to the diverge [m]."""
ON_RAMPS = {"r1": 6000.0, "r2": 17500.0, "r3": 29500.0, "r4": 41500.0, "r5": 53500.0}
"""x of the junction where each on-ramp joins the main line [m]."""
OFF_RAMPS = {"x1": 12000.0, "x2": 24000.0, "x3": 36000.0, "x4": 48000.0, "x5": 60000.0}
"""x of the diverge where each off-ramp leaves the main line [m]."""
PROFILE = (
    (0.0, 100.0),
    (2000.0, 100.0),
    (4000.0, 140.0),
    (7500.0, 140.0),
    (10000.0, 65.0),
    (13000.0, 65.0),
    (16000.0, 155.0),
    (18500.0, 155.0),
    (20000.0, 125.0),
    (21000.0, 135.0),
    (23000.0, 85.0),
    (25000.0, 85.0),
    (27000.0, 135.0),
    (28000.0, 125.0),
    (30500.0, 125.0),
    (33500.0, 35.0),
    (37000.0, 35.0),
    (39000.0, 95.0),
    (40000.0, 110.0),
    (42500.0, 110.0),
    (44000.0, 80.0),
    (46000.0, 120.0),
    (48800.0, 120.0),
    (51300.0, 70.0),
    (54500.0, 70.0),
    (57000.0, 120.0),
    (61000.0, 120.0),
    (63000.0, 70.0),
    (64000.0, 70.0),
)
"""Elevation of the main line: (x [m], z [m]) points, linear between them (each one a node)."""
MAX_GRADE = 0.03
LANE_WIDTH_M = 3.2
"""SUMO's default lane width (the ramps' shapes are aligned with the added lanes)."""
ALIGN_M = 100.0
"""A ramp runs alongside the added lane for its last (on-ramp) or first (off-ramp) 100 m."""


def elevation(x: float) -> float:
    """z of the main line at x [m], linear between ``PROFILE``'s points."""
    for (x0, z0), (x1, z1) in zip(PROFILE, PROFILE[1:], strict=False):
        if x0 <= x <= x1:
            return z0 + (z1 - z0) * (x - x0) / (x1 - x0)
    raise ValueError(f"x = {x} is off the corridor")


@dataclass(frozen=True)
class MainNode:
    node: str
    x: float
    kind: str
    """``profile`` (a grade change), ``merge`` (an on-ramp joins: 2 -> 3 lanes), ``accel_end``
    (3 -> 2), ``exit_lane`` (the exit lane begins: 2 -> 3), ``diverge`` (an off-ramp leaves:
    3 -> 2), ``start`` or ``end``."""
    ramp: str | None = None


def main_nodes() -> list[MainNode]:
    """The main line's nodes ``C0``..``C<n>`` in order of x."""
    points: dict[float, tuple[str, str | None]] = {x: ("profile", None) for x, _ in PROFILE}
    points[0.0] = ("start", None)
    points[LENGTH_M] = ("end", None)
    for ramp, x in ON_RAMPS.items():
        for at, kind in ((x, "merge"), (x + ACCEL_LANE_M, "accel_end")):
            assert at not in points, f"{ramp}: a node at x = {at} already"
            points[at] = (kind, ramp)
    for ramp, x in OFF_RAMPS.items():
        for at, kind in ((x - DECEL_LANE_M, "exit_lane"), (x, "diverge")):
            assert at not in points, f"{ramp}: a node at x = {at} already"
            points[at] = (kind, ramp)
    return [
        MainNode(f"C{i}", x, kind, ramp)
        for i, (x, (kind, ramp)) in enumerate(sorted(points.items()))
    ]


def main_edges() -> list[tuple[str, MainNode, MainNode, int]]:
    """The main line's edges ``c0``..``c<n-1>`` in order: (id, from, to, lanes)."""
    nodes = main_nodes()
    edges = []
    for i, (a, b) in enumerate(zip(nodes, nodes[1:], strict=False)):
        lanes = MAIN_LANES + (1 if a.kind in ("merge", "exit_lane") else 0)
        edges.append((f"c{i}", a, b, lanes))
    return edges


def main_edge_ids() -> list[str]:
    return [e for e, _, _, _ in main_edges()]


def joins(ramp: str) -> str:
    """The main-line edge an on-ramp joins (its acceleration lane is lane 0)."""
    return next(e for e, a, _, _ in main_edges() if a.kind == "merge" and a.ramp == ramp)


def leaves(ramp: str) -> str:
    """The main-line edge an off-ramp leaves from (its exit lane is lane 0)."""
    return next(e for e, _, b, _ in main_edges() if b.kind == "diverge" and b.ramp == ramp)


def _check_layout() -> None:
    nodes = main_nodes()
    assert nodes[0].x == 0.0 and nodes[-1].x == LENGTH_M
    for (x0, z0), (x1, z1) in zip(PROFILE, PROFILE[1:], strict=False):
        assert abs(z1 - z0) / (x1 - x0) <= MAX_GRADE + 1e-12, (x0, x1)
    # Each ramp, its acceleration or exit lane and 100 m either side lie on one level stretch.
    zones = [(x - RAMP_LENGTH_M - 100.0, x + ACCEL_LANE_M + 100.0) for x in ON_RAMPS.values()]
    zones += [(x - DECEL_LANE_M - 100.0, x + RAMP_LENGTH_M + 100.0) for x in OFF_RAMPS.values()]
    for lo, hi in zones:
        assert elevation(lo) == elevation(hi), (lo, hi)
        assert not any(lo < x < hi for x, _ in PROFILE), (lo, hi)
    ordered = sorted([(x, r) for r, x in ON_RAMPS.items()] + [(x, r) for r, x in OFF_RAMPS.items()])
    kinds = [r[0] for _, r in ordered]
    assert kinds == ["r", "x"] * len(ON_RAMPS), "on- and off-ramps alternate, r1 first"


def nodes_xml() -> str:
    _check_layout()
    lines = ["    <!-- main line C0..Cn on the x axis; z from PROFILE -->"]
    for n in main_nodes():
        note = f"  <!-- {n.kind} {n.ramp} -->" if n.ramp else ""
        lines.append(
            f'    <node id="{n.node}" x="{n.x:.1f}" y="0.0" z="{elevation(n.x):.2f}"/>{note}'
        )
    lines.append("    <!-- ramp ends: R<k> where on-ramp r<k> begins, X<k> where x<k> ends -->")
    for ramp, x in ON_RAMPS.items():
        at = x - RAMP_LENGTH_M
        lines.append(
            f'    <node id="R{ramp[1:]}" x="{at:.1f}" y="{-RAMP_OFFSET_M:.1f}" '
            f'z="{elevation(at):.2f}"/>'
        )
    for ramp, x in OFF_RAMPS.items():
        at = x + RAMP_LENGTH_M
        lines.append(
            f'    <node id="X{ramp[1:]}" x="{at:.1f}" y="{-RAMP_OFFSET_M:.1f}" '
            f'z="{elevation(at):.2f}"/>'
        )
    return _wrap("nodes", "nodes_file", lines)


def _shape(points: list[tuple[float, float]]) -> str:
    return " ".join(f"{x:.2f},{y:.2f},{elevation(x):.2f}" for x, y in points)


def edges_xml() -> str:
    nodes = {n.node: n for n in main_nodes()}
    lines = ["    <!-- main line c0..cn (3 lanes where an acceleration or exit lane is added) -->"]
    for edge, a, b, lanes in main_edges():
        lines.append(
            f'    <edge id="{edge}" from="{a.node}" to="{b.node}" numLanes="{lanes}" '
            f'speed="{MAIN_SPEED_MPS:g}" priority="3"/>'
        )
    # The ramp's lane lies to the right of its shape; the shape's main-line end is one lane
    # width outside the main line's two lanes, so the ramp's lane continues into lane 0 of the
    # three-lane edge in a straight line.
    inner = -MAIN_LANES * LANE_WIDTH_M
    ramp = f'numLanes="1" speed="{RAMP_SPEED_MPS:g}" priority="2"'
    lines.append(
        "    <!-- on-ramps r1..r5: from R<k> to the junction where the acceleration lane begins -->"
    )
    by_ramp = {(n.kind, n.ramp): n for n in nodes.values()}
    for r, x in ON_RAMPS.items():
        to = by_ramp[("merge", r)].node
        shape = _shape([(x - RAMP_LENGTH_M, -RAMP_OFFSET_M), (x - ALIGN_M, inner), (x, inner)])
        lines.append(f'    <edge id="{r}" from="R{r[1:]}" to="{to}" {ramp} shape="{shape}"/>')
    lines.append("    <!-- off-ramps x1..x5: from the diverge to X<k> -->")
    for r, x in OFF_RAMPS.items():
        frm = by_ramp[("diverge", r)].node
        shape = _shape([(x, inner), (x + ALIGN_M, inner), (x + RAMP_LENGTH_M, -RAMP_OFFSET_M)])
        lines.append(f'    <edge id="{r}" from="{frm}" to="X{r[1:]}" {ramp} shape="{shape}"/>')
    return _wrap("edges", "edges_file", lines)


def connections_xml() -> str:
    edges = main_edges()
    lines = []
    for (e_in, _, node, lanes_in), (e_out, _, _, lanes_out) in zip(edges, edges[1:], strict=False):
        pairs: list[tuple[str, str, int, int]]
        if node.kind == "merge":
            lines.append(
                f"    <!-- {node.node}: on-ramp {node.ramp} becomes the acceleration lane "
                f"{e_out}_0 -->"
            )
            pairs = [(e_in, e_out, i, i + 1) for i in range(lanes_in)] + [(node.ramp, e_out, 0, 0)]
        elif node.kind == "accel_end":
            lines.append(f"    <!-- {node.node}: the acceleration lane {e_in}_0 ends -->")
            pairs = [(e_in, e_out, i + 1, i) for i in range(lanes_out)]
        elif node.kind == "exit_lane":
            lines.append(f"    <!-- {node.node}: the exit lane {e_out}_0 of {node.ramp} begins -->")
            pairs = [(e_in, e_out, 0, 0)] + [(e_in, e_out, i, i + 1) for i in range(lanes_in)]
        elif node.kind == "diverge":
            lines.append(
                f"    <!-- {node.node}: the exit lane {e_in}_0 becomes off-ramp {node.ramp} -->"
            )
            pairs = [(e_in, node.ramp, 0, 0)] + [(e_in, e_out, i + 1, i) for i in range(lanes_out)]
        else:
            assert lanes_in == lanes_out
            pairs = [(e_in, e_out, i, i) for i in range(lanes_in)]
        lines += [
            f'    <connection from="{a}" to="{b}" fromLane="{i}" toLane="{j}"/>'
            for a, b, i, j in pairs
        ]
    return _wrap("connections", "connections_file", lines)


def _wrap(root: str, schema: str, lines: list[str]) -> str:
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<!-- Generated by make_network.py: edit the script, not this file. -->\n"
        f'<{root} xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        f'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{schema}.xsd">\n'
        + "\n".join(lines)
        + f"\n</{root}>\n"
    )


def _netconvert() -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / "netconvert")


NETCONVERT_OPTIONS = [
    "--node-files",
    "corridor.nod.xml",
    "--edge-files",
    "corridor.edg.xml",
    "--connection-files",
    "corridor.con.xml",
    "--output-file",
    "corridor.net.xml",
    "--no-turnarounds",
    "true",
    "--offset.disable-normalization",
    "true",
    "--xml-validation",
    "never",
]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--netconvert", help="netconvert binary (default: the sumo wheel's)")
    args = parser.parse_args()
    files = {
        "corridor.nod.xml": nodes_xml(),
        "corridor.edg.xml": edges_xml(),
        "corridor.con.xml": connections_xml(),
    }
    for name, text in files.items():
        (HERE / name).write_text(text)
    done = subprocess.run(
        [args.netconvert or _netconvert(), *NETCONVERT_OPTIONS], cwd=HERE, check=False
    )
    if done.returncode != 0:
        print(f"netconvert failed with exit code {done.returncode}", file=sys.stderr)
        return done.returncode
    print(f"wrote {', '.join(files)} and corridor.net.xml in {HERE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
