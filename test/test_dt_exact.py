"""The DT integrator against exact solutions.

* x' = x^2 (x0 = 1) up to near its pole, exact 1/(1 - t);
* the harmonic oscillator (examples.harmonic_oscillator): dense output of a
  step and ``propagate_grid`` against cos/sin;
* Kepler's two-body problem (examples.kepler) over 10 orbits at tol 1e-15:
  energy and angular momentum drift, return to the initial point;
* forced, time-dependent systems x' = -a x + sin t and y' = t y, adaptive and
  fixed-step (order p: global error O(h^p));
* running-cost integrals (Model(cost=...), eq. 3 of the paper) against their
  closed forms, with their gradients.

Every reference is a closed form, never the engine itself.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from airship_dt_control import dt
from airship_dt_control.dt import examples


# --- x' = a x^2 + b x^3 (a = 1, b = 0: the pole at t = 1/x0) -------------------------------
def _growth_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [p.a * x.x * x.x + p.b * x.x * x.x * x.x]


#: shared with test_dt_errors.py (the same structure gives the same kernel)
GROWTH = dt.Model(_growth_rhs, ("x",), (), ("a", "b"), name="polynomial_growth")


@pytest.mark.parametrize(("t_end", "tol", "rel"), [
    (0.99, 1e-12, 1e-11),
    (0.999, 1e-15, 1e-12),
    (0.999999, 1e-15, 1e-9),
])
def test_quadratic_growth_up_to_near_the_pole(t_end: float, tol: float, rel: float) -> None:
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 1.0, "b": 0.0}, tol=tol)
    res = ta.propagate_until(t_end)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    assert res.time == t_end
    exact = 1.0 / (1.0 - t_end)
    # the condition number of x(t) near the pole is ~ 1/(1 - t): rel grows with it
    assert res.state[0] == pytest.approx(exact, rel=rel)
    # the Jorba-Zou step follows the radius of convergence (the distance to the pole)
    assert res.h_min < 1.0 - t_end + 1e-15 < res.h_max


def test_quadratic_growth_derivative_of_initial_state() -> None:
    """x = x0 / (1 - x0 t): dx/dx0 = 1 / (1 - x0 t)^2, da: t x0^2 / (1 - a x0 t)^2."""
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 1.0, "b": 0.0}, tol=1e-14)
    res = ta.propagate_until(0.9, sensitivities=dt.Sensitivity(states="all", params=["a"]))
    assert res.jacobian is not None
    assert res.jacobian[0, 0] == pytest.approx(1.0 / 0.1**2, rel=1e-11)
    assert res.jacobian[0, 1] == pytest.approx(0.9 / 0.1**2, rel=1e-11)
    assert res.column_names == ("x0.x", "a")


# --- the harmonic oscillator ----------------------------------------------------------------
OSC = examples.harmonic_oscillator()
OMEGA = 2.0
X0, V0 = 0.7, -0.4


def _osc_exact(t: np.ndarray) -> np.ndarray:
    x = X0 * np.cos(OMEGA * t) + V0 / OMEGA * np.sin(OMEGA * t)
    v = -X0 * OMEGA * np.sin(OMEGA * t) + V0 * np.cos(OMEGA * t)
    return np.stack([x, v], axis=-1)


def test_oscillator_dense_output_inside_a_step() -> None:
    ta = dt.TaylorIntegrator(OSC, [X0, V0], params={"omega": OMEGA}, tol=1e-15)
    outcome, h = ta.step()
    assert outcome is dt.Outcome.DONE
    assert 0.0 < h == ta.time
    ts = np.linspace(0.0, h, 17)
    np.testing.assert_allclose(ta.dense(ts), _osc_exact(ts), rtol=0, atol=2e-15)
    np.testing.assert_allclose(ta.dense(0.3 * h), _osc_exact(np.array(0.3 * h)), atol=2e-15)
    np.testing.assert_allclose(ta.state, _osc_exact(np.array(h)), atol=2e-15)
    # a second step: dense output is now the second step's series
    _, h2 = ta.step()
    ts2 = np.linspace(h, h + h2, 9)
    np.testing.assert_allclose(ta.dense(ts2), _osc_exact(ts2), atol=5e-15)
    with pytest.raises(ValueError, match="outside the last step"):
        ta.dense(0.5 * h)


def test_oscillator_propagate_grid_matches_cos_sin() -> None:
    ta = dt.TaylorIntegrator(OSC, [X0, V0], params={"omega": OMEGA}, tol=1e-15)
    grid = np.linspace(0.0, 20.0, 401)
    res = ta.propagate_grid(grid)
    assert res.outcome is dt.Outcome.TIME_LIMIT and res.time == 20.0
    assert res.grid_states is not None and res.grid_states.shape == (401, 2)
    # ~6 periods; the phase error grows linearly: 1e-13 is 500 eps
    np.testing.assert_allclose(res.grid_states, _osc_exact(grid), rtol=0, atol=1e-13)
    np.testing.assert_allclose(res.state, _osc_exact(np.array(20.0)), rtol=0, atol=1e-13)
    assert res.n_steps < 60  # the series is an entire function: long steps


def test_oscillator_runtime_parameter_change_without_rebuild() -> None:
    ta = dt.TaylorIntegrator(OSC, [1.0, 0.0], params=[1.0], tol=1e-14)
    r1 = ta.propagate_until(1.0)
    assert r1.state[0] == pytest.approx(math.cos(1.0), abs=1e-14)
    ta.params = [3.0]
    ta.state, ta.time = [1.0, 0.0], 0.0
    r2 = ta.propagate_until(1.0)
    assert r2.state[0] == pytest.approx(math.cos(3.0), abs=1e-14)
    assert r2.state[1] == pytest.approx(-3.0 * math.sin(3.0), abs=1e-13)


# --- Kepler's two-body problem --------------------------------------------------------------
KEPLER = examples.kepler()
ECC = 0.5
KEPLER_X0 = (1.0 - ECC, 0.0, 0.0, math.sqrt((1.0 + ECC) / (1.0 - ECC)))  # a = 1, mu = 1
KEPLER_PERIOD = 2.0 * math.pi


def _energy(s: np.ndarray) -> float:
    return 0.5 * (s[2] ** 2 + s[3] ** 2) - 1.0 / math.hypot(s[0], s[1])


def _angular_momentum(s: np.ndarray) -> float:
    return float(s[0] * s[3] - s[1] * s[2])


def test_kepler_ten_orbits_invariants() -> None:
    ta = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-15)
    grid = np.linspace(0.0, 10 * KEPLER_PERIOD, 1001)
    res = ta.propagate_grid(grid)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    s0 = np.array(KEPLER_X0)
    e0, l0 = _energy(s0), _angular_momentum(s0)
    assert e0 == pytest.approx(-0.5, abs=1e-15)  # -mu / (2a)
    assert res.grid_states is not None
    de = max(abs(_energy(s) - e0) for s in res.grid_states)
    dl = max(abs(_angular_momentum(s) - l0) for s in res.grid_states)
    assert de <= 1e-12, f"energy drift {de:.3g}"
    assert dl <= 1e-12, f"angular momentum drift {dl:.3g}"
    # after 10 periods the body is back at periapsis (exact solution); the phase
    # error of a 1e-15 integration grows ~linearly: 1e-11 leaves margin over the ~2e-13 seen
    np.testing.assert_allclose(res.state, s0, rtol=0, atol=1e-11)


def test_kepler_half_orbit_reaches_apoapsis() -> None:
    ta = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-15)
    res = ta.propagate_until(0.5 * KEPLER_PERIOD)
    # apoapsis: r = a (1 + e) on the negative x axis, speed sqrt(mu (1-e)/(1+e) / a)
    np.testing.assert_allclose(res.state, [-(1.0 + ECC), 0.0, 0.0, -math.sqrt(1.0 / 3.0)],
                               rtol=0, atol=1e-13)


# --- forced, time-dependent systems with a running cost ---------------------------------
def _forced_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [-p.a * x.x + dt.sin(t), t * x.y]


def _forced_cost(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [x.x, t * x.y, dt.sin(t) * dt.cos(t)]


FORCED = dt.Model(_forced_rhs, ("x", "y"), (), ("a",), cost=_forced_cost, name="forced")


def _forced_exact(t: float, x0: float, y0: float, a: float) -> tuple[float, float]:
    """x' = -a x + sin t: x = (a sin t - cos t)/(1 + a^2) + (x0 + 1/(1 + a^2)) e^(-a t);
    y' = t y: y = y0 exp(t^2 / 2)."""
    k = 1.0 / (1.0 + a * a)
    x = k * (a * math.sin(t) - math.cos(t)) + (x0 + k) * math.exp(-a * t)
    return x, y0 * math.exp(0.5 * t * t)


