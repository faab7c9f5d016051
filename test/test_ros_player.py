"""The player node as a real process: a bag replayed at rate 2 is received whole, with /clock."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest
from ros_helpers import domain_id, in_process_ros, start_module, stop, wait_for
from test_bag_writer_reader import T0, write_sample_bag

pytestmark = pytest.mark.ros


def test_player_republishes_raw_with_clock(tmp_path: Path) -> None:
    from nav_msgs.msg import Odometry
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState

    bag = write_sample_bag(tmp_path / "ref", n=50)  # 5 s of bag time -> 2.5 s at rate 2
    domain = domain_id()
    lock = threading.Lock()
    odom: list[tuple[float, float]] = []
    joints: list[bytes] = []
    clock: list[int] = []
    with in_process_ros(domain) as ros:
        node = ros.node("test_listener")
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)

        def on_odom(m: Odometry) -> None:
            with lock:
                odom.append((time.monotonic(), m.pose.pose.position.x))

        def on_clock(m: Clock) -> None:
            with lock:
                clock.append(m.clock.sec * 1_000_000_000 + m.clock.nanosec)

        node.create_subscription(Odometry, "/airship/odom", on_odom, qos)
        node.create_subscription(JointState, "/airship/actuators",
                                 lambda raw: joints.append(raw), qos, raw=True)
        node.create_subscription(Clock, "/clock", on_clock, qos)
        proc = start_module(
            "airship_sim.ros.player_node",
            ["-p", f"bag:={bag}", "-p", "rate:=2.0", "-p", "start_delay_s:=6.0",
             "-p", "topics:=[/airship/odom, /airship/actuators]"],
            domain,
        )
        try:
            ended = wait_for(lambda: proc.poll() is not None, 40.0)
            assert wait_for(lambda: len(odom) == 50 and len(joints) == 50, 5.0), \
                (len(odom), len(joints))
        finally:
            code, out, err = stop(proc)
    assert ended, "the player did not exit at the end of the bag"
    assert code == 0, f"player exit {code}\n{out}\n{err}"
    assert [x for _, x in odom] == [10.0 * i for i in range(50)]
    from test_bag_writer_reader import joint_cdr

    assert joints == [joint_cdr(i) for i in range(50)]  # raw bytes unchanged
    span = odom[-1][0] - odom[0][0]
    # 4.9 s of bag time at rate 2 is 2.45 s of wall time; load only adds to it (3.6 s
    # on a busy machine), and rate 1 would give 4.9 s or more: the bound just below that
    assert 2.2 < span < 4.8, span
    # /clock from bag time: monotonic and spanning the bag (how many arrive depends on load)
    assert len(clock) >= 20 and clock == sorted(clock)
    assert (clock[-1] - clock[0]) >= 4.0e9, (clock[0], clock[-1])
    assert clock[0] == T0


def test_player_bad_input_exits_with_message(tmp_path: Path) -> None:
    bag = write_sample_bag(tmp_path / "ref", n=5)
    domain = domain_id()
    for args, needle in (
        (["-p", f"bag:={tmp_path / 'missing'}"], "missing"),
        (["-p", f"bag:={bag}", "-p", "rate:=0.0"], "rate"),
        (["-p", f"bag:={bag}", "-p", "topics:=[/not/there]"], "/not/there"),
    ):
        proc = start_module("airship_sim.ros.player_node", args, domain)
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 2, (args, out, err)
        assert needle in err and "Traceback" not in err, err
