"""Spectra of every elementary operation against an independent series (sympy).

One model holds every operation: state y_i has y_i' = op_i(a(t), b(t)), so
the order-(k+1) coefficient of y_i is the k-th Taylor coefficient of op_i
divided by k+1. The first 8 coefficients are compared with sympy's series
to 1e-13 relative, and the derivative of the step's end with respect to a
parameter (forward-mode duals) with sympy's derivative of the series.
"""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from airship_dt_control import dt

T0 = 0.3
ORDER = 12
H = 0.02


def a_of(t, p):  # a generic positive time function with a parameter
    return p + 0.3 * t - 0.2 * t * t + 0.1 * t * t * t


def b_of(t, p):
    return 0.4 - 0.5 * t + 0.25 * p * t * t


#: name -> function of (a, b) over the engine's type (and sympy's)
CASES = {
    "add": (lambda a, b: a + b, lambda a, b: a + b),
    "sub": (lambda a, b: a - b, lambda a, b: a - b),
    "mul": (lambda a, b: a * b, lambda a, b: a * b),
    "div": (lambda a, b: a / (b + 2.0), lambda a, b: a / (b + 2)),
    "neg": (lambda a, b: -a, lambda a, b: -a),
    "scale_const": (lambda a, b: 3.5 * a, lambda a, b: sp.Rational(7, 2) * a),
    "add_const": (lambda a, b: a + 2.5, lambda a, b: a + sp.Rational(5, 2)),
    "rdiv_const": (lambda a, b: 2.0 / a, lambda a, b: 2 / a),
    "square": (lambda a, b: dt.square(b), lambda a, b: b**2),
    "int_power5": (lambda a, b: b**5, lambda a, b: b**5),
    "int_power_neg3": (lambda a, b: a**-3, lambda a, b: a**-3),
    "real_power": (lambda a, b: a**1.7, lambda a, b: a ** sp.Float(1.7, 30)),
    "sqrt": (lambda a, b: dt.sqrt(a), lambda a, b: sp.sqrt(a)),
    "exp": (lambda a, b: dt.exp(b), lambda a, b: sp.exp(b)),
    "log": (lambda a, b: dt.log(a), lambda a, b: sp.log(a)),
    "sin": (lambda a, b: dt.sin(3.0 * b), lambda a, b: sp.sin(3 * b)),
    "cos": (lambda a, b: dt.cos(2.0 * a), lambda a, b: sp.cos(2 * a)),
    "sin_cos_pair": (lambda a, b: dt.sin(b) * dt.cos(b), lambda a, b: sp.sin(b) * sp.cos(b)),
    "tan": (lambda a, b: dt.tan(b), lambda a, b: sp.tan(b)),
    "tanh": (lambda a, b: dt.tanh(2.0 * b), lambda a, b: sp.tanh(2 * b)),
    "atan": (lambda a, b: dt.atan(2.0 * b), lambda a, b: sp.atan(2 * b)),
    "atan2": (lambda a, b: dt.atan2(b, a), lambda a, b: sp.atan2(b, a)),
    "atan2_q2": (lambda a, b: dt.atan2(a, b - 1.0), lambda a, b: sp.atan2(a, b - 1)),
    "sign_square_pos": (lambda a, b: dt.sign_square(a), lambda a, b: a**2),
    "sign_square_neg": (lambda a, b: dt.sign_square(-a), lambda a, b: -(a**2)),
    "where_pos": (lambda a, b: dt.where(a, a * b, b), lambda a, b: a * b),
    "where_neg": (lambda a, b: dt.where(-a, a * b, dt.exp(b)), lambda a, b: sp.exp(b)),
    "time_expr_pow": (lambda a, b: dt.power(a, b), lambda a, b: a**b),
}
NAMES = tuple(CASES)
P0 = 0.9


def _model() -> dt.Model:
    def rhs(t, x, u, p):
        a, b = a_of(t, p.p), b_of(t, p.p)
        return [CASES[n][0](a, b) for n in NAMES]

    return dt.Model(rhs, NAMES, (), ("p",), name="all_operations")


