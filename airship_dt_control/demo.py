"""A demonstration of the DT engine: ``dt_demo``.

Integrates Kepler's problem over ten orbits with an event, the 6-state
longitudinal vehicle of the engine's benchmark against scipy's DOP853, and
takes a sensitivity of its final state; prints what it measured.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

from . import dt
from .dt import examples


def main(argv: list[str] | None = None) -> int:
    """Run the demonstration; returns the exit code."""
    ecc = 0.5
    periapsis = dt.Event("periapsis", lambda t, x, u, p: x.y, direction=+1, terminal=False)
    kepler = examples.kepler(events=(periapsis,))
    x0 = [1.0 - ecc, 0.0, 0.0, math.sqrt((1.0 + ecc) / (1.0 - ecc))]
    ta = dt.TaylorIntegrator(kepler, x0, params={"mu": 1.0}, tol=1e-15)
    t0 = time.perf_counter()
    res = ta.propagate_until(20.0 * math.pi)
    wall = time.perf_counter() - t0

    def energy(x: np.ndarray) -> float:
        return 0.5 * (x[2] ** 2 + x[3] ** 2) - 1.0 / math.hypot(x[0], x[1])

    print(f"Kepler, e = 0.5, 10 orbits at tol 1e-15 (order {ta.order}):")
    print(f"  outcome {res.outcome.name}, {res.n_steps} steps, {wall * 1e3:.1f} ms "
          f"(first call includes loading the kernel)")
    print(f"  energy drift {energy(res.state) - energy(np.array(x0)):.2e}, periapsis passages "
          f"at t/(2 pi) = {[round(h.time / (2 * math.pi), 9) for h in res.events[:3]]} ...")

    model = examples.longitudinal_vehicle()
    inputs, params = examples.vehicle_inputs(), examples.VEHICLE_PARAMS
    ta = dt.TaylorIntegrator(model, examples.VEHICLE_STATE0, inputs=inputs, params=params,
                             tol=1e-12)
    ta.propagate_until(1.0)  # load the kernel
    ta.state, ta.time = examples.VEHICLE_STATE0, 0.0
    t0 = time.perf_counter()
    res = ta.propagate_until(300.0)
    t_dt = time.perf_counter() - t0
    u = np.array(list(inputs.values()))
    p = np.array(list(params.values()))
    t0 = time.perf_counter()
    ref = solve_ivp(lambda t, x: model.rhs_float(t, x, u, p), (0.0, 300.0),
                    examples.VEHICLE_STATE0, method="DOP853", rtol=1e-13, atol=1e-13)
    t_ref = time.perf_counter() - t0
    err = np.max(np.abs(res.state - ref.y[:, -1]) / np.maximum(1.0, np.abs(ref.y[:, -1])))
    print("6-state longitudinal vehicle, 300 s at tol 1e-12:")
    print(f"  DT {t_dt * 1e3:.3f} ms in {res.n_steps} steps; DOP853 (1e-13) {t_ref * 1e3:.0f} ms; "
          f"largest relative difference {err:.1e}")
    ta.state, ta.time = examples.VEHICLE_STATE0, 0.0
    sens = ta.propagate_until(300.0, sensitivities=dt.Sensitivity(params=["thrust"]))
    assert sens.jacobian is not None
    print("  d(final state)/d(thrust) =", np.array2string(sens.jacobian[:, 0], precision=4))
    return 0


if __name__ == "__main__":
    sys.exit(main())
