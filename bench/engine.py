"""Benchmark of the DT engine on examples.longitudinal_vehicle over 300 s.

Measured in one process (times are best of N with time.perf_counter):

* DT (adaptive, Jorba-Zou) at tol 1e-12 and 1e-8, through the public API
  (``TaylorIntegrator.propagate_until``) and, for reference, the compiled
  ``_propagate`` alone;
* fixed-step RK4 compiled the same way (the kernel module's ``_rk4_propagate``
  on the same generated right-hand side), its step count found by bisection
  so that its final-state error is at most the DT error (``dt_vs_rk4_at_*``:
  the same final-state accuracy), and also at most max(DT error, target)
  (``dt_vs_rk4_lenient_at_*``: never more accuracy than the target 1e-12 /
  1e-8 is asked of RK4);
* scipy DOP853 at rtol = atol = 1e-12 on the float evaluation of the model
  (``Model.rhs_float``, plain Python);
* batch throughput (``propagate_batch`` of 1000 trajectories);
* sensitivity cost: a propagation with Sensitivity(states='all', params=[3])
  over a plain one (``sensitivity_cost_in_propagations``, 9 directions); also
  with the 3 parameters only and with 8 parameters (the size of a synthesis
  problem's control vector, ``sensitivity_cost_8_params``);
* kernel build time, cold (a fresh AIRSHIP_DT_CACHE_DIR, in a subprocess)
  and from the cache (a second subprocess on the same directory).

Accuracy is measured against scipy DOP853 at rtol = atol = 1e-13: the error
of a final state is max_i |x_i - ref_i| / max_t |ref_i(t)|.

Ratios are baseline time over DT time (larger is better for DT).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from airship_dt_control import dt
from airship_dt_control.dt import examples

from .timing import best_time, best_times_interleaved

__all__ = ["bench_engine"]

T_END = 300.0
SENS_PARAMS = ("thrust", "mu", "c_mq")
SENS_PARAMS_8 = ("thrust", "mu", "mass", "m_u", "m_w", "i_y", "c_mq", "c_m_alpha")


_CHILD = r"""
import json, time
t0 = time.perf_counter()
from airship_dt_control import dt
from airship_dt_control.dt import examples
t_import = time.perf_counter() - t0
t1 = time.perf_counter()
model = examples.longitudinal_vehicle()
kernel = model.kernel()
ta = dt.TaylorIntegrator(model, examples.VEHICLE_STATE0, inputs=examples.vehicle_inputs(),
                         params=examples.VEHICLE_PARAMS, tol=1e-12)
