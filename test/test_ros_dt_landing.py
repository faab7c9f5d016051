"""The main job through the stack: the DT controller on the default landing, lock-step.

Simulator, controller and recorder run as separate processes (run_landing) on a domain of
the test's own with localhost discovery. The touchdown must meet the synthesis issue's
calm-air figures (sink at most 0.1 m/s, along-track error at most 1 m, pitch at most
2 deg, no actuator limit exceeded), and the landing through ROS must equal the offline
closed loop of the same controller (lock-step makes it deterministic; the frame
conversion at the ROS boundary rounds, so the two agree to the controller's own spread).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from typing import Any

import numpy as np
import pytest
from ros_helpers import REPO, domain_id, ros_env

pytestmark = [pytest.mark.ros]


@pytest.fixture(scope="module")
def landing(tmp_path_factory: pytest.TempPathFactory) -> tuple[int, dict[str, Any], str]:
    tmp = tmp_path_factory.mktemp("dt")
    env = ros_env(domain_id())
    env["PYTHONPATH"] = str(REPO)
    proc = subprocess.run(
        [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--controller", "dt",
         "--output-dir", str(tmp), "--run-name", "land", "--timeout", "600", "--no-plot"],
        env=env, cwd=str(REPO), capture_output=True, text=True, timeout=700)
    path = tmp / "land" / "summary.json"
    out = proc.stdout + proc.stderr
    assert path.is_file(), out
    return proc.returncode, json.loads(path.read_text()), out


def test_the_dt_controller_lands_the_default_scenario_within_the_issue_figures(
        landing: Any) -> None:
    code, s, out = landing
    assert code == 0, out
    assert s["touchdown"] and s["within_limits"], s
    assert s["touchdown_sink_rate_mps"] <= 0.1, s
    assert abs(s["touchdown_along_track_error_m"]) <= 1.0, s
    assert abs(s["touchdown_pitch_deg"]) <= 2.0, s
    assert s["actuator_limits_exceeded"] == 0
    assert s["clock_monotonic"] and s["messages_dropped"] == 0
    assert s["exit_codes"] == {"simulator": 0, "controller": 0, "recorder": 0}
    sim = s["simulator_counts"]
    assert sim["command_timeouts"] == 0 and sim["commands_ignored"] == 0, sim


def test_the_landing_through_ros_equals_the_offline_closed_loop(landing: Any) -> None:
    """The offline loop tick by tick as the simulator node runs it, with the node's
    controller factory: the same touchdown. Not to the bit: the states cross the ROS
    boundary through the REP-103 frame conversion, which rounds (the pitch travels as a
    quaternion), and the solver's
    iterations end elsewhere within their tolerance for last-bit changes of the state
    (``replay_check`` measures that spread at about 1e-7 in the commands). The touchdown
    figures agree to a fraction of a millimetre per second and a millimetre; the
    touchdown time, at the end of a descent at 0.08 m/s, to a tenth of a second."""
    from airship_dt_control.ros.controllers import build_controller
    from airship_sim.scenario import load_scenario
    from airship_sim.simulation import AirshipSimulator

    _, s, _ = landing
    sc = load_scenario()
    sim = AirshipSimulator(sc)
    step = sim.reset()
    ctl = build_controller("dt", sc)
    k = 0
    while step.outcome == "running":
        cmd = ctl(sim.time, sim.state.copy(), sim.control_info())
        k += 1
        step = sim.advance(k / sc.control_rate_hz, cmd)
    assert step.outcome == "touchdown"
    td = sim.touchdown_report(step.state, step.t)
    assert s["landing_time_s"] == pytest.approx(td.time, abs=0.1)
    assert s["touchdown_sink_rate_mps"] == pytest.approx(float(td.sink_rate), abs=1e-4)
    assert s["touchdown_along_track_error_m"] == pytest.approx(
        float(td.along_track_error), abs=1e-3)
    assert math.isfinite(s["controller_cycle_ms_p50"])
    assert np.isfinite(s["controller_cycle_ms_p99"])
