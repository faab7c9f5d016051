"""Tick-driven airship simulation without ROS, and the offline closed-loop API.

:class:`AirshipSimulator` advances the longitudinal model of :mod:`airship_sim.dynamics`
(the paper's eq. 4) from control tick to control tick: the actuator commands are held
over the tick (zero-order hold), the wind is the tick's linear-in-time segment of
:class:`~airship_sim.wind.WindModel` (inputs ug0, ug1, wg0, wg1, t_ref), and inside the
tick the chosen integrator runs:

* ``"dt"``: the DT engine (:class:`airship_dt_control.dt.TaylorIntegrator`, adaptive
  order and step, switches and the touchdown event located on the series);
* ``"rk4"``: fixed-step classical RK4 on the compiled rhs of the same graph;
* ``"dop853"``: scipy DOP853 on the same rhs (:mod:`airship_sim.comparators`).

Segment boundaries (eq. 7) inside a tick: the ballast drop, at a configured time or when
the CV descends through a configured altitude (located on the step's Taylor polynomial
with the DT integrator, as an event of the method for RK4 and DOP853), changes mass, CG
and inertia (:func:`~airship_sim.vehicle.ballast_drop`) and the parameter vector, with
the state (velocities included) continuous. Touchdown, the lowest gear point reaching
the ground (:func:`~airship_sim.dynamics.lowest_gear_height`), is terminal.

Frames and units as :mod:`airship_sim.dynamics` (earth x along track, z down; body FRD
at the CV; SI, angles in rad). One model (one compiled kernel) per process serves every
scenario: everything that varies is an input or a parameter.
"""

from __future__ import annotations

import abc
import math
import time as _time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from airship_dt_control import dt

from . import comparators
from .dynamics import (
    INPUT_NAMES,
    STATE_NAMES,
    build_airship_model,
    pack_parameters,
    parameter_names,
)
from .scenario import Scenario
from .vehicle import MassProperties, VehicleConfig, drop_tank
from .wind import WindModel, WindSegment

__all__ = [
    "AirshipSimulator",
    "Command",
    "ControlInfo",
    "Controller",
    "LimitStatus",
    "SimEvent",
    "SimStep",
    "SimulationResult",
    "TouchdownReport",
    "airship_model",
    "open_loop_controller",
    "simulate",
]

FloatArray = NDArray[np.float64]
IDX = {name: i for i, name in enumerate(STATE_NAMES)}
_UIDX = {name: i for i, name in enumerate(INPUT_NAMES)}
_INTEGRATORS = ("dt", "rk4", "dop853")
_MODELS: dict[tuple[int, int, int], dt.Model] = {}


def airship_model(vehicle: VehicleConfig) -> dt.Model:
    """The process's one airship model for this vehicle's layout (cached per module).

    The graph depends only on the numbers of Gauss stations, thrust-fit coefficients and
    gear points; every vehicle number is a parameter, so all scenarios share the kernel.
    """
    key = (vehicle.hull.crossflow_gauss_points, vehicle.propulsion.thrust_fit_degree + 1,
           len(vehicle.landing_gear.points))
    if key not in _MODELS:
        _MODELS[key] = build_airship_model(vehicle)
    return _MODELS[key]


@dataclass(frozen=True)
class Command:
    """Actuator commands held over a tick: swivels [rad] (side: 0 forward, pi/2 up;
    rear: 0 aft, pi/2 thrusting up), levers [1] (fraction of T_max(V)), elevator [rad]
    (> 0 trailing edge down)."""

    side_swivel: float = 0.0
    side_lever: float = 0.0
    rear_swivel: float = 0.0
    rear_lever: float = 0.0
    elevator: float = 0.0

    def as_array(self) -> FloatArray:
        return np.array([self.side_swivel, self.side_lever, self.rear_swivel,
                         self.rear_lever, self.elevator], dtype=float)


