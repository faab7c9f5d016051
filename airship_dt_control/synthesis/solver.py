"""SQP on the landing problem: S(A) = 0 (eq. 12) and dI/dA + lambda^T dS/dA + nu^T C = 0
(eq. 13 with the actuator limits), solved by sequential quadratic programming.

Each iteration solves the QP subproblem

    min_d  1/2 d^T H d + dI/dA^T d
    s.t.   S + dS/dA d = 0,          lower <= C (A + d) <= upper,

with daqp (a dual active-set solver), C the actuator limits on the Bernstein
coefficients (:meth:`.program.ProgramLayout.limit_constraints`), so every iterate keeps
the limits, and a trust region |d_j| <= radius scale_j. H is the evaluation's
Gauss-Newton model of the cost's Hessian (:class:`~.problem.ProblemEvaluation`), positive
semi-definite by construction, plus a proximal term that damps the steps: the curvature
of S (lambda^T d2S/dA2) is left out, as in Gauss-Newton SQP.

The KKT residual of an iterate is the stationarity ||dI/dA + J^T lambda + C^T nu||_inf
with the QP's multipliers (lambda of S, nu of the limits); an iterate is converged when
||S||_inf is within its tolerance and the KKT residual within its own relative to
max(1, ||dI/dA||_inf) (the cost's gradient sets the scale of its stationarity: far below
that relative size the propagations' own accuracy decides the steps). A QP whose
equality rows cannot be met within the limits is solved again with S as an elastic
(penalised) term. A step is
accepted on the l1 merit function I + rho ||S||_1, after a second-order correction if
need be; if it is refused and ||S|| is above its tolerance, the restoration step (the QP
without the cost) is taken when it lowers ||S||_1, halved until it does. A step whose
predicted merit decrease is below the propagations' accuracy is not taken.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import daqp
import numpy as np
from numpy.typing import NDArray

from airship_sim.control import SolveStatus

from .config import SolverConfig
from .problem import ProblemEvaluation

__all__ = ["QPStep", "SQPSolver", "SolveResult"]

FloatArray = NDArray[np.float64]
Constraints = tuple[FloatArray, FloatArray, FloatArray]
#: ``evaluate(a, derivatives)``: the problem at A, with or without its Jacobians
Evaluate = Callable[[FloatArray, bool], ProblemEvaluation]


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
    #: the trust region's radius at the end (relative to the entries' scale)
    radius: float = 1.0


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

    def solve(self, evaluate: Evaluate, a0: FloatArray,
              limits: Callable[[FloatArray], Constraints], metric: FloatArray,
              scale: FloatArray, *, max_iterations: int,
              max_evaluations: int = 1000, feasibility: bool = False, radius: float = 1.0,
              max_radius: float | None = None) -> SolveResult:
        """Iterate from A0 until converged, or ``max_iterations`` QP steps or
        ``max_evaluations`` propagations are spent (the cycle's budget, counted in
        propagations so that the same inputs give the same program on any machine).
        ``evaluate(a, derivatives)``: S, I and, with ``derivatives``, their Jacobians.
        ``metric``: the proximal term's diagonal, added to the evaluation's Hessian
        model; ``scale``: the size of each entry of A. The trust region
        |d_j| <= radius scale_j starts at ``radius``, halves on a rejected trial and
        doubles on an accepted full step, up to ``max_radius`` (default: ``radius``).

        Each iteration tries the SQP step on the l1 merit I + rho ||S||_1; if it is
        refused, the restoration step (the QP without the cost: the step of least
        H-norm onto the linearised S = 0), accepted when it lowers ||S||_1, halved until
        it does or the budget ends. Trials are propagated without derivatives; an
        accepted point gets them when the budget allows another iteration. With
        ``feasibility`` the cost is left out altogether (a cold start's first phase)."""
        cfg = self.config
        r_max = radius if max_radius is None else max_radius
        ev = evaluate(a0, True)
        n_eval = 1
        status = SolveStatus.MAX_ITERATIONS
        s_norm = opt = math.inf
        it = 0
        flown = ev
        while True:
            if not ev.ok:
                status = SolveStatus.PROPAGATION_FAILED
                break
            model = ev.hessian if ev.hessian is not None else np.zeros((ev.a.size,) * 2)
            hess = model + np.diag(metric)
            hess = 0.5 * (hess + hess.T)
            hess[np.diag_indices_from(hess)] += cfg.regularisation * max(
                float(np.max(np.diag(hess))), 1.0)
            grad = np.zeros(ev.a.size) if feasibility else ev.cost_gradient
            lim = limits(ev.a)
            try:
                qp = self.qp_step(ev, hess, lim, radius * scale, grad)
            except np.linalg.LinAlgError:
                status = SolveStatus.QP_INFEASIBLE
                break
            s_norm = float(np.max(np.abs(ev.constraints)))
            opt = float(np.max(np.abs(ev.cost_gradient + ev.constraint_jacobian.T @ qp.lam
                                      + lim[0].T @ qp.nu)))
            opt_tol = cfg.optimality_tol * max(1.0, float(np.max(np.abs(ev.cost_gradient))))
            if s_norm <= cfg.constraint_tol and (feasibility or opt <= opt_tol):
                status = SolveStatus.CONVERGED
                break
            if it >= max_iterations or n_eval >= max_evaluations:
                status = SolveStatus.MAX_ITERATIONS if qp.exact else SolveStatus.QP_INFEASIBLE
                break
            # a predicted decrease of the merit function below the propagations' accuracy
            # (their relative tolerance, with a margin) cannot be tested: no step is taken
            # (comparing merits that equal to rounding would let the last bits of the
            # inputs decide the program)
            rho = 2.0 * float(np.max(np.abs(qp.lam), initial=0.0)) + 1.0
            c_w = 0.0 if feasibility else 1.0
            slope = c_w * float(ev.cost_gradient @ qp.step) - rho * float(
                np.sum(np.abs(ev.constraints)))
            if -slope < 1e-7 * (1.0 + abs(self._merit(ev, rho, c_w))):
                status = SolveStatus.MAX_ITERATIONS
                break
            it += 1
            trial, _, full, used = self._trials(evaluate, ev, qp, hess, limits, radius,
                                                   scale, feasibility,
                                                   max_evaluations - n_eval)
            n_eval += used
            radius = min(2.0 * radius, r_max) if full else radius * 0.5 ** used
            if trial is None:       # refused: again from A in the smaller trust region
                status = SolveStatus.LINE_SEARCH_FAILED
                if n_eval >= max_evaluations or radius < 1e-6 * r_max:
                    break
                continue
            flown = trial
            if n_eval >= max_evaluations:
                s_norm = float(np.max(np.abs(trial.constraints)))
                status = SolveStatus.MAX_ITERATIONS
                break
            new = evaluate(trial.a, True)
            n_eval += 1
            if not new.ok:      # the same propagation as the trial's: not expected
                status = SolveStatus.PROPAGATION_FAILED
                break
            ev = flown = new
        return SolveResult(flown.a, flown, status, it, n_eval, s_norm, opt, radius)

    def _merit(self, ev: ProblemEvaluation, rho: float, cost_weight: float) -> float:
        return cost_weight * ev.cost + rho * float(np.sum(np.abs(ev.constraints)))

    def _trials(self, evaluate: Evaluate, ev: ProblemEvaluation, qp: QPStep,
                hess: FloatArray, limits: Callable[[FloatArray], Constraints],
                radius: float, scale: FloatArray, feasibility: bool, budget: int
                ) -> tuple[ProblemEvaluation | None, FloatArray, bool, int]:
        """The accepted trial (None if none was), its step, whether it was the full SQP
        step, and the propagations spent (at most ``budget``)."""
        cfg = self.config
        c_w = 0.0 if feasibility else 1.0
        rho = 2.0 * float(np.max(np.abs(qp.lam), initial=0.0)) + 1.0
        merit0 = self._merit(ev, rho, c_w)
        infeasibility0 = float(np.sum(np.abs(ev.constraints)))
        slope = c_w * float(ev.cost_gradient @ qp.step) - rho * infeasibility0
        used = 0
        if budget <= 0:
            return None, qp.step, False, used
        trial = evaluate(ev.a + qp.step, False)
        used += 1
        if trial.ok:
            merit = self._merit(trial, rho, c_w)
            if merit <= merit0 + 1e-4 * min(slope, 0.0):
                return trial, qp.step, True, used
            # the second-order correction: the step back onto the linearised S = 0 from
            # the trial point, with the Jacobian at A (the curvature of S, Maratos)
            if used < budget:
                moved = replace(ev, a=ev.a + qp.step, constraints=trial.constraints)
                try:
                    soc = self.qp_step(moved, hess, limits(moved.a), radius * scale,
                                       np.zeros(ev.a.size)).step
                except np.linalg.LinAlgError:
                    soc = None
                if soc is not None:
                    step = qp.step + soc
                    corrected = evaluate(ev.a + step, False)
                    used += 1
                    if corrected.ok and self._merit(corrected, rho, c_w) \
                            <= merit0 + 1e-4 * min(slope, 0.0):
                        return corrected, step, True, used
        # the restoration step, halved until ||S||_1 decreases
        if float(np.max(np.abs(ev.constraints))) <= cfg.constraint_tol:
            return None, qp.step, False, used
        step = qp.step
        if not feasibility:
            try:
                step = self.qp_step(ev, hess, limits(ev.a), 0.5 * radius * scale,
                                    np.zeros(ev.a.size)).step
            except np.linalg.LinAlgError:
                step = 0.5 * qp.step
        else:
            step = 0.5 * qp.step
        while used < min(budget, cfg.line_search_trials):
            trial = evaluate(ev.a + step, False)
            used += 1
            if trial.ok and float(np.sum(np.abs(trial.constraints))) \
                    <= (1.0 - 1e-4) * infeasibility0:
                return trial, step, False, used
            step = 0.5 * step
        return None, step, False, used
