"""Simulator node: the airship simulation (airship_sim.simulation) on ROS topics, in sim time.

Run: ``python -m airship_sim.ros.simulator_node --ros-args --params-file
msg_configs/simulator.yaml [-p mode:=realtime] [-p scenario:=msg_configs/scenarios/x.yaml]``.

Publishes (REP-103 frames, SI; conversions in :mod:`airship_sim.ros.messages`; QoS from
msg_configs/topics.yaml): /clock (rosgraph_msgs/Clock, the sim time), /airship/odom
(nav_msgs/Odometry), /airship/actuators (sensor_msgs/JointState), /airship/wind and
/airship/gust (geometry_msgs/Vector3Stamped), /airship/events (std_msgs/String JSON: ballast_drop,
touchdown with its figures, time_limit), /airship/sim_diagnostics (diagnostic_msgs/
DiagnosticArray, one per tick: steps, clamped / ignored / timed-out commands, limits hit).
Subscribes /airship/actuator_cmd (sensor_msgs/JointState, ``header.stamp`` = the state time it
answers).

Every tick k (t_k = k / control_rate_hz) the node publishes /clock, then the actuators, wind
and odometry of t_k (the controller's trigger, last), then the gust and the tick's diagnostics.
Modes:

- ``lockstep``: wait for a command stamped t_k, then advance to t_{k+1}: deterministic and as
  fast as the controller answers. The command of tick 0 is waited for without a limit (a
  controller's first cycle may be long: compilation, a first solve; the job's own wall-clock
  timeout is the guard). Later, after ``command_timeout_s`` (wall) without the tick's command
  the last command is held, the tick advanced and the timeout reported; 0 waits for ever (a
  run that never depends on wall time: a controller restarted mid-run takes over at the tick
  where it stopped). While waiting, the tick's state is re-published every ``republish_s``
  (wall) so that a controller that (re)started late gets it; the same stamp, so a command
  answers it alike. Commands with another stamp are counted (stale) and ignored.
- ``realtime``: ticks at the control rate (times ``rate_factor``) on the wall clock, each
  advanced with the latest command received, whatever its stamp.

The command subscription is on the node's hot lane (airship_sim.ros.common.HotLane): the wait
for the command, the timeout and the realtime ticks are handled in ``spin_hot``, not by executor
timers, so a lock-step tick costs the integration and a few publishes.

A command entry that is NaN is ignored (the previous value kept); one out of the scenario's
actuator limits is clamped by the simulation, which counts each command received beyond the
limits by more than :data:`airship_sim.simulation.LIMIT_TOL` (1e-9 rad or 1) before the
clamp (a held command is not counted again); both are reported in the diagnostics, never a
crash. The diagnostics carry the run's totals so far: ``actuator_limits_exceeded``, the
time [s] each actuator spent at a limit ``saturated_time_<side_swivel|side_lever|rear_lever|
elevator>_s`` and the side swivel's time at its rate limit ``swivel_rate_limited_time_s``
(:class:`airship_sim.simulation.LimitDurations`).

At touchdown (or at the scenario's max_time) the event is published and, with
``exit_on_touchdown``, the node exits 0. Before tick 0 it runs one tick of a throwaway
simulator (:func:`warm_up`: the integrator's kernel is compiled then, not inside the timed
run) and waits (at most
``ready_timeout_s``) until every ``wait_for`` entry ``/topic:N`` has N subscribers, so a
recorder and a controller see the whole run.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3Stamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from airship_sim.control import Command
from airship_sim.errors import ConfigError as SimConfigError
from airship_sim.propulsion import fit_thrust_polynomial, polynomial
from airship_sim.scenario import Scenario, default_scenario_path, load_scenario
from airship_sim.simulation import IDX, AirshipSimulator, SimStep

from . import messages as m
from .common import (
    ConfigError,
    HotLane,
    check_ranges,
    config_dir,
    float_range,
    run_node,
    steady_clock,
    subscriber_count,
    topic_qos,
)

NODE_NAME = "simulator"
MODES = ("lockstep", "realtime")
INTEGRATORS = ("dt", "rk4", "dop853")


def parse_wait_for(entries: list[str]) -> list[tuple[str, int]]:
    """``["/airship/odom:2", "/clock"]`` -> [("/airship/odom", 2), ("/clock", 1)]."""
    out = []
    for e in entries:
        topic, _, n = str(e).partition(":")
        if not topic.startswith("/"):
            raise ValueError(f"wait_for entry {e!r}: the topic must start with '/'")
        try:
            count = int(n) if n else 1
        except ValueError:
            raise ValueError(f"wait_for entry {e!r}: expected /topic:N, N an integer") from None
        out.append((topic, count))
    return out


def resolve_scenario(path: str) -> Path:
    """A scenario path: empty -> the default; relative paths also tried under msg_configs/."""
    if not path:
        return default_scenario_path()
    p = Path(path)
    if p.is_file() or p.is_absolute():
        return p
    for base in (config_dir(), config_dir() / "scenarios"):
        if (base / p).is_file():
            return base / p
    return p


def portable_scenario_path(path: Path) -> str:
    """The inverse of :func:`resolve_scenario` for records (a bag's summary): a scenario
    under msg_configs/ as its path relative to it (``scenarios/x.yaml``), which resolves
    in any checkout; any other path as it stands."""
    try:
        return str(Path(path).resolve().relative_to(config_dir().resolve()))
    except ValueError:
        return str(path)


def command_of(a: m.ActuatorCommand) -> Command:
    return Command(side_swivel=a.mu_side_cmd, side_lever=a.lever_side_cmd,
                   rear_swivel=a.mu_rear_cmd, rear_lever=a.lever_rear_cmd, elevator=a.elevator)


def actuator_command_of(c: Command) -> m.ActuatorCommand:
    return m.ActuatorCommand(mu_side_cmd=c.side_swivel, lever_side_cmd=c.side_lever,
                             mu_rear_cmd=c.rear_swivel, lever_rear_cmd=c.rear_lever,
                             elevator=c.elevator)


def touchdown_figures(sim: AirshipSimulator, step: SimStep) -> dict[str, Any]:
    """The touchdown event's figures (SimStep at touchdown -> JSON-ready dict)."""
    r = sim.touchdown_report(step.state, step.t)
    return {"landing_time_s": r.time, "sink_rate_mps": r.sink_rate,
            "along_track_error_m": r.along_track_error, "ground_speed_mps": r.ground_speed,
            "pitch_deg": math.degrees(r.pitch), "within_limits": r.within_limits,
            "violations": list(r.violations), "x_e_m": float(step.state[IDX["x_e"]]),
            "altitude_m": float(-step.state[IDX["z_e"]])}


def warm_up(scenario: Scenario, integrator: str, tol: float) -> float:
    """One tick of a throwaway simulator of the scenario, so that the integrator's kernel is
    compiled (or loaded from its cache) before tick 0, not inside the run; its wall time [s]."""
    t0 = time.monotonic()
    sim = AirshipSimulator(scenario, integrator=integrator, tol=tol)
    ini = scenario.initial
    sim.advance(1.0 / scenario.control_rate_hz,
                Command(side_swivel=ini.side_swivel, side_lever=ini.side_lever,
                        rear_swivel=ini.rear_swivel, rear_lever=ini.rear_lever, elevator=0.0))
    return time.monotonic() - t0


class SimulatorNode(Node):
    """The simulator; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.add_on_set_parameters_callback(self._validate)
        ro = {"read_only": True}
        self.declare_parameter("scenario", "", ParameterDescriptor(
            description="scenario YAML (empty: msg_configs/scenarios/default_landing.yaml)",
            **ro))
        self.declare_parameter("mode", "lockstep", ParameterDescriptor(
            description="lockstep (wait for each tick's command) or realtime (wall timer)", **ro))
        self.declare_parameter("integrator", "dt", ParameterDescriptor(
            description="dt (Taylor), rk4 or dop853", **ro))
        self.declare_parameter("tol", 1e-12, ParameterDescriptor(
            description="DT integrator tolerance", floating_point_range=float_range(1e-16, 1e-3),
            **ro))
        self.declare_parameter("command_timeout_s", 2.0, ParameterDescriptor(
            description="lockstep: wall time to wait for a tick's command (after tick 0) "
                        "before holding the last one [s]; 0: wait for ever",
            floating_point_range=float_range(0.0, 3600.0)))
        self.declare_parameter("republish_s", 1.0, ParameterDescriptor(
            description="lockstep: while waiting for a command, re-publish the tick's state "
                        "this often [s] (a late or restarted controller gets it)",
            floating_point_range=float_range(0.01, 3600.0)))
        self.declare_parameter("rate_factor", 1.0, ParameterDescriptor(
            description="realtime: sim seconds per wall second",
            floating_point_range=float_range(0.01, 100.0), **ro))
        self.declare_parameter("exit_on_touchdown", True, ParameterDescriptor(
            description="exit (code 0) after touchdown or the time limit", **ro))
        self.declare_parameter("wait_for", ["/airship/odom:1"], ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING_ARRAY,
            description="before tick 0, wait until each /topic:N has N subscribers", **ro))
        self.declare_parameter("ready_timeout_s", 30.0, ParameterDescriptor(
            description="wait at most this long for wait_for [s], then start anyway",
            floating_point_range=float_range(0.0, 3600.0), **ro))
        self.declare_parameter("start_delay_s", 0.3, ParameterDescriptor(
            description="extra wall delay after ready before tick 0 [s] (discovery settles)",
            floating_point_range=float_range(0.0, 60.0), **ro))
        self.declare_parameter("world_frame", m.WORLD_FRAME, ParameterDescriptor(
            description="frame_id of poses, wind (REP-105 map/odom)", **ro))
        self.declare_parameter("body_frame", m.BODY_FRAME, ParameterDescriptor(
            description="child_frame_id of the odometry (FLU body)", **ro))

        p = self.get_parameter
        self.mode = str(p("mode").value)
        path = resolve_scenario(str(p("scenario").value))
        try:
            self.scenario: Scenario = load_scenario(path)
            self.sim = AirshipSimulator(self.scenario, integrator=str(p("integrator").value),
                                        tol=float(p("tol").value))
            self.wait_for = parse_wait_for(list(p("wait_for").value or []))
            warm_up_s = warm_up(self.scenario, str(p("integrator").value), float(p("tol").value))
        except (SimConfigError, OSError, ValueError) as exc:
            raise ConfigError(f"scenario {path}: {exc}") from None
        sc = self.scenario
        self.period_ns = int(round(1e9 / sc.control_rate_hz))
        self.limits = m.CommandLimits.from_scenario_limits(sc.actuator_limits)
        self.world = str(p("world_frame").value)
        self.body = str(p("body_frame").value)
        prop = sc.vehicle.propulsion
        self._tmax = fit_thrust_polynomial(prop.max_thrust_per_engine, prop.thrust_fit_degree)
        self._side_engines = prop.side_engines
        self._mean_ug = sc.wind_config.mean_ug_mps
        ini = sc.initial
        self.last_cmd = m.ActuatorCommand(ini.side_swivel, ini.side_lever, ini.rear_swivel,
                                          ini.rear_lever, 0.0)
        self.applied = self.last_cmd
        self._latest: m.ActuatorCommand | None = None  # realtime: latest received

        q = topic_qos
        self.pub_clock = self.create_publisher(Clock, "/clock", q("/clock"))
        self.pub_odom = self.create_publisher(Odometry, "/airship/odom", q("/airship/odom"))
        self.pub_act = self.create_publisher(JointState, "/airship/actuators",
                                             q("/airship/actuators"))
        self.pub_wind = self.create_publisher(Vector3Stamped, "/airship/wind",
                                              q("/airship/wind"))
        self.pub_gust = self.create_publisher(Vector3Stamped, "/airship/gust",
                                              q("/airship/gust"))
        self.pub_events = self.create_publisher(String, "/airship/events", q("/airship/events"))
        self.pub_diag = self.create_publisher(DiagnosticArray, "/airship/sim_diagnostics",
                                              q("/airship/sim_diagnostics"))
        self.hot = HotLane(self)
        self.hot.subscribe(JointState, "/airship/actuator_cmd", self._on_command,
                           q("/airship/actuator_cmd", depth=100))

        self.tick = 0
        self.t_ns = 0
        self.started = False
        self.finished = False
        self.counts = {"commands_received": 0, "commands_clamped": 0, "commands_ignored": 0,
                       "command_timeouts": 0, "stale_commands": 0, "malformed_commands": 0,
                       "state_republished": 0}
        self._problems: list[str] = []
        self._last_step: SimStep | None = None
        self._wind = (0.0, 0.0)
        self._t_start = time.monotonic()
        self._t_published = 0.0
        self._t_republished = 0.0
        self._next_tick = 0.0
        self._wall0 = 0.0
        self._exit_on_touchdown = bool(p("exit_on_touchdown").value)
        self._command_timeout = float(p("command_timeout_s").value)
        self._republish = float(p("republish_s").value)
        self._realtime_period = self.period_ns * 1e-9 / float(p("rate_factor").value)
        self._state_msgs: tuple[Any, ...] = ()
        self._clock = steady_clock()
        self._ready_timer = self.create_timer(0.02, self._check_ready, clock=self._clock)
        self.get_logger().info(
            f"scenario {sc.name} ({path}), {self.mode}, {sc.control_rate_hz} Hz, "
            f"integrator {self.sim.integrator} (warm-up {warm_up_s:.2f} s)")

    # -- parameters ---------------------------------------------------------------------------
    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        for prm in params:
            if prm.name == "mode" and prm.value not in MODES:
                return SetParametersResult(successful=False,
                                           reason=f"mode={prm.value!r}: expected one of {MODES}")
            if prm.name == "integrator" and prm.value not in INTEGRATORS:
                return SetParametersResult(
                    successful=False,
                    reason=f"integrator={prm.value!r}: expected one of {INTEGRATORS}")
            if prm.name == "wait_for":
                try:
                    parse_wait_for(list(prm.value or []))
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        reason = check_ranges(self, params)
        if reason is None:
            for prm in params:
                if prm.name == "command_timeout_s":
                    self._command_timeout = float(prm.value)
                elif prm.name == "republish_s":
                    self._republish = float(prm.value)
        return SetParametersResult(successful=reason is None, reason=reason or "")

    # -- start ----------------------------------------------------------------------------------
    def _ready(self) -> bool:
        """Every wait_for topic has its subscribers (matched ones on this node's own topics:
        :func:`subscriber_count`)."""
        return all(subscriber_count(self, t) >= n for t, n in self.wait_for)

    def _check_ready(self) -> None:
        waited = time.monotonic() - self._t_start
        timeout = float(self.get_parameter("ready_timeout_s").value)
        if not self._ready() and waited < timeout:
            return
        if not self._ready():
            self.get_logger().warning(f"not every wait_for subscriber came within {timeout:g} s"
                                      f"; starting anyway")
        self._ready_timer.cancel()
        self.destroy_timer(self._ready_timer)
        delay = float(self.get_parameter("start_delay_s").value)
        self._ready_timer = self.create_timer(max(delay, 1e-3), self._start, clock=self._clock)

    def _start(self) -> None:
        self._ready_timer.cancel()
        self.destroy_timer(self._ready_timer)
        self.started = True
        self._wall0 = time.monotonic()
        self._next_tick = self._wall0 + self._realtime_period
        self._publish_state(self.sim.reset())
        self._publish_after_state()

    # -- the hot path: commands, timeout, realtime ticks -------------------------------------
    def spin_hot(self, timeout_s: float) -> None:
        """Wait at most ``timeout_s`` for commands and handle them; time out a lock-step tick
        or run the realtime tick when due (called by run_node between executor drains)."""
        if not self.started or self.finished:
            self.hot.spin(timeout_s)
            return
        now = time.monotonic()
        if self.mode == "realtime":
            self.hot.spin(min(timeout_s, max(self._next_tick - now, 0.0)))
            now = time.monotonic()
            if now >= self._next_tick and not self.finished:
                self._next_tick += self._realtime_period
                if self._next_tick < now - self._realtime_period:  # far behind: skip ahead
                    self._next_tick = now + self._realtime_period
                latest, self._latest = self._latest, None  # (none new: the last is held)
                self._advance(latest)
            return
        due = self._t_republished + self._republish
        if self._command_timeout > 0 and self.tick > 0:
            due = min(due, self._t_published + self._command_timeout)
        tick = self.tick
        self.hot.spin(min(timeout_s, max(due - now, 0.0)))
        if self.tick != tick or self.finished:
            return
        now = time.monotonic()
        if self._command_timeout > 0 and self.tick > 0 \
                and now - self._t_published >= self._command_timeout:
            self.counts["command_timeouts"] += 1
            self._problems.append(f"no command for t = {self.t_ns * 1e-9:.3f} s within "
                                  f"{self._command_timeout:g} s: holding the last command")
            self._advance(None)
        elif now - self._t_republished >= self._republish:
            self.counts["state_republished"] += 1
            for pub, msg in zip((self.pub_clock, self.pub_act, self.pub_wind, self.pub_odom),
                                self._state_msgs, strict=True):
                pub.publish(msg)
            self._t_republished = now

    # -- publishing -------------------------------------------------------------------------------
    def _thrusts(self, x: Any) -> tuple[float, float]:
        tmax = float(polynomial(self._tmax, self.sim.airspeed(x)))
        return (self._side_engines * x[IDX["lever_side"]] * tmax, x[IDX["lever_rear"]] * tmax)

    def _publish_state(self, step: SimStep) -> None:
        """/clock, actuators, wind and odometry of the step (odometry last: the trigger)."""
        ns = self.tick * self.period_ns if step.outcome == "running" else m.s_to_ns(step.t)
        self.t_ns = ns
        x = step.state
        ts, tr = self._thrusts(x)
        info = self.sim.control_info()
        self._wind = (info.wind_u, info.wind_w)
        msgs = (
            m.clock_msg(ns),
            m.actuators_to_joint_state(ns, m.ActuatorState(
                mu_side=float(x[IDX["mu_side"]]), mu_rear=float(x[IDX["mu_rear"]]),
                lever_side=float(x[IDX["lever_side"]]), lever_rear=float(x[IDX["lever_rear"]]),
                thrust_side=ts, thrust_rear=tr, elevator=self.applied.elevator)),
            m.vector3_from_wind(ns, info.wind_u, info.wind_w, frame_id=self.world),
            m.odometry_from_state(ns, m.BodyState(
                u=float(x[IDX["u"]]), w=float(x[IDX["w"]]), q=float(x[IDX["q"]]),
                x_e=float(x[IDX["x_e"]]), z_e=float(x[IDX["z_e"]]),
                theta=float(x[IDX["theta"]])), frame_id=self.world, child_frame_id=self.body))
        for pub, msg in zip((self.pub_clock, self.pub_act, self.pub_wind, self.pub_odom), msgs,
                            strict=True):
            pub.publish(msg)
        self._state_msgs = msgs
        self._t_published = self._t_republished = time.monotonic()

    def _publish_after_state(self) -> None:
        """The gust of the tick just published (off the controller's critical path)."""
        ug, wg = self._wind
        self.pub_gust.publish(m.vector3_from_wind(self.t_ns, ug - self._mean_ug, wg,
                                                  frame_id=self.world))

    def _publish_diagnostics(self, step: SimStep) -> None:
        level = m.WARN if self._problems else m.OK
        totals = self.sim.limit_durations
        values: dict[str, Any] = {"tick": self.tick, "t_s": step.t, "outcome": step.outcome,
                                  "integrator_steps": step.n_steps,
                                  "limits": ",".join(step.limits.names()),
                                  "mode": self.mode, **self.counts,
                                  "actuator_limits_exceeded": self.sim.limits_exceeded,
                                  **{f"saturated_time_{k}_s": v
                                     for k, v in totals.saturated().items()},
                                  "swivel_rate_limited_time_s": totals.swivel_rate_limited}
        if self._problems:
            values["problems"] = "; ".join(self._problems)
        msg = "; ".join(self._problems) if self._problems else "ok"
        self.pub_diag.publish(m.diagnostic_array(self.t_ns, "simulator", level, msg, values))
        self._problems = []

    # -- commands ---------------------------------------------------------------------------------
    def _on_command(self, msg: JointState) -> None:
        self.counts["commands_received"] += 1
        try:
            ns, cmd = m.command_from_joint_state(msg)
        except ValueError as exc:
            self.counts["malformed_commands"] += 1
            self._problems.append(str(exc))
            return
        if self.mode == "realtime":
            self._latest = cmd
            return
        if not self.started or self.finished or ns != self.t_ns:
            self.counts["stale_commands"] += 1
            return
        self._advance(cmd)

    def _advance(self, cmd: m.ActuatorCommand | None) -> None:
        """One tick with ``cmd`` (a command received: its non-finite entries replaced by the
        last command's, the rest as the controller sent it, for the simulation to clamp and
        count), or with the last command held (None)."""
        applied = self.last_cmd
        if cmd is not None:
            safe, problems = m.sanitize_command(cmd, self.last_cmd, self.limits)
            if problems:
                if any("not finite" in s for s in problems):
                    self.counts["commands_ignored"] += 1
                if any("clamped" in s for s in problems):
                    self.counts["commands_clamped"] += 1
                self._problems.extend(problems)
            applied = m.ActuatorCommand(*(v if math.isfinite(v) else last for v, last in
                                          zip(cmd.values(), self.last_cmd.values(),
                                              strict=True)))
            self.last_cmd = safe
        t_next = (self.tick + 1) * self.period_ns * 1e-9
        try:
            step = self.sim.advance(t_next, command_of(applied))
        except (RuntimeError, ValueError) as exc:  # a numerical failure ends the run, reported
            self.get_logger().error(f"simulation failed at t = {self.t_ns * 1e-9:.3f} s: {exc}")
            self.pub_events.publish(m.event_to_string("sim_failure", self.t_ns * 1e-9,
                                                      {"message": str(exc)}))
            self.finished = True
            return
        self.applied = actuator_command_of(step.command)
        self.tick += 1
        for ev in step.events:
            if ev.name == "ballast_drop":
                self.pub_events.publish(m.event_to_string("ballast_drop", ev.time, {
                    "altitude_m": float(-ev.state[IDX["z_e"]]),
                    "mass_kg": self.scenario.ballast_drop.mass
                    if self.scenario.ballast_drop else 0.0}))
        self._publish_state(step)
        self._publish_after_state()
        self._publish_diagnostics(step)
        if step.outcome == "touchdown":
            figures = touchdown_figures(self.sim, step)
            figures["wall_time_s"] = time.monotonic() - self._wall0
            self.pub_events.publish(m.event_to_string("touchdown", step.t, figures))
            self.get_logger().info(f"touchdown at t = {step.t:.2f} s: {figures}")
            self.finished = True
        elif step.outcome != "running":
            self.pub_events.publish(m.event_to_string(step.outcome, step.t, {
                "x_e_m": float(step.state[IDX["x_e"]]),
                "altitude_m": float(-step.state[IDX["z_e"]])}))
            self.get_logger().warning(f"{step.outcome} at t = {step.t:.2f} s without touchdown")
            self.finished = True

    # -- run_node hooks ---------------------------------------------------------------------------
    def done(self) -> bool:
        return self.finished and self._exit_on_touchdown

    def finish(self, executor: SingleThreadedExecutor | None) -> None:
        """Let the last messages (the touchdown event) leave before the node goes away."""
        if executor is None:
            return
        from rclpy.duration import Duration

        for pub in (self.pub_events, self.pub_odom, self.pub_act, self.pub_diag):
            pub.wait_for_all_acked(Duration(seconds=2.0))
        end = time.monotonic() + 0.2
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.02)
        print(f"simulator: {self.tick} ticks, t = {self.t_ns * 1e-9:.3f} s, {self.counts}",
              flush=True)


def main(args: list[str] | None = None) -> int:
    """Console script ``airship_simulator``: run the simulator node; exit 0 when clean."""
    return run_node(lambda: SimulatorNode(), args, prog="simulator")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
