"""The report's notes: why our numbers differ from the paper's, written from the runs' own files.

``differences_notes`` returns markdown for ``build_report(notes=...)``. Every number in it is read
from the runs (``summary.json``, ``trajectories.csv``) or from the sensitivity table; the fixed
text only names what the paper leaves open and states our hypotheses as hypotheses. Sentences
whose truth depends on the numbers (a sign, an ordering) are chosen by the numbers.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import fields
from os import PathLike
from typing import Any

import numpy as np
import pandas as pd

from analysis import paper, tables
from analysis.runs import Run, load_runs
from controllers.idm import idm_equilibrium_gap_m
from controllers.params import IdmParams

SENSITIVITY_LABELS = {
    "tau_s": "tau [s]",
    "rolling_lambda0": "lambda_0 [-]",
    "leader_initial_gap_m": "leader initial gap [m]",
    "step_length_s": "SUMO step [s]",
}
"""Display names of the sensitivity table's parameters."""


def _get(mapping: Any, *keys: str) -> Any:
    for key in keys:
        if not isinstance(mapping, Mapping) or key not in mapping:
            return None
        mapping = mapping[key]
    return mapping


def _fmt(value: Any, pattern: str = "{:g}", missing: str = "not recorded") -> str:
    return missing if value is None else pattern.format(value)


def _pct(ours: float, ref: float) -> float:
    return (ours - ref) / abs(ref) * 100.0 if ref else math.nan


def _leader_motion(run: Run) -> dict[str, float]:
    """RMS acceleration and hardest braking of the HDV and of the leader truck [m/s^2]."""
    frame = run.trajectories
    out = {}
    for name, index in (("hdv", -1), ("leader", 0)):
        accel = frame.loc[frame["index"] == index, "accel_mps2"].to_numpy(dtype=float)
        accel = accel[np.isfinite(accel)]
        out[f"{name}_rms"] = float(np.sqrt(np.mean(accel**2))) if accel.size else math.nan
        out[f"{name}_min"] = float(accel.min()) if accel.size else math.nan
    return out


def _mean_gaps(run: Run) -> tuple[float, float]:
    """Mean gap of the leader to the HDV and mean gap of the followers [m]."""
    frame = run.trajectories
    leader = frame.loc[frame["index"] == 0, "gap_m"].mean()
    followers = frame.loc[frame["index"] >= 1, "gap_m"].mean()
    return float(leader), float(followers)


IDM_FIELDS = {f.name for f in fields(IdmParams)}


def sensitivity_savings(sensitivity: pd.DataFrame) -> pd.DataFrame:
    """Totals per strategy and the Table IV savings for each (parameter, value) of a long
    sensitivity table (columns ``parameter, value, strategy, total_fuel_l``).

    Returns
    -------
    DataFrame
        ``parameter, value``, one ``<strategy>_total_l`` column per strategy [L], and one
        ``<comparison>_pct`` column per Table IV comparison whose strategies are present [%].
    """
    rows = []
    for (name, value), group in sensitivity.groupby(["parameter", "value"], sort=False):
        fuel = {
            s: {paper.TOTAL: float(f)}
            for s, f in zip(group["strategy"], group["total_fuel_l"], strict=True)
        }
        row: dict[str, Any] = {"parameter": name, "value": value}
        row.update({f"{s}_total_l": fuel[s][paper.TOTAL] for s in fuel})
        improvement = tables.improvement_from_fuel(fuel)
        row.update(
            {
                f"{c}_pct": v
                for c, v in zip(
                    improvement["comparison"], improvement["improvement_pct"], strict=True
                )
            }
        )
        rows.append(row)
    return pd.DataFrame(rows)


def _savings_markdown(savings: pd.DataFrame) -> str:
    shown = savings.copy()
    shown["parameter"] = shown["parameter"].map(lambda p: SENSITIVITY_LABELS.get(p, p))
    shown["value"] = shown["value"].map(lambda v: f"{v:g}")
    headers = {"parameter": "Parameter", "value": "Value"}
    headers.update({f"{s}_total_l": f"{paper.strategy_label(s)} [L]" for s in paper.STRATEGIES})
    headers.update({f"{c.key}_pct": f"{c.label} [%]" for c in paper.TABLE_IV_COMPARISONS})
    formats = {f"{c.key}_pct": "{:+.2f}" for c in paper.TABLE_IV_COMPARISONS}
    return tables.markdown_table(shown, formats=formats, headers=headers)


