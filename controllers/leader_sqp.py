"""A lean SQP for the leader's small, dense NLP: CasADi derivatives, DAQP subproblems.

``sqpmethod`` spends most of a leader step in qpOASES and in the generic machinery around it
(benchmarks/leader_solvers.py). This solver keeps its algorithm (exact Lagrangian Hessian with
clipped eigenvalues, non-monotone L1 merit line search, primal warm start) and cuts the cost of
each iteration: one CasADi evaluation of every derivative through a preallocated buffer (no DM
conversions), the QP solved by DAQP's dual active-set method in a workspace allocated once and
warm-started from the previous active set, and the eigen-clip applied only to the Hessian's
dense blocks. It is generic in the NLP: any cost or constraint added to ``leader_nlp`` is
picked up without changes here.

The merit differs from ``sqpmethod``'s where the leader's problem needs it. Its rows live on
scales thousands apart (the epigraph rows in kW with multipliers of 0.08 mL/kW, acceleration
rows with multipliers up to 1e4 mL per m/s^2 where the engine's power limit binds and a gap
bound is softened), so each row has its own penalty, at least its multiplier (one penalty, the
largest multiplier, priced the epigraph rows' second-order error so high that the line search
stalled); the penalties of violated rows rise further when the step would not descend
(Nocedal & Wright, eq. 18.36); steps below the QP's own accuracy are taken whole; and the
slacks, which the Lagrangian is linear in, get a curvature of 1e-2 instead of 1e-6 (DAQP
recovers the primal from the dual: 1e3 / 1e-6 amplified round-off to 1e-7 m of slack).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import daqp
import numpy as np
from scipy.linalg.lapack import dsyevd
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from controllers.daqp_kernel import DAQP_INFINITY, daqp_solved


@dataclass(frozen=True)
class SqpSettings:
    """Tolerances and limits of :class:`DaqpSqp`, in the NLP's own units."""

    max_iterations: int = 50
    """SQP iterations (QP solves) per call [-]."""
    real_time_iterations: int | None = None
    """None: every call iterates to convergence. k >= 1: once a call has converged, each later
    call stops after k iterations and accepts its iterate, as the real-time iteration does
    (Diehl, Bock & Schloeder 2005; acados's RTI): a control instant's problem is the previous
    one shifted by a period, so the shifted solution is close to its solution and each call's
    iterations continue from where the last one stopped. After a reset (a new trip, a failed
    QP) the next call iterates to convergence again [-]."""
    tol_primal: float = 1e-4
    """Largest constraint violation at a solution (kW, m, m/s, m/s^2) [-]."""
    tol_dual: float = 1e-4
    """Largest entry of the Lagrangian's gradient at a solution (mL per unit of x) [-]."""
    tol_step: float = 1e-9
    """A QP step this small (infinity norm) at a feasible iterate is a KKT point [-]."""
    tiny_step: float = 1e-6
    """A QP step this small (infinity norm) is taken whole, without a line search [-]."""
    hessian_margin: float = 1e-6
    """Smallest eigenvalue of the convexified Hessian's dense blocks (eigen-clip) [-]."""
    diagonal_curvature: float = 1e-6
    """Smallest curvature of the variables outside the dense blocks that the Lagrangian is
    not linear in (the epigraph variables) [-]."""
    linear_curvature: float = 1e-2
    """Curvature given to the variables the Lagrangian is linear in (the slacks), which DAQP
    needs positive [-]."""
    armijo: float = 1e-4
    """Sufficient-decrease factor of the L1 merit line search [-]."""
    max_line_search: int = 10
    """Step halvings before a step is taken as it is [-]."""
    merit_memory: int = 4
    """Non-monotone line search: a step must beat the largest of the last this many merit
    values [-] (as ``sqpmethod``'s ``merit_memory``)."""
    penalty_margin: float = 1.01
    """The merit's penalty of each constraint row stays at least this times its multiplier
    [-]."""
    penalty_descent: float = 0.1
    """The penalties also exceed the QP model's cost of the step by this fraction of
    themselves, so that every step descends on the merit [-] (rho of Nocedal & Wright's
    eq. 18.36)."""
    compile_functions: bool = True
    """Compile the CasADi functions to C (cached, see :func:`compiled`); False: the SX virtual
    machine."""

    def __post_init__(self) -> None:
        for name in ("max_iterations", "max_line_search", "merit_memory"):
            if getattr(self, name) < 1:
                raise ValueError(f"SqpSettings.{name} must be >= 1")
        if self.real_time_iterations is not None and self.real_time_iterations < 1:
            raise ValueError("SqpSettings.real_time_iterations must be None or >= 1")
        for name in (
            "tol_primal",
            "tol_dual",
            "tol_step",
            "tiny_step",
            "hessian_margin",
            "diagonal_curvature",
            "linear_curvature",
            "armijo",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"SqpSettings.{name} must be > 0")
        if not self.penalty_margin >= 1:
            raise ValueError("SqpSettings.penalty_margin must be >= 1")
        if not 0 < self.penalty_descent < 1:
            raise ValueError("SqpSettings.penalty_descent must be in (0, 1)")


