"""Every column and event kind a fleet run writes is in docs/outputs.md."""

from __future__ import annotations

from pathlib import Path

from controllers.formation import FORMATION_EVENTS
from platoon_traci.fleet_loop import FLEET_COLUMNS, TRUCK_COLUMNS
from platoon_traci.records import EVENT_KINDS

DOCS = Path(__file__).resolve().parents[2] / "docs" / "outputs.md"


def test_every_fleet_column_is_documented():
    text = DOCS.read_text()
    fleet = text[text.index("## Fleet runs") : text.index("## Sweeps")]
    missing = [c for c in (*FLEET_COLUMNS, *TRUCK_COLUMNS) if f"| `{c}` |" not in fleet]
    assert missing == []


def test_every_formation_event_is_a_documented_event_kind():
    text = DOCS.read_text()
    assert set(FORMATION_EVENTS) <= set(EVENT_KINDS)
    assert [k for k in FORMATION_EVENTS if f"| `{k}` |" not in text] == []
