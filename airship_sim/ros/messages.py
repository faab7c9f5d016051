"""Pure conversions between the library's plain values and the project's ROS messages.

No node, no rclpy: only message classes (usable with no ROS running). Frames and units at the
ROS boundary follow REP-103/REP-105 (see :mod:`airship_sim.frames`):

- /airship/odom (nav_msgs/Odometry): pose in the world frame ``map`` (x along track, y left,
  z up = altitude of the CV, m; orientation FLU body to world), twist in ``base_link`` (FLU:
  linear (u, 0, -w) m/s, angular (0, -q, 0) rad/s). ``header.stamp`` is the sim time.
- /airship/actuators (sensor_msgs/JointState): named entries :data:`ACTUATOR_NAMES`; position
  in rad (swivels, elevator) or as a fraction of T_max (levers, unit 1); effort: the thrust in
  N of the engine group on the ``lever_side`` / ``lever_rear`` entries, and the total thrust
  on ``thrust`` (whose position is NaN), 0 on the other entries.
- /airship/actuator_cmd (sensor_msgs/JointState): entries :data:`COMMAND_NAMES` (position
  only), ``header.stamp`` = the sim time of the state the command answers (lock-step key).
- /airship/wind, /airship/gust (geometry_msgs/Vector3Stamped): world ``map`` frame, m/s; an
  earth-axes wind (u_g along track, w_g down) is (u_g, 0, -w_g).
- /airship/events (std_msgs/String): JSON ``{"event": name, "t": s, ...figures}``.
- diagnostics (diagnostic_msgs/DiagnosticArray): one status, key/value strings.
- /controller/path (nav_msgs/Path): predicted CV positions in ``map``.

Times are carried as integer nanoseconds (:func:`ns_to_stamp`, :func:`stamp_to_ns`) so that a
command's stamp equals the state's stamp exactly (the lock-step key).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, fields
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Odometry, Path
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from airship_sim.frames import (
    Quaternion,
    RosLongitudinal,
    Vector3,
    longitudinal_from_ros,
    longitudinal_to_ros,
)

__all__ = [
    "ACTUATOR_NAMES",
    "BODY_FRAME",
    "COMMAND_NAMES",
    "WORLD_FRAME",
    "ActuatorCommand",
    "ActuatorState",
    "BodyState",
    "CommandLimits",
    "actuators_from_joint_state",
    "actuators_to_joint_state",
    "clock_msg",
    "command_from_joint_state",
    "command_to_joint_state",
    "diagnostic_array",
    "diagnostic_values",
    "event_from_string",
    "event_to_string",
    "full_state",
    "ns_to_s",
    "ns_to_stamp",
    "odometry_from_state",
    "path_from_points",
    "s_to_ns",
    "sanitize_command",
    "stamp_to_ns",
    "state_from_odometry",
    "vector3_from_wind",
    "wind_from_vector3",
]

WORLD_FRAME = "map"
BODY_FRAME = "base_link"
ACTUATOR_NAMES: tuple[str, ...] = ("mu_side", "mu_rear", "lever_side", "lever_rear", "thrust",
                                   "elevator")
COMMAND_NAMES: tuple[str, ...] = ("mu_side_cmd", "lever_side_cmd", "mu_rear_cmd",
                                  "lever_rear_cmd", "elevator")

# diagnostic levels (diagnostic_msgs/DiagnosticStatus), as plain ints (bytes in the message)
OK, WARN, ERROR, STALE = 0, 1, 2, 3


# --- time ----------------------------------------------------------------------------------
def s_to_ns(t: float) -> int:
    """Seconds -> integer nanoseconds (rounded)."""
    return int(round(t * 1e9))


def ns_to_s(ns: int) -> float:
    return ns * 1e-9


def ns_to_stamp(ns: int) -> TimeMsg:
    """Integer nanoseconds (>= 0) -> builtin_interfaces/Time."""
    sec, nanosec = divmod(int(ns), 1_000_000_000)
    return TimeMsg(sec=sec, nanosec=nanosec)


def stamp_to_ns(stamp: Any) -> int:
    """builtin_interfaces/Time -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def clock_msg(ns: int) -> Clock:
    """rosgraph_msgs/Clock at sim time ``ns``."""
    return Clock(clock=ns_to_stamp(ns))


