"""The paper's figures as headless PNG files (matplotlib's Agg canvas, no pyplot state).

Each ``plot_*`` function takes runs (or a sweep table), writes one PNG and returns its path.
Figures are built on ``matplotlib.figure.Figure`` with an explicit ``FigureCanvasAgg``, so nothing
here needs a display, touches the global backend, or leaks open figures.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from os import PathLike
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from analysis import paper, signals, strategies
from analysis.runs import Run, load_runs

FOLLOWER_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown")
DPI = 120
SWEEP_COLUMNS = ("desired_gap_m", "total_fuel_l")
"""Columns of the desired-gap sweep CSV of Fig. 2."""
SENSITIVITY_COLUMNS = ("parameter", "value", "total_fuel_l")
"""Columns a sensitivity CSV needs to be plotted (an optional ``strategy`` column splits lines)."""


def _figure(rows: int, height_per_row: float = 2.3) -> tuple[Figure, list[Axes]]:
    fig = Figure(figsize=(8.0, 0.6 + height_per_row * rows), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig, list(axes)


def _save(fig: Figure, path: str | PathLike[str]) -> Path:
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=DPI)
    return out


def _color(key: str, i: int) -> str:
    return strategies.color(key, i)


def plot_leader_comparison(
    runs: Mapping[str, Run | str | PathLike[str]], path: str | PathLike[str]
) -> Path:
    """Fig. 3: the leader truck's speed, acceleration and gap to the HDV over time, one line per
    strategy; the HDV's speed (from the first run) is drawn for reference."""
    loaded = load_runs(runs)
    if not loaded:
        raise ValueError("Fig. 3 needs at least one run")
    fig, (ax_v, ax_a, ax_d) = _figure(3)
    for i, (key, run) in enumerate(loaded.items()):
        frame = run.trajectories
        if i == 0:
            hdv = frame[frame["index"] == -1].sort_values("time_s")
            if len(hdv):
                ax_v.plot(
                    hdv["time_s"], hdv["speed_mps"], color="0.55", lw=0.8, ls="--", label="HDV"
                )
        leader = frame[frame["index"] == 0].sort_values("time_s")
        style = {"color": _color(key, i), "lw": 1.0, "label": strategies.label(key)}
        ax_v.plot(leader["time_s"], leader["speed_mps"], **style)
        ax_a.plot(leader["time_s"], leader["accel_mps2"], **style)
        ax_d.plot(leader["time_s"], leader["gap_m"], **style)
    ax_v.set_ylabel("speed [m/s]")
    ax_a.set_ylabel("acceleration [m/s²]")
    ax_d.set_ylabel("gap to HDV [m]")
    ax_d.set_xlabel("time [s]")
    fig.suptitle("Leader truck (Fig. 3)")
    fig.legend(
        *ax_v.get_legend_handles_labels(), loc="outside lower center", ncol=4, fontsize="small"
    )
    return _save(fig, path)


def plot_follower_errors(
    run: Run | str | PathLike[str],
    path: str | PathLike[str],
    title: str = "Followers under Eco-DMPC (Fig. 4)",
) -> Path:
    """Fig. 4: each follower's speed error (predecessor speed minus own speed), spacing error
    (gap minus d_s) and acceleration over time."""
    (loaded,) = load_runs({"run": run}).values()
    frame = loaded.trajectories
    speed_error = signals.speed_error_mps(frame)
    spacing = signals.by_vehicle(frame, "spacing_error_m")
    accel = signals.by_vehicle(frame, "accel_mps2")
    followers = [i for i in spacing.columns if i >= 1]
    if not followers:
        raise ValueError(f"{loaded.path}: Fig. 4 needs at least one follower truck")
    fig, (ax_e, ax_s, ax_a) = _figure(3)
    for j, i in enumerate(followers):
        style = {
            "color": FOLLOWER_COLORS[j % len(FOLLOWER_COLORS)],
            "lw": 0.9,
            "label": paper.truck_label(f"truck{i}"),
        }
        if i in speed_error.columns:
            ax_e.plot(speed_error.index, speed_error[i], **style)
        ax_s.plot(spacing.index, spacing[i], **style)
        ax_a.plot(accel.index, accel[i], **style)
    ax_e.set_ylabel("speed error [m/s]")
    ax_s.set_ylabel("spacing error [m]")
    ax_a.set_ylabel("acceleration [m/s²]")
    ax_a.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.legend(
        *ax_e.get_legend_handles_labels(),
        loc="outside lower center",
        ncol=len(followers),
        fontsize="small",
    )
    return _save(fig, path)


