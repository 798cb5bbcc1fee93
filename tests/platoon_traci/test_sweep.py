"""`platoon sweep` on Dask: a 2-worker local cluster, the session's external cluster (started and
stopped by ``tests/conftest.py``), resume and retry, a failing case that stops nothing, one worker
or two giving the same numbers, and SIGINT/SIGTERM ending a sweep with a valid table.

The cases are short runs on the ideal road (no SUMO) except the failing one, whose broken network
only SUMO can find.
"""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from outputs.names import CASES_DIR, RESULTS_CSV, RESULTS_PARQUET, RUN_LOG, SPEC_COPY, SUMMARY
from platoon_sweep import cases as sweep_cases
from platoon_sweep import engine
from platoon_sweep.engine import Engine
from platoon_sweep.results import STATUSES
from platoon_traci.provenance import code_fingerprint
from studies.cli import main

pytestmark = pytest.mark.usefixtures("watchdog")

GRID = """
[base]
world = "ideal"
duration = 10

[grid]
strategy = ["eco", "dmpc"]
gap = [5, 8]
"""
BROKEN = """
[[case]]
world = "sumo"
duration = 5
net = "{net}"
route-edges = "e0"
"""
NUMBERS = ["fuel_total_l", "fuel_truck3_l", "avg_gap_m", "linf_spacing_error_truck1_m"]
PLATOON = str(Path(sys.executable).with_name("platoon"))


