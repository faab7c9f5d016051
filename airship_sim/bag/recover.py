"""Finish an interrupted recording: a bag folder whose MCAP file is still ``.partial``.

A recorder that is killed (power loss, ``kill -9``, a crash) leaves its bag folder with
``<run>_0.mcap.partial`` and no metadata.yaml (:mod:`airship_sim.bag.writer`); readers
refuse such a folder. :func:`recover_bag` reads the partial file as a stream, record by
record, up to the first record that is cut off or fails its CRC (the MCAP writer writes
a chunk whole, so a crash loses the chunk it was filling, at most ``chunk_size`` bytes
of messages), and writes what it read as a complete bag in the same folder: the
finished ``<run>_0.mcap`` (summary, statistics) and metadata.yaml, with the topics'
types, schemas, QoS profiles and type hashes taken from the partial file's records (a
type this machine has no definition of is kept as recorded).

Nothing is lost on the way: the new bag is written in full in a hidden folder beside
the bag, moved in, and only then is the partial file removed. A failure leaves the
bag folder as it was. ``custom_data`` of metadata.yaml records the recovery
(``recovered_from``, ``recovered_messages``, ``recovered_unreadable_bytes``).

CLI: ``bag_recover BAG`` (exit 0, or 2 with one error line on bad input).
"""

from __future__ import annotations

import argparse
import os
import shutil
import struct
import sys
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import zstandard
from mcap.exceptions import McapError
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import CRCValidationError, StreamReader

from .errors import BagError, BagExistsError, BagFormatError, BagNotFoundError
from .qos import parse_qos_list
from .reader import existing_folder
from .writer import METADATA_FILE, BagWriter, _fsync_dir, mcap_file, partial_file

__all__ = ["RecoveryReport", "main", "recover_bag"]

#: what a cut-off or corrupt record raises while the partial file is streamed
_TRUNCATION_ERRORS = (McapError, CRCValidationError, EOFError, ValueError, struct.error,
                      zlib.error, zstandard.ZstdError)


@dataclass(frozen=True)
class RecoveryReport:
    """What :func:`recover_bag` did: the bag folder, messages and topics written, and the
    bytes at the end of the partial file that could not be read (the cut-off chunk)."""

    path: Path
    message_count: int
    topic_count: int
    unreadable_bytes: int


def _partial_file(folder: Path) -> Path:
    existing_folder(folder, folder)
    if (folder / METADATA_FILE).exists():
        msg = f"bag {str(folder)!r} is complete ({METADATA_FILE} exists); nothing to recover"
        raise BagExistsError(msg)
    partial = partial_file(folder)
    if not partial.is_file():
        msg = f"bag {str(folder)!r} has no {partial.name} to recover"
        raise BagNotFoundError(msg)
    if mcap_file(folder).exists():
        msg = f"bag {str(folder)!r} has both {partial.name} and a finished MCAP file; " \
              "remove the one that is not wanted"
        raise BagExistsError(msg)
    return partial


def recover_bag(path: str | os.PathLike[str]) -> RecoveryReport:
    """Finish the interrupted recording in bag folder ``path`` (module docstring).

    Raises BagNotFoundError (no such folder, or no partial file), BagExistsError (the
    bag is already complete) or BagFormatError (the partial file holds no MCAP header);
    in every case the folder is left as it was.
    """
    folder = Path(path)
    partial = _partial_file(folder)
    size = partial.stat().st_size
    work = folder.parent / f".{folder.name}.recovering"
    done = work / folder.name  # the new bag, written in full before it is moved in
    if work.exists():
        shutil.rmtree(work)  # left by an earlier recovery that was itself interrupted
    try:
        writer = BagWriter(done, custom_data={"recovered_from": partial.name})
        writer.open()
        try:
            with open(partial, "rb") as src:
                count, topics, good_end = _copy_records(src, writer, partial)
            unreadable = max(size - good_end, 0)
            writer.custom_data["recovered_messages"] = str(count)
            writer.custom_data["recovered_unreadable_bytes"] = str(unreadable)
            writer.close()
        except BaseException:
            writer.abort()
            raise
        os.replace(mcap_file(done), mcap_file(folder))
        os.replace(done / METADATA_FILE, folder / METADATA_FILE)
        _fsync_dir(folder)
        partial.unlink()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return RecoveryReport(path=folder, message_count=count, topic_count=topics,
                          unreadable_bytes=unreadable)


def _copy_records(src: BinaryIO, writer: BagWriter, partial: Path) -> tuple[int, int, int]:
    """Stream the partial MCAP file ``src`` into ``writer`` up to its first cut-off or
    corrupt record. Returns (messages written, topics, offset where reading stopped)."""
    schemas: dict[int, tuple[str, str]] = {}  # id: (type, ros2msg text)
    channels: dict[int, str] = {}  # id: topic
    count = good_end = 0
    try:
        for record in StreamReader(src, validate_crcs=True).records:
            if isinstance(record, Schema):
                schemas[record.id] = (record.name, record.data.decode("utf-8", "replace"))
            elif isinstance(record, Channel):
                schema = schemas.get(record.schema_id)
                if schema is None:
                    msg = (f"{partial}: channel {record.topic!r} names schema "
                           f"{record.schema_id}, which no record before it defines")
                    raise BagFormatError(msg)
                meta = record.metadata
                writer.add_topic(record.topic, schema[0], schema=schema[1],
                                 qos=parse_qos_list(meta.get("offered_qos_profiles", "")),
                                 topic_type_hash=meta.get("topic_type_hash", ""))
                channels[record.id] = record.topic
            elif isinstance(record, Message) and record.channel_id in channels:
                writer.write(channels[record.channel_id], record.data, record.log_time,
                             record.publish_time)
                count += 1
            good_end = src.tell()
    except _TRUNCATION_ERRORS as exc:
        if good_end == 0:
            msg = f"{partial} is not an MCAP file: {exc}"
            raise BagFormatError(msg) from None
    return count, len(channels), good_end


def main(argv: Sequence[str] | None = None) -> int:
    """CLI: ``bag_recover BAG``. Exit 0, or 2 with one error line on bad input."""
    parser = argparse.ArgumentParser(
        prog="bag_recover",
        description="Finish an interrupted rosbag2 recording (<run>_0.mcap.partial).")
    parser.add_argument("bag", type=Path, help="the bag folder of the interrupted recording")
    args = parser.parse_args(argv)
    try:
        rep = recover_bag(args.bag)
    except (BagError, OSError) as exc:
        print(f"bag_recover: error: {exc}", file=sys.stderr)
        return 2
    print(f"recovered {rep.message_count} messages on {rep.topic_count} topics into "
          f"{rep.path} ({rep.unreadable_bytes} bytes at the end unreadable)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
