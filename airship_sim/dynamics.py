"""Longitudinal equations of motion of the airship: ONE right-hand side (the paper's eq. 4).

Frames: body axes x forward, z down (FRD), origin at the centre of volume (CV);
earth axes x_E along the approach track, z_E down, origin on the ground at the
start of the track, so the altitude above the field is h = -z_E. Angles in
rad, thrust levers as fractions of the speed-dependent maximum.

States (:data:`STATE_NAMES`)
    u, w [m/s]        inertial velocity in body axes
    q [rad/s]         pitch rate
    x_e, z_e [m]      position of the CV in earth axes
    theta [rad]       pitch attitude
    mu_side [rad]     swivel of the side pair (0 forward, pi/2 up), rate limited
    mu_rear [rad]     swivel of the rear engine (0 aft pusher, pi/2 thrusting up)
    lever_side, lever_rear [1]  engine settings after the first-order engine lag;
                      thrust = lever * T_max(V_r) (side: of the whole pair)

Inputs (:data:`INPUT_NAMES`; constants over a propagation call)
    mu_side_cmd, mu_rear_cmd [rad]   swivel commands (limited to the configured range)
    lever_side_cmd, lever_rear_cmd [1]  thrust commands as fractions of T_max(V_r),
                      limited to [thrust_min_fraction, thrust_max_fraction] = [-0.5, 1]
    elevator [rad]    elevator deflection, > 0 trailing edge down (nose down),
                      limited to +- elevator_limit
    ug0, ug1, wg0, wg1 [m/s, m/s^2], t_ref [s]  wind in earth axes (z down, so
                      w_g > 0 is a downdraft), linear in time within a tick:
                      u_g = ug0 + ug1 (t - t_ref) + gust_u g(t),
                      w_g = wg0 + wg1 (t - t_ref) + gust_w g(t)
    gust_t0 [s], gust_duration [s], gust_omega [rad/s], gust_u, gust_w [m/s]
                      one discrete 1-cosine gust written analytically in (absolute) time,
                      g(t) = (1 - cos(omega s)) / 2 with s = clamp(t - t0, 0, duration),
                      omega = pi / t_m: duration 2 t_m for the full gust (up and back
                      to 0), t_m for the ramp shape (rises and holds). The clamp is two
                      dt.where windows, so the engine ends its steps exactly at the gust's
                      start and end and the series never has to follow a linearised
                      chord (the gust needs no ticks). All zero: no gust.
    level_altitude [m]  threshold of the terminal event ``level``: the CV descending
                      through this altitude above the field (the ballast drop by
                      altitude, located on the series). Set it below the ground (e.g.
                      -1e4) to disable; at its default 0 it lies below touchdown anyway.

Parameters (:func:`parameter_names`, packed by :func:`pack_parameters`) hold the
vehicle and segment data: the inverse mass matrix (computed once per segment,
so the rhs is a plain chain of elementary operations), mass and CG, Lamb's added
masses, aerodynamic areas, Gauss stations, thrust fit, limits, gear points.

Equations (docs/physics.md): M [du dw dq]^T = [X Z M_th]^T with
    X = -m(q w - x_G q^2) - A33 w_r q + X_a + X_T + (B - W) sin th + X_gust
    Z =  m(q u + z_G q^2) + A11 u_r q + Z_a + Z_T + (W - B) cos th + Z_gust
    M_th = -m q (z_G w + x_G u) + M_a + M_T - W (z_G sin th + x_G cos th)
The static heaviness W - B is constant (ballonets, below pressure height). The
gust terms are Froude-Krylov plus added mass of the accelerating air:
    X_gust = rho V a_gx + A11 du_gb,  Z_gust = rho V a_gz + A33 dw_gb
with (a_gx, a_gz) the earth-axes wind acceleration rotated into body axes and
du_gb = a_gx - q w_gb, dw_gb = a_gz + q u_gb the rates of the body components
(consistent with du, dw on the left). docs/physics.md writes (rho V + A11) du_gb; the
Froude-Krylov part differs from it by rho V q w_gb, which this form keeps.

Near hover: V_r = sqrt(u_r^2 + w_r^2 + v_eps^2) with v_eps the parameter
``airspeed_regularisation`` (0.05 m/s), so sqrt and the division in cos(a/2)
stay analytic at V_r -> 0; the error is below v_eps^2 / (2 V_r) in V_r. Every
other term is polynomial in u_r, w_r (sign_square for |x| x), so nothing else
divides by the airspeed. Saturations and rate limits use dt.where and switch
at events; sign changes of the drag terms are events too (sign_square).

The graph is kept lean for the DT (each time-varying node costs about as much per
Taylor order as it does in one float evaluation): the same equations, with constant
factors grouped so that they are computed once per call (the aerodynamic forces per
unit density, multiplied by rho once per axis; the terms with the factor q collected
into one product per axis; the thrust polynomial in V_r and V_r^2, the sqrt's argument;
the thrust moment from the four thrust components), so the values agree with the
term-by-term form to roundoff. Touchdown is one event per gear point (no switch of a
minimum inside an event function, which would end steps where the rhs is analytic).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import Any

import numpy as np

from airship_dt_control import dt

from . import _dtfun as f
from .aerodynamics import crossflow_stations, fin_forces, hull_crossflow, hull_potential_and_axial
from .atmosphere import STANDARD_GRAVITY, isa_density
from .config import Table
from .propulsion import fit_thrust_polynomial, polynomial_with_square, thrust_forces
from .vehicle import (
    HullConfig,
    MassProperties,
    VehicleConfig,
    added_masses,
    mass_matrix,
)

__all__ = [
    "INPUT_NAMES",
    "STATE_NAMES",
    "build_airship_model",
    "gear_heights",
    "lowest_gear_height",
    "pack_inputs",
    "pack_parameters",
    "pack_state",
    "parameter_names",
]

STATE_NAMES: tuple[str, ...] = ("u", "w", "q", "x_e", "z_e", "theta", "mu_side", "mu_rear",
                                "lever_side", "lever_rear")
INPUT_NAMES: tuple[str, ...] = ("mu_side_cmd", "lever_side_cmd", "mu_rear_cmd",
                                "lever_rear_cmd", "elevator", "ug0", "ug1", "wg0", "wg1",
                                "t_ref", "gust_t0", "gust_duration", "gust_omega", "gust_u",
                                "gust_w", "level_altitude")

_FIXED_PARAMS: tuple[str, ...] = (
    "minv_00", "minv_01", "minv_02", "minv_10", "minv_11", "minv_12",
    "minv_20", "minv_21", "minv_22",
    "mass", "cg_x", "cg_z", "weight", "heaviness_force",
    "a11", "a33", "displaced_mass",
    "axial_drag_area", "k21_i1", "k21_i3",
    "fin_lift_slope_area", "fin_crossflow_area", "fin_arm", "elevator_effectiveness",
    "elevator_limit",
    "side_x", "side_z", "rear_x", "rear_z",
    "thrust_min", "thrust_max", "engine_time_constant",
    "side_mu_min", "side_mu_max", "rear_mu_min", "rear_mu_max",
    "swivel_rate_limit", "swivel_time_constant",
    "field_elevation", "airspeed_regularisation",
)


def _counts(vehicle: VehicleConfig) -> tuple[int, int, int]:
    return (vehicle.hull.crossflow_gauss_points, vehicle.propulsion.thrust_fit_degree + 1,
            len(vehicle.landing_gear.points))


def parameter_names(vehicle: VehicleConfig) -> tuple[str, ...]:
    """Names of the parameter vector, in order (depends on station and gear counts)."""
    n_gauss, n_coef, n_gear = _counts(vehicle)
    return (_FIXED_PARAMS
            + tuple(f"xflow_arm_{k}" for k in range(n_gauss))
            + tuple(f"xflow_area_{k}" for k in range(n_gauss))
            + tuple(f"side_tmax_c{k}" for k in range(n_coef))
            + tuple(f"rear_tmax_c{k}" for k in range(n_coef))
            + tuple(f"gear_x_{k}" for k in range(n_gear))
            + tuple(f"gear_z_{k}" for k in range(n_gear)))


@functools.lru_cache(maxsize=16)
def _stations(hull: HullConfig) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """crossflow_stations, once per hull (a parameter vector is packed per segment)."""
    return crossflow_stations(hull)


@functools.lru_cache(maxsize=16)
def _thrust_fit(table: Table, degree: int) -> tuple[float, ...]:
    """fit_thrust_polynomial, once per table and degree."""
    return fit_thrust_polynomial(table, degree)


@functools.lru_cache(maxsize=16)
def _vehicle_parameters(vehicle: VehicleConfig,
                        field_elevation: float) -> tuple[np.ndarray, dict[str, int]]:
    """The entries of the parameter vector that depend on the vehicle only (and the
    field elevation), with the index of every name: built once per vehicle, since a
    parameter vector is packed per segment (each reset and ballast drop)."""
    names = parameter_names(vehicle)
    index = {n: i for i, n in enumerate(names)}
    hull, fins, prop = vehicle.hull, vehicle.fins, vehicle.propulsion
    arms, areas = _stations(hull)
    coeffs = _thrust_fit(prop.max_thrust_per_engine, prop.thrust_fit_degree)
    values: dict[str, float] = dict(
        axial_drag_area=hull.axial_drag_coefficient * hull.envelope_volume ** (2.0 / 3.0),
        k21_i1=(hull.lamb_k2 - hull.lamb_k1) * hull.potential_i1,
        k21_i3=(hull.lamb_k2 - hull.lamb_k1) * hull.potential_i3,
        fin_lift_slope_area=fins.lift_slope_area, fin_crossflow_area=fins.crossflow_drag_area,
        fin_arm=fins.arm, elevator_effectiveness=fins.elevator_effectiveness,
        elevator_limit=fins.elevator_limit,
        side_x=prop.side_position[0], side_z=prop.side_position[1],
        rear_x=prop.rear_position[0], rear_z=prop.rear_position[1],
        thrust_min=prop.thrust_min_fraction, thrust_max=prop.thrust_max_fraction,
        engine_time_constant=prop.engine_time_constant,
        side_mu_min=prop.side_swivel_min, side_mu_max=prop.side_swivel_max,
        rear_mu_min=prop.rear_swivel_min, rear_mu_max=prop.rear_swivel_max,
        swivel_rate_limit=prop.swivel_rate_limit,
        swivel_time_constant=prop.swivel_time_constant,
        field_elevation=field_elevation,
        airspeed_regularisation=vehicle.numerics.airspeed_regularisation,
    )
    for k, (xi, area) in enumerate(zip(arms, areas, strict=True)):
        values[f"xflow_arm_{k}"] = xi
        values[f"xflow_area_{k}"] = area
    for k, c in enumerate(coeffs):
        values[f"side_tmax_c{k}"] = prop.side_engines * c
        values[f"rear_tmax_c{k}"] = c
    for k, (gx, gz) in enumerate(vehicle.landing_gear.points):
        values[f"gear_x_{k}"] = gx
        values[f"gear_z_{k}"] = gz
    vector = np.zeros(len(names))
    for name, value in values.items():
        vector[index[name]] = value
    vector.flags.writeable = False  # shared by the cache: pack_parameters copies it
    return vector, index


def pack_parameters(vehicle: VehicleConfig, props: MassProperties | None = None, *,
                    segment_altitude: float = 0.0, field_elevation: float = 0.0) -> np.ndarray:
    """The parameter vector of one segment.

    ``props`` are the segment's mass properties (default: the vehicle file's loading;
    after a ballast drop pass :func:`~airship_sim.vehicle.ballast_drop`'s result).
    The added masses and the displaced air mass are evaluated with the ISA density
    at ``field_elevation + segment_altitude`` [m]; the aerodynamic terms use the
    density at the current altitude in the rhs itself.
    """
    mp = MassProperties.from_config(vehicle) if props is None else props
    base, index = _vehicle_parameters(vehicle, float(field_elevation))
    added = added_masses(vehicle.hull, isa_density(field_elevation + segment_altitude))
    minv = np.linalg.inv(mass_matrix(mp, added))
    out = base.copy()
    for i in range(3):
        for j in range(3):
            out[index[f"minv_{i}{j}"]] = float(minv[i, j])
    for name, value in (("mass", mp.mass), ("cg_x", mp.cg_x), ("cg_z", mp.cg_z),
                        ("weight", mp.mass * STANDARD_GRAVITY),
                        ("heaviness_force", mp.static_heaviness * STANDARD_GRAVITY),
                        ("a11", added.a11), ("a33", added.a33),
                        ("displaced_mass", added.displaced_mass)):
        out[index[name]] = value
    return out


def _pack(names: Sequence[str], what: str, kwargs: dict[str, float]) -> np.ndarray:
    unknown = sorted(set(kwargs) - set(names))
    if unknown:
        raise KeyError(f"unknown {what} {unknown}; {what}s are {list(names)}")
    return np.array([float(kwargs.get(n, 0.0)) for n in names], dtype=float)


def pack_state(**values: float) -> np.ndarray:
    """A state vector by name (:data:`STATE_NAMES`); missing entries are 0."""
    return _pack(STATE_NAMES, "state", values)


def pack_inputs(**values: float) -> np.ndarray:
    """An input vector by name (:data:`INPUT_NAMES`); missing entries are 0."""
    return _pack(INPUT_NAMES, "input", values)


# --- touchdown geometry --------------------------------------------------------------


def gear_heights(x: Any, p: Any) -> list[Any]:
    """Height [m] above the field of each landing-gear point (float or traced).

    h_k = -z_E + x_k sin th - z_k cos th for the gear point (x_k, z_k) in body axes.
    """
    s, c = f.sin(x["theta"]), f.cos(x["theta"])
    n = sum(1 for name in p.names if name.startswith("gear_x_"))
    return [-x["z_e"] + p[f"gear_x_{k}"] * s - p[f"gear_z_{k}"] * c for k in range(n)]


def lowest_gear_height(x: Any, p: Any) -> Any:
    """Height [m] of the lowest gear point: min over gear_heights (min by dt.where)."""
    heights = gear_heights(x, p)
    lowest = heights[0]
    for h in heights[1:]:
        lowest = f.where(lowest - h, h, lowest)
    return lowest


# --- the right-hand side -----------------------------------------------------------------


def _airship_rhs(n_gauss: int, n_coef: int, command_limits: bool = True
                 ) -> dt.model.RhsFunction:
    """The rhs closure for the given numbers of Gauss stations and thrust coefficients
    (``command_limits``: see :func:`build_airship_model`)."""

    def limit(value: Any, low: Any, high: Any) -> Any:
        return f.clamp(value, low, high) if command_limits else value

    def rhs(t: Any, x: Any, u: Any, p: Any) -> list[Any]:
        uu, ww, q, theta = x["u"], x["w"], x["q"], x["theta"]
        s, c = f.sin(theta), f.cos(theta)
        # wind, earth axes -> body axes: linear in time within a tick, plus one
        # analytic 1-cosine gust (its window ends are switches, i.e. step boundaries)
        # with g = (1 - cos phase) / 2, dg/dt = omega sin(phase) / 2 (0 outside the
        # window), the constant parts grouped: u_g = (ug0 + gust_u / 2) + ug1 tau
        # - (gust_u / 2) cos phase, du_g = ug1 + (omega gust_u / 2) sin phase
        omega, gu, gw = u["gust_omega"], u["gust_u"], u["gust_w"]
        tau = t - u["t_ref"]
        u_g = u["ug0"] + u["ug1"] * tau
        w_g = u["wg0"] + u["wg1"] * tau
        du_g, dw_g = u["ug1"], u["wg1"]
        if isinstance(omega, dt.Expr) or omega != 0.0:  # (a literal 0: no gust slot at all)
            phase = omega * f.clamp(t - u["gust_t0"], 0.0, u["gust_duration"])
            cos_ph, sin_ph = f.cos(phase), f.sin(phase)
            u_g = (u["ug0"] + 0.5 * gu) + u["ug1"] * tau - (0.5 * gu) * cos_ph
            w_g = (u["wg0"] + 0.5 * gw) + u["wg1"] * tau - (0.5 * gw) * cos_ph
            du_g = u["ug1"] + (0.5 * omega * gu) * sin_ph
            dw_g = u["wg1"] + (0.5 * omega * gw) * sin_ph
        u_gb = u_g * c - w_g * s
        w_gb = u_g * s + w_g * c
        a_gx = du_g * c - dw_g * s
        a_gz = du_g * s + dw_g * c
        u_r = uu - u_gb
        w_r = ww - w_gb
        airspeed_sq = u_r * u_r + w_r * w_r + p["airspeed_regularisation"] ** 2
        airspeed = f.sqrt(airspeed_sq)
        cos_half_alpha = f.sqrt(0.5 + 0.5 * u_r / airspeed)
        rho = isa_density(p["field_elevation"] - x["z_e"])

        # hull (axial drag, potential terms, cross-flow), fins and elevator, all per unit
        # density: the density is a common factor, applied once to each sum below
        x_a, z_a, m_a = hull_potential_and_axial(u_r, w_r, airspeed, cos_half_alpha,
                                                 p["axial_drag_area"], p["k21_i1"], p["k21_i3"])
        arms = [p[f"xflow_arm_{k}"] for k in range(n_gauss)]
        areas = [p[f"xflow_area_{k}"] for k in range(n_gauss)]
        z_c, m_c = hull_crossflow(w_r, q, arms, areas)
        elevator = limit(u["elevator"], -p["elevator_limit"], p["elevator_limit"])
        z_f, m_f = fin_forces(u_r, w_r, q, elevator, p["fin_lift_slope_area"],
                              p["fin_crossflow_area"], p["fin_arm"],
                              p["elevator_effectiveness"])

        # thrust: lever * speed-dependent maximum (a polynomial in V_r, with V_r^2 the
        # sqrt's argument)
        side_thrust = x["lever_side"] * polynomial_with_square(
            [p[f"side_tmax_c{k}"] for k in range(n_coef)], airspeed, airspeed_sq)
        rear_thrust = x["lever_rear"] * polynomial_with_square(
            [p[f"rear_tmax_c{k}"] for k in range(n_coef)], airspeed, airspeed_sq)
        mu_s, mu_r = x["mu_side"], x["mu_rear"]
        x_t, z_t, m_t = thrust_forces(side_thrust, f.cos(mu_s), f.sin(mu_s), rear_thrust,
                                      f.cos(mu_r), f.sin(mu_r), p["side_x"], p["side_z"],
                                      p["rear_x"], p["rear_z"])

        # rigid body, added masses and gust terms; the terms with the factor q are
        # collected into one product each (w_r = w - w_gb, u_r = u - u_gb):
        #   -m(q w - x_G q^2) - A33 w_r q - A11 q w_gb
        #       = q (-(m + A33) w + m x_G q + (A33 - A11) w_gb)
        #   m(q u + z_G q^2) + A11 u_r q + A33 q u_gb
        #       = q ((m + A11) u + m z_G q + (A33 - A11) u_gb)
        #   -m q (z_G w + x_G u) = q (-(m z_G) w - (m x_G) u)
        m, xg, zg = p["mass"], p["cg_x"], p["cg_z"]
        a11, a33, rho_v = p["a11"], p["a33"], p["displaced_mass"]
        heavy, weight = p["heaviness_force"], p["weight"]
        a33_a11 = a33 - a11
        qx = q * (-(m + a33) * ww + (m * xg) * q + a33_a11 * w_gb)
        qz = q * ((m + a11) * uu + (m * zg) * q + a33_a11 * u_gb)
        qm = q * (-(m * zg) * ww - (m * xg) * uu)
        fx = (qx + rho * x_a + x_t - heavy * s + (rho_v + a11) * a_gx)
        fz = (qz + rho * (z_a + z_c + z_f) + z_t + heavy * c + (rho_v + a33) * a_gz)
        my = (qm + rho * (m_a + m_c + m_f) + m_t
              - (weight * zg) * s - (weight * xg) * c)
        du = p["minv_00"] * fx + p["minv_01"] * fz + p["minv_02"] * my
        dw = p["minv_10"] * fx + p["minv_11"] * fz + p["minv_12"] * my
        dq = p["minv_20"] * fx + p["minv_21"] * fz + p["minv_22"] * my

        # kinematics (earth x along track, z down)
        dx_e = uu * c + ww * s
        dz_e = ww * c - uu * s

        # actuators: swivel servo with rate limit, first-order engine lag
        rate = p["swivel_rate_limit"]

        def swivel_rate(angle: Any, command: Any, low: Any, high: Any) -> Any:
            demand = (limit(command, low, high) - angle) / p["swivel_time_constant"]
            return f.clamp(demand, -rate, rate)

        dmu_s = swivel_rate(mu_s, u["mu_side_cmd"], p["side_mu_min"], p["side_mu_max"])
        dmu_r = swivel_rate(mu_r, u["mu_rear_cmd"], p["rear_mu_min"], p["rear_mu_max"])
        lag = p["engine_time_constant"]
        dlever_s = (limit(u["lever_side_cmd"], p["thrust_min"], p["thrust_max"])
                    - x["lever_side"]) / lag
        dlever_r = (limit(u["lever_rear_cmd"], p["thrust_min"], p["thrust_max"])
                    - x["lever_rear"]) / lag
        return [du, dw, dq, dx_e, dz_e, q, dmu_s, dmu_r, dlever_s, dlever_r]

    return rhs


def build_airship_model(vehicle: VehicleConfig, *, touchdown_event: bool = True,
                        command_limits: bool = True,
                        name: str = "airship_longitudinal") -> dt.Model:
    """The longitudinal airship model as one :class:`dt.Model` (eq. 4 of the paper).

    With ``touchdown_event`` the model carries terminal events: ``touchdown_k`` (index k,
    one per landing-gear point, :func:`gear_heights` [k] = 0 crossing downwards), so the
    first of them is the lowest gear point reaching the ground, and ``level`` (the last
    index), the CV descending through the input ``level_altitude`` (the ballast drop by
    altitude, a segment boundary located on the series like any event).

    Touchdown is one analytic event per gear point rather than one event on
    :func:`lowest_gear_height`: that minimum is a ``where`` switch, and a switch ends
    the step at its zero, so each time the two gear heights crossed (the pitch passing
    about 4 deg) the step was cut short although the right-hand side is analytic there.
    The first zero of the separate heights is the same event.

    ``command_limits`` False leaves out the clamps of the held commands (swivel range,
    lever and elevator limits) for a caller that applies exactly those limits to the
    commands itself (:class:`~airship_sim.simulation.AirshipSimulator` clips every
    command to the limits it packs into the parameters, so the model's clamp is then the
    identity): with inputs constant over a call they are switches of constants, which
    never end a step, but the engine still tests each of them on every step. Keep them
    (the default) wherever a command may lie outside its limits or vary in time (the
    synthesis' programs).
    """
    n_gauss, n_coef, n_gear = _counts(vehicle)

    def gear_height(k: int) -> dt.model.ScalarFunction:
        def height(t: Any, x: Any, u: Any, p: Any) -> Any:
            return gear_heights(x, p)[k]
        return height

    events: tuple[dt.Event, ...] = ()
    if touchdown_event:
        events = (*(dt.Event(f"touchdown_{k}", gear_height(k), direction=-1, terminal=True)
                    for k in range(n_gear)),
                  dt.Event("level", lambda t, x, u, p: -x["z_e"] - u["level_altitude"],
                           direction=-1, terminal=True))
    return dt.Model(_airship_rhs(n_gauss, n_coef, command_limits), STATE_NAMES, INPUT_NAMES,
                    parameter_names(vehicle), events=events, name=name)
