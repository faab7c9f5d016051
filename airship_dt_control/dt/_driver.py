"""The compiled Taylor-step driver, written once for every model.

This file is both a module (so that it is linted and read like any other) and
the template of each model's kernel: :mod:`.codegen` writes a new module made
of this file's text followed by the model's generated recurrence
(``_jet``, ``_init_consts``) and layout constants, which replace the stubs
below before numba compiles anything. The kernel module is cached on disk,
numba's compiled code beside it.

One step (``_step``):

1. the spectra of all nodes are computed order by order (eq. 9 of the
   paper, ``X(k+1) = F(k) / (k+1)`` at unit scale);
2. the step h comes from the Jorba-Zou rule (adaptive mode, ``h_fixed`` 0:
   order from tol, step from the radius of convergence), from the tolerance
   at a given order, with a stability bound for fast decaying modes (adaptive
   mode at a given order, ``h_fixed`` < 0: :func:`_tol_step`) or is given
   (fixed mode, ``h_fixed`` > 0, as the paper's segments); then, when
   derivatives are asked for, their spectra (``_jet_d``), once: they do not
   take part in choosing the step or the switches' branches (h is frozen:
   the step is the primal's), so they are computed after those, and not
   again when a switch's branch changes at the step's start;
3. the step is shortened to the first zero of any switching condition
   (x|x|, where) and of any terminal event, located on the polynomial;
4. the new state is the spectrum summed at h (eq. 11), by Horner's rule;
   forward-mode derivatives (``d``) are summed the same way, with h frozen.

Outcome codes (see :class:`~.integrator.Outcome`): 0 a step done,
1 time limit reached, 2 step limit, 3 non-finite state, 4 terminal event.
"""

# ruff: noqa: F403
# mypy: ignore-errors

import math

import numpy as np
from numba import njit
from numba.extending import intrinsic

from airship_dt_control.dt._duals import *  # the generated _jet_d calls these
from airship_dt_control.dt._duals import horner_d
from airship_dt_control.dt._recurrences import *  # the generated _jet calls these
from airship_dt_control.dt._recurrences import LANES

# --- layout: replaced by the generated part of each kernel module ------------------------
N_ROWS = 1          # rows of the coefficient array (graph nodes + hidden + quadratures)
NX = 1              # integrated states (model states + quadratures)
NX_CTRL = 1         # states that take part in step-size control
TIME_ROW = 0
STATE_ROWS = np.zeros(1, dtype=np.int64)
PARAM_ROWS = np.zeros(0, dtype=np.int64)
NSW = 0             # switches (sgnsq, where)
SW_ROWS = np.zeros(0, dtype=np.int64)     # rows of their conditions
NEV = 0
EV_ROWS = np.zeros(0, dtype=np.int64)
EV_DIR = np.zeros(0, dtype=np.int64)
EV_TERM = np.zeros(0, dtype=np.int64)
KMAX_EXTRA = 0      # 1 when switches or events need the last order (of the nodes they use)


@njit(cache=True)
def _jet(c, order, sw, lock):  # pragma: no cover - replaced in kernels
    raise RuntimeError("the driver template is not a kernel")


@njit(cache=True)
def _jet_d(c, d, nd, order, sw):  # pragma: no cover - replaced in kernels
    raise RuntimeError("the driver template is not a kernel")


@njit(cache=True)
def _init_consts(c, d, nd):  # pragma: no cover - replaced in kernels
    raise RuntimeError("the driver template is not a kernel")


# --- arrays without reference counting ---------------------------------------------------

@intrinsic
def _borrowed(typingctx, arr):
    """A view of ``arr`` (the same data, shape and strides) without its memory
    owner: numba's reference counting of the view is a test of a null pointer
    instead of an atomic increment and decrement of the owner's count at every
    call of a compiled function that takes it (a few thousand calls a
    propagation, the recurrences' chunks). Only for an array that outlives
    every use of the view: the arguments of :func:`_propagate`, which its
    caller holds for the call."""
    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, value=args[0])
        dst = context.make_array(sig.return_type)(context, builder)
        context.populate_array(dst, data=src.data, shape=src.shape, strides=src.strides,
                               itemsize=src.itemsize, meminfo=None, parent=None)
        return dst._getvalue()
    return arr(arr), codegen


