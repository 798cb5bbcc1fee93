"""Every strategy a run can drive its trucks with, in one registry: who drives them, what the
command line and the documentation say of it, and in which kind of run it works (the one
platoon behind the HDV, a fleet from the user's demand) or why not.

A new strategy is one entry here plus its builder where its driver keeps them: our controllers'
in ``controllers.platoon.STRATEGIES`` (the one platoon) and ``controllers.fleet.FLEET_DESIGNS``
(fleets), SUMO's car-following models in ``platoon_traci.scenario.SUMO_DRIVEN``. The parser's
choices and help, the refusals and docs/inputs.md's matrix read this table; a test checks that
the drivers' tables and this one name the same strategies.
"""

from __future__ import annotations

from dataclasses import dataclass

CONTROLLERS = "controllers"
"""Our controllers drive the trucks (plant, safety layer, V2V)."""
SUMO = "sumo"
"""SUMO's car-following model drives the trucks."""
SIMPLA = "simpla"
"""SUMO's Krauss drives the trucks, SUMO's simpla forms platoons of them."""

ONE_PLATOON = "one platoon"
FLEET = "fleet"
RUN_KINDS = (ONE_PLATOON, FLEET)
"""The kinds of run: the paper's fixed platoon behind the HDV, a fleet from the demand."""


@dataclass(frozen=True)
class Strategy:
    """One strategy of the registry."""

    name: str
    help: str
    """What ``--strategy NAME`` drives the trucks with, for the help and the docs."""
    driver: str
    """``CONTROLLERS``, ``SUMO`` or ``SIMPLA``."""
    platoons: bool
    """In a fleet, its trucks form platoons (our platoon manager, or simpla's)."""
    refused: tuple[tuple[str, str], ...] = ()
    """(kind of run, why) where it does not run; it works in every other kind."""

    def refusal(self, kind: str) -> str:
        """Why it does not run in ``kind`` ("" : it does)."""
        return dict(self.refused).get(kind, "")


REGISTRY: dict[str, Strategy] = {
    s.name: s
    for s in (
        Strategy("eco", "Eco-NMPC leader + DMPC followers", CONTROLLERS, True),
        Strategy(
            "eco-plus",
            "the Eco-NMPC leader with a 30 s preview and its followers' fuel in its cost + DMPC "
            "followers",
            CONTROLLERS,
            True,
        ),
        Strategy(
            "eco-traffic",
            "the Eco-NMPC leader for traffic (a gap band widening with the speed, the gap left "
            "charged) + DMPC followers that ramp their gap at cut-ins",
            CONTROLLERS,
            True,
        ),
        Strategy("dmpc", "DMPC for every truck", CONTROLLERS, True),
        Strategy("idm", "IDM drivers", CONTROLLERS, False),
        Strategy("sumo", "SUMO drives the trucks with its Krauss model", SUMO, False),
        Strategy("acc", "SUMO drives the trucks with its ACC model", SUMO, False),
        Strategy(
            "cacc",
            "SUMO drives the trucks with its CACC model (a fleet's: CACC behind a CACC truck, "
            "its ACC mode behind traffic)",
            SUMO,
            False,
        ),
        Strategy(
            "simpla",
            "SUMO's Krauss with SUMO's simpla forming platoons",
            SIMPLA,
            True,
            ((ONE_PLATOON, "simpla forms platoons of a fleet's trucks; the one platoon is one"),),
        ),
    )
}
"""Every strategy, in the order the help and the docs list them."""


def strategies_in(kind: str) -> tuple[str, ...]:
    """The strategies that run in ``kind``."""
    return tuple(name for name, s in REGISTRY.items() if not s.refusal(kind))


def driven_by(driver: str) -> tuple[str, ...]:
    """The strategies ``driver`` drives."""
    return tuple(name for name, s in REGISTRY.items() if s.driver == driver)


def strategy_help() -> str:
    """The ``--strategy`` help: every strategy and what drives it, and where it does not run."""
    parts = []
    for name, s in REGISTRY.items():
        only = [kind for kind in RUN_KINDS if not s.refusal(kind)]
        where = f" ({only[0]} only)" if len(only) == 1 else ""
        parts.append(f"{name}: {s.help}{where}")
    return "; ".join(parts)
