"""The DT engine on the 6-state vehicle model (examples.longitudinal_vehicle)
against scipy's DOP853 at rtol = atol = 1e-13 on the float evaluation of the
same model (Model.rhs_float, plain Python: independent of the generated
kernel); sensitivities against central finite differences (vehicle and
Kepler); batch propagation against single propagations.

Errors of the final state are measured per component relative to that
component's magnitude over the trajectory, max_t |x_i(t)|: the pitch rate q
passes near zero, where a pointwise relative error means nothing.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from airship_dt_control import dt
from airship_dt_control.dt import examples

VEHICLE = examples.longitudinal_vehicle()
INPUTS = examples.vehicle_inputs()
PARAMS = dict(examples.VEHICLE_PARAMS)
X0 = np.array(examples.VEHICLE_STATE0)
T_END = 300.0
U_VEC = [INPUTS[n] for n in VEHICLE.input_names]
P_VEC = [PARAMS[n] for n in VEHICLE.param_names]


def _f(t: float, x: np.ndarray) -> np.ndarray:
    return VEHICLE.rhs_float(t, x, U_VEC, P_VEC)


def _dop853(x0: Any, t_end: float = T_END, split_at_kinks: bool = False) -> Any:
    """DOP853 at rtol = atol = 1e-13. With split_at_kinks, the integration is
    restarted where u or w changes sign (x|x| has a jump of its second
    derivative there, which a Runge-Kutta step must not straddle)."""
    if not split_at_kinks:
        return solve_ivp(_f, (0.0, t_end), x0, method="DOP853", rtol=1e-13, atol=1e-13,
                         dense_output=True)
    def sign_of(i: int) -> Callable[[float, np.ndarray], float]:
        def ev(t: float, x: np.ndarray) -> float:
            return float(x[i])

        ev.terminal = True  # type: ignore[attr-defined]
        return ev

    events = [sign_of(0), sign_of(1)]
    t, x = 0.0, np.array(x0, dtype=float)
    n_pieces = 0
    while t < t_end:
        sol = solve_ivp(_f, (t, t_end), x, method="DOP853", rtol=1e-13, atol=1e-13,
                        events=events)
        t, x = float(sol.t[-1]), sol.y[:, -1]
        n_pieces += 1
        if sol.status == 1:  # at a zero: a tiny step past it, then go on
            hop = solve_ivp(_f, (t, t + 1e-9), x, method="DOP853", rtol=1e-13, atol=1e-13)
            t, x = float(hop.t[-1]), hop.y[:, -1]
    return x, n_pieces


@pytest.fixture(scope="module")
def reference() -> Any:
    sol = _dop853(X0)
    assert sol.success
    scale = np.max(np.abs(sol.sol(np.linspace(0.0, T_END, 3001))), axis=1)
    return sol, scale


def _vehicle(x0: Any = X0, tol: float = 1e-12, **overrides: float) -> dt.TaylorIntegrator:
    u = {k: overrides.get(k, v) for k, v in INPUTS.items()}
    p = {k: overrides.get(k, v) for k, v in PARAMS.items()}
    return dt.TaylorIntegrator(VEHICLE, x0, inputs=u, params=p, tol=tol)


@pytest.mark.parametrize(("tol", "bound"), [(1e-12, 1e-10), (1e-8, 1e-8)])
def test_vehicle_final_state_matches_dop853(reference: Any, tol: float, bound: float) -> None:
    sol, scale = reference
    res = _vehicle(tol=tol).propagate_until(T_END)
    assert res.outcome is dt.Outcome.TIME_LIMIT and res.time == T_END
    err = np.abs(res.state - sol.y[:, -1]) / scale
    assert err.max() <= bound, f"relative errors {err}"
    # the large components also pass a pointwise relative test
    big = np.abs(sol.y[:, -1]) > 1e-3 * scale
    np.testing.assert_allclose(res.state[big], sol.y[big, -1], rtol=100 * bound)
    assert res.n_steps < 100  # Jorba-Zou: about 45 steps of order 15 over 300 s


def test_vehicle_grid_matches_dop853_dense_output(reference: Any) -> None:
    sol, scale = reference
    grid = np.linspace(0.0, T_END, 31)
    res = _vehicle().propagate_grid(grid)
    assert res.grid_states is not None
    err = np.abs(res.grid_states - sol.sol(grid).T) / scale
    assert err.max() <= 1e-10


@pytest.mark.parametrize("x0", [
    (12.0, -0.5, 0.0, 0.0, -120.0, 0.05),   # w changes sign once (x|x| kink)
    (-2.0, -0.5, 0.01, 0.0, -120.0, 0.0),   # u and w both change sign
])
def test_vehicle_through_drag_sign_changes_matches_dop853(x0: tuple[float, ...]) -> None:
    ref, n_pieces = _dop853(x0, split_at_kinks=True)
    assert n_pieces >= 2
    res = _vehicle(x0).propagate_until(T_END)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    scale = np.maximum(np.abs(ref), np.abs(x0))
    scale = np.maximum(scale, 1e-3)
    err = np.abs(res.state - ref) / scale
    assert err.max() <= 1e-10, f"relative errors {err}"


# --- sensitivities ---------------------------------------------------------------------------
SENS_PARAMS = ("thrust", "mu", "c_mq", "zgw", "mass")


def _central(run: Callable[[np.ndarray], np.ndarray], base: np.ndarray, j: int,
             step: float) -> np.ndarray:
    """d run / d base[j] by the fourth-order central difference
    (8 (f(+s) - f(-s)) - (f(+2s) - f(-2s))) / 12 s."""
    def at(delta: float) -> np.ndarray:
        v = base.copy()
        v[j] += delta
        return run(v)

    return (8.0 * (at(step) - at(-step)) - (at(2 * step) - at(-2 * step))) / (12.0 * step)


def _central_jacobian(run: Callable[[np.ndarray], np.ndarray], base: np.ndarray,
                      rel: float = 1e-4) -> np.ndarray:
    """Columns by :func:`_central`, steps rel * max(1, |base_j|)."""
    return np.array([_central(run, base, j, rel * max(1.0, abs(v)))
                     for j, v in enumerate(base)]).T


def _assert_jacobian_close(jac: np.ndarray, fd: np.ndarray, rel: float = 1e-6) -> None:
    """Each entry within rel of the finite difference; entries that are zero by
    structure (the dynamics does not depend on the positions x, z) are compared
    with an absolute 1e-8 of their column's largest entry (FD noise)."""
    col_max = np.max(np.abs(fd), axis=0)
    tol = rel * np.abs(fd) + 1e-8 * col_max[None, :]
    bad = np.argwhere(np.abs(jac - fd) > tol)
    assert bad.size == 0, "\n".join(
        f"[{i}, {j}]: {jac[i, j]!r} vs {fd[i, j]!r}" for i, j in bad[:10])


