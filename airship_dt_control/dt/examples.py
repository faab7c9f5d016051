"""Example models of the DT engine, used by its tests, benchmarks and demo.

Each is written once, as a plain function over the engine's spectrum type,
and evaluates on floats too.
"""

from __future__ import annotations

import math
from typing import Any

from .expr import cos, sign_square, sin, sqrt
from .model import Event, Model, Vars

__all__ = ["VEHICLE_PARAMS", "VEHICLE_STATE0", "harmonic_oscillator", "kepler",
           "longitudinal_vehicle"]


def harmonic_oscillator() -> Model:
    """x'' = -omega^2 x; exact solution x = x0 cos(omega t) + v0/omega sin(omega t)."""

    def rhs(t: Any, x: Vars, u: Vars, p: Vars) -> list[Any]:
        return [x.v, -p.omega * p.omega * x.x]

    return Model(rhs, ("x", "v"), (), ("omega",), name="harmonic_oscillator")


def kepler(events: tuple[Event, ...] = ()) -> Model:
    """Planar two-body problem, mu = GM: r'' = -mu r / |r|^3."""

    def rhs(t: Any, x: Vars, u: Vars, p: Vars) -> list[Any]:
        r2 = x.x * x.x + x.y * x.y
        r3 = r2 ** 1.5
        return [x.vx, x.vy, -p.mu * x.x / r3, -p.mu * x.y / r3]

    return Model(rhs, ("x", "y", "vx", "vy"), (), ("mu",), events=events, name="kepler")


#: Parameters of :func:`longitudinal_vehicle` (SI): a 10 t lighter-than-air
#: vehicle, roughly the scale of the airship, for engine tests and benchmarks.
VEHICLE_PARAMS: dict[str, float] = {
    "mass": 10_000.0, "m_u": 10_500.0, "m_w": 19_000.0, "i_y": 6.0e6,
    "heaviness": 2_900.0, "cd_area": 11.0, "cl_area": 60.0, "rho": 1.2,
    "zgw": 3.9e5, "c_mq": 4.0e6, "c_m_alpha": 1.6e6,
}

#: Initial state of the benchmark run: u, w (m/s), q (rad/s), x, z (m), theta (rad).
VEHICLE_STATE0 = (12.0, 0.5, 0.0, 0.0, -120.0, 0.05)


def longitudinal_vehicle() -> Model:
    """A nonlinear 6-state longitudinal vehicle: body velocities u, w, pitch rate
    q, earth position x, z (down) and pitch theta; inputs thrust T (N) and its
    inclination mu (rad). Quadratic drag (x|x|), lift from the angle of attack
    (a quotient), airspeed (a square root), gravity and kinematics (sin, cos,
    products), a pendulum moment. Not the airship model: the engine's
    engine's 6-state vehicle-like reference problem."""

    def rhs(t: Any, x: Vars, u: Vars, p: Vars) -> list[Any]:
        speed = sqrt(x.u * x.u + x.w * x.w + 1.0)
        ct, st = cos(x.theta), sin(x.theta)
        q_dyn = 0.5 * p.rho * speed
        lift = q_dyn * p.cl_area * x.w          # ~ rho V^2 S C_La alpha, alpha ~ w/V
        drag_u = 0.5 * p.rho * p.cd_area * sign_square(x.u)
        drag_w = 0.5 * p.rho * 4.0 * p.cd_area * sign_square(x.w)
        gust = 0.3 * sin(0.2 * t)
        fx = u.thrust * cos(u.mu) - drag_u - p.heaviness * 9.81 * st / 1000.0
        fz = -u.thrust * sin(u.mu) - lift - drag_w + p.heaviness * 9.81 * ct / 10.0 + gust * 100
        m_pitch = (-p.zgw * st - p.c_mq * x.q - p.c_m_alpha * x.w / speed
                   + 2.0 * u.thrust * cos(u.mu))
        return [
            fx / p.m_u - x.q * x.w,
            fz / p.m_w + x.q * x.u * p.mass / p.m_w,
            m_pitch / p.i_y,
            x.u * ct + x.w * st,
            -x.u * st + x.w * ct,
            x.q,
        ]

    return Model(rhs, ("u", "w", "q", "x", "z", "theta"), ("thrust", "mu"),
                 tuple(VEHICLE_PARAMS), name="longitudinal_vehicle")


def vehicle_inputs() -> dict[str, float]:
    """Inputs of the benchmark run: 3 kN thrust inclined 20 deg up."""
    return {"thrust": 3000.0, "mu": math.radians(20.0)}
