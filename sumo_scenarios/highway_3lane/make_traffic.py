"""Generate the background traffic (``background.rou.xml``) for the 3-lane highway.

The output is a pure function of the command-line arguments (the script's own RNG is
seeded by ``--seed``); the stochastic parts left to SUMO (Poisson inflow, speedFactor
draws, Krauss ``sigma``) are reproducible via SUMO's ``--seed``.

Background vehicles use the vClasses ``private`` (cars), ``delivery`` (vans) and
``trailer`` (articulated trucks). Lane 0 of every edge allows only ``passenger`` and
``truck`` (the HDV and the platoon), so background vehicles can never enter the platoon
lane: no cut-ins by construction.

Two sources keep roughly ``--vehicles-at-start`` vehicles on the 16 km road:

* pre-population: ``--vehicles-at-start`` vehicles with ``depart="0"`` spread evenly
  (with jitter) over 0..16000 m on lanes 1 and 2, ``departSpeed="max"``;
* inflow: one flow per class entering at the start of ``e0`` with
  ``departLane="free"`` (only lanes 1-2 are allowed for these classes), total
  ``--flow-vph`` vehicles per hour until ``--end``; regular headways by default
  (classes staggered), or Poisson arrivals with ``--arrivals poisson``.

Every background vehicle/flow carries ``insertionChecks="all"`` explicitly, so a platoon
script may start SUMO with ``--insertion-checks none`` (to force its own vehicles in at
exact positions/speeds) without disabling the safety checks for background traffic.

Example (the committed file)::

    python sumo_scenarios/highway_3lane/make_traffic.py --seed 1 \
        --out sumo_scenarios/highway_3lane/background.rou.xml
"""

from __future__ import annotations

import argparse
import random
from pathlib import Path
from xml.sax.saxutils import quoteattr

EDGES = ("e0", "e1", "e2", "e3")
EDGE_LENGTH = 4000.0  # m, see highway.edg.xml / highway.nod.xml
ROAD_LENGTH = EDGE_LENGTH * len(EDGES)
BACKGROUND_LANES = (1, 2)
EDGE_END_MARGIN = 1.0  # m, keep departPos away from the edge ends

# id -> (share of the traffic, vType attributes)
VTYPES: dict[str, tuple[float, dict[str, str]]] = {
    "bg_car": (
        0.70,
        {
            "vClass": "private",
            "guiShape": "passenger",
            "length": "4.5",
            "width": "1.8",
            "minGap": "2.5",
            "accel": "2.6",
            "decel": "4.5",
            "emergencyDecel": "9.0",
            "maxSpeed": "50.0",
            "speedFactor": "normc(1.00,0.10,0.75,1.25)",
            "sigma": "0.5",
            "color": "0.6,0.6,0.9",
        },
    ),
    "bg_van": (
        0.15,
        {
            "vClass": "delivery",
            "guiShape": "delivery",
            "length": "6.5",
            "width": "2.0",
            "minGap": "2.5",
            "accel": "2.0",
            "decel": "4.0",
            "emergencyDecel": "7.0",
            "maxSpeed": "40.0",
            "desiredMaxSpeed": "33.3",
            "speedFactor": "normc(1.00,0.08,0.80,1.15)",
            "sigma": "0.5",
            "color": "0.9,0.9,0.6",
        },
    ),
    "bg_trailer": (
        0.15,
        {
            "vClass": "trailer",
            "guiShape": "truck/semitrailer",
            "length": "16.5",
            "width": "2.55",
            "minGap": "3.0",
            "accel": "1.0",
            "decel": "4.0",
            "emergencyDecel": "7.0",
            "maxSpeed": "27.8",
            "desiredMaxSpeed": "25.0",
            "speedFactor": "normc(1.00,0.05,0.90,1.10)",
            "sigma": "0.5",
            "color": "0.7,0.4,0.3",
        },
    ),
}


def _attrs(d: dict[str, str]) -> str:
    return " ".join(f"{k}={quoteattr(v)}" for k, v in d.items())


def _pick_type(rng: random.Random) -> str:
    u = rng.random()
    acc = 0.0
    for tid, (share, _) in VTYPES.items():
        acc += share
        if u < acc:
            return tid
    return next(reversed(VTYPES))


