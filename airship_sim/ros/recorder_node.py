"""Recorder node: every discovered topic (or a list) as raw CDR into a rosbag2 MCAP bag.

Run: ``python -m airship_sim.ros.recorder_node --ros-args --params-file
msg_configs/recorder.yaml -p run_name:=my_run``. Writes ``<output_dir>/<run_name>/``
(metadata.yaml + ``<run_name>_0.mcap``, see airship_sim.bag.writer); prints the bag path.

How it works: a discovery timer (``discovery_period_s``) lists the graph's topics and subscribes
to each new one (raw=True) with a QoS matching its publishers (reliable / transient-local only
if every publisher offers it), keep-last ``queue_depth``. Subscriptions are added to the bag
with the publishers' offered QoS profiles and type hash. The subscriptions are on the node's
hot lane (airship_sim.ros.common.HotLane: one small wait set, not an executor round per
message); callbacks only enqueue (topic, bytes, receive time); a writer thread writes to the
bag, so disk I/O never stalls taking messages. Log time is the message's receive timestamp
(system clock, ns).

On SIGINT/SIGTERM the node keeps taking messages until none arrive for ``drain_quiet_s``
(at most ``drain_timeout_s``), then the writer thread empties its queue and the bag is closed
(metadata.yaml written last), and the node exits 0.

Counters (logged at exit, stored in metadata.yaml custom_data):
  messages_received  callbacks run (messages taken from DDS)
  messages_written   messages appended to the bag
  messages_dropped   messages_lost + queue_overflows + write_errors, where
    messages_lost    QoS "message lost" events reported by the middleware for our
                     subscriptions (e.g. history overflow in the reader; what DDS can detect),
    queue_overflows  messages refused because the writer queue held ``max_backlog``,
    write_errors     messages the writer failed to append.
  Messages published before the topic was discovered are not counted (nothing can see them),
  unless the publisher is transient-local, in which case they are delivered late.
"""

from __future__ import annotations

import datetime as dt
import queue
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    ParameterType,
    SetParametersResult,
)
from rclpy.event_handler import QoSMessageLostInfo, SubscriptionEventCallbacks
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter

from airship_sim.bag.errors import BagError
from airship_sim.bag.msgdefs import normalize_type
from airship_sim.bag.writer import BagWriter

from .common import (
    ConfigError,
    HotLane,
    bag_qos_from_rclpy,
    declare_string_array,
    drain_executor,
    get_string_array,
    import_message_type,
    matching_qos,
    run_node,
)

NODE_NAME = "recorder"
_STOP = object()


def _float_range(lo: float, hi: float) -> list[FloatingPointRange]:
    return [FloatingPointRange(from_value=lo, to_value=hi, step=0.0)]


def _int_range(lo: int, hi: int) -> list[IntegerRange]:
    return [IntegerRange(from_value=lo, to_value=hi, step=1)]


