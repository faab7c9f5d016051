"""The landing problem of one control cycle: S(A) (eq. 12), I(A) (eq. 6) and their
exact derivatives, from the current state.

Spectral model (eq. 9). The synthesis model (:mod:`.model`) is the airship model (eq. 4) with the
programs of :mod:`.program` in place of its command inputs: on each segment the
engine derives the spectrum U(k, A_i) of the Bernstein programs (eq. 10) from the same
expression, so the plan drives the real actuator dynamics (the rate-limited swivel
servo, the engines' lag). The programs stay within the actuator limits by the
constraints of the solver, so the model has no clamps of its commands: S and I are
smooth in A where the programs meet their limits. One propagation from the current
state x(t) to the touchdown time T, leg after leg at the segment boundaries, gives
the terminal state (eq. 11) and, by forward-mode derivatives carried on the spectra,
its exact Jacobian in A. At a
segment boundary the state is continuous and the seeds carry over; at a ballast drop
by altitude (an event of the propagation whose time moves with A) the mass properties
step and the seeds carry the move of the event, dx+/dA = dx-/dA - f+ dtau/dA (eq. 7).
T is the end of the last leg: dx(T)/dT adds f(x(T)).

Terminal conditions S(A) = 0 (eq. 12), at T, each row scaled
(:class:`~.config.TouchdownConfig`):
    h_gear(T) = 0                 the lowest gear point on the ground
    dh_gear/dt(T) = -v_touchdown  its sink rate (the CV's and the pitch rate's part)
    x_E(T) = x_target             over the set distance
    dx_E/dt(T) = 0                no ground speed
    theta(T) = 0                  level
Cost I(A) = G + integral of Phi (eq. 6): the state part of Phi integrated spectrally
along the path (eq. 3, a quadrature state of the propagation), its control part exactly
over the Bernstein segments (:meth:`.program.ProgramLayout.control_cost`), and
G = 1/2 w_q q(T)^2 + 1/2 w_T (T - T_s)^2, T_s the scenario's landing time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from airship_dt_control import dt
from airship_sim import dynamics as dyn
from airship_sim.vehicle import VehicleConfig

from .config import CostWeights, TouchdownConfig
from .model import STATE_WEIGHTS, coefficient_names, synthesis_model
from .program import ProgramLayout

__all__ = ["LandingProblem", "PlanSetting", "ProblemEvaluation"]

FloatArray = NDArray[np.float64]
N_TERMINAL = 5
#: level_altitude that disarms the ballast-drop event [m] (far below the ground)
NO_LEVEL = -1.0e4
@dataclass(frozen=True)
class PlanSetting:
    """What the plan takes besides A and the state: the plan's wind (earth axes) [m/s],
    the rear swivel [rad], the airship parameters before the ballast drop and, when a
    drop is still ahead, the CV altitude of the drop [m] and the parameters after it."""

    wind_u: float
    wind_w: float
    rear_swivel: float
    params: FloatArray
    drop_altitude: float | None = None
    params_after: FloatArray | None = None


@dataclass
class ProblemEvaluation:
    """S(A), I(A) and their exact derivatives at one A."""

    a: FloatArray
    ok: bool
    constraints: FloatArray          # S (scaled rows), (N_TERMINAL,)
    constraint_jacobian: FloatArray  # dS/dA
    cost: float
    cost_gradient: FloatArray
    final_state: FloatArray
    n_steps: int = 0
    message: str = ""
    #: the Gauss-Newton model of the cost's Hessian in A (None without derivatives):
    #: the state part of the running cost from the sensitivities along the path, the
    #: control part and G exactly
    hessian: FloatArray | None = None


class LandingProblem:
    """S(A), I(A) and their derivatives for one vehicle, set distance and settings."""

    def __init__(self, vehicle: VehicleConfig, degrees: tuple[int, int, int, int],
                 weights: CostWeights, touchdown: TouchdownConfig, x_target: float,
                 elevator_limit: float, swivel_rate: float, scheduled_time: float,
                 tol: float = 1e-9) -> None:
        self.weights, self.touchdown = weights, touchdown
        self.scheduled_time = float(scheduled_time)
        self.x_target = float(x_target)
        self.tol = tol
        self.max_steps = 5000
        #: grid spacing [s] of the Gauss-Newton model of the running cost's Hessian
        self.hessian_spacing = 2.0
        self.model = synthesis_model(vehicle, degrees)
        self._ta: dt.TaylorIntegrator | None = None
        m = self.model
        self._i_coeff = np.array([m.input_names.index(n)
                                  for n in coefficient_names(degrees)])
        self._i = {n: m.input_names.index(n) for n in m.input_names}
        self._gear = [(float(p[0]), float(p[1])) for p in vehicle.landing_gear.points]
        names = dyn.STATE_NAMES
        self._ix = {n: names.index(n) for n in ("u", "w", "q", "x_e", "z_e", "theta")}
        self.control_weights = np.array([0.0, weights.lever, weights.elevator
                                         / elevator_limit ** 2, weights.lever])
        self.rate_weights = np.array([weights.swivel_rate / swivel_rate ** 2,
                                      weights.lever_rate, 0.0, weights.lever_rate])
        self.scales = np.array([touchdown.distance_scale, touchdown.speed_scale,
                                touchdown.distance_scale, touchdown.speed_scale,
                                touchdown.pitch_scale])

    def _integrator(self, x: FloatArray, t: float, inputs: FloatArray,
                    params: FloatArray) -> dt.TaylorIntegrator:
        if self._ta is None:
            self._ta = dt.TaylorIntegrator(self.model, x, time=t, inputs=inputs,
                                           params=params, tol=self.tol)
        ta = self._ta
        ta.state, ta.time, ta.inputs, ta.params = x, t, inputs, params
        return ta

    def _rhs(self, ta: dt.TaylorIntegrator, x: FloatArray, t: float) -> FloatArray:
        """dx/dt and the running-cost integrand at (t, x), the integrator's inputs."""
        k = ta._kernel
        full = np.zeros(k.n_integrated)
        full[:k.n_states] = x
        out = np.zeros(k.n_integrated)
        k.module._rhs_float(full, t, ta._up, out)
        return out

    def _leg_inputs(self, layout: ProgramLayout, a: FloatArray, seg: int,
                    setting: PlanSetting, level: float) -> FloatArray:
        m = self.model
        u = np.zeros(m.n_inputs)
        start, end = layout.bounds(seg, float(a[layout.t_index]))
        u[self._i["seg_start"]] = start
        u[self._i["inv_len"]] = 1.0 / max(end - start, 1e-6)
        u[self._i_coeff] = a[layout.segment_indices(seg)]
        u[self._i["mu_rear_cmd"]] = setting.rear_swivel
        u[self._i["ug0"]], u[self._i["wg0"]] = setting.wind_u, setting.wind_w
        u[self._i["level_altitude"]] = level
        w = self.weights
        for n, v in zip(STATE_WEIGHTS, (w.pitch_rate, w.pitch, w.sink, w.acceleration,
                                         w.clearance, 1.0 / w.clearance_height,
                                         w.approach, 1.0 / w.approach_height),
                        strict=True):
            u[self._i[n]] = v
        return u

    def legs(self, layout: ProgramLayout, t: float, t_land: float) -> list[tuple[int, float,
                                                                                  float]]:
        """(segment, start, end) of the propagation legs from t to T."""
        out = []
        for s in layout.active:
            start, end = layout.bounds(s, t_land)
            lo, hi = max(start, t), end if s < layout.n_segments - 1 else t_land
            if hi > lo:
                out.append((s, lo, hi))
        return out

    def evaluate(self, layout: ProgramLayout, a: FloatArray, t: float, x0: FloatArray,
                 setting: PlanSetting, *, derivatives: bool = True) -> ProblemEvaluation:
        """S, I and their derivatives for program A from state x0 at time t."""
        m = self.model
        n_a = layout.size
        i_t = layout.t_index
        t_land = float(a[i_t])
        jac = np.zeros((m.n_states, n_a))
        cost, cost_grad = 0.0, np.zeros(n_a)
        hess = np.zeros((n_a, n_a))
        x = np.array(x0, dtype=float)
        n_steps = 0
        params = setting.params
        pending = setting.drop_altitude if setting.params_after is not None else None

        def failed(why: str) -> ProblemEvaluation:
            return ProblemEvaluation(a, False, np.full(N_TERMINAL, np.nan),
                                     np.zeros((N_TERMINAL, n_a)), math.inf, np.zeros(n_a),
                                     x, n_steps, why)

        legs = self.legs(layout, t, t_land)
        if not legs:
            return failed(f"no horizon left: T = {t_land:.3f} s at t = {t:.3f} s")
        ta: dt.TaylorIntegrator | None = None
        for seg, t_start, t_end in legs:
            last = seg == layout.n_segments - 1
            cols = np.concatenate([layout.segment_indices(s) for s in layout.active
                                   if s <= seg] + ([np.array([i_t])] if last else []))
            cols = np.unique(cols)
            t_now = t_start
            while True:
                level = pending if pending is not None else NO_LEVEL
                inputs = self._leg_inputs(layout, a, seg, setting, level)
                ta = self._integrator(x, t_now, inputs, params)
                if not derivatives:
                    res = ta.propagate_until(t_end, max_steps=self.max_steps)
                else:
                    p_seed = np.zeros((m.n_inputs + m.n_params, cols.size))
                    pos = {int(c): k for k, c in enumerate(cols)}
                    for k_in, j in zip(self._i_coeff, layout.segment_indices(seg),
                                       strict=True):
                        p_seed[k_in, pos[int(j)]] = 1.0
                    if last:
                        inv = inputs[self._i["inv_len"]]
                        p_seed[self._i["inv_len"], pos[i_t]] = -inv * inv
                    sens = dt.Sensitivity(state_seed=jac[:, cols], param_seed=p_seed)
                    n_grid = max(2, int(math.ceil((t_end - t_now) / self.hessian_spacing)))
                    grid = np.linspace(t_now, t_end, n_grid + 1)[1:]
                    res = ta.propagate_grid(grid, sensitivities=sens,
                                            max_steps=self.max_steps)
                    if res.grid_states is not None and res.grid_jacobians is not None:
                        done = grid <= res.time
                        times = np.concatenate([[t_now], grid[done]])
                        states = np.vstack([x[None, :], res.grid_states[done]])
                        jacs = np.concatenate([jac[None, :, cols],
                                               res.grid_jacobians[done]])
                        r_path = self._path_residuals(times, states, jacs)
                        hess[np.ix_(cols, cols)] += r_path.T @ r_path
                n_steps += res.n_steps
                dropped = res.outcome is dt.Outcome.TERMINAL_EVENT and pending is not None
                if not (res.outcome is dt.Outcome.TIME_LIMIT or dropped):
                    return failed(f"planning propagation ended {res.outcome.name} at "
                                  f"t = {res.time:.3f} s")
                x = res.state
                cost += float(res.cost[0])
                if derivatives:
                    assert res.jacobian is not None and res.cost_jacobian is not None
                    jac[:, cols] = res.jacobian
                    cost_grad[cols] += res.cost_jacobian[0]
                if not dropped:
                    break
                # the ballast drop (eq. 7): the parameters step, the seeds carry the event
                assert setting.params_after is not None
                pending, params, t_now = None, setting.params_after, res.time
                if derivatives:
                    assert res.event_time_gradient is not None
                    ta.inputs = self._leg_inputs(layout, a, seg, setting, NO_LEVEL)
                    ta.params = params
                    f_after = self._rhs(ta, x, t_now)
                    dtau = res.event_time_gradient
                    jac[:, cols] -= np.outer(f_after[:m.n_states], dtau)
                    cost_grad[cols] -= f_after[m.n_states] * dtau
        assert ta is not None
        if derivatives:
            f_end = self._rhs(ta, x, t_land)
            jac[:, i_t] += f_end[:m.n_states]
            cost_grad[i_t] += f_end[m.n_states]
        s_vec, g_s = self.terminal(x)
        w = self.weights
        iq = self._ix["q"]
        control, c_grad, c_hess = layout.control_cost(a, self.control_weights,
                                                      self.rate_weights)
        g_q = jac[iq] * math.sqrt(w.terminal_pitch_rate)
        r_q = math.sqrt(w.terminal_pitch_rate) * x[iq]
        late = t_land - self.scheduled_time
        total = cost + control + 0.5 * w.schedule * late * late + 0.5 * r_q * r_q
        grad = cost_grad + c_grad + r_q * g_q
        grad[i_t] += w.schedule * late
        hess += c_hess + np.outer(g_q, g_q)
        hess[i_t, i_t] += w.schedule
        js = g_s @ jac
        ok = bool(np.all(np.isfinite(s_vec)) and math.isfinite(total))
        return ProblemEvaluation(a, ok, s_vec, js, total, grad, x, n_steps,
                                 hessian=hess if derivatives else None)

    def _path_residuals(self, times: FloatArray, states: FloatArray, jacs: FloatArray
                        ) -> FloatArray:
        """Rows r_k of the Gauss-Newton model of the state part of the running cost on
        one leg, sum_k r_k r_k^T ~ its Hessian in A: at each grid time t_k (from the
        second) the derivatives in A of sqrt(w dt_k) q, theta, dh/dt, of
        sqrt(w_c dt_k / (1 + exp(h_j / h_c))) for each gear point, of the approach term's
        square root, and of sqrt(w_a dt_k) du/dt, dw/dt by differences of the
        sensitivities between grid times (the grid: ``hessian_spacing``).
        ``jacs`` (n, n_states, n_cols): dx(t_k)/dA."""
        w = self.weights
        ix = self._ix
        dt_k = np.diff(times)
        if dt_k.size == 0:
            return np.zeros((0, jacs.shape[2]))
        x, j = states[1:], jacs[1:]
        th, u, ww = x[:, ix["theta"]], x[:, ix["u"]], x[:, ix["w"]]
        s, c = np.sin(th), np.cos(th)
        root = np.sqrt(dt_k)[:, None]
        j_th, j_u, j_w = j[:, ix["theta"]], j[:, ix["u"]], j[:, ix["w"]]
        rows = [math.sqrt(w.pitch_rate) * root * j[:, ix["q"]],
                math.sqrt(w.pitch) * root * j_th,
                math.sqrt(w.sink) * root * (s[:, None] * j_u - c[:, None] * j_w
                                            + (u * c + ww * s)[:, None] * j_th)]
        if w.clearance > 0.0:
            for xk, zk in self._gear:
                h = -x[:, ix["z_e"]] + xk * s - zk * c
                dh = -j[:, ix["z_e"]] + (xk * c + zk * s)[:, None] * j_th
                sigma = 1.0 / (1.0 + np.exp(np.minimum(h / w.clearance_height, 700.0)))
                r = math.sqrt(w.clearance) * np.sqrt(dt_k * sigma)
                rows.append((-(1.0 - sigma) * r / (2.0 * w.clearance_height))[:, None] * dh)
        if w.approach > 0.0:
            near = np.zeros(dt_k.size)
            d_near = np.zeros((dt_k.size, j.shape[2]))
            for xk, zk in self._gear:
                h = -x[:, ix["z_e"]] + xk * s - zk * c
                dh = -j[:, ix["z_e"]] + (xk * c + zk * s)[:, None] * j_th
                e = 1.0 / (1.0 + np.exp(np.minimum(h / w.approach_height, 700.0)))
                near += e
                d_near -= (e * (1.0 - e) / w.approach_height)[:, None] * dh
            v = u * c + ww * s
            dv = c[:, None] * j_u + s[:, None] * j_w + (-u * s + ww * c)[:, None] * j_th
            root_near = np.sqrt(near)
            rows.append(math.sqrt(w.approach) * root * (root_near[:, None] * dv
                        + (0.5 * v / root_near)[:, None] * d_near))
        if w.acceleration > 0.0:
            inv = (math.sqrt(w.acceleration) / np.sqrt(dt_k))[:, None]
            rows.append(inv * (j_u - jacs[:-1, ix["u"]]))
            rows.append(inv * (j_w - jacs[:-1, ix["w"]]))
        return np.vstack(rows)

    def gear_height(self, x: FloatArray) -> tuple[float, FloatArray, float, FloatArray]:
        """The lowest gear point's height above the field [m] and its rate of change
        [m/s] (up positive: the CV's climb rate plus the pitch rate's part at the point),
        each with its gradient in x."""
        iu, iw, iq, iz, ith = (self._ix[n] for n in ("u", "w", "q", "z_e", "theta"))
        u, w, q, th = x[iu], x[iw], x[iq], x[ith]
        s, c = math.sin(th), math.cos(th)
        best: tuple[float, FloatArray, float, FloatArray] | None = None
        for xk, zk in self._gear:
            h = -x[iz] + xk * s - zk * c
            if best is None or h < best[0]:
                arm = xk * c + zk * s
                g = np.zeros(x.size)
                g[iz], g[ith] = -1.0, arm
                rate = u * s - w * c + arm * q
                g_rate = np.zeros(x.size)
                g_rate[iu], g_rate[iw], g_rate[iq] = s, -c, arm
                g_rate[ith] = u * c + w * s + (-xk * s + zk * c) * q
                best = (h, g, rate, g_rate)
        assert best is not None
        return best

    def terminal(self, x: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The scaled rows of S at the terminal state x and their gradients in x."""
        iu, iw, ix, ith = (self._ix[n] for n in ("u", "w", "x_e", "theta"))
        u, w, th = x[iu], x[iw], x[ith]
        s, c = math.sin(th), math.cos(th)
        h, g_h, rate, g_rate = self.gear_height(x)
        g = np.zeros((N_TERMINAL, x.size))
        g[0] = g_h
        g[1] = g_rate                                             # dh_gear/dt
        g[2, ix] = 1.0
        g[3, iu], g[3, iw], g[3, ith] = c, s, -u * s + w * c      # dx_E/dt
        g[4, ith] = 1.0
        raw = np.array([h, rate + self.touchdown.sink_rate, x[ix] - self.x_target,
                        u * c + w * s, th])
        return raw / self.scales, g / self.scales[:, None]

    def predicted_path(self, layout: ProgramLayout, a: FloatArray, t: float, x0: FloatArray,
                       setting: PlanSetting, spacing: float = 2.0) -> FloatArray:
        """Rows (t [s], x_E [m], CV altitude [m]) of the path A predicts, about every
        ``spacing`` seconds, through the same legs and ballast drop as :meth:`evaluate`."""
        t_land = float(a[layout.t_index])
        x = np.array(x0, dtype=float)
        ix, iz = self._ix["x_e"], self._ix["z_e"]
        rows = [(t, x[ix], -x[iz])]
        params = setting.params
        pending = setting.drop_altitude if setting.params_after is not None else None
        for seg, t_start, t_end in self.legs(layout, t, t_land):
            t_now = t_start
            while t_now < t_end:
                level = pending if pending is not None else NO_LEVEL
                ta = self._integrator(x, t_now, self._leg_inputs(layout, a, seg, setting,
                                                                 level), params)
                n = max(2, int(math.ceil((t_end - t_now) / spacing)) + 1)
                grid = np.linspace(t_now, t_end, n)[1:]
                res = ta.propagate_grid(grid, max_steps=self.max_steps)
                assert res.grid_states is not None
                done = grid <= res.time
                rows.extend((tg, g[ix], -g[iz]) for tg, g in
                            zip(grid[done], res.grid_states[done], strict=True))
                x, t_now = res.state, res.time
                if res.outcome is dt.Outcome.TERMINAL_EVENT and pending is not None \
                        and setting.params_after is not None:
                    pending, params = None, setting.params_after
                elif res.outcome is not dt.Outcome.TIME_LIMIT:
                    return np.array(rows)
        return np.array(rows)
