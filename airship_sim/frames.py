"""Frame conversions between the flight-mechanics convention and REP-103, pure (no rclpy).

Flight mechanics (the library): earth frame x along track, y to the right, z down; body frame
FRD (x forward, y right, z down); Euler angles roll phi, pitch theta (nose up positive), yaw psi
in the 3-2-1 sequence; altitude h = -z_e. Body velocities (u, v, w), rates (p, q, r).

REP-103 (the ROS boundary): world ENU-like, x along track, y left, z up; body FLU.

Both conversions are the rotation D = diag(1, -1, -1) (pi about x): positions
r_enu = D r_e, body vectors v_flu = D v_frd, and attitudes R_enu = D R_fm D with R_fm the
body-to-earth rotation. For pure pitch, R_fm = Ry(theta), and D Ry(theta) D = Ry(-theta): the
FLU body is rotated about the world y (left) axis by -theta, quaternion
(w, x, y, z) = (cos(theta/2), 0, -sin(theta/2), 0); its forward axis is
(cos theta, 0, sin theta) in ENU, climbing for theta > 0. In quaternion terms the map is
(w, x, y, z) -> (w, x, -y, -z), an involution.
"""

from __future__ import annotations

import math
from typing import NamedTuple

__all__ = [
    "Quaternion",
    "RosLongitudinal",
    "Vector3",
    "earth_to_enu",
    "enu_quaternion_from_euler",
    "enu_to_earth",
    "euler_from_enu_quaternion",
    "euler_from_quaternion",
    "flu_to_frd",
    "frd_to_flu",
    "longitudinal_from_ros",
    "longitudinal_to_ros",
    "pitch_from_enu_quaternion",
    "quaternion_fm_to_enu",
    "quaternion_from_euler",
    "rotate",
]


class Vector3(NamedTuple):
    """A 3-vector (m, m/s or rad/s by context)."""

    x: float
    y: float
    z: float


class Quaternion(NamedTuple):
    """A unit quaternion (w scalar first), body-to-world rotation."""

    w: float
    x: float
    y: float
    z: float


def _flip(v: tuple[float, float, float]) -> Vector3:
    return Vector3(float(v[0]), -float(v[1]), -float(v[2]))


def earth_to_enu(r_e: tuple[float, float, float]) -> Vector3:
    """Earth position (x along track, y right, z down; m) -> REP-103 world (z up = altitude)."""
    return _flip(r_e)


def enu_to_earth(r_enu: tuple[float, float, float]) -> Vector3:
    """Inverse of :func:`earth_to_enu` (the same map)."""
    return _flip(r_enu)


def frd_to_flu(v_frd: tuple[float, float, float]) -> Vector3:
    """Body FRD vector -> FLU: (u, v, w) -> (u, -v, -w); rates (p, q, r) -> (p, -q, -r)."""
    return _flip(v_frd)


def flu_to_frd(v_flu: tuple[float, float, float]) -> Vector3:
    """Inverse of :func:`frd_to_flu` (the same map)."""
    return _flip(v_flu)


def quaternion_from_euler(roll: float, pitch: float, yaw: float) -> Quaternion:
    """Body-to-world quaternion of 3-2-1 Euler angles (rad): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return Quaternion(
        w=cr * cp * cy + sr * sp * sy,
        x=sr * cp * cy - cr * sp * sy,
        y=cr * sp * cy + sr * cp * sy,
        z=cr * cp * sy - sr * sp * cy,
    )


def euler_from_quaternion(q: Quaternion) -> tuple[float, float, float]:
    """3-2-1 Euler angles (roll, pitch, yaw; rad) of a body-to-world quaternion."""
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def quaternion_fm_to_enu(q_fm: Quaternion) -> Quaternion:
    """FRD-body-to-earth(z down) quaternion -> FLU-body-to-ENU: D R D, i.e. (w, x, -y, -z).

    The same map converts back.
    """
    return Quaternion(q_fm.w, q_fm.x, -q_fm.y, -q_fm.z)


def enu_quaternion_from_euler(roll: float, pitch: float, yaw: float) -> Quaternion:
    """REP-103 orientation of a body with flight-mechanics Euler angles (rad, theta nose-up)."""
    return quaternion_fm_to_enu(quaternion_from_euler(roll, pitch, yaw))


def euler_from_enu_quaternion(q_enu: Quaternion) -> tuple[float, float, float]:
    """Flight-mechanics Euler angles (roll, pitch, yaw; rad) of a REP-103 orientation."""
    return euler_from_quaternion(quaternion_fm_to_enu(q_enu))


def pitch_from_enu_quaternion(q_enu: Quaternion) -> float:
    """Pitch theta (rad, nose up positive) of a REP-103 orientation."""
    return euler_from_enu_quaternion(q_enu)[1]


def rotate(q: Quaternion, v: tuple[float, float, float]) -> Vector3:
    """Rotate ``v`` by the unit quaternion ``q`` (body vector -> world vector)."""
    w, x, y, z = q
    vx, vy, vz = v
    # t = 2 q_vec x v; v' = v + w t + q_vec x t
    tx = 2 * (y * vz - z * vy)
    ty = 2 * (z * vx - x * vz)
    tz = 2 * (x * vy - y * vx)
    return Vector3(
        vx + w * tx + (y * tz - z * ty),
        vy + w * ty + (z * tx - x * tz),
        vz + w * tz + (x * ty - y * tx),
    )


class RosLongitudinal(NamedTuple):
    """A longitudinal state at the ROS boundary (nav_msgs/Odometry fields).

    position: world ENU (m); orientation: FLU body to world; linear: body FLU velocity (m/s);
    angular: body FLU rates (rad/s).
    """

    position: Vector3
    orientation: Quaternion
    linear: Vector3
    angular: Vector3


def longitudinal_to_ros(
    x_e: float, h: float, theta: float, u: float, w: float, q: float
) -> RosLongitudinal:
    """Longitudinal flight-mechanics state -> REP-103.

    x_e along-track distance (m), h altitude (m, = -z_e), theta pitch (rad, nose up), u, w body
    FRD velocities (m/s), q pitch rate (rad/s, nose up positive). Gives position (x_e, 0, h),
    twist linear (u, 0, -w), angular (0, -q, 0).
    """
    return RosLongitudinal(
        position=earth_to_enu((x_e, 0.0, -h)),
        orientation=enu_quaternion_from_euler(0.0, theta, 0.0),
        linear=frd_to_flu((u, 0.0, w)),
        angular=frd_to_flu((0.0, q, 0.0)),
    )


def longitudinal_from_ros(
    state: RosLongitudinal,
) -> tuple[float, float, float, float, float, float]:
    """Inverse of :func:`longitudinal_to_ros`: (x_e, h, theta, u, w, q)."""
    r_e = enu_to_earth(state.position)
    v = flu_to_frd(state.linear)
    om = flu_to_frd(state.angular)
    return (r_e.x, -r_e.z, pitch_from_enu_quaternion(state.orientation), v.x, v.z, om.y)
