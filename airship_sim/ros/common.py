"""Small shared helpers for the project's rclpy nodes: main() boilerplate, QoS, message types.

``run_node`` is the Jazzy-style main: ``rclpy.init(args=args)``; spin; catch KeyboardInterrupt
and ExternalShutdownException; finally destroy the node and ``rclpy.try_shutdown()``. SIGINT and
SIGTERM raise KeyboardInterrupt in the main thread (rclpy's own signal handler is off) so that a
node can finish its work (drain queues, close files) while its context is still valid; exit 0.
The interrupt is held back while :meth:`HotLane.take` moves messages from the middleware to their
callbacks, and raised when the batch is done: a message already taken from DDS but not yet handed
to its callback would otherwise be lost (in CI, under load, the recorder lost one of 4000).
Bad parameters give one error line and exit code 2.

``HotLane``: the subscriptions on a node's critical path (the simulator's command, the
controller's state, the recorder's topics) are taken by a small wait set of their own instead of
the rclpy executor, whose every wait rebuilds a wait set of all the node's entities (parameter
services, QoS event handlers, timers) and wraps each callback in a Task: about 0.3 ms per message
on these machines against about 0.05 ms. The executor still runs everything else (timers,
parameter services, the /clock time source, QoS events), drained without waiting every
``SLOW_PERIOD_S`` by :func:`run_node` while the node's ``spin_hot`` waits on its hot lane.
"""

from __future__ import annotations

import importlib
import signal
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any, Protocol

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.callback_groups import CallbackGroup
from rclpy.exceptions import (
    InvalidParameterValueException,
    ParameterException,
    ParameterUninitializedException,
)
from rclpy.executors import (
    ConditionReachedException,
    ExternalShutdownException,
    ShutdownException,
    SingleThreadedExecutor,
    TimeoutException,
)
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    QoSProfile,
    ReliabilityPolicy,
)
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import Subscription

from airship_sim.bag.qos import QosProfile

__all__ = [
    "SLOW_PERIOD_S",
    "ConfigError",
    "FinishingNode",
    "HotLane",
    "bag_qos_from_rclpy",
    "check_ranges",
    "config_dir",
    "declare_string_array",
    "drain_executor",
    "float_range",
    "get_string_array",
    "import_message_type",
    "int_range",
    "rclpy_qos_from_bag",
    "run_node",
    "steady_clock",
    "topic_qos",
]


class ConfigError(Exception):
    """A node's configuration (parameters) is invalid; the message names the bad value."""


class FinishingNode(Protocol):
    """A node with optional hooks used by :func:`run_node`."""

    def finish(self, executor: SingleThreadedExecutor) -> None: ...

    def done(self) -> bool: ...

    def spin_hot(self, timeout_s: float) -> None: ...


SLOW_PERIOD_S = 0.02
"""run_node drains the executor (timers, services, time source) at least this often [s]."""


class _HotGroup(CallbackGroup):
    """Subscriptions in this group are taken by their :class:`HotLane`, never by an executor;
    other entities (the subscriptions' QoS event handlers) run in the executor as usual."""

    def can_execute(self, entity: Any) -> bool:
        return not isinstance(entity, Subscription)

    def beginning_execution(self, entity: Any) -> bool:
        return not isinstance(entity, Subscription)

    def ending_execution(self, entity: Any) -> None:
        pass


