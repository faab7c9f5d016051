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
(forward-mode derivatives carried on the spectra), the directions padded with
zero seeds to a multiple of ``LANES``. Each ``*_d`` recurrence is the exact
derivative of its primal recurrence (the primal's derivative written out term by
term, or, where that is cheaper, the chain rule on the series, equal to it in
exact arithmetic: sine and cosine), runs after it at the same order (the
derivatives never feed the primal spectra) and works on a group of adjacent
directions with one accumulator per lane: the lanes are independent chains of
the same arithmetic, which the compiler keeps in registers and packs into SIMD
operations (an accumulation in ``d`` itself over a runtime number of
directions can do neither). They are written once, as templates, expanded for
the group widths by :func:`dual_source` into the generated module :mod:`._duals`.

Everything here is compiled by numba and called from the generated kernels
(:mod:`.codegen`); it has no Python-level API but :func:`dual_source` and
:func:`duals_module_text` (the text of :mod:`._duals`).
"""

from __future__ import annotations

import math
import re

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

# mypy: ignore-errors

_OPTS = {"cache": True, "nogil": True, "error_model": "numpy"}

#: directions per block of the ``*_d`` recurrences
LANES = 4


# --- sums and scaling ---------------------------------------------------------

@njit(**_OPTS)
def add(c, i, a, b, k):
    c[i, k] = c[a, k] + c[b, k]


@njit(**_OPTS)
def sub(c, i, a, b, k):
    c[i, k] = c[a, k] - c[b, k]


@njit(**_OPTS)
def neg(c, i, a, k):
    c[i, k] = -c[a, k]


@njit(**_OPTS)
def scale(c, i, a, s, k):
    """x * s with s constant over the step (a level-0 node)."""
    c[i, k] = c[a, k] * c[s, 0]


# --- products and quotients ---------------------------------------------------

@njit(**_OPTS)
def mul(c, i, a, b, k):
    """Cauchy product: (XY)(k) = sum_l X(k-l) Y(l)."""
    s = 0.0
    for j in range(k + 1):
        s += c[a, k - j] * c[b, j]
    c[i, k] = s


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
def div(c, i, a, b, k):
    """w = a / b: w(k) = (a(k) - sum_{j=1..k} b(j) w(k-j)) / b(0)."""
    s = c[a, k]
    for j in range(1, k + 1):
        s -= c[b, j] * c[i, k - j]
    c[i, k] = s / c[b, 0]


@njit(**_OPTS)
def div_const(c, i, a, b, k):
    """w = a / b with b constant over the step."""
    c[i, k] = c[a, k] / c[b, 0]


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
def power(c, i, a, alpha, k):
    """w = a^alpha (real alpha): k a(0) w(k) = sum_{j<k} (alpha(k-j) - j) a(k-j) w(j)."""
    if k == 0:
        c[i, 0] = c[a, 0] ** alpha
        return
    s = 0.0
    for j in range(k):
        s += (alpha * (k - j) - j) * c[a, k - j] * c[i, j]
    c[i, k] = s / (k * c[a, 0])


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
def log(c, i, a, k):
    """w = ln(a): a(0) w(k) = a(k) - (1/k) sum_{j=1..k-1} j w(j) a(k-j)."""
    if k == 0:
        c[i, 0] = math.log(c[a, 0])
        return
    s = 0.0
    for j in range(1, k):
        s += j * c[i, j] * c[a, k - j]
    c[i, k] = (c[a, k] - s / k) / c[a, 0]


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


# --- piecewise-analytic operations (branch fixed over a step) -------------------------

@njit(**_OPTS)
def sgnsq(c, i, a, sgn, k):
    """x|x| = sgn x^2 on a step where x keeps the sign sgn."""
    square(c, i, a, k)
    c[i, k] *= sgn


@njit(**_OPTS)
def select(c, i, a, b, sgn, k):
    """where(cond, a, b) on a step where cond keeps the sign sgn."""
    c[i, k] = c[a, k] if sgn > 0 else c[b, k]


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


@intrinsic
def fma(typingctx, a, b, s):
    """a * b + s rounded once (``llvm.fma``), for the derivative recurrences.

    Written out, not left to the compiler's contraction of ``a * b + s``: LLVM
    contracts (or not) depending on how the SLP vectoriser packed the lanes,
    so a lane's result would depend on the group width that computed it; the
    intrinsic is the same single rounding in every lane, scalar or packed
    (``llvm.fma.v4f64``), on any target (in software where there is no FMA
    unit). One instruction instead of a multiplication and an addition."""
    sig = types.float64(a, b, s)

    def codegen(context, builder, signature, args):
        vals = [context.cast(builder, v, t, types.float64)
                for v, t in zip(args, signature.args, strict=True)]
        f64 = ir.DoubleType()
        fn = builder.module.declare_intrinsic("llvm.fma", [f64],
                                              ir.FunctionType(f64, [f64, f64, f64]))
        return builder.call(fn, vals)

    return sig, codegen


# --- derivative recurrences: templates of lane groups -------------------------------------
#
# Each ``*_d`` recurrence is written once below for one group of lanes, as the
# text of a function; :func:`dual_source` expands it for the group widths in
# ``WIDTHS`` and writes the dispatcher that covers nd directions with them.
# A line that holds ``@`` is repeated once per lane l of the group: ``name@``
# becomes ``name<l>`` (one scalar accumulator per lane) and ``[.., @]`` the
# direction ``m + l`` of ``d[row, order, direction]``. The lanes of a group are
# independent chains of the same arithmetic on adjacent directions, which the
# SLP vectoriser packs into SIMD operations (three 4-wide registers for a group
# of 12): a convolution's primal factors are loaded once per term for every
# lane of the group, its loop runs once per group instead of once per 4 lanes,
# and the accumulators' add latency is hidden by the group's independent chains.
# Each lane's arithmetic is the same in every width, so a direction's
# derivatives do not depend on the width that computed them.

#: group widths, widest first; nd (a multiple of LANES) is covered greedily
WIDTHS = (12, 8, 4)

_DUAL_TEMPLATES = {
    # --- sums and scaling
    "add_d": ("i, a, b", """
    x@ = d[a, k, @] + d[b, k, @]
    d[i, k, @] = x@
