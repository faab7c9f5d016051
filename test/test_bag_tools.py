"""Bag info, plot and the playback schedule (pure, no ROS running)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from test_bag_writer_reader import T0, write_sample_bag

from airship_sim.bag import (
    BagMessage,
    BagReader,
    EventKind,
    PlaybackError,
    PlaybackOptions,
    UnknownTopicError,
    bag_info,
    format_info,
    plan,
)
from airship_sim.bag.plot import joint_series, plot_bag, trajectory

REPO = Path(__file__).resolve().parent.parent
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def bag(tmp_path: Path) -> Path:
    return write_sample_bag(tmp_path / "run1")


def run_cli(module: str, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", module, *args], cwd=REPO, text=True,
                          capture_output=True, timeout=120)


def test_info(bag: Path) -> None:
    info = bag_info(bag)
    assert info.message_count == 110
    assert info.start_ns == T0
    assert info.end_ns == T0 + 49 * 100_000_000 + 1000  # the last actuator message
    assert info.duration_s == pytest.approx(4.9, abs=1e-5)
    counts = {t.name: (t.msgtype, t.message_count) for t in info.topics}
    assert counts["/airship/odom"] == ("nav_msgs/msg/Odometry", 50)
    assert counts["/controller/diagnostics"] == ("diagnostic_msgs/msg/DiagnosticArray", 10)
    text = format_info(info)
    assert "/airship/actuators" in text and "sensor_msgs/msg/JointState" in text
    assert "Messages:          110" in text


def test_info_cli(bag: Path, tmp_path: Path) -> None:
    r = run_cli("airship_sim.bag.info", str(bag), "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["message_count"] == 110
    r = run_cli("airship_sim.bag.info", str(tmp_path / "no_such_bag"))
    assert r.returncode == 2
    assert "no_such_bag" in r.stderr and "Traceback" not in r.stderr


def test_plot_series(bag: Path) -> None:
    reader = BagReader(bag)
    traj = trajectory(reader)
    assert traj.x_m[:3] == [0.0, 10.0, 20.0]
    assert traj.h_m[:2] == [200.0, 198.0]
    assert traj.t_s[:2] == [0.0, 0.1]  # header stamps
    js = joint_series(reader, "/airship/actuators")
    assert set(js.positions) == {"elevator", "thrust"}
    assert js.efforts["thrust"][1][:2] == [100.0, 101.0]


def test_plot_writes_pngs(bag: Path, tmp_path: Path) -> None:
    out = tmp_path / "plots"
    files = plot_bag(bag, out)
    assert sorted(f.name for f in files) == ["actuators.png", "trajectory.png"]
    for f in files:
        assert f.read_bytes()[:8] == PNG and f.stat().st_size > 5000
    assert sorted(p.name for p in out.iterdir()) == ["actuators.png", "trajectory.png"]
    with pytest.raises(UnknownTopicError, match="/nope"):
        plot_bag(bag, out, joint_topics=["/nope"])


def test_plot_cli(bag: Path) -> None:
    r = run_cli("airship_sim.bag.plot", str(bag))
    assert r.returncode == 0, r.stderr
    assert (bag / "trajectory.png").read_bytes()[:8] == PNG
    r = run_cli("airship_sim.bag.plot", str(bag), "--joint-topic", "/missing/topic")
    assert r.returncode == 2 and "/missing/topic" in r.stderr and "Traceback" not in r.stderr


def msgs(times_ms: list[int], topic: str = "/a") -> list[BagMessage]:
    return [BagMessage(topic, "std_msgs/msg/String", T0 + t * 1_000_000, bytes([i]))
            for i, t in enumerate(times_ms)]


def test_plan_rate_and_clock() -> None:
    events = list(plan(msgs([0, 100, 300]), PlaybackOptions(rate=2.0)))
    data = [e for e in events if e.kind is EventKind.MESSAGE]
    clock = [e for e in events if e.kind is EventKind.CLOCK]
    assert [e.wall_offset_s for e in data] == pytest.approx([0.0, 0.05, 0.15])
    assert [e.bag_time_ns for e in clock] == [e.bag_time_ns for e in data]
    assert events[0].kind is EventKind.CLOCK  # the clock leads each message
    no_clock = list(plan(msgs([0, 100]), PlaybackOptions(publish_clock=False)))
    assert all(e.kind is EventKind.MESSAGE for e in no_clock)


def test_plan_clock_frequency() -> None:
    events = list(plan(msgs([0, 1000]), PlaybackOptions(clock_frequency_hz=10.0)))
    clock = [e for e in events if e.kind is EventKind.CLOCK]
    assert len(clock) == 11
    assert [c.bag_time_ns - T0 for c in clock[:3]] == [0, 100_000_000, 200_000_000]
    offsets = [e.wall_offset_s for e in events]
    assert offsets == sorted(offsets)


def test_plan_topics_loop_and_recorded_clock() -> None:
    source = msgs([0, 10, 20]) + msgs([5, 15], topic="/b") + msgs([1], topic="/clock")
    source.sort(key=lambda m: m.log_time_ns)
    only_b = [e.topic for e in plan(source, PlaybackOptions(topics=("/b",)))
              if e.kind is EventKind.MESSAGE]
    assert only_b == ["/b", "/b"]
    topics = {e.topic for e in plan(source, PlaybackOptions()) if e.kind is EventKind.MESSAGE}
    assert "/clock" not in topics  # one clock source: ours
    looped = [e for e in plan(source, PlaybackOptions(loop=True, max_loops=3, rate=10.0))
              if e.kind is EventKind.MESSAGE]
    assert len(looped) == 15
    assert [e.loop_index for e in looped[::5]] == [0, 1, 2]
    offs = [e.wall_offset_s for e in looped]
    assert offs == sorted(offs)
    assert looped[5].wall_offset_s == pytest.approx(0.002)  # span 20 ms at rate 10


def test_plan_loop_is_lazy() -> None:
    gen = plan(lambda: msgs([0, 1]), PlaybackOptions(loop=True))
    first = [next(gen) for _ in range(40)]
    assert first[-1].loop_index == 9


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), 1e6])
def test_bad_rate(bad: float) -> None:
    with pytest.raises(PlaybackError, match="rate"):
        PlaybackOptions(rate=bad)


def test_bad_options() -> None:
    with pytest.raises(PlaybackError, match="'a'"):
        PlaybackOptions(topics=("a",))
    with pytest.raises(PlaybackError, match="start_offset_s"):
        PlaybackOptions(start_offset_s=-1.0)


def test_plan_start_offset() -> None:
    events = [e for e in plan(msgs([0, 100, 200]), PlaybackOptions(start_offset_s=0.1))
              if e.kind is EventKind.MESSAGE]
    assert [e.bag_time_ns - T0 for e in events] == [100_000_000, 200_000_000]
    assert events[0].wall_offset_s == 0.0
