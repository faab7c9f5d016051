"""Benchmark of the ROS stack (the lead's bench/__main__ calls :func:`bench_ros_stack`).

``python -m bench.ros_stack [--controller dt] [--timeout S] [--skip-recorder]`` prints each
figure and, last, one JSON line of them all. Every process runs with
ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST on a ROS domain of the benchmark's own.

- ``ros_landing_realtime_factor``: the default landing through run_landing (simulator,
  controller, recorder as processes, lock-step) with the project's controller (``dt``; set
  ROS_BENCH_CONTROLLER or ``--controller`` for another): sim time / wall time from tick 0 to
  touchdown (the simulator's own figure; start-up, warm-up and discovery are outside it). With
  it ``ros_landing_*``: touchdown, within limits, sim and wall time, controller cycle p50/p99,
  and ``ros_landing_stack_ms_per_tick`` = loop wall time per tick minus the controller's mean
  cycle (what the ROS plumbing costs a tick).
- ``ros_landing_baseline_*``: the same with the baseline controller (when it is present).
- ``ros_stack_ms_per_tick`` / ``ros_stack_realtime_factor``: the default landing with a
  trivial controller (test/ros_test_controllers.py ``descend``, ~0 ms a cycle): the plumbing
  alone, an upper bound of the realtime factor any controller can reach.
- ``recorder_messages_dropped``: the recorder node at 1 kHz aggregate (two topics at 500 Hz) for
  30 s: messages missing from the bag plus those the recorder counted dropped (expected 0 of
  30000); ``recorder_rate_hz``: the aggregate rate actually published.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
__all__ = ["bench_ros_stack", "landing_figures", "recorder_figures"]


def _domain(offset: int = 0) -> int:
    return 5 + (os.getpid() + offset) % 90


def _env(domain: int) -> dict[str, str]:
    env = dict(os.environ)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(domain),
               PYTHONUNBUFFERED="1")
    env.pop("ROS_STATIC_PEERS", None)
    paths = [str(REPO), str(REPO / "test"), env.get("PYTHONPATH", "")]
    env["PYTHONPATH"] = os.pathsep.join(p for p in paths if p)
    return env


def _say(key: str, value: Any) -> None:
    text = f"{value:.3f}" if isinstance(value, float) else str(value)
    print(f"[ros_stack] {key:44s} {text}", flush=True)


def landing_figures(controller: str = "dt", scenario: str = "", timeout: float = 1800.0,
                    prefix: str = "ros_landing") -> dict[str, Any]:
    """One run_landing in lock-step; its figures under ``prefix``_* (see the docstring)."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--output-dir", tmp,
               "--run-name", "bench", "--controller", controller, "--timeout", str(timeout),
               "--no-plot"]
        if scenario:
            cmd += ["--scenario", scenario]
        proc = subprocess.run(cmd, env=_env(_domain()), cwd=str(REPO), capture_output=True,
                              text=True, timeout=timeout + 120)
        path = Path(tmp) / "bench" / "summary.json"
        if not path.is_file():
            tail = (proc.stdout + proc.stderr).strip().splitlines()[-5:]
            return {f"{prefix}_error": f"run_landing exit {proc.returncode}: "
                                       + " | ".join(tail)}
        s = json.loads(path.read_text())
    loop = s.get("loop_wall_time_s")
    ticks = s.get("controller_cycles") or 0
    per_tick = loop / ticks * 1e3 if loop and ticks else math.nan
    mean = s.get("controller_cycle_ms_mean")
    out = {f"{prefix}_realtime_factor": s.get("realtime_factor"),
           f"{prefix}_controller": controller,
           f"{prefix}_touchdown": s.get("touchdown"),
           f"{prefix}_within_limits": s.get("within_limits"),
           f"{prefix}_sim_time_s": s.get("sim_time_s"),
           f"{prefix}_loop_wall_time_s": loop,
           f"{prefix}_wall_time_s": s.get("wall_time_s"),
           f"{prefix}_ms_per_tick": per_tick,
           f"{prefix}_controller_cycle_ms_mean": mean,
           f"{prefix}_controller_cycle_ms_p50": s.get("controller_cycle_ms_p50"),
           f"{prefix}_controller_cycle_ms_p99": s.get("controller_cycle_ms_p99"),
           f"{prefix}_stack_ms_per_tick": (per_tick - mean) if mean is not None else math.nan,
           f"{prefix}_messages_dropped": s.get("messages_dropped"),
           f"{prefix}_command_timeouts": (s.get("simulator_counts") or {}).get(
               "command_timeouts")}
    if s.get("exit_code") not in (0, None):
        out[f"{prefix}_message"] = s.get("message")
    return out


