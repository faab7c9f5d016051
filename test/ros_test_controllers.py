"""Tiny controllers for testing the ROS plumbing independently of the synthesis library.

Loaded by the controller node as ``-p controller:=ros_test_controllers:<factory>`` (test/ on
PYTHONPATH). Same interface as airship_sim.simulation: ``controller(t, state, info) ->
Command``.
"""

from __future__ import annotations

from typing import Any

from airship_sim.dynamics import STATE_NAMES
from airship_sim.simulation import Command

IDX = {n: i for i, n in enumerate(STATE_NAMES)}


def hold(scenario: Any) -> Any:
    """The initial actuator settings, for ever."""
    ini = scenario.initial

    def ctrl(t: float, x: Any, info: Any) -> Command:
        return Command(ini.side_swivel, ini.side_lever, ini.rear_swivel, ini.rear_lever, 0.0)

    return ctrl


def descend(scenario: Any) -> Any:
    """Side pair at its initial swivel, lever 0.2: a heavy ship sinks and touches down (on
    the short landing at t ~ 31 s, outside the touchdown limits: for plumbing tests only)."""
    ini = scenario.initial

    def ctrl(t: float, x: Any, info: Any) -> Command:
        return Command(ini.side_swivel, 0.2, 0.0, 0.0, 0.0)

    return ctrl


def _killed_at(inner: Any) -> Any:
    """``inner`` (offline interface); in a process whose environment has
    ``AIRSHIP_TEST_KILL_AT_S=t`` the process kills itself (SIGKILL, no clean-up) when asked for
    the command at sim time t: a controller crash at an exact tick, for lock-step tests."""
    import math
    import os
    import signal

    kill_at = float(os.environ.get("AIRSHIP_TEST_KILL_AT_S", "nan"))

    def ctrl(t: float, x: Any, info: Any) -> Any:
        if math.isfinite(kill_at) and t >= kill_at - 1e-9:
            os.kill(os.getpid(), signal.SIGKILL)
        return inner(t, x, info)

    return ctrl


def baseline_killable(scenario: Any) -> Any:
    """The baseline controller, killed at AIRSHIP_TEST_KILL_AT_S (see :func:`_killed_at`)."""
    from airship_dt_control.ros.controllers import build_controller

    return _killed_at(build_controller("baseline", scenario))


def descend_killable(scenario: Any) -> Any:
    """:func:`descend`, killed at AIRSHIP_TEST_KILL_AT_S (see :func:`_killed_at`)."""
    return _killed_at(descend(scenario))
