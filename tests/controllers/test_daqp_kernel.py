"""DAQP behind the DMPC's QP interface: closed-form QPs, failures, the hot start, and the one
reading of DAQP's exit flags that the DMPC and the leader's SQP share."""

from __future__ import annotations

import daqp
import numpy as np
import pytest

from controllers.daqp_kernel import DAQP_EXIT_FLAGS, DAQP_INFINITY, DaqpKernel, daqp_solved
from controllers.eco_nmpc import EcoNmpcLeader, leader_nlp
from controllers.leader_sqp import DaqpSqp

# z in R^2; rows: z0 bound, a general row z0 + z1, z1 bound (the simple rows out of order in C).
CONSTRAINT = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
SIMPLE_ROWS = np.array([0, 2])
FREE = np.array([-DAQP_INFINITY, -DAQP_INFINITY, -DAQP_INFINITY])


def kernel() -> DaqpKernel:
    return DaqpKernel(np.eye(2), CONSTRAINT, SIMPLE_ROWS)


def test_an_unconstrained_qp_is_solved_in_closed_form():
    x, solved, _, status = kernel().solve(np.array([-1.0, 2.0]), FREE, -FREE, None)
    assert solved and status == "optimal"
    np.testing.assert_allclose(x, [1.0, -2.0], atol=1e-12)  # z = -q


def test_simple_bounds_and_general_rows_bind_where_they_are_given():
    # min |z - (2, 2)|^2 / 2 with z0 <= 1.5 and z0 + z1 <= 3: z0 = 1.5 would leave z1 = 1.5;
    # the projection onto z0 + z1 <= 3 is (1.5, 1.5).
    lower, upper = FREE.copy(), np.array([1.5, 3.0, DAQP_INFINITY])
    x, solved, _, _ = kernel().solve(np.array([-2.0, -2.0]), lower, upper, None)
    assert solved
    np.testing.assert_allclose(x, [1.5, 1.5], atol=1e-12)
    # Only the simple bound on z1 (row 2 of C): z = (2, 0.5).
    upper = np.array([DAQP_INFINITY, DAQP_INFINITY, 0.5])
    x, solved, _, _ = kernel().solve(np.array([-2.0, -2.0]), FREE, upper, None)
    np.testing.assert_allclose(x, [2.0, 0.5], atol=1e-12)


def test_an_infeasible_qp_fails_with_daqps_status_and_the_next_starts_cold():
    qp = kernel()
    lower, upper = FREE.copy(), -FREE.copy()
    lower[1], upper[0], upper[2] = 5.0, 1.0, 1.0  # z0 + z1 >= 5 with z0, z1 <= 1
    _, solved, _, status = qp.solve(np.zeros(2), lower, upper, None)
    assert (solved, status) == (False, "infeasible")
    x, solved, _, _ = qp.solve(np.array([-1.0, 2.0]), FREE, -FREE, None)
    assert solved
    np.testing.assert_allclose(x, [1.0, -2.0], atol=1e-12)


def test_the_hot_start_changes_the_work_not_the_solution():
    upper = np.array([1.5, 3.0, DAQP_INFINITY])
    q = np.array([-2.0, -2.0])
    hot = kernel()
    _, _, cold_iterations, _ = hot.solve(q, FREE, upper, None)
    x, _, hot_iterations, _ = hot.solve(q, FREE, upper, None)  # the same QP again
    assert cold_iterations > 0 and hot_iterations < cold_iterations
    np.testing.assert_allclose(x, [1.5, 1.5], atol=1e-12)
    hot.reset()
    _, _, again, _ = hot.solve(q, FREE, upper, None)
    assert again == cold_iterations


def test_simple_rows_must_be_the_identity_in_order():
    with pytest.raises(ValueError, match="simple_rows"):
        DaqpKernel(np.eye(2), CONSTRAINT, np.array([2, 0]))
    with pytest.raises(ValueError, match="simple_rows"):
        DaqpKernel(np.eye(2), CONSTRAINT, np.array([0, 1]))


