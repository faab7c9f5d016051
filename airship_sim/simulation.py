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

The discrete 1-cosine gust is an analytic input of the model (the tick's gust slot of
:class:`~airship_sim.wind.WindSegment`), not a chord, so a tick may be as long as the
commands stay constant: :func:`simulate` with ``ticks="segments"`` (open-loop runs
without turbulence) ticks only at the segment boundaries and the schedule's command
changes, and the DT integrator takes its natural (Jorba-Zou) steps. Turbulence, a
sampled random process, needs ticks at its sample interval for every integrator alike.

Segment boundaries (eq. 7) inside a tick: the ballast drop, at a configured time or when
the CV descends through a configured altitude (the model's terminal event ``level``,
located on the step's Taylor polynomial with the DT integrator; an event of the method
for RK4 and DOP853), changes mass, CG and inertia
(:func:`~airship_sim.vehicle.ballast_drop`) and the parameter vector, with the state
(velocities included) continuous. Touchdown, the lowest gear point reaching the ground
(:func:`~airship_sim.dynamics.lowest_gear_height`), is terminal.

Actuator limits (:class:`LimitStatus`) are exact, not sampled at tick ends: the lever,
elevator and swivel-range limits act on the held command (so a tick either has them or
not), and the swivel servo, a rate limit around a first-order lag towards a constant
command, has a closed-form path inside a tick (:func:`swivel_path`): at the rate limit
from the tick's start until |command - mu| = rate * tau, then exponential. The onset
times of every limit are reported exactly (:attr:`SimStep.limit_times`,
:attr:`SimulationResult.limit_first_hit`) without any work in the integrator, and so are
the times spent at them (:class:`LimitDurations`: the side swivel at a range end and
rate-limited from :func:`swivel_path`, the levers and the elevator at a limit for the
whole tick of a held command). A command the controller asks for outside the limits (by
more than :data:`LIMIT_TOL`) is counted before the clamp
(:attr:`AirshipSimulator.limits_exceeded`, :attr:`SimulationResult.actuator_limits_exceeded`).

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
from .control import Command, ControlInfo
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
    "LIMIT_TOL",
    "SATURATION_KEYS",
    "SWIVEL_LIMIT_EPS",
    "AirshipSimulator",
    "Controller",
    "LimitDurations",
    "LimitStatus",
    "SimEvent",
    "SimStep",
    "SimulationResult",
    "TouchdownReport",
    "airship_model",
    "open_loop_controller",
    "segment_parameters",
    "simulate",
    "swivel_limit_time",
    "swivel_path",
    "swivel_rate_limited_time",
    "swivel_time_at",
    "tick_times",
]

FloatArray = NDArray[np.float64]
IDX = {name: i for i, name in enumerate(STATE_NAMES)}
_UIDX = {name: i for i, name in enumerate(INPUT_NAMES)}
_INTEGRATORS = ("dt", "rk4", "dop853")
#: level_altitude input that disables the model's ``level`` event [m] (far below ground)
_NO_LEVEL = -1.0e4
#: a swivel within this of a range end [rad] is at the limit
SWIVEL_LIMIT_EPS = 1e-6
#: a command entry beyond its limit by more than this [rad for swivels and the elevator,
#: 1 for levers] exceeds it; a clamped lever or elevator within this of a limit is at it
LIMIT_TOL = 1e-9
#: RK4 legs are checked for the touchdown / altitude crossing every max(_RK4_CHUNK steps,
#: _RK4_CHECK seconds) (a compiled call per chunk; the DT and DOP853 check every step)
_RK4_CHUNK = 16
_RK4_CHECK = 1.0
_MODELS: dict[tuple[int, int, int], dt.Model] = {}


def airship_model(vehicle: VehicleConfig) -> dt.Model:
    """The process's one airship model for this vehicle's layout (cached per module).

    The graph depends only on the numbers of Gauss stations, thrust-fit coefficients and
    gear points; every vehicle number is a parameter, so all scenarios share the kernel.
    It is built without the model's command clamps (``command_limits=False``): the
    simulator clips every held command to the scenario's limits (:meth:`AirshipSimulator.
    advance`), the same values it packs into the parameters, so those clamps would be the
    identity, tested by the engine on every step all the same.
    """
    key = (vehicle.hull.crossflow_gauss_points, vehicle.propulsion.thrust_fit_degree + 1,
           len(vehicle.landing_gear.points))
    if key not in _MODELS:
        _MODELS[key] = build_airship_model(vehicle, command_limits=False)
    return _MODELS[key]


