"""Benchmark: 600 s landing-like runs by DT, RK4 and DOP853 at equal final-state accuracy.

What is compared, and why it is fair
------------------------------------
Every integrator runs the same model (one compiled graph: DT on its recurrences, RK4 and
DOP853 on its float right-hand side), the same inputs and the same events (ballast drop
at an altitude crossing and touchdown, located by each method on its own solution: DT
on the step's Taylor polynomial, RK4 on its step of variable length, DOP853 by scipy's
event location), from the same recorded tick schedule, so only the integration is
timed (best of several repeats). Each method is timed at the cheapest setting that
reaches the accuracy level, measured on the final state as
max_i |x_i - x_ref,i| / max(|x_ref,i|, 1):

* DT: every setting it has, in families: the Jorba-Zou rule (tol alone sets the order,
  one tolerance per order, tol = e^(-2 (p - 1)), p = 8 ... 19) and the adaptive mode at
  a given order (``order=p, tol=``: the step at which the series' last two terms meet
  tol, with a stability bound for fast decaying modes; p = 8 ... 32, tol in half
  decades). In each family the loosest tolerance that reaches the level is timed, and
  the fastest of those is the DT's setting, timed again for the figure (so its time is
  not the minimum over the candidates' noise), as the bisection scans the RK4 step;
* RK4: the largest fixed step (bisection) that reaches the level;
* DOP853: rtol = atol = 1e-12 (its error is reported beside it).

Each method's chosen setting is timed as the best of at least ``repeats`` runs spanning
at least 0.25 s (so the 1 ms DT runs meet the shared machine's load as the 50 ms RK4
runs do).

References. At the 1e-8 level: DOP853 at rtol = atol = 1e-13, independent of the DT
engine. DOP853 (and RK4) step across the model's kinks (the where/sign_square
switches), so DOP853 at 1e-13 is itself good to only about 1e-11 here; at the 1e-12
level the reference is the DT at tol 1e-16 (order 20), cross-checked against DOP853
at 1e-13 and against RK4 at a step 4x below its 1e-12 step (both gaps printed).

The runs
--------
* The headline (keys ``landing_dt_vs_rk4_at_1e-8``, ``landing_dt_vs_rk4_at_1e-12``,
  ``landing_dt_vs_dop853``, ``landing_dt_ms``): ``landing_segments_600s.yaml``, a
  landing whose inputs are truly piecewise analytic: the commands change only at the
  segment boundaries of an open-loop schedule (with the swivel's rate limit), the two
  1-cosine gusts are analytic inputs of the model (dt.cos windows, not per-tick
  chords), the ballast drop at 60 m and the touchdown are events. It is run with
  ``ticks="segments"`` (8 ticks), so each integrator takes its own steps: DT its
  natural steps (seconds long), RK4 and DOP853 theirs.
* ``landing_ticked_*``: ``landing_descent_600s.yaml``, the same kind of run with
  light Dryden turbulence. A sampled random process has no analytic form: it forces
  ticks at its 1 s sample interval on every integrator alike, which caps the DT step
  at 1 s (far below its natural step) and adds the per-tick call overhead, so the DT
  lead is smaller there. Both are reported so that neither hides the other.

Where the DT time goes (headline run, measured 2026-12-12)
-----------------------------------------------------------
* With the Jorba-Zou rule: about 157 steps for every order from 12 up, because the step
  is held by a stability limit, not by a radius of convergence: the swivel servo is a
  first-order lag (tau = 0.5 s), whose deviation from its command decays as
  exp(-t / tau) (an entire function); once decayed, its last bits settle where the
  step's Taylor polynomial neither damps nor amplifies them, at the edge of the order-p
  polynomial's stability interval on the negative real axis, h = beta_p tau (beta_16 =
  7.3, beta_17 = 7.7: 3.66 s and 3.85 s, the steps measured). beta_p grows only linearly
  with p, as the cost of a step does, so no order gains.
* The adaptive mode at a given order bounds, per state, the series' last term by 1e-3 of
  the larger of its first two: for the lag that keeps the step at 0.66 beta_p tau at
  p = 14 (0.75 at p = 18), where the polynomial damps its deviation 100-fold a step:
  it decays, as in the exact solution, to exactly 0 (the command, in floating point),
  and from there the step is set by the solution's radius of convergence (the
  positions x_e, z_e: 30 to 60 s), h about rho tol^(1/p) (0.2 rho at p = 14 .. 18).
  Steps: 109 at p = 14 (1e-8 level, against 158 for Jorba-Zou at p = 12), 126 at
  p = 18 (1e-12 level, against 157 at p = 17); of them about 6 stability-bound steps
  after each swivel command change, and the steps cut short by the 7 tick ends, the 2
  terminal events and the switches (drag sign changes at Gauss stations, the swivel's
  rate limit).
* Cost per step: the jet (the recurrences of all orders) is about 80 % of a step, about
  0.57 us per order (one RK4 right-hand side is about 0.57 us: each time-varying node
  costs about as much per Taylor order as in one float evaluation; the convolutions
  add about 1 cycle per term); the switch and event tests, the step size and the series
  sums about 10 % (the switch and event brackets start with a one-chain bound test), the
  per-call Python work (9 calls) about 10 %. A step costs 18 RK4 rhs evaluations at
  p = 14 and 25 at p = 18 (printed below as "one DT step costs ...").
* So the ratio is about (RK4 evaluations per DT step) / (DT step cost): at 1e-8 RK4 steps
  0.25 s (84 evaluations per DT step) against 18 (4.6x to 4.8x over 6 runs: 1.2 ms
  against 5.5 to 5.9 ms); at 1e-12 RK4 steps 0.024 s (762 evaluations per DT step)
  against 25 (29.6x to 31.2x: 1.7 ms against 52 ms). The cost is flat over the orders
  (p = 12 ... 19 at 1e-8 within 3 %): fewer steps at a higher order are paid by the
  longer jet. Before the adaptive mode at a given order (the Jorba-Zou rule only, and
  the step's overheads as they were): 3.7x and 24x to 25x (1.5 ms and 2.15 ms).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from airship_dt_control.dt import taylor_order
from airship_sim.scenario import Scenario, load_scenario, scenario_dir
from airship_sim.simulation import AirshipSimulator, open_loop_controller, tick_times

from .timing import best_time

__all__ = ["bench_landing", "bench_run"]

#: one tolerance per Taylor order p = 8 ... 19, loosest first (taylor_order(tol) == p)
_DT_TOLS = tuple(math.exp(-2.0 * (p - 1) + 1e-6) for p in range(8, 20))
#: the orders of the adaptive mode at a given order, and its tolerances (loosest first,
#: half decades)
_DT_ORDERS = (8, 10, 12, 14, 16, 18, 20, 22, 24, 28, 32)
_DT_GIVEN_TOLS = tuple(10.0 ** (-0.5 * j) for j in range(12, 33))


@dataclass(frozen=True)
class _DTSetting:
    """One setting of the DT: tol alone (the Jorba-Zou rule: tol sets the order) or
    order and tol (the adaptive mode at a given order)."""

    tol: float
    order: int | None = None

    def kwargs(self) -> dict[str, Any]:
        return {"tol": self.tol} if self.order is None else {"tol": self.tol,
                                                              "order": self.order}

    def label(self) -> str:
        if self.order is None:
            return f"DT tol {self.tol:.3g} (JZ, p={taylor_order(self.tol)})"
        return f"DT p={self.order} tol {self.tol:.3g}"


#: the timed runs of a method's chosen setting span at least this much wall time (so the
#: short DT runs meet as many moments of the shared machine's load as the long RK4 runs)
_MIN_TIME = 0.25


def _schedule(sc: Scenario, ticks: str) -> list[tuple[float, float, np.ndarray]]:
    """The tick schedule (held inputs per tick) of the open-loop run, recorded once."""
    rec = AirshipSimulator(sc)
    ctrl = open_loop_controller(sc)
    for t_next in tick_times(sc, ticks, sc.max_time):
        rec.advance(float(t_next), ctrl(rec.time, rec.state, rec.control_info()))
        if rec.outcome != "running":
            break
    return rec.schedule


def bench_run(file: str, ticks: str, repeats: int = 5,
              verbose: bool = True) -> dict[str, float]:
    """DT against RK4 (at 1e-8 and 1e-12) and DOP853 on one scenario's run."""
    sc = load_scenario(scenario_dir() / file)
    schedule = _schedule(sc, ticks)

    def run(integrator: str, **kw: Any) -> Callable[[], tuple[np.ndarray, int]]:
        sim = AirshipSimulator(sc, integrator=integrator, **kw)

        def go() -> tuple[np.ndarray, int]:
            x, _, _, n = sim.replay(schedule)
            return x, n
        return go

    x_dop13, _ = run("dop853", rtol=1e-13, atol=1e-13)()
    x_hi, n_hi = run("dt", tol=1e-16)()

    def err(x: np.ndarray, ref: np.ndarray) -> float:
        return float(np.max(np.abs(x - ref) / np.maximum(np.abs(ref), 1.0)))

    rows: list[tuple[str, float, float, int]] = []

    def dt_for(target: float, ref: np.ndarray
               ) -> tuple[_DTSetting, float, float, int, list[tuple[_DTSetting, float, int]]]:
        """The cheapest DT setting that reaches target: per family (the Jorba-Zou rule;
        each given order) the loosest tolerance that reaches it, timed; the fastest of
        them timed again (its time is not the minimum over the candidates' noise)."""
        families = [[_DTSetting(tol) for tol in _DT_TOLS]]
        families += [[_DTSetting(tol, p) for tol in _DT_GIVEN_TOLS] for p in _DT_ORDERS]
        cands: list[tuple[_DTSetting, float, int]] = []
        for fam in families:
            for st in fam:
                x, n = run("dt", **st.kwargs())()
                if err(x, ref) <= target:
                    cands.append((st, best_time(run("dt", **st.kwargs()), repeats), n))
                    break
        if not cands:
            raise RuntimeError(f"DT does not reach {target:g}")
        best = min(cands, key=lambda c: c[1])[0]
        fn = run("dt", **best.kwargs())
        x, n = fn()
        return best, err(x, ref), best_time(fn, repeats, _MIN_TIME), n, cands

    def rk4_for(target: float, ref: np.ndarray) -> tuple[float, float, float, int]:
        span = 2.0  # steps of span / n seconds, n found by bisection

        def e_of(n: int) -> float:
            return err(run("rk4", rk4_step=span / n)()[0], ref)
        lo, hi = 0, 1
        while e_of(hi) > target:
            lo, hi = hi, hi * 2
            if hi > 1 << 13:
                raise RuntimeError(f"RK4 does not reach {target:g}")
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if e_of(mid) <= target:
                hi = mid
            else:
                lo = mid
        fn = run("rk4", rk4_step=span / hi)
        x, n = fn()
        return span / hi, err(x, ref), best_time(fn, repeats, _MIN_TIME), n

    st8, e_dt8, t_dt8, n_dt8, cands8 = dt_for(1e-8, x_dop13)
    rows.append((f"{st8.label()} (1e-8 vs DOP853)", e_dt8, t_dt8, n_dt8))
    h8, e_rk8, t_rk8, n_rk8 = rk4_for(1e-8, x_dop13)
    rows.append((f"RK4 h = {h8:.4g} s (1e-8 vs DOP853)", e_rk8, t_rk8, n_rk8))
    st12, e_dt12, t_dt12, n_dt12, cands12 = dt_for(1e-12, x_hi)
    rows.append((f"{st12.label()} (1e-12 vs DT 1e-16)", e_dt12, t_dt12, n_dt12))
    h12, e_rk12, t_rk12, n_rk12 = rk4_for(1e-12, x_hi)
    rows.append((f"RK4 h = {h12:.4g} s (1e-12 vs DT 1e-16)", e_rk12, t_rk12, n_rk12))
    x_rk_fine, _ = run("rk4", rk4_step=h12 / 4.0)()
    dop = run("dop853", rtol=1e-12, atol=1e-12)
    x_dop12, nfev = dop()
    t_dop = best_time(dop, max(1, repeats // 2), _MIN_TIME)
    rows.append(("DOP853 rtol = atol = 1e-12", err(x_dop12, x_hi), t_dop, nfev))
    out = {
        "dt_vs_rk4_at_1e-8": t_rk8 / t_dt8,
        "dt_vs_rk4_at_1e-12": t_rk12 / t_dt12,
        "dt_vs_dop853": t_dop / t_dt12,
        "dt_ms": 1e3 * t_dt12,
    }
    if verbose:
        print(f"landing-like run: {sc.name}, {len(schedule)} ticks (ticks={ticks!r}); "
              f"references: DOP853 1e-13 and DT 1e-16 ({n_hi} steps) differ by "
              f"{err(x_hi, x_dop13):.1e}; RK4 h = {h12 / 4:.4g} s differs from DT 1e-16 by "
              f"{err(x_rk_fine, x_hi):.1e}")
        print(f"  {'integrator':44s} {'final-state error':>18s} {'time [ms]':>10s} "
              f"{'steps/nfev':>10s}")
        for name, e, t, n in rows:
            print(f"  {name:44s} {e:18.2e} {1e3 * t:10.2f} {n:10d}")
        # the cost of one DT step in RK4 right-hand-side evaluations (4 per RK4 step, at
        # the RK4 run's own time per evaluation), and the ratio that the step counts and
        # this cost give
        for level, t_dt, n_dt, t_rk, n_rk, cands in (
                ("1e-8", t_dt8, n_dt8, t_rk8, n_rk8, cands8),
                ("1e-12", t_dt12, n_dt12, t_rk12, n_rk12, cands12)):
            t_rhs = t_rk / (4 * n_rk)  # the RK4 run's own time per evaluation
            per_step = (t_dt / n_dt) / t_rhs
            print(f"  at {level}: one DT step costs {per_step:.1f} RK4 rhs evaluations; "
                  f"RK4 takes {4 * n_rk / n_dt:.0f} evaluations per DT step")
            print(f"    DT settings that reach {level} (the loosest tol per family): "
                  "time [ms], steps, step cost [RK4 rhs]")
            for st, t_c, n_c in cands:
                print(f"      {st.label():34s} {1e3 * t_c:7.2f} {n_c:6d} "
                      f"{(t_c / n_c) / t_rhs:6.1f}")
        for key, v in out.items():
            print(f"  {key:30s} {v:8.2f}")
    return out


def bench_landing(repeats: int = 5, verbose: bool = True) -> dict[str, float]:
    """The figures of the bench JSON line (see the module doc for what they mean)."""
    head = bench_run("landing_segments_600s.yaml", "segments", repeats, verbose)
    ticked = bench_run("landing_descent_600s.yaml", "control", repeats, verbose)
    out = {f"landing_{k}": v for k, v in head.items()}
    out.update({f"landing_ticked_{k}": v for k, v in ticked.items()})
    return out


if __name__ == "__main__":  # pragma: no cover
    bench_landing()