# --- state -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class BodyState:
    """The rigid-body part of the model state (flight mechanics, SI): x_e along track and
    z_e down (m, earth axes), theta pitch (rad, nose up), u, w body FRD velocities (m/s),
    q pitch rate (rad/s)."""

    u: float
    w: float
    q: float
    x_e: float
    z_e: float
    theta: float

    def finite(self) -> bool:
        return all(math.isfinite(getattr(self, f.name)) for f in fields(self))


def odometry_from_state(ns: int, body: BodyState, *, frame_id: str = WORLD_FRAME,
                        child_frame_id: str = BODY_FRAME) -> Odometry:
    """nav_msgs/Odometry of a body state at sim time ``ns`` (REP-103, see the module doc)."""
    ros = longitudinal_to_ros(body.x_e, -body.z_e, body.theta, body.u, body.w, body.q)
    m = Odometry()
    m.header.stamp = ns_to_stamp(ns)
    m.header.frame_id = frame_id
    m.child_frame_id = child_frame_id
    p, o = m.pose.pose.position, m.pose.pose.orientation
    p.x, p.y, p.z = ros.position
    o.w, o.x, o.y, o.z = ros.orientation
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    lin.x, lin.y, lin.z = ros.linear
    ang.x, ang.y, ang.z = ros.angular
    return m


def state_from_odometry(msg: Odometry) -> tuple[int, BodyState]:
    """Inverse of :func:`odometry_from_state`: (stamp ns, body state)."""
    p, o = msg.pose.pose.position, msg.pose.pose.orientation
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    ros = RosLongitudinal(Vector3(p.x, p.y, p.z), Quaternion(o.w, o.x, o.y, o.z),
                          Vector3(lin.x, lin.y, lin.z), Vector3(ang.x, ang.y, ang.z))
    x_e, h, theta, u, w, q = longitudinal_from_ros(ros)
    return stamp_to_ns(msg.header.stamp), BodyState(u=u, w=w, q=q, x_e=x_e, z_e=-h,
                                                    theta=theta)


# --- actuators -------------------------------------------------------------------------------
@dataclass(frozen=True)
class ActuatorState:
    """Actuator states: swivels mu_side, mu_rear (rad), levers (1, fraction of T_max(V)),
    thrusts of the side pair and the rear engine (N), elevator deflection (rad)."""

    mu_side: float
    mu_rear: float
    lever_side: float
    lever_rear: float
    thrust_side: float = 0.0
    thrust_rear: float = 0.0
    elevator: float = 0.0

    def finite(self) -> bool:
        return all(math.isfinite(getattr(self, f.name)) for f in fields(self))


def actuators_to_joint_state(ns: int, a: ActuatorState) -> JointState:
    """sensor_msgs/JointState of the actuator states (names :data:`ACTUATOR_NAMES`)."""
    m = JointState()
    m.header.stamp = ns_to_stamp(ns)
    m.header.frame_id = BODY_FRAME
    m.name = list(ACTUATOR_NAMES)
    m.position = [float(a.mu_side), float(a.mu_rear), float(a.lever_side), float(a.lever_rear),
                  math.nan, float(a.elevator)]
    m.velocity = []
    m.effort = [0.0, 0.0, float(a.thrust_side), float(a.thrust_rear),
                float(a.thrust_side + a.thrust_rear), 0.0]
    return m


def _entries(msg: JointState, names: Sequence[str], what: str) -> dict[str, float]:
    pos = list(msg.position)
    index = {n: i for i, n in enumerate(msg.name)}
    missing = [n for n in names if n not in index or index[n] >= len(pos)]
    if missing:
        raise ValueError(f"{what}: JointState lacks position entries {missing} "
                         f"(has names {list(msg.name)})")
    return {n: float(pos[index[n]]) for n in names}


def actuators_from_joint_state(msg: JointState) -> tuple[int, ActuatorState]:
    """Inverse of :func:`actuators_to_joint_state`; ValueError when an entry is missing."""
    v = _entries(msg, ("mu_side", "mu_rear", "lever_side", "lever_rear", "elevator"),
                 "actuators")
    eff = list(msg.effort)
    idx = {n: i for i, n in enumerate(msg.name)}

    def effort(name: str) -> float:
        i = idx.get(name, len(eff))
        return float(eff[i]) if i < len(eff) else 0.0

    return stamp_to_ns(msg.header.stamp), ActuatorState(
        mu_side=v["mu_side"], mu_rear=v["mu_rear"], lever_side=v["lever_side"],
        lever_rear=v["lever_rear"], thrust_side=effort("lever_side"),
        thrust_rear=effort("lever_rear"), elevator=v["elevator"])


