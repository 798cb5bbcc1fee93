"""The Eco-NMPC leader's NLP solvers, by name (``EcoNmpcParams.solver``).

Every solver is built once from the condensed NLP of ``leader_nlp`` and then called like a
CasADi ``nlpsol`` Function: ``solver(p=..., lbx=..., ubx=..., lbg=..., ubg=..., x0=...)``
returns ``{"x", "f", "g"}`` and ``solver.stats()`` the status of the last call. The bounds go
through ``solver.bounds(...)`` once whenever they change, so that each solver receives them in
the form it reads fastest. benchmarks/leader_solvers.py compares them in closed loop.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from controllers.dynamics import LinearModel, PredictionMatrices
from controllers.interface import SOLVED_BY_COLD_RETRY, SOLVED_BY_IPOPT, SOLVED_BY_PRIMARY
from controllers.leader_ocp import OcpLayout, leader_ocp
from controllers.leader_sqp import DaqpSqp, SqpSettings
from controllers.params import LEADER_SOLVERS, EcoNmpcParams, FuelParams

SQP_OPTIONS = {
    # An active-set QP solver for these small dense QPs (qrqp and OSQP stall on them).
    "qpsol": "qpoases",
    "qpsol_options": {"printLevel": "none", "error_on_fail": False},
    "print_header": False,
    "print_iteration": False,
    "print_status": False,
    "print_time": False,
    "error_on_fail": False,
    # The exact Lagrangian Hessian is indefinite (the a*v term of P): clip its eigenvalues.
    "convexify_strategy": "eigen-clip",
    # The eigendecomposition's QR sweeps (default 50) run out on badly scaled Hessians (power
    # limit or a far-behind leader active): sqpmethod then stops without a status (CasADi
    # issue #2973), which the stats showed as the previous call's "Solve_Succeeded".
    "max_iter_eig": 10000,
    # Tolerances in the problem's units (kW, m, m/s and mL): the closed-loop fuel over US06 is
    # the same to 1e-5 L as with 1e-7, in fewer iterations (benchmarks/run_benchmarks.py).
    "tol_pr": 1e-4,
    "tol_du": 1e-4,
}
"""CasADi ``sqpmethod`` with qpOASES (``"sqpmethod"``); the other QP solvers replace
``qpsol`` and ``qpsol_options``."""

IPOPT_OPTIONS = {
    "print_time": False,
    "error_on_fail": False,
    "ipopt": {
        "print_level": 0,
        "sb": "yes",
        "tol": 1e-10,
        "acceptable_tol": 1e-9,
        "max_iter": 3000,
    },
}
"""Tightly converged IPOPT: the reference the other solvers are compared with."""

ABORTED = "Aborted_Without_Status"
"""``return_status`` of a CasADi solver that stopped without setting one (sqpmethod when an
internal step fails): CasADi's own stats would show an earlier call's status."""

_QUIET = {"error_on_fail": False}
QP_SOLVER_OPTIONS: dict[str, dict] = {
    "qrqp": {**_QUIET, "print_iter": False, "print_header": False, "print_info": False},
    "osqp": {
        **_QUIET,
        "osqp": {"verbose": False, "eps_abs": 1e-9, "eps_rel": 1e-9, "polish": True},
        "warm_start_primal": True,
    },
    "daqp": _QUIET,
}
"""``qpsol_options`` of the ``sqpmethod-<qp solver>`` variants."""


def indefinite_qp_options(options: dict) -> dict:
    """SQP options for the exact, indefinite Hessian (``EcoNmpcParams.indefinite_qp``): no
    convexification; qpOASES keeps the reduced Hessian positive definite on its working set
    (inertia correction)."""
    out = {k: v for k, v in options.items() if k != "convexify_strategy"}
    out["qpsol_options"] = {**options.get("qpsol_options", {}), "hessian_type": "indef"}
    return out


@contextlib.contextmanager
def stdout_silenced() -> Iterator[None]:
    """Silence file descriptor 1: qpOASES prints a licence banner from C++ when it first runs."""
    sys.stdout.flush()
    libc = ctypes.CDLL(None)
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), 1)
            yield
            libc.fflush(None)  # the banner sits in C's stdio buffer until flushed
    finally:
        os.dup2(saved, 1)
        os.close(saved)


class CasadiLeaderSolver:
    """A CasADi ``nlpsol`` (sqpmethod, IPOPT, FATROP, ...) behind the common interface."""

    def __init__(
        self, plugin: str, nlp: dict, options: dict, rebuild_on_reset: bool = False
    ) -> None:
        self.plugin = plugin
        self._nlp, self._options = nlp, options
        self._rebuild_on_reset = rebuild_on_reset
        self._build()

    def _build(self) -> None:
        with stdout_silenced():
            self._function = ca.nlpsol("eco_nmpc", self.plugin, self._nlp, self._options)
        self._fresh = True  # its first call instantiates qpOASES, which prints a banner

    def bounds(self, lbx, ubx, lbg, ubg) -> dict:
        """The bounds as DMs: built once, not converted at every call."""
        return {"lbx": ca.DM(lbx), "ubx": ca.DM(ubx), "lbg": ca.DM(lbg), "ubg": ca.DM(ubg)}

    def __call__(self, **arguments) -> dict:
        if self._fresh:
            self._fresh = False
            with stdout_silenced():
                return self._function(**arguments)
        return self._function(**arguments)

    def stats(self) -> dict:
        try:
            stats = dict(self._function.stats())
        except RuntimeError:  # CasADi stopped before it set any status
            return {"success": False, "return_status": ABORTED, "iter_count": 0}
        if not stats.get("success") and stats.get("return_status") == "Solve_Succeeded":
            # A status left from an earlier call: this one stopped before it set its own.
            stats["return_status"] = ABORTED
        return stats

    def lagrangian_gradient(self, result: dict, parameters: np.ndarray) -> np.ndarray:
        """Gradient of the Lagrangian in x at a result's point and multipliers."""
        gradient = self._function.get_function("nlp_grad")(
            result["x"], parameters, 1.0, result["lam_g"]
        )[2]
        return np.asarray(gradient).ravel() + np.asarray(result["lam_x"]).ravel()

    def reset(self) -> None:
        """Forget the hot-start data when asked to (``rebuild_on_reset``, ~0.1 s): with the
        indefinite Hessian a failed qpOASES keeps failing from its working set. Otherwise
        nothing: a reset is reproducible to round-off."""
        if self._rebuild_on_reset and not self._fresh:
            self._build()


