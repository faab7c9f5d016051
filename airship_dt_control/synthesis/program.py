"""Program control on segments (eq. 10): the parameter vector A and what it means.

The landing is divided into segments at the scenario's boundaries t_1 < ... < t_{r-1}
(absolute time [s]); the last segment ends at the touchdown time T, which is the last
entry of A (free: the plan chooses it). On segment i, of length L_i, each command
channel c is a Bernstein polynomial of degree d_c in the local time
tau = (t - t_{i-1}) / L_i in [0, 1]:

    u_ic(tau) = sum_j b_icj B_j,d_c(tau),   B_j,d(tau) = C(d, j) tau^j (1 - tau)^(d - j).

The channels are the side pair's swivel [rad], the side lever [1], the elevator [rad]
and the rear engine's lever [1] (its swivel held down, thrusting up). The programs are
continuous at the boundaries (the conjugation of eq. 7 for the commands): the last
coefficient of a segment is the first of the next, so A holds it once.

Because a Bernstein polynomial lies in the convex hull of its coefficients, the box
limits of the actuators are bounds on the coefficients, and the swivel's rate limit is
a bound on the differences of neighbouring coefficients, d |b_j+1 - b_j| / L_i <= rate:
all linear in A (the last segment's L = T - t_{r-1} is linear in T too). Segments that
lie wholly in the past are dropped from A (:meth:`ProgramLayout.advance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import NDArray

__all__ = ["CHANNELS", "ChannelLimits", "ProgramLayout", "bernstein_gram", "de_casteljau"]

FloatArray = NDArray[np.float64]
CHANNELS = ("side_swivel", "side_lever", "elevator", "rear_lever")


def de_casteljau(coeffs: list, tau):  # type: ignore[no-untyped-def]
    """The Bernstein polynomial with ``coeffs`` at ``tau`` by de Casteljau's scheme
    (products and sums only: runs on floats and on the engine's traced values)."""
    level = list(coeffs)
    one_minus = 1.0 - tau
    while len(level) > 1:
        level = [level[j] * one_minus + level[j + 1] * tau for j in range(len(level) - 1)]
    return level[0]


@cache
def bernstein_gram(degree: int) -> FloatArray:
    """G[j, k] = integral over [0, 1] of B_j,d B_k,d d tau."""
    d = degree
    g = np.zeros((d + 1, d + 1))
    for j in range(d + 1):
        for k in range(d + 1):
            g[j, k] = math.comb(d, j) * math.comb(d, k) / ((2 * d + 1) * math.comb(2 * d, j + k))
    g.setflags(write=False)
    return g


@dataclass(frozen=True)
class ChannelLimits:
    """The actuators' limits: [lower, upper] per channel (rad or 1), and the side swivel's
    rate limit [rad/s] (times a margin below 1, so that the servo's lag keeps inside)."""

    lower: tuple[float, float, float, float]
    upper: tuple[float, float, float, float]
    swivel_rate: float
    #: the side swivel's least value on the last segment [rad] (its lower limit if lower)
    final_swivel_min: float = -math.inf


@dataclass(frozen=True)
class ProgramLayout:
    """Where each Bernstein coefficient of each active segment sits in A.

    ``starts``: the start time [s] of every segment of the landing (the first is the
    landing's start); ``first``: the index of the first segment still active (the one
    holding the current time); ``degrees``: per channel (:data:`CHANNELS`).
    """

    starts: tuple[float, ...]
    first: int
    degrees: tuple[int, int, int, int]

    @property
    def n_segments(self) -> int:
        return len(self.starts)

    @property
    def active(self) -> range:
        return range(self.first, self.n_segments)

    @property
    def size(self) -> int:
        """len(A): the coefficients of the active segments and T."""
        n_active = self.n_segments - self.first
        return sum(1 + n_active * d for d in self.degrees) + 1

    @property
    def t_index(self) -> int:
        """The index of the touchdown time T in A."""
        return self.size - 1

    def indices(self, segment: int, channel: int) -> NDArray[np.intp]:
        """The indices in A of channel ``channel``'s d + 1 coefficients on ``segment``."""
        offset = 0
        n_active = self.n_segments - self.first
        for c in range(channel):
            offset += 1 + n_active * self.degrees[c]
        d = self.degrees[channel]
        k = segment - self.first
        return np.arange(offset + k * d, offset + k * d + d + 1)

    def segment_indices(self, segment: int) -> NDArray[np.intp]:
        """All coefficient indices of ``segment``, channel after channel."""
        return np.concatenate([self.indices(segment, c) for c in range(len(CHANNELS))])

    def bounds(self, segment: int, t_land: float) -> tuple[float, float]:
        """(start, end) [s] of ``segment``; the last ends at T."""
        end = self.starts[segment + 1] if segment + 1 < self.n_segments else t_land
        return self.starts[segment], end

    def segment_at(self, t: float) -> int:
        """The index of the segment holding time t (the last beyond its start)."""
        k = int(np.searchsorted(np.asarray(self.starts), t, side="right")) - 1
        return min(max(k, 0), self.n_segments - 1)

    # -- values ---------------------------------------------------------------------
    def evaluate(self, a: FloatArray, t: float) -> FloatArray:
        """The commands (:data:`CHANNELS`) at time t [s]; held at their values at T
        after T, and at the first active segment's start before it."""
        t_land = float(a[self.t_index])
        seg = min(max(self.segment_at(t), self.first), self.n_segments - 1)
        start, end = self.bounds(seg, t_land)
        tau = min(max((t - start) / max(end - start, 1e-9), 0.0), 1.0)
        return np.array([de_casteljau(list(a[self.indices(seg, c)]), tau)
                         for c in range(len(CHANNELS))])

    def advance(self, a: FloatArray, t: float) -> tuple[ProgramLayout, FloatArray]:
        """The layout and A without the segments that ended before t."""
        first = max(self.first, min(self.segment_at(t), self.n_segments - 1))
        if first == self.first:
            return self, a
        new = ProgramLayout(self.starts, first, self.degrees)
        return new, a[self.kept_indices(new)]

    def kept_indices(self, later: ProgramLayout) -> NDArray[np.intp]:
        """For each entry of a ``later`` layout's A (fewer active segments), its index in
        this layout's A."""
        idx = np.zeros(later.size, dtype=np.intp)
        for c in range(len(CHANNELS)):
            for s in later.active:
                idx[later.indices(s, c)] = self.indices(s, c)
        idx[later.t_index] = self.t_index
        return idx

    def constant(self, values: FloatArray, t_land: float) -> FloatArray:
        """A holding every channel at ``values`` over the whole horizon, touchdown at T."""
        a = np.zeros(self.size)
        for c in range(len(CHANNELS)):
            for s in self.active:
                a[self.indices(s, c)] = values[c]
        a[self.t_index] = t_land
        return a

    def clip(self, a: FloatArray, limits: ChannelLimits) -> FloatArray:
        """A with every coefficient inside its box limits (the last segment's side
        swivel at least ``final_swivel_min``)."""
        out = a.copy()
        for c in range(len(CHANNELS)):
            for s in self.active:
                idx = self.indices(s, c)
                out[idx] = np.clip(out[idx], self._lower(s, c, limits), limits.upper[c])
        return out

    def _lower(self, segment: int, channel: int, limits: ChannelLimits) -> float:
        """The lower limit of a channel's coefficients on a segment (the side swivel's
        on the last segment at least ``final_swivel_min``)."""
        low = limits.lower[channel]
        if channel == 0 and segment == self.n_segments - 1:
            low = max(low, limits.final_swivel_min)
        return low

    # -- the control part of the cost (exact) ---------------------------------------
    def control_cost(self, a: FloatArray, weights: FloatArray, rate_weights: FloatArray
                     ) -> tuple[float, FloatArray, FloatArray]:
        """The integral over the active segments of sum_c w_c u_c^2 + r_c (du_c/dt)^2,
        its gradient and its Hessian in A (exact: a quadratic form in the coefficients
        of each segment, its length a function of T on the last)."""
        n = self.size
        value, grad, hess = 0.0, np.zeros(n), np.zeros((n, n))
        i_t = self.t_index
        t_land = float(a[i_t])
        for s in self.active:
            start, end = self.bounds(s, t_land)
            length = max(end - start, 1e-6)
            last = s == self.n_segments - 1
            for c in range(len(CHANNELS)):
                d = self.degrees[c]
                idx = self.indices(s, c)
                b = a[idx]
                q1 = weights[c] * 2.0 * bernstein_gram(d)      # d2/db2 of w b'Gb
                diff = np.diff(np.eye(d + 1), axis=0)           # (d, d+1): b -> delta b
                q2 = rate_weights[c] * 2.0 * d * d * diff.T @ bernstein_gram(d - 1) @ diff
                v1, v2 = 0.5 * b @ q1 @ b, 0.5 * b @ q2 @ b
                value += length * v1 + v2 / length
                grad[idx] += length * (q1 @ b) + (q2 @ b) / length
                hess[np.ix_(idx, idx)] += length * q1 + q2 / length
                if last:
                    grad[i_t] += v1 - v2 / length ** 2
                    cross = q1 @ b - (q2 @ b) / length ** 2
                    hess[idx, i_t] += cross
                    hess[i_t, idx] += cross
                    hess[i_t, i_t] += 2.0 * v2 / length ** 3
        return value, grad, hess

    def proximal_metric(self, ranges: FloatArray, time_scale: float) -> FloatArray:
        """Diagonal metric of a change of A: 1 / range^2 per coefficient of each channel,
        1 / time_scale^2 for T."""
        m = np.zeros(self.size)
        for c in range(len(CHANNELS)):
            for s in self.active:
                m[self.indices(s, c)] = 1.0 / ranges[c] ** 2
        m[self.t_index] = 1.0 / time_scale ** 2
        return m

    # -- the actuator limits as linear constraints -----------------------------------
    def limit_constraints(self, a: FloatArray, limits: ChannelLimits, t_min: float,
                          t_max: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Constraints lower <= C (A + delta) <= upper on a step delta, as (C, lower -
        C A, upper - C A): box limits of every coefficient (on the last segment the side
        swivel at least ``final_swivel_min``, its first coefficient included), the
        swivel's rate limit on neighbouring coefficients, and t_min <= T <= t_max."""
        n = self.size
        rows: list[FloatArray] = []
        lo: list[float] = []
        hi: list[float] = []
        i_t = self.t_index
        final = self.n_segments - 1
        for c in range(len(CHANNELS)):
            for s in self.active:
                low = self._lower(s, c, limits)
                for j in self.indices(s, c)[(0 if s in (self.first, final) else 1):]:
                    r = np.zeros(n)
                    r[j] = 1.0
                    rows.append(r)
                    lo.append(low)
                    hi.append(limits.upper[c])
        t_land = float(a[i_t])
        d = self.degrees[0]
        for s in self.active:
            start, end = self.bounds(s, t_land)
            idx = self.indices(s, 0)
            last = s == self.n_segments - 1
            step = limits.swivel_rate / d
            for j in range(d):
                # b_j+1 - b_j within +-step L; for the last segment L = T - start
                r = np.zeros(n)
                r[idx[j + 1]], r[idx[j]] = 1.0, -1.0
                if last:
                    for sign in (1.0, -1.0):
                        rr = sign * r
                        rr[i_t] = -step
                        rows.append(rr)
                        lo.append(-math.inf)
                        hi.append(-step * start)
                else:
                    rows.append(r)
                    lo.append(-step * (end - start))
                    hi.append(step * (end - start))
        r = np.zeros(n)
        r[i_t] = 1.0
        rows.append(r)
        lo.append(t_min)
        hi.append(t_max)
        cmat = np.array(rows)
        ca = cmat @ a
        return cmat, np.asarray(lo) - ca, np.asarray(hi) - ca
