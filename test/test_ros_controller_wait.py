"""The controller node's ``wait_for``: it subscribes to the state only once its own publishers
have the matched subscriptions named, so that a lock-step simulator, which waits for the
controller's subscriptions, cannot start before a recorder would receive the first command
(a run_landing whose recorder matched 7 ticks late lacked the first 7 commands)."""

from __future__ import annotations

import time

import pytest
from ros_helpers import domain_id, in_process_ros, start_module, stop, wait_for

pytestmark = pytest.mark.ros

ARGS = ["--params-file", "msg_configs/controller.yaml", "-p", "controller:=baseline",
        "-p", "scenario:=scenarios/short_landing.yaml", "-p", "warm_up:=false"]


def test_the_controller_subscribes_to_the_state_once_its_command_is_matched() -> None:
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState

    domain = domain_id()
    with in_process_ros(domain) as ros:
        node = ros.node("test_command_reader")
        proc = start_module("airship_dt_control.ros.controller_node",
                            [*ARGS, "-p", "wait_for:=['/airship/actuator_cmd:1']"], domain)
        try:
            assert wait_for(lambda: node.count_publishers("/airship/actuator_cmd") >= 1, 60.0), \
                "the controller did not come up"
            # no reader of its command yet: it must not subscribe to the state
            end = time.monotonic() + 1.0
            while time.monotonic() < end:
                assert node.count_subscribers("/airship/odom") == 0, "subscribed unmatched"
                time.sleep(0.05)
            node.create_subscription(JointState, "/airship/actuator_cmd", lambda _m: None,
                                     QoSProfile(depth=10,
                                                reliability=ReliabilityPolicy.RELIABLE))
            assert wait_for(lambda: node.count_subscribers("/airship/odom") >= 1, 20.0), \
                "the controller did not subscribe to the state once matched"
        finally:
            code, out, err = stop(proc)
    assert code == 0, f"controller exit {code}\n{out}\n{err}"


def test_a_wait_for_topic_the_controller_does_not_publish_is_refused() -> None:
    domain = domain_id()
    proc = start_module("airship_dt_control.ros.controller_node",
                        [*ARGS, "-p", "wait_for:=['/airship/odom:1']"], domain)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 2, (out, err)
    assert "'/airship/odom'" in err and "not published by the controller" in err, err
    assert "Traceback" not in err, err
