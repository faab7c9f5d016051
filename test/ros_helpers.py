"""Helpers for tests on real topics: per-test domains, localhost-only env, in-process ROS.

ROS traffic stays on this machine: every process gets ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
and a ROS_DOMAIN_ID of the test's own (derived from the pid, in 20-99).
"""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
_counter = itertools.count()


def domain_id() -> int:
    """A ROS domain id in 20..99 for one test (pid-derived, different for each call)."""
    return 20 + (os.getpid() * 7 + next(_counter) * 13) % 80


def ros_env(domain: int) -> dict[str, str]:
    """The environment of a ROS subprocess: localhost discovery on ``domain``."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(domain)
    env.pop("ROS_STATIC_PEERS", None)
    env["PYTHONUNBUFFERED"] = "1"
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def start_module(module: str, ros_args: Sequence[str], domain: int,
                 cwd: Path | None = None) -> subprocess.Popen[str]:
    """Start ``python -m module --ros-args ...`` on ``domain`` (stdout/stderr captured)."""
    cmd = [sys.executable, "-m", module, "--ros-args", *ros_args]
    return subprocess.Popen(cmd, env=ros_env(domain), cwd=str(cwd or REPO), text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def wait_for(predicate: Callable[[], bool], timeout: float, period: float = 0.02) -> bool:
    """Poll ``predicate`` until true or ``timeout`` seconds passed; return its last value."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(period)
    return predicate()


class InProcessRos:
    """A fresh rclpy Context on ``domain`` with a MultiThreadedExecutor in a daemon thread."""

    def __init__(self, domain: int) -> None:
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import MultiThreadedExecutor

        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.executor = MultiThreadedExecutor(context=self.context)
        self.nodes: list[Any] = []
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        from rclpy.executors import ExternalShutdownException

        try:
            while self.context.ok():
                self.executor.spin_once(timeout_sec=0.05)
        except (ExternalShutdownException, RuntimeError):
            pass

    def node(self, name: str) -> Any:
        from rclpy.node import Node

        n = Node(name, context=self.context)
        self.executor.add_node(n)
        self.nodes.append(n)
        return n

    def shutdown(self) -> None:
        import rclpy

        for n in self.nodes:
            self.executor.remove_node(n)
            n.destroy_node()
        rclpy.try_shutdown(context=self.context)
        self._thread.join(timeout=5.0)
        self.executor.shutdown()


@contextmanager
def in_process_ros(domain: int) -> Iterator[InProcessRos]:
    ros = InProcessRos(domain)
    try:
        yield ros
    finally:
        ros.shutdown()


def stop(proc: subprocess.Popen[str], timeout: float = 20.0) -> tuple[int, str, str]:
    """SIGINT ``proc``; return (exit code, stdout, stderr). Kills it if it does not stop."""
    import signal

    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        return -9, out, err
    return proc.returncode, out, err
