"""Player node: republish a bag's raw CDR messages with rate, loop, topic selection and /clock.

Run: ``python -m airship_sim.ros.player_node --ros-args --params-file msg_configs/player.yaml
-p bag:=bags/my_run -p rate:=2.0``. The schedule (when to publish what, /clock from bag time)
comes from airship_sim.bag.player.plan; this node waits ``start_delay_s`` (discovery), then a
playback thread sleeps until each event is due and publishes the raw bytes with the recorded
topic's reliability/durability (depth ``queue_depth``). /clock (rosgraph_msgs/Clock) carries
the bag time of the message about to be published (or ticks at ``clock_frequency_hz``). At the
end (no loop) the node exits 0 when ``exit_on_end``; SIGINT stops it cleanly at any time.
"""

from __future__ import annotations

import contextlib
import sys
import threading
import time
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from airship_sim.bag.errors import BagError
from airship_sim.bag.player import CLOCK_TOPIC, MAX_RATE, EventKind, PlaybackOptions, plan
from airship_sim.bag.reader import BagReader

from .common import (
    ConfigError,
    declare_string_array,
    get_string_array,
    import_message_type,
    rclpy_qos_from_bag,
    run_node,
)

NODE_NAME = "player"


class PlayerNode(Node):
    """Replays a bag; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.add_on_set_parameters_callback(self._validate)
        ro = {"read_only": True}
        self.declare_parameter("bag", "", ParameterDescriptor(
            description="bag folder to play (with metadata.yaml)", **ro))
        self.declare_parameter("rate", 1.0, ParameterDescriptor(
            description="playback speed factor",
            floating_point_range=[FloatingPointRange(from_value=0.001, to_value=MAX_RATE)], **ro))
        self.declare_parameter("loop", False, ParameterDescriptor(
            description="restart at the end of the bag", **ro))
        declare_string_array(self, "topics", "topics to replay; empty: all")
        self.declare_parameter("publish_clock", True, ParameterDescriptor(
            description="publish /clock from bag time (a recorded /clock is then not replayed)",
            **ro))
        self.declare_parameter("clock_frequency_hz", 0.0, ParameterDescriptor(
            description="/clock rate in bag time; 0: one tick before each message",
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=10000.0)], **ro))
        self.declare_parameter("start_offset_s", 0.0, ParameterDescriptor(
            description="skip this much bag time at the start [s]",
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=1e9)], **ro))
        self.declare_parameter("start_delay_s", 1.0, ParameterDescriptor(
            description="wait this long after start before publishing (discovery) [s]",
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=60.0)], **ro))
        self.declare_parameter("queue_depth", 1000, ParameterDescriptor(
            description="publisher history depth (keep last)",
            integer_range=[IntegerRange(from_value=1, to_value=100000, step=1)], **ro))
        self.declare_parameter("exit_on_end", True, ParameterDescriptor(
            description="exit (code 0) when playback ends", **ro))

        p = self.get_parameter
        bag = str(p("bag").value)
        if not bag:
            raise ConfigError("parameter bag is not set (-p bag:=bags/<run>)")
        try:
            self.reader = BagReader(bag)
            topics = tuple(get_string_array(self, "topics"))
            self.reader.check_topics(topics)
            self.options = PlaybackOptions(
                rate=float(p("rate").value),
                loop=bool(p("loop").value),
                topics=topics or None,
                publish_clock=bool(p("publish_clock").value),
                clock_frequency_hz=float(p("clock_frequency_hz").value),
                start_offset_s=float(p("start_offset_s").value),
            )
        except BagError as exc:
            raise ConfigError(str(exc)) from None
        depth = int(p("queue_depth").value)
        self._pubs: dict[str, Any] = {}
        for name, info in self.reader.topics.items():
            if not self.options.selected(name):
                continue
            try:
                cls = import_message_type(info.msgtype)
            except ConfigError:
                if self.options.topics:
                    raise  # asked for by name: an error
                self.get_logger().warning(f"{name}: {info.msgtype} is not installed; skipped")
                continue
            self._pubs[name] = self.create_publisher(cls, name, rclpy_qos_from_bag(info.qos,
                                                                                    depth))
        self._clock_pub = None
        if self.options.publish_clock:
            self._clock_pub = self.create_publisher(
                Clock, CLOCK_TOPIC,
                QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.VOLATILE))
        self.published = 0
        self.loops = 0
        self._stop = threading.Event()
        self._ended = threading.Event()
        self._delay = float(p("start_delay_s").value)
        self._exit_on_end = bool(p("exit_on_end").value)
        self._thread = threading.Thread(target=self._play, name="bag-player", daemon=True)
        self._thread.start()
        self.get_logger().info(
            f"playing {self.reader.path} at rate {self.options.rate:g}"
            f"{' (loop)' if self.options.loop else ''}: {', '.join(self._pubs) or '(none)'}")

    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        for prm in params:
            v = prm.value
            if prm.name == "topics":
                bad = [t for t in (v or []) if t and not str(t).startswith("/")]
                if bad:
                    return SetParametersResult(
                        successful=False, reason=f"topics {bad} must start with '/'")
            elif prm.name == "rate" and not (0.0 < float(v) <= MAX_RATE):
                return SetParametersResult(
                    successful=False, reason=f"rate {v!r} must be > 0 and <= {MAX_RATE:g}")
        return SetParametersResult(successful=True)

    def _play(self) -> None:
        if self._stop.wait(self._delay):
            return
        start = time.monotonic()
        try:
            for ev in plan(self.reader.messages, self.options):
                delay = start + ev.wall_offset_s - time.monotonic()
                if delay > 0 and self._stop.wait(delay):
                    return
                if self._stop.is_set():
                    return
                if ev.kind is EventKind.CLOCK:
                    if self._clock_pub is not None:
                        sec, nsec = divmod(ev.bag_time_ns, 1_000_000_000)
                        self._clock_pub.publish(Clock(clock=TimeMsg(sec=sec, nanosec=nsec)))
                    continue
                pub = self._pubs.get(ev.topic)
                if pub is not None and ev.data is not None:
                    pub.publish(ev.data)
                    self.published += 1
                self.loops = ev.loop_index
        except BagError as exc:
            self.get_logger().error(str(exc))
        except Exception as exc:  # the context shut down under us
            if not self._stop.is_set():
                self.get_logger().error(f"playback stopped: {exc}")
        finally:
            self._ended.set()

    def done(self) -> bool:
        return self._exit_on_end and self._ended.is_set()

    def finish(self, executor: SingleThreadedExecutor | None) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)
        if executor is not None:
            # let reliable publishers hand their last messages over before the node goes
            for pub in self._pubs.values():
                with contextlib.suppress(Exception):
                    pub.wait_for_all_acked(Duration(seconds=1.0))
        text = f"played {self.published} messages from {self.reader.path}"
        self.get_logger().info(text)
        print(text, flush=True)


def main(args: list[str] | None = None) -> int:
    """Console script ``player``: replay a bag; exit 0 at the end or on SIGINT."""
    return run_node(lambda: PlayerNode(), args, prog="player")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
