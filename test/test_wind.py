"""Tests of the wind environment: Dryden statistics, reproducibility, tick segments, gusts."""

from __future__ import annotations

import itertools
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.fft
from scipy.optimize import brentq

from airship_sim.gusts import (
    KT_TO_MPS,
    DrydenTurbulence,
    dryden_autocorrelation_u,
    dryden_autocorrelation_w,
    dryden_parameters,
    one_minus_cosine,
)
from airship_sim.wind import (
    GustConfig,
    TurbulenceConfig,
    WindConfig,
    WindModel,
)

REPO = Path(__file__).resolve().parents[1]
FT = 0.3048


def spec(h_m: float, w20_kt: float) -> tuple[float, float, float, float]:
    """MIL-F-8785C low-altitude values, written out independently: (sigma_u, sigma_w, L_u, L_w)."""
    h = min(max(h_m / FT, 10.0), 1000.0)  # ft
    sigma_w = 0.1 * w20_kt * 1852.0 / 3600.0
    sigma_u = sigma_w / (0.177 + 0.000823 * h) ** 0.4
    L_u = h / (0.177 + 0.000823 * h) ** 1.2 * FT
    L_w = h * FT
    return sigma_u, sigma_w, L_u, L_w


def autocorrelation(x: np.ndarray, kmax: int) -> np.ndarray:
    """Normalised unbiased empirical autocorrelation for lags 0..kmax (FFT)."""
    x = x - x.mean()
    n = len(x)
    f = scipy.fft.rfft(x, 2 * n)
    r = scipy.fft.irfft(np.abs(f) ** 2)[: kmax + 1] / (n - np.arange(kmax + 1))
    return np.asarray(r / r[0])


def integral_scale(r: np.ndarray, d: float) -> float:
    """Trapezoidal integral of the normalised autocorrelation, lag spacing d [m]."""
    return float(d * (r.sum() - 0.5 * r[0] - 0.5 * r[-1]))


def one_over_e_lag(r: np.ndarray, d: float) -> float:
    """First lag [m] where the normalised autocorrelation falls below 1/e (linear interp.)."""
    k = int(np.argmax(r < math.exp(-1.0)))
    assert k > 0
    return d * ((k - 1) + (r[k - 1] - math.exp(-1.0)) / (r[k - 1] - r[k]))


# The Dryden autocorrelations (MIL-F-8785C spectra, Fourier-transformed):
#   u: exp(-xi/L_u): integral scale L_u, 1/e lag L_u;
#   w: (1 - xi/(2 L_w)) exp(-xi/L_w): integral scale L_w/2, 1/e lag C_W L_w with
C_W = brentq(lambda y: (1.0 - y / 2.0) * math.exp(-y) - math.exp(-1.0), 0.1, 1.9)


def test_dryden_parameters_match_mil_formulas() -> None:
    for h in (1.0, 3.048, 10.0, 30.0, 120.0, 304.8, 500.0):
        for kt in (15.0, 30.0, 45.0):
            p = dryden_parameters(h, kt * KT_TO_MPS)
            su, sw, lu, lw = spec(h, kt)
            assert p.sigma_u_mps == pytest.approx(su, rel=1e-12)
            assert p.sigma_w_mps == pytest.approx(sw, rel=1e-12)
            assert p.L_u_m == pytest.approx(lu, rel=1e-12)
            assert p.L_w_m == pytest.approx(lw, rel=1e-12)
    # hand values at 30 m (98.4 ft), light: L_u ~ 500 ft, sigma_w = 1.5 kt
    p = dryden_parameters(30.0, 15.0 * KT_TO_MPS)
    assert p.L_u_m == pytest.approx(152.46, abs=0.01)
    assert p.sigma_w_mps == pytest.approx(0.7717, abs=1e-4)
    assert p.sigma_u_mps == pytest.approx(1.3267, abs=1e-4)
    # isotropic at the top of the low-altitude model
    p = dryden_parameters(1000.0 * FT, 1.0)
    assert p.L_u_m == pytest.approx(p.L_w_m) and p.sigma_u_mps == pytest.approx(p.sigma_w_mps)
    # the clamp below 10 ft
    assert dryden_parameters(0.0, 1.0) == dryden_parameters(10.0 * FT, 1.0)


