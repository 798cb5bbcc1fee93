"""Write the corridor's demand: background traffic (``demand.rou.xml``) and the fleet's trucks
(``trucks.rou.xml``).

    .venv/bin/python sumo_scenarios/corridor/make_demand.py [--main-vph 1600] [--ramp-vph 300]
        [--truck-vph 180] [--out-dir DIR]

Every vehicle comes from a Poisson flow (``period="exp(rate)"``), one per origin, destination
and vehicle type, from ``--begin`` to ``--end``. Origins: the main line's start (``start``) and
the on-ramps ``r1``..``r5``; destinations: every off-ramp ``x1``..``x5`` downstream of the
origin and the main line's end (``end``).

* Background (``demand.rou.xml``): cars (vClass ``passenger``, a few of them assertive lane
  changers) and lorries (vClass ``truck``, type ``lorry``), ``--main-vph`` at the start and
  ``--ramp-vph`` on each on-ramp; at each off-ramp a share ``--exit-share`` of the traffic that
  passes it leaves (by default ramp / (main + ramp), so that the main line carries
  ``--main-vph`` after every off-ramp and ``--main-vph + --ramp-vph`` after every on-ramp).
  ``departLane="random"``, ``departSpeed="max"``: every main-line lane carries cars and lorries.
* Fleet (``trucks.rou.xml``): vType ``fleet_truck``, ``--truck-vph`` in all, a share
  ``--through-share`` of them from the start to the end, the rest spread over every other
  origin-destination pair in proportion to the trip's length. Flow ids
  ``trucks_<origin>_<destination>`` (vehicles ``trucks_<origin>_<destination>.<n>``),
  ``departLane="best"``, ``departSpeed="max"``.

No randomness here: the flows' random arrival times come from SUMO's ``--seed``. The output is
byte-identical for identical arguments (and an identical ``make_network.py``). See README.md.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_scenarios.demand_xml import RouteIds

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import make_network as net  # noqa: E402  (the layout's constants, one source)

MAIN = net.main_edge_ids()
ORIGINS = ("start", *net.ON_RAMPS)
DESTINATIONS = (*net.OFF_RAMPS, "end")

BG_VTYPES = """\
    <vType id="car" vClass="passenger" length="4.5" minGap="2.5" accel="2.6" decel="4.5" \
sigma="0.5" speedFactor="normc(1.00,0.10,0.80,1.20)" lcKeepRight="1.0" color="0.85,0.75,0.2"/>
    <vType id="car_assertive" vClass="passenger" length="4.5" minGap="2.0" accel="3.0" \
decel="4.5" sigma="0.5" speedFactor="normc(1.10,0.08,0.95,1.25)" lcAssertive="2.0" \
lcSpeedGain="2.0" lcCooperative="0.3" color="0.9,0.35,0.2"/>
    <vType id="lorry" vClass="truck" length="16.5" minGap="2.5" accel="1.0" decel="4.0" \
sigma="0.5" maxSpeed="25.0" speedFactor="normc(1.00,0.05,0.90,1.10)" lcKeepRight="2.0" \
color="0.55,0.55,0.6"/>
"""
TYPE_MIX = (("car", 0.80), ("car_assertive", 0.05), ("lorry", 0.15))
"""Shares of the background's vehicle types, the same at every origin."""
FLEET_VTYPE = """\
    <vType id="fleet_truck" vClass="truck" length="16.5" minGap="1.0" width="2.55" accel="1.0" \
decel="5.0" emergencyDecel="9" maxSpeed="25.0" sigma="0" speedFactor="1" \
guiShape="truck/semitrailer" carFollowModel="Krauss" color="0.8,0.8,0.8"/>
"""


def position(place: str) -> float:
    """x where an origin joins or a destination leaves the main line [m]."""
    if place == "start":
        return 0.0
    if place == "end":
        return net.LENGTH_M
    return {**net.ON_RAMPS, **net.OFF_RAMPS}[place]


def pairs() -> list[tuple[str, str]]:
    """Every origin-destination pair, the destination downstream of the origin."""
    return [(o, d) for o in ORIGINS for d in DESTINATIONS if position(d) > position(o)]


def route(origin: str, destination: str) -> list[str]:
    first = 0 if origin == "start" else MAIN.index(net.joins(origin))
    last = len(MAIN) - 1 if destination == "end" else MAIN.index(net.leaves(destination))
    edges = MAIN[first : last + 1]
    if origin != "start":
        edges = [origin, *edges]
    if destination != "end":
        edges = [*edges, destination]
    return edges