@dataclass(frozen=True)
class LimitStatus:
    """Actuator limits active over one tick (True: the limit was hit).

    command_clamped: a command was outside the scenario's limits and was clamped;
    swivel_at_limit: a swivel at its range end (side 0 / 120 deg) at the tick's end;
    swivel_rate_limited: a swivel moving at the rate limit (5 deg/s) at the tick's start;
    thrust_at_limit: a lever command at -50 % or 100 %; elevator_at_limit: +-20 deg.
    """

    command_clamped: bool = False
    swivel_at_limit: bool = False
    swivel_rate_limited: bool = False
    thrust_at_limit: bool = False
    elevator_at_limit: bool = False

    def names(self) -> tuple[str, ...]:
        return tuple(k for k, v in self.__dict__.items() if v)


@dataclass(frozen=True)
class SimEvent:
    """Something located inside a tick: ``"ballast_drop"`` or ``"touchdown"``."""

    name: str
    time: float
    state: FloatArray


@dataclass(frozen=True)
class SimStep:
    """The result of :meth:`AirshipSimulator.advance`.

    t [s] reached (the tick's end, or the touchdown time); state (STATE_NAMES); done
    when touched down (``outcome`` "touchdown") or past max_time ("time_limit"),
    else "running"; the events inside the tick; the applied (clamped) command; the
    tick's wind; limit status; integrator steps taken.
    """

    t: float
    state: FloatArray
    outcome: str
    events: tuple[SimEvent, ...]
    command: Command
    wind: WindSegment | None
    limits: LimitStatus
    n_steps: int

    @property
    def done(self) -> bool:
        return self.outcome != "running"


@dataclass(frozen=True)
class ControlInfo:
    """What a controller sees besides (t, state): the scenario, the tick index, the
    time to go to the landing time T [s], the current mass properties, whether the
    ballast has dropped, and the wind at t [m/s, earth axes] as the simulator knows it."""

    scenario: Scenario
    tick: int
    time_to_go: float
    mass: MassProperties
    ballast_dropped: bool
    wind_u: float
    wind_w: float


Controller = Callable[[float, FloatArray, ControlInfo], Command]


@dataclass(frozen=True)
class TouchdownReport:
    """Touchdown figures: time [s]; sink rate [m/s] of the lowest gear point (> 0 down);
    along-track error [m] of the CV from x_target (> 0 beyond it); ground speed [m/s]
    of the CV along the track; pitch [rad]; within_limits and the limits violated."""

    time: float
    sink_rate: float
    along_track_error: float
    ground_speed: float
    pitch: float
    within_limits: bool
    violations: tuple[str, ...]


@dataclass
class SimulationResult:
    """Time histories of a simulation (one row per tick end, plus the event states).

    t (n,) [s]; states (n, 10); commands (n, 5) applied over the tick ending at t (row 0:
    the first command); wind (n, 2) u_g, w_g [m/s] at t; events; touchdown report (None
    without touchdown); the union of the actuator limits hit; outcome; integrator steps;
    wall time [s].
    """

    scenario: Scenario
    integrator: str
    t: FloatArray
    states: FloatArray
    commands: FloatArray
    wind: FloatArray
    events: tuple[SimEvent, ...]
    touchdown: TouchdownReport | None
    limits_hit: frozenset[str]
    outcome: str
    n_steps: int
    wall_time: float
    final_state: FloatArray = field(default_factory=lambda: np.zeros(0))

    def series(self, name: str) -> FloatArray:
        """One state's history by name (STATE_NAMES)."""
        return self.states[:, IDX[name]]


# --- integrator back ends ------------------------------------------------------------


@dataclass
class _Leg:
    x: FloatArray
    t: float
    stop: str | None  # None, "touchdown", "altitude"
    n_steps: int


