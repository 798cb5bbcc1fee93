"""Forced solver failures: seeded streams, counters, the tally a run reports, the wiring."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.dmpc import DmpcFollower
from controllers.eco_nmpc import EcoNmpcLeader
from controllers.interface import (
    FALLBACK_INJECTED,
    SOLVED_BY,
    SOLVED_BY_COLD_RETRY,
    SOLVED_BY_FALLBACK,
    SOLVED_BY_IPOPT,
    SOLVED_BY_LAW,
    SOLVED_BY_PRIMARY,
    STATUS_FALLBACK,
    STATUS_OK,
    Command,
    Observation,
    Plan,
)
from controllers.params import EcoNmpcParams, SolverFaultParams
from controllers.platoon import PlatoonParams, TruckMeasurement, build_platoon
from controllers.solver_faults import (
    SOLVE_COLUMNS,
    FailureCounter,
    FallbackTally,
    FaultInjector,
    SolverTally,
)


def draws(injector: FaultInjector, n: int) -> list[bool]:
    return [injector.inject() for _ in range(n)]


def test_the_same_seed_and_stream_fail_at_the_same_solves():
    params = SolverFaultParams(failure_rate=0.3, seed=7)
    assert draws(FaultInjector(params, (2, 0)), 200) == draws(FaultInjector(params, (2, 0)), 200)


def test_streams_and_seeds_are_independent():
    params = SolverFaultParams(failure_rate=0.5, seed=7)
    reference = draws(FaultInjector(params, (0, 0)), 200)
    assert draws(FaultInjector(params, (1, 0)), 200) != reference
    assert draws(FaultInjector(params, (0, 1)), 200) != reference
    assert draws(FaultInjector(SolverFaultParams(0.5, 8), (0, 0)), 200) != reference


def test_reset_restarts_the_stream():
    injector = FaultInjector(SolverFaultParams(failure_rate=0.5, seed=1))
    first = draws(injector, 50)
    injector.reset()
    assert draws(injector, 50) == first


@pytest.mark.parametrize("rate", [0.1, 0.5, 0.9])
def test_the_failure_frequency_is_the_rate(rate):
    n = 20_000
    frequency = np.mean(draws(FaultInjector(SolverFaultParams(rate, 11)), n))
    # Binomial standard deviation sqrt(p (1 - p) / n) <= 0.0036; 5 sigma.
    assert frequency == pytest.approx(rate, abs=5 * math.sqrt(rate * (1 - rate) / n))


def test_rates_zero_and_one():
    assert not any(draws(FaultInjector(SolverFaultParams(0.0, 3)), 500))
    assert all(draws(FaultInjector(SolverFaultParams(1.0, 3)), 500))


@pytest.mark.parametrize("rate", [-0.1, 1.5, math.nan, math.inf])
def test_the_rate_must_be_a_probability(rate):
    with pytest.raises(ValueError, match="failure_rate"):
        SolverFaultParams(failure_rate=rate)


def test_the_counter_counts_failures_in_a_row():
    counter = FailureCounter()
    sequence = [True, True, False, True, True, True, False, False, True]
    assert [counter.record(f) for f in sequence] == [1, 2, 0, 1, 2, 3, 0, 0, 1]
    counter.reset()
    assert counter.record(True) == 1


def _command(
    status: str, reason: str = "", consecutive: int = 0, solved_by: str = SOLVED_BY_PRIMARY
) -> Command:
    plan = Plan(np.zeros(1), np.zeros(2), np.zeros(2), np.zeros(2))
    return Command(
        0.0,
        plan,
        status,
        fallback_reason=reason,
        consecutive_failures=consecutive,
        solved_by=solved_by,
    )


def test_the_tally_counts_failures_injections_and_the_longest_run():
    tally = FallbackTally()
    for command in [
        _command(STATUS_OK),
        _command(STATUS_FALLBACK, FALLBACK_INJECTED, 1),
        _command(STATUS_FALLBACK, "maximum iterations reached", 2),
        _command(STATUS_FALLBACK, FALLBACK_INJECTED, 3),
        _command(STATUS_OK),
        _command(STATUS_FALLBACK, FALLBACK_INJECTED, 1),
    ]:
        tally.add(command)
    assert (tally.failures, tally.injected, tally.consecutive_max) == (4, 3, 3)


def test_the_solver_tally_counts_each_truck_and_the_total():
    tally = SolverTally(["a", "b", "idle"])
    for truck, solved_by in [
        ("a", SOLVED_BY_PRIMARY),
        ("a", SOLVED_BY_PRIMARY),
        ("a", SOLVED_BY_COLD_RETRY),
        ("a", SOLVED_BY_IPOPT),
        ("b", SOLVED_BY_FALLBACK),
        ("b", SOLVED_BY_PRIMARY),
        ("late", SOLVED_BY_LAW),  # a truck not known at the start
    ]:
        status = STATUS_FALLBACK if solved_by == SOLVED_BY_FALLBACK else STATUS_OK
        tally.add(truck, _command(status, solved_by=solved_by))
    zero = dict.fromkeys(SOLVED_BY, 0)
    assert tally.counts("a") == {**zero, "primary": 2, "cold-retry": 1, "ipopt": 1}
    assert tally.counts("idle") == tally.counts("never seen") == zero
    summary = tally.summary()
    assert list(summary) == ["a", "b", "idle", "late", "total"]
    assert summary["total"] == {
        "primary": 3,
        "cold-retry": 1,
        "ipopt": 1,
        "fallback": 1,
        "law": 1,
    }
    assert tally.columns("b") == {
        "solves_primary": 1,
        "solves_cold_retry": 0,
        "solves_ipopt": 0,
        "solves_fallback": 1,
        "solves_law": 0,
    }
    assert list(SOLVE_COLUMNS) == list(tally.columns("b"))
    with pytest.raises(KeyError):  # the vocabulary is closed
        tally.add("a", _command(STATUS_OK, solved_by="sqp"))
    with pytest.raises(ValueError, match="total"):
        SolverTally(["total"])


# --- the platoon -----------------------------------------------------------------------------


def _step_platoon(platoon, steps: int) -> list[list[Command]]:
    measurements = [TruckMeasurement(5.0, 20.0, 0.0, 20.0)] * len(platoon)
    preview = np.full(11, 20.0)
    return [platoon.step(measurements, preview) for _ in range(steps)]


@pytest.mark.parametrize("strategy", ["eco", "dmpc"])
def test_build_platoon_gives_every_solver_its_own_stream(strategy):
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=0.5, seed=5))
    platoon = build_platoon(strategy, 4, params)
    failed = np.array(
        [[c.status == STATUS_FALLBACK for c in cs] for cs in _step_platoon(platoon, 40)]
    )
    for index in range(4):
        # The stream FaultInjector documents, drawn here without it: seed 5, spawn key
        # (truck index, 0), one uniform draw per solve, a failure below the rate.
        stream = np.random.default_rng(np.random.SeedSequence(5, spawn_key=(index, 0)))
        expected = (stream.random(40) < 0.5).tolist()
        assert failed[:, index].tolist() == expected, f"truck {index}"
    assert len({tuple(column) for column in failed.T}) == 4  # no two trucks fail together


@pytest.mark.parametrize("strategy", ["eco", "dmpc"])
def test_forced_faults_are_counted_as_the_fallback_law_per_truck(strategy):
    """A tally over a platoon with forced failures: each truck's fallbacks are the failures
    its documented stream draws (as above), its other instants its primary solver's."""
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=0.5, seed=5))
    tally = SolverTally()
    for commands in _step_platoon(build_platoon(strategy, 4, params), 40):
        for index, command in enumerate(commands):
            tally.add(f"truck{index}", command)
            assert (command.solved_by == SOLVED_BY_FALLBACK) == (command.status == STATUS_FALLBACK)
    for index in range(4):
        stream = np.random.default_rng(np.random.SeedSequence(5, spawn_key=(index, 0)))
        failures = int((stream.random(40) < 0.5).sum())
        counts = tally.counts(f"truck{index}")
        assert counts == {
            **dict.fromkeys(SOLVED_BY, 0),
            "primary": 40 - failures,
            "fallback": failures,
        }
    assert tally.summary()["total"]["fallback"] == sum(
        tally.counts(f"truck{index}")["fallback"] for index in range(4)
    )


