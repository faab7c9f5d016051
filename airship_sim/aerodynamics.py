"""Hull, fin and elevator aerodynamics in the Jones & DeLaurier form (docs/physics.md).

Body FRD axes, origin at the CV; (u_r, w_r) the air-relative velocity in body
axes, V_r its (regularised) magnitude, alpha = atan2(w_r, u_r). All functions
run on floats and on traced expressions, and are written in the DT-friendly
forms of docs/physics.md, without alpha itself:

    Q sin 2a = rho u_r w_r,       cos(a/2) = sqrt((V + u_r) / (2 V)),
    Q cos a |cos a| = rho/2 u_r|u_r|,
    Q sin 2a sin(a/2) = rho u_r (V - u_r) cos(a/2)     [sin a sin(a/2) = (1 - cos a) cos(a/2)]

so only sign_square (x|x|, its sign change an event) and one sqrt appear. The
functions return the forces per unit air density (every aerodynamic force is
proportional to rho): the right-hand side multiplies their sums by rho once, and
constant factors are grouped so that they are computed once per call, not per
step and order (a leaner DT graph for the same equations).
The viscous cross-flow is applied over the whole hull (not only aft of x0 as
in the original method) with a few Gauss-Legendre stations, so that the hull
has heave and pitch damping at zero airspeed.

Near V_r -> 0 the only quantity that needs V_r > 0 is cos(a/2); it is bounded
in [0, 1] and V_r carries a small regularisation (see dynamics). In exactly
reversed axial flow (u_r < 0, w_r = 0) V + u_r is tiny and the series radius
of the sqrt shrinks: a weak spot of the J&DL form, which has no meaning there.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from . import _dtfun as f
from .vehicle import HullConfig

__all__ = [
    "crossflow_stations",
    "fin_forces",
    "hull_crossflow",
    "hull_potential_and_axial",
    "profile_radius",
]


def profile_radius(hull: HullConfig, xi: float) -> float:
    """Radius r [m] of the fitted profile r^2 = R^2 (1 - |xi/a|^n), a = L/2, at arm xi [m].

    The profile is symmetric about the CV (its centroid); docs/physics.md fits it to the
    hull with n = ``profile_exponent``.
    """
    a = 0.5 * hull.length
    s = min(abs(xi) / a, 1.0)
    return 0.5 * hull.max_diameter * math.sqrt(max(0.0, 1.0 - s ** hull.profile_exponent))


def crossflow_stations(hull: HullConfig) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Gauss-Legendre stations of the cross-flow integral over the whole hull.

    Returns (arms xi_k [m] forward of the CV, areas a_k [m^2]) with
    a_k = eta C_DC * 2 r(xi_k) * weight_k, so that the integral
    sum_k -rho/2 a_k w_l,k |w_l,k| approximates -rho/2 eta C_DC 2 r w_l|w_l| dxi.
    """
    nodes, weights = np.polynomial.legendre.leggauss(hull.crossflow_gauss_points)
    a = 0.5 * hull.length
    arms = tuple(float(a * s) for s in nodes)
    areas = tuple(float(hull.crossflow_drag_coefficient * 2.0 * profile_radius(hull, a * s)
                        * a * w) for s, w in zip(nodes, weights, strict=True))
    return arms, areas


def hull_potential_and_axial(u_r: Any, w_r: Any, airspeed: Any, cos_half_alpha: Any,
                             axial_drag_area: Any, k21_i1: Any,
                             k21_i3: Any) -> tuple[Any, Any, Any]:
    """Axial drag and potential (Munk-type) terms of the hull per unit air density:
    (X / rho [N m^3/kg], Z / rho, M / rho [N m^4/kg]).

    X_a = Q [-C_D0 V^(2/3) cos a|cos a| + (k2 - k1) I1 sin 2a sin(a/2)]
    Z_a = -Q (k2 - k1) I1 sin 2a cos(a/2),  M_a = Q (k2 - k1) I3 sin 2a cos(a/2)
    with axial_drag_area = C_D0 V_env^(2/3) [m^2], k21_i1 = (k2 - k1) I1 [m^2],
    k21_i3 = (k2 - k1) I3 [m^3]. The density is a common factor of every
    aerodynamic force: the caller multiplies the sum of them by rho once (in the
    DT graph one product instead of one per term).
    """
    u_cha = u_r * cos_half_alpha
    uw = u_cha * w_r  # u_r w_r cos(a/2) = Q sin 2a cos(a/2) / rho
    x_a = (-0.5 * axial_drag_area) * f.sign_square(u_r) + k21_i1 * (u_cha * (airspeed - u_r))
    return x_a, -k21_i1 * uw, k21_i3 * uw


def hull_crossflow(w_r: Any, q: Any, arms: Any, areas: Any) -> tuple[Any, Any]:
    """Viscous cross-flow over the whole hull per unit air density: (Z / rho, M / rho).

    dZ_k = -rho/2 a_k w_l|w_l|, w_l = w_r - q xi_k (local normal velocity at arm
    xi_k forward of the CV); M = sum_k xi_k (-dZ_k). Written as
    Z / rho = sum_k (-a_k / 2) w_l|w_l| and M / rho = sum_k (xi_k a_k / 2) w_l|w_l|
    (the weights are constants of the call: one switch, the sign of w_l, per station,
    and no product with a time-varying factor).
    """
    s_z: Any = 0.0
    s_m: Any = 0.0
    for xi, area in zip(arms, areas, strict=True):
        sq = f.sign_square(w_r - q * xi)
        s_z = s_z + (-0.5 * area) * sq
        s_m = s_m + (0.5 * xi * area) * sq
    return s_z, s_m


def fin_forces(u_r: Any, w_r: Any, q: Any, elevator: Any, lift_slope_area: Any,
               crossflow_drag_area: Any, arm: Any, elevator_effectiveness: Any) -> tuple[Any, Any]:
    """Fins and elevator at their local velocity per unit air density: (Z_f / rho, M_f / rho).

    w_f = w_r + q l_f (fin at l_f aft of the CV: pitch damping),
    Z_f = -rho/2 [(C_La S eta)_f u_r w_f + C_DC,f S_f w_f|w_f|] - rho/2 (C_Ld S)_e u_r|u_r| de,
    M_f = l_f Z_f.  de > 0: trailing edge down, nose down.
    """
    w_f = w_r + q * arm
    z_f = ((-0.5 * lift_slope_area) * (u_r * w_f)
           + (-0.5 * crossflow_drag_area) * f.sign_square(w_f)
           + (-0.5 * elevator_effectiveness * elevator) * f.sign_square(u_r))
    return z_f, arm * z_f