@pytest.fixture(scope="module")
def vehicle_sensitivity() -> dt.Propagation:
    sens = dt.Sensitivity(states="all", params=SENS_PARAMS)
    res = _vehicle().propagate_until(T_END, sensitivities=sens)
    assert res.jacobian is not None and res.jacobian.shape == (6, 6 + len(SENS_PARAMS))
    return res


def test_vehicle_jacobian_wrt_initial_state(vehicle_sensitivity: dt.Propagation) -> None:
    fd = _central_jacobian(lambda x0: _vehicle(x0).propagate_until(T_END).state, X0)
    assert vehicle_sensitivity.jacobian is not None
    _assert_jacobian_close(vehicle_sensitivity.jacobian[:, :6], fd)
    # exact structure: x(T) = x0 + int(...) where nothing depends on x: dx/dx0 = 1
    assert vehicle_sensitivity.jacobian[3, 3] == 1.0
    assert np.all(vehicle_sensitivity.jacobian[[0, 1, 2, 4, 5], 3] == 0.0)


def test_vehicle_jacobian_wrt_inputs_and_parameters(
        vehicle_sensitivity: dt.Propagation) -> None:
    base = np.array([{**INPUTS, **PARAMS}[n] for n in SENS_PARAMS])

    def run(v: np.ndarray) -> np.ndarray:
        return _vehicle(**dict(zip(SENS_PARAMS, v, strict=True))).propagate_until(T_END).state

    # relative steps: the parameters span 0.35 .. 4e6
    fd = np.array([_central(run, base, j, 1e-4 * abs(v)) for j, v in enumerate(base)]).T
    assert vehicle_sensitivity.jacobian is not None
    _assert_jacobian_close(vehicle_sensitivity.jacobian[:, 6:], fd)
    assert vehicle_sensitivity.column_names == (
        "x0.u", "x0.w", "x0.q", "x0.x", "x0.z", "x0.theta", *SENS_PARAMS)


