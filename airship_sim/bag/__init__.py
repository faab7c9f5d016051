"""rosbag2-compatible MCAP bags: write raw CDR, read, info, plot, playback scheduling.

Pure library (no rclpy); the recorder and player nodes in airship_sim.ros use it.
"""

from __future__ import annotations

from .errors import (
    BagError,
    BagExistsError,
    BagFormatError,
    BagNotFoundError,
    MessageDefinitionError,
    PlaybackError,
    UnknownTopicError,
)
from .info import BagInfo, bag_info, format_info
from .msgdefs import schema_text, type_hash
from .player import EventKind, PlaybackOptions, PlayEvent, plan
from .qos import QosProfile
from .reader import BagMessage, BagReader, TopicInfo, read_messages
from .writer import BagWriter

__all__ = [
    "BagError",
    "BagExistsError",
    "BagFormatError",
    "BagInfo",
    "BagMessage",
    "BagNotFoundError",
    "BagReader",
    "BagWriter",
    "EventKind",
    "MessageDefinitionError",
    "PlayEvent",
    "PlaybackError",
    "PlaybackOptions",
    "QosProfile",
    "TopicInfo",
    "UnknownTopicError",
    "bag_info",
    "format_info",
    "plan",
    "read_messages",
    "schema_text",
    "type_hash",
]