ta.propagate_until(300.0)
t_build = time.perf_counter() - t1
print(json.dumps({"import_s": t_import, "build_s": t_build, "from_cache": kernel.from_cache}))
"""


def _child_build(cache_dir: str) -> dict[str, Any]:
    env = dict(os.environ, AIRSHIP_DT_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", _CHILD], capture_output=True, text=True,
                         env=env, timeout=900, check=True)
    result: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    return result


class _Vehicle:
    """The benchmark problem and its DOP853 reference."""

    def __init__(self) -> None:
        self.model = examples.longitudinal_vehicle()
        self.inputs = examples.vehicle_inputs()
        self.params = dict(examples.VEHICLE_PARAMS)
        self.x0 = np.array(examples.VEHICLE_STATE0, dtype=float)
        self.u = [self.inputs[n] for n in self.model.input_names]
        self.p = [self.params[n] for n in self.model.param_names]
        #: inputs then parameters, as the kernel takes them (integrator._run)
        self.up = np.array(self.u + self.p, dtype=float)
        ref = solve_ivp(self.rhs, (0.0, T_END), self.x0, method="DOP853", rtol=1e-13,
                        atol=1e-13, dense_output=True)
        if not ref.success:  # pragma: no cover
            raise RuntimeError(f"DOP853 reference failed: {ref.message}")
        self.ref = ref.y[:, -1].copy()
        self.scale = np.max(np.abs(ref.sol(np.linspace(0.0, T_END, 3001))), axis=1)

    def rhs(self, t: float, x: np.ndarray) -> np.ndarray:
        return self.model.rhs_float(t, x, self.u, self.p)

    def error(self, x: np.ndarray) -> float:
        return float(np.max(np.abs(x - self.ref) / self.scale))

    def integrator(self, tol: float) -> dt.TaylorIntegrator:
        return dt.TaylorIntegrator(self.model, self.x0, inputs=self.inputs,
                                   params=self.params, tol=tol)

    def rk4(self, n_steps: int) -> np.ndarray:
        x = self.x0.copy()
        self.model.kernel().module._rk4_propagate(x, 0.0, T_END, T_END / n_steps, self.up)
        return x


def _dt_run(v: _Vehicle, tol: float, repeats: int) -> dict[str, Any]:
    ta = v.integrator(tol)

    def once() -> dt.Propagation:
        ta.time = 0.0
        ta.state = v.x0
        return ta.propagate_until(T_END)

    res = once()
    seconds = best_time(once, repeats, min_time=0.3)
    # the compiled driver alone, on the integrator's own arrays (API overhead excluded)
    k = v.model.kernel()
    n_int = k.n_integrated
    x = np.zeros(n_int)
    args = dict(c=ta._c, d=ta._d, xd=ta._xd, dparams=np.zeros((k.n_params, 1)),
                sw=ta._sw, lock=ta._lock, ev_last=ta._ev_last, tc=ta._tc,
                ev_dt=ta._ev_dt)
    ev_bi, ev_bt = np.zeros(16, dtype=np.int64), np.zeros(16)
    grid, gout, gdout = np.zeros(0), np.zeros((0, n_int)), np.zeros((0, n_int, 1))
    info, finfo = np.zeros(5, dtype=np.int64), np.zeros(5)

    def kernel_only() -> None:
        x[: v.x0.size] = v.x0
        args["sw"][:] = 1.0
        args["lock"][:] = 0
        k.module._propagate(
            args["c"], args["d"], 0, x, args["xd"], 0.0, T_END, tol, 0.0, ta.order, 10**6,
            v.up, args["dparams"], args["sw"], args["lock"], args["ev_last"], ev_bi, ev_bt,
            grid, gout, gdout, info, finfo, args["tc"], args["ev_dt"], False)

    kernel_only()
    if not np.array_equal(x[: v.x0.size], res.state):  # pragma: no cover
        raise RuntimeError("the direct kernel call does not reproduce the API result")
    kernel_s = best_time(kernel_only, repeats, min_time=0.3)
    return {"seconds": seconds, "kernel_seconds": kernel_s, "error": v.error(res.state),
            "n_steps": res.n_steps, "order": ta.order}


def _rk4_matching(v: _Vehicle, target_error: float, repeats: int) -> dict[str, Any]:
    """Smallest step count whose final-state error is <= target_error (doubling,
    then bisection on the step count), and its best time."""
    n_hi = 50
    errors: dict[int, float] = {}

    def err(n: int) -> float:
        if n not in errors:
            e = v.error(v.rk4(n))
            errors[n] = e if np.isfinite(e) else float("inf")  # RK4 unstable at that h
        return errors[n]

    while err(n_hi) > target_error:
        n_hi *= 2
        if n_hi > 10_000_000:  # pragma: no cover
            raise RuntimeError(f"RK4 does not reach {target_error:.3g}: {errors}")
    n_lo = max(1, n_hi // 2)
    if err(n_lo) <= target_error:  # only when n_hi is the first guess
        n_lo = 1
    while n_hi - n_lo > max(1, n_hi // 200):  # to 0.5 % of the step count
        mid = (n_lo + n_hi) // 2
        if err(mid) <= target_error:
            n_hi = mid
        else:
            n_lo = mid
    seconds = best_time(lambda: v.rk4(n_hi), max(3, repeats // 10), min_time=0.3)
    return {"seconds": seconds, "n_steps": n_hi, "error": err(n_hi),
            "target_error": target_error}


def bench_engine(*, repeats: int = 30, batch_size: int = 1000, builds: bool = True,
                 verbose: bool = True) -> dict[str, Any]:
    """Run the engine benchmark; returns the figures (and prints a table)."""
    v = _Vehicle()
    out: dict[str, Any] = {}

    # warm-up: compile (or load) every entry point used below
    ta = v.integrator(1e-12)
    ta.propagate_until(T_END)
    ta.state, ta.time = v.x0, 0.0
    ta.propagate_until(T_END, sensitivities=dt.Sensitivity(states="all", params=SENS_PARAMS))
    v.rk4(10)
    dt.propagate_batch(v.model, v.x0[None, :], T_END, inputs=v.u, params=v.p)

    rows: list[tuple[str, str, str]] = []
    for tol, target in ((1e-12, 1e-12), (1e-8, 1e-8)):
        d = _dt_run(v, tol, repeats)
        # the same final-state accuracy as DT; and, more lenient to RK4, the
        # target accuracy when DT is more accurate than its target
        r = _rk4_matching(v, d["error"], repeats)
        r_t = _rk4_matching(v, max(d["error"], target), repeats)
        key = f"{tol:.0e}".replace("e-0", "e-")
        out[f"dt_vs_rk4_lenient_at_{key}"] = r_t["seconds"] / d["seconds"]
        out[f"rk4_lenient_steps_at_{key}"] = r_t["n_steps"]
        out[f"dt_ms_at_{key}"] = d["seconds"] * 1e3
        out[f"dt_kernel_ms_at_{key}"] = d["kernel_seconds"] * 1e3
        out[f"dt_call_overhead_us_at_{key}"] = (d["seconds"] - d["kernel_seconds"]) * 1e6
        out[f"dt_error_at_{key}"] = d["error"]
        out[f"dt_steps_at_{key}"] = d["n_steps"]
        out[f"rk4_ms_at_{key}"] = r["seconds"] * 1e3
        out[f"rk4_steps_at_{key}"] = r["n_steps"]
        out[f"rk4_error_at_{key}"] = r["error"]
        out[f"dt_vs_rk4_at_{key}"] = r["seconds"] / d["seconds"]
        rows += [
            (f"DT tol {key} (API / kernel only)",
             f"{d['seconds'] * 1e3:.4f} / {d['kernel_seconds'] * 1e3:.4f} ms",
             f"err {d['error']:.2e}, {d['n_steps']} steps, order {d['order']}"),
            (f"RK4 compiled, err <= {r['target_error']:.1e}", f"{r['seconds'] * 1e3:.4f} ms",
             f"err {r['error']:.2e}, {r['n_steps']} steps; "
             f"{out[f'dt_vs_rk4_at_{key}']:.1f}x DT"),
            (f"RK4 compiled, err <= {r_t['target_error']:.1e}", f"{r_t['seconds'] * 1e3:.4f} ms",
             f"err {r_t['error']:.2e}, {r_t['n_steps']} steps; "
             f"{out[f'dt_vs_rk4_lenient_at_{key}']:.1f}x DT (lenient: max(DT err, {target:g}))"),
        ]

    # scipy DOP853 at rtol = atol = 1e-12 on the plain-Python float model
    sol_holder: list[Any] = []

    def dop() -> None:
        sol_holder.append(solve_ivp(v.rhs, (0.0, T_END), v.x0, method="DOP853", rtol=1e-12,
                                    atol=1e-12))

    dop_s = best_time(dop, 3)
    dop_sol = sol_holder[-1]
    out["dop853_ms"] = dop_s * 1e3
    out["dop853_error"] = v.error(dop_sol.y[:, -1])
    out["dt_vs_dop853"] = dop_s / (out["dt_ms_at_1e-12"] * 1e-3)
    rows.append(("scipy DOP853 rtol=atol=1e-12", f"{dop_s * 1e3:.2f} ms",
                 f"err {out['dop853_error']:.2e}, {dop_sol.nfev} f-evals; "
                 f"{out['dt_vs_dop853']:.0f}x DT"))

    # batch throughput
    rng = np.random.default_rng(1)
    states = v.x0 + rng.normal(scale=[0.5, 0.1, 0.002, 1.0, 1.0, 0.01],
                               size=(batch_size, v.x0.size))
    batch_s = best_time(lambda: dt.propagate_batch(v.model, states, T_END, inputs=v.u,
                                               params=v.p, tol=1e-12), 3)
    out["batch_us_per_trajectory"] = batch_s / batch_size * 1e6
    out["batch_size"] = batch_size
    rows.append((f"batch of {batch_size}, tol 1e-12",
                 f"{out['batch_us_per_trajectory']:.1f} us/traj", f"total {batch_s * 1e3:.1f} ms"))

    # sensitivity cost
    sens = dt.Sensitivity(states="all", params=SENS_PARAMS)
    ta = v.integrator(1e-12)

    def plain() -> None:
        ta.state, ta.time = v.x0, 0.0
        ta.propagate_until(T_END)

    def with_sens() -> None:
        ta.state, ta.time = v.x0, 0.0
        ta.propagate_until(T_END, sensitivities=sens)

    sens_p = dt.Sensitivity(params=SENS_PARAMS)

    def params_only() -> None:
        ta.state, ta.time = v.x0, 0.0
        ta.propagate_until(T_END, sensitivities=sens_p)

    sens_8 = dt.Sensitivity(params=SENS_PARAMS_8)

    def params_8() -> None:
        ta.state, ta.time = v.x0, 0.0
        ta.propagate_until(T_END, sensitivities=sens_8)

    params_8()
    # interleaved (5 rounds of 0.1 s each): the ratios compare like moments of the machine
    # (one 0.3 s block after another once gave 3.48 propagations, the runs after it 2.85)
    times = best_times_interleaved({"plain": plain, "sens": with_sens,
                                    "params": params_only, "params_8": params_8},
                                   rounds=5, min_time=0.1)
    plain_s, sens_s = times["plain"], times["sens"]
    sens_p_s, sens_8_s = times["params"], times["params_8"]
    out["sensitivity_cost_params_only"] = sens_p_s / plain_s
    rows.append((f"sensitivities, {len(SENS_PARAMS)} parameters only",
                 f"{sens_p_s * 1e3:.4f} ms",
                 f"{out['sensitivity_cost_params_only']:.2f} propagations"))
    out["sensitivity_cost_8_params"] = sens_8_s / plain_s
    rows.append((f"sensitivities, {len(SENS_PARAMS_8)} parameters",
                 f"{sens_8_s * 1e3:.4f} ms",
                 f"{out['sensitivity_cost_8_params']:.2f} propagations"))
    n_dirs = v.model.n_states + len(SENS_PARAMS)
    out["sensitivity_cost_in_propagations"] = sens_s / plain_s
    out["sensitivity_directions"] = n_dirs
    out["sensitivity_ms"] = sens_s * 1e3
    rows.append((f"sensitivities, {n_dirs} directions", f"{sens_s * 1e3:.4f} ms",
                 f"{out['sensitivity_cost_in_propagations']:.2f} propagations "
                 f"({out['sensitivity_cost_in_propagations'] / n_dirs:.2f} per direction)"))

    # kernel build: cold (fresh cache directory) and from that cache
    if builds:
        with tempfile.TemporaryDirectory(prefix="dt_bench_cache_") as tmp:
            cold = _child_build(tmp)
            warm = _child_build(tmp)
        out["cold_build_s"] = cold["build_s"]
        out["cached_build_s"] = warm["build_s"]
        out["import_s"] = warm["import_s"]
        if warm["from_cache"] is not True or cold["from_cache"] is not False:
            raise RuntimeError(f"cache flags wrong: cold {cold}, cached {warm}")
        rows.append(("kernel build + first run, cold", f"{cold['build_s']:.2f} s",
                     "fresh AIRSHIP_DT_CACHE_DIR, subprocess"))
        rows.append(("kernel build + first run, cached", f"{warm['build_s']:.3f} s",
                     f"second subprocess; package import {warm['import_s']:.2f} s extra"))

    if verbose:
        w0 = max(len(r[0]) for r in rows)
        w1 = max(len(r[1]) for r in rows)
        print(f"DT engine benchmark: examples.longitudinal_vehicle, 0..{T_END:g} s "
              f"(errors vs DOP853 rtol=atol=1e-13)")
        for a, b, c in rows:
            print(f"  {a:<{w0}}  {b:>{w1}}  {c}")
        targets = [("dt_vs_rk4_at_1e-12", 30.0, ">="), ("dt_vs_rk4_at_1e-8", 5.0, ">="),
                   ("dt_vs_dop853", 100.0, ">="), ("sensitivity_cost_in_propagations", 3.0, "<="),
                   ("sensitivity_cost_8_params", 3.0, "<="),
                   ("cached_build_s", 1.0, "<="), ("dt_ms_at_1e-12", 2 * 0.081, "<=")]
        print("  targets:")
        for key, bound, op in targets:
            if key in out:
                ok = out[key] >= bound if op == ">=" else out[key] <= bound
                print(f"    {key:<34} {out[key]:10.4g} {op} {bound:<8g} "
                      f"{'met' if ok else 'MISSED'}")
    return out


if __name__ == "__main__":  # a runner of its own: python -m bench.engine
    print(json.dumps(bench_engine()))