"""),
    "sub_d": ("i, a, b", """
    x@ = d[a, k, @] - d[b, k, @]
    d[i, k, @] = x@
"""),
    "neg_d": ("i, a", """
    x@ = -d[a, k, @]
    d[i, k, @] = x@
"""),
    # x * s with s constant over the step (a level-0 node)
    "scale_d": ("i, a, s", """
    cs = c[s, 0]
    ca = c[a, k]
    x@ = fma(ca, d[s, 0, @], d[a, k, @] * cs)
    d[i, k, @] = x@
"""),
    # --- products and quotients
    "mul_d": ("i, a, b", """
    s@ = 0.0
    t@ = 0.0
    for j in range(k + 1):
        ca = c[a, k - j]
        cb = c[b, j]
        s@ = fma(ca, d[b, j, @], s@)
        t@ = fma(cb, d[a, k - j, @], t@)
    d[i, k, @] = s@ + t@
"""),
    "square_d": ("i, a", """
    s@ = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s@ = fma(ca, d[a, k - j, @], s@)
    d[i, k, @] = s@
"""),
    # (the two sums in accumulators of their own, one loop: two independent chains
    # of fma instead of one twice as long)
    "div_d": ("i, a, b", """
    b0 = c[b, 0]
    w0 = -c[i, k]
    s@ = fma(w0, d[b, 0, @], d[a, k, @])
    u@ = 0.0
    for j in range(1, k + 1):
        cw = -c[i, k - j]
        cb = -c[b, j]
        s@ = fma(cw, d[b, j, @], s@)
        u@ = fma(cb, d[i, k - j, @], u@)
    d[i, k, @] = (s@ + u@) / b0
"""),
    "div_const_d": ("i, a, b", """
    b0 = c[b, 0]
    w = c[i, k]
    x@ = fma(-w, d[b, 0, @], d[a, k, @]) / b0
    d[i, k, @] = x@
"""),
    # --- algebraic functions
    "sqrt_d": ("i, a", """
    w0 = c[i, 0]
    s@ = d[a, k, @]
    for j in range(1, k + 1):
        cw = -2.0 * c[i, j]
        s@ = fma(cw, d[i, k - j, @], s@)
    d[i, k, @] = s@ / (2.0 * w0)
"""),
    "power_d": ("i, a, alpha", """
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        x@ = f * d[a, 0, @]
        d[i, 0, @] = x@
        return
    wk = c[i, k]
    s@ = -k * d[a, 0, @] * wk
    for j in range(k):
        f = alpha * (k - j) - j
        ca = f * c[a, k - j]
        cw = f * c[i, j]
        s@ += d[a, k - j, @] * cw + ca * d[i, j, @]
    d[i, k, @] = s@ / (k * a0)
