"""The landing problem in the image field: S(A) = 0 (eq. 12), I(A) (eq. 6), dI/dA.

Program control (eq. 10). Over the remaining horizon the commands of the side
swivel mu, the side thrust lever, the elevator and the rear thrust lever are
polynomials in the normalised time to go sigma = (T - t) / t_ref,

    u_c(t, A_c) = sum_j a_cj sigma^j,    c in {mu, lever, elevator, rear_lever},

an analytic family whose spectrum U(k, A) (eq. 10) the engine derives from
the same expression. The synthesis model is the airship model (eq. 4) with
these programs in place of its command inputs, so the program drives the real
actuator dynamics (rate-limited swivel servo, engine lag, saturations at
events): whatever the program asks, the predicted path is what the rate-limited
actuators can do.

Terminal state (eq. 11). One propagation of the spectral model (eq. 9) over
the horizon, split at a ballast drop into segments joined by eq. 7 (state
continuous, mass properties stepped; a drop by altitude at an event of the
propagation), gives x(T; A) and, by forward-mode derivatives carried on the
spectra, dx(T)/dA exactly.

Terminal conditions (eq. 12), hard:
    h_gear(T) = -d_aim          lowest gear point on (just below) the ground
    dh/dt(T) = -v_touchdown     vertical speed near zero (a small sink so the
                                 closed loop does not hover above the ground)
    x_E(T) = x_target           at the set distance
    theta(T) = 0                level on the ground (optional: it needs a pitch control)
    dx_E/dt(T) = 0              no ground speed (optional: else a soft term of G)
Cost (eq. 6): I = G + integral of Phi, with Phi the weighted squares of the
levers, the elevator, the swivel rate, q, the sink rate, the accelerations and
any command's excess over its limit (:class:`SynthesisWeights`), integrated
spectrally (eq. 3: a quadrature state), and the terminal part
    G = 1/2 (w_q q^2 [+ w_vg (dx_E/dt)^2 when the ground speed is soft]) at T.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from airship_dt_control import dt
from airship_sim import dynamics as dyn
from airship_sim.config import quantity
from airship_sim.vehicle import VehicleConfig

__all__ = ["LandingProblem", "ProblemEvaluation", "ProgramLayout", "SynthesisWeights"]

FloatArray = NDArray[np.float64]
CHANNELS = ("mu", "lever", "elevator", "rear_lever")
#: terminal conditions S(A) = 0 (eq. 12): gear height, vertical speed, distance, pitch
N_TERMINAL = 4
#: level_altitude that disarms the ballast-drop event [m] (far below the ground)
NO_LEVEL = -1.0e4


@dataclass(frozen=True)
class ProgramLayout:
    """Polynomial degrees of the command programs and the time scale.

    Channels: side swivel mu [rad], side lever [1], elevator [rad] and the rear
    engine's lever [1] (its swivel held down: thrust up, for pitch trim in the
    hover, as the NT lands).

    ``t_ref`` [s] normalises the time to go; ``degrees`` per channel
    (mu, lever, elevator, rear lever); a degree of -1 fixes the channel at 0
    (the paper's variants with the elevator fixed). One polynomial per channel spans the
    segments of the horizon (a ballast drop included); the paper's programs
    per segment, u_i(tau, A_i), with an offset per channel after a drop were
    tried and converged to poorer programs (the offsets trade freely with the
    polynomials).
    """

    degrees: tuple[int, ...] = (2, 2, 1, 1)
    t_ref: float = 60.0

    def __post_init__(self) -> None:
        if len(self.degrees) != len(CHANNELS) or any(
                not isinstance(d, int) or d < -1 for d in self.degrees):
            raise ValueError(f"degrees must be {len(CHANNELS)} integers >= -1 (one per "
                             f"channel {CHANNELS}), got {self.degrees!r}")
        if self.degrees[0] < 0:
            raise ValueError("the side swivel mu cannot be fixed (degree -1): it carries "
                             "the thrust vector of every variant")
        if not (math.isfinite(self.t_ref) and self.t_ref > 0.0):
            raise ValueError(f"t_ref must be finite and > 0 s, got {self.t_ref!r}")

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(f"a_{c}_{j}" for c, deg in zip(CHANNELS, self.degrees, strict=True)
                     for j in range(deg + 1))

    @property
    def size(self) -> int:
        return len(self.names)

    def slices(self) -> dict[str, slice]:
        """The polynomial coefficients of each channel in A."""
        out: dict[str, slice] = {}
        start = 0
        for c, deg in zip(CHANNELS, self.degrees, strict=True):
            out[c] = slice(start, start + deg + 1)
            start += deg + 1
        return out

    def evaluate(self, a: FloatArray, t: float, t_land: float) -> dict[str, float]:
        """The program's commands at time t (floats): mu [rad], lever [1],
        elevator [rad], rear lever [1]. After t_land they stay those at t_land."""
        sigma = max(t_land - t, 0.0) / self.t_ref
        return {c: float(np.polynomial.polynomial.polyval(sigma, a[s])) if s.stop > s.start
                else 0.0 for c, s in self.slices().items()}

    def rates(self, a: FloatArray, t: float, t_land: float) -> dict[str, float]:
        """d/dt of the commands at time t (sigma decreases at 1/t_ref)."""
        sigma = (t_land - t) / self.t_ref
        out = {}
        for c, s in self.slices().items():
            if s.stop - s.start < 2:
                out[c] = 0.0
                continue
            der = np.polynomial.polynomial.polyder(a[s])
            out[c] = -float(np.polynomial.polynomial.polyval(sigma, der)) / self.t_ref
        return out


@dataclass(frozen=True)
class SynthesisWeights:
    """Weights of the cost (eq. 6) and the touchdown sink target.

    Running cost Phi (per second): ``lever`` (side and rear lever)^2, ``elevator`` (de/de_max)^2,
    ``swivel_rate`` (dmu/dt / rate_max)^2, ``pitch_rate`` q^2 [s^2/rad^2],
    ``pitch`` theta^2 [1/rad^2] (level attitude all along, not only at T),
    ``sink`` (dh/dt)^2 [s^2/m^2] (its minimum over a fixed descent is a steady
    descent), ``acceleration`` (du/dt^2 + dw/dt^2) [s^4/m^2] (smooth
    deceleration), ``limits`` the squared excess of a command over its limit
    (keeps the program inside the actuator limits, where S(A) is smooth).
    Terminal part G: ``terminal_*`` times the squared ground speed and pitch
    rate at T. The weights are runtime inputs of the synthesis model:
    retuning them needs no recompilation.
    """

    lever: float = quantity("1", ge=0.0, default=1e-2)
    elevator: float = quantity("1", ge=0.0, default=1.0)
    swivel_rate: float = quantity("1", ge=0.0, default=1e-1)
    pitch_rate: float = quantity("1", ge=0.0, default=100.0)      # [s^2/rad^2]
    pitch: float = quantity("1", ge=0.0, default=0.0)             # [1/rad^2]
    sink: float = quantity("1", ge=0.0, default=1.0)              # [s^2/m^2]
    acceleration: float = quantity("1", ge=0.0, default=100.0)    # [s^4/m^2]
    limits: float = quantity("1", ge=0.0, default=100.0)
    terminal_ground_speed: float = quantity("1", ge=0.0, default=50.0)
    terminal_pitch_rate: float = quantity("1", ge=0.0, default=2000.0)
    #: the v_touchdown of S(A) = 0 [m/s]
    touchdown_sink_rate: float = quantity("m/s", ge=0.0, le=1.0, default=0.05)
    #: the gear aims this far below the ground at T [m], so that the contact comes
    #: (about depth / v_touchdown seconds) before T rather than a near miss after it
    touchdown_aim_depth: float = quantity("m", ge=0.0, le=1.0, default=0.1)

    def running_inputs(self) -> dict[str, float]:
        """The running-cost weights as the synthesis model's inputs."""
        return {"w_lever": self.lever, "w_elevator": self.elevator,
                "w_swivel_rate": self.swivel_rate, "w_pitch_rate": self.pitch_rate,
                "w_pitch": self.pitch,
                "w_sink": self.sink, "w_acceleration": self.acceleration,
                "w_limits": self.limits}


@dataclass
class ProblemEvaluation:
    """S(A), I(A) and their exact derivatives at one A."""

    a: FloatArray
    ok: bool
    constraints: FloatArray          # S, (N_TERMINAL,)
    constraint_jacobian: FloatArray  # dS/dA, (N_TERMINAL, n)
    cost: float                      # I
    cost_gradient: FloatArray        # dI/dA
    gn_hessian: FloatArray           # Gauss-Newton part of d2I/dA2 (terminal terms)
    final_state: FloatArray
    n_steps: int = 0
    message: str = ""


#: a leg of a planning propagation: (start [s], end [s], airship parameters)
Leg = tuple[float, float, FloatArray]


def _legs(segments: Sequence[tuple[float, FloatArray]], t_land: float) -> list[Leg]:
    """The legs of the horizon from the segments' (start, parameters), the last to t_land."""
    bounds = [seg[0] for seg in segments[1:]] + [t_land]
    return [(t_s, t_e, prm) for (t_s, prm), t_e in zip(segments, bounds, strict=True)]


def _split_at_drop(legs: list[Leg], k: int, t_drop: float, params_after: FloatArray) -> None:
    """The leg before index k ended at a ballast drop at t_drop: the rest of it, and
    every later leg, fly with the parameters after the drop."""
    t_end = legs[k - 1][1]
    legs.insert(k, (t_drop, t_end, params_after))
    legs[k + 1:] = [(ts, te, params_after) for ts, te, _ in legs[k + 1:]]


_MODEL_CACHE: dict[tuple[Any, ...], tuple[dt.Model, tuple[str, ...]]] = {}



_WEIGHT_INPUTS = tuple(SynthesisWeights().running_inputs())
#: the airship model's analytic 1-cosine gust: in the plan, the measured gust decaying
#: to the mean wind (DTLandingController.fixed_inputs)
_GUST_INPUTS = ("gust_t0", "gust_duration", "gust_omega", "gust_u", "gust_w")


def synthesis_model(vehicle: VehicleConfig, layout: ProgramLayout, gust_slot: bool = True
                    ) -> tuple[dt.Model, tuple[str, ...]]:
    """The airship model driven by the program controls, with the running cost.

    Inputs: the landing time T, the program coefficients A, the rear engine
    commands, the mean wind (earth axes) and the running-cost weights.
    Parameters: the airship's. Built once per (vehicle structure, layout).
    """
    base = dyn.build_airship_model(vehicle, touchdown_event=False)
    key = (base.param_names, layout.degrees, gust_slot)  # t_ref is an input (1 / t_ref)
    if key in _MODEL_CACHE:
        return _MODEL_CACHE[key]
    slices = layout.slices()
    names = layout.names
    gusts = _GUST_INPUTS if gust_slot else ()
    inputs = ("t_land", "inv_t_ref", *names, "mu_rear_cmd", "ug0", "wg0", "level_altitude",
              "k_pitch", "k_pitch_rate", *gusts, *_WEIGHT_INPUTS)
    base_inputs = base.input_names

    def program(u: dt.Vars, c: str, sigma: Any) -> Any:
        coeffs = [u[n] for n in names[slices[c]]]
        if not coeffs:
            return 0.0 * sigma  # a fixed channel
        acc = coeffs[-1]
        for a in reversed(coeffs[:-1]):
            acc = acc * sigma + a
        return acc

    def program_rate(u: dt.Vars, c: str, sigma: Any) -> Any:
        coeffs = [u[n] for n in names[slices[c]]]
        if len(coeffs) <= 1:
            return 0.0 * sigma
        acc = coeffs[-1] * (len(coeffs) - 1)
        for j in range(len(coeffs) - 2, 0, -1):
            acc = acc * sigma + coeffs[j] * j
        return -acc * u.inv_t_ref

    def commands(t: Any, x: dt.Vars, u: dt.Vars) -> dict[str, Any]:
        sigma = (u.t_land - t) * u.inv_t_ref
        # the pitch stabiliser: the rear engine (swivelled down, aft of the CV) adds
        # k_pitch theta + k_pitch_rate q to its program (nose up -> more thrust up at the
        # tail), the same law the controller applies (pitch_stabiliser_gains)
        return {"mu_side_cmd": program(u, "mu", sigma),
                "lever_side_cmd": program(u, "lever", sigma),
                "elevator": program(u, "elevator", sigma),
                "mu_rear_cmd": u.mu_rear_cmd,
                "lever_rear_cmd": (program(u, "rear_lever", sigma) + u.k_pitch * x.theta
                                   + u.k_pitch_rate * x.q),
                "ug0": u.ug0, "ug1": 0.0, "wg0": u.wg0, "wg1": 0.0, "t_ref": 0.0,
                **{g: u[g] for g in gusts},
                "sigma": sigma}

    def rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> Sequence[Any]:
        cmd = commands(t, x, u)
        # inputs the program does not set (e.g. disturbance inputs) are zero in the plan
        ub = dt.Vars(base_inputs, [cmd.get(n, 0.0) for n in base_inputs])
        return base.rhs(t, x, ub, p)

    def excess_squared(value: Any) -> Any:
        return dt.where(value, value * value, 0.0)

    def cost(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> Sequence[Any]:
        cmd = commands(t, x, u)
        # the same rhs nodes as the dynamics (merged in the graph): accelerations
        f = rhs(t, x, u, p)
        du, dw, hdot = f[0], f[1], -f[4]
        mu, lever, rear = cmd["mu_side_cmd"], cmd["lever_side_cmd"], cmd["lever_rear_cmd"]
        el = cmd["elevator"] / p.elevator_limit
        rate = program_rate(u, "mu", cmd["sigma"]) / p.swivel_rate_limit
        over = (excess_squared(mu - p.side_mu_max) + excess_squared(p.side_mu_min - mu)
                + excess_squared(lever - p.thrust_max) + excess_squared(p.thrust_min - lever)
                + excess_squared(rear - p.thrust_max) + excess_squared(p.thrust_min - rear)
                + excess_squared(el - 1.0) + excess_squared(-1.0 - el))
        return [u.w_lever * (lever * lever + rear * rear) + u.w_elevator * el * el
                + u.w_swivel_rate * rate * rate + u.w_pitch_rate * x.q * x.q
                + u.w_pitch * x.theta * x.theta
                + u.w_sink * hdot * hdot + u.w_acceleration * (du * du + dw * dw)
                + u.w_limits * over]

    # the ballast drop by altitude: the CV descending through level_altitude ends
    # the segment (eq. 7), located on the series like any event
    level = dt.Event("level", lambda t, x, u, p: -x.z_e - u.level_altitude,
                     direction=-1, terminal=True)
    model = dt.Model(rhs, base.state_names, inputs, base.param_names, cost=cost,
                     events=(level,), name="airship_landing_synthesis")
    _MODEL_CACHE[key] = (model, names)
    return model, names


class LandingProblem:
    """Evaluate the landing problem of one control cycle for a given A.

    Parameters
    ----------
    vehicle:
        The vehicle data.
    layout, weights:
        Program family and cost weights.
    x_target:
        Along-track set distance of the CV [m].
    tol:
        Tolerance of the planning propagations.
    """

    def __init__(self, vehicle: VehicleConfig, layout: ProgramLayout,
                 weights: SynthesisWeights, x_target: float, tol: float = 1e-9,
                 hard_ground_speed: bool = True, level_pitch: bool = True,
                 gust_slot: bool = True) -> None:
        self.vehicle = vehicle
        #: ground speed zero at touchdown as a terminal condition (else a soft term of G)
        self.hard_ground_speed = hard_ground_speed
        #: pitch level at touchdown as a terminal condition (without a pitch control,
        #: elevator and rear engine fixed, the pitch is left free)
        self.level_pitch = level_pitch
        self.layout = layout
        self.weights = weights
        self.x_target = float(x_target)
        self.tol = tol
        #: a planning propagation that needs more steps than this has met a
        #: program the ship cannot fly sensibly (e.g. reversed flow): it fails fast
        self.max_steps = 5000
        self.model, self.coeff_names = synthesis_model(vehicle, layout, gust_slot)
        self._ta: dt.TaylorIntegrator | None = None
        self._i_coeff = [self.model.input_names.index(n) for n in self.coeff_names]
        n_gear = len(vehicle.landing_gear.points)
        self._gear = [(float(vehicle.landing_gear.points[k][0]),
                       float(vehicle.landing_gear.points[k][1])) for k in range(n_gear)]

    def _inputs(self, a: FloatArray, t_land: float, fixed_inputs: dict[str, float]
                ) -> FloatArray:
        """The synthesis model's input vector for program A and touchdown time t_land."""
        m = self.model
        inputs = np.zeros(m.n_inputs)
        inputs[m.input_names.index("t_land")] = t_land
        inputs[m.input_names.index("inv_t_ref")] = 1.0 / self.layout.t_ref
        inputs[np.asarray(self._i_coeff)] = a
        for k, v in {**self.weights.running_inputs(), **fixed_inputs}.items():
            inputs[m.input_names.index(k)] = v
        return inputs

    def _integrator(self, x: FloatArray, t: float, inputs: FloatArray,
                    params: FloatArray) -> dt.TaylorIntegrator:
        """The planning integrator (one, reused), set to (t, x) with inputs and params."""
        if self._ta is None:
            self._ta = dt.TaylorIntegrator(self.model, x, time=t, inputs=inputs,
                                           params=params, tol=self.tol)
        ta = self._ta
        ta.state, ta.time, ta.inputs, ta.params = x, t, inputs, params
        return ta

    def predicted_path(self, a: FloatArray, t0: float, x0: FloatArray, t_land: float,
                       segments: Sequence[tuple[float, FloatArray]],
                       fixed_inputs: dict[str, float], *,
                       drop_at_altitude: tuple[float, FloatArray] | None = None,
                       spacing: float = 2.0) -> FloatArray:
        """The path program A predicts from (t0, x0) to t_land, without derivatives:
        rows (t [s], x_E [m], altitude of the CV [m]) about every ``spacing`` seconds,
        through the same segments and ballast drop as :meth:`evaluate`; it ends early
        where a planning propagation fails."""
        m = self.model
        inputs = self._inputs(a, t_land, fixed_inputs)
        i_level = m.input_names.index("level_altitude")
        ix, iz = m.state_names.index("x_e"), m.state_names.index("z_e")
        pending = drop_at_altitude
        legs = _legs(segments, t_land)
        x = np.array(x0, dtype=float)
        rows: list[tuple[float, float, float]] = [(t0, x[ix], -x[iz])]
        k_leg = 0
        while k_leg < len(legs):
            t_start, t_end, params = legs[k_leg]
            k_leg += 1
            if t_end <= t_start:
                continue
            inputs[i_level] = NO_LEVEL if pending is None else pending[0]
            ta = self._integrator(x, t_start, inputs, params)
            n = max(2, int(math.ceil((t_end - t_start) / spacing)) + 1)
            grid = np.linspace(t_start, t_end, n)[1:]
            res = ta.propagate_grid(grid, max_steps=self.max_steps)
            assert res.grid_states is not None
            done = grid <= res.time
            rows.extend((t, g[ix], -g[iz]) for t, g in zip(grid[done], res.grid_states[done],
                                                          strict=True))
            x = res.state
            if res.outcome is dt.Outcome.TERMINAL_EVENT and pending is not None:
                _split_at_drop(legs, k_leg, res.time, pending[1])
                pending = None
            elif res.outcome is not dt.Outcome.TIME_LIMIT:
                break
        return np.array(rows)

    @staticmethod
    def _derivatives(ta: dt.TaylorIntegrator, x: FloatArray, t: float) -> FloatArray:
        """dx/dt and the running-cost integrand at (t, x) with the integrator's
        current inputs and parameters (the compiled right-hand side)."""
        k = ta._kernel
        full = np.zeros(k.n_integrated)
        full[:k.n_states] = x
        out = np.zeros(k.n_integrated)
        k.module._rhs_float(full, t, ta._up, out)
        return out

    @property
    def n_terminal(self) -> int:
        """The number of terminal conditions in S(A)."""
        return N_TERMINAL + int(self.hard_ground_speed) - int(not self.level_pitch)

    # -- geometry of the terminal conditions ------------------------------------------
    def gear_height(self, x: FloatArray) -> tuple[float, FloatArray]:
        """Lowest gear point's height above the field [m] and its gradient in the state."""
        names = self.model.state_names
        iz, ith = names.index("z_e"), names.index("theta")
        s, c = math.sin(x[ith]), math.cos(x[ith])
        best = None
        for xk, zk in self._gear:
            h = -x[iz] + xk * s - zk * c
            if best is None or h < best[0]:
                grad = np.zeros(x.size)
                grad[iz] = -1.0
                grad[ith] = xk * c + zk * s
                best = (h, grad)
        assert best is not None
        return best

    def kinematics(self, x: FloatArray) -> tuple[float, FloatArray, float, FloatArray]:
        """Vertical speed dh/dt and ground speed dx_E/dt, with gradients."""
        names = self.model.state_names
        iu, iw, ith = names.index("u"), names.index("w"), names.index("theta")
        u, w, th = x[iu], x[iw], x[ith]
        s, c = math.sin(th), math.cos(th)
        hdot = u * s - w * c
        g_h = np.zeros(x.size)
        g_h[iu], g_h[iw], g_h[ith] = s, -c, u * c + w * s
        vg = u * c + w * s
        g_v = np.zeros(x.size)
        g_v[iu], g_v[iw], g_v[ith] = c, s, -u * s + w * c
        return hdot, g_h, vg, g_v

    # -- one evaluation ------------------------------------------------------------------
    def evaluate(self, a: FloatArray, t0: float, x0: FloatArray, t_land: float,
                 segments: Sequence[tuple[float, FloatArray]], fixed_inputs: dict[str, float],
                 *, drop_at_altitude: tuple[float, FloatArray] | None = None
                 ) -> ProblemEvaluation:
        """S, I and derivatives for program A from state x0 at t0 to t_land.

        ``segments``: (start time, parameter vector) of each segment of the
        horizon, the first starting at t0 (eq. 7: the state is continuous across
        boundaries, the parameters step), e.g. before and after a ballast drop
        by time. ``drop_at_altitude``: (altitude of the CV [m],
        parameters after) of a ballast drop when the CV descends through that
        altitude: a segment boundary at an event whose time moves with A, so the
        seeds of the next segment carry the move (dx/dA - f+ dtau/dA, and
        -Phi+ dtau/dA for the cost).
        """
        m = self.model
        n_a = self.layout.size
        i_coeff = np.asarray(self._i_coeff)
        inputs = self._inputs(a, t_land, fixed_inputs)
        i_level = m.input_names.index("level_altitude")
        n_u, n_p = m.n_inputs, m.n_params
        state_seed = np.zeros((m.n_states, n_a))
        param_seed = np.zeros((n_u + n_p, n_a))
        param_seed[i_coeff, np.arange(n_a)] = 1.0
        cost = 0.0
        cost_grad = np.zeros(n_a)
        x = np.array(x0, dtype=float)
        n_steps = 0
        pending = drop_at_altitude
        legs = _legs(segments, t_land)

        def failed(why: str) -> ProblemEvaluation:
            return ProblemEvaluation(a=a, ok=False, constraints=np.full(self.n_terminal, np.nan),
                                     constraint_jacobian=np.zeros((self.n_terminal, n_a)),
                                     cost=math.inf, cost_gradient=np.zeros(n_a),
                                     gn_hessian=np.zeros((n_a, n_a)), final_state=x,
                                     n_steps=n_steps, message=why)

        k_leg = 0
        while k_leg < len(legs):
            t_start, t_end, params = legs[k_leg]
            k_leg += 1
            if t_end <= t_start:
                continue
            inputs[i_level] = NO_LEVEL if pending is None else pending[0]
            ta = self._integrator(x, t_start, inputs, params)
            sens = dt.Sensitivity(state_seed=state_seed, param_seed=param_seed)
            res = ta.propagate_until(t_end, sensitivities=sens, max_steps=self.max_steps)
            n_steps += res.n_steps
            dropped = res.outcome is dt.Outcome.TERMINAL_EVENT and pending is not None
            if not (res.outcome is dt.Outcome.TIME_LIMIT or dropped) or res.jacobian is None:
                return failed(f"planning propagation ended {res.outcome.name}")
            x = res.state
            state_seed = res.jacobian
            cost += float(res.cost[0])
            assert res.cost_jacobian is not None
            cost_grad += res.cost_jacobian[0]
            if dropped:
                assert pending is not None and res.event_time_gradient is not None
                t_drop, params_after = res.time, pending[1]
                pending = None
                inputs[i_level] = NO_LEVEL
                ta.inputs = inputs
                ta.params = params_after
                f_after = self._derivatives(ta, x, t_drop)
                dtau = res.event_time_gradient
                state_seed = state_seed - np.outer(f_after[:m.n_states], dtau)
                cost_grad -= f_after[m.n_states] * dtau
                _split_at_drop(legs, k_leg, t_drop, params_after)
        jx = state_seed  # dx(T)/dA
        h, g_h = self.gear_height(x)
        hdot, g_hdot, vg, g_vg = self.kinematics(x)
        ix, ith, iq = (m.state_names.index(n) for n in ("x_e", "theta", "q"))
        s_vec = np.array([h + self.weights.touchdown_aim_depth,
                          hdot + self.weights.touchdown_sink_rate, x[ix] - self.x_target,
                          x[ith]])
        g_x = np.zeros(x.size)
        g_x[ix] = 1.0
        g_th = np.zeros(x.size)
        g_th[ith] = 1.0
        js = np.vstack([g_h @ jx, g_hdot @ jx, g_x @ jx, g_th @ jx])
        if not self.level_pitch:
            s_vec, js = s_vec[:3], js[:3]
        # terminal soft part G (Gauss-Newton)
        w = self.weights
        e_q = np.zeros(x.size)
        e_q[iq] = 1.0
        r = np.array([math.sqrt(w.terminal_pitch_rate) * x[iq]])
        jr = math.sqrt(w.terminal_pitch_rate) * (e_q @ jx)[None, :]
        if self.hard_ground_speed:
            s_vec = np.append(s_vec, vg)
            js = np.vstack([js, g_vg @ jx])
        else:
            r = np.append(r, math.sqrt(w.terminal_ground_speed) * vg)
            jr = np.vstack([jr, math.sqrt(w.terminal_ground_speed) * (g_vg @ jx)])
        cost_total = cost + 0.5 * float(r @ r)
        return ProblemEvaluation(
            a=a, ok=bool(np.all(np.isfinite(s_vec)) and math.isfinite(cost_total)),
            constraints=s_vec, constraint_jacobian=js, cost=cost_total,
            cost_gradient=cost_grad + jr.T @ r, gn_hessian=jr.T @ jr, final_state=x,
            n_steps=n_steps)

