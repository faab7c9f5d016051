"""Gust models: Dryden turbulence (MIL-F-8785C low altitude) and the discrete 1-cosine gust.

Pure Python + numpy, no ROS, no vehicle data. SI units at every interface (m, s, m/s);
the MIL-F-8785C altitude formulas are evaluated in feet internally.

Frames
------
Earth axes of docs/physics.md: x_E along the approach track, z_E down. The longitudinal gust
component u_g is along +x_E, the vertical gust component w_g along +z_E (down), so a
positive w_g is a *downdraft*.

Dryden turbulence, MIL-F-8785C section 3.7.2 / 3.7.3, low-altitude form (h < 1000 ft)
-----------------------------------------------------------------------------------
With h in ft and W20 the wind speed at 20 ft (15 / 30 / 45 kt for light / moderate /
severe):

    L_w = h,                  L_u = h / (0.177 + 0.000823 h)^1.2          [ft]
    sigma_w = 0.1 W20,        sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4

and the spectra in temporal frequency omega [rad/s] at airspeed V (one-sided,
integral over omega in [0, inf) equal to sigma^2):

    Phi_u(omega) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
    Phi_w(omega) = sigma_w^2 (L_w / (pi V)) (1 + 3 (L_w omega / V)^2)
                   / (1 + (L_w omega / V)^2)^2

realised by the shaping filters of docs/physics.md

    H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + L_u s / V)
    H_w(s) = sigma_w sqrt(L_w / (pi V)) (1 + sqrt(3) L_w s / V) / (1 + L_w s / V)^2.

The implied autocorrelations in the along-path distance xi = V tau [m] are

    R_u(xi) = sigma_u^2 exp(-xi / L_u)
    R_w(xi) = sigma_w^2 (1 - xi / (2 L_w)) exp(-xi / L_w)

so the integral scale (integral of the normalised autocorrelation over xi >= 0) is L_u for
u and L_w / 2 for w, and the normalised R_u falls to 1/e at xi = L_u.

Discretisation
--------------
Both filters are written in the dimensionless distance tau = xi / L = V t / L, where they
become fixed systems, G_u(p) = 1 / (1 + p) and G_w(p) = (1 + sqrt(3) p) / (1 + p)^2, with a
unit-variance state. One sample step of length T_s advances tau by V T_s / L, evaluated
with the altitude and airspeed current at that step, by the exact discretisation
x_{k+1} = Phi x_k + chol(I - Phi Phi^T) n_k, n_k ~ N(0, I) (exact because the state is
stationary with covariance I). The output is sigma(h) times a unit-variance combination of
the state. At fixed h and V this is exactly the Dryden process sampled at T_s (no
discretisation error in the variance or the correlation); when h and V vary the process
stays unit-variance at every sample (no start-up or variance transients) and its
correlation follows the local L / V, i.e. the filters advance in distance flown through the
air.

Near hover the filters become singular as V -> 0 (docs/physics.md): the airspeed used is
max(V_air, V_min). The altitude is clamped into [h_min, 1000 ft]: MIL-F-8785C uses a 10 ft
minimum, and above 1000 ft the low-altitude form no longer applies (the specification then
blends into the medium/high-altitude model, which is not implemented here; at 1000 ft the
low-altitude form is isotropic, L_u = L_w = 1000 ft, sigma_u = sigma_w).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "FT_TO_M",
    "KT_TO_MPS",
    "LOW_ALTITUDE_MAX_FT",
    "MIL_MIN_ALTITUDE_FT",
    "W20_KT",
    "DrydenParameters",
    "DrydenTurbulence",
    "dryden_autocorrelation_u",
    "dryden_autocorrelation_w",
    "dryden_parameters",
    "one_minus_cosine",
]

FT_TO_M = 0.3048
"""Exact international foot [m]."""
KT_TO_MPS = 1852.0 / 3600.0
"""Knot [m/s]."""
W20_KT: dict[str, float] = {"none": 0.0, "light": 15.0, "moderate": 30.0, "severe": 45.0}
"""Wind speed at 20 ft for the named intensities [kt], MIL-F-8785C fig. 10 / docs/physics.md."""
MIL_MIN_ALTITUDE_FT = 10.0
"""Minimum altitude of the low-altitude formulas, MIL-F-8785C [ft]."""
LOW_ALTITUDE_MAX_FT = 1000.0
"""Upper limit of the low-altitude model, MIL-F-8785C [ft]."""

_SQRT3 = math.sqrt(3.0)
_NOISE_BLOCK = 4096  # rows of 3 standard normals drawn at once; fixed so streams never depend
#                      on how the generator is called


@dataclass(frozen=True)
class DrydenParameters:
    """Dryden scale lengths and intensities at one altitude (SI).

    Attributes:
        altitude_m: altitude actually used, after clamping [m].
        sigma_u_mps: longitudinal RMS intensity sigma_u [m/s].
        sigma_w_mps: vertical RMS intensity sigma_w [m/s].
        L_u_m: longitudinal scale length L_u [m].
        L_w_m: vertical scale length L_w [m].
    """

    altitude_m: float
    sigma_u_mps: float
    sigma_w_mps: float
    L_u_m: float
    L_w_m: float


def dryden_parameters(
    altitude_m: float,
    w20_mps: float,
    *,
    min_altitude_m: float = MIL_MIN_ALTITUDE_FT * FT_TO_M,
) -> DrydenParameters:
    """MIL-F-8785C low-altitude Dryden parameters (section 3.7.3, fig. 10-11 relations).

    Args:
        altitude_m: altitude above ground h [m]; clamped into
            [min_altitude_m, 1000 ft].
        w20_mps: wind speed at 20 ft, W20 [m/s] (>= 0).
        min_altitude_m: lower clamp of the altitude [m] (MIL-F-8785C: 10 ft).

    Returns:
        The intensities and scale lengths in SI units.
    """
    h_ft = min(max(altitude_m, min_altitude_m), LOW_ALTITUDE_MAX_FT * FT_TO_M) / FT_TO_M
    k = 0.177 + 0.000823 * h_ft
    L_w_ft = h_ft
    L_u_ft = h_ft / k**1.2
    sigma_w = 0.1 * w20_mps
    sigma_u = sigma_w / k**0.4
    return DrydenParameters(
        altitude_m=h_ft * FT_TO_M,
        sigma_u_mps=sigma_u,
        sigma_w_mps=sigma_w,
        L_u_m=L_u_ft * FT_TO_M,
        L_w_m=L_w_ft * FT_TO_M,
    )


def dryden_autocorrelation_u(xi_m: np.ndarray | float, L_u_m: float) -> np.ndarray:
    """Normalised Dryden longitudinal autocorrelation R_u(xi) / sigma_u^2 = exp(-xi / L_u).

    Args:
        xi_m: separation along the flight path [m] (>= 0).
        L_u_m: scale length L_u [m].
    """
    xi = np.abs(np.asarray(xi_m, dtype=float))
    return np.asarray(np.exp(-xi / L_u_m))


def dryden_autocorrelation_w(xi_m: np.ndarray | float, L_w_m: float) -> np.ndarray:
    """Normalised Dryden vertical autocorrelation (1 - xi / (2 L_w)) exp(-xi / L_w).

    Args:
        xi_m: separation along the flight path [m] (>= 0).
        L_w_m: scale length L_w [m].
    """
    xi = np.abs(np.asarray(xi_m, dtype=float))
    return np.asarray((1.0 - xi / (2.0 * L_w_m)) * np.exp(-xi / L_w_m))


class DrydenTurbulence:
    """Sample-by-sample Dryden generator (u_g, w_g in earth axes, m/s); see module docstring.

    The generator holds a unit-variance filter state; :meth:`step` advances it by one sample
    interval using the altitude and airspeed current at that step and returns the new
    sample. The noise comes from ``numpy.random.Generator(PCG64(seed))`` in fixed blocks, so
    a seed always gives the same sequence, in any process and however the caller groups its
    steps. The normalised state sequence does not depend on W20, h or V at fixed
    ``Delta tau``; at fixed h and V a different W20 scales the output exactly.

    Args:
        w20_mps: wind speed at 20 ft, W20 [m/s] (0 gives no turbulence).
        sample_interval_s: sample interval T_s [s].
        seed: seed of the PCG64 bit generator (int >= 0).
        min_airspeed_mps: V_min [m/s]; the filters use max(V_air, V_min).
        min_altitude_m: altitude clamp h_min [m].
    """

    def __init__(
        self,
        w20_mps: float,
        sample_interval_s: float,
        seed: int,
        *,
        min_airspeed_mps: float = 1.5,
        min_altitude_m: float = MIL_MIN_ALTITUDE_FT * FT_TO_M,
    ) -> None:
        if not (math.isfinite(w20_mps) and w20_mps >= 0.0):
            raise ValueError(f"w20_mps must be a finite number >= 0, got {w20_mps!r}")
        if not (math.isfinite(sample_interval_s) and sample_interval_s > 0.0):
            raise ValueError(
                f"sample_interval_s must be a finite number > 0, got {sample_interval_s!r}"
            )
        if not (math.isfinite(min_airspeed_mps) and min_airspeed_mps > 0.0):
            raise ValueError(
                f"min_airspeed_mps must be a finite number > 0, got {min_airspeed_mps!r}"
            )
        if not (math.isfinite(min_altitude_m) and min_altitude_m > 0.0):
            raise ValueError(f"min_altitude_m must be a finite number > 0, got {min_altitude_m!r}")
        self.w20_mps = float(w20_mps)
        self.sample_interval_s = float(sample_interval_s)
        self.min_airspeed_mps = float(min_airspeed_mps)
        self.min_altitude_m = float(min_altitude_m)
        self._rng = np.random.Generator(np.random.PCG64(seed))
        self._block: list[list[float]] = []
        self._pos = 0
        # Stationary start: the normalised state has covariance I.
        self._xu, self._xw1, self._xw2 = self._noise()
        self._key: tuple[float, float] | None = None
        self._coef: tuple[float, ...] = ()
        self._params: DrydenParameters | None = None

    # -- internals -----------------------------------------------------------------------
    def _noise(self) -> tuple[float, float, float]:
        if self._pos >= len(self._block):
            self._block = self._rng.standard_normal((_NOISE_BLOCK, 3)).tolist()
            self._pos = 0
        row = self._block[self._pos]
        self._pos += 1
        return row[0], row[1], row[2]

    def _coefficients(self, altitude_m: float, airspeed_mps: float) -> tuple[float, ...]:
        key = (altitude_m, airspeed_mps)
        if key == self._key:
            return self._coef
        p = self.parameters(altitude_m)
        V = max(airspeed_mps, self.min_airspeed_mps)
        # u: first-order, a = exp(-dtau), b = sqrt(1 - a^2)
        tu = V * self.sample_interval_s / p.L_u_m
        au = math.exp(-tu)
        bu = math.sqrt(-math.expm1(-2.0 * tu))
        # w: A = [[0, 1], [-1, -2]] in tau; exp(A tau) = e^-tau [[1+tau, tau], [-tau, 1-tau]]
        tw = V * self.sample_interval_s / p.L_w_m
        e = math.exp(-tw)
        e2 = e * e
        em = -math.expm1(-2.0 * tw)  # 1 - e^-2tau without cancellation
        p11, p12, p21, p22 = e * (1.0 + tw), e * tw, -e * tw, e * (1.0 - tw)
        q11 = em - e2 * (2.0 * tw + 2.0 * tw * tw)  # (I - Phi Phi^T), O(tau^3)
        q12 = 2.0 * tw * tw * e2  # O(tau^2)
        q22 = em + e2 * (2.0 * tw - 2.0 * tw * tw)  # O(tau)
        l22 = math.sqrt(max(q22, 0.0))
        l12 = q12 / l22 if l22 > 0.0 else 0.0
        l11 = math.sqrt(max(q11 - l12 * l12, 0.0))
        self._key = key
        self._params = p
        self._coef = (au, bu, p11, p12, p21, p22, l11, l12, l22, p.sigma_u_mps, p.sigma_w_mps)
        return self._coef

    # -- public --------------------------------------------------------------------------
    def parameters(self, altitude_m: float) -> DrydenParameters:
        """Dryden parameters of this generator's W20 at ``altitude_m`` [m] (clamped)."""
        return dryden_parameters(altitude_m, self.w20_mps, min_altitude_m=self.min_altitude_m)

    def output(self, altitude_m: float) -> tuple[float, float]:
        """Current sample (u_g, w_g) [m/s] scaled with the intensities at ``altitude_m``."""
        p = self.parameters(altitude_m)
        return (
            p.sigma_u_mps * self._xu,
            p.sigma_w_mps * 0.5 * (self._xw1 + _SQRT3 * self._xw2),
        )

    def step(self, altitude_m: float, airspeed_mps: float) -> tuple[float, float]:
        """Advance one sample interval and return the new sample (u_g, w_g) [m/s].

        Args:
            altitude_m: altitude h [m] during this interval (clamped, see module docstring).
            airspeed_mps: airspeed V_air [m/s] during this interval (>= 0; V_min applies).
        """
        if not math.isfinite(altitude_m):
            raise ValueError(f"altitude_m must be finite, got {altitude_m!r}")
        if not (math.isfinite(airspeed_mps) and airspeed_mps >= 0.0):
            raise ValueError(f"airspeed_mps must be a finite number >= 0, got {airspeed_mps!r}")
        au, bu, p11, p12, p21, p22, l11, l12, l22, su, sw = self._coefficients(
            altitude_m, airspeed_mps
        )
        nu, na, nb = self._noise()
        self._xu = au * self._xu + bu * nu
        x1, x2 = self._xw1, self._xw2
        self._xw1 = p11 * x1 + p12 * x2 + l12 * na + l11 * nb
        self._xw2 = p21 * x1 + p22 * x2 + l22 * na
        return su * self._xu, sw * 0.5 * (self._xw1 + _SQRT3 * self._xw2)

    def generate(self, n: int, altitude_m: float, airspeed_mps: float) -> np.ndarray:
        """Current sample followed by ``n`` further steps at fixed h and V.

        Exactly what ``output`` and ``n`` calls of :meth:`step` would return (same stream).

        Returns:
            Array of shape (n + 1, 2): columns u_g, w_g [m/s] at t = 0, T_s, ..., n T_s
            relative to the current sample.
        """
        if n < 0:
            raise ValueError(f"n must be >= 0, got {n!r}")
        out = np.empty((n + 1, 2))
        out[0] = self.output(altitude_m)
        step = self.step
        for i in range(1, n + 1):
            out[i] = step(altitude_m, airspeed_mps)
        return out