class RecorderNode(Node):
    """Subscribes raw to topics and writes them to a bag; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.add_on_set_parameters_callback(self._validate)
        self.declare_parameter("output_dir", "bags", ParameterDescriptor(
            description="folder in which the bag folder <run_name> is created",
            read_only=True))
        self.declare_parameter("run_name", "", ParameterDescriptor(
            description="bag folder name; empty: run_<UTC date>_<time>", read_only=True))
        declare_string_array(self, "topics", "topics to record; empty: every topic discovered")
        self.declare_parameter("exclude_topics", ["/rosout", "/parameter_events"],
                               ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING_ARRAY,
            description="topics never recorded when recording all", read_only=True))
        self.declare_parameter("discovery_period_s", 0.1, ParameterDescriptor(
            description="period of the topic discovery timer [s]",
            floating_point_range=_float_range(0.01, 10.0)))
        self.declare_parameter("queue_depth", 1000, ParameterDescriptor(
            description="subscription history depth (keep last)",
            integer_range=_int_range(1, 100000), read_only=True))
        self.declare_parameter("max_backlog", 1000000, ParameterDescriptor(
            description="messages the writer queue may hold before refusing (dropped)",
            integer_range=_int_range(100, 100000000), read_only=True))
        self.declare_parameter("compression", "zstd", ParameterDescriptor(
            description="MCAP chunk compression: zstd or none", read_only=True))
        self.declare_parameter("chunk_size_kib", 1024, ParameterDescriptor(
            description="MCAP chunk size [KiB]: at most what a crash loses (bag_recover)",
            integer_range=_int_range(1, 1048576), read_only=True))
        self.declare_parameter("drain_quiet_s", 0.3, ParameterDescriptor(
            description="at shutdown, stop after no message arrived for this long [s]",
            floating_point_range=_float_range(0.0, 10.0)))
        self.declare_parameter("drain_timeout_s", 3.0, ParameterDescriptor(
            description="at shutdown, drain for at most this long [s]",
            floating_point_range=_float_range(0.0, 60.0)))

        p = self.get_parameter
        out_dir = Path(p("output_dir").value)
        run = p("run_name").value or dt.datetime.now(dt.UTC).strftime("run_%Y%m%d_%H%M%S")
        self._wanted = get_string_array(self, "topics")
        self._exclude = set(p("exclude_topics").value)
        self._depth = int(p("queue_depth").value)
        try:
            self.writer = BagWriter(out_dir / run, compression=p("compression").value,
                                    chunk_size=1024 * int(p("chunk_size_kib").value))
            self.writer.open()
        except BagError as exc:
            raise ConfigError(str(exc)) from None
        self._queue: queue.Queue[Any] = queue.Queue(maxsize=int(p("max_backlog").value))
        self._subs: dict[str, Any] = {}
        self.hot = HotLane(self)
        self._warned: set[str] = set()
        self._lock = threading.Lock()
        self.received = 0
        self.written = 0
        self.lost = 0
        self.overflows = 0
        self.write_errors = 0
        self.max_backlog_seen = 0
        self._finished = False
        self._writer_thread = threading.Thread(target=self._write_loop, name="bag-writer",
                                               daemon=True)
        self._writer_thread.start()
        self._timer = self.create_timer(float(p("discovery_period_s").value), self._discover)
        self._discover()
        what = ", ".join(self._wanted) if self._wanted else "all topics"
        self.get_logger().info(f"recording {what} into {self.writer.path}")
        print(f"recording into {self.writer.path}", flush=True)

    # -- parameters ---------------------------------------------------------------------------
    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        for prm in params:
            v = prm.value
            if prm.name in ("topics", "exclude_topics"):
                bad = [t for t in (v or []) if t and not str(t).startswith("/")]
                if bad:
                    return SetParametersResult(
                        successful=False,
                        reason=f"{prm.name}: topic name(s) {bad} must start with '/'")
            elif prm.name == "compression" and v not in ("zstd", "none"):
                return SetParametersResult(
                    successful=False, reason=f"compression {v!r} must be 'zstd' or 'none'")
            elif prm.name == "run_name" and v and ("/" in v or v in (".", "..")):
                return SetParametersResult(
                    successful=False, reason=f"run_name {v!r} must be a plain folder name")
            elif prm.name == "output_dir" and not v:
                return SetParametersResult(successful=False, reason="output_dir is empty")
            elif prm.name == "discovery_period_s" and hasattr(self, "_timer"):
                self._timer.cancel()
                self._timer = self.create_timer(float(v), self._discover)
        return SetParametersResult(successful=True)

    # -- discovery ------------------------------------------------------------------------------
    def _discover(self) -> None:
        if self._finished:
            return
        for name, types in self.get_topic_names_and_types():
            if name in self._subs:
                continue
            if self._wanted:
                if name not in self._wanted:
                    continue
            elif name in self._exclude:
                continue
            if len(types) != 1:
                self._warn_once(name, f"topic {name} has several types {types}; not recorded")
                continue
            self._subscribe(name, types[0])

    def _warn_once(self, key: str, text: str) -> None:
        if key not in self._warned:
            self._warned.add(key)
            self.get_logger().warning(text)

    def _subscribe(self, name: str, msgtype: str) -> None:
        infos = self.get_publishers_info_by_topic(name)
        if not infos:
            return  # only subscribers so far: wait for a publisher (its QoS and type hash)
        try:
            cls = import_message_type(msgtype)
            offered = [bag_qos_from_rclpy(i.qos_profile) for i in infos]
            hashes = {str(i.topic_type_hash) for i in infos} - {""}
            type_hash = sorted(hashes)[0] if hashes else None
            self.writer.add_topic(name, normalize_type(msgtype), qos=offered,
                                  topic_type_hash=type_hash)
        except (ConfigError, BagError) as exc:
            self._warn_once(name, f"topic {name} ({msgtype}) not recorded: {exc}")
            self._subs[name] = None
            return
        events = SubscriptionEventCallbacks(message_lost=self._on_lost)

        callback = self._make_callback(name)
        qos = matching_qos(offered, self._depth)
        try:
            self._subs[name] = self.hot.subscribe(cls, name, callback, qos, raw=True,
                                                  with_info=True, event_callbacks=events)
        except Exception:  # a middleware without the lost event
            self._subs[name] = self.hot.subscribe(cls, name, callback, qos, raw=True,
                                                  with_info=True)
        self.get_logger().info(
            f"subscribed to {name} [{msgtype}] {qos.reliability.name.lower()} "
            f"{qos.durability.name.lower()} depth {self._depth}")

    def _make_callback(self, topic: str) -> Callable[[bytes, dict[str, Any]], None]:
        """A raw subscription callback (message and MessageInfo) that only enqueues."""

        def callback(data: bytes, info: dict[str, Any]) -> None:
            recv = info.get("received_timestamp") or time.time_ns()
            pub = info.get("source_timestamp") or recv
            self.received += 1
            try:
                self._queue.put_nowait((topic, data, int(recv), int(pub)))
            except queue.Full:
                self.overflows += 1

        return callback

    def _on_lost(self, info: QoSMessageLostInfo) -> None:
        self.lost += int(info.total_count_change)

    # -- writing --------------------------------------------------------------------------------
    def _write_loop(self) -> None:
        while True:
            item = self._queue.get()
            if item is _STOP:
                return
            topic, data, recv, pub = item
            try:
                self.writer.write(topic, data, recv, pub)
                self.written += 1
            except BagError as exc:
                self.write_errors += 1
                self._warn_once(f"write:{topic}", f"cannot write a message of {topic}: {exc}")
            backlog = self._queue.qsize()
            if backlog > self.max_backlog_seen:
                self.max_backlog_seen = backlog

    def spin_hot(self, timeout_s: float) -> None:
        """Take the recorded topics' messages for at most ``timeout_s`` (run_node's loop)."""
        self.hot.spin(timeout_s)

    @property
    def dropped(self) -> int:
        return self.lost + self.overflows + self.write_errors

    def counters(self) -> dict[str, int]:
        return {
            "messages_received": self.received,
            "messages_written": self.written,
            "messages_dropped": self.dropped,
            "messages_lost": self.lost,
            "queue_overflows": self.overflows,
            "write_errors": self.write_errors,
            "max_writer_backlog": self.max_backlog_seen,
        }

    def finish(self, executor: SingleThreadedExecutor | None) -> None:
        """Drain the subscriptions, empty the writer queue, close the bag (metadata.yaml)."""
        if self._finished:
            return
        self._timer.cancel()
        if executor is not None:
            quiet = float(self.get_parameter("drain_quiet_s").value)
            limit = time.monotonic() + float(self.get_parameter("drain_timeout_s").value)
            last_count, last_change = self.received, time.monotonic()
            while time.monotonic() < limit:
                self.hot.spin(0.02)
                drain_executor(executor)
                now = time.monotonic()
                if self.received != last_count:
                    last_count, last_change = self.received, now
                elif now - last_change >= quiet:
                    break
        self._finished = True
        self._queue.put(_STOP)
        self._writer_thread.join()
        for key, value in self.counters().items():
            self.writer.custom_data[key] = str(value)
        path = self.writer.close()
        c = self.counters()
        text = (f"bag {path}: {c['messages_written']} messages written, "
                f"{c['messages_received']} received, {c['messages_dropped']} dropped")
        self.get_logger().info(text)
        print(text, flush=True)


def main(args: list[str] | None = None) -> int:
    """Console script ``recorder``: run the recorder node until SIGINT; exit 0 when clean."""
    return run_node(lambda: RecorderNode(), args, prog="recorder")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
