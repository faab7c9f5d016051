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
