"""The Eco-NMPC problem of eq. 14 in multiple-shooting form, for structure-exploiting solvers.

FATROP and HPIPM (through ``sqpmethod``) need an optimal-control structure: the decision
vector ordered by stage, ``[x_0, w_0, x_1, w_1, ..., x_{N-1}, w_{N-1}, x_N]`` with states
``x_k = [d, v, a]`` and stage variables ``w_k = [u_k, s_k, eps_d_k, eps_v_k]``, and the
constraints of stage k, on ``(x_k, w_k)`` only, after its gap-closing rows
``x_{k+1} = A x_k + B u_k + D v_pred_k`` (eq. 6). Stage k's path constraints bound the state
it leads to, ``A x_k + B u_k + D v_pred_k``, which is why ``w_k`` carries the epigraph variable
and the slacks of step k+1.

The cost is the condensed NLP's own (``leader_nlp`` costs only inputs, epigraph variables and
slacks); the path constraints repeat ``leader_nlp``'s rows, in the same order. The wrapper
maps bounds, guesses and solutions between the two forms, so that the controller sees the
condensed problem either way. tests/controllers/test_leader_solvers.py checks that both forms
have the same solutions.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from controllers.dynamics import LinearModel
from controllers.fuel import tractive_power_kw
from controllers.params import EcoNmpcParams, FuelParams

N_STATES = 3
N_STAGE = 4
"""Stage variables: u, the epigraph variable s, the gap slack and the speed slack."""
N_ROWS = 6
"""Path rows per stage, as ``leader_nlp``'s blocks: s - P, gap - h v + eps_d, gap - (h + h_b) v -
eps_d,
v + eps_v, v - eps_v, a; a seventh, the safe gap, where the plans keep it (``SAFE_GAP_ROW``)."""
SAFE_GAP_ROW = N_ROWS
"""Index of the safe-gap row block: gap - rho v - v^2 / (2 b_f) + v_l^2 / (2 b_l) + eps_d,
at least the standstill gap (``controllers.safety``)."""


def path_rows(
    power_slack,
    power,
    gap,
    speed,
    accel,
    time_gap,
    gap_slack,
    speed_slack,
    safe_gap=None,
    band_time_gap=0.0,
):
    """The path rows, in their order, for one stage (scalars) or all stages at once (vectors,
    each row a block): the one definition both forms of the problem use. ``safe_gap`` is
    ``(rho, 1 / (2 b_f), v_l^2 / (2 b_l))`` of the safe-gap row (None: no such row); the gap's
    slack softens it as it softens the band's lower bound. ``band_time_gap`` [s] widens the
    band's upper bound with the speed (``EcoNmpcParams.band_time_gap_s``)."""
    policy_gap = gap - time_gap * speed
    upper_gap = policy_gap - band_time_gap * speed if band_time_gap else policy_gap
    rows = [
        power_slack - power,
        policy_gap + gap_slack,
        upper_gap - gap_slack,
        speed + speed_slack,
        speed - speed_slack,
        accel,
    ]
    if safe_gap is not None:
        delay, half_inverse_decel, leader_stop = safe_gap
        rows.append(
            gap - delay * speed - half_inverse_decel * speed * speed + leader_stop + gap_slack
        )
    return ca.vertcat(*rows)


