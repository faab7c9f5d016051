"""Wind environment: mean wind + Dryden turbulence + discrete 1-cosine gusts, per control tick.

Pure Python + numpy, no ROS, no vehicle data. SI units at the interface.

Frames and sign convention
--------------------------
Earth axes of docs/physics.md: x_E along the approach track (the direction the airship flies to
the landing point), z_E down. The wind is the velocity of the air relative to the ground
in these axes: u_g along +x_E, w_g along +z_E (so w_g > 0 is a downdraft). A *head wind*
blows against the direction of flight, i.e. toward -x_E: a head wind of speed W gives
u_g = -W < 0, and with docs/physics.md's u_r = u - u_gb the airspeed exceeds the ground speed by
W. A tail wind gives u_g = +W.

Wind seen by the integrator
---------------------------
The Taylor-series integrator steps inside control ticks [t_k, t_k + dt], where the wind must
be an analytic function of time. :meth:`WindModel.advance` returns, per tick, a
:class:`WindSegment` that is linear in time,

    u_g(t) = ug0 + ug1 (t - t_ref),  w_g(t) = wg0 + wg1 (t - t_ref),  t in [t_k, t_k + dt],

with t_ref = t_k. Its end values are the tick-boundary values of the total wind, so the
wind is continuous across ticks (the end of one tick is, to rounding, the start of the
next) and its acceleration ug1, wg1 (the gust-acceleration terms of docs/physics.md) is constant
inside a tick and steps at tick boundaries, which are segment boundaries anyway.

The tick-boundary value is the sum of
- the mean wind (constant);
- the Dryden turbulence (:mod:`airship_sim.gusts`), generated at its own fixed sample
  interval T_s on a grid anchored at the first tick's start, and linearly interpolated
  between samples. Samples are produced on demand, each with the altitude and airspeed
  passed to the ``advance`` call that needs it; the value at t_k + dt can need samples
  up to one T_s beyond it, generated with the h and V of the current tick (a look-ahead
  of at most dt + T_s). If dt > T_s the segment is the chord between the boundary values
  and skips the samples in between (content above the tick rate is lost); choose
  T_s <= dt, ideally T_s = dt with ticks on the sample grid, where the segments are exactly
  the interpolant. Variance and correlation are exact at the samples; between samples the
  linear interpolation smooths slightly.
- the discrete 1-cosine gusts, evaluated exactly at each tick boundary, so inside a tick
  the gust is approximated by its chord. The deviation is at most about
  v_m pi^2 dt^2 / (16 t_m^2) (0.15 % of v_m for dt = 0.1 s, t_m = 2 s); the gust slope
  inside a tick is the mean slope over the tick.

Gust penetration along the hull (``TurbulenceConfig.hull_stations``)
--------------------------------------------------------------------
docs/physics.md applies the Dryden gust at one point. Near the ground the vertical scale
L_w = h is 3-30 m, far below the 75 m hull, and a point gust then drives the whole
hull with eddies that in the air cancel along it. With stations the turbulence is a
field frozen in the air (Taylor's hypothesis) that the air carries past the hull at the
airspeed V = max(V_air, V_min): the station d_i metres aft of the leading one sees
now what the leading one saw d_i / V ago, and the wind of a tick boundary is the
weighted mean over the stations,

    u_g(t) = sum_i c_i u_lead(t - d_i / V),  w_g(t) = sum_i c_i w_lead(t - d_i / V).

:meth:`airship_sim.scenario.Scenario.wind_config` weights the stations by the local
cross-section area (c_i ~ r(xi_i)^2): the gust-acceleration terms, Froude-Krylov plus
added mass, dominate a buoyant hull's response and act on it strip by strip in
proportion to the area (slender-body strip theory). What the mean leaves out is the
gradient of the gust along the hull (a pitching gust q_g, as MIL-F-8785C has for
aircraft). The leading station's series is the Dryden process of the point model,
sampled at T_s and interpolated linearly; before the first tick it is generated at
the first tick's h and V for the longest delay at V_min. The mean is the Dryden
process seen through the hull: its variance is the double sum
sum_ij c_i c_j R(|d_i - d_j|) of the autocorrelations (:func:`hull_mean_variance`).

Analytic gust (``WindModel(config, analytic_gusts=True)``, what the simulator uses): the
airship model carries one 1-cosine gust written in time (inputs gust_t0, gust_duration,
gust_omega, gust_u, gust_w of :mod:`airship_sim.dynamics`). In each tick the first gust
whose cosine phase overlaps the tick goes into that slot (:attr:`WindSegment.gust_t0`
...), exactly, and the linear part of the segment carries the rest (mean wind,
turbulence, any other gust as its chord): ug0, ug1 are then the chord of the total wind
minus the slot gust, so the segment still equals the total wind at both tick ends and
:meth:`WindSegment.ug` is the total. Without turbulence and with one gust at a time the
wind is then exact whatever the tick length, so a simulation needs ticks only where its
commands change.
"""