class HotLane:
    """Subscriptions of ``node`` served by one small wait set (see the module docstring).

    ``subscribe`` creates an ordinary subscription (visible in the graph, with QoS events)
    whose messages only :meth:`spin` takes: every waiting message of every hot subscription,
    in subscription order, callbacks run in the calling thread. Single-threaded use only.
    """

    def __init__(self, node: Node) -> None:
        self._node = node
        self.group = _HotGroup()
        self._subs: list[tuple[Any, Any, bool, Any, bool]] = []
        self._wait_set: Any = None
        self.taken = 0

    def subscribe(self, msg_type: Any, topic: str, callback: Callable[..., None],
                  qos: QoSProfile, *, raw: bool = False, with_info: bool = False,
                  event_callbacks: Any = None) -> Any:
        """A hot subscription; ``callback(msg)`` or, ``with_info``, ``callback(msg, info)``
        (info: the rmw message info dict, ``received_timestamp``, ``source_timestamp``)."""
        kw: dict[str, Any] = {"raw": raw, "callback_group": self.group}
        if event_callbacks is not None:
            kw["event_callbacks"] = event_callbacks
        sub = self._node.create_subscription(msg_type, topic, callback, qos, **kw)
        self._subs.append((sub, sub.handle, raw, callback, with_info))
        self._wait_set = None
        return sub

    def take(self) -> int:
        """Run the callback of every message waiting now; the number taken.

        A SIGINT/SIGTERM arriving meanwhile (under :func:`run_node`) is raised only after the
        last callback, so that no message is taken from the middleware and then dropped."""
        n = 0
        with interrupts_held():
            for sub, handle, raw, callback, with_info in self._subs:
                while True:
                    got = handle.take_message(sub.msg_type, raw)
                    if got is None:
                        break
                    n += 1
                    if with_info:
                        callback(got[0], got[1])
                    else:
                        callback(got[0])
        self.taken += n
        return n

    def spin(self, timeout_s: float) -> int:
        """Take what is waiting; if nothing, wait at most ``timeout_s`` for a message and take
        what came. Returns the number of messages taken."""
        n = self.take()
        if n or not self._subs:
            if not self._subs and timeout_s > 0:
                time.sleep(timeout_s)
            return n
        if self._wait_set is None:
            self._wait_set = _rclpy.WaitSet(len(self._subs), 0, 0, 0, 0, 0,
                                            self._node.context.handle)
        ws = self._wait_set
        ws.clear_entities()
        for _sub, handle, *_ in self._subs:
            ws.add_subscription(handle)
        ws.wait(max(int(timeout_s * 1e9), 0))
        return self.take()


def drain_executor(executor: SingleThreadedExecutor, limit: int = 200) -> int:
    """Run the executor's ready callbacks without waiting (at most ``limit``); how many ran."""
    for n in range(limit):
        try:
            handler = executor.wait_for_ready_callbacks(timeout_sec=0)[0]
        except (TimeoutException, ShutdownException, ConditionReachedException):
            return n
        handler()
        exc = handler.exception()
        if exc is not None:
            raise exc
        handler.result()
    return limit


def import_message_type(msgtype: str) -> Any:
    """The Python class of ``pkg/msg/Type``; ConfigError if it cannot be imported."""
    parts = msgtype.split("/")
    if len(parts) == 2:
        parts = [parts[0], "msg", parts[1]]
    if len(parts) != 3 or not all(parts):
        raise ConfigError(f"not a message type name: {msgtype!r}")
    try:
        module = importlib.import_module(f"{parts[0]}.{parts[1]}")
        return getattr(module, parts[2])
    except (ImportError, AttributeError):
        raise ConfigError(f"message type {msgtype!r} is not installed") from None


def _name(enum_value: Any) -> str:
    return str(getattr(enum_value, "name", enum_value)).lower()


def bag_qos_from_rclpy(q: QoSProfile) -> QosProfile:
    """rclpy QoSProfile (e.g. a publisher's offered QoS) -> the bag's plain QosProfile."""

    def ns(d: Any) -> int:
        return int(getattr(d, "nanoseconds", 0))

    def enum(value: Any, allowed: Sequence[str]) -> str:
        name = _name(value)
        return name if name in allowed else "unknown"

    return QosProfile(
        history=enum(q.history, ("system_default", "keep_last", "keep_all")),
        depth=int(q.depth),
        reliability=enum(q.reliability, ("system_default", "reliable", "best_effort",
                                         "best_available")),
        durability=enum(q.durability, ("system_default", "transient_local", "volatile",
                                       "best_available")),
        deadline_ns=ns(q.deadline),
        lifespan_ns=ns(q.lifespan),
        liveliness=enum(q.liveliness, ("system_default", "automatic", "manual_by_topic",
                                       "best_available")),
        liveliness_lease_duration_ns=ns(q.liveliness_lease_duration),
        avoid_ros_namespace_conventions=bool(q.avoid_ros_namespace_conventions),
    )


