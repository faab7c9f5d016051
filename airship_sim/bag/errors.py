"""Errors of the bag package: misuse and bad input, with messages that name the bad value."""

from __future__ import annotations

__all__ = [
    "BagError",
    "BagExistsError",
    "BagFormatError",
    "BagNotFoundError",
    "MessageDefinitionError",
    "PlaybackError",
    "UnknownTopicError",
]


class BagError(Exception):
    """Base class of every error raised by airship_sim.bag."""


class BagNotFoundError(BagError):
    """The bag folder (or its metadata.yaml, i.e. a complete recording) does not exist."""


class BagExistsError(BagError):
    """A writer was asked to create a bag where one (or any file) already exists."""


class BagFormatError(BagError):
    """A bag folder or file is not a rosbag2 MCAP bag this package can read."""


class MessageDefinitionError(BagError):
    """A message type's .msg definition or type hash cannot be found."""


class UnknownTopicError(BagError):
    """A topic asked for is not in the bag."""


class PlaybackError(BagError):
    """Bad playback options (rate, topics, ...)."""
