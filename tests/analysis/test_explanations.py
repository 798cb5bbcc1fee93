"""The generated notes: sentences chosen by the numbers, numbers read from the runs."""

from __future__ import annotations

import pandas as pd
import pytest

from analysis import explanations


def test_notes_on_the_papers_own_numbers_keep_the_papers_ordering(paper_runs):
    notes = explanations.differences_notes(paper_runs())
    assert "the same ordering as the paper's" in notes
    assert "Eco-DMPC +0.0 %, DMPC +0.0 %, IDM +0.0 %" in notes
    assert "tau = not recorded s" in notes  # the fake runs carry no configuration
    assert "decrease along the platoon, as lemma 3 requires" in notes


def test_notes_say_when_dmpc_beats_idm(paper_runs):
    notes = explanations.differences_notes(paper_runs(scale={"dmpc": 0.9}))
    assert "our DMPC platoon is the cheaper of the two baselines" in notes
    assert "Hypothesis" in notes


def test_sensitivity_savings_follow_table_iv():
    long = pd.DataFrame(
        {
            "parameter": ["tau_s"] * 3,
            "value": [0.5] * 3,
            "strategy": ["eco", "dmpc", "idm"],
            "total_fuel_l": [40.28, 48.80, 45.88],
        }
    )
    row = explanations.sensitivity_savings(long).iloc[0]
    assert row["eco_vs_dmpc_pct"] == pytest.approx(17.46, abs=0.01)
    assert row["eco_vs_idm_pct"] == pytest.approx(12.21, abs=0.01)
    # DMPC burns more than IDM: (45.88 - 48.80) / 48.80 x 100 = -5.98 %.
    assert row["dmpc_vs_idm_pct"] == pytest.approx(-5.98, abs=0.01)