class DaqpLeaderSolver:
    """:class:`~controllers.leader_sqp.DaqpSqp` behind the common interface, with two fallbacks
    inside the call.

    When the SQP does not converge it runs again from a cold start (no multipliers, no active
    set: those of the previous problem shape its first Hessian and QP), and when that does not
    converge either, the backup (IPOPT) solves the problem from the same guess. ``stats()``
    says which one answered (``"solved_by"``, ``Command.solved_by``'s values
    ``SOLVED_BY_PRIMARY``, ``SOLVED_BY_COLD_RETRY``, ``SOLVED_BY_IPOPT``); the runs count them
    per truck (``solver_faults.SolverTally``), benchmarks/leader_solvers.py per solver.

    ``build_backup`` builds the backup when it is first needed: IPOPT's set-up (about 10 ms)
    takes as long as building the rest of the leader from the compile cache, and most runs
    never call it.
    """

    def __init__(
        self,
        nlp: dict,
        settings: SqpSettings,
        build_backup: Callable[[], LeaderSolver] | None = None,
    ) -> None:
        self._sqp = DaqpSqp(nlp, settings)
        self._build_backup = build_backup
        self._backup: LeaderSolver | None = None
        self._stats: dict = {}

    def bounds(self, lbx, ubx, lbg, ubg) -> dict:
        as_array = np.array  # copies: the caller edits its arrays in place
        return {
            "lbx": as_array(lbx),
            "ubx": as_array(ubx),
            "lbg": as_array(lbg),
            "ubg": as_array(ubg),
        }

    def __call__(self, *, p, lbx, ubx, lbg, ubg, x0) -> dict:
        sqp = self._sqp
        x0 = np.asarray(x0, dtype=float).ravel()
        p = np.asarray(p, dtype=float).ravel()
        stats: dict[str, Any] = {"iter_count": 0, "qp_iterations": 0}
        for solved_by in (SOLVED_BY_PRIMARY, SOLVED_BY_COLD_RETRY):
            if solved_by == SOLVED_BY_COLD_RETRY:
                sqp.reset()
            x, f, g, converged = sqp.solve(x0, p, lbx, ubx, lbg, ubg)
            stats["iter_count"] += sqp.iterations
            stats["qp_iterations"] += sqp.qp_iterations
            stats.update(success=converged, return_status=sqp.return_status, solved_by=solved_by)
            if converged:
                break
        if not converged and self._build_backup is not None:
            sqp.reset()  # the next call starts cold: the SQP's multipliers are not a solution's
            if self._backup is None:
                self._backup = self._build_backup()
            backup = self._backup
            result = backup(p=p, x0=x0, **backup.bounds(lbx, ubx, lbg, ubg))
            backup_stats = backup.stats()
            x = np.asarray(result["x"]).ravel()
            f = float(result["f"])
            g = np.asarray(result["g"]).ravel()
            stats["iter_count"] += int(backup_stats.get("iter_count", 0))
            stats.update(
                success=bool(backup_stats["success"]),
                return_status=str(backup_stats.get("return_status", "")),
                solved_by=SOLVED_BY_IPOPT,
            )
        self._stats = stats
        return {"x": x, "f": f, "g": g}

    def stats(self) -> dict:
        return self._stats

    def reset(self) -> None:
        self._sqp.reset()


