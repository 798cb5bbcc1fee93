"""The leader's NLP solvers: every one solves the same problem as IPOPT, the SQP on DAQP keeps
the bounds in closed loop, and the multiple-shooting form is the condensed one."""

from __future__ import annotations

from dataclasses import replace

import casadi as ca
import numpy as np
import pytest

from controllers import leader_sqp
from controllers.eco_nmpc import EcoNmpcLeader, leader_nlp
from controllers.fuel import fuel_rate
from controllers.interface import STATUS_OK, Observation
from controllers.leader_ocp import OcpLayout, leader_ocp
from controllers.leader_solvers import SOLVERS
from controllers.leader_sqp import CompileFallbackWarning, DaqpSqp, SqpSettings, compiled
from controllers.params import LEADER_SOLVERS, EcoNmpcParams, FuelParams, VehicleParams
from controllers.plant import TruckPlant

N = 10
T = np.arange(N + 1.0)
POWERED = [
    # gap [m], speed [m/s], accel [m/s^2], HDV preview [m/s] (as test_eco_nmpc.py)
    (43.0, 20.0, 0.5, 20.0 + 0.8 * T),
    (30.0, 20.0, 0.0, np.full(N + 1, 22.0)),
    (44.0, 15.0, 0.0, 15.0 + 1.0 * T),
]
# qrqp and OSQP stall on these QPs and FATROP fails on some of these states from a cold start
# (benchmarks/leader_solvers.py counts its failures): no single-step test for them.
# sqp-daqp-rti's first call after a reset iterates to convergence like sqp-daqp.
AGREEING = ["sqp-daqp", "sqp-daqp-rti", "sqpmethod", "sqpmethod-daqp", "sqpmethod-hpipm"]


@pytest.fixture(scope="module")
def ipopt_leader() -> EcoNmpcLeader:
    return EcoNmpcLeader(solver="ipopt")


def test_every_solver_is_registered_by_name():
    assert set(SOLVERS) == set(LEADER_SOLVERS)
    assert EcoNmpcParams().solver == "sqp-daqp"


@pytest.mark.parametrize("solver", AGREEING)
def test_solver_agrees_with_ipopt(solver, ipopt_leader):
    leader = EcoNmpcLeader(solver=solver)
    for gap, speed, accel, preview in POWERED:
        obs = Observation(gap, speed, accel, float(preview[0]), preview_speed_mps=preview)
        leader.reset()
        ipopt_leader.reset()
        command, reference = leader.step(obs), ipopt_leader.step(obs)
        assert command.status == reference.status == STATUS_OK
        assert command.u_mps2 == pytest.approx(reference.u_mps2, abs=1e-4)
        np.testing.assert_allclose(command.plan.u_mps2, reference.plan.u_mps2, atol=1e-3)
        assert command.info["fuel_ml"] == pytest.approx(reference.info["fuel_ml"], rel=1e-5)
        assert command.iterations >= 1


def _powered_problem(leader: EcoNmpcLeader):
    gap, speed, accel, preview = POWERED[1]
    p = np.concatenate([[gap, speed, accel], 0.5 * (preview[1:] + preview[:-1]), np.zeros(N + 1)])
    return p, [leader._lbx, leader._ubx, leader._lbg, leader._ubg]


def test_sqp_counts_its_iterations_and_a_solution_needs_one_more_step():
    leader = EcoNmpcLeader()
    sqp = DaqpSqp(leader_nlp(leader.params, leader.fuel, leader.prediction))
    p, bounds = _powered_problem(leader)
    x, _, _, converged = sqp.solve(np.zeros(4 * N), p, *bounds)
    assert converged and sqp.iterations > 2 and sqp.qp_iterations > 0
    x_again, _, _, converged = sqp.solve(x, p, *bounds)  # from its own solution
    assert converged and sqp.iterations == 1
    np.testing.assert_allclose(x_again, x, atol=1e-6)
    leader.step(Observation(30.0, 20.0, 0.0, 22.0, preview_speed_mps=np.full(N + 1, 22.0)))
    assert leader._solver.stats()["iter_count"] >= 1


