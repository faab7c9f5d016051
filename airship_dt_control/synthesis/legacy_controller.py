"""Closure of program control: the DT landing controller.

Every control cycle the controller takes the current time t and state x(t)
(the paper's "arbitrary current state"), re-solves the terminal conditions
S(A) = 0 (eq. 12) together with the optimality conditions of the cost
(eq. 13) for the program parameters A, and applies the current value of the
program u(t, A) (eq. 10). The open-loop program so becomes a feedback law
u = u(x, t) (eq. 8).

Equations (12)-(13) are solved as the stationarity of the Lagrangian of
min I(A) subject to S(A) = 0 (the reduced form dI/da = 0 over the parameters
that S leaves free is the same point): Newton steps on the KKT system

    [H  J^T] [dA    ]   [-dI/dA]
    [J  0  ] [lambda] = [-S    ]

with the exact Jacobian J = dS/dA and gradient dI/dA from the engine's
forward-mode sensitivities.

The first (cold) cycle solves in three phases: least-norm Newton steps onto
S(A) = 0 (dI/dA left out), SQP iterations with H the Hessian of the Lagrangian
from differences of its exact gradient, an l1 merit line search and
second-order corrections (S is curved enough that a good step's second-order
violation would otherwise be rejected: the Maratos effect), and Newton steps
back onto S(A) = 0 to the tolerance.

Every later cycle is one real-time iteration: one evaluation at the previous
program from the current state and one KKT step, H the model Hessian (exact
Hessian of the control terms of the cost plus Gauss-Newton of its terminal
terms). The program is written in absolute time, so the previous A is the
right first guess, and the step is the least change of it that restores
S(A) = 0 after the disturbance of the last cycle (one evaluation a cycle: the
cost of the feedback law is that of one propagation with sensitivities).
"Least change" is measured in the model Hessian plus the integral of the squared
change of every command history relative to its range (``rti_change_weight``): the
running cost weighs the swivel only by its rate, so without the second term the
swivel's level had no curvature and one step under turbulence moved the program
from 64 to 237 deg. ``real_time_iteration=False`` iterates every cycle to
convergence instead.

Options (off by default: in light turbulence neither gave a clear gain, see
``msg_configs/synthesis.yaml``). With ``gust_memory`` > 0 the plan's air moves with the
mean wind plus the gust measured now (the ship's air data, ``ControlInfo.wind_u/_w``),
which returns to the mean along a half cosine over twice ``gust_memory`` (the
expectation of a gust of that integral time), so the plan starts from the true
air-relative velocity without carrying the gust to the touchdown. A pitch stabiliser
(``pitch_stabiliser_frequency`` > 0) adds k_theta theta + k_q q to the rear engine's
program, in the plan's model and in the commands alike.

Terminal phase: ``terminal_floor`` seconds before T the touchdown time is
frozen and the horizon shrinks with it (a horizon that kept receding would keep
deferring the descent: the ship would hover just above the ground); in the last
``terminal_hold`` seconds the problem degenerates, so the program is flown as
it stands, without re-solving. The terminal condition asks for a small sink
rate v_touchdown at zero gear height, so the program ends on the ground. The last
metres are flown by the final descent (``final_descent_rate`` > 0,
:mod:`airship_dt_control.synthesis.descent`), which takes over for good once the
lowest gear is below ``final_descent_height`` (after the ballast drop) or below the
height in which it can still stop the sink (``final_descent_stop_deceleration``), when
the terminal phase's plan pitches the ship beyond ``final_descent_pitch_guard`` (the last
seconds' plan slams the attitude to bring down a ship still high), or at T_eff without
a touchdown: a feedback law that sets the thrust vector afresh each cycle and
times a slow descent to meet the ground as the ship passes the set distance (the
program, a plan over the whole horizon, cannot reject the gusts of the last seconds;
its values at T are no trim to hold).
A failed solve keeps the last good program (its value now, within limits)
and is flagged in the cycle report.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from airship_dt_control import modes
from airship_sim import dynamics as dyn
from airship_sim.atmosphere import STANDARD_GRAVITY, isa_density
from airship_sim.config import integer, load_dataclass, quantity
from airship_sim.scenario import Scenario, scenario_dir
from airship_sim.simulation import segment_parameters
from airship_sim.vehicle import MassProperties, VehicleConfig, added_masses, drop_tank

from .descent import DescentPlant, DescentSettings, GustMeter, SinkEnvelope, TerminalDescent
from .problem import LandingProblem, ProblemEvaluation, ProgramLayout, SynthesisWeights

__all__ = ["CycleReport", "DTLandingController", "SynthesisConfig", "load_synthesis_config",
           "pitch_stabiliser_gains"]

FloatArray = NDArray[np.float64]
_Q, _THETA, _X_E, _MU_SIDE = (dyn.STATE_NAMES.index(n)
                              for n in ("q", "theta", "x_e", "mu_side"))
#: the least sine of the side thrust's angle above the horizon in the sink guard's lever
_GUARD_MIN_TILT = 0.3


def _damped_bfgs(b: FloatArray, s: FloatArray, y: FloatArray) -> FloatArray:
    """Damped BFGS update (Powell) of the matrix b with step s and gradient change y,
    kept positive semi-definite; b itself when the update is not defined."""
    bs = b @ s
    sbs = float(s @ bs)
    sy = float(s @ y)
    if sbs <= 1e-12 * float(s @ s):
        b = b + 1e-6 * np.eye(s.size)
        bs = b @ s
        sbs = float(s @ bs)
    if sy < 0.2 * sbs:
        theta = 0.8 * sbs / (sbs - sy)
        y = theta * y + (1.0 - theta) * bs
        sy = float(s @ y)
    if sy <= 0.0 or not np.isfinite(sy):
        return b
    out: FloatArray = b - np.outer(bs, bs) / sbs + np.outer(y, y) / sy
    return out


def _better(a: ProblemEvaluation, b: ProblemEvaluation, tol: float) -> bool:
    """Evaluation a is better than b: feasible where b is not, else the lower cost."""
    fa = a.ok and float(np.max(np.abs(a.constraints))) <= tol
    fb = b.ok and float(np.max(np.abs(b.constraints))) <= tol
    if fa != fb:
        return fa
    return a.ok and (not b.ok or a.cost < b.cost)


def _least_norm_correction(metric: FloatArray, ev: ProblemEvaluation) -> FloatArray:
    """The step d of least d^T M d with S + J d = 0 at the evaluation ``ev`` (in the
    least-squares sense when J M^-1 J^T is singular: a trial point where some terminal
    condition has lost its sensitivity, e.g. a command at its clamp)."""
    jac = ev.constraint_jacobian
    m_inv_jt = np.linalg.lstsq(metric, jac.T, rcond=None)[0]
    return -m_inv_jt @ np.linalg.lstsq(jac @ m_inv_jt, ev.constraints, rcond=None)[0]


@dataclass(frozen=True)
class SynthesisConfig:
    """Settings of the DT synthesis; the deployed ones are ``msg_configs/synthesis.yaml``
    (:func:`load_synthesis_config`), whose values these defaults repeat (a test keeps
    them equal). The program layout is not in the file: it fixes the compiled model."""

    layout: ProgramLayout = field(default_factory=ProgramLayout)
    weights: SynthesisWeights = field(default_factory=SynthesisWeights)
    planning_tol: float = quantity("1", gt=0.0, lt=1e-3, default=1e-9)
    #: t_ref of the programs as a fraction of the scenario's landing time T (0: the
    #: layout's own t_ref); 1/3 gives the default landing's t_ref = 60 s
    time_scale_fraction: float = quantity("1", ge=0.0, le=10.0, default=1.0 / 3.0)
    max_iterations: int = integer(ge=1, le=1000, default=4)  # a cycle without RTI
    first_max_iterations: int = integer(ge=1, le=1000, default=40)  # a cold start's phases
    constraint_tol: float = quantity("1", gt=0.0, default=1e-8)  # ||S||_inf [m, m/s, rad]
    optimality_tol: float = quantity("1", gt=0.0, default=1e-3)  # ||dL/dA||_inf
    #: horizon at which the touchdown time is frozen [s]
    terminal_floor: float = quantity("s", gt=0.0, le=600.0, default=12.0)
    #: last part of the horizon flown without re-solving [s]
    terminal_hold: float = quantity("s", ge=0.0, le=60.0, default=3.0)
    #: after T_eff, the program's final commands held this long before a new plan [s]
    overrun_grace: float = quantity("s", ge=0.0, le=600.0, default=10.0)
    #: the final descent's largest sink rate [m/s] (:meth:`DTLandingController.
    #: final_descent`, below final_descent_height or after T_eff); 0: off, and the
    #: program's commands at T held for overrun_grace, then a new terminal phase
    final_descent_rate: float = quantity("m/s", ge=0.0, le=2.0, default=0.25)
    #: time constant of the final descent's sink-rate loop [s]
    final_descent_time_constant: float = quantity("s", gt=0.0, le=600.0, default=2.0)
    #: the final descent's pitch hold on the rear engine (:func:`pitch_stabiliser_gains`):
    #: closed-loop frequency of the pitch pendulum [rad/s] and damping
    final_descent_pitch_frequency: float = quantity("rad/s", ge=0.0, le=5.0, default=0.35)
    final_descent_pitch_damping: float = quantity("1", ge=0.0, le=5.0, default=0.9)
    #: the lowest gear's height below which (after the ballast drop, when one is
    #: planned) the final descent takes over from the program for good [m] (0: only
    #: after T_eff)
    final_descent_height: float = quantity("m", ge=0.0, le=100.0, default=6.0)
    #: ... or, sinking at v, below v lag + v^2 / (2 a) + margin, the height in which the
    #: final descent can still stop the sink at the deceleration a [m/s^2] (0: off) [m],
    #: lag the engines' time constant [s]; with final_descent_height 0 neither applies
    final_descent_stop_deceleration: float = quantity("m/s^2", ge=0.0, le=10.0, default=0.3)
    final_descent_stop_margin: float = quantity("m", ge=0.0, le=100.0, default=1.0)
    #: in the terminal phase (T_eff frozen), a pitch beyond this hands the ship to the
    #: final descent at once, whatever its height [rad] (0: off)
    final_descent_pitch_guard: float = quantity("rad", ge=0.0, le=math.pi / 2.0,
                                                default=math.radians(8.0))
    #: ... on the pitch predicted this far ahead, theta + q lead [s] (a slam in progress)
    final_descent_pitch_lead: float = quantity("s", ge=0.0, le=60.0, default=2.0)
    #: the final descent's sink envelope min(final_descent_rate, touch rate + slope *
    #: gear height) [m/s, 1/s] (:func:`~airship_dt_control.synthesis.descent.sink_reference`)
    final_descent_touch_rate: float = quantity("m/s", gt=0.0, le=2.0, default=0.06)
    final_descent_slope: float = quantity("1/s", ge=0.0, le=10.0, default=0.04)
    #: off the set distance it waits at this gear height until the ship closes on it [m],
    #: set lower by a gust it climbs back with this time constant [s], at most this [m/s]
    final_descent_hover_height: float = quantity("m", ge=0.0, le=100.0, default=1.5)
    final_descent_hover_time_constant: float = quantity("s", gt=0.0, le=600.0, default=5.0)
    final_descent_climb_rate: float = quantity("m/s", ge=0.0, le=2.0, default=0.3)
    #: from there, the largest sink of its drop timed to meet the ground at the set
    #: distance [m/s], begun at most this long before the ship reaches it [s]
    final_descent_catch_rate: float = quantity("m/s", ge=0.0, le=2.0, default=0.3)
    final_descent_catch_window: float = quantity("s", ge=0.0, le=600.0, default=10.0)
    #: the lowest gear once below this within the capture radius, the envelope to the
    #: ground wherever the ship drifts [m]
    final_descent_commit_height: float = quantity("m", ge=0.0, le=100.0, default=0.3)
    #: leaving the set distance, the capture radius tested on x_E - x_target + lead v_g
    #: (the envelope's time to the ground), the along-track error predicted at touchdown
    #: (0: the error now) [1]
    final_descent_capture_lead: float = quantity("1", ge=0.0, le=2.0, default=1.0)
    #: moving through the capture radius, the sink that meets the ground this far inside
    #: its far edge, when at most the envelope or final_descent_catch_rate, times the
    #: pass weight (calm, gusty; blended like the envelope) [m, 1, 1]
    final_descent_pass_margin: float = quantity("m", ge=0.0, le=1000.0, default=2.0)
    final_descent_pass_weight: float = quantity("1", ge=0.0, le=1.0, default=0.0)
    final_descent_gusty_pass_weight: float = quantity("1", ge=0.0, le=1.0, default=1.0)
    #: within this of the set distance it descends on the envelope [m]
    final_descent_capture: float = quantity("m", ge=0.0, le=1000.0, default=4.0)
    #: the envelope and capture radius in gusts: the calm ones above blended towards these
    #: in proportion to the measured gust rms over final_descent_gust_reference (wholly at
    #: and above it; 0: the calm ones always), the rms of the measured wind's deviations
    #: from its running mean over final_descent_gust_window [m/s, 1/s, m, m/s, s]
    final_descent_gusty_rate: float = quantity("m/s", gt=0.0, le=2.0, default=0.4)
    final_descent_gusty_touch_rate: float = quantity("m/s", gt=0.0, le=2.0, default=0.12)
    final_descent_gusty_slope: float = quantity("1/s", ge=0.0, le=10.0, default=0.08)
    final_descent_gusty_capture: float = quantity("m", ge=0.0, le=1000.0, default=5.0)
    final_descent_gust_reference: float = quantity("m/s", ge=0.0, le=20.0, default=0.5)
    final_descent_gust_window: float = quantity("s", gt=0.0, le=3600.0, default=30.0)
    #: after this long in the final descent it descends on the envelope wherever it is [s]
    final_descent_patience: float = quantity("s", ge=0.0, le=3600.0, default=200.0)
    #: after it, a ship closing on the set distance within this is timed to meet the
    #: ground there (the catch, from any height) [s]
    final_descent_patience_catch_window: float = quantity("s", ge=0.0, le=600.0,
                                                          default=40.0)
    #: closed-loop frequency of its along-track position loop (damping 1) [rad/s]
    final_descent_position_frequency: float = quantity("rad/s", gt=0.0, le=5.0,
                                                       default=0.125)
    #: ... within the capture radius (at least final_descent_position_frequency) [rad/s]
    final_descent_capture_frequency: float = quantity("rad/s", gt=0.0, le=5.0, default=0.3)
    #: its speed command towards the set distance at most this [m/s], and slow enough to
    #: stop there at this deceleration [m/s^2]
    final_descent_speed_cap: float = quantity("m/s", gt=0.0, le=20.0, default=1.0)
    final_descent_braking: float = quantity("m/s^2", gt=0.0, le=10.0, default=0.03)
    #: the side pair's thrust line kept at least this far above the horizontal, forwards or
    #: backwards: lift before along-track force (0: the line of the wanted force, or its
    #: opposite, whichever fits better) [rad]
    final_descent_thrust_elevation: float = quantity("rad", ge=0.0, le=math.pi / 2.0,
                                                     default=math.radians(60.0))
    #: ... drifting away from the set distance more than final_descent_far_distance off,
    #: this instead (more along-track force for the same lift) [rad, m]
    final_descent_far_thrust_elevation: float = quantity("rad", ge=0.0, le=math.pi / 2.0,
                                                         default=math.radians(40.0))
    final_descent_far_distance: float = quantity("m", ge=0.0, le=10000.0, default=15.0)
    #: the sink-rate envelope near the ground (:meth:`DTLandingController.sink_guard`):
    #: time constant [s] of the side pair's correction of a sink beyond
    #: flare_sink_rate [m/s] + flare_rate [1/s] * gear height (0: off)
    flare_time_constant: float = quantity("s", ge=0.0, le=600.0, default=3.0)
    flare_sink_rate: float = quantity("m/s", gt=0.0, le=2.0, default=0.25)
    flare_rate: float = quantity("1/s", ge=0.0, le=10.0, default=0.1)
    regularisation: float = quantity("1", ge=0.0, le=1.0, default=1e-8)
    #: largest change of a command in one step [rad or 1]
    max_step: float = quantity("1", gt=0.0, le=10.0, default=0.5)
    line_search_trials: int = integer(ge=1, le=50, default=6)  # halvings of an SQP step
    #: a cold start through a homotopy (without a drop ahead first; a soft ground
    #: speed when the direct solution leaves the actuator limits)
    cold_start_homotopy: bool = True
    #: a cold solution whose commands leave their limits by more than this [rad or 1]
    #: is solved again through a soft ground speed
    limit_excess_tolerance: float = quantity("1", ge=0.0, default=0.05)
    second_order_corrections: int = integer(ge=0, le=10, default=2)  # per SQP trial step
    hessian_refresh: int = integer(ge=1, le=1000, default=10)  # SQP iterations per FD Hessian
    #: of the largest eigenvalue of the difference Hessian, the floor of the others
    hessian_floor: float = quantity("1", gt=0.0, lt=1.0, default=1e-6)
    #: difference step of a command for the Hessian of a cold start [rad or 1]
    hessian_step: float = quantity("1", gt=0.0, lt=1.0, default=1e-5)
    hard_ground_speed: bool = True   # ground speed 0 at T in S(A) = 0 (else a term of G)
    level_pitch: bool = True         # pitch 0 at T in S(A) = 0 (needs a pitch control)
    #: after the first cycle, one SQP step a cycle from the current state (a
    #: real-time iteration: the next cycle's evaluation checks it) instead of
    #: iterating each cycle to convergence with a line search
    real_time_iteration: bool = True
    #: of the SQP step taken in a real-time iteration
    step_fraction: float = quantity("1", gt=0.0, le=1.0, default=1.0)
    #: weight of dI/dA in a real-time iteration's step. 0 (measured best): the
    #: step is the least change of the program (in the metric of the model
    #: Hessian) that restores S(A) = 0 from the current state, so the program
    #: stays the neighbour of the optimum of the cold start; 0.02 and more
    #: excite large excursions of S (the model Hessian holds only the control
    #: and terminal terms of I, so the optimality part of the step is too long)
    rti_gradient_weight: float = quantity("1", ge=0.0, le=1.0, default=0.0)
    rti_anchor: bool = True          # real-time iterations drawn to the cold start's A
    #: weight of the change of the command histories in a real-time iteration's
    #: metric (:meth:`DTLandingController._change_metric`)
    rti_change_weight: float = quantity("1", ge=0.0, le=1e6, default=1.0)
    #: ||S||_inf of a real-time iteration reported TRACKING
    tracking_tol: float = quantity("1", gt=0.0, default=1e-2)
    #: time between re-solves [s] (0: every control cycle); between them the current
    #: program is applied
    resolve_period: float = quantity("s", ge=0.0, le=60.0, default=0.0)
    #: the pitch stabiliser on the rear engine (:func:`pitch_stabiliser_gains`): the
    #: closed-loop natural frequency of the pitch pendulum [rad/s] (0: off) and damping
    pitch_stabiliser_frequency: float = quantity("rad/s", ge=0.0, le=5.0, default=0.0)
    pitch_stabiliser_damping: float = quantity("1", ge=0.0, le=5.0, default=0.9)
    #: the plan's wind: the measured wind (ControlInfo, the air data) decaying to the
    #: mean wind over this integral time [s] (a half cosine of twice its length, the
    #: expectation of a gust of that correlation time; Dryden's L_u / V is 17-34 s on
    #: the default landing); 0: the mean wind alone
    gust_memory: float = quantity("s", ge=0.0, le=600.0, default=0.0)


def pitch_stabiliser_gains(vehicle: VehicleConfig, props: MassProperties, frequency: float,
                           damping: float) -> tuple[float, float]:
    """Gains (k_theta [1/rad], k_q [s/rad]) of the pitch stabiliser
    lever_rear = program + k_theta theta + k_q q.

    The rear engine, swivelled down at arm x_r aft of the CV, gives the pitch moment
    -T_r x_r lever (nose down for thrust up). With the pitch inertia about the CV
    I = I_O + A55 and the pendulum stiffness of the low CG, W z_G, the gains place the
    pitch mode at ``frequency`` [rad/s] with ``damping``:
    k_theta T_r |x_r| = I omega^2 - W z_G (not below 0), k_q T_r |x_r| = 2 zeta omega I.
    T_r is the full-lever static thrust of one engine (the landing is flown near hover).
    Returns (0, 0) for a frequency of 0.
    """
    if frequency <= 0.0:
        return 0.0, 0.0
    inertia = props.inertia_cv + added_masses(vehicle.hull).a55
    stiffness = props.mass * STANDARD_GRAVITY * props.cg_z
    arm = abs(vehicle.propulsion.rear_position[0])
    moment = float(vehicle.propulsion.max_thrust_per_engine.y[0]) * arm
    k_theta = max(inertia * frequency ** 2 - stiffness, 0.0) / moment
    k_q = 2.0 * damping * frequency * inertia / moment
    return k_theta, k_q


def load_synthesis_config(path: str | Path | None = None) -> SynthesisConfig:
    """The synthesis settings of a YAML file (default ``msg_configs/synthesis.yaml``),
    validated: a ConfigError names the file, the key and what was expected."""
    file = Path(path) if path is not None else scenario_dir().parent / "synthesis.yaml"
    return load_dataclass(SynthesisConfig, file)


@dataclass
class CycleReport:
    """What one control cycle did."""

    time: float
    mode: str  # SOLVED, TRACKING (a real-time iteration), NOT_CONVERGED, HOLD, FORCED_FAILURE
    iterations: int
    solve_ms: float
    constraint_norm: float
    optimality_norm: float
    time_to_go: float
    landing_time: float
    cost: float
    evaluations: int
    message: str = ""
    program: FloatArray = field(default_factory=lambda: np.zeros(0))  # A applied
    #: a FINAL_DESCENT cycle's case of the sink reference (:data:`.descent.BRANCHES`)
    descent_case: str = ""


class DTLandingController:
    """The closed-loop DT landing controller for a scenario.

    Call it as ``controller(t, state)`` with the airship model's state
    (:data:`airship_sim.dynamics.STATE_NAMES`); it returns the commands
    ``{"mu_side_cmd", "lever_side_cmd", "mu_rear_cmd", "lever_rear_cmd",
    "elevator"}`` (rad, fraction of T_max, rad), within the actuator limits.
    ``last_report`` describes the cycle.
    """

    def __init__(self, scenario: Scenario, config: SynthesisConfig | None = None) -> None:
        self.scenario = scenario
        cfg = config if config is not None else load_synthesis_config()
        if cfg.time_scale_fraction > 0.0:
            # the programs' time scale follows the landing: sigma = (T - t) / t_ref starts
            # at 1 / fraction whatever T (well-scaled coefficients for long and short landings)
            t_ref = cfg.time_scale_fraction * float(scenario.landing.landing_time)
            cfg = replace(cfg, layout=replace(cfg.layout, t_ref=t_ref))
        self.config = cfg
        self.vehicle = scenario.vehicle
        self.problem = LandingProblem(self.vehicle, self.config.layout, self.config.weights,
                                      scenario.landing.target_distance,
                                      tol=self.config.planning_tol,
                                      hard_ground_speed=self.config.hard_ground_speed,
                                      level_pitch=self.config.level_pitch,
                                      gust_slot=self.config.gust_memory > 0.0)
        self.t_land = float(scenario.landing.landing_time)
        base = MassProperties.from_config(self.vehicle).with_heaviness(
            scenario.initial.static_heaviness)
        self._props = base
        self._params0 = self._plan_parameters(base, scenario.initial.altitude)
        self._drop_time: float | None = None
        self._drop_altitude: float | None = None
        self._params_after: FloatArray | None = None
        final = base  # the mass properties of the touchdown (after a drop)
        bd = scenario.ballast_drop
        if bd is not None:
            tank = getattr(self.vehicle.ballast, bd.tank, None)
            if tank is not None:
                after = drop_tank(base, tank, min(1.0, bd.mass / tank.mass))
                if bd.trigger == "time":
                    self._drop_time = bd.time
                    self._params_after = self._plan_parameters(after,
                                                               scenario.initial.altitude)
                else:
                    self._drop_altitude = bd.altitude
                    self._params_after = self._plan_parameters(after, bd.altitude)
                final = after
        self._drop_planned = bd is not None
        self._dropped = False
        self._ignore_drop = False  # True while a cold start solves without the drop
        self._replan = False       # the touchdown time was overrun: solve afresh
        self.wind = (scenario.wind_config.mean_ug_mps, 0.0)
        #: the along-track wind measured last (earth axes) [m/s], the mean without air data
        self._air_u = scenario.wind_config.mean_ug_mps
        self.a: FloatArray | None = None
        self.last_good: FloatArray | None = None
        self.last_report: CycleReport | None = None
        self.reports: list[CycleReport] = []
        self.force_failure_at: set[int] = set()  # cycle numbers whose solve fails (tests)
        self._cycle = 0
        self._next_solve = -math.inf
        self._bfgs: FloatArray | None = None
        self._a_ref: FloatArray | None = None  # the cold start's program (RTI anchor)
        self._t_term: float | None = None
        lim = scenario.actuator_limits
        #: the rear engine swivelled down (thrust up), within its range
        self._rear_down = min(math.pi / 2.0, lim.rear_swivel_max)
        self._gust = (0.0, 0.0, 0.0)  # measured gust (u, w) [m/s] and its time [s]
        self._k_pitch = pitch_stabiliser_gains(self.vehicle, base,
                                               cfg.pitch_stabiliser_frequency,
                                               cfg.pitch_stabiliser_damping)
        self._limits = {"mu": (lim.side_swivel_min, lim.side_swivel_max),
                        "lever": (lim.lever_min, lim.lever_max),
                        "rear_lever": (lim.lever_min, lim.lever_max),
                        "elevator": (-lim.elevator, lim.elevator)}
        #: the final descent's law; its plant (masses after the drop, the side pair's
        #: thrust) is also the sink guard's
        self.descent = self._make_descent(final)
        #: the gustiness of the measured wind (the air data, every cycle), which sets the
        #: final descent's envelope (:meth:`GustMeter.envelope`)
        self.gusts = GustMeter(self.config.final_descent_gust_window)
        #: the time the final descent took over before T_eff (:meth:`check_handover`:
        #: the gear below ``final_descent_height`` or its stopping height, or the pitch
        #: guard) [s]; None while the program flies
        self._descent_from: float | None = None

    # -- the parts of one cycle ---------------------------------------------------------
    def _make_descent(self, final: MassProperties) -> TerminalDescent:
        """The final descent's law for the touchdown mass properties ``final`` (after a
        drop): inertias m + A11, m + A33, full-lever static thrusts."""
        cfg, veh = self.config, self.vehicle
        static_thrust = float(veh.propulsion.max_thrust_per_engine.y[0])
        added = added_masses(veh.hull)
        plant = DescentPlant(
            mass_x=final.mass + added.a11, mass_z=final.mass + added.a33,
            heaviness=final.static_heaviness * STANDARD_GRAVITY,
            pair_thrust=2.0 * static_thrust, rear_thrust=static_thrust,
            drag_area=veh.hull.axial_drag_coefficient * veh.hull.envelope_volume ** (2 / 3),
            air_density=float(isa_density(0.0)),
            target=self.scenario.landing.target_distance,
            swivel_range=self._limits["mu"], rear_up=self._rear_down,
            lever_range=self._limits["lever"])
        settings = DescentSettings(
            calm=SinkEnvelope(cfg.final_descent_rate, cfg.final_descent_touch_rate,
                              cfg.final_descent_slope, cfg.final_descent_capture,
                              cfg.final_descent_pass_weight),
            gusty=SinkEnvelope(cfg.final_descent_gusty_rate,
                               cfg.final_descent_gusty_touch_rate,
                               cfg.final_descent_gusty_slope, cfg.final_descent_gusty_capture,
                               cfg.final_descent_gusty_pass_weight),
            gust_reference=cfg.final_descent_gust_reference,
            hover_height=cfg.final_descent_hover_height,
            hover_time_constant=cfg.final_descent_hover_time_constant,
            climb_rate=cfg.final_descent_climb_rate,
            catch_rate=cfg.final_descent_catch_rate,
            catch_window=cfg.final_descent_catch_window,
            commit_height=cfg.final_descent_commit_height,
            capture_lead=cfg.final_descent_capture_lead,
            pass_margin=cfg.final_descent_pass_margin,
            patience=cfg.final_descent_patience,
            patience_catch_window=cfg.final_descent_patience_catch_window,
            time_constant=cfg.final_descent_time_constant,
            position_frequency=cfg.final_descent_position_frequency,
            capture_frequency=cfg.final_descent_capture_frequency,
            speed_cap=cfg.final_descent_speed_cap, braking=cfg.final_descent_braking,
            pitch_gains=pitch_stabiliser_gains(veh, final, cfg.final_descent_pitch_frequency,
                                               cfg.final_descent_pitch_damping),
            thrust_elevation=cfg.final_descent_thrust_elevation,
            far_thrust_elevation=cfg.final_descent_far_thrust_elevation,
            far_distance=cfg.final_descent_far_distance)
        return TerminalDescent(plant, settings)

    def notify_ballast_drop(self, params_after: FloatArray | None = None) -> None:
        """The ballast was dropped: later cycles plan with the new mass properties."""
        self._dropped = True
        if params_after is not None:
            self._params_after = params_after

    def landing_time(self, t: float) -> float:
        """The planned touchdown time T_eff [s].

        Before the terminal phase it is the scenario's T. The terminal phase
        begins ``terminal_floor`` seconds before it (or at once, if T is nearer):
        its touchdown time is then frozen (a receding horizon that kept moving
        would keep deferring the descent and hover above the ground). Overrunning
        it without touchdown (a disturbance) by more than ``overrun_grace``
        starts a new terminal phase, solved afresh; within the grace the commands
        stay those of the program at T (the ship sinks on at about v_touchdown).
        """
        floor = self.config.terminal_floor
        if self._t_term is None:
            if t < self.t_land - floor:
                return self.t_land
            self._t_term = max(self.t_land, t + floor)
        elif (t >= self._t_term + self.config.overrun_grace
              and self.config.final_descent_rate <= 0.0):
            self._t_term = t + floor
            # a new problem (the program's time origin moved): solved afresh
            self._replan = True
        return self._t_term

    def in_hold(self, t: float) -> bool:
        """True in the last ``terminal_hold`` seconds before T_eff: the program
        is applied as it stands, with no re-solve (the problem degenerates as
        the horizon vanishes)."""
        return self.landing_time(t) - t < self.config.terminal_hold

    def phase(self, t: float) -> str:
        """What flies the ship at t without a solve: ``FINAL_DESCENT``
        (:meth:`in_final_descent`, :meth:`final_descent`), ``TERMINAL_HOLD`` (the last
        ``terminal_hold`` seconds, the program as it stands) or ``PROGRAM`` (the current
        program between solves)."""
        if self.in_final_descent(t):
            return modes.FINAL_DESCENT
        return modes.TERMINAL_HOLD if self.in_hold(t) else modes.PROGRAM

    def in_final_descent(self, t: float) -> bool:
        """True when the final descent flies the ship (``final_descent_rate`` > 0): after
        T_eff, or from the cycle :meth:`check_handover` handed it over (the lowest gear
        below ``final_descent_height`` or its stopping height, or the pitch guard)."""
        if self.config.final_descent_rate <= 0.0:
            return False
        return (self._descent_from is not None and t >= self._descent_from) \
            or t > self.landing_time(t)

    def check_handover(self, t: float, state: Any) -> bool:
        """Hand the ship to the final descent for good (after the ballast drop, when one
        is planned: the descent's law is written for the touchdown's mass properties)
        when its lowest gear is below ``final_descent_height``, or below the height in
        which the final descent can still stop its sink v (v lag + v^2 / (2 a) +
        ``final_descent_stop_margin``, a ``final_descent_stop_deceleration``, lag the
        engines' time constant, for the thrust to build up: a plan that trades height
        for braking brought the ship to 6 m sinking at 1.8-2.5 m/s, and the ground met
        it 2-4 s later at 0.85-3 m/s; light seeds 50-99; without the lag, seed 73 was
        handed over at 7.7 m sinking at 2 m/s, its engines reversed, and touched down at
        0.85 m/s), or, in the terminal phase (T_eff frozen), when its pitch
        ``final_descent_pitch_lead`` seconds ahead (theta + q lead) is beyond
        ``final_descent_pitch_guard``: over the last seconds of a vanishing horizon a ship
        still high above the ground is brought down by a plan that slams the attitude
        (light turbulence, seed 19: -19.6 deg and 0.91 m/s at the touchdown, 3 s after the
        handover at 6 m; seed 58: at -3.9 deg/s, handed over on the pitch itself at -8.1
        deg, it touched down at -15.3 deg and 1.27 m/s; on the pitch 2 s ahead it is
        handed over at -2.2 deg, 1.7 s earlier, and touches down at 0.13 m/s). True when
        the final descent flies the ship at t."""
        cfg = self.config
        drop_pending = self._drop_planned and not self._dropped
        if self._descent_from is not None or cfg.final_descent_rate <= 0.0 or drop_pending:
            return self.in_final_descent(t)
        x = np.asarray(state, dtype=float)
        floor = cfg.final_descent_height  # 0: the final descent only after T_eff
        if floor > 0.0 and cfg.final_descent_stop_deceleration > 0.0:
            sink = max(-self.problem.kinematics(x)[0], 0.0)
            lag = self.vehicle.propulsion.engine_time_constant
            floor = max(floor, sink * lag
                        + sink * sink / (2.0 * cfg.final_descent_stop_deceleration)
                        + cfg.final_descent_stop_margin)
        low = floor > 0.0 and self.problem.gear_height(x)[0] < floor
        slam = (cfg.final_descent_pitch_guard > 0.0 and self._t_term is not None
                and abs(float(x[_THETA]) + cfg.final_descent_pitch_lead * float(x[_Q]))
                > cfg.final_descent_pitch_guard)
        if low or slam:
            self._descent_from = float(t)
        return self.in_final_descent(t)

    def fixed_inputs(self) -> dict[str, float]:
        """The synthesis model's inputs that the program does not set: rear engine
        swivelled down, the wind (earth axes: mean wind plus the measured gust decaying,
        :meth:`measure_wind`), the pitch stabiliser's gains."""
        gu, gw, t_gust = self._gust
        span = 2.0 * self.config.gust_memory
        out = {"mu_rear_cmd": self._rear_down,
               "ug0": self.wind[0] + gu, "wg0": self.wind[1] + gw,
               "k_pitch": self._k_pitch[0], "k_pitch_rate": self._k_pitch[1]}
        if span > 0.0:  # the model's gust slot (not compiled in without a memory)
            out.update({"gust_t0": t_gust, "gust_duration": span, "gust_omega": math.pi / span,
                        "gust_u": -gu, "gust_w": -gw})
        return out

    def measure_wind(self, t: float, info: Any = None) -> None:
        """Take the wind measured at t (``info.wind_u``, ``info.wind_w`` [m/s], earth
        axes, as the ship's air data give it) for the plans of this cycle: with
        ``gust_memory`` T_g > 0 the plan's wind starts at it and returns to the mean wind
        along a half cosine of length 2 T_g (the model's analytic gust input), whose
        integral T_g times the gust is the expected drift of a gust of integral time
        T_g. Without a measurement, or with T_g = 0, the plan has the mean wind only."""
        memory = self.config.gust_memory
        if memory <= 0.0 or info is None or not hasattr(info, "wind_u"):
            self._gust = (0.0, 0.0, t)
            return
        self._gust = (float(info.wind_u) - self.wind[0], float(info.wind_w) - self.wind[1],
                      float(t))

    def _plan_parameters(self, props: MassProperties, altitude: float) -> FloatArray:
        """The airship parameters of a planning segment, as the simulator sets them:
        added masses at the segment's altitude [m], the scenario's actuator limits."""
        return segment_parameters(self.scenario, props, altitude)

    def _segments(self, t: float, t_eff: float) -> list[tuple[float, FloatArray]]:
        """The time segments of the horizon [t, T_eff]: (start, parameters)."""
        if self._ignore_drop:
            return [(t, self._params0)]
        if self._dropped and self._params_after is not None:
            return [(t, self._params_after)]
        if self._drop_time is not None and self._params_after is not None:
            if t < self._drop_time < t_eff:
                return [(t, self._params0), (self._drop_time, self._params_after)]
            if t >= self._drop_time:
                return [(t, self._params_after)]
        return [(t, self._params0)]

    def _drop_by_altitude(self) -> tuple[float, FloatArray] | None:
        """The pending ballast drop by altitude: (CV altitude [m], parameters after)."""
        if self._ignore_drop:
            return None
        if self._dropped or self._drop_altitude is None or self._params_after is None:
            return None
        return self._drop_altitude, self._params_after

    def evaluate(self, a: FloatArray, t: float, state: FloatArray) -> ProblemEvaluation:
        """S(A), I(A) and their exact derivatives for program A from (t, state),
        with this cycle's touchdown time, segments and ballast drop."""
        t_eff = self.landing_time(t)
        return self.problem.evaluate(a, t, state, t_eff, self._segments(t, t_eff),
                                     self.fixed_inputs(),
                                     drop_at_altitude=self._drop_by_altitude())

    def _drop_ahead(self, t: float) -> bool:
        """A ballast drop is still to come in the horizon."""
        if self._dropped or self._params_after is None:
            return False
        if self._drop_altitude is not None:
            return True
        return self._drop_time is not None and t < self._drop_time < self.landing_time(t)

    def _initial_guess(self, state: FloatArray) -> FloatArray:
        lay = self.config.layout
        a = np.zeros(lay.size)
        sl = lay.slices()
        names = dyn.STATE_NAMES
        for c, state_name in (("mu", "mu_side"), ("lever", "lever_side")):
            if sl[c].stop > sl[c].start:
                a[sl[c].start] = state[names.index(state_name)]
        return a

    def _gram(self, c: str, s0: float, deriv: bool) -> list[tuple[int, int, float]]:
        """Entries (i, j, value) of the Gram matrix of channel c's monomials sigma^k over
        the horizon, in sigma from 0 to s0 (value integrated in sigma): of the
        programs themselves, or (``deriv``) of their time derivatives."""
        lay = self.config.layout
        idx = range(lay.slices()[c].start, lay.slices()[c].stop)
        out = []
        for i_, i in enumerate(idx):
            for j_, j in enumerate(idx):
                if deriv:
                    if i_ == 0 or j_ == 0:
                        continue
                    pw = i_ + j_ - 2
                    out.append((i, j, i_ * j_ * s0 ** (pw + 1) / (pw + 1) / lay.t_ref ** 2))
                else:
                    pw = i_ + j_
                    out.append((i, j, s0 ** (pw + 1) / (pw + 1)))
        return out

    def _control_hessian(self, t: float, t_eff: float) -> FloatArray:
        """Exact Hessian of the control terms of Phi, integrated over [t, T_eff]."""
        lay, w = self.config.layout, self.config.weights
        s0 = (t_eff - t) / lay.t_ref
        h = np.zeros((lay.size, lay.size))
        el_max = self._limits["elevator"][1]
        rate_max = self.scenario.actuator_limits.swivel_rate
        for c, weight, deriv in (("lever", w.lever, False), ("rear_lever", w.lever, False),
                                 ("elevator", w.elevator / el_max ** 2, False),
                                 ("mu", w.swivel_rate / rate_max ** 2, True)):
            for i, j, val in self._gram(c, s0, deriv):
                h[i, j] += 2.0 * weight * lay.t_ref * val
        return h

    def _change_metric(self, t: float, t_eff: float) -> FloatArray:
        """Metric of a change of the command histories: rti_change_weight times the
        integral over [t, T_eff] of sum_c (delta u_c / range_c)^2, exact for the
        polynomial programs (the Gram matrix of their monomials). It gives every
        coefficient a curvature (the running cost leaves the swivel's level free: it
        weighs only its rate), so that a real-time iteration's least change is
        bounded in every direction."""
        lay = self.config.layout
        s0 = (t_eff - t) / lay.t_ref
        h = np.zeros((lay.size, lay.size))
        for c, (lo, hi) in self._limits.items():
            for i, j, val in self._gram(c, s0, False):
                h[i, j] += lay.t_ref * val / (hi - lo) ** 2
        return self.config.rti_change_weight * h

    def _solve(self, t: float, state: FloatArray, a0: FloatArray, max_iter: int,
               scheme: str = "sqp", exact_hessian: bool = False
               ) -> tuple[FloatArray, ProblemEvaluation, int, int, float]:
        """SQP on (12)-(13): Newton steps on the KKT system with the exact J and
        dI/dA; the Hessian of the Lagrangian is the exact Hessian of the control
        terms plus the Gauss-Newton Hessian of the terminal terms, corrected by
        damped BFGS updates (Powell) for the state-dependent running cost. The
        BFGS correction is kept from cycle to cycle, like A itself.

        ``scheme``: ``"sqp"``, iterations with a line search on an l1 merit
        function; ``"feasibility"``, the same with dI/dA left out (Newton steps of
        least norm onto S(A) = 0, the first phase of a cold start); ``"rti"``,
        one step without a line search (a real-time iteration). With
        ``exact_hessian`` each iteration takes the Hessian of the Lagrangian from
        differences of its exact gradient (n more evaluations), made positive
        definite (it is not kept: the real-time iterations' metric is the model
        Hessian, which follows the shrinking horizon)."""
        cfg = self.config
        rti = scheme == "rti"
        feasibility = scheme == "feasibility"
        t_eff = self.landing_time(t)
        hc = self._control_hessian(t, t_eff)
        if rti:
            hc = hc + self._change_metric(t, t_eff)
        a = a0.copy()
        ev = self.evaluate(a, t, state)
        n_eval = 1
        it = 0
        opt = math.inf
        n = a.size
        h_exact: FloatArray | None = None
        if self._bfgs is None or self._bfgs.shape != (n, n):
            self._bfgs = np.zeros((n, n))
        sigma0 = (t_eff - t) / cfg.layout.t_ref
        scale = np.concatenate([sigma0 ** np.arange(d + 1) for d in cfg.layout.degrees])
        while ev.ok:
            jac = ev.constraint_jacobian
            base = hc + ev.gn_hessian + cfg.regularisation * np.eye(n)
            if exact_hessian:
                if h_exact is None or it % cfg.hessian_refresh == 0:
                    h_exact = self._lagrangian_hessian(ev, scale, t, state)
                    n_eval += n
                hess = h_exact
            else:
                hess = base + self._bfgs
            n_c = ev.constraints.size
            kkt = np.zeros((n + n_c, n + n_c))
            kkt[:n, :n] = hess
            kkt[:n, n:] = jac.T
            kkt[n:, :n] = jac
            g_w = cfg.rti_gradient_weight if rti else (0.0 if feasibility else 1.0)
            grad = g_w * ev.cost_gradient
            if rti and self._a_ref is not None and cfg.rti_anchor:
                # toward the cold start's optimal program: the step is the projection
                # of A_ref onto the linearised S(A) = 0 in the metric of the model
                # Hessian (no drift of A over many disturbed cycles)
                grad = grad + base @ (a - self._a_ref)
            rhs = -np.concatenate([grad, ev.constraints])
            try:
                sol = np.linalg.solve(kkt, rhs)
            except np.linalg.LinAlgError:
                sol = np.linalg.lstsq(kkt, rhs, rcond=None)[0]
            lam = sol[n:]
            grad_l = ev.cost_gradient + jac.T @ lam
            opt = float(np.max(np.abs(grad_l)))
            s_norm = float(np.max(np.abs(ev.constraints)))
            done = s_norm <= cfg.constraint_tol and (feasibility or opt <= cfg.optimality_tol)
            if done or it >= max_iter:
                break
            step = sol[:n]
            # the largest change of a command over the horizon, coefficient by coefficient
            big = float(np.max(np.abs(step) * scale))
            if big > cfg.max_step:
                step *= cfg.max_step / big
            if rti:
                # real-time iteration: one step per cycle, checked by the next
                # cycle's evaluation (from the state the step has led to)
                a = a + cfg.step_fraction * step
                it += 1
                break
            # backtracking on an l1 merit function: cost plus weighted violation
            rho = 10.0 * (1.0 + float(np.max(np.abs(lam))))
            c_w = 0.0 if feasibility else 1.0
            merit0 = c_w * ev.cost + rho * float(np.sum(np.abs(ev.constraints)))
            accepted = False
            alpha = 1.0
            trial = ev
            s_vec = np.zeros(n)
            for _ in range(cfg.line_search_trials):
                s_vec = alpha * step
                trial = self.evaluate(a + s_vec, t, state)
                n_eval += 1
                # second-order corrections (against the Maratos effect: S is so
                # curved that a good step's second-order violation outweighs its
                # decrease of the cost): least-norm steps back onto S(A) = 0 with
                # the trial point's exact Jacobian
                for _soc in range(cfg.second_order_corrections + 1):
                    if not trial.ok:
                        break
                    merit = c_w * trial.cost + rho * float(np.sum(np.abs(trial.constraints)))
                    if merit < merit0:
                        accepted = True
                        break
                    if _soc == cfg.second_order_corrections:
                        break
                    s_vec = s_vec + _least_norm_correction(hess, trial)
                    trial = self.evaluate(a + s_vec, t, state)
                    n_eval += 1
                if accepted:
                    break
                alpha *= 0.5
            it += 1
            if not accepted:
                break
            y_vec = (trial.cost_gradient + trial.constraint_jacobian.T @ lam) - grad_l
            # only the part of the curvature the model Hessian does not hold
            if exact_hessian and h_exact is not None:
                # between refreshes of the difference Hessian: damped BFGS updates of it
                h_exact = _damped_bfgs(h_exact, s_vec, y_vec)
            elif not feasibility:
                self._bfgs = _damped_bfgs(hess - base, s_vec, y_vec - base @ s_vec)
            a = a + s_vec
            ev = trial
        return a, ev, it, n_eval, opt

    def _cold_start(self, t: float, x: FloatArray, a0: FloatArray
                    ) -> tuple[FloatArray, ProblemEvaluation, int, int, float]:
        """The first solve: onto S(A) = 0 (least-norm Newton steps), then SQP toward
        the optimum, then back onto S(A) = 0 to the tolerance (the SQP's line search
        trades a little feasibility for cost), each stage of a homotopy started from
        the optimum of the one before. With a ballast drop ahead, the problem
        without the drop comes first (the drop's step in mass and trim is large
        enough that a start from the current commands alone may end in a poorer
        local optimum). A solution whose program leaves the actuator limits (a
        short horizon from a cold guess can end there) is solved again through a
        stage with the ground speed a soft term of G instead of a terminal
        condition; the better of the two (feasible, then cheaper) is kept."""
        cfg = self.config
        hard = self.problem.hard_ground_speed
        drop = self._drop_ahead(t) and cfg.cold_start_homotopy
        counts = [0, 0]

        def route(stages: list[tuple[bool, bool]]) -> tuple[FloatArray, ProblemEvaluation,
                                                            float]:
            a, opt = a0, math.inf
            ev: ProblemEvaluation | None = None
            for without_drop, soft_ground_speed in stages:
                self._ignore_drop = without_drop
                self.problem.hard_ground_speed = hard and not soft_ground_speed
                try:
                    for scheme, exact in (("feasibility", False), ("sqp", True),
                                          ("feasibility", False)):
                        a, ev, it_, ne_, opt_ = self._solve(t, x, a, cfg.first_max_iterations,
                                                            scheme, exact_hessian=exact)
                        counts[0] += it_
                        counts[1] += ne_
                        if scheme == "sqp":
                            opt = opt_
                finally:
                    self._ignore_drop = False
                    self.problem.hard_ground_speed = hard
            assert ev is not None
            return a, ev, opt

        first = [(True, False)] if drop else []
        best = route([*first, (False, False)])
        if cfg.cold_start_homotopy and hard and \
                self._program_excess(best[0], t) > cfg.limit_excess_tolerance:
            other = route([*first, (False, True), (False, False)])
            if _better(other[1], best[1], cfg.constraint_tol):
                best = other
        a, ev, opt = best
        self._a_ref = a.copy()
        return a, ev, counts[0], counts[1], opt

    def _program_excess(self, a: FloatArray, t: float, n: int = 61) -> float:
        """The largest excess of the program's commands over their limits on [t, T_eff]
        [rad or 1] (0 within them)."""
        lay, t_eff = self.config.layout, self.landing_time(t)
        worst = 0.0
        for tk in np.linspace(t, t_eff, n):
            vals = lay.evaluate(a, float(tk), t_eff)
            for c, (lo, hi) in self._limits.items():
                worst = max(worst, vals[c] - hi, lo - vals[c])
        return worst

    def _lagrangian_hessian(self, ev: ProblemEvaluation, scale: FloatArray, t: float,
                            state: FloatArray) -> FloatArray:
        """Hessian of L = I + lambda^T S by forward differences of the exact
        gradient dL/dA, lambda the least-squares multipliers at A; symmetrised,
        its eigenvalues floored so that it is positive definite."""
        jac, g = ev.constraint_jacobian, ev.cost_gradient
        lam = -np.linalg.lstsq(jac.T, g, rcond=None)[0]
        grad0 = g + jac.T @ lam
        n = ev.a.size
        hess = np.zeros((n, n))
        for j in range(n):
            da = np.zeros(n)
            da[j] = self.config.hessian_step / scale[j]
            ej = self.evaluate(ev.a + da, t, state)
            if not ej.ok:
                raise FloatingPointError(f"Hessian column {j}: {ej.message}")
            hess[:, j] = (ej.cost_gradient + ej.constraint_jacobian.T @ lam - grad0) / da[j]
        hess = 0.5 * (hess + hess.T)
        w, v = np.linalg.eigh(hess)
        floor = self.config.hessian_floor * max(float(np.max(np.abs(w))), 1e-12)
        return (v * np.maximum(w, floor)) @ v.T

    # -- the control law ------------------------------------------------------------------
    def commands(self, t: float, state: Any) -> dict[str, float]:
        """Re-solve (12)-(13) from (t, state) and return the current commands."""
        x = np.asarray(state, dtype=float)
        cfg = self.config
        t0 = time.perf_counter()
        self._cycle += 1
        t_eff = self.landing_time(t)
        first = self.a is None or self._replan
        self._replan = False
        a0 = self._initial_guess(x) if first or self.a is None else self.a
        mode = modes.SOLVED
        message = ""
        try:
            if self._cycle in self.force_failure_at:
                raise FloatingPointError("forced solver failure (test hook)")
            if not np.all(np.isfinite(x)):
                raise ValueError("state is not finite")
            rti = not first and cfg.real_time_iteration
            if first:
                a, ev, iters, n_eval, opt = self._cold_start(t, x, a0)
            else:
                a, ev, iters, n_eval, opt = self._solve(
                    t, x, a0, cfg.max_iterations, "rti" if rti else "sqp")
            s_norm = float(np.max(np.abs(ev.constraints))) if ev.ok else math.inf
            if not ev.ok or not np.all(np.isfinite(a)):
                raise FloatingPointError(ev.message or "planning failed")
            if rti:
                # the residual is the one the step corrects (at the previous program)
                mode = modes.TRACKING if s_norm <= cfg.tracking_tol else modes.NOT_CONVERGED
            elif s_norm > cfg.constraint_tol or opt > cfg.optimality_tol:
                mode = modes.NOT_CONVERGED
            self.a = a
            if s_norm < 1.0:
                self.last_good = a.copy()
            cost = ev.cost
        except (FloatingPointError, ValueError, np.linalg.LinAlgError) as exc:
            mode = modes.FORCED_FAILURE if "forced" in str(exc) else modes.HOLD
            message = str(exc)
            a = self.last_good if self.last_good is not None else a0
            iters, n_eval, s_norm, opt, cost = 0, 0, math.inf, math.inf, math.inf
        solve_ms = (time.perf_counter() - t0) * 1e3
        report = CycleReport(time=t, mode=mode, iterations=iters, solve_ms=solve_ms,
                             constraint_norm=s_norm, optimality_norm=opt,
                             time_to_go=t_eff - t, landing_time=t_eff, cost=cost,
                             evaluations=n_eval, message=message,
                             program=np.array(a, dtype=float))
        self.last_report = report
        self.reports.append(report)
        self.a = a if self.a is None or mode != modes.HOLD else self.a
        return self.program_commands(t, x) if np.all(np.isfinite(a)) else self._hold()

    def _descent_cycle(self, t: float, x: FloatArray) -> dict[str, float]:
        """One cycle of the final descent (:meth:`final_descent`), reported like a solve:
        mode ``FINAL_DESCENT``, no iterations, the law's wall time as ``solve_ms``, the
        sink reference's case and value in the message."""
        t0 = time.perf_counter()
        out = self.final_descent(t, x)
        law = self.descent
        t_eff = self.landing_time(t)
        report = CycleReport(time=t, mode=modes.FINAL_DESCENT, iterations=0,
                             solve_ms=(time.perf_counter() - t0) * 1e3,
                             constraint_norm=math.nan, optimality_norm=math.nan,
                             time_to_go=t_eff - t, landing_time=t_eff, cost=math.nan,
                             evaluations=0, message=f"{law.last_branch}: sink reference "
                             f"{law.last_sink_reference:.3f} m/s",
                             descent_case=law.last_branch)
        self.last_report = report
        self.reports.append(report)
        return out

    def _hold(self) -> dict[str, float]:
        lo = {"mu_side_cmd": self._limits["mu"][0], "lever_side_cmd": 0.0, "elevator": 0.0}
        return {**lo, "mu_rear_cmd": self._rear_down, "lever_rear_cmd": 0.0}

    def __call__(self, t: float, state: Any, info: Any = None) -> Any:
        """The controller callable of :func:`airship_sim.simulation.simulate`."""
        from airship_sim.simulation import Command

        if info is not None and getattr(info, "ballast_dropped", False) and not self._dropped:
            self.notify_ballast_drop()
        if info is not None and hasattr(info, "wind_u"):
            self._air_u = float(info.wind_u)
            self.gusts.update(t, self._air_u, float(getattr(info, "wind_w", 0.0)))
        x = np.asarray(state, dtype=float)
        descending = self.a is not None and self.check_handover(t, x)
        due = self.a is None or (not descending and not self.in_hold(t) and (
            self.config.resolve_period <= 0.0 or t >= self._next_solve - 1e-9))
        if descending:
            out = self._descent_cycle(t, x)
        elif due:
            self.measure_wind(t, info)
            out = self.commands(t, x)
            self._next_solve = t + self.config.resolve_period
        else:
            out = self.program_commands(t, x)
        return Command(side_swivel=out["mu_side_cmd"], side_lever=out["lever_side_cmd"],
                       rear_swivel=out["mu_rear_cmd"], rear_lever=out["lever_rear_cmd"],
                       elevator=out["elevator"])

    def program_commands(self, t: float, state: Any = None) -> dict[str, float]:
        """The current program's commands at t, without re-solving; with the state, the
        rear lever's pitch stabiliser (k_theta theta + k_q q) is added as in the plan and
        the sink-rate envelope's lever (:meth:`sink_guard`); once the final descent flies
        the ship (:meth:`in_final_descent`) they are its commands (:meth:`final_descent`)."""
        a = self.a if self.a is not None else np.zeros(self.config.layout.size)
        t_eff = self.landing_time(t)
        if state is not None and self.in_final_descent(t):
            return self.final_descent(t, state)
        vals = dict(self.config.layout.evaluate(a, t, t_eff))
        if state is not None:
            x = np.asarray(state, dtype=float)
            vals["rear_lever"] = (vals["rear_lever"] + self._k_pitch[0] * float(x[_THETA])
                                  + self._k_pitch[1] * float(x[_Q]))
            vals["lever"] = vals["lever"] + self.sink_guard(x)
        return self._clamped(vals)

    def final_descent(self, t: float, state: FloatArray) -> dict[str, float]:
        """The final descent's commands at t: the law of
        :mod:`airship_dt_control.synthesis.descent` (:attr:`descent`, a slow descent
        over the set distance timed to meet the ground there, the thrust vector set
        afresh each cycle from the wanted force; the program's values are no trim to
        hold), within the actuators' ranges. Call it once a control cycle: the law
        carries its integrals from call to call."""
        x = np.asarray(state, dtype=float)
        hdot, _, v_g, _ = self.problem.kinematics(x)
        vals = self.descent.commands(
            t, theta=float(x[_THETA]), q=float(x[_Q]), x_e=float(x[_X_E]),
            side_swivel=float(x[_MU_SIDE]), climb_rate=hdot, ground_speed=v_g,
            gear_height=self.problem.gear_height(x)[0], wind_u=self._air_u,
            envelope=self.gusts.envelope(self.descent.settings))
        return self._clamped(vals)

    def sink_guard(self, state: FloatArray) -> float:
        """The side lever the sink-rate envelope adds to the program [1].

        Near the ground the sink rate v = -dh/dt (inertial) may be at most
        v_lim = v_f + k_f h_gear (v_f ``flare_sink_rate``, k_f ``flare_rate``, h_gear
        the lowest gear point's height above the field). A gust, or a plan that has
        traded height for braking, that drives the ship down faster is met at once
        with the upward force (m + A33) (v - v_lim) / tau of the side pair (tau
        ``flare_time_constant``), not only through the next cycles' plans, which
        start from the state it leaves (the plan itself knows no ground):
        lever = force / (T_pair sin(mu + theta)), T_pair the pair's full-lever static
        thrust, the sine at least 0.3. Zero inside the envelope (the calm landings).
        """
        cfg = self.config
        if cfg.flare_time_constant <= 0.0:
            return 0.0
        x = np.asarray(state, dtype=float)
        sink = -self.problem.kinematics(x)[0]
        h_gear = self.problem.gear_height(x)[0]
        excess = sink - cfg.flare_sink_rate - cfg.flare_rate * h_gear
        if excess <= 0.0:
            return 0.0
        plant = self.descent.plant
        force = plant.mass_z * excess / cfg.flare_time_constant
        tilt = math.sin(float(x[_MU_SIDE]) + float(x[_THETA]))
        return force / (plant.pair_thrust * max(tilt, _GUARD_MIN_TILT))

    def _clamped(self, vals: dict[str, float]) -> dict[str, float]:
        """Commands from channel values, each within its actuator range."""
        out = {}
        for c, key in (("mu", "mu_side_cmd"), ("lever", "lever_side_cmd"),
                       ("elevator", "elevator"), ("rear_lever", "lever_rear_cmd")):
            lo, hi = self._limits[c]
            out[key] = min(max(vals[c], lo), hi)
        out["mu_rear_cmd"] = self._rear_down
        return out

    def predicted_path(self, t: float, state: Any) -> FloatArray:
        """The current program's predicted path: rows (t, x_E, altitude of the CV)."""
        if self.a is None:
            return np.zeros((0, 3))
        t_eff = self.landing_time(t)
        return self.problem.predicted_path(self.a, t, np.asarray(state, dtype=float), t_eff,
                                           self._segments(t, t_eff), self.fixed_inputs(),
                                           drop_at_altitude=self._drop_by_altitude())

    def with_config(self, **changes: Any) -> DTLandingController:
        """A new controller with some settings changed."""
        return DTLandingController(self.scenario, replace(self.config, **changes))
