"""Propulsion: speed-dependent maximum thrust and the thrust forces (docs/physics.md "Thrust").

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

__all__ = ["fit_thrust_polynomial", "polynomial", "polynomial_with_square",
           "thrust_forces"]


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


def polynomial_with_square(coefficients: Any, x: Any, x_squared: Any) -> Any:
    """c0 + c1 x + c2 x^2 + ... given x and x^2 (float or traced): the even and odd
    parts by Horner's rule in x^2, E(x^2) + x O(x^2). Where x^2 is at hand anyway
    (the airspeed's square is the argument of its sqrt), a quadratic needs no product
    of time-varying values at all, a cubic one instead of three."""
    coeffs = list(coefficients)
    even = polynomial(coeffs[0::2], x_squared)
    odd = coeffs[1::2]
    return even if not odd else even + x * polynomial(odd, x_squared)


def thrust_forces(side_thrust: Any, cos_mu_s: Any, sin_mu_s: Any, rear_thrust: Any,
                  cos_mu_r: Any, sin_mu_r: Any, x_s: Any, z_s: Any, x_r: Any,
                  z_r: Any) -> tuple[Any, Any, Any]:
    """(X_T [N], Z_T [N], M_T [N m]) of the side pair and the rear engine (body FRD, CV).

    The moment reuses the four thrust components:
    M_T = z_s (T_s cos mu_s) + x_s (T_s sin mu_s) + z_r (T_r cos mu_r) + x_r (T_r sin mu_r).
    """
    xs_t, zs_t = side_thrust * cos_mu_s, side_thrust * sin_mu_s
    xr_t, zr_t = rear_thrust * cos_mu_r, rear_thrust * sin_mu_r
    x_t = xs_t + xr_t
    z_t = -(zs_t + zr_t)
    m_t = (z_s * xs_t + x_s * zs_t) + (z_r * xr_t + x_r * zr_t)
    return x_t, z_t, m_t
