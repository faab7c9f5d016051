"""A real landing through the stack: the baseline controller on the short landing, lock-step.

Simulator, controller and recorder run as separate processes (run_landing, or started here)
on a domain of the test's own with localhost discovery. Lock-step makes the run deterministic,
so the landing through ROS must equal the offline closed loop (airship_sim.simulation) of the
same controller, also when the controller is killed mid-landing and restarted.
"""

from __future__ import annotations

import importlib.util
import itertools
import json
import math
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from ros_helpers import REPO, domain_id, ros_env, stop, wait_for

HAVE_BASELINE = importlib.util.find_spec("airship_dt_control.synthesis.baseline") is not None
pytestmark = [pytest.mark.ros,
              pytest.mark.skipif(not HAVE_BASELINE,
                                 reason="airship_dt_control.synthesis.baseline not present")]

SCENARIO = "scenarios/short_landing.yaml"
TEST_DIR = Path(__file__).resolve().parent
KILL_AT_S = 35.0  # the killed controller dies when asked for this tick's command


def _env(domain: int, **extra: str) -> dict[str, str]:
    env = ros_env(domain)
    env["PYTHONPATH"] = f"{REPO}:{TEST_DIR}"
    env.update(extra)
    return env


def _scenario() -> Any:
    from airship_sim.ros.simulator_node import resolve_scenario
    from airship_sim.scenario import load_scenario

    return load_scenario(resolve_scenario(SCENARIO))


def offline_touchdown(restart_tick: int | None = None) -> Any:
    """The offline closed loop, tick by tick as the simulator node runs it; a fresh baseline
    controller from ``restart_tick`` on when given. The TouchdownReport (None: no touchdown)."""
    from airship_dt_control.ros.controllers import build_controller
    from airship_sim.simulation import AirshipSimulator

    sc = _scenario()
    sim = AirshipSimulator(sc)
    step = sim.reset()
    ctl = build_controller("baseline", sc)
    k = 0
    while step.outcome == "running":
        if k == restart_tick:
            ctl = build_controller("baseline", sc)
        cmd = ctl(sim.time, sim.state.copy(), sim.control_info())
        k += 1
        step = sim.advance(k / sc.control_rate_hz, cmd)
    return sim.touchdown_report(step.state, step.t) if step.outcome == "touchdown" else None


@pytest.fixture(scope="module")
def landing(tmp_path_factory: pytest.TempPathFactory) -> tuple[int, dict[str, Any], Path, str]:
    tmp = tmp_path_factory.mktemp("baseline")
    proc = subprocess.run(
        [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--scenario", SCENARIO,
         "--controller", "baseline", "--output-dir", str(tmp), "--run-name", "land",
         "--timeout", "150", "--command-timeout", "0", "--no-plot"],
        env=_env(domain_id()), cwd=str(REPO), capture_output=True, text=True, timeout=200)
    path = tmp / "land" / "summary.json"
    out = proc.stdout + proc.stderr
    assert path.is_file(), out
    return proc.returncode, json.loads(path.read_text()), tmp / "land", out


def test_lands_within_the_touchdown_limits(landing: Any) -> None:
    code, s, _, out = landing
    assert code == 0, out
    assert s["touchdown"] and s["within_limits"] and s["violations"] == [], s
    limits = _scenario().touchdown_limits
    assert abs(s["touchdown_sink_rate_mps"]) <= limits.max_sink_rate
    assert abs(s["touchdown_along_track_error_m"]) <= limits.max_along_track_error
    assert abs(s["touchdown_ground_speed_mps"]) <= limits.max_ground_speed
    assert abs(math.radians(s["touchdown_pitch_deg"])) <= limits.max_pitch
    assert s["exit_codes"] == {"simulator": 0, "controller": 0, "recorder": 0}
    assert s["actuator_limits_exceeded"] == 0
    assert s["clock_monotonic"]
    assert s["messages_dropped"] == 0
    sim = s["simulator_counts"]
    assert sim["command_timeouts"] == 0 and sim["stale_commands"] == 0, sim
    assert sim["commands_clamped"] == 0 and sim["commands_ignored"] == 0, sim


def test_landing_equals_the_offline_closed_loop(landing: Any) -> None:
    _, s, _, _ = landing
    ref = offline_touchdown()
    assert ref is not None and ref.within_limits
    assert s["landing_time_s"] == pytest.approx(ref.time, abs=1e-6)
    assert s["touchdown_along_track_error_m"] == pytest.approx(ref.along_track_error, abs=1e-6)
    assert s["touchdown_sink_rate_mps"] == pytest.approx(ref.sink_rate, abs=1e-6)


