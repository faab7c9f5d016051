"""The Taylor integrator: differential transformations as a time stepper.

:class:`TaylorIntegrator` keeps a state, a time, the runtime inputs and
parameters, the branches of the model's switches and the last step's
spectrum (its dense output). Each step computes the spectra of the model's
spectral model (eq. 9 of the paper) in a compiled kernel, chooses the step

* adaptively, order ``p = ceil(-ln(tol)/2 + 1)`` and step by the Jorba-Zou
  rule (no step is ever rejected),
* adaptively at a given order: the step at which the series' last two terms
  meet tol (the same step size control with the order not tied to tol), with
  a stability bound for fast decaying modes, or
* fixed, a given order and step (as the paper's segments of length T_i),

shortens it to the first zero of a switching condition or a terminal event
(located on the step's polynomial), and sums the spectrum at the step's end
(eq. 11). Running costs (the integrands Phi of eq. 6) are integrated as
quadrature states, which is eq. 3 on every step.

Expected endings are :class:`Outcome` values; misuse and bad input raise
``ValueError`` / ``TypeError`` with messages that name the bad value.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from contextlib import nullcontext
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._recurrences import LANES
from .codegen import Kernel, slp_vectorize
from .model import Model

__all__ = [
    "EventHit",
    "Outcome",
    "Propagation",
    "Sensitivity",
    "TaylorIntegrator",
    "propagate_batch",
    "taylor_order",
]

FloatArray = NDArray[np.float64]

#: directions per block of the compiled derivative recurrences: the seeds are padded
#: with zero directions to a multiple of it
_LANES = LANES
#: non-terminal events recorded per call
_EVENT_CAP = 4096


class Outcome(IntEnum):
    """How a step or a propagation ended."""

    DONE = 0            #: a single step was taken (``step``)
    TIME_LIMIT = 1      #: the requested final time was reached
    STEP_LIMIT = 2      #: ``max_steps`` steps were taken first
    NON_FINITE = 3      #: the next state would not be finite (divergence); state kept
    TERMINAL_EVENT = 4  #: a terminal event fired; the state is at its zero

    def __str__(self) -> str:
        return f"Outcome.{self.name}"


_OUTCOMES = tuple(Outcome)


def taylor_order(tol: float) -> int:
    """Order of the Jorba-Zou rule for tolerance tol: ceil(-ln(tol)/2 + 1)."""
    return max(2, math.ceil(-math.log(tol) / 2.0 + 1.0))


@dataclass(frozen=True)
class EventHit:
    """A located zero of an event function."""

    name: str
    index: int
    time: float


@dataclass(frozen=True)
class Sensitivity:
    """What to differentiate the final state (and costs) with respect to.

    ``states``: names (or indices) of initial-state entries, or ``"all"``;
    ``params``: names of inputs or parameters. The Jacobian's columns come in
    that order: states first, then params.
    """

    states: Sequence[str | int] | str = ()
    params: Sequence[str] = ()
    #: explicit seeds instead (chaining segments, eq. 7): d x0 / d a, shape
    #: (n_states, n_dirs), and d (inputs, params) / d a, shape (n_inputs + n_params, n_dirs)
    state_seed: Any = None
    param_seed: Any = None


@dataclass
class Propagation:
    """The result of a propagation."""

    outcome: Outcome
    time: float
    state: FloatArray
    n_steps: int
    h_min: float
    h_max: float
    events: tuple[EventHit, ...] = ()
    terminal_event: str | None = None
    #: integrals of the running costs over the propagation (eq. 3 and 6)
    cost: FloatArray = field(default_factory=lambda: np.zeros(0))
    #: d state_final / d (seeds), shape (n_states, n_dirs), when asked for
    jacobian: FloatArray | None = None
    #: d cost / d (seeds), shape (n_costs, n_dirs)
    cost_jacobian: FloatArray | None = None
    #: d t_event / d (seeds) when a terminal event ended the propagation
    event_time_gradient: FloatArray | None = None
    #: states at the requested grid times (propagate_grid), shape (n_grid, n_states)
    grid_states: FloatArray | None = None
    #: derivatives of the grid states, shape (n_grid, n_states, n_dirs)
    grid_jacobians: FloatArray | None = None
    column_names: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        """True when the propagation reached its end or a terminal event."""
        return self.outcome in (Outcome.TIME_LIMIT, Outcome.TERMINAL_EVENT, Outcome.DONE)


def _aligned_zeros(shape: tuple[int, ...]) -> FloatArray:
    """A C-contiguous array of zeros whose data start on a 64-byte boundary.

    The derivative recurrences load and store a group of lanes as whole SIMD
    registers; on numpy's default 16-byte alignment, every such access may
    straddle a 32-byte boundary (and some a cache line), depending on where
    the allocation falls (measured: about 10 % on the vehicle's sensitivities,
    from one process to the next)."""
    n = int(np.prod(shape))
    buf = np.zeros(n + 8)
    off = (-buf.ctypes.data % 64) // buf.itemsize
    out: FloatArray = buf[off:off + n].reshape(shape)
    return out


def _as_vector(values: Any, n: int, what: str, names: Sequence[str]) -> FloatArray:
    if type(values) is np.ndarray and values.dtype == np.float64 and values.shape == (n,):
        # the common case (a float vector of the right length), checked in one pass:
        # the dot product is finite iff every entry is (or it overflows: the full
        # check below then decides)
        arr = values.copy()
        if math.isfinite(arr.dot(arr)):
            return arr
    if values is None:
        if n:
            raise ValueError(f"{what}: {n} values are needed ({list(names)})")
        return np.zeros(0)
    if isinstance(values, dict):
        unknown = sorted(set(values) - set(names))
        if unknown:
            raise ValueError(f"{what}: unknown names {unknown}; names are {list(names)}")
        missing = [nm for nm in names if nm not in values]
        if missing:
            raise ValueError(f"{what}: missing values for {missing}")
        values = [values[nm] for nm in names]
    try:
        arr = np.array(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{what}: cannot read {values!r} as numbers ({exc})") from None
    if arr.ndim != 1 or arr.shape[0] != n:
        raise ValueError(f"{what}: expected shape ({n},) for {list(names)}, got shape "
                         f"{arr.shape}")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        i = int(bad[0])
        label = names[i] if i < len(names) else str(i)
        raise ValueError(f"{what}: entry {i} ({label}) is not finite: {arr[i]!r}")
    return arr


class TaylorIntegrator:
    """Integrate a :class:`~.model.Model` by differential transformations.

    Parameters
    ----------
    model:
        The ODE; its kernel is compiled on first use (then loaded from the
        disk cache in later processes).
    state:
        Initial state, shape (n_states,), finite.
    time:
        Initial time, s.
    inputs, params:
        Runtime values of the model's inputs u and parameters p (sequence or
        dict by name). They can be changed between calls without recompiling.
    tol:
        Tolerance of the adaptive mode (relative above 1, absolute below);
        alone it sets the order and the step (Jorba-Zou rule), default 1e-12.
    order:
        With ``tol`` (and no ``fixed_step``): the adaptive mode at this order,
        the step chosen so that the series' last two terms meet tol,
        ``h = min_k (tol max(1, |x|) / |c_k|)^(1/k)``, k = p - 1, p, times the
        Jorba-Zou safety factor ``exp(-0.7 / (p - 1))``, then bounded per state
        so that the last term is at most 1e-3 of the larger of the first two
        (a fast decaying mode, such as an actuator lag, decays then instead of
        holding the step at the edge of the polynomial's stability interval:
        see ``_driver._tol_step``). When the cost of a step grows about
        linearly with the order, an order above the Jorba-Zou one (and so a
        step closer to the radius of convergence) costs less for the same
        tolerance.
    order, fixed_step:
        Fixed-step mode: both given, the paper's segments (h = T_i) of that
        order. ``tol`` is then ignored.
    """

    def __init__(self, model: Model, state: ArrayLike, *, time: float = 0.0,
                 inputs: ArrayLike | dict[str, float] | None = None,
                 params: ArrayLike | dict[str, float] | None = None,
                 tol: float | None = None, order: int | None = None,
                 fixed_step: float | None = None) -> None:
        if not isinstance(model, Model):
            raise TypeError(f"model must be a dt.Model, got {type(model).__name__}")
        self.model = model
        self._kernel: Kernel = model.kernel()
        if order is not None and not (isinstance(order, int) and not isinstance(order, bool)
                                      and 2 <= order <= 60):
            raise ValueError(f"order must be an integer in [2, 60], got {order!r}")
        if fixed_step is not None:
            if order is None:
                raise ValueError("the fixed-step mode needs both fixed_step and order "
                                 f"(fixed_step={fixed_step!r} without an order)")
            if not (math.isfinite(fixed_step) and fixed_step > 0.0):
                raise ValueError(f"fixed_step must be finite and > 0, got {fixed_step!r}")
            self._order = order
            self._h_fixed = float(fixed_step)
        elif tol is not None and not (isinstance(tol, (int, float))
                                      and not isinstance(tol, bool) and 0.0 < tol < 1.0):
            raise ValueError(f"tol must be in (0, 1), got {tol!r}")
        elif order is not None:
            if tol is None:
                raise ValueError(f"order={order!r} alone: give tol too (the adaptive mode at a "
                                 "given order) or fixed_step (the fixed-step mode needs both "
                                 "fixed_step and order)")
            self._order = order
            self._h_fixed = -1.0  # the kernel's flag: the step from tol at this order
        else:
            if tol is None:
                tol = 1e-12
            self._order = taylor_order(float(tol))
            self._h_fixed = 0.0
        self.tol = 1e-12 if tol is None else float(tol)
        self._x = np.zeros(self._kernel.n_integrated)
        self.state = state  # validated by the setter
        if not math.isfinite(time):
            raise ValueError(f"time must be finite, got {time!r}")
        self._t = float(time)
        self._u = _as_vector(inputs if model.n_inputs or inputs is not None else None,
                             model.n_inputs, "inputs", model.input_names)
        self._p = _as_vector(params if model.n_params or params is not None else None,
                             model.n_params, "params", model.param_names)
        k = self._kernel
        self._up = np.zeros(0)
        self._pack_params()
        # work arrays of the compiled calls, allocated once (the kernel relies on
        # entries it never writes keeping their zeros: see _driver._init_call)
        self._c = np.zeros((k.n_rows, self._order + 1))
        self._dp0 = np.zeros((max(k.n_params, 1), 1))
        self._ev_bi = np.zeros(_EVENT_CAP, dtype=np.int64)
        self._ev_bt = np.zeros(_EVENT_CAP)
        self._info = np.zeros(5, dtype=np.int64)
        self._finfo = np.zeros(5)
        self._g0 = np.zeros(0)
        self._gout0 = np.zeros((0, k.n_integrated))
        self._gdout0 = np.zeros((0, k.n_integrated, 1))
        self._ev_names = tuple(e.name for e in model.events)
        self._sw = np.ones(max(k.n_switches, 1))
        self._lock = np.zeros(max(k.n_switches, 1), dtype=np.int64)
        self._ev_last = np.zeros(max(k.n_events, 1), dtype=np.int64)
        self._tc = np.zeros((k.n_integrated, self._order + 1))
        self._t_last = self._t
        self._h_last = 0.0
        self._nd = -1
        self._seed_cache: dict[tuple[Any, ...],
                               tuple[int, FloatArray, FloatArray, tuple[str, ...]]] = {}
        self._alloc_dual(0)

    # -- state --------------------------------------------------------------------------
    @property
    def order(self) -> int:
        return self._order

    @property
    def time(self) -> float:
        return self._t

    @time.setter
    def time(self, value: float) -> None:
        if not math.isfinite(value):
            raise ValueError(f"time must be finite, got {value!r}")
        self._t = float(value)

    @property
    def state(self) -> FloatArray:
        """The model state (a copy), without the quadratures."""
        return self._x[: self._kernel.n_states].copy()

    @state.setter
    def state(self, value: ArrayLike) -> None:
        arr = _as_vector(value, self.model.n_states, "state", self.model.state_names)
        self._x[: self._kernel.n_states] = arr
        if hasattr(self, "_lock"):
            self._lock[:] = 0
            self._ev_last[:] = 0

    @property
    def inputs(self) -> FloatArray:
        return self._u.copy()

    @inputs.setter
    def inputs(self, value: ArrayLike | dict[str, float]) -> None:
        self._u = _as_vector(value, self.model.n_inputs, "inputs", self.model.input_names)
        self._pack_params()

    @property
    def params(self) -> FloatArray:
        return self._p.copy()

    @params.setter
    def params(self, value: ArrayLike | dict[str, float]) -> None:
        self._p = _as_vector(value, self.model.n_params, "params", self.model.param_names)
        self._pack_params()

    def _pack_params(self) -> None:
        """Inputs then parameters, as the kernel takes them."""
        if hasattr(self, "_u") and hasattr(self, "_p"):
            nu = self._u.shape[0]
            if self._up.shape[0] == nu + self._p.shape[0]:
                self._up[:nu] = self._u  # in place: the kernel reads it on each call
                self._up[nu:] = self._p
            else:
                self._up = np.ascontiguousarray(np.concatenate([self._u, self._p]))

    @property
    def last_step_coefficients(self) -> FloatArray:
        """Taylor coefficients (unit scale) of the last step, shape (n_states, order+1):
        the last step's spectrum is ``X(k) = c[:, k] h^k``."""
        return self._tc[: self._kernel.n_states].copy()

    def dense(self, t: float | ArrayLike) -> FloatArray:
        """The last step's series evaluated at t (inside that step): dense output."""
        ts = np.atleast_1d(np.asarray(t, dtype=float))
        lo, hi = self._t_last, self._t_last + self._h_last
        span = max(abs(lo), abs(hi), 1.0) * 1e-12
        bad = ts[(ts < lo - span) | (ts > hi + span)]
        if bad.size:
            raise ValueError(f"dense output at t = {bad[0]!r} is outside the last step "
                             f"[{lo!r}, {hi!r}]")
        tau = ts - lo
        n = self._kernel.n_states
        out = np.zeros((ts.size, n))
        for kk in range(self._order, -1, -1):
            out = out * tau[:, None] + self._tc[:n, kk][None, :]
        return out[0] if np.ndim(t) == 0 else out

    # -- internals ------------------------------------------------------------------------
    def _alloc_dual(self, nd: int) -> None:
        """Derivative arrays for nd directions (nd a multiple of _LANES, or 0)."""
        if nd == self._nd:
            return
        k = self._kernel
        n = max(nd, 1)
        self._nd = nd
        self._d = _aligned_zeros((k.n_rows if nd else 1, self._order + 1 if nd else 1,
                                  max(nd, _LANES)))
        self._xd = _aligned_zeros((k.n_integrated, n))
        self._ev_dt = np.zeros(n)

    def _padded_seeds(self, sens: Sensitivity
                      ) -> tuple[int, FloatArray, FloatArray, tuple[str, ...]]:
        """The seeds (nd, xd, dparams, names) with xd and dparams padded with zero
        directions to a multiple of LANES (xd then has the shape of the kernel's
        derivative state: one copy seeds it); those of named states and parameters
        are kept (the kernel only reads them), explicit seeds are checked anew."""
        key: tuple[Any, ...] | None = None
        if sens.state_seed is None and sens.param_seed is None:
            st = sens.states
            key = (st if isinstance(st, str) else tuple(st), tuple(sens.params))
            hit = self._seed_cache.get(key)
            if hit is not None:
                return hit
        nd, xd0, dparams, names = self._seeds(sens)
        ndp = -(-nd // _LANES) * _LANES
        if ndp > nd:
            dparams = np.concatenate([dparams, np.zeros((dparams.shape[0], ndp - nd))], 1)
            xd0 = np.concatenate([xd0, np.zeros((xd0.shape[0], ndp - nd))], 1)
        out = (nd, xd0, dparams, names)
        if key is not None:
            self._seed_cache[key] = out
        return out

    def _seeds(self, sens: Sensitivity) -> tuple[int, FloatArray, FloatArray, tuple[str, ...]]:
        m = self.model
        if sens.state_seed is not None or sens.param_seed is not None:
            return self._explicit_seeds(sens)
        states = sens.states
        if isinstance(states, str):
            if states != "all":
                raise ValueError(f"Sensitivity.states: 'all' or a list of names, got {states!r}")
            s_idx = list(range(m.n_states))
        else:
            s_idx = []
            for s in states:
                if isinstance(s, int):
                    if not 0 <= s < m.n_states:
                        raise ValueError(f"Sensitivity.states: index {s} out of range "
                                         f"0..{m.n_states - 1}")
                    s_idx.append(s)
                elif s in m.state_names:
                    s_idx.append(m.state_names.index(s))
                else:
                    raise ValueError(f"Sensitivity.states: unknown state {s!r}; states are "
                                     f"{list(m.state_names)}")
        all_p = [*m.input_names, *m.param_names]
        p_idx = []
        for p in sens.params:
            if p not in all_p:
                raise ValueError(f"Sensitivity.params: unknown input or parameter {p!r}; "
                                 f"they are {all_p}")
            p_idx.append(all_p.index(p))
        nd = len(s_idx) + len(p_idx)
        if nd == 0:
            raise ValueError("Sensitivity: no state or parameter to differentiate with respect to")
        xd = np.zeros((self._kernel.n_integrated, nd))
        for col, si in enumerate(s_idx):
            xd[si, col] = 1.0
        dp = np.zeros((max(len(all_p), 1), nd))
        for col, pi in enumerate(p_idx):
            dp[pi, len(s_idx) + col] = 1.0
        names = (tuple(f"x0.{m.state_names[si]}" for si in s_idx)
                 + tuple(all_p[pi] for pi in p_idx))
        return nd, xd, dp, names

    def _explicit_seeds(self, sens: Sensitivity
                        ) -> tuple[int, FloatArray, FloatArray, tuple[str, ...]]:
        m = self.model
        n_all = m.n_inputs + m.n_params
        xs = None if sens.state_seed is None else np.asarray(sens.state_seed, dtype=float)
        ps = None if sens.param_seed is None else np.asarray(sens.param_seed, dtype=float)
        nd = xs.shape[1] if xs is not None and xs.ndim == 2 else (
            ps.shape[1] if ps is not None and ps.ndim == 2 else 0)
        if nd == 0:
            raise ValueError("Sensitivity seeds must be 2-D arrays (rows, directions)")
        if xs is None:
            xs = np.zeros((m.n_states, nd))
        if ps is None:
            ps = np.zeros((n_all, nd))
        if xs.shape != (m.n_states, nd) or ps.shape != (n_all, nd):
            raise ValueError(f"Sensitivity seeds: expected shapes ({m.n_states}, {nd}) and "
                             f"({n_all}, {nd}), got {xs.shape} and {ps.shape}")
        if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(ps))):
            raise ValueError("Sensitivity seeds are not finite")
        xd = np.zeros((self._kernel.n_integrated, nd))
        xd[: m.n_states] = xs
        dp = np.zeros((max(n_all, 1), nd))
        dp[:n_all] = ps
        return nd, xd, dp, tuple(f"seed{j}" for j in range(nd))

    def _run(self, t_end: float, *, max_steps: int, grid: FloatArray | None,
             sensitivities: Sensitivity | None, single_step: bool) -> Propagation:
        if not isinstance(max_steps, int) or max_steps < 1:
            raise ValueError(f"max_steps must be a positive integer, got {max_steps!r}")
        if math.isnan(t_end) or t_end < self._t:
            raise ValueError(f"final time {t_end!r} is before the current time {self._t!r} "
                             f"(only forward propagation is supported)")
        if not single_step and not math.isfinite(t_end):
            raise ValueError(f"final time must be finite, got {t_end!r}")
        k = self._kernel
        names: tuple[str, ...] = ()
        if sensitivities is not None:
            nd, xd0, dparams, names = self._padded_seeds(sensitivities)
            ndp = dparams.shape[1]
            self._alloc_dual(ndp)
            self._xd[...] = xd0  # (the padded directions' seeds are zero)
        else:
            nd = ndp = 0
            self._alloc_dual(0)
            dparams = self._dp0
        if k.n_quadratures:
            self._x[k.n_states:] = 0.0  # the cost integrals start at 0 on each call
        n_int = k.n_integrated
        if grid is None:
            g, gout, gdout = self._g0, self._gout0, self._gdout0
        else:
            g = grid
            gout = np.zeros((g.size, n_int))
            gdout = np.zeros((g.size, n_int, max(ndp, 1)))
        ev_bi, ev_bt, info, finfo = self._ev_bi, self._ev_bt, self._info, self._finfo
        fn = k.module._propagate
        args = (self._c, self._d, ndp, self._x, self._xd, self._t, float(t_end), self.tol,
                self._h_fixed, self._order, max_steps, self._up, dparams, self._sw,
                self._lock, self._ev_last, ev_bi, ev_bt, g, gout, gdout, info, finfo,
                self._tc, self._ev_dt, single_step)
        if fn.overloads:
            fn(*args)
        else:
            with slp_vectorize():  # compiles on first use
                fn(*args)
        i_out, n_steps, i_term, n_ev, _ = info.tolist()
        self._t, h_min, h_max, self._t_last, self._h_last = finfo.tolist()
        outcome = _OUTCOMES[i_out]
        if n_ev > _EVENT_CAP:
            raise RuntimeError(f"{n_ev} non-terminal events in one call exceed the buffer of "
                               f"{_EVENT_CAP}; propagate over shorter spans")
        ev_names = self._ev_names
        hits = [EventHit(ev_names[int(ev_bi[i])], int(ev_bi[i]), float(ev_bt[i]))
                for i in range(n_ev)] if n_ev else []
        term: str | None = None
        if outcome is Outcome.TERMINAL_EVENT:
            idx = i_term
            term = ev_names[idx]
            hits.append(EventHit(term, idx, self._t))
        ns = k.n_states
        res = Propagation(
            outcome=outcome, time=self._t, state=self._x[:ns].copy(), n_steps=n_steps,
            h_min=h_min, h_max=h_max, events=tuple(hits),
            terminal_event=term, cost=self._x[ns:].copy(), column_names=names)
        if nd:
            res.jacobian = self._xd[:ns, :nd].copy()
            res.cost_jacobian = self._xd[ns:, :nd].copy()
            if outcome is Outcome.TERMINAL_EVENT:
                res.event_time_gradient = self._ev_dt[:nd].copy()
        if grid is not None:
            res.grid_states = gout[:, :ns]
            if nd:
                res.grid_jacobians = gdout[:, :ns, :nd]
        return res

    # -- public propagation API -----------------------------------------------------------
    def step(self, max_delta_t: float = math.inf) -> tuple[Outcome, float]:
        """Take one step (at most ``max_delta_t`` long). Returns (outcome, h)."""
        if not (max_delta_t > 0.0):
            raise ValueError(f"max_delta_t must be > 0, got {max_delta_t!r}")
        t0 = self._t
        res = self._run(self._t + max_delta_t, max_steps=1, grid=None, sensitivities=None,
                        single_step=True)
        out = res.outcome
        if out is Outcome.TIME_LIMIT and math.isinf(max_delta_t):  # pragma: no cover
            out = Outcome.DONE
        return out, self._t - t0

    def propagate_until(self, t_final: float, *, max_steps: int = 1_000_000,
                        sensitivities: Sensitivity | None = None) -> Propagation:
        """Propagate to t_final (or a terminal event, the step limit, divergence)."""
        return self._run(float(t_final), max_steps=max_steps, grid=None,
                         sensitivities=sensitivities, single_step=False)

    def propagate_for(self, delta_t: float, *, max_steps: int = 1_000_000,
                      sensitivities: Sensitivity | None = None) -> Propagation:
        """Propagate for delta_t seconds from the current time."""
        return self.propagate_until(self._t + float(delta_t), max_steps=max_steps,
                                    sensitivities=sensitivities)

    def propagate_grid(self, times: ArrayLike, *, max_steps: int = 1_000_000,
                       sensitivities: Sensitivity | None = None) -> Propagation:
        """Propagate to the last of ``times`` (sorted, not before now), with the
        state at every one of them from the series (dense output) in
        ``grid_states``."""
        g = np.asarray(times, dtype=float)
        if g.ndim != 1 or g.size == 0:
            raise ValueError(f"the grid must be a non-empty 1-D array, got shape {g.shape}")
        if not np.all(np.isfinite(g)):
            raise ValueError(f"grid time {g[~np.isfinite(g)][0]!r} is not finite")
        if np.any(np.diff(g) < 0.0):
            i = int(np.flatnonzero(np.diff(g) < 0.0)[0])
            raise ValueError(f"the grid must be sorted: {g[i]!r} comes before {g[i + 1]!r}")
        if g[0] < self._t:
            raise ValueError(f"grid time {g[0]!r} is before the current time {self._t!r}")
        return self._run(float(g[-1]), max_steps=max_steps, grid=g,
                         sensitivities=sensitivities, single_step=False)


