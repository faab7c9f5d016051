"""The whole stack as real processes on a domain of the test's own (localhost discovery).

The plumbing is tested with a test controller (test/ros_test_controllers.py: a constant
descent command) on the short landing, so it does not depend on the synthesis library's speed
or tuning; it touches down, outside the touchdown limits (run_landing exits 1 for that). A
landing within the limits, and a controller killed and restarted mid-landing, are in
test_ros_landing.py (the baseline controller).
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from ros_helpers import REPO, domain_id, ros_env, stop, wait_for

pytestmark = pytest.mark.ros

SCENARIO = "scenarios/short_landing.yaml"
CONTROLLER = "ros_test_controllers:descend"
TEST_DIR = Path(__file__).resolve().parent


def _env(domain: int) -> dict[str, str]:
    env = ros_env(domain)
    env["PYTHONPATH"] = f"{REPO}:{TEST_DIR}"
    return env


def _run_landing(tmp: Path, name: str, *extra: str) -> tuple[int, dict[str, Any], str]:
    proc = subprocess.run(
        [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--scenario", SCENARIO,
         "--controller", CONTROLLER, "--output-dir", str(tmp), "--run-name", name,
         "--timeout", "120", *extra],
        env=_env(domain_id()), cwd=str(REPO), capture_output=True, text=True, timeout=180)
    summary_path = tmp / name / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    return proc.returncode, summary, proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def landing(tmp_path_factory: pytest.TempPathFactory) -> tuple[int, dict[str, Any], Path]:
    tmp = tmp_path_factory.mktemp("stack")
    code, summary, out = _run_landing(tmp, "land")
    assert summary, out
    return code, summary, tmp / "land"


def test_landing_touches_down_and_every_node_exits_cleanly(landing: Any) -> None:
    code, s, _ = landing
    assert s["touchdown"], s
    assert code == 1 and s["violations"]          # the test controller lands out of limits
    assert s["exit_codes"] == {"simulator": 0, "controller": 0, "recorder": 0}
    assert s["actuator_limits_exceeded"] == 0
    assert s["saturated_time_s"] == {"side_swivel": 0.0, "side_lever": 0.0,
                                     "rear_lever": 0.0, "elevator": 0.0}
    assert s["swivel_rate_limited_time_s"] == 0.0
    assert s["landing_time_planned_s"] == 30.0    # the scenario's T (the test controller's)
    assert s["clock_monotonic"]
    assert s["messages_dropped"] == 0
    assert 25.0 < s["landing_time_s"] < 40.0


def test_bag_counts_and_readers(landing: Any) -> None:
    _, s, bag = landing
    counts = s["topic_counts"]
    ticks = counts["/airship/odom"]
    assert ticks > 250
    for t in ("/clock", "/airship/actuators", "/airship/wind", "/airship/gust"):
        assert counts[t] == ticks, t
    assert counts["/airship/sim_diagnostics"] == ticks - 1     # one per advanced tick
    assert counts["/airship/actuator_cmd"] >= ticks - 1
    assert counts["/controller/diagnostics"] >= ticks - 1
    assert counts["/airship/events"] == 1
    assert sum(counts.values()) == s["messages_recorded"]
    from mcap.reader import make_reader
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    seen: dict[str, int] = {}
    with Reader(bag) as rb:
        for conn, _, raw in rb.messages():
            store.deserialize_cdr(raw, conn.msgtype)
            seen[conn.topic] = seen.get(conn.topic, 0) + 1
    assert seen == {t: c for t, c in counts.items() if c}
    with open(next(bag.glob("*.mcap")), "rb") as f:
        n = sum(1 for _ in make_reader(f).iter_messages())
    assert n == s["messages_recorded"]
    assert (bag / "trajectory.png").is_file() and (bag / "actuators.png").is_file()


def test_replay_check_reproduces_the_recorded_commands(landing: Any) -> None:
    _, _, bag = landing
    proc = subprocess.run([sys.executable, "-m", "airship_dt_control.ros.replay_check",
                           str(bag), "--tolerance", "0"], env=_env(domain_id()),
                          cwd=str(REPO), capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "OK" in proc.stdout


def test_reference_bag_replays() -> None:
    """Every cycle of each reference bag (recorded on some other machine) within the
    tolerance derived from the controller's own spread under last-bit perturbations."""
    import re

    from airship_sim.ros.simulator_node import resolve_scenario
    from airship_sim.scenario import load_scenario

    ref = REPO / "bags" / "reference"
    bags = sorted(p.parent for p in ref.glob("*/metadata.yaml"))
    if not bags:
        pytest.skip("no reference bag in bags/reference/")
    for bag in bags:
        proc = subprocess.run([sys.executable, "-m", "airship_dt_control.ros.replay_check",
                               str(bag)], env=_env(domain_id()),
                              cwd=str(REPO), capture_output=True, text=True, timeout=900)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        # the whole landing: a cycle for every control tick up to the touchdown
        summary = json.loads((bag / "summary.json").read_text())
        rate = load_scenario(resolve_scenario(summary["scenario_file"])).control_rate_hz
        found = re.search(r"(\d+) cycles, max", proc.stdout)
        assert found, proc.stdout
        compared = int(found.group(1))
        assert compared >= int(summary["landing_time_s"] * rate), proc.stdout


def test_sigint_mid_run_gives_clean_exits(tmp_path: Path) -> None:
    """Simulator (real time), controller and recorder stopped by SIGINT mid-run: exit 0, no
    traceback, and the recorder's bag is closed and readable."""
    from airship_sim.bag import BagReader

    domain = domain_id()
    env = _env(domain)

    def start(module: str, *args: str) -> subprocess.Popen[str]:
        return subprocess.Popen([sys.executable, "-m", module, "--ros-args", *args], env=env,
                                cwd=str(REPO), text=True, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE)

    rec = start("airship_sim.ros.recorder_node", "-p", f"output_dir:={tmp_path}",
                "-p", "run_name:=sigint", "-p", "discovery_period_s:=0.05")
    ctl = start("airship_dt_control.ros.controller_node",
                "--params-file", str(REPO / "msg_configs/controller.yaml"),
                "-p", f"controller:={CONTROLLER}", "-p", f"scenario:={SCENARIO}")
    sim = start("airship_sim.ros.simulator_node",
                "--params-file", str(REPO / "msg_configs/simulator.yaml"),
                "-p", f"scenario:={SCENARIO}", "-p", "mode:=realtime",
                "-p", "wait_for:=['/airship/odom:2', '/airship/actuator_cmd:1']")
    procs = {"simulator": sim, "controller": ctl, "recorder": rec}
    try:
        assert wait_for(lambda: (tmp_path / "sigint").is_dir(), 30.0)
        time.sleep(6.0)
        for name, p in procs.items():
            assert p.poll() is None, f"{name} exited early: {p.communicate()}"
    finally:
        results = {name: stop(p, 30.0) for name, p in procs.items()}
    for name, (code, _out, err) in results.items():
        assert code == 0, f"{name}: {err}"
        assert "Traceback" not in err, f"{name}: {err}"
    reader = BagReader(tmp_path / "sigint")
    assert reader.topics["/airship/odom"].message_count > 5
    assert int(reader.metadata["custom_data"]["messages_dropped"]) == 0
