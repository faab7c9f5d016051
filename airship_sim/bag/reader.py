"""Read a rosbag2 MCAP bag folder (as written by :mod:`.writer` or rosbag2) as raw messages.

metadata.yaml gives the topics, types and QoS; messages come from the MCAP file through the
mcap reader, in log-time order, as raw CDR bytes. No rclpy.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import Any

import yaml
from mcap.exceptions import McapError
from mcap.reader import make_reader

from .errors import BagFormatError, BagNotFoundError, UnknownTopicError
from .qos import QosProfile, parse_qos_list
from .writer import METADATA_FILE, PARTIAL_SUFFIX

__all__ = ["BagMessage", "BagReader", "TopicInfo", "read_messages", "resolve_bag_path"]


@dataclass(frozen=True)
class BagMessage:
    """One recorded message: raw CDR ``data``; times in nanoseconds (log = receive time)."""

    topic: str
    msgtype: str
    log_time_ns: int
    data: bytes
    publish_time_ns: int = 0


@dataclass(frozen=True)
class TopicInfo:
    """A topic of a bag, from metadata.yaml."""

    name: str
    msgtype: str
    message_count: int
    serialization_format: str = "cdr"
    type_hash: str = ""
    qos: list[QosProfile] = field(default_factory=list)


def existing_folder(p: Path, given: str | os.PathLike[str]) -> Path:
    """``p`` if it is a folder; else BagNotFoundError naming ``given`` (what the user
    passed)."""
    if not p.exists():
        msg = f"bag {str(given)!r} does not exist"
        raise BagNotFoundError(msg)
    if not p.is_dir():
        msg = f"bag {str(given)!r} is not a bag folder (expected a folder with {METADATA_FILE})"
        raise BagNotFoundError(msg)
    return p


def resolve_bag_path(path: str | os.PathLike[str]) -> Path:
    """The bag folder of ``path`` (a bag folder, its metadata.yaml or its .mcap file)."""
    p = Path(path)
    if p.is_file() and (p.name == METADATA_FILE or p.suffix == ".mcap"):
        p = p.parent
    existing_folder(p, path)
    if not (p / METADATA_FILE).is_file():
        if any(x.name.endswith(PARTIAL_SUFFIX) for x in p.iterdir()):
            msg = (f"bag {str(path)!r} is incomplete (recording interrupted: no {METADATA_FILE});"
                   f" bag_recover {str(path)!r} finishes it")
        else:
            msg = f"bag {str(path)!r} has no {METADATA_FILE}; not a rosbag2 bag folder"
        raise BagNotFoundError(msg)
    return p


class BagReader:
    """Open a bag folder; iterate its messages raw. Usable as a context manager."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = resolve_bag_path(path)
        meta_path = self.path / METADATA_FILE
        try:
            raw = yaml.safe_load(meta_path.read_text(encoding="utf-8"))
            info: dict[str, Any] = raw["rosbag2_bagfile_information"]
        except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
            msg = f"{meta_path} is not rosbag2 metadata: {exc}"
            raise BagFormatError(msg) from None
        self.metadata: dict[str, Any] = info
        storage = info.get("storage_identifier")
        if storage != "mcap":
            msg = f"bag {self.path} uses storage {storage!r}; only 'mcap' is supported"
            raise BagFormatError(msg)
        self.files = [self.path / f for f in info.get("relative_file_paths", [])]
        for f in self.files:
            if not f.is_file():
                msg = f"bag {self.path} lists {f.name} in {METADATA_FILE} but it is missing"
                raise BagFormatError(msg)
        if not self.files:
            msg = f"bag {self.path} lists no storage files in {METADATA_FILE}"
            raise BagFormatError(msg)
        topics: dict[str, TopicInfo] = {}
        try:
            for entry in info.get("topics_with_message_count") or []:
                tm = entry["topic_metadata"]
                topics[tm["name"]] = TopicInfo(
                    name=tm["name"],
                    msgtype=tm["type"],
                    message_count=int(entry.get("message_count", 0)),
                    serialization_format=tm.get("serialization_format", "cdr"),
                    type_hash=tm.get("type_description_hash", "") or "",
                    qos=parse_qos_list(tm.get("offered_qos_profiles")),
                )
        except (KeyError, TypeError, ValueError) as exc:
            msg = f"{meta_path}: bad topics_with_message_count entry: {exc}"
            raise BagFormatError(msg) from None
        self.topics = topics

    @property
    def message_count(self) -> int:
        return int(self.metadata.get("message_count", 0))

    @property
    def start_ns(self) -> int:
        return int((self.metadata.get("starting_time") or {}).get("nanoseconds_since_epoch", 0))

    @property
    def duration_ns(self) -> int:
        return int((self.metadata.get("duration") or {}).get("nanoseconds", 0))

    def check_topics(self, topics: Iterable[str]) -> list[str]:
        """Return ``topics`` as a list; raise UnknownTopicError naming any not in the bag."""
        wanted = list(topics)
        unknown = [t for t in wanted if t not in self.topics]
        if unknown:
            have = ", ".join(sorted(self.topics)) or "(none)"
            msg = f"topic(s) {', '.join(unknown)} not in bag {self.path}; it has: {have}"
            raise UnknownTopicError(msg)
        return wanted

    def messages(
        self,
        topics: Iterable[str] | None = None,
        *,
        start_ns: int | None = None,
        end_ns: int | None = None,
    ) -> Iterator[BagMessage]:
        """Messages in log-time order, optionally only ``topics`` and log time in [start, end)."""
        wanted = None if topics is None else self.check_topics(topics)
        for fpath in self.files:
            with open(fpath, "rb") as f:
                try:
                    reader = make_reader(f)
                    for schema, channel, message in reader.iter_messages(
                        topics=wanted,
                        start_time=start_ns,
                        end_time=end_ns,
                        log_time_order=True,
                    ):
                        if channel.message_encoding != "cdr":
                            continue
                        msgtype = schema.name if schema is not None else ""
                        known = self.topics.get(channel.topic)
                        if known is not None:
                            msgtype = known.msgtype
                        yield BagMessage(
                            topic=channel.topic,
                            msgtype=msgtype,
                            log_time_ns=message.log_time,
                            data=message.data,
                            publish_time_ns=message.publish_time,
                        )
                except (McapError, EOFError, ValueError) as exc:
                    msg = f"cannot read {fpath}: {exc}"
                    raise BagFormatError(msg) from None

    def __enter__(self) -> BagReader:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        return None


def read_messages(
    path: str | os.PathLike[str], topics: Iterable[str] | None = None
) -> Iterator[BagMessage]:
    """Shortcut: ``BagReader(path).messages(topics)``."""
    return BagReader(path).messages(topics)