def leader_ocp(
    condensed: dict, params: EcoNmpcParams, fuel: FuelParams, model: LinearModel
) -> tuple[dict, np.ndarray]:
    """The multiple-shooting NLP ``{"x", "p", "f", "g"}`` and which of its rows are equalities.

    ``p`` is the condensed NLP's: ``[x0 (3), v_pred (N), h, grade (N)]``, then, with the
    safe-gap rows, ``[rho, 1 / (2 b_f), v_l^2 / (2 b_l) (N)]``.
    """
    N = params.horizon_steps
    p = condensed["p"]
    x0, predecessor_speed = p[:3], p[3 : 3 + N]
    time_gap, grade = p[3 + N], p[4 + N : 4 + 2 * N]
    safe_rows = p.shape[0] > 4 + 2 * N
    n_rows = N_ROWS + 1 if safe_rows else N_ROWS
    A, B, D = (ca.DM(m) for m in (model.A, model.B, model.D))
    states = [ca.SX.sym(f"x_{k}", N_STATES) for k in range(N + 1)]
    stages = [ca.SX.sym(f"w_{k}", N_STAGE) for k in range(N)]
    decision, rows, equality = [], [], []
    for k in range(N):
        x, w = states[k], stages[k]
        u, s, gap_slack, speed_slack = w[0], w[1], w[2], w[3]
        following = A @ x + B * u + D * predecessor_speed[k]
        gap, speed, accel = following[0], following[1], following[2]
        power = tractive_power_kw(speed, accel, fuel.nominal_drag_coeff, grade[k], fuel)
        decision += [x, w]
        rows.append(states[k + 1] - following)
        equality += [True] * N_STATES
        if k == 0:
            rows.append(x - x0)
            equality += [True] * N_STATES
        safe = (p[4 + 2 * N], p[5 + 2 * N], p[6 + 2 * N + k]) if safe_rows else None
        rows.append(
            path_rows(
                s,
                power,
                gap,
                speed,
                accel,
                time_gap,
                gap_slack,
                speed_slack,
                safe,
                params.band_time_gap_s,
            )
        )
        equality += [False] * n_rows
    decision.append(states[N])
    u = ca.vertcat(*[w[0] for w in stages])
    s = ca.vertcat(*[w[1] for w in stages])
    gap_slack = ca.vertcat(*[w[2] for w in stages])
    speed_slack = ca.vertcat(*[w[3] for w in stages])
    cost = ca.Function("cost", [condensed["x"], p], [condensed["f"]])
    nlp = {
        "x": ca.vertcat(*decision),
        "p": p,
        "f": cost(ca.vertcat(u, s, gap_slack, speed_slack), p),
        "g": ca.vertcat(*rows),
    }
    return nlp, np.array(equality)


class OcpLayout:
    """Index maps between the condensed and the multiple-shooting forms."""

    def __init__(self, horizon_steps: int, model: LinearModel, n_rows: int = N_ROWS) -> None:
        N = self.N = horizon_steps
        stride = N_STATES + N_STAGE
        self.n_x = stride * N + N_STATES
        self.model = model
        # Multiple-shooting index of condensed variable j * N + k (block j of stage k).
        self.stage_index = np.array(
            [k * stride + N_STATES + j for j in range(N_STAGE) for k in range(N)]
        )
        self.state_index = np.array(
            [k * stride + i for k in range(N + 1) for i in range(N_STATES)]
        ).reshape(N + 1, N_STATES)
        rows_per_stage = N_STATES + n_rows
        # Row of condensed constraint j * N + k: stage k's path row j (stage 0 has 3 more).
        # Stage 0 holds 12 rows (gap closing, x_0 = x0, path), stage k > 0 nine from 9k + 3
        # (one more each with the safe-gap row).
        self.path_rows = np.array(
            [k * rows_per_stage + 2 * N_STATES + j for j in range(n_rows) for k in range(N)]
        )
        self.n_g = N * rows_per_stage + N_STATES
        self.equality_rows = np.setdiff1d(np.arange(self.n_g), self.path_rows)

    def bounds(self, lbx, ubx, lbg, ubg) -> dict:
        """Multiple-shooting bounds from condensed ones (states free, gaps closed)."""
        out_lbx, out_ubx = np.full(self.n_x, -np.inf), np.full(self.n_x, np.inf)
        out_lbx[self.stage_index], out_ubx[self.stage_index] = lbx, ubx
        out_lbg, out_ubg = np.zeros(self.n_g), np.zeros(self.n_g)
        out_lbg[self.path_rows], out_ubg[self.path_rows] = lbg, ubg
        return {"lbx": out_lbx, "ubx": out_ubx, "lbg": out_lbg, "ubg": out_ubg}

    def guess(self, condensed_x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """A multiple-shooting guess: the condensed one and the states it leads to."""
        N, m = self.N, self.model
        out = np.zeros(self.n_x)
        out[self.stage_index] = condensed_x
        x = np.asarray(p[:3], dtype=float)
        out[self.state_index[0]] = x
        for k in range(N):
            x = m.A @ x + m.B[:, 0] * condensed_x[k] + m.D[:, 0] * p[3 + k]
            out[self.state_index[k + 1]] = x
        return out