def test_idm_drivers_are_a_law_without_a_solver():
    tally = SolverTally()
    for commands in _step_platoon(build_platoon("idm", 3), 5):
        for index, command in enumerate(commands):
            tally.add(str(index), command)
    assert tally.summary()["total"] == {**dict.fromkeys(SOLVED_BY, 0), "law": 15}


def _leader_observation() -> Observation:
    preview = 20.0 + 0.8 * np.arange(11.0)
    return Observation(43.0, 20.0, 0.5, float(preview[0]), preview_speed_mps=preview)


def test_a_failed_warm_sqp_is_answered_by_the_cold_retry():
    """The leader's first SQP attempt forced to fail: the cold retry answers, with the solution
    of a leader that starts cold (a fresh one)."""
    leader = EcoNmpcLeader()
    sqp = leader._solver._sqp
    solve, calls = sqp.solve, []

    def warm_attempt_fails(*args):
        x, f, g, converged = solve(*args)
        calls.append(converged)
        return x, f, g, converged and len(calls) > 1

    sqp.solve = warm_attempt_fails
    command = leader.step(_leader_observation())
    fresh = EcoNmpcLeader().step(_leader_observation())
    assert calls == [True, True]  # it did converge: only the first answer was refused
    assert (command.status, command.solved_by) == (STATUS_OK, SOLVED_BY_COLD_RETRY)
    assert fresh.solved_by == SOLVED_BY_PRIMARY
    np.testing.assert_array_equal(command.plan.u_mps2, fresh.plan.u_mps2)


