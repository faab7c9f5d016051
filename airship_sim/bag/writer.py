"""A rosbag2-compatible (Jazzy, metadata version 9) MCAP bag writer for raw CDR messages.

Layout written (what ``ros2 bag info/play``, Foxglove and rosbags read)::

    <parent>/<run>/metadata.yaml      written last, atomically (temp name, then rename)
    <parent>/<run>/<run>_0.mcap       profile ros2; one ros2msg schema per type; channels
                                      with message encoding cdr and metadata
                                      offered_qos_profiles (YAML) and topic_type_hash

While recording, the MCAP file is ``<run>_0.mcap.partial``; ``close()`` finishes it (summary
with statistics), syncs it, renames it, then writes metadata.yaml. A bag folder without
metadata.yaml is an interrupted recording: readers refuse it, ``bag_recover`` finishes it
(:mod:`airship_sim.bag.recover`). Messages are written as given:
raw CDR bytes, never re-serialised; ``log_time`` is the receive time in nanoseconds.
No rclpy.
"""

from __future__ import annotations

import contextlib
import os
import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import IO, Any, Literal

import yaml
from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter

from .errors import BagError, BagExistsError
from .msgdefs import normalize_type, schema_text, type_hash
from .qos import QosProfile, dump_qos_yaml

__all__ = ["METADATA_FILE", "ROS_DISTRO", "BagWriter", "TopicSpec"]

METADATA_FILE = "metadata.yaml"
PARTIAL_SUFFIX = ".partial"
ROS_DISTRO = "jazzy"
BAG_VERSION = 9


def mcap_file(folder: Path) -> Path:
    """The finished MCAP file of the bag folder ``folder`` (``<run>_0.mcap``, the run
    name being the folder's)."""
    return folder / f"{folder.name}_0.mcap"


def partial_file(folder: Path) -> Path:
    """The MCAP file of ``folder`` while it is recorded (``<run>_0.mcap.partial``)."""
    return folder / f"{folder.name}_0.mcap{PARTIAL_SUFFIX}"


@dataclass
class TopicSpec:
    """A topic registered with the writer."""

    name: str
    msgtype: str
    qos: list[QosProfile] = field(default_factory=list)
    type_hash: str = ""
    serialization_format: str = "cdr"
    channel_id: int = 0
    count: int = 0


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