def test_the_real_time_iteration_takes_one_iteration_a_call_once_a_solve_converged():
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    rti = DaqpSqp(nlp, SqpSettings(real_time_iterations=1))
    full = DaqpSqp(nlp)
    p, bounds = _powered_problem(leader)
    x, _, _, converged = rti.solve(np.zeros(4 * N), p, *bounds)
    assert converged and rti.iterations > 2 and rti.return_status != "Real_Time_Iteration"
    # The next instant's problem: the HDV 0.5 m/s faster over the horizon.
    p_next = p.copy()
    p_next[3 : 3 + N] += 0.5
    full.solve(np.zeros(4 * N), p, *bounds)
    x_full, _, _, _ = full.solve(x, p_next, *bounds)
    assert full.iterations > 1  # one QP is not a converged solution of it
    x_rti, _, _, converged = rti.solve(x, p_next, *bounds)
    assert converged and rti.iterations == 1 and rti.return_status == "Real_Time_Iteration"
    # One QP from the previous solution moves most of the way to the new one.
    assert np.abs(x_rti - x_full).max() < 0.1 * np.abs(x - x_full).max()
    rti.reset()  # a new trip: to convergence again
    again, _, _, converged = rti.solve(np.zeros(4 * N), p, *bounds)
    assert converged and rti.iterations > 2
    np.testing.assert_array_equal(again, x)


def test_the_real_time_leader_burns_what_the_converged_one_burns_in_closed_loop():
    """Over a seeded HDV drive (the plant at 0.1 s, eq. 10-11 fuel) the two leaders burn the
    same to far less than the 0.1 % benchmarks/leader_solvers.py admits, every step solved."""
    fuel_params = FuelParams()
    burnt = {}
    for solver in ("sqp-daqp", "sqp-daqp-rti"):
        leader = EcoNmpcLeader(solver=solver)
        rng = np.random.default_rng(3)
        knots = np.clip(18.0 + np.cumsum(rng.uniform(-2.0, 2.0, 60)), 0.0, 33.0)
        plant = TruckPlant(VehicleParams(), 0.1)
        gap, v, a, litres, iterations = 20.0, float(knots[0]), 0.0, 0.0, []
        for k in range(40):
            preview = np.interp(k + T, np.arange(knots.size), knots)
            command = leader.step(
                Observation(gap, v, a, float(preview[0]), preview_speed_mps=preview)
            )
            assert command.status != "fallback", (solver, k)
            iterations.append(command.iterations)
            for j in range(10):
                t = k + 0.1 * j
                litres += 0.1 * fuel_rate(v, a, fuel_params.nominal_drag_coeff, 0.0, fuel_params)
                state = plant.step(v, a, command.u_mps2)
                hdv = np.interp([t, t + 0.1], np.arange(knots.size), knots)
                gap += 0.05 * float(hdv.sum()) - state.distance_m
                v, a = state.speed_mps, state.accel_mps2
        burnt[solver] = litres
        if solver == "sqp-daqp-rti":
            assert iterations[0] > 1 and set(iterations[1:]) == {1}
    assert burnt["sqp-daqp-rti"] == pytest.approx(burnt["sqp-daqp"], rel=1e-3)