def _source_of_this_module() -> str | None:
    """This module's code (it derives the SQP's functions from the NLP), None if unreadable."""
    try:
        return Path(__file__).read_text(encoding="utf-8")
    except OSError:  # pragma: no cover - installed without sources
        return None


_THIS_SOURCE = _source_of_this_module()


def compile_cache_dir() -> Path:
    """Where compiled CasADi functions are kept: $SUMO_PLATOON_CACHE, else the user cache."""
    if "SUMO_PLATOON_CACHE" in os.environ:
        return Path(os.environ["SUMO_PLATOON_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "sumo-platoon" / "casadi"


def _c_compiler() -> str | None:
    """The C compiler that builds the libraries (``$CC``, else ``cc``), None without one."""
    return shutil.which(os.environ.get("CC", "cc"))


def cached_library(name: str, made_from: str, compiler: str) -> Path:
    """Where the library of the function ``name`` made from ``made_from`` is cached."""
    key = "\n".join([name, made_from, ca.CasadiMeta.version(), compiler])
    digest = hashlib.sha256(key.encode()).hexdigest()[:20]
    return compile_cache_dir() / f"{name}_{digest}.so"


class CompileFallbackWarning(RuntimeWarning):
    """A CasADi function runs interpreted, about 10x slower: no C compiler, or compiling failed
    (``compiled``)."""


_INTERPRETED: set[str] = set()
"""The functions ``compiled`` returned interpreted in this process, by name."""


def interpreted_functions() -> tuple[str, ...]:
    """The functions that were to be compiled and run interpreted instead, in this process."""
    return tuple(sorted(_INTERPRETED))


def functions_compiled() -> bool:
    """True unless a function that was to be compiled runs interpreted (this process): what
    summary.json's ``compiled_functions`` says."""
    return not _INTERPRETED


def _interpreted(function: ca.Function, why: str) -> ca.Function:
    """``function`` as it is, counted and warned about (once per process and message)."""
    _INTERPRETED.add(function.name())
    warnings.warn(
        f"{why}: CasADi functions run interpreted, about 10x slower (the same numbers)",
        CompileFallbackWarning,
        stacklevel=3,
    )
    return function


def compiled(function: ca.Function, made_from: str | None = None) -> ca.Function:
    """``function`` as C code compiled to a shared library, else ``function`` itself.

    The SX virtual machine spends ~10x the time of the compiled code on the SQP's derivatives.
    Libraries are cached by a hash of what the function is made from, CasADi's version and the
    compiler, so each distinct problem is compiled once per machine (about a second). What it
    is made from is ``made_from`` when the caller says it (anything that determines the
    function: cheaper to serialize than derivatives), else the function's own serialized
    expression graph, which holds every number of the problem. Without a C compiler (``$CC``,
    else ``cc``), or if compiling fails, the function is returned as it is: slower, the same
    numbers, with a ``CompileFallbackWarning`` and ``functions_compiled()`` False from then on.
    """
    compiler = _c_compiler()
    if compiler is None:
        return _interpreted(function, f"no C compiler ({os.environ.get('CC', 'cc')!r} not found)")
    name = function.name()
    library = cached_library(
        name, function.serialize() if made_from is None else made_from, compiler
    )
    cache = library.parent
    if not library.exists():
        with tempfile.TemporaryDirectory() as tmp:
            source = Path(tmp) / f"{name}.c"
            generator = ca.CodeGenerator(f"{name}.c", {"with_header": False})
            generator.add(function)
            generator.generate(f"{tmp}/")
            try:
                cache.mkdir(parents=True, exist_ok=True)
                partial = Path(tmp) / "partial.so"
                subprocess.run(
                    [compiler, "-O2", "-fPIC", "-shared", str(source), "-o", str(partial)],
                    check=True,
                    capture_output=True,
                )
                shutil.move(partial, cache / f"{library.name}.{os.getpid()}")
                os.replace(cache / f"{library.name}.{os.getpid()}", library)  # atomic
            except (OSError, subprocess.CalledProcessError) as error:
                detail = getattr(error, "stderr", b"") or str(error).encode()
                first = detail.decode(errors="replace").strip().splitlines()[:1]
                return _interpreted(
                    function, f"compiling {name} with {compiler} failed ({''.join(first)})"
                )
    return ca.external(name, str(library))


class _Bound:
    """A CasADi Function evaluated in place: its inputs and outputs are numpy arrays that
    callers fill and read (no DM conversions). A matrix output of shape (r, c) is read as the
    C array of shape (c, r) CasADi writes column by column, so outputs declared transposed
    arrive row-major (as DAQP wants its matrices)."""

    def __init__(self, function: ca.Function, inputs: list[np.ndarray]) -> None:
        self._buffer, self._evaluate = function.buffer()
        self.inputs = inputs
        self.outputs = []
        for i, array in enumerate(inputs):
            if array.size != function.nnz_in(i) or not array.flags["C_CONTIGUOUS"]:
                raise ValueError(f"input {i} of {function.name()} has the wrong size")
            # casadi's stubs state the C API's size argument; Python's takes it from the buffer.
            self._buffer.set_arg(i, array.data)  # type: ignore[call-arg]
        for i in range(function.n_out()):
            rows, cols = function.size_out(i)
            out = np.zeros((cols, rows)) if cols > 1 else np.zeros(rows)
            self.outputs.append(out)
            self._buffer.set_res(i, out.data)  # type: ignore[call-arg]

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


def _block_slices(sizes) -> list[slice]:
    """Where each dense block sits in the permuted variables, from the number of diagonal
    variables (first) and the blocks' sizes."""
    offsets = np.cumsum(sizes)
    return [slice(int(a), int(b)) for a, b in zip(offsets[:-1], offsets[1:], strict=True)]


SQP_FUNCTIONS = (
    "sqp_curvature",
    "sqp_qp_data",
    "sqp_step",
    "sqp_merit",
    "sqp_structure",
)
"""The compiled functions of :class:`DaqpSqp`."""


def _made_from(fg: ca.Function, settings: SqpSettings) -> str | None:
    """What the SQP's functions are made from: the NLP, this module's code and the settings it
    uses (serialized in a fifteenth of the time of the derivatives); None without the code."""
    if _THIS_SOURCE is None:
        return None
    used = ("diagonal_curvature", "linear_curvature", "penalty_margin")
    return "\n".join(
        [
            fg.serialize(),
            _THIS_SOURCE,
            repr(DAQP_INFINITY),
            *(repr(getattr(settings, name)) for name in used),
        ]
    )


def _cached_functions(made_from: str) -> dict[str, ca.Function] | None:
    """The SQP's compiled functions from the cache, None unless all of them are there."""
    compiler = _c_compiler()
    if compiler is None:
        return None
    libraries = {name: cached_library(name, made_from, compiler) for name in SQP_FUNCTIONS}
    if not all(library.exists() for library in libraries.values()):
        return None
    return {name: ca.external(name, str(library)) for name, library in libraries.items()}


def _derived_functions(nlp: dict, fg: ca.Function, settings: SqpSettings) -> dict[str, ca.Function]:
    """The SQP's functions (SQP_FUNCTIONS) derived from the NLP (``fg``: its (x, p) -> (f, g))."""
    x, p, f, g = nlp["x"], nlp["p"], nlp["f"], nlp["g"]
    n, m = x.numel(), g.numel()
    margin = settings.diagonal_curvature
    lam_g = ca.SX.sym("lam_g", m)
    hessian = ca.hessian(f + ca.dot(lam_g, g), x)[0]
    diagonal, blocks = _hessian_structure(hessian.sparsity())
    # Internally x is permuted: the diagonal variables first (DAQP's simple bounds), then
    # each dense block.
    order = np.concatenate([diagonal, *blocks]).astype(int)
    nd = diagonal.size
    nb = n - nd
    block_slices = _block_slices([nd, *(b.size for b in blocks)])

    # Symbols in the permuted order.
    xp = ca.SX.sym("x", n)
    f_p, g_p = fg(xp[np.argsort(order).tolist()], p)
    lam_x = ca.SX.sym("lam_x", n)
    lbx, ubx = ca.SX.sym("lbx", n), ca.SX.sym("ubx", n)
    lbg, ubg = ca.SX.sym("lbg", m), ca.SX.sym("ubg", m)
    grad = ca.gradient(f_p, xp)
    jac = ca.jacobian(g_p, xp)
    hess_p = ca.hessian(f_p + ca.dot(lam_g, g_p), xp)[0]
    violation = ca.fmax(lbg - g_p, 0) + ca.fmax(g_p - ubg, 0)
    weights = ca.SX.sym("weights", m)  # the merit's penalty of each row
    # Blocks' transforms T (d_b = T z_b): a C array holding T, read column-major as T'.
    transforms_t = [
        ca.SX.sym(f"T{k}", sl.stop - sl.start, sl.stop - sl.start)
        for k, sl in enumerate(block_slices)
    ]
    columns, bound_rows, gradient = [jac[:, :nd]], [], [grad[:nd]]
    for sl, tt in zip(block_slices, transforms_t, strict=True):
        t = tt.T
        columns.append(jac[:, sl.start : sl.stop] @ t)
        gradient.append(t.T @ grad[sl.start : sl.stop])
        row = ca.SX(sl.stop - sl.start, n)
        row[:, sl.start : sl.stop] = t
        bound_rows.append(row)
    qp_matrix = ca.vertcat(ca.horzcat(*columns), *bound_rows)
    linear = np.array([not hess_p.has_nz(i, i) for i in range(nd)])
    floor = ca.DM(np.where(linear, settings.linear_curvature, margin))
    qp_curvature = ca.vertcat(ca.fmax(ca.diag(hess_p)[:nd], floor), ca.DM.ones(nb))
    # After each QP: its solution z and multipliers (DAQP's order: simple bounds, rows,
    # the blocks' bound rows) in x's terms, the merit's penalties (one per row, at least
    # the penalty margin times the row's multiplier) and the measures of the step.
    z_qp, lam_qp = ca.SX.sym("z", n), ca.SX.sym("lam", n + m)
    weights_before = ca.SX.sym("weights_before", m)
    violation_in, grad_in = ca.SX.sym("violation", m), ca.SX.sym("grad", n)
    qp_curvature_in = ca.SX.sym("qp_curvature", n)
    step = ca.vertcat(
        z_qp[:nd],
        *[
            tt.T @ z_qp[sl.start : sl.stop]
            for sl, tt in zip(block_slices, transforms_t, strict=True)
        ],
    )
    step_lam_g = lam_qp[nd : nd + m]
    step_weights = ca.fmax(weights_before, settings.penalty_margin * ca.fabs(step_lam_g))

    def clipped(bound):
        return ca.fmin(ca.fmax(bound, -DAQP_INFINITY), DAQP_INFINITY)

    qp_upper = clipped(ca.vertcat(ubx[:nd] - xp[:nd], ubg - g_p, ubx[nd:] - xp[nd:]))
    qp_lower = clipped(ca.vertcat(lbx[:nd] - xp[:nd], lbg - g_p, lbx[nd:] - xp[nd:]))
    functions = {
        # Hessian blocks, and the convergence measures of the point with its multipliers.
        "sqp_curvature": ca.Function(
            "sqp_curvature",
            [xp, p, lam_g, lam_x, lbg, ubg],
            [
                *[ca.densify(hess_p[sl, sl]) for sl in block_slices],
                ca.mmax(violation),
                ca.mmax(ca.fabs(grad + jac.T @ lam_g + lam_x)),
            ],
        ),
        # The QP in DAQP's layout (matrices transposed: DAQP reads rows), and the merit.
        "sqp_qp_data": ca.Function(
            "sqp_qp_data",
            [xp, p, *transforms_t, lbx, ubx, lbg, ubg],
            [
                ca.densify(ca.diag(qp_curvature)),
                ca.densify(ca.vertcat(*gradient)),
                ca.densify(qp_matrix.T),
                qp_upper,
                qp_lower,
                f_p,
                violation,
                ca.densify(grad),
                ca.densify(qp_curvature),
            ],
        ),
        "sqp_step": ca.Function(
            "sqp_step",
            [
                z_qp,
                lam_qp,
                *transforms_t,
                weights_before,
                violation_in,
                grad_in,
                qp_curvature_in,
            ],
            [
                step,
                step_lam_g,
                ca.vertcat(lam_qp[:nd], lam_qp[nd + m :]),
                step_weights,
                ca.dot(step_weights, violation_in),
                ca.dot(grad_in, step),
                ca.dot(z_qp, qp_curvature_in * z_qp),
                ca.mmax(ca.fabs(step)),
            ],
        ),
        "sqp_merit": ca.Function(
            "sqp_merit", [xp, p, lbg, ubg, weights], [f_p, ca.dot(weights, violation), g_p]
        ),
        # The permutation and the blocks, so that a cached library needs no derivation.
        "sqp_structure": ca.Function(
            "sqp_structure",
            [],
            [ca.DM(order), ca.DM([nd, *(sl.stop - sl.start for sl in block_slices)])],
        ),
    }
    return functions


class DaqpSqp:
    """SQP on ``min f(x, p) s.t. lbx <= x <= ubx, lbg <= g(x, p) <= ubg`` with DAQP QPs.

    Built once from a CasADi NLP ``{"x", "p", "f", "g"}`` (SX); :meth:`solve` is called at every
    control instant with the parameters, the bounds and a primal guess.

    Each QP is handed to DAQP with a diagonal Hessian, which DAQP factors in O(n) instead of
    O(n^3): the variables of each dense Hessian block are replaced by z = Lambda^(1/2) V' d,
    where V Lambda V' is the block's clipped eigendecomposition (the eigen-clip), and their
    bounds become general constraint rows. Everything but the eigendecomposition (the
    derivatives, the QP's data in DAQP's layout, the merit and the convergence measures) is
    one compiled CasADi function per purpose, evaluated in place: Python only moves vectors.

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
        fg = ca.Function("fg", [x, p], [f, g])
        functions = None
        made_from = _made_from(fg, self.settings) if self.settings.compile_functions else None
        if made_from is not None:
            functions = _cached_functions(made_from)
        if functions is None:
            functions = _derived_functions(nlp, fg, self.settings)
            if self.settings.compile_functions:
                functions = {
                    name: compiled(function, made_from) for name, function in functions.items()
                }
        order, sizes = (
            np.asarray(v, dtype=float).ravel().astype(int)
            for v in functions["sqp_structure"].call([])
        )
        self._order = order
        self._block_slices = _block_slices(sizes)

        # Shared input arrays (filled in place), then the bound functions.
        self._x, self._p = np.zeros(n), np.zeros(p.numel())
        self._lam_g, self._lam_x = np.zeros(m), np.zeros(n)
        self._lbx, self._ubx = np.zeros(n), np.zeros(n)
        self._lbg, self._ubg = np.zeros(m), np.zeros(m)
        self._transforms_t = [np.eye(sl.stop - sl.start) for sl in self._block_slices]
        self._trial = np.zeros(n)
        self._z, self._lam_qp = np.zeros(n), np.zeros(n + m)
        self._weights_before = np.zeros(m)
        self._curvature = _Bound(
            functions["sqp_curvature"],
            [self._x, self._p, self._lam_g, self._lam_x, self._lbg, self._ubg],
        )
        self._qp_data = _Bound(
            functions["sqp_qp_data"],
            [self._x, self._p, *self._transforms_t, self._lbx, self._ubx, self._lbg, self._ubg],
        )
        qp_outputs = self._qp_data.outputs
        self._step = _Bound(
            functions["sqp_step"],
            [
                self._z,
                self._lam_qp,
                *self._transforms_t,
                self._weights_before,
                qp_outputs[6],
                qp_outputs[7],
                qp_outputs[8],
            ],
        )
        self._weights = self._step.outputs[3]  # the penalties the line search uses
        self._merit = _Bound(
            functions["sqp_merit"], [self._trial, self._p, self._lbg, self._ubg, self._weights]
        )
        self._qp = daqp.Model()
        self._qp_ready = False
        self._converged_before = False
        self.iterations = 0
        self.qp_iterations = 0
        self.return_status = ""

    def reset(self) -> None:
        """Forget the multipliers and the QP's active set (a new trip): the next call iterates
        to convergence, whatever ``real_time_iterations`` says."""
        self._lam_g[:] = 0.0
        self._lam_x[:] = 0.0
        self._qp = daqp.Model()
        self._qp_ready = False
        self._converged_before = False

    def _solve_qp(self) -> tuple[np.ndarray, np.ndarray, int, int]:
        H, c, A, upper, lower = self._qp_data.outputs[:5]
        if self._qp_ready:
            self._qp.update(H=H, f=c, A=A, bupper=upper, blower=lower)
        else:
            self._qp.setup(H, c, A, upper, lower)
            self._qp_ready = True
        z, _, exitflag, info = self._qp.solve()
        return z, info["lam"], exitflag, int(info["iterations"])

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
        belong to the new problem). With ``real_time_iterations`` set and a converged call
        before, ``converged`` means that each of its QPs solved (``return_status``
        "Real_Time_Iteration", unless it converged within them).
        """
        s = self.settings
        order = self._order
        x, lam_g, lam_x = self._x, self._lam_g, self._lam_x
        self._p[:] = p
        self._lbx[:], self._ubx[:] = lbx[order], ubx[order]
        self._lbg[:], self._ubg[:] = lbg, ubg
        np.maximum(np.asarray(x0, dtype=float)[order], self._lbx, out=x)
        np.minimum(x, self._ubx, out=x)  # np.clip costs twice as much on short arrays
        curvature, qp_data, merit, after_qp = (
            self._curvature,
            self._qp_data,
            self._merit,
            self._step,
        )
        *blocks, primal, dual = curvature.outputs
        f_now, violation_now = qp_data.outputs[5], qp_data.outputs[6]
        step, lam_g_qp, lam_x_qp, weights, penalty_now, gradient_step, curvature_of_step, size = (
            after_qp.outputs
        )
        self._weights_before[:] = 0.0
        history: list[float] = []
        merit_at_x = False  # the merit's outputs were evaluated at x
        self.iterations = self.qp_iterations = 0
        self.return_status = "Maximum_Iterations_Exceeded"
        converged = False
        real_time_limit = s.real_time_iterations if self._converged_before else None
        real_time = real_time_limit is not None
        limit = min(real_time_limit, s.max_iterations) if real_time_limit else s.max_iterations
        for iteration in range(limit):
            curvature()
            if iteration > 0 and primal[0] <= s.tol_primal and dual[0] <= s.tol_dual:
                converged = True
                self.return_status = "Solve_Succeeded"
                break
            for block, transform_t in zip(blocks, self._transforms_t, strict=True):
                # LAPACK's dsyevd, as np.linalg.eigh calls it (the same numbers) at a third of
                # the time of numpy's wrapper.
                values, vectors, info = dsyevd(block, lower=1)
                if info != 0:
                    raise np.linalg.LinAlgError(f"dsyevd did not converge (info {info})")
                # T = V diag(1/sqrt(clipped values)), read by CasADi as tt = T' (_Bound).
                np.divide(vectors, np.sqrt(np.maximum(values, s.hessian_margin)), out=transform_t)
            qp_data()
            z, lam, exitflag, qp_iterations = self._solve_qp()
            self.iterations += 1
            self.qp_iterations += qp_iterations
            if not daqp_solved(exitflag):
                self.return_status = f"QP_Failed_{exitflag}"
                self.reset()
                break
            self._z[:], self._lam_qp[:] = z, lam
            # One penalty per row, at least its multiplier: a single one (the largest multiplier,
            # of an acceleration row in mL per m/s^2) would price the epigraph rows' second-order
            # error in kW thousands of times above their multipliers (mL per kW) and stall the
            # line search (the Maratos effect) wherever a bound binds.
            after_qp()
            step_size = float(size[0])
            if step_size <= s.tol_step:
                lam_g[:], lam_x[:] = lam_g_qp, lam_x_qp
                if primal[0] <= s.tol_primal:
                    converged = True
                    self.return_status = "Search_Direction_Becomes_Too_Small"
                    break
            penalty = float(penalty_now[0])
            # The step must descend on the merit even where the QP's multipliers are off by
            # round-off (Nocedal & Wright, eq. 18.36): raise the violated rows' penalties
            # until the penalty exceeds the model's cost of the step.
            model_cost = float(gradient_step[0]) + 0.5 * float(curvature_of_step[0])
            wanted = model_cost / (1.0 - s.penalty_descent)
            if wanted > penalty and primal[0] > 0.0:
                weights[violation_now > 0] += (wanted - penalty) / float(violation_now.sum())
                penalty = float(weights @ violation_now)
                history.clear()  # merits under other penalties do not compare
            history.append(float(f_now[0]) + penalty)
            reference = max(history[-s.merit_memory :])
            slope = min(float(gradient_step[0]) - penalty, 0.0)
            alpha = 1.0
            np.add(x, step, out=self._trial)
            merit_at_x = False
            for _ in range(s.max_line_search):
                if step_size <= s.tiny_step:
                    # Below the QP's own accuracy (its rows hold to ~1e-9, which the penalties
                    # price above the step's gain): no line search, the multipliers taken whole.
                    break
                merit()
                trial = float(merit.outputs[0][0]) + float(merit.outputs[1][0])
                if trial <= reference + s.armijo * alpha * slope:
                    merit_at_x = True  # the trial point becomes x
                    break
                alpha *= 0.5
                np.multiply(step, alpha, out=self._trial)
                self._trial += x
            x[:] = self._trial
            if alpha == 1.0:
                lam_g[:], lam_x[:] = lam_g_qp, lam_x_qp
            else:
                lam_g += alpha * (lam_g_qp - lam_g)
                lam_x += alpha * (lam_x_qp - lam_x)
            self._weights_before[:] = weights
        else:
            if real_time:  # every QP solved: the real-time iteration's iterate
                converged = True
                self.return_status = "Real_Time_Iteration"
        self._converged_before = converged
        if not merit_at_x:
            merit.inputs[0][:] = x
            merit()
        solution = np.empty(self.n_x)
        solution[order] = x
        return solution, float(merit.outputs[0][0]), merit.outputs[2].copy(), converged
