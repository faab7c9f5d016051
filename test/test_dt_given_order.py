"""The adaptive mode at a given order (``order`` and ``tol``, no ``fixed_step``).

The step is chosen so that the series' last two terms meet tol at that order (the
Jorba-Zou step size control with the order not taken from tol). The tests check

* accuracy against closed forms: the harmonic oscillator, Kepler's problem over
  orbits (the return to periapsis), x' = x^2 near its pole, and a forced system
  against scipy's DOP853 at tight tolerance;
* that a higher order at the same tol takes fewer, longer steps (the step is a
  larger fraction of the radius of convergence), and that at the Jorba-Zou order
  the step is close to the Jorba-Zou rule's;
* the stability bound: a fast lag that has decayed (to exactly its limit) no longer
  holds the step;
* that the default (order from tol) is unchanged and bad input names the bad value.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from airship_dt_control import dt
from airship_dt_control.dt import examples

OSC = examples.harmonic_oscillator()
KEPLER = examples.kepler()
ECC = 0.5
KEPLER_X0 = [1.0 - ECC, 0.0, 0.0, math.sqrt((1.0 + ECC) / (1.0 - ECC))]
KEPLER_PERIOD = 2.0 * math.pi


def _growth_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [p.a * x.x * x.x + p.b * x.x * x.x * x.x]


#: the same structure as test_dt_exact.GROWTH: the same (cached) kernel
GROWTH = dt.Model(_growth_rhs, ("x",), (), ("a", "b"), name="polynomial_growth")


def _forced_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [-p.a * x.x + dt.sin(t) * x.y, t * x.y - 0.1 * x.x * x.x]


FORCED = dt.Model(_forced_rhs, ("x", "y"), (), ("a",), name="forced_given_order")


@pytest.mark.parametrize("order", [8, 16, 24, 32])
@pytest.mark.parametrize("tol", [1e-9, 1e-13])
def test_oscillator_against_cos_sin(order: int, tol: float) -> None:
    omega, x0, v0, t_end = 2.0, 0.7, -0.4, 20.0
    ta = dt.TaylorIntegrator(OSC, [x0, v0], params={"omega": omega}, tol=tol, order=order)
    assert ta.order == order
    res = ta.propagate_until(t_end)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    exact = [x0 * math.cos(omega * t_end) + v0 / omega * math.sin(omega * t_end),
             -x0 * omega * math.sin(omega * t_end) + v0 * math.cos(omega * t_end)]
    # the error per step is about tol (the last two terms), over some 10 .. 200 steps
    np.testing.assert_allclose(res.state, exact, rtol=0, atol=50 * tol * res.n_steps ** 0.5
                               + 1e-14 * res.n_steps)


@pytest.mark.parametrize("order", [3, 4, 6])
def test_low_orders(order: int) -> None:
    omega, x0, v0, t_end, tol = 2.0, 0.7, -0.4, 1.0, 1e-6
    ta = dt.TaylorIntegrator(OSC, [x0, v0], params={"omega": omega}, tol=tol, order=order)
    res = ta.propagate_until(t_end)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    exact = x0 * math.cos(omega * t_end) + v0 / omega * math.sin(omega * t_end)
    assert res.state[0] == pytest.approx(exact, abs=10 * tol * res.n_steps)


@pytest.mark.parametrize("order", [20, 30])
def test_kepler_returns_to_periapsis(order: int) -> None:
    ta = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-15, order=order)
    res = ta.propagate_until(3 * KEPLER_PERIOD)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    np.testing.assert_allclose(res.state, KEPLER_X0, rtol=0, atol=1e-11)


def test_quadratic_growth_near_the_pole() -> None:
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 1.0, "b": 0.0}, tol=1e-14, order=25)
    res = ta.propagate_until(0.999)
    assert res.state[0] == pytest.approx(1000.0, rel=1e-10)
    # the step follows the radius of convergence (the distance to the pole)
    assert res.h_min < 0.001 < res.h_max


@pytest.mark.parametrize("order", [10, 20, 40])
def test_forced_system_against_dop853(order: int) -> None:
    a, x0, t_end = 1.3, [0.3, 0.8], 2.0
    ref = solve_ivp(lambda t, x: [-a * x[0] + math.sin(t) * x[1], t * x[1] - 0.1 * x[0] ** 2],
                    (0.0, t_end), x0, method="DOP853", rtol=2.5e-14, atol=1e-14)
    ta = dt.TaylorIntegrator(FORCED, x0, params={"a": a}, tol=1e-13, order=order)
    res = ta.propagate_until(t_end)
    np.testing.assert_allclose(res.state, ref.y[:, -1], rtol=1e-11, atol=1e-11)


def _lag_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [(p.c - x.x) / p.tau, dt.sin(0.05 * t)]


#: a fast first-order lag (an actuator: tau = 0.5 s) beside a slow state
LAG = dt.Model(_lag_rhs, ("x", "y"), (), ("c", "tau"), name="lag_beside_slow")


@pytest.mark.parametrize("order", [12, 20, 30])
def test_a_decayed_fast_lag_does_not_hold_the_step(order: int) -> None:
    """The lag x -> c decays as exp(-t / tau): in floating point it reaches c exactly.
    The stability bound keeps the step inside the Taylor polynomial's stability interval
    while the lag's deviation is nonzero, so that it decays (to exactly 0, as the exact
    solution rounded), and the step is then set by the slow state alone; on the
    magnitude test alone the deviation would settle where the series amplifies it
    neither up nor down (the Jorba-Zou run: a deviation of some 1e-14, steps held at
    the stability interval, 3.7 s at order 17)."""
    c, t_end = 1.0471975511965976, 200.0
    ta = dt.TaylorIntegrator(LAG, [1.3, 0.0], params={"c": c, "tau": 0.5}, tol=1e-12,
                             order=order)
    res = ta.propagate_until(t_end)
    assert res.state[0] == c
    assert res.state[1] == pytest.approx((1.0 - math.cos(0.05 * t_end)) / 0.05, abs=1e-11)
    jz = dt.TaylorIntegrator(LAG, [1.3, 0.0], params={"c": c, "tau": 0.5}, tol=1e-12)
    res_jz = jz.propagate_until(t_end)
    assert res.n_steps < res_jz.n_steps
    assert res.h_max > 2.0 * res_jz.h_max


def test_higher_order_takes_fewer_longer_steps() -> None:
    n = []
    for order in (10, 20, 30):
        ta = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-12,
                                 order=order)
        n.append(ta.propagate_until(KEPLER_PERIOD).n_steps)
    assert n[0] > n[1] > n[2]


def test_at_the_jorba_zou_order_the_step_is_close_to_the_jorba_zou_step() -> None:
    tol = math.exp(-2.0 * (15 - 1) + 1e-6)  # dt.taylor_order(tol) == 15
    assert dt.taylor_order(tol) == 15
    jz = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=tol)
    given = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=tol, order=15)
    _, h_jz = jz.step()
    _, h_given = given.step()
    # (tol)^(1/k) = e^(-2 (p-1)/k) for k = p-1, p: e^-2 and e^(-2 (1 - 1/p))
    assert h_given == pytest.approx(h_jz, rel=0.15)


def test_default_mode_unchanged() -> None:
    """Without order, tol sets the order (Jorba-Zou): the same steps and state as the
    explicit default tol."""
    a = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0})
    b = dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-12)
    ra, rb = a.propagate_until(KEPLER_PERIOD), b.propagate_until(KEPLER_PERIOD)
    assert a.order == b.order == dt.taylor_order(1e-12)
    assert ra.n_steps == rb.n_steps
    assert np.array_equal(ra.state, rb.state)


def test_batch_at_a_given_order_matches_the_integrator() -> None:
    states = np.array([KEPLER_X0, [0.8, 0.0, 0.0, 1.2]])
    xs, outcomes, _ = dt.propagate_batch(KEPLER, states, 2.0, params=[1.0], tol=1e-12,
                                         order=24)
    for row, x in zip(states, xs, strict=True):
        ta = dt.TaylorIntegrator(KEPLER, row, params={"mu": 1.0}, tol=1e-12, order=24)
        assert np.array_equal(ta.propagate_until(2.0).state, x)
    assert list(outcomes) == [int(dt.Outcome.TIME_LIMIT)] * 2


@pytest.mark.parametrize("order", [1, 61, 0, 2.5, "20", True])
def test_bad_order_is_named(order: Any) -> None:
    with pytest.raises(ValueError, match=f"order must be an integer in \\[2, 60\\], got "
                                         f"{order!r}"):
        dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=1e-10, order=order)


@pytest.mark.parametrize("tol", [0.0, 1.0, -1e-9, 2.0])
def test_bad_tol_at_a_given_order_is_named(tol: float) -> None:
    with pytest.raises(ValueError, match=f"tol must be in \\(0, 1\\), got {tol!r}"):
        dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, tol=tol, order=20)


def test_order_alone_names_what_is_missing() -> None:
    with pytest.raises(ValueError, match="order=20 alone: give tol too"):
        dt.TaylorIntegrator(KEPLER, KEPLER_X0, params={"mu": 1.0}, order=20)


def test_batch_bad_order_is_named() -> None:
    with pytest.raises(ValueError, match="got 70"):
        dt.propagate_batch(KEPLER, np.array([KEPLER_X0]), 1.0, params=[1.0], order=70)