@pytest.mark.parametrize(
    ("intensity", "h", "V", "Ts", "seed"),
    [("light", 30.0, 12.0, 0.25, 11), ("moderate", 100.0, 20.0, 0.5, 12)],
)
def test_dryden_sigmas_and_correlation_lengths(
    intensity: str, h: float, V: float, Ts: float, seed: int
) -> None:
    """2^20 samples at fixed h, V (about 20,000 L_u and 100,000 L_w of flight)."""
    w20_kt = {"light": 15.0, "moderate": 30.0}[intensity]
    su, sw, lu, lw = spec(h, w20_kt)
    gen = DrydenTurbulence(w20_kt * KT_TO_MPS, Ts, seed)
    x = gen.generate(2**20, h, V)
    d = V * Ts  # distance between samples [m]
    assert lw / d >= 9.0  # enough samples per scale for the trapezoid and the 1/e lag

    assert np.std(x[:, 0]) == pytest.approx(su, rel=0.10)
    assert np.std(x[:, 1]) == pytest.approx(sw, rel=0.10)
    assert abs(np.mean(x[:, 0])) < 0.1 * su and abs(np.mean(x[:, 1])) < 0.1 * sw

    # integral scales from the autocorrelation integrated to 3 scale lengths, divided by
    # the exact Dryden value of that truncated integral (u: 1 - e^-3 of L_u)
    ru = autocorrelation(x[:, 0], int(3 * lu / d))
    assert integral_scale(ru, d) / (1.0 - math.exp(-3.0)) == pytest.approx(lu, rel=0.10)
    assert one_over_e_lag(ru, d) == pytest.approx(lu, rel=0.10)

    rw = autocorrelation(x[:, 1], int(4 * lw / d))
    # truncated integral of the Dryden R_w to xi = a L_w: L_w/2 (1 + e^-a (a - 1)), a = 4
    trunc = 0.5 * (1.0 + math.exp(-4.0) * 3.0)
    assert integral_scale(rw, d) / trunc == pytest.approx(lw, rel=0.10)
    assert one_over_e_lag(rw, d) / C_W == pytest.approx(lw, rel=0.10)

    # the whole autocorrelation shape, not just one number
    lags = d * np.arange(len(ru))
    assert np.max(np.abs(ru - dryden_autocorrelation_u(lags, lu))) < 0.05
    lags = d * np.arange(len(rw))
    assert np.max(np.abs(rw - dryden_autocorrelation_w(lags, lw))) < 0.05


def test_sigma_through_wind_model_ticks() -> None:
    """The tick path (advance with dt = T_s) carries the same statistics, mean removed."""
    cfg = WindConfig(
        mean_speed_mps=4.0,
        turbulence=TurbulenceConfig(intensity="moderate", sample_interval_s=0.25),
        seed=5,
    )
    model = WindModel(cfg)
    h, V = 40.0, 15.0
    for k in range(100_000):
        model.advance(0.25 * k, 0.25, h, V)
    hist = model.history()
    su, sw, _, _ = spec(h, 30.0)
    assert np.mean(hist.ug) == pytest.approx(-4.0, abs=0.1 * su)
    assert np.std(hist.ug_gust) == pytest.approx(su, rel=0.10)
    assert np.std(hist.wg) == pytest.approx(sw, rel=0.10)
    np.testing.assert_array_equal(hist.ug, -4.0 + hist.ug_gust)


