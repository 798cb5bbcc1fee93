"""The fault study (`platoon faults`): Eco-DMPC over a grid of V2V faults and sensor noise.

The cases: every V2V delay x loss of ``DELAYS_S`` x ``LOSSES`` (the fault-free run is delay 0,
loss 0), then each sensor-noise level of ``NOISE_LEVELS`` with a perfect channel, on the
command's scenario (by default the paper's US06 highway), for each seed (``faults_seeds``):
the seed is SUMO's traffic and the draws of the losses and the noise. The table and the heat
maps come from the results table (``analysis.faults``); ``--docs`` publishes them as
docs/faults.md.
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from analysis.faults import FAULTS_MD, FaultRun, build_faults_report
from outputs.names import FIGURES_DIR
from outputs.writing import write_text_atomic
from platoon_sweep.cases import Case, make_case
from platoon_sweep.engine import Engine
from platoon_traci.options import laboratory
from studies.publish import generated_stamp
from studies.run import Echo, run_cases
from studies.specs import (
    FAULT_HIGHWAY_SEEDS,
    FAULT_TRAFFIC_SEEDS,
    parse_seeds,
    refuse_own_options,
    with_option,
)

DELAYS_S = (0.0, 1.0, 2.0, 3.0)
"""V2V delays of the grid [s]."""
LOSSES = (0.0, 0.1, 0.3, 0.5)
"""Fractions of V2V messages lost."""
NOISE_LEVELS = ((0.2, 0.1), (0.5, 0.2), (1.0, 0.5))
"""(gap noise std [m], speed noise std [m/s]) of the noise cases, a perfect channel."""
STRATEGY = "eco"


def _check_base(base: Mapping[str, Any]) -> None:
    refuse_own_options(
        base,
        (("seed", "--seed"),),
        "faults",
        "each seed of --seeds runs the whole grid: use --seeds",
    )


def faults_seeds(base: Mapping[str, Any], text: str | None) -> tuple[int, ...]:
    """The study's seeds: ``--seeds`` (``studies.specs.parse_seeds``), or without it
    ``FAULT_HIGHWAY_SEEDS`` on the paper's highway (``platoon_traci.options.laboratory``) and
    ``FAULT_TRAFFIC_SEEDS`` on any other scenario or network (``base`` gives ``scenario``,
    ``net`` or ``sumocfg``). ``base`` may not set ``seed``."""
    _check_base(base)
    if text is not None:
        return parse_seeds(text)
    on_the_highway = laboratory(argparse.Namespace(**base))
    return FAULT_HIGHWAY_SEEDS if on_the_highway else FAULT_TRAFFIC_SEEDS


def fault_cases(
    base: Mapping[str, Any], seeds: Sequence[int] = FAULT_HIGHWAY_SEEDS
) -> list[tuple[FaultRun, Case]]:
    """The grid's runs for each seed, into ``seed<seed>/<setting>``: per seed the fault-free
    case first, then every delay x loss, then the noise levels."""
    _check_base(base)
    options = with_option(base, "strategy", STRATEGY)
    out = []
    for seed in seeds:
        seeded = with_option(options, "seed", seed)
        for faults, setting in _settings():
            folder = f"seed{seed}/{setting}"
            out.append((FaultRun(seed, faults, folder), _case(seeded, faults, folder)))
    return out


def _settings() -> list[tuple[dict[str, float], str]]:
    """The grid's fault settings and their folder names, the fault-free setting first."""
    out = []
    for delay in DELAYS_S:
        for loss in LOSSES:
            faults = {
                "v2v_delay": delay,
                "v2v_loss": loss,
                "gap_noise_std": 0.0,
                "speed_noise_std": 0.0,
            }
            out.append((faults, f"v2v_delay={delay:g}s_loss={loss:g}"))
    for gap_std, speed_std in NOISE_LEVELS:
        faults = {
            "v2v_delay": 0.0,
            "v2v_loss": 0.0,
            "gap_noise_std": gap_std,
            "speed_noise_std": speed_std,
        }
        out.append((faults, f"noise_gap={gap_std:g}m_speed={speed_std:g}mps"))
    return out


def _case(options: Mapping[str, Any], faults: Mapping[str, float], folder: str) -> Case:
    for dest, value in faults.items():
        options = with_option(options, dest, value)
    return make_case(options, folder, folder)


def faults_study(
    base: Mapping[str, Any],
    out_dir: Path,
    engine: Engine,
    docs_dir: Path | None,
    command: str,
    echo: Echo | None = print,
    seeds: Sequence[int] = FAULT_HIGHWAY_SEEDS,
) -> Sequence[Path]:
    """Run the grid for each seed into ``out_dir/seed<seed>/<setting>/``, write
    ``out_dir/faults.md``, ``faults.csv``, ``faults_cells.csv`` and ``figures/``, and with
    ``docs_dir`` publish them there as ``faults.md`` and ``figures/``."""
    cases = fault_cases(base, seeds)
    table = run_cases(engine, [c for _, c in cases], out_dir, echo)
    stamp = generated_stamp(command)
    written = [build_faults_report(cases, table, out_dir, out_dir / FIGURES_DIR, stamp)]
    if docs_dir is not None:
        report = build_faults_report(cases, table, out_dir, docs_dir / FIGURES_DIR, stamp)
        target = docs_dir / FAULTS_MD
        write_text_atomic(report.read_text(), target)
        written.append(target)
    return written
