"""Leader states on which a solver once failed (tests/controllers/data/leader_state_*.json, each
with where it came from): the default solver, and sqpmethod, solve every one with the status the
controller gives a solution (ok or softened) and agree with IPOPT's first input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from controllers.eco_nmpc import EcoNmpcLeader, leader_nlp
from controllers.interface import (
    SOFT_VIOLATION_TOL_M,
    SOLVED_BY_IPOPT,
    SOLVED_BY_PRIMARY,
    STATUS_OK,
    STATUS_SOFTENED,
)
from controllers.leader_solvers import (
    ABORTED,
    SQP_OPTIONS,
    CasadiLeaderSolver,
    DaqpLeaderSolver,
    LeaderProblem,
    build_leader_solver,
)
from controllers.leader_sqp import SqpSettings
from controllers.params import EcoNmpcParams

STATES = sorted(Path(__file__).with_name("data").glob("leader_state_*.json"))
N = EcoNmpcParams().horizon_steps
U0_ATOL = 1e-4
"""First input against IPOPT's [m/s^2] (both converge to 1e-4 in the problem's units)."""


def load_state(path: Path) -> dict:
    """The NLP inputs of a stored state, as arrays (infinite bounds are stored as strings)."""
    problem = json.loads(path.read_text())["problem"]
    return {key: np.array([float(v) for v in values]) for key, values in problem.items()}


@pytest.fixture(scope="module")
def leader() -> EcoNmpcLeader:
    return EcoNmpcLeader(solver="ipopt")


@pytest.fixture(scope="module")
def problem(leader) -> LeaderProblem:
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    return LeaderProblem(nlp, leader.params, leader.fuel, leader.model, leader.prediction)


@pytest.fixture(scope="module")
def solvers(problem) -> dict:
    names = {EcoNmpcParams().solver, "sqpmethod", "ipopt"}
    return {name: build_leader_solver(name, problem) for name in names}


def solve(solver, state: dict) -> tuple[dict, dict]:
    solver.reset()
    result = solver(
        **solver.bounds(state["lbx"], state["ubx"], state["lbg"], state["ubg"]),
        p=state["p"],
        x0=state["x0"],
    )
    return result, solver.stats()


def status(leader: EcoNmpcLeader, stats: dict, result: dict) -> str:
    """The status EcoNmpcLeader.step gives this solution (fallback when it rejects it)."""
    x = np.asarray(result["x"]).ravel()
    if reason := leader._failure(stats, result, x):
        return f"fallback ({reason})"
    return STATUS_SOFTENED if x[2 * N :].max() > SOFT_VIOLATION_TOL_M else STATUS_OK


def test_the_stored_states_are_there():
    assert len(STATES) >= 6
    for path in STATES:
        state = load_state(path)
        assert state["x0"].size == 4 * N and state["p"].size == 2 * N + 4, path.name


@pytest.mark.parametrize("path", STATES, ids=lambda p: p.stem.removeprefix("leader_state_"))
@pytest.mark.parametrize("solver", sorted({EcoNmpcParams().solver, "sqpmethod"}))
def test_solver_solves_the_state_as_ipopt(path, solver, solvers, leader):
    state = load_state(path)
    # The controller's bounds for this state: the check of a solution reads them.
    leader._lbx[:], leader._ubx[:] = state["lbx"], state["ubx"]
    leader._lbg[:], leader._ubg[:] = state["lbg"], state["ubg"]
    reference, reference_stats = solve(solvers["ipopt"], state)
    result, stats = solve(solvers[solver], state)
    assert status(leader, reference_stats, reference) in (STATUS_OK, STATUS_SOFTENED)
    assert status(leader, stats, result) in (STATUS_OK, STATUS_SOFTENED)
    u0 = float(np.asarray(result["x"]).ravel()[0])
    assert u0 == pytest.approx(float(np.asarray(reference["x"]).ravel()[0]), abs=U0_ATOL)


def test_sqp_hands_over_to_its_backup_and_says_so(problem, solvers):
    # One iteration never converges (the convergence test comes before the second QP): the
    # SQP fails, fails again from a cold start, and IPOPT solves the state.
    state = load_state(STATES[0])
    built = []

    def build_backup():
        built.append(build_leader_solver("ipopt", problem))
        return built[-1]

    capped = DaqpLeaderSolver(problem.nlp, SqpSettings(max_iterations=1), build_backup)
    assert not built  # IPOPT is built when it is first needed, once
    result, stats = solve(capped, state)
    assert stats["solved_by"] == SOLVED_BY_IPOPT and stats["success"]
    solve(capped, state)
    assert len(built) == 1
    assert stats["iter_count"] > 2  # two SQP iterations, then IPOPT's
    reference, _ = solve(solvers["ipopt"], state)
    np.testing.assert_allclose(result["x"], np.asarray(reference["x"]).ravel(), atol=1e-9)
    result, stats = solve(DaqpLeaderSolver(problem.nlp, SqpSettings()), state)
    assert stats["solved_by"] == SOLVED_BY_PRIMARY and stats["success"]


def test_sqpmethod_without_enough_eigen_sweeps_reports_no_stale_status(problem, solvers):
    # CasADi's default 50 QR sweeps of eigen-clip run out on this state and sqpmethod stops
    # without a status; its stats would show the previous call's Solve_Succeeded.
    state = load_state(next(p for p in STATES if "motorway_hwfet_catching_up" in p.name))
    options = {**SQP_OPTIONS, "max_iter": 50, "max_iter_eig": 50}
    few_sweeps = CasadiLeaderSolver("sqpmethod", problem.nlp, options)
    solve(few_sweeps, load_state(STATES[0]))  # a call that succeeds and leaves its status
    assert few_sweeps.stats()["return_status"] == "Solve_Succeeded"
    _, stats = solve(few_sweeps, state)
    assert not stats["success"] and stats["return_status"] == ABORTED
    _, stats = solve(solvers["sqpmethod"], state)  # the shipped options: 10000 sweeps
    assert stats["success"] and stats["return_status"] == "Solve_Succeeded"