def _span(values: pd.Series) -> str:
    return f"{values.min():+.2f} % to {values.max():+.2f} %"


def differences_notes(
    runs: Mapping[str, Run | str | PathLike[str]],
    sensitivity: pd.DataFrame | str | PathLike[str] | None = None,
) -> str:
    """Markdown explaining where and why our numbers differ from the paper's.

    Parameters
    ----------
    runs
        Run folders (or loaded runs) keyed by strategy (``eco``, ``dmpc``, ``idm``); sections
        whose runs are missing are left out.
    sensitivity
        The long sensitivity table (``parameter, value, strategy, total_fuel_l``, optionally
        ``avg_gap_m``), or its CSV; optional.

    Returns
    -------
    str
        Markdown, without a top-level heading.
    """
    loaded = load_runs(runs)
    sens = (
        pd.read_csv(sensitivity)
        if sensitivity is not None and not isinstance(sensitivity, pd.DataFrame)
        else sensitivity
    )
    fuel = {k: r.fuel_l for k, r in loaded.items()}
    out: list[str] = []

    # 1. What the paper leaves open, and the values these runs used.
    any_run = next(iter(loaded.values()))
    config = any_run.config
    vehicle = _get(config, "controllers", "vehicle") or {}
    fuel_params = _get(config, "controllers", "fuel") or {}
    scenario = _get(config, "scenario") or {}
    lambdas = [
        fuel_params.get(k) for k in ("rolling_lambda0", "rolling_lambda1_hpkmh", "rolling_lambda2")
    ]
    lambda_text = (
        "(" + ", ".join(f"{v:g}" for v in lambdas) + ")"
        if all(v is not None for v in lambdas)
        else "not recorded"
    )
    out.append(
        "**What the paper does not state.** The paper gives neither the actuation lag tau, "
        "nor the rolling-resistance constants lambda_0..2 of eq. 11, nor the leader's "
        "initial gap to the HDV, nor how and at which step its plant is integrated "
        "(`docs/choices.md`). These runs use "
        f"tau = {_fmt(vehicle.get('tau_s'))} s, (lambda_0, lambda_1, lambda_2) = "
        f"{lambda_text}, a leader initial gap of "
        f"{_fmt(scenario.get('leader_initial_gap_m'))} m, and the "
        f"{_fmt(any_run.world, '{}')} world with a "
        f"{_fmt(scenario.get('step_length_s'))} s step. Absolute litres depend on all "
        "of these (the sensitivity table, when given, shows by how much), so they are "
        "not expected to match the paper's; the savings (Table IV) and the orderings "
        "are what the comparison is about."
    )
    diffs = [
        f"{paper.strategy_label(s)} {_pct(fuel[s][paper.TOTAL], ref[paper.TOTAL]):+.1f} %"
        for s, ref in paper.TABLE_III_FUEL_L.items()
        if s in fuel
    ]
    durations = {r.metric("duration_s") for r in loaded.values()}
    if durations != {paper.CYCLE_DURATION_S}:
        simulated = ", ".join(f"{d:g}" for d in sorted(durations))
        out.append(
            f"These runs simulate {simulated} s, not the paper's "
            f"{paper.CYCLE_DURATION_S:g} s trip: their litres are not comparable with "
            "Table III."
        )
    elif diffs:
        out.append("Our platoon totals differ from Table III by " + ", ".join(diffs) + ".")

    # 2. The DMPC baseline against IDM.
    if "dmpc" in fuel and "idm" in fuel:
        ours = tables.improvement_pct(
            fuel["dmpc"][paper.TOTAL], fuel["idm"][paper.TOTAL], fuel["dmpc"][paper.TOTAL]
        )
        ref = paper.TABLE_IV_IMPROVEMENT_PCT["dmpc_vs_idm"][paper.TOTAL]
        text = (
            f"**The DMPC baseline.** In the paper the DMPC platoon burns more than the IDM "
            f"platoon ({paper.TABLE_III_FUEL_L['dmpc'][paper.TOTAL]:.2f} L vs "
            f"{paper.TABLE_III_FUEL_L['idm'][paper.TOTAL]:.2f} L, DMPC vs IDM {ref:+.2f} %). "
            f"Ours burns {fuel['dmpc'][paper.TOTAL]:.2f} L vs "
            f"{fuel['idm'][paper.TOTAL]:.2f} L (DMPC vs IDM {ours:+.2f} %)"
        )
        if ours > 0:
            text += (
                ", so our DMPC platoon is the cheaper of the two baselines, and Eco-DMPC's "
                "saving over DMPC is necessarily smaller than its saving over IDM, the "
                "reverse of the paper's Table IV. Hypothesis, not tested here: our DMPC "
                "leader takes the HDV's speed preview as the forecast of its predecessor "
                "(the disturbance of eq. 9, as the interval-mean acceleration of each "
                "sample, `docs/choices.md`), so it "
                "anticipates the HDV's speed changes instead of reacting to the measured "
                "gap, and brakes less hard; the paper does not say what its DMPC leader "
                "knows of the HDV."
            )
        else:
            text += ", the same ordering as the paper's."
        per_truck = tables.improvement_from_fuel({k: fuel[k] for k in ("dmpc", "idm")})
        per_truck = per_truck[
            (per_truck["comparison"] == "dmpc_vs_idm") & (per_truck["truck"] != paper.TOTAL)
        ].set_index("truck")
        ref_trucks = paper.TABLE_IV_IMPROVEMENT_PCT["dmpc_vs_idm"]
        followers = [t for t in per_truck.index if t != paper.TRUCKS[0] and t in ref_trucks]
        if paper.TRUCKS[0] in per_truck.index and followers:
            ours_f = per_truck.loc[followers, "improvement_pct"]
            ref_f = pd.Series([ref_trucks[t] for t in followers])
            text += (
                f" Per truck (DMPC vs IDM), our leader "
                f"{per_truck.loc[paper.TRUCKS[0], 'improvement_pct']:+.2f} % (paper "
                f"{ref_trucks[paper.TRUCKS[0]]:+.2f} %), our followers "
                f"{ours_f.min():+.2f} % to {ours_f.max():+.2f} % (paper "
                f"{ref_f.min():+.2f} % to {ref_f.max():+.2f} %)."
            )
            leader_agrees = np.sign(per_truck.loc[paper.TRUCKS[0], "improvement_pct"]) == np.sign(
                ref_trucks[paper.TRUCKS[0]]
            )
            followers_flip = all(
                np.sign(per_truck.loc[t, "improvement_pct"]) != np.sign(ref_trucks[t])
                for t in followers
            )
            if leader_agrees and followers_flip:
                text += " The ordering flips on the followers only."
        if "dmpc" in loaded:
            try:
                motion = _leader_motion(loaded["dmpc"])
            except (ValueError, KeyError):
                motion = {}
            if motion and all(math.isfinite(v) for v in motion.values()):
                text += (
                    f" In our DMPC run the leader's RMS acceleration is "
                    f"{motion['leader_rms']:.2f} m/s² and its hardest braking "
                    f"{motion['leader_min']:.2f} m/s², against the HDV's "
                    f"{motion['hdv_rms']:.2f} m/s² and {motion['hdv_min']:.2f} m/s²."
                )
        if sens is not None:
            text += (
                " The sensitivity table below shows whether the sign survives the open parameters."
            )
        out.append(text)

    # 3. The IDM gap.
    if "idm" in loaded:
        run = loaded["idm"]
        idm = _get(run.config, "controllers", "idm")
        reference = paper.TABLE_V_AVG_GAP_M["idm"]
        relation = "larger than" if run.avg_gap_m > reference else "smaller than"
        text = (
            f"**The IDM gap.** Our IDM platoon's average gap is {run.avg_gap_m:.2f} m, "
            f"{relation} the paper's {reference:.2f} m."
        )
        try:
            leader_gap, follower_gap = _mean_gaps(run)
            text += (
                f" The leader's mean gap to the HDV is {leader_gap:.1f} m, the followers' "
                f"{follower_gap:.1f} m."
            )
        except (ValueError, KeyError):
            pass
        needed = ("desired_speed_mps", "accel_exponent", "jam_distance_m", "time_headway_s")
        if isinstance(idm, Mapping) and all(isinstance(idm.get(k), (int, float)) for k in needed):
            # The run's own IDM parameters, through the model's own formula.
            params = IdmParams(**{k: v for k, v in idm.items() if k in IDM_FIELDS})
            g20, g30 = (idm_equilibrium_gap_m(v, params) for v in (20.0, 30.0))
            text += (
                f" v_s is the HDV's maximum speed, {idm['desired_speed_mps']:.2f} m/s "
                f"(Section IV.A); the free-road term (v/v_s)^delta of eq. 21 raises the "
                f"IDM's equilibrium gap (s_0 + vT)/sqrt(1 - (v/v_s)^delta) from "
                f"{g20:.0f} m at 20 m/s to {g30:.0f} m at 30 m/s, so the IDM trucks "
                f"keep far back at highway speeds."
            )
        text += (
            " Our IDM command also passes through the lagged plant (tau) and is held for "
            "Ts = 1 s, like every strategy (`docs/choices.md`); the paper does not say how "
            "its IDM acts, and one without lag or updated more often may keep other gaps "
            "(hypothesis)."
        )
        if sens is not None and "avg_gap_m" in sens.columns:
            rows = sens[(sens["parameter"] == "tau_s") & (sens["strategy"] == "idm")]
            if len(rows) > 1:
                rows = rows.sort_values("value")
                pairs = ", ".join(
                    f"{g:.1f} m at tau = {v:g} s"
                    for v, g in zip(rows["value"], rows["avg_gap_m"], strict=True)
                )
                text += f" In the sensitivity runs the IDM average gap is {pairs}"
                spread = float(rows["avg_gap_m"].max() - rows["avg_gap_m"].min())
                difference = abs(run.avg_gap_m - reference)
                if spread < 0.25 * difference:
                    text += (
                        f": the lag moves it by {spread:.1f} m, so it does not explain the "
                        f"{difference:.1f} m difference from the paper."
                    )
                else:
                    text += f": the lag moves it by {spread:.1f} m."
        out.append(text)

    # 4. Eco-DMPC's gap and the L-inf norms.
    if "eco" in loaded:
        run = loaded["eco"]
        text = (
            f"**Eco-DMPC.** Average gap {run.avg_gap_m:.2f} m (paper "
            f"{paper.TABLE_V_AVG_GAP_M['eco']:.2f} m)."
        )
        linf = run.linf_spacing_error_m
        if linf:
            ours = " / ".join(f"{v:.2f}" for v in linf.values())
            ref = " / ".join(
                f"{paper.LINF_SPACING_ERROR_M[k]:.2f}"
                for k in linf
                if k in paper.LINF_SPACING_ERROR_M
            )
            values = list(linf.values())
            decreasing = all(a > b for a, b in zip(values, values[1:], strict=False))
            text += (
                f" Followers' L-inf spacing errors {ours} m (paper {ref} m): they "
                f"{'decrease' if decreasing else 'do not decrease'} along the platoon"
                f"{', as lemma 3 requires' if decreasing else ', against lemma 3'}. The "
                "eq. 18 bounds are softened (`docs/choices.md`); the largest violation is "
                "in the Runs table."
            )
        out.append(text)

    # 5. The sensitivity of the savings.
    if sens is not None and {"parameter", "value", "strategy", "total_fuel_l"} <= set(sens):
        savings = sensitivity_savings(sens)
        text = [
            "**Sensitivity to the open parameters.** Each parameter moves alone, the others "
            "stay at the base values above; totals in litres, savings as in Table IV."
        ]
        for column, key in (("eco_vs_dmpc_pct", "eco_vs_dmpc"), ("eco_vs_idm_pct", "eco_vs_idm")):
            if column in savings:
                label = next(c.label for c in paper.TABLE_IV_COMPARISONS if c.key == key)
                text.append(
                    f"Across these {len(savings)} settings {label} ranges from "
                    f"{_span(savings[column])} (paper "
                    f"{paper.TABLE_IV_IMPROVEMENT_PCT[key][paper.TOTAL]:+.2f} %)."
                )
        if "dmpc_vs_idm_pct" in savings:
            positive = int((savings["dmpc_vs_idm_pct"] > 0).sum())
            text.append(
                f"DMPC burns less than IDM in {positive} of {len(savings)} settings "
                f"(the paper's DMPC burns more)."
            )
        out.append(" ".join(text) + "\n\n" + _savings_markdown(savings))
    return "\n\n".join(out) + "\n"
