"""The DT controller's plan inputs besides the program: the measured-gust wind and the
pitch stabiliser (airship_dt_control.synthesis.controller)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from airship_dt_control.synthesis.controller import (
    DTLandingController,
    SynthesisConfig,
    pitch_stabiliser_gains,
)
from airship_sim.scenario import load_scenario, scenario_dir
from airship_sim.vehicle import MassProperties

SC = load_scenario(scenario_dir() / "turbulent_landing.yaml")


def test_pitch_stabiliser_places_the_pendulum() -> None:
    """Closed loop I th'' + 2 zeta omega I th' + I omega^2 th = 0, from the vehicle data
    written out here: I = I_O + A55 (Lamb's k' rho I_V), stiffness W z_G, rear moment
    full-lever static thrust times the rear arm."""
    veh = SC.vehicle
    props = MassProperties.from_config(veh).with_heaviness(300.0)
    inertia = props.inertia_cv + veh.hull.lamb_k_pitch * 1.225 * veh.hull.volume_second_moment
    stiffness = props.mass * 9.80665 * props.cg_z
    moment = veh.propulsion.max_thrust_per_engine.y[0] * abs(veh.propulsion.rear_position[0])
    k_theta, k_q = pitch_stabiliser_gains(veh, props, 0.35, 0.9)
    omega = math.sqrt((stiffness + k_theta * moment) / inertia)
    zeta = k_q * moment / (2.0 * omega * inertia)
    assert omega == pytest.approx(0.35, rel=1e-3)
    assert zeta == pytest.approx(0.9, rel=1e-3)
    # the free pendulum of MODEL.md: about 25 s
    assert 2.0 * math.pi / math.sqrt(stiffness / inertia) == pytest.approx(25.0, rel=0.1)
    assert pitch_stabiliser_gains(veh, props, 0.0, 0.9) == (0.0, 0.0)


def test_the_plan_wind_starts_at_the_measured_gust_and_decays_to_the_mean() -> None:
    ctl = DTLandingController(SC, SynthesisConfig(gust_memory=20.0))
    mean = SC.wind_config.mean_ug_mps
    ctl.measure_wind(12.0, SimpleNamespace(wind_u=mean - 1.5, wind_w=0.4))
    u = ctl.fixed_inputs()
    assert u["ug0"] == pytest.approx(mean - 1.5) and u["wg0"] == pytest.approx(0.4)
    assert u["gust_u"] == pytest.approx(1.5) and u["gust_w"] == pytest.approx(-0.4)
    assert u["gust_t0"] == 12.0 and u["gust_duration"] == pytest.approx(40.0)
    # the model's gust: (gust) (1 - cos(omega s)) / 2 with s clamped to the duration:
    # back to the mean wind at the end, and an integral of memory x gust
    s = np.linspace(0.0, u["gust_duration"], 4001)
    w = u["ug0"] + u["gust_u"] * 0.5 * (1.0 - np.cos(u["gust_omega"] * s))
    assert w[-1] == pytest.approx(mean)
    drift = np.sum(0.5 * (w[1:] + w[:-1]) - mean) * (s[1] - s[0])
    assert drift == pytest.approx(-1.5 * 20.0, rel=1e-6)
    # no measurement, or no memory: the mean wind alone
    ctl.measure_wind(13.0, None)
    assert ctl.fixed_inputs()["ug0"] == pytest.approx(mean)
    off = DTLandingController(SC, SynthesisConfig(gust_memory=0.0))
    off.measure_wind(12.0, SimpleNamespace(wind_u=mean - 1.5, wind_w=0.4))
    assert off.fixed_inputs()["ug0"] == pytest.approx(mean)


def test_the_stabiliser_acts_on_the_rear_lever_only() -> None:
    ctl = DTLandingController(SC, SynthesisConfig(pitch_stabiliser_frequency=0.35))
    ctl.a = np.zeros(ctl.config.layout.size)
    ctl.a[ctl.config.layout.slices()["rear_lever"].start] = 0.2
    x = np.zeros(10)
    level = ctl.program_commands(50.0, x)
    x[5], x[2] = math.radians(2.0), math.radians(0.5)  # nose up, pitching up
    up = ctl.program_commands(50.0, x)
    k_theta, k_q = ctl._k_pitch
    assert up["lever_rear_cmd"] - level["lever_rear_cmd"] == pytest.approx(
        k_theta * x[5] + k_q * x[2])
    assert {k: v for k, v in up.items() if k != "lever_rear_cmd"} == {
        k: v for k, v in level.items() if k != "lever_rear_cmd"}