def initial_vehicles(n: int, rng: random.Random) -> list[tuple[str, str, int, float]]:
    """(vehicle id, type id, lane, global front position) for the t=0 population.

    Vehicles are split evenly over lanes 1 and 2; in each lane they sit on a regular grid
    of spacing ROAD_LENGTH/n_lane (lane 2 staggered by half a spacing) with +-20 % jitter,
    so consecutive vehicles in a lane are >= 0.6 spacing apart (~190 m for 100 vehicles)
    and all of them are inserted at t=0.
    """
    out = []
    per_lane = [
        n // len(BACKGROUND_LANES) + (1 if i < n % len(BACKGROUND_LANES) else 0)
        for i in range(len(BACKGROUND_LANES))
    ]
    k = 0
    for lane, m in zip(BACKGROUND_LANES, per_lane, strict=True):
        if m == 0:
            continue
        spacing = ROAD_LENGTH / m
        base = 0.25 + 0.5 * BACKGROUND_LANES.index(lane) / (len(BACKGROUND_LANES) - 1)
        for i in range(m):
            pos = (i + base + rng.uniform(-0.2, 0.2)) * spacing
            out.append((f"bg0_{k:03d}", _pick_type(rng), lane, pos))
            k += 1
    return out


def write_routes(
    path: Path, seed: int, n_start: int, flow_vph: float, end: float, arrivals: str = "regular"
) -> None:
    rng = random.Random(seed)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<!-- Background traffic for sumo_scenarios/highway_3lane, generated by make_traffic.py",
        f"     seed={seed} vehicles-at-start={n_start} flow-vph={flow_vph:g} end={end:g} "
        f"arrivals={arrivals}",
        "     vClasses private/delivery/trailer are not allowed on lane 0 (platoon lane). -->",
        '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">',
    ]
    for tid, (_, attrs) in VTYPES.items():
        lines.append(f"    <vType id={quoteattr(tid)} {_attrs(attrs)}/>")
    for i in range(len(EDGES)):
        lines.append(f'    <route id="bg_from_{EDGES[i]}" edges="{" ".join(EDGES[i:])}"/>')

    for vid, tid, lane, pos in initial_vehicles(n_start, rng):
        e = min(int(pos // EDGE_LENGTH), len(EDGES) - 1)
        length = float(VTYPES[tid][1]["length"])
        local = pos - e * EDGE_LENGTH
        local = min(max(local, length + EDGE_END_MARGIN), EDGE_LENGTH - EDGE_END_MARGIN)
        lines.append(
            f'    <vehicle id="{vid}" type="{tid}" route="bg_from_{EDGES[e]}" depart="0.00" '
            f'departLane="{lane}" departPos="{local:.2f}" departSpeed="max" insertionChecks="all"/>'
        )

    if flow_vph > 0 and end > 0:
        for k, (tid, (share, _)) in enumerate(VTYPES.items()):
            rate = share * flow_vph / 3600.0  # veh/s
            if arrivals == "poisson":
                begin, spec = 0.0, f'period="exp({rate:.6f})"'
            else:  # regular headways, classes staggered so they do not depart together
                begin, spec = k / (len(VTYPES) * rate), f'period="{1.0 / rate:.4f}"'
            lines.append(
                f'    <flow id="{tid}_in" type="{tid}" route="bg_from_{EDGES[0]}" '
                f'begin="{begin:.2f}" end="{end:.2f}" {spec} departLane="free" '
                f'departPos="base" departSpeed="max" insertionChecks="all"/>'
            )
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seed", type=int, default=1, help="seed of the script's RNG")
    p.add_argument("--out", type=Path, default=Path(__file__).with_name("background.rou.xml"))
    p.add_argument(
        "--vehicles-at-start",
        type=int,
        default=100,
        help="vehicles placed on lanes 1-2 at t=0 (default 100)",
    )
    p.add_argument(
        "--flow-vph",
        type=float,
        default=740.0,
        help="total inflow at the start of e0, veh/h (default 740)",
    )
    p.add_argument("--end", type=float, default=3600.0, help="end of the inflow, s")
    p.add_argument(
        "--arrivals",
        choices=("regular", "poisson"),
        default="regular",
        help="inflow headways: regular (default, steadier vehicle count) or "
        "poisson (period=exp(rate), drawn by SUMO from its --seed)",
    )
    a = p.parse_args(argv)
    write_routes(a.out, a.seed, a.vehicles_at_start, a.flow_vph, a.end, a.arrivals)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
