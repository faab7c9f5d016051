"""Gust penetration along the hull: the Dryden field frozen in the air and carried past
the hull (airship_sim.wind, "Gust penetration along the hull").

The reference for the statistics is the double sum of the Dryden autocorrelations over
the stations, written out here from MIL-F-8785C's correlation functions, not the
generator's code."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_sim.gusts import KT_TO_MPS, dryden_parameters
from airship_sim.scenario import hull_gust_stations, load_scenario, scenario_dir
from airship_sim.wind import TurbulenceConfig, WindConfig, WindModel, hull_mean_variance

HULL = load_scenario(scenario_dir() / "turbulent_landing.yaml").vehicle.hull


def _knots(stations: tuple[tuple[float, float], ...], n: int, seed: int = 3,
           h: float = 10.45, v: float = 4.0) -> tuple[np.ndarray, np.ndarray]:
    wm = WindModel(WindConfig(turbulence=TurbulenceConfig("light", 0.1,
                                                          hull_stations=stations), seed=seed))
    for k in range(n):
        wm.advance(0.1 * k, 0.1, h, v)
    hist = wm.history()
    return hist.ug_turb, hist.wg_turb


def _reference_sigmas(stations: tuple[tuple[float, float], ...], h: float
                      ) -> tuple[float, float]:
    """sqrt(sum_ij c_i c_j R(|d_i - d_j|)) with R of MIL-F-8785C written out here."""
    ft = 0.3048
    hf = min(max(h / ft, 10.0), 1000.0)
    sw = 0.1 * 15.0 * KT_TO_MPS
    su = sw / (0.177 + 0.000823 * hf) ** 0.4
    lu = hf / (0.177 + 0.000823 * hf) ** 1.2 * ft
    lw = hf * ft
    d = np.array([x for x, _ in stations])
    c = np.array([w for _, w in stations])
    sep = np.abs(d[:, None] - d[None, :])
    ru = np.exp(-sep / lu)
    rw = (1.0 - sep / (2.0 * lw)) * np.exp(-sep / lw)
    return su * math.sqrt(c @ ru @ c), sw * math.sqrt(c @ rw @ c)


def test_hull_mean_has_the_variance_of_the_frozen_field() -> None:
    """Near the ground (L_w = h = 10 m against a 75 m hull) the vertical gust the hull
    feels is less than half the point value; the long longitudinal scale barely
    averages. Measured over 6000 s (about 300 transits of the hull at 4 m/s)."""
    st = hull_gust_stations(HULL)
    su_ref, sw_ref = _reference_sigmas(st, 10.45)
    assert sw_ref < 0.5 * 0.1 * 15.0 * KT_TO_MPS
    u, w = _knots(st, 60_000)
    assert np.std(u) == pytest.approx(su_ref, rel=0.10)
    assert np.std(w) == pytest.approx(sw_ref, rel=0.05)
    vu, vw = hull_mean_variance(st, dryden_parameters(10.45, 15.0 * KT_TO_MPS))
    assert math.sqrt(vu) == pytest.approx(su_ref, rel=1e-9)
    assert math.sqrt(vw) == pytest.approx(sw_ref, rel=1e-9)


def test_hull_mean_lags_and_smooths_the_leading_station() -> None:
    """The mean is a causal moving average of the series at the nose: it changes far
    more slowly than the point gust (its derivative, the gust-acceleration input, is
    several times smaller)."""
    st = hull_gust_stations(HULL)
    _, w_hull = _knots(st, 20_000)
    _, w_point = _knots((), 20_000)
    assert np.std(np.diff(w_hull)) < 0.2 * np.std(np.diff(w_point))


def test_one_station_at_the_nose_is_the_point_model() -> None:
    u1, w1 = _knots(((0.0, 1.0),), 2_000)
    u0, w0 = _knots((), 2_000)
    np.testing.assert_array_equal(u1, u0)
    np.testing.assert_array_equal(w1, w0)


def test_same_seed_same_hull_gusts() -> None:
    st = hull_gust_stations(HULL)
    a = _knots(st, 3_000, seed=11)
    b = _knots(st, 3_000, seed=11)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])


@pytest.mark.parametrize(("stations", "expected"), [
    (((0.0, 0.5), (10.0, 0.4)), "sum to 1"),
    (((-1.0, 1.0),), "hull_stations"),
    (((0.0, -0.5), (1.0, 1.5)), "hull_stations"),
    (((0.0, float("nan")),), "hull_stations"),
    ((("nose", 1.0),), "hull_stations"),
    (((0.0, 1.0, 2.0),), "hull_stations"),
])
def test_bad_stations_are_refused_by_name(stations: object, expected: str) -> None:
    with pytest.raises(ValueError, match=expected):
        TurbulenceConfig("light", hull_stations=stations)  # type: ignore[arg-type]
