"""`platoon compare`, `sweep-gap`, `sensitivity`, `report`: outputs on good input, one line on bad.

Short runs on the ideal road (no SUMO) unless marked ``sumo``. The studies run on the sweep
engine like the full reproduction, on the session's external Dask cluster (one start-up for all;
the default local cluster is tested with `platoon sweep`, tests/platoon_traci/test_sweep.py).
"""

from __future__ import annotations

import json
import subprocess
from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from analysis import paper, tables
from analysis.report import NOTES_BEGIN
from outputs.names import (
    RESULTS_PARQUET,
    SENSITIVITY_CSV,
    STUDY_CSV,
    STUDY_JSON,
    STUDY_SUMMARY_CSV,
    SWEEP_CSV,
)
from platoon_sweep.engine import Engine
from platoon_traci.cycle import InputError
from studies import run as study_runs
from studies.cli import build_parser, main
from studies.publish import code_version, publish_report
from studies.specs import (
    OPEN_PARAMETERS,
    SAFETY_SEEDS,
    SCENARIO_STUDIES,
    default_strategies,
    parse_gaps,
    parse_seeds,
    parse_strategies,
)

SHORT = ["--world", "ideal", "--duration", "30", "--quiet"]
STRATEGIES = paper.STRATEGIES

pytestmark = pytest.mark.usefixtures("watchdog")


