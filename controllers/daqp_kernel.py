"""DAQP (dual active-set QP, Arnström et al. 2022) for the small dense QPs of the controllers.

The DMPC's QP (controllers/dmpc.py) has 2N variables and 5N rows, N = 10: an active-set method
solves it exactly in a few microseconds, hot-started from the previous step's active set, where
ADMM needs tens to hundreds of iterations to reach its tolerance and then polishes.
"""

from __future__ import annotations

import daqp
import numpy as np

DAQP_INFINITY = 1e30
"""DAQP reads bounds at or beyond this magnitude as absent."""

DAQP_EXIT_FLAGS = {
    1: "optimal",
    2: "soft optimal",
    -1: "infeasible",
    -2: "cycling",
    -3: "unbounded",
    -4: "iteration limit",
    -5: "nonconvex",
    -6: "overdetermined initial working set",
}
"""DAQP's exit flags (daqp/include/constants.h)."""

DAQP_SOLVED_FLAGS = frozenset({1, 2})
"""The exit flags at which a QP is solved: "optimal", and "soft optimal" (optimal, with a
constraint marked soft violated). DAQP lets only rows marked soft (``sense``) be violated, and
our QPs mark none: every hard row holds at both flags (docs/choices.md). Any other flag is a
failure, new positive ones too (a later DAQP's "optimal inexact" breaks a hard row)."""


def daqp_solved(exitflag: int) -> bool:
    """Whether DAQP solved the QP (``DAQP_SOLVED_FLAGS``): the one reading of its exit flags,
    for the DMPC's QPs (``DaqpKernel``) and the leader's SQP (``leader_sqp.DaqpSqp``)."""
    return exitflag in DAQP_SOLVED_FLAGS


class DaqpKernel:
    """``min z'Hz/2 + q'z s.t. lower <= C z <= upper`` on DAQP, with C fixed (but for general
    rows the caller replaces with ``update_rows``) and its rows given
    in the caller's order: the rows that bound one variable each, variable by variable (DAQP's
    simple bounds), and the general rows.

    Built once (H factored by DAQP at the first solve); a solve updates the linear cost and the
    bounds and keeps the active set of the previous solve (hot start). The same interface as
    ``controllers.dmpc.QpKernel`` (OSQP): ``solve``, ``reset``, ``infinity``.

    Parameters
    ----------
    hessian : H, symmetric positive definite (n x n)
    constraint : C (m x n)
    simple_rows : the rows of C that are the identity, in the order of the variables (n rows)
    """

    def __init__(self, hessian: np.ndarray, constraint: np.ndarray, simple_rows: np.ndarray):
        n = hessian.shape[0]
        simple_rows = np.asarray(simple_rows, dtype=int)
        if simple_rows.shape != (n,) or not np.array_equal(constraint[simple_rows], np.eye(n)):
            raise ValueError("DaqpKernel: simple_rows must be the rows of C that are I, in order")
        general = np.setdiff1d(np.arange(constraint.shape[0]), simple_rows)
        self._general_position = {int(row): k for k, row in enumerate(general)}
        self._rows_changed = False
        self.infinity = DAQP_INFINITY
        self._order = np.concatenate([simple_rows, general])
        self._hessian = np.ascontiguousarray(hessian, dtype=float)
        self._rows = np.ascontiguousarray(constraint[general], dtype=float)
        # DAQP's vectors, filled in place at every solve.
        self._q = np.zeros(n)
        self._upper = np.zeros(constraint.shape[0])
        self._lower = np.zeros(constraint.shape[0])
        self._model: daqp.Model | None = None
        self._positions: dict[bytes, np.ndarray] = {}

    def reset(self) -> None:
        """Forget the active set: the next solve starts cold."""
        self._model = None

    def update_rows(self, rows: np.ndarray, values: np.ndarray) -> None:
        """Replace general rows ``rows`` (the caller's numbering) of C with ``values``; the next
        solve keeps its active set."""
        key = rows.tobytes()
        positions = self._positions.get(key)
        if positions is None:  # the same rows every time: looked up once
            positions = np.array([self._general_position[int(row)] for row in rows])
            self._positions[key] = positions
        self._rows[positions] = values
        self._rows_changed = True

    def solve(
        self, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, x_warm: np.ndarray | None
    ) -> tuple[np.ndarray, bool, int, str]:
        """Solution, whether it solved, iterations (working-set changes), DAQP's exit status.
        ``x_warm`` is not used: the previous active set is the warm start."""
        del x_warm
        self._q[:] = q
        np.take(upper, self._order, out=self._upper)
        np.take(lower, self._order, out=self._lower)
        if self._model is None:
            self._model = daqp.Model()
            self._model.setup(self._hessian, self._q, self._rows, self._upper, self._lower)
        elif self._rows_changed:
            self._model.update(f=self._q, A=self._rows, bupper=self._upper, blower=self._lower)
        else:
            self._model.update(f=self._q, bupper=self._upper, blower=self._lower)
        self._rows_changed = False
        x, _, exitflag, info = self._model.solve()
        solved = daqp_solved(exitflag)
        if not solved:
            self._model = None  # never hot-start from a failed working set
        status = DAQP_EXIT_FLAGS.get(exitflag, f"exit flag {exitflag}")
        return np.asarray(x), solved, int(info["iterations"]), status