def _spec(folder: Path, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    spec = folder / "spec.toml"
    spec.write_text(text)
    return spec


@pytest.fixture(scope="module")
def local_sweep(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Four ideal cases and one failing SUMO case, on a local cluster of two workers."""
    tmp = tmp_path_factory.mktemp("local")
    broken = tmp / "broken.net.xml"
    broken.write_text("<net><edge id='x'")
    spec = _spec(tmp, GRID + BROKEN.format(net=broken))
    out = tmp / "out"
    assert main(["sweep", str(spec), "--out", str(out), "--workers", "2", "--quiet"]) == 1
    return out


def test_local_sweep_writes_one_row_per_case_and_the_run_folders(local_sweep):
    frame = pd.read_parquet(local_sweep / RESULTS_PARQUET)
    assert len(frame) == 5 and frame["case_id"].is_unique
    assert list(frame.columns[:6]) == [
        "case_id",
        "strategy",
        "duration",
        "gap",
        "net",
        "route_edges",
    ]
    assert list(frame.columns[-2:]) == ["case_wall_time_s", "run_dir"]
    assert set(frame["status"]) <= set(STATUSES)
    ok = frame[frame["status"] == "ok"]
    assert len(ok) == 4 and ok["error"].isna().all()
    assert sorted(zip(ok["strategy"], ok["gap"], strict=True)) == [
        ("dmpc", 5.0),
        ("dmpc", 8.0),
        ("eco", 5.0),
        ("eco", 8.0),
    ]
    for row in ok.to_dict("records"):
        assert row["run_dir"] == f"{CASES_DIR}/{row['case_id']}"
        assert (local_sweep / row["run_dir"] / SUMMARY).is_file()
        assert (local_sweep / row["run_dir"] / RUN_LOG).is_file()
    assert ok[[f"fuel_truck{i}_l" for i in range(4)]].sum(axis=1).to_numpy() == pytest.approx(
        ok["fuel_total_l"].to_numpy()
    )
    csv = pd.read_csv(local_sweep / RESULTS_CSV)
    assert list(csv.columns) == list(frame.columns) and len(csv) == 5
    assert csv["fuel_total_l"].to_numpy() == pytest.approx(
        frame["fuel_total_l"].to_numpy(), nan_ok=True
    )
    assert "[grid]" in (local_sweep / SPEC_COPY).read_text()


def test_a_failing_case_is_isolated_and_says_why(local_sweep):
    frame = pd.read_parquet(local_sweep / RESULTS_PARQUET)
    (failed,) = frame[frame["status"] == "failed"].to_dict("records")
    assert failed["world"] == "sumo" and "broken.net.xml" in failed["error"]
    assert pd.isna(failed["fuel_total_l"])
    assert not (local_sweep / failed["run_dir"] / SUMMARY).exists()
    assert "broken.net.xml" in (local_sweep / failed["run_dir"] / RUN_LOG).read_text()


def test_rerun_resumes_without_running_anything(local_sweep, tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    shutil.copytree(local_sweep, out)
    before = {p: p.stat().st_mtime_ns for p in out.glob(f"{CASES_DIR}/*/{SUMMARY}")}

    def no_cluster(*args, **kwargs):
        raise AssertionError("a resumed sweep with nothing to run starts no cluster")

    monkeypatch.setattr(Engine, "_connect", no_cluster)
    assert main(["sweep", str(out / SPEC_COPY), "--out", str(out), "--quiet"]) == 1
    assert "(0 run now, 5 from before)" in capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in before} == before
    frame = pd.read_parquet(out / RESULTS_PARQUET)
    original = pd.read_parquet(local_sweep / RESULTS_PARQUET)
    pd.testing.assert_frame_equal(frame, original)


def test_a_resume_after_the_code_changed_reruns_every_case_and_relabels_none(
    local_sweep, tmp_path, dask_scheduler, monkeypatch, capsys
):
    """Another code fingerprint (or a changed default: the resolved run is in the id too) is
    another case: nothing of the old table is reused under the new ids. Here only the sweep's
    process sees the other code, so each case's own process finds that it would compute
    another case than the sweep asked for, and refuses."""
    out = tmp_path / "out"
    shutil.copytree(local_sweep, out)
    old = set(pd.read_parquet(out / RESULTS_PARQUET)["case_id"])
    monkeypatch.setattr(sweep_cases, "code_fingerprint", lambda: "other-code")
    args = ["sweep", str(out / SPEC_COPY), "--out", str(out), "--quiet"]
    assert main([*args, "--scheduler", dask_scheduler]) == 1  # the broken case fails again
    assert "(5 run now, 0 from before)" in capsys.readouterr().out
    frame = pd.read_parquet(out / RESULTS_PARQUET)
    assert len(frame) == 5 and not set(frame["case_id"]) & old
    assert list(frame["status"]) == ["failed"] * 5
    stale = frame[frame["world"] == "ideal"]
    assert len(stale) == 4
    assert stale["error"].str.contains("the code or an input file changed").all()
    for row in stale.to_dict("records"):
        assert not (out / row["run_dir"] / SUMMARY).exists()
    # The old cases' folders keep what that code computed, with its fingerprint.
    summary = json.loads(next(out.glob(f"{CASES_DIR}/*/{SUMMARY}")).read_text())
    assert summary["code"]["fingerprint"] == code_fingerprint()
    assert summary["case_id"] in old


def test_retry_failed_reruns_only_the_failed_case(local_sweep, tmp_path, dask_scheduler, capsys):
    out = tmp_path / "out"
    shutil.copytree(local_sweep, out)
    before = {p: p.stat().st_mtime_ns for p in out.glob(f"{CASES_DIR}/*/{SUMMARY}")}
    args = ["sweep", str(out / SPEC_COPY), "--out", str(out), "--retry-failed", "--quiet"]
    assert main([*args, "--scheduler", dask_scheduler]) == 1  # broken again
    assert "(1 run now, 4 from before)" in capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in before} == before
    frame = pd.read_parquet(out / RESULTS_PARQUET)
    assert list(frame["status"]).count("failed") == 1 and len(frame) == 5


def test_one_worker_and_two_workers_give_identical_results(local_sweep, tmp_path):
    spec = _spec(tmp_path, GRID)
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "--out", str(out), "--jobs", "1", "--quiet"]) == 0
    one = pd.read_parquet(out / RESULTS_PARQUET).set_index("case_id")
    two = pd.read_parquet(local_sweep / RESULTS_PARQUET).set_index("case_id")
    assert set(one.index) < set(two.index)  # the same cases, the same content ids
    pd.testing.assert_frame_equal(one[NUMBERS], two.loc[one.index, NUMBERS], check_exact=True)


def test_sweep_on_the_external_cluster_gives_the_local_numbers(
    local_sweep, tmp_path, dask_scheduler
):
    """The session's `dask scheduler` + `dask worker` cluster (``tests/conftest.py``)."""
    spec = _spec(tmp_path, GRID)
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "--out", str(out), "--scheduler", dask_scheduler]) == 0
    remote = pd.read_parquet(out / RESULTS_PARQUET).set_index("case_id")
    local = pd.read_parquet(local_sweep / RESULTS_PARQUET).set_index("case_id")
    assert list(remote["status"]) == ["ok"] * 4
    pd.testing.assert_frame_equal(
        remote[NUMBERS], local.loc[remote.index, NUMBERS], check_exact=True
    )