class OcpLeaderSolver(CasadiLeaderSolver):
    """A CasADi ``nlpsol`` on the multiple-shooting form (controllers/leader_ocp.py), seen
    through the condensed form: bounds, guesses and solutions are mapped both ways."""

    def __init__(self, plugin: str, problem: LeaderProblem, options: dict) -> None:
        if problem.params.tail_stages:
            raise ValueError(f"{plugin} on multiple shooting has no tail stages (eco-plus)")
        nlp, self.equality = leader_ocp(problem.nlp, problem.params, problem.fuel, problem.model)
        n_rows = problem.nlp["g"].shape[0] // problem.params.horizon_steps
        self.layout = OcpLayout(problem.params.horizon_steps, problem.model, n_rows)
        if options.pop("equality", None) is not None:
            options["equality"] = self.equality.tolist()
        super().__init__(plugin, nlp, options)

    def bounds(self, lbx, ubx, lbg, ubg) -> dict:
        return super().bounds(**self.layout.bounds(lbx, ubx, lbg, ubg))

    def __call__(self, **arguments: Any) -> dict:
        # p, x0 and the bounds (already mapped by bounds()); x0 maps to a multiple-shooting guess.
        p = np.asarray(arguments.pop("p"), dtype=float).ravel()
        guess = self.layout.guess(np.asarray(arguments.pop("x0"), dtype=float).ravel(), p)
        result = self._function(p=p, x0=guess, **arguments)
        x = np.asarray(result["x"]).ravel()
        g = np.asarray(result["g"]).ravel()
        return {
            "x": x[self.layout.stage_index],
            "f": float(result["f"]),
            "g": g[self.layout.path_rows],
        }

    def stats(self) -> dict:
        stats = super().stats()
        stats["return_status"] = str(stats.get("return_status", ""))
        return stats


LeaderSolver = CasadiLeaderSolver | DaqpLeaderSolver


@dataclass(frozen=True)
class LeaderProblem:
    """What a solver is built from: the condensed NLP and the models behind it."""

    nlp: dict
    """The condensed NLP of ``leader_nlp``."""
    params: EcoNmpcParams
    """Controller design (horizon, bounds, iteration cap)."""
    fuel: FuelParams
    """Fuel model of the cost."""
    model: LinearModel
    """The discrete leader model of eq. 6 (for formulations that keep the states)."""
    prediction: PredictionMatrices
    """The condensed prediction of ``model`` over the horizon."""


def _sqpmethod(qp_solver: str | None) -> Callable[[LeaderProblem], LeaderSolver]:
    def build(problem: LeaderProblem) -> LeaderSolver:
        options = {**SQP_OPTIONS, "max_iter": problem.params.max_sqp_iterations}
        indefinite = problem.params.indefinite_qp
        if qp_solver is not None:
            if indefinite:
                raise ValueError(f"indefinite_qp needs qpOASES, not {qp_solver}")
            options["qpsol"] = qp_solver
            options["qpsol_options"] = QP_SOLVER_OPTIONS[qp_solver]
        if indefinite:
            options = indefinite_qp_options(options)
        return CasadiLeaderSolver("sqpmethod", problem.nlp, options, rebuild_on_reset=indefinite)

    return build


