"""The actuator limits and the planned landing time in a landing's summary.json, through
the stack (run_landing, lock-step, a domain of the test's own with localhost discovery).

The test controller ``ros_test_controllers:beyond`` commands the side swivel 30 deg beyond
its upper end and the elevator at its limit on the short landing: every command it sends
exceeds the limits (counted by the simulator before its clamp), the swivel runs to its end
at the rate limit and stays there, the elevator is saturated throughout; its planned
landing time is not the scenario's. Lock-step makes the run the offline loop's, so the
summary's figures are the offline simulator's.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from ros_helpers import REPO, domain_id, ros_env

pytestmark = pytest.mark.ros

SCENARIO = "scenarios/short_landing.yaml"
TEST_DIR = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def summary(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    tmp = tmp_path_factory.mktemp("limits")
    env = ros_env(domain_id())
    env["PYTHONPATH"] = f"{REPO}:{TEST_DIR}"
    proc = subprocess.run(
        [sys.executable, "-m", "airship_dt_control.ros.run_landing", "--scenario", SCENARIO,
         "--controller", "ros_test_controllers:beyond", "--output-dir", str(tmp),
         "--run-name", "land", "--timeout", "120", "--command-timeout", "0", "--no-plot"],
        env=env, cwd=str(REPO), capture_output=True, text=True, timeout=180)
    path = tmp / "land" / "summary.json"
    assert path.is_file(), proc.stdout + proc.stderr
    s: dict[str, Any] = json.loads(path.read_text())
    assert s["touchdown"] and s["exit_codes"]["simulator"] == 0, s
    return s


def _offline() -> Any:
    """The offline loop tick by tick as the simulator node runs it."""
    import ros_test_controllers as rtc

    from airship_sim.ros.simulator_node import resolve_scenario
    from airship_sim.scenario import load_scenario
    from airship_sim.simulation import AirshipSimulator

    sc = load_scenario(resolve_scenario(SCENARIO))
    sim = AirshipSimulator(sc)
    step = sim.reset()
    ctl = rtc.beyond(sc)
    k = 0
    while step.outcome == "running":
        cmd = ctl(sim.time, sim.state.copy(), sim.control_info())
        k += 1
        step = sim.advance(k / sc.control_rate_hz, cmd)
    return sim, k


def test_commands_beyond_the_limits_are_counted_and_the_time_at_them_reported(
        summary: dict[str, Any]) -> None:
    sim, commands = _offline()
    s = summary
    assert s["simulator_counts"]["command_timeouts"] == 0
    assert s["actuator_limits_exceeded"] == commands == sim.limits_exceeded
    assert s["actuator_limits_exceeded"] == s["simulator_counts"]["commands_clamped"]
    want = sim.limit_durations
    sat = s["saturated_time_s"]
    assert set(sat) == {"side_swivel", "side_lever", "rear_lever", "elevator"}
    for k, v in want.saturated().items():
        assert sat[k] == pytest.approx(v, abs=1e-9), k
    assert sat["elevator"] == pytest.approx(s["landing_time_s"], abs=1e-9)
    assert sat["side_lever"] == sat["rear_lever"] == 0.0
    # 70 -> 120 deg: (50 - 2.5) / 5 s at the rate limit, then within 1e-6 rad of the end
    # tau ln(2.5 deg / 1e-6 rad) after that, to the touchdown
    arrival = 9.5 + 0.5 * math.log(math.radians(2.5) / 1e-6)
    assert sat["side_swivel"] == pytest.approx(s["landing_time_s"] - arrival, abs=1e-6)
    assert s["swivel_rate_limited_time_s"] == pytest.approx(9.5, abs=1e-9)


def test_the_planned_landing_time_is_the_controllers(summary: dict[str, Any]) -> None:
    import ros_test_controllers as rtc

    assert summary["landing_time_planned_s"] == rtc.BEYOND_PLANNED_LANDING_TIME
    assert summary["landing_time_planned_s"] != 30.0  # not the scenario's T