def plot_cumulative_fuel(
    runs: Mapping[str, Run | str | PathLike[str]], path: str | PathLike[str]
) -> Path:
    """Cumulative fuel of the whole platoon over time, one line per strategy."""
    loaded = load_runs(runs)
    if not loaded:
        raise ValueError("the fuel figure needs at least one run")
    fig, (ax,) = _figure(1, height_per_row=3.2)
    for i, (key, run) in enumerate(loaded.items()):
        fuel = signals.platoon_fuel_l(run.trajectories)
        ax.plot(
            fuel.index,
            fuel.to_numpy(),
            color=_color(key, i),
            lw=1.2,
            label=strategies.label(key),
        )
    ax.set_xlabel("time [s]")
    ax.set_ylabel("platoon fuel [L]")
    ax.set_title("Cumulative platoon fuel")
    ax.legend(loc="upper left", fontsize="small")
    return _save(fig, path)


def read_sweep(sweep: pd.DataFrame | str | PathLike[str]) -> pd.DataFrame:
    """The desired-gap sweep (columns ``desired_gap_m``, ``total_fuel_l``), sorted by gap."""
    frame = sweep.copy() if isinstance(sweep, pd.DataFrame) else pd.read_csv(sweep)
    missing = [c for c in SWEEP_COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(
            f"sweep table lacks column(s) {', '.join(missing)}; expected {', '.join(SWEEP_COLUMNS)}"
        )
    for c in SWEEP_COLUMNS:
        frame[c] = pd.to_numeric(frame[c], errors="raise")
    return frame.sort_values("desired_gap_m").reset_index(drop=True)


def plot_fuel_vs_gap(sweep: pd.DataFrame | str | PathLike[str], path: str | PathLike[str]) -> Path:
    """Fig. 2: total platoon fuel against the desired gap d_s (Eco-DMPC)."""
    frame = read_sweep(sweep)
    fig, (ax,) = _figure(1, height_per_row=3.2)
    ax.plot(frame["desired_gap_m"], frame["total_fuel_l"], marker="o", color="tab:green")
    ax.set_xlabel("desired gap $d_s$ [m]")
    ax.set_ylabel("platoon fuel [L]")
    ax.set_title("Total fuel vs desired gap (Fig. 2)")
    return _save(fig, path)


def can_plot_sensitivity(frame: pd.DataFrame) -> bool:
    """True when a sensitivity table has the columns ``plot_sensitivity`` needs."""
    return all(c in frame.columns for c in SENSITIVITY_COLUMNS)


def plot_sensitivity(frame: pd.DataFrame, path: str | PathLike[str]) -> Path:
    """Total fuel against each varied parameter, one panel per ``parameter`` and, when the table
    has a ``strategy`` column, one line per strategy."""
    if not can_plot_sensitivity(frame):
        raise ValueError(f"sensitivity table needs columns {', '.join(SENSITIVITY_COLUMNS)}")
    parameters = list(dict.fromkeys(frame["parameter"]))
    fig = Figure(figsize=(8.0, 0.6 + 2.6 * len(parameters)), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(parameters), 1, squeeze=False)[:, 0]
    for ax, name in zip(axes, parameters, strict=True):
        part = frame[frame["parameter"] == name]
        groups = (
            part.groupby("strategy", sort=False) if "strategy" in part.columns else [("", part)]
        )
        for i, (key, group) in enumerate(groups):
            group = group.sort_values("value")
            ax.plot(
                pd.to_numeric(group["value"]),
                group["total_fuel_l"],
                marker="o",
                color=_color(str(key), i),
                label=strategies.label(str(key)) or None,
            )
        ax.set_xlabel(str(name))
        ax.set_ylabel("platoon fuel [L]")
        ax.grid(True, alpha=0.3)
        if "strategy" in part.columns:
            ax.legend(fontsize="small")
    axes[0].set_title("Sensitivity of the platoon fuel")
    return _save(fig, path)


def plot_sweep_axis(
    frame: pd.DataFrame,
    parameter: str,
    path: str | PathLike[str],
    metric: str = "fuel_total_l",
    split: str | None = "strategy",
) -> Path:
    """A sweep's ``metric`` against a numeric parameter: the mean over the other parameters,
    with their minimum-maximum band; one line per value of ``split`` when it varies."""
    ok = frame[frame["status"] == "ok"]
    if split is not None and (split == parameter or split not in ok or ok[split].nunique() < 2):
        split = None
    groups = ok.groupby(split, sort=False) if split is not None else [("", ok)]
    fig, (ax,) = _figure(1, height_per_row=3.2)
    for i, (key, group) in enumerate(groups):
        stats = group.groupby(parameter)[metric].agg(["mean", "min", "max"]).sort_index()
        x = pd.to_numeric(stats.index.to_series())
        color = _color(str(key), i)
        label = strategies.label(str(key)) if split == "strategy" else str(key)
        ax.plot(x, stats["mean"], marker="o", color=color, label=label or None)
        if (stats["max"] > stats["min"]).any():
            ax.fill_between(x, stats["min"], stats["max"], color=color, alpha=0.15, lw=0)
    ax.set_xlabel(parameter)
    ax.set_ylabel("platoon fuel [L]" if metric == "fuel_total_l" else metric)
    ax.set_title(f"{metric} against {parameter} (mean, min-max over the other parameters)")
    if split is not None:
        ax.legend(fontsize="small", title=split)
    return _save(fig, path)


def elevation_m(vehicle: pd.DataFrame) -> pd.Series:
    """Elevation along a vehicle's trajectory relative to its first position [m]: the grade
    (rise over run) integrated over ``pos_m`` by the trapezoidal rule, indexed by ``pos_m``."""
    path = vehicle.sort_values("time_s")[["pos_m", "grade"]].drop_duplicates("pos_m")
    pos = path["pos_m"].to_numpy(dtype=float)
    grade = path["grade"].to_numpy(dtype=float)
    rise = np.concatenate([[0.0], np.cumsum(0.5 * (grade[1:] + grade[:-1]) * np.diff(pos))])
    return pd.Series(rise, index=pd.Index(pos, name="pos_m"), name="elevation_m")


def plot_route_profile(
    runs: Mapping[str, Run | str | PathLike[str]],
    path: str | PathLike[str],
    title: str = "Along the route",
    label: Callable[[str], str] = strategies.label,
) -> Path:
    """Against the leader's position along the route [km]: the elevation (when the road has a
    grade), the HDV's and each run's leader speed, the leader's gap and the followers' mean gap,
    one line per run (keyed by strategy or study variant)."""
    loaded = load_runs(runs)
    if not loaded:
        raise ValueError("the route figure needs at least one run")
    first_run = next(iter(loaded.values()))
    first = first_run.trajectories
    leader0 = first[first["index"] == 0]
    road = first_run.summary.get("road") or {}
    climbs = road.get("elevation_gain_m") or 0.0
    hilly = "grade" in first and (climbs > 0 or bool((leader0["grade"].abs() > 0).any()))
    fig, axes = _figure(4 if hilly else 3)
    if hilly:
        ax_z, ax_v, ax_g, ax_f = axes
        z = elevation_m(leader0)
        ax_z.plot(z.index / 1000.0, z.to_numpy(), color="0.3", lw=1.2)
        ax_z.set_ylabel("elevation [m]")
    else:
        ax_v, ax_g, ax_f = axes
    hdv = first[first["index"] == -1].sort_values("time_s")
    ax_v.plot(hdv["pos_m"] / 1000.0, hdv["speed_mps"], color="0.55", lw=0.8, ls="--", label="HDV")
    for i, (key, run) in enumerate(loaded.items()):
        frame = run.trajectories
        leader = frame[frame["index"] == 0].sort_values("time_s")
        style = {
            "color": _color(key, i),
            "ls": strategies.linestyle(key),
            "lw": 1.0,
            "label": label(key),
        }
        km = leader["pos_m"].to_numpy(dtype=float) / 1000.0
        ax_v.plot(km, leader["speed_mps"], **style)
        ax_g.plot(km, leader["gap_m"], **style)
        followers = frame[frame["index"] >= 1]
        if len(followers):
            mean_gap = followers.groupby("time_s")["gap_m"].mean()
            at = leader.set_index("time_s")["pos_m"].reindex(mean_gap.index) / 1000.0
            ax_f.plot(at.to_numpy(), mean_gap.to_numpy(), **style)
    ax_v.set_ylabel("speed [m/s]")
    ax_g.set_ylabel("leader's gap [m]")
    ax_f.set_ylabel("followers' mean gap [m]")
    ax_f.set_xlabel("leader's position along the route [km]")
    fig.suptitle(title)
    fig.legend(
        *ax_v.get_legend_handles_labels(), loc="outside lower center", ncol=4, fontsize="small"
    )
    return _save(fig, path)


def plot_fuel_per_distance(
    summary: pd.DataFrame,
    path: str | PathLike[str],
    title: str = "Fuel per 100 km",
    label: Callable[[str], str] = strategies.label,
) -> Path:
    """Bars of the platoon's litres and the trucks' mean fuel per 100 km by study variant, with
    whiskers from the minimum to the maximum over the seeds (columns of
    ``analysis.study_aggregate.summary_table``)."""
    if summary.empty:
        raise ValueError("the fuel figure needs at least one strategy")
    fig = Figure(figsize=(8.0, 4.2), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2, squeeze=False)[0]
    names = list(summary["variant"])
    x = np.arange(len(names))
    colors = [_color(str(v), i) for i, v in enumerate(names)]
    for ax, metric, unit in (
        (axes[0], "fuel_total_l", "platoon fuel [L]"),
        (axes[1], "fuel_l_per_100km", "mean truck fuel [L/100 km]"),
    ):
        mean = summary[metric].to_numpy(dtype=float)
        low = mean - summary[f"{metric}_min"].to_numpy(dtype=float)
        high = summary[f"{metric}_max"].to_numpy(dtype=float) - mean
        ax.bar(x, mean, color=colors, yerr=np.vstack([low, high]), capsize=3)
        ax.set_xticks(x, [label(str(v)) for v in names], rotation=30, ha="right", fontsize="small")
        ax.set_ylabel(unit)
        finite = mean[np.isfinite(mean)]
        if finite.size:  # a zoom on the differences: the bars start near the smallest value
            top = float(np.nanmax(mean + high))
            ax.set_ylim(0.9 * float(finite.min()), top + 0.02 * top)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle(title)
    return _save(fig, path)


def plot_savings(
    intervals: pd.DataFrame,
    path: str | PathLike[str],
    title: str = "Saving per 100 km",
    label: Callable[[str], str] = strategies.label,
) -> Path:
    """Bars of each variant's saving per 100 km against each baseline (one panel per
    baseline), with whiskers over its 95 % confidence interval where there is one (rows of
    ``analysis.study_aggregate.savings_intervals``: ``saving_per_100km_pct`` and its ``_low``,
    ``_high`` ends)."""
    if intervals.empty:
        raise ValueError("the savings figure needs at least one strategy against a baseline")
    baselines = list(dict.fromkeys(intervals["baseline"]))
    fig = Figure(figsize=(4.0 * len(baselines), 4.2), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, len(baselines), squeeze=False, sharey=True)[0]
    for ax, baseline in zip(axes, baselines, strict=True):
        rows = intervals[intervals["baseline"] == baseline]
        names = [str(v) for v in rows["variant"]]
        x = np.arange(len(names))
        mean = rows["saving_per_100km_pct"].to_numpy(dtype=float)
        low = rows["saving_per_100km_low_pct"].to_numpy(dtype=float)
        high = rows["saving_per_100km_high_pct"].to_numpy(dtype=float)
        ax.bar(x, mean, color=[_color(v, i) for i, v in enumerate(names)])
        has = np.isfinite(low) & np.isfinite(high) & np.isfinite(mean)
        if has.any():  # one seed: no interval, no whisker
            whiskers = np.vstack([mean[has] - low[has], high[has] - mean[has]])
            ax.errorbar(x[has], mean[has], yerr=whiskers, fmt="none", ecolor="black", capsize=3)
        ax.axhline(0.0, color="black", linewidth=0.8)
        ax.set_xticks(x, [label(v) for v in names], rotation=30, ha="right", fontsize="small")
        ax.set_title(f"against {label(str(baseline))}", fontsize="medium")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].set_ylabel("saving per 100 km [%] (positive: less fuel)")
    fig.suptitle(title)
    return _save(fig, path)