class _Backend(abc.ABC):
    """Integrate from (t0, x) to t1 with fixed inputs and parameters, stopping at
    touchdown or at a downward crossing of the CV altitude ``level`` [m]."""

    def __init__(self, model: dt.Model, gear: tuple[tuple[int, int], ...]) -> None:
        self.model = model
        self._gear = gear  # (index of gear_x_k, index of gear_z_k) in the params

    def gear_height(self, x: FloatArray, params: FloatArray) -> float:
        s, c = math.sin(x[IDX["theta"]]), math.cos(x[IDX["theta"]])
        return min(-x[IDX["z_e"]] + params[i] * s - params[j] * c for i, j in self._gear)

    @abc.abstractmethod
    def propagate(self, x: FloatArray, t0: float, t1: float, u: FloatArray,
                  p: FloatArray, level: float | None) -> _Leg:
        """One leg from (t0, x) to t1 (or to the first stop)."""


class _DTBackend(_Backend):
    def __init__(self, model: dt.Model, gear: tuple[tuple[int, int], ...], tol: float) -> None:
        super().__init__(model, gear)
        self.tol = tol
        self._ig: dt.TaylorIntegrator | None = None
        self._x_last: FloatArray | None = None
        self._p_last: FloatArray | None = None
        self._fresh = True

    def propagate(self, x: FloatArray, t0: float, t1: float, u: FloatArray,
                  p: FloatArray, level: float | None) -> _Leg:
        if self._ig is None:
            self._ig = dt.TaylorIntegrator(self.model, x, time=t0, inputs=u, params=p,
                                           tol=self.tol)
            self._p_last = p
        ig = self._ig
        if self._x_last is None or ig.time != t0 or not np.array_equal(self._x_last, x):
            ig.state = x
            ig.time = t0
            self._fresh = True
        if self._fresh:
            # engine work-around (reported): a switch condition exactly 0 at the start of
            # a step with no lock (e.g. the cross-flow x|x| at w_r = q = 0) takes the +
            # branch even when the condition goes negative. A first step of 1e-9 s moves
            # every condition off its zero (error ~1e-27) so the branches are right.
            ig.inputs = u
            ig.params = p
            self._p_last = p
            ig.step(min(1e-9, t1 - t0))
            self._fresh = False
        ig.inputs = u
        if p is not self._p_last:
            ig.params = p
            self._p_last = p
        res = ig.propagate_until(t1)
        n = res.n_steps
        stop = "touchdown" if res.outcome is dt.Outcome.TERMINAL_EVENT else None
        if not res.ok:
            raise RuntimeError(f"DT propagation failed at t = {res.time!r}: {res.outcome.name}")
        iz = IDX["z_e"]
        if level is not None and -res.state[iz] <= level:
            # the altitude was crossed in this tick: redo it step by step and locate the
            # crossing on the step's Taylor polynomial (dense output), not by sampling
            ig.state = x
            ig.time = t0
            n = 0
            while True:
                ta = ig.time
                out, _ = ig.step(t1 - ta)
                n += 1
                if -ig.state[iz] <= level:
                    def g(t: float) -> float:
                        return float(-ig.dense(t)[iz] - level)
                    tb = ig.time
                    tc = ta if g(ta) <= 0.0 else float(brentq(g, ta, tb, xtol=1e-15))
                    xc = ig.dense(tc)
                    ig.state = xc
                    ig.time = tc
                    self._x_last = ig.state
                    return _Leg(xc, tc, "altitude", n)
                if out is dt.Outcome.TERMINAL_EVENT:
                    break
                if out is not dt.Outcome.DONE or ig.time >= t1:
                    break
            stop = "touchdown" if out is dt.Outcome.TERMINAL_EVENT else None
        self._x_last = ig.state
        return _Leg(ig.state, ig.time, stop, n)


