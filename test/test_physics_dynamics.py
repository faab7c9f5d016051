"""The equations of motion: tracing, float evaluation, actuators, gusts, touchdown,
and the sanity figures of docs/physics.md with scipy DOP853 on the float right-hand side."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from airship_dt_control import dt
from airship_sim.dynamics import (
    INPUT_NAMES,
    STATE_NAMES,
    build_airship_model,
    gear_heights,
    lowest_gear_height,
    pack_inputs,
    pack_parameters,
    pack_state,
    parameter_names,
)
from airship_sim.vehicle import MassProperties, VehicleConfig, drop_tank, load_vehicle

IDX = {name: i for i, name in enumerate(STATE_NAMES)}


@pytest.fixture(scope="module")
def vehicle() -> VehicleConfig:
    return load_vehicle()


@pytest.fixture(scope="module")
def model(vehicle: VehicleConfig) -> dt.Model:
    return build_airship_model(vehicle)


@pytest.fixture(scope="module")
def params(vehicle: VehicleConfig) -> np.ndarray:
    return pack_parameters(vehicle)


def _run(model: dt.Model, params: np.ndarray, x0: np.ndarray, t_end: float,
         inputs: Callable[[float, np.ndarray], np.ndarray] | np.ndarray,
         **kw: float) -> object:
    def f(t: float, x: np.ndarray) -> np.ndarray:
        u = inputs(t, x) if callable(inputs) else inputs
        return model.rhs_float(t, x, u, params)
    return solve_ivp(f, (0.0, t_end), x0, method="DOP853", rtol=1e-10, atol=1e-10,
                     dense_output=True, **kw)


def test_trace_and_float_evaluation_agree(vehicle: VehicleConfig, model: dt.Model,
                                          params: np.ndarray) -> None:
    traced = model.trace()
    assert traced.n_states == len(STATE_NAMES) == 10
    assert traced.n_params == len(INPUT_NAMES) + len(parameter_names(vehicle))
    assert len(traced.event_nodes) == 3 and len(traced.switch_nodes) > 0
    assert [e.name for e in model.events] == ["touchdown_0", "touchdown_1", "level"]
    assert set(traced.graph.op) <= set(dt.expr.OPS)
    x = pack_state(u=12.0, w=0.7, q=0.01, x_e=100.0, z_e=-80.0, theta=0.05, mu_side=0.6,
                   mu_rear=0.3, lever_side=0.4, lever_rear=-0.2)
    u = pack_inputs(mu_side_cmd=1.2, lever_side_cmd=0.8, mu_rear_cmd=0.1, lever_rear_cmd=0.5,
                    elevator=0.05, ug0=-3.0, ug1=0.2, wg0=0.5, wg1=-0.1, t_ref=1.0)
    direct = model.rhs(2.5, dt.Vars(STATE_NAMES, list(x)), dt.Vars(INPUT_NAMES, list(u)),
                       dt.Vars(parameter_names(vehicle), list(params)))
    np.testing.assert_array_equal(model.rhs_float(2.5, x, u, params),
                                  np.array([float(v) for v in direct]))
    assert np.all(np.isfinite(model.rhs_float(0.0, pack_state(), pack_inputs(), params)))


def test_neutral_ship_at_rest_is_in_equilibrium(vehicle: VehicleConfig,
                                                model: dt.Model) -> None:
    p = pack_parameters(vehicle, MassProperties.from_config(vehicle).with_heaviness(0.0))
    np.testing.assert_allclose(model.rhs_float(0.0, pack_state(z_e=-100.0), pack_inputs(), p),
                               0.0, atol=1e-12)


def test_actuators_rate_limit_lag_and_saturation(model: dt.Model,
                                                 params: np.ndarray) -> None:
    u = pack_inputs(mu_side_cmd=math.radians(150.0), lever_side_cmd=2.0,
                    lever_rear_cmd=-3.0, mu_rear_cmd=math.radians(45.0))
    res = _run(model, params, pack_state(z_e=-200.0), 10.0, u)
    x = res.y[:, -1]  # type: ignore[attr-defined]
    assert math.degrees(x[IDX["mu_side"]]) == pytest.approx(50.0, rel=1e-6)  # 5 deg/s
    # rear: rate limited to 42.5 deg at 8.5 s, then the 0.5 s servo lag takes over
    assert math.degrees(x[IDX["mu_rear"]]) == pytest.approx(45.0 - 2.5 * math.exp(-3.0),
                                                            rel=1e-6)
    assert x[IDX["lever_side"]] == pytest.approx(1.0 - math.exp(-10.0 / 1.5), rel=1e-6)
    assert x[IDX["lever_rear"]] == pytest.approx(-0.5 * (1.0 - math.exp(-10.0 / 1.5)),
                                                 rel=1e-6)
    res = _run(model, params, pack_state(z_e=-200.0), 40.0, u)
    assert math.degrees(res.y[IDX["mu_side"], -1]) == pytest.approx(120.0, abs=1e-3)  # type: ignore[attr-defined]


def test_vertical_gust_carries_the_ship(vehicle: VehicleConfig, model: dt.Model) -> None:
    """Froude-Krylov + added mass: at rest, dw = (rho V + A33)/(m + A33) a_gz (neutral)."""
    props = MassProperties.from_config(vehicle).with_heaviness(0.0)
    p = pack_parameters(vehicle, props)
    names = parameter_names(vehicle)
    pv = dict(zip(names, p, strict=True))
    d = model.rhs_float(0.0, pack_state(), pack_inputs(wg1=0.5), p)
    m_eff = np.linalg.inv(np.array([[pv["minv_00"], pv["minv_01"], pv["minv_02"]],
                                    [pv["minv_10"], pv["minv_11"], pv["minv_12"]],
                                    [pv["minv_20"], pv["minv_21"], pv["minv_22"]]]))
    assert m_eff[1, 1] == pytest.approx(props.mass + pv["a33"])
    assert d[IDX["w"]] == pytest.approx(0.5 * (pv["displaced_mass"] + pv["a33"])
                                        / (props.mass + pv["a33"]), rel=1e-9)
    assert d[IDX["w"]] == pytest.approx(0.5, rel=0.05)


def test_analytic_gust_input_equals_its_local_linear_wind(model: dt.Model,
                                                          params: np.ndarray) -> None:
    """The 1-cosine gust inputs give the same rhs as the linear wind with the gust's
    value and slope at that instant; outside its window (and with zero inputs) nothing."""
    x = pack_state(u=8.0, w=0.3, q=0.005, z_e=-90.0, theta=0.04, mu_side=1.0, lever_side=0.3)
    t0, tm, vu, vw = 20.0, 3.0, -1.5, 2.0
    omega = math.pi / tm
    gust = {"gust_t0": t0, "gust_duration": 2.0 * tm, "gust_omega": omega, "gust_u": vu,
            "gust_w": vw}
    base = {"ug0": -3.0, "ug1": 0.1, "wg0": 0.2, "wg1": -0.05, "t_ref": 19.0}
    for t in (21.0, 23.5, 25.9):
        g = 0.5 * (1.0 - math.cos(omega * (t - t0)))
        dg = 0.5 * omega * math.sin(omega * (t - t0))
        lin = dict(base, ug0=base["ug0"] + base["ug1"] * (t - 19.0) + vu * g,
                   wg0=base["wg0"] + base["wg1"] * (t - 19.0) + vw * g,
                   ug1=base["ug1"] + vu * dg, wg1=base["wg1"] + vw * dg, t_ref=t)
        np.testing.assert_allclose(model.rhs_float(t, x, pack_inputs(**base, **gust), params),
                                   model.rhs_float(t, x, pack_inputs(**lin), params),
                                   rtol=1e-12, atol=1e-15)
    for t in (5.0, 19.99, 26.01, 100.0):
        np.testing.assert_allclose(model.rhs_float(t, x, pack_inputs(**base, **gust), params),
                                   model.rhs_float(t, x, pack_inputs(**base), params),
                                   rtol=1e-13, atol=1e-16)
    ramp = dict(gust, gust_duration=tm)  # the ramp shape holds the peak after t_m
    held = dict(base, ug0=base["ug0"] + base["ug1"] * (40.0 - 19.0) + vu,
                wg0=base["wg0"] + base["wg1"] * (40.0 - 19.0) + vw, t_ref=40.0)
    np.testing.assert_allclose(model.rhs_float(40.0, x, pack_inputs(**base, **ramp), params),
                               model.rhs_float(40.0, x, pack_inputs(**held), params),
                               rtol=1e-12, atol=1e-15)
    assert model.event_float(2, 0.0, x, pack_inputs(level_altitude=60.0), params) == \
        pytest.approx(30.0)


def test_model_without_command_limits_is_the_same_rhs_for_limited_commands(
        vehicle: VehicleConfig, model: dt.Model, params: np.ndarray) -> None:
    """The simulator's model (command_limits=False: it clips the commands itself) equals
    the default model wherever the commands lie within their limits, and has no switch
    of constants (the clamps of the held commands)."""
    bare = build_airship_model(vehicle, command_limits=False)
    x = pack_state(u=9.0, w=0.4, q=-0.01, z_e=-120.0, theta=0.03, mu_side=1.0, mu_rear=0.2,
                   lever_side=0.3, lever_rear=0.1)
    rng = np.random.default_rng(5)
    for _ in range(50):
        u = pack_inputs(mu_side_cmd=rng.uniform(0.0, 2.09), lever_side_cmd=rng.uniform(-0.5, 1),
                        mu_rear_cmd=rng.uniform(0.0, 1.57), lever_rear_cmd=rng.uniform(-0.5, 1),
                        elevator=rng.uniform(-0.34, 0.34), ug0=rng.uniform(-3, 3))
        np.testing.assert_array_equal(bare.rhs_float(1.0, x, u, params),
                                      model.rhs_float(1.0, x, u, params))
    beyond = pack_inputs(elevator=1.0)  # outside the limit: only the default model clamps
    assert not np.array_equal(bare.rhs_float(1.0, x, beyond, params),
                              model.rhs_float(1.0, x, beyond, params))
    g = bare.trace().graph
    assert all(g.level[n] == 1 for n in bare.trace().switch_nodes)
    assert any(model.trace().graph.level[n] == 0 for n in model.trace().switch_nodes)


def test_parameter_vectors_are_independent_copies(vehicle: VehicleConfig) -> None:
    a = pack_parameters(vehicle)
    a[:] = 0.0
    b = pack_parameters(vehicle)
    assert b.flags.writeable and np.any(b != 0.0)
    assert np.array_equal(b, pack_parameters(vehicle, segment_altitude=0.0))


def test_touchdown_geometry(vehicle: VehicleConfig, model: dt.Model,
                            params: np.ndarray) -> None:
    names = parameter_names(vehicle)
    pv = dt.Vars(names, list(params))
    x = dt.Vars(STATE_NAMES, list(pack_state(z_e=-20.0)))
    assert gear_heights(x, pv) == pytest.approx([20.0 - 10.45, 20.0 - 7.65])
    assert lowest_gear_height(x, pv) == pytest.approx(9.55)
    th = math.radians(10.0)  # nose up: the rear gear goes down
    xt = dt.Vars(STATE_NAMES, list(pack_state(z_e=-20.0, theta=th)))
    rear = 20.0 - 24.85 * math.sin(th) - 7.65 * math.cos(th)
    assert lowest_gear_height(xt, pv) == pytest.approx(rear)
    # one touchdown event per gear point (car gear, rear gear): nose up, the rear is lower
    assert [model.event_float(k, 0.0, pack_state(z_e=-20.0, theta=th), pack_inputs(), params)
            for k in (0, 1)] == pytest.approx([20.0 + 14.15 * math.sin(th)
                                               - 10.45 * math.cos(th), rear])


# --- sanity figures of docs/physics.md ---------------------------------------------------------


def test_top_speed_full_thrust_pitch_held(model: dt.Model, params: np.ndarray) -> None:
    """About 126 km/h (docs/physics.md quick simulation; 125 km/h published), within 5 %.

    All three engines at full lever, thrust forward; pitch held at 0 by a PID
    elevator loop (the ship is unstable in pitch at speed without it).
    """
    def f(t: float, z: np.ndarray) -> np.ndarray:
        x = z[:-1]
        theta, q = x[IDX["theta"]], x[IDX["q"]]
        de = 3.0 * theta + 15.0 * q + 0.2 * z[-1]
        u = pack_inputs(lever_side_cmd=1.0, lever_rear_cmd=1.0, elevator=de)
        return np.append(model.rhs_float(t, x, u, params), theta)

    z0 = np.append(pack_state(u=30.0, lever_side=1.0, lever_rear=1.0), 0.0)
    res = solve_ivp(f, (0.0, 400.0), z0, method="DOP853", rtol=1e-9, atol=1e-9,
                    dense_output=True)
    x = res.y[:-1, -1]
    speed_kmh = 3.6 * math.hypot(x[IDX["u"]], x[IDX["w"]])
    assert abs(x[IDX["theta"]]) < math.radians(0.1)
    assert abs(res.y[IDX["u"], -1] - res.sol(300.0)[IDX["u"]]) < 0.05  # settled
    assert speed_kmh == pytest.approx(126.0, rel=0.05)


def test_free_pitch_oscillation_period(vehicle: VehicleConfig, model: dt.Model) -> None:
    """About 25 s (docs/physics.md; JSBSim 26.6 s), within 10 %; and the small-oscillation
    period sqrt(I_eff / (W z_G)) of this mass matrix within 1 %."""
    props = MassProperties.from_config(vehicle).with_heaviness(0.0)
    p = pack_parameters(vehicle, props)
    pv = dict(zip(parameter_names(vehicle), p, strict=True))
    res = _run(model, p, pack_state(z_e=-200.0, theta=math.radians(3.0)), 80.0, pack_inputs())
    t = np.linspace(0.0, 80.0, 8001)
    theta = res.sol(t)[IDX["theta"]]  # type: ignore[attr-defined]
    down = [t[i] - theta[i] * (t[i + 1] - t[i]) / (theta[i + 1] - theta[i])
            for i in range(len(t) - 1) if theta[i] > 0.0 >= theta[i + 1]]
    period = float(np.mean(np.diff(down)))
    assert period == pytest.approx(25.0, rel=0.10)
    inertia = 1.0 / pv["minv_22"]  # I_O + A55 - (m z_G)^2 / (m + A11)
    analytic = 2.0 * math.pi * math.sqrt(inertia / (pv["weight"] * props.cg_z))
    assert period == pytest.approx(analytic, rel=0.01)


def test_free_descent_300kg_heavy(model: dt.Model, params: np.ndarray) -> None:
    """About 2.8 m/s at 300 kg heavy, engines off (docs/physics.md; JSBSim 2.65), within 15 %."""
    res = _run(model, params, pack_state(z_e=-250.0), 70.0, pack_inputs())
    t = np.array([60.0, 70.0])
    z = res.sol(t)[IDX["z_e"]]  # type: ignore[attr-defined]
    sink = float(np.diff(z)[0] / 10.0)
    assert sink == pytest.approx(2.8, rel=0.15)
    assert -res.y[IDX["z_e"], -1] > 20.0  # type: ignore[attr-defined]  # still in the air


def test_hover_trim_thrusts(vehicle: VehicleConfig, model: dt.Model,
                            params: np.ndarray) -> None:
    """300 kg heavy, side pair and rear thrust vertical: 2.4 kN side + 0.5 kN rear
    (docs/physics.md), within 10 %; and the trim holds for 60 s under DOP853."""
    up = math.pi / 2.0

    def residual(levers: np.ndarray) -> np.ndarray:
        x = pack_state(mu_side=up, mu_rear=up, lever_side=levers[0], lever_rear=levers[1])
        return model.rhs_float(0.0, x, pack_inputs(), params)[1:3]

    lever_side, lever_rear = fsolve(residual, [0.3, 0.1], xtol=1e-13)
    pv = dict(zip(parameter_names(vehicle), params, strict=True))
    assert lever_side * pv["side_tmax_c0"] == pytest.approx(2400.0, rel=0.10)
    assert lever_rear * pv["rear_tmax_c0"] == pytest.approx(500.0, rel=0.10)
    x0 = pack_state(z_e=-50.0, mu_side=up, mu_rear=up, lever_side=lever_side,
                    lever_rear=lever_rear)
    u = pack_inputs(mu_side_cmd=up, mu_rear_cmd=up, lever_side_cmd=lever_side,
                    lever_rear_cmd=lever_rear)
    res = _run(model, params, x0, 60.0, u)
    assert abs(res.y[IDX["z_e"], -1] + 50.0) < 1e-3  # type: ignore[attr-defined]


def test_ship_climbs_after_ballast_drop(vehicle: VehicleConfig, model: dt.Model) -> None:
    """Velocities continuous across the drop (same state), then the ship climbs."""
    props = MassProperties.from_config(vehicle)
    before = pack_parameters(vehicle, props)
    after = pack_parameters(vehicle, drop_tank(props, vehicle.ballast.main_tank))
    res1 = _run(model, before, pack_state(z_e=-100.0), 20.0, pack_inputs())
    x_drop = res1.y[:, -1]  # type: ignore[attr-defined]
    assert x_drop[IDX["w"]] > 1.0  # descending before
    res2 = _run(model, after, x_drop, 60.0, pack_inputs())
    np.testing.assert_array_equal(res2.y[:, 0], x_drop)  # type: ignore[attr-defined]
    z = res2.y[IDX["z_e"]]  # type: ignore[attr-defined]
    assert z[-1] < np.min(z[:-1]) + 1e-9 and z[-1] < x_drop[IDX["z_e"]] - 50.0  # climbing