def stack_figures() -> dict[str, Any]:
    """The default landing with a trivial controller: the plumbing's cost per tick."""
    f = landing_figures("ros_test_controllers:descend", timeout=600.0, prefix="ros_stack_trivial")
    return {"ros_stack_ms_per_tick": f.get("ros_stack_trivial_ms_per_tick"),
            "ros_stack_realtime_factor": f.get("ros_stack_trivial_realtime_factor"),
            **({"ros_stack_error": f["ros_stack_trivial_error"]}
               if "ros_stack_trivial_error" in f else {})}


def recorder_figures(rate_hz: float = 1000.0, seconds: float = 30.0) -> dict[str, Any]:
    """The recorder node at ``rate_hz`` aggregate (two topics) for ``seconds``."""
    sys.path.insert(0, str(REPO / "test"))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    from nav_msgs.msg import Odometry
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from ros_helpers import in_process_ros, start_module, stop, wait_for
    from std_msgs.msg import String

    from airship_sim.bag import BagReader

    n = int(rate_hz * seconds / 2)
    domain = _domain(37)
    with tempfile.TemporaryDirectory() as tmp, in_process_ros(domain) as ros:
        node = ros.node("bench_publisher")
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        pubs = (node.create_publisher(Odometry, "/bench/odom", qos),
                node.create_publisher(String, "/bench/text", qos))
        proc = start_module("airship_sim.ros.recorder_node",
                            ["-p", f"output_dir:={tmp}", "-p", "run_name:=rec",
                             "-p", "discovery_period_s:=0.05"], domain)
        try:
            if not wait_for(lambda: all(p.get_subscription_count() > 0 for p in pubs), 30.0):
                raise RuntimeError("the recorder did not subscribe within 30 s")
            period = 2.0 / rate_hz
            t0 = time.monotonic()
            for i in range(n):
                m = Odometry()
                m.header.stamp.sec, m.header.stamp.nanosec = divmod(i * int(period * 1e9),
                                                                    10**9)
                m.pose.pose.position.x = float(i)
                pubs[0].publish(m)
                pubs[1].publish(String(data=str(i)))
                delay = t0 + (i + 1) * period - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            sent_s = time.monotonic() - t0
            for p in pubs:
                p.wait_for_all_acked(Duration(seconds=10.0))
        finally:
            code, _out, err = stop(proc, 60.0)
        if code != 0:
            raise RuntimeError(f"recorder exit {code}: {err[-500:]}")
        reader = BagReader(Path(tmp) / "rec")
        written = sum(reader.topics[t].message_count for t in ("/bench/odom", "/bench/text"))
        custom = reader.metadata["custom_data"]
        dropped = int(custom["messages_dropped"])
        backlog = int(custom.get("max_writer_backlog", 0))
    return {"recorder_messages_sent": 2 * n, "recorder_messages_recorded": written,
            "recorder_messages_dropped": dropped + (2 * n - written),
            "recorder_rate_hz": 2 * n / sent_s, "recorder_seconds": sent_s,
            "recorder_max_writer_backlog": backlog}


def bench_ros_stack(controller: str | None = None, recorder: bool = True,
                    timeout: float | None = None) -> dict[str, Any]:
    """Figures of the ROS stack (see the module docstring); each printed as it comes.
    ``timeout``: wall-clock limit of the main landing [s] (ROS_BENCH_TIMEOUT_S, else 1800)."""
    ctl = controller or os.environ.get("ROS_BENCH_CONTROLLER", "dt")
    limit = timeout or float(os.environ.get("ROS_BENCH_TIMEOUT_S", "1800"))
    out: dict[str, Any] = {}

    def add(part: str, fn: Any, *args: Any, **kw: Any) -> None:
        t0 = time.monotonic()
        figures = fn(*args, **kw)
        for k, v in figures.items():
            _say(k, v)
        print(f"[ros_stack] ({part}: {time.monotonic() - t0:.1f} s)", flush=True)
        out.update(figures)

    add("trivial controller", stack_figures)
    add(f"{ctl} landing", landing_figures, ctl, timeout=limit)
    if ctl != "baseline" and importlib.util.find_spec(
            "airship_dt_control.synthesis.baseline") is not None:
        add("baseline landing", landing_figures, "baseline", timeout=600.0,
            prefix="ros_landing_baseline")
    if recorder:
        add("recorder", recorder_figures)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.ros_stack", description=__doc__)
    ap.add_argument("--controller", default=None, help="landing controller (default dt)")
    ap.add_argument("--skip-recorder", action="store_true", help="no 30 s recorder run")
    ap.add_argument("--timeout", type=float, default=None,
                    help="wall-clock limit of the main landing [s] (default 1800)")
    a = ap.parse_args(argv)
    figures = bench_ros_stack(a.controller, recorder=not a.skip_recorder, timeout=a.timeout)
    print(json.dumps(figures, sort_keys=True, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
