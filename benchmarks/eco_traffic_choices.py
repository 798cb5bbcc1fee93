"""The design choices of eco-traffic, measured: variants of its parameters on the motorway, the
arterial and the hilly road in traffic, paired by seed against IDM (docs/choices.md,
Eco-traffic).

    .venv/bin/python benchmarks/eco_traffic_choices.py [--roads motorway,arterial,hilly]
        [--variants NAME,...] [--out runs/eco_traffic_choices]

Each variant is `platoon run --strategy eco-traffic` with ``--param`` assignments (``VARIANTS``),
run for the seeds of its road (``SEEDS``), two runs at a time; a run folder that already has its
summary.json is kept. It prints, per road, each variant's mean fuel per 100 km, the trucks' mean
distance, its safety overrides per run, the followers' share of time in platoon mode, and its
paired difference against IDM with the 95 % interval (Student's t over the seeds).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.confidence import format_interval, paired_difference  # noqa: E402
from analysis.traffic_report import PLATOON_MODE  # noqa: E402
from studies.traffic import SCENARIOS  # noqa: E402

SEEDS = {"motorway": (42, 43, 44, 45, 46, 47), "arterial": (42, 43, 44, 45)}
SEEDS["hilly"] = SEEDS["arterial"]
"""Seeds of each road: the motorway's traffic varies most, so it gets six."""
_ECO_TRAFFIC = ("--strategy", "eco-traffic")
_KINETIC = "eco_traffic.terminal_kinetic_weight"
VARIANTS: dict[str, tuple[str, ...]] = {
    "idm": ("--strategy", "idm"),
    "eco": ("--strategy", "eco"),
    "band 0 s (eq. 14), gap charge, ramp": (
        *_ECO_TRAFFIC,
        "--param",
        "eco_traffic.band_time_gap_s=0",
    ),
    "band 4 s": (*_ECO_TRAFFIC, "--param", "eco_traffic.band_time_gap_s=4"),
    "band 6 s, no ramp": (
        *_ECO_TRAFFIC,
        "--param",
        "eco_traffic.band_time_gap_s=6",
        "--param",
        "eco_traffic.cut_in_ramp=false",
    ),
    "band 6 s": (*_ECO_TRAFFIC, "--param", "eco_traffic.band_time_gap_s=6"),
    "band 6 s, kinetic 0.15": (
        *_ECO_TRAFFIC,
        "--param",
        "eco_traffic.band_time_gap_s=6",
        "--param",
        f"{_KINETIC}=0.15",
    ),
    "band 6 s, kinetic 0.3": (
        *_ECO_TRAFFIC,
        "--param",
        "eco_traffic.band_time_gap_s=6",
        "--param",
        f"{_KINETIC}=0.3",
    ),
    "band 8 s (the default)": _ECO_TRAFFIC,
    "band 8 s, kinetic 0.3": (*_ECO_TRAFFIC, "--param", f"{_KINETIC}=0.3"),
}
"""Each variant's `platoon run` options; the defaults are eco-traffic's (band 8 s, gap charge
1, the cut-in ramp, no kinetic credit)."""


def _folder(out: Path, road: str, variant: str, seed: int) -> Path:
    slug = "".join(c if c.isalnum() else "_" for c in variant)
    return out / road / slug / f"seed{seed}"


def _run(out: Path, road: str, variant: str, seed: int) -> Path:
    folder = _folder(out, road, variant, seed)
    if (folder / "summary.json").is_file():
        return folder
    scenario = next(s for s in SCENARIOS if s.name == road)
    command = [sys.executable, "-m", "studies.cli", "run", "--scenario", road]
    command += ["--cycle", scenario.cycle, "--seed", str(seed), "--out", str(folder), "--quiet"]
    for traffic in scenario.traffic:
        command += ["--traffic", traffic]
    command += list(VARIANTS[variant])
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode:
        raise RuntimeError(f"{road} {variant} seed {seed}: {done.stderr.strip()[-300:]}")
    return folder


def _row(folder: Path) -> dict:
    summary = json.loads((folder / "summary.json").read_text())
    frame = pd.read_csv(folder / "trajectories.csv", usecols=["index", "follow_mode"])
    followers = frame[frame["index"] >= 1]
    return {
        "fuel": summary["fuel_l_per_100km"]["mean"],
        "km": sum(summary["distance_m"].values()) / len(summary["distance_m"]) / 1000.0,
        "overrides": summary["safety_overrides"],
        "platoon_share": float((followers["follow_mode"] == PLATOON_MODE).mean()),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--roads", default=",".join(SEEDS))
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--out", type=Path, default=ROOT / "runs" / "eco_traffic_choices")
    args = parser.parse_args()
    roads = args.roads.split(",")
    variants = args.variants.split(",")
    unknown = [v for v in variants if v not in VARIANTS] + [r for r in roads if r not in SEEDS]
    if unknown:
        print(f"error: unknown variant or road: {', '.join(unknown)}", file=sys.stderr)
        return 2
    jobs = [(road, v, seed) for road in roads for v in variants for seed in SEEDS[road]]
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda job: _run(args.out, *job), jobs))
    for road in roads:
        rows = {
            v: pd.DataFrame({s: _row(_folder(args.out, road, v, s)) for s in SEEDS[road]}).T
            for v in variants
        }
        print(f"\n{road} (seeds {', '.join(map(str, SEEDS[road]))})")
        print("variant | L/100 km | km | overrides | platoon mode | vs idm [L/100 km]")
        for v, table in rows.items():
            versus = "-"
            if "idm" in rows and v != "idm":
                versus = format_interval(paired_difference(rows["idm"]["fuel"], table["fuel"]))
            print(
                f"{v} | {table['fuel'].mean():.2f} | {table['km'].mean():.2f} | "
                f"{table['overrides'].mean():.1f} | {100 * table['platoon_share'].mean():.0f} % | "
                f"{versus}"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
