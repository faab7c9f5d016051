"""The derivative recurrences, generated: do not edit.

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


@njit(cache=True, nogil=True, error_model="numpy")
def add_d12(c, d, m, i, a, b, k):
    x0 = d[a, k, m] + d[b, k, m]
    x1 = d[a, k, m + U1] + d[b, k, m + U1]
    x2 = d[a, k, m + U2] + d[b, k, m + U2]
    x3 = d[a, k, m + U3] + d[b, k, m + U3]
    x4 = d[a, k, m + U4] + d[b, k, m + U4]
    x5 = d[a, k, m + U5] + d[b, k, m + U5]
    x6 = d[a, k, m + U6] + d[b, k, m + U6]
    x7 = d[a, k, m + U7] + d[b, k, m + U7]
    x8 = d[a, k, m + U8] + d[b, k, m + U8]
    x9 = d[a, k, m + U9] + d[b, k, m + U9]
    x10 = d[a, k, m + U10] + d[b, k, m + U10]
    x11 = d[a, k, m + U11] + d[b, k, m + U11]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def add_d8(c, d, m, i, a, b, k):
    x0 = d[a, k, m] + d[b, k, m]
    x1 = d[a, k, m + U1] + d[b, k, m + U1]
    x2 = d[a, k, m + U2] + d[b, k, m + U2]
    x3 = d[a, k, m + U3] + d[b, k, m + U3]
    x4 = d[a, k, m + U4] + d[b, k, m + U4]
    x5 = d[a, k, m + U5] + d[b, k, m + U5]
    x6 = d[a, k, m + U6] + d[b, k, m + U6]
    x7 = d[a, k, m + U7] + d[b, k, m + U7]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def add_d4(c, d, m, i, a, b, k):
    x0 = d[a, k, m] + d[b, k, m]
    x1 = d[a, k, m + U1] + d[b, k, m + U1]
    x2 = d[a, k, m + U2] + d[b, k, m + U2]
    x3 = d[a, k, m + U3] + d[b, k, m + U3]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def add_d(c, d, nd, i, a, b, k):
    m = 0
    while nd - m >= 12:
        add_d12(c, d, np.uint64(m), i, a, b, k)
        m += 12
    while nd - m >= 8:
        add_d8(c, d, np.uint64(m), i, a, b, k)
        m += 8
    while nd - m >= 4:
        add_d4(c, d, np.uint64(m), i, a, b, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def sub_d12(c, d, m, i, a, b, k):
    x0 = d[a, k, m] - d[b, k, m]
    x1 = d[a, k, m + U1] - d[b, k, m + U1]
    x2 = d[a, k, m + U2] - d[b, k, m + U2]
    x3 = d[a, k, m + U3] - d[b, k, m + U3]
    x4 = d[a, k, m + U4] - d[b, k, m + U4]
    x5 = d[a, k, m + U5] - d[b, k, m + U5]
    x6 = d[a, k, m + U6] - d[b, k, m + U6]
    x7 = d[a, k, m + U7] - d[b, k, m + U7]
    x8 = d[a, k, m + U8] - d[b, k, m + U8]
    x9 = d[a, k, m + U9] - d[b, k, m + U9]
    x10 = d[a, k, m + U10] - d[b, k, m + U10]
    x11 = d[a, k, m + U11] - d[b, k, m + U11]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def sub_d8(c, d, m, i, a, b, k):
    x0 = d[a, k, m] - d[b, k, m]
    x1 = d[a, k, m + U1] - d[b, k, m + U1]
    x2 = d[a, k, m + U2] - d[b, k, m + U2]
    x3 = d[a, k, m + U3] - d[b, k, m + U3]
    x4 = d[a, k, m + U4] - d[b, k, m + U4]
    x5 = d[a, k, m + U5] - d[b, k, m + U5]
    x6 = d[a, k, m + U6] - d[b, k, m + U6]
    x7 = d[a, k, m + U7] - d[b, k, m + U7]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def sub_d4(c, d, m, i, a, b, k):
    x0 = d[a, k, m] - d[b, k, m]
    x1 = d[a, k, m + U1] - d[b, k, m + U1]
    x2 = d[a, k, m + U2] - d[b, k, m + U2]
    x3 = d[a, k, m + U3] - d[b, k, m + U3]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def sub_d(c, d, nd, i, a, b, k):
    m = 0
    while nd - m >= 12:
        sub_d12(c, d, np.uint64(m), i, a, b, k)
        m += 12
    while nd - m >= 8:
        sub_d8(c, d, np.uint64(m), i, a, b, k)
        m += 8
    while nd - m >= 4:
        sub_d4(c, d, np.uint64(m), i, a, b, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def neg_d12(c, d, m, i, a, k):
    x0 = -d[a, k, m]
    x1 = -d[a, k, m + U1]
    x2 = -d[a, k, m + U2]
    x3 = -d[a, k, m + U3]
    x4 = -d[a, k, m + U4]
    x5 = -d[a, k, m + U5]
    x6 = -d[a, k, m + U6]
    x7 = -d[a, k, m + U7]
    x8 = -d[a, k, m + U8]
    x9 = -d[a, k, m + U9]
    x10 = -d[a, k, m + U10]
    x11 = -d[a, k, m + U11]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def neg_d8(c, d, m, i, a, k):
    x0 = -d[a, k, m]
    x1 = -d[a, k, m + U1]
    x2 = -d[a, k, m + U2]
    x3 = -d[a, k, m + U3]
    x4 = -d[a, k, m + U4]
    x5 = -d[a, k, m + U5]
    x6 = -d[a, k, m + U6]
    x7 = -d[a, k, m + U7]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def neg_d4(c, d, m, i, a, k):
    x0 = -d[a, k, m]
    x1 = -d[a, k, m + U1]
    x2 = -d[a, k, m + U2]
    x3 = -d[a, k, m + U3]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def neg_d(c, d, nd, i, a, k):
    m = 0
    while nd - m >= 12:
        neg_d12(c, d, np.uint64(m), i, a, k)
        m += 12
    while nd - m >= 8:
        neg_d8(c, d, np.uint64(m), i, a, k)
        m += 8
    while nd - m >= 4:
        neg_d4(c, d, np.uint64(m), i, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def scale_d12(c, d, m, i, a, s, k):
    cs = c[s, 0]
    ca = c[a, k]
    x0 = fma(ca, d[s, 0, m], d[a, k, m] * cs)
    x1 = fma(ca, d[s, 0, m + U1], d[a, k, m + U1] * cs)
    x2 = fma(ca, d[s, 0, m + U2], d[a, k, m + U2] * cs)
    x3 = fma(ca, d[s, 0, m + U3], d[a, k, m + U3] * cs)
    x4 = fma(ca, d[s, 0, m + U4], d[a, k, m + U4] * cs)
    x5 = fma(ca, d[s, 0, m + U5], d[a, k, m + U5] * cs)
    x6 = fma(ca, d[s, 0, m + U6], d[a, k, m + U6] * cs)
    x7 = fma(ca, d[s, 0, m + U7], d[a, k, m + U7] * cs)
    x8 = fma(ca, d[s, 0, m + U8], d[a, k, m + U8] * cs)
    x9 = fma(ca, d[s, 0, m + U9], d[a, k, m + U9] * cs)
    x10 = fma(ca, d[s, 0, m + U10], d[a, k, m + U10] * cs)
    x11 = fma(ca, d[s, 0, m + U11], d[a, k, m + U11] * cs)
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def scale_d8(c, d, m, i, a, s, k):
    cs = c[s, 0]
    ca = c[a, k]
    x0 = fma(ca, d[s, 0, m], d[a, k, m] * cs)
    x1 = fma(ca, d[s, 0, m + U1], d[a, k, m + U1] * cs)
    x2 = fma(ca, d[s, 0, m + U2], d[a, k, m + U2] * cs)
    x3 = fma(ca, d[s, 0, m + U3], d[a, k, m + U3] * cs)
    x4 = fma(ca, d[s, 0, m + U4], d[a, k, m + U4] * cs)
    x5 = fma(ca, d[s, 0, m + U5], d[a, k, m + U5] * cs)
    x6 = fma(ca, d[s, 0, m + U6], d[a, k, m + U6] * cs)
    x7 = fma(ca, d[s, 0, m + U7], d[a, k, m + U7] * cs)
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def scale_d4(c, d, m, i, a, s, k):
    cs = c[s, 0]
    ca = c[a, k]
    x0 = fma(ca, d[s, 0, m], d[a, k, m] * cs)
    x1 = fma(ca, d[s, 0, m + U1], d[a, k, m + U1] * cs)
    x2 = fma(ca, d[s, 0, m + U2], d[a, k, m + U2] * cs)
    x3 = fma(ca, d[s, 0, m + U3], d[a, k, m + U3] * cs)
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def scale_d(c, d, nd, i, a, s, k):
    m = 0
    while nd - m >= 12:
        scale_d12(c, d, np.uint64(m), i, a, s, k)
        m += 12
    while nd - m >= 8:
        scale_d8(c, d, np.uint64(m), i, a, s, k)
        m += 8
    while nd - m >= 4:
        scale_d4(c, d, np.uint64(m), i, a, s, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def mul_d12(c, d, m, i, a, b, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    t3 = 0.0
    t4 = 0.0
    t5 = 0.0
    t6 = 0.0
    t7 = 0.0
    t8 = 0.0
    t9 = 0.0
    t10 = 0.0
    t11 = 0.0
    for j in range(k + 1):
        ca = c[a, k - j]
        cb = c[b, j]
        s0 = fma(ca, d[b, j, m], s0)
        s1 = fma(ca, d[b, j, m + U1], s1)
        s2 = fma(ca, d[b, j, m + U2], s2)
        s3 = fma(ca, d[b, j, m + U3], s3)
        s4 = fma(ca, d[b, j, m + U4], s4)
        s5 = fma(ca, d[b, j, m + U5], s5)
        s6 = fma(ca, d[b, j, m + U6], s6)
        s7 = fma(ca, d[b, j, m + U7], s7)
        s8 = fma(ca, d[b, j, m + U8], s8)
        s9 = fma(ca, d[b, j, m + U9], s9)
        s10 = fma(ca, d[b, j, m + U10], s10)
        s11 = fma(ca, d[b, j, m + U11], s11)
        t0 = fma(cb, d[a, k - j, m], t0)
        t1 = fma(cb, d[a, k - j, m + U1], t1)
        t2 = fma(cb, d[a, k - j, m + U2], t2)
        t3 = fma(cb, d[a, k - j, m + U3], t3)
        t4 = fma(cb, d[a, k - j, m + U4], t4)
        t5 = fma(cb, d[a, k - j, m + U5], t5)
        t6 = fma(cb, d[a, k - j, m + U6], t6)
        t7 = fma(cb, d[a, k - j, m + U7], t7)
        t8 = fma(cb, d[a, k - j, m + U8], t8)
        t9 = fma(cb, d[a, k - j, m + U9], t9)
        t10 = fma(cb, d[a, k - j, m + U10], t10)
        t11 = fma(cb, d[a, k - j, m + U11], t11)
    d[i, k, m] = s0 + t0
    d[i, k, m + U1] = s1 + t1
    d[i, k, m + U2] = s2 + t2
    d[i, k, m + U3] = s3 + t3
    d[i, k, m + U4] = s4 + t4
    d[i, k, m + U5] = s5 + t5
    d[i, k, m + U6] = s6 + t6
    d[i, k, m + U7] = s7 + t7
    d[i, k, m + U8] = s8 + t8
    d[i, k, m + U9] = s9 + t9
    d[i, k, m + U10] = s10 + t10
    d[i, k, m + U11] = s11 + t11


@njit(cache=True, nogil=True, error_model="numpy")
def mul_d8(c, d, m, i, a, b, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    t3 = 0.0
    t4 = 0.0
    t5 = 0.0
    t6 = 0.0
    t7 = 0.0
    for j in range(k + 1):
        ca = c[a, k - j]
        cb = c[b, j]
        s0 = fma(ca, d[b, j, m], s0)
        s1 = fma(ca, d[b, j, m + U1], s1)
        s2 = fma(ca, d[b, j, m + U2], s2)
        s3 = fma(ca, d[b, j, m + U3], s3)
        s4 = fma(ca, d[b, j, m + U4], s4)
        s5 = fma(ca, d[b, j, m + U5], s5)
        s6 = fma(ca, d[b, j, m + U6], s6)
        s7 = fma(ca, d[b, j, m + U7], s7)
        t0 = fma(cb, d[a, k - j, m], t0)
        t1 = fma(cb, d[a, k - j, m + U1], t1)
        t2 = fma(cb, d[a, k - j, m + U2], t2)
        t3 = fma(cb, d[a, k - j, m + U3], t3)
        t4 = fma(cb, d[a, k - j, m + U4], t4)
        t5 = fma(cb, d[a, k - j, m + U5], t5)
        t6 = fma(cb, d[a, k - j, m + U6], t6)
        t7 = fma(cb, d[a, k - j, m + U7], t7)
    d[i, k, m] = s0 + t0
    d[i, k, m + U1] = s1 + t1
    d[i, k, m + U2] = s2 + t2
    d[i, k, m + U3] = s3 + t3
    d[i, k, m + U4] = s4 + t4
    d[i, k, m + U5] = s5 + t5
    d[i, k, m + U6] = s6 + t6
    d[i, k, m + U7] = s7 + t7


@njit(cache=True, nogil=True, error_model="numpy")
def mul_d4(c, d, m, i, a, b, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    t3 = 0.0
    for j in range(k + 1):
        ca = c[a, k - j]
        cb = c[b, j]
        s0 = fma(ca, d[b, j, m], s0)
        s1 = fma(ca, d[b, j, m + U1], s1)
        s2 = fma(ca, d[b, j, m + U2], s2)
        s3 = fma(ca, d[b, j, m + U3], s3)
        t0 = fma(cb, d[a, k - j, m], t0)
        t1 = fma(cb, d[a, k - j, m + U1], t1)
        t2 = fma(cb, d[a, k - j, m + U2], t2)
        t3 = fma(cb, d[a, k - j, m + U3], t3)
    d[i, k, m] = s0 + t0
    d[i, k, m + U1] = s1 + t1
    d[i, k, m + U2] = s2 + t2
    d[i, k, m + U3] = s3 + t3


@njit(cache=True, nogil=True, error_model="numpy")
def mul_d(c, d, nd, i, a, b, k):
    m = 0
    while nd - m >= 12:
        mul_d12(c, d, np.uint64(m), i, a, b, k)
        m += 12
    while nd - m >= 8:
        mul_d8(c, d, np.uint64(m), i, a, b, k)
        m += 8
    while nd - m >= 4:
        mul_d4(c, d, np.uint64(m), i, a, b, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def square_d12(c, d, m, i, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
        s4 = fma(ca, d[a, k - j, m + U4], s4)
        s5 = fma(ca, d[a, k - j, m + U5], s5)
        s6 = fma(ca, d[a, k - j, m + U6], s6)
        s7 = fma(ca, d[a, k - j, m + U7], s7)
        s8 = fma(ca, d[a, k - j, m + U8], s8)
        s9 = fma(ca, d[a, k - j, m + U9], s9)
        s10 = fma(ca, d[a, k - j, m + U10], s10)
        s11 = fma(ca, d[a, k - j, m + U11], s11)
    d[i, k, m] = s0
    d[i, k, m + U1] = s1
    d[i, k, m + U2] = s2
    d[i, k, m + U3] = s3
    d[i, k, m + U4] = s4
    d[i, k, m + U5] = s5
    d[i, k, m + U6] = s6
    d[i, k, m + U7] = s7
    d[i, k, m + U8] = s8
    d[i, k, m + U9] = s9
    d[i, k, m + U10] = s10
    d[i, k, m + U11] = s11


@njit(cache=True, nogil=True, error_model="numpy")
def square_d8(c, d, m, i, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
        s4 = fma(ca, d[a, k - j, m + U4], s4)
        s5 = fma(ca, d[a, k - j, m + U5], s5)
        s6 = fma(ca, d[a, k - j, m + U6], s6)
        s7 = fma(ca, d[a, k - j, m + U7], s7)
    d[i, k, m] = s0
    d[i, k, m + U1] = s1
    d[i, k, m + U2] = s2
    d[i, k, m + U3] = s3
    d[i, k, m + U4] = s4
    d[i, k, m + U5] = s5
    d[i, k, m + U6] = s6
    d[i, k, m + U7] = s7


@njit(cache=True, nogil=True, error_model="numpy")
def square_d4(c, d, m, i, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
    d[i, k, m] = s0
    d[i, k, m + U1] = s1
    d[i, k, m + U2] = s2
    d[i, k, m + U3] = s3


@njit(cache=True, nogil=True, error_model="numpy")
def square_d(c, d, nd, i, a, k):
    m = 0
    while nd - m >= 12:
        square_d12(c, d, np.uint64(m), i, a, k)
        m += 12
    while nd - m >= 8:
        square_d8(c, d, np.uint64(m), i, a, k)
        m += 8
    while nd - m >= 4:
        square_d4(c, d, np.uint64(m), i, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def div_d12(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w0 = -c[i, k]
    s0 = fma(w0, d[b, 0, m], d[a, k, m])
    s1 = fma(w0, d[b, 0, m + U1], d[a, k, m + U1])
    s2 = fma(w0, d[b, 0, m + U2], d[a, k, m + U2])
    s3 = fma(w0, d[b, 0, m + U3], d[a, k, m + U3])
    s4 = fma(w0, d[b, 0, m + U4], d[a, k, m + U4])
    s5 = fma(w0, d[b, 0, m + U5], d[a, k, m + U5])
    s6 = fma(w0, d[b, 0, m + U6], d[a, k, m + U6])
    s7 = fma(w0, d[b, 0, m + U7], d[a, k, m + U7])
    s8 = fma(w0, d[b, 0, m + U8], d[a, k, m + U8])
    s9 = fma(w0, d[b, 0, m + U9], d[a, k, m + U9])
    s10 = fma(w0, d[b, 0, m + U10], d[a, k, m + U10])
    s11 = fma(w0, d[b, 0, m + U11], d[a, k, m + U11])
    u0 = 0.0
    u1 = 0.0
    u2 = 0.0
    u3 = 0.0
    u4 = 0.0
    u5 = 0.0
    u6 = 0.0
    u7 = 0.0
    u8 = 0.0
    u9 = 0.0
    u10 = 0.0
    u11 = 0.0
    for j in range(1, k + 1):
        cw = -c[i, k - j]
        cb = -c[b, j]
        s0 = fma(cw, d[b, j, m], s0)
        s1 = fma(cw, d[b, j, m + U1], s1)
        s2 = fma(cw, d[b, j, m + U2], s2)
        s3 = fma(cw, d[b, j, m + U3], s3)
        s4 = fma(cw, d[b, j, m + U4], s4)
        s5 = fma(cw, d[b, j, m + U5], s5)
        s6 = fma(cw, d[b, j, m + U6], s6)
        s7 = fma(cw, d[b, j, m + U7], s7)
        s8 = fma(cw, d[b, j, m + U8], s8)
        s9 = fma(cw, d[b, j, m + U9], s9)
        s10 = fma(cw, d[b, j, m + U10], s10)
        s11 = fma(cw, d[b, j, m + U11], s11)
        u0 = fma(cb, d[i, k - j, m], u0)
        u1 = fma(cb, d[i, k - j, m + U1], u1)
        u2 = fma(cb, d[i, k - j, m + U2], u2)
        u3 = fma(cb, d[i, k - j, m + U3], u3)
        u4 = fma(cb, d[i, k - j, m + U4], u4)
        u5 = fma(cb, d[i, k - j, m + U5], u5)
        u6 = fma(cb, d[i, k - j, m + U6], u6)
        u7 = fma(cb, d[i, k - j, m + U7], u7)
        u8 = fma(cb, d[i, k - j, m + U8], u8)
        u9 = fma(cb, d[i, k - j, m + U9], u9)
        u10 = fma(cb, d[i, k - j, m + U10], u10)
        u11 = fma(cb, d[i, k - j, m + U11], u11)
    d[i, k, m] = (s0 + u0) / b0
    d[i, k, m + U1] = (s1 + u1) / b0
    d[i, k, m + U2] = (s2 + u2) / b0
    d[i, k, m + U3] = (s3 + u3) / b0
    d[i, k, m + U4] = (s4 + u4) / b0
    d[i, k, m + U5] = (s5 + u5) / b0
    d[i, k, m + U6] = (s6 + u6) / b0
    d[i, k, m + U7] = (s7 + u7) / b0
    d[i, k, m + U8] = (s8 + u8) / b0
    d[i, k, m + U9] = (s9 + u9) / b0
    d[i, k, m + U10] = (s10 + u10) / b0
    d[i, k, m + U11] = (s11 + u11) / b0


@njit(cache=True, nogil=True, error_model="numpy")
def div_d8(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w0 = -c[i, k]
    s0 = fma(w0, d[b, 0, m], d[a, k, m])
    s1 = fma(w0, d[b, 0, m + U1], d[a, k, m + U1])
    s2 = fma(w0, d[b, 0, m + U2], d[a, k, m + U2])
    s3 = fma(w0, d[b, 0, m + U3], d[a, k, m + U3])
    s4 = fma(w0, d[b, 0, m + U4], d[a, k, m + U4])
    s5 = fma(w0, d[b, 0, m + U5], d[a, k, m + U5])
    s6 = fma(w0, d[b, 0, m + U6], d[a, k, m + U6])
    s7 = fma(w0, d[b, 0, m + U7], d[a, k, m + U7])
    u0 = 0.0
    u1 = 0.0
    u2 = 0.0
    u3 = 0.0
    u4 = 0.0
    u5 = 0.0
    u6 = 0.0
    u7 = 0.0
    for j in range(1, k + 1):
        cw = -c[i, k - j]
        cb = -c[b, j]
        s0 = fma(cw, d[b, j, m], s0)
        s1 = fma(cw, d[b, j, m + U1], s1)
        s2 = fma(cw, d[b, j, m + U2], s2)
        s3 = fma(cw, d[b, j, m + U3], s3)
        s4 = fma(cw, d[b, j, m + U4], s4)
        s5 = fma(cw, d[b, j, m + U5], s5)
        s6 = fma(cw, d[b, j, m + U6], s6)
        s7 = fma(cw, d[b, j, m + U7], s7)
        u0 = fma(cb, d[i, k - j, m], u0)
        u1 = fma(cb, d[i, k - j, m + U1], u1)
        u2 = fma(cb, d[i, k - j, m + U2], u2)
        u3 = fma(cb, d[i, k - j, m + U3], u3)
        u4 = fma(cb, d[i, k - j, m + U4], u4)
        u5 = fma(cb, d[i, k - j, m + U5], u5)
        u6 = fma(cb, d[i, k - j, m + U6], u6)
        u7 = fma(cb, d[i, k - j, m + U7], u7)
    d[i, k, m] = (s0 + u0) / b0
    d[i, k, m + U1] = (s1 + u1) / b0
    d[i, k, m + U2] = (s2 + u2) / b0
    d[i, k, m + U3] = (s3 + u3) / b0
    d[i, k, m + U4] = (s4 + u4) / b0
    d[i, k, m + U5] = (s5 + u5) / b0
    d[i, k, m + U6] = (s6 + u6) / b0
    d[i, k, m + U7] = (s7 + u7) / b0


@njit(cache=True, nogil=True, error_model="numpy")
def div_d4(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w0 = -c[i, k]
    s0 = fma(w0, d[b, 0, m], d[a, k, m])
    s1 = fma(w0, d[b, 0, m + U1], d[a, k, m + U1])
    s2 = fma(w0, d[b, 0, m + U2], d[a, k, m + U2])
    s3 = fma(w0, d[b, 0, m + U3], d[a, k, m + U3])
    u0 = 0.0
    u1 = 0.0
    u2 = 0.0
    u3 = 0.0
    for j in range(1, k + 1):
        cw = -c[i, k - j]
        cb = -c[b, j]
        s0 = fma(cw, d[b, j, m], s0)
        s1 = fma(cw, d[b, j, m + U1], s1)
        s2 = fma(cw, d[b, j, m + U2], s2)
        s3 = fma(cw, d[b, j, m + U3], s3)
        u0 = fma(cb, d[i, k - j, m], u0)
        u1 = fma(cb, d[i, k - j, m + U1], u1)
        u2 = fma(cb, d[i, k - j, m + U2], u2)
        u3 = fma(cb, d[i, k - j, m + U3], u3)
    d[i, k, m] = (s0 + u0) / b0
    d[i, k, m + U1] = (s1 + u1) / b0
    d[i, k, m + U2] = (s2 + u2) / b0
    d[i, k, m + U3] = (s3 + u3) / b0


@njit(cache=True, nogil=True, error_model="numpy")
def div_d(c, d, nd, i, a, b, k):
    m = 0
    while nd - m >= 12:
        div_d12(c, d, np.uint64(m), i, a, b, k)
        m += 12
    while nd - m >= 8:
        div_d8(c, d, np.uint64(m), i, a, b, k)
        m += 8
    while nd - m >= 4:
        div_d4(c, d, np.uint64(m), i, a, b, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def div_const_d12(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w = c[i, k]
    x0 = fma(-w, d[b, 0, m], d[a, k, m]) / b0
    x1 = fma(-w, d[b, 0, m + U1], d[a, k, m + U1]) / b0
    x2 = fma(-w, d[b, 0, m + U2], d[a, k, m + U2]) / b0
    x3 = fma(-w, d[b, 0, m + U3], d[a, k, m + U3]) / b0
    x4 = fma(-w, d[b, 0, m + U4], d[a, k, m + U4]) / b0
    x5 = fma(-w, d[b, 0, m + U5], d[a, k, m + U5]) / b0
    x6 = fma(-w, d[b, 0, m + U6], d[a, k, m + U6]) / b0
    x7 = fma(-w, d[b, 0, m + U7], d[a, k, m + U7]) / b0
    x8 = fma(-w, d[b, 0, m + U8], d[a, k, m + U8]) / b0
    x9 = fma(-w, d[b, 0, m + U9], d[a, k, m + U9]) / b0
    x10 = fma(-w, d[b, 0, m + U10], d[a, k, m + U10]) / b0
    x11 = fma(-w, d[b, 0, m + U11], d[a, k, m + U11]) / b0
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def div_const_d8(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w = c[i, k]
    x0 = fma(-w, d[b, 0, m], d[a, k, m]) / b0
    x1 = fma(-w, d[b, 0, m + U1], d[a, k, m + U1]) / b0
    x2 = fma(-w, d[b, 0, m + U2], d[a, k, m + U2]) / b0
    x3 = fma(-w, d[b, 0, m + U3], d[a, k, m + U3]) / b0
    x4 = fma(-w, d[b, 0, m + U4], d[a, k, m + U4]) / b0
    x5 = fma(-w, d[b, 0, m + U5], d[a, k, m + U5]) / b0
    x6 = fma(-w, d[b, 0, m + U6], d[a, k, m + U6]) / b0
    x7 = fma(-w, d[b, 0, m + U7], d[a, k, m + U7]) / b0
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def div_const_d4(c, d, m, i, a, b, k):
    b0 = c[b, 0]
    w = c[i, k]
    x0 = fma(-w, d[b, 0, m], d[a, k, m]) / b0
    x1 = fma(-w, d[b, 0, m + U1], d[a, k, m + U1]) / b0
    x2 = fma(-w, d[b, 0, m + U2], d[a, k, m + U2]) / b0
    x3 = fma(-w, d[b, 0, m + U3], d[a, k, m + U3]) / b0
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def div_const_d(c, d, nd, i, a, b, k):
    m = 0
    while nd - m >= 12:
        div_const_d12(c, d, np.uint64(m), i, a, b, k)
        m += 12
    while nd - m >= 8:
        div_const_d8(c, d, np.uint64(m), i, a, b, k)
        m += 8
    while nd - m >= 4:
        div_const_d4(c, d, np.uint64(m), i, a, b, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def sqrt_d12(c, d, m, i, a, k):
    w0 = c[i, 0]
    s0 = d[a, k, m]
    s1 = d[a, k, m + U1]
    s2 = d[a, k, m + U2]
    s3 = d[a, k, m + U3]
    s4 = d[a, k, m + U4]
    s5 = d[a, k, m + U5]
    s6 = d[a, k, m + U6]
    s7 = d[a, k, m + U7]
    s8 = d[a, k, m + U8]
    s9 = d[a, k, m + U9]
    s10 = d[a, k, m + U10]
    s11 = d[a, k, m + U11]
    for j in range(1, k + 1):
        cw = -2.0 * c[i, j]
        s0 = fma(cw, d[i, k - j, m], s0)
        s1 = fma(cw, d[i, k - j, m + U1], s1)
        s2 = fma(cw, d[i, k - j, m + U2], s2)
        s3 = fma(cw, d[i, k - j, m + U3], s3)
        s4 = fma(cw, d[i, k - j, m + U4], s4)
        s5 = fma(cw, d[i, k - j, m + U5], s5)
        s6 = fma(cw, d[i, k - j, m + U6], s6)
        s7 = fma(cw, d[i, k - j, m + U7], s7)
        s8 = fma(cw, d[i, k - j, m + U8], s8)
        s9 = fma(cw, d[i, k - j, m + U9], s9)
        s10 = fma(cw, d[i, k - j, m + U10], s10)
        s11 = fma(cw, d[i, k - j, m + U11], s11)
    d[i, k, m] = s0 / (2.0 * w0)
    d[i, k, m + U1] = s1 / (2.0 * w0)
    d[i, k, m + U2] = s2 / (2.0 * w0)
    d[i, k, m + U3] = s3 / (2.0 * w0)
    d[i, k, m + U4] = s4 / (2.0 * w0)
    d[i, k, m + U5] = s5 / (2.0 * w0)
    d[i, k, m + U6] = s6 / (2.0 * w0)
    d[i, k, m + U7] = s7 / (2.0 * w0)
    d[i, k, m + U8] = s8 / (2.0 * w0)
    d[i, k, m + U9] = s9 / (2.0 * w0)
    d[i, k, m + U10] = s10 / (2.0 * w0)
    d[i, k, m + U11] = s11 / (2.0 * w0)


@njit(cache=True, nogil=True, error_model="numpy")
def sqrt_d8(c, d, m, i, a, k):
    w0 = c[i, 0]
    s0 = d[a, k, m]
    s1 = d[a, k, m + U1]
    s2 = d[a, k, m + U2]
    s3 = d[a, k, m + U3]
    s4 = d[a, k, m + U4]
    s5 = d[a, k, m + U5]
    s6 = d[a, k, m + U6]
    s7 = d[a, k, m + U7]
    for j in range(1, k + 1):
        cw = -2.0 * c[i, j]
        s0 = fma(cw, d[i, k - j, m], s0)
        s1 = fma(cw, d[i, k - j, m + U1], s1)
        s2 = fma(cw, d[i, k - j, m + U2], s2)
        s3 = fma(cw, d[i, k - j, m + U3], s3)
        s4 = fma(cw, d[i, k - j, m + U4], s4)
        s5 = fma(cw, d[i, k - j, m + U5], s5)
        s6 = fma(cw, d[i, k - j, m + U6], s6)
        s7 = fma(cw, d[i, k - j, m + U7], s7)
    d[i, k, m] = s0 / (2.0 * w0)
    d[i, k, m + U1] = s1 / (2.0 * w0)
    d[i, k, m + U2] = s2 / (2.0 * w0)
    d[i, k, m + U3] = s3 / (2.0 * w0)
    d[i, k, m + U4] = s4 / (2.0 * w0)
    d[i, k, m + U5] = s5 / (2.0 * w0)
    d[i, k, m + U6] = s6 / (2.0 * w0)
    d[i, k, m + U7] = s7 / (2.0 * w0)


@njit(cache=True, nogil=True, error_model="numpy")
def sqrt_d4(c, d, m, i, a, k):
    w0 = c[i, 0]
    s0 = d[a, k, m]
    s1 = d[a, k, m + U1]
    s2 = d[a, k, m + U2]
    s3 = d[a, k, m + U3]
    for j in range(1, k + 1):
        cw = -2.0 * c[i, j]
        s0 = fma(cw, d[i, k - j, m], s0)
        s1 = fma(cw, d[i, k - j, m + U1], s1)
        s2 = fma(cw, d[i, k - j, m + U2], s2)
        s3 = fma(cw, d[i, k - j, m + U3], s3)
    d[i, k, m] = s0 / (2.0 * w0)
    d[i, k, m + U1] = s1 / (2.0 * w0)
    d[i, k, m + U2] = s2 / (2.0 * w0)
    d[i, k, m + U3] = s3 / (2.0 * w0)


@njit(cache=True, nogil=True, error_model="numpy")
def sqrt_d(c, d, nd, i, a, k):
    m = 0
    while nd - m >= 12:
        sqrt_d12(c, d, np.uint64(m), i, a, k)
        m += 12
    while nd - m >= 8:
        sqrt_d8(c, d, np.uint64(m), i, a, k)
        m += 8
    while nd - m >= 4:
        sqrt_d4(c, d, np.uint64(m), i, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def power_d12(c, d, m, i, a, alpha, k):
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        x0 = f * d[a, 0, m]
        x1 = f * d[a, 0, m + U1]
        x2 = f * d[a, 0, m + U2]
        x3 = f * d[a, 0, m + U3]
        x4 = f * d[a, 0, m + U4]
        x5 = f * d[a, 0, m + U5]
        x6 = f * d[a, 0, m + U6]
        x7 = f * d[a, 0, m + U7]
        x8 = f * d[a, 0, m + U8]
        x9 = f * d[a, 0, m + U9]
        x10 = f * d[a, 0, m + U10]
        x11 = f * d[a, 0, m + U11]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        d[i, 0, m + U8] = x8
        d[i, 0, m + U9] = x9
        d[i, 0, m + U10] = x10
        d[i, 0, m + U11] = x11
        return
    wk = c[i, k]
    s0 = -k * d[a, 0, m] * wk
    s1 = -k * d[a, 0, m + U1] * wk
    s2 = -k * d[a, 0, m + U2] * wk
    s3 = -k * d[a, 0, m + U3] * wk
    s4 = -k * d[a, 0, m + U4] * wk
    s5 = -k * d[a, 0, m + U5] * wk
    s6 = -k * d[a, 0, m + U6] * wk
    s7 = -k * d[a, 0, m + U7] * wk
    s8 = -k * d[a, 0, m + U8] * wk
    s9 = -k * d[a, 0, m + U9] * wk
    s10 = -k * d[a, 0, m + U10] * wk
    s11 = -k * d[a, 0, m + U11] * wk
    for j in range(k):
        f = alpha * (k - j) - j
        ca = f * c[a, k - j]
        cw = f * c[i, j]
        s0 += d[a, k - j, m] * cw + ca * d[i, j, m]
        s1 += d[a, k - j, m + U1] * cw + ca * d[i, j, m + U1]
        s2 += d[a, k - j, m + U2] * cw + ca * d[i, j, m + U2]
        s3 += d[a, k - j, m + U3] * cw + ca * d[i, j, m + U3]
        s4 += d[a, k - j, m + U4] * cw + ca * d[i, j, m + U4]
        s5 += d[a, k - j, m + U5] * cw + ca * d[i, j, m + U5]
        s6 += d[a, k - j, m + U6] * cw + ca * d[i, j, m + U6]
        s7 += d[a, k - j, m + U7] * cw + ca * d[i, j, m + U7]
        s8 += d[a, k - j, m + U8] * cw + ca * d[i, j, m + U8]
        s9 += d[a, k - j, m + U9] * cw + ca * d[i, j, m + U9]
        s10 += d[a, k - j, m + U10] * cw + ca * d[i, j, m + U10]
        s11 += d[a, k - j, m + U11] * cw + ca * d[i, j, m + U11]
    d[i, k, m] = s0 / (k * a0)
    d[i, k, m + U1] = s1 / (k * a0)
    d[i, k, m + U2] = s2 / (k * a0)
    d[i, k, m + U3] = s3 / (k * a0)
    d[i, k, m + U4] = s4 / (k * a0)
    d[i, k, m + U5] = s5 / (k * a0)
    d[i, k, m + U6] = s6 / (k * a0)
    d[i, k, m + U7] = s7 / (k * a0)
    d[i, k, m + U8] = s8 / (k * a0)
    d[i, k, m + U9] = s9 / (k * a0)
    d[i, k, m + U10] = s10 / (k * a0)
    d[i, k, m + U11] = s11 / (k * a0)


@njit(cache=True, nogil=True, error_model="numpy")
def power_d8(c, d, m, i, a, alpha, k):
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        x0 = f * d[a, 0, m]
        x1 = f * d[a, 0, m + U1]
        x2 = f * d[a, 0, m + U2]
        x3 = f * d[a, 0, m + U3]
        x4 = f * d[a, 0, m + U4]
        x5 = f * d[a, 0, m + U5]
        x6 = f * d[a, 0, m + U6]
        x7 = f * d[a, 0, m + U7]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        return
    wk = c[i, k]
    s0 = -k * d[a, 0, m] * wk
    s1 = -k * d[a, 0, m + U1] * wk
    s2 = -k * d[a, 0, m + U2] * wk
    s3 = -k * d[a, 0, m + U3] * wk
    s4 = -k * d[a, 0, m + U4] * wk
    s5 = -k * d[a, 0, m + U5] * wk
    s6 = -k * d[a, 0, m + U6] * wk
    s7 = -k * d[a, 0, m + U7] * wk
    for j in range(k):
        f = alpha * (k - j) - j
        ca = f * c[a, k - j]
        cw = f * c[i, j]
        s0 += d[a, k - j, m] * cw + ca * d[i, j, m]
        s1 += d[a, k - j, m + U1] * cw + ca * d[i, j, m + U1]
        s2 += d[a, k - j, m + U2] * cw + ca * d[i, j, m + U2]
        s3 += d[a, k - j, m + U3] * cw + ca * d[i, j, m + U3]
        s4 += d[a, k - j, m + U4] * cw + ca * d[i, j, m + U4]
        s5 += d[a, k - j, m + U5] * cw + ca * d[i, j, m + U5]
        s6 += d[a, k - j, m + U6] * cw + ca * d[i, j, m + U6]
        s7 += d[a, k - j, m + U7] * cw + ca * d[i, j, m + U7]
    d[i, k, m] = s0 / (k * a0)
    d[i, k, m + U1] = s1 / (k * a0)
    d[i, k, m + U2] = s2 / (k * a0)
    d[i, k, m + U3] = s3 / (k * a0)
    d[i, k, m + U4] = s4 / (k * a0)
    d[i, k, m + U5] = s5 / (k * a0)
    d[i, k, m + U6] = s6 / (k * a0)
    d[i, k, m + U7] = s7 / (k * a0)


@njit(cache=True, nogil=True, error_model="numpy")
def power_d4(c, d, m, i, a, alpha, k):
    a0 = c[a, 0]
    if k == 0:
        f = alpha * a0 ** (alpha - 1.0)
        x0 = f * d[a, 0, m]
        x1 = f * d[a, 0, m + U1]
        x2 = f * d[a, 0, m + U2]
        x3 = f * d[a, 0, m + U3]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        return
    wk = c[i, k]
    s0 = -k * d[a, 0, m] * wk
    s1 = -k * d[a, 0, m + U1] * wk
    s2 = -k * d[a, 0, m + U2] * wk
    s3 = -k * d[a, 0, m + U3] * wk
    for j in range(k):
        f = alpha * (k - j) - j
        ca = f * c[a, k - j]
        cw = f * c[i, j]
        s0 += d[a, k - j, m] * cw + ca * d[i, j, m]
        s1 += d[a, k - j, m + U1] * cw + ca * d[i, j, m + U1]
        s2 += d[a, k - j, m + U2] * cw + ca * d[i, j, m + U2]
        s3 += d[a, k - j, m + U3] * cw + ca * d[i, j, m + U3]
    d[i, k, m] = s0 / (k * a0)
    d[i, k, m + U1] = s1 / (k * a0)
    d[i, k, m + U2] = s2 / (k * a0)
    d[i, k, m + U3] = s3 / (k * a0)


@njit(cache=True, nogil=True, error_model="numpy")
def power_d(c, d, nd, i, a, alpha, k):
    m = 0
    while nd - m >= 12:
        power_d12(c, d, np.uint64(m), i, a, alpha, k)
        m += 12
    while nd - m >= 8:
        power_d8(c, d, np.uint64(m), i, a, alpha, k)
        m += 8
    while nd - m >= 4:
        power_d4(c, d, np.uint64(m), i, a, alpha, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def exp_d12(c, d, m, i, a, k):
    if k == 0:
        w0 = c[i, 0]
        x0 = w0 * d[a, 0, m]
        x1 = w0 * d[a, 0, m + U1]
        x2 = w0 * d[a, 0, m + U2]
        x3 = w0 * d[a, 0, m + U3]
        x4 = w0 * d[a, 0, m + U4]
        x5 = w0 * d[a, 0, m + U5]
        x6 = w0 * d[a, 0, m + U6]
        x7 = w0 * d[a, 0, m + U7]
        x8 = w0 * d[a, 0, m + U8]
        x9 = w0 * d[a, 0, m + U9]
        x10 = w0 * d[a, 0, m + U10]
        x11 = w0 * d[a, 0, m + U11]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        d[i, 0, m + U8] = x8
        d[i, 0, m + U9] = x9
        d[i, 0, m + U10] = x10
        d[i, 0, m + U11] = x11
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    for j in range(1, k + 1):
        ca = j * c[a, j]
        cw = j * c[i, k - j]
        s0 += d[a, j, m] * cw + ca * d[i, k - j, m]
        s1 += d[a, j, m + U1] * cw + ca * d[i, k - j, m + U1]
        s2 += d[a, j, m + U2] * cw + ca * d[i, k - j, m + U2]
        s3 += d[a, j, m + U3] * cw + ca * d[i, k - j, m + U3]
        s4 += d[a, j, m + U4] * cw + ca * d[i, k - j, m + U4]
        s5 += d[a, j, m + U5] * cw + ca * d[i, k - j, m + U5]
        s6 += d[a, j, m + U6] * cw + ca * d[i, k - j, m + U6]
        s7 += d[a, j, m + U7] * cw + ca * d[i, k - j, m + U7]
        s8 += d[a, j, m + U8] * cw + ca * d[i, k - j, m + U8]
        s9 += d[a, j, m + U9] * cw + ca * d[i, k - j, m + U9]
        s10 += d[a, j, m + U10] * cw + ca * d[i, k - j, m + U10]
        s11 += d[a, j, m + U11] * cw + ca * d[i, k - j, m + U11]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k
    d[i, k, m + U4] = s4 / k
    d[i, k, m + U5] = s5 / k
    d[i, k, m + U6] = s6 / k
    d[i, k, m + U7] = s7 / k
    d[i, k, m + U8] = s8 / k
    d[i, k, m + U9] = s9 / k
    d[i, k, m + U10] = s10 / k
    d[i, k, m + U11] = s11 / k


@njit(cache=True, nogil=True, error_model="numpy")
def exp_d8(c, d, m, i, a, k):
    if k == 0:
        w0 = c[i, 0]
        x0 = w0 * d[a, 0, m]
        x1 = w0 * d[a, 0, m + U1]
        x2 = w0 * d[a, 0, m + U2]
        x3 = w0 * d[a, 0, m + U3]
        x4 = w0 * d[a, 0, m + U4]
        x5 = w0 * d[a, 0, m + U5]
        x6 = w0 * d[a, 0, m + U6]
        x7 = w0 * d[a, 0, m + U7]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    for j in range(1, k + 1):
        ca = j * c[a, j]
        cw = j * c[i, k - j]
        s0 += d[a, j, m] * cw + ca * d[i, k - j, m]
        s1 += d[a, j, m + U1] * cw + ca * d[i, k - j, m + U1]
        s2 += d[a, j, m + U2] * cw + ca * d[i, k - j, m + U2]
        s3 += d[a, j, m + U3] * cw + ca * d[i, k - j, m + U3]
        s4 += d[a, j, m + U4] * cw + ca * d[i, k - j, m + U4]
        s5 += d[a, j, m + U5] * cw + ca * d[i, k - j, m + U5]
        s6 += d[a, j, m + U6] * cw + ca * d[i, k - j, m + U6]
        s7 += d[a, j, m + U7] * cw + ca * d[i, k - j, m + U7]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k
    d[i, k, m + U4] = s4 / k
    d[i, k, m + U5] = s5 / k
    d[i, k, m + U6] = s6 / k
    d[i, k, m + U7] = s7 / k


@njit(cache=True, nogil=True, error_model="numpy")
def exp_d4(c, d, m, i, a, k):
    if k == 0:
        w0 = c[i, 0]
        x0 = w0 * d[a, 0, m]
        x1 = w0 * d[a, 0, m + U1]
        x2 = w0 * d[a, 0, m + U2]
        x3 = w0 * d[a, 0, m + U3]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for j in range(1, k + 1):
        ca = j * c[a, j]
        cw = j * c[i, k - j]
        s0 += d[a, j, m] * cw + ca * d[i, k - j, m]
        s1 += d[a, j, m + U1] * cw + ca * d[i, k - j, m + U1]
        s2 += d[a, j, m + U2] * cw + ca * d[i, k - j, m + U2]
        s3 += d[a, j, m + U3] * cw + ca * d[i, k - j, m + U3]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k


@njit(cache=True, nogil=True, error_model="numpy")
def exp_d(c, d, nd, i, a, k):
    m = 0
    while nd - m >= 12:
        exp_d12(c, d, np.uint64(m), i, a, k)
        m += 12
    while nd - m >= 8:
        exp_d8(c, d, np.uint64(m), i, a, k)
        m += 8
    while nd - m >= 4:
        exp_d4(c, d, np.uint64(m), i, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def log_d12(c, d, m, i, a, k):
    a0 = c[a, 0]
    if k == 0:
        x0 = d[a, 0, m] / a0
        x1 = d[a, 0, m + U1] / a0
        x2 = d[a, 0, m + U2] / a0
        x3 = d[a, 0, m + U3] / a0
        x4 = d[a, 0, m + U4] / a0
        x5 = d[a, 0, m + U5] / a0
        x6 = d[a, 0, m + U6] / a0
        x7 = d[a, 0, m + U7] / a0
        x8 = d[a, 0, m + U8] / a0
        x9 = d[a, 0, m + U9] / a0
        x10 = d[a, 0, m + U10] / a0
        x11 = d[a, 0, m + U11] / a0
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        d[i, 0, m + U8] = x8
        d[i, 0, m + U9] = x9
        d[i, 0, m + U10] = x10
        d[i, 0, m + U11] = x11
        return
    wk = c[i, k]
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    for j in range(1, k):
        cw = j * c[i, j]
        ca = j * c[a, k - j]
        s0 += d[i, j, m] * ca + cw * d[a, k - j, m]
        s1 += d[i, j, m + U1] * ca + cw * d[a, k - j, m + U1]
        s2 += d[i, j, m + U2] * ca + cw * d[a, k - j, m + U2]
        s3 += d[i, j, m + U3] * ca + cw * d[a, k - j, m + U3]
        s4 += d[i, j, m + U4] * ca + cw * d[a, k - j, m + U4]
        s5 += d[i, j, m + U5] * ca + cw * d[a, k - j, m + U5]
        s6 += d[i, j, m + U6] * ca + cw * d[a, k - j, m + U6]
        s7 += d[i, j, m + U7] * ca + cw * d[a, k - j, m + U7]
        s8 += d[i, j, m + U8] * ca + cw * d[a, k - j, m + U8]
        s9 += d[i, j, m + U9] * ca + cw * d[a, k - j, m + U9]
        s10 += d[i, j, m + U10] * ca + cw * d[a, k - j, m + U10]
        s11 += d[i, j, m + U11] * ca + cw * d[a, k - j, m + U11]
    d[i, k, m] = (d[a, k, m] - s0 / k - wk * d[a, 0, m]) / a0
    d[i, k, m + U1] = (d[a, k, m + U1] - s1 / k - wk * d[a, 0, m + U1]) / a0
    d[i, k, m + U2] = (d[a, k, m + U2] - s2 / k - wk * d[a, 0, m + U2]) / a0
    d[i, k, m + U3] = (d[a, k, m + U3] - s3 / k - wk * d[a, 0, m + U3]) / a0
    d[i, k, m + U4] = (d[a, k, m + U4] - s4 / k - wk * d[a, 0, m + U4]) / a0
    d[i, k, m + U5] = (d[a, k, m + U5] - s5 / k - wk * d[a, 0, m + U5]) / a0
    d[i, k, m + U6] = (d[a, k, m + U6] - s6 / k - wk * d[a, 0, m + U6]) / a0
    d[i, k, m + U7] = (d[a, k, m + U7] - s7 / k - wk * d[a, 0, m + U7]) / a0
    d[i, k, m + U8] = (d[a, k, m + U8] - s8 / k - wk * d[a, 0, m + U8]) / a0
    d[i, k, m + U9] = (d[a, k, m + U9] - s9 / k - wk * d[a, 0, m + U9]) / a0
    d[i, k, m + U10] = (d[a, k, m + U10] - s10 / k - wk * d[a, 0, m + U10]) / a0
    d[i, k, m + U11] = (d[a, k, m + U11] - s11 / k - wk * d[a, 0, m + U11]) / a0


@njit(cache=True, nogil=True, error_model="numpy")
def log_d8(c, d, m, i, a, k):
    a0 = c[a, 0]
    if k == 0:
        x0 = d[a, 0, m] / a0
        x1 = d[a, 0, m + U1] / a0
        x2 = d[a, 0, m + U2] / a0
        x3 = d[a, 0, m + U3] / a0
        x4 = d[a, 0, m + U4] / a0
        x5 = d[a, 0, m + U5] / a0
        x6 = d[a, 0, m + U6] / a0
        x7 = d[a, 0, m + U7] / a0
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        return
    wk = c[i, k]
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    for j in range(1, k):
        cw = j * c[i, j]
        ca = j * c[a, k - j]
        s0 += d[i, j, m] * ca + cw * d[a, k - j, m]
        s1 += d[i, j, m + U1] * ca + cw * d[a, k - j, m + U1]
        s2 += d[i, j, m + U2] * ca + cw * d[a, k - j, m + U2]
        s3 += d[i, j, m + U3] * ca + cw * d[a, k - j, m + U3]
        s4 += d[i, j, m + U4] * ca + cw * d[a, k - j, m + U4]
        s5 += d[i, j, m + U5] * ca + cw * d[a, k - j, m + U5]
        s6 += d[i, j, m + U6] * ca + cw * d[a, k - j, m + U6]
        s7 += d[i, j, m + U7] * ca + cw * d[a, k - j, m + U7]
    d[i, k, m] = (d[a, k, m] - s0 / k - wk * d[a, 0, m]) / a0
    d[i, k, m + U1] = (d[a, k, m + U1] - s1 / k - wk * d[a, 0, m + U1]) / a0
    d[i, k, m + U2] = (d[a, k, m + U2] - s2 / k - wk * d[a, 0, m + U2]) / a0
    d[i, k, m + U3] = (d[a, k, m + U3] - s3 / k - wk * d[a, 0, m + U3]) / a0
    d[i, k, m + U4] = (d[a, k, m + U4] - s4 / k - wk * d[a, 0, m + U4]) / a0
    d[i, k, m + U5] = (d[a, k, m + U5] - s5 / k - wk * d[a, 0, m + U5]) / a0
    d[i, k, m + U6] = (d[a, k, m + U6] - s6 / k - wk * d[a, 0, m + U6]) / a0
    d[i, k, m + U7] = (d[a, k, m + U7] - s7 / k - wk * d[a, 0, m + U7]) / a0


@njit(cache=True, nogil=True, error_model="numpy")
def log_d4(c, d, m, i, a, k):
    a0 = c[a, 0]
    if k == 0:
        x0 = d[a, 0, m] / a0
        x1 = d[a, 0, m + U1] / a0
        x2 = d[a, 0, m + U2] / a0
        x3 = d[a, 0, m + U3] / a0
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        return
    wk = c[i, k]
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for j in range(1, k):
        cw = j * c[i, j]
        ca = j * c[a, k - j]
        s0 += d[i, j, m] * ca + cw * d[a, k - j, m]
        s1 += d[i, j, m + U1] * ca + cw * d[a, k - j, m + U1]
        s2 += d[i, j, m + U2] * ca + cw * d[a, k - j, m + U2]
        s3 += d[i, j, m + U3] * ca + cw * d[a, k - j, m + U3]
    d[i, k, m] = (d[a, k, m] - s0 / k - wk * d[a, 0, m]) / a0
    d[i, k, m + U1] = (d[a, k, m + U1] - s1 / k - wk * d[a, 0, m + U1]) / a0
    d[i, k, m + U2] = (d[a, k, m + U2] - s2 / k - wk * d[a, 0, m + U2]) / a0
    d[i, k, m + U3] = (d[a, k, m + U3] - s3 / k - wk * d[a, 0, m + U3]) / a0


@njit(cache=True, nogil=True, error_model="numpy")
def log_d(c, d, nd, i, a, k):
    m = 0
    while nd - m >= 12:
        log_d12(c, d, np.uint64(m), i, a, k)
        m += 12
    while nd - m >= 8:
        log_d8(c, d, np.uint64(m), i, a, k)
        m += 8
    while nd - m >= 4:
        log_d4(c, d, np.uint64(m), i, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def sincos_d12(c, d, m, s_row, c_row, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    q8 = 0.0
    q9 = 0.0
    q10 = 0.0
    q11 = 0.0
    for j in range(k + 1):
        cc = c[c_row, j]
        cs = c[s_row, j]
        x0 = d[a, k - j, m]
        x1 = d[a, k - j, m + U1]
        x2 = d[a, k - j, m + U2]
        x3 = d[a, k - j, m + U3]
        x4 = d[a, k - j, m + U4]
        x5 = d[a, k - j, m + U5]
        x6 = d[a, k - j, m + U6]
        x7 = d[a, k - j, m + U7]
        x8 = d[a, k - j, m + U8]
        x9 = d[a, k - j, m + U9]
        x10 = d[a, k - j, m + U10]
        x11 = d[a, k - j, m + U11]
        s0 = fma(cc, x0, s0)
        s1 = fma(cc, x1, s1)
        s2 = fma(cc, x2, s2)
        s3 = fma(cc, x3, s3)
        s4 = fma(cc, x4, s4)
        s5 = fma(cc, x5, s5)
        s6 = fma(cc, x6, s6)
        s7 = fma(cc, x7, s7)
        s8 = fma(cc, x8, s8)
        s9 = fma(cc, x9, s9)
        s10 = fma(cc, x10, s10)
        s11 = fma(cc, x11, s11)
        q0 = fma(cs, x0, q0)
        q1 = fma(cs, x1, q1)
        q2 = fma(cs, x2, q2)
        q3 = fma(cs, x3, q3)
        q4 = fma(cs, x4, q4)
        q5 = fma(cs, x5, q5)
        q6 = fma(cs, x6, q6)
        q7 = fma(cs, x7, q7)
        q8 = fma(cs, x8, q8)
        q9 = fma(cs, x9, q9)
        q10 = fma(cs, x10, q10)
        q11 = fma(cs, x11, q11)
    d[s_row, k, m] = s0
    d[s_row, k, m + U1] = s1
    d[s_row, k, m + U2] = s2
    d[s_row, k, m + U3] = s3
    d[s_row, k, m + U4] = s4
    d[s_row, k, m + U5] = s5
    d[s_row, k, m + U6] = s6
    d[s_row, k, m + U7] = s7
    d[s_row, k, m + U8] = s8
    d[s_row, k, m + U9] = s9
    d[s_row, k, m + U10] = s10
    d[s_row, k, m + U11] = s11
    d[c_row, k, m] = -q0
    d[c_row, k, m + U1] = -q1
    d[c_row, k, m + U2] = -q2
    d[c_row, k, m + U3] = -q3
    d[c_row, k, m + U4] = -q4
    d[c_row, k, m + U5] = -q5
    d[c_row, k, m + U6] = -q6
    d[c_row, k, m + U7] = -q7
    d[c_row, k, m + U8] = -q8
    d[c_row, k, m + U9] = -q9
    d[c_row, k, m + U10] = -q10
    d[c_row, k, m + U11] = -q11


@njit(cache=True, nogil=True, error_model="numpy")
def sincos_d8(c, d, m, s_row, c_row, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    for j in range(k + 1):
        cc = c[c_row, j]
        cs = c[s_row, j]
        x0 = d[a, k - j, m]
        x1 = d[a, k - j, m + U1]
        x2 = d[a, k - j, m + U2]
        x3 = d[a, k - j, m + U3]
        x4 = d[a, k - j, m + U4]
        x5 = d[a, k - j, m + U5]
        x6 = d[a, k - j, m + U6]
        x7 = d[a, k - j, m + U7]
        s0 = fma(cc, x0, s0)
        s1 = fma(cc, x1, s1)
        s2 = fma(cc, x2, s2)
        s3 = fma(cc, x3, s3)
        s4 = fma(cc, x4, s4)
        s5 = fma(cc, x5, s5)
        s6 = fma(cc, x6, s6)
        s7 = fma(cc, x7, s7)
        q0 = fma(cs, x0, q0)
        q1 = fma(cs, x1, q1)
        q2 = fma(cs, x2, q2)
        q3 = fma(cs, x3, q3)
        q4 = fma(cs, x4, q4)
        q5 = fma(cs, x5, q5)
        q6 = fma(cs, x6, q6)
        q7 = fma(cs, x7, q7)
    d[s_row, k, m] = s0
    d[s_row, k, m + U1] = s1
    d[s_row, k, m + U2] = s2
    d[s_row, k, m + U3] = s3
    d[s_row, k, m + U4] = s4
    d[s_row, k, m + U5] = s5
    d[s_row, k, m + U6] = s6
    d[s_row, k, m + U7] = s7
    d[c_row, k, m] = -q0
    d[c_row, k, m + U1] = -q1
    d[c_row, k, m + U2] = -q2
    d[c_row, k, m + U3] = -q3
    d[c_row, k, m + U4] = -q4
    d[c_row, k, m + U5] = -q5
    d[c_row, k, m + U6] = -q6
    d[c_row, k, m + U7] = -q7


@njit(cache=True, nogil=True, error_model="numpy")
def sincos_d4(c, d, m, s_row, c_row, a, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    for j in range(k + 1):
        cc = c[c_row, j]
        cs = c[s_row, j]
        x0 = d[a, k - j, m]
        x1 = d[a, k - j, m + U1]
        x2 = d[a, k - j, m + U2]
        x3 = d[a, k - j, m + U3]
        s0 = fma(cc, x0, s0)
        s1 = fma(cc, x1, s1)
        s2 = fma(cc, x2, s2)
        s3 = fma(cc, x3, s3)
        q0 = fma(cs, x0, q0)
        q1 = fma(cs, x1, q1)
        q2 = fma(cs, x2, q2)
        q3 = fma(cs, x3, q3)
    d[s_row, k, m] = s0
    d[s_row, k, m + U1] = s1
    d[s_row, k, m + U2] = s2
    d[s_row, k, m + U3] = s3
    d[c_row, k, m] = -q0
    d[c_row, k, m + U1] = -q1
    d[c_row, k, m + U2] = -q2
    d[c_row, k, m + U3] = -q3


@njit(cache=True, nogil=True, error_model="numpy")
def sincos_d(c, d, nd, s_row, c_row, a, k):
    m = 0
    while nd - m >= 12:
        sincos_d12(c, d, np.uint64(m), s_row, c_row, a, k)
        m += 12
    while nd - m >= 8:
        sincos_d8(c, d, np.uint64(m), s_row, c_row, a, k)
        m += 8
    while nd - m >= 4:
        sincos_d4(c, d, np.uint64(m), s_row, c_row, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def tan_like_d12(c, d, m, i, v, a, sgn, k):
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        x0 = v0 * d[a, 0, m]
        x1 = v0 * d[a, 0, m + U1]
        x2 = v0 * d[a, 0, m + U2]
        x3 = v0 * d[a, 0, m + U3]
        x4 = v0 * d[a, 0, m + U4]
        x5 = v0 * d[a, 0, m + U5]
        x6 = v0 * d[a, 0, m + U6]
        x7 = v0 * d[a, 0, m + U7]
        x8 = v0 * d[a, 0, m + U8]
        x9 = v0 * d[a, 0, m + U9]
        x10 = v0 * d[a, 0, m + U10]
        x11 = v0 * d[a, 0, m + U11]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        d[i, 0, m + U8] = x8
        d[i, 0, m + U9] = x9
        d[i, 0, m + U10] = x10
        d[i, 0, m + U11] = x11
        d[v, 0, m] = sgn * 2.0 * w0 * x0
        d[v, 0, m + U1] = sgn * 2.0 * w0 * x1
        d[v, 0, m + U2] = sgn * 2.0 * w0 * x2
        d[v, 0, m + U3] = sgn * 2.0 * w0 * x3
        d[v, 0, m + U4] = sgn * 2.0 * w0 * x4
        d[v, 0, m + U5] = sgn * 2.0 * w0 * x5
        d[v, 0, m + U6] = sgn * 2.0 * w0 * x6
        d[v, 0, m + U7] = sgn * 2.0 * w0 * x7
        d[v, 0, m + U8] = sgn * 2.0 * w0 * x8
        d[v, 0, m + U9] = sgn * 2.0 * w0 * x9
        d[v, 0, m + U10] = sgn * 2.0 * w0 * x10
        d[v, 0, m + U11] = sgn * 2.0 * w0 * x11
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jv = j * c[v, k - j]
        s0 += d[a, j, m] * jv + ja * d[v, k - j, m]
        s1 += d[a, j, m + U1] * jv + ja * d[v, k - j, m + U1]
        s2 += d[a, j, m + U2] * jv + ja * d[v, k - j, m + U2]
        s3 += d[a, j, m + U3] * jv + ja * d[v, k - j, m + U3]
        s4 += d[a, j, m + U4] * jv + ja * d[v, k - j, m + U4]
        s5 += d[a, j, m + U5] * jv + ja * d[v, k - j, m + U5]
        s6 += d[a, j, m + U6] * jv + ja * d[v, k - j, m + U6]
        s7 += d[a, j, m + U7] * jv + ja * d[v, k - j, m + U7]
        s8 += d[a, j, m + U8] * jv + ja * d[v, k - j, m + U8]
        s9 += d[a, j, m + U9] * jv + ja * d[v, k - j, m + U9]
        s10 += d[a, j, m + U10] * jv + ja * d[v, k - j, m + U10]
        s11 += d[a, j, m + U11] * jv + ja * d[v, k - j, m + U11]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k
    d[i, k, m + U4] = s4 / k
    d[i, k, m + U5] = s5 / k
    d[i, k, m + U6] = s6 / k
    d[i, k, m + U7] = s7 / k
    d[i, k, m + U8] = s8 / k
    d[i, k, m + U9] = s9 / k
    d[i, k, m + U10] = s10 / k
    d[i, k, m + U11] = s11 / k
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    q8 = 0.0
    q9 = 0.0
    q10 = 0.0
    q11 = 0.0
    for j in range(k + 1):
        cw = 2.0 * sgn * c[i, j]
        q0 += cw * d[i, k - j, m]
        q1 += cw * d[i, k - j, m + U1]
        q2 += cw * d[i, k - j, m + U2]
        q3 += cw * d[i, k - j, m + U3]
        q4 += cw * d[i, k - j, m + U4]
        q5 += cw * d[i, k - j, m + U5]
        q6 += cw * d[i, k - j, m + U6]
        q7 += cw * d[i, k - j, m + U7]
        q8 += cw * d[i, k - j, m + U8]
        q9 += cw * d[i, k - j, m + U9]
        q10 += cw * d[i, k - j, m + U10]
        q11 += cw * d[i, k - j, m + U11]
    d[v, k, m] = q0
    d[v, k, m + U1] = q1
    d[v, k, m + U2] = q2
    d[v, k, m + U3] = q3
    d[v, k, m + U4] = q4
    d[v, k, m + U5] = q5
    d[v, k, m + U6] = q6
    d[v, k, m + U7] = q7
    d[v, k, m + U8] = q8
    d[v, k, m + U9] = q9
    d[v, k, m + U10] = q10
    d[v, k, m + U11] = q11


@njit(cache=True, nogil=True, error_model="numpy")
def tan_like_d8(c, d, m, i, v, a, sgn, k):
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        x0 = v0 * d[a, 0, m]
        x1 = v0 * d[a, 0, m + U1]
        x2 = v0 * d[a, 0, m + U2]
        x3 = v0 * d[a, 0, m + U3]
        x4 = v0 * d[a, 0, m + U4]
        x5 = v0 * d[a, 0, m + U5]
        x6 = v0 * d[a, 0, m + U6]
        x7 = v0 * d[a, 0, m + U7]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[i, 0, m + U4] = x4
        d[i, 0, m + U5] = x5
        d[i, 0, m + U6] = x6
        d[i, 0, m + U7] = x7
        d[v, 0, m] = sgn * 2.0 * w0 * x0
        d[v, 0, m + U1] = sgn * 2.0 * w0 * x1
        d[v, 0, m + U2] = sgn * 2.0 * w0 * x2
        d[v, 0, m + U3] = sgn * 2.0 * w0 * x3
        d[v, 0, m + U4] = sgn * 2.0 * w0 * x4
        d[v, 0, m + U5] = sgn * 2.0 * w0 * x5
        d[v, 0, m + U6] = sgn * 2.0 * w0 * x6
        d[v, 0, m + U7] = sgn * 2.0 * w0 * x7
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jv = j * c[v, k - j]
        s0 += d[a, j, m] * jv + ja * d[v, k - j, m]
        s1 += d[a, j, m + U1] * jv + ja * d[v, k - j, m + U1]
        s2 += d[a, j, m + U2] * jv + ja * d[v, k - j, m + U2]
        s3 += d[a, j, m + U3] * jv + ja * d[v, k - j, m + U3]
        s4 += d[a, j, m + U4] * jv + ja * d[v, k - j, m + U4]
        s5 += d[a, j, m + U5] * jv + ja * d[v, k - j, m + U5]
        s6 += d[a, j, m + U6] * jv + ja * d[v, k - j, m + U6]
        s7 += d[a, j, m + U7] * jv + ja * d[v, k - j, m + U7]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k
    d[i, k, m + U4] = s4 / k
    d[i, k, m + U5] = s5 / k
    d[i, k, m + U6] = s6 / k
    d[i, k, m + U7] = s7 / k
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    for j in range(k + 1):
        cw = 2.0 * sgn * c[i, j]
        q0 += cw * d[i, k - j, m]
        q1 += cw * d[i, k - j, m + U1]
        q2 += cw * d[i, k - j, m + U2]
        q3 += cw * d[i, k - j, m + U3]
        q4 += cw * d[i, k - j, m + U4]
        q5 += cw * d[i, k - j, m + U5]
        q6 += cw * d[i, k - j, m + U6]
        q7 += cw * d[i, k - j, m + U7]
    d[v, k, m] = q0
    d[v, k, m + U1] = q1
    d[v, k, m + U2] = q2
    d[v, k, m + U3] = q3
    d[v, k, m + U4] = q4
    d[v, k, m + U5] = q5
    d[v, k, m + U6] = q6
    d[v, k, m + U7] = q7


@njit(cache=True, nogil=True, error_model="numpy")
def tan_like_d4(c, d, m, i, v, a, sgn, k):
    if k == 0:
        v0 = c[v, 0]
        w0 = c[i, 0]
        x0 = v0 * d[a, 0, m]
        x1 = v0 * d[a, 0, m + U1]
        x2 = v0 * d[a, 0, m + U2]
        x3 = v0 * d[a, 0, m + U3]
        d[i, 0, m] = x0
        d[i, 0, m + U1] = x1
        d[i, 0, m + U2] = x2
        d[i, 0, m + U3] = x3
        d[v, 0, m] = sgn * 2.0 * w0 * x0
        d[v, 0, m + U1] = sgn * 2.0 * w0 * x1
        d[v, 0, m + U2] = sgn * 2.0 * w0 * x2
        d[v, 0, m + U3] = sgn * 2.0 * w0 * x3
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for j in range(1, k + 1):
        ja = j * c[a, j]
        jv = j * c[v, k - j]
        s0 += d[a, j, m] * jv + ja * d[v, k - j, m]
        s1 += d[a, j, m + U1] * jv + ja * d[v, k - j, m + U1]
        s2 += d[a, j, m + U2] * jv + ja * d[v, k - j, m + U2]
        s3 += d[a, j, m + U3] * jv + ja * d[v, k - j, m + U3]
    d[i, k, m] = s0 / k
    d[i, k, m + U1] = s1 / k
    d[i, k, m + U2] = s2 / k
    d[i, k, m + U3] = s3 / k
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    for j in range(k + 1):
        cw = 2.0 * sgn * c[i, j]
        q0 += cw * d[i, k - j, m]
        q1 += cw * d[i, k - j, m + U1]
        q2 += cw * d[i, k - j, m + U2]
        q3 += cw * d[i, k - j, m + U3]
    d[v, k, m] = q0
    d[v, k, m + U1] = q1
    d[v, k, m + U2] = q2
    d[v, k, m + U3] = q3


@njit(cache=True, nogil=True, error_model="numpy")
def tan_like_d(c, d, nd, i, v, a, sgn, k):
    m = 0
    while nd - m >= 12:
        tan_like_d12(c, d, np.uint64(m), i, v, a, sgn, k)
        m += 12
    while nd - m >= 8:
        tan_like_d8(c, d, np.uint64(m), i, v, a, sgn, k)
        m += 8
    while nd - m >= 4:
        tan_like_d4(c, d, np.uint64(m), i, v, a, sgn, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def atan_d12(c, d, m, i, dd, a, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    q8 = 0.0
    q9 = 0.0
    q10 = 0.0
    q11 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        q0 += ca * d[a, k - j, m]
        q1 += ca * d[a, k - j, m + U1]
        q2 += ca * d[a, k - j, m + U2]
        q3 += ca * d[a, k - j, m + U3]
        q4 += ca * d[a, k - j, m + U4]
        q5 += ca * d[a, k - j, m + U5]
        q6 += ca * d[a, k - j, m + U6]
        q7 += ca * d[a, k - j, m + U7]
        q8 += ca * d[a, k - j, m + U8]
        q9 += ca * d[a, k - j, m + U9]
        q10 += ca * d[a, k - j, m + U10]
        q11 += ca * d[a, k - j, m + U11]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    d[dd, k, m + U4] = q4
    d[dd, k, m + U5] = q5
    d[dd, k, m + U6] = q6
    d[dd, k, m + U7] = q7
    d[dd, k, m + U8] = q8
    d[dd, k, m + U9] = q9
    d[dd, k, m + U10] = q10
    d[dd, k, m + U11] = q11
    if k == 0:
        d[i, 0, m] = d[a, 0, m] / d0
        d[i, 0, m + U1] = d[a, 0, m + U1] / d0
        d[i, 0, m + U2] = d[a, 0, m + U2] / d0
        d[i, 0, m + U3] = d[a, 0, m + U3] / d0
        d[i, 0, m + U4] = d[a, 0, m + U4] / d0
        d[i, 0, m + U5] = d[a, 0, m + U5] / d0
        d[i, 0, m + U6] = d[a, 0, m + U6] / d0
        d[i, 0, m + U7] = d[a, 0, m + U7] / d0
        d[i, 0, m + U8] = d[a, 0, m + U8] / d0
        d[i, 0, m + U9] = d[a, 0, m + U9] / d0
        d[i, 0, m + U10] = d[a, 0, m + U10] / d0
        d[i, 0, m + U11] = d[a, 0, m + U11] / d0
        return
    s0 = k * d[a, k, m] - k * d[dd, 0, m] * wk
    s1 = k * d[a, k, m + U1] - k * d[dd, 0, m + U1] * wk
    s2 = k * d[a, k, m + U2] - k * d[dd, 0, m + U2] * wk
    s3 = k * d[a, k, m + U3] - k * d[dd, 0, m + U3] * wk
    s4 = k * d[a, k, m + U4] - k * d[dd, 0, m + U4] * wk
    s5 = k * d[a, k, m + U5] - k * d[dd, 0, m + U5] * wk
    s6 = k * d[a, k, m + U6] - k * d[dd, 0, m + U6] * wk
    s7 = k * d[a, k, m + U7] - k * d[dd, 0, m + U7] * wk
    s8 = k * d[a, k, m + U8] - k * d[dd, 0, m + U8] * wk
    s9 = k * d[a, k, m + U9] - k * d[dd, 0, m + U9] * wk
    s10 = k * d[a, k, m + U10] - k * d[dd, 0, m + U10] * wk
    s11 = k * d[a, k, m + U11] - k * d[dd, 0, m + U11] * wk
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
        s4 -= d[i, j, m + U4] * jd + jw * d[dd, k - j, m + U4]
        s5 -= d[i, j, m + U5] * jd + jw * d[dd, k - j, m + U5]
        s6 -= d[i, j, m + U6] * jd + jw * d[dd, k - j, m + U6]
        s7 -= d[i, j, m + U7] * jd + jw * d[dd, k - j, m + U7]
        s8 -= d[i, j, m + U8] * jd + jw * d[dd, k - j, m + U8]
        s9 -= d[i, j, m + U9] * jd + jw * d[dd, k - j, m + U9]
        s10 -= d[i, j, m + U10] * jd + jw * d[dd, k - j, m + U10]
        s11 -= d[i, j, m + U11] * jd + jw * d[dd, k - j, m + U11]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)
    d[i, k, m + U4] = s4 / (k * d0)
    d[i, k, m + U5] = s5 / (k * d0)
    d[i, k, m + U6] = s6 / (k * d0)
    d[i, k, m + U7] = s7 / (k * d0)
    d[i, k, m + U8] = s8 / (k * d0)
    d[i, k, m + U9] = s9 / (k * d0)
    d[i, k, m + U10] = s10 / (k * d0)
    d[i, k, m + U11] = s11 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan_d8(c, d, m, i, dd, a, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        q0 += ca * d[a, k - j, m]
        q1 += ca * d[a, k - j, m + U1]
        q2 += ca * d[a, k - j, m + U2]
        q3 += ca * d[a, k - j, m + U3]
        q4 += ca * d[a, k - j, m + U4]
        q5 += ca * d[a, k - j, m + U5]
        q6 += ca * d[a, k - j, m + U6]
        q7 += ca * d[a, k - j, m + U7]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    d[dd, k, m + U4] = q4
    d[dd, k, m + U5] = q5
    d[dd, k, m + U6] = q6
    d[dd, k, m + U7] = q7
    if k == 0:
        d[i, 0, m] = d[a, 0, m] / d0
        d[i, 0, m + U1] = d[a, 0, m + U1] / d0
        d[i, 0, m + U2] = d[a, 0, m + U2] / d0
        d[i, 0, m + U3] = d[a, 0, m + U3] / d0
        d[i, 0, m + U4] = d[a, 0, m + U4] / d0
        d[i, 0, m + U5] = d[a, 0, m + U5] / d0
        d[i, 0, m + U6] = d[a, 0, m + U6] / d0
        d[i, 0, m + U7] = d[a, 0, m + U7] / d0
        return
    s0 = k * d[a, k, m] - k * d[dd, 0, m] * wk
    s1 = k * d[a, k, m + U1] - k * d[dd, 0, m + U1] * wk
    s2 = k * d[a, k, m + U2] - k * d[dd, 0, m + U2] * wk
    s3 = k * d[a, k, m + U3] - k * d[dd, 0, m + U3] * wk
    s4 = k * d[a, k, m + U4] - k * d[dd, 0, m + U4] * wk
    s5 = k * d[a, k, m + U5] - k * d[dd, 0, m + U5] * wk
    s6 = k * d[a, k, m + U6] - k * d[dd, 0, m + U6] * wk
    s7 = k * d[a, k, m + U7] - k * d[dd, 0, m + U7] * wk
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
        s4 -= d[i, j, m + U4] * jd + jw * d[dd, k - j, m + U4]
        s5 -= d[i, j, m + U5] * jd + jw * d[dd, k - j, m + U5]
        s6 -= d[i, j, m + U6] * jd + jw * d[dd, k - j, m + U6]
        s7 -= d[i, j, m + U7] * jd + jw * d[dd, k - j, m + U7]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)
    d[i, k, m + U4] = s4 / (k * d0)
    d[i, k, m + U5] = s5 / (k * d0)
    d[i, k, m + U6] = s6 / (k * d0)
    d[i, k, m + U7] = s7 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan_d4(c, d, m, i, dd, a, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        q0 += ca * d[a, k - j, m]
        q1 += ca * d[a, k - j, m + U1]
        q2 += ca * d[a, k - j, m + U2]
        q3 += ca * d[a, k - j, m + U3]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    if k == 0:
        d[i, 0, m] = d[a, 0, m] / d0
        d[i, 0, m + U1] = d[a, 0, m + U1] / d0
        d[i, 0, m + U2] = d[a, 0, m + U2] / d0
        d[i, 0, m + U3] = d[a, 0, m + U3] / d0
        return
    s0 = k * d[a, k, m] - k * d[dd, 0, m] * wk
    s1 = k * d[a, k, m + U1] - k * d[dd, 0, m + U1] * wk
    s2 = k * d[a, k, m + U2] - k * d[dd, 0, m + U2] * wk
    s3 = k * d[a, k, m + U3] - k * d[dd, 0, m + U3] * wk
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan_d(c, d, nd, i, dd, a, k):
    m = 0
    while nd - m >= 12:
        atan_d12(c, d, np.uint64(m), i, dd, a, k)
        m += 12
    while nd - m >= 8:
        atan_d8(c, d, np.uint64(m), i, dd, a, k)
        m += 8
    while nd - m >= 4:
        atan_d4(c, d, np.uint64(m), i, dd, a, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def atan2_d12(c, d, m, i, dd, y, x, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    q8 = 0.0
    q9 = 0.0
    q10 = 0.0
    q11 = 0.0
    for j in range(k + 1):
        cx = 2.0 * c[x, j]
        cy = 2.0 * c[y, j]
        q0 += cx * d[x, k - j, m] + cy * d[y, k - j, m]
        q1 += cx * d[x, k - j, m + U1] + cy * d[y, k - j, m + U1]
        q2 += cx * d[x, k - j, m + U2] + cy * d[y, k - j, m + U2]
        q3 += cx * d[x, k - j, m + U3] + cy * d[y, k - j, m + U3]
        q4 += cx * d[x, k - j, m + U4] + cy * d[y, k - j, m + U4]
        q5 += cx * d[x, k - j, m + U5] + cy * d[y, k - j, m + U5]
        q6 += cx * d[x, k - j, m + U6] + cy * d[y, k - j, m + U6]
        q7 += cx * d[x, k - j, m + U7] + cy * d[y, k - j, m + U7]
        q8 += cx * d[x, k - j, m + U8] + cy * d[y, k - j, m + U8]
        q9 += cx * d[x, k - j, m + U9] + cy * d[y, k - j, m + U9]
        q10 += cx * d[x, k - j, m + U10] + cy * d[y, k - j, m + U10]
        q11 += cx * d[x, k - j, m + U11] + cy * d[y, k - j, m + U11]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    d[dd, k, m + U4] = q4
    d[dd, k, m + U5] = q5
    d[dd, k, m + U6] = q6
    d[dd, k, m + U7] = q7
    d[dd, k, m + U8] = q8
    d[dd, k, m + U9] = q9
    d[dd, k, m + U10] = q10
    d[dd, k, m + U11] = q11
    if k == 0:
        x0 = c[x, 0]
        y0 = c[y, 0]
        d[i, 0, m] = (x0 * d[y, 0, m] - y0 * d[x, 0, m]) / d0
        d[i, 0, m + U1] = (x0 * d[y, 0, m + U1] - y0 * d[x, 0, m + U1]) / d0
        d[i, 0, m + U2] = (x0 * d[y, 0, m + U2] - y0 * d[x, 0, m + U2]) / d0
        d[i, 0, m + U3] = (x0 * d[y, 0, m + U3] - y0 * d[x, 0, m + U3]) / d0
        d[i, 0, m + U4] = (x0 * d[y, 0, m + U4] - y0 * d[x, 0, m + U4]) / d0
        d[i, 0, m + U5] = (x0 * d[y, 0, m + U5] - y0 * d[x, 0, m + U5]) / d0
        d[i, 0, m + U6] = (x0 * d[y, 0, m + U6] - y0 * d[x, 0, m + U6]) / d0
        d[i, 0, m + U7] = (x0 * d[y, 0, m + U7] - y0 * d[x, 0, m + U7]) / d0
        d[i, 0, m + U8] = (x0 * d[y, 0, m + U8] - y0 * d[x, 0, m + U8]) / d0
        d[i, 0, m + U9] = (x0 * d[y, 0, m + U9] - y0 * d[x, 0, m + U9]) / d0
        d[i, 0, m + U10] = (x0 * d[y, 0, m + U10] - y0 * d[x, 0, m + U10]) / d0
        d[i, 0, m + U11] = (x0 * d[y, 0, m + U11] - y0 * d[x, 0, m + U11]) / d0
        return
    s0 = -k * d[dd, 0, m] * wk
    s1 = -k * d[dd, 0, m + U1] * wk
    s2 = -k * d[dd, 0, m + U2] * wk
    s3 = -k * d[dd, 0, m + U3] * wk
    s4 = -k * d[dd, 0, m + U4] * wk
    s5 = -k * d[dd, 0, m + U5] * wk
    s6 = -k * d[dd, 0, m + U6] * wk
    s7 = -k * d[dd, 0, m + U7] * wk
    s8 = -k * d[dd, 0, m + U8] * wk
    s9 = -k * d[dd, 0, m + U9] * wk
    s10 = -k * d[dd, 0, m + U10] * wk
    s11 = -k * d[dd, 0, m + U11] * wk
    for j in range(k):
        f = j + 1.0
        xa = f * c[x, k - 1 - j]
        yb = f * c[y, j + 1]
        ya = f * c[y, k - 1 - j]
        xb = f * c[x, j + 1]
        s0 += (d[x, k - 1 - j, m] * yb + xa * d[y, j + 1, m]
               - d[y, k - 1 - j, m] * xb - ya * d[x, j + 1, m])
        s1 += (d[x, k - 1 - j, m + U1] * yb + xa * d[y, j + 1, m + U1]
               - d[y, k - 1 - j, m + U1] * xb - ya * d[x, j + 1, m + U1])
        s2 += (d[x, k - 1 - j, m + U2] * yb + xa * d[y, j + 1, m + U2]
               - d[y, k - 1 - j, m + U2] * xb - ya * d[x, j + 1, m + U2])
        s3 += (d[x, k - 1 - j, m + U3] * yb + xa * d[y, j + 1, m + U3]
               - d[y, k - 1 - j, m + U3] * xb - ya * d[x, j + 1, m + U3])
        s4 += (d[x, k - 1 - j, m + U4] * yb + xa * d[y, j + 1, m + U4]
               - d[y, k - 1 - j, m + U4] * xb - ya * d[x, j + 1, m + U4])
        s5 += (d[x, k - 1 - j, m + U5] * yb + xa * d[y, j + 1, m + U5]
               - d[y, k - 1 - j, m + U5] * xb - ya * d[x, j + 1, m + U5])
        s6 += (d[x, k - 1 - j, m + U6] * yb + xa * d[y, j + 1, m + U6]
               - d[y, k - 1 - j, m + U6] * xb - ya * d[x, j + 1, m + U6])
        s7 += (d[x, k - 1 - j, m + U7] * yb + xa * d[y, j + 1, m + U7]
               - d[y, k - 1 - j, m + U7] * xb - ya * d[x, j + 1, m + U7])
        s8 += (d[x, k - 1 - j, m + U8] * yb + xa * d[y, j + 1, m + U8]
               - d[y, k - 1 - j, m + U8] * xb - ya * d[x, j + 1, m + U8])
        s9 += (d[x, k - 1 - j, m + U9] * yb + xa * d[y, j + 1, m + U9]
               - d[y, k - 1 - j, m + U9] * xb - ya * d[x, j + 1, m + U9])
        s10 += (d[x, k - 1 - j, m + U10] * yb + xa * d[y, j + 1, m + U10]
               - d[y, k - 1 - j, m + U10] * xb - ya * d[x, j + 1, m + U10])
        s11 += (d[x, k - 1 - j, m + U11] * yb + xa * d[y, j + 1, m + U11]
               - d[y, k - 1 - j, m + U11] * xb - ya * d[x, j + 1, m + U11])
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
        s4 -= d[i, j, m + U4] * jd + jw * d[dd, k - j, m + U4]
        s5 -= d[i, j, m + U5] * jd + jw * d[dd, k - j, m + U5]
        s6 -= d[i, j, m + U6] * jd + jw * d[dd, k - j, m + U6]
        s7 -= d[i, j, m + U7] * jd + jw * d[dd, k - j, m + U7]
        s8 -= d[i, j, m + U8] * jd + jw * d[dd, k - j, m + U8]
        s9 -= d[i, j, m + U9] * jd + jw * d[dd, k - j, m + U9]
        s10 -= d[i, j, m + U10] * jd + jw * d[dd, k - j, m + U10]
        s11 -= d[i, j, m + U11] * jd + jw * d[dd, k - j, m + U11]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)
    d[i, k, m + U4] = s4 / (k * d0)
    d[i, k, m + U5] = s5 / (k * d0)
    d[i, k, m + U6] = s6 / (k * d0)
    d[i, k, m + U7] = s7 / (k * d0)
    d[i, k, m + U8] = s8 / (k * d0)
    d[i, k, m + U9] = s9 / (k * d0)
    d[i, k, m + U10] = s10 / (k * d0)
    d[i, k, m + U11] = s11 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan2_d8(c, d, m, i, dd, y, x, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    q4 = 0.0
    q5 = 0.0
    q6 = 0.0
    q7 = 0.0
    for j in range(k + 1):
        cx = 2.0 * c[x, j]
        cy = 2.0 * c[y, j]
        q0 += cx * d[x, k - j, m] + cy * d[y, k - j, m]
        q1 += cx * d[x, k - j, m + U1] + cy * d[y, k - j, m + U1]
        q2 += cx * d[x, k - j, m + U2] + cy * d[y, k - j, m + U2]
        q3 += cx * d[x, k - j, m + U3] + cy * d[y, k - j, m + U3]
        q4 += cx * d[x, k - j, m + U4] + cy * d[y, k - j, m + U4]
        q5 += cx * d[x, k - j, m + U5] + cy * d[y, k - j, m + U5]
        q6 += cx * d[x, k - j, m + U6] + cy * d[y, k - j, m + U6]
        q7 += cx * d[x, k - j, m + U7] + cy * d[y, k - j, m + U7]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    d[dd, k, m + U4] = q4
    d[dd, k, m + U5] = q5
    d[dd, k, m + U6] = q6
    d[dd, k, m + U7] = q7
    if k == 0:
        x0 = c[x, 0]
        y0 = c[y, 0]
        d[i, 0, m] = (x0 * d[y, 0, m] - y0 * d[x, 0, m]) / d0
        d[i, 0, m + U1] = (x0 * d[y, 0, m + U1] - y0 * d[x, 0, m + U1]) / d0
        d[i, 0, m + U2] = (x0 * d[y, 0, m + U2] - y0 * d[x, 0, m + U2]) / d0
        d[i, 0, m + U3] = (x0 * d[y, 0, m + U3] - y0 * d[x, 0, m + U3]) / d0
        d[i, 0, m + U4] = (x0 * d[y, 0, m + U4] - y0 * d[x, 0, m + U4]) / d0
        d[i, 0, m + U5] = (x0 * d[y, 0, m + U5] - y0 * d[x, 0, m + U5]) / d0
        d[i, 0, m + U6] = (x0 * d[y, 0, m + U6] - y0 * d[x, 0, m + U6]) / d0
        d[i, 0, m + U7] = (x0 * d[y, 0, m + U7] - y0 * d[x, 0, m + U7]) / d0
        return
    s0 = -k * d[dd, 0, m] * wk
    s1 = -k * d[dd, 0, m + U1] * wk
    s2 = -k * d[dd, 0, m + U2] * wk
    s3 = -k * d[dd, 0, m + U3] * wk
    s4 = -k * d[dd, 0, m + U4] * wk
    s5 = -k * d[dd, 0, m + U5] * wk
    s6 = -k * d[dd, 0, m + U6] * wk
    s7 = -k * d[dd, 0, m + U7] * wk
    for j in range(k):
        f = j + 1.0
        xa = f * c[x, k - 1 - j]
        yb = f * c[y, j + 1]
        ya = f * c[y, k - 1 - j]
        xb = f * c[x, j + 1]
        s0 += (d[x, k - 1 - j, m] * yb + xa * d[y, j + 1, m]
               - d[y, k - 1 - j, m] * xb - ya * d[x, j + 1, m])
        s1 += (d[x, k - 1 - j, m + U1] * yb + xa * d[y, j + 1, m + U1]
               - d[y, k - 1 - j, m + U1] * xb - ya * d[x, j + 1, m + U1])
        s2 += (d[x, k - 1 - j, m + U2] * yb + xa * d[y, j + 1, m + U2]
               - d[y, k - 1 - j, m + U2] * xb - ya * d[x, j + 1, m + U2])
        s3 += (d[x, k - 1 - j, m + U3] * yb + xa * d[y, j + 1, m + U3]
               - d[y, k - 1 - j, m + U3] * xb - ya * d[x, j + 1, m + U3])
        s4 += (d[x, k - 1 - j, m + U4] * yb + xa * d[y, j + 1, m + U4]
               - d[y, k - 1 - j, m + U4] * xb - ya * d[x, j + 1, m + U4])
        s5 += (d[x, k - 1 - j, m + U5] * yb + xa * d[y, j + 1, m + U5]
               - d[y, k - 1 - j, m + U5] * xb - ya * d[x, j + 1, m + U5])
        s6 += (d[x, k - 1 - j, m + U6] * yb + xa * d[y, j + 1, m + U6]
               - d[y, k - 1 - j, m + U6] * xb - ya * d[x, j + 1, m + U6])
        s7 += (d[x, k - 1 - j, m + U7] * yb + xa * d[y, j + 1, m + U7]
               - d[y, k - 1 - j, m + U7] * xb - ya * d[x, j + 1, m + U7])
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
        s4 -= d[i, j, m + U4] * jd + jw * d[dd, k - j, m + U4]
        s5 -= d[i, j, m + U5] * jd + jw * d[dd, k - j, m + U5]
        s6 -= d[i, j, m + U6] * jd + jw * d[dd, k - j, m + U6]
        s7 -= d[i, j, m + U7] * jd + jw * d[dd, k - j, m + U7]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)
    d[i, k, m + U4] = s4 / (k * d0)
    d[i, k, m + U5] = s5 / (k * d0)
    d[i, k, m + U6] = s6 / (k * d0)
    d[i, k, m + U7] = s7 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan2_d4(c, d, m, i, dd, y, x, k):
    d0 = c[dd, 0]
    wk = c[i, k]
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    q3 = 0.0
    for j in range(k + 1):
        cx = 2.0 * c[x, j]
        cy = 2.0 * c[y, j]
        q0 += cx * d[x, k - j, m] + cy * d[y, k - j, m]
        q1 += cx * d[x, k - j, m + U1] + cy * d[y, k - j, m + U1]
        q2 += cx * d[x, k - j, m + U2] + cy * d[y, k - j, m + U2]
        q3 += cx * d[x, k - j, m + U3] + cy * d[y, k - j, m + U3]
    d[dd, k, m] = q0
    d[dd, k, m + U1] = q1
    d[dd, k, m + U2] = q2
    d[dd, k, m + U3] = q3
    if k == 0:
        x0 = c[x, 0]
        y0 = c[y, 0]
        d[i, 0, m] = (x0 * d[y, 0, m] - y0 * d[x, 0, m]) / d0
        d[i, 0, m + U1] = (x0 * d[y, 0, m + U1] - y0 * d[x, 0, m + U1]) / d0
        d[i, 0, m + U2] = (x0 * d[y, 0, m + U2] - y0 * d[x, 0, m + U2]) / d0
        d[i, 0, m + U3] = (x0 * d[y, 0, m + U3] - y0 * d[x, 0, m + U3]) / d0
        return
    s0 = -k * d[dd, 0, m] * wk
    s1 = -k * d[dd, 0, m + U1] * wk
    s2 = -k * d[dd, 0, m + U2] * wk
    s3 = -k * d[dd, 0, m + U3] * wk
    for j in range(k):
        f = j + 1.0
        xa = f * c[x, k - 1 - j]
        yb = f * c[y, j + 1]
        ya = f * c[y, k - 1 - j]
        xb = f * c[x, j + 1]
        s0 += (d[x, k - 1 - j, m] * yb + xa * d[y, j + 1, m]
               - d[y, k - 1 - j, m] * xb - ya * d[x, j + 1, m])
        s1 += (d[x, k - 1 - j, m + U1] * yb + xa * d[y, j + 1, m + U1]
               - d[y, k - 1 - j, m + U1] * xb - ya * d[x, j + 1, m + U1])
        s2 += (d[x, k - 1 - j, m + U2] * yb + xa * d[y, j + 1, m + U2]
               - d[y, k - 1 - j, m + U2] * xb - ya * d[x, j + 1, m + U2])
        s3 += (d[x, k - 1 - j, m + U3] * yb + xa * d[y, j + 1, m + U3]
               - d[y, k - 1 - j, m + U3] * xb - ya * d[x, j + 1, m + U3])
    for j in range(1, k):
        jw = j * c[i, j]
        jd = j * c[dd, k - j]
        s0 -= d[i, j, m] * jd + jw * d[dd, k - j, m]
        s1 -= d[i, j, m + U1] * jd + jw * d[dd, k - j, m + U1]
        s2 -= d[i, j, m + U2] * jd + jw * d[dd, k - j, m + U2]
        s3 -= d[i, j, m + U3] * jd + jw * d[dd, k - j, m + U3]
    d[i, k, m] = s0 / (k * d0)
    d[i, k, m + U1] = s1 / (k * d0)
    d[i, k, m + U2] = s2 / (k * d0)
    d[i, k, m + U3] = s3 / (k * d0)


@njit(cache=True, nogil=True, error_model="numpy")
def atan2_d(c, d, nd, i, dd, y, x, k):
    m = 0
    while nd - m >= 12:
        atan2_d12(c, d, np.uint64(m), i, dd, y, x, k)
        m += 12
    while nd - m >= 8:
        atan2_d8(c, d, np.uint64(m), i, dd, y, x, k)
        m += 8
    while nd - m >= 4:
        atan2_d4(c, d, np.uint64(m), i, dd, y, x, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_d12(c, d, m, i, a, sgn, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    s8 = 0.0
    s9 = 0.0
    s10 = 0.0
    s11 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
        s4 = fma(ca, d[a, k - j, m + U4], s4)
        s5 = fma(ca, d[a, k - j, m + U5], s5)
        s6 = fma(ca, d[a, k - j, m + U6], s6)
        s7 = fma(ca, d[a, k - j, m + U7], s7)
        s8 = fma(ca, d[a, k - j, m + U8], s8)
        s9 = fma(ca, d[a, k - j, m + U9], s9)
        s10 = fma(ca, d[a, k - j, m + U10], s10)
        s11 = fma(ca, d[a, k - j, m + U11], s11)
    d[i, k, m] = s0 * sgn
    d[i, k, m + U1] = s1 * sgn
    d[i, k, m + U2] = s2 * sgn
    d[i, k, m + U3] = s3 * sgn
    d[i, k, m + U4] = s4 * sgn
    d[i, k, m + U5] = s5 * sgn
    d[i, k, m + U6] = s6 * sgn
    d[i, k, m + U7] = s7 * sgn
    d[i, k, m + U8] = s8 * sgn
    d[i, k, m + U9] = s9 * sgn
    d[i, k, m + U10] = s10 * sgn
    d[i, k, m + U11] = s11 * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_d8(c, d, m, i, a, sgn, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
        s4 = fma(ca, d[a, k - j, m + U4], s4)
        s5 = fma(ca, d[a, k - j, m + U5], s5)
        s6 = fma(ca, d[a, k - j, m + U6], s6)
        s7 = fma(ca, d[a, k - j, m + U7], s7)
    d[i, k, m] = s0 * sgn
    d[i, k, m + U1] = s1 * sgn
    d[i, k, m + U2] = s2 * sgn
    d[i, k, m + U3] = s3 * sgn
    d[i, k, m + U4] = s4 * sgn
    d[i, k, m + U5] = s5 * sgn
    d[i, k, m + U6] = s6 * sgn
    d[i, k, m + U7] = s7 * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_d4(c, d, m, i, a, sgn, k):
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for j in range(k + 1):
        ca = 2.0 * c[a, j]
        s0 = fma(ca, d[a, k - j, m], s0)
        s1 = fma(ca, d[a, k - j, m + U1], s1)
        s2 = fma(ca, d[a, k - j, m + U2], s2)
        s3 = fma(ca, d[a, k - j, m + U3], s3)
    d[i, k, m] = s0 * sgn
    d[i, k, m + U1] = s1 * sgn
    d[i, k, m + U2] = s2 * sgn
    d[i, k, m + U3] = s3 * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_d(c, d, nd, i, a, sgn, k):
    m = 0
    while nd - m >= 12:
        sgnsq_d12(c, d, np.uint64(m), i, a, sgn, k)
        m += 12
    while nd - m >= 8:
        sgnsq_d8(c, d, np.uint64(m), i, a, sgn, k)
        m += 8
    while nd - m >= 4:
        sgnsq_d4(c, d, np.uint64(m), i, a, sgn, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_sq_d12(c, d, m, i, sq, sgn, k):
    d[i, k, m] = d[sq, k, m] * sgn
    d[i, k, m + U1] = d[sq, k, m + U1] * sgn
    d[i, k, m + U2] = d[sq, k, m + U2] * sgn
    d[i, k, m + U3] = d[sq, k, m + U3] * sgn
    d[i, k, m + U4] = d[sq, k, m + U4] * sgn
    d[i, k, m + U5] = d[sq, k, m + U5] * sgn
    d[i, k, m + U6] = d[sq, k, m + U6] * sgn
    d[i, k, m + U7] = d[sq, k, m + U7] * sgn
    d[i, k, m + U8] = d[sq, k, m + U8] * sgn
    d[i, k, m + U9] = d[sq, k, m + U9] * sgn
    d[i, k, m + U10] = d[sq, k, m + U10] * sgn
    d[i, k, m + U11] = d[sq, k, m + U11] * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_sq_d8(c, d, m, i, sq, sgn, k):
    d[i, k, m] = d[sq, k, m] * sgn
    d[i, k, m + U1] = d[sq, k, m + U1] * sgn
    d[i, k, m + U2] = d[sq, k, m + U2] * sgn
    d[i, k, m + U3] = d[sq, k, m + U3] * sgn
    d[i, k, m + U4] = d[sq, k, m + U4] * sgn
    d[i, k, m + U5] = d[sq, k, m + U5] * sgn
    d[i, k, m + U6] = d[sq, k, m + U6] * sgn
    d[i, k, m + U7] = d[sq, k, m + U7] * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_sq_d4(c, d, m, i, sq, sgn, k):
    d[i, k, m] = d[sq, k, m] * sgn
    d[i, k, m + U1] = d[sq, k, m + U1] * sgn
    d[i, k, m + U2] = d[sq, k, m + U2] * sgn
    d[i, k, m + U3] = d[sq, k, m + U3] * sgn


@njit(cache=True, nogil=True, error_model="numpy")
def sgnsq_sq_d(c, d, nd, i, sq, sgn, k):
    m = 0
    while nd - m >= 12:
        sgnsq_sq_d12(c, d, np.uint64(m), i, sq, sgn, k)
        m += 12
    while nd - m >= 8:
        sgnsq_sq_d8(c, d, np.uint64(m), i, sq, sgn, k)
        m += 8
    while nd - m >= 4:
        sgnsq_sq_d4(c, d, np.uint64(m), i, sq, sgn, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def integ_d12(c, d, m, i, f, inv, k):
    x0 = d[f, k, m] * inv
    x1 = d[f, k, m + U1] * inv
    x2 = d[f, k, m + U2] * inv
    x3 = d[f, k, m + U3] * inv
    x4 = d[f, k, m + U4] * inv
    x5 = d[f, k, m + U5] * inv
    x6 = d[f, k, m + U6] * inv
    x7 = d[f, k, m + U7] * inv
    x8 = d[f, k, m + U8] * inv
    x9 = d[f, k, m + U9] * inv
    x10 = d[f, k, m + U10] * inv
    x11 = d[f, k, m + U11] * inv
    d[i, k + 1, m] = x0
    d[i, k + 1, m + U1] = x1
    d[i, k + 1, m + U2] = x2
    d[i, k + 1, m + U3] = x3
    d[i, k + 1, m + U4] = x4
    d[i, k + 1, m + U5] = x5
    d[i, k + 1, m + U6] = x6
    d[i, k + 1, m + U7] = x7
    d[i, k + 1, m + U8] = x8
    d[i, k + 1, m + U9] = x9
    d[i, k + 1, m + U10] = x10
    d[i, k + 1, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def integ_d8(c, d, m, i, f, inv, k):
    x0 = d[f, k, m] * inv
    x1 = d[f, k, m + U1] * inv
    x2 = d[f, k, m + U2] * inv
    x3 = d[f, k, m + U3] * inv
    x4 = d[f, k, m + U4] * inv
    x5 = d[f, k, m + U5] * inv
    x6 = d[f, k, m + U6] * inv
    x7 = d[f, k, m + U7] * inv
    d[i, k + 1, m] = x0
    d[i, k + 1, m + U1] = x1
    d[i, k + 1, m + U2] = x2
    d[i, k + 1, m + U3] = x3
    d[i, k + 1, m + U4] = x4
    d[i, k + 1, m + U5] = x5
    d[i, k + 1, m + U6] = x6
    d[i, k + 1, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def integ_d4(c, d, m, i, f, inv, k):
    x0 = d[f, k, m] * inv
    x1 = d[f, k, m + U1] * inv
    x2 = d[f, k, m + U2] * inv
    x3 = d[f, k, m + U3] * inv
    d[i, k + 1, m] = x0
    d[i, k + 1, m + U1] = x1
    d[i, k + 1, m + U2] = x2
    d[i, k + 1, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def integ_d(c, d, nd, i, f, inv, k):
    m = 0
    while nd - m >= 12:
        integ_d12(c, d, np.uint64(m), i, f, inv, k)
        m += 12
    while nd - m >= 8:
        integ_d8(c, d, np.uint64(m), i, f, inv, k)
        m += 8
    while nd - m >= 4:
        integ_d4(c, d, np.uint64(m), i, f, inv, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def horner_d12(c, d, m, xd, s, r, h, k):
    a0 = d[r, k, m]
    a1 = d[r, k, m + U1]
    a2 = d[r, k, m + U2]
    a3 = d[r, k, m + U3]
    a4 = d[r, k, m + U4]
    a5 = d[r, k, m + U5]
    a6 = d[r, k, m + U6]
    a7 = d[r, k, m + U7]
    a8 = d[r, k, m + U8]
    a9 = d[r, k, m + U9]
    a10 = d[r, k, m + U10]
    a11 = d[r, k, m + U11]
    for j in range(k - 1, -1, -1):
        a0 = a0 * h + d[r, j, m]
        a1 = a1 * h + d[r, j, m + U1]
        a2 = a2 * h + d[r, j, m + U2]
        a3 = a3 * h + d[r, j, m + U3]
        a4 = a4 * h + d[r, j, m + U4]
        a5 = a5 * h + d[r, j, m + U5]
        a6 = a6 * h + d[r, j, m + U6]
        a7 = a7 * h + d[r, j, m + U7]
        a8 = a8 * h + d[r, j, m + U8]
        a9 = a9 * h + d[r, j, m + U9]
        a10 = a10 * h + d[r, j, m + U10]
        a11 = a11 * h + d[r, j, m + U11]
    xd[s, m] = a0
    xd[s, m + U1] = a1
    xd[s, m + U2] = a2
    xd[s, m + U3] = a3
    xd[s, m + U4] = a4
    xd[s, m + U5] = a5
    xd[s, m + U6] = a6
    xd[s, m + U7] = a7
    xd[s, m + U8] = a8
    xd[s, m + U9] = a9
    xd[s, m + U10] = a10
    xd[s, m + U11] = a11


@njit(cache=True, nogil=True, error_model="numpy")
def horner_d8(c, d, m, xd, s, r, h, k):
    a0 = d[r, k, m]
    a1 = d[r, k, m + U1]
    a2 = d[r, k, m + U2]
    a3 = d[r, k, m + U3]
    a4 = d[r, k, m + U4]
    a5 = d[r, k, m + U5]
    a6 = d[r, k, m + U6]
    a7 = d[r, k, m + U7]
    for j in range(k - 1, -1, -1):
        a0 = a0 * h + d[r, j, m]
        a1 = a1 * h + d[r, j, m + U1]
        a2 = a2 * h + d[r, j, m + U2]
        a3 = a3 * h + d[r, j, m + U3]
        a4 = a4 * h + d[r, j, m + U4]
        a5 = a5 * h + d[r, j, m + U5]
        a6 = a6 * h + d[r, j, m + U6]
        a7 = a7 * h + d[r, j, m + U7]
    xd[s, m] = a0
    xd[s, m + U1] = a1
    xd[s, m + U2] = a2
    xd[s, m + U3] = a3
    xd[s, m + U4] = a4
    xd[s, m + U5] = a5
    xd[s, m + U6] = a6
    xd[s, m + U7] = a7


@njit(cache=True, nogil=True, error_model="numpy")
def horner_d4(c, d, m, xd, s, r, h, k):
    a0 = d[r, k, m]
    a1 = d[r, k, m + U1]
    a2 = d[r, k, m + U2]
    a3 = d[r, k, m + U3]
    for j in range(k - 1, -1, -1):
        a0 = a0 * h + d[r, j, m]
        a1 = a1 * h + d[r, j, m + U1]
        a2 = a2 * h + d[r, j, m + U2]
        a3 = a3 * h + d[r, j, m + U3]
    xd[s, m] = a0
    xd[s, m + U1] = a1
    xd[s, m + U2] = a2
    xd[s, m + U3] = a3


@njit(cache=True, nogil=True, error_model="numpy")
def horner_d(c, d, nd, xd, s, r, h, k):
    m = 0
    while nd - m >= 12:
        horner_d12(c, d, np.uint64(m), xd, s, r, h, k)
        m += 12
    while nd - m >= 8:
        horner_d8(c, d, np.uint64(m), xd, s, r, h, k)
        m += 8
    while nd - m >= 4:
        horner_d4(c, d, np.uint64(m), xd, s, r, h, k)
        m += 4


@njit(cache=True, nogil=True, error_model="numpy")
def select_d12(c, d, m, i, a, b, sgn, k):
    src = a if sgn > 0 else b
    x0 = d[src, k, m]
    x1 = d[src, k, m + U1]
    x2 = d[src, k, m + U2]
    x3 = d[src, k, m + U3]
    x4 = d[src, k, m + U4]
    x5 = d[src, k, m + U5]
    x6 = d[src, k, m + U6]
    x7 = d[src, k, m + U7]
    x8 = d[src, k, m + U8]
    x9 = d[src, k, m + U9]
    x10 = d[src, k, m + U10]
    x11 = d[src, k, m + U11]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7
    d[i, k, m + U8] = x8
    d[i, k, m + U9] = x9
    d[i, k, m + U10] = x10
    d[i, k, m + U11] = x11


@njit(cache=True, nogil=True, error_model="numpy")
def select_d8(c, d, m, i, a, b, sgn, k):
    src = a if sgn > 0 else b
    x0 = d[src, k, m]
    x1 = d[src, k, m + U1]
    x2 = d[src, k, m + U2]
    x3 = d[src, k, m + U3]
    x4 = d[src, k, m + U4]
    x5 = d[src, k, m + U5]
    x6 = d[src, k, m + U6]
    x7 = d[src, k, m + U7]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3
    d[i, k, m + U4] = x4
    d[i, k, m + U5] = x5
    d[i, k, m + U6] = x6
    d[i, k, m + U7] = x7


@njit(cache=True, nogil=True, error_model="numpy")
def select_d4(c, d, m, i, a, b, sgn, k):
    src = a if sgn > 0 else b
    x0 = d[src, k, m]
    x1 = d[src, k, m + U1]
    x2 = d[src, k, m + U2]
    x3 = d[src, k, m + U3]
    d[i, k, m] = x0
    d[i, k, m + U1] = x1
    d[i, k, m + U2] = x2
    d[i, k, m + U3] = x3


@njit(cache=True, nogil=True, error_model="numpy")
def select_d(c, d, nd, i, a, b, sgn, k):
    m = 0
    while nd - m >= 12:
        select_d12(c, d, np.uint64(m), i, a, b, sgn, k)
        m += 12
    while nd - m >= 8:
        select_d8(c, d, np.uint64(m), i, a, b, sgn, k)
        m += 8
    while nd - m >= 4:
        select_d4(c, d, np.uint64(m), i, a, b, sgn, k)
        m += 4