def test_variance_follows_altitude_during_a_descent() -> None:
    """With h and V changing every sample the output stays sigma(h)-scaled, unit variance."""
    gen = DrydenTurbulence(30.0 * KT_TO_MPS, 0.1, 3)
    n = 2**18
    t = 0.1 * np.arange(n)
    hs = 60.0 + 50.0 * np.cos(2 * np.pi * t / 600.0)
    Vs = 8.0 + 6.0 * np.sin(2 * np.pi * t / 900.0)
    zu = np.empty(n)
    zw = np.empty(n)
    for i in range(n):
        u, w = gen.step(float(hs[i]), float(Vs[i]))
        p = gen.parameters(float(hs[i]))
        zu[i] = u / p.sigma_u_mps
        zw[i] = w / p.sigma_w_mps
    assert np.std(zu) == pytest.approx(1.0, rel=0.10)
    assert np.std(zw) == pytest.approx(1.0, rel=0.10)


def test_generate_equals_step_and_intensity_scales_exactly() -> None:
    a = DrydenTurbulence(15.0 * KT_TO_MPS, 0.1, 7).generate(5000, 50.0, 10.0)
    g = DrydenTurbulence(15.0 * KT_TO_MPS, 0.1, 7)
    b = np.array([g.output(50.0)] + [g.step(50.0, 10.0) for _ in range(5000)])
    np.testing.assert_array_equal(a, b)
    m = DrydenTurbulence(30.0 * KT_TO_MPS, 0.1, 7).generate(5000, 50.0, 10.0)
    np.testing.assert_allclose(m, 2.0 * a, rtol=1e-12, atol=1e-15)
    z = DrydenTurbulence(0.0, 0.1, 7).generate(100, 50.0, 10.0)
    assert not np.any(z)


def test_named_and_numeric_intensity_agree() -> None:
    assert TurbulenceConfig(intensity="severe").w20_kt == 45.0
    assert TurbulenceConfig(intensity=45.0).w20_mps == pytest.approx(45.0 * 1852 / 3600)
    assert TurbulenceConfig(intensity="none").w20_mps == 0.0


def run_ticks(seed: int, intensity: str = "moderate") -> np.ndarray:
    cfg = WindConfig(
        mean_speed_mps=3.0,
        turbulence=TurbulenceConfig(intensity=intensity, sample_interval_s=0.1),
        gusts=(GustConfig(start_s=5.0, ramp_s=2.0, amplitude_mps=2.0, axis="w"),),
        seed=seed,
    )
    model = WindModel(cfg)
    t = 0.0
    for k in range(600):
        dt = 0.2 if k % 3 else 0.05
        model.advance(t, dt, 120.0 - 0.15 * k, 12.0 - 0.01 * k)
        t += dt
    h = model.history()
    return np.concatenate([h.t, h.ug, h.wg, h.ug_gust, h.wg_gust])


CHILD = """
import sys
sys.path.insert(0, {repo!r})
sys.path.insert(0, {testdir!r})
from test_wind import run_ticks
sys.stdout.write(run_ticks({seed}).tobytes().hex())
"""


def test_same_seed_same_wind_in_a_child_process() -> None:
    a = run_ticks(42)
    np.testing.assert_array_equal(a, run_ticks(42))
    code = CHILD.format(repo=str(REPO), testdir=str(REPO / "test"), seed=42)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONHASHSEED"}
    env["PYTHONHASHSEED"] = "random"
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env=env,
        cwd=str(REPO),
        timeout=120,
    )
    b = np.frombuffer(bytes.fromhex(out.stdout.strip()), dtype=float)
    np.testing.assert_array_equal(a, b)


def test_different_seeds_differ() -> None:
    a, b = run_ticks(1), run_ticks(2)
    n = len(a) // 5
    assert not np.allclose(a[n : 2 * n], b[n : 2 * n])  # ug
    assert not np.allclose(a[2 * n : 3 * n], b[2 * n : 3 * n])  # wg