from __future__ import annotations

import bisect
import math
import numbers
from dataclasses import dataclass, field

import numpy as np

from airship_sim.gusts import (
    FT_TO_M,
    KT_TO_MPS,
    MIL_MIN_ALTITUDE_FT,
    W20_KT,
    DrydenParameters,
    DrydenTurbulence,
    dryden_autocorrelation_u,
    dryden_autocorrelation_w,
    one_minus_cosine,
)

__all__ = [
    "GustConfig",
    "TurbulenceConfig",
    "WindConfig",
    "WindHistory",
    "WindModel",
    "WindSample",
    "WindSegment",
    "hull_mean_variance",
]

_GUST_AXES = ("u", "w")
MAX_HULL_STATIONS = 1000
"""Most stations of a gust penetration (:attr:`TurbulenceConfig.hull_stations`)."""


def _cosine_phase(g: GustConfig) -> float:
    """Length [s] of a gust's cosine phase: 2 t_m (full) or t_m (ramp, then held)."""
    return 2.0 * g.ramp_s if g.shape == "full" else g.ramp_s
_GUST_SHAPES = ("full", "ramp")
_DIRECTIONS = ("head", "tail")


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _is_real(value: object) -> bool:
    """A finite real scalar (numpy scalars included, bool excluded)."""
    return (
        isinstance(value, numbers.Real)
        and not isinstance(value, bool | np.bool_)
        and math.isfinite(float(value))
    )


def _finite(
    cls: str, name: str, value: object, *, low: float | None = None, strict: bool = False
) -> float:
    """Validate a finite real number (optionally bounded below) and return it as float."""
    ok = False
    if isinstance(value, int | float) and not isinstance(value, bool):
        v = float(value)
        ok = math.isfinite(v)
        if ok and low is not None:
            ok = v > low if strict else v >= low
        if ok:
            return v
    bound = "" if low is None else f" {'>' if strict else '>='} {low:g}"
    raise ValueError(f"{cls}.{name} must be a finite number{bound}, got {value!r}")


def _choice(cls: str, name: str, value: object, choices: tuple[str, ...]) -> str:
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{cls}.{name} must be one of {', '.join(choices)}; got {value!r}")
    return value


def hull_mean_variance(stations: tuple[tuple[float, float], ...], params: DrydenParameters
                       ) -> tuple[float, float]:
    """Variances [m^2/s^2] of the hull-mean gust (u, w) of frozen Dryden turbulence.

    sum_ij c_i c_j sigma^2 R(|d_i - d_j|) with the normalised autocorrelations of
    :mod:`airship_sim.gusts` in the distance along the flow (see "Gust penetration" in the
    module docstring); the point model (no stations) gives sigma_u^2, sigma_w^2.
    """
    if not stations:
        return params.sigma_u_mps ** 2, params.sigma_w_mps ** 2
    d = np.array([s[0] for s in stations])
    c = np.array([s[1] for s in stations])
    sep = np.abs(d[:, None] - d[None, :])
    ru = dryden_autocorrelation_u(sep, params.L_u_m)
    rw = dryden_autocorrelation_w(sep, params.L_w_m)
    return (float(params.sigma_u_mps ** 2 * c @ ru @ c),
            float(params.sigma_w_mps ** 2 * c @ rw @ c))


