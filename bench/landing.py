"""Benchmark: the 600 s landing-like run by DT, RK4 and DOP853 at equal final-state accuracy.

The run is ``msg_configs/scenarios/landing_descent_600s.yaml`` (open-loop descent, rate
limited swivel, light turbulence, a 1-cosine gust and a ballast drop located at an
altitude crossing; 1 s ticks). Its tick schedule (held commands and wind segments) is
recorded once and replayed by each integrator, so only the integration is timed; the
reference is DOP853 at rtol = atol = 1e-13 (compiled float rhs of the same graph). The
accuracy of a run is max_i |x_i - x_ref,i| / max(|x_ref,i|, 1) over the final state.

* DT at tol 1e-12, and at the loosest tol in 1e-6 .. 1e-12 that gives 1e-8;
* RK4 with the largest step (bisection on the steps per tick) giving 1e-8 and 1e-12;
* DOP853 at rtol = atol = 1e-12.

Ratios are baseline time / DT time (best of several repeats).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from airship_sim.scenario import load_scenario, scenario_dir
from airship_sim.simulation import AirshipSimulator, Command

__all__ = ["bench_landing"]


def _best(fn: Callable[[], Any], repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_landing(repeats: int = 5, verbose: bool = True) -> dict[str, float]:
    """Time the landing-like run; returns the figures for the bench JSON line."""
    sc = load_scenario(scenario_dir() / "landing_descent_600s.yaml")
    ol = sc.open_loop
    assert ol is not None
    cmd = Command(ol.side_swivel, ol.side_lever, ol.rear_swivel, ol.rear_lever, ol.elevator)
    rec = AirshipSimulator(sc)
    k = 0
    while rec.outcome == "running":
        k += 1
        rec.advance(min(k * sc.control_period, sc.max_time), cmd)
    schedule = rec.schedule
    tick = sc.control_period

    def run(integrator: str, **kw: Any) -> tuple[AirshipSimulator, Callable[[], np.ndarray]]:
        sim = AirshipSimulator(sc, integrator=integrator, **kw)

        def go() -> np.ndarray:
            return sim.replay(schedule)[0]
        return sim, go

    _, ref_fn = run("dop853", rtol=1e-13, atol=1e-13)
    x_ref = ref_fn()

    # DOP853 at 1e-13 is itself only good to about 1e-11 on this run (its error grows
    # over 600 s and at the kinks it steps across), so the 1e-12 level is measured
    # against the DT at tol 1e-16 (order 20); the two references are compared below.
    _, hi_fn = run("dt", tol=1e-16)
    x_hi = hi_fn()

    def err(x: np.ndarray, ref: np.ndarray | None = None) -> float:
        r = x_ref if ref is None else ref
        return float(np.max(np.abs(x - r) / np.maximum(np.abs(r), 1.0)))

    ref_gap = err(x_hi)

    rows: list[tuple[str, float, float]] = []
    _, dt12 = run("dt", tol=1e-12)
    e_dt12 = err(dt12())
    t_dt12 = _best(dt12, repeats)
    rows.append(("DT tol 1e-12", e_dt12, t_dt12))
    tol8, t_dt8, e_dt8 = 1e-12, t_dt12, e_dt12
    for tol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11):
        _, fn = run("dt", tol=tol)
        e = err(fn())
        if e <= 1e-8:
            tol8, e_dt8, t_dt8 = tol, e, _best(fn, repeats)
            break
    rows.append((f"DT tol {tol8:g} (1e-8)", e_dt8, t_dt8))

    def rk4_for(target: float, ref: np.ndarray) -> tuple[int, float, float]:
        def e_of(n: int) -> float:
            return err(run("rk4", rk4_step=tick / n)[1](), ref)
        lo, hi = 0, 1
        while e_of(hi) > target:
            lo, hi = hi, hi * 2
            if hi > 1 << 12:
                raise RuntimeError(f"RK4 does not reach {target:g}")
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if e_of(mid) <= target:
                hi = mid
            else:
                lo = mid
        _, fn = run("rk4", rk4_step=tick / hi)
        return hi, err(fn(), ref), _best(fn, repeats)

    n8, e_rk8, t_rk8 = rk4_for(1e-8, x_ref)
    rows.append((f"RK4 h = {tick / n8:.4g} s (1e-8)", e_rk8, t_rk8))
    n12, e_rk12, t_rk12 = rk4_for(1e-12, x_hi)
    rows.append((f"RK4 h = {tick / n12:.4g} s (1e-12, vs DT 1e-16)", e_rk12, t_rk12))
    rows.append(("DT tol 1e-12 vs DT 1e-16", err(dt12(), x_hi), t_dt12))
    _, dop = run("dop853", rtol=1e-12, atol=1e-12)
    e_dop = err(dop())
    t_dop = _best(dop, max(1, repeats // 2))
    rows.append(("DOP853 rtol = atol = 1e-12", e_dop, t_dop))
    out = {
        "landing_dt_vs_rk4_at_1e-8": t_rk8 / t_dt8,
        "landing_dt_vs_rk4_at_1e-12": t_rk12 / t_dt12,
        "landing_dt_vs_dop853": t_dop / t_dt12,
        "landing_dt_ms": 1e3 * t_dt12,
    }
    if verbose:
        print(f"landing-like run: {sc.name}, {len(schedule)} ticks of {tick:g} s, "
              f"reference DOP853 1e-13 (DT 1e-16 differs from it by {ref_gap:.1e})")
        print(f"  {'integrator':34s} {'final-state error':>18s} {'time [ms]':>10s}")
        for name, e, t in rows:
            print(f"  {name:34s} {e:18.2e} {1e3 * t:10.2f}")
        for key, v in out.items():
            print(f"  {key:30s} {v:8.2f}")
    return out


if __name__ == "__main__":  # pragma: no cover
    bench_landing()
