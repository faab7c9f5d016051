"""Differential-transformation recurrences of the elementary operations.

Each function computes the order-k coefficient of one node from the orders
0..k of its arguments (and 0..k-1 of itself). Coefficients are kept at unit
scale, ``c[i, k] = x_i^(k)(t0) / k!``; the paper's spectrum on a step of
length h is ``X(k) = c[i, k] h^k`` (eq. 1), so ``x(t0 + h) = sum_k X(k)`` (eq. 11)
and the recurrences below are the paper's T-function algebra written for
that scale: sums term by term, products by Cauchy convolution, quotient,
square root, power, exponential, logarithm, sine/cosine together, tangent,
hyperbolic tangent, arc tangents.

``d[i, k, m]`` holds the derivative of ``c[i, k]`` along seed direction m
(forward-mode derivatives carried on the spectra). Each ``*_d`` function is
the exact derivative of its primal recurrence; ``nd`` is the number of
directions (0: no sensitivities).

Everything here is compiled by numba and called from the generated kernels
(:mod:`.codegen`); it has no Python-level API.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# mypy: ignore-errors

_OPTS = {"cache": True, "nogil": True, "error_model": "numpy"}


# --- sums and scaling ---------------------------------------------------------

@njit(**_OPTS)
def add(c, i, a, b, k):
    c[i, k] = c[a, k] + c[b, k]


@njit(**_OPTS)
def add_d(c, d, nd, i, a, b, k):
    for m in range(nd):
        d[i, k, m] = d[a, k, m] + d[b, k, m]


@njit(**_OPTS)
def sub(c, i, a, b, k):
    c[i, k] = c[a, k] - c[b, k]


@njit(**_OPTS)
def sub_d(c, d, nd, i, a, b, k):
    for m in range(nd):
        d[i, k, m] = d[a, k, m] - d[b, k, m]


@njit(**_OPTS)
def neg(c, i, a, k):
    c[i, k] = -c[a, k]


@njit(**_OPTS)
def neg_d(c, d, nd, i, a, k):
    for m in range(nd):
        d[i, k, m] = -d[a, k, m]


@njit(**_OPTS)
def scale(c, i, a, s, k):
    """x * s with s constant over the step (a level-0 node)."""
    c[i, k] = c[a, k] * c[s, 0]


@njit(**_OPTS)
def scale_d(c, d, nd, i, a, s, k):
    cs = c[s, 0]
    ca = c[a, k]
    for m in range(nd):
        d[i, k, m] = d[a, k, m] * cs + ca * d[s, 0, m]


# --- products and quotients ---------------------------------------------------

@njit(**_OPTS)
def mul(c, i, a, b, k):
    """Cauchy product: (XY)(k) = sum_l X(k-l) Y(l)."""
    s = 0.0
    for j in range(k + 1):
        s += c[a, k - j] * c[b, j]
    c[i, k] = s


@njit(**_OPTS)
def mul_d(c, d, nd, i, a, b, k):
    for m in range(nd):
        d[i, k, m] = 0.0
    for j in range(k + 1):
        ca = c[a, k - j]
        cb = c[b, j]
        for m in range(nd):
            d[i, k, m] += d[a, k - j, m] * cb + ca * d[b, j, m]


@njit(**_OPTS)
def square(c, i, a, k):
    """x^2: half a convolution."""
    s = 0.0
    for j in range((k + 1) // 2):
        s += c[a, j] * c[a, k - j]
    s *= 2.0
    if k % 2 == 0:
        s += c[a, k // 2] * c[a, k // 2]
    c[i, k] = s


@njit(**_OPTS)
def square_d(c, d, nd, i, a, k):
    for m in range(nd):
        d[i, k, m] = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        for m in range(nd):
            d[i, k, m] += ca * d[a, k - j, m]


@njit(**_OPTS)
def div(c, i, a, b, k):
    """w = a / b: w(k) = (a(k) - sum_{j=1..k} b(j) w(k-j)) / b(0)."""
    s = c[a, k]
    for j in range(1, k + 1):
        s -= c[b, j] * c[i, k - j]
    c[i, k] = s / c[b, 0]


@njit(**_OPTS)
def div_d(c, d, nd, i, a, b, k):
    b0 = c[b, 0]
    for m in range(nd):
        d[i, k, m] = d[a, k, m]
    for j in range(k + 1):
        cw = c[i, k - j]
        for m in range(nd):
            d[i, k, m] -= d[b, j, m] * cw
    for j in range(1, k + 1):
        cb = c[b, j]
        for m in range(nd):
            d[i, k, m] -= cb * d[i, k - j, m]
    for m in range(nd):
        d[i, k, m] /= b0


@njit(**_OPTS)
def div_const(c, i, a, b, k):
    """w = a / b with b constant over the step."""
    c[i, k] = c[a, k] / c[b, 0]


@njit(**_OPTS)
def div_const_d(c, d, nd, i, a, b, k):
    b0 = c[b, 0]
    w = c[i, k]
    for m in range(nd):
        d[i, k, m] = (d[a, k, m] - w * d[b, 0, m]) / b0


# --- algebraic functions --------------------------------------------------------

@njit(**_OPTS)
def sqrt(c, i, a, k):
    """w = sqrt(a): w(k) = (a(k) - sum_{j=1..k-1} w(j) w(k-j)) / (2 w(0))."""
    if k == 0:
        c[i, 0] = math.sqrt(c[a, 0])
        return
    s = c[a, k]
    for j in range(1, k):
        s -= c[i, j] * c[i, k - j]
    c[i, k] = s / (2.0 * c[i, 0])


@njit(**_OPTS)
def sqrt_d(c, d, nd, i, a, k):
    w0 = c[i, 0]
    for m in range(nd):
        d[i, k, m] = d[a, k, m]
    for j in range(1, k + 1):
        cw = 2.0 * c[i, j]
        for m in range(nd):
            d[i, k, m] -= cw * d[i, k - j, m]
    for m in range(nd):
        d[i, k, m] /= 2.0 * w0


@njit(**_OPTS)
def power(c, i, a, alpha, k):
    """w = a^alpha (real alpha): k a(0) w(k) = sum_{j<k} (alpha(k-j) - j) a(k-j) w(j)."""
    if k == 0:
        c[i, 0] = c[a, 0] ** alpha
        return
    s = 0.0
    for j in range(k):
        s += (alpha * (k - j) - j) * c[a, k - j] * c[i, j]
    c[i, k] = s / (k * c[a, 0])


@njit(**_OPTS)
def power_d(c, d, nd, i, a, alpha, k):
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        for m in range(nd):
            d[i, 0, m] = f * d[a, 0, m]
        return
    for m in range(nd):
        d[i, k, m] = -k * d[a, 0, m] * c[i, k]
    for j in range(k):
        f = alpha * (k - j) - j
        ca = f * c[a, k - j]
        cw = f * c[i, j]
        for m in range(nd):
            d[i, k, m] += d[a, k - j, m] * cw + ca * d[i, j, m]
    for m in range(nd):
        d[i, k, m] /= k * a0


# --- exponential and logarithm ----------------------------------------------------

@njit(**_OPTS)
def exp(c, i, a, k):
    """w = exp(a): k w(k) = sum_{j=1..k} j a(j) w(k-j)."""
    if k == 0:
        c[i, 0] = math.exp(c[a, 0])
        return
    s = 0.0
    for j in range(1, k + 1):
        s += j * c[a, j] * c[i, k - j]
    c[i, k] = s / k


@njit(**_OPTS)
def exp_d(c, d, nd, i, a, k):
    if k == 0:
        w0 = c[i, 0]
        for m in range(nd):
            d[i, 0, m] = w0 * d[a, 0, m]
        return
    for m in range(nd):
        d[i, k, m] = 0.0
    for j in range(1, k + 1):
        ca = j * c[a, j]
        cw = j * c[i, k - j]
        for m in range(nd):
            d[i, k, m] += d[a, j, m] * cw + ca * d[i, k - j, m]
    for m in range(nd):
        d[i, k, m] /= k


@njit(**_OPTS)
def log(c, i, a, k):
    """w = ln(a): a(0) w(k) = a(k) - (1/k) sum_{j=1..k-1} j w(j) a(k-j)."""
    if k == 0:
        c[i, 0] = math.log(c[a, 0])
        return
    s = 0.0
    for j in range(1, k):
        s += j * c[i, j] * c[a, k - j]
    c[i, k] = (c[a, k] - s / k) / c[a, 0]


@njit(**_OPTS)
def log_d(c, d, nd, i, a, k):
    a0 = c[a, 0]
    if k == 0:
        for m in range(nd):
            d[i, 0, m] = d[a, 0, m] / a0
        return
    for m in range(nd):
        d[i, k, m] = 0.0
    for j in range(1, k):
        cw = j * c[i, j]
        ca = j * c[a, k - j]
        for m in range(nd):
            d[i, k, m] += d[i, j, m] * ca + cw * d[a, k - j, m]
    wk = c[i, k]
    for m in range(nd):
        d[i, k, m] = (d[a, k, m] - d[i, k, m] / k - wk * d[a, 0, m]) / a0


# --- trigonometric and hyperbolic ----------------------------------------------------

@njit(**_OPTS)
def sincos(c, s_row, c_row, a, k):
    """s = sin(a), co = cos(a) together:
    k s(k) = sum j a(j) co(k-j),  k co(k) = -sum j a(j) s(k-j)."""
    if k == 0:
        c[s_row, 0] = math.sin(c[a, 0])
        c[c_row, 0] = math.cos(c[a, 0])
        return
    ss = 0.0
    sc = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        ss += ja * c[c_row, k - j]
        sc += ja * c[s_row, k - j]
    c[s_row, k] = ss / k
    c[c_row, k] = -sc / k


@njit(**_OPTS)
def sincos_d(c, d, nd, s_row, c_row, a, k):
    if k == 0:
        s0 = c[s_row, 0]
        c0 = c[c_row, 0]
        for m in range(nd):
            d[s_row, 0, m] = c0 * d[a, 0, m]
            d[c_row, 0, m] = -s0 * d[a, 0, m]
        return
    for m in range(nd):
        d[s_row, k, m] = 0.0
        d[c_row, k, m] = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jcc = j * c[c_row, k - j]
        jcs = j * c[s_row, k - j]
        for m in range(nd):
            dja = d[a, j, m]
            d[s_row, k, m] += dja * jcc + ja * d[c_row, k - j, m]
            d[c_row, k, m] -= dja * jcs + ja * d[s_row, k - j, m]
    for m in range(nd):
        d[s_row, k, m] /= k
        d[c_row, k, m] /= k


@njit(**_OPTS)
def tan_like(c, i, v, a, sgn, k):
    """w = tan(a) (sgn = +1, v = 1 + w^2) or tanh(a) (sgn = -1, v = 1 - w^2).

    k w(k) = sum_{j=1..k} j a(j) v(k-j); then v(k) from the square of w.
    """
    if k == 0:
        w0 = math.tan(c[a, 0]) if sgn > 0 else math.tanh(c[a, 0])
        c[i, 0] = w0
        c[v, 0] = 1.0 + sgn * w0 * w0
        return
    s = 0.0
    for j in range(1, k + 1):
        s += j * c[a, j] * c[v, k - j]
    c[i, k] = s / k
    q = 0.0
    for j in range(k + 1):
        q += c[i, j] * c[i, k - j]
    c[v, k] = sgn * q


@njit(**_OPTS)
def tan_like_d(c, d, nd, i, v, a, sgn, k):
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        for m in range(nd):
            d[i, 0, m] = v0 * d[a, 0, m]
            d[v, 0, m] = sgn * 2.0 * w0 * d[i, 0, m]
        return
    for m in range(nd):
        d[i, k, m] = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jv = j * c[v, k - j]
        for m in range(nd):
            d[i, k, m] += d[a, j, m] * jv + ja * d[v, k - j, m]
    for m in range(nd):
        d[i, k, m] /= k
        d[v, k, m] = 0.0
    for j in range(k + 1):
        cw = 2.0 * sgn * c[i, j]
        for m in range(nd):
            d[v, k, m] += cw * d[i, k - j, m]


@njit(**_OPTS)
def atan(c, i, dd, a, k):
    """w = atan(a) with dd = 1 + a^2: sum_{j=1..k} j w(j) dd(k-j) = k a(k)."""
    q = 0.0
    for j in range(k + 1):
        q += c[a, j] * c[a, k - j]
    c[dd, k] = q + (1.0 if k == 0 else 0.0)
    if k == 0:
        c[i, 0] = math.atan(c[a, 0])
        return
    s = k * c[a, k]
    for j in range(1, k):
        s -= j * c[i, j] * c[dd, k - j]
    c[i, k] = s / (k * c[dd, 0])


@njit(**_OPTS)
def atan_d(c, d, nd, i, dd, a, k):
    for m in range(nd):
        d[dd, k, m] = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        for m in range(nd):
            d[dd, k, m] += ca * d[a, k - j, m]
    d0 = c[dd, 0]
    if k == 0:
        for m in range(nd):
            d[i, 0, m] = d[a, 0, m] / d0
        return
    for m in range(nd):
        d[i, k, m] = k * d[a, k, m] - k * d[dd, 0, m] * c[i, k]
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        for m in range(nd):
            d[i, k, m] -= d[i, j, m] * jd + jw * d[dd, k - j, m]
    for m in range(nd):
        d[i, k, m] /= k * d0


@njit(**_OPTS)
def atan2(c, i, dd, y, x, k):
    """w = atan2(y, x) with dd = x^2 + y^2: sum_{j=1..k} j w(j) dd(k-j) = e(k-1),
    e the spectrum of x y' - y x'."""
    q = 0.0
    for j in range(k + 1):
        q += c[x, j] * c[x, k - j] + c[y, j] * c[y, k - j]
    c[dd, k] = q
    if k == 0:
        c[i, 0] = math.atan2(c[y, 0], c[x, 0])
        return
    e = 0.0
    for j in range(k):
        e += (j + 1) * (c[x, k - 1 - j] * c[y, j + 1] - c[y, k - 1 - j] * c[x, j + 1])
    for j in range(1, k):
        e -= j * c[i, j] * c[dd, k - j]
    c[i, k] = e / (k * c[dd, 0])


@njit(**_OPTS)
def atan2_d(c, d, nd, i, dd, y, x, k):
    for m in range(nd):
        d[dd, k, m] = 0.0
    for j in range(k + 1):
        cx = 2.0 * c[x, j]
        cy = 2.0 * c[y, j]
        for m in range(nd):
            d[dd, k, m] += cx * d[x, k - j, m] + cy * d[y, k - j, m]
    d0 = c[dd, 0]
    if k == 0:
        x0 = c[x, 0]
        y0 = c[y, 0]
        for m in range(nd):
            d[i, 0, m] = (x0 * d[y, 0, m] - y0 * d[x, 0, m]) / d0
        return
    for m in range(nd):
        d[i, k, m] = -k * d[dd, 0, m] * c[i, k]
    for j in range(k):
        f = j + 1.0
        xa = f * c[x, k - 1 - j]
        yb = f * c[y, j + 1]
        ya = f * c[y, k - 1 - j]
        xb = f * c[x, j + 1]
        for m in range(nd):
            d[i, k, m] += (d[x, k - 1 - j, m] * yb + xa * d[y, j + 1, m]
                           - d[y, k - 1 - j, m] * xb - ya * d[x, j + 1, m])
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        for m in range(nd):
            d[i, k, m] -= d[i, j, m] * jd + jw * d[dd, k - j, m]
    for m in range(nd):
        d[i, k, m] /= k * d0


# --- piecewise-analytic operations (branch fixed over a step) -------------------------

@njit(**_OPTS)
def sgnsq(c, i, a, sgn, k):
    """x|x| = sgn x^2 on a step where x keeps the sign sgn."""
    square(c, i, a, k)
    c[i, k] *= sgn


@njit(**_OPTS)
def sgnsq_d(c, d, nd, i, a, sgn, k):
    square_d(c, d, nd, i, a, k)
    for m in range(nd):
        d[i, k, m] *= sgn


@njit(**_OPTS)
def select(c, i, a, b, sgn, k):
    """where(cond, a, b) on a step where cond keeps the sign sgn."""
    c[i, k] = c[a, k] if sgn > 0 else c[b, k]


@njit(**_OPTS)
def select_d(c, d, nd, i, a, b, sgn, k):
    src = a if sgn > 0 else b
    for m in range(nd):
        d[i, k, m] = d[src, k, m]


@njit(**_OPTS)
def choose_sign(value, current, locked):
    """Branch of a switch at a step's start: the sign of its condition, unless
    the previous step ended on its zero (then the branch was set there)."""
    if locked:
        return current
    if value > 0.0:
        return 1.0
    if value < 0.0:
        return -1.0
    return current


# keep numpy imported for the generated modules' namespace
_ = np