def _sqpmethod_hpipm(problem: LeaderProblem) -> LeaderSolver:
    options = {
        **SQP_OPTIONS,
        "max_iter": problem.params.max_sqp_iterations,
        "qpsol": "hpipm",
        "qpsol_options": {**_QUIET, "hpipm": {"iter_max": 100}},
    }
    return OcpLeaderSolver("sqpmethod", problem, options)


FATROP_OPTIONS = {
    "structure_detection": "auto",
    "equality": True,  # replaced by the formulation's equality rows
    "print_time": False,
    "error_on_fail": False,
    "fatrop": {"print_level": 0, "tol": 1e-8},
}
"""FATROP (interior point, Riccati-based linear algebra) with its default tolerance."""


def _fatrop(problem: LeaderProblem) -> LeaderSolver:
    return OcpLeaderSolver("fatrop", problem, dict(FATROP_OPTIONS))


def _ipopt(problem: LeaderProblem) -> LeaderSolver:
    return CasadiLeaderSolver("ipopt", problem.nlp, IPOPT_OPTIONS)


def _sqp_daqp(real_time_iterations: int | None) -> Callable[[LeaderProblem], LeaderSolver]:
    def build(problem: LeaderProblem) -> LeaderSolver:
        settings = SqpSettings(
            max_iterations=problem.params.max_sqp_iterations,
            real_time_iterations=real_time_iterations,
        )
        return DaqpLeaderSolver(problem.nlp, settings, build_backup=lambda: _ipopt(problem))

    return build


@dataclass(frozen=True)
class SolverEntry:
    build: Callable[[LeaderProblem], LeaderSolver]
    """Builds the solver."""
    description: str
    """One line for tables and --help."""


SOLVERS: dict[str, SolverEntry] = {
    "sqp-daqp": SolverEntry(
        _sqp_daqp(None),
        "SQP of controllers/leader_sqp.py: exact Hessian, eigen-clip, DAQP, L1 merit with one "
        "penalty per row; cold retry, then IPOPT, when it does not converge",
    ),
    "sqp-daqp-rti": SolverEntry(
        _sqp_daqp(1),
        "sqp-daqp as a real-time iteration: one SQP iteration per control instant once a solve "
        "has converged; to convergence after a reset or a failed QP",
    ),
    "sqpmethod": SolverEntry(_sqpmethod(None), "CasADi sqpmethod, qpOASES, eigen-clip"),
    "sqpmethod-qrqp": SolverEntry(_sqpmethod("qrqp"), "CasADi sqpmethod, qrqp, eigen-clip"),
    "sqpmethod-osqp": SolverEntry(_sqpmethod("osqp"), "CasADi sqpmethod, OSQP, eigen-clip"),
    "sqpmethod-daqp": SolverEntry(_sqpmethod("daqp"), "CasADi sqpmethod, DAQP, eigen-clip"),
    "sqpmethod-hpipm": SolverEntry(
        _sqpmethod_hpipm, "CasADi sqpmethod, HPIPM, eigen-clip, multiple shooting"
    ),
    "fatrop": SolverEntry(_fatrop, "FATROP, tol 1e-8, multiple shooting"),
    "ipopt": SolverEntry(_ipopt, "IPOPT, tol 1e-10 (the reference)"),
}
"""Every leader solver by name; ``LEADER_SOLVERS`` in params.py lists the same names."""


def build_leader_solver(name: str, problem: LeaderProblem) -> LeaderSolver:
    """Build the solver ``name`` (a key of SOLVERS) for ``problem``."""
    if name not in SOLVERS:
        raise ValueError(f"unknown leader solver {name!r}; choose one of {', '.join(SOLVERS)}")
    return SOLVERS[name].build(problem)


if set(SOLVERS) != set(LEADER_SOLVERS):  # pragma: no cover - a programming error
    raise ImportError("controllers.leader_solvers.SOLVERS and params.LEADER_SOLVERS differ")