def test_soft_optimal_is_solved_and_keeps_every_hard_row():
    """DAQP's exit flag 2: optimal with a row *marked soft* violated; the hard rows hold. Here
    min (z - 2)^2 / 2 with z <= 1 (hard) and z >= 1.5: infeasible when both are hard, soft
    optimal at z = 1 when the second is soft (DAQP's sense 8)."""
    hessian, cost, rows = np.eye(1), np.array([-2.0]), np.array([[1.0]])
    upper, lower = np.array([1.0, DAQP_INFINITY]), np.array([-DAQP_INFINITY, 1.5])
    _, _, hard_flag, _ = daqp.solve(hessian, cost, rows, upper, lower)
    x, _, soft_flag, _ = daqp.solve(
        hessian, cost, rows, upper, lower, np.array([0, 8], dtype=np.int32)
    )
    assert (hard_flag, soft_flag) == (-1, 2)
    assert DAQP_EXIT_FLAGS[soft_flag] == "soft optimal"
    assert x[0] == pytest.approx(1.0, abs=1e-9)  # the hard bound holds, the soft row does not
    assert daqp_solved(1) and daqp_solved(2)
    # Every failure flag, and a positive flag this DAQP does not document (a later DAQP's
    # "optimal inexact", 4, breaks a hard row), is a failure.
    assert not any(daqp_solved(flag) for flag in (*(f for f in DAQP_EXIT_FLAGS if f < 0), 0, 4))


class _Relabelled:
    """A daqp.Model whose "optimal" exits report ``FLAG`` instead: the same solutions."""

    FLAG = 1

    def __init__(self) -> None:
        self._model = _REAL_MODEL()

    def setup(self, *args, **kwargs):
        return self._model.setup(*args, **kwargs)

    def update(self, *args, **kwargs):
        return self._model.update(*args, **kwargs)

    def solve(self):
        x, fval, exitflag, info = self._model.solve()
        return x, fval, self.FLAG if exitflag == 1 else exitflag, info


_REAL_MODEL = daqp.Model


@pytest.mark.parametrize("flag", [2, 4], ids=["soft-optimal", "undocumented"])
def test_the_dmpc_and_the_leaders_sqp_read_an_exit_flag_alike(monkeypatch, flag):
    """The DMPC's kernel and the leader's SQP both solve through DAQP: relabel its "optimal"
    exits as ``flag`` and both accept the same solutions (soft optimal), or both fail."""
    leader = EcoNmpcLeader()
    nlp = leader_nlp(leader.params, leader.fuel, leader.prediction)
    T = np.arange(11.0)
    p = np.concatenate([[43.0, 20.0, 0.5], 20.0 + 0.8 * T[:-1] + 0.4, [0.0], np.zeros(10)])
    bounds = (leader._lbx, leader._ubx, leader._lbg, leader._ubg)
    guess = np.zeros(4 * 10)
    sqp_reference = DaqpSqp(nlp).solve(guess, p, *bounds)
    upper = np.array([1.5, 3.0, DAQP_INFINITY])
    reference = kernel().solve(np.array([-2.0, -2.0]), FREE, upper, None)
    assert sqp_reference[3] and reference[1]
    monkeypatch.setattr(daqp, "Model", _Relabelled)
    monkeypatch.setattr(_Relabelled, "FLAG", flag)
    sqp = DaqpSqp(nlp)
    sqp_x, _, _, converged = sqp.solve(guess, p, *bounds)
    x, solved, _, status = kernel().solve(np.array([-2.0, -2.0]), FREE, upper, None)
    assert solved == converged == daqp_solved(flag)
    if solved:
        assert status == "soft optimal"
        np.testing.assert_array_equal(x, reference[0])
        np.testing.assert_array_equal(sqp_x, sqp_reference[0])
    else:
        assert status == f"exit flag {flag}" and sqp.return_status == f"QP_Failed_{flag}"
