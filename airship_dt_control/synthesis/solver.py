"""SQP on the landing problem: S(A) = 0 (eq. 12) and dI/dA + lambda^T dS/dA + nu^T C = 0
(eq. 13 with the actuator limits), solved by sequential quadratic programming.

Each iteration solves the QP subproblem

    min_d  1/2 d^T H d + dI/dA^T d
    s.t.   S + dS/dA d = 0,          lower <= C (A + d) <= upper,

with daqp (a dual active-set solver), C the actuator limits on the Bernstein
coefficients (:meth:`.program.ProgramLayout.limit_constraints`), so every iterate keeps
the limits. H approximates the Hessian of the Lagrangian: a cold start takes it by forward
differences of the exact gradient (:meth:`SQPSolver.lagrangian_hessian`, made positive
definite), every iteration corrects it by a damped BFGS update (Powell), and it is
carried from cycle to cycle like A itself; a proximal term damps the steps. The KKT residual of
an iterate is the stationarity ||dI/dA + J^T lambda + C^T nu||_inf with the QP's
multipliers, which is ||H d||_inf; an iterate is converged when it and ||S||_inf are
within their tolerances. A QP whose equality rows cannot be met within the limits is
solved again with S as an elastic (penalised) term. Steps are accepted on the l1 merit
function I + rho ||S||_1 with backtracking.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import daqp
import numpy as np
from numpy.typing import NDArray

from airship_sim.control import SolveStatus

from .config import SolverConfig
from .problem import ProblemEvaluation

__all__ = ["QPStep", "SQPSolver", "SolveResult", "damped_bfgs"]

FloatArray = NDArray[np.float64]
Constraints = tuple[FloatArray, FloatArray, FloatArray]


def damped_bfgs(b: FloatArray, s: FloatArray, y: FloatArray) -> FloatArray:
    """Powell's damped BFGS update of b with step s and gradient change y; b stays
    positive semi-definite. b itself when the step is too small to say anything."""
    bs = b @ s
    sbs = float(s @ bs)
    ss = float(s @ s)
    if ss < 1e-20:
        return b
    if sbs <= 1e-12 * ss:
        b = b + 1e-8 * np.eye(s.size)
        bs = b @ s
        sbs = float(s @ bs)
    sy = float(s @ y)
    theta = 1.0 if sy >= 0.2 * sbs else 0.8 * sbs / (sbs - sy)
    r = theta * y + (1.0 - theta) * bs
    sr = float(s @ r)
    if sr <= 1e-16:
        return b
    return b - np.outer(bs, bs) / sbs + np.outer(r, r) / sr


@dataclass
class QPStep:
    """The QP subproblem's answer: the step, the multipliers of S and of C, whether the
    equality rows held (else the elastic problem's step), and daqp's exit flag."""

    step: FloatArray
    lam: FloatArray
    nu: FloatArray
    exact: bool
    exitflag: int


@dataclass
class SolveResult:
    """A solve's end: the program A flown (the last accepted iterate), its evaluation,
    the status, the QP steps taken and the propagations made, ||S||_inf and the KKT
    residual at A, the Hessian approximation to carry to the next cycle."""

    a: FloatArray
    evaluation: ProblemEvaluation
    status: SolveStatus
    iterations: int
    evaluations: int
    constraint_norm: float
    optimality_norm: float
    correction: FloatArray


class SQPSolver:
    """The SQP of the module docstring with the settings of :class:`~.config.SolverConfig`."""

    def __init__(self, config: SolverConfig) -> None:
        self.config = config

    def qp_step(self, ev: ProblemEvaluation, hess: FloatArray, limits: Constraints,
                radius: FloatArray, gradient: FloatArray) -> QPStep:
        """Solve the QP subproblem at evaluation ``ev`` with the steps bounded by
        |d_j| <= radius_j (a trust region) and the cost gradient ``gradient``."""
        c_mat, lo, hi = limits
        n = ev.a.size
        c_mat = np.vstack([np.eye(n), c_mat])
        lo, hi = np.concatenate([-radius, lo]), np.concatenate([radius, hi])
        jac, s_vec, g = ev.constraint_jacobian, ev.constraints, gradient
        n_s = s_vec.size
        a_qp = np.vstack([jac, c_mat])
        bu = np.concatenate([-s_vec, hi])
        bl = np.concatenate([-s_vec, lo])
        big = 1e30
        bu, bl = np.minimum(bu, big), np.maximum(bl, -big)
        sense = np.concatenate([np.full(n_s, 5), np.zeros(lo.size)]).astype(np.int32)
        x, _, flag, info = daqp.solve(hess, g, a_qp, bu, bl, sense)
        if flag >= 1:
            lam = np.asarray(info["lam"], dtype=float)
            return QPStep(np.asarray(x, dtype=float), lam[:n_s], lam[n_s + n:], True,
                          int(flag))
        # elastic: 1/2 w |S + J d|^2 in place of the equality rows
        w = self.config.elastic_weight
        h_el = hess + w * jac.T @ jac
        g_el = g + w * jac.T @ s_vec
        x, _, flag, info = daqp.solve(h_el, g_el, c_mat, np.minimum(hi, big),
                                      np.maximum(lo, -big),
                                      np.zeros(lo.size, dtype=np.int32))
        if flag < 1:
            raise np.linalg.LinAlgError(f"QP subproblem failed (daqp exit flag {flag})")
        d = np.asarray(x, dtype=float)
        lam = w * (s_vec + jac @ d)
        return QPStep(d, lam, np.asarray(info["lam"], dtype=float)[n:], False, int(flag))

    def lagrangian_hessian(self, evaluate: Callable[[FloatArray], ProblemEvaluation],
                           ev: ProblemEvaluation, scale: FloatArray, step: float = 1e-5
                           ) -> tuple[FloatArray, int]:
        """The Hessian of L = I + lambda^T S at ``ev`` by forward differences of its exact
        gradient (lambda the least-squares multipliers), symmetrised, its eigenvalues
        floored to 1e-6 of the largest; and the number of evaluations it took."""
        jac, g = ev.constraint_jacobian, ev.cost_gradient
        lam = -np.linalg.lstsq(jac.T, g, rcond=None)[0]
        grad0 = g + jac.T @ lam
        n = ev.a.size
        hess = np.zeros((n, n))
        for j in range(n):
            da = np.zeros(n)
            da[j] = step * scale[j]
            ej = evaluate(ev.a + da)
            if not ej.ok:
                raise FloatingPointError(f"Hessian column {j}: {ej.message}")
            hess[:, j] = (ej.cost_gradient + ej.constraint_jacobian.T @ lam - grad0) / da[j]
        hess = 0.5 * (hess + hess.T)
        w, v = np.linalg.eigh(hess)
        floor = 1e-6 * max(float(np.max(np.abs(w))), 1e-12)
        return (v * np.maximum(w, floor)) @ v.T, n

    def solve(self, evaluate: Callable[[FloatArray], ProblemEvaluation], a0: FloatArray,
              limits: Callable[[FloatArray], Constraints], metric: FloatArray,
              correction: FloatArray, scale: FloatArray, *, max_iterations: int,
              max_evaluations: int = 1000, feasibility: bool = False, radius: float = 1.0
              ) -> SolveResult:
        """Iterate from A0 until converged, or ``max_iterations`` QP steps or
        ``max_evaluations`` propagations are spent (the cycle's budget, counted in
        propagations so that the same inputs give the same program on any machine). ``metric``: the
        proximal term's diagonal; ``correction``: the Hessian approximation of the
        Lagrangian to start from (updated by damped BFGS and returned);
        ``scale``: the size of each entry of A (the trust region's radius ``radius``
        is relative to it: it halves on a rejected step, doubles on a full one, at most
        its start). With ``feasibility`` the cost is left out: Newton steps of least
        metric norm onto S(A) = 0 (a cold start's first phase)."""
        cfg = self.config
        r_max = radius
        ev = evaluate(a0)
        n_eval = 1

        b = correction.copy()
        status = SolveStatus.MAX_ITERATIONS
        s_norm = opt = math.inf
        it = 0
        while True:
            if not ev.ok:
                status = SolveStatus.PROPAGATION_FAILED
                break
            hess = b + np.diag(metric)
            hess = 0.5 * (hess + hess.T)
            hess[np.diag_indices_from(hess)] += cfg.regularisation * max(
                float(np.max(np.diag(hess))), 1.0)
            grad = np.zeros(ev.a.size) if feasibility else ev.cost_gradient
            try:
                qp = self.qp_step(ev, hess, limits(ev.a), radius * scale, grad)
            except np.linalg.LinAlgError:
                status = SolveStatus.QP_INFEASIBLE
                break
            s_norm = float(np.max(np.abs(ev.constraints)))
            opt = float(np.max(np.abs(hess @ qp.step)))
            if s_norm <= cfg.constraint_tol and (feasibility or opt <= cfg.optimality_tol):
                status = SolveStatus.CONVERGED
                break
            if it >= max_iterations or n_eval >= max_evaluations:
                status = SolveStatus.MAX_ITERATIONS if qp.exact else SolveStatus.QP_INFEASIBLE
                break
            c_w = 0.0 if feasibility else 1.0
            rho = 2.0 * float(np.max(np.abs(qp.lam), initial=0.0)) + 1.0
            merit0 = c_w * ev.cost + rho * float(np.sum(np.abs(ev.constraints)))
            slope = c_w * float(ev.cost_gradient @ qp.step) - rho * float(
                np.sum(np.abs(ev.constraints)))
            alpha, trial = 1.0, ev
            accepted = False
            for _ in range(cfg.line_search_trials):
                trial = evaluate(ev.a + alpha * qp.step)
                n_eval += 1
                if trial.ok:
                    merit = c_w * trial.cost + rho * float(np.sum(np.abs(trial.constraints)))
                    # a decrease below the propagations' noise (their relative tolerance)
                    # cannot be tested: such a step is accepted if it does not grow S
                    noise = 1e-7 * (1.0 + abs(merit0))
                    small = -slope < noise and float(np.max(np.abs(trial.constraints))) \
                        <= max(float(np.max(np.abs(ev.constraints))), cfg.constraint_tol)
                    if small or merit <= merit0 + 1e-4 * alpha * min(slope, 0.0):
                        accepted = True
                        break
                alpha *= 0.5
                radius *= 0.5
                if n_eval >= max_evaluations:
                    break
            it += 1
            if not accepted:
                status = SolveStatus.LINE_SEARCH_FAILED
                break
            if alpha == 1.0:
                radius = min(2.0 * radius, r_max)
            s = alpha * qp.step
            lam_l = qp.lam
            grad_new = trial.cost_gradient + trial.constraint_jacobian.T @ lam_l
            grad_old = ev.cost_gradient + ev.constraint_jacobian.T @ lam_l
            if not feasibility:
                b = damped_bfgs(b, s, grad_new - grad_old)
            ev = trial
        return SolveResult(ev.a, ev, status, it, n_eval, s_norm, opt, b)