@pytest.mark.parametrize("max_iterations", [1, 2, 50])
@pytest.mark.parametrize(
    "line_search",
    [
        {},  # every line search here accepts a point
        {"tiny_step": 1e3},  # every step taken whole, without a line search
        {"armijo": 0.99, "max_line_search": 1},  # the line search gives up after one trial
    ],
)
def test_sqp_returns_the_cost_and_constraints_of_its_point(max_iterations, line_search):
    """f and g come from the line search's last evaluation where it was at the returned point,
    else from one more: either way they are the NLP's at x, however the iterations ended."""
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    evaluate = ca.Function("fg", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]])
    sqp = DaqpSqp(nlp, SqpSettings(max_iterations=max_iterations, **line_search))
    p, bounds = _powered_problem(leader)
    for guess in (np.zeros(4 * N), np.full(4 * N, 0.3)):
        x, f, g, _ = sqp.solve(guess, p, *bounds)
        f_at_x, g_at_x = evaluate(x, p)
        assert f == pytest.approx(float(f_at_x), rel=1e-12, abs=1e-12)
        np.testing.assert_allclose(g, np.asarray(g_at_x).ravel(), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("solver", ["sqp-daqp", "sqp-daqp-rti"])
def test_reset_makes_the_sqp_exactly_reproducible(solver):
    leader = EcoNmpcLeader(EcoNmpcParams(solver=solver))
    obs = Observation(43.0, 20.0, 0.5, 20.0, preview_speed_mps=20.0 + 0.8 * T)
    first = leader.step(obs)
    leader.step(Observation(10.0, 25.0, -1.0, 20.0, preview_speed_mps=np.full(N + 1, 18.0)))
    leader.reset()
    again = leader.step(obs)
    assert again.iterations == first.iterations
    np.testing.assert_array_equal(again.plan.u_mps2, first.plan.u_mps2)


def test_interpreted_and_compiled_functions_give_the_same_solution():
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    p, bounds = _powered_problem(leader)
    results = []
    for compile_functions in (True, False):
        sqp = DaqpSqp(nlp, SqpSettings(compile_functions=compile_functions))
        results.append(sqp.solve(np.zeros(4 * N), p, *bounds))
    assert results[0][3] and results[1][3]
    np.testing.assert_allclose(results[0][0], results[1][0], atol=1e-9)


def test_without_a_c_compiler_functions_stay_interpreted_and_say_so(monkeypatch):
    monkeypatch.setattr(leader_sqp, "_INTERPRETED", set())
    monkeypatch.setenv("CC", "no-such-compiler-here")
    x = ca.SX.sym("x")
    function = ca.Function("square", [x], [x * x])
    assert leader_sqp.functions_compiled()
    with pytest.warns(CompileFallbackWarning, match="no C compiler .*about 10x slower"):
        assert compiled(function) is function
    assert not leader_sqp.functions_compiled()
    assert leader_sqp.interpreted_functions() == ("square",)


def test_a_failed_compile_is_a_warning_and_caches_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(leader_sqp, "_INTERPRETED", set())
    monkeypatch.setenv("SUMO_PLATOON_CACHE", str(tmp_path))
    monkeypatch.setenv("CC", "false")  # a "compiler" that always fails
    x = ca.SX.sym("x")
    function = ca.Function("fourth", [x], [x**4])
    with pytest.warns(CompileFallbackWarning, match="compiling fourth with .*false failed"):
        assert compiled(function) is function
    assert leader_sqp.interpreted_functions() == ("fourth",)
    assert list(tmp_path.glob("*.so")) == []


def test_an_sqp_built_without_a_compiler_warns_and_solves_the_same(monkeypatch):
    monkeypatch.setattr(leader_sqp, "_INTERPRETED", set())
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    p, bounds = _powered_problem(leader)
    compiled_solution = DaqpSqp(nlp).solve(np.zeros(4 * N), p, *bounds)
    assert leader_sqp.functions_compiled()
    monkeypatch.setenv("CC", "no-such-compiler-here")
    with pytest.warns(CompileFallbackWarning) as caught:
        interpreted = DaqpSqp(nlp).solve(np.zeros(4 * N), p, *bounds)
    assert len(caught) == len(leader_sqp.SQP_FUNCTIONS)  # one per function (Python shows one)
    assert leader_sqp.interpreted_functions() == tuple(sorted(leader_sqp.SQP_FUNCTIONS))
    np.testing.assert_allclose(interpreted[0], compiled_solution[0], atol=1e-9)
    # Deliberately interpreted (compile_functions=False) is no fallback.
    monkeypatch.setattr(leader_sqp, "_INTERPRETED", set())
    DaqpSqp(nlp, SqpSettings(compile_functions=False))
    assert leader_sqp.functions_compiled()


def test_compiled_functions_are_cached(tmp_path, monkeypatch):
    monkeypatch.setenv("SUMO_PLATOON_CACHE", str(tmp_path))
    x = ca.SX.sym("x")
    function = ca.Function("cube", [x], [x**3])
    first = compiled(function)
    libraries = list(tmp_path.glob("cube_*.so"))
    assert len(libraries) == 1 and float(first(2.0)) == 8.0
    compiled(function)
    assert list(tmp_path.glob("*")) == libraries  # reused, not rebuilt


def test_a_cached_sqp_is_loaded_without_deriving_it(monkeypatch):
    """Once its libraries are cached, the SQP is built from them alone (no derivatives), with
    the same structure and, bit for bit, the same solution; another NLP is derived anew."""
    if leader_sqp._c_compiler() is None:
        pytest.skip("without a C compiler nothing is compiled, nor cached")
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    p, bounds = _powered_problem(leader)
    with monkeypatch.context() as patch:
        patch.setattr(leader_sqp, "_cached_functions", lambda made_from: None)
        derived = DaqpSqp(nlp)  # derived, and compiled (or found compiled under its key)
    calls = []
    monkeypatch.setattr(leader_sqp, "_derived_functions", lambda *args: calls.append(args) or 1 / 0)
    loaded = DaqpSqp(nlp)
    assert not calls
    np.testing.assert_array_equal(loaded._order, derived._order)
    assert loaded._block_slices == derived._block_slices
    first, second = (sqp.solve(np.zeros(4 * N), p, *bounds) for sqp in (derived, loaded))
    assert first[3] and second[3]
    np.testing.assert_array_equal(first[0], second[0])
    heavier = replace(
        leader.params, state_violation_penalty=2 * leader.params.state_violation_penalty
    )
    other = leader_nlp(heavier, leader.fuel, leader.prediction)
    with pytest.raises(ZeroDivisionError):
        DaqpSqp(other, SqpSettings())  # not cached under another problem's key
    assert len(calls) == 1


def test_multiple_shooting_form_is_the_condensed_problem():
    leader = EcoNmpcLeader(solver="ipopt")
    params, fuel = leader.params, leader.fuel
    condensed = leader_nlp(params, fuel, leader.prediction)
    ocp, equality = leader_ocp(condensed, params, fuel, leader.model)
    layout = OcpLayout(N, leader.model)
    rng = np.random.default_rng(3)
    x_c = rng.normal(size=4 * N)
    p = np.concatenate([[30.0, 20.0, 0.2], rng.uniform(15, 25, N), [0.7], rng.normal(0, 0.02, N)])
    x_ms = layout.guess(x_c, p)
    f_c, g_c = ca.Function("c", [condensed["x"], condensed["p"]], [condensed["f"], condensed["g"]])(
        x_c, p
    )
    f_ms, g_ms = ca.Function("m", [ocp["x"], ocp["p"]], [ocp["f"], ocp["g"]])(x_ms, p)
    g_ms = np.asarray(g_ms).ravel()
    assert float(f_ms) == pytest.approx(float(f_c), rel=1e-12)
    np.testing.assert_allclose(g_ms[layout.path_rows], np.asarray(g_c).ravel(), atol=1e-9)
    np.testing.assert_allclose(g_ms[layout.equality_rows], 0.0, atol=1e-9)
    assert np.all(equality[layout.equality_rows]) and not np.any(equality[layout.path_rows])


@pytest.mark.parametrize("solver", ["sqp-daqp", "sqp-daqp-rti"])
def test_closed_loop_with_the_sqp_respects_the_bounds(solver):
    # Property over seeded random HDV drives: every plan within the input, acceleration and
    # speed bounds, and the real (0.1 s plant) gap within [d_min, d_max] up to the softening.
    leader = EcoNmpcLeader(solver=solver)
    vehicle = VehicleParams()
    plant = TruckPlant(vehicle, 0.1)
    fuel = FuelParams()
    assert fuel.nominal_drag_coeff > 0
    for seed in range(3):
        rng = np.random.default_rng(seed)
        knots = np.clip(18.0 + np.cumsum(rng.uniform(-2.5, 2.5, 80)), 0.0, 33.0)

        def hdv(t, knots=knots):
            return np.interp(t, np.arange(knots.size), knots)

        leader.reset()
        gap, v, a = 20.0, float(knots[0]), 0.0
        for k in range(60):
            preview = hdv(k + T)
            command = leader.step(
                Observation(gap, v, a, float(preview[0]), preview_speed_mps=preview)
            )
            assert command.status != "fallback", (seed, k)
            plan = command.plan
            assert np.all(np.abs(plan.u_mps2) <= 4.0 + 1e-6)
            assert np.all(np.abs(plan.accel_mps2[1:]) <= 3.0 + 1e-4)
            assert np.all(plan.speed_mps[1:] >= -1e-3) and np.all(plan.speed_mps <= 36.0 + 1e-3)
            for j in range(10):
                t = k + 0.1 * j
                state = plant.step(v, a, command.u_mps2)
                gap += 0.05 * float(hdv(t) + hdv(t + 0.1)) - state.distance_m
                v, a = state.speed_mps, state.accel_mps2
            assert 5.0 - 0.5 <= gap <= 45.0 + 0.5, (seed, k, gap)


@pytest.mark.parametrize(
    "field, value",
    [
        ("penalty_descent", 1.0),
        ("penalty_descent", 0.0),
        ("linear_curvature", 0.0),
        ("tiny_step", -1.0),
        ("real_time_iterations", 0),
    ],
)
def test_sqp_settings_reject_values_outside_their_range(field, value):
    with pytest.raises(ValueError, match=field):
        SqpSettings(**{field: value})
