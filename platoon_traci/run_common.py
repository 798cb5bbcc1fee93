"""What the one platoon's run and a fleet's run share: before they start, the output folder and
what SUMO's own checks assume of a controlled truck; after, the solvers' health in summary.json."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from controllers.leader_sqp import functions_compiled
from controllers.platoon import PlatoonParams
from controllers.safety import VEHICLE, SafeGapModel
from controllers.solver_faults import SolverTally
from controllers.v2v import ChannelCounts
from outputs.names import FLEET_TRUCKS, OUTPUTS, TRAJECTORIES_PARQUET
from platoon_traci.cycle import InputError
from platoon_traci.scenario import SUMO_DRIVEN


def prepare_out_dir(out_dir: Path) -> None:
    """Create ``out_dir`` and prove it writable; remove this tool's stale outputs there."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise InputError(
            f"cannot write to output folder {out_dir}: {exc.strerror or exc}"
        ) from None
    for name in (*OUTPUTS, TRAJECTORIES_PARQUET, FLEET_TRUCKS):
        (out_dir / name).unlink(missing_ok=True)


def sumo_checks(params: PlatoonParams, step_s: float, strategy: str) -> dict[str, Any]:
    """What SUMO's own checks assume about the controlled trucks: on real roads (the plans
    keep the safe gap) the safe-gap model's reaction time toward traffic and its standstill
    gap, so that the lane changes SUMO executes for a truck leave it the gaps the model needs;
    SUMO's defaults of the laboratory otherwise (one step, 1 m). Trucks SUMO drives keep
    their baseline's vType whatever the safety model: the model is ours, not theirs."""
    if not params.safety.in_plans or strategy in SUMO_DRIVEN:
        return {}
    model = SafeGapModel(params.safety, params.vehicle, step_s, params.v2v.delay_s)
    return {
        "truck_reaction_s": model.toward(VEHICLE).delay_s,
        "truck_min_gap_m": params.safety.min_gap_m,
    }


def solver_health(solves: SolverTally) -> dict[str, Any]:
    """summary.json's solver health: which solver answered how many control instants, per
    truck and in total (``solves``), and whether every CasADi function that was to be compiled
    to C is (``compiled_functions``; False: they ran interpreted, about 10x slower, in the
    process of the run, ``leader_sqp.CompileFallbackWarning``)."""
    return {"solves": solves.summary(), "compiled_functions": functions_compiled()}


def v2v_summary(
    trucks: ChannelCounts | None, hdv: ChannelCounts | None, events: Any
) -> dict[str, Any]:
    """What the V2V channel did: the trucks' plans sent and lost, control instants a follower
    had no plan young enough, the oldest plan used [s], the HDV's messages to the leader sent
    and lost (a fleet has no HDV: 0), and the links' degradations and recoveries (``events``:
    the run's ``EventLog``; zeros for strategies SUMO drives)."""
    return {
        "messages_sent": trucks.sent if trucks else 0,
        "messages_lost": trucks.lost if trucks else 0,
        "stale_instants": trucks.stale if trucks else 0,
        "max_plan_age_s": trucks.max_age_used_s if trucks else 0.0,
        "hdv_messages_sent": hdv.sent if hdv else 0,
        "hdv_messages_lost": hdv.lost if hdv else 0,
        "degradations": events.count("v2v_degraded"),
        "recoveries": events.count("v2v_restored"),
    }
