"""A lean SQP for the leader's small, dense NLP: CasADi derivatives, DAQP subproblems.

``sqpmethod`` spends most of a leader step in qpOASES and in the generic machinery around it
(benchmarks/leader_solvers.py). This solver keeps the same algorithm (exact Lagrangian Hessian
with clipped eigenvalues, L1 merit line search, primal warm start) and cuts the cost of each
iteration: one CasADi evaluation of every derivative through a preallocated buffer (no DM
conversions), the QP solved by DAQP's dual active-set method in a workspace allocated once and
warm-started from the previous active set, and the eigen-clip applied only to the Hessian's
dense blocks. It is generic in the NLP: any cost or constraint added to ``leader_nlp`` is
picked up without changes here.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import daqp
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

DAQP_INFINITY = 1e30
"""DAQP reads bounds at or beyond this magnitude as absent."""


@dataclass(frozen=True)
class SqpSettings:
    """Tolerances and limits of :class:`DaqpSqp`, in the NLP's own units."""

    max_iterations: int = 50
    """SQP iterations (QP solves) per call [-]."""
    tol_primal: float = 1e-4
    """Largest constraint violation at a solution (kW, m, m/s, m/s^2) [-]."""
    tol_dual: float = 1e-4
    """Largest entry of the Lagrangian's gradient at a solution (mL per unit of x) [-]."""
    tol_step: float = 1e-9
    """A QP step this small (infinity norm) at a feasible iterate is a KKT point [-]."""
    hessian_margin: float = 1e-6
    """Smallest eigenvalue of the convexified Hessian (eigen-clip) [-]; also the curvature
    given to variables the Lagrangian is linear in (slacks), which DAQP needs positive."""
    armijo: float = 1e-4
    """Sufficient-decrease factor of the L1 merit line search [-]."""
    max_line_search: int = 10
    """Step halvings before a step is taken as it is [-]."""
    merit_memory: int = 4
    """Non-monotone line search: a step must beat the largest of the last this many merit
    values [-] (as ``sqpmethod``'s ``merit_memory``)."""
    penalty_margin: float = 1.01
    """The merit's penalty stays at least this times the largest multiplier [-]."""

    def __post_init__(self) -> None:
        for name in ("max_iterations", "max_line_search", "merit_memory"):
            if getattr(self, name) < 1:
                raise ValueError(f"SqpSettings.{name} must be >= 1")
        for name in ("tol_primal", "tol_dual", "tol_step", "hessian_margin", "armijo"):
            if not getattr(self, name) > 0:
                raise ValueError(f"SqpSettings.{name} must be > 0")
        if not self.penalty_margin >= 1:
            raise ValueError("SqpSettings.penalty_margin must be >= 1")


class _Buffered:
    """A CasADi Function evaluated into preallocated numpy arrays (no DM conversions)."""

    def __init__(self, function: ca.Function) -> None:
        self._buffer, self._evaluate = function.buffer()
        self.inputs = [np.zeros(function.nnz_in(i)) for i in range(function.n_in())]
        self.outputs = []
        for i in range(function.n_out()):
            rows, cols = function.size_out(i)
            # CasADi writes column-major: a (cols, rows) C array, transposed, is the matrix.
            out = np.zeros((cols, rows)) if cols > 1 else np.zeros(rows)
            self.outputs.append(out.T if cols > 1 else out)
            self._buffer.set_res(i, memoryview(out))
        for i, array in enumerate(self.inputs):
            self._buffer.set_arg(i, memoryview(array))

    def __call__(self) -> None:
        self._evaluate()


def _hessian_structure(sparsity: ca.Sparsity) -> tuple[np.ndarray, list[np.ndarray]]:
    """Split the variables by the Hessian's sparsity: those with at most a diagonal entry, and
    the dense blocks (connected components of more than one variable)."""
    n = sparsity.size1()
    rows, cols = sparsity.get_triplet()
    graph = csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    count, labels = connected_components(graph, directed=False)
    diagonal, blocks = [], []
    for label in range(count):
        members = np.flatnonzero(labels == label)
        if members.size == 1:
            diagonal.append(int(members[0]))
        else:
            blocks.append(members)
    return np.array(diagonal, dtype=int), blocks