class _RK4Backend(_Backend):
    def __init__(self, model: dt.Model, gear: tuple[tuple[int, int], ...], h: float) -> None:
        super().__init__(model, gear)
        self.h = h

    def _crossing(self, x: FloatArray, p: FloatArray, level: float | None) -> str | None:
        if self.gear_height(x, p) <= 0.0:
            return "touchdown"
        if level is not None and -x[IDX["z_e"]] <= level:
            return "altitude"
        return None

    def propagate(self, x: FloatArray, t0: float, t1: float, u: FloatArray,
                  p: FloatArray, level: float | None) -> _Leg:
        x1, n = comparators.rk4_propagate(self.model, x, t0, t1, self.h, u, p)
        if self._crossing(x1, p, level) is None:
            return _Leg(x1, t1, None, n)
        # redo step by step; locate the zero on the RK4 step of variable length tau
        xa, ta, n = np.array(x), t0, 0
        while ta < t1:
            hh = min(self.h, t1 - ta)
            xb = comparators.rk4_step(self.model, xa, ta, hh, u, p)
            n += 1
            which = self._crossing(xb, p, level)
            if which is not None:
                hit_touch = self.gear_height(xb, p) <= 0.0
                hit_alt = level is not None and -xb[IDX["z_e"]] <= level

                def g_touch(tau: float, xa: FloatArray = xa, ta: float = ta) -> float:
                    return self.gear_height(comparators.rk4_step(self.model, xa, ta, tau, u,
                                                                 p), p)

                def g_alt(tau: float, xa: FloatArray = xa, ta: float = ta) -> float:
                    xt = comparators.rk4_step(self.model, xa, ta, tau, u, p)
                    return float(-xt[IDX["z_e"]] - (level or 0.0))

                taus = []
                if hit_touch:
                    taus.append((float(brentq(g_touch, 0.0, hh, xtol=1e-15)), "touchdown"))
                if hit_alt:
                    taus.append((float(brentq(g_alt, 0.0, hh, xtol=1e-15)), "altitude"))
                tau, which = min(taus)
                return _Leg(comparators.rk4_step(self.model, xa, ta, tau, u, p), ta + tau,
                            which, n)
            xa, ta = xb, ta + hh
        return _Leg(xa, t1, None, n)  # pragma: no cover - the crossing is always found


class _DOPBackend(_Backend):
    def __init__(self, model: dt.Model, gear: tuple[tuple[int, int], ...], rtol: float,
                 atol: float, rhs: str) -> None:
        super().__init__(model, gear)
        self.rtol, self.atol, self.rhs = rtol, atol, rhs

    def propagate(self, x: FloatArray, t0: float, t1: float, u: FloatArray,
                  p: FloatArray, level: float | None) -> _Leg:
        events: list[comparators.EventFunction] = [lambda t, xx: self.gear_height(xx, p)]
        if level is not None:
            lv = level
            events.append(lambda t, xx: float(-xx[IDX["z_e"]] - lv))
        xe, te, which, nfev = comparators.dop853_propagate(
            self.model, x, t0, t1, u, p, rtol=self.rtol, atol=self.atol, rhs=self.rhs,
            events=events)
        stop = None if which is None else ("touchdown" if which == 0 else "altitude")
        return _Leg(xe, te, stop, nfev)


# --- the simulator -----------------------------------------------------------------------