@dataclass(frozen=True)
class LimitStatus:
    """Actuator limits active at some time in one tick (True: the limit was hit).

    command_clamped: a command was outside the scenario's limits and was clamped;
    swivel_at_limit: a swivel hitting its range end (side 0 / 120 deg) in the tick:
    arriving within :data:`SWIVEL_LIMIT_EPS` of it, or held there by a command beyond
    it (:func:`swivel_limit_time`, from the closed-form :func:`swivel_path`, not
    sampled; resting at an end it is commanded to exactly is no hit);
    swivel_rate_limited: a swivel moving at the rate limit (5 deg/s) at some time in the
    tick (with the command held the servo demand |command - mu| / tau only decreases, so
    this is decided at the tick's start, exactly); thrust_at_limit: a lever command at
    -50 % or 100 %; elevator_at_limit: +-20 deg (held commands: the whole tick).
    """

    command_clamped: bool = False
    swivel_at_limit: bool = False
    swivel_rate_limited: bool = False
    thrust_at_limit: bool = False
    elevator_at_limit: bool = False

    def names(self) -> tuple[str, ...]:
        return tuple(k for k, v in self.__dict__.items() if v)


#: the actuators whose time at a limit :class:`LimitDurations` gives
SATURATION_KEYS = ("side_swivel", "side_lever", "rear_lever", "elevator")


