"""Issue 24's acceptance on the paper's US06 (ideal road, the same numbers as SUMO's highway):
noisy sensors through the Kalman filter, a delayed and lossy channel that degrades, and Eco-DMPC
without the oracle preview."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from studies.cli import main

pytestmark = pytest.mark.slow  # whole US06 trips of the platoon, on the ideal road


def run(tmp_path, name: str, *options: str) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    out = tmp_path / name
    assert main(["run", "--quiet", "--world", "ideal", "--out", str(out), *options]) == 0
    summary = json.loads((out / "summary.json").read_text())
    return summary, pd.read_csv(out / "events.csv"), pd.read_csv(out / "trajectories.csv")


@pytest.fixture(scope="module")
def noise_free(tmp_path_factory) -> float:
    summary, _, _ = run(tmp_path_factory.mktemp("noise-free"), "run")
    return summary["fuel_l"]["total"]


@pytest.mark.parametrize(
    ("gap_std", "speed_std", "within"),
    [("0.5", "0.2", 0.03), ("1", "0.5", 0.08)],
)
def test_noisy_sensors_through_the_filter_cost_little_fuel(
    tmp_path, noise_free, gap_std, speed_std, within
):
    """The filter is on by default with noise: within 3 % (0.5 m, 0.2 m/s; measured +0.6 %)
    and 8 % (1 m, 0.5 m/s; +1.7 %) of the noise-free fuel; raw measurements cost far more."""
    noise = ("--gap-noise-std", gap_std, "--speed-noise-std", speed_std)
    filtered, _, _ = run(tmp_path, "kalman", *noise)
    assert filtered["config"]["controllers"]["estimator"]["kind"] == "kalman"
    assert filtered["collisions"] == 0
    assert filtered["fuel_l"]["total"] <= (1 + within) * noise_free
    raw, _, _ = run(tmp_path, "raw", *noise, "--estimator", "none")
    assert raw["fuel_l"]["total"] > (1 + 2 * within) * noise_free  # +19 % and +65 %


def test_one_second_latency_with_30_percent_loss_keeps_the_platoon_string_stable(tmp_path):
    """The followers degrade to the time gap of a vehicle without V2V: L-inf non-increasing
    along the platoon and at most 5 m (measured 1.47 / 1.35 / 1.27 m)."""
    summary, events, trajectories = run(tmp_path, "run", "--v2v-delay", "1", "--v2v-loss", "0.3")
    linf = [summary["linf_spacing_error_m"][f"truck{i}"] for i in (1, 2, 3)]
    assert max(linf) <= 5.0
    assert linf[0] >= linf[1] >= linf[2]
    assert (events["kind"] == "v2v_degraded").sum() == 3
    assert (trajectories["follow_mode"] == "degraded").any()


def test_three_second_latency_with_half_the_messages_lost_degrades_without_collision(tmp_path):
    summary, events, _ = run(tmp_path, "run", "--v2v-delay", "3", "--v2v-loss", "0.5")
    assert summary["collisions"] == 0
    degraded = events[events["kind"] == "v2v_degraded"]
    assert sorted(degraded["vehicle_id"]) == ["truck1", "truck2", "truck3"]


def test_without_the_oracle_eco_dmpc_still_saves_at_least_ten_percent_against_dmpc(tmp_path):
    """Both leaders forecast the HDV by constant acceleration: measured 47.53 against 59.91 L
    (20.7 % less)."""
    blind = ("--predictor", "constant-acceleration")
    eco, _, _ = run(tmp_path, "eco", "--strategy", "eco", *blind)
    dmpc, _, _ = run(tmp_path, "dmpc", "--strategy", "dmpc", *blind)
    saving = 1 - eco["fuel_l"]["total"] / dmpc["fuel_l"]["total"]
    assert saving >= 0.10
