"""Strategies beyond the paper's three in the reproduction report: rows without paper numbers,
Table IV-style savings against DMPC and IDM, findings as data, the paper's tables unchanged."""

from __future__ import annotations

import json

import pytest

from analysis import findings, paper, strategies, tables
from analysis.report import COMPARISON, beyond_paper_findings, build_report
from analysis.runs import load_runs

EXTRA = {"eco-plus": 0.95, "acc": 1.10}
"""Extra strategies and their fuel as a multiple of Eco-DMPC's (the paper's numbers)."""


@pytest.fixture
def runs_with_extras(tmp_path, paper_runs, fake_run):
    runs = paper_runs()
    for key, scale in EXTRA.items():
        fuel = {t: paper.TABLE_III_FUEL_L["eco"][t] * scale for t in paper.TRUCKS}
        runs[key] = fake_run(
            tmp_path / "runs" / key, key, fuel, 12.0, {"truck1": 3.0, "truck2": 2.0, "truck3": 2.5}
        )
    return runs


def _section(text: str, heading: str) -> str:
    start = text.index(heading)
    end = text.index("\n## ", start + 1)
    return text[start:end]


def test_savings_table_against_dmpc_and_idm_is_closed_form(runs_with_extras):
    frame = tables.savings_table(runs_with_extras)
    assert list(frame.columns) == ["strategy", "truck", "vs_dmpc_pct", "vs_idm_pct"]
    assert list(dict.fromkeys(frame["strategy"])) == ["eco", "eco-plus", "acc"]  # paper's first
    row = frame[(frame["strategy"] == "acc") & (frame["truck"] == "total")].iloc[0]
    acc = paper.TABLE_III_FUEL_L["eco"]["total"] * EXTRA["acc"]
    dmpc, idm = paper.TABLE_III_FUEL_L["dmpc"]["total"], paper.TABLE_III_FUEL_L["idm"]["total"]
    assert row["vs_dmpc_pct"] == pytest.approx((dmpc - acc) / dmpc * 100)
    assert row["vs_idm_pct"] == pytest.approx((idm - acc) / idm * 100)
    # Eco-DMPC's row is Table IV's Eco-DMPC columns, to the printed 0.05 pp.
    eco = frame[(frame["strategy"] == "eco") & (frame["truck"] == "total")].iloc[0]
    assert eco["vs_dmpc_pct"] == pytest.approx(
        paper.TABLE_IV_IMPROVEMENT_PCT["eco_vs_dmpc"]["total"], abs=0.05
    )
    assert eco["vs_idm_pct"] == pytest.approx(
        paper.TABLE_IV_IMPROVEMENT_PCT["eco_vs_idm"]["total"], abs=0.05
    )


def test_savings_table_without_baselines_is_empty(paper_runs):
    assert tables.savings_table(paper_runs(strategies=("eco",))).empty


@pytest.mark.slow  # several seconds
def test_report_shows_every_strategy_beside_the_paper_tables_unchanged(
    tmp_path, runs_with_extras, paper_runs
):
    only_paper = build_report(paper_runs(), tmp_path / "paper").read_text()
    report = build_report(runs_with_extras, tmp_path / "all").read_text()
    for heading in ("## Table IV", "## Table V", "## L-infinity"):
        paper_rows = [line for line in _section(only_paper, heading).splitlines() if "|" in line]
        rows = [line for line in _section(report, heading).splitlines() if "|" in line]
        assert all(line in rows for line in paper_rows)  # the paper's rows stay as they were
    assert _section(report, "## Table IV") == _section(only_paper, "## Table IV")
    assert "| ACC (SUMO) | Total |" in _section(report, "## Table III")
    assert "| Eco-DMPC+ | 12.00 | – | – | – |" in _section(report, "## Table V")
    savings = _section(report, "## Savings of every strategy")
    assert "| Eco-DMPC+ | Total |" in savings and "| DMPC |" not in savings
    assert "## Savings of every strategy" not in only_paper
    assert "## Strategies beyond the paper" in report
    assert "## Strategies beyond the paper" not in only_paper
    data = json.loads((tmp_path / "all" / COMPARISON).read_text())
    assert {r["strategy"] for r in data["tables"]["savings_pct"]} == {"eco", "eco-plus", "acc"}
    assert [r["strategy"] for r in data["tables"]["avg_gap_m"]] == [
        "eco",
        "dmpc",
        "idm",
        "eco-plus",
        "acc",
    ]
    keys = {(f["subject"], f["key"]) for f in data["beyond_paper"]}
    assert ("ACC (SUMO)", "beyond.fuel") in keys and ("Eco-DMPC+", "beyond.fuel") in keys


def test_beyond_paper_findings_are_data(runs_with_extras):
    found = beyond_paper_findings(load_runs(runs_with_extras))
    saving = {f.subject: f.values for f in found if f.key == "beyond.savings"}
    assert saving["Eco-DMPC+"]["vs_eco_pct"] == pytest.approx(5.0)
    assert saving["ACC (SUMO)"]["vs_eco_pct"] == pytest.approx(-10.0)
    dmpc = paper.TABLE_III_FUEL_L["dmpc"]["total"]
    acc = paper.TABLE_III_FUEL_L["eco"]["total"] * EXTRA["acc"]
    assert saving["ACC (SUMO)"]["vs_dmpc_pct"] == pytest.approx((dmpc - acc) / dmpc * 100)
    linf = [f.key for f in found if f.subject == "ACC (SUMO)" and f.key.startswith("beyond.linf")]
    assert linf == ["beyond.linf_not_decreasing"]  # 3.0 / 2.0 / 2.5 m
    # The fake runs record control inputs: not driven by SUMO.
    assert not [f for f in found if f.key == "beyond.sumo_driven"]
    assert "**ACC (SUMO).** `acc` burns" in findings.render(found)
    # ACC burns 10 % more than Eco-DMPC (paper fuel x 1.1): said in words, not only by a sign.
    more = {f.subject: f.values["than"] for f in found if f.key == "beyond.burns_more"}
    assert more == {"ACC (SUMO)": "Eco-DMPC"}
    assert "It burns more than Eco-DMPC." in findings.render(found)


def test_render_groups_findings_by_topic_and_subject():
    found = [
        findings.Finding(
            "preview.no_effect",
            {"cycle": "a", "label": "E", "with_l": 1.0, "without_l": 1.0},
            "preview",
        ),
        findings.Finding(
            "beyond.fuel", {"strategy": "x", "total_l": 2.0, "avg_gap_m": 3.0}, "beyond", "X"
        ),
        findings.Finding(
            "preview.no_effect",
            {"cycle": "b", "label": "E", "with_l": 2.0, "without_l": 2.0},
            "preview",
        ),
    ]
    paragraphs = findings.render(found).strip().split("\n\n")
    assert len(paragraphs) == 2  # topics in the order of TOPICS: beyond before preview
    assert paragraphs[0].startswith("**X.** `x` burns 2.00 L")
    assert paragraphs[1].startswith("**Grade preview.** On a,") and "On b," in paragraphs[1]
    assert findings.render([]) == ""


def test_labels_order_and_colours():
    assert strategies.label("eco") == "Eco-DMPC" and strategies.label("cacc") == "CACC (SUMO)"
    assert strategies.label("new-one") == "new-one"
    assert strategies.ordered(["acc", "idm", "eco"]) == ["eco", "idm", "acc"]
    known = ("eco", "dmpc", "idm", "eco-plus", "acc", "cacc")
    assert len({strategies.color(k) for k in known}) == len(known)
