"""Comparators of the DT integrator on the same model: fixed-step RK4 and scipy DOP853.

Both integrate the same right-hand side as :class:`airship_dt_control.dt.TaylorIntegrator`:

* :func:`rk4_propagate`: the classical fourth-order Runge-Kutta method with a fixed step
  (the paper's comparison), compiled: the kernel's ``_rk4_propagate`` on the compiled
  float evaluation of the model's graph (the last step is shortened to the end).
* :func:`dop853_propagate`: scipy's DOP853 (Hairer's 8(5,3) pair) on either the compiled
  float right-hand side of the graph (``rhs="compiled"``, fast) or the model's own Python
  float evaluation :meth:`dt.Model.rhs_float` (``rhs="python"``, independent of the
  engine's tracing and code generation, about 20x slower per evaluation).

The parameter vector of the compiled functions is the inputs followed by the parameters,
as :class:`~airship_dt_control.dt.TaylorIntegrator` passes them. Switches (``where``,
``sign_square``) take their branch from the sign of their condition at every evaluation,
so these methods step across kinks, where the DT integrator stops on them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from airship_dt_control import dt

__all__ = ["EventFunction", "compiled_rhs", "dop853_propagate", "rk4_propagate", "rk4_step"]

FloatArray = NDArray[np.float64]
#: g(t, x) whose downward zero (direction -1) stops a DOP853 propagation
EventFunction = Callable[[float, FloatArray], float]


def _kernel_params(inputs: FloatArray, params: FloatArray) -> FloatArray:
    return np.ascontiguousarray(np.concatenate([inputs, params]), dtype=float)


def rk4_propagate(model: dt.Model, x: FloatArray, t0: float, t1: float, h: float,
                  inputs: FloatArray, params: FloatArray) -> tuple[FloatArray, int]:
    """Classical RK4 from (t0, x) to t1 with step h [s] (the last one shortened).

    Returns (state at t1, number of steps). ``x`` is not modified.
    """
    if not h > 0.0:
        raise ValueError(f"the RK4 step must be > 0, got {h!r}")
    xs = np.array(x, dtype=float)
    if t1 <= t0:
        return xs, 0
    n = int(model.kernel().module._rk4_propagate(xs, float(t0), float(t1), float(h),
                                                 _kernel_params(inputs, params)))
    return xs, n


def rk4_step(model: dt.Model, x: FloatArray, t0: float, tau: float, inputs: FloatArray,
             params: FloatArray) -> FloatArray:
    """One RK4 step of length tau (the method's own continuous extension)."""
    xs, _ = rk4_propagate(model, x, t0, t0 + tau, max(tau, 1e-300), inputs, params)
    return xs


def compiled_rhs(model: dt.Model, inputs: FloatArray,
                 params: FloatArray) -> Callable[[float, FloatArray], FloatArray]:
    """f(t, x) of the compiled graph (the kernel's ``_rhs_float``) for fixed u and p."""
    fn = model.kernel().module._rhs_float
    pp = _kernel_params(inputs, params)

    def f(t: float, x: FloatArray) -> FloatArray:
        out = np.empty(x.shape[0])
        fn(np.ascontiguousarray(x, dtype=float), float(t), pp, out)
        return out

    return f


def dop853_propagate(model: dt.Model, x: FloatArray, t0: float, t1: float,
                     inputs: FloatArray, params: FloatArray, *, rtol: float = 1e-12,
                     atol: float = 1e-12, rhs: str = "compiled",
                     events: Sequence[EventFunction] = ()
                     ) -> tuple[FloatArray, float, int | None, int]:
    """scipy DOP853 from (t0, x) to t1, stopping at the first downward zero of ``events``.

    Returns (state, time reached, index of the event that stopped it or None,
    number of right-hand-side evaluations).
    """
    if rhs == "compiled":
        f = compiled_rhs(model, inputs, params)
    elif rhs == "python":
        u, p = np.asarray(inputs, dtype=float), np.asarray(params, dtype=float)

        def f(t: float, xx: FloatArray) -> FloatArray:
            return model.rhs_float(t, xx, u, p)
    else:
        raise ValueError(f"rhs must be 'compiled' or 'python', got {rhs!r}")
    xs = np.array(x, dtype=float)
    if t1 <= t0:
        return xs, t0, None, 0
    evs: list[Any] = []
    for g in events:
        def ev(t: float, xx: FloatArray, g: EventFunction = g) -> float:
            return g(t, xx)
        ev.terminal = True  # type: ignore[attr-defined]
        ev.direction = -1.0  # type: ignore[attr-defined]
        evs.append(ev)
    sol = solve_ivp(f, (float(t0), float(t1)), xs, method="DOP853", rtol=rtol, atol=atol,
                    events=evs or None)
    if sol.status == -1:
        raise RuntimeError(f"DOP853 failed at t = {sol.t[-1]!r}: {sol.message}")
    if sol.status == 1:
        hits = [(float(te[0]), i) for i, te in enumerate(sol.t_events) if len(te)]
        te0, i = min(hits)
        return np.array(sol.y_events[i][0]), te0, i, int(sol.nfev)
    return np.array(sol.y[:, -1]), float(t1), None, int(sol.nfev)
