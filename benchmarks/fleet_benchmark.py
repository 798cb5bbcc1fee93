"""Fleet scale benchmark: what a controlled truck costs per simulation step as the fleet grows.

    .venv/bin/python benchmarks/fleet_benchmark.py        # or run_benchmarks.py --only fleet

The road: one straight 3-lane edge of 40 km (netconverted in a temporary folder with the
eclipse-sumo wheel's netconvert), no other traffic. N trucks of vType ``fleet_truck`` (truck,
16.5 m, minGap 1, accel 1, decel 5, maxSpeed 25, sigma 0) depart at t = 0 at 20 m/s in groups of
5, 22 m apart bumper to bumper, group g on lane g % 3, 320 m between the groups of a lane, all to
the road's end (none arrives within the run). 22 m and not 18: SUMO inserts a truck at 20 m/s
only 21 m or more behind another (Krauss's safe gap), and at 18 m the ``sumo`` runs' trucks
entered up to 10 s late. Two groups together exceed the largest platoon (6) and stay apart; each
group is one platoon of five after 20 s (followers: 20 % of the trucks at 10 s, 80 % at 20 s).

For each N (10, 50, 100, 200), REPEATS alternating pairs of 120 s runs (step 0.1 s, control
period 1 s), strategy ``eco`` (the fleet's controllers) and ``sumo`` (SUMO's Krauss drives the
same demand), medians over the repeats:

- ``eco_wall_s``, ``sumo_wall_s``: the whole run (``simulation.run``), ``ratio_eco_over_sumo``;
- ``us_per_truck_step`` = (eco loop - sumo loop) / (N x steps), the loops' ``wall_time_s``: all
  in, building every truck's controllers included; ``us_per_truck_step_without_building``
  without it (``FleetController.add`` and ``DmpcFollower.__init__``), ``building_ms_per_truck``;
- ``us_per_follower_truck_step_estimate`` (and ``..._leader_...``), building left out: what eco
  adds over sumo less the controllers' steps, spread over all truck-steps, plus the DMPC steps
  (followers, joiners, opening) spread over their truck-steps;
- ``follower_share``: the recorded truck-steps (every 1 s) whose truck was a platoon follower;
- ``leader_solve_ms_median``, ``follower_step_us_median``: the runs' summary (solver medians);
- ``eco_parts_s``, ``sumo_parts_s``: where a loop's time goes, a wall-clock counter around each
  call of a handful of methods (``ACCOUNTED``, a few calls a step: no profiler);
- ``profile``: one eco run of 100 trucks over 40 s under cProfile, the top 15 functions of
  ``fleet_loop.py``, ``fleet_world.py`` and ``controllers/`` by cumulative and by own time.

What would parallelise. Measured 2026-12-20 04:32 (N = 100, eco loop 30.2 s; the VM's two cores
shared with other work, load average 4.3-4.6), the eco loop's parts, of the loop / of the loop
without building:

- building the controllers, 16.1 s (53 %): each truck's Eco-NMPC when it enters (109 ms a truck)
  and its DMPCs the first time it follows (5.2 s); mostly the same matrices again and again (the
  DARE of ``dmpc.terminal_weight`` and ``dynamics.discretize_zoh`` of ``GapKeepingLaw``, built
  twice per leader by ``EcoNmpcLeader._fallback_law`` and once per DMPC): independent per truck,
  but better computed once per parameter set than in parallel;
- the controllers' steps, 6.95 s (23 % / 49 %): per control instant the platoons are independent
  except through V2V order (a follower needs its predecessor's plan of the same instant, leaders
  and solo trucks need nobody's), so the platoons could be stepped side by side, each front to
  back. Not in threads: the work is short numpy, DAQP and CasADi calls that hold the GIL.
  Processes would own their platoons' controllers, get the measurements and send the commands
  back every instant, and hand a truck's controllers over when it joins another platoon; on two
  cores that gains at most 1 / (1 - 0.49 / 2) = 1.3x once built;
- SUMO's step, 3.4 s (11 % / 24 %), and reading and commanding SUMO, 1.5 s (5 % / 10 %): serial
  (libsumo holds the GIL while it steps; one process owns the simulation);
- the loop's own Python (plant, governor, safety layer, fuel, records; the platoon manager
  0.1 s), 2.3 s (8 % / 16 %), 18 us a truck-step (12 us in the sumo runs, which record and
  integrate the fuel too): per truck in V2V order and separable per platoon too, but too little
  a truck to pay for handing it between processes.
"""

