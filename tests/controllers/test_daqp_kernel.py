"""DAQP behind the DMPC's QP interface: closed-form QPs, failures, the hot start."""

from __future__ import annotations

import numpy as np
import pytest

from controllers.daqp_kernel import DAQP_INFINITY, DaqpKernel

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