def _forced_cost_exact(t: float, x0: float, y0: float, a: float) -> tuple[float, ...]:
    """Closed-form integrals over [0, t] of x, t y (= y(t) - y0) and sin cos."""
    k = 1.0 / (1.0 + a * a)
    ix = k * (a * (1.0 - math.cos(t)) - math.sin(t)) + (x0 + k) * (1.0 - math.exp(-a * t)) / a
    return ix, y0 * math.expm1(0.5 * t * t), 0.5 * math.sin(t) ** 2


F_X0, F_Y0, F_A, F_T = 0.3, 0.8, 1.3, 2.5


@pytest.mark.parametrize("tol", [1e-8, 1e-12, 1e-15])
def test_forced_systems_adaptive(tol: float) -> None:
    ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, tol=tol)
    res = ta.propagate_until(F_T)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    ex = _forced_exact(F_T, F_X0, F_Y0, F_A)
    # tol is absolute below 1, relative above (y grows to 18)
    assert res.state[0] == pytest.approx(ex[0], abs=10 * tol)
    assert res.state[1] == pytest.approx(ex[1], rel=10 * tol)
    np.testing.assert_allclose(res.cost, _forced_cost_exact(F_T, F_X0, F_Y0, F_A),
                               rtol=10 * tol, atol=10 * tol)