def test_segments_linear_and_continuous_across_ticks() -> None:
    cfg = WindConfig(
        mean_speed_mps=5.0,
        turbulence=TurbulenceConfig(intensity="severe", sample_interval_s=0.1),
        gusts=(
            GustConfig(start_s=3.0, ramp_s=1.5, amplitude_mps=-2.0, axis="u"),
            GustConfig(start_s=4.0, ramp_s=2.5, amplitude_mps=1.5, axis="w", shape="ramp"),
        ),
        seed=9,
    )
    model = WindModel(cfg)
    rng = np.random.default_rng(0)
    t = 0.0
    segs = []
    for k in range(400):
        dt = float(rng.choice([0.03, 0.1, 0.25, 0.37]))
        segs.append(model.advance(t, dt, 80.0 - 0.2 * k, max(0.0, 10.0 - 0.03 * k)))
        t += dt
    for s0, s1 in itertools.pairwise(segs):
        assert s1.t_ref == s0.t_end
        assert s0.ug(s0.t_end) == pytest.approx(s1.ug0, abs=1e-12)
        assert s0.wg(s0.t_end) == pytest.approx(s1.wg0, abs=1e-12)
    # sample() is the segment the integrator saw; history holds the tick boundaries
    hist = model.history()
    np.testing.assert_array_equal(hist.t[:-1], [s.t_ref for s in segs])
    for s in segs[::37]:
        tm = 0.5 * (s.t_ref + s.t_end)
        w = model.sample(tm)
        assert w.ug == pytest.approx(s.ug(tm), abs=1e-12)
        assert w.wg == pytest.approx(s.wg(tm), abs=1e-12)
        assert w.ug - w.ug_gust == pytest.approx(-5.0, abs=1e-12)
        assert w.wg == pytest.approx(w.wg_gust, abs=1e-12)
    np.testing.assert_allclose(hist.ug_gust, hist.ug_turb + hist.ug_discrete, atol=1e-15)


def test_ticks_on_the_sample_grid_reproduce_the_samples() -> None:
    cfg = WindConfig(turbulence=TurbulenceConfig(intensity="light", sample_interval_s=0.1))
    model = WindModel(cfg)
    for k in range(50):
        model.advance(0.1 * k, 0.1, 30.0, 10.0)
    ts, us, ws = model.turbulence_samples()
    hist = model.history()
    np.testing.assert_allclose(hist.t, ts[: len(hist.t)], atol=1e-12)
    np.testing.assert_allclose(hist.ug, us[: len(hist.t)], atol=1e-12)
    np.testing.assert_allclose(hist.wg, ws[: len(hist.t)], atol=1e-12)


def test_advance_is_idempotent_and_checks_its_arguments() -> None:
    model = WindModel(WindConfig(turbulence=TurbulenceConfig(intensity="light")))
    s = model.advance(0.0, 0.1, 50.0, 10.0)
    assert model.advance(0.0, 0.1, 51.0, 11.0) is s
    model.advance(0.1, 0.1, 50.0, 10.0)
    with pytest.raises(ValueError, match="t_k"):
        model.advance(0.5, 0.1, 50.0, 10.0)
    with pytest.raises(ValueError, match="dt"):
        model.advance(0.2, 0.0, 50.0, 10.0)
    with pytest.raises(ValueError, match="airspeed_mps"):
        model.advance(0.2, 0.1, 50.0, -1.0)
    with pytest.raises(ValueError, match="altitude_m"):
        model.advance(0.2, 0.1, math.nan, 1.0)
    with pytest.raises(ValueError, match="t must lie"):
        model.sample(1.0)


def test_hover_uses_min_airspeed() -> None:
    a = DrydenTurbulence(1.0, 0.1, 4, min_airspeed_mps=1.5).generate(200, 20.0, 0.0)
    b = DrydenTurbulence(1.0, 0.1, 4, min_airspeed_mps=1.5).generate(200, 20.0, 1.5)
    np.testing.assert_array_equal(a, b)
    assert np.all(np.isfinite(a))


