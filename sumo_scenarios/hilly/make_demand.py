"""Write the hilly road's traffic (``traffic.rou.xml``), reproducibly from a seed.

    .venv/bin/python sumo_scenarios/hilly/make_demand.py [--seed 7] [--out FILE]

Cars and lorries on both lanes of the 18 km road: vehicles already on the road at t = 0, and a
flow from its start. The road's scenario has no traffic (``--scenario hilly``); the traffic
study adds this file (``--traffic``). The vTypes are the motorway's (``motorway/make_demand.py``).
The output is byte-identical for identical arguments. See README.md for the numbers.
"""

from __future__ import annotations

import argparse
import random
from pathlib import Path

from sumo_scenarios.demand_xml import RouteIds, routes_document, weighted_draw
from sumo_scenarios.motorway.make_demand import TYPE_MIX, VTYPES

HERE = Path(__file__).resolve().parent
EDGES = [f"g{i}" for i in range(12)]
EDGE_LENGTHS_M = (2000.0, 1500.67, 1000.0, 1500.67, 1000.0, 1000.8, 500.0, 2000.62, 1000.0)
EDGE_LENGTHS_M += (1000.45, 1000.45, 4500.0)
"""Lengths of g0..g11 (hilly.net.xml; checked by the tests)."""
LANES = 2
PLATOON_CLEAR_M = 400.0
"""No vehicle stands in the first 400 m of g0 at t = 0: the platoon is inserted there at rest."""


def demand(seed: int, density_per_lane_km: float, inflow_vph: float, end_s: float) -> str:
    rng = random.Random(seed)
    route_id = RouteIds("bg_route_")
    vehicles = []
    count = 0
    for start, (edge, length) in enumerate(zip(EDGES, EDGE_LENGTHS_M, strict=True)):
        for lane in range(LANES):
            spacing = 1000.0 / density_per_lane_km
            pos = rng.uniform(0.3, 1.0) * spacing
            while pos < length - 15.0:
                if not (edge == "g0" and pos < PLATOON_CLEAR_M):
                    vtype = weighted_draw(TYPE_MIX, rng)
                    vehicles.append(
                        f'    <vehicle id="bg0_{count:04d}" type="{vtype}" '
                        f'route="{route_id(EDGES[start:])}" depart="0" departLane="{lane}" '
                        f'departPos="{pos:.1f}" departSpeed="max"/>'
                    )
                    count += 1
                pos += rng.uniform(0.6, 1.4) * spacing
    flows = [
        f'    <flow id="bg_g0_{vtype}" type="{vtype}" route="{route_id(EDGES)}" begin="1" '
        f'end="{end_s:g}" period="exp({inflow_vph * share / 3600.0:.6f})" departLane="random" '
        'departSpeed="max"/>'
        for vtype, share in TYPE_MIX
    ]
    return routes_document(seed, VTYPES, route_id, vehicles, flows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--density", type=float, default=6.0, help="vehicles per lane-km at t=0")
    parser.add_argument("--inflow-vph", type=float, default=1200.0, help="inflow at g0 [veh/h]")
    parser.add_argument("--end", type=float, default=3600.0, help="end of the flow [s]")
    parser.add_argument("--out", type=Path, default=HERE / "traffic.rou.xml")
    args = parser.parse_args()
    args.out.write_text(demand(args.seed, args.density, args.inflow_vph, args.end))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