class DaqpSqp:
    """SQP on ``min f(x, p) s.t. lbx <= x <= ubx, lbg <= g(x, p) <= ubg`` with DAQP QPs.

    Built once from a CasADi NLP ``{"x", "p", "f", "g"}`` (SX); :meth:`solve` is called at every
    control instant with the parameters, the bounds and a primal guess.

    Each QP is handed to DAQP with a diagonal Hessian, which DAQP factors in O(n) instead of
    O(n^3): the variables of each dense Hessian block are replaced by z = Lambda^(1/2) V' d,
    where V Lambda V' is the block's clipped eigendecomposition (computed anyway for the
    eigen-clip), and their bounds become general constraint rows.

    Parameters
    ----------
    nlp : the NLP as ``leader_nlp`` returns it
    settings : tolerances and limits
    """

    def __init__(self, nlp: dict, settings: SqpSettings | None = None) -> None:
        self.settings = settings or SqpSettings()
        x, p, f, g = nlp["x"], nlp["p"], nlp["f"], nlp["g"]
        n, m = x.numel(), g.numel()
        self.n_x, self.n_g = n, m
        lam_g = ca.SX.sym("lam_g", m)
        hessian = ca.hessian(f + ca.dot(lam_g, g), x)[0]
        diagonal, blocks = _hessian_structure(hessian.sparsity())
        # Internally x is permuted: the diagonal variables first (DAQP's simple bounds), then
        # each dense block.
        self._order = np.concatenate([diagonal, *blocks]).astype(int)
        self._n_diagonal = diagonal.size
        offsets = np.cumsum([diagonal.size] + [b.size for b in blocks])
        self._block_slices = [
            slice(int(a), int(b)) for a, b in zip(offsets[:-1], offsets[1:], strict=True)
        ]
        self._n_block = n - diagonal.size
        xp = ca.SX.sym("x_permuted", n)
        inverse = np.argsort(self._order)
        x_of_xp = xp[inverse.tolist()]
        original = ca.Function(
            "nlp",
            [x, p, lam_g],
            [
                f,
                ca.gradient(f, x)[self._order.tolist()],
                g,
                ca.densify(ca.jacobian(g, x))[:, self._order.tolist()],
                ca.densify(ca.diag(hessian))[diagonal.tolist()],
                *[ca.densify(hessian[b.tolist(), b.tolist()]) for b in blocks],
            ],
        )
        outputs = original(x_of_xp, p, lam_g)
        self._derivatives = _Buffered(ca.Function("sqp_derivatives", [xp, p, lam_g], outputs))
        f_xp, g_xp = ca.Function("fg", [x, p], [f, g])(x_of_xp, p)
        self._merit_terms = _Buffered(ca.Function("sqp_merit_terms", [xp, p], [f_xp, g_xp]))

        # QP data, laid out once: simple bounds of the diagonal variables, then the rows of g,
        # then the bound rows of the block variables.
        nd, nb = self._n_diagonal, self._n_block
        self._qp_hessian = np.eye(n)  # the block variables keep 1 (z is scaled)
        self._qp_hessian_diagonal = self._qp_hessian.reshape(-1)[:: n + 1]  # a view
        self._x_upper, self._x_lower = np.zeros(n), np.zeros(n)
        self._qp_gradient = np.zeros(n)
        self._qp_matrix = np.zeros((m + nb, n))
        self._qp_upper = np.zeros(nd + m + nb)
        self._qp_lower = np.zeros(nd + m + nb)
        self._transforms = [np.eye(s.stop - s.start) for s in self._block_slices]
        # Rows of the block variables' bounds, after the rows of g.
        self._block_rows = [slice(m + s.start - nd, m + s.stop - nd) for s in self._block_slices]
        self._qp = daqp.Model()
        self._qp_ready = False
        self._lam_g = np.zeros(m)
        self._lam_x = np.zeros(n)  # permuted order
        self.iterations = 0
        self.qp_iterations = 0
        self.return_status = ""
        self.evaluation_time_s = 0.0
        """Wall time of the last call in CasADi evaluations (derivatives and merit) [s]."""
        self.qp_time_s = 0.0
        """Wall time of the last call in DAQP (update and solve) [s]."""

    def reset(self) -> None:
        """Forget the multipliers and the QP's active set (a new trip)."""
        self._lam_g[:] = 0.0
        self._lam_x[:] = 0.0
        self._qp = daqp.Model()
        self._qp_ready = False

    def _evaluate(self, x: np.ndarray, lam_g: np.ndarray) -> None:
        started = time.perf_counter()
        d = self._derivatives
        d.inputs[0][:] = x
        d.inputs[2][:] = lam_g
        d()
        self.evaluation_time_s += time.perf_counter() - started

    def _build_qp(self, x: np.ndarray, lbx: np.ndarray, ubx: np.ndarray, lbg, ubg) -> None:
        """The QP of the current iterate in DAQP's layout (diagonal Hessian)."""
        margin = self.settings.hessian_margin
        nd, m = self._n_diagonal, self.n_g
        _, grad, g, jac, hess_diagonal, *hess_blocks = self._derivatives.outputs
        c, A = self._qp_gradient, self._qp_matrix
        upper, lower = self._qp_upper, self._qp_lower
        np.maximum(hess_diagonal, margin, out=self._qp_hessian_diagonal[:nd])
        c[:nd] = grad[:nd]
        A[:m, :nd] = jac[:, :nd]
        np.subtract(ubx, x, out=self._x_upper)
        np.subtract(lbx, x, out=self._x_lower)
        upper[:nd] = self._x_upper[:nd]
        lower[:nd] = self._x_lower[:nd]
        np.subtract(ubg, g, out=upper[nd : nd + m])
        np.subtract(lbg, g, out=lower[nd : nd + m])
        for k, (block, rows, exact) in enumerate(
            zip(self._block_slices, self._block_rows, hess_blocks, strict=True)
        ):
            values, vectors = np.linalg.eigh(exact)
            transform = vectors / np.sqrt(np.maximum(values, margin))
            self._transforms[k] = transform
            c[block] = transform.T @ grad[block]
            A[:m, block] = jac[:, block] @ transform
            A[rows, block] = transform
            upper[nd:][rows] = self._x_upper[block]
            lower[nd:][rows] = self._x_lower[block]

    def _step_and_multipliers(self, z: np.ndarray, lam: np.ndarray):
        """Map DAQP's solution back: the step d and the multipliers of x's bounds and of g."""
        nd, m = self._n_diagonal, self.n_g
        step = z.copy()
        lam_x = np.empty(self.n_x)
        lam_x[:nd] = lam[:nd]
        for block, transform in zip(self._block_slices, self._transforms, strict=True):
            step[block] = transform @ z[block]
        lam_x[nd:] = lam[nd + m :]
        return step, lam_x, lam[nd : nd + m]

    @staticmethod
    def _violation(g: np.ndarray, lbg: np.ndarray, ubg: np.ndarray) -> np.ndarray:
        return np.maximum(lbg - g, 0.0) + np.maximum(g - ubg, 0.0)

    def solve(
        self,
        x0: np.ndarray,
        p: np.ndarray,
        lbx: np.ndarray,
        ubx: np.ndarray,
        lbg: np.ndarray,
        ubg: np.ndarray,
    ) -> tuple[np.ndarray, float, np.ndarray, bool]:
        """Solve from the guess ``x0``: returns (x, f, g, converged).

        ``iterations``, ``qp_iterations`` and ``return_status`` describe the call. The
        multipliers of this solution shape the Hessian of the first iteration of the next call
        (there is no convergence test before a first QP step: the previous multipliers do not
        belong to the new problem).
        """
        s = self.settings
        order = self._order
        d_eval, merit = self._derivatives, self._merit_terms
        d_eval.inputs[1][:] = p
        merit.inputs[1][:] = p
        x = np.clip(np.asarray(x0, dtype=float)[order], lbx[order], ubx[order])
        # DAQP reads +-1e30 as no bound; clipped once, the QP bounds never need it again.
        lbx, ubx = (np.clip(b[order], -DAQP_INFINITY, DAQP_INFINITY) for b in (lbx, ubx))
        lbg, ubg = (np.clip(b, -DAQP_INFINITY, DAQP_INFINITY) for b in (lbg, ubg))
        lam_g, lam_x = self._lam_g, self._lam_x
        self.evaluation_time_s = self.qp_time_s = 0.0
        self._evaluate(x, lam_g)
        f_out, grad_out, g_out, jac_out = d_eval.outputs[:4]
        sigma = 0.0
        history: list[float] = []
        self.iterations = self.qp_iterations = 0
        self.return_status = "Maximum_Iterations_Exceeded"
        converged = False
        for _ in range(s.max_iterations):
            self._build_qp(x, lbx, ubx, lbg, ubg)
            started = time.perf_counter()
            if self._qp_ready:
                self._qp.update(
                    H=self._qp_hessian,
                    f=self._qp_gradient,
                    A=self._qp_matrix,
                    bupper=self._qp_upper,
                    blower=self._qp_lower,
                )
            else:
                self._qp.setup(
                    self._qp_hessian,
                    self._qp_gradient,
                    self._qp_matrix,
                    self._qp_upper,
                    self._qp_lower,
                )
                self._qp_ready = True
            z, _, exitflag, info = self._qp.solve()
            self.qp_time_s += time.perf_counter() - started
            self.iterations += 1
            self.qp_iterations += int(info["iterations"])
            if exitflag < 0:
                self.return_status = f"QP_Failed_{exitflag}"
                self.reset()
                break
            step, lam_x_qp, lam_g_qp = self._step_and_multipliers(z, info["lam"])
            violation = float(self._violation(g_out, lbg, ubg).sum())
            f = float(f_out[0])
            if float(np.abs(step).max(initial=0.0)) <= s.tol_step:
                lam_g = self._lam_g = lam_g_qp.copy()
                lam_x = self._lam_x = lam_x_qp
                if violation <= s.tol_primal:
                    converged = True
                    self.return_status = "Search_Direction_Becomes_Too_Small"
                    break
            largest = max(float(np.abs(lam_g_qp).max(initial=0.0)), 0.0)
            sigma = max(sigma, s.penalty_margin * largest)
            phi = f + sigma * violation
            history.append(phi)
            reference = max(history[-s.merit_memory :])
            slope = float(grad_out @ step) - sigma * violation
            alpha = 1.0
            for _ in range(s.max_line_search):
                started = time.perf_counter()
                merit.inputs[0][:] = x + alpha * step
                merit()
                self.evaluation_time_s += time.perf_counter() - started
                trial_violation = float(self._violation(merit.outputs[1], lbg, ubg).sum())
                trial = float(merit.outputs[0][0]) + sigma * trial_violation
                if trial <= reference + s.armijo * alpha * min(slope, 0.0):
                    break
                alpha *= 0.5
            x = x + alpha * step
            lam_g = self._lam_g = lam_g + alpha * (lam_g_qp - lam_g)
            lam_x = self._lam_x = lam_x + alpha * (lam_x_qp - lam_x)
            self._evaluate(x, lam_g)
            primal = float(self._violation(g_out, lbg, ubg).max(initial=0.0))
            dual = float(np.abs(grad_out + jac_out.T @ lam_g + lam_x).max(initial=0.0))
            if primal <= s.tol_primal and dual <= s.tol_dual:
                converged = True
                self.return_status = "Solve_Succeeded"
                break
        solution = np.empty(self.n_x)
        solution[order] = x
        return solution, float(f_out[0]), g_out.copy(), converged
