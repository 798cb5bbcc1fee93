"""Findings as data, rendered to text in one place.

A study's analysis returns ``Finding`` objects: which statement (``key``) and the numbers and
names it states (``values``), chosen by the numbers (a sign, an ordering picks the key). The
sentences live in ``TEMPLATES`` only, so the wording can change without touching the analysis,
tests check the data instead of sentences, and reports store the findings machine-readable
beside the text.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Finding:
    """One statement about a study's numbers."""

    key: str
    """Which statement: a key of ``TEMPLATES``."""
    values: Mapping[str, Any] = field(default_factory=dict)
    """What it states: the fields its template names (numbers in their units, labels)."""
    topic: str = ""
    """Paragraph it belongs to (a key of ``TOPICS``); findings of a topic render together."""
    subject: str = ""
    """What the paragraph is about when a topic has several (a strategy's name): findings of
    one topic and subject render together, headed by the subject."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "key": self.key,
            "topic": self.topic,
            "subject": self.subject,
            "values": dict(self.values),
        }


TOPICS = {
    "beyond": "Strategies beyond the paper",
    "traffic": "Traffic",
    "seeds": "Seeds",
    "runaway": "The HDV and the trucks",
    "fuel": "Fuel",
    "energy": "Where the fuel goes",
    "gaps": "String stability",
    "preview": "Grade preview",
    "power": "Engine power",
}
"""Paragraph headings by topic, in the order the paragraphs are rendered."""

TEMPLATES = {
    # Strategies beyond the paper (docs/results.md).
    "beyond.fuel": "`{strategy}` burns {total_l:.2f} L in total, average gap {avg_gap_m:.2f} m.",
    "beyond.savings": "Its savings (positive: less fuel): {vs_dmpc_pct:+.2f} % against DMPC, "
    "{vs_idm_pct:+.2f} % against IDM, {vs_eco_pct:+.2f} % against Eco-DMPC.",
    "beyond.burns_more": "It burns more than {than}.",
    "beyond.sumo_driven": "SUMO's car-following model drives its trucks (`u_mps2` is empty): "
    "their fuel is the paper's eq. 10-11 at the speeds SUMO gave them.",
    "beyond.linf_decreasing": "Its followers' L-inf spacing errors ({linf}) decrease along the "
    "platoon.",
    "beyond.linf_not_decreasing": "Its followers' L-inf spacing errors ({linf}) do not decrease "
    "along the platoon.",
    # Scenario studies (docs/motorway.md, docs/hills.md).
    "fuel.ranking": "On {cycle}, the trucks' mean fuel per 100 km, from the least: {ranking} "
    "L/100 km.",
    "fuel.beyond_eco": "On {cycle}, the saving of {label} against Eco-DMPC: "
    "{saving_l_pct:+.2f} % in litres, {saving_per_100km_pct:+.2f} % per 100 km.",
    "fuel.beyond_eco_loses": "On {cycle}, {label} burns more per 100 km than Eco-DMPC in "
    "{lost} of {seeds} seeds (seeds {seed_list}), by {excess_min_pct:.2f} % to "
    "{excess_max_pct:.2f} %: there it misses its goal of never burning more than Eco-DMPC.",
    "fuel.beyond_eco_loses_seed": "On {cycle}, {label} burns more per 100 km than Eco-DMPC in "
    "seed {seed_list} ({lost} of {seeds} seeds), by {excess_max_pct:.2f} %: there it misses its "
    "goal of never burning more than Eco-DMPC.",
    "fuel.beyond_eco_loses_cut_ins": "There its leader rides closer to the vehicle ahead "
    "(median gap {gap_median_m:.1f} m against Eco-DMPC's {eco_gap_median_m:.1f} m), vehicles "
    "cut into the platoon more often ({cut_ins:.0f} cut-ins against {eco_cut_ins:.0f}), its "
    "trucks spend {behind_s:.0f} truck-seconds behind foreign vehicles (Eco-DMPC "
    "{eco_behind_s:.0f}) and the safety layer overrides them {overrides:.0f} times (Eco-DMPC "
    "{eco_overrides:.0f}). Hypothesis, not tested here: behind a foreign vehicle a truck has "
    "no plan of its predecessor and brakes where a DMPC with the plan would coast; "
    "docs/choices.md (Eco-plus) traced the same pattern to the leader's lane changes before "
    "they trusted the HDV's V2V.",
    "fuel.saving": "On {cycle}, the saving of {label} against {baseline}: {saving_l_pct:+.2f} % "
    "in litres, {saving_per_100km_pct:+.2f} % per 100 km (positive: less fuel).",
    "fuel.saving_over_seeds": "On {cycle}, the saving of {label} against {baseline}: "
    "{saving_l_pct:+.2f} % in litres, {saving_per_100km_pct:+.2f} % per 100 km "
    "[{confidence_pct:.0f} % CI {per_100km_low_pct:+.2f}, {per_100km_high_pct:+.2f}], "
    "{diff_l_per_100km:+.2f} L/100 km [{diff_low_l_per_100km:+.2f}, "
    "{diff_high_l_per_100km:+.2f}] (positive saving, negative difference: less fuel; means over "
    "{seeds} seeds paired with the baseline's, intervals by Student's t over them).",
    "fuel.litres_and_distance_disagree": "On {cycle}, {label} burns {fewer} litres than "
    "{baseline} ({saving_l_pct:+.2f} %) but {more_per_km} fuel per 100 km "
    "({saving_per_100km_pct:+.2f} %): its trucks drove {distance_km:.2f} km against "
    "{baseline_distance_km:.2f} km in the same time, so the litres alone mislead.",
    "seeds.ordering": "On {cycle}, {label} burns less than {baseline} per 100 km in {wins} of "
    "{seeds} seeds (in litres: {wins_l} of {seeds}).",
    "seeds.saving_significant": "The {confidence_pct:.0f} % confidence interval of {label}'s "
    "saving against {baseline} per 100 km, {per_100km_low_pct:+.2f} to {per_100km_high_pct:+.2f} "
    "% (Student's t over {seeds} paired seeds), excludes zero: it burns less at "
    "{confidence_pct:.0f} % confidence.",
    "seeds.excess_significant": "The {confidence_pct:.0f} % confidence interval of {label}'s "
    "saving against {baseline} per 100 km, {per_100km_low_pct:+.2f} to {per_100km_high_pct:+.2f} "
    "% (Student's t over {seeds} paired seeds), excludes zero: it burns more at "
    "{confidence_pct:.0f} % confidence.",
    "seeds.difference_not_significant": "The {confidence_pct:.0f} % confidence interval of "
    "{label}'s saving against {baseline} per 100 km, {per_100km_low_pct:+.2f} to "
    "{per_100km_high_pct:+.2f} % (Student's t over {seeds} paired seeds), includes zero: these "
    "seeds do not show which of the two burns less.",
    "seeds.distance_spread": "On {cycle}, traffic holds the HDV back differently in each run: "
    "the trucks' distance ranges from {min_km:.2f} to {max_km:.2f} km over the runs and the HDV "
    "fell up to {behind_max_m:.0f} m behind its cycle, so fuel per 100 km is the fairer "
    "comparison.",
    "traffic.events": "On {cycle}, over {runs} runs: {lane_changes_min:.0f}-"
    "{lane_changes_max:.0f} lane changes, {cut_ins_min:.0f}-{cut_ins_max:.0f} cut-ins, "
    "{safety_min:.0f}-{safety_max:.0f} safety overrides per run, {collisions:.0f} collisions "
    "and {teleports:.0f} teleports in all.",
    "traffic.leader_passed_hdv": "On {cycle}, the leader truck of {labels} passed the HDV in "
    "{runs} run(s), up to {ahead_m:.0f} m ahead of it: those platoons did not stay behind the "
    "HDV, so their fuel is not that of the HDV's cycle.",
    "gaps.linf_non_increasing": "On {cycle}, {label}'s followers' L-inf spacing errors "
    "({linf}) do not grow along the platoon.",
    "gaps.linf_grows": "On {cycle}, {label}'s followers' L-inf spacing errors ({linf}) grow "
    "somewhere along the platoon (a follower's exceeds its predecessor's): its platoon is not "
    "string stable there in the L-inf sense.",
    "gaps.linf_with_cut_ins": "On {cycle}, vehicles cut in ({cut_ins_min:.0f}-"
    "{cut_ins_max:.0f} per run): a follower's L-inf spacing error then includes the gap it "
    "closes after the vehicle leaves, so there the norms measure the traffic more than the "
    "control.",
    "preview.saves": "On {cycle}, the grade preview saves {saving_l_pct:.2f} % of {label}'s "
    "fuel ({without_l:.2f} L without, {with_l:.2f} L with; per 100 km "
    "{saving_per_100km_pct:+.2f} %).",
    "preview.masked_by_runaway": "Hypothesis, not tested here: on {cycle} {label}'s leader is "
    "beyond its {band_max_m:.0f} m gap band for {share_pct:.0f} % of the trip, where the "
    "penalty of the softened gap bound, not the fuel, shapes its plan, so the grade ahead has "
    "little left to change.",
    "fuel.energy": "On {cycle}, the trucks' traction energy and what they brake away: "
    "{energies} kWh.",
    "fuel.beats_eco": "{other} burns less per 100 km than Eco-DMPC on {cycle} "
    "({per_100km:.1f} against {eco_per_100km:.1f} L/100 km), its trucks keeping "
    "{avg_gap_m:.0f} m on average (its leader up to {gap_max_m:.0f} m from the vehicle ahead; "
    "Eco-DMPC {eco_avg_gap_m:.0f} m).",
    "fuel.beats_eco_passed_hdv": "Its leader passed the HDV in {passed} of {runs} run(s), up "
    "to {ahead_m:.0f} m ahead of it, and its trucks drove {distance_km:.2f} km against "
    "Eco-DMPC's {eco_distance_km:.2f} km: it did not drive the HDV's cycle, so this is no "
    "like-for-like win.",
    "fuel.beats_eco_beyond_power": "Its trucks ask for more than the engine's power limit "
    "for up to {over_s:.0f} truck-seconds of a run (SUMO drives them and knows no limit): the "
    "win is not one of the same trucks.",
    "fuel.beats_eco_braking_less": "Its trucks brake away less ({other_braking_kwh:.1f} "
    "against {braking_kwh:.1f} kWh). Hypothesis, not tested here: a gap free to grow and "
    "shrink absorbs the speed changes ahead, which Eco-DMPC's leader, held in its gap band, "
    "follows more closely: less braking, so less traction to win the speed back.",
    "preview.no_effect": "On {cycle}, the grade preview does not change {label}'s fuel "
    "({with_l:.2f} L with it, {without_l:.2f} L without).",
    "preview.costs": "On {cycle}, {label} with the grade preview burns "
    "{increase_l_pct:.2f} % more than without it ({with_l:.2f} L against {without_l:.2f} L; "
    "per 100 km {saving_per_100km_pct:+.2f} %).",
    "runaway.hdv_pulls_away": "On {cycle}, the power-limited trucks cannot follow the HDV's "
    "accelerations: under {label} the leader's gap to it is beyond the Eco-NMPC's "
    "{band_max_m:.0f} m gap band for {share_pct:.0f} % of the trip, up to {gap_max_m:.0f} m "
    "(largest softened-constraint violation {violation_m:.0f} m). The HDV's cycle then stops "
    "being what the trucks follow: each strategy drives the speed profile its power allows, and "
    "the savings compare those profiles.",
    "runaway.hdv_ahead_at_times": "On {cycle}, the trucks nearly follow the HDV: under {label} "
    "the leader's gap to it is beyond the Eco-NMPC's {band_max_m:.0f} m gap band for "
    "{share_pct:.0f} % of the trip, up to {gap_max_m:.0f} m.",
    "runaway.hdv_followed": "On {cycle}, the trucks follow the HDV: under {label} the leader's "
    "gap to it never leaves the Eco-NMPC's {band_max_m:.0f} m gap band (largest "
    "{gap_max_m:.0f} m).",
    "power.sumo_driven_exceed": "On {cycle}, SUMO drives the trucks of {labels}: its models know "
    "neither the grade nor the {limit_kw:.0f} kW engine limit, and by eq. 11 their trucks ask "
    "for up to {peak_kw:.0f} kW, beyond the limit for up to {over_s:.0f} truck-seconds of a "
    "run: their fuel is not comparable with that of the power-limited strategies.",
    "power.sumo_driven_within": "On {cycle}, SUMO drives the trucks of {labels}: its models know "
    "neither the grade nor the engine limit, yet their trucks stay within {limit_kw:.0f} kW by "
    "eq. 11 (largest {peak_kw:.0f} kW).",
}
"""The sentence of each finding, a ``str.format`` pattern over its values."""


FIELD_FORMATS: dict[str, Callable[[Any], str]] = {
    "ranking": lambda pairs: ", ".join(f"{name} {value:.1f}" for name, value in pairs),
    "energies": lambda rows: ", ".join(
        f"{name} {traction:.1f} and {braking:.1f}" for name, traction, braking in rows
    ),
}
"""How a value that is not a plain number or name becomes text, by field name: ``ranking`` is
a sequence of (label, L/100 km) pairs, ``energies`` of (label, traction kWh, braking kWh)."""


def sentence(finding: Finding) -> str:
    """The finding's sentence: its template over its values (``FIELD_FORMATS`` applied; a
    ``None``, a NaN read back from JSON, shows as ``nan``)."""
    values = {
        k: FIELD_FORMATS[k](v) if k in FIELD_FORMATS else (math.nan if v is None else v)
        for k, v in finding.values.items()
    }
    return TEMPLATES[finding.key].format(**values)


def render(findings: Iterable[Finding]) -> str:
    """Markdown: one paragraph per topic and subject, topics in the order of ``TOPICS``
    (subjects of a topic, and unknown topics last, in order of first appearance), headed by the
    subject or else the topic, its findings' sentences in order; empty for no findings."""
    by_paragraph: dict[tuple[str, str], list[str]] = {}
    for finding in findings:
        by_paragraph.setdefault((finding.topic, finding.subject), []).append(sentence(finding))
    order = list(TOPICS)
    paragraphs = []
    ranked = sorted(
        by_paragraph.items(),
        key=lambda item: order.index(item[0][0]) if item[0][0] in order else len(order),
    )
    for (topic, subject), sentences in ranked:
        title = subject or TOPICS.get(topic, "")
        heading = f"**{title}.** " if title else ""
        paragraphs.append(heading + " ".join(sentences))
    return "\n\n".join(paragraphs) + ("\n" if paragraphs else "")


def as_records(findings: Iterable[Finding]) -> list[dict[str, Any]]:
    """The findings as JSON-ready dicts (``key``, ``topic``, ``values``)."""
    return [f.as_dict() for f in findings]


def values_of(findings: Iterable[Finding], key: str) -> list[Mapping[str, Any]]:
    """The values of every finding with ``key`` (for tests and callers that look one up)."""
    return [f.values for f in findings if f.key == key]