def test_one_minus_cosine_peak_and_duration() -> None:
    t0, tm, vm = 10.0, 2.5, 3.0
    t = np.linspace(0.0, 20.0, 200_001)
    v = one_minus_cosine(t, t0, tm, vm)
    assert np.max(v) == pytest.approx(vm, rel=1e-12)
    assert t[np.argmax(v)] == pytest.approx(t0 + tm, abs=1e-3)
    nz = t[v > 0.0]
    assert nz[0] == pytest.approx(t0, abs=1e-3) and nz[-1] == pytest.approx(t0 + 2 * tm, abs=1e-3)
    assert float(one_minus_cosine(t0 + tm / 2, t0, tm, vm)) == pytest.approx(vm / 2)
    # C^1 at the ends: slope ~ 0 just inside
    eps = 1e-6
    assert abs(float(one_minus_cosine(t0 + eps, t0, tm, vm))) < 1e-10
    # the MIL-F-8785C ramp form holds the peak
    assert float(one_minus_cosine(t0 + 10 * tm, t0, tm, vm, hold=True)) == vm


def test_gust_through_wind_model_has_peak_and_duration() -> None:
    gust = GustConfig(start_s=5.0, ramp_s=2.0, amplitude_mps=-2.5, axis="u")
    cfg = WindConfig(turbulence=TurbulenceConfig(intensity="none"), gusts=(gust,))
    model = WindModel(cfg)
    for k in range(150):
        model.advance(0.1 * k, 0.1, 50.0, 10.0)
    h = model.history()
    assert np.min(h.ug) == pytest.approx(-2.5, rel=1e-9)
    assert h.t[np.argmin(h.ug)] == pytest.approx(7.0, abs=1e-9)
    active = h.t[np.abs(h.ug) > 1e-12]
    assert active[0] > 5.0 - 1e-9 and active[-1] < 9.0 + 1e-9
    assert active[-1] - active[0] == pytest.approx(4.0 - 0.2, abs=1e-9)
    assert not np.any(h.wg)
    np.testing.assert_array_equal(h.ug, h.ug_discrete)
    # chord error inside a tick is below v_m pi^2 dt^2 / (16 t_m^2)
    tt = np.linspace(0.0, 14.9, 3001)
    err = np.array([model.sample(x).ug for x in tt]) - gust.velocity(tt)
    assert np.max(np.abs(err)) <= 2.5 * math.pi**2 * 0.01 / (16 * 4.0) * 1.01


def test_mean_wind_sign_convention() -> None:
    none = TurbulenceConfig(intensity="none")
    head = WindModel(WindConfig(mean_speed_mps=4.0, mean_direction="head", turbulence=none))
    tail = WindModel(WindConfig(mean_speed_mps=4.0, mean_direction="tail", turbulence=none))
    sh = head.advance(0.0, 0.1, 50.0, 10.0)
    st = tail.advance(0.0, 0.1, 50.0, 10.0)
    assert sh.ug0 == -4.0 and sh.ug1 == 0.0 and sh.wg0 == 0.0
    assert st.ug0 == 4.0
    # docs/physics.md: u_r = u - u_gb. Level flight along +x_E at ground speed 8 m/s into a head
    # wind of 4 m/s gives 12 m/s airspeed.
    theta, u_ground = 0.0, 8.0
    u_gb = sh.ug0 * math.cos(theta) - sh.wg0 * math.sin(theta)
    assert u_ground - u_gb == pytest.approx(12.0)
    assert head.sample(0.05).ug_gust == 0.0