def matching_qos(offered: Sequence[QosProfile], depth: int) -> QoSProfile:
    """A subscription QoS compatible with every offered profile, keep-last ``depth``.

    Reliable only if every publisher is reliable; transient-local only if every publisher is.
    """
    reliable = bool(offered) and all(p.reliability == "reliable" for p in offered)
    transient = bool(offered) and all(p.durability == "transient_local" for p in offered)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if transient else DurabilityPolicy.VOLATILE,
    )


def rclpy_qos_from_bag(offered: Sequence[QosProfile], depth: int) -> QoSProfile:
    """A publisher QoS replaying a recorded topic: its first offered reliability/durability."""
    p = offered[0] if offered else QosProfile()
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=(ReliabilityPolicy.BEST_EFFORT if p.reliability == "best_effort"
                     else ReliabilityPolicy.RELIABLE),
        durability=(DurabilityPolicy.TRANSIENT_LOCAL if p.durability == "transient_local"
                    else DurabilityPolicy.VOLATILE),
    )


def subscriber_count(node: Node, topic: str) -> int:
    """How many subscriptions ``topic`` has, seen from ``node``: on a topic the node publishes,
    those matched with its publisher (the middleware's count: a reader already in the graph
    may not be matched yet, and misses what is published meanwhile); otherwise the graph's."""
    counts = [pub.get_subscription_count() for pub in node.publishers
              if pub.topic_name == topic]
    return max(counts) if counts else node.count_subscribers(topic)


def declare_string_array(node: Node, name: str, description: str, read_only: bool = True) -> None:
    """Declare a string-array parameter whose default is empty (rclpy cannot type ``[]``).

    Read it with :func:`get_string_array`.
    """
    node.declare_parameter(name, Parameter.Type.STRING_ARRAY, ParameterDescriptor(
        type=ParameterType.PARAMETER_STRING_ARRAY, description=description,
        read_only=read_only))


def get_string_array(node: Node, name: str) -> list[str]:
    """The value of a string-array parameter; [] when unset; empty strings dropped."""
    try:
        value = node.get_parameter(name).value
    except ParameterUninitializedException:
        return []
    return [str(v) for v in (value or []) if v]


class _InterruptGate:
    """Whether a stop signal may interrupt now: ``held`` counts the open
    :func:`interrupts_held` sections; ``pending`` records a signal that arrived inside one."""

    held = 0
    pending = False


def _raise_interrupt(signum: int, frame: Any) -> None:
    """SIGINT/SIGTERM handler of :func:`run_node`: KeyboardInterrupt, or deferred when held."""
    if _InterruptGate.held:
        _InterruptGate.pending = True
        return
    raise KeyboardInterrupt


@contextmanager
def interrupts_held() -> Iterator[None]:
    """Defer :func:`run_node`'s stop signal to the end of the block (nests; main thread)."""
    _InterruptGate.held += 1
    try:
        yield
    finally:
        _InterruptGate.held -= 1
    if not _InterruptGate.held and _InterruptGate.pending:  # not over an exception in flight
        _InterruptGate.pending = False
        raise KeyboardInterrupt