def test_sensitivities_leave_the_primal_unchanged(vehicle_sensitivity: dt.Propagation,
                                                  reference: Any) -> None:
    plain = _vehicle().propagate_until(T_END)
    np.testing.assert_array_equal(plain.state, vehicle_sensitivity.state)
    assert plain.n_steps == vehicle_sensitivity.n_steps


def test_vehicle_grid_jacobians_vs_finite_differences() -> None:
    grid = np.array([0.0, 10.0, 75.5, 150.0, 299.0, 300.0])
    sens = dt.Sensitivity(states=["w", "theta"], params=["thrust"])
    res = _vehicle().propagate_grid(grid, sensitivities=sens)
    assert res.grid_jacobians is not None and res.grid_jacobians.shape == (6, 6, 3)
    assert res.jacobian is not None
    np.testing.assert_array_equal(res.grid_jacobians[-1], res.jacobian)
    # at t0 the derivative is the seed itself: columns e_w, e_theta, 0
    np.testing.assert_array_equal(res.grid_jacobians[0],
                                  np.hstack([np.eye(6)[:, [1, 5]], np.zeros((6, 1))]))

    def grid_states(w0: float, th0: float, thrust: float) -> np.ndarray:
        x0 = X0.copy()
        x0[1], x0[5] = w0, th0
        g = _vehicle(x0, thrust=thrust).propagate_grid(grid).grid_states
        assert g is not None
        return g

    base = np.array([X0[1], X0[5], INPUTS["thrust"]])
    for col in range(3):
        fd = _central(lambda v: grid_states(*v), base, col, 1e-4 * max(1.0, abs(base[col])))
        _assert_jacobian_close(res.grid_jacobians[1:, :, col], fd[1:])


def test_kepler_jacobian_vs_finite_differences() -> None:
    kepler = examples.kepler()
    x0 = np.array([0.5, 0.0, 0.0, math.sqrt(3.0)])  # e = 0.5, a = 1, mu = 1
    t_end = 3 * 2 * math.pi + 1.0

    def run(v: np.ndarray) -> np.ndarray:
        ta = dt.TaylorIntegrator(kepler, v[:4], params=[v[4]], tol=1e-14)
        return ta.propagate_until(t_end).state

    ta = dt.TaylorIntegrator(kepler, x0, params={"mu": 1.0}, tol=1e-14)
    res = ta.propagate_until(t_end, sensitivities=dt.Sensitivity(states="all", params=["mu"]))
    assert res.jacobian is not None and res.jacobian.shape == (4, 5)
    fd = _central_jacobian(run, np.append(x0, 1.0), rel=1e-5)
    _assert_jacobian_close(res.jacobian, fd)
    # the flow of a Hamiltonian system is symplectic: det of d(state)/d(state0) = 1
    assert np.linalg.det(res.jacobian[:, :4]) == pytest.approx(1.0, abs=1e-9)


# --- batch -------------------------------------------------------------------------------
def test_batch_equals_single_propagations() -> None:
    rng = np.random.default_rng(7)
    n = 12
    states = X0 + rng.normal(scale=[1.0, 0.3, 0.005, 5.0, 5.0, 0.02], size=(n, 6))
    states[3, 1] = -0.8  # one trajectory crosses the w = 0 kink
    params = np.tile(P_VEC, (n, 1))
    params[:, VEHICLE.param_names.index("c_mq")] *= rng.uniform(0.8, 1.2, size=n)
    inputs = np.tile(U_VEC, (n, 1))
    inputs[:, 0] = rng.uniform(1000.0, 5000.0, size=n)
    xs, outcomes, times = dt.propagate_batch(VEHICLE, states, T_END, inputs=inputs,
                                             params=params, tol=1e-12)
    assert xs.shape == (n, 6)
    assert list(outcomes) == [int(dt.Outcome.TIME_LIMIT)] * n
    np.testing.assert_array_equal(times, T_END)
    for i in range(n):
        ta = dt.TaylorIntegrator(VEHICLE, states[i], inputs=inputs[i], params=params[i],
                                 tol=1e-12)
        single = ta.propagate_until(T_END).state
        np.testing.assert_allclose(xs[i], single, rtol=1e-14, atol=1e-14 * np.abs(single).max())
    # one parameter vector for all rows
    xs1, _, _ = dt.propagate_batch(VEHICLE, states[:2], T_END, inputs=U_VEC, params=P_VEC)
    ta = dt.TaylorIntegrator(VEHICLE, states[1], inputs=U_VEC, params=P_VEC, tol=1e-12)
    np.testing.assert_allclose(xs1[1], ta.propagate_until(T_END).state, rtol=1e-14)