@pytest.fixture(scope="module")
def compared(tmp_path_factory: pytest.TempPathFactory, dask_scheduler: str) -> Path:
    """`platoon compare` on 30 s of US06, ideal road, on the external cluster."""
    out = tmp_path_factory.mktemp("compare")
    args = ["compare", *SHORT, "--strategies", ",".join(STRATEGIES), "--scheduler", dask_scheduler]
    assert main([*args, "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def swept(tmp_path_factory: pytest.TempPathFactory, dask_scheduler: str) -> Path:
    out = tmp_path_factory.mktemp("sweep")
    args = ["sweep-gap", *SHORT, "--gaps", "3,8", "--scheduler", dask_scheduler]
    assert main([*args, "--out", str(out)]) == 0
    return out


def test_compare_writes_three_runs_report_and_comparison(compared):
    for strategy in STRATEGIES:
        summary = json.loads((compared / strategy / "summary.json").read_text())
        assert summary["config"]["scenario"]["strategy"] == strategy
        assert summary["config"]["world"] == "ideal"
        assert summary["duration_s"] == pytest.approx(30.0)
        assert (compared / strategy / "trajectories.csv").is_file()
    report = (compared / "report.md").read_text()
    assert "## Table III" in report and NOTES_BEGIN in report
    assert "What the paper does not state" in report
    assert "not the paper's 600 s trip" in report  # short runs are not compared in litres
    comparison = json.loads((compared / "comparison.json").read_text())
    totals = {
        row["strategy"]: row["ours_l"]
        for row in comparison["tables"]["fuel_l"]
        if row["truck"] == "total"
    }
    for strategy in STRATEGIES:
        summary = json.loads((compared / strategy / "summary.json").read_text())
        assert totals[strategy] == pytest.approx(summary["fuel_l"]["total"])
    for name in ("fig3_leader", "fig4_followers", "fuel_cumulative"):
        assert (compared / "figures" / f"{name}.png").stat().st_size > 0
    results = pd.read_parquet(compared / RESULTS_PARQUET)  # the engine's table, beside them
    assert list(results["run_dir"]) == list(STRATEGIES) and set(results["status"]) == {"ok"}
    assert results.set_index("strategy")["fuel_total_l"].to_dict() == pytest.approx(totals)


def test_compare_prints_one_line_per_run(tmp_path, capsys, dask_scheduler):
    assert (
        main(
            [
                "compare",
                "--world",
                "ideal",
                "--duration",
                "5",
                "--scheduler",
                dask_scheduler,
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    lines = capsys.readouterr().out.strip().splitlines()
    progress = [line for line in lines if line.startswith("[")]
    defaults = default_strategies("ideal")  # the registered ones that run without SUMO
    assert len(progress) == len(defaults) and set(STRATEGIES) <= set(defaults)
    assert {line.split(":")[0].split()[1] for line in progress} == set(defaults)
    assert lines[-1].startswith("wrote ") and "report.md" in lines[-1]


def test_sweep_writes_one_row_per_gap_and_the_figure(swept):
    frame = pd.read_csv(swept / SWEEP_CSV)
    assert list(frame["desired_gap_m"]) == [3.0, 8.0]
    trucks = [f"fuel_truck{i}_l" for i in range(4)]
    assert list(frame.columns) == ["desired_gap_m", "total_fuel_l", *trucks, "avg_gap_m"]
    assert frame[trucks].sum(axis=1).to_numpy() == pytest.approx(frame["total_fuel_l"])
    for gap in (3, 8):
        summary = json.loads((swept / f"gap_{gap}m" / "summary.json").read_text())
        assert summary["config"]["controllers"]["dmpc"]["desired_gap_m"] == gap
        assert summary["config"]["scenario"]["strategy"] == "eco"
    # The followers start at gap d_s: the first recorded follower gap is d_s.
    first = pd.read_csv(swept / "gap_8m" / "trajectories.csv", nrows=5)
    assert first.loc[first["index"] == 2, "gap_m"].iloc[0] == pytest.approx(8.0)
    assert (swept / "fig2_fuel_vs_gap.png").stat().st_size > 0


def test_report_rebuilds_from_existing_runs_without_simulating(
    compared, swept, tmp_path, monkeypatch, capsys
):
    def no_simulation(*args, **kwargs):
        raise AssertionError("`platoon report` must not simulate")

    monkeypatch.setattr(Engine, "run", no_simulation)
    out = tmp_path / "report"
    # Run folders in any order, recognised by their summaries.
    dirs = [str(compared / s) for s in ("idm", "eco", "dmpc")]
    assert main(["report", *dirs, "--out", str(out), "--sweep", str(swept / SWEEP_CSV)]) == 0
    assert "report.md" in capsys.readouterr().out
    rebuilt = json.loads((out / "comparison.json").read_text())
    original = json.loads((compared / "comparison.json").read_text())
    assert rebuilt["tables"]["fuel_l"] == original["tables"]["fuel_l"]
    assert [r["strategy"] for r in rebuilt["tables"]["avg_gap_m"]] == list(STRATEGIES)
    assert rebuilt["tables"]["fuel_vs_desired_gap"] is not None
    assert (out / "figures" / "fig2_fuel_vs_gap.png").is_file()
    # The folder `platoon compare` wrote stands for its three runs.
    assert main(["report", str(compared), "--out", str(tmp_path / "again")]) == 0
    assert (tmp_path / "again" / "report.md").is_file()


def test_publish_report_links_work_from_the_docs_folder(compared, tmp_path):
    docs = tmp_path / "docs"
    docs.mkdir()
    results = publish_report(compared, docs, "platoon reproduce --out runs/x")
    text = results.read_text()
    assert text.startswith("# ") and "Generated by `platoon reproduce --out runs/x`" in text
    links = [line.split("](")[1].rstrip(")") for line in text.splitlines() if line.startswith("![")]
    assert links and all((docs / link).is_file() for link in links)


def test_sensitivity_moves_one_parameter_and_reuses_the_baseline(tmp_path, dask_scheduler):
    tau = replace(OPEN_PARAMETERS[0], values=(0.3,))
    step = next(p for p in OPEN_PARAMETERS if p.name == "step_length_s")
    with Engine(scheduler=dask_scheduler, quiet=True) as engine:
        table, savings = study_runs.sensitivity(
            {"world": "ideal", "duration": 20.0},
            tmp_path,
            engine,
            echo=None,
            open_parameters=(tau, replace(step, values=(0.2,))),
        )
    # Baseline once (3 runs) + one other value per parameter (3 runs each).
    assert sorted(p.name for p in tmp_path.iterdir() if p.is_dir()) == [
        "baseline",
        "step_length_s=0.2",
        "tau_s=0.3",
    ]
    assert len(table) == 2 * 2 * 3 and set(table["strategy"]) == set(STRATEGIES)
    assert list(pd.read_csv(tmp_path / SENSITIVITY_CSV).columns) == [
        "parameter",
        "value",
        "baseline",
        "strategy",
        "total_fuel_l",
        "avg_gap_m",
    ]
    summary = json.loads((tmp_path / "tau_s=0.3" / "idm" / "summary.json").read_text())
    assert summary["config"]["controllers"]["vehicle"]["tau_s"] == 0.3
    base = table[table["baseline"]]
    assert base.groupby("strategy")["total_fuel_l"].nunique().eq(1).all()  # one baseline run
    row = savings[(savings["parameter"] == "tau_s") & (savings["value"] == 0.3)].iloc[0]
    fuel = table[(table["parameter"] == "tau_s") & (table["value"] == 0.3)].set_index("strategy")[
        "total_fuel_l"
    ]
    assert row["eco_vs_dmpc_pct"] == pytest.approx(
        tables.improvement_pct(fuel["eco"], fuel["dmpc"], fuel["dmpc"])
    )
    assert row["dmpc_vs_idm_pct"] == pytest.approx(
        tables.improvement_pct(fuel["dmpc"], fuel["idm"], fuel["dmpc"])
    )


def test_parse_gaps():
    assert parse_gaps(" 3, 5 ,8.5") == (3.0, 5.0, 8.5)


@pytest.mark.parametrize("text", ["3,x", "-1,5", "", "3,,5", "5,5", "nan", "inf"])
def test_parse_gaps_rejects(text):
    with pytest.raises(InputError):
        parse_gaps(text)


def test_parse_seeds_a_count_from_the_first_seed_or_a_list():
    assert parse_seeds("3") == (42, 43, 44)
    assert parse_seeds(" 2 ", first=7) == (7, 8)
    assert parse_seeds("42,44") == (42, 44)
    assert parse_seeds("42,") == (42,)  # one seed, not 42 of them
    assert parse_seeds("5, 1,") == (5, 1)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("0", "a count of seeds must be at least 1, got 0"),
        ("-2", "a count of seeds must be at least 1, got -2"),
        ("2.5", "must be a count of seeds (e.g. 10) or a comma-separated list"),
        ("", "must be a count of seeds"),
        (",", "must be a count of seeds"),
        ("1,,2", "must be a count of seeds"),
        ("1,x", "not an integer in '1,x'"),
        ("1,1", "a seed is repeated in '1,1'"),
    ],
)
def test_parse_seeds_rejects(text, message):
    with pytest.raises(InputError) as caught:
        parse_seeds(text)
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_the_traffic_studies_run_ten_seeds_by_default_and_hills_one():
    """The defaults the parser gives, read back as ``--seeds`` reads them."""
    parser = build_parser()
    for command, seeds in (
        ("motorway", tuple(range(42, 52))),
        ("safety", tuple(range(42, 52))),
        ("hills", (42,)),  # no traffic on the hilly road: every seed drives the same
    ):
        assert parse_seeds(parser.parse_args([command]).seeds) == seeds
    assert SCENARIO_STUDIES["motorway"].seeds == SAFETY_SEEDS == tuple(range(42, 52))


def _bad_inputs(tmp: Path, make: bool = True) -> dict[str, list[str]]:
    not_a_run, broken = tmp / "empty", tmp / "broken"
    if make:
        not_a_run.mkdir()
        broken.mkdir()
        (broken / "summary.json").write_text("{not json")
        (tmp / "other.csv").write_text("a,b\n1,2\n")
    return {
        "report: unknown run folder": ["report", str(tmp / "nope"), "--out", str(tmp / "out")],
        "report: folder without a run": ["report", str(not_a_run), "--out", str(tmp / "out")],
        "report: broken summary": ["report", str(broken), "--out", str(tmp / "out")],
        "report: missing sweep": [
            "report",
            str(broken),
            "--out",
            str(tmp / "out"),
            "--sweep",
            str(tmp / "nope.csv"),
        ],
        "report: sweep without its columns": [
            "report",
            str(broken),
            "--out",
            str(tmp / "out"),
            "--sweep",
            str(tmp / "other.csv"),
        ],
        "report: sensitivity without its columns": [
            "report",
            str(broken),
            "--out",
            str(tmp / "out"),
            "--sensitivity",
            str(tmp / "other.csv"),
        ],
        "sweep-gap: not a number": [
            "sweep-gap",
            *SHORT,
            "--gaps",
            "3,x",
            "--out",
            str(tmp / "out"),
        ],
        "sweep-gap: negative gap": [
            "sweep-gap",
            *SHORT,
            "--gaps",
            "3,-5",
            "--out",
            str(tmp / "out"),
        ],
        "sweep-gap: empty item": ["sweep-gap", *SHORT, "--gaps", "3,,5", "--out", str(tmp / "out")],
        "compare: zero jobs": ["compare", *SHORT, "--jobs", "0", "--out", str(tmp / "out")],
        "compare: gui": ["compare", *SHORT, "--gui", "--out", str(tmp / "out")],
        "compare: missing cycle": [
            "compare",
            *SHORT,
            "--cycle",
            str(tmp / "nope.csv"),
            "--out",
            str(tmp / "out"),
        ],
        "faults: a bad option the study then varies itself": [
            "faults",
            *SHORT,
            "--v2v-loss",
            "2",
            "--out",
            str(tmp / "out"),
        ],
        "compare: zero gap": ["compare", *SHORT, "--gap", "0", "--out", str(tmp / "out")],
        "compare: a scheduler address without a port": [
            "compare",
            *SHORT,
            "--scheduler",
            "nonsense",
            "--out",
            str(tmp / "out"),
        ],
        "compare: empty out": ["compare", *SHORT, "--out", ""],
        "sensitivity: negative tau": [
            "sensitivity",
            *SHORT,
            "--tau",
            "-1",
            "--out",
            str(tmp / "out"),
        ],
        **{
            f"{command}: {what}": [command, *SHORT, *args, "--out", str(tmp / "out")]
            for command, what, args in STUDY_BAD_INPUTS
        },
    }


STUDY_BAD_INPUTS = (
    ("compare", "unknown strategy", ["--strategies", "eco,warp"]),
    ("compare", "SUMO-driven strategy on the ideal road", ["--strategies", "eco,acc"]),
    ("compare", "repeated strategy", ["--strategies", "eco,eco"]),
    ("reproduce", "empty strategy list", ["--strategies", ""]),
    ("hills", "seeds not integers", ["--seeds", "1,x"]),
    ("hills", "repeated seed", ["--seeds", "1,1"]),
    ("motorway", "a count of no seeds", ["--seeds", "0"]),
    ("hills", "a count that is not an integer", ["--seeds", "2.5"]),
    ("hills", "empty cycle list", ["--cycles", ""]),
    ("hills", "--cycle instead of --cycles", ["--cycle", "hwfet"]),
    ("hills", "its own preview variant switched off", ["--no-grade-preview"]),
    ("motorway", "--seed instead of --seeds", ["--seed", "7"]),
    ("motorway", "missing cycle", ["--cycles", "us06,/nonexistent/cycle.csv"]),
)
"""Bad input of the strategy and scenario-study options: (command, what, arguments)."""


EXPECTED_ERRORS = {
    "report: unknown run folder": "nope is not a run folder: no such directory",
    "report: folder without a run": "empty is not a run folder: no summary.json in it",
    "report: broken summary": "broken/summary.json is not valid JSON",
    "report: missing sweep": "--sweep: no such file",
    "report: sweep without its columns": "lacks column(s) desired_gap_m, total_fuel_l",
    "report: sensitivity without its columns": "lacks column(s) parameter, value, total_fuel_l",
    "sweep-gap: not a number": "--gaps: 'x' is not a number (in '3,x')",
    "sweep-gap: negative gap": "--gaps: every desired gap must be a finite number >= 0 m, got -5",
    "sweep-gap: empty item": "--gaps must be a comma-separated list of gaps in m",
    "compare: zero jobs": "argument --workers/--jobs: must be >= 1, got 0",
    "compare: gui": "--gui is only for `platoon run`",
    "compare: missing cycle": "cycle file not found:",
    "faults: a bad option the study then varies itself": "--v2v-loss: V2VParams.loss must be in",
    "compare: zero gap": "--gap: dmpc.desired_gap_m = 0 m is below",
    "compare: a scheduler address without a port": "expected [tcp://]HOST:PORT, got 'nonsense'",
    "compare: empty out": "argument --out: is empty",
    "sensitivity: negative tau": "--tau: VehicleParams.tau_s must be > 0 s, got -1.0",
    "compare: unknown strategy": "--strategies: unknown strategy 'warp'",
    "compare: SUMO-driven strategy on the ideal road": "'acc' is driven by SUMO",
    "compare: repeated strategy": "--strategies: a strategy is repeated in eco, eco",
    "reproduce: empty strategy list": "--strategies: unknown strategy ''",
    "hills: seeds not integers": "--seeds: not an integer in '1,x'",
    "hills: repeated seed": "--seeds: a seed is repeated in '1,1'",
    "motorway: a count of no seeds": "--seeds: a count of seeds must be at least 1, got 0",
    "hills: a count that is not an integer": "--seeds must be a count of seeds",
    "hills: empty cycle list": "--cycles must be a comma-separated list of cycles; got ''",
    "hills: --cycle instead of --cycles": "`platoon hills` takes --cycles, not --cycle",
    "hills: its own preview variant switched off": "drop --no-grade-preview",
    "motorway: --seed instead of --seeds": "`platoon motorway` takes --seeds, not --seed",
    "motorway: missing cycle": "cycle file not found: /nonexistent/cycle.csv",
}
"""The words each bad input's one line must have: the option or the file, and the value."""


@pytest.mark.parametrize("case", list(_bad_inputs(Path("unused"), make=False)))
def test_bad_input_one_line_nonzero_exit_nothing_run(tmp_path, capsys, case):
    args = _bad_inputs(tmp_path)[case]
    try:
        code = main(args)
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and ": error: " in err[0] and "Traceback" not in err[0], err
    assert EXPECTED_ERRORS[case] in err[0], err
    if "sweep" in case and "report" in case:
        assert "--sweep" in err[0]
    if "sensitivity without" in case:
        assert "--sensitivity" in err[0]
    out = tmp_path / "out"
    assert not out.exists() or not any(out.rglob("summary.json"))
    if case.split(":")[0] in {c for c, _, _ in STUDY_BAD_INPUTS}:
        assert code == 2 and not out.exists()
        assert not (tmp_path / "docs").exists()


def test_parse_strategies_defaults_come_from_the_registries():
    assert parse_strategies(None) == default_strategies()
    assert default_strategies()[:3] == STRATEGIES
    assert {"acc", "cacc"} <= set(default_strategies()) and "sumo" not in default_strategies()
    assert not {"acc", "cacc"} & set(default_strategies("ideal"))
    assert parse_strategies(" idm, cacc ") == ("idm", "cacc")


def test_compare_runs_the_strategies_asked_for(tmp_path, dask_scheduler):
    args = ["compare", "--world", "ideal", "--duration", "5", "--quiet", "--strategies", "idm,eco"]
    assert main([*args, "--scheduler", dask_scheduler, "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir() if p.is_dir()) == ["eco", "figures", "idm"]
    comparison = json.loads((tmp_path / "comparison.json").read_text())
    assert [r["strategy"] for r in comparison["tables"]["avg_gap_m"]] == ["eco", "idm"]
    assert comparison["tables"]["savings_pct"] == [
        r for r in comparison["tables"]["savings_pct"] if r["strategy"] == "eco"
    ]


def _links_resolve(markdown: Path) -> bool:
    links = [
        line.split("](")[1].rstrip(")")
        for line in markdown.read_text().splitlines()
        if line.startswith("![")
    ]
    return bool(links) and all((markdown.parent / link).is_file() for link in links)


def test_hills_study_on_the_ideal_road_grid_report_and_docs(tmp_path, dask_scheduler, capsys):
    """Every cycle x seed x variant into its folder; the report published with its figures."""
    out, docs = tmp_path / "hills", tmp_path / "docs"
    args = [
        "hills",
        "--world",
        "ideal",
        "--duration",
        "8",
        "--quiet",
        "--strategies",
        "eco,dmpc,idm,eco-plus",
        "--cycles",
        "us06,hwfet",
        "--scheduler",
        dask_scheduler,
        "--out",
        str(out),
        "--docs",
        str(docs),
    ]
    assert main(args) == 0
    assert "hills.md" in capsys.readouterr().out
    variants = ["eco", "eco-no-preview", "dmpc", "idm", "eco-plus", "eco-plus-no-preview"]
    table = pd.read_csv(out / STUDY_CSV)
    assert list(table["variant"]) == variants * 2
    assert list(table["cycle"]) == ["us06"] * 6 + ["hwfet"] * 6
    assert set(table["seed"]) == {42}
    for cycle in ("us06", "hwfet"):
        for variant in variants:
            summary = json.loads((out / cycle / "seed42" / variant / "summary.json").read_text())
            assert summary["config"]["scenario"]["name"] == "hilly"
            assert summary["config"]["scenario"]["cycle_path"].endswith(f"{cycle}.csv")
            preview = summary["config"]["controllers"]["eco"]["grade_preview"]
            assert preview is (not variant.endswith("-no-preview"))
    published = docs / "hills.md"
    text = published.read_text()
    assert "Generated by `platoon hills --world ideal" in text and "from git " in text
    assert "## Cycle us06" in text and "## Cycle hwfet" in text and "### Engine power" in text
    assert _links_resolve(published) and (docs / "figures" / "hills" / "route_hwfet.png").is_file()
    assert not (docs / "results.md").exists()
    results = pd.read_parquet(out / RESULTS_PARQUET)  # the engine's table, beside them
    assert len(results) == 12 and set(results["status"]) == {"ok"}
    checks = json.loads((out / STUDY_JSON).read_text())["checks"]
    assert {
        "Eco-DMPC with the grade preview burns less than without it",
        "Eco-DMPC+ with the grade preview burns less than without it",
    } <= {c["check"] for c in checks}
    # `platoon report` rebuilds the study's report from its folder.
    assert main(["report", str(out), "--out", str(tmp_path / "again")]) == 0
    again = (tmp_path / "again" / "report.md").read_text()
    assert again == (out / "report.md").read_text()


@pytest.mark.sumo
def test_motorway_study_with_seeds_in_sumo(tmp_path, dask_scheduler):
    """A grid of seeds on the motorway: the traffic section, the spread over the seeds."""
    with Engine(scheduler=dask_scheduler, quiet=True) as engine:
        report = study_runs.scenario_study(
            {"duration": 25.0},
            SCENARIO_STUDIES["motorway"],
            tmp_path / "mw",
            engine,
            strategies=("eco", "cacc"),
            seeds=(1, 2),
            docs_dir=tmp_path / "docs",
            echo=None,
        )
    assert report == tmp_path / "docs" / "motorway.md"
    table = pd.read_csv(tmp_path / "mw" / STUDY_CSV)
    assert list(zip(table["seed"], table["variant"], strict=True)) == [
        (1, "eco"),
        (1, "cacc"),
        (2, "eco"),
        (2, "cacc"),
    ]
    assert (table["collisions"] == 0).all() and (table["teleports"] == 0).all()
    assert table["sumo_driven"].tolist() == [False, True, False, True]
    for seed in (1, 2):
        summary = json.loads(
            (tmp_path / "mw" / "us06" / f"seed{seed}" / "eco" / "summary.json").read_text()
        )
        assert summary["config"]["scenario"]["seed"] == seed
        assert summary["config"]["scenario"]["name"] == "motorway"
    text = report.read_text()
    assert "### Traffic" in text and "with 2 seeds" in text and _links_resolve(report)
    summary = pd.read_csv(tmp_path / "mw" / STUDY_SUMMARY_CSV).set_index("variant")
    eco = table[table["variant"] == "eco"]["fuel_total_l"]
    assert summary.loc["eco", "fuel_total_l_min"] == pytest.approx(eco.min())
    assert summary.loc["eco", "fuel_total_l_max"] == pytest.approx(eco.max())


@pytest.mark.sumo
def test_hills_study_in_sumo_reads_the_grade_and_flags_sumo_driven_power(tmp_path, dask_scheduler):
    with Engine(scheduler=dask_scheduler, quiet=True) as engine:
        study_runs.scenario_study(
            {"duration": 25.0},
            SCENARIO_STUDIES["hills"],
            tmp_path,
            engine,
            strategies=("eco", "acc"),
            cycles=("us06",),
            echo=None,
        )
    table = pd.read_csv(tmp_path / STUDY_CSV).set_index("variant")
    assert list(table.index) == ["eco", "eco-no-preview", "acc"]
    assert (table["elevation_gain_m"] > 0).all()
    assert (table["power_limit_kw"] == 343.0).all()
    assert table.loc["acc", "sumo_driven"] and not table.loc["eco", "sumo_driven"]
    # The plant holds our trucks at the engine's limit; SUMO's ACC launches beyond it.
    assert table.loc["eco", "power_over_limit_s"] == 0
    assert table.loc["eco", "peak_power_kw"] <= 343.5
    assert table.loc["acc", "power_over_limit_s"] > 0
    data = json.loads((tmp_path / STUDY_JSON).read_text())
    keys = {f["key"] for f in data["findings"]}
    assert keys & {"power.sumo_driven_exceed", "power.sumo_driven_within"}
    assert keys & {"preview.saves", "preview.costs", "preview.no_effect"}


def test_report_rejects_two_runs_of_one_strategy(compared, tmp_path, capsys):
    code = main(["report", str(compared / "eco"), str(compared / "eco"), "--out", str(tmp_path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code != 0 and len(err) == 1 and "two runs of strategy 'eco'" in err[0]


@pytest.mark.sumo
def test_compare_in_sumo_runs_each_strategy_in_a_worker(tmp_path, dask_scheduler):
    """By default every registered strategy: the paper's three, then those beyond it."""
    with Engine(scheduler=dask_scheduler, quiet=True) as engine:
        runs = study_runs.compare({"duration": 20.0}, tmp_path, engine, echo=None)
    assert list(runs) == list(default_strategies())
    assert list(runs)[:3] == list(STRATEGIES) and {"acc", "cacc"} <= set(runs)
    for strategy, folder in runs.items():
        summary = json.loads((folder / "summary.json").read_text())
        assert summary["collisions"] == 0
        assert summary["config"]["world"] == "sumo"
        assert summary["config"]["scenario"]["strategy"] == strategy
        assert (tmp_path / strategy / "trajectories.csv").is_file()


@pytest.mark.sumo
def test_failed_run_reaches_the_user_on_one_line(tmp_path, capsys, dask_scheduler):
    """The broken network is found by SUMO in each case's process; the study says so."""
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='x'")
    code = main(
        [
            "compare",
            "--quiet",
            "--duration",
            "5",
            "--net",
            str(broken),
            "--route-edges",
            "e0",
            "--scheduler",
            dask_scheduler,
            "--out",
            str(tmp_path / "out"),
        ]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(err) == 1 and err[0].startswith("platoon: error:"), err
    n = len(default_strategies())
    assert f"{n} of {n} runs failed" in err[0] and "run.log" in err[0]
    assert not any((tmp_path / "out").rglob("summary.json"))


def test_the_code_version_counts_code_changes_not_the_reports_in_docs(tmp_path):
    def git(*args):
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)

    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "results.md").write_text("old\n")
    (tmp_path / "model.py").write_text("x = 1\n")
    git("init", "-q")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "first")
    head = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=tmp_path, capture_output=True, text=True
    ).stdout.strip()
    (tmp_path / "docs" / "results.md").write_text("new\n")
    assert code_version(tmp_path) == f"git {head}"
    (tmp_path / "model.py").write_text("x = 2\n")
    assert code_version(tmp_path) == f"git {head} + uncommitted changes"