class AirshipSimulator:
    """Tick-driven simulation of one scenario (reusable by the ROS simulator node).

    Parameters
    ----------
    scenario:
        The validated scenario (its vehicle, initial state, wind, ballast drop, limits).
    integrator:
        ``"dt"`` (default), ``"rk4"`` or ``"dop853"``.
    tol:
        DT tolerance (order by Jorba-Zou). ``rk4_step`` [s]: the RK4 step.
        ``rtol``/``atol``: DOP853 tolerances; ``dop853_rhs``: ``"compiled"`` or
        ``"python"`` (see :mod:`airship_sim.comparators`).

    Call :meth:`reset`, then :meth:`advance` once per control tick with the tick's end
    time and the command held over it.
    """

    def __init__(self, scenario: Scenario, *, integrator: str = "dt", tol: float = 1e-12,
                 rk4_step: float = 0.05, rtol: float = 1e-12, atol: float = 1e-12,
                 dop853_rhs: str = "compiled") -> None:
        if integrator not in _INTEGRATORS:
            raise ValueError(f"integrator must be one of {', '.join(_INTEGRATORS)}, "
                             f"got {integrator!r}")
        self.scenario = scenario
        self.vehicle = scenario.vehicle
        self.integrator = integrator
        self.model = airship_model(self.vehicle)
        self._names = parameter_names(self.vehicle)
        pidx = {n: i for i, n in enumerate(self._names)}
        n_gear = len(self.vehicle.landing_gear.points)
        gear = tuple((pidx[f"gear_x_{k}"], pidx[f"gear_z_{k}"]) for k in range(n_gear))
        self._pidx = pidx
        self._backend: _Backend
        if integrator == "dt":
            self._backend = _DTBackend(self.model, gear, tol)
        elif integrator == "rk4":
            self._backend = _RK4Backend(self.model, gear, rk4_step)
        else:
            self._backend = _DOPBackend(self.model, gear, rtol, atol, dop853_rhs)
        self.reset()

    # -- set-up ----------------------------------------------------------------------------
    def _params(self, props: MassProperties, altitude: float) -> FloatArray:
        p = pack_parameters(self.vehicle, props, segment_altitude=max(altitude, 0.0))
        lim = self.scenario.actuator_limits
        for name, value in (("side_mu_min", lim.side_swivel_min),
                            ("side_mu_max", lim.side_swivel_max),
                            ("rear_mu_min", lim.rear_swivel_min),
                            ("rear_mu_max", lim.rear_swivel_max),
                            ("swivel_rate_limit", lim.swivel_rate),
                            ("thrust_min", lim.lever_min), ("thrust_max", lim.lever_max),
                            ("elevator_limit", lim.elevator)):
            p[self._pidx[name]] = value
        return p

    def initial_state(self) -> FloatArray:
        """The scenario's initial state: earth velocity (airspeed cos(theta) + u_g,
        -vertical_speed) with the mean wind u_g, rotated into body axes."""
        ini = self.scenario.initial
        th = ini.pitch
        vx = ini.airspeed * math.cos(th) + self.scenario.wind_config.mean_ug_mps
        vz = -ini.vertical_speed
        x = np.zeros(len(STATE_NAMES))
        x[IDX["u"]] = vx * math.cos(th) - vz * math.sin(th)
        x[IDX["w"]] = vx * math.sin(th) + vz * math.cos(th)
        x[IDX["q"]] = ini.pitch_rate
        x[IDX["z_e"]] = -ini.altitude
        x[IDX["theta"]] = th
        x[IDX["mu_side"]] = ini.side_swivel
        x[IDX["mu_rear"]] = ini.rear_swivel
        x[IDX["lever_side"]] = ini.side_lever
        x[IDX["lever_rear"]] = ini.rear_lever
        return x

    def reset(self) -> SimStep:
        """Back to t = 0 with the scenario's initial state, loading and a fresh wind."""
        sc = self.scenario
        self.time = 0.0
        self.state = self.initial_state()
        self.mass = MassProperties.from_config(self.vehicle).with_heaviness(
            sc.initial.static_heaviness)
        self.params = self._params(self.mass, sc.initial.altitude)
        self.wind = WindModel(sc.wind_config)
        self._wind_now = (sc.wind_config.mean_ug_mps, 0.0)
        self.ballast_dropped = sc.ballast_drop is None
        self.outcome = "running"
        self.tick = 0
        #: (tick start [s], tick end [s], input vector) of every tick so far, for replays
        self.schedule: list[tuple[float, float, FloatArray]] = []
        return SimStep(self.time, self.state.copy(), self.outcome, (), Command(), None,
                       LimitStatus(), 0)

    # -- per tick ---------------------------------------------------------------------------
    def airspeed(self, x: FloatArray | None = None) -> float:
        """Airspeed [m/s] with the wind at the current time."""
        xx = self.state if x is None else x
        th = xx[IDX["theta"]]
        ug, wg = self._wind_now
        ur = xx[IDX["u"]] - (ug * math.cos(th) - wg * math.sin(th))
        wr = xx[IDX["w"]] - (ug * math.sin(th) + wg * math.cos(th))
        return math.hypot(ur, wr)

    def _clamp(self, cmd: Command) -> tuple[Command, LimitStatus]:
        lim = self.scenario.actuator_limits
        eps = 1e-9

        def clip(v: float, lo: float, hi: float) -> float:
            return min(max(v, lo), hi)

        c = Command(clip(cmd.side_swivel, lim.side_swivel_min, lim.side_swivel_max),
                    clip(cmd.side_lever, lim.lever_min, lim.lever_max),
                    clip(cmd.rear_swivel, lim.rear_swivel_min, lim.rear_swivel_max),
                    clip(cmd.rear_lever, lim.lever_min, lim.lever_max),
                    clip(cmd.elevator, -lim.elevator, lim.elevator))
        clamped = bool(np.any(np.abs(c.as_array() - cmd.as_array()) > eps))
        thrust = any(abs(v - b) <= eps for v in (c.side_lever, c.rear_lever)
                     for b in (lim.lever_min, lim.lever_max))
        tau = self.vehicle.propulsion.swivel_time_constant
        rate = any(abs(cm - self.state[IDX[s]]) / tau > lim.swivel_rate * (1 + 1e-9)
                   for cm, s in ((c.side_swivel, "mu_side"), (c.rear_swivel, "mu_rear")))
        elev = abs(c.elevator) >= lim.elevator - eps
        return c, LimitStatus(command_clamped=clamped, swivel_rate_limited=rate,
                              thrust_at_limit=thrust, elevator_at_limit=elev)

    def _inputs(self, c: Command, seg: WindSegment) -> FloatArray:
        u = np.zeros(len(INPUT_NAMES))
        u[_UIDX["mu_side_cmd"]] = c.side_swivel
        u[_UIDX["lever_side_cmd"]] = c.side_lever
        u[_UIDX["mu_rear_cmd"]] = c.rear_swivel
        u[_UIDX["lever_rear_cmd"]] = c.rear_lever
        u[_UIDX["elevator"]] = c.elevator
        u[_UIDX["ug0"]], u[_UIDX["ug1"]] = seg.ug0, seg.ug1
        u[_UIDX["wg0"]], u[_UIDX["wg1"]] = seg.wg0, seg.wg1
        u[_UIDX["t_ref"]] = seg.t_ref
        return u

    def _drop(self, x: FloatArray, t: float) -> SimEvent:
        bd = self.scenario.ballast_drop
        assert bd is not None
        tank = getattr(self.vehicle.ballast, bd.tank)
        self.mass = drop_tank(self.mass, tank, bd.mass / tank.mass)
        self.params = self._params(self.mass, -x[IDX["z_e"]])
        self.ballast_dropped = True
        return SimEvent("ballast_drop", t, x.copy())

    def advance(self, t_next: float, command: Command) -> SimStep:
        """Integrate from the current time to ``t_next`` [s] with ``command`` held.

        Returns the :class:`SimStep`; after touchdown or past ``max_time`` it is done
        and further calls raise RuntimeError.
        """
        if self.outcome != "running":
            raise RuntimeError(f"the simulation has ended ({self.outcome}); call reset()")
        if not (math.isfinite(t_next) and t_next > self.time):
            raise ValueError(f"t_next must be finite and after {self.time!r}, got {t_next!r}")
        cmd, status = self._clamp(command)
        seg = self.wind.advance(self.time, t_next - self.time, max(-self.state[IDX["z_e"]], 0.0),
                                self.airspeed())
        t_end = seg.t_end
        u = self._inputs(cmd, seg)
        self.schedule.append((self.time, t_end, u))
        events: list[SimEvent] = []
        t, x, n_steps = self._integrate_tick(self.time, self.state, t_end, u, events)
        self.time, self.state = (t_end if self.outcome == "running" else t), x
        self._wind_now = (seg.ug(self.time), seg.wg(self.time))
        if self.outcome == "running" and self.time >= self.scenario.max_time - 1e-9:
            self.outcome = "time_limit"
        lim = self.scenario.actuator_limits
        at_stop = any(abs(x[IDX[s]] - b) <= 1e-6 for s, bounds in
                      (("mu_side", (lim.side_swivel_min, lim.side_swivel_max)),
                       ("mu_rear", (lim.rear_swivel_min, lim.rear_swivel_max)))
                      for b in bounds
                      if abs(getattr(cmd, "side_swivel" if s == "mu_side" else
                                     "rear_swivel") - b) <= 1e-9)
        status = LimitStatus(status.command_clamped, at_stop, status.swivel_rate_limited,
                             status.thrust_at_limit, status.elevator_at_limit)
        self.tick += 1
        return SimStep(self.time, x.copy(), self.outcome, tuple(events), cmd, seg, status,
                       n_steps)

    def replay(self, schedule: list[tuple[float, float, FloatArray]]
               ) -> tuple[FloatArray, float, tuple[SimEvent, ...], int]:
        """Integrate a recorded tick schedule (:attr:`schedule` of another run) from the
        initial state, with only the integration in the loop (for benchmarks): returns
        (final state, final time, events, integrator steps)."""
        self.reset()
        events: list[SimEvent] = []
        n_total = 0
        t, x = 0.0, self.state
        for t0, t1, u in schedule:
            t, x, n = self._integrate_tick(t0, x, t1, u, events)
            n_total += n
            if self.outcome != "running":
                break
        self.time, self.state = t, x
        return x, t, tuple(events), n_total

    def _integrate_tick(self, t: float, x: FloatArray, t_end: float, u: FloatArray,
                        events: list[SimEvent]) -> tuple[float, FloatArray, int]:
        """One tick from (t, x) to t_end with inputs u, through the ballast drop
        (a segment boundary) and up to touchdown; appends the events."""
        bd = self.scenario.ballast_drop
        n_steps = 0
        while True:
            t_stop, level = t_end, None
            if not self.ballast_dropped and bd is not None:
                if bd.trigger == "time" and t < bd.time <= t_end:
                    t_stop = bd.time
                elif bd.trigger == "altitude":
                    level = bd.altitude
            leg = self._backend.propagate(x, t, t_stop, u, self.params, level)
            n_steps += leg.n_steps
            t, x = leg.t, leg.x
            if leg.stop == "touchdown":
                events.append(SimEvent("touchdown", t, x.copy()))
                self.outcome = "touchdown"
                break
            timed = (bd is not None and not self.ballast_dropped and bd.trigger == "time"
                     and t >= bd.time)
            if leg.stop == "altitude" or timed:
                events.append(self._drop(x, t))
                continue
            break
        return t, x, n_steps

    def control_info(self) -> ControlInfo:
        """The :class:`ControlInfo` at the current time."""
        return ControlInfo(self.scenario, self.tick,
                           self.scenario.landing.landing_time - self.time, self.mass,
                           self.ballast_dropped, self._wind_now[0], self._wind_now[1])

    def touchdown_report(self, x: FloatArray, t: float) -> TouchdownReport:
        """Touchdown figures of state x at time t against the scenario's limits."""
        th, q = x[IDX["theta"]], x[IDX["q"]]
        s, c = math.sin(th), math.cos(th)
        u, w = x[IDX["u"]], x[IDX["w"]]
        dz = -u * s + w * c
        heights = []
        for k, (gx, gz) in enumerate(self.vehicle.landing_gear.points):
            h = -x[IDX["z_e"]] + gx * s - gz * c
            dh = -dz + q * (gx * c + gz * s)
            heights.append((h, k, dh))
        _, _, dh_low = min(heights)
        sink = -dh_low
        err = x[IDX["x_e"]] - self.scenario.landing.target_distance
        gs = u * c + w * s
        tl = self.scenario.touchdown_limits
        bad = []
        if sink > tl.max_sink_rate:
            bad.append("sink_rate")
        if abs(err) > tl.max_along_track_error:
            bad.append("along_track_error")
        if abs(gs) > tl.max_ground_speed:
            bad.append("ground_speed")
        if abs(th) > tl.max_pitch:
            bad.append("pitch")
        return TouchdownReport(t, sink, err, gs, th, not bad, tuple(bad))