"""),
    # --- exponential and logarithm
    "exp_d": ("i, a", """
    if k == 0:
        w0 = c[i, 0]
        x@ = w0 * d[a, 0, @]
        d[i, 0, @] = x@
        return
    s@ = 0.0
    for j in range(1, k + 1):
        ca = j * c[a, j]
        cw = j * c[i, k - j]
        s@ += d[a, j, @] * cw + ca * d[i, k - j, @]
    d[i, k, @] = s@ / k
"""),
    "log_d": ("i, a", """
    a0 = c[a, 0]
    if k == 0:
        x@ = d[a, 0, @] / a0
        d[i, 0, @] = x@
        return
    wk = c[i, k]
    s@ = 0.0
    for j in range(1, k):
        cw = j * c[i, j]
        ca = j * c[a, k - j]
        s@ += d[i, j, @] * ca + cw * d[a, k - j, @]
    d[i, k, @] = (d[a, k, @] - s@ / k - wk * d[a, 0, @]) / a0
"""),
    # --- trigonometric and hyperbolic
    # by the chain rule, d sin(a) = cos(a) da and d cos(a) = -sin(a) da: one
    # Cauchy product each with the argument's derivatives (which both share),
    # half the arithmetic of differentiating the recurrence k s(k) = sum j a(j)
    # co(k-j) term by term, and equal to it in exact arithmetic (the coefficients
    # are those of sin and cos of the argument's series). At order 0 it is
    # cos(a0) da0 and -(sin(a0) da0), as before.
    "sincos_d": ("s_row, c_row, a", """
    s@ = 0.0
    q@ = 0.0
    for j in range(k + 1):
        cc = c[c_row, j]
        cs = c[s_row, j]
        x@ = d[a, k - j, @]
        s@ = fma(cc, x@, s@)
        q@ = fma(cs, x@, q@)
    d[s_row, k, @] = s@
    d[c_row, k, @] = -q@
"""),
    "tan_like_d": ("i, v, a, sgn", """
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        x@ = v0 * d[a, 0, @]
        d[i, 0, @] = x@
        d[v, 0, @] = sgn * 2.0 * w0 * x@
        return
    s@ = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jv = j * c[v, k - j]
        s@ += d[a, j, @] * jv + ja * d[v, k - j, @]
    d[i, k, @] = s@ / k
    q@ = 0.0
    for j in range(k + 1):
        cw = 2.0 * sgn * c[i, j]
        q@ += cw * d[i, k - j, @]
    d[v, k, @] = q@
"""),
    "atan_d": ("i, dd, a", """
    d0 = c[dd, 0]
    wk = c[i, k]
    q@ = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        q@ += ca * d[a, k - j, @]
    d[dd, k, @] = q@
    if k == 0:
        d[i, 0, @] = d[a, 0, @] / d0
        return
    s@ = k * d[a, k, @] - k * d[dd, 0, @] * wk
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s@ -= d[i, j, @] * jd + jw * d[dd, k - j, @]
    d[i, k, @] = s@ / (k * d0)
"""),
    "atan2_d": ("i, dd, y, x", """
    d0 = c[dd, 0]
    wk = c[i, k]
    q@ = 0.0
    for j in range(k + 1):
        cx = 2.0 * c[x, j]
        cy = 2.0 * c[y, j]
        q@ += cx * d[x, k - j, @] + cy * d[y, k - j, @]
    d[dd, k, @] = q@
    if k == 0:
        x0 = c[x, 0]
        y0 = c[y, 0]
        d[i, 0, @] = (x0 * d[y, 0, @] - y0 * d[x, 0, @]) / d0
        return
    s@ = -k * d[dd, 0, @] * wk
    for j in range(k):
        f = j + 1.0
        xa = f * c[x, k - 1 - j]
        yb = f * c[y, j + 1]
        ya = f * c[y, k - 1 - j]
        xb = f * c[x, j + 1]
        s@ += (d[x, k - 1 - j, @] * yb + xa * d[y, j + 1, @]
               - d[y, k - 1 - j, @] * xb - ya * d[x, j + 1, @])
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s@ -= d[i, j, @] * jd + jw * d[dd, k - j, @]
    d[i, k, @] = s@ / (k * d0)
"""),
    # --- piecewise-analytic operations (branch fixed over a step)
    "sgnsq_d": ("i, a, sgn", """
    s@ = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s@ = fma(ca, d[a, k - j, @], s@)
    d[i, k, @] = s@ * sgn
