"""Benchmark of the ROS stack (the lead's bench/__main__ calls :func:`bench_ros_stack`).

- ``ros_landing_realtime_factor``: the default landing through run_landing (simulator,
  controller, recorder as processes, lock-step): sim time / wall time from tick 0 to touchdown.
- ``recorder_messages_dropped``: the recorder node at 1 kHz aggregate (two topics at 500 Hz) for
  30 s, counted from the bag (expected 0 of 30000).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]


def _env(domain: int) -> dict[str, str]:
    env = dict(os.environ)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(domain),
               PYTHONUNBUFFERED="1")
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def landing_figures(controller: str = "dt", scenario: str = "", timeout: float = 1800.0
                    ) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--output-dir", tmp,
               "--run-name", "bench", "--controller", controller, "--timeout", str(timeout),
               "--no-plot"]
        if scenario:
            cmd += ["--scenario", scenario]
        subprocess.run(cmd, env=_env(5 + os.getpid() % 90), cwd=str(REPO), capture_output=True,
                       text=True, timeout=timeout + 120)
        s = json.loads((Path(tmp) / "bench" / "summary.json").read_text())
    return {"ros_landing_realtime_factor": s.get("realtime_factor"),
            "ros_landing_touchdown": s.get("touchdown"),
            "ros_landing_within_limits": s.get("within_limits"),
            "ros_landing_sim_time_s": s.get("sim_time_s"),
            "ros_landing_wall_time_s": s.get("wall_time_s"),
            "ros_landing_controller_cycle_ms_p50": s.get("controller_cycle_ms_p50"),
            "ros_landing_messages_dropped": s.get("messages_dropped")}


def recorder_figures(rate_hz: float = 1000.0, seconds: float = 30.0) -> dict[str, Any]:
    sys.path.insert(0, str(REPO / "test"))
    from nav_msgs.msg import Odometry
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from ros_helpers import in_process_ros, start_module, stop, wait_for
    from std_msgs.msg import String

    from airship_sim.bag import BagReader

    n = int(rate_hz * seconds / 2)
    domain = 5 + (os.getpid() + 37) % 90
    with tempfile.TemporaryDirectory() as tmp, in_process_ros(domain) as ros:
        node = ros.node("bench_publisher")
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        pubs = (node.create_publisher(Odometry, "/bench/odom", qos),
                node.create_publisher(String, "/bench/text", qos))
        proc = start_module("airship_sim.ros.recorder_node",
                            ["-p", f"output_dir:={tmp}", "-p", "run_name:=rec",
                             "-p", "discovery_period_s:=0.05"], domain)
        try:
            wait_for(lambda: all(p.get_subscription_count() > 0 for p in pubs), 30.0)
            period = 2.0 / rate_hz
            t0 = time.monotonic()
            for i in range(n):
                m = Odometry()
                m.pose.pose.position.x = float(i)
                pubs[0].publish(m)
                pubs[1].publish(String(data=str(i)))
                delay = t0 + (i + 1) * period - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            for p in pubs:
                p.wait_for_all_acked(Duration(seconds=10.0))
        finally:
            stop(proc, 60.0)
        reader = BagReader(Path(tmp) / "rec")
        written = sum(reader.topics[t].message_count for t in ("/bench/odom", "/bench/text"))
        dropped = int(reader.metadata["custom_data"]["messages_dropped"])
    return {"recorder_messages_sent": 2 * n, "recorder_messages_recorded": written,
            "recorder_messages_dropped": dropped + (2 * n - written)}


def bench_ros_stack() -> dict[str, Any]:
    """Figures of the ROS stack (see the module docstring)."""
    out = landing_figures()
    out.update(recorder_figures())
    return out


if __name__ == "__main__":
    print(json.dumps(bench_ros_stack()))