def test_bag_counts_clock_commands_and_readers(landing: Any) -> None:
    from mcap.reader import make_reader
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    from airship_sim.ros.messages import COMMAND_NAMES, CommandLimits

    _, s, bag, _ = landing
    counts = s["topic_counts"]
    ticks = counts["/airship/odom"]
    period_ns = int(round(1e9 / _scenario().control_rate_hz))
    assert ticks == math.ceil(s["landing_time_s"] * 1e9 / period_ns) + 1  # 0 .. touchdown
    for t in ("/clock", "/airship/actuators", "/airship/wind", "/airship/gust"):
        assert counts[t] == ticks, t
    assert counts["/airship/sim_diagnostics"] == ticks - 1
    # every tick answered once; the touchdown state (last) may be answered too
    assert counts["/airship/actuator_cmd"] in (ticks - 1, ticks)
    assert counts["/controller/diagnostics"] == counts["/airship/actuator_cmd"]
    assert counts["/airship/events"] == 1
    assert sum(counts.values()) == s["messages_recorded"]

    store = get_typestore(Stores.ROS2_JAZZY)
    limits = CommandLimits.from_scenario_limits(_scenario().actuator_limits)
    seen: dict[str, int] = {}
    clock: list[int] = []
    cmd_stamps: list[int] = []
    with Reader(bag) as rb:
        for conn, _, raw in rb.messages():
            msg = store.deserialize_cdr(raw, conn.msgtype)
            seen[conn.topic] = seen.get(conn.topic, 0) + 1
            if conn.topic == "/clock":
                clock.append(msg.clock.sec * 10**9 + msg.clock.nanosec)
            elif conn.topic == "/airship/actuator_cmd":
                cmd_stamps.append(msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec)
                values = dict(zip(msg.name, msg.position, strict=True))
                assert set(values) == set(COMMAND_NAMES)
                for name in COMMAND_NAMES:
                    lo, hi = limits.range_of(name)
                    assert lo - 1e-12 <= values[name] <= hi + 1e-12, (name, values[name])
    assert seen == {t: c for t, c in counts.items() if c}
    steps = [b - a for a, b in itertools.pairwise(clock)]
    assert all(d > 0 for d in steps), "/clock not increasing"
    assert all(d == period_ns for d in steps[:-1])  # the last: touchdown inside the tick
    assert clock[0] == 0 and clock[-1] == int(round(s["landing_time_s"] * 1e9))
    assert cmd_stamps[: ticks - 1] == [k * period_ns for k in range(ticks - 1)]
    with open(next(bag.glob("*.mcap")), "rb") as f:
        n = sum(1 for _ in make_reader(f).iter_messages())
    assert n == s["messages_recorded"]


def test_replay_check_reproduces_the_recorded_commands(landing: Any) -> None:
    _, _, bag, _ = landing
    proc = subprocess.run([sys.executable, "-m", "airship_dt_control.ros.replay_check",
                           str(bag), "--tolerance", "0"], env=_env(domain_id()),
                          cwd=str(REPO), capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "OK" in proc.stdout


def test_controller_killed_and_restarted_mid_landing_still_lands(tmp_path: Path) -> None:
    """Lock-step without a command timeout: the simulator waits at the tick where the
    controller died (re-publishing its state) until the restarted one answers, so the landing
    is that of the offline loop with a fresh controller from the same tick."""
    domain = domain_id()
    ctl_args = ["--ros-args", "--params-file", str(REPO / "msg_configs/controller.yaml"),
                "-p", "controller:=ros_test_controllers:baseline_killable",
                "-p", f"scenario:={SCENARIO}"]

    def controller(**env: str) -> subprocess.Popen[str]:
        return subprocess.Popen([sys.executable, "-m", "airship_dt_control.ros.controller_node",
                                 *ctl_args], env=_env(domain, **env), cwd=str(REPO),
                                text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)

    ctl = controller(AIRSHIP_TEST_KILL_AT_S=repr(KILL_AT_S))
    sim = subprocess.Popen(
        [sys.executable, "-m", "airship_sim.ros.simulator_node", "--ros-args", "--params-file",
         str(REPO / "msg_configs/simulator.yaml"), "-p", f"scenario:={SCENARIO}",
         "-p", "mode:=lockstep", "-p", "command_timeout_s:=0.0", "-p", "republish_s:=0.2",
         "-p", "wait_for:=['/airship/odom:1', '/airship/actuator_cmd:1']"],
        env=_env(domain), cwd=str(REPO), text=True, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE)
    restarted: subprocess.Popen[str] | None = None
    try:
        assert wait_for(lambda: ctl.poll() is not None, 90.0), "the controller did not die"
        assert ctl.returncode == -9, ctl.communicate()
        assert sim.poll() is None, "the simulator did not wait for the dead controller"
        restarted = controller()
        assert wait_for(lambda: sim.poll() is not None, 90.0), "no touchdown after restart"
        out, err = sim.communicate()
        code, _, err2 = stop(restarted)
    finally:
        for p in (sim, restarted):
            if p is not None and p.poll() is None:
                stop(p)
    assert sim.returncode == 0, err
    assert code == 0, err2
    assert "Traceback" not in err
    text = out + err
    m = re.search(r"touchdown at t = [0-9.]+ s: (\{.*\})", text)
    assert m, text[-2000:]
    figures = m.group(1)
    assert "'within_limits': True" in figures, figures
    t_td = float(re.search(r"'landing_time_s': ([0-9.e+-]+)", figures).group(1))
    counts = re.search(r"'command_timeouts': (\d+).*'state_republished': (\d+)", text)
    assert counts and counts.group(1) == "0" and int(counts.group(2)) >= 1, text[-800:]
    ref = offline_touchdown(restart_tick=int(round(KILL_AT_S * _scenario().control_rate_hz)))
    assert ref is not None and ref.within_limits
    assert t_td == pytest.approx(ref.time, abs=1e-6)