@pytest.mark.sumo
def test_cases_in_forked_processes_match_the_stored_references(tmp_path, dask_scheduler):
    """The reference runs of test_references.py (120 s, seed 42), as sweep cases: a process
    forked from a case server gives the numbers of a run in a process of its own."""
    reference = pd.read_csv(Path(__file__).with_name("references") / "short_runs.csv")
    spec = _spec(
        tmp_path,
        '[base]\nduration = 120\n[[case]]\nstrategy = "sumo"\n'
        + "".join(f'[[case]]\nstrategy = "{s}"\n' for s in ("eco", "dmpc", "idm"))
        + "".join(f'[[case]]\nstrategy = "{s}"\nworld = "ideal"\n' for s in ("eco", "dmpc", "idm")),
    )
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "--out", str(out), "--scheduler", dask_scheduler]) == 0
    for row in pd.read_parquet(out / RESULTS_PARQUET).to_dict("records"):
        expected = reference[
            (reference["world"] == row["world"]) & (reference["strategy"] == row["strategy"])
        ].set_index("vehicle_id")
        assert row["fuel_total_l"] == pytest.approx(expected.loc["total", "fuel_l"], rel=1e-5)
        assert row["avg_gap_m"] == pytest.approx(expected.loc["total", "avg_gap_m"], rel=1e-5)
        for truck in ("truck1", "truck3"):
            assert row[f"fuel_{truck}_l"] == pytest.approx(expected.loc[truck, "fuel_l"], rel=1e-5)
            assert row[f"linf_spacing_error_{truck}_m"] == pytest.approx(
                expected.loc[truck, "linf_spacing_error_m"], rel=1e-5
            )


def test_an_unreachable_scheduler_is_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "CONNECT_TIMEOUT_S", 0.5)
    spec = _spec(tmp_path, GRID)
    code = main(
        ["sweep", str(spec), "--out", str(tmp_path / "out"), "--scheduler", "tcp://127.0.0.1:9"]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--scheduler tcp://127.0.0.1:9" in err[0], err


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_ends_the_sweep_with_a_valid_table(tmp_path, dask_scheduler, signum):
    """Whole US06 trips (about a second each, ideal road): the signal comes while cases run."""
    spec = _spec(tmp_path, '[base]\nworld = "ideal"\n[grid]\ngap = [3, 4, 5, 6, 7, 8]\n')
    out = tmp_path / "out"
    sweep = subprocess.Popen(
        [PLATOON, "sweep", str(spec), "--out", str(out), "--scheduler", dask_scheduler],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 240
    while not list(out.glob(f"{CASES_DIR}/*/{RUN_LOG}")) and time.monotonic() < deadline:
        assert sweep.poll() is None, sweep.communicate()
        time.sleep(0.2)
    sweep.send_signal(signum)
    _, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 128 + signum, err
    assert (
        err.strip()
        .splitlines()[-1]
        .startswith(f"platoon: interrupted by {signal.Signals(signum).name}")
    )
    frame = pd.read_parquet(out / RESULTS_PARQUET)
    assert len(frame) == 6 and set(frame["status"]) <= {"ok", "interrupted"}
    assert "interrupted" in set(frame["status"])
    for row in frame[frame["status"] == "interrupted"].to_dict("records"):
        # An interrupted case wrote nothing yet, or its steps so far marked interrupted.
        summary = out / row["run_dir"] / SUMMARY
        assert not summary.exists() or json.loads(summary.read_text())["interrupted"] is True
