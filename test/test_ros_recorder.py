"""The recorder node as a real process: every message published at 1 kHz ends up in the bag."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from ros_helpers import domain_id, in_process_ros, start_module, stop, wait_for

from airship_sim.bag import BagReader

pytestmark = pytest.mark.ros

N = 2000  # per topic; two topics at 1 kHz each for 2 s


def test_recorder_records_every_message_and_exits_cleanly(tmp_path: Path) -> None:
    from nav_msgs.msg import Odometry
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    domain = domain_id()
    with in_process_ros(domain) as ros:
        node = ros.node("test_publisher")
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        odom_pub = node.create_publisher(Odometry, "/airship/odom", qos)
        text_pub = node.create_publisher(String, "/test/text", qos)
        proc = start_module(
            "airship_sim.ros.recorder_node",
            ["-p", f"output_dir:={tmp_path}", "-p", "run_name:=rec",
             "-p", "discovery_period_s:=0.05"],
            domain,
        )
        try:
            assert wait_for(lambda: odom_pub.get_subscription_count() > 0
                            and text_pub.get_subscription_count() > 0, 20.0), \
                "the recorder did not subscribe"
            period = 1e-3
            t0 = time.monotonic()
            for i in range(N):
                m = Odometry()
                m.header.stamp.sec, m.header.stamp.nanosec = divmod(i * 1_000_000, 10**9)
                m.pose.pose.position.x = float(i)
                m.pose.pose.position.z = 100.0 - 0.01 * i
                odom_pub.publish(m)
                text_pub.publish(String(data=str(i)))
                delay = t0 + (i + 1) * period - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            for pub in (odom_pub, text_pub):
                assert pub.wait_for_all_acked(Duration(seconds=5.0))
        finally:
            code, out, err = stop(proc)
    assert code == 0, f"recorder exit {code}\nstdout:\n{out}\nstderr:\n{err}"
    assert "Traceback" not in err

    bag = tmp_path / "rec"
    reader = BagReader(bag)
    from rclpy.serialization import deserialize_message

    seen = {
        "/airship/odom": [int(deserialize_message(m.data, Odometry).pose.pose.position.x)
                          for m in reader.messages(["/airship/odom"])],
        "/test/text": [int(deserialize_message(m.data, String).data)
                       for m in reader.messages(["/test/text"])],
    }
    missing = {t: sorted(set(range(N)) - set(v))[:20] for t, v in seen.items()}
    assert all(sorted(v) == list(range(N)) for v in seen.values()), \
        f"missing {missing}; recorder {dict(reader.metadata['custom_data'])}\n{out}"
    assert reader.topics["/airship/odom"].message_count == N
    assert reader.topics["/test/text"].message_count == N
    assert reader.topics["/airship/odom"].type_hash.startswith("RIHS01_")
    assert reader.topics["/airship/odom"].qos[0].reliability == "reliable"
    texts = [m.data for m in reader.messages(["/test/text"])]
    assert len(texts) == N
    assert (tmp_path / "rec" / "rec_0.mcap").is_file()
    assert int(reader.metadata["custom_data"]["messages_dropped"]) == 0
    assert int(reader.metadata["custom_data"]["messages_written"]) == 2 * N

    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    xs: list[float] = []
    words: list[str] = []
    with Reader(bag) as rb:
        for conn, _, raw in rb.messages():
            msg = store.deserialize_cdr(raw, conn.msgtype)
            if conn.topic == "/airship/odom":
                xs.append(msg.pose.pose.position.x)
            elif conn.topic == "/test/text":
                words.append(msg.data)
    assert sorted(xs) == [float(i) for i in range(N)]
    assert sorted(int(w) for w in words) == list(range(N))


def test_a_killed_recorder_leaves_a_bag_that_bag_recover_finishes(tmp_path: Path) -> None:
    """SIGKILL: no shutdown drain, no summary, no metadata.yaml. ``bag_recover`` must give
    back every message up to the chunk the writer was filling, in order, unaltered."""
    import signal
    import subprocess
    import sys

    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    n = 3000
    domain = domain_id()
    with in_process_ros(domain) as ros:
        node = ros.node("test_publisher")
        pub = node.create_publisher(String, "/test/text",
                                    QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
        proc = start_module(
            "airship_sim.ros.recorder_node",
            ["-p", f"output_dir:={tmp_path}", "-p", "run_name:=killed",
             "-p", "discovery_period_s:=0.05", "-p", "chunk_size_kib:=4",
             "-p", "compression:=none"],
            domain,
        )
        partial = tmp_path / "killed" / "killed_0.mcap.partial"
        try:
            assert wait_for(lambda: pub.get_subscription_count() > 0, 20.0), \
                "the recorder did not subscribe"
            for i in range(n):
                pub.publish(String(data=f"{i:06d}"))
                if i % 10 == 9:  # about 1 kHz, as in the test above
                    time.sleep(0.01)
            assert pub.wait_for_all_acked(Duration(seconds=5.0))
            sizes: list[int] = []

            def settled() -> bool:  # the writer thread has written what it will write
                sizes.append(partial.stat().st_size if partial.exists() else 0)
                return len(sizes) > 5 and sizes[-1] == sizes[-6] > 0
            assert wait_for(settled, 10.0, period=0.05)
        finally:
            proc.send_signal(signal.SIGKILL)
            proc.communicate(timeout=20)
    assert proc.returncode == -signal.SIGKILL
    assert sorted(p.name for p in (tmp_path / "killed").iterdir()) == ["killed_0.mcap.partial"]

    done = subprocess.run([sys.executable, "-m", "airship_sim.bag.recover",
                           str(tmp_path / "killed")], text=True, capture_output=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("recovered ")
    reader = BagReader(tmp_path / "killed")
    words = [m.data for m in reader.messages(["/test/text"])]
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    got = [store.deserialize_cdr(raw, "std_msgs/msg/String").data for raw in words]
    # a 4 KiB chunk holds about a hundred of these messages: at most that is lost
    assert n - 200 <= len(got) <= n
    assert got == [f"{i:06d}" for i in range(len(got))]
    assert reader.topics["/test/text"].message_count == len(got)