def test_cost_integral_restarts_at_zero_on_each_call() -> None:
    ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, tol=1e-14)
    ta.propagate_until(1.0)
    x1, y1 = ta.state
    res = ta.propagate_until(F_T)
    # the integral over [1, T] is the whole integral minus the one over [0, 1]
    whole = np.array(_forced_cost_exact(F_T, F_X0, F_Y0, F_A))
    first = np.array(_forced_cost_exact(1.0, F_X0, F_Y0, F_A))
    np.testing.assert_allclose(res.cost, whole - first, rtol=1e-12, atol=1e-13)
    assert (x1, y1) == pytest.approx(_forced_exact(1.0, F_X0, F_Y0, F_A), rel=1e-13)


def _central(fn: Any, v: float, step: float) -> np.ndarray:
    return (np.array(fn(v + step)) - np.array(fn(v - step))) / (2.0 * step)


def test_forced_state_and_cost_gradients() -> None:
    """d(state, cost)/d(x0, y0, a) by forward-mode duals against the derivatives
    of the closed forms (central differences of the closed form, step 1e-5:
    truncation ~1e-10 relative)."""
    ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, tol=1e-14)
    res = ta.propagate_until(F_T, sensitivities=dt.Sensitivity(states="all", params=["a"]))
    assert res.jacobian is not None and res.cost_jacobian is not None
    assert res.jacobian.shape == (2, 3) and res.cost_jacobian.shape == (3, 3)
    fs = [lambda v: _forced_exact(F_T, v, F_Y0, F_A), lambda v: _forced_exact(F_T, F_X0, v, F_A),
          lambda v: _forced_exact(F_T, F_X0, F_Y0, v)]
    cs = [lambda v: _forced_cost_exact(F_T, v, F_Y0, F_A),
          lambda v: _forced_cost_exact(F_T, F_X0, v, F_A),
          lambda v: _forced_cost_exact(F_T, F_X0, F_Y0, v)]
    for col, (f, cf, v) in enumerate(zip(fs, cs, (F_X0, F_Y0, F_A), strict=True)):
        np.testing.assert_allclose(res.jacobian[:, col], _central(f, v, 1e-5),
                                   rtol=1e-8, atol=1e-9)
        np.testing.assert_allclose(res.cost_jacobian[:, col], _central(cf, v, 1e-5),
                                   rtol=1e-8, atol=1e-9)
    # exact entries: dx/dx0 = e^(-aT), dy/dy0 = e^(T^2/2), d(int x)/dx0 = (1 - e^(-aT))/a
    assert res.jacobian[0, 0] == pytest.approx(math.exp(-F_A * F_T), rel=1e-13)
    assert res.jacobian[1, 1] == pytest.approx(math.exp(0.5 * F_T**2), rel=1e-13)
    assert res.jacobian[1, 0] == 0.0 and res.jacobian[0, 1] == 0.0
    assert res.cost_jacobian[0, 0] == pytest.approx(-math.expm1(-F_A * F_T) / F_A, rel=1e-13)


