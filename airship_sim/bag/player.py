"""Playback scheduling, pure: which message to publish when, and /clock from bag time.

Given the bag's messages (log-time ordered), a rate, loop and a topic selection, :func:`plan`
yields :class:`PlayEvent` items in publication order, each with the wall-clock offset from the
start of playback at which it is due: ``(bag_time - first_bag_time) / rate``, plus one bag span
(and ``loop_gap_s`` of bag time) per completed loop. /clock events carry the bag time; with
``clock_frequency_hz`` > 0 they come at that rate of bag time, otherwise one right before each
message (with the message's bag time). When /clock is published, a recorded /clock topic is not
replayed (one clock source). On a loop the clock jumps back to the bag start, as rosbag2's does.
No rclpy; the player node only sleeps until each event and publishes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from enum import Enum

from .errors import PlaybackError
from .reader import BagMessage

__all__ = [
    "CLOCK_TOPIC",
    "MAX_RATE",
    "EventKind",
    "PlayEvent",
    "PlaybackOptions",
    "plan",
]

CLOCK_TOPIC = "/clock"
CLOCK_TYPE = "rosgraph_msgs/msg/Clock"
MAX_RATE = 1000.0


class EventKind(Enum):
    """What a playback event publishes."""

    MESSAGE = "message"
    CLOCK = "clock"


@dataclass(frozen=True)
class PlayEvent:
    """Publish ``data`` (raw CDR; None for a clock tick) on ``topic`` at ``wall_offset_s``."""

    kind: EventKind
    wall_offset_s: float
    bag_time_ns: int
    topic: str
    msgtype: str
    data: bytes | None
    loop_index: int = 0


@dataclass(frozen=True)
class PlaybackOptions:
    """Playback options, validated on construction (errors name the bad value).

    rate: playback speed factor, in (0, 1000]; loop: restart at the end, forever (or
    ``max_loops`` times when > 0); topics: topics to replay (None or empty: all);
    publish_clock: publish /clock from bag time; clock_frequency_hz: /clock rate in bag-time Hz
    (0: one tick before each message); start_offset_s: skip this much bag time at the start;
    loop_gap_s: bag-time pause between loops.
    """

    rate: float = 1.0
    loop: bool = False
    topics: tuple[str, ...] | None = None
    publish_clock: bool = True
    clock_frequency_hz: float = 0.0
    start_offset_s: float = 0.0
    loop_gap_s: float = 0.0
    max_loops: int = 0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.rate) and 0.0 < self.rate <= MAX_RATE):
            msg = f"rate {self.rate!r} must be > 0 and <= {MAX_RATE:g}"
            raise PlaybackError(msg)
        if not (math.isfinite(self.clock_frequency_hz) and 0.0 <= self.clock_frequency_hz
                <= 10000.0):
            msg = f"clock_frequency_hz {self.clock_frequency_hz!r} must be in [0, 10000]"
            raise PlaybackError(msg)
        if not (math.isfinite(self.start_offset_s) and self.start_offset_s >= 0.0):
            msg = f"start_offset_s {self.start_offset_s!r} must be >= 0"
            raise PlaybackError(msg)
        if not (math.isfinite(self.loop_gap_s) and self.loop_gap_s >= 0.0):
            msg = f"loop_gap_s {self.loop_gap_s!r} must be >= 0"
            raise PlaybackError(msg)
        if self.max_loops < 0:
            msg = f"max_loops {self.max_loops!r} must be >= 0"
            raise PlaybackError(msg)
        if self.topics is not None:
            for t in self.topics:
                if not t.startswith("/"):
                    msg = f"topic {t!r} must be an absolute name (start with '/')"
                    raise PlaybackError(msg)

    def selected(self, topic: str) -> bool:
        """Whether messages of ``topic`` are replayed."""
        if self.publish_clock and topic == CLOCK_TOPIC:
            return False
        return not self.topics or topic in self.topics


MessageSource = Callable[[], Iterable[BagMessage]] | Sequence[BagMessage]


def _iterate(source: MessageSource) -> Iterable[BagMessage]:
    return source() if callable(source) else source


def plan(source: MessageSource, options: PlaybackOptions) -> Iterator[PlayEvent]:
    """Yield the playback events of ``source`` (messages in log-time order).

    ``source`` is a sequence or a callable returning a fresh iterable (called once per loop).
    Messages out of log-time order are published at once after their predecessor (offsets never
    decrease). The generator ends after one pass (or ``max_loops`` passes) unless ``loop``.
    """
    rate = options.rate
    period_ns = (
        round(1e9 / options.clock_frequency_hz) if options.clock_frequency_hz > 0 else 0
    )
    skip_ns = round(options.start_offset_s * 1e9)
    gap_ns = round(options.loop_gap_s * 1e9)
    loop_index = 0
    base_wall = 0.0  # wall offset of the current loop's first bag time
    while True:
        first_ns: int | None = None
        last_ns: int | None = None
        next_clock_ns: int | None = None
        last_offset = base_wall
        for m in _iterate(source):
            if first_ns is None:
                first_ns = m.log_time_ns + skip_ns
                next_clock_ns = first_ns
            if m.log_time_ns < first_ns or not options.selected(m.topic):
                continue
            t = max(m.log_time_ns, last_ns if last_ns is not None else m.log_time_ns)
            if options.publish_clock:
                assert next_clock_ns is not None
                if period_ns > 0:
                    while next_clock_ns <= t:
                        off = base_wall + (next_clock_ns - first_ns) * 1e-9 / rate
                        yield PlayEvent(EventKind.CLOCK, off, next_clock_ns, CLOCK_TOPIC,
                                        CLOCK_TYPE, None, loop_index)
                        next_clock_ns += period_ns
                else:
                    off = base_wall + (t - first_ns) * 1e-9 / rate
                    yield PlayEvent(EventKind.CLOCK, off, m.log_time_ns, CLOCK_TOPIC,
                                    CLOCK_TYPE, None, loop_index)
            last_offset = base_wall + (t - first_ns) * 1e-9 / rate
            last_ns = t
            yield PlayEvent(EventKind.MESSAGE, last_offset, m.log_time_ns, m.topic, m.msgtype,
                            m.data, loop_index)
        loop_index += 1
        if last_ns is None:
            return  # nothing selected: nothing to loop over
        if not options.loop or (options.max_loops and loop_index >= options.max_loops):
            return
        base_wall = last_offset + gap_ns * 1e-9 / rate