@dataclass(frozen=True)
class GustConfig:
    """One discrete 1-cosine gust, v = v_m / 2 (1 - cos(pi (t - t_0) / t_m)).

    Attributes:
        start_s: start time t_0 [s] (simulation time).
        ramp_s: time to peak t_m [s] (> 0). The ``"full"`` shape rises to the peak at
            t_0 + t_m and returns to 0 at t_0 + 2 t_m; ``"ramp"`` (MIL-F-8785C 3.7.4)
            rises over t_m and holds v_m.
        amplitude_mps: peak v_m [m/s], signed along the axis (earth axes: +u along the
            track, i.e. a negative u gust strengthens a head wind; +w down, a downdraft).
        axis: ``"u"`` (x_E, longitudinal) or ``"w"`` (z_E, vertical).
        shape: ``"full"`` (default) or ``"ramp"``.
    """

    start_s: float
    ramp_s: float
    amplitude_mps: float
    axis: str = "w"
    shape: str = "full"

    def __post_init__(self) -> None:
        c = "GustConfig"
        _finite(c, "start_s", self.start_s)
        _finite(c, "ramp_s", self.ramp_s, low=0.0, strict=True)
        _finite(c, "amplitude_mps", self.amplitude_mps)
        _choice(c, "axis", self.axis, _GUST_AXES)
        _choice(c, "shape", self.shape, _GUST_SHAPES)

    def velocity(self, t_s: float | np.ndarray) -> np.ndarray:
        """Gust velocity along :attr:`axis` at time ``t_s`` [s] -> [m/s]."""
        return one_minus_cosine(
            t_s, self.start_s, self.ramp_s, self.amplitude_mps, hold=self.shape == "ramp"
        )


@dataclass(frozen=True)
class TurbulenceConfig:
    """Dryden turbulence, MIL-F-8785C low-altitude form (see :mod:`airship_sim.gusts`).

    Attributes:
        intensity: ``"none"``, ``"light"``, ``"moderate"``, ``"severe"`` (W20 = 0 / 15 / 30
            / 45 kt), or W20 itself as a number in knots (>= 0).
        sample_interval_s: sample interval T_s of the generator [s] (> 0).
        min_airspeed_mps: V_min [m/s] (> 0); the filters use max(V_air, V_min) since they are
            singular at V = 0 (docs/physics.md suggests 1-2 m/s).
        min_altitude_m: altitude clamp [m] (> 0; MIL-F-8785C: 10 ft = 3.048 m).
        hull_stations: gust penetration along the hull (see "Gust penetration" in the
            module docstring): pairs (distance d_i [m] aft of the leading station, weight
            c_i), weights summing to 1; empty (default) is the point model of docs/physics.md.
    """

    intensity: str | float = "light"
    sample_interval_s: float = 0.1
    min_airspeed_mps: float = 1.5
    min_altitude_m: float = MIL_MIN_ALTITUDE_FT * FT_TO_M
    hull_stations: tuple[tuple[float, float], ...] = ()

    def __post_init__(self) -> None:
        c = "TurbulenceConfig"
        if isinstance(self.hull_stations, list):
            object.__setattr__(self, "hull_stations", tuple(self.hull_stations))
        st = self.hull_stations
        if not isinstance(st, tuple) or len(st) > MAX_HULL_STATIONS or any(
                not (isinstance(p, (tuple, list)) and len(p) == 2 and _is_real(p[0])
                     and _is_real(p[1]) and p[0] >= 0.0 and p[1] >= 0.0) for p in st):
            raise ValueError(
                f"{c}.hull_stations must be at most {MAX_HULL_STATIONS} pairs (distance aft"
                f" of the leading station [m] >= 0, weight >= 0), got {self.hull_stations!r}")
        object.__setattr__(self, "hull_stations",
                           tuple((float(d), float(w)) for d, w in st))
        if st and abs(sum(w for _, w in self.hull_stations) - 1.0) > 1e-9:
            raise ValueError(f"{c}.hull_stations: the weights must sum to 1, got "
                             f"{sum(w for _, w in self.hull_stations)!r}")
        if isinstance(self.intensity, str):
            _choice(c, "intensity", self.intensity, tuple(W20_KT))
        elif not (
            _is_number(self.intensity)
            and math.isfinite(float(self.intensity))
            and float(self.intensity) >= 0.0
        ):
            raise ValueError(
                f"{c}.intensity must be one of {', '.join(W20_KT)} or W20 in kt as a finite"
                f" number >= 0; got {self.intensity!r}"
            )
        _finite(c, "sample_interval_s", self.sample_interval_s, low=0.0, strict=True)
        _finite(c, "min_airspeed_mps", self.min_airspeed_mps, low=0.0, strict=True)
        _finite(c, "min_altitude_m", self.min_altitude_m, low=0.0, strict=True)

    @property
    def w20_kt(self) -> float:
        """Wind speed at 20 ft, W20 [kt]."""
        if isinstance(self.intensity, str):
            return W20_KT[self.intensity]
        return float(self.intensity)

    @property
    def w20_mps(self) -> float:
        """Wind speed at 20 ft, W20 [m/s]."""
        return self.w20_kt * KT_TO_MPS