def test_forced_grid_jacobians_against_closed_form() -> None:
    ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, tol=1e-14)
    grid = np.linspace(0.0, F_T, 11)
    res = ta.propagate_grid(grid, sensitivities=dt.Sensitivity(states=["x"], params=["a"]))
    assert res.grid_jacobians is not None and res.grid_jacobians.shape == (11, 2, 2)
    for i, t in enumerate(grid):
        np.testing.assert_allclose(res.grid_states[i], _forced_exact(t, F_X0, F_Y0, F_A),
                                   rtol=1e-13, atol=1e-14)
        # d x(t) / d x0 = e^(-a t); d x(t) / d a from the closed form
        assert res.grid_jacobians[i, 0, 0] == pytest.approx(math.exp(-F_A * t), rel=1e-12)
        dxa = _central(lambda v, t=t: _forced_exact(t, F_X0, F_Y0, v)[0], F_A, 1e-5)
        assert res.grid_jacobians[i, 0, 1] == pytest.approx(float(dxa), rel=1e-8, abs=1e-10)
        assert res.grid_jacobians[i, 1, 0] == 0.0


@pytest.mark.parametrize("order", [3, 4, 6])
def test_fixed_step_mode_converges_at_its_order(order: int) -> None:
    """Order p, step h: local error O(h^(p+1)), global O(h^p). Halving h divides
    the error by about 2^p."""
    ex = np.array(_forced_exact(F_T, F_X0, F_Y0, F_A))
    errors = []
    hs = [F_T / 40, F_T / 80, F_T / 160]  # asymptotic range: rates within 0.15
    for h in hs:
        ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, order=order,
                                 fixed_step=h)
        res = ta.propagate_until(F_T)
        assert res.outcome is dt.Outcome.TIME_LIMIT
        assert res.n_steps in (round(F_T / h), round(F_T / h) + 1)
        assert res.h_max == pytest.approx(h, rel=1e-12)
        errors.append(float(np.max(np.abs(res.state - ex) / np.maximum(np.abs(ex), 1.0))))
    rates = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    assert errors[-1] > 1e-13, "the test must stay above round-off"
    for r in rates:
        assert r == pytest.approx(order, abs=0.15), f"observed orders {rates}, errors {errors}"


def test_fixed_step_high_order_cost_matches_quadrature_formula() -> None:
    """Eq. (3) on a step: the integral of a polynomial integrand of degree < p is
    exact: int_0^T sin t cos t dt on one step of order 30, h = T."""
    ta = dt.TaylorIntegrator(FORCED, [F_X0, F_Y0], params={"a": F_A}, order=30,
                             fixed_step=1.0)
    res = ta.propagate_until(1.0)
    assert res.n_steps == 1
    assert res.cost[2] == pytest.approx(0.5 * math.sin(1.0) ** 2, rel=1e-15, abs=1e-16)
