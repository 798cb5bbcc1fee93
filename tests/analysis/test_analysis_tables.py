"""Table arithmetic: closed-form checks on the paper's own numbers and on tiny fake runs."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis import paper, tables


def test_table_iii_totals_are_the_sums_of_the_trucks():
    for strategy, fuel in paper.TABLE_III_FUEL_L.items():
        assert sum(fuel[t] for t in paper.TRUCKS) == pytest.approx(fuel["total"], abs=0.005), (
            strategy
        )


def test_improvement_formula_reproduces_table_iv_from_table_iii():
    ours = tables.improvement_from_fuel(paper.TABLE_III_FUEL_L)
    assert len(ours) == 3 * 5
    for row in ours.itertuples():
        printed = paper.TABLE_IV_IMPROVEMENT_PCT[row.comparison][row.truck]
        # Table III is printed to 0.01 L, so its quotients carry up to ~0.09 pp of rounding.
        assert row.improvement_pct == pytest.approx(printed, abs=0.05), (row.comparison, row.truck)


def test_relative_to_b_everywhere_would_not_reproduce_the_dmpc_vs_idm_column():
    consistent = [
        paper.Comparison(c.key, c.a, c.b, relative_to=c.b) for c in paper.TABLE_IV_COMPARISONS
    ]
    ours = tables.improvement_from_fuel(paper.TABLE_III_FUEL_L, consistent)
    leader = ours[(ours["comparison"] == "dmpc_vs_idm") & (ours["truck"] == "truck0")]
    assert leader["improvement_pct"].item() == pytest.approx((11.51 - 12.76) / 11.51 * 100)
    assert abs(leader["improvement_pct"].item() - (-9.79)) > 1.0


def test_improvement_pct_is_positive_when_a_burns_less():
    assert tables.improvement_pct(9.0, 10.0, 10.0) == pytest.approx(10.0)
    assert tables.improvement_pct(11.0, 10.0, 11.0) == pytest.approx(-100 / 11)
    assert math.isnan(tables.improvement_pct(1.0, 1.0, 0.0))


def test_fuel_table_matches_the_paper_when_the_runs_do(paper_runs):
    table = tables.fuel_table(paper_runs())
    assert list(table.columns) == [
        "strategy",
        "truck",
        "ours_l",
        "paper_l",
        "diff_l",
        "rel_diff_pct",
    ]
    assert list(table["strategy"].unique()) == ["eco", "dmpc", "idm"]
    assert list(table["truck"][:5]) == ["truck0", "truck1", "truck2", "truck3", "total"]
    assert table["diff_l"].abs().max() < 1e-9
    assert table["rel_diff_pct"].abs().max() < 1e-9


def test_fuel_table_differences(paper_runs):
    table = tables.fuel_table(paper_runs(scale={"dmpc": 1.1}))
    dmpc = table[table["strategy"] == "dmpc"].set_index("truck")
    assert dmpc.loc["truck0", "diff_l"] == pytest.approx(1.276)
    assert dmpc.loc["total", "diff_l"] == pytest.approx(4.88)
    assert dmpc["rel_diff_pct"].to_numpy() == pytest.approx([10.0] * 5)


def test_improvement_table_against_the_paper(paper_runs):
    table = tables.improvement_table(paper_runs())
    assert list(table.columns) == ["comparison", "truck", "ours_pct", "paper_pct", "diff_pp"]
    assert list(table["comparison"].unique()) == ["eco_vs_dmpc", "eco_vs_idm", "dmpc_vs_idm"]
    assert table["diff_pp"].abs().max() < 0.05


def test_improvement_table_leaves_out_pairs_without_runs(paper_runs):
    table = tables.improvement_table(paper_runs(strategies=("eco", "dmpc")))
    assert set(table["comparison"]) == {"eco_vs_dmpc"}


def test_gap_and_linf_tables(paper_runs):
    gap = tables.gap_table(paper_runs())
    assert list(gap["strategy"]) == ["eco", "dmpc", "idm"]
    assert gap["ours_m"].to_numpy() == pytest.approx([10.56, 5.00, 77.71])
    assert gap["diff_m"].abs().max() < 1e-9

    linf = tables.linf_table(paper_runs())
    eco = linf[linf["strategy"] == "eco"]
    assert list(eco["truck"]) == ["truck1", "truck2", "truck3"]
    assert eco["paper_m"].to_numpy() == pytest.approx([2.29, 0.75, 0.56])
    assert linf[linf["strategy"] != "eco"]["paper_m"].isna().all()  # the paper gives eco's only


def test_a_platoon_of_another_size_is_not_compared_on_aggregates(tmp_path, fake_run):
    run = fake_run(tmp_path / "two", "eco", {"truck0": 3.0, "truck1": 2.0}, 8.0, {"truck1": 0.5})
    fuel = tables.fuel_table({"eco": run}).set_index("truck")
    assert fuel.loc["truck0", "paper_l"] == 10.47
    assert math.isnan(fuel.loc["total", "paper_l"])
    assert math.isnan(tables.gap_table({"eco": run})["paper_m"].item())


def test_unknown_strategies_have_no_paper_numbers(tmp_path, fake_run):
    run = fake_run(
        tmp_path / "x",
        "eco",
        {f"truck{i}": 1.0 for i in range(4)},
        6.0,
        {"truck1": 0.1, "truck2": 0.1, "truck3": 0.1},
    )
    table = tables.fuel_table({"eco_tau_0.3": run})
    assert table["paper_l"].isna().all()


def test_run_table_reports_health(paper_runs):
    health = tables.run_table(paper_runs())
    assert list(health["strategy"]) == ["eco", "dmpc", "idm"]
    assert (health["duration_s"] == 600.0).all()
    assert (health["truncated"] == False).all()  # noqa: E712 (object column of bools)


def test_markdown_table_renders_header_alignment_and_missing_values():
    frame = pd.DataFrame({"name": ["a|b", "c"], "x": [1.234, math.nan], "n": [1, 2]})
    text = tables.markdown_table(frame, formats={"n": "{:d}"}, headers={"x": "X [m]"})
    lines = text.splitlines()
    assert lines[0] == "| name | X [m] | n |"
    assert lines[1] == "|---|---:|---:|"
    assert lines[2] == "| a\\|b | 1.23 | 1 |"
    assert lines[3] == "| c | – | 2 |"
    assert text.endswith("\n")
