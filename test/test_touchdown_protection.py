"""The DT controller's touchdown protection: the sink-rate envelope near the ground
(DTLandingController.sink_guard) and, after the planned touchdown time without a
touchdown (a disturbance left the ship short of the ground), a slow vertical descent
over the set distance (DTLandingController.final_descent)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from airship_dt_control.synthesis.controller import DTLandingController, SynthesisConfig
from airship_sim import dynamics as dyn
from airship_sim.atmosphere import STANDARD_GRAVITY
from airship_sim.scenario import load_scenario, scenario_dir
from airship_sim.simulation import Command, simulate
from airship_sim.vehicle import MassProperties, added_masses

SC = load_scenario(scenario_dir() / "default_landing.yaml")
CFG = SynthesisConfig(final_descent_rate=0.25, final_descent_time_constant=2.0)
IX = {n: i for i, n in enumerate(dyn.STATE_NAMES)}


def _state(**values: float) -> np.ndarray:
    x = np.zeros(len(dyn.STATE_NAMES))
    for k, v in values.items():
        x[IX[k]] = v
    return x


def test_hover_over_the_target_asks_the_heaviness_less_the_sink_correction() -> None:
    ctl = DTLandingController(SC, CFG)
    x = _state(x_e=SC.landing.target_distance, z_e=-15.0, mu_side=math.pi / 2)
    out = ctl.final_descent(200.0, x)
    props = MassProperties.from_config(SC.vehicle).with_heaviness(
        SC.initial.static_heaviness)
    m_z = props.mass + added_masses(SC.vehicle.hull).a33
    pair = 2.0 * float(SC.vehicle.propulsion.max_thrust_per_engine.y[0])
    # at rest the sink is 0.25 m/s short of v_f: less than the weight's share
    f_up = props.static_heaviness * STANDARD_GRAVITY - m_z * 0.25 / 2.0
    assert f_up > 0.0
    assert out["mu_side_cmd"] == pytest.approx(math.pi / 2)
    assert out["lever_side_cmd"] == pytest.approx(f_up / pair)
    assert out["elevator"] == 0.0
    assert out["lever_rear_cmd"] == 0.0


def test_a_climb_gets_reversed_thrust_and_a_position_ahead_a_swivel_back() -> None:
    ctl = DTLandingController(SC, CFG)
    climbing = _state(x_e=SC.landing.target_distance, z_e=-15.0, w=-1.0)
    out = ctl.final_descent(200.0, climbing)
    assert out["lever_side_cmd"] < 0.0
    assert out["mu_side_cmd"] == pytest.approx(math.pi / 2, abs=1e-9)
    ctl = DTLandingController(SC, CFG)
    ahead = _state(x_e=SC.landing.target_distance + 20.0, z_e=-15.0, w=0.25)
    out = ctl.final_descent(200.0, ahead)
    assert out["mu_side_cmd"] > math.pi / 2  # tilted back
    assert out["lever_side_cmd"] > 0.0


def test_the_overrun_uses_the_final_descent_and_no_new_plan() -> None:
    ctl = DTLandingController(SC, CFG)
    ctl.a = np.zeros(ctl.config.layout.size)
    ctl._t_term = SC.landing.landing_time
    t = SC.landing.landing_time + 2.0 * ctl.config.overrun_grace
    x = _state(x_e=SC.landing.target_distance, z_e=-15.0, w=0.25, mu_side=math.pi / 2)
    assert ctl.landing_time(t) == SC.landing.landing_time  # frozen: no new terminal phase
    assert ctl.program_commands(t, x) == ctl.final_descent(t, x)
    off = DTLandingController(SC, dataclasses.replace(CFG, final_descent_rate=0.0))
    off.a = np.zeros(off.config.layout.size)
    off._t_term = SC.landing.landing_time
    assert off.landing_time(t) > SC.landing.landing_time  # the old rule: a new phase


def test_from_a_hover_short_of_the_ground_it_settles_softly_over_the_target() -> None:
    """Simulated (the airship model, not the law's own arithmetic): from a hover 8 m
    above the field, 3 m short of the set distance, moving 0.5 m/s back, the ship
    touches down at about v_f, within 1.5 m, level."""
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    start_x = 3.0
    ini = dataclasses.replace(SC.initial, altitude=gear_z + 8.0,
                              airspeed=-SC.wind_config.mean_ug_mps - 0.5,
                              side_swivel=math.pi / 2, side_lever=0.1)
    sc = dataclasses.replace(SC, initial=ini, landing=dataclasses.replace(
        SC.landing, target_distance=start_x, landing_time=1.0))
    ctl = DTLandingController(sc, CFG)

    def law(t: float, x: np.ndarray, info: object) -> Command:
        out = ctl.final_descent(t, x)
        return Command(side_swivel=out["mu_side_cmd"], side_lever=out["lever_side_cmd"],
                       rear_swivel=out["mu_rear_cmd"], rear_lever=out["lever_rear_cmd"],
                       elevator=out["elevator"])

    res = simulate(sc, law)
    td = res.touchdown
    assert td is not None, res.outcome
    assert td.sink_rate == pytest.approx(0.25, abs=0.1)
    assert abs(td.along_track_error) < 1.5
    assert abs(math.degrees(td.pitch)) < 2.0


def test_the_sink_guard_acts_beyond_the_envelope_only() -> None:
    ctl = DTLandingController(SC, CFG)
    props = MassProperties.from_config(SC.vehicle).with_heaviness(
        SC.initial.static_heaviness)
    m_z = props.mass + added_masses(SC.vehicle.hull).a33
    pair = 2.0 * float(SC.vehicle.propulsion.max_thrust_per_engine.y[0])
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    mu = math.radians(60.0)
    # gear 5 m above the field, level: the envelope is 0.25 + 0.1 * 5 = 0.75 m/s
    inside = _state(z_e=-(gear_z + 5.0), w=0.7, mu_side=mu)
    assert ctl.sink_guard(inside) == 0.0
    fast = _state(z_e=-(gear_z + 5.0), w=2.0, mu_side=mu)
    want = m_z * (2.0 - 0.75) / CFG.flare_time_constant / (pair * math.sin(mu))
    assert ctl.sink_guard(fast) == pytest.approx(want, rel=1e-12)
    ctl.a = np.zeros(ctl.config.layout.size)
    assert ctl.program_commands(50.0, fast)["lever_side_cmd"] == pytest.approx(
        min(want, SC.actuator_limits.lever_max))
    off = DTLandingController(SC, dataclasses.replace(CFG, flare_time_constant=0.0))
    assert off.sink_guard(fast) == 0.0


def test_the_phase_names_what_flies_the_ship_between_solves() -> None:
    from types import SimpleNamespace

    from airship_dt_control.ros.controllers import ControllerAdapter

    ctl = DTLandingController(SC, CFG)
    ctl.a = np.zeros(ctl.config.layout.size)
    t_land = SC.landing.landing_time
    floor = ctl.config.terminal_floor
    assert ctl.phase(t_land - 60.0) == "PROGRAM"
    assert ctl.phase(t_land - floor) == "PROGRAM"  # T frozen at the scenario's
    assert ctl.phase(t_land - 1.0) == "TERMINAL_HOLD"
    assert ctl.phase(t_land + 1.0) == "FINAL_DESCENT"
    off = DTLandingController(SC, dataclasses.replace(CFG, final_descent_rate=0.0))
    off.a = np.zeros(off.config.layout.size)
    off.landing_time(t_land - floor)
    assert off.phase(t_land + 1.0) == "TERMINAL_HOLD"  # the program at T, held
    # the ROS adapter reports it on a cycle without a solve (no fresh cycle report)
    ctl.last_report = SimpleNamespace(mode="TRACKING")
    adapter = ControllerAdapter(ctl)
    adapter._last_report = ctl.last_report
    info = SimpleNamespace(ballast_dropped=False, time_to_go=0.0)
    x = _state(x_e=SC.landing.target_distance, z_e=-15.0, w=0.25, mu_side=math.pi / 2)
    assert adapter(t_land + 1.0, x, info).mode == "FINAL_DESCENT"