def propagate_batch(model: Model, states: ArrayLike, t_final: float, *, time: float = 0.0,
                    inputs: ArrayLike | None = None, params: ArrayLike | None = None,
                    tol: float = 1e-12, max_steps: int = 1_000_000,
                    order: int | None = None
                    ) -> tuple[FloatArray, NDArray[np.int64], FloatArray]:
    """Propagate many trajectories in one compiled call.

    ``states`` (N, n_states); ``inputs`` / ``params`` either one vector for all
    or one row per trajectory; ``order``: the adaptive mode at that order (as
    :class:`TaylorIntegrator`'s), else the Jorba-Zou rule. Returns (final states
    (N, n_states), outcomes (N,), final times (N,)).
    """
    k = model.kernel()
    xs = np.array(states, dtype=float)
    if xs.ndim != 2 or xs.shape[1] != model.n_states:
        raise ValueError(f"states: expected shape (N, {model.n_states}), got {xs.shape}")
    bad = np.argwhere(~np.isfinite(xs))
    if bad.size:
        r, cidx = (int(v) for v in bad[0])
        raise ValueError(f"states[{r}, {cidx}] ({model.state_names[cidx]}) is not finite")
    n = xs.shape[0]

    def rows(values: Any, width: int, what: str, names: Sequence[str]) -> FloatArray:
        if width == 0:
            return np.zeros((n, 0))
        arr = np.array(values, dtype=float)
        if arr.ndim == 1:
            arr = np.tile(_as_vector(arr, width, what, names), (n, 1))
        if arr.shape != (n, width):
            raise ValueError(f"{what}: expected shape ({width},) or ({n}, {width}), got "
                             f"{arr.shape}")
        badp = np.argwhere(~np.isfinite(arr))
        if badp.size:
            r, cidx = (int(v) for v in badp[0])
            raise ValueError(f"{what}[{r}, {cidx}] ({names[cidx]}) is not finite")
        return arr

    u = rows(inputs, model.n_inputs, "inputs", model.input_names)
    p = rows(params, model.n_params, "params", model.param_names)
    if not (0.0 < tol < 1.0):
        raise ValueError(f"tol must be in (0, 1), got {tol!r}")
    if order is not None and not (isinstance(order, int) and not isinstance(order, bool)
                                  and 2 <= order <= 60):
        raise ValueError(f"order must be an integer in [2, 60], got {order!r}")
    if not (math.isfinite(t_final) and t_final >= time):
        raise ValueError(f"t_final {t_final!r} must be finite and not before time {time!r}")
    x_all = np.zeros((n, k.n_integrated))
    x_all[:, : model.n_states] = xs
    p_all = np.ascontiguousarray(np.concatenate([u, p], axis=1)) if k.n_params else \
        np.zeros((n, 0))
    out_info = np.zeros((n, 3), dtype=np.int64)
    out_t = np.zeros(n)
    fn = k.module._propagate_batch
    with nullcontext() if fn.overloads else slp_vectorize():  # compiles on first use
        fn(x_all, p_all, float(time), float(t_final), float(tol),
           0.0 if order is None else -1.0, taylor_order(tol) if order is None else order,
           max_steps, np.ones(max(k.n_switches, 1)), out_info, out_t)
    return x_all[:, : model.n_states].copy(), out_info[:, 0].copy(), out_t