def one_minus_cosine(
    t_s: float | np.ndarray,
    start_s: float,
    ramp_s: float,
    amplitude_mps: float,
    *,
    hold: bool = False,
) -> np.ndarray:
    """Discrete 1-cosine gust in time form, v = v_m / 2 (1 - cos(pi (t - t_0) / t_m)).

    Convention (``hold=False``, the default "full" shape): the gust rises from 0 at
    t_0 to its peak v_m at t_0 + t_m and returns to 0 at t_0 + 2 t_m; zero outside. This
    is the classic full 1-cosine gust (e.g. CS-25.341 with gradient distance H = V t_m),
    and the shape used for "multiple discrete gusts" in MIL-F-8785C 3.7.4. With
    ``hold=True`` it is the MIL-F-8785C 3.7.4 ramp form: it rises over t_m and then
    stays at v_m.

    Args:
        t_s: time [s] (scalar or array).
        start_s: start time t_0 [s].
        ramp_s: time to peak t_m [s] (> 0); the full shape lasts 2 t_m.
        amplitude_mps: peak value v_m [m/s] (signed, along the chosen earth axis).
        hold: ramp-and-hold form instead of the full shape.

    Returns:
        Gust velocity [m/s], same shape as ``t_s``. The full shape is C^1 (continuous
        with continuous slope) at both ends.
    """
    t = np.asarray(t_s, dtype=float)
    s = (t - start_s) / ramp_s
    v = 0.5 * amplitude_mps * (1.0 - np.cos(np.pi * np.clip(s, 0.0, 1.0 if hold else 2.0)))
    if hold:
        return np.asarray(v)
    return np.asarray(np.where((s >= 0.0) & (s <= 2.0), v, 0.0))