@dataclass(frozen=True)
class LimitDurations:
    """Time [s] the actuators spend at their limits, over a tick or a run (exact).

    side_swivel: the side swivel within :data:`SWIVEL_LIMIT_EPS` of a range end (side
    0 / 120 deg), from the closed-form :func:`swivel_path` (:func:`swivel_time_at`);
    side_lever, rear_lever: the applied (clamped) lever command within :data:`LIMIT_TOL`
    of -50 % or 100 %; elevator: the applied elevator within :data:`LIMIT_TOL` of +-its
    limit (held commands: the whole tick or none of it); swivel_rate_limited: the side
    swivel moving at its rate limit (5 deg/s, :func:`swivel_rate_limited_time`).
    """

    side_swivel: float = 0.0
    side_lever: float = 0.0
    rear_lever: float = 0.0
    elevator: float = 0.0
    swivel_rate_limited: float = 0.0

    def __add__(self, other: LimitDurations) -> LimitDurations:
        return LimitDurations(self.side_swivel + other.side_swivel,
                              self.side_lever + other.side_lever,
                              self.rear_lever + other.rear_lever,
                              self.elevator + other.elevator,
                              self.swivel_rate_limited + other.swivel_rate_limited)

    def saturated(self) -> dict[str, float]:
        """{actuator: time at a limit [s]} for :data:`SATURATION_KEYS`."""
        return {k: float(getattr(self, k)) for k in SATURATION_KEYS}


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
    tick's wind; limit status; integrator steps taken; limit_times: (name, first time
    [s] in the tick the limit is active), exact (see :class:`LimitStatus`); durations:
    the time [s] in the tick at each limit (:class:`LimitDurations`).
    """

    t: float
    state: FloatArray
    outcome: str
    events: tuple[SimEvent, ...]
    command: Command
    wind: WindSegment | None
    limits: LimitStatus
    n_steps: int
    limit_times: tuple[tuple[str, float], ...] = ()
    durations: LimitDurations = field(default_factory=LimitDurations)

    @property
    def done(self) -> bool:
        return self.outcome != "running"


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
    without touchdown); the union of the actuator limits hit and the first time [s]
    each was hit (exact, :class:`LimitStatus`); outcome; integrator steps; wall time [s];
    actuator_limits_exceeded: how many of the controller's commands lay outside the
    actuator limits (by more than :data:`LIMIT_TOL`, before the clamp); saturated_time
    {side_swivel, side_lever, rear_lever, elevator: time at a limit [s]} and
    swivel_rate_limited_time [s] (the side swivel at its rate limit), exact
    (:class:`LimitDurations`).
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
    limit_first_hit: dict[str, float] = field(default_factory=dict)
    actuator_limits_exceeded: int = 0
    saturated_time: dict[str, float] = field(
        default_factory=lambda: dict.fromkeys(SATURATION_KEYS, 0.0))
    swivel_rate_limited_time: float = 0.0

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
    """The DT engine. The ballast-drop altitude is the model's terminal event ``level``
    (input level_altitude, set by the simulator) and touchdown its events ``touchdown_k``
    (one per gear point, the first of them the lowest point): all are located on the
    step's Taylor polynomial inside the compiled propagation, so a leg is one engine call
    however long it is."""

    def __init__(self, model: dt.Model, gear: tuple[tuple[int, int], ...], tol: float,
                 order: int | None = None) -> None:
        super().__init__(model, gear)
        self.tol = tol
        self.order = order
        self._ig: dt.TaylorIntegrator | None = None
        self._x_last: bytes | None = None
        self._u_last: FloatArray | None = None
        self._p_last: FloatArray | None = None

    def propagate(self, x: FloatArray, t0: float, t1: float, u: FloatArray,
                  p: FloatArray, level: float | None) -> _Leg:
        if self._ig is None:
            self._ig = dt.TaylorIntegrator(self.model, x, time=t0, inputs=u, params=p,
                                           tol=self.tol, order=self.order)
            self._u_last, self._p_last = u, p
        ig = self._ig
        # (the bytes of the last leg's end state: x is most often that very array, so
        # this is the cheap test; a state changed in place or a new one is set)
        if self._x_last is None or ig.time != t0 or x.tobytes() != self._x_last:
            ig.state = x  # (the integrator continues its own state otherwise)
            ig.time = t0
        if u is not self._u_last:
            ig.inputs = u
            self._u_last = u
        if p is not self._p_last:
            ig.params = p
            self._p_last = p
        res = ig.propagate_until(t1)
        if not res.ok:
            raise RuntimeError(f"DT propagation failed at t = {res.time!r}: {res.outcome.name}")
        stop: str | None = None
        if res.outcome is dt.Outcome.TERMINAL_EVENT:
            stop = "altitude" if res.terminal_event == "level" else "touchdown"
        self._x_last = res.state.tobytes()
        return _Leg(res.state, res.time, stop, res.n_steps)


class _RK4Backend(_Backend):
    """Fixed-step RK4 (compiled). Touchdown and the drop altitude are checked at the end
    of chunks of max(16 steps, 1 s) (a compiled call each); in the chunk where one is crossed
    the steps are redone one by one and the zero is located on the RK4 step of variable
    length tau (the method's own continuous extension) by Brent's method."""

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
        n = 0
        xa, ta = np.array(x), t0
        # a chunk of _RK4_CHUNK steps; its end a hair short of the last full step so the
        # kernel never adds a sliver step for the rounding of the accumulated time
        k = max(_RK4_CHUNK, math.ceil(_RK4_CHECK / self.h - 1e-9))
        span = self.h * (k - 1e-9)
        while ta < t1:
            tb = t1 if t1 - ta <= span + 0.5 * self.h else ta + span
            xb, nb = comparators.rk4_propagate(self.model, xa, ta, tb, self.h, u, p)
            if self._crossing(xb, p, level) is not None:
                return self._locate(xa, ta, tb, u, p, level, n)
            n += nb
            xa, ta = xb, tb
        return _Leg(xa, t1, None, n)

    def _locate(self, xa: FloatArray, ta: float, t1: float, u: FloatArray, p: FloatArray,
                level: float | None, n: int) -> _Leg:
        while ta < t1:
            hh = min(self.h, t1 - ta)
            xb = comparators.rk4_step(self.model, xa, ta, hh, u, p)
            n += 1
            if self._crossing(xb, p, level) is not None:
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
        DT tolerance (order by Jorba-Zou). ``order``: the DT order instead, the step
        then chosen from ``tol`` at that order (:class:`~airship_dt_control.dt.
        TaylorIntegrator`'s adaptive mode at a given order). ``rk4_step`` [s]: the RK4
        step.
        ``rtol``/``atol``: DOP853 tolerances; ``dop853_rhs``: ``"compiled"`` or
        ``"python"`` (see :mod:`airship_sim.comparators`).

    Call :meth:`reset`, then :meth:`advance` once per control tick with the tick's end
    time and the command held over it.
    """

    def __init__(self, scenario: Scenario, *, integrator: str = "dt", tol: float = 1e-12,
                 rk4_step: float = 0.05, rtol: float = 1e-12, atol: float = 1e-12,
                 dop853_rhs: str = "compiled", order: int | None = None) -> None:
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
            self._backend = _DTBackend(self.model, gear, tol, order)
        elif integrator == "rk4":
            self._backend = _RK4Backend(self.model, gear, rk4_step)
        else:
            self._backend = _DOPBackend(self.model, gear, rtol, atol, dop853_rhs)
        self._initial: tuple[FloatArray, MassProperties, FloatArray, float] | None = None
        self.reset()

    # -- set-up ----------------------------------------------------------------------------
    def _params(self, props: MassProperties, altitude: float) -> FloatArray:
        return segment_parameters(self.scenario, props, altitude, self._pidx)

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
        if self._initial is None:  # the scenario's start, computed once
            mass = MassProperties.from_config(self.vehicle).with_heaviness(
                sc.initial.static_heaviness)
            self._initial = (self.initial_state(), mass,
                             self._params(mass, sc.initial.altitude),
                             sc.wind_config.mean_ug_mps)
        state0, self.mass, params0, mean_ug = self._initial
        self.time = 0.0
        self.state = state0.copy()
        self.params = params0.copy()
        self._wind: WindModel | None = None  # a fresh wind, built on first use (wind)
        self._wind_now = (mean_ug, 0.0)
        self.ballast_dropped = sc.ballast_drop is None
        self.outcome = "running"
        self.tick = 0
        #: commands given to :meth:`advance` outside the actuator limits since the reset
        self.limits_exceeded = 0
        #: time at the actuator limits since the reset [s]
        self.limit_durations = LimitDurations()
        #: (tick start [s], tick end [s], input vector) of every tick so far, for replays
        self.schedule: list[tuple[float, float, FloatArray]] = []
        return SimStep(self.time, self.state.copy(), self.outcome, (), Command(), None,
                       LimitStatus(), 0)

    @property
    def wind(self) -> WindModel:
        """The run's wind model (fresh after :meth:`reset`; built when first needed, so a
        :meth:`replay`, which takes its inputs from the recorded schedule, never pays for
        the turbulence generator's set-up)."""
        if self._wind is None:
            self._wind = WindModel(self.scenario.wind_config, analytic_gusts=True)
        return self._wind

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
        """The command clipped to the scenario's actuator limits, and the limits active
        (``command_clamped``: an entry lay beyond its limit by more than LIMIT_TOL)."""
        lim = self.scenario.actuator_limits
        eps = LIMIT_TOL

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
        u[_UIDX["gust_t0"]], u[_UIDX["gust_duration"]] = seg.gust_t0, seg.gust_duration
        u[_UIDX["gust_omega"]] = seg.gust_omega
        u[_UIDX["gust_u"]], u[_UIDX["gust_w"]] = seg.gust_u, seg.gust_w
        u[_UIDX["level_altitude"]] = _NO_LEVEL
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

        ``command`` is the controller's, as it asked for it: it is clamped to the
        scenario's actuator limits here, and counted in :attr:`limits_exceeded` when an
        entry lay beyond its limit by more than :data:`LIMIT_TOL`. Returns the
        :class:`SimStep`; after touchdown or past ``max_time`` it is done and further
        calls raise RuntimeError.
        """
        if self.outcome != "running":
            raise RuntimeError(f"the simulation has ended ({self.outcome}); call reset()")
        if not (math.isfinite(t_next) and t_next > self.time):
            raise ValueError(f"t_next must be finite and after {self.time!r}, got {t_next!r}")
        cmd, status = self._clamp(command)
        t0, x0 = self.time, self.state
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
        onsets = self._limit_onsets(t0, x0, cmd, command, status)
        names = {n for n, _ in onsets}
        status = LimitStatus(status.command_clamped, "swivel_at_limit" in names,
                             status.swivel_rate_limited, status.thrust_at_limit,
                             status.elevator_at_limit)
        durations = self._limit_durations(t0, x0, cmd)
        if status.command_clamped:
            self.limits_exceeded += 1
        self.limit_durations = self.limit_durations + durations
        self.tick += 1
        return SimStep(self.time, x.copy(), self.outcome, tuple(events), cmd, seg, status,
                       n_steps, onsets, durations)

    def _limit_durations(self, t0: float, x0: FloatArray, cmd: Command) -> LimitDurations:
        """Time [s] in the tick [t0, self.time] at each limit with the clamped ``cmd``
        held (:class:`LimitDurations`)."""
        lim = self.scenario.actuator_limits
        tau = self.vehicle.propulsion.swivel_time_constant
        span = self.time - t0
        mu0 = float(x0[IDX["mu_side"]])
        swivel = sum(swivel_time_at(mu0, cmd.side_swivel, b, lim.swivel_rate, tau, span)
                     for b in (lim.side_swivel_min, lim.side_swivel_max))

        def at(v: float, *bounds: float) -> float:
            return span if any(abs(v - b) <= LIMIT_TOL for b in bounds) else 0.0

        return LimitDurations(
            side_swivel=swivel,
            side_lever=at(cmd.side_lever, lim.lever_min, lim.lever_max),
            rear_lever=at(cmd.rear_lever, lim.lever_min, lim.lever_max),
            elevator=at(cmd.elevator, -lim.elevator, lim.elevator),
            swivel_rate_limited=swivel_rate_limited_time(mu0, cmd.side_swivel,
                                                         lim.swivel_rate, tau, span))

    def _limit_onsets(self, t0: float, x0: FloatArray, cmd: Command, raw_cmd: Command,
                      status: LimitStatus) -> tuple[tuple[str, float], ...]:
        """First time in the tick [t0, self.time] each limit is active (exact: held
        commands, and the swivel's closed-form path :func:`swivel_path`)."""
        lim = self.scenario.actuator_limits
        tau = self.vehicle.propulsion.swivel_time_constant
        out: list[tuple[str, float]] = [(n, t0) for n in ("command_clamped", "thrust_at_limit",
                                                          "elevator_at_limit",
                                                          "swivel_rate_limited")
                                        if getattr(status, n)]
        first: float | None = None
        for state, c, raw, lo, hi in (
                ("mu_side", cmd.side_swivel, raw_cmd.side_swivel, lim.side_swivel_min,
                 lim.side_swivel_max),
                ("mu_rear", cmd.rear_swivel, raw_cmd.rear_swivel, lim.rear_swivel_min,
                 lim.rear_swivel_max)):
            for b, beyond in ((lo, raw < lo - 1e-9), (hi, raw > hi + 1e-9)):
                th = swivel_limit_time(float(x0[IDX[state]]), c, b, lim.swivel_rate, tau, t0,
                                       beyond=beyond)
                if th is not None and th <= self.time and (first is None or th < first):
                    first = th
        if first is not None:
            out.append(("swivel_at_limit", first))
        return tuple(out)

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
            ul = u.copy()  # the leg's inputs: the model's level event armed or not
            ul[_UIDX["level_altitude"]] = _NO_LEVEL if level is None else level
            leg = self._backend.propagate(x, t, t_stop, ul, self.params, level)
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


# --- the swivel servo in closed form ---------------------------------------------------


def swivel_path(mu0: float, command: float, rate: float, tau: float,
                dt_: float) -> float:
    """Swivel angle [rad] dt_ [s] after mu0 with ``command`` held (already clamped to the
    range): the model's servo dmu/dt = clamp((command - mu) / tau, -rate, rate) in
    closed form. At the rate limit while |command - mu| > rate tau (a straight line),
    then mu = command - (command - mu_1) exp(-(t - t_1) / tau)."""
    d = command - mu0
    a = abs(d)
    sgn = 1.0 if d >= 0.0 else -1.0
    t_lin = max(a - rate * tau, 0.0) / rate  # time at the rate limit
    if dt_ <= t_lin:
        return mu0 + sgn * rate * dt_
    gap = min(a, rate * tau)
    return command - sgn * gap * math.exp(-(dt_ - t_lin) / tau)


def _swivel_reach_time(a: float, y: float, rate: float, tau: float) -> float:
    """Time [s] the swivel of :func:`swivel_path` takes to move a distance y [rad] towards
    a command a [rad] away (0 <= y; infinite for y >= a, which it only approaches)."""
    if y >= a:
        return math.inf
    lin = max(a - rate * tau, 0.0)  # the distance covered at the rate limit
    if y <= lin:
        return y / rate
    return lin / rate + tau * math.log(min(a, rate * tau) / (a - y))


def swivel_time_at(mu0: float, command: float, bound: float, rate: float, tau: float,
                   dt_: float, eps: float = SWIVEL_LIMIT_EPS) -> float:
    """Time [s] within [0, dt_] that the swivel of :func:`swivel_path` (from mu0 with
    ``command`` held, both rad) spends within eps [rad] of ``bound`` (a range end). The
    path moves monotonically towards the command, so that time is one interval, between
    the times it reaches the near and the far edge of the band (exact inverse of the
    closed form)."""
    d = command - mu0
    if d == 0.0:
        return dt_ if abs(mu0 - bound) <= eps else 0.0
    sgn = 1.0 if d > 0.0 else -1.0
    a = abs(d)
    centre = sgn * (bound - mu0)  # the band's centre as a distance along the path
    y_in, y_out = max(centre - eps, 0.0), centre + eps
    if y_in > y_out or y_in >= a:
        return 0.0
    t_in = min(_swivel_reach_time(a, y_in, rate, tau), dt_)
    t_out = min(_swivel_reach_time(a, y_out, rate, tau), dt_)
    return max(t_out - t_in, 0.0)


def swivel_rate_limited_time(mu0: float, command: float, rate: float, tau: float,
                             dt_: float) -> float:
    """Time [s] within [0, dt_] that the swivel of :func:`swivel_path` moves at its rate
    limit: from the start while |command - mu| > rate * tau."""
    return min(max(abs(command - mu0) - rate * tau, 0.0) / rate, dt_)


def swivel_limit_time(mu0: float, command: float, bound: float, rate: float, tau: float,
                      t0: float, *, beyond: bool = False,
                      eps: float = SWIVEL_LIMIT_EPS) -> float | None:
    """Time >= t0 [s] at which the swivel hits the range end ``bound`` with ``command``
    (clamped to the range) held, or None: the swivel arrives within eps of the end
    (:func:`swivel_path`; it moves monotonically towards the command, so it can reach
    no other end), or it is there already while the raw command lies ``beyond`` the end
    (pushed against the stop). A swivel resting at an end it is commanded to exactly
    (e.g. an unused rear engine at 0 deg) hits nothing."""
    if abs(mu0 - bound) <= eps:
        return t0 if beyond else None
    if abs(command - bound) > 1e-12:
        return None
    a = abs(command - mu0)
    t_lin = max(a - rate * tau, 0.0) / rate
    return t0 + t_lin + tau * math.log(min(a, rate * tau) / eps)


# --- closed loop ------------------------------------------------------------------------


def open_loop_controller(command: Command | Scenario) -> Controller:
    """A controller that always returns ``command`` (the paper's open-loop variants), or
    a scenario's open-loop schedule (the command whose start is the latest not after t)."""
    if isinstance(command, Command):
        fixed = command

        def ctrl(t: float, state: FloatArray, info: ControlInfo) -> Command:
            return fixed
        return ctrl
    sc = command
    if sc.open_loop is None:
        raise ValueError(f"scenario {sc.name!r} has no open_loop section; pass a controller")

    def sched(t: float, state: FloatArray, info: ControlInfo) -> Command:
        c = sc.open_loop_at(t)
        assert c is not None
        return Command(c.side_swivel, c.side_lever, c.rear_swivel, c.rear_lever, c.elevator)
    return sched


def segment_parameters(scenario: Scenario, props: MassProperties, altitude: float,
                       index: dict[str, int] | None = None) -> FloatArray:
    """The airship parameter vector of a segment, as the simulator flies it: mass
    properties ``props``, added masses at the segment's altitude [m] above the field,
    the scenario's actuator limits (which override the vehicle's). ``index``: the
    parameter names' positions, when the caller has them."""
    vehicle = scenario.vehicle
    p = pack_parameters(vehicle, props, segment_altitude=max(altitude, 0.0))
    if index is None:
        index = {n: i for i, n in enumerate(parameter_names(vehicle))}
    lim = scenario.actuator_limits
    for name, value in (("side_mu_min", lim.side_swivel_min),
                        ("side_mu_max", lim.side_swivel_max),
                        ("rear_mu_min", lim.rear_swivel_min),
                        ("rear_mu_max", lim.rear_swivel_max),
                        ("swivel_rate_limit", lim.swivel_rate),
                        ("thrust_min", lim.lever_min), ("thrust_max", lim.lever_max),
                        ("elevator_limit", lim.elevator)):
        p[index[name]] = value
    return p


def tick_times(scenario: Scenario, ticks: str, t_max: float) -> FloatArray:
    """Tick ends (0, t_max] of a simulation: ``"control"``, every control period; or
    ``"segments"``, only where commands can change (the scenario's segment boundaries and
    open-loop schedule starts), at the ends of the gusts' cosine phases (so each tick
    holds at most one gust, which the model carries analytically) and t_max. Both include
    the segment boundaries and the schedule starts; ``"segments"`` needs a wind without
    turbulence (a sampled process needs ticks at its sample interval)."""
    marks = {*scenario.landing.segment_boundaries,
             *(c.start for c in scenario.open_loop_schedule if c.start > 0.0)}
    if ticks == "control":
        dt_tick = scenario.control_period
        n = max(1, math.ceil(t_max / dt_tick - 1e-9))
        marks.update((k + 1) * dt_tick for k in range(n))
    elif ticks == "segments":
        for g in scenario.wind.gusts:  # one gust per tick: the model's analytic slot
            marks.update((g.start, g.start + (2.0 if g.shape == "full" else 1.0) * g.ramp))
        if scenario.wind.turbulence != "none":
            raise ValueError(f"scenario {scenario.name!r} has {scenario.wind.turbulence} "
                             f"turbulence: it needs ticks at its sample interval, not "
                             f"ticks='segments'")
    else:
        raise ValueError(f"ticks must be 'control' or 'segments', got {ticks!r}")
    grid: list[float] = []
    for t in sorted(t for t in marks if 0.0 < t < t_max - 1e-9):
        if not grid or t - grid[-1] > 1e-9:  # (k + 1) dt next to a boundary: one tick end
            grid.append(float(t))
    return np.array([*grid, float(t_max)])


def simulate(scenario: Scenario, controller: Controller | None = None, *,
             integrator: str = "dt", tol: float = 1e-12, rk4_step: float = 0.05,
             rtol: float = 1e-12, atol: float = 1e-12, dop853_rhs: str = "compiled",
             max_time: float | None = None, record: bool = True,
             ticks: str = "control", order: int | None = None) -> SimulationResult:
    """Closed-loop simulation of ``scenario``: ``controller(t, state, info) -> Command``
    is called at every tick (default: the scenario's ``open_loop`` command or schedule).
    Runs until touchdown or ``max_time`` (default: the scenario's).

    ``ticks``: ``"control"`` (default), at the scenario's control rate; ``"segments"``,
    only at segment boundaries and schedule changes (:func:`tick_times`: open-loop runs
    without turbulence, where the integrator then takes its natural steps). With
    ``record`` False only the final state and the events are kept (benchmarks).
    ``order``: the DT order at ``tol`` (see :class:`AirshipSimulator`).
    """
    if controller is None:
        controller = open_loop_controller(scenario)
    sim = AirshipSimulator(scenario, integrator=integrator, tol=tol, rk4_step=rk4_step,
                           rtol=rtol, atol=atol, dop853_rhs=dop853_rhs, order=order)
    t_max = scenario.max_time if max_time is None else max_time
    grid = tick_times(scenario, ticks, t_max)
    wall0 = _time.perf_counter()
    ts: list[float] = [0.0]
    xs: list[FloatArray] = [sim.state.copy()]
    cs: list[FloatArray] = []
    ws: list[tuple[float, float]] = [sim._wind_now]
    events: list[SimEvent] = []
    hit: set[str] = set()
    n_steps = 0
    step: SimStep | None = None
    first_hit: dict[str, float] = {}
    for t_next in grid:
        if t_next <= sim.time + 1e-12:
            continue
        cmd = controller(sim.time, sim.state.copy(), sim.control_info())
        step = sim.advance(float(t_next), cmd)
        n_steps += step.n_steps
        events.extend(step.events)
        hit.update(step.limits.names())
        for name, t_hit in step.limit_times:
            first_hit.setdefault(name, t_hit)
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
        if step.done:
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
        final_state=sim.state.copy(), limit_first_hit=first_hit,
        actuator_limits_exceeded=sim.limits_exceeded,
        saturated_time=sim.limit_durations.saturated(),
        swivel_rate_limited_time=sim.limit_durations.swivel_rate_limited)