# --- closed loop ------------------------------------------------------------------------


def open_loop_controller(command: Command) -> Controller:
    """A controller that always returns ``command`` (the paper's open-loop variants)."""
    def ctrl(t: float, state: FloatArray, info: ControlInfo) -> Command:
        return command
    return ctrl


def simulate(scenario: Scenario, controller: Controller | None = None, *,
             integrator: str = "dt", tol: float = 1e-12, rk4_step: float = 0.05,
             rtol: float = 1e-12, atol: float = 1e-12, dop853_rhs: str = "compiled",
             max_time: float | None = None, record: bool = True) -> SimulationResult:
    """Closed-loop simulation of ``scenario``: ``controller(t, state, info) -> Command``
    is called at the scenario's control rate (default: the scenario's ``open_loop``
    command). Runs until touchdown or ``max_time`` (default: the scenario's).

    With ``record`` False only the final state and the events are kept (benchmarks).
    """
    if controller is None:
        ol = scenario.open_loop
        if ol is None:
            raise ValueError(f"scenario {scenario.name!r} has no open_loop section; "
                             f"pass a controller")
        controller = open_loop_controller(Command(ol.side_swivel, ol.side_lever,
                                                  ol.rear_swivel, ol.rear_lever, ol.elevator))
    sim = AirshipSimulator(scenario, integrator=integrator, tol=tol, rk4_step=rk4_step,
                           rtol=rtol, atol=atol, dop853_rhs=dop853_rhs)
    t_max = scenario.max_time if max_time is None else max_time
    dt_tick = scenario.control_period
    wall0 = _time.perf_counter()
    ts: list[float] = [0.0]
    xs: list[FloatArray] = [sim.state.copy()]
    cs: list[FloatArray] = []
    ws: list[tuple[float, float]] = [sim._wind_now]
    events: list[SimEvent] = []
    hit: set[str] = set()
    n_steps = 0
    k = 0
    step: SimStep | None = None
    while True:
        t_next = min((k + 1) * dt_tick, t_max)
        if t_next <= sim.time + 1e-12:
            break
        cmd = controller(sim.time, sim.state.copy(), sim.control_info())
        step = sim.advance(t_next, cmd)
        n_steps += step.n_steps
        events.extend(step.events)
        hit.update(step.limits.names())
        if record:
            for ev in step.events:
                if ev.name != "touchdown":
                    ts.append(ev.time)
                    xs.append(ev.state)
                    cs.append(step.command.as_array())
                    ws.append((step.wind.ug(ev.time), step.wind.wg(ev.time)) if step.wind
                              else (0.0, 0.0))
            ts.append(step.t)
            xs.append(step.state)
            cs.append(step.command.as_array())
            ws.append(sim._wind_now)
        k += 1
        if step.done or t_next >= t_max:
            break
    wall = _time.perf_counter() - wall0
    outcome = sim.outcome if sim.outcome != "running" else "time_limit"
    report = sim.touchdown_report(sim.state, sim.time) if sim.outcome == "touchdown" else None
    if cs:
        cs.insert(0, cs[0])
    else:
        cs.append(np.zeros(5))
    if not record:
        ts, xs, ws, cs = [sim.time], [sim.state.copy()], [sim._wind_now], [cs[-1]]
    return SimulationResult(
        scenario=scenario, integrator=integrator, t=np.array(ts), states=np.array(xs),
        commands=np.array(cs), wind=np.array(ws), events=tuple(events), touchdown=report,
        limits_hit=frozenset(hit), outcome=outcome, n_steps=n_steps, wall_time=wall,
        final_state=sim.state.copy())

