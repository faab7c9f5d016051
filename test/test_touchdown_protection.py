"""The DT controller's touchdown protection: the sink-rate envelope near the ground
(DTLandingController.sink_guard) and the final descent (DTLandingController.final_descent,
the law of airship_dt_control.synthesis.descent), which takes over below a gear height or
after the planned touchdown time without a touchdown."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from airship_dt_control.synthesis.controller import DTLandingController, SynthesisConfig
from airship_dt_control.synthesis.descent import (
    DescentSettings,
    GustMeter,
    SinkEnvelope,
    sink_branch,
    sink_reference,
)
from airship_sim import dynamics as dyn
from airship_sim.atmosphere import STANDARD_GRAVITY
from airship_sim.control import Command
from airship_sim.scenario import load_scenario, scenario_dir
from airship_sim.simulation import simulate
from airship_sim.vehicle import MassProperties, added_masses

SC = load_scenario(scenario_dir() / "default_landing.yaml")
CFG = SynthesisConfig(final_descent_rate=0.25, final_descent_time_constant=2.0)
IX = {n: i for i, n in enumerate(dyn.STATE_NAMES)}


def _state(**values: float) -> np.ndarray:
    x = np.zeros(len(dyn.STATE_NAMES))
    for k, v in values.items():
        x[IX[k]] = v
    return x


def _settings(**changes: object) -> DescentSettings:
    base: dict[str, object] = dict(
        calm=SinkEnvelope(0.25, 0.06, 0.04, 4.0), gusty=SinkEnvelope(0.4, 0.12, 0.08, 5.0),
        gust_reference=0.5, hover_height=1.5, hover_time_constant=5.0, climb_rate=0.3,
        catch_rate=0.3, catch_window=10.0, commit_height=0.3, capture_lead=1.0,
        pass_margin=2.0,
        patience=40.0, patience_catch_window=40.0, time_constant=2.0,
        position_frequency=0.125, capture_frequency=0.25,
        speed_cap=1.0, braking=0.03, pitch_gains=(0.0, 0.0),
        thrust_elevation=math.radians(60.0), far_thrust_elevation=math.radians(40.0),
        far_distance=15.0)
    base.update(changes)
    return DescentSettings(**base)  # type: ignore[arg-type]


def test_the_sink_reference_catches_the_set_distance_as_the_ship_passes() -> None:
    s = _settings()
    env = lambda h: min(0.25, 0.06 + 0.04 * h)  # noqa: E731  the envelope
    # over the point: the envelope, capped at v_f, v_0 at the ground
    assert sink_reference(2.0, 1.0, 0.5, 0.0, s) == pytest.approx(env(2.0))
    assert sink_reference(10.0, 0.0, 0.0, 0.0, s) == pytest.approx(0.25)
    assert sink_reference(-0.5, 0.0, 0.0, 0.0, s) == pytest.approx(0.06)
    # off the point: down the envelope to the hover height, then wait there
    for e, v in ((-20.0, 1.0), (20.0, 0.5), (-20.0, -0.5), (10.0, 0.0)):
        assert sink_reference(4.0, e, v, 0.0, s) == pytest.approx(env(4.0))
    assert sink_reference(1.5, 20.0, 0.5, 0.0, s) == 0.0   # moving away
    assert sink_reference(1.5, -10.0, 0.01, 0.0, s) == 0.0  # nearly still
    # from the hover height, closing: timed to meet the ground at the point
    assert sink_reference(1.0, -10.0, 1.0, 0.0, s) == pytest.approx(0.1)  # 10 s to go
    assert sink_reference(1.0, 5.0, -0.5, 0.0, s) == pytest.approx(0.1)
    assert sink_reference(1.0, -6.0, 2.0, 0.0, s) == pytest.approx(0.3)  # the catch rate
    assert sink_reference(1.0, -5.0, 1.0, 0.0, s) == pytest.approx(0.2)  # 5 s to go
    # out of patience: the envelope wherever the ship is
    assert sink_reference(1.0, 10.0, 0.5, 40.0, s) == pytest.approx(env(1.0))


def test_off_the_point_it_waits_at_the_hover_height_and_climbs_back_to_it() -> None:
    s = _settings()
    # closing, but more than catch_window (10 s) from the point: no timed drop yet
    assert sink_branch(1.5, -30.0, 1.0, 0.0, s) == (0.0, "wait")
    assert sink_branch(1.5, -9.0, 1.0, 0.0, s)[1] == "catch"
    assert sink_branch(1.5, -30.0, 1.0, 0.0, _settings(catch_window=40.0))[1] == "catch"
    # set 0.5 m low by a gust: climbs back with the 5 s time constant, at most 0.3 m/s
    assert sink_branch(1.0, -30.0, 1.0, 0.0, s) == (pytest.approx(-0.1), "wait")
    assert sink_branch(1.0, 20.0, 0.5, 0.0, s) == (pytest.approx(-0.1), "wait")
    assert sink_branch(0.0, 20.0, 0.5, 0.0, s) == (pytest.approx(-0.3), "wait")


def test_once_low_in_the_capture_radius_the_descent_is_committed() -> None:
    cfg = dataclasses.replace(CFG, final_descent_capture_lead=0.0)  # the radius about x_E
    law = DTLandingController(SC, cfg).descent
    p = law.plant
    kw = dict(theta=0.0, q=0.0, side_swivel=math.pi / 2, climb_rate=-0.1, ground_speed=-1.5,
              wind_u=-4.0)
    law.commands(0.0, x_e=p.target - 3.0, gear_height=0.5, **kw)
    assert law.last_branch == "capture" and not law.committed
    law.commands(0.1, x_e=p.target - 3.5, gear_height=0.25, **kw)
    assert law.committed
    # drifted out of the radius, 10 cm up: on down the envelope, not back up to 1.5 m
    law.commands(0.2, x_e=p.target - 6.0, gear_height=0.1, **kw)
    assert law.last_branch == "committed"
    assert law.last_sink_reference == pytest.approx(0.06 + 0.04 * 0.1)
    fresh = DTLandingController(SC, cfg).descent
    fresh.commands(0.0, x_e=p.target - 6.0, gear_height=0.1, **kw)
    assert fresh.last_branch == "wait" and fresh.last_sink_reference < 0.0


def test_committed_the_side_lever_fits_the_lift_alone() -> None:
    cfg = dataclasses.replace(CFG, final_descent_capture_lead=0.0)
    kw = dict(theta=0.0, q=0.0, side_swivel=math.radians(70.0), climb_rate=0.0,
              ground_speed=-3.0, wind_u=-7.0)
    levers = []
    for commit in (True, False):
        law = DTLandingController(SC, cfg).descent
        p = law.plant
        if commit:
            law.commands(0.0, x_e=p.target - 2.0, gear_height=0.2, **kw)
            assert law.committed
        # 20 m short and carried back at 3 m/s: a large forward push wanted
        out = law.commands(0.1, x_e=p.target - 20.0, gear_height=0.1, **kw)
        levers.append(out["lever"])
    v_ref = 0.06 + 0.04 * 0.1  # the calm envelope (no gusts measured) at 0.1 m
    f_up = p.heaviness - p.mass_z * (v_ref + 0.1 * v_ref / 8.0) / 2.0  # integral 0.1 s
    assert levers[0] == pytest.approx(f_up / (p.pair_thrust * math.sin(math.radians(70.0))))
    # not committed, the least-squares fit trades that lift for the forward push
    assert levers[1] > levers[0] + 0.1


@pytest.mark.parametrize("h", [0.0, 0.2, 1.5, 3.0, 6.0, 20.0])
@pytest.mark.parametrize("env", [SinkEnvelope(0.25, 0.06, 0.04, 4.0),
                                 SinkEnvelope(0.4, 0.12, 0.08, 5.0),
                                 SinkEnvelope(0.3, 0.1, 0.0, 4.0),
                                 SinkEnvelope(0.05, 0.1, 0.2, 4.0)])
def test_the_envelopes_time_to_the_ground_matches_its_integration(env: SinkEnvelope,
                                                                  h: float) -> None:
    from scipy.integrate import solve_ivp

    ground = lambda t, y: y[0]  # noqa: E731
    ground.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(lambda t, y: [-env.at(y[0])], (0.0, 1e4), [h + 1e-12], events=ground,
                    method="DOP853", rtol=1e-12, atol=1e-14)
    expected = sol.t_events[0][0] if h > 0.0 else 0.0
    assert env.time_to_ground(h) == pytest.approx(expected, rel=1e-8, abs=1e-9)
    assert SinkEnvelope(0.0, 0.06, 0.04, 4.0).time_to_ground(h) == (math.inf if h else 0.0)


def test_a_ship_leaving_the_point_is_captured_on_its_predicted_touchdown() -> None:
    env = SinkEnvelope(0.4, 0.12, 0.08, 5.0)
    t_down = env.time_to_ground(1.5)  # 8.7 s
    s = _settings(capture_lead=1.0)
    # 3 m past the point, leaving at 0.5 m/s: it would meet the ground 7.3 m past it
    assert sink_branch(1.5, 3.0, 0.5, 0.0, s, env) == (0.0, "wait")
    assert sink_branch(1.5, 3.0, 0.5, 0.0, _settings(capture_lead=0.0), env)[1] == "capture"
    # half the lead: 3 + 2.2 m, still outside; at 0.3 m/s 3 + 1.3 m, inside
    assert sink_branch(1.5, 3.0, 0.5, 0.0, _settings(capture_lead=0.5), env)[1] == "wait"
    assert 3.0 + 0.5 * 0.3 * t_down < 5.0
    assert sink_branch(1.5, 3.0, 0.3, 0.0, _settings(capture_lead=0.5), env)[1] == "capture"
    # closing on the point, no lead: 4 m short at 1 m/s is captured, 8 m short is not
    assert sink_branch(1.5, -4.0, 1.0, 0.0, s, env)[1] == "capture"
    assert sink_branch(1.5, -8.0, 1.0, 0.0, s, env)[1] == "catch"


def test_a_ship_moving_through_the_capture_radius_is_timed_down_before_its_far_edge() -> None:
    gusty = SinkEnvelope(0.4, 0.12, 0.08, 5.0, 1.0)
    s = _settings(pass_margin=2.0)
    # 3 m short, closing at 2.5 m/s, 0.6 m up: 0.6 x 2.5 / (5 + 3 - 2) = 0.25 m/s, more
    # than the envelope's 0.168 m/s
    assert gusty.at(0.6) == pytest.approx(0.168)
    v, branch = sink_branch(0.6, -3.0, 2.5, 0.0, s, gusty)
    assert branch == "pass" and v == pytest.approx(0.25)
    # half the weight: half the timed rate, below the envelope, which then governs
    half = SinkEnvelope(0.4, 0.12, 0.08, 5.0).blend(gusty, 0.5)
    assert half.pass_weight == pytest.approx(0.5)
    assert sink_branch(0.6, -3.0, 2.5, 0.0, s, half) == (pytest.approx(half.at(0.6)), "capture")
    # no weight (calm air): the envelope, as before the rule
    calm = SinkEnvelope(0.4, 0.12, 0.08, 5.0)
    assert sink_branch(0.6, -3.0, 2.5, 0.0, s, calm) == (pytest.approx(0.168), "capture")
    # a rate beyond the catch rate is not asked for: 0.9 m up, 0.375 m/s > 0.3
    assert sink_branch(0.9, -3.0, 2.5, 0.0, s, gusty)[1] == "capture"
    # nearly still over the point: no timing
    assert sink_branch(0.6, 0.5, 0.01, 0.0, s, gusty)[1] == "capture"
    # leaving, with no room left before the margin: the lead test as before (wait)
    assert sink_branch(1.5, 3.0, 0.5, 0.0, s, gusty) == (0.0, "wait")


@pytest.mark.parametrize("pass_weight, inside", [(1.0, True), (0.0, False)])
def test_the_pass_timing_lands_a_ship_carried_through_at_2_m_s_inside_the_radius(
        pass_weight: float, inside: bool) -> None:
    """The kinematics of the reference alone (the sink followed exactly, the ground speed
    constant): from 4 m short and 0.8 m up at 2 m/s the envelope would meet the ground
    6.7 m past the point, so past it the lead test sends the ship back up to wait; the
    timed pass sets it down 3 m past the point, the margin inside the 5 m edge."""
    env = SinkEnvelope(0.4, 0.12, 0.08, 5.0, pass_weight)
    s = _settings(pass_margin=2.0)
    e, h, vg, dt = -4.0, 0.8, 2.0, 1e-3
    while h > 0.0 and e < 10.0:
        h -= sink_reference(h, e, vg, 0.0, s, env) * dt
        e += vg * dt
    assert (h <= 0.0 and abs(e) <= 5.0) == inside, (e, h)
    if inside:
        assert e == pytest.approx(3.0, abs=0.05)  # 5 m - the 2 m margin


def test_after_the_patience_a_closing_ship_is_timed_to_meet_the_ground_at_the_point() -> None:
    env = SinkEnvelope(0.4, 0.12, 0.08, 5.0, 1.0)
    s = _settings(patience=40.0, patience_catch_window=40.0)
    late = 41.0  # [s] in the descent
    # 20 m short at 1 m/s, 1.5 m up: 1.5 / 20 s
    assert sink_branch(1.5, -20.0, 1.0, late, s, env) == (pytest.approx(0.075), "patience")
    # 60 m short: 60 s to go, beyond the window: the envelope
    assert sink_branch(1.5, -60.0, 1.0, late, s, env) == (pytest.approx(env.at(1.5)),
                                                         "patience")
    # moving away, or nearly still: the envelope
    assert sink_branch(1.5, -20.0, -1.0, late, s, env)[0] == pytest.approx(env.at(1.5))
    assert sink_branch(1.5, -20.0, 0.01, late, s, env)[0] == pytest.approx(env.at(1.5))
    # a rate beyond the envelope and the catch rate is not asked for: the envelope
    assert sink_branch(6.0, -10.0, 1.0, late, s, env)[0] == pytest.approx(env.at(6.0))
    # before the patience the same ship waits at the hover height
    assert sink_branch(1.5, -20.0, 1.0, 39.0, s, env)[1] == "wait"
    # kinematics (the sink followed exactly, the ground speed constant): from 30 m short
    # the timed descent meets the ground at the point; the envelope 21 m short of it
    for window, landing in ((40.0, 0.0), (0.0, -30.0 + env.time_to_ground(1.5))):
        e, h, dt = -30.0, 1.5, 1e-3
        while h > 0.0:
            h -= sink_reference(h, e, 1.0, late, _settings(patience_catch_window=window),
                                env) * dt
            e += dt
        assert e == pytest.approx(landing, abs=0.05), (window, e)


def test_the_gust_meter_reads_the_rms_of_the_wind_about_its_running_mean() -> None:
    meter = GustMeter(30.0)
    s = _settings()
    for k in range(3000):  # a steady 4 m/s head wind for 300 s: still air to the meter
        meter.update(0.1 * k, -4.0, 0.0)
    assert meter.level == 0.0
    assert meter.envelope(s) == s.calm
    # sines of 1.2 m/s (along) and 0.5 m/s (vertical) about it, 20 s and 7 s periods:
    # rms sqrt(1.2^2 + 0.5^2) / sqrt 2 = 0.919 m/s, read to the exponential average's
    # ripple and bias (window 30 s against periods of 7-20 s: a few per cent)
    levels = []
    for k in range(3000, 12000):
        t = 0.1 * k
        levels.append(meter.update(t, -4.0 + 1.2 * math.sin(2 * math.pi * t / 20.0),
                                   0.5 * math.sin(2 * math.pi * t / 7.0)))
    exact = math.hypot(1.2, 0.5) / math.sqrt(2.0)
    assert np.mean(levels[-3000:]) == pytest.approx(exact, rel=0.05)
    assert meter.envelope(s) == s.gusty  # wholly gusty above the 0.5 m/s reference
    # half the reference: half-way between the calm and the gusty envelope
    half = s.calm.blend(s.gusty, 0.5)
    assert half.touch_rate == pytest.approx(0.09) and half.capture == pytest.approx(4.5)
    assert half.at(1.0) == pytest.approx(min(0.325, 0.09 + 0.06))
    assert meter.envelope(_settings(gust_reference=0.0)) == s.calm
    with pytest.raises(ValueError, match="-1"):
        GustMeter(-1.0)


def test_the_sink_integral_does_not_wind_up_while_an_updraft_holds_the_lever_at_its_stop(
) -> None:
    law = DTLandingController(SC, CFG).descent
    p = law.plant
    still = dict(theta=0.0, q=0.0, x_e=p.target, side_swivel=math.pi / 2, ground_speed=0.0,
                 gear_height=3.0, wind_u=-4.0)
    for k in range(100):  # 10 s carried up at 1.5 m/s: the least lever cannot stop it
        out = law.commands(0.1 * k, climb_rate=1.5, **still)
        assert out["lever"] == p.lever_range[0]
    # the updraft over, sinking as wanted (the calm envelope at 3 m): the heaviness on the
    # side pair (level and still, so the rear engine asks nothing), no wound-up integral
    # (with it, 10 s x 1.68 m/s: the lever at its stop again)
    v_ref = min(0.25, 0.06 + 0.04 * 3.0)
    out = law.commands(10.0, climb_rate=-v_ref, **still)
    assert law.last_sink_reference == pytest.approx(v_ref)
    assert out["lever"] == pytest.approx(p.heaviness / p.pair_thrust)


def test_in_measured_gusts_the_final_descent_flies_the_gusty_envelope() -> None:
    ctl = DTLandingController(SC, CFG)
    x = _state(x_e=SC.landing.target_distance + 4.5, z_e=-15.0, mu_side=math.pi / 2)
    gear = 15.0 - max(z for _, z in SC.vehicle.landing_gear.points)
    ctl.final_descent(200.0, x)  # still air: the calm envelope, 4.5 m is off the point
    assert ctl.descent.last_branch == "descend"
    assert ctl.descent.last_sink_reference == pytest.approx(min(0.25, 0.06 + 0.04 * gear))
    for k in range(900):  # 90 s of a 1 m/s along-track gust sine (rms 0.71 m/s)
        ctl.gusts.update(0.1 * k, -4.0 + math.sin(0.1 * k), 0.0)
    assert ctl.gusts.level > CFG.final_descent_gust_reference
    ctl.final_descent(200.1, x)  # within the gusty capture radius (5 m), its envelope
    assert ctl.descent.last_branch == "capture"
    assert ctl.descent.last_envelope == ctl.descent.settings.gusty
    assert ctl.descent.last_sink_reference == pytest.approx(min(0.4, 0.12 + 0.08 * gear))


def test_hover_over_the_target_asks_the_heaviness_less_the_sink_correction() -> None:
    ctl = DTLandingController(SC, CFG)
    x = _state(x_e=SC.landing.target_distance, z_e=-15.0, mu_side=math.pi / 2)
    out = ctl.final_descent(200.0, x)
    props = MassProperties.from_config(SC.vehicle).with_heaviness(
        SC.initial.static_heaviness)
    m_z = props.mass + added_masses(SC.vehicle.hull).a33
    pair = 2.0 * float(SC.vehicle.propulsion.max_thrust_per_engine.y[0])
    gear = 15.0 - max(z for _, z in SC.vehicle.landing_gear.points)
    v_ref = min(0.25, 0.06 + 0.04 * gear)  # the envelope over the point
    assert ctl.descent.last_sink_reference == pytest.approx(v_ref)
    # at rest the sink is v_ref short: less than the weight's share, all on the side
    # pair (level and still: the rear engine's pitch hold asks nothing yet)
    f_up = props.static_heaviness * STANDARD_GRAVITY - m_z * v_ref / 2.0
    assert f_up > 0.0
    assert out["lever_side_cmd"] == pytest.approx(f_up / pair)
    assert out["lever_rear_cmd"] == 0.0
    assert out["elevator"] == 0.0
    # the 4 m/s head wind's hull drag is met ahead of the position error: tilted forward
    hull = SC.vehicle.hull
    drag = 0.5 * 1.225 * hull.axial_drag_coefficient * hull.envelope_volume ** (2 / 3) * 16.0
    assert out["mu_side_cmd"] == pytest.approx(math.atan2(f_up, drag), rel=1e-9)


def test_a_climb_gets_reversed_thrust_and_a_position_ahead_a_swivel_back() -> None:
    ctl = DTLandingController(SC, CFG)
    climbing = _state(x_e=SC.landing.target_distance, z_e=-15.0, w=-1.0, mu_side=math.pi / 2)
    out = ctl.final_descent(200.0, climbing)
    assert out["lever_side_cmd"] < 0.0
    # thrust reversed along the vertical, a little back against the head wind's drag
    assert math.pi / 2 < out["mu_side_cmd"] < math.pi / 2 + 0.05
    ctl = DTLandingController(SC, CFG)
    ahead = _state(x_e=SC.landing.target_distance + 20.0, z_e=-15.0, w=0.25,
                   mu_side=math.pi / 2)
    out = ctl.final_descent(200.0, ahead)
    assert out["mu_side_cmd"] > math.pi / 2  # tilted back
    assert out["lever_side_cmd"] > 0.0


def test_lift_comes_first_when_a_head_gust_pushes_the_ship_back() -> None:
    """50 m short, pushed back at 2.6 m/s, the gear 4 m up: the forward push wanted is many
    times the lift. The thrust line stays at least final_descent_thrust_elevation above
    the horizontal, lever forward; with the elevation 0 it is laid down for the push."""
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    pushed = _state(x_e=SC.landing.target_distance - 50.0, z_e=-(gear_z + 4.0), u=-2.6,
                    mu_side=math.pi / 2)
    for elevation in (math.radians(60.0), math.radians(45.0)):
        ctl = DTLandingController(SC, dataclasses.replace(
            CFG, final_descent_thrust_elevation=elevation,
            final_descent_far_thrust_elevation=elevation))
        out = ctl.final_descent(200.0, pushed)
        assert out["mu_side_cmd"] == pytest.approx(elevation)  # level: mu = phi
        assert out["lever_side_cmd"] > 0.0
    # 50 m off and drifting further away: the far elevation (40 deg by default)
    out = DTLandingController(SC, CFG).final_descent(200.0, pushed)
    assert out["mu_side_cmd"] == pytest.approx(CFG.final_descent_far_thrust_elevation)
    assert CFG.final_descent_far_thrust_elevation == pytest.approx(math.radians(40.0))
    # ... but not while closing on the point (pushed forward, towards it)
    closing = _state(x_e=SC.landing.target_distance - 50.0, z_e=-(gear_z + 4.0), u=0.5,
                     mu_side=math.pi / 2)
    out = DTLandingController(SC, CFG).final_descent(200.0, closing)
    assert out["mu_side_cmd"] >= math.radians(60.0) - 1e-12
    ctl = DTLandingController(SC, dataclasses.replace(
        CFG, final_descent_thrust_elevation=0.0, final_descent_far_thrust_elevation=0.0))
    assert ctl.final_descent(200.0, pushed)["mu_side_cmd"] < math.radians(20.0)
    # wanting to sink faster (climbing at 1 m/s) and to go forward: reversed thrust along
    # a line tilted back, so that it pushes down and forward, not down and back
    climbing = _state(x_e=SC.landing.target_distance - 50.0, z_e=-(gear_z + 4.0), u=-2.6,
                      w=-1.0, mu_side=math.pi / 2)
    out = DTLandingController(SC, CFG).final_descent(200.0, climbing)
    assert out["lever_side_cmd"] < 0.0
    assert out["mu_side_cmd"] == pytest.approx(SC.actuator_limits.side_swivel_max)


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
    # within the capture radius: down the envelope to about v_0 at the ground
    assert td.sink_rate == pytest.approx(0.06, abs=0.04)
    assert abs(td.along_track_error) < 1.0
    assert abs(math.degrees(td.pitch)) < 2.0


def test_below_the_handover_height_the_final_descent_flies_for_good() -> None:
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    ctl = DTLandingController(SC, CFG)  # the default landing plans no ballast drop
    ctl.a = np.zeros(ctl.config.layout.size)
    high = _state(x_e=900.0, z_e=-(gear_z + 6.5))
    low = _state(x_e=900.0, z_e=-(gear_z + 5.5))
    assert not ctl.check_handover(100.0, high)
    assert ctl.phase(100.0) == "PROGRAM"
    assert ctl.check_handover(100.1, low)
    assert ctl.phase(100.2) == "FINAL_DESCENT"
    assert ctl.check_handover(100.3, high)  # for good: no return to the program
    assert ctl.program_commands(100.3, high) == ctl.final_descent(100.3, high)
    off = DTLandingController(SC, dataclasses.replace(CFG, final_descent_height=0.0))
    assert not off.check_handover(100.0, low)
    # with a drop planned, not before the drop (the law is for the touchdown's masses)
    turb = load_scenario(scenario_dir() / "turbulent_landing.yaml")
    ctl = DTLandingController(turb, CFG)
    assert not ctl.check_handover(100.0, low)
    ctl.notify_ballast_drop()
    assert ctl.check_handover(100.1, low)


def test_a_pitch_slam_in_the_terminal_phase_hands_over_at_any_height() -> None:
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    guard = math.radians(8.0)
    cfg = dataclasses.replace(CFG, final_descent_pitch_guard=guard)
    t_land = SC.landing.landing_time
    high = dict(x_e=990.0, z_e=-(gear_z + 14.0))
    slam = _state(theta=-(guard + 0.01), **high)
    level = _state(theta=guard - 0.01, **high)
    ctl = DTLandingController(SC, cfg)
    ctl.a = np.zeros(ctl.config.layout.size)
    # before the terminal phase the program may pitch the ship as it plans
    assert not ctl.check_handover(t_land - 30.0, slam)
    ctl.landing_time(t_land - ctl.config.terminal_floor)  # T_eff frozen
    assert not ctl.check_handover(t_land - 10.0, level)
    assert ctl.check_handover(t_land - 9.9, slam)
    assert ctl.check_handover(t_land - 9.8, level)  # for good
    assert ctl.phase(t_land - 9.8) == "FINAL_DESCENT"
    off = DTLandingController(SC, dataclasses.replace(CFG, final_descent_pitch_guard=0.0))
    off.a = np.zeros(off.config.layout.size)
    off.landing_time(t_land - off.config.terminal_floor)
    assert not off.check_handover(t_land - 9.9, slam)


def test_the_pitch_guard_sees_a_slam_in_progress() -> None:
    """In the terminal phase the guard acts on the pitch ``lead`` seconds ahead."""
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    guard, lead = math.radians(8.0), 2.0
    cfg = dataclasses.replace(CFG, final_descent_pitch_guard=guard,
                              final_descent_pitch_lead=lead)
    t_land = SC.landing.landing_time
    high = dict(x_e=990.0, z_e=-(gear_z + 14.0), theta=-math.radians(2.0))
    # -2 deg now, at -3.5 deg/s: -9 deg in 2 s; at -2.5 deg/s: -7 deg
    slamming = _state(q=-math.radians(3.5), **high)
    turning = _state(q=-math.radians(2.5), **high)
    for lead_s, hands_over in ((lead, True), (0.0, False)):
        ctl = DTLandingController(SC, dataclasses.replace(cfg, final_descent_pitch_lead=lead_s))
        ctl.a = np.zeros(ctl.config.layout.size)
        assert not ctl.check_handover(t_land - 30.0, slamming)  # before the terminal phase
        ctl.landing_time(t_land - ctl.config.terminal_floor)
        assert not ctl.check_handover(t_land - 10.0, turning)
        assert ctl.check_handover(t_land - 9.9, slamming) is hands_over


def test_a_ship_sinking_too_fast_to_stop_in_its_height_is_handed_over_above_6_m() -> None:
    """The stopping-distance handover: sinking at v, below v lag + v^2 / (2 a) + margin,
    the lag the engines' time constant."""
    gear_z = max(z for _, z in SC.vehicle.landing_gear.points)
    a, margin = 0.3, 1.0
    lag = SC.vehicle.propulsion.engine_time_constant
    assert lag == pytest.approx(1.5)
    cfg = dataclasses.replace(CFG, final_descent_height=6.0,
                              final_descent_stop_deceleration=a, final_descent_stop_margin=margin)
    floor = 2.0 * lag + 2.0 ** 2 / (2.0 * a) + margin  # 10.67 m for 2 m/s
    above = _state(x_e=990.0, z_e=-(gear_z + floor + 0.05), w=2.0)
    below = _state(x_e=990.0, z_e=-(gear_z + floor - 0.05), w=2.0)
    slow = _state(x_e=990.0, z_e=-(gear_z + floor - 0.05), w=1.0)  # floor 6 m then (4.2)
    ctl = DTLandingController(SC, cfg)
    ctl.a = np.zeros(ctl.config.layout.size)
    assert not ctl.check_handover(100.0, above)
    assert not ctl.check_handover(100.1, slow)
    assert ctl.check_handover(100.2, below)
    assert ctl.phase(100.3) == "FINAL_DESCENT"
    for change in ({"final_descent_stop_deceleration": 0.0}, {"final_descent_height": 0.0}):
        off = DTLandingController(SC, dataclasses.replace(cfg, **change))
        off.a = np.zeros(off.config.layout.size)
        assert not off.check_handover(100.2, below), change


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
