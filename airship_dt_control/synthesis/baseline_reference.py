"""The baseline's reference path (:mod:`.baseline`, part 1 of its docstring): quintics
in time for the along-track position and the CV altitude, then a straight descent."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from airship_sim.control import CycleMode

from .baseline_config import ReferenceConfig

__all__ = ["ReferencePath"]


def _quintic(p0: float, v0: float, a0: float, p1: float, v1: float, a1: float,
             duration: float) -> tuple[float, ...]:
    """Coefficients c0..c5 (SI, in powers of time from the start) of the quintic with the
    given position, velocity and acceleration at 0 and at ``duration`` [s]."""
    T = duration
    m = np.array([[T ** 3, T ** 4, T ** 5],
                  [3 * T ** 2, 4 * T ** 3, 5 * T ** 4],
                  [6 * T, 12 * T ** 2, 20 * T ** 3]])
    rhs = np.array([p1 - (p0 + v0 * T + 0.5 * a0 * T * T),
                    v1 - (v0 + a0 * T),
                    a1 - a0])
    c3, c4, c5 = np.linalg.solve(m, rhs)
    return (p0, v0, 0.5 * a0, float(c3), float(c4), float(c5))


def _eval_poly(c: tuple[float, ...], t: float) -> tuple[float, float, float]:
    """(value, first, second derivative) of sum c_k t^k."""
    p = 0.0
    for ck in reversed(c):
        p = p * t + ck
    v = sum(k * c[k] * t ** (k - 1) for k in range(1, len(c)))
    a = sum(k * (k - 1) * c[k] * t ** (k - 2) for k in range(2, len(c)))
    return p, v, a


@dataclass(frozen=True)
class ReferencePath:
    """The reference of the glide-path tracker (earth axes, SI; see the module docstring).

    x_target [m]; t_along [s] when the along-track quintic reaches the target; t_final [s]
    when the altitude quintic reaches the hover height h_final [m] (CV altitude) with the
    sink rate final_descent_rate [m/s]; the quintics' coefficients in powers of t [s].
    """

    x_target: float
    t_along: float
    t_final: float
    h_final: float
    final_descent_rate: float
    along: tuple[float, ...]
    altitude: tuple[float, ...]

    @classmethod
    def plan(cls, x0: float, v0: float, h0: float, vz0: float, x_target: float,
             landing_time: float, gear_depth: float, cfg: ReferenceConfig,
             max_deceleration: Callable[[float], float] | None = None) -> ReferencePath:
        """The path from the start (x0 [m], ground speed v0 [m/s], altitude h0 [m], vertical
        speed vz0 [m/s] up) to the hover over x_target [m] and the final descent that
        touches down near landing_time [s]; gear_depth [m]: lowest gear point below the CV
        at level attitude.

        ``max_deceleration(v)`` [m/s^2] at ground speed v [m/s]: what the ship can brake;
        when the along-track quintic would ask for more (or run backwards), its duration is
        stretched in 1 s steps until it does not, and the descent (and the touchdown) come
        later than landing_time by as much. ValueError when the times leave no room."""
        vf = cfg.final_descent_rate
        h_final = gear_depth + cfg.hover_clearance
        t_final = landing_time - cfg.hover_clearance / vf
        t_along = t_final - cfg.hover_lead_time
        if t_along <= 1.0:
            raise ValueError(f"the landing time {landing_time:g} s leaves no time for the "
                             f"approach (hover clearance {cfg.hover_clearance:g} m at "
                             f"{vf:g} m/s and lead {cfg.hover_lead_time:g} s)")
        along = _quintic(x0, v0, 0.0, x_target, 0.0, 0.0, t_along)
        if max_deceleration is not None:
            for _ in range(3600):
                ts = np.linspace(0.0, t_along, 200)
                pva = np.array([_eval_poly(along, tk) for tk in ts])
                ok = (np.all(pva[:, 1] >= -0.05)
                      and all(-a <= max_deceleration(v) for _, v, a in pva))
                if ok:
                    break
                t_along += 1.0
                along = _quintic(x0, v0, 0.0, x_target, 0.0, 0.0, t_along)
            t_final = t_along + cfg.hover_lead_time
        if h0 < h_final:
            # already below the hover height: descend straight at the final rate
            t_final = 1e-6
            h_final = h0
        alt = (_quintic(h0, vz0, 0.0, h_final, -vf, 0.0, t_final) if t_final > 1e-3
               else (h0, -vf, 0.0, 0.0, 0.0, 0.0))
        return cls(x_target, t_along, t_final, h_final, vf, along, alt)

    def along_track(self, t: float) -> tuple[float, float, float]:
        """(x_ref [m], v_ref [m/s], a_ref [m/s^2]) at t [s]."""
        if t >= self.t_along:
            return self.x_target, 0.0, 0.0
        return _eval_poly(self.along, max(t, 0.0))

    def vertical(self, t: float) -> tuple[float, float, float]:
        """(h_ref [m], vertical speed [m/s, up], vertical acceleration [m/s^2, up]) at t."""
        if t >= self.t_final:
            return self.h_final - self.final_descent_rate * (t - self.t_final), \
                -self.final_descent_rate, 0.0
        return _eval_poly(self.altitude, max(t, 0.0))

    def phase(self, t: float) -> str:
        """``APPROACH`` (both quintics), ``HOVER`` (over the target, altitude quintic) or
        ``FINAL_DESCENT``."""
        if t >= self.t_final:
            return CycleMode.FINAL_DESCENT
        return CycleMode.HOVER if t >= self.t_along else CycleMode.APPROACH