@pytest.mark.parametrize(
    ("build", "field"),
    [
        (lambda: TurbulenceConfig(intensity="strong"), "intensity"),
        (lambda: TurbulenceConfig(intensity=-1.0), "intensity"),
        (lambda: TurbulenceConfig(intensity=True), "intensity"),
        (lambda: TurbulenceConfig(sample_interval_s=0.0), "sample_interval_s"),
        (lambda: TurbulenceConfig(sample_interval_s=math.inf), "sample_interval_s"),
        (lambda: TurbulenceConfig(min_airspeed_mps=-1.0), "min_airspeed_mps"),
        (lambda: TurbulenceConfig(min_altitude_m=0.0), "min_altitude_m"),
        (lambda: WindConfig(mean_speed_mps=-2.0), "mean_speed_mps"),
        (lambda: WindConfig(mean_speed_mps=math.nan), "mean_speed_mps"),
        (lambda: WindConfig(mean_direction="cross"), "mean_direction"),
        (lambda: WindConfig(seed=-1), "seed"),
        (lambda: WindConfig(seed=1.5), "seed"),  # type: ignore[arg-type]
        (lambda: WindConfig(turbulence="light"), "turbulence"),  # type: ignore[arg-type]
        (lambda: WindConfig(gusts=(1.0,)), "gusts[0]"),  # type: ignore[arg-type]
        (lambda: GustConfig(start_s=0.0, ramp_s=0.0, amplitude_mps=1.0), "ramp_s"),
        (lambda: GustConfig(start_s=math.nan, ramp_s=1.0, amplitude_mps=1.0), "start_s"),
        (
            lambda: GustConfig(start_s=0.0, ramp_s=1.0, amplitude_mps="1"),  # type: ignore[arg-type]
            "amplitude_mps",
        ),
        (lambda: GustConfig(start_s=0.0, ramp_s=1.0, amplitude_mps=1.0, axis="v"), "axis"),
        (lambda: GustConfig(start_s=0.0, ramp_s=1.0, amplitude_mps=1.0, shape="x"), "shape"),
    ],
)
def test_bad_config_names_the_field(build: object, field: str) -> None:
    with pytest.raises(ValueError) as exc:
        build()  # type: ignore[operator]
    msg = str(exc.value)
    assert field in msg
    assert "got" in msg


def test_configs_are_frozen_and_accept_lists() -> None:
    g = GustConfig(start_s=1.0, ramp_s=1.0, amplitude_mps=1.0)
    cfg = WindConfig(gusts=[g])  # type: ignore[arg-type]
    assert cfg.gusts == (g,)
    with pytest.raises(AttributeError):
        cfg.seed = 3  # type: ignore[misc]


def test_analytic_gust_slot_is_exact_and_continuous() -> None:
    """analytic_gusts: the tick's gust goes into the model's slot exactly (no chord), the
    linear part carries the rest, the total equals the chord model at the tick ends."""
    gusts = (GustConfig(start_s=5.0, ramp_s=2.0, amplitude_mps=-2.5, axis="u"),
             GustConfig(start_s=20.0, ramp_s=3.0, amplitude_mps=1.5, axis="w", shape="ramp"))
    cfg = WindConfig(mean_speed_mps=4.0, turbulence=TurbulenceConfig(intensity="light",
                                                                     sample_interval_s=0.5),
                     gusts=gusts, seed=3)
    exact, chord = WindModel(cfg, analytic_gusts=True), WindModel(cfg)
    for k in range(60):
        a = exact.advance(0.5 * k, 0.5, 100.0, 8.0)
        b = chord.advance(0.5 * k, 0.5, 100.0, 8.0)
        for t in (a.t_ref, a.t_end):  # same total wind at the tick ends
            assert a.ug(t) == pytest.approx(b.ug(t), abs=1e-12)
            assert a.wg(t) == pytest.approx(b.wg(t), abs=1e-12)
        inside = a.t_end > 5.0 and a.t_ref < 9.0
        assert (a.gust_u != 0.0) == inside
        assert (a.gust_w != 0.0) == (a.t_end > 20.0 and a.t_ref < 23.0)
    # inside a tick the slot is the gust itself: total minus mean and turbulence chord
    seg = exact.segments[13]  # [6.5, 7.0], inside the first gust
    for t in np.linspace(seg.t_ref, seg.t_end, 7):
        lin = seg.ug0 + seg.ug1 * (t - seg.t_ref)
        assert seg.ug(t) - lin == pytest.approx(float(gusts[0].velocity(t)), abs=1e-12)
    # the ramp gust holds after t_m: no slot needed any more, the chord is exact
    late = exact.segments[-1]
    assert late.gust_w == 0.0 and late.wg(late.t_end) == pytest.approx(
        chord.segments[-1].wg(late.t_end), abs=1e-12)