# --- polynomial helpers -----------------------------------------------------------------

@njit(cache=True)
def _poly(c, row, order, tau):
    """sum_k c[row, k] tau^k by Horner's rule."""
    s = c[row, order]
    for k in range(order - 1, -1, -1):
        s = s * tau + c[row, k]
    return s


@njit(cache=True)
def _dpoly(c, row, order, tau):
    """Time derivative of the series of ``row`` at tau."""
    s = order * c[row, order]
    for k in range(order - 1, 0, -1):
        s = s * tau + k * c[row, k]
    return s


@njit(cache=True)
def _refine_root(c, row, order, lo, hi, sgn_lo):
    """The zero of the series of ``row`` in [lo, hi], where its sign at lo is
    sgn_lo and the opposite at hi: safeguarded Newton with bisection, to the
    last bit. Returns the bracket's end on the sgn_lo side (so the state there
    is still on the old branch) and the best estimate of the zero."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        v = _poly(c, row, order, mid)
        dv = _dpoly(c, row, order, mid)
        # Newton from the midpoint, kept inside the bracket
        if dv != 0.0:
            nt = mid - v / dv
            if lo < nt < hi:
                vn = _poly(c, row, order, nt)
                if vn * sgn_lo > 0.0:
                    lo = nt
                elif vn * sgn_lo < 0.0:
                    hi = nt
                else:
                    return nt, nt
        if v * sgn_lo > 0.0:
            if mid > lo:
                lo = mid
        elif v * sgn_lo < 0.0:
            if mid < hi:
                hi = mid
        else:
            return mid, mid
    vlo = abs(_poly(c, row, order, lo))
    vhi = abs(_poly(c, row, order, hi))
    return lo, (lo if vlo <= vhi else hi)


#: the stability bound of the adaptive mode at a given order (_tol_step): per state,
#: the last term at most STAB_THETA times the larger of the first two (or below
#: STAB_FLOOR times the tolerance); 1e-2 to 1e-4 measured alike on the landing
STAB_THETA = 0.001
STAB_FLOOR = 1e-20

N_SAMPLES = 8  # samples of an event polynomial per step, to bracket its zeros


@njit(cache=True)
def _bracket(c, row, order, h, sgn0, direction):
    """The first of the N_SAMPLES sample intervals of (0, h] where the series of
    ``row`` leaves the sign sgn0, if that crossing is in ``direction`` (+1 up,
    -1 down, 0 either). Returns (found, tau_lo, tau_hi).

    The eight samples ``tau = h m / N_SAMPLES`` are evaluated by Horner's rule
    as eight independent chains (the same arithmetic as :func:`_poly` for each
    of them, so the same values, without its serial latency).

    First a cheaper test, one chain: when |c_0| exceeds sum_k>0 |c_k| h^k (by a
    margin far above the rounding of either sum), the series keeps the sign of
    c_0 on [0, h] and so does every sample's value as evaluated: when that is
    sgn0, the samples cannot find a crossing (the same answer, for an eighth of
    the work: most conditions are far from zero on most steps)."""
    c0 = c[row, 0]
    if c0 * sgn0 > 0.0:
        bound = abs(c[row, order])
        for k in range(order - 1, 0, -1):
            bound = bound * h + abs(c[row, k])
        if abs(c0) > 1.000001 * (bound * h):
            return False, 0.0, 0.0
    t1 = h * 1 / N_SAMPLES
    t2 = h * 2 / N_SAMPLES
    t3 = h * 3 / N_SAMPLES
    t4 = h * 4 / N_SAMPLES
    t5 = h * 5 / N_SAMPLES
    t6 = h * 6 / N_SAMPLES
    t7 = h * 7 / N_SAMPLES
    t8 = h * 8 / N_SAMPLES
    cn = c[row, order]
    v1 = cn
    v2 = cn
    v3 = cn
    v4 = cn
    v5 = cn
    v6 = cn
    v7 = cn
    v8 = cn
    for k in range(order - 1, -1, -1):
        ck = c[row, k]
        v1 = v1 * t1 + ck
        v2 = v2 * t2 + ck
        v3 = v3 * t3 + ck
        v4 = v4 * t4 + ck
        v5 = v5 * t5 + ck
        v6 = v6 * t6 + ck
        v7 = v7 * t7 + ck
        v8 = v8 * t8 + ck
    prev_tau = 0.0
    for m in range(1, N_SAMPLES + 1):
        if m == 1:
            v, tau = v1, t1
        elif m == 2:
            v, tau = v2, t2
        elif m == 3:
            v, tau = v3, t3
        elif m == 4:
            v, tau = v4, t4
        elif m == 5:
            v, tau = v5, t5
        elif m == 6:
            v, tau = v6, t6
        elif m == 7:
            v, tau = v7, t7
        else:
            v, tau = v8, t8
        if v * sgn0 < 0.0:
            up = sgn0 < 0.0
            if direction == 0 or (direction > 0 and up) or (direction < 0 and not up):
                return True, prev_tau, tau
            return False, 0.0, 0.0
        prev_tau = tau
    return False, 0.0, 0.0


@njit(cache=True)
def _first_crossing(c, row, order, h, sgn0, direction):
    """First tau in (0, h] where the series of ``row`` leaves the sign sgn0
    (crossing in ``direction``: +1 up, -1 down, 0 either). Returns
    (found, tau_on_old_side, tau_best)."""
    found, lo, hi = _bracket(c, row, order, h, sgn0, direction)
    if found:
        lo, best = _refine_root(c, row, order, lo, hi, sgn0)
        return True, lo, best
    return False, 0.0, 0.0


@njit(cache=True)
def _sign(v):
    if v > 0.0:
        return 1.0
    if v < 0.0:
        return -1.0
    return 0.0


# --- one step ------------------------------------------------------------------------------

@njit(cache=True)
def _state_max(c, k):
    """max over the step-controlled states of |c_k|, their k-th Taylor coefficients."""
    m = 0.0
    for s in range(NX_CTRL):
        v = abs(c[STATE_ROWS[s], k])
        if v > m:
            m = v
    return m


@njit(cache=True)
def _last_terms_root(c, order, size):
    """min over k in {p-1, p} of (size / |c_k|_inf)^(1/k): the step at which the
    last two terms of the series reach ``size`` (inf if both vanish)."""
    h = math.inf
    for k in (order - 1, order):
        cm = _state_max(c, k)
        if cm > 0.0:
            r = (size / cm) ** (1.0 / k)
            if r < h:
                h = r
    return h


@njit(cache=True)
def _jorba_zou(c, order):
    """Step size of the Jorba-Zou rule: rho_m / e^2 * exp(-0.7 / (p - 1)),
    rho_m = min over k in {p-1, p} of (max(1, |x|_inf) / |c_k|_inf)^(1/k)."""
    xmax = _state_max(c, 0)
    rho = _last_terms_root(c, order, xmax if xmax > 1.0 else 1.0)
    return rho / (math.e * math.e) * math.exp(-0.7 / (order - 1))


@njit(cache=True)
def _tol_step(c, order, tol):
    """Step size for a given order and tolerance (the step size control of Jorba &
    Zou 2005 with the order given instead of taken from tol): the step at which the
    last two terms of the series are as large as the tolerance,
    h = min over k in {p-1, p} of (tol max(1, |x|_inf) / |c_k|_inf)^(1/k),
    times the same safety factor exp(-0.7 / (p - 1)) as :func:`_jorba_zou`.

    Equivalently h = rho_k tol^(1/k) with the radius estimates rho_k of
    :func:`_jorba_zou`: at the order that the Jorba-Zou rule takes from tol
    (tol ~ e^(-2 (p - 1))), tol^(1/k) ~ e^-2 and both rules agree; at a higher
    order the step is a larger fraction of the radius.

    Then a stability bound, per state: the last term at most STAB_THETA times the
    larger of the first two, |c_p| h^p <= theta max(|c_1| h, |c_2| h^2) (or below
    STAB_FLOOR eps, for a state whose first two terms vanish). The magnitude test
    alone lets a fast decaying mode (a first-order lag, x -> c as exp(-t / tau),
    whose series is entire) grow back: its deviation from c settles where the
    step's polynomial neither damps nor amplifies it (the edge of the order-p
    Taylor polynomial's stability interval on the negative real axis, h / tau
    = 7.7 at p = 17), and that deviation, however small, holds the step there for
    good. For such a mode the bound is (h / tau)^(p - 2) / p! <= 2 theta,
    independent of its amplitude: h / tau 0.6 to 0.8 of the stability interval
    for p = 12 ... 20 (the polynomial damps the deviation 30- to 140-fold a step),
    so it decays as the exact solution does, to exactly 0 in floating point, and the
    mode no longer limits the step. A state with a singularity at distance rho
    meets it for (h / rho)^(p - 2) <= theta, far above the magnitude test's
    step. It only ever shortens the step (orders 3 and up)."""
    xmax = _state_max(c, 0)
    eps = tol * (xmax if xmax > 1.0 else 1.0)
    h = _last_terms_root(c, order, eps)
    h *= math.exp(-0.7 / (order - 1))
    if h == math.inf or order < 3:
        return h
    # stability of decaying modes: per state, the last term at most STAB_THETA times the
    # larger of the first two (see the module docstring)
    hp = h ** order
    for s in range(NX_CTRL):
        r = STATE_ROWS[s]
        cp = abs(c[r, order])
        if cp == 0.0:
            continue
        a1 = abs(c[r, 1])
        a2 = abs(c[r, 2])
        ref = max(a1 * h, a2 * h * h)
        if cp * hp <= STAB_THETA * ref or cp * hp <= STAB_FLOOR * eps:
            continue
        hs = 0.0
        if a1 > 0.0:
            hs = (STAB_THETA * a1 / cp) ** (1.0 / (order - 1))
        if a2 > 0.0:
            h2 = (STAB_THETA * a2 / cp) ** (1.0 / (order - 2))
            if h2 > hs:
                hs = h2
        hf = (STAB_FLOOR * eps / cp) ** (1.0 / order)
        if hf > hs:
            hs = hf
        if hs < h:
            h = hs
            hp = h ** order
    return h


@njit(cache=True)
def _load_state(c, d, nd, x, xd, t):
    for s in range(NX):
        r = STATE_ROWS[s]
        c[r, 0] = x[s]
        for m in range(nd):
            d[r, 0, m] = xd[s, m]
    c[TIME_ROW, 0] = t
    c[TIME_ROW, 1] = 1.0


@njit(cache=True)
def _init_call(c, d, nd, params, dparams):
    """Once per call: load the parameters, compute every node that is constant
    over the call (literals, parameters and functions of them only) at order 0.

    Nothing is cleared: every row of ``c`` and ``d`` keeps its role for the
    kernel's life, and an entry is either written before it is read on every
    step (time-varying nodes) or never written at all (orders > 0 of the
    constant nodes, the derivatives of nodes that depend on no state and no
    parameter), so it keeps the zero of its allocation (``np.zeros``)."""
    for j in range(PARAM_ROWS.shape[0]):
        r = PARAM_ROWS[j]
        c[r, 0] = params[j]
        for m in range(nd):
            d[r, 0, m] = dparams[j, m]
    _init_consts(c, d, nd)


@njit(cache=True)
def _step(c, d, nd, x, xd, t, t_end, tol, h_fixed, order, sw, lock, ev_last, ev_sgn,
          ev_buf_idx, ev_buf_t, n_ev, tc, ev_dt, sw_br, sw_d, xn):
    """One Taylor step from (t, x). Updates x, xd, sw, lock, ev_last in place;
    records non-terminal events. Returns (code, h, terminal_event_index, n_ev).
    ``sw_br`` is work space (NSW, 2) for the switches' sample brackets, ``sw_d``
    (NSW,) for the branches of the derivatives' spectra, ``xn`` (NX,) for the
    new state."""
    # 1. spectra; a switch locked at the previous step's end keeps its branch
    for _attempt in range(2):
        _load_state(c, d, nd, x, xd, t)
        _jet(c, order, sw, lock)
        if nd > 0:
            for j in range(NSW):
                sw_d[j] = sw[j]  # the branches of these spectra (the test below may flip sw)
        # 2. step size
        if h_fixed > 0.0:
            h = h_fixed
        elif h_fixed < 0.0:
            h = _tol_step(c, order, tol)
        else:
            h = _jorba_zou(c, order)
        if not (h > 0.0) or math.isnan(h):
            return 3, 0.0, -1, n_ev
        last = False
        if t + h >= t_end:
            h = t_end - t
            last = True
        # a switch whose branch was set at the last step's end by a zero that
        # proves to be a touch (the condition goes straight back): undo it
        # and a switch whose condition starts exactly at zero takes the branch
        # the condition moves into; so does a switch whose condition's zero lies
        # within the time resolution of t (a step to it could not advance t:
        # taking it would stall the integration, one such step after another)
        retry = False
        t_res = 16.0 * 2.220446049250313e-16 * max(abs(t), h, 1.0)
        for j in range(NSW):
            r = SW_ROWS[j]
            if lock[j] or c[r, 0] == 0.0:
                v1 = _poly(c, r, order, h / N_SAMPLES * 1e-3)
            else:
                v1 = c[r, 0] + c[r, 1] * t_res
            if v1 * sw[j] < 0.0:
                sw[j] = -sw[j]
                lock[j] = 1
                retry = True
        if not retry:
            break
    if nd > 0:
        # the derivatives' spectra, once the step's spectra are final: on their
        # branches, h frozen (the derivatives take no part in choosing it)
        _jet_d(c, d, nd, order, sw_d)
    # 3. zeros of switching conditions: the step never crosses a kink. The first
    # zero is the smallest refined zero > 0 (the first switch in index order on a
    # tie). A zero lies in its sample bracket, so once one switch's zero z > 0 is
    # known, a switch whose bracket starts after z cannot be first and is not
    # refined: the same result as refining every switch, for less work.
    h_new = h
    sw_hit = -1
    hb = math.inf
    jb = -1
    for j in range(NSW):
        found, lo, hi = _bracket(c, SW_ROWS[j], order, h, sw[j], 0)
        sw_br[j, 0] = lo if found else math.inf
        sw_br[j, 1] = hi
        if found and hi < hb:
            hb = hi
            jb = j
    if jb >= 0:
        bound = h
        lo_b, best = _refine_root(c, SW_ROWS[jb], order, sw_br[jb, 0], sw_br[jb, 1], sw[jb])
        if lo_b > 0.0:
            bound = lo_b
        for j in range(NSW):
            if sw_br[j, 0] > bound:
                continue
            if j == jb:
                lo = lo_b
            else:
                lo, best = _refine_root(c, SW_ROWS[j], order, sw_br[j, 0], sw_br[j, 1], sw[j])
            if lo < h_new and lo > 0.0:
                h_new = lo
                sw_hit = j
    # terminal events
    ev_hit = -1
    tau_ev = 0.0
    for e in range(NEV):
        r = EV_ROWS[e]
        g0 = c[r, 0]
        s0 = _sign(g0)
        if ev_last[e] or s0 == 0.0:
            s0 = _sign(_poly(c, r, order, h / N_SAMPLES * 1e-3))
        ev_sgn[e] = s0
        if EV_TERM[e] and s0 != 0.0:
            found, lo, best = _first_crossing(c, r, order, h_new, s0, EV_DIR[e])
            if found and best <= h_new and (ev_hit < 0 or best < tau_ev):
                ev_hit = e
                tau_ev = best
    if ev_hit >= 0:
        h_new = tau_ev
        sw_hit = -1
        last = False
    elif sw_hit >= 0:
        last = False
    # non-terminal events inside the accepted step
    for e in range(NEV):
        ev_last[e] = 0
        if EV_TERM[e] or ev_sgn[e] == 0.0:
            continue
        r = EV_ROWS[e]
        found, lo, best = _first_crossing(c, r, order, h_new, ev_sgn[e], EV_DIR[e])
        if found:
            if n_ev < ev_buf_idx.shape[0]:
                ev_buf_idx[n_ev] = e
                ev_buf_t[n_ev] = t + best
            n_ev += 1
            if best >= h_new * (1.0 - 1e-12):
                ev_last[e] = 1
    # 4. the state at the step's end, eq. (11)
    # (Horner's rule for every state at once: the same arithmetic per state as _poly,
    # the chains side by side; x is written only when every sum is finite)
    for s in range(NX):
        r = STATE_ROWS[s]
        for k in range(order + 1):
            tc[s, k] = c[r, k]
        xn[s] = c[r, order]
    for k in range(order - 1, -1, -1):
        for s in range(NX):
            xn[s] = xn[s] * h_new + tc[s, k]
    for s in range(NX):
        if not math.isfinite(xn[s]):
            return 3, h_new, -1, n_ev
    for s in range(NX):
        x[s] = xn[s]
    if nd > 0:
        # the derivatives summed at h_new, a Horner chain per direction, a group
        # of them at once (the dense output of the derivatives reads d itself)
        for s in range(NX):
            horner_d(c, d, nd, xd, s, STATE_ROWS[s], h_new, order)
        if ev_hit >= 0:
            # the event time moves with the parameters: d tau = -dg / g'
            r = EV_ROWS[ev_hit]
            gdot = _dpoly(c, r, order, h_new)
            for m in range(nd):
                acc = d[r, order, m]
                for k in range(order - 1, -1, -1):
                    acc = acc * h_new + d[r, k, m]
                dtau = -acc / gdot if gdot != 0.0 else 0.0
                ev_dt[m] = dtau
                for s in range(NX):
                    xd[s, m] += _dpoly(c, STATE_ROWS[s], order, h_new) * dtau
    for j in range(NSW):
        lock[j] = 0
    if sw_hit >= 0:
        # every switch on the same condition changes branch at the same zero
        r_hit = SW_ROWS[sw_hit]
        s_new = -sw[sw_hit]
        for j in range(NSW):
            if SW_ROWS[j] == r_hit:
                sw[j] = s_new
                lock[j] = 1
    if ev_hit >= 0:
        ev_last[ev_hit] = 1
        return 4, h_new, ev_hit, n_ev
    if last:
        return 1, h_new, -1, n_ev
    return 0, h_new, -1, n_ev


@njit(cache=True)
def _propagate(c, d, nd, x, xd, t0, t_end, tol, h_fixed, order, max_steps, params, dparams,
               sw, lock, ev_last, ev_buf_idx, ev_buf_t, grid, grid_out, grid_dout, info, finfo,
               tc, ev_dt, single_step):
    """Propagate from t0 to t_end (or one step if single_step). Dense output
    at the sorted times ``grid`` (each in [t0, t_end]) goes to grid_out.

    info: [outcome, n_steps, terminal event index, n_events recorded, grid filled]
    finfo: [t, h_min, h_max, t of the last step's start, last h]
    """
    # the caller's arrays, held by it for the call: borrowed views (no reference
    # counting in the calls below)
    c = _borrowed(c)
    d = _borrowed(d)
    x = _borrowed(x)
    xd = _borrowed(xd)
    params = _borrowed(params)
    dparams = _borrowed(dparams)
    sw = _borrowed(sw)
    lock = _borrowed(lock)
    ev_last = _borrowed(ev_last)
    ev_buf_idx = _borrowed(ev_buf_idx)
    ev_buf_t = _borrowed(ev_buf_t)
    tc = _borrowed(tc)
    ev_dt = _borrowed(ev_dt)
    _init_call(c, d, nd, params, dparams)
    ev_sgn = np.zeros(max(NEV, 1))
    sw_br = np.empty((max(NSW, 1), 2))
    sw_d = np.empty(max(NSW, 1))
    xn = np.empty(NX)
    t = t0
    n_steps = 0
    n_ev = 0
    gi = 0
    ng = grid.shape[0]
    h_min = math.inf
    h_max = 0.0
    outcome = 0
    ev_hit = -1
    t_last = t0
    h_last = 0.0
    while gi < ng and grid[gi] <= t:
        for s in range(NX):
            grid_out[gi, s] = x[s]
            for m in range(nd):
                grid_dout[gi, s, m] = xd[s, m]
        gi += 1
    while True:
        if t >= t_end:
            outcome = 1
            break
        if n_steps >= max_steps:
            outcome = 2
            break
        code, h, ev_hit, n_ev = _step(c, d, nd, x, xd, t, t_end, tol, h_fixed, order, sw,
                                      lock, ev_last, ev_sgn, ev_buf_idx, ev_buf_t, n_ev,
                                      tc, ev_dt, sw_br, sw_d, xn)
        if code == 3:
            outcome = 3
            break
        n_steps += 1
        t_last = t
        h_last = h
        t_new = t_end if code == 1 else t + h
        if code != 4:
            if h < h_min:
                h_min = h
            if h > h_max:
                h_max = h
        while gi < ng and grid[gi] <= t_new:
            tau = grid[gi] - t
            for s in range(NX):
                acc = tc[s, order]
                for k in range(order - 1, -1, -1):
                    acc = acc * tau + tc[s, k]
                grid_out[gi, s] = acc
                r = STATE_ROWS[s]
                for m in range(nd):
                    a2 = d[r, order, m]
                    for k in range(order - 1, -1, -1):
                        a2 = a2 * tau + d[r, k, m]
                    grid_dout[gi, s, m] = a2
            gi += 1
        t = t_new
        if code == 4:
            outcome = 4
            break
        if code == 1:
            outcome = 1
            break
        if single_step:
            outcome = 0
            break
    info[0] = outcome
    info[1] = n_steps
    info[2] = ev_hit
    info[3] = n_ev
    info[4] = gi
    finfo[0] = t
    finfo[1] = h_min
    finfo[2] = h_max
    finfo[3] = t_last
    finfo[4] = h_last


@njit(cache=True)
def _propagate_batch(x_all, p_all, t0, t_end, tol, h_fixed, order, max_steps, sw0, out_info,
                     out_t):
    """Propagate many trajectories (rows of x_all, parameters rows of p_all)
    from t0 to t_end; x_all is overwritten by the final states."""
    n = x_all.shape[0]
    c = np.zeros((N_ROWS, order + 1))
    d = np.zeros((1, 1, LANES))
    xd = np.zeros((NX, 1))
    dparams = np.zeros((max(PARAM_ROWS.shape[0], 1), 1))
    sw = np.ones(max(NSW, 1))
    lock = np.zeros(max(NSW, 1), dtype=np.int64)
    ev_last = np.zeros(max(NEV, 1), dtype=np.int64)
    ev_bi = np.zeros(1, dtype=np.int64)
    ev_bt = np.zeros(1)
    grid = np.zeros(0)
    gout = np.zeros((0, NX))
    gdout = np.zeros((0, NX, 1))
    info = np.zeros(5, dtype=np.int64)
    finfo = np.zeros(5)
    tc = np.zeros((NX, order + 1))
    ev_dt = np.zeros(1)
    x = np.zeros(NX)
    for i in range(n):
        for s in range(NX):
            x[s] = x_all[i, s]
        for j in range(NSW):
            sw[j] = sw0[j]
            lock[j] = 0
        for e in range(NEV):
            ev_last[e] = 0
        _propagate(c, d, 0, x, xd, t0, t_end, tol, h_fixed, order, max_steps, p_all[i],
                   dparams, sw, lock, ev_last, ev_bi, ev_bt, grid, gout, gdout, info, finfo,
                   tc, ev_dt, False)
        for s in range(NX):
            x_all[i, s] = x[s]
        out_info[i, 0] = info[0]
        out_info[i, 1] = info[1]
        out_info[i, 2] = info[2]
        out_t[i] = finfo[0]


@njit(cache=True)
def _rhs_float(x, t, params, out):
    """f(t, x, p) on floats through the same graph (order 0 of the spectra):
    the compiled right-hand side used by the fixed-step RK4 comparator."""
    c = np.zeros((N_ROWS, 2))
    d = np.zeros((1, 1, LANES))
    dparams = np.zeros((max(PARAM_ROWS.shape[0], 1), 1))
    _init_call(c, d, 0, params, dparams)
    sw = np.ones(max(NSW, 1))
    lock = np.zeros(max(NSW, 1), dtype=np.int64)
    _load_state(c, d, 0, x, np.zeros((NX, 1)), t)
    _jet(c, 1, sw, lock)
    for s in range(NX):
        out[s] = c[STATE_ROWS[s], 1]


@njit(cache=True)
def _rk4_propagate(x, t0, t_end, h, params):
    """Classical fixed-step RK4 (as in the paper's comparison) on the compiled
    right-hand side of the same model; the last step is shortened to t_end."""
    n = NX
    c = np.zeros((N_ROWS, 2))
    d = np.zeros((1, 1, LANES))
    xd = np.zeros((NX, 1))
    dparams = np.zeros((max(PARAM_ROWS.shape[0], 1), 1))
    _init_call(c, d, 0, params, dparams)
    sw = np.ones(max(NSW, 1))
    lock = np.zeros(max(NSW, 1), dtype=np.int64)
    k1 = np.zeros(n)
    k2 = np.zeros(n)
    k3 = np.zeros(n)
    k4 = np.zeros(n)
    xt = np.zeros(n)
    t = t0
    steps = 0
    while t < t_end:
        hh = h if t + h < t_end else t_end - t
        for stage in range(4):
            if stage == 0:
                for s in range(n):
                    xt[s] = x[s]
                ts = t
            elif stage == 1:
                for s in range(n):
                    xt[s] = x[s] + 0.5 * hh * k1[s]
                ts = t + 0.5 * hh
            elif stage == 2:
                for s in range(n):
                    xt[s] = x[s] + 0.5 * hh * k2[s]
                ts = t + 0.5 * hh
            else:
                for s in range(n):
                    xt[s] = x[s] + hh * k3[s]
                ts = t + hh
            _load_state(c, d, 0, xt, xd, ts)
            for j in range(NSW):
                lock[j] = 0
            _jet(c, 1, sw, lock)
            kk = k1 if stage == 0 else (k2 if stage == 1 else (k3 if stage == 2 else k4))
            for s in range(n):
                kk[s] = c[STATE_ROWS[s], 1]
        for s in range(n):
            x[s] += hh / 6.0 * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s])
        t = t + hh if t + h < t_end else t_end
        steps += 1
    return steps
