"""Sanity check of the corridor's traffic: SUMO alone (libsumo), background and fleet trucks.

Runs ``corridor.sumocfg`` (the network, ``trucks.rou.xml`` and ``demand.rou.xml``) with the
SUMO options the platoon tool uses (0.1 s ballistic steps, collisions warned and counted,
overtaking on the right allowed, eager insertion) except that teleporting stays on (SUMO's
default, 300 s), so a vehicle stuck for that long shows up as a teleport instead of blocking
silently. Prints vehicles inserted and arrived, fleet trucks (ids ``trucks_*``) inserted and
arrived, teleports, collisions, the most vehicles and fleet trucks on the road at once, the
insertion backlog, the longest wait, and the wall time. Exit code 1 on a collision, a teleport
or an insertion backlog at the end.

    .venv/bin/python sumo_scenarios/corridor/check_traffic.py [--seed 1] [--duration 3600]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import sumo

HERE = Path(__file__).resolve().parent
FLEET_PREFIX = "trucks_"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--duration", type=float, default=3600.0, help="simulated time [s]")
    p.add_argument(
        "--time-to-teleport", type=float, default=300.0, help="SUMO's; -1 as the platoon tool"
    )
    a = p.parse_args(argv)

    import libsumo as ts

    wall_start = time.perf_counter()
    ts.start(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "sumo"),
            "-c",
            str(HERE / "corridor.sumocfg"),
            *f"--step-length 0.1 --step-method.ballistic true --collision.action warn "
            f"--collision.mingap-factor 0 --time-to-teleport {a.time_to_teleport:g} "
            f"--seed {a.seed} --lanechange.overtake-right true --eager-insert true "
            f"--no-step-log true --duration-log.disable true --no-warnings true".split(),
        ]
    )
    started = time.perf_counter()
    inserted = arrived = fleet_inserted = fleet_arrived = 0
    collisions = teleports = 0
    most = most_fleet = fleet_now = 0
    most_backlog = 0
    longest_wait, waiter = 0.0, ""
    steps = int(round(a.duration / 0.1))
    for step in range(steps):
        ts.simulationStep()
        departed = ts.simulation.getDepartedIDList()
        gone = ts.simulation.getArrivedIDList()
        inserted += len(departed)
        arrived += len(gone)
        new_fleet = sum(1 for v in departed if v.startswith(FLEET_PREFIX))
        gone_fleet = sum(1 for v in gone if v.startswith(FLEET_PREFIX))
        fleet_inserted += new_fleet
        fleet_arrived += gone_fleet
        fleet_now += new_fleet - gone_fleet
        most_fleet = max(most_fleet, fleet_now)
        most = max(most, ts.vehicle.getIDCount())
        collisions += ts.simulation.getCollidingVehiclesNumber()
        teleports += ts.simulation.getStartingTeleportNumber()
        if step % 10 == 0:
            most_backlog = max(most_backlog, len(ts.simulation.getPendingVehicles()))
        if step % 100 == 0:
            for vid in ts.vehicle.getIDList():
                wait = ts.vehicle.getWaitingTime(vid)
                if wait > longest_wait:
                    longest_wait = wait
                    lane = ts.vehicle.getLaneID(vid)
                    waiter = f" ({vid} on {lane} at t = {ts.simulation.getTime():.0f} s)"

    backlog = len(ts.simulation.getPendingVehicles())
    wall = time.perf_counter() - started
    ts.close()
    print(f"seed {a.seed}, {a.duration:g} s simulated")
    print(
        f"vehicles inserted {inserted}, arrived {arrived}, "
        f"on the road at the end {inserted - arrived}"
    )
    print(f"fleet trucks inserted {fleet_inserted}, arrived {fleet_arrived}")
    print(f"teleports {teleports}, collisions {collisions}")
    print(f"max vehicles at once {most}, max fleet trucks at once {most_fleet}")
    print(
        f"insertion backlog at the end {backlog}, largest {most_backlog}; "
        f"longest wait {longest_wait:.1f} s{waiter}"
    )
    print(f"wall time {wall:.1f} s (plus {started - wall_start:.1f} s to start SUMO)")
    return 0 if not (collisions or teleports or backlog) else 1


if __name__ == "__main__":
    raise SystemExit(main())