def full_state(body: BodyState, act: ActuatorState) -> dict[str, float]:
    """The model state by name (airship_sim.dynamics.STATE_NAMES) from odometry + actuators."""
    d = asdict(body)
    d.update(mu_side=act.mu_side, mu_rear=act.mu_rear, lever_side=act.lever_side,
             lever_rear=act.lever_rear)
    return d


# --- commands --------------------------------------------------------------------------------
@dataclass(frozen=True)
class ActuatorCommand:
    """Actuator commands (the model inputs of airship_sim.dynamics): swivels (rad), levers (1),
    elevator (rad, > 0 trailing edge down)."""

    mu_side_cmd: float
    lever_side_cmd: float
    mu_rear_cmd: float
    lever_rear_cmd: float
    elevator: float

    @classmethod
    def from_any(cls, value: Any) -> ActuatorCommand:
        """From a mapping or an object with these attribute names (a library Command)."""
        if isinstance(value, ActuatorCommand):
            return value
        if isinstance(value, Mapping):
            return cls(**{n: float(value[n]) for n in COMMAND_NAMES})
        return cls(**{n: float(getattr(value, n)) for n in COMMAND_NAMES})

    def values(self) -> tuple[float, ...]:
        return tuple(float(getattr(self, n)) for n in COMMAND_NAMES)

    def finite(self) -> bool:
        return all(math.isfinite(v) for v in self.values())


def command_to_joint_state(ns: int, cmd: ActuatorCommand) -> JointState:
    """sensor_msgs/JointState of a command, stamped with the answered state's time."""
    m = JointState()
    m.header.stamp = ns_to_stamp(ns)
    m.header.frame_id = BODY_FRAME
    m.name = list(COMMAND_NAMES)
    m.position = [float(v) for v in cmd.values()]
    return m


def command_from_joint_state(msg: JointState) -> tuple[int, ActuatorCommand]:
    """Inverse of :func:`command_to_joint_state`; ValueError naming missing entries.

    Entries may come in any order; unknown names are ignored. Values are not checked here
    (see :func:`sanitize_command`).
    """
    v = _entries(msg, COMMAND_NAMES, "actuator command")
    return stamp_to_ns(msg.header.stamp), ActuatorCommand(**v)


@dataclass(frozen=True)
class CommandLimits:
    """Command ranges (from the scenario's actuator limits): swivels and levers [lo, hi],
    elevator |delta| <= elevator (rad)."""

    mu_side: tuple[float, float]
    mu_rear: tuple[float, float]
    lever: tuple[float, float]
    elevator: float

    @classmethod
    def from_scenario_limits(cls, lim: Any) -> CommandLimits:
        """From airship_sim.scenario.ActuatorLimits."""
        return cls(mu_side=(lim.side_swivel_min, lim.side_swivel_max),
                   mu_rear=(lim.rear_swivel_min, lim.rear_swivel_max),
                   lever=(lim.lever_min, lim.lever_max), elevator=lim.elevator)

    def range_of(self, name: str) -> tuple[float, float]:
        return {"mu_side_cmd": self.mu_side, "mu_rear_cmd": self.mu_rear,
                "lever_side_cmd": self.lever, "lever_rear_cmd": self.lever,
                "elevator": (-self.elevator, self.elevator)}[name]


def sanitize_command(cmd: ActuatorCommand, last: ActuatorCommand, limits: CommandLimits,
                     tol: float = 1e-9) -> tuple[ActuatorCommand, list[str]]:
    """A command safe to apply, and what was wrong with the one received.

    A non-finite entry is ignored (the last applied value of that entry is kept); an entry
    outside its range (beyond ``tol``) is clamped to it. Each problem is one text naming the
    entry and the value.
    """
    out: dict[str, float] = {}
    problems: list[str] = []
    for name in COMMAND_NAMES:
        v = float(getattr(cmd, name))
        lo, hi = limits.range_of(name)
        if not math.isfinite(v):
            problems.append(f"{name}={v} is not finite: ignored (kept {getattr(last, name):.6g})")
            v = float(getattr(last, name))
        if v < lo - tol or v > hi + tol:
            problems.append(f"{name}={v:.6g} outside [{lo:.6g}, {hi:.6g}]: clamped")
        out[name] = min(max(v, lo), hi)
    return ActuatorCommand(**out), problems


