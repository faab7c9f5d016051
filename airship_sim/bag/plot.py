"""Plots of a landing bag as PNG (matplotlib, Agg backend; CDR decoded with rosbags, no rclpy).

- trajectory.png: altitude vs along-track distance from nav_msgs/Odometry on /airship/odom
  (REP-103 ENU world: along-track x = pose.position.x, altitude = pose.position.z, metres),
  and altitude vs time.
- actuators.png: time histories of sensor_msgs/JointState topics (actuator states and commands):
  one panel per topic for positions (rad, or the unit of the entry) and one for efforts when
  any are present (e.g. thrust in N).

Time axis: header stamps (sim time) when the topic's messages carry them, else log time from
the bag start, in seconds.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import BagError, UnknownTopicError
from .reader import BagReader

__all__ = [
    "DEFAULT_JOINT_TOPICS",
    "DEFAULT_ODOM_TOPIC",
    "JointSeries",
    "Trajectory",
    "joint_series",
    "main",
    "plot_bag",
    "trajectory",
]

DEFAULT_ODOM_TOPIC = "/airship/odom"
DEFAULT_JOINT_TOPICS = ("/airship/actuators", "/airship/actuator_cmd")
ODOM_TYPE = "nav_msgs/msg/Odometry"
JOINT_TYPE = "sensor_msgs/msg/JointState"


@dataclass
class Trajectory:
    """Odometry positions: time t_s (s), along-track x_m (m), altitude h_m (m)."""

    t_s: list[float] = field(default_factory=list)
    x_m: list[float] = field(default_factory=list)
    h_m: list[float] = field(default_factory=list)


@dataclass
class JointSeries:
    """JointState history of one topic: per name, (t_s, value) samples."""

    topic: str
    positions: dict[str, tuple[list[float], list[float]]] = field(default_factory=dict)
    efforts: dict[str, tuple[list[float], list[float]]] = field(default_factory=dict)


def _typestore() -> Any:
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def _stamp_s(header: Any) -> float:
    return float(header.stamp.sec) + float(header.stamp.nanosec) * 1e-9


def _check_type(reader: BagReader, topic: str, msgtype: str) -> None:
    reader.check_topics([topic])
    have = reader.topics[topic].msgtype
    if have != msgtype:
        msg = f"topic {topic} in {reader.path} is {have}, expected {msgtype}"
        raise BagError(msg)


def _times(stamps: list[float], logs: list[int], start_ns: int) -> list[float]:
    if stamps and any(s != 0.0 for s in stamps):
        return stamps
    return [(t - start_ns) * 1e-9 for t in logs]


def trajectory(reader: BagReader, topic: str = DEFAULT_ODOM_TOPIC) -> Trajectory:
    """The odometry trajectory of ``topic``."""
    _check_type(reader, topic, ODOM_TYPE)
    store = _typestore()
    stamps: list[float] = []
    logs: list[int] = []
    out = Trajectory()
    for m in reader.messages([topic]):
        msg = store.deserialize_cdr(m.data, ODOM_TYPE)
        stamps.append(_stamp_s(msg.header))
        logs.append(m.log_time_ns)
        out.x_m.append(float(msg.pose.pose.position.x))
        out.h_m.append(float(msg.pose.pose.position.z))
    out.t_s = _times(stamps, logs, reader.start_ns)
    return out


def joint_series(reader: BagReader, topic: str) -> JointSeries:
    """The JointState history of ``topic``, per entry name."""
    _check_type(reader, topic, JOINT_TYPE)
    store = _typestore()
    raw: list[tuple[float, int, list[str], list[float], list[float]]] = []
    for m in reader.messages([topic]):
        msg = store.deserialize_cdr(m.data, JOINT_TYPE)
        raw.append((_stamp_s(msg.header), m.log_time_ns, list(msg.name),
                    [float(v) for v in msg.position], [float(v) for v in msg.effort]))
    times = _times([r[0] for r in raw], [r[1] for r in raw], reader.start_ns)
    out = JointSeries(topic)
    for t, (_, _, names, pos, eff) in zip(times, raw, strict=True):
        for i, name in enumerate(names):
            if i < len(pos):
                ts, vs = out.positions.setdefault(name, ([], []))
                ts.append(t)
                vs.append(pos[i])
            if i < len(eff):
                ts, vs = out.efforts.setdefault(name, ([], []))
                ts.append(t)
                vs.append(eff[i])
    return out


def _save(fig: Any, path: Path) -> None:
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def plot_bag(
    path: str | os.PathLike[str],
    out_dir: str | os.PathLike[str] | None = None,
    *,
    odom_topic: str = DEFAULT_ODOM_TOPIC,
    joint_topics: Sequence[str] | None = None,
) -> list[Path]:
    """Write trajectory.png and actuators.png for the bag ``path`` into ``out_dir``.

    ``out_dir`` defaults to the bag folder. With ``joint_topics`` None, the default actuator
    topics present in the bag are plotted; named topics must exist. A missing odometry topic
    skips trajectory.png; if nothing can be plotted, UnknownTopicError is raised.
    Returns the files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    reader = BagReader(path)
    out = Path(out_dir) if out_dir is not None else reader.path
    if joint_topics is None:
        joints = [t for t in DEFAULT_JOINT_TOPICS if t in reader.topics]
    else:
        joints = reader.check_topics(joint_topics)
    have_odom = odom_topic in reader.topics
    if not have_odom and not joints:
        have = ", ".join(sorted(reader.topics)) or "(none)"
        msg = (f"bag {reader.path} has neither {odom_topic} nor any of "
               f"{', '.join(joint_topics or DEFAULT_JOINT_TOPICS)}; it has: {have}")
        raise UnknownTopicError(msg)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        msg = f"cannot create output folder {out}: {exc.strerror or exc}"
        raise BagError(msg) from None
    written: list[Path] = []
    if have_odom:
        traj = trajectory(reader, odom_topic)
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 7))
        ax1.plot(traj.x_m, traj.h_m, "-", lw=1.5)
        ax1.set_xlabel("along-track distance x [m]")
        ax1.set_ylabel("altitude h [m]")
        ax1.set_title(f"Trajectory ({odom_topic})")
        ax1.grid(True)
        ax2.plot(traj.t_s, traj.h_m, "-", lw=1.2)
        ax2.set_xlabel("time [s]")
        ax2.set_ylabel("altitude h [m]")
        ax2.grid(True)
        fig.tight_layout()
        target = out / "trajectory.png"
        _save(fig, target)
        plt.close(fig)
        written.append(target)
    if joints:
        series = [joint_series(reader, t) for t in joints]
        rows = sum(1 + (1 if s.efforts else 0) for s in series)
        fig, axes = plt.subplots(rows, 1, figsize=(8, 2.6 * rows + 0.6), squeeze=False)
        row = 0
        for s in series:
            ax = axes[row][0]
            for name, (ts, vs) in s.positions.items():
                ax.plot(ts, vs, label=name)
            ax.set_ylabel("position")
            ax.set_title(f"{s.topic}: positions")
            ax.grid(True)
            if s.positions:
                ax.legend(fontsize="small")
            row += 1
            if s.efforts:
                ax = axes[row][0]
                for name, (ts, vs) in s.efforts.items():
                    ax.plot(ts, vs, label=name)
                ax.set_ylabel("effort")
                ax.set_title(f"{s.topic}: efforts")
                ax.grid(True)
                ax.legend(fontsize="small")
                row += 1
        axes[-1][0].set_xlabel("time [s]")
        fig.tight_layout()
        target = out / "actuators.png"
        _save(fig, target)
        plt.close(fig)
        written.append(target)
    return written


def main(argv: Sequence[str] | None = None) -> int:
    """CLI: ``bag_plot BAG [-o DIR] [--odom-topic T] [--joint-topic T ...]``."""
    parser = argparse.ArgumentParser(
        prog="bag_plot", description="Plot trajectory and actuator histories of a bag as PNG."
    )
    parser.add_argument("bag", type=Path, help="bag folder (with metadata.yaml)")
    parser.add_argument("-o", "--out-dir", type=Path, default=None,
                        help="output folder (default: the bag folder)")
    parser.add_argument("--odom-topic", default=DEFAULT_ODOM_TOPIC)
    parser.add_argument("--joint-topic", action="append", default=None, dest="joint_topics",
                        help="a sensor_msgs/JointState topic (repeatable)")
    args = parser.parse_args(argv)
    try:
        files = plot_bag(args.bag, args.out_dir, odom_topic=args.odom_topic,
                         joint_topics=args.joint_topics)
    except BagError as exc:
        print(f"bag_plot: error: {exc}", file=sys.stderr)
        return 2
    for f in files:
        print(f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