from __future__ import annotations

import argparse
import contextlib
import cProfile
import os
import pstats
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import sumo

from controllers.dmpc import DmpcFollower
from controllers.fleet import FleetController
from controllers.formation import FOLLOWER, JOINER, OPENING, PlatoonManager
from platoon_traci.fleet_world import FleetWorld
from platoon_traci.options import RunOptions
from platoon_traci.simulation import run

SIZES = (10, 50, 100, 200)
"""Trucks driving at once."""
DURATION_S = 120.0
"""Simulated time of each timed run [s]."""
REPEATS = 3
"""eco / sumo run pairs per size, alternating; the medians are reported."""
PROFILE_TRUCKS = 100
PROFILE_DURATION_S = 40.0
ROAD_M = 40_000.0
LANES = 3
GROUP = 5
"""Trucks of a group (one platoon once formed; two groups together exceed the largest platoon,
6, so groups stay apart)."""
GAP_IN_GROUP_M = 22.0
"""Bumper-to-bumper gap inside a group at departure: the spacing policy wants 3 + 0.6 x 20 = 15 m
at 20 m/s, so the trucks behind catch up and join (a group is one platoon after about 20 s);
Krauss inserts a truck at 20 m/s only 21 m or more behind another (module docstring)."""
GAP_BETWEEN_GROUPS_M = 320.0
DEPART_SPEED_MPS = 20.0
TRUCK_TYPE = (
    '<vType id="fleet_truck" vClass="truck" length="16.5" minGap="1" accel="1" decel="5" '
    'maxSpeed="25" sigma="0"/>'
)
TRUCK_LENGTH_M = 16.5
FOLLOWING_ROLES = (FOLLOWER, JOINER, OPENING)
"""Roles whose controller is a DMPC (the loop's "follower" solve times)."""
FORMED_SHARE = 0.75
"""The fleet has formed once this share of its trucks are followers (at most (GROUP - 1) / GROUP
= 0.8 when every group is one platoon)."""
PROFILED_FILES = ("platoon_traci/fleet_loop.py", "platoon_traci/fleet_world.py", "controllers/")
PROFILE_ROWS = 15


def build_road(folder: Path) -> Path:
    """A straight 3-lane road of ROAD_M (one edge ``road``, 30 m/s: the trucks' maxSpeed of
    25 m/s is their limit), netconverted with the eclipse-sumo wheel's netconvert."""
    nodes = f'<nodes><node id="a" x="0" y="0"/><node id="b" x="{ROAD_M:g}" y="0"/></nodes>'
    edges = f'<edges><edge id="road" from="a" to="b" numLanes="{LANES}" speed="30"/></edges>'
    (folder / "road.nod.xml").write_text(nodes)
    (folder / "road.edg.xml").write_text(edges)
    net = folder / "road.net.xml"
    command = [
        str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"),
        "--node-files",
        str(folder / "road.nod.xml"),
        "--edge-files",
        str(folder / "road.edg.xml"),
        "--output-file",
        str(net),
        "--no-turnarounds",
        "true",
        "--offset.disable-normalization",
        "true",
        "--no-warnings",
        "true",
    ]
    subprocess.run(command, check=True, capture_output=True, timeout=60)
    return net


