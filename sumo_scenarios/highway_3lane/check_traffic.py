"""Sanity check of the background traffic on the 3-lane highway (libsumo, no platoon).

Runs net + background only and reports: vehicles on the road over time (min/mean/max
after ``--warmup``), insertion backlog, collisions, teleports, background vehicles seen on
lane 0 (must be none) and the wall time. Exit code 1 if any check fails.

    python sumo_scenarios/highway_3lane/check_traffic.py --end 700 --seed 42
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--net", type=Path, default=HERE / "highway.net.xml")
    p.add_argument("--routes", type=Path, default=HERE / "background.rou.xml")
    p.add_argument("--end", type=float, default=700.0)
    p.add_argument("--step", type=float, default=0.1)
    p.add_argument("--seed", type=int, default=42)
    p.add_argument("--warmup", type=float, default=10.0)
    p.add_argument(
        "--no-lane-check",
        action="store_true",
        help="skip the per-step lane-0 check (pure simulation wall time)",
    )
    a = p.parse_args(argv)

    import libsumo as ts

    opts = (
        f"--step-length {a.step} --step-method.ballistic true --collision.action warn "
        f"--time-to-teleport -1 --seed {a.seed} --no-step-log true --no-warnings true "
        f"--begin 0 --end {a.end}"
    )
    ts.start(["sumo", "-n", str(a.net), "-r", str(a.routes), *opts.split()])
    lane0 = [ln for ln in ts.lane.getIDList() if ln.endswith("_0")]  # e*_0 and :n*_0_0
    n_steps = int(round(a.end / a.step))
    counts, backlog, departed, series = [], 0, 0, []
    collisions = teleports = 0
    on_lane0: set[str] = set()
    t0 = time.perf_counter()
    for _ in range(n_steps):
        ts.simulationStep()
        t = ts.simulation.getTime()
        collisions += ts.simulation.getCollidingVehiclesNumber()
        teleports += ts.simulation.getStartingTeleportNumber()
        departed += ts.simulation.getDepartedNumber()
        if not a.no_lane_check:
            for ln in lane0:
                on_lane0.update(ts.lane.getLastStepVehicleIDs(ln))
        if t > a.warmup + 1e-9:
            counts.append(ts.vehicle.getIDCount())
            backlog = max(backlog, len(ts.simulation.getPendingVehicles()))
        if abs(t - a.step) < 1e-9:
            first = ts.vehicle.getIDCount()
        if abs(t / 50.0 - round(t / 50.0)) < 1e-9:
            series.append(f"{t:.0f}:{ts.vehicle.getIDCount()}")
    wall = time.perf_counter() - t0
    ts.close()

    print(
        f"simulated {a.end:g} s at dt={a.step:g} s, seed {a.seed}: wall {wall:.2f} s "
        f"({1000 * wall / a.end:.2f} ms per simulated s)"
    )
    print(f"vehicles after first step: {first}")
    print(
        f"vehicles on road t>{a.warmup:g}s: min {min(counts)} mean {sum(counts) / len(counts):.1f}"
        f" max {max(counts)}; max insertion backlog {backlog}"
    )
    print("vehicles on road every 50 s (t:n): " + " ".join(series))
    print(
        f"departed {departed}; collisions {collisions}; "
        f"teleports {teleports}; vehicles seen on lane 0: "
        f"{'not checked' if a.no_lane_check else len(on_lane0)}"
    )
    return 0 if collisions == 0 and teleports == 0 and not on_lane0 else 1


if __name__ == "__main__":
    sys.exit(main())
