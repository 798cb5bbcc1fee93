"""Write the arterial's plain XML files and convert them into ``arterial.net.xml``.

    .venv/bin/python sumo_scenarios/arterial/make_network.py [--netconvert PATH]

A straight 4.8 km urban arterial on the x axis, two lanes per direction, with a fixed-time
traffic light every 400 m (junctions ``J1``..``J11``) where a side street crosses it. Every
number of the layout and of the signal programs is a constant below; the script writes
``arterial.nod.xml``, ``arterial.edg.xml``, ``arterial.con.xml`` (every lane connection) and
``arterial.tll.xml`` (every signal program, with the link index of every connection), then runs
the ``eclipse-sumo`` wheel's netconvert on them. The plain files are byte-identical for
identical constants; the network differs only in the timestamp of netconvert's header comment.
See README.md.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
N_SIGNALS = 11
"""Signalised junctions J1..J11."""
BLOCK_M = 400.0
"""Spacing of the junctions (and length of the two end blocks) along the arterial [m]."""
ARTERIAL_SPEED_MPS = 17.88
"""Speed limit of the arterial: 40 mph (64.4 km/h)."""
SIDE_SPEED_MPS = 13.41
"""Speed limit of the side streets: 30 mph (48.3 km/h)."""
TWO_LANE_SIDE = (3, 6, 9)
"""Junctions whose side street has two lanes each way (the others have one)."""
SIDE_LENGTH_M = {k: (350.0 if k in TWO_LANE_SIDE else 250.0) for k in range(1, N_SIGNALS + 1)}
"""Length of each arm of the side street at junction k (north and south of the arterial) [m]."""

CYCLE_S = 90
PHASES = (
    ("arterial", "G", 48),
    ("arterial", "y", 4),
    (None, "r", 2),
    ("side", "G", 30),
    ("side", "y", 4),
    (None, "r", 2),
)
"""One cycle: (approaches that move, their signal, duration [s]); the rest see red."""
OFFSETS_S = (0, 31, 9, 7, 63, 3, 78, 26, 31, 70, 35)
"""``offset`` of J1..J11's program [s], the time in the cycle at which the arterial's green
begins. Not a green wave: a wave for eastbound traffic at the speed limit (400 m in 22.4 s)
would have the green begin 22-26 s later at each next junction; here it begins 31, 68, 88,
56, 30, 75, 38, 5, 39 and 55 s later (mod 90). A vehicle driving at the speed limit without
other traffic meets a red light at 5.0 of the 11 junctions on average over its arrival time in
the cycle, in either direction (README.md has what SUMO's traffic measures)."""


def arterial_nodes() -> list[str]:
    return ["W", *(f"J{k}" for k in range(1, N_SIGNALS + 1)), "E"]


def eastbound(i: int) -> str:
    """Eastbound edge ``a<i>``: from arterial node i to node i + 1 (node 0 is W)."""
    return f"a{i}"


def westbound(i: int) -> str:
    """Westbound edge ``b<i>``: numbered from the east end, from node 12 - i to node 11 - i."""
    return f"b{i}"


def side_lanes(k: int) -> int:
    return 2 if k in TWO_LANE_SIDE else 1


def nodes_xml() -> str:
    lines = []
    for i, node in enumerate(arterial_nodes()):
        kind = "traffic_light" if node.startswith("J") else "priority"
        lines.append(f'    <node id="{node}" x="{i * BLOCK_M:.1f}" y="0.0" type="{kind}"/>')
    for k in range(1, N_SIGNALS + 1):
        x, length = k * BLOCK_M, SIDE_LENGTH_M[k]
        lines.append(f'    <node id="N{k}" x="{x:.1f}" y="{length:.1f}" type="priority"/>')
        lines.append(f'    <node id="S{k}" x="{x:.1f}" y="{-length:.1f}" type="priority"/>')
    return _wrap("nodes", "nodes_file", lines)


def edges_xml() -> str:
    nodes = arterial_nodes()
    n = len(nodes) - 1
    art = f'numLanes="2" speed="{ARTERIAL_SPEED_MPS:g}" priority="3"'
    lines = ["    <!-- arterial, eastbound a0..a11 (the platoon's route) -->"]
    lines += [
        f'    <edge id="{eastbound(i)}" from="{nodes[i]}" to="{nodes[i + 1]}" {art}/>'
        for i in range(n)
    ]
    lines.append("    <!-- arterial, westbound b0..b11 -->")
    lines += [
        f'    <edge id="{westbound(i)}" from="{nodes[n - i]}" to="{nodes[n - i - 1]}" {art}/>'
        for i in range(n)
    ]
    lines.append("    <!-- side streets: s<k>n_* north of J<k>, s<k>s_* south; _in: towards it -->")
    for k in range(1, N_SIGNALS + 1):
        side = f'numLanes="{side_lanes(k)}" speed="{SIDE_SPEED_MPS:g}" priority="2"'
        for arm in ("n", "s"):
            end = f"{arm.upper()}{k}"
            lines.append(f'    <edge id="s{k}{arm}_in" from="{end}" to="J{k}" {side}/>')
            lines.append(f'    <edge id="s{k}{arm}_out" from="J{k}" to="{end}" {side}/>')
    return _wrap("edges", "edges_file", lines)


def junction_links(k: int) -> list[tuple[str, str, str, int, int]]:
    """Connections at J<k> in link-index order: (approach, from, to, fromLane, toLane).

    The arterial's lane 0 goes straight on or turns right, lane 1 straight on or left. A
    one-lane side street turns right into the arterial's lane 0 and left into its lane 1; a
    two-lane one turns right from lane 0 and left from lane 1.
    """
    east_in, east_out = eastbound(k - 1), eastbound(k)
    west_in, west_out = westbound(N_SIGNALS - k), westbound(N_SIGNALS + 1 - k)
    north_in, north_out, south_in, south_out = (
        f"s{k}n_in",
        f"s{k}n_out",
        f"s{k}s_in",
        f"s{k}s_out",
    )
    two = side_lanes(k) == 2
    side_last = 1 if two else 0
    links = [
        ("arterial", east_in, east_out, 0, 0),
        ("arterial", east_in, south_out, 0, 0),
        ("arterial", east_in, east_out, 1, 1),
        ("arterial", east_in, north_out, 1, side_last),
        ("arterial", west_in, west_out, 0, 0),
        ("arterial", west_in, north_out, 0, 0),
        ("arterial", west_in, west_out, 1, 1),
        ("arterial", west_in, south_out, 1, side_last),
    ]
    for into, through, right, left in (
        (south_in, north_out, east_out, west_out),
        (north_in, south_out, west_out, east_out),
    ):
        links.append(("side", into, through, 0, 0))
        links.append(("side", into, right, 0, 0))
        if two:
            links.append(("side", into, through, 1, 1))
            links.append(("side", into, left, 1, 1))
        else:
            links.append(("side", into, left, 0, 1))
    return links


def _turn_signal(from_edge: str, to_edge: str, green: str) -> str:
    """Left turns are permissive (``g``: they yield to the oncoming traffic); the rest ``G``."""
    if green != "G":
        return green
    return "g" if _is_left(from_edge, to_edge) else "G"


def _is_left(from_edge: str, to_edge: str) -> bool:
    if from_edge.startswith("a"):
        return to_edge.endswith("n_out")
    if from_edge.startswith("b"):
        return to_edge.endswith("s_out")
    if from_edge.endswith("s_in"):
        return to_edge.startswith("b")
    return to_edge.startswith("a")


def connections_xml() -> str:
    lines = []
    for k in range(1, N_SIGNALS + 1):
        lines.append(f"    <!-- J{k} -->")
        for _, src, dst, from_lane, to_lane in junction_links(k):
            lines.append(
                f'    <connection from="{src}" to="{dst}" fromLane="{from_lane}" '
                f'toLane="{to_lane}"/>'
            )
    return _wrap("connections", "connections_file", lines)


def tll_xml() -> str:
    assert sum(duration for _, _, duration in PHASES) == CYCLE_S
    lines = []
    for k in range(1, N_SIGNALS + 1):
        links = junction_links(k)
        lines.append(
            f'    <tlLogic id="J{k}" type="static" programID="fixed" offset="{OFFSETS_S[k - 1]}">'
        )
        for moving, signal, duration in PHASES:
            state = "".join(
                _turn_signal(src, dst, signal) if approach == moving else "r"
                for approach, src, dst, _, _ in links
            )
            lines.append(f'        <phase duration="{duration}" state="{state}"/>')
        lines.append("    </tlLogic>")
        for index, (_, src, dst, from_lane, to_lane) in enumerate(links):
            lines.append(
                f'    <connection from="{src}" to="{dst}" fromLane="{from_lane}" '
                f'toLane="{to_lane}" tl="J{k}" linkIndex="{index}"/>'
            )
    return _wrap("tlLogics", "tllogic_file", lines)


ACTUATED_GREEN_S = {"arterial": (20, 70), "side": (10, 45)}
"""(minDur, maxDur) of each approach's green in the actuated programs [s]; its fixed-time
duration is the program's ``duration``, the yellows and all-reds stay fixed."""
ACTUATED_FILE = "arterial.actuated.add.xml"


def actuated_xml() -> str:
    """The same phases as ``tll_xml``'s, as SUMO's actuated programs (program ``actuated``):
    each green extended while SUMO's own detectors see a vehicle coming, within
    ``ACTUATED_GREEN_S``. Loaded as an additional file, the program replaces the fixed one."""
    lines = []
    for k in range(1, N_SIGNALS + 1):
        links = junction_links(k)
        lines.append(
            f'    <tlLogic id="J{k}" type="actuated" programID="actuated" '
            f'offset="{OFFSETS_S[k - 1]}">'
        )
        for moving, signal, duration in PHASES:
            state = "".join(
                _turn_signal(src, dst, signal) if approach == moving else "r"
                for approach, src, dst, _, _ in links
            )
            limits = ""
            if signal == "G":
                low, high = ACTUATED_GREEN_S[str(moving)]
                limits = f' minDur="{low}" maxDur="{high}"'
            lines.append(f'        <phase duration="{duration}"{limits} state="{state}"/>')
        lines.append("    </tlLogic>")
    return _wrap("additional", "additional_file", lines)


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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--netconvert", help="netconvert binary (default: the sumo wheel's)")
    args = parser.parse_args()
    files = {
        "arterial.nod.xml": nodes_xml(),
        "arterial.edg.xml": edges_xml(),
        "arterial.con.xml": connections_xml(),
        "arterial.tll.xml": tll_xml(),
        ACTUATED_FILE: actuated_xml(),
    }
    for name, text in files.items():
        (HERE / name).write_text(text)
    command = [
        args.netconvert or _netconvert(),
        "--node-files",
        "arterial.nod.xml",
        "--edge-files",
        "arterial.edg.xml",
        "--connection-files",
        "arterial.con.xml",
        "--tllogic-files",
        "arterial.tll.xml",
        "--output-file",
        "arterial.net.xml",
        "--no-turnarounds",
        "true",
        "--offset.disable-normalization",
        "true",
        "--xml-validation",
        "never",
    ]
    done = subprocess.run(command, cwd=HERE, check=False)
    if done.returncode != 0:
        print(f"netconvert failed with exit code {done.returncode}", file=sys.stderr)
        return done.returncode
    print(f"wrote {', '.join(files)} and arterial.net.xml in {HERE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