"""),
    # x|x| = sgn x^2 when the dual of x^2 (row sq) is already computed at order
    # k: the same sum as sgnsq_d's, times sgn
    "sgnsq_sq_d": ("i, sq, sgn", """
    d[i, k, @] = d[sq, k, @] * sgn
"""),
    # --- the driver's parts: a state's next order X(k+1) = F(k) / (k+1)
    "integ_d": ("i, f, inv", """
    x@ = d[f, k, @] * inv
    d[i, k + 1, @] = x@
"""),
    # the derivatives of state s summed at h by Horner's rule (k: the order); no
    # fma: the arithmetic of the derivatives' dense output in _driver._propagate,
    # so that a grid time at a step's end gives the step's Jacobian bit for bit
    "horner_d": ("xd, s, r, h", """
    a@ = d[r, k, @]
    for j in range(k - 1, -1, -1):
        a@ = a@ * h + d[r, j, @]
    xd[s, @] = a@
"""),
    "select_d": ("i, a, b, sgn", """
    src = a if sgn > 0 else b
    x@ = d[src, k, @]
    d[i, k, @] = x@
"""),
}

_LANE_NAME = re.compile(r"(?<=\w)@")
_LANE_INDEX = re.compile(r", @\]")


def _expand(body: str, width: int) -> list[str]:
    """The body's statements, those with ``@`` once per lane (a statement
    continued over several lines, inside parentheses, is repeated whole)."""
    statements: list[list[str]] = []
    depth = 0
    for line in body.strip("\n").splitlines():
        if depth:
            statements[-1].append(line)
        else:
            statements.append([line])
        depth += line.count("(") + line.count("[") - line.count(")") - line.count("]")
    out: list[str] = []
    for st in statements:
        if not any("@" in line for line in st):
            out += st
            continue
        for lane in range(width):
            off = f", m + U{lane}]" if lane else ", m]"
            out += [_LANE_INDEX.sub(off, _LANE_NAME.sub(str(lane), line)) for line in st]
    return out


#: the lane offsets within a group, unsigned: an index ``m + l`` of unsigned
#: m needs no negative-index wraparound, so the lanes' addresses are known to
#: be adjacent and their loads and stores become vector ones
U1 = np.uint64(1)
U2 = np.uint64(2)
U3 = np.uint64(3)
U4 = np.uint64(4)
U5 = np.uint64(5)
U6 = np.uint64(6)
U7 = np.uint64(7)
U8 = np.uint64(8)
U9 = np.uint64(9)
U10 = np.uint64(10)
U11 = np.uint64(11)


def dual_source() -> str:
    """The text of the derivative recurrences: for each op, one function per
    group width (``<op><width>(c, d, m, <args>, k)``: the directions m ..
    m + width - 1) and the dispatcher ``<op>(c, d, nd, <args>, k)`` that the
    generated kernels call, with nd a multiple of LANES."""
    deco = '@njit(cache=True, nogil=True, error_model="numpy")'
    src: list[str] = []
    for name, (args, body) in _DUAL_TEMPLATES.items():
        for w in WIDTHS:
            src += ["", "", deco, f"def {name}{w}(c, d, m, {args}, k):", *_expand(body, w)]
        src += ["", "", deco, f"def {name}(c, d, nd, {args}, k):", "    m = 0"]
        for w in WIDTHS:
            src += [f"    while nd - m >= {w}:",
                    f"        {name}{w}(c, d, np.uint64(m), {args}, k)", f"        m += {w}"]
    return "\n".join(src) + "\n"


_DUALS_HEADER = '''"""The derivative recurrences, generated: do not edit.

Written by ``python -m airship_dt_control.dt._recurrences`` from the templates
of :mod:`._recurrences` (``_DUAL_TEMPLATES``, expanded by ``dual_source``); a
test checks that it is current. A module of its own, so that numba compiles
and caches these functions once for every kernel.
"""

# ruff: noqa
# mypy: ignore-errors

import numpy as np
from numba import njit

from airship_dt_control.dt._recurrences import (U1, U2, U3, U4, U5, U6, U7, U8, U9, U10,
                                                U11, fma)
'''


def duals_module_text() -> str:
    """The text of :mod:`._duals`."""
    return _DUALS_HEADER + dual_source()


if __name__ == "__main__":  # regenerate _duals.py beside this file
    import pathlib

    pathlib.Path(__file__).with_name("_duals.py").write_text(duals_module_text())