MODEL = _model()


@pytest.fixture(scope="module")
def stepped():
    ta = dt.TaylorIntegrator(MODEL, np.zeros(len(NAMES)), time=T0, params=[P0],
                             order=ORDER, fixed_step=H)
    res = ta.propagate_for(H, sensitivities=dt.Sensitivity(params=["p"]))
    assert res.outcome is dt.Outcome.TIME_LIMIT
    return ta, res


@functools.cache
def _series(name: str, nterms: int, d_dp: bool = False) -> tuple[float, ...]:
    """Taylor coefficients in tau of op(a(t0 + tau), b(t0 + tau)) (or of its
    derivative in p) at p = P0: the function is written in sympy, evaluated in
    mpmath at 40 digits, and differentiated there (independent of the engine)."""
    t, p = sp.symbols("t p")
    fn = sp.lambdify((t, p), CASES[name][1](a_of(t, p), b_of(t, p)), "mpmath")
    with mpmath.workdps(40):
        out = []
        for k in range(nterms):
            order = (k, 1) if d_dp else (k, 0)
            val = mpmath.diff(fn, (mpmath.mpf(T0), mpmath.mpf(P0)), order)
            out.append(float(val / mpmath.factorial(k)))
    return tuple(out)


@pytest.mark.parametrize("name", NAMES)
def test_first_coefficients_match_sympy(stepped, name):
    ta, _ = stepped
    i = NAMES.index(name)
    coef = ta.last_step_coefficients[i]
    ref = _series(name, 8)
    scale = max(1.0, abs(ref[0]))
    for k in range(8):
        got = coef[k + 1] * (k + 1)  # y' = op: y(k+1) = op(k) / (k+1)
        assert got == pytest.approx(ref[k], rel=1e-13, abs=1e-13 * scale), \
            f"{name}: coefficient {k}: {got!r} vs {ref[k]!r}"


@pytest.mark.parametrize("name", NAMES)
def test_parameter_derivative_of_step_matches_sympy(stepped, name):
    _, res = stepped
    i = NAMES.index(name)
    ref = _series(name, ORDER, d_dp=True)
    # y(t0 + H) = sum_k F_k H^(k+1) / (k+1), so dy/dp sums the series of dF/dp
    expected = math.fsum(ref[k] * H ** (k + 1) / (k + 1) for k in range(ORDER))
    got = float(res.jacobian[i, 0])
    assert got == pytest.approx(expected, rel=1e-12, abs=1e-15), name


def test_sign_change_ends_the_step_on_the_zero():
    """x|x| with x = 1 - t: the step stops exactly where x changes sign."""

    def rhs(t, x, u, p):
        return [dt.sign_square(1.0 - t)]

    m = dt.Model(rhs, ("y",), name="sgnsq_switch")
    ta = dt.TaylorIntegrator(m, [0.0], tol=1e-14)
    res = ta.propagate_until(2.0)
    assert res.outcome is dt.Outcome.TIME_LIMIT
    # exact: int_0^2 (1-t)|1-t| dt = 1/3 - 1/3 = 0
    assert res.state[0] == pytest.approx(0.0, abs=1e-14)
    assert math.isfinite(res.h_min)


def test_switch_starting_exactly_at_zero_takes_the_branch_it_moves_into():
    """y' = -1 from y = 0: z' = y|y| must use the negative branch from the start
    (exact z(1) = -1/3), not the branch held before."""

    def rhs(t, x, u, p):
        return [-1.0, dt.sign_square(x.y)]

    m = dt.Model(rhs, ("y", "z"), name="switch_from_zero")
    ta = dt.TaylorIntegrator(m, [0.0, 0.0], tol=1e-14)
    res = ta.propagate_until(1.0)
    assert res.state[1] == pytest.approx(-1.0 / 3.0, rel=1e-13)
