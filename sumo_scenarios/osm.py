"""From an OpenStreetMap extract to a SUMO network and demand for the platoon.

    .venv/bin/python -m sumo_scenarios.osm MAP.osm OUT_DIR [--trips-period S] [--seed N]

Runs SUMO's own tools from the eclipse-sumo wheel and prints every command it runs:
``netconvert`` with the options that matter for trucks (``NETCONVERT_OSM_OPTIONS``) writes
``OUT_DIR/map.net.xml``; ``randomTrips.py`` writes background demand ``OUT_DIR/trips.rou.xml``.
docs/networks.md walks through it.
"""

from __future__ import annotations

import argparse
import shlex
import subprocess
import sys
from pathlib import Path

import sumo

NETCONVERT_OSM_OPTIONS = (
    # Fewer, longer edges: OSM splits roads at every node.
    "--geometry.remove",
    # Motorway on- and off-ramps get acceleration and deceleration lanes.
    "--ramps.guess",
    # Complex intersections become one junction, as SUMO's right-of-way logic expects.
    "--junctions.join",
    "--tls.guess-signals",
    "--tls.discard-simple",
    "--tls.join",
    # Only what trucks may drive: the platoon's lanes must admit the truck class.
    "--keep-edges.by-vclass",
    "truck",
    "--remove-edges.isolated",
    # Elevation from the nodes' ele tags (road grade).
    "--osm.elevation",
    "--no-turnarounds",
    "--output.street-names",
)
"""netconvert options for importing OSM roads for truck platoons."""


def _tool(name: str) -> str:
    return str(Path(sumo.SUMO_HOME) / "bin" / name)


def _run(command: list[str], cwd: Path | None = None) -> None:
    print("$ " + " ".join(shlex.quote(part) for part in command), flush=True)
    subprocess.run(command, check=True, cwd=cwd)


def import_osm(osm_path: Path, out_dir: Path) -> Path:
    """``OUT_DIR/map.net.xml`` from an OSM extract."""
    out_dir.mkdir(parents=True, exist_ok=True)
    network = out_dir / "map.net.xml"
    _run(
        [
            _tool("netconvert"),
            "--osm-files",
            str(osm_path),
            "--output-file",
            str(network),
            *NETCONVERT_OSM_OPTIONS,
        ]
    )
    return network


def random_trips(network: Path, out_dir: Path, period_s: float, seed: int, end_s: float) -> Path:
    """``OUT_DIR/trips.rou.xml``: cars from the network's fringe every ``period_s`` seconds."""
    trips = out_dir / "trips.rou.xml"
    _run(
        [
            sys.executable,
            str(Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"),
            "--net-file",
            str(network.resolve()),
            "--output-trip-file",
            str(trips.resolve()),
            "--begin",
            "0",
            "--end",
            f"{end_s:g}",
            "--period",
            f"{period_s:g}",
            "--fringe-factor",
            "10",
            "--vehicle-class",
            "passenger",
            "--trip-attributes",
            'departLane="best" departSpeed="max"',
            "--validate",
            "--seed",
            str(seed),
        ],
        cwd=out_dir,  # duarouter's validation leaves routes.rou.xml in the working folder
    )
    return trips


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("osm", type=Path, help="OpenStreetMap extract (.osm)")
    parser.add_argument("out_dir", type=Path, help="folder for map.net.xml and trips.rou.xml")
    parser.add_argument("--trips-period", type=float, default=2.0, help="seconds between trips")
    parser.add_argument("--end", type=float, default=900.0, help="last trip departure [s]")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    if not args.osm.is_file():
        print(f"error: no such file {args.osm}", file=sys.stderr)
        return 2
    network = import_osm(args.osm, args.out_dir)
    random_trips(network, args.out_dir, args.trips_period, args.seed, args.end)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