# --- wind, events ------------------------------------------------------------------------------
def vector3_from_wind(ns: int, ug: float, wg: float, *,
                      frame_id: str = WORLD_FRAME) -> Vector3Stamped:
    """geometry_msgs/Vector3Stamped of an earth-axes wind (u_g along track, w_g down; m/s):
    (u_g, 0, -w_g) in the ENU world frame."""
    m = Vector3Stamped()
    m.header.stamp = ns_to_stamp(ns)
    m.header.frame_id = frame_id
    m.vector.x, m.vector.y, m.vector.z = float(ug), 0.0, -float(wg)
    return m


def wind_from_vector3(msg: Vector3Stamped) -> tuple[int, float, float]:
    """Inverse of :func:`vector3_from_wind`: (stamp ns, u_g, w_g)."""
    return stamp_to_ns(msg.header.stamp), float(msg.vector.x), -float(msg.vector.z)


def event_to_string(name: str, t: float, figures: Mapping[str, Any] | None = None) -> String:
    """std_msgs/String with JSON ``{"event": name, "t": t, **figures}`` (non-finite -> null)."""
    data: dict[str, Any] = {"event": name, "t": float(t)}
    for k, v in (figures or {}).items():
        if isinstance(v, float) and not math.isfinite(v):
            v = None
        data[k] = v
    return String(data=json.dumps(data, sort_keys=True))


def event_from_string(msg: String | str) -> dict[str, Any]:
    """Inverse of :func:`event_to_string`; ValueError when not a JSON event object."""
    text = msg if isinstance(msg, str) else msg.data
    data = json.loads(text)
    if not isinstance(data, dict) or "event" not in data:
        raise ValueError(f"not an event object: {text!r}")
    return data


# --- diagnostics, path ---------------------------------------------------------------------------
def _text(v: Any) -> str:
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return json.dumps([float(x) if isinstance(x, (int, float)) else str(x) for x in v])
    return str(v)


def diagnostic_array(ns: int, name: str, level: int, message: str,
                     values: Mapping[str, Any], *,
                     hardware_id: str = "airship") -> DiagnosticArray:
    """diagnostic_msgs/DiagnosticArray with one status; values as key/value text (floats in
    repr, so they read back exactly)."""
    st = DiagnosticStatus(level=bytes([int(level)]), name=name, message=message,
                          hardware_id=hardware_id,
                          values=[KeyValue(key=str(k), value=_text(v)) for k, v in values.items()])
    m = DiagnosticArray()
    m.header.stamp = ns_to_stamp(ns)
    m.status = [st]
    return m


def diagnostic_values(msg: DiagnosticArray) -> dict[str, str]:
    """Key/value pairs of every status of ``msg`` (plus ``level`` and ``message`` of the
    first)."""
    out: dict[str, str] = {}
    for i, st in enumerate(msg.status):
        if i == 0:
            lvl = st.level
            out["level"] = str(lvl[0] if isinstance(lvl, (bytes, bytearray)) else int(lvl))
            out["message"] = st.message
        for kv in st.values:
            out[kv.key] = kv.value
    return out


def path_from_points(ns: int, points: Iterable[Sequence[float]], *,
                     frame_id: str = WORLD_FRAME) -> Path:
    """nav_msgs/Path of predicted points, rows (t [s], x_e [m], altitude h [m]) in the ENU
    world frame (x along track, z up); each pose stamped with its own t, identity
    orientation."""
    m = Path()
    m.header.stamp = ns_to_stamp(ns)
    m.header.frame_id = frame_id
    for pt in points:
        t, x_e, h = (float(v) for v in list(pt)[:3])
        if not (math.isfinite(t) and math.isfinite(x_e) and math.isfinite(h)):
            continue
        ps = PoseStamped()
        ps.header.stamp = ns_to_stamp(max(s_to_ns(t), 0))
        ps.header.frame_id = frame_id
        ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x_e, 0.0, h
        ps.pose.orientation.w = 1.0
        m.poses.append(ps)
    return m
