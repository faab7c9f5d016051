"""The synthesis model: the airship model (eq. 4) driven by one segment's Bernstein
programs (eq. 10) in place of its command inputs, with the state part of the running
cost (eq. 6) as its quadrature, compiled once per vehicle and program degrees.

The programs stay within the actuator limits by the constraints of the solver, so the
model has no clamps of its commands: S and I are smooth in A where the programs meet
their limits.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from airship_dt_control import dt
from airship_sim import dynamics as dyn
from airship_sim.vehicle import VehicleConfig

from .program import CHANNELS, de_casteljau

__all__ = ["STATE_WEIGHTS", "coefficient_names", "synthesis_model"]

STATE_WEIGHTS = ("w_pitch_rate", "w_pitch", "w_sink", "w_acceleration", "w_clearance",
                  "inv_clearance_height", "w_approach", "inv_approach_height")
_MODELS: dict[tuple[Any, ...], dt.Model] = {}


def coefficient_names(degrees: Sequence[int]) -> tuple[str, ...]:
    return tuple(f"b_{c}_{j}" for c, d in zip(CHANNELS, degrees, strict=True)
                 for j in range(d + 1))


def synthesis_model(vehicle: VehicleConfig, degrees: tuple[int, int, int, int]) -> dt.Model:
    """The airship model driven by one segment's Bernstein programs, with the state part
    of the running cost as its quadrature. Inputs: the segment's start [s] and inverse
    length [1/s], its coefficients (:func:`coefficient_names`), the rear swivel [rad],
    the plan's wind (earth axes) [m/s], the ballast-drop altitude [m] and the weights."""
    base = dyn.build_airship_model(vehicle, touchdown_event=False, command_limits=False)
    key = (base.param_names, degrees)
    if key in _MODELS:
        return _MODELS[key]
    names = coefficient_names(degrees)
    inputs = ("seg_start", "inv_len", *names, "mu_rear_cmd", "ug0", "wg0", "level_altitude",
              *STATE_WEIGHTS)
    base_inputs = base.input_names
    groups: list[list[str]] = []
    k = 0
    for d in degrees:
        groups.append(list(names[k:k + d + 1]))
        k += d + 1

    def commands(t: Any, u: dt.Vars) -> dict[str, Any]:
        tau = (t - u.seg_start) * u.inv_len
        mu, lever, elevator, rear = (de_casteljau([u[n] for n in g], tau) for g in groups)
        return {"mu_side_cmd": mu, "lever_side_cmd": lever, "elevator": elevator,
                "mu_rear_cmd": u.mu_rear_cmd, "lever_rear_cmd": rear,
                "ug0": u.ug0, "wg0": u.wg0}

    def rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> Sequence[Any]:
        cmd = commands(t, u)
        ub = dt.Vars(base_inputs, [cmd.get(n, 0.0) for n in base_inputs])
        return base.rhs(t, x, ub, p)

    def cost(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> Sequence[Any]:
        f = rhs(t, x, u, p)
        du, dw, hdot = f[0], f[1], -f[4]
        heights = dyn.gear_heights(x, p)
        ground = sum(1.0 / (1.0 + dt.exp(h * u.inv_clearance_height)) for h in heights)
        near = sum(1.0 / (1.0 + dt.exp(h * u.inv_approach_height)) for h in heights)
        speed = f[3]
        return [u.w_pitch_rate * x.q * x.q + u.w_pitch * x.theta * x.theta
                + u.w_sink * hdot * hdot + u.w_acceleration * (du * du + dw * dw)
                + u.w_clearance * ground + u.w_approach * near * speed * speed]

    level = dt.Event("level", lambda t, x, u, p: -x.z_e - u.level_altitude,
                     direction=-1, terminal=True)
    model = dt.Model(rhs, base.state_names, inputs, base.param_names, cost=cost,
                     events=(level,), name="airship_landing_segments")
    _MODELS[key] = model
    return model
