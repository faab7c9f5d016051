"""Bag info: topics, types, counts, duration, start and end (like ``ros2 bag info``).

``bag_info(path)`` returns a :class:`BagInfo`; ``format_info`` renders it; ``main`` is the CLI.
Start and end come from the MCAP summary statistics (message start/end time) when present,
else from metadata.yaml (start + duration).
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from mcap.exceptions import McapError
from mcap.reader import make_reader

from .errors import BagError
from .reader import BagReader, TopicInfo

__all__ = ["BagInfo", "bag_info", "format_info", "main"]


@dataclass(frozen=True)
class BagInfo:
    """Summary of a bag. Times in nanoseconds since the epoch (or of sim time), duration in s."""

    path: str
    version: int
    storage_identifier: str
    ros_distro: str
    files: list[str]
    size_bytes: int
    message_count: int
    start_ns: int
    end_ns: int
    duration_s: float
    topics: list[TopicInfo]

    def to_dict(self) -> dict[str, object]:
        return asdict(self)


def bag_info(path: str | os.PathLike[str]) -> BagInfo:
    """Read the summary of the bag folder ``path``."""
    reader = BagReader(path)
    start = reader.start_ns
    end = start + reader.duration_ns
    stats_seen = False
    for fpath in reader.files:
        try:
            with open(fpath, "rb") as f:
                summary = make_reader(f).get_summary()
        except (McapError, OSError, ValueError) as exc:
            msg = f"cannot read the summary of {fpath}: {exc}"
            raise BagError(msg) from None
        stats = summary.statistics if summary is not None else None
        if stats is not None and stats.message_count > 0:
            if not stats_seen:
                start, end = stats.message_start_time, stats.message_end_time
                stats_seen = True
            else:
                start = min(start, stats.message_start_time)
                end = max(end, stats.message_end_time)
    return BagInfo(
        path=str(reader.path),
        version=int(reader.metadata.get("version", 0)),
        storage_identifier=str(reader.metadata.get("storage_identifier", "")),
        ros_distro=str(reader.metadata.get("ros_distro", "")),
        files=[f.name for f in reader.files],
        size_bytes=sum(f.stat().st_size for f in reader.files),
        message_count=reader.message_count,
        start_ns=start,
        end_ns=end,
        duration_s=max(0, end - start) * 1e-9,
        topics=list(reader.topics.values()),
    )


def _stamp(ns: int) -> str:
    exact = f"{ns // 1_000_000_000}.{ns % 1_000_000_000:09d}"
    if ns > 10**17:  # wall time
        when = dt.datetime.fromtimestamp(ns * 1e-9, tz=dt.UTC).isoformat(timespec="milliseconds")
        return f"{when} ({exact})"
    return f"{exact} s"


def format_info(info: BagInfo) -> str:
    """Human-readable text, in the spirit of ``ros2 bag info``."""
    size = info.size_bytes
    size_text = f"{size / 2**20:.2f} MiB" if size >= 2**20 else f"{size / 1024:.1f} KiB"
    lines = [
        f"Files:             {', '.join(info.files)}",
        f"Bag size:          {size_text}",
        f"Storage id:        {info.storage_identifier} (rosbag2 version {info.version}, "
        f"{info.ros_distro})",
        f"Duration:          {info.duration_s:.9f} s",
        f"Start:             {_stamp(info.start_ns)}",
        f"End:               {_stamp(info.end_ns)}",
        f"Messages:          {info.message_count}",
        "Topic information:",
    ]
    width = max((len(t.name) for t in info.topics), default=0)
    twidth = max((len(t.msgtype) for t in info.topics), default=0)
    for t in info.topics:
        lines.append(
            f"  {t.name:<{width}}  {t.msgtype:<{twidth}}  count {t.message_count:>8}  "
            f"{t.serialization_format}  qos {len(t.qos)}"
        )
    if not info.topics:
        lines.append("  (no topics)")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """CLI: ``bag_info BAG [--json]``. Exit 0, or 2 with one error line on bad input."""
    parser = argparse.ArgumentParser(prog="bag_info", description="Summarise a rosbag2 bag.")
    parser.add_argument("bag", type=Path, help="bag folder (with metadata.yaml)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = parser.parse_args(argv)
    try:
        info = bag_info(args.bag)
    except BagError as exc:
        print(f"bag_info: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(info.to_dict(), indent=2))
    else:
        print(format_info(info))
    return 0


if __name__ == "__main__":
    sys.exit(main())