@dataclass(frozen=True)
class WindConfig:
    """Complete wind scenario: mean wind, turbulence, discrete gusts, seed.

    Attributes:
        mean_speed_mps: mean wind speed W [m/s] (>= 0), constant in time and altitude.
        mean_direction: ``"head"`` (u_g = -W, blowing toward -x_E against the approach) or
            ``"tail"`` (u_g = +W).
        turbulence: Dryden settings.
        gusts: discrete gusts (a list is accepted and stored as a tuple).
        seed: seed of ``numpy.random.Generator(PCG64(seed))`` for the turbulence (int >= 0).
    """

    mean_speed_mps: float = 0.0
    mean_direction: str = "head"
    turbulence: TurbulenceConfig = field(default_factory=TurbulenceConfig)
    gusts: tuple[GustConfig, ...] = ()
    seed: int = 0

    def __post_init__(self) -> None:
        c = "WindConfig"
        _finite(c, "mean_speed_mps", self.mean_speed_mps, low=0.0)
        _choice(c, "mean_direction", self.mean_direction, _DIRECTIONS)
        if not isinstance(self.turbulence, TurbulenceConfig):
            raise ValueError(f"{c}.turbulence must be a TurbulenceConfig, got {self.turbulence!r}")
        if isinstance(self.gusts, list):
            object.__setattr__(self, "gusts", tuple(self.gusts))
        if not isinstance(self.gusts, tuple):
            raise ValueError(f"{c}.gusts must be a tuple of GustConfig, got {self.gusts!r}")
        for i, g in enumerate(self.gusts):
            if not isinstance(g, GustConfig):
                raise ValueError(f"{c}.gusts[{i}] must be a GustConfig, got {g!r}")
        if not (isinstance(self.seed, int) and not isinstance(self.seed, bool) and self.seed >= 0):
            raise ValueError(f"{c}.seed must be an integer >= 0, got {self.seed!r}")

    @property
    def mean_ug_mps(self) -> float:
        """Mean wind along x_E [m/s]: -W for a head wind, +W for a tail wind."""
        return -self.mean_speed_mps if self.mean_direction == "head" else self.mean_speed_mps


@dataclass(frozen=True)
class WindSegment:
    """Total wind over one tick, linear in time (earth axes, m/s).

    u_g(t) = ug0 + ug1 (t - t_ref), w_g(t) = wg0 + wg1 (t - t_ref) for t in [t_ref, t_end].

    Attributes:
        t_ref: reference time, the start of the tick t_k [s].
        ug0: u_g at t_ref [m/s].
        ug1: du_g/dt over the tick [m/s^2].
        wg0: w_g at t_ref [m/s] (positive down).
        wg1: dw_g/dt over the tick [m/s^2].
        t_end: end of the tick t_k + dt [s].
    """

    t_ref: float
    ug0: float
    ug1: float
    wg0: float
    wg1: float
    t_end: float
    #: the analytic 1-cosine gust of the tick (all 0: none), added to the linear part:
    #: v = (gust_u, gust_w) (1 - cos(gust_omega s)) / 2, s = clamp(t - gust_t0, 0,
    #: gust_duration); omega = pi / t_m, duration 2 t_m (full) or t_m (ramp, then held)
    gust_t0: float = 0.0
    gust_duration: float = 0.0
    gust_omega: float = 0.0
    gust_u: float = 0.0
    gust_w: float = 0.0

    def gust_shape(self, t: float) -> float:
        """(1 - cos(omega s)) / 2 of the analytic gust at t (0 without one)."""
        s = min(max(t - self.gust_t0, 0.0), self.gust_duration)
        return 0.5 - 0.5 * math.cos(self.gust_omega * s)

    def ug(self, t: float) -> float:
        """u_g(t) [m/s]."""
        return self.ug0 + self.ug1 * (t - self.t_ref) + self.gust_u * self.gust_shape(t)

    def wg(self, t: float) -> float:
        """w_g(t) [m/s]."""
        return self.wg0 + self.wg1 * (t - self.t_ref) + self.gust_w * self.gust_shape(t)


