"""The DT landing controller over a whole calm-air landing (issue 4).

Per-cycle solve time p50 and p99, iterations per cycle, and the cost of one Jacobian
(the planning propagation with its 10 program directions) in units of the same
propagation without sensitivities, measured in this process.
"""

from __future__ import annotations

import time

import numpy as np

from airship_dt_control import modes
from airship_dt_control.synthesis import DTLandingController
from airship_sim.scenario import load_scenario
from airship_sim.simulation import simulate

from .timing import best_time


def bench_controller() -> dict[str, float]:
    sc = load_scenario()
    ctl = DTLandingController(sc)
    t0 = time.perf_counter()
    res = simulate(sc, ctl)
    wall = time.perf_counter() - t0
    # the solves: the first, cold cycle is reported apart; the final descent's cycles
    # (the last metres, flown by feedback) solve nothing
    reps = [r for r in ctl.reports[1:] if r.mode != modes.FINAL_DESCENT]
    ms = np.array([r.solve_ms for r in reps])
    # one Jacobian in propagations: a late cycle's evaluation with and without duals
    rep = next(r for r in ctl.reports if r.time >= 100.0 and r.mode != modes.HOLD)
    i = int(np.argmin(np.abs(res.t - rep.time)))
    state = res.states[i]
    t_eff = ctl.landing_time(rep.time)

    with_duals = best_time(lambda: ctl.evaluate(rep.program, rep.time, state), 20)
    # the same propagation without derivatives, on the planning integrator itself
    ta = ctl.problem._ta
    assert ta is not None

    def plain() -> None:
        ta.state, ta.time = state, rep.time
        ta.propagate_until(t_eff)

    without = best_time(plain, 20)
    td = res.touchdown
    figures = {
        "controller_cycle_ms_p50": float(np.percentile(ms, 50)),
        "controller_cycle_ms_p99": float(np.percentile(ms, 99)),
        "controller_first_cycle_ms": float(ctl.reports[0].solve_ms),
        "controller_iterations_mean": float(np.mean([r.iterations for r in reps])),
        "controller_jacobian_cost_in_propagations": with_duals / without,
        "controller_landing_wall_s": wall,
        "controller_touchdown_sink_rate_mps": float(td.sink_rate) if td else float("nan"),
        "controller_touchdown_along_track_error_m":
            float(td.along_track_error) if td else float("nan"),
    }
    print("DT landing controller, default scenario, calm air:")
    for k, v in figures.items():
        print(f"  {k:45s} {v:10.3f}")
    return figures


if __name__ == "__main__":
    bench_controller()
