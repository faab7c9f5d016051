"""Bag writer and reader on synthetic raw CDR, read back by mcap and rosbags (no ROS running)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader
from rosbags.typesys import Stores, get_typestore

from airship_sim.bag import (
    BagExistsError,
    BagNotFoundError,
    BagReader,
    BagWriter,
    QosProfile,
    UnknownTopicError,
    schema_text,
    type_hash,
)

STORE = get_typestore(Stores.ROS2_JAZZY)
T0 = 1_700_000_000_000_000_000
TOPICS = {
    "/airship/odom": "nav_msgs/msg/Odometry",
    "/airship/actuators": "sensor_msgs/msg/JointState",
    "/controller/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
}


def odom_cdr(i: int) -> bytes:
    T = STORE.types
    stamp = T["builtin_interfaces/msg/Time"](sec=i // 10, nanosec=(i % 10) * 100_000_000)
    header = T["std_msgs/msg/Header"](stamp=stamp, frame_id="map")
    pose = T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=10.0 * i, y=0.0, z=200.0 - 2.0 * i),
        orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
    )
    import numpy as np

    cov = np.zeros(36, dtype=np.float64)
    twist = T["geometry_msgs/msg/Twist"](
        linear=T["geometry_msgs/msg/Vector3"](x=1.0, y=0.0, z=0.0),
        angular=T["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0),
    )
    msg = T["nav_msgs/msg/Odometry"](
        header=header,
        child_frame_id="base_link",
        pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=cov),
        twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=cov),
    )
    return bytes(STORE.serialize_cdr(msg, "nav_msgs/msg/Odometry"))


def joint_cdr(i: int, names: tuple[str, ...] = ("elevator", "thrust")) -> bytes:
    import numpy as np

    T = STORE.types
    stamp = T["builtin_interfaces/msg/Time"](sec=i // 10, nanosec=(i % 10) * 100_000_000)
    msg = T["sensor_msgs/msg/JointState"](
        header=T["std_msgs/msg/Header"](stamp=stamp, frame_id=""),
        name=list(names),
        position=np.array([0.01 * i, 0.0], dtype=np.float64),
        velocity=np.array([], dtype=np.float64),
        effort=np.array([0.0, 100.0 + i], dtype=np.float64),
    )
    return bytes(STORE.serialize_cdr(msg, "sensor_msgs/msg/JointState"))


def diag_cdr(i: int) -> bytes:
    T = STORE.types
    msg = T["diagnostic_msgs/msg/DiagnosticArray"](
        header=T["std_msgs/msg/Header"](
            stamp=T["builtin_interfaces/msg/Time"](sec=i, nanosec=0), frame_id=""),
        status=[T["diagnostic_msgs/msg/DiagnosticStatus"](
            level=b"\x00"[0], name="solver", message="ok", hardware_id="",
            values=[T["diagnostic_msgs/msg/KeyValue"](key="solve_ms", value=str(i))])],
    )
    return bytes(STORE.serialize_cdr(msg, "diagnostic_msgs/msg/DiagnosticArray"))


def write_sample_bag(path: Path, n: int = 50) -> Path:
    with BagWriter(path, custom_data={"scenario": "test"}) as w:
        for name, t in TOPICS.items():
            w.add_topic(name, t, qos=[QosProfile(depth=10)])
        for i in range(n):
            t = T0 + i * 100_000_000
            w.write("/airship/odom", odom_cdr(i), t)
            w.write("/airship/actuators", joint_cdr(i), t + 1000)
            if i % 5 == 0:
                w.write("/controller/diagnostics", diag_cdr(i), t + 2000)
    return path


@pytest.fixture
def bag(tmp_path: Path) -> Path:
    return write_sample_bag(tmp_path / "run1")


def test_layout_and_metadata(bag: Path) -> None:
    assert sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "run1_0.mcap"]
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["version"] == 9
    assert info["storage_identifier"] == "mcap"
    assert info["relative_file_paths"] == ["run1_0.mcap"]
    assert info["message_count"] == 110
    assert info["starting_time"]["nanoseconds_since_epoch"] == T0
    assert info["duration"]["nanoseconds"] == 49 * 100_000_000 + 1000
    assert info["ros_distro"] == "jazzy"
    assert info["custom_data"] == {"scenario": "test"}
    assert info["files"][0]["path"] == "run1_0.mcap"
    assert info["files"][0]["message_count"] == 110
    by_name = {t["topic_metadata"]["name"]: t for t in info["topics_with_message_count"]}
    assert {k: v["message_count"] for k, v in by_name.items()} == {
        "/airship/odom": 50, "/airship/actuators": 50, "/controller/diagnostics": 10}
    odom = by_name["/airship/odom"]["topic_metadata"]
    assert odom["type"] == "nav_msgs/msg/Odometry"
    assert odom["serialization_format"] == "cdr"
    assert odom["type_description_hash"] == type_hash("nav_msgs/msg/Odometry")
    assert odom["type_description_hash"].startswith("RIHS01_")
    assert odom["offered_qos_profiles"][0]["reliability"] == "reliable"
    assert odom["offered_qos_profiles"][0]["depth"] == 10


def test_mcap_schemas_channels_and_summary(bag: Path) -> None:
    with open(bag / "run1_0.mcap", "rb") as f:
        reader = make_reader(f)
        header = reader.get_header()
        summary = reader.get_summary()
        assert header.profile == "ros2"
        assert summary is not None and summary.statistics is not None
        assert summary.statistics.message_count == 110
        assert summary.statistics.schema_count == 3
        schemas = {s.name: s for s in summary.schemas.values()}
        assert set(schemas) == set(TOPICS.values())
        odom = schemas["nav_msgs/msg/Odometry"]
        assert odom.encoding == "ros2msg"
        text = odom.data.decode()
        assert text.startswith("# This represents an estimate")
        for dep in ("std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose",
                    "geometry_msgs/Point", "geometry_msgs/Quaternion",
                    "geometry_msgs/TwistWithCovariance", "geometry_msgs/Vector3"):
            assert f"\n{'=' * 80}\nMSG: {dep}\n" in text
        assert text.count("MSG: std_msgs/Header") == 1
        assert text == schema_text("nav_msgs/msg/Odometry")
        for ch in summary.channels.values():
            assert ch.message_encoding == "cdr"
            assert ch.metadata["topic_type_hash"].startswith("RIHS01_")
            qos = yaml.safe_load(ch.metadata["offered_qos_profiles"])
            assert qos[0]["durability"] == "volatile"
        log_times = [m.log_time for _, _, m in reader.iter_messages(log_time_order=True)]
        assert log_times == sorted(log_times) and len(log_times) == 110


def test_reader_roundtrip_raw_bytes(bag: Path) -> None:
    reader = BagReader(bag)
    msgs = list(reader.messages(["/airship/odom"]))
    assert [m.data for m in msgs] == [odom_cdr(i) for i in range(50)]
    assert msgs[3].log_time_ns == T0 + 300_000_000
    assert msgs[0].msgtype == "nav_msgs/msg/Odometry"
    assert len(list(reader.messages())) == 110
    with pytest.raises(UnknownTopicError, match="/nope"):
        list(reader.messages(["/nope"]))


def test_rosbags_reads_and_deserialises(bag: Path) -> None:
    from rosbags.rosbag2 import Reader

    with Reader(bag) as rb:
        assert rb.message_count == 110
        assert {c.topic: c.msgcount for c in rb.connections} == {
            "/airship/odom": 50, "/airship/actuators": 50, "/controller/diagnostics": 10}
        conn = next(c for c in rb.connections if c.topic == "/airship/odom")
        assert conn.digest == type_hash("nav_msgs/msg/Odometry")
        zs = [STORE.deserialize_cdr(raw, c.msgtype).pose.pose.position.z
              for c, _, raw in rb.messages(connections=[conn])]
        assert zs == [200.0 - 2.0 * i for i in range(50)]
        diag_conn = next(c for c in rb.connections if c.topic == "/controller/diagnostics")
        values = [STORE.deserialize_cdr(raw, c.msgtype).status[0].values[0].value
                  for c, _, raw in rb.messages(connections=[diag_conn])]
        assert values == [str(i) for i in range(0, 50, 5)]


def test_rclpy_serialised_bytes_roundtrip(tmp_path: Path) -> None:
    from rclpy.serialization import deserialize_message, serialize_message
    from std_msgs.msg import String

    with BagWriter(tmp_path / "s") as w:
        w.add_topic("/airship/events", "std_msgs/msg/String")
        w.write("/airship/events", serialize_message(String(data='{"event": "touchdown"}')), 5)
    (m,) = BagReader(tmp_path / "s").messages()
    assert deserialize_message(m.data, String).data == '{"event": "touchdown"}'


def test_interrupted_recording_does_not_look_complete(tmp_path: Path) -> None:
    w = BagWriter(tmp_path / "crash").open()
    w.add_topic("/airship/odom", "nav_msgs/msg/Odometry")
    w.write("/airship/odom", odom_cdr(0), T0)
    # the process dies here: no close()
    assert not (tmp_path / "crash" / "metadata.yaml").exists()
    assert not (tmp_path / "crash" / "crash_0.mcap").exists()
    with pytest.raises(BagNotFoundError, match="incomplete"):
        BagReader(tmp_path / "crash")
    w.abort()


def test_writer_errors(tmp_path: Path, bag: Path) -> None:
    with pytest.raises(BagExistsError, match="run1"):
        BagWriter(bag).open()
    with pytest.raises(BagNotFoundError, match="missing_bag"):
        BagReader(tmp_path / "missing_bag")
    with BagWriter(tmp_path / "e") as w:
        w.add_topic("/a", "std_msgs/msg/String")
        with pytest.raises(Exception, match="/b"):
            w.write("/b", b"", 0)
        with pytest.raises(Exception, match="no_such_pkg"):
            w.add_topic("/c", "no_such_pkg/msg/Nope")
        with pytest.raises(Exception, match="'relative'"):
            w.add_topic("relative", "std_msgs/msg/String")


def test_empty_bag_is_valid(tmp_path: Path) -> None:
    from rosbags.rosbag2 import Reader

    BagWriter(tmp_path / "empty").open().close()
    assert BagReader(tmp_path / "empty").message_count == 0
    with Reader(tmp_path / "empty") as rb:
        assert rb.message_count == 0


def test_uncompressed_bag(tmp_path: Path) -> None:
    from rosbags.rosbag2 import Reader

    with BagWriter(tmp_path / "plain", compression="none") as w:
        w.add_topic("/airship/odom", "nav_msgs/msg/Odometry")
        for i in range(5):
            w.write("/airship/odom", odom_cdr(i), T0 + i)
    with Reader(tmp_path / "plain") as rb:
        assert sum(1 for _ in rb.messages()) == 5