def test_an_sqp_that_never_converges_is_answered_by_ipopt():
    """One SQP iteration never converges (the convergence test comes before the second QP): the
    cold retry fails too and IPOPT answers, as the IPOPT leader would."""
    capped = EcoNmpcLeader(EcoNmpcParams(max_sqp_iterations=1))
    command = capped.step(_leader_observation())
    reference = EcoNmpcLeader(solver="ipopt").step(_leader_observation())
    assert command.solved_by == SOLVED_BY_IPOPT and command.status != STATUS_FALLBACK
    assert reference.solved_by == SOLVED_BY_PRIMARY  # IPOPT as the leader's own solver
    assert command.u_mps2 == pytest.approx(reference.u_mps2, abs=1e-9)


def test_the_leader_on_its_fallback_law_says_so():
    leader = EcoNmpcLeader(solver_faults=SolverFaultParams(failure_rate=1.0))
    command = leader.step(_leader_observation())
    assert (command.status, command.solved_by) == (STATUS_FALLBACK, SOLVED_BY_FALLBACK)


def test_the_leader_and_the_followers_are_built_with_the_fault_params():
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=1.0))
    leader, *followers = build_platoon("eco", 3, params).controllers
    assert isinstance(leader, EcoNmpcLeader)
    assert all(isinstance(f, DmpcFollower) for f in followers)
    commands = _step_platoon(build_platoon("eco", 3, params), 3)
    assert [c.consecutive_failures for c in commands[-1]] == [3, 3, 3]
    assert {c.fallback_reason for cs in commands for c in cs} == {FALLBACK_INJECTED}


def test_idm_drivers_have_no_solver_to_fail():
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=1.0))
    commands = _step_platoon(build_platoon("idm", 3, params), 3)
    assert all(c.status == STATUS_OK and c.consecutive_failures == 0 for cs in commands for c in cs)


def test_no_faults_by_default():
    assert PlatoonParams().solver_faults == SolverFaultParams(failure_rate=0.0)
    commands = _step_platoon(build_platoon("eco", 4), 5)
    assert all(c.status != STATUS_FALLBACK for cs in commands for c in cs)


def test_the_unconnected_controller_of_a_truck_fails_from_its_own_stream():
    params = PlatoonParams(solver_faults=SolverFaultParams(failure_rate=1.0))
    truck = build_platoon("eco", 2, params).trucks[1]
    assert truck.unconnected is not truck.connected
    command = truck.unconnected.step(Observation(20.0, 15.0, 0.0, 15.0, connected=False))
    assert (command.status, command.fallback_reason) == (STATUS_FALLBACK, FALLBACK_INJECTED)
    assert truck.unconnected._faults.stream == (1, 1)
    assert truck.connected._faults.stream == (1, 0)
