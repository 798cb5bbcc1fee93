"""How the reports name, order and colour the strategies: the paper's three and those beyond it.

Keys are the ``--strategy`` names runs record in ``summary.json`` (``config.scenario.strategy``).
A strategy the tables here do not know keeps its key as its name and gets a colour of its own.
"""

from __future__ import annotations

from collections.abc import Iterable

from analysis import paper

LABELS_BEYOND_PAPER = {
    "eco-plus": "Eco-DMPC+",
    "eco-traffic": "Eco-traffic",
    "eco-traffic-narrow": "Eco-traffic, eq. 14's band",
    "eco-traffic-no-gap-charge": "Eco-traffic, no gap charge",
    "eco-traffic-no-ramp": "Eco-traffic, no cut-in ramp",
    "acc": "ACC (SUMO)",
    "cacc": "CACC (SUMO)",
    "sumo": "Krauss (SUMO)",
    "eco-no-preview": "Eco-DMPC, no grade preview",
    "eco-plus-no-preview": "Eco-DMPC+, no grade preview",
}
"""Display names of the strategies the paper does not have, and of the study variants (a
strategy with other options: ``eco-no-preview`` is eco with ``--no-grade-preview``, and
``eco-plus-no-preview`` eco-plus)."""

COLORS = {
    "eco": "tab:green",
    "dmpc": "tab:blue",
    "idm": "tab:red",
    "eco-plus": "tab:olive",
    "eco-traffic": "darkgreen",
    "eco-traffic-narrow": "mediumseagreen",
    "eco-traffic-no-gap-charge": "yellowgreen",
    "eco-traffic-no-ramp": "olivedrab",
    "acc": "tab:purple",
    "cacc": "tab:orange",
    "sumo": "tab:gray",
    "eco-no-preview": "tab:cyan",
    "eco-plus-no-preview": "goldenrod",
}
"""Line colour of each strategy in every figure."""
LINESTYLES = {"eco-no-preview": "--", "eco-plus-no-preview": "--"}
"""Line style of a variant drawn over its strategy's line (solid otherwise)."""
SPARE_COLORS = ("tab:brown", "tab:pink", "tab:cyan", "black")
"""Colours of strategies without an entry in ``COLORS``, in order of appearance."""


def label(key: str) -> str:
    """Display name of a strategy: the paper's (``eco`` -> ``Eco-DMPC``), ours beyond it
    (``acc`` -> ``ACC (SUMO)``), else the key itself."""
    return paper.STRATEGY_LABELS.get(key) or LABELS_BEYOND_PAPER.get(key, key)


def color(key: str, i: int = 0) -> str:
    """Line colour of a strategy; ``i`` picks a spare colour for a strategy without one."""
    return COLORS.get(key, SPARE_COLORS[i % len(SPARE_COLORS)])


def linestyle(key: str) -> str:
    """Line style of a strategy or variant: solid unless ``LINESTYLES`` says otherwise."""
    return LINESTYLES.get(key, "-")


def ordered(keys: Iterable[str]) -> list[str]:
    """Strategy keys, the paper's three first in its order, then the others as given."""
    keys = list(dict.fromkeys(keys))
    known = [s for s in paper.STRATEGIES if s in keys]
    return known + [k for k in keys if k not in known]


def beyond_paper(keys: Iterable[str]) -> list[str]:
    """The keys that are not one of the paper's strategies, in order."""
    return [k for k in ordered(keys) if k not in paper.STRATEGIES]
