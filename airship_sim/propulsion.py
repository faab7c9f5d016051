"""Propulsion: speed-dependent maximum thrust and the thrust forces (MODEL.md "Thrust").

Side pair: total thrust T_s of ``side_engines`` engines, swivel mu_s
(0 = forward, 90 deg = up), at (x_s, z_s). Rear engine: T_r, swivel mu_r
(0 = aft pusher, 90 deg = down, thrusting up), at (x_r, z_r). Body FRD axes
from the CV:

    X_T = T_s cos mu_s + T_r cos mu_r
    Z_T = -T_s sin mu_s - T_r sin mu_r
    M_T = T_s (z_s cos mu_s + x_s sin mu_s) + T_r (z_r cos mu_r + x_r sin mu_r)

The maximum (full-lever) thrust of one engine is a table in airspeed
(vehicle YAML); the right-hand side evaluates a least-squares polynomial fit
of it, T_max(V) = c0 + c1 V + c2 V^2 + ..., fitted at load time and passed as
parameters (runtime constants of the kernel).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .config import Table

__all__ = ["fit_thrust_polynomial", "polynomial", "thrust_forces"]


def fit_thrust_polynomial(thrust_table: Table, degree: int) -> tuple[float, ...]:
    """Least-squares coefficients (c0, c1, ...) [N, N s/m, ...] of T_max(V) [N], V [m/s]."""
    coeffs = np.polynomial.polynomial.polyfit(np.asarray(thrust_table.x),
                                              np.asarray(thrust_table.y), degree)
    return tuple(float(c) for c in coeffs)


def polynomial(coefficients: Any, x: Any) -> Any:
    """c0 + c1 x + c2 x^2 + ... by Horner's rule (float or traced)."""
    coeffs = list(coefficients)
    result = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        result = result * x + c
    return result


def thrust_forces(side_thrust: Any, cos_mu_s: Any, sin_mu_s: Any, rear_thrust: Any,
                  cos_mu_r: Any, sin_mu_r: Any, x_s: Any, z_s: Any, x_r: Any,
                  z_r: Any) -> tuple[Any, Any, Any]:
    """(X_T [N], Z_T [N], M_T [N m]) of the side pair and the rear engine (body FRD, CV)."""
    x_t = side_thrust * cos_mu_s + rear_thrust * cos_mu_r
    z_t = -side_thrust * sin_mu_s - rear_thrust * sin_mu_r
    m_t = (side_thrust * (z_s * cos_mu_s + x_s * sin_mu_s)
           + rear_thrust * (z_r * cos_mu_r + x_r * sin_mu_r))
    return x_t, z_t, m_t