def background_rates(main_vph: float, ramp_vph: float, exit_share: float) -> dict:
    """veh/h of every (origin, destination): each off-ramp takes ``exit_share`` of what passes."""
    rates = {}
    for origin in ORIGINS:
        remaining = main_vph if origin == "start" else ramp_vph
        for destination in DESTINATIONS:
            if position(destination) <= position(origin):
                continue
            if destination == "end":
                rates[(origin, destination)] = remaining
            else:
                rates[(origin, destination)] = remaining * exit_share
                remaining *= 1.0 - exit_share
    return rates


def fleet_rates(truck_vph: float, through_share: float) -> dict:
    """veh/h of every (origin, destination): ``through_share`` start to end, the rest in
    proportion to the trip's length."""
    others = [(o, d) for o, d in pairs() if (o, d) != ("start", "end")]
    total_m = sum(position(d) - position(o) for o, d in others)
    rates = {("start", "end"): truck_vph * through_share}
    for o, d in others:
        rates[(o, d)] = truck_vph * (1.0 - through_share) * (position(d) - position(o)) / total_m
    return {p: rates[p] for p in pairs()}


def _flow(fid: str, vtype: str, rid: str, vph: float, begin: float, end: float, lane: str) -> str:
    return (
        f'    <flow id="{fid}" type="{vtype}" route="{rid}" begin="{begin:g}" end="{end:g}" '
        f'period="exp({vph / 3600.0:.8f})" departLane="{lane}" departSpeed="max"/>'
    )


def _document(comment: str, vtypes: str, routes: RouteIds, flows: list[str]) -> str:
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f"<!-- Generated by make_demand.py: do not edit by hand. {comment} -->\n"
        "<routes>\n" + vtypes + "\n".join(routes.elements() + flows) + "\n</routes>\n"
    )


def background(
    main_vph: float, ramp_vph: float, exit_share: float, begin: float, end: float
) -> str:
    routes = RouteIds("bg_route_")
    flows = []
    rates = background_rates(main_vph, ramp_vph, exit_share)
    for (o, d), vph in rates.items():
        rid = routes(route(o, d))
        for vtype, share in TYPE_MIX:
            flows.append(
                _flow(f"bg_{o}_{d}_{vtype}", vtype, rid, vph * share, begin, end, "random")
            )
    comment = (
        f"Background: {main_vph:g} veh/h at the start, {ramp_vph:g} veh/h per on-ramp, "
        f"exit share {exit_share:.4f}, {sum(rates.values()):.1f} veh/h in all."
    )
    return _document(comment, BG_VTYPES, routes, flows)


def fleet(truck_vph: float, through_share: float, begin: float, end: float) -> str:
    routes = RouteIds("truck_route_")
    flows = []
    for (o, d), vph in fleet_rates(truck_vph, through_share).items():
        rid = routes(route(o, d))
        flows.append(_flow(f"trucks_{o}_{d}", "fleet_truck", rid, vph, begin, end, "best"))
    comment = f"Fleet: {truck_vph:g} trucks/h, {through_share:g} of them from start to end."
    return _document(comment, FLEET_VTYPE, routes, flows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--main-vph", type=float, default=1600.0, help="background at the start")
    parser.add_argument("--ramp-vph", type=float, default=300.0, help="background per on-ramp")
    parser.add_argument(
        "--exit-share",
        type=float,
        help="share leaving at each off-ramp (default: ramp/(main+ramp))",
    )
    parser.add_argument("--truck-vph", type=float, default=180.0, help="fleet trucks per hour")
    parser.add_argument("--through-share", type=float, default=0.40, help="fleet start to end")
    parser.add_argument("--begin", type=float, default=0.0, help="begin of the flows [s]")
    parser.add_argument("--end", type=float, default=3600.0, help="end of the flows [s]")
    parser.add_argument("--out-dir", type=Path, default=HERE)
    args = parser.parse_args()
    exit_share = args.exit_share
    if exit_share is None:
        exit_share = args.ramp_vph / (args.main_vph + args.ramp_vph)
    files = {
        "demand.rou.xml": background(
            args.main_vph, args.ramp_vph, exit_share, args.begin, args.end
        ),
        "trucks.rou.xml": fleet(args.truck_vph, args.through_share, args.begin, args.end),
    }
    for name, text in files.items():
        (args.out_dir / name).write_text(text)
        print(f"wrote {args.out_dir / name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
