"""The DT landing controller over a whole calm-air landing (the default scenario).

Every cycle of the landing counts: the cycle time p50 and p99 (every SQP iteration and
propagation of the cycle, the first, cold cycle reported apart), the fraction of cycles
whose solve ends within the stated tolerances of |S| and |dL/dA|
(``controller_converged_fraction``, the cycles of the frozen last seconds excluded: they
solve nothing), the KKT residual's p99 over the solves, and the cost of one Jacobian
(the planning propagation with its program directions) in units of the same
propagation without derivatives, measured in this process.
"""

from __future__ import annotations

import time

import numpy as np

from airship_dt_control.synthesis import DTLandingController
from airship_sim.control import CycleMode, SolveStatus
from airship_sim.scenario import load_scenario
from airship_sim.simulation import simulate

from .timing import best_time


def bench_controller() -> dict[str, float]:
    sc = load_scenario()
    ctl = DTLandingController(sc)
    t0 = time.perf_counter()
    res = simulate(sc, ctl)
    wall = time.perf_counter() - t0
    cycles = ctl.reports[1:]
    ms = np.array([r.solve_ms for r in cycles])
    solves = [r for r in ctl.reports if r.mode is not CycleMode.PROGRAM]
    converged = [r.status is SolveStatus.CONVERGED for r in solves]
    kkt = np.array([r.optimality_norm for r in solves if np.isfinite(r.optimality_norm)])
    # one Jacobian in propagations: a late cycle's evaluation with and without duals
    rep = next(r for r in ctl.reports if r.time >= 100.0 and r.program.size)
    i = int(np.argmin(np.abs(res.t - rep.time)))
    state = res.states[i]
    final = ctl.layout
    layout = type(final)(final.starts, final.segment_at(rep.time), final.degrees)

    with_duals = best_time(lambda: ctl.problem.evaluate(layout, rep.program, rep.time, state,
                                                        ctl.setting()), 10)
    without = best_time(lambda: ctl.problem.evaluate(layout, rep.program, rep.time, state,
                                                     ctl.setting(), derivatives=False), 10)
    td = res.touchdown
    figures = {
        "controller_cycle_ms_p50": float(np.percentile(ms, 50)),
        "controller_cycle_ms_p99": float(np.percentile(ms, 99)),
        "controller_first_cycle_ms": float(ctl.reports[0].solve_ms),
        "controller_converged_fraction": float(np.mean(converged)),
        "controller_kkt_residual_p99": float(np.percentile(kkt, 99)),
        "controller_iterations_mean": float(np.mean([r.iterations for r in cycles])),
        "controller_jacobian_cost_in_propagations": with_duals / without,
        "controller_landing_wall_s": wall,
        "controller_touchdown_sink_rate_mps": float(td.sink_rate) if td else float("nan"),
        "controller_touchdown_along_track_error_m":
            float(td.along_track_error) if td else float("nan"),
        "controller_touchdown_time_minus_planned_s":
            float(td.time - ctl.planned_landing_time) if td else float("nan"),
    }
    print("DT landing controller, default scenario, calm air:")
    for k, v in figures.items():
        print(f"  {k:45s} {v:10.3f}")
    return figures


if __name__ == "__main__":
    bench_controller()