def layout(n: int) -> list[tuple[str, int, float]]:
    """(id, lane, front-bumper departure position [m]) of ``n`` trucks: groups of GROUP, group
    ``g`` on lane ``g % LANES``; on each lane GAP_BETWEEN_GROUPS_M between groups; the lanes'
    groups staggered by a third of a period. The front of the fleet is near the road's start."""
    pitch = TRUCK_LENGTH_M + GAP_IN_GROUP_M
    group_length = GROUP * TRUCK_LENGTH_M + (GROUP - 1) * GAP_IN_GROUP_M
    period = group_length + GAP_BETWEEN_GROUPS_M
    groups = -(-n // GROUP)
    rows_per_lane = -(-groups // LANES)
    front = rows_per_lane * period + 100.0  # the rearmost truck's tail stays on the road
    trucks = []
    for k in range(n):
        g, j = divmod(k, GROUP)
        lane, row = g % LANES, g // LANES
        pos = front - row * period - (lane / LANES) * period - j * pitch
        trucks.append((f"t{g:03d}_{j}", lane, pos))
    return trucks


def write_demand(folder: Path, n: int) -> Path:
    """``n`` trucks of ``fleet_truck`` (``layout``), all at t = 0 at DEPART_SPEED_MPS, to the
    road's end; no other traffic."""
    rows = "".join(
        f'<vehicle id="{vid}" type="fleet_truck" route="r" depart="0" departPos="{pos:.2f}" '
        f'departSpeed="{DEPART_SPEED_MPS:g}" departLane="{lane}"/>'
        for vid, lane, pos in sorted(layout(n), key=lambda row: (row[2], row[0]))
    )
    path = folder / f"fleet{n}.rou.xml"
    path.write_text(f'<routes>{TRUCK_TYPE}<route id="r" edges="road"/>{rows}</routes>')
    return path


ACCOUNTED = {
    "SUMO step (simulationStep, departures, arrivals)": (FleetWorld, "advance"),
    "reading SUMO (snapshots)": (FleetWorld, "snapshot"),
    "commanding SUMO (speeds)": (FleetWorld, "command"),
    "platoon manager (update, roles)": (PlatoonManager, ("update", "roles")),
    "controllers (every truck's step, in V2V order)": (FleetController, "step"),
    "building the controllers (trucks entering)": (FleetController, "add"),
}
"""The parts of a fleet run timed without a profiler (one wall-clock counter per call: a handful
of calls a step, not per truck)."""
DMPC_BUILD = "of the controllers: building a truck's DMPC (the first time it follows)"
NESTED = {
    DMPC_BUILD: (
        DmpcFollower,
        "__init__",
    ),
}
"""Parts inside ACCOUNTED's."""
SOLVES = {
    "leader": "of the controllers: leaders' and solo trucks' steps (Eco-NMPC)",
    "follower": "of the controllers: followers', joiners' steps (DMPC)",
}
"""The controllers' own step times (``Command.solve_time_s``) by role."""


@contextlib.contextmanager
def accounting():
    """Wall-clock totals [s] of ACCOUNTED's parts, and of the controllers' own solve times by
    role (``leader``: leaders and solo trucks, ``follower``: the DMPC roles), during the block."""
    totals: dict[str, float] = dict.fromkeys(ACCOUNTED, 0.0)
    totals |= dict.fromkeys(SOLVES.values(), 0.0)
    counts = {"leader": 0, "follower": 0}
    restore = []
    totals |= dict.fromkeys(NESTED, 0.0)
    for label, (owner, names) in {**ACCOUNTED, **NESTED}.items():
        for name in (names,) if isinstance(names, str) else names:
            original = getattr(owner, name)

            def counted(*args, _original=original, _label=label, **kwargs):
                started = time.perf_counter()
                try:
                    return _original(*args, **kwargs)
                finally:
                    totals[_label] += time.perf_counter() - started

            setattr(owner, name, counted)
            restore.append((owner, name, original))
    timed_step = FleetController.step

    def step_by_role(self, time_s, measurements, roles):
        commands = timed_step(self, time_s, measurements, roles)
        for vid, command in commands.items():
            kind = "follower" if roles[vid].role in FOLLOWING_ROLES else "leader"
            totals[SOLVES[kind]] += command.solve_time_s
            counts[kind] += 1
        return commands

    FleetController.step = step_by_role
    try:
        yield totals, counts
    finally:
        FleetController.step = timed_step
        for owner, name, original in reversed(restore):
            setattr(owner, name, original)


def fleet_run(net: Path, routes: Path, strategy: str, duration_s: float):
    """One fleet run in memory: (whole-run wall time [s], the FleetRunResult)."""
    options = RunOptions(
        net=str(net),
        traffic=(str(routes),),
        platoon_vtypes="fleet_truck",
        duration=duration_s,
        strategy=strategy,
    )
    started = time.perf_counter()
    result = run(options, quiet=True)
    return time.perf_counter() - started, result


def _roles(result, n: int) -> dict:
    """Shares of the recorded truck-steps by role, and how the trucks kept their lanes."""
    frame = result.trajectories
    shares = frame["role"].value_counts(normalize=True).to_dict()
    settled = frame[frame["time_s"] >= 10.0]["role"].value_counts(normalize=True).to_dict()
    lanes = frame.sort_values(["truck_id", "time_s"]).groupby("truck_id")["lane_index"]
    changes = int((lanes.diff().fillna(0) != 0).sum())
    by_time = frame.assign(following=frame["role"] == FOLLOWER).groupby("time_s")["following"]
    timeline = by_time.sum() / n
    formed = timeline[timeline >= FORMED_SHARE]
    return {
        "follower_share_at_s": {f"{t:g}": float(timeline.get(t, 0.0)) for t in (2, 5, 10, 20)},
        "formed_s": float(formed.index[0]) if len(formed) else None,
        "follower_share": float(shares.get(FOLLOWER, 0.0)),
        "follower_share_after_10s": float(settled.get(FOLLOWER, 0.0)),
        "role_shares": {k: float(v) for k, v in shares.items()},
        "lane_changes": changes,
        "trucks": int(len(result.trucks)),
        "arrived": int(result.summary["fleet"]["arrived"]),
        "max_platoon_size": int(frame["platoon_size"].max()),
    }


def scale_runs(folder: Path, net: Path, n: int, duration_s: float, repeats: int) -> dict:
    """REPEATS alternating eco / sumo runs of ``n`` trucks: the figures of one size."""
    routes = write_demand(folder, n)
    runs: dict[str, list] = {"eco": [], "sumo": []}
    for _ in range(repeats):
        for strategy in runs:
            with accounting() as (totals, counts):
                whole, result = fleet_run(net, routes, strategy, duration_s)
            runs[strategy].append((whole, result.summary, dict(totals), dict(counts), result))
    eco, sumo_ = runs["eco"], runs["sumo"]
    steps = eco[-1][1]["steps"]
    truck_steps = n * steps

    def median(values) -> float:
        return float(statistics.median(values))

    eco_loop = median(r[1]["wall_time_s"] for r in eco)
    sumo_loop = median(r[1]["wall_time_s"] for r in sumo_)
    pair_costs = [
        1e6 * (e[1]["wall_time_s"] - s[1]["wall_time_s"]) / truck_steps
        for e, s in zip(eco, sumo_, strict=True)
    ]
    # Where the eco runs' loop time goes, medians over the repeats.
    parts = {label: median(r[2][label] for r in eco) for label in eco[-1][2]}
    sumo_parts = {label: median(r[2][label] for r in sumo_) for label in sumo_[-1][2]}
    leader_s, follower_s = parts[SOLVES["leader"]], parts[SOLVES["follower"]]
    build_s = parts["building the controllers (trucks entering)"] + parts[DMPC_BUILD]
    steady = eco_loop - build_s
    counts = eco[-1][3]
    # A truck-step by role, the controllers' building left out: the loop's per-truck work of
    # every truck (what eco adds over sumo, less the controllers' solves, spread over all
    # truck-steps), plus the role's own controller steps spread over its truck-steps.
    roles = _roles(eco[-1][4], n)
    shares = roles["role_shares"]
    following = sum(shares.get(role, 0.0) for role in FOLLOWING_ROLES) * truck_steps
    common = (steady - sumo_loop - leader_s - follower_s) / truck_steps
    per_follower = common + follower_s / max(following, 1.0)
    per_leader = common + leader_s / max(truck_steps - following, 1.0)
    in_loop = sum(parts[label] for label in ACCOUNTED)
    sumo_in_loop = sum(sumo_parts[label] for label in ACCOUNTED)
    return {
        "trucks": n,
        "duration_s": duration_s,
        "steps": steps,
        "repeats": repeats,
        "eco_wall_s": median(r[0] for r in eco),
        "sumo_wall_s": median(r[0] for r in sumo_),
        "eco_loop_s": eco_loop,
        "sumo_loop_s": sumo_loop,
        "ratio_eco_over_sumo": median(r[0] for r in eco) / median(r[0] for r in sumo_),
        "pair_ratios": [e[0] / s[0] for e, s in zip(eco, sumo_, strict=True)],
        "us_per_truck_step": 1e6 * (eco_loop - sumo_loop) / truck_steps,
        "pair_us_per_truck_step": pair_costs,
        "us_per_truck_step_without_building": 1e6 * (steady - sumo_loop) / truck_steps,
        "us_per_follower_truck_step_estimate": 1e6 * per_follower,
        "us_per_leader_truck_step_estimate": 1e6 * per_leader,
        "building_ms_per_truck": 1e3 * build_s / n,
        "ratio_eco_without_building_over_sumo": (median(r[0] for r in eco) - build_s)
        / median(r[0] for r in sumo_),
        "leader_solve_ms_median": median(r[1]["solver"]["leader_solve_ms_median"] for r in eco),
        "follower_step_us_median": median(r[1]["solver"]["follower_step_us_median"] for r in eco),
        "controller_steps": counts,
        "fallbacks": eco[-1][1]["solver"]["fallbacks"],
        "collisions": eco[-1][1]["safety"]["collisions"],
        "safety_override_steps": eco[-1][1]["safety"]["safety_override_steps"],
        **roles,
        "eco_parts_s": {
            **parts,
            "rest of the loop (plant, safety layer, fuel, records)": (eco_loop - in_loop),
        },
        "sumo_parts_s": {label: sumo_parts[label] for label in ACCOUNTED if sumo_parts[label] > 0}
        | {"rest of the loop (fuel, records)": sumo_loop - sumo_in_loop},
    }


def _short(filename: str, line: int, name: str) -> str:
    for marker in PROFILED_FILES:
        if marker in filename:
            start = filename.rindex(marker.split("/")[0] + "/")
            return f"{filename[start:]}:{line}({name})"
    return f"{filename}:{line}({name})"


def profile_run(folder: Path, net: Path, n: int, duration_s: float) -> dict:
    """One eco run of ``n`` trucks under cProfile: the top PROFILE_ROWS functions of the fleet
    loop, the fleet world and the controllers, by cumulative and by own time."""
    routes = write_demand(folder, n)
    profiler = cProfile.Profile()
    profiler.enable()
    _, result = fleet_run(net, routes, "eco", duration_s)
    profiler.disable()
    stats = pstats.Stats(profiler).stats
    rows = []
    total_tottime = 0.0
    sumo_step = 0.0
    for (filename, line, name), (_, calls, tottime, cumtime, _) in stats.items():
        total_tottime += tottime
        if "simulationStep" in name or "simulation_step" in name:
            sumo_step += tottime
        if any(marker in filename for marker in PROFILED_FILES):
            rows.append(
                {
                    "function": _short(filename, line, name),
                    "calls": calls,
                    "tottime_s": tottime,
                    "cumtime_s": cumtime,
                }
            )

    def top(key: str) -> list[dict]:
        return sorted(rows, key=lambda row: row[key], reverse=True)[:PROFILE_ROWS]

    return {
        "trucks": n,
        "duration_s": duration_s,
        "loop_wall_s_profiled": result.summary["wall_time_s"],
        "profiled_total_s": total_tottime,
        "sumo_simulation_step_s": sumo_step,
        "by_cumulative": top("cumtime_s"),
        "by_tottime": top("tottime_s"),
    }


def fleet_scale(
    results: dict,
    sizes: tuple[int, ...] = SIZES,
    duration_s: float = DURATION_S,
    repeats: int = REPEATS,
    profile: tuple[int, float] | None = (PROFILE_TRUCKS, PROFILE_DURATION_S),
) -> None:
    """The figures of the module docstring into ``results["fleet"]``."""
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="fleet-benchmark-") as tmp:
        folder = Path(tmp)
        net = build_road(folder)
        # Imports, the compile cache and SUMO's first start, outside every timed run.
        fleet_run(net, write_demand(folder, GROUP), "eco", 5.0)
        rows = {n: scale_runs(folder, net, n, duration_s, repeats) for n in sizes}
        profiled = None if profile is None else profile_run(folder, net, *profile)
    first, last = rows[sizes[0]], rows[sizes[-1]]
    out = {
        "sizes": rows,
        "cost_ratio_largest_over_smallest": last["us_per_truck_step"] / first["us_per_truck_step"],
        "load_average_1min": {"before": load_before, "after": os.getloadavg()[0]},
        "goals": {
            "us_per_truck_step_growth": "none with N (ratio of the largest N's to the smallest's)",
            "us_per_follower_truck_step_max": 60.0,
            "ratio_eco_over_sumo_at_100_max": 3.0,
        },
    }
    if profiled is not None:
        out["profile"] = profiled
    results["fleet"] = out


def print_fleet(results: dict) -> None:
    r = results.get("fleet")
    if not r:
        return
    print(
        "fleet scale (straight 3-lane road, groups of 5 at 20 m/s, eco against sumo, "
        "median of the repeats):"
    )
    print(
        "  N    eco [s]  sumo [s]  ratio  us/truck-step  us/follower-step  follower share  "
        "leader [ms]  follower [us]"
    )
    for n, row in r["sizes"].items():
        print(
            f"  {n:<4} {row['eco_wall_s']:7.2f}  {row['sumo_wall_s']:8.2f}  "
            f"{row['ratio_eco_over_sumo']:5.2f}  {row['us_per_truck_step']:13.1f}  "
            f"{row['us_per_follower_truck_step_estimate']:16.1f}  "
            f"{row['follower_share']:14.2f}  {row['leader_solve_ms_median']:11.3f}  "
            f"{row['follower_step_us_median']:13.1f}"
        )
    print(
        f"  per-truck-step cost, largest N / smallest N: "
        f"{r['cost_ratio_largest_over_smallest']:.2f}; load average (1 min) before / after: "
        f"{r['load_average_1min']['before']:.1f} / {r['load_average_1min']['after']:.1f}"
    )
    for n, row in r["sizes"].items():
        loop = row["eco_loop_s"]
        parts = ", ".join(f"{k} {v:.2f}" for k, v in row["eco_parts_s"].items())
        print(f"  N = {n}: eco loop {loop:.2f} s: {parts}")
    profiled = r.get("profile")
    if profiled:
        print(
            f"  cProfile, eco, N = {profiled['trucks']}, {profiled['duration_s']:g} s "
            f"(loop {profiled['loop_wall_s_profiled']:.1f} s profiled), by own time:"
        )
        for row in profiled["by_tottime"]:
            print(
                f"    {row['function']:<64} {row['calls']:>8} {row['tottime_s']:7.2f} "
                f"{row['cumtime_s']:7.2f}"
            )
        print("  by cumulative time:")
        for row in profiled["by_cumulative"]:
            print(
                f"    {row['function']:<64} {row['calls']:>8} {row['tottime_s']:7.2f} "
                f"{row['cumtime_s']:7.2f}"
            )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    parser.add_argument("--duration", type=float, default=DURATION_S)
    parser.add_argument("--repeats", type=int, default=REPEATS)
    parser.add_argument("--no-profile", action="store_true")
    args = parser.parse_args(argv)
    results: dict = {}
    profile = None if args.no_profile else (PROFILE_TRUCKS, PROFILE_DURATION_S)
    fleet_scale(results, tuple(args.sizes), args.duration, args.repeats, profile)
    print_fleet(results)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
