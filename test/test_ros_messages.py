"""Message conversion at the ROS boundary (frames, units, JointState naming), no ROS running."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_sim.ros import messages as m


def _body() -> m.BodyState:
    return m.BodyState(u=8.0, w=0.4, q=0.02, x_e=120.0, z_e=-95.0, theta=0.1)


def test_odometry_is_rep103_and_round_trips() -> None:
    ns = 12_300_000_000
    msg = m.odometry_from_state(ns, _body())
    assert msg.header.frame_id == "map" and msg.child_frame_id == "base_link"
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (12, 300_000_000)
    p = msg.pose.pose.position
    assert (p.x, p.y, p.z) == (120.0, 0.0, 95.0)          # z up = altitude
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    assert (lin.x, lin.y, lin.z) == (8.0, 0.0, -0.4)      # FLU: w down -> -z
    assert (ang.x, ang.y, ang.z) == (0.0, -0.02, 0.0)     # nose-up q -> -y (left axis)
    o = msg.pose.pose.orientation
    assert o.y == pytest.approx(-math.sin(0.05)) and o.w == pytest.approx(math.cos(0.05))
    ns2, back = m.state_from_odometry(msg)
    assert ns2 == ns
    for f in ("u", "w", "q", "x_e", "z_e", "theta"):
        assert getattr(back, f) == pytest.approx(getattr(_body(), f), abs=1e-14)


def test_actuator_joint_state_names_and_units() -> None:
    a = m.ActuatorState(mu_side=1.2, mu_rear=0.0, lever_side=0.43, lever_rear=0.0,
                        thrust_side=3100.0, thrust_rear=0.0, elevator=-0.05)
    js = m.actuators_to_joint_state(5, a)
    assert list(js.name) == ["mu_side", "mu_rear", "lever_side", "lever_rear", "thrust",
                             "elevator"]
    assert len(js.position) == len(js.effort) == 6
    assert js.effort[js.name.index("thrust")] == 3100.0
    assert js.effort[js.name.index("lever_side")] == 3100.0
    assert math.isnan(js.position[js.name.index("thrust")])
    assert m.actuators_from_joint_state(js) == (5, a)


def test_command_round_trip_in_any_order_and_missing_entries() -> None:
    cmd = m.ActuatorCommand(1.0, 0.5, 0.0, 0.0, 0.1)
    js = m.command_to_joint_state(100, cmd)
    assert list(js.name) == list(m.COMMAND_NAMES)
    assert m.command_from_joint_state(js) == (100, cmd)
    js.name = list(reversed(js.name))
    js.position = list(reversed(js.position))
    assert m.command_from_joint_state(js)[1] == cmd
    js.name = js.name[:-1]
    with pytest.raises(ValueError, match="lacks position entries"):
        m.command_from_joint_state(js)


def test_sanitize_clamps_out_of_range_and_ignores_nan() -> None:
    lim = m.CommandLimits(mu_side=(0.0, 2.0), mu_rear=(0.0, 1.5), lever=(-0.5, 1.0),
                          elevator=0.35)
    last = m.ActuatorCommand(1.0, 0.4, 0.0, 0.0, 0.0)
    safe, problems = m.sanitize_command(m.ActuatorCommand(math.nan, 3.0, 0.0, -1.0, 0.0),
                                        last, lim)
    assert safe == m.ActuatorCommand(1.0, 1.0, 0.0, -0.5, 0.0)
    assert len(problems) == 3
    assert any("mu_side_cmd" in p and "not finite" in p for p in problems)
    ok, none = m.sanitize_command(last, last, lim)
    assert ok == last and none == []


def test_wind_is_enu_and_events_are_json() -> None:
    v = m.vector3_from_wind(7, -4.0, 1.5)        # head wind, 1.5 m/s downdraft
    assert (v.vector.x, v.vector.y, v.vector.z) == (-4.0, 0.0, -1.5)
    assert m.wind_from_vector3(v) == (7, -4.0, 1.5)
    s = m.event_to_string("touchdown", 30.5, {"sink_rate_mps": np.float64(0.3),
                                              "bad": math.nan})
    ev = m.event_from_string(s)
    assert ev == {"event": "touchdown", "t": 30.5, "sink_rate_mps": 0.3, "bad": None}


def test_diagnostics_and_path() -> None:
    d = m.diagnostic_array(3, "controller", m.WARN, "NOT_CONVERGED",
                           {"solve_ms": 1.25, "iterations": 4})
    vals = m.diagnostic_values(d)
    assert vals["level"] == "1" and float(vals["solve_ms"]) == 1.25
    assert vals["iterations"] == "4"
    path = m.path_from_points(0, [(0.0, 10.0, 50.0), (1.0, 12.0, 48.0), (2.0, math.nan, 1.0)])
    assert len(path.poses) == 2 and path.header.frame_id == "map"
    assert path.poses[1].pose.position.z == 48.0
    assert m.stamp_to_ns(path.poses[1].header.stamp) == 1_000_000_000


def test_full_state_order_matches_the_model() -> None:
    from airship_dt_control.ros.controller_node import model_state
    from airship_sim.dynamics import STATE_NAMES

    a = m.ActuatorState(1.2, 0.1, 0.43, 0.05)
    x = model_state(_body(), a)
    d = dict(zip(STATE_NAMES, x, strict=True))
    assert d["z_e"] == -95.0 and d["mu_rear"] == 0.1 and d["lever_rear"] == 0.05


def test_a_recorded_scenario_path_resolves_in_any_checkout(tmp_path) -> None:
    from airship_sim.ros.simulator_node import portable_scenario_path, resolve_scenario
    from airship_sim.scenario import scenario_dir

    inside = scenario_dir() / "short_landing.yaml"
    assert portable_scenario_path(inside) == "scenarios/short_landing.yaml"
    assert resolve_scenario(portable_scenario_path(inside)) == scenario_dir().parent / \
        "scenarios/short_landing.yaml"
    outside = tmp_path / "mine.yaml"
    assert portable_scenario_path(outside) == str(outside)
