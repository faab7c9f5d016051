"""Differential-transformation recurrences of the elementary operations.

Each function computes the order-k coefficient of one node from the orders
0..k of its arguments (and 0..k-1 of itself). Coefficients are kept at unit
scale, ``c[i, k] = x_i^(k)(t0) / k!``; the paper's spectrum on a step of
length h is ``X(k) = c[i, k] h^k`` (eq. 1), so ``x(t0 + h) = sum_k X(k)`` (eq. 11)
and the recurrences below are the paper's T-function algebra written for
that scale: sums term by term, products by Cauchy convolution, quotient,
square root, power, exponential, logarithm, sine/cosine together, tangent,
hyperbolic tangent, arc tangents.

``d[i, k, m, l]`` holds the derivative of ``c[i, k]`` along seed direction
``LANES m + l`` (forward-mode derivatives carried on the spectra): a 4-d view
of the kernel's ``d[i, k, direction]``, whose directions are padded with zero
seeds to ``nb`` blocks of ``LANES``. Each ``*_d`` function is the exact
derivative of its primal recurrence, runs after it at the same order (the
derivatives never feed the primal spectra) and works block by block with one
accumulator per lane: the lanes are independent chains of the same
arithmetic, at constant offsets, which the compiler keeps in registers and
packs into SIMD operations (an accumulation in ``d`` itself over a runtime
number of directions can do neither).

Everything here is compiled by numba and called from the generated kernels
(:mod:`.codegen`); it has no Python-level API.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# mypy: ignore-errors

_OPTS = {"cache": True, "nogil": True, "error_model": "numpy"}

#: directions per block of the ``*_d`` recurrences
LANES = 4


# --- sums and scaling ---------------------------------------------------------

@njit(**_OPTS)
def add(c, i, a, b, k):
    c[i, k] = c[a, k] + c[b, k]


@njit(**_OPTS)
def add_d(c, d, nb, i, a, b, k):
    for m in range(nb):
        x0 = d[a, k, m, 0] + d[b, k, m, 0]
        x1 = d[a, k, m, 1] + d[b, k, m, 1]
        x2 = d[a, k, m, 2] + d[b, k, m, 2]
        x3 = d[a, k, m, 3] + d[b, k, m, 3]
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


@njit(**_OPTS)
def sub(c, i, a, b, k):
    c[i, k] = c[a, k] - c[b, k]


@njit(**_OPTS)
def sub_d(c, d, nb, i, a, b, k):
    for m in range(nb):
        x0 = d[a, k, m, 0] - d[b, k, m, 0]
        x1 = d[a, k, m, 1] - d[b, k, m, 1]
        x2 = d[a, k, m, 2] - d[b, k, m, 2]
        x3 = d[a, k, m, 3] - d[b, k, m, 3]
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


@njit(**_OPTS)
def neg(c, i, a, k):
    c[i, k] = -c[a, k]


@njit(**_OPTS)
def neg_d(c, d, nb, i, a, k):
    for m in range(nb):
        x0 = -d[a, k, m, 0]
        x1 = -d[a, k, m, 1]
        x2 = -d[a, k, m, 2]
        x3 = -d[a, k, m, 3]
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


@njit(**_OPTS)
def scale(c, i, a, s, k):
    """x * s with s constant over the step (a level-0 node)."""
    c[i, k] = c[a, k] * c[s, 0]


@njit(**_OPTS)
def scale_d(c, d, nb, i, a, s, k):
    cs = c[s, 0]
    ca = c[a, k]
    for m in range(nb):
        x0 = d[a, k, m, 0] * cs + ca * d[s, 0, m, 0]
        x1 = d[a, k, m, 1] * cs + ca * d[s, 0, m, 1]
        x2 = d[a, k, m, 2] * cs + ca * d[s, 0, m, 2]
        x3 = d[a, k, m, 3] * cs + ca * d[s, 0, m, 3]
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


# --- products and quotients ---------------------------------------------------

@njit(**_OPTS)
def mul(c, i, a, b, k):
    """Cauchy product: (XY)(k) = sum_l X(k-l) Y(l)."""
    s = 0.0
    for j in range(k + 1):
        s += c[a, k - j] * c[b, j]
    c[i, k] = s


@njit(**_OPTS)
def mul_d(c, d, nb, i, a, b, k):
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(k + 1):
            ca = c[a, k - j]
            cb = c[b, j]
            s0 += d[a, k - j, m, 0] * cb + ca * d[b, j, m, 0]
            s1 += d[a, k - j, m, 1] * cb + ca * d[b, j, m, 1]
            s2 += d[a, k - j, m, 2] * cb + ca * d[b, j, m, 2]
            s3 += d[a, k - j, m, 3] * cb + ca * d[b, j, m, 3]
        d[i, k, m, 0] = s0
        d[i, k, m, 1] = s1
        d[i, k, m, 2] = s2
        d[i, k, m, 3] = s3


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
def square_d(c, d, nb, i, a, k):
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(k + 1):
            ca = 2.0 * c[a, j]
            s0 += ca * d[a, k - j, m, 0]
            s1 += ca * d[a, k - j, m, 1]
            s2 += ca * d[a, k - j, m, 2]
            s3 += ca * d[a, k - j, m, 3]
        d[i, k, m, 0] = s0
        d[i, k, m, 1] = s1
        d[i, k, m, 2] = s2
        d[i, k, m, 3] = s3


@njit(**_OPTS)
def div(c, i, a, b, k):
    """w = a / b: w(k) = (a(k) - sum_{j=1..k} b(j) w(k-j)) / b(0)."""
    s = c[a, k]
    for j in range(1, k + 1):
        s -= c[b, j] * c[i, k - j]
    c[i, k] = s / c[b, 0]


@njit(**_OPTS)
def div_d(c, d, nb, i, a, b, k):
    b0 = c[b, 0]
    for m in range(nb):
        s0 = d[a, k, m, 0]
        s1 = d[a, k, m, 1]
        s2 = d[a, k, m, 2]
        s3 = d[a, k, m, 3]
        for j in range(k + 1):
            cw = c[i, k - j]
            s0 -= d[b, j, m, 0] * cw
            s1 -= d[b, j, m, 1] * cw
            s2 -= d[b, j, m, 2] * cw
            s3 -= d[b, j, m, 3] * cw
        for j in range(1, k + 1):
            cb = c[b, j]
            s0 -= cb * d[i, k - j, m, 0]
            s1 -= cb * d[i, k - j, m, 1]
            s2 -= cb * d[i, k - j, m, 2]
            s3 -= cb * d[i, k - j, m, 3]
        d[i, k, m, 0] = s0 / b0
        d[i, k, m, 1] = s1 / b0
        d[i, k, m, 2] = s2 / b0
        d[i, k, m, 3] = s3 / b0


@njit(**_OPTS)
def div_const(c, i, a, b, k):
    """w = a / b with b constant over the step."""
    c[i, k] = c[a, k] / c[b, 0]


@njit(**_OPTS)
def div_const_d(c, d, nb, i, a, b, k):
    b0 = c[b, 0]
    w = c[i, k]
    for m in range(nb):
        x0 = (d[a, k, m, 0] - w * d[b, 0, m, 0]) / b0
        x1 = (d[a, k, m, 1] - w * d[b, 0, m, 1]) / b0
        x2 = (d[a, k, m, 2] - w * d[b, 0, m, 2]) / b0
        x3 = (d[a, k, m, 3] - w * d[b, 0, m, 3]) / b0
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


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
def sqrt_d(c, d, nb, i, a, k):
    w0 = c[i, 0]
    for m in range(nb):
        s0 = d[a, k, m, 0]
        s1 = d[a, k, m, 1]
        s2 = d[a, k, m, 2]
        s3 = d[a, k, m, 3]
        for j in range(1, k + 1):
            cw = 2.0 * c[i, j]
            s0 -= cw * d[i, k - j, m, 0]
            s1 -= cw * d[i, k - j, m, 1]
            s2 -= cw * d[i, k - j, m, 2]
            s3 -= cw * d[i, k - j, m, 3]
        d[i, k, m, 0] = s0 / (2.0 * w0)
        d[i, k, m, 1] = s1 / (2.0 * w0)
        d[i, k, m, 2] = s2 / (2.0 * w0)
        d[i, k, m, 3] = s3 / (2.0 * w0)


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
def power_d(c, d, nb, i, a, alpha, k):
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        for m in range(nb):
            x0 = f * d[a, 0, m, 0]
            x1 = f * d[a, 0, m, 1]
            x2 = f * d[a, 0, m, 2]
            x3 = f * d[a, 0, m, 3]
            d[i, 0, m, 0] = x0
            d[i, 0, m, 1] = x1
            d[i, 0, m, 2] = x2
            d[i, 0, m, 3] = x3
        return
    wk = c[i, k]
    for m in range(nb):
        s0 = -k * d[a, 0, m, 0] * wk
        s1 = -k * d[a, 0, m, 1] * wk
        s2 = -k * d[a, 0, m, 2] * wk
        s3 = -k * d[a, 0, m, 3] * wk
        for j in range(k):
            f = alpha * (k - j) - j
            ca = f * c[a, k - j]
            cw = f * c[i, j]
            s0 += d[a, k - j, m, 0] * cw + ca * d[i, j, m, 0]
            s1 += d[a, k - j, m, 1] * cw + ca * d[i, j, m, 1]
            s2 += d[a, k - j, m, 2] * cw + ca * d[i, j, m, 2]
            s3 += d[a, k - j, m, 3] * cw + ca * d[i, j, m, 3]
        d[i, k, m, 0] = s0 / (k * a0)
        d[i, k, m, 1] = s1 / (k * a0)
        d[i, k, m, 2] = s2 / (k * a0)
        d[i, k, m, 3] = s3 / (k * a0)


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
def exp_d(c, d, nb, i, a, k):
    if k == 0:
        w0 = c[i, 0]
        for m in range(nb):
            x0 = w0 * d[a, 0, m, 0]
            x1 = w0 * d[a, 0, m, 1]
            x2 = w0 * d[a, 0, m, 2]
            x3 = w0 * d[a, 0, m, 3]
            d[i, 0, m, 0] = x0
            d[i, 0, m, 1] = x1
            d[i, 0, m, 2] = x2
            d[i, 0, m, 3] = x3
        return
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(1, k + 1):
            ca = j * c[a, j]
            cw = j * c[i, k - j]
            s0 += d[a, j, m, 0] * cw + ca * d[i, k - j, m, 0]
            s1 += d[a, j, m, 1] * cw + ca * d[i, k - j, m, 1]
            s2 += d[a, j, m, 2] * cw + ca * d[i, k - j, m, 2]
            s3 += d[a, j, m, 3] * cw + ca * d[i, k - j, m, 3]
        d[i, k, m, 0] = s0 / k
        d[i, k, m, 1] = s1 / k
        d[i, k, m, 2] = s2 / k
        d[i, k, m, 3] = s3 / k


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
def log_d(c, d, nb, i, a, k):
    a0 = c[a, 0]
    if k == 0:
        for m in range(nb):
            x0 = d[a, 0, m, 0] / a0
            x1 = d[a, 0, m, 1] / a0
            x2 = d[a, 0, m, 2] / a0
            x3 = d[a, 0, m, 3] / a0
            d[i, 0, m, 0] = x0
            d[i, 0, m, 1] = x1
            d[i, 0, m, 2] = x2
            d[i, 0, m, 3] = x3
        return
    wk = c[i, k]
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(1, k):
            cw = j * c[i, j]
            ca = j * c[a, k - j]
            s0 += d[i, j, m, 0] * ca + cw * d[a, k - j, m, 0]
            s1 += d[i, j, m, 1] * ca + cw * d[a, k - j, m, 1]
            s2 += d[i, j, m, 2] * ca + cw * d[a, k - j, m, 2]
            s3 += d[i, j, m, 3] * ca + cw * d[a, k - j, m, 3]
        d[i, k, m, 0] = (d[a, k, m, 0] - s0 / k - wk * d[a, 0, m, 0]) / a0
        d[i, k, m, 1] = (d[a, k, m, 1] - s1 / k - wk * d[a, 0, m, 1]) / a0
        d[i, k, m, 2] = (d[a, k, m, 2] - s2 / k - wk * d[a, 0, m, 2]) / a0
        d[i, k, m, 3] = (d[a, k, m, 3] - s3 / k - wk * d[a, 0, m, 3]) / a0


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
def sincos_d(c, d, nb, s_row, c_row, a, k):
    if k == 0:
        s0 = c[s_row, 0]
        c0 = c[c_row, 0]
        for m in range(nb):
            x0 = d[a, 0, m, 0]
            x1 = d[a, 0, m, 1]
            x2 = d[a, 0, m, 2]
            x3 = d[a, 0, m, 3]
            d[s_row, 0, m, 0] = c0 * x0
            d[s_row, 0, m, 1] = c0 * x1
            d[s_row, 0, m, 2] = c0 * x2
            d[s_row, 0, m, 3] = c0 * x3
            d[c_row, 0, m, 0] = -s0 * x0
            d[c_row, 0, m, 1] = -s0 * x1
            d[c_row, 0, m, 2] = -s0 * x2
            d[c_row, 0, m, 3] = -s0 * x3
        return
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        q0 = 0.0
        q1 = 0.0
        q2 = 0.0
        q3 = 0.0
        for j in range(1, k + 1):
            ja = j * c[a, j]
            jcc = j * c[c_row, k - j]
            jcs = j * c[s_row, k - j]
            s0 += d[a, j, m, 0] * jcc + ja * d[c_row, k - j, m, 0]
            s1 += d[a, j, m, 1] * jcc + ja * d[c_row, k - j, m, 1]
            s2 += d[a, j, m, 2] * jcc + ja * d[c_row, k - j, m, 2]
            s3 += d[a, j, m, 3] * jcc + ja * d[c_row, k - j, m, 3]
            q0 -= d[a, j, m, 0] * jcs + ja * d[s_row, k - j, m, 0]
            q1 -= d[a, j, m, 1] * jcs + ja * d[s_row, k - j, m, 1]
            q2 -= d[a, j, m, 2] * jcs + ja * d[s_row, k - j, m, 2]
            q3 -= d[a, j, m, 3] * jcs + ja * d[s_row, k - j, m, 3]
        d[s_row, k, m, 0] = s0 / k
        d[s_row, k, m, 1] = s1 / k
        d[s_row, k, m, 2] = s2 / k
        d[s_row, k, m, 3] = s3 / k
        d[c_row, k, m, 0] = q0 / k
        d[c_row, k, m, 1] = q1 / k
        d[c_row, k, m, 2] = q2 / k
        d[c_row, k, m, 3] = q3 / k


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
def tan_like_d(c, d, nb, i, v, a, sgn, k):
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        for m in range(nb):
            x0 = v0 * d[a, 0, m, 0]
            x1 = v0 * d[a, 0, m, 1]
            x2 = v0 * d[a, 0, m, 2]
            x3 = v0 * d[a, 0, m, 3]
            d[i, 0, m, 0] = x0
            d[i, 0, m, 1] = x1
            d[i, 0, m, 2] = x2
            d[i, 0, m, 3] = x3
            d[v, 0, m, 0] = sgn * 2.0 * w0 * x0
            d[v, 0, m, 1] = sgn * 2.0 * w0 * x1
            d[v, 0, m, 2] = sgn * 2.0 * w0 * x2
            d[v, 0, m, 3] = sgn * 2.0 * w0 * x3
        return
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(1, k + 1):
            ja = j * c[a, j]
            jv = j * c[v, k - j]
            s0 += d[a, j, m, 0] * jv + ja * d[v, k - j, m, 0]
            s1 += d[a, j, m, 1] * jv + ja * d[v, k - j, m, 1]
            s2 += d[a, j, m, 2] * jv + ja * d[v, k - j, m, 2]
            s3 += d[a, j, m, 3] * jv + ja * d[v, k - j, m, 3]
        d[i, k, m, 0] = s0 / k
        d[i, k, m, 1] = s1 / k
        d[i, k, m, 2] = s2 / k
        d[i, k, m, 3] = s3 / k
        q0 = 0.0
        q1 = 0.0
        q2 = 0.0
        q3 = 0.0
        for j in range(k + 1):
            cw = 2.0 * sgn * c[i, j]
            q0 += cw * d[i, k - j, m, 0]
            q1 += cw * d[i, k - j, m, 1]
            q2 += cw * d[i, k - j, m, 2]
            q3 += cw * d[i, k - j, m, 3]
        d[v, k, m, 0] = q0
        d[v, k, m, 1] = q1
        d[v, k, m, 2] = q2
        d[v, k, m, 3] = q3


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
def atan_d(c, d, nb, i, dd, a, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    for m in range(nb):
        q0 = 0.0
        q1 = 0.0
        q2 = 0.0
        q3 = 0.0
        for j in range(k + 1):
            ca = 2.0 * c[a, j]
            q0 += ca * d[a, k - j, m, 0]
            q1 += ca * d[a, k - j, m, 1]
            q2 += ca * d[a, k - j, m, 2]
            q3 += ca * d[a, k - j, m, 3]
        d[dd, k, m, 0] = q0
        d[dd, k, m, 1] = q1
        d[dd, k, m, 2] = q2
        d[dd, k, m, 3] = q3
        if k == 0:
            d[i, 0, m, 0] = d[a, 0, m, 0] / d0
            d[i, 0, m, 1] = d[a, 0, m, 1] / d0
            d[i, 0, m, 2] = d[a, 0, m, 2] / d0
            d[i, 0, m, 3] = d[a, 0, m, 3] / d0
            continue
        s0 = k * d[a, k, m, 0] - k * d[dd, 0, m, 0] * wk
        s1 = k * d[a, k, m, 1] - k * d[dd, 0, m, 1] * wk
        s2 = k * d[a, k, m, 2] - k * d[dd, 0, m, 2] * wk
        s3 = k * d[a, k, m, 3] - k * d[dd, 0, m, 3] * wk
        for j in range(1, k):
            jw = j * c[i, j]
            jd = j * c[dd, k - j]
            s0 -= d[i, j, m, 0] * jd + jw * d[dd, k - j, m, 0]
            s1 -= d[i, j, m, 1] * jd + jw * d[dd, k - j, m, 1]
            s2 -= d[i, j, m, 2] * jd + jw * d[dd, k - j, m, 2]
            s3 -= d[i, j, m, 3] * jd + jw * d[dd, k - j, m, 3]
        d[i, k, m, 0] = s0 / (k * d0)
        d[i, k, m, 1] = s1 / (k * d0)
        d[i, k, m, 2] = s2 / (k * d0)
        d[i, k, m, 3] = s3 / (k * d0)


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
def atan2_d(c, d, nb, i, dd, y, x, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    for m in range(nb):
        q0 = 0.0
        q1 = 0.0
        q2 = 0.0
        q3 = 0.0
        for j in range(k + 1):
            cx = 2.0 * c[x, j]
            cy = 2.0 * c[y, j]
            q0 += cx * d[x, k - j, m, 0] + cy * d[y, k - j, m, 0]
            q1 += cx * d[x, k - j, m, 1] + cy * d[y, k - j, m, 1]
            q2 += cx * d[x, k - j, m, 2] + cy * d[y, k - j, m, 2]
            q3 += cx * d[x, k - j, m, 3] + cy * d[y, k - j, m, 3]
        d[dd, k, m, 0] = q0
        d[dd, k, m, 1] = q1
        d[dd, k, m, 2] = q2
        d[dd, k, m, 3] = q3
        if k == 0:
            x0 = c[x, 0]
            y0 = c[y, 0]
            d[i, 0, m, 0] = (x0 * d[y, 0, m, 0] - y0 * d[x, 0, m, 0]) / d0
            d[i, 0, m, 1] = (x0 * d[y, 0, m, 1] - y0 * d[x, 0, m, 1]) / d0
            d[i, 0, m, 2] = (x0 * d[y, 0, m, 2] - y0 * d[x, 0, m, 2]) / d0
            d[i, 0, m, 3] = (x0 * d[y, 0, m, 3] - y0 * d[x, 0, m, 3]) / d0
            continue
        s0 = -k * d[dd, 0, m, 0] * wk
        s1 = -k * d[dd, 0, m, 1] * wk
        s2 = -k * d[dd, 0, m, 2] * wk
        s3 = -k * d[dd, 0, m, 3] * wk
        for j in range(k):
            f = j + 1.0
            xa = f * c[x, k - 1 - j]
            yb = f * c[y, j + 1]
            ya = f * c[y, k - 1 - j]
            xb = f * c[x, j + 1]
            s0 += (d[x, k - 1 - j, m, 0] * yb + xa * d[y, j + 1, m, 0]
                   - d[y, k - 1 - j, m, 0] * xb - ya * d[x, j + 1, m, 0])
            s1 += (d[x, k - 1 - j, m, 1] * yb + xa * d[y, j + 1, m, 1]
                   - d[y, k - 1 - j, m, 1] * xb - ya * d[x, j + 1, m, 1])
            s2 += (d[x, k - 1 - j, m, 2] * yb + xa * d[y, j + 1, m, 2]
                   - d[y, k - 1 - j, m, 2] * xb - ya * d[x, j + 1, m, 2])
            s3 += (d[x, k - 1 - j, m, 3] * yb + xa * d[y, j + 1, m, 3]
                   - d[y, k - 1 - j, m, 3] * xb - ya * d[x, j + 1, m, 3])
        for j in range(1, k):
            jw = j * c[i, j]
            jd = j * c[dd, k - j]
            s0 -= d[i, j, m, 0] * jd + jw * d[dd, k - j, m, 0]
            s1 -= d[i, j, m, 1] * jd + jw * d[dd, k - j, m, 1]
            s2 -= d[i, j, m, 2] * jd + jw * d[dd, k - j, m, 2]
            s3 -= d[i, j, m, 3] * jd + jw * d[dd, k - j, m, 3]
        d[i, k, m, 0] = s0 / (k * d0)
        d[i, k, m, 1] = s1 / (k * d0)
        d[i, k, m, 2] = s2 / (k * d0)
        d[i, k, m, 3] = s3 / (k * d0)


# --- piecewise-analytic operations (branch fixed over a step) -------------------------

@njit(**_OPTS)
def sgnsq(c, i, a, sgn, k):
    """x|x| = sgn x^2 on a step where x keeps the sign sgn."""
    square(c, i, a, k)
    c[i, k] *= sgn


@njit(**_OPTS)
def sgnsq_d(c, d, nb, i, a, sgn, k):
    for m in range(nb):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        s3 = 0.0
        for j in range(k + 1):
            ca = 2.0 * c[a, j]
            s0 += ca * d[a, k - j, m, 0]
            s1 += ca * d[a, k - j, m, 1]
            s2 += ca * d[a, k - j, m, 2]
            s3 += ca * d[a, k - j, m, 3]
        d[i, k, m, 0] = s0 * sgn
        d[i, k, m, 1] = s1 * sgn
        d[i, k, m, 2] = s2 * sgn
        d[i, k, m, 3] = s3 * sgn


@njit(**_OPTS)
def select(c, i, a, b, sgn, k):
    """where(cond, a, b) on a step where cond keeps the sign sgn."""
    c[i, k] = c[a, k] if sgn > 0 else c[b, k]


@njit(**_OPTS)
def select_d(c, d, nb, i, a, b, sgn, k):
    src = a if sgn > 0 else b
    for m in range(nb):
        x0 = d[src, k, m, 0]
        x1 = d[src, k, m, 1]
        x2 = d[src, k, m, 2]
        x3 = d[src, k, m, 3]
        d[i, k, m, 0] = x0
        d[i, k, m, 1] = x1
        d[i, k, m, 2] = x2
        d[i, k, m, 3] = x3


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