def run_node(
    make_node: Callable[[], Node], args: Sequence[str] | None = None, *, prog: str = "node"
) -> int:
    """Init rclpy, build the node, spin until SIGINT/SIGTERM/shutdown or ``node.done()``.

    A node with ``spin_hot(timeout_s)`` (its :class:`HotLane`) spends the time waiting there;
    the executor's ready callbacks are drained without waiting every ``SLOW_PERIOD_S``.
    Before destroying the node, ``node.finish(executor)`` is called if the node has it
    (still able to take messages). Returns the exit code: 0 on a clean stop, 2 on a
    configuration error (message on stderr, no traceback).
    """
    rclpy.init(args=list(args) if args is not None else None,
               signal_handler_options=SignalHandlerOptions.NO)
    _InterruptGate.held, _InterruptGate.pending = 0, False
    signal.signal(signal.SIGINT, _raise_interrupt)
    signal.signal(signal.SIGTERM, _raise_interrupt)
    node: Node | None = None
    executor = SingleThreadedExecutor()
    code = 0
    try:
        node = make_node()
        executor.add_node(node)
        done = getattr(node, "done", None) or (lambda: False)
        hot = getattr(node, "spin_hot", None)
        while rclpy.ok() and not done():
            if hot is None:
                executor.spin_once(timeout_sec=0.1)
                continue
            drain_executor(executor)
            end = time.monotonic() + SLOW_PERIOD_S
            while not done():
                left = end - time.monotonic()
                if left <= 0:
                    break
                hot(left)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ConfigError, InvalidParameterValueException, ParameterException) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        code = 2
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut finish()
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        if node is not None:
            finish = getattr(node, "finish", None)
            try:
                if finish is not None and rclpy.ok():
                    finish(executor)
                elif finish is not None:
                    finish(None)
            except Exception as exc:  # the bag must be reported, not a traceback
                print(f"{prog}: error while finishing: {exc}", file=sys.stderr)
                code = code or 1
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
    return code


# --- the project's topics and their QoS (msg_configs/topics.yaml) -----------------------------
def config_dir() -> Any:
    """``msg_configs/`` beside the packages (source tree), or the installed share folder."""
    from pathlib import Path

    here = Path(__file__).resolve().parents[2] / "msg_configs"
    if here.is_dir():
        return here
    try:  # a colcon install: share/airship_dt_control/msg_configs
        from ament_index_python.packages import get_package_share_directory

        return Path(get_package_share_directory("airship_dt_control")) / "msg_configs"
    except Exception:
        return here


_TOPICS: dict[str, dict[str, Any]] | None = None


def topic_qos(topic: str, *, depth: int | None = None) -> QoSProfile:
    """The QoS of one of the project's topics from msg_configs/topics.yaml (reliable, volatile,
    depth 10 for a topic not listed); ``depth`` overrides the file's depth."""
    import yaml

    global _TOPICS
    if _TOPICS is None:
        try:
            with open(config_dir() / "topics.yaml", encoding="utf-8") as f:
                _TOPICS = dict((yaml.safe_load(f) or {}).get("topics") or {})
        except OSError:
            _TOPICS = {}
    q = dict((_TOPICS.get(topic) or {}).get("qos") or {})
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=int(depth if depth is not None else q.get("depth", 10)),
        reliability=(ReliabilityPolicy.BEST_EFFORT if q.get("reliability") == "best_effort"
                     else ReliabilityPolicy.RELIABLE),
        durability=(DurabilityPolicy.TRANSIENT_LOCAL if q.get("durability") == "transient_local"
                    else DurabilityPolicy.VOLATILE),
    )


def steady_clock() -> Any:
    """A steady (wall, monotonic) rclpy clock, for timers that must run whatever sim time does."""
    from rclpy.clock import Clock, ClockType

    return Clock(clock_type=ClockType.STEADY_TIME)


def float_range(lo: float, hi: float) -> list[Any]:
    """A ParameterDescriptor floating_point_range [lo, hi]."""
    from rcl_interfaces.msg import FloatingPointRange

    return [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]


def int_range(lo: int, hi: int) -> list[Any]:
    """A ParameterDescriptor integer_range [lo, hi]."""
    from rcl_interfaces.msg import IntegerRange

    return [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]


def check_ranges(node: Node, params: Sequence[Parameter]) -> str | None:
    """The reason a parameter update violates its descriptor's range or a read-only flag, or
    None. rclpy checks ranges itself on set; this also gives one clear message for overrides."""
    for prm in params:
        try:
            desc = node.describe_parameter(prm.name)
        except Exception:
            continue
        v = prm.value
        for r in desc.floating_point_range:
            if isinstance(v, (int, float)) and not (r.from_value <= v <= r.to_value):
                return f"{prm.name}={v!r} outside [{r.from_value:g}, {r.to_value:g}]"
        for r in desc.integer_range:
            if isinstance(v, int) and not (r.from_value <= v <= r.to_value):
                return f"{prm.name}={v!r} outside [{r.from_value}, {r.to_value}]"
    return None
