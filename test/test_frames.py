"""Frame conversions flight mechanics <-> REP-103, no ROS."""

from __future__ import annotations

import math

import pytest

from airship_sim.frames import (
    Quaternion,
    earth_to_enu,
    enu_quaternion_from_euler,
    enu_to_earth,
    euler_from_enu_quaternion,
    flu_to_frd,
    frd_to_flu,
    longitudinal_from_ros,
    longitudinal_to_ros,
    pitch_from_enu_quaternion,
    quaternion_from_euler,
    rotate,
)


def close(a: tuple[float, ...], b: tuple[float, ...], tol: float = 1e-12) -> bool:
    return all(abs(x - y) <= tol for x, y in zip(a, b, strict=True))


def test_position_altitude_is_minus_z_down() -> None:
    r = earth_to_enu((120.0, 3.0, -250.0))  # 250 m above ground, 3 m to the right
    assert r == (120.0, -3.0, 250.0)
    assert enu_to_earth(r) == (120.0, 3.0, -250.0)


def test_body_velocity_and_rates() -> None:
    assert frd_to_flu((10.0, 1.0, 2.0)) == (10.0, -1.0, -2.0)  # u, v, w -> x, y, z
    assert frd_to_flu((0.0, 0.1, 0.0)).y == -0.1  # q -> angular y = -q
    assert flu_to_frd(frd_to_flu((1.0, 2.0, 3.0))) == (1.0, 2.0, 3.0)


@pytest.mark.parametrize("theta_deg", [-30.0, -5.0, 0.0, 5.0, 30.0])
def test_pure_pitch_quaternion(theta_deg: float) -> None:
    theta = math.radians(theta_deg)
    q = enu_quaternion_from_euler(0.0, theta, 0.0)
    assert close(q, (math.cos(theta / 2), 0.0, -math.sin(theta / 2), 0.0))
    forward = rotate(q, (1.0, 0.0, 0.0))
    assert close(forward, (math.cos(theta), 0.0, math.sin(theta)))
    assert math.isclose(pitch_from_enu_quaternion(q), theta, abs_tol=1e-12)


def test_nose_up_climbs_in_enu_and_descends_in_z_down() -> None:
    theta = math.radians(10.0)
    fwd_enu = rotate(enu_quaternion_from_euler(0.0, theta, 0.0), (1.0, 0.0, 0.0))
    assert fwd_enu.z > 0.0
    fwd_e = rotate(quaternion_from_euler(0.0, theta, 0.0), (1.0, 0.0, 0.0))
    assert fwd_e.z < 0.0  # z down: up is negative
    # the same physical vector in both frames
    assert close(earth_to_enu(fwd_e), fwd_enu)


@pytest.mark.parametrize("angles", [(0.1, 0.2, 0.3), (-0.4, 0.05, 2.0), (0.0, -0.3, -1.0)])
def test_general_attitude_consistent_with_vector_maps(angles: tuple[float, float, float]) -> None:
    q_fm = quaternion_from_euler(*angles)
    q_enu = enu_quaternion_from_euler(*angles)
    for v in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.3, -0.2, 0.9)):
        # body FRD v -> earth, converted to ENU == body FLU v rotated by the ENU quaternion
        assert close(earth_to_enu(rotate(q_fm, v)), rotate(q_enu, frd_to_flu(v)), 1e-12)
    assert close(euler_from_enu_quaternion(q_enu), angles, 1e-12)


def test_longitudinal_round_trip() -> None:
    state = (350.0, 42.0, math.radians(-4.0), 8.5, 0.7, -0.02)
    ros = longitudinal_to_ros(*state)
    assert ros.position == (350.0, 0.0, 42.0)
    assert close(ros.linear, (8.5, 0.0, -0.7))
    assert close(ros.angular, (0.0, 0.02, 0.0))
    assert close(longitudinal_from_ros(ros), state, 1e-12)
    assert isinstance(ros.orientation, Quaternion)