@dataclass(frozen=True)
class WindSample:
    """Wind at one time (earth axes, m/s): total and gust part (total minus mean wind).

    Attributes:
        t: time [s].
        ug, wg: total wind [m/s].
        ug_gust, wg_gust: turbulence plus discrete gusts [m/s].
    """

    t: float
    ug: float
    wg: float
    ug_gust: float
    wg_gust: float


@dataclass(frozen=True)
class WindHistory:
    """Tick-boundary knots of the piecewise-linear wind (earth axes, m/s), for plots and ROS.

    Between knots the wind is linear. ``*_turb`` is the Dryden part, ``*_discrete`` the
    1-cosine gusts, ``*_gust`` their sum; the total is mean + gust.
    """

    t: np.ndarray
    ug: np.ndarray
    wg: np.ndarray
    ug_gust: np.ndarray
    wg_gust: np.ndarray
    ug_turb: np.ndarray
    wg_turb: np.ndarray
    ug_discrete: np.ndarray
    wg_discrete: np.ndarray


class WindModel:
    """Wind at the airship, advanced tick by tick with the airship's altitude and airspeed.

    Usage: call :meth:`advance` once per control tick, in order, with contiguous ticks
    (t_k equal to the previous t_k + dt). The first call anchors the turbulence sample
    grid at its t_k. Calling :meth:`advance` again with the start and length of the last
    tick returns the same segment (idempotent), so a tick can be re-integrated.

    Args:
        config: the wind scenario.
    """

    def __init__(self, config: WindConfig, *, analytic_gusts: bool = False) -> None:
        if not isinstance(config, WindConfig):
            raise ValueError(f"config must be a WindConfig, got {config!r}")
        self.config = config
        self.analytic_gusts = bool(analytic_gusts)
        tc = config.turbulence
        self._mean_u = config.mean_ug_mps
        self._turb = DrydenTurbulence(
            tc.w20_mps,
            tc.sample_interval_s,
            config.seed,
            min_airspeed_mps=tc.min_airspeed_mps,
            min_altitude_m=tc.min_altitude_m,
        )
        self._ts = tc.sample_interval_s
        self._t0: float | None = None
        # gust penetration: delays d_i [m] and weights c_i of the stations; j0 samples of
        # history before t0 (the longest delay at V_min), sample j at t0 + (j - j0) T_s
        self._delay = np.array([d for d, _ in tc.hull_stations], dtype=float)
        self._weight = np.array([c for _, c in tc.hull_stations], dtype=float)
        self._hull = bool(tc.hull_stations)
        d_max = float(np.max(self._delay)) if self._hull else 0.0
        self._j0 = math.ceil(d_max / (tc.min_airspeed_mps * self._ts)) + 1 if d_max > 0 else 0
        # the turbulence samples (u_g, w_g) [m/s] at t0 + (j - j0) T_s, j < _n
        self._buf = np.zeros((2, 0))
        self._n = 0
        # tick-boundary knots
        self._kt: list[float] = []
        self._ku_t: list[float] = []
        self._kw_t: list[float] = []
        self._ku_d: list[float] = []
        self._kw_d: list[float] = []
        self._segments: list[WindSegment] = []

    # -- internals -----------------------------------------------------------------------
    def _discrete(self, t: float) -> tuple[float, float]:
        u = w = 0.0
        for g in self.config.gusts:
            v = float(g.velocity(t))
            if g.axis == "u":
                u += v
            else:
                w += v
        return u, w

    def _sample_to(self, n: int, h: float, V: float) -> None:
        """Draw turbulence samples until there are n (the generator at altitude h [m],
        airspeed V [m/s])."""
        if self._n >= n:
            return
        if self._buf.shape[1] < n:
            grown = np.zeros((2, max(n, 2 * self._buf.shape[1])))
            grown[:, :self._n] = self._buf[:, :self._n]
            self._buf = grown
        while self._n < n:
            self._buf[0, self._n], self._buf[1, self._n] = self._turb.step(h, V)
            self._n += 1

    def _turbulence(self, t: float, h: float, V: float) -> tuple[float, float]:
        assert self._t0 is not None
        if self._hull:
            return self._hull_mean(t, h, V)
        s = (t - self._t0) / self._ts
        j = max(math.floor(s), 0)
        self._sample_to(j + 2, h, V)
        u0, w0 = float(self._buf[0, j]), float(self._buf[1, j])
        f = s - j
        if f <= 0.0:
            return u0, w0
        u1, w1 = float(self._buf[0, j + 1]), float(self._buf[1, j + 1])
        return u0 + f * (u1 - u0), w0 + f * (w1 - w0)

    def _hull_mean(self, t: float, h: float, V: float) -> tuple[float, float]:
        """The station-weighted mean of the leading station's series at t (frozen field
        carried past the hull at max(V, V_min))."""
        assert self._t0 is not None
        s_now = (t - self._t0) / self._ts + self._j0
        self._sample_to(max(math.floor(s_now), 0) + 2, h, V)
        v_eff = max(V, self.config.turbulence.min_airspeed_mps)
        s = np.maximum(s_now - self._delay / (v_eff * self._ts), 0.0)
        j = np.minimum(np.floor(s).astype(np.int64), self._n - 2)
        f = s - j
        seen = self._buf[:, j] + f * (self._buf[:, j + 1] - self._buf[:, j])
        mean = seen @ self._weight
        return float(mean[0]), float(mean[1])

    def _knot(self, t: float, h: float, V: float) -> None:
        ut, wt = self._turbulence(t, h, V)
        ud, wd = self._discrete(t)
        self._kt.append(t)
        self._ku_t.append(ut)
        self._kw_t.append(wt)
        self._ku_d.append(ud)
        self._kw_d.append(wd)

    def _total(self, i: int) -> tuple[float, float]:
        return (
            self._mean_u + (self._ku_t[i] + self._ku_d[i]),
            self._kw_t[i] + self._kw_d[i],
        )

    # -- public --------------------------------------------------------------------------
    @property
    def segments(self) -> tuple[WindSegment, ...]:
        """All segments returned so far, in time order."""
        return tuple(self._segments)

    def turbulence_parameters(self, altitude_m: float) -> DrydenParameters:
        """Dryden intensities and scale lengths used at ``altitude_m`` [m] (clamped)."""
        return self._turb.parameters(altitude_m)

    def advance(
        self, t_k: float, dt: float, altitude_m: float, airspeed_mps: float
    ) -> WindSegment:
        """Wind over the tick [t_k, t_k + dt] as a linear function of time.

        Args:
            t_k: start of the tick [s]; must equal the end of the previous tick.
            dt: tick length [s] (> 0).
            altitude_m: airship altitude h at t_k [m] (for the Dryden scales; clamped).
            airspeed_mps: airspeed V_air at t_k [m/s] (>= 0; V_min applies).

        Returns:
            The :class:`WindSegment` with t_ref = t_k, continuous with the previous one.
            It is valid on any sub-interval of the tick (event-split integration inside a
            tick uses the same segment); repeating the call for the same tick returns it.

        Raises:
            ValueError: non-finite or out-of-range arguments, or a tick that does not
                continue the previous one.
        """
        for name, v in (("t_k", t_k), ("altitude_m", altitude_m)):
            if not _is_real(v):
                raise ValueError(f"{name} must be a finite number, got {v!r}")
        if not (_is_real(dt) and dt > 0.0):
            raise ValueError(f"dt must be a finite number > 0, got {dt!r}")
        if not (_is_real(airspeed_mps) and airspeed_mps >= 0.0):
            raise ValueError(f"airspeed_mps must be a finite number >= 0, got {airspeed_mps!r}")
        t_k, dt = float(t_k), float(dt)
        altitude_m, airspeed_mps = float(altitude_m), float(airspeed_mps)
        t_end = t_k + dt
        if self._t0 is None:
            self._t0 = t_k
            self._knot(t_k, altitude_m, airspeed_mps)
        else:
            last = self._segments[-1] if self._segments else None
            tol = 1e-9 * max(1.0, abs(t_k))
            if (
                last is not None
                and abs(t_k - last.t_ref) <= tol
                and abs(dt - (last.t_end - last.t_ref)) <= tol
            ):
                return last
            t_prev = self._kt[-1]
            if abs(t_k - t_prev) > tol:
                raise ValueError(
                    f"t_k must continue the previous tick (expected {t_prev!r}), got {t_k!r}"
                )
            t_k = t_prev  # remove rounding drift; the start value is the previous end value
            t_end = t_k + dt
        self._knot(t_end, altitude_m, airspeed_mps)
        u0, w0 = self._total(-2)
        u1, w1 = self._total(-1)
        span = t_end - t_k
        slot = self._slot(t_k, t_end) if self.analytic_gusts else None
        if slot is None:
            seg = WindSegment(
                t_ref=t_k, ug0=u0, ug1=(u1 - u0) / span, wg0=w0, wg1=(w1 - w0) / span,
                t_end=t_end,
            )
        else:
            g = slot
            au, aw = (g.amplitude_mps, 0.0) if g.axis == "u" else (0.0, g.amplitude_mps)
            v0, v1 = float(g.velocity(t_k)), float(g.velocity(t_end))
            lu0, lu1 = u0 - (v0 if g.axis == "u" else 0.0), u1 - (v1 if g.axis == "u" else 0.0)
            lw0, lw1 = w0 - (v0 if g.axis == "w" else 0.0), w1 - (v1 if g.axis == "w" else 0.0)
            seg = WindSegment(
                t_ref=t_k, ug0=lu0, ug1=(lu1 - lu0) / span, wg0=lw0, wg1=(lw1 - lw0) / span,
                t_end=t_end, gust_t0=g.start_s, gust_duration=_cosine_phase(g),
                gust_omega=math.pi / g.ramp_s, gust_u=au, gust_w=aw,
            )
        self._segments.append(seg)
        return seg

    def _slot(self, t_k: float, t_end: float) -> GustConfig | None:
        """The first gust whose cosine phase overlaps [t_k, t_end] (analytic mode)."""
        for g in self.config.gusts:
            if g.start_s < t_end and g.start_s + _cosine_phase(g) > t_k:
                return g
        return None

    def sample(self, t: float) -> WindSample:
        """Wind at time ``t`` [s] as the integrator saw it (within the ticks advanced so far).

        Raises:
            ValueError: ``t`` outside the advanced ticks.
        """
        if not self._segments or not (self._kt[0] <= t <= self._kt[-1]):
            span = f"[{self._kt[0]!r}, {self._kt[-1]!r}]" if self._segments else "empty"
            raise ValueError(f"t must lie within the advanced ticks {span}, got {t!r}")
        i = min(max(bisect.bisect_right(self._kt, t) - 1, 0), len(self._kt) - 2)
        f = (t - self._kt[i]) / (self._kt[i + 1] - self._kt[i])

        def lerp(a: list[float]) -> float:
            return a[i] + f * (a[i + 1] - a[i])

        seg = self._segments[i]
        if self.analytic_gusts:
            return WindSample(t=t, ug=seg.ug(t), wg=seg.wg(t), ug_gust=seg.ug(t) - self._mean_u,
                              wg_gust=seg.wg(t))
        ug_gust = lerp(self._ku_t) + lerp(self._ku_d)
        wg_gust = lerp(self._kw_t) + lerp(self._kw_d)
        return WindSample(t=t, ug=seg.ug(t), wg=seg.wg(t), ug_gust=ug_gust, wg_gust=wg_gust)

    def history(self) -> WindHistory:
        """Tick-boundary knots so far (empty arrays before the first :meth:`advance`)."""
        ut = np.array(self._ku_t, dtype=float)
        wt = np.array(self._kw_t, dtype=float)
        ud = np.array(self._ku_d, dtype=float)
        wd = np.array(self._kw_d, dtype=float)
        return WindHistory(
            t=np.array(self._kt, dtype=float),
            ug=self._mean_u + (ut + ud),
            wg=wt + wd,
            ug_gust=ut + ud,
            wg_gust=wt + wd,
            ug_turb=ut,
            wg_turb=wt,
            ug_discrete=ud,
            wg_discrete=wd,
        )

    def turbulence_samples(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Raw Dryden samples on the generator grid: (t [s], u_g [m/s], w_g [m/s]); with
        hull stations the leading station's series, its history before t0 included."""
        n = self._n
        t0 = 0.0 if self._t0 is None else self._t0
        return (
            t0 + self._ts * (np.arange(n, dtype=float) - self._j0),
            self._buf[0, :n].copy(),
            self._buf[1, :n].copy(),
        )