class BagWriter:
    """Write raw CDR messages into a new bag folder ``path`` (its name is the run name).

    Use as a context manager, or call :meth:`open` and :meth:`close`. Thread-safe: ``write``
    and ``add_topic`` may be called from any thread.

    Args:
        path: the bag folder to create; it must not exist (or be an empty folder).
        compression: MCAP chunk compression, ``"zstd"`` (default) or ``"none"``.
        chunk_size: MCAP chunk size in bytes (what a crash can lose at most, besides the
            summary).
        custom_data: string pairs stored under ``custom_data`` in metadata.yaml.
    """

    def __init__(
        self,
        path: str | os.PathLike[str],
        *,
        compression: Literal["zstd", "none"] = "zstd",
        chunk_size: int = 1 << 20,
        custom_data: Mapping[str, str] | None = None,
    ) -> None:
        if compression not in ("zstd", "none"):
            msg = f"compression {compression!r} is not 'zstd' or 'none'"
            raise BagError(msg)
        if chunk_size < 1024:
            msg = f"chunk_size {chunk_size} must be >= 1024 bytes"
            raise BagError(msg)
        self.path = Path(path)
        self.name = self.path.name
        if not self.name:
            msg = f"bag path {str(path)!r} has no folder name"
            raise BagError(msg)
        self._compression = CompressionType.ZSTD if compression == "zstd" else CompressionType.NONE
        self._chunk_size = chunk_size
        self.custom_data: dict[str, str] = dict(custom_data or {})
        self._topics: dict[str, TopicSpec] = {}
        self._schemas: dict[str, int] = {}
        self._lock = threading.Lock()
        self._file: IO[bytes] | None = None
        self._mcap: McapWriter | None = None
        self._closed = False
        self.message_count = 0
        self.start_ns: int | None = None
        self.end_ns: int | None = None

    # -- life cycle -------------------------------------------------------------------------
    @property
    def mcap_path(self) -> Path:
        """Where the finished MCAP file is (``<run>_0.mcap``)."""
        return mcap_file(self.path)

    @property
    def partial_path(self) -> Path:
        """Where the MCAP file is while recording."""
        return partial_file(self.path)

    @property
    def is_open(self) -> bool:
        return self._mcap is not None

    def open(self) -> BagWriter:
        """Create the bag folder and start the MCAP file."""
        if self._mcap is not None or self._closed:
            msg = f"bag writer for {self.path} was already opened"
            raise BagError(msg)
        if self.path.exists() and (not self.path.is_dir() or any(self.path.iterdir())):
            msg = f"bag folder {self.path} already exists and is not empty; choose another name"
            raise BagExistsError(msg)
        try:
            self.path.mkdir(parents=True, exist_ok=True)
            self._file = open(self.partial_path, "xb")  # noqa: SIM115 (closed in close())
        except OSError as exc:
            msg = f"cannot create bag folder {self.path}: {exc.strerror or exc}"
            raise BagError(msg) from None
        self._mcap = McapWriter(
            self._file, chunk_size=self._chunk_size, compression=self._compression
        )
        self._mcap.start(profile="ros2", library="airship_sim.bag")
        return self

    def __enter__(self) -> BagWriter:
        return self.open()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is None or issubclass(exc_type, KeyboardInterrupt):
            self.close()
        else:
            self.abort()

    # -- topics and messages ------------------------------------------------------------------
    @property
    def topics(self) -> dict[str, TopicSpec]:
        """The registered topics by name (a copy)."""
        with self._lock:
            return dict(self._topics)

    def has_topic(self, name: str) -> bool:
        with self._lock:
            return name in self._topics

    def add_topic(
        self,
        name: str,
        msgtype: str,
        *,
        qos: Sequence[QosProfile] = (),
        topic_type_hash: str | None = None,
        serialization_format: str = "cdr",
        schema: str | None = None,
    ) -> TopicSpec:
        """Register a topic (one MCAP channel); its type's schema is added once per type.

        ``topic_type_hash`` defaults to the RIHS01 hash from the installed .json (or '');
        ``schema`` (the ros2msg text) to the installed definitions of ``msgtype``.
        """
        msgtype = normalize_type(msgtype)
        if not name.startswith("/"):
            msg = f"topic name {name!r} must be absolute (start with '/')"
            raise BagError(msg)
        if serialization_format != "cdr":
            msg = f"serialization format {serialization_format!r} of {name} is not 'cdr'"
            raise BagError(msg)
        if topic_type_hash is None:
            try:
                topic_type_hash = type_hash(msgtype)
            except BagError:
                topic_type_hash = ""
        text = schema if schema is not None else schema_text(msgtype)  # reads files
        with self._lock:
            mcap = self._require_open()
            if name in self._topics:
                old = self._topics[name]
                if old.msgtype != msgtype:
                    msg = f"topic {name} was added as {old.msgtype}, not {msgtype}"
                    raise BagError(msg)
                return old
            schema_id = self._schemas.get(msgtype)
            if schema_id is None:
                schema_id = mcap.register_schema(
                    name=msgtype, encoding="ros2msg", data=text.encode("utf-8")
                )
                self._schemas[msgtype] = schema_id
            channel_id = mcap.register_channel(
                topic=name,
                message_encoding="cdr",
                schema_id=schema_id,
                metadata={
                    "offered_qos_profiles": dump_qos_yaml(list(qos)),
                    "topic_type_hash": topic_type_hash,
                },
            )
            spec = TopicSpec(
                name=name,
                msgtype=msgtype,
                qos=list(qos),
                type_hash=topic_type_hash,
                serialization_format=serialization_format,
                channel_id=channel_id,
            )
            self._topics[name] = spec
            return spec

    def write(
        self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None
    ) -> None:
        """Append one raw CDR message of a registered topic. ``log_time_ns``: receive time."""
        with self._lock:
            mcap = self._require_open()
            spec = self._topics.get(topic)
            if spec is None:
                msg = f"topic {topic!r} was not added to the bag writer"
                raise BagError(msg)
            if log_time_ns < 0:
                msg = f"log time {log_time_ns} ns of a message on {topic} is negative"
                raise BagError(msg)
            mcap.add_message(
                channel_id=spec.channel_id,
                log_time=int(log_time_ns),
                data=bytes(data),
                publish_time=int(log_time_ns if publish_time_ns is None else publish_time_ns),
                sequence=spec.count,
            )
            spec.count += 1
            self.message_count += 1
            if self.start_ns is None or log_time_ns < self.start_ns:
                self.start_ns = log_time_ns
            if self.end_ns is None or log_time_ns > self.end_ns:
                self.end_ns = log_time_ns

    def _require_open(self) -> McapWriter:
        if self._mcap is None:
            state = "closed" if self._closed else "not opened"
            msg = f"bag writer for {self.path} is {state}"
            raise BagError(msg)
        return self._mcap

    # -- finishing ----------------------------------------------------------------------------
    def metadata(self) -> dict[str, Any]:
        """The metadata.yaml mapping for what was written so far."""
        start = self.start_ns or 0
        duration = (self.end_ns - start) if self.end_ns is not None else 0
        fname = self.mcap_path.name
        return {
            "rosbag2_bagfile_information": {
                "version": BAG_VERSION,
                "storage_identifier": "mcap",
                "duration": {"nanoseconds": duration},
                "starting_time": {"nanoseconds_since_epoch": start},
                "message_count": self.message_count,
                "topics_with_message_count": [
                    {
                        "topic_metadata": {
                            "name": t.name,
                            "type": t.msgtype,
                            "serialization_format": t.serialization_format,
                            "offered_qos_profiles": [q.to_v9_dict() for q in t.qos],
                            "type_description_hash": t.type_hash,
                        },
                        "message_count": t.count,
                    }
                    for t in self._topics.values()
                ],
                "compression_format": "",
                "compression_mode": "",
                "relative_file_paths": [fname],
                "files": [
                    {
                        "path": fname,
                        "starting_time": {"nanoseconds_since_epoch": start},
                        "duration": {"nanoseconds": duration},
                        "message_count": self.message_count,
                    }
                ],
                "custom_data": dict(self.custom_data),
                "ros_distro": ROS_DISTRO,
            }
        }

    def close(self) -> Path:
        """Finish the MCAP file (summary, statistics), rename it, then write metadata.yaml.

        Returns the bag folder. Calling it again is a no-op.
        """
        with self._lock:
            if self._closed:
                return self.path
            mcap = self._require_open()
            assert self._file is not None
            mcap.finish()
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()
            self._mcap = None
            self._file = None
            self._closed = True
            os.replace(self.partial_path, self.mcap_path)
            tmp = self.path / f".{METADATA_FILE}.tmp"
            text = yaml.safe_dump(self.metadata(), sort_keys=False, default_flow_style=False)
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(text)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, self.path / METADATA_FILE)
            _fsync_dir(self.path)
        return self.path

    def abort(self) -> None:
        """Stop without finishing: the ``.partial`` file stays, no metadata.yaml is written."""
        with self._lock:
            if self._file is not None:
                with contextlib.suppress(OSError):
                    self._file.close()
            self._mcap = None
            self._file = None
            self._closed = True
