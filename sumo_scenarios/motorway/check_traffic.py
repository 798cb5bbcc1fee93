"""Sanity check of the motorway's background traffic (libsumo, no platoon).

Reports vehicles on the road over time, the vehicle classes in every main-line lane, insertion
backlog, collisions, teleports, the longest wait, and the wall time. Exit code 1 if a check
fails (fewer than 300 vehicles on the road after the first step, a lane of the main line
without cars or trucks, a collision or a teleport).

    .venv/bin/python sumo_scenarios/motorway/check_traffic.py --end 700 --seed 42
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import sumo

HERE = Path(__file__).resolve().parent
MIN_VEHICLES = 300


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--end", type=float, default=700.0)
    p.add_argument("--seed", type=int, default=42)
    a = p.parse_args(argv)

    import libsumo as ts

    ts.start(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "sumo"),
            "-n",
            str(HERE / "motorway.net.xml"),
            "-r",
            str(HERE / "demand.rou.xml"),
            *f"--step-length 0.1 --step-method.ballistic true --collision.action warn "
            f"--collision.mingap-factor 0 --time-to-teleport -1 --seed {a.seed} "
            f"--lanechange.overtake-right true --eager-insert true --no-step-log true "
            f"--no-warnings true".split(),
        ]
    )
    counts, classes = [], {}
    collisions = teleports = 0
    longest_wait = 0.0
    started = time.perf_counter()
    for step in range(int(round(a.end / 0.1))):
        ts.simulationStep()
        collisions += len(ts.simulation.getCollisions())
        teleports += ts.simulation.getStartingTeleportNumber()
        counts.append(ts.vehicle.getIDCount())
        if step % 50 == 0:
            for vid in ts.vehicle.getIDList():
                lane = ts.vehicle.getLaneID(vid)
                if lane.startswith("m"):
                    classes.setdefault(lane, set()).add(ts.vehicle.getVehicleClass(vid))
                longest_wait = max(longest_wait, ts.vehicle.getWaitingTime(vid))
    backlog = len(ts.simulation.getPendingVehicles())
    wall = time.perf_counter() - started
    ts.close()
    every_50s = counts[::500]
    print(
        f"vehicles on the road: first step {counts[0]}, min {min(counts)}, "
        f"mean {sum(counts) / len(counts):.0f}, max {max(counts)}"
    )
    print("every 50 s: " + " ".join(str(c) for c in every_50s))
    print(
        "classes per main-line lane: "
        + ", ".join(f"{lane}: {'+'.join(sorted(c))}" for lane, c in sorted(classes.items()))
    )
    print(
        f"insertion backlog at the end {backlog}, longest wait {longest_wait:.1f} s, "
        f"collisions {collisions}, teleports {teleports}, wall time {wall:.1f} s"
    )
    lanes_without_both = [
        lane
        for lane, c in classes.items()
        if not {"passenger", "truck"} <= c
        and not lane.endswith(("m2_0", "m7_0"))  # acceleration lanes: ramp traffic only
    ]
    ok = min(counts) >= MIN_VEHICLES and not collisions and not teleports
    ok = ok and not lanes_without_both
    if lanes_without_both:
        print(f"lanes without both cars and trucks: {', '.join(sorted(lanes_without_both))}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
