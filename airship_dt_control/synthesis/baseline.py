"""A conventional landing controller: the baseline the DT controller is compared with.

Same vehicle, scenarios and actuator limits as the DT controller, same interface
(:data:`airship_sim.simulation.Controller`: ``controller(t, state, info) -> Command``,
called at the scenario's control rate). A glide-path tracker in four parts:

1. **Reference path** (:class:`ReferencePath`), fixed at the first call from the start
   state: along-track position x_ref(t) of the CV, a quintic from (0, v_0, 0) to the
   target x_T at rest (zero speed and acceleration) at t_x; CV altitude h_ref(t), a
   quintic from (h_0, vz_0, 0) to the hover height h_f (lowest gear point
   ``hover_clearance`` above the field) arriving with the final sink rate v_f at t_f,
   then a straight descent at v_f through the touchdown. t_f = T - clearance / v_f so the
   touchdown falls near the scenario's landing time T; t_x = t_f - ``hover_lead_time``.
2. **Outer loops**, earth axes, cascaded: position P -> velocity PI, with the reference's
   velocity and acceleration fed forward. Along track: a_x = a_ref + k_v (v_ref + c_x - v)
   with c_x = clip(k_p (x_ref - x)) plus the integral; vertically the same on h, with the
   sink limited near the field (a flare: at most v_f + flare_rate * gear height).
   Force wanted from the engines (earth axes, N): F_x = (m + A11) a_x + D(V_r) (hull drag,
   C_D0 V^(2/3) rho/2 u_r |u_r|), F_up = (m + A33) a_up + heaviness * g.
3. **Pitch loop** (PID on theta around the hydrostatic trim): the wanted pitch moment
   M = W (z_G sin th_ref + x_G cos th_ref) - (I w^2 - W z_G) e - 2 zeta w I q - I w^2 e_i
   with I = I_O + A55 about the CV and e = theta - theta_ref, so the closed loop has the
   set natural frequency and damping; the ballast drop's CG shift is in the trim term
   (ControlInfo.mass).
4. **Allocation** (body axes): the elevator takes the feedback moment it can (its moment
   -l_f rho/2 u_r |u_r| (C_Ld S) de); the rear engine, swivelled down, balances the rest of
   the moment about the side pair, which gives the remaining force as a thrust vector
   (magnitude = lever * T_max(V_r), swivel angle). Swivel commands move at most
   ``swivel_rate_margin`` of the rate limit (their distance from the actual swivel stays
   within rate * servo time constant, so the servo never runs at its rate limit); levers
   and elevator stay inside their ranges by ``lever_margin`` / ``elevator_margin``.

The wind seen by the controller is the simulator's (``ControlInfo.wind_u/_w``, the air
data of the real ship), low-passed with ``air_data_time_constant``; it enters only the
airspeed (thrust table, drag and elevator effectiveness), not as a gust feed-forward.
Gains and path numbers: ``msg_configs/baseline.yaml`` (:func:`load_baseline_config`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from airship_sim.atmosphere import STANDARD_GRAVITY, isa_density
from airship_sim.control import Command, ControlInfo
from airship_sim.dynamics import STATE_NAMES
from airship_sim.propulsion import fit_thrust_polynomial, polynomial
from airship_sim.scenario import Scenario
from airship_sim.vehicle import MassProperties, added_masses

from .baseline_config import (
    AllocationConfig,
    AxisLoopConfig,
    BaselineConfig,
    PitchLoopConfig,
    ReferenceConfig,
    VerticalLoopConfig,
    default_baseline_config_path,
    load_baseline_config,
)
from .baseline_reference import ReferencePath

__all__ = [
    "AllocationConfig",
    "AxisLoopConfig",
    "BaselineConfig",
    "BaselineController",
    "BaselineReport",
    "PitchLoopConfig",
    "ReferenceConfig",
    "ReferencePath",
    "VerticalLoopConfig",
    "default_baseline_config_path",
    "load_baseline_config",
    "make_baseline_controller",
]

FloatArray = NDArray[np.float64]
_I = {name: i for i, name in enumerate(STATE_NAMES)}
_PI = math.pi


# --- the controller -----------------------------------------------------------------------


def _wrap(angle: float) -> float:
    """``angle`` [rad] wrapped into (-pi, pi]."""
    return math.pi - (math.pi - angle) % (2.0 * math.pi)


def _distance_to_range(angle: float, lo: float, hi: float) -> float:
    """Angular distance [rad] of the direction ``angle`` from the arc [lo, hi] (lo < hi,
    both within (-pi, pi])."""
    a = _wrap(angle)
    if lo <= a <= hi:
        return 0.0
    return min(abs(_wrap(a - lo)), abs(_wrap(a - hi)))



@dataclass
class BaselineReport:
    """One control cycle of the baseline: time [s], phase (the ``mode``), solve_ms [ms]
    (wall time of the cycle), the references and errors (x_ref, h_ref [m]; along-track and
    altitude errors [m], ref - actual), pitch error [rad], the forces wanted (earth axes:
    force_x along track, force_up [N]; moment [N m]), saturated: whether a lever or the
    elevator hit its allocation bound."""

    time: float
    mode: str
    solve_ms: float
    x_ref: float
    h_ref: float
    along_track_error: float
    altitude_error: float
    pitch_error: float
    force_x: float
    force_up: float
    moment: float
    saturated: bool
    iterations: int = 0
    message: str = ""


@dataclass
class _LoopState:
    integral_x: float = 0.0     # m/s
    integral_z: float = 0.0     # m/s
    integral_theta: float = 0.0  # rad
    wind: tuple[float, float] | None = None
    wind_raw: tuple[float, float] | None = None
    wind_rate: tuple[float, float] = (0.0, 0.0)
    t_prev: float | None = None
    mu_side_cmd: float | None = None
    mu_rear_cmd: float | None = None
    saturated_x: bool = False
    saturated_z: bool = False
    saturated_m: bool = False
    side_reversed: bool = False
    side_force: tuple[float, float] | None = None
    extra: dict[str, float] = field(default_factory=dict)


class BaselineController:
    """The conventional glide-path tracker for ``scenario`` (see the module docstring).

    Call as ``controller(t, state, info) -> Command`` (state: STATE_NAMES, SI). ``reports``
    holds one :class:`BaselineReport` per call; ``last_report`` the latest; ``reference``
    the path (planned at the first call). :meth:`reset` forgets the run.
    """

    def __init__(self, scenario: Scenario, config: BaselineConfig | None = None) -> None:
        self.scenario = scenario
        self.config = config if config is not None else load_baseline_config()
        veh = scenario.vehicle
        self.vehicle = veh
        am = added_masses(veh.hull)
        self._a11, self._a33, self._a55 = am.a11, am.a33, am.a55
        self._drag_area = veh.hull.axial_drag_coefficient * veh.hull.envelope_volume ** (2 / 3)
        coef = fit_thrust_polynomial(veh.propulsion.max_thrust_per_engine,
                                     veh.propulsion.thrust_fit_degree)
        self._tmax_side = tuple(veh.propulsion.side_engines * c for c in coef)
        self._tmax_rear = tuple(coef)
        self._side = veh.propulsion.side_position
        self._rear = veh.propulsion.rear_position
        self._gear = veh.landing_gear.points
        self._servo_tau = veh.propulsion.swivel_time_constant
        self.reports: list[BaselineReport] = []
        self.last_report: BaselineReport | None = None
        self.reference: ReferencePath | None = None
        self._s = _LoopState()

    @property
    def planned_landing_time(self) -> float:
        """The scenario's landing time T [s] (the baseline has no plan of its own)."""
        return float(self.scenario.landing.landing_time)

    def predicted_path(self, t: float, state: FloatArray) -> FloatArray:
        """No predicted path: an empty (0, 3) array."""
        return np.zeros((0, 3))

    def reset(self) -> None:
        """Forget the reference path, integrators and reports (a new run)."""
        self.reports = []
        self.last_report = None
        self.reference = None
        self._s = _LoopState()

    # -- helpers ---------------------------------------------------------------------------
    def _gear_height(self, h: float, theta: float) -> float:
        s, c = math.sin(theta), math.cos(theta)
        return min(h + gx * s - gz * c for gx, gz in self._gear)

    def _plan(self, state: FloatArray) -> ReferencePath:
        th = state[_I["theta"]]
        u, w = state[_I["u"]], state[_I["w"]]
        vx = u * math.cos(th) + w * math.sin(th)
        vz = u * math.sin(th) - w * math.cos(th)
        land = self.scenario.landing
        depth = max(gz for _, gz in self._gear)
        rc = self.config.reference
        ug = self.scenario.wind_config.mean_ug_mps
        rho = float(isa_density(max(-state[_I["z_e"]], 0.0)))
        m_x = (MassProperties.from_config(self.vehicle)
               .with_heaviness(self.scenario.initial.static_heaviness).mass + self._a11)

        def max_decel(v: float) -> float:
            v_air = v - ug
            return (rc.braking_force + 0.5 * rho * self._drag_area * v_air * abs(v_air)) / m_x

        return ReferencePath.plan(state[_I["x_e"]], vx, -state[_I["z_e"]], vz,
                                  land.target_distance, land.landing_time, depth, rc,
                                  max_decel)

    def _pitch_reference(self, v_ref: float, vz_ref: float, ug: float) -> float:
        """theta_ref [rad]: the set pitch plus path_pitch_gain times the reference's flight
        path angle through the air, atan2(vz_ref, v_ref - u_g), faded out below the ground
        speed path_pitch_speed (so the hover and the touchdown are at the set pitch)."""
        rc = self.config.reference
        va = max(v_ref - ug, 1.0)
        fade = min(max(v_ref / rc.path_pitch_speed, 0.0), 1.0)
        gamma = math.atan2(vz_ref, va)
        extra = min(max(rc.path_pitch_gain * gamma * fade, -rc.max_path_pitch),
                    rc.max_path_pitch)
        return rc.pitch + extra

    def _rate_limited(self, target: float, actual: float, lo: float, hi: float) -> float:
        """A swivel command toward ``target`` [rad] within [lo, hi] whose distance from the
        actual swivel keeps the first-order servo below margin * rate limit."""
        lim = self.scenario.actuator_limits
        step = self.config.allocation.swivel_rate_margin * lim.swivel_rate * self._servo_tau
        target = min(max(target, lo), hi)
        return min(max(target, actual - step, lo), actual + step, hi)

    # -- the control law -------------------------------------------------------------------
    def __call__(self, t: float, state: FloatArray, info: ControlInfo) -> Command:
        """One control cycle: the commands for the tick starting at t [s]."""
        t0 = time.perf_counter()
        x = np.asarray(state, dtype=float)
        if not np.all(np.isfinite(x)):
            raise ValueError(f"state is not finite: {x!r}")
        cfg = self.config
        al = cfg.allocation
        lim = self.scenario.actuator_limits
        st = self._s
        if self.reference is None:
            self.reference = self._plan(x)
        ref = self.reference
        dt_c = 0.0 if st.t_prev is None else max(t - st.t_prev, 0.0)
        st.t_prev = t

        # measured state, earth axes
        u, w, q = x[_I["u"]], x[_I["w"]], x[_I["q"]]
        th = x[_I["theta"]]
        s, c = math.sin(th), math.cos(th)
        xe, h = x[_I["x_e"]], -x[_I["z_e"]]
        vx = u * c + w * s
        vz = u * s - w * c  # up
        # air data: low-passed wind, airspeed in body axes
        wind = (info.wind_u, info.wind_w)
        if st.wind is None or al.air_data_time_constant <= 0.0:
            st.wind = wind
            st.wind_rate = (0.0, 0.0)
        else:
            k = 1.0 - math.exp(-dt_c / al.air_data_time_constant)
            st.wind = (st.wind[0] + k * (wind[0] - st.wind[0]),
                       st.wind[1] + k * (wind[1] - st.wind[1]))
            if st.wind_raw is not None and dt_c > 0.0:
                rate = ((wind[0] - st.wind_raw[0]) / dt_c, (wind[1] - st.wind_raw[1]) / dt_c)
                st.wind_rate = (st.wind_rate[0] + k * (rate[0] - st.wind_rate[0]),
                                st.wind_rate[1] + k * (rate[1] - st.wind_rate[1]))
        st.wind_raw = wind
        ug, wg = st.wind
        u_r = u - (ug * c - wg * s)
        w_r = w - (ug * s + wg * c)
        v_air = math.hypot(u_r, w_r)
        rho = float(isa_density(max(h, 0.0)))

        # reference
        x_ref, v_ref, a_ref = ref.along_track(t)
        h_ref, vz_ref, az_ref = ref.vertical(t)
        mass = info.mass
        g = STANDARD_GRAVITY

        # along-track loop: position P -> ground-speed PI (+ reference feed-forward)
        lx = cfg.along_track
        e_x = x_ref - xe
        corr_x = min(max(lx.position_gain * e_x, -lx.max_speed_correction),
                     lx.max_speed_correction)
        ev_x = v_ref + corr_x - vx
        if lx.integral_time > 0.0 and dt_c > 0.0 and not (st.saturated_x and
                                                          ev_x * st.integral_x > 0):
            st.integral_x += ev_x * dt_c / lx.integral_time
            st.integral_x = min(max(st.integral_x, -lx.integral_limit), lx.integral_limit)
        a_x = a_ref + lx.velocity_gain * (ev_x + st.integral_x)

        # vertical loop, with the flare's sink limit near the field
        lz = cfg.vertical
        e_h = h_ref - h
        corr_z = min(max(lz.position_gain * e_h, -lz.max_speed_correction),
                     lz.max_speed_correction)
        vz_cmd = vz_ref + corr_z
        gear_h = self._gear_height(h, th)
        vz_cmd = max(vz_cmd, -(ref.final_descent_rate + lz.flare_rate * max(gear_h, 0.0)))
        ev_z = vz_cmd - vz
        if lz.integral_time > 0.0 and dt_c > 0.0 and not (st.saturated_z and
                                                          ev_z * st.integral_z > 0):
            st.integral_z += ev_z * dt_c / lz.integral_time
            st.integral_z = min(max(st.integral_z, -lz.integral_limit), lz.integral_limit)
        a_up = az_ref + lz.velocity_gain * (ev_z + st.integral_z)

        # forces wanted from the engines, earth axes [N]
        drag = 0.5 * rho * self._drag_area * u_r * abs(u_r)  # opposes u_r (hull axial drag)
        f_x = (mass.mass + self._a11) * a_x + drag * c
        f_up = (mass.mass + self._a33) * a_up + mass.static_heaviness * g
        # gust feed-forward: the air's acceleration carries the ship (Froude-Krylov and
        # added mass, (rho V + A) a_g); cancel that share of it
        rho_v = rho * self.vehicle.hull.envelope_volume
        f_x -= al.gust_feedforward * (rho_v + self._a11) * st.wind_rate[0]
        f_up += al.gust_feedforward * (rho_v + self._a33) * st.wind_rate[1]
        # what the engines can give, roughly: the loops ask no more (anti-windup)
        f_x_c = min(max(f_x, -lx.max_force), lx.max_force)
        f_up_c = min(max(f_up, lz.min_force), lz.max_force)
        clamp_x, clamp_z = f_x_c != f_x, f_up_c != f_up
        f_x, f_up = f_x_c, f_up_c

        # pitch loop: moment wanted from engines and elevator [N m]
        lp = cfg.pitch
        th_ref = self._pitch_reference(v_ref, vz_ref, ug)
        inertia = mass.inertia_cv + self._a55
        weight = mass.mass * g
        k_h = weight * mass.cg_z * math.cos(th_ref)
        om = lp.natural_frequency
        e_th = th - th_ref
        if lp.integral_time > 0.0 and dt_c > 0.0 and not (st.saturated_m and
                                                          e_th * st.integral_theta < 0):
            st.integral_theta += e_th * dt_c / lp.integral_time
            st.integral_theta = min(max(st.integral_theta, -lp.integral_limit),
                                    lp.integral_limit)
        m_trim = weight * (mass.cg_z * math.sin(th_ref) + mass.cg_x * math.cos(th_ref))
        m_fb = -(max(inertia * om * om - k_h, 0.0) * e_th + 2 * lp.damping * om * inertia * q
                 + inertia * om * om * st.integral_theta)

        # elevator: the feedback moment it can give
        fins = self.vehicle.fins
        de_max = al.elevator_margin * lim.elevator
        m_per_rad = -fins.arm * 0.5 * rho * u_r * abs(u_r) * fins.elevator_effectiveness
        de = min(max(m_fb / m_per_rad, -de_max), de_max) if abs(m_per_rad) > 1e-9 else 0.0
        m_elev = m_per_rad * de

        # body-axes force wanted (X forward, U up = -Z) and the thrust moment
        x_b = c * f_x + s * f_up
        u_b = c * f_up - s * f_x
        m_t = m_trim + m_fb - m_elev

        # rear engine: balances the moment about the side pair (the moment has priority:
        # where the side pair cannot give its share of the up-force, it is held at its
        # bound and the rear engine takes the moment alone)
        xs_, zs_ = self._side
        xr_, zr_ = self._rear
        mu_r = x[_I["mu_rear"]]
        cr, sr = math.cos(mu_r), math.sin(mu_r)
        arm = (zr_ - zs_) * cr + (xr_ - xs_) * sr
        tmax_r = float(polynomial(self._tmax_rear, v_air))
        tmax_s = float(polynomial(self._tmax_side, v_air))
        lev_lo, lev_hi = al.lever_margin * lim.lever_min, al.lever_margin * lim.lever_max
        sat_m = False
        if abs(arm) >= al.min_rear_lever_arm:
            t_r = (m_t - zs_ * x_b - xs_ * u_b) / arm
            us_side = u_b - sr * t_r
            us_bound = min(max(us_side, lev_lo * tmax_s), lev_hi * tmax_s)
            if us_bound != us_side:
                t_r = (m_t - zs_ * x_b - xs_ * us_bound) / ((zr_ - zs_) * cr + xr_ * sr)
            lever_r = t_r / tmax_r
            if not lev_lo <= lever_r <= lev_hi:
                sat_m = True
                lever_r = min(max(lever_r, lev_lo), lev_hi)
        else:
            lever_r = 0.0
        t_r = lever_r * tmax_r
        xs = x_b - cr * t_r
        us = u_b - sr * t_r

        # side pair: thrust vector along (xs, us), or reversed thrust along -(xs, us) when
        # the pair must push down (with hysteresis, so the swivel does not hunt); the
        # magnitude is the weighted projection on the actual swivel direction
        mu_lo = lim.side_swivel_min + al.swivel_range_margin
        mu_hi = lim.side_swivel_max - al.swivel_range_margin
        # the swivel follows the low-passed force (it is slow anyway: 5 deg/s); the lever
        # takes the fast part along the actual swivel direction
        if st.side_force is None or al.swivel_filter_time_constant <= 0.0:
            st.side_force = (xs, us)
        else:
            kf = 1.0 - math.exp(-dt_c / al.swivel_filter_time_constant)
            st.side_force = (st.side_force[0] + kf * (xs - st.side_force[0]),
                             st.side_force[1] + kf * (us - st.side_force[1]))
        xf, uf = st.side_force
        phi = math.atan2(uf, xf)
        if math.hypot(xf, uf) > al.min_side_force:
            cost_fwd = _distance_to_range(phi, mu_lo, mu_hi)
            cost_rev = _distance_to_range(phi + _PI, mu_lo, mu_hi)
            if st.side_reversed and cost_fwd < cost_rev - al.branch_hysteresis:
                st.side_reversed = False
            elif not st.side_reversed and cost_rev < cost_fwd - al.branch_hysteresis:
                st.side_reversed = True
        mu_target = _wrap(phi + _PI) if st.side_reversed else phi
        mu_s = x[_I["mu_side"]]
        mu_cmd = self._rate_limited(mu_target, mu_s, mu_lo, mu_hi)
        cs_, ss_ = math.cos(mu_s), math.sin(mu_s)
        wx = al.force_weight_horizontal
        t_s = (wx * xs * cs_ + us * ss_) / (wx * cs_ * cs_ + ss_ * ss_)
        lever_s = t_s / tmax_s
        sat_f = not lev_lo <= lever_s <= lev_hi
        lever_s = min(max(lever_s, lev_lo), lev_hi)
        # anti-windup flags: a saturated vector limits both axes
        st.saturated_x = sat_f or clamp_x or abs(mu_cmd - mu_target) > 1e-6
        st.saturated_z = sat_f or clamp_z
        st.saturated_m = sat_m or abs(de) >= de_max - 1e-12

        mu_r_cmd = self._rate_limited(al.rear_swivel, mu_r,
                                      lim.rear_swivel_min + al.swivel_range_margin,
                                      lim.rear_swivel_max - al.swivel_range_margin)
        cmd = Command(side_swivel=mu_cmd, side_lever=lever_s, rear_swivel=mu_r_cmd,
                      rear_lever=lever_r, elevator=de)
        report = BaselineReport(
            time=t, mode=ref.phase(t), solve_ms=(time.perf_counter() - t0) * 1e3,
            x_ref=x_ref, h_ref=h_ref, along_track_error=e_x, altitude_error=e_h,
            pitch_error=e_th, force_x=f_x, force_up=f_up, moment=m_trim + m_fb,
            saturated=sat_f or sat_m)
        self.last_report = report
        self.reports.append(report)
        return cmd


def make_baseline_controller(scenario: Scenario,
                             config: BaselineConfig | None = None) -> BaselineController:
    """The baseline controller for ``scenario`` with ``config`` (default: the YAML)."""
    return BaselineController(scenario, config)
