"""Controller node: the landing controller library on ROS topics, in sim time.

Run: ``python -m airship_dt_control.ros.controller_node --ros-args --params-file
msg_configs/controller.yaml [-p controller:=baseline]``.

Subscribes /airship/odom (nav_msgs/Odometry), /airship/actuators (sensor_msgs/JointState),
/airship/wind (geometry_msgs/Vector3Stamped) and /airship/events (std_msgs/String, for the
ballast drop). When all three state topics have arrived for one stamp, the full model state is
rebuilt (airship_sim.frames via airship_sim.ros.messages) and one controller cycle runs
(airship_dt_control.ros.controllers); it publishes /airship/actuator_cmd (JointState stamped
with the state's time), /controller/diagnostics (DiagnosticArray: cycle and solve time,
iterations, residual norms, mode, time to go, the controller's planned landing time
``landing_time_planned`` [s]) and /controller/path (nav_msgs/Path, the predicted
path when the controller gives one).

With ``wait_for`` (``/topic:N`` entries naming its own topics), the node subscribes to the state
only once each of those publishers has N matched subscriptions (the middleware's count, not the
graph's): a simulator that waits for the controller's subscriptions then starts only when, say,
the recorder will receive the first command (run_landing: a recorder matched 7 ticks late had
missed the first 7 commands).

The four subscriptions are on the node's hot lane (airship_sim.ros.common.HotLane: one small
wait set, no executor round per message), so a lock-step tick costs the controller's cycle and
two publishes. A state whose stamp was already answered (the simulator re-publishes a tick's
state while it waits) is not given to the controller again: the command sent for it is
re-published.

A non-finite state is not given to the controller: the last good command is published for it
(stamped with its time) and the cycle reported as ERROR. No state for ``stale_timeout_s`` of sim
time (or ``stale_wall_s`` of wall time) is reported as STALE and the last good command is
re-published. Runs with use_sim_time (msg_configs/controller.yaml ``/**``).
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3Stamped
from nav_msgs.msg import Odometry, Path
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.timer import Timer
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from airship_sim.dynamics import STATE_NAMES
from airship_sim.errors import ConfigError as SimConfigError
from airship_sim.ros import messages as m
from airship_sim.ros.common import (
    ConfigError,
    HotLane,
    check_ranges,
    declare_string_array,
    float_range,
    get_string_array,
    int_range,
    run_node,
    steady_clock,
    subscriber_count,
    topic_qos,
)
from airship_sim.ros.simulator_node import parse_wait_for, resolve_scenario
from airship_sim.scenario import Scenario, load_scenario

from .controllers import ControllerAdapter, build_controller, control_info, mode_level

NODE_NAME = "controller"


#: the controller's topics (what its wait_for may name)
PUBLISHED = ("/airship/actuator_cmd", "/controller/diagnostics", "/controller/path")


def ballast_dropped(scenario: Scenario, t: float, altitude: float, already: bool) -> bool:
    """Whether the scenario's ballast has dropped by (t, altitude): an event seen (``already``)
    or the trigger condition reached (the simulator drops exactly at the crossing)."""
    bd = scenario.ballast_drop
    if bd is None or already:
        return already
    return t >= bd.time if bd.trigger == "time" else altitude <= bd.altitude


class StatePairing:
    """Collects odometry, actuators and wind by stamp; gives the complete set once."""

    def __init__(self) -> None:
        self._parts: dict[int, dict[str, Any]] = {}

    def add(self, ns: int, kind: str, value: Any) -> dict[str, Any] | None:
        parts = self._parts.setdefault(ns, {})
        parts[kind] = value
        if len(parts) == 3:
            del self._parts[ns]
            for old in [k for k in self._parts if k < ns]:
                del self._parts[old]
            return parts
        if len(self._parts) > 50:
            del self._parts[min(self._parts)]
        return None


def warm_up(kind: str, scenario: Scenario) -> tuple[float, str]:
    """One cycle of a throwaway controller of ``kind`` at the scenario's initial state, so
    that compilation (numba kernels, caches) happens before the run; (wall time [s], a note:
    empty, or why the warm-up failed, which is not an error: the run then pays for it)."""
    t0 = time.monotonic()
    try:
        from airship_sim.simulation import AirshipSimulator

        sim = AirshipSimulator(scenario)
        step = sim.reset()
        adapter = ControllerAdapter(build_controller(kind, scenario), path_every=0)
        adapter(step.t, step.state, sim.control_info())
        note = ""
    except Exception as exc:  # the real controller reports its own failures per cycle
        note = f", failed: {exc}"
    return time.monotonic() - t0, note


def model_state(body: m.BodyState, act: m.ActuatorState) -> np.ndarray:
    """The state vector (airship_sim.dynamics.STATE_NAMES order)."""
    d = m.full_state(body, act)
    return np.array([d[n] for n in STATE_NAMES], dtype=float)


class ControllerNode(Node):
    """The controller; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.add_on_set_parameters_callback(self._validate)
        ro = {"read_only": True}
        self.declare_parameter("controller", "dt", ParameterDescriptor(
            description="dt, baseline, or package.module:factory (factory(scenario))", **ro))
        self.declare_parameter("scenario", "", ParameterDescriptor(
            description="scenario YAML (empty: the default landing)", **ro))
        self.declare_parameter("stale_timeout_s", 1.0, ParameterDescriptor(
            description="no state for this long in sim time: stale [s]",
            floating_point_range=float_range(0.01, 3600.0)))
        self.declare_parameter("stale_wall_s", 5.0, ParameterDescriptor(
            description="no state for this long in wall time: stale [s]",
            floating_point_range=float_range(0.01, 3600.0)))
        self.declare_parameter("path_every", 10, ParameterDescriptor(
            description="publish the predicted path every n-th cycle (0: never)",
            integer_range=int_range(0, 100000)))
        self.declare_parameter("warm_up", True, ParameterDescriptor(
            description="before subscribing, run one cycle of a throwaway controller at the "
                        "scenario's initial state (compiles its kernels outside the run)",
            **ro))
        declare_string_array(self, "wait_for",
                             "before subscribing to the state, wait until each of this node's "
                             "topics /topic:N has N matched subscriptions (a recorder then "
                             "misses none of its messages); empty: subscribe at once")
        self.declare_parameter("ready_timeout_s", 600.0, ParameterDescriptor(
            description="wait at most this long for wait_for [s], then subscribe anyway",
            floating_point_range=float_range(0.0, 3600.0), **ro))
        p = self.get_parameter
        try:
            self.wait_for = parse_wait_for(get_string_array(self, "wait_for"))
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        unknown = sorted({t for t, _ in self.wait_for} - set(PUBLISHED))
        if unknown:
            raise ConfigError(f"wait_for: {unknown} not published by the controller "
                              f"(it publishes {list(PUBLISHED)})")
        path = resolve_scenario(str(p("scenario").value))
        kind = str(p("controller").value)
        try:
            self.scenario = load_scenario(path)
            self.adapter = ControllerAdapter(build_controller(kind, self.scenario),
                                             path_every=int(p("path_every").value))
        except (SimConfigError, OSError, ValueError) as exc:
            raise ConfigError(f"controller {kind!r}, scenario {path}: {exc}") from None
        warm = warm_up(kind, self.scenario) if bool(p("warm_up").value) else None
        self.kind = kind
        self.period_ns = int(round(1e9 / self.scenario.control_rate_hz))
        ini = self.scenario.initial
        self.last_good = m.ActuatorCommand(ini.side_swivel, ini.side_lever, ini.rear_swivel,
                                           ini.rear_lever, 0.0)
        self.dropped = False
        self.cycles = 0
        self.held = 0
        self.last_state_ns: int | None = None
        self._last_state_wall = time.monotonic()
        self._stale_reported = False
        self._pairing = StatePairing()

        q = topic_qos
        self.pub_cmd = self.create_publisher(JointState, "/airship/actuator_cmd",
                                             q("/airship/actuator_cmd"))
        self.pub_diag = self.create_publisher(DiagnosticArray, "/controller/diagnostics",
                                              q("/controller/diagnostics"))
        self.pub_path = self.create_publisher(Path, "/controller/path", q("/controller/path"))
        self.hot = HotLane(self)
        self.last_cmd_msg: JointState | None = None
        self.repeated = 0
        self._stale_timer = self.create_timer(0.2, self._check_stale, clock=steady_clock())
        self._t_ready = time.monotonic()
        self._ready_timer: Timer | None = self.create_timer(0.02, self._check_ready,
                                                            clock=steady_clock())
        self._check_ready()
        self.get_logger().info(
            f"controller {kind} for scenario {self.scenario.name}"
            + ("" if warm is None else f" (warm-up {warm[0]:.2f} s{warm[1]})"))

    def _matched(self) -> bool:
        """Every wait_for publisher has its matched subscriptions (the middleware's count)."""
        return all(subscriber_count(self, t) >= n for t, n in self.wait_for)

    def _check_ready(self) -> None:
        """Subscribe to the state once the publishers are matched (or the timeout passed):
        a simulator in lock-step waits for these subscriptions before its first tick."""
        if self._ready_timer is None:
            return
        timeout = float(self.get_parameter("ready_timeout_s").value)
        if not self._matched():
            if time.monotonic() - self._t_ready < timeout:
                return
            self.get_logger().warning(f"not every wait_for subscription matched within "
                                      f"{timeout:g} s; subscribing anyway")
        self._ready_timer.cancel()
        self.destroy_timer(self._ready_timer)
        self._ready_timer = None
        q = topic_qos
        # events first: a ballast drop is known before the state of the same tick
        self.hot.subscribe(String, "/airship/events", self._on_event, q("/airship/events"))
        self.hot.subscribe(JointState, "/airship/actuators", self._on_actuators,
                           q("/airship/actuators", depth=100))
        self.hot.subscribe(Vector3Stamped, "/airship/wind", self._on_wind,
                           q("/airship/wind", depth=100))
        self.hot.subscribe(Odometry, "/airship/odom", self._on_odom,
                           q("/airship/odom", depth=100))

    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        reason = check_ranges(self, params)
        return SetParametersResult(successful=reason is None, reason=reason or "")

    # -- inputs -----------------------------------------------------------------------------------
    def _on_odom(self, msg: Odometry) -> None:
        ns, body = m.state_from_odometry(msg)
        self._add(ns, "odom", body)

    def _on_actuators(self, msg: JointState) -> None:
        try:
            ns, act = m.actuators_from_joint_state(msg)
        except ValueError as exc:
            self._diagnose(m.stamp_to_ns(msg.header.stamp), m.ERROR, str(exc), {})
            return
        self._add(ns, "act", act)

    def _on_wind(self, msg: Vector3Stamped) -> None:
        ns, ug, wg = m.wind_from_vector3(msg)
        self._add(ns, "wind", (ug, wg))

    def _on_event(self, msg: String) -> None:
        try:
            ev = m.event_from_string(msg)
        except ValueError:
            return
        if ev.get("event") == "ballast_drop":
            self.dropped = True

    def spin_hot(self, timeout_s: float) -> None:
        """Wait at most ``timeout_s`` for state messages; run the cycles they complete."""
        self.hot.spin(timeout_s)

    def _add(self, ns: int, kind: str, value: Any) -> None:
        if ns == self.last_state_ns:
            if kind == "odom" and self.last_cmd_msg is not None:
                self.repeated += 1   # a re-published state: answer it again, alike
                self.pub_cmd.publish(self.last_cmd_msg)
            return
        parts = self._pairing.add(ns, kind, value)
        if parts is not None:
            self._cycle(ns, parts["odom"], parts["act"], parts["wind"])

    def _send(self, ns: int, cmd: m.ActuatorCommand) -> None:
        msg = m.command_to_joint_state(ns, cmd)
        self.pub_cmd.publish(msg)
        if ns == self.last_state_ns:
            self.last_cmd_msg = msg

    # -- one cycle --------------------------------------------------------------------------------
    def _cycle(self, ns: int, body: m.BodyState, act: m.ActuatorState,
               wind: tuple[float, float]) -> None:
        self.last_state_ns = ns
        self._last_state_wall = time.monotonic()
        self._stale_reported = False
        t = ns * 1e-9
        if not (body.finite() and act.finite() and all(math.isfinite(v) for v in wind)):
            self.held += 1
            self._send(ns, self.last_good)
            self._diagnose(ns, m.ERROR, "state not finite: holding the last good command",
                           {"held_commands": self.held})
            return
        x = model_state(body, act)
        self.dropped = ballast_dropped(self.scenario, t, -body.z_e, self.dropped)
        info = control_info(self.scenario, t, int(round(ns / self.period_ns)), self.dropped,
                            wind[0], wind[1])
        try:
            res = self.adapter(t, x, info)
        except Exception as exc:
            self.held += 1
            self._send(ns, self.last_good)
            self._diagnose(ns, m.ERROR, f"controller failed: {exc}: holding the last command",
                           {"held_commands": self.held})
            return
        cmd = res.command
        level, text = m.OK, res.mode
        if not cmd.finite():
            self.held += 1
            cmd, level, text = self.last_good, m.ERROR, "non-finite command: holding"
        else:
            self.last_good = cmd
        self.cycles += 1
        self._send(ns, cmd)
        values: dict[str, Any] = {"t_s": t, "cycle": self.cycles, "cycle_ms": res.cycle_ms,
                                  "controller": self.kind, "held_commands": self.held,
                                  "ballast_dropped": self.dropped, **res.values}
        values.setdefault("mode", res.mode)
        if level == m.OK:
            level = mode_level(res.mode)
        self._diagnose(ns, level, text, values)
        if res.path is not None:
            self.pub_path.publish(m.path_from_points(ns, res.path))

    def _diagnose(self, ns: int, level: int, text: str, values: dict[str, Any]) -> None:
        self.pub_diag.publish(m.diagnostic_array(ns, "controller", level, text, values))

    def _check_stale(self) -> None:
        if self.last_state_ns is None:
            return
        now_ns = self.get_clock().now().nanoseconds
        sim_gap = (now_ns - self.last_state_ns) * 1e-9
        wall_gap = time.monotonic() - self._last_state_wall
        p = self.get_parameter
        if sim_gap > float(p("stale_timeout_s").value) or \
                wall_gap > float(p("stale_wall_s").value):
            if not self._stale_reported:
                self.get_logger().warning(f"state stale: {sim_gap:.2f} s sim, {wall_gap:.2f} s "
                                          f"wall since the last; holding the last command")
            self._stale_reported = True
            self.held += 1
            self.pub_cmd.publish(m.command_to_joint_state(self.last_state_ns, self.last_good))
            self._diagnose(max(now_ns, self.last_state_ns), m.STALE,
                           "state stale: holding the last good command",
                           {"sim_gap_s": sim_gap, "wall_gap_s": wall_gap,
                            "held_commands": self.held})


def main(args: list[str] | None = None) -> int:
    """Console script ``airship_controller``: run the controller node; exit 0 when clean."""
    return run_node(lambda: ControllerNode(), args, prog="controller")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
