"""Tiny controllers for testing the ROS plumbing independently of the synthesis library.

Loaded by the controller node as ``-p controller:=ros_test_controllers:<factory>`` (test/ on
PYTHONPATH). Each is an :class:`airship_sim.control.LandingController`: called as
``controller(t, state, info) -> Command``, one report per call.
"""

from __future__ import annotations

import math
import os
import signal
from typing import Any

import numpy as np

from airship_sim.control import Command, ControlInfo, CycleMode, CycleReport, LandingController
from airship_sim.dynamics import STATE_NAMES

IDX = {n: i for i, n in enumerate(STATE_NAMES)}
#: the planned landing time [s] of :func:`beyond` (not the scenario's)
BEYOND_PLANNED_LANDING_TIME = 123.25


class Fixed:
    """A fixed command for ever; a report (mode OK) per call; no predicted path.
    ``planned_landing_time`` [s]: the scenario's T unless given."""

    def __init__(self, scenario: Any, command: Command,
                 planned_landing_time: float | None = None) -> None:
        self.command = command
        self._planned = (float(scenario.landing.landing_time) if planned_landing_time is None
                         else planned_landing_time)
        self.reports: list[CycleReport] = []
        self.last_report: CycleReport | None = None

    def __call__(self, t: float, state: Any, info: ControlInfo) -> Command:
        self.last_report = CycleReport(time=t, mode=CycleMode.OK, time_to_go=info.time_to_go,
                                       landing_time=self._planned)
        self.reports.append(self.last_report)
        return self.command

    @property
    def planned_landing_time(self) -> float:
        return self._planned

    def predicted_path(self, t: float, state: Any) -> np.ndarray:
        return np.zeros((0, 3))


def hold(scenario: Any) -> Fixed:
    """The initial actuator settings, for ever."""
    ini = scenario.initial
    return Fixed(scenario, Command(ini.side_swivel, ini.side_lever, ini.rear_swivel,
                                   ini.rear_lever, 0.0))


def descend(scenario: Any) -> Fixed:
    """Side pair at its initial swivel, lever 0.2: a heavy ship sinks and touches down (on
    the short landing at t ~ 31 s, outside the touchdown limits: for plumbing tests only)."""
    ini = scenario.initial
    return Fixed(scenario, Command(ini.side_swivel, 0.2, 0.0, 0.0, 0.0))


def beyond(scenario: Any) -> Fixed:
    """:func:`descend` with the side swivel commanded 30 deg beyond its upper end (it runs
    there at the rate limit and stays) and the elevator at its limit: every command
    exceeds the limits; planned landing time :data:`BEYOND_PLANNED_LANDING_TIME`."""
    lim = scenario.actuator_limits
    return Fixed(scenario, Command(lim.side_swivel_max + math.radians(30.0), 0.2, 0.0, 0.0,
                                   lim.elevator),
                 planned_landing_time=BEYOND_PLANNED_LANDING_TIME)


class Killable:
    """``inner`` as it stands; in a process whose environment has
    ``AIRSHIP_TEST_KILL_AT_S=t`` the process kills itself (SIGKILL, no clean-up) when asked
    for the command at sim time t: a controller crash at an exact tick, for lock-step
    tests."""

    def __init__(self, inner: LandingController, scenario: Any) -> None:
        self.inner = inner
        self.kill_at = float(os.environ.get("AIRSHIP_TEST_KILL_AT_S", "nan"))

    @property
    def reports(self) -> list[CycleReport]:
        return self.inner.reports

    @property
    def last_report(self) -> CycleReport | None:
        return self.inner.last_report

    def __call__(self, t: float, state: Any, info: ControlInfo) -> Command:
        if math.isfinite(self.kill_at) and t >= self.kill_at - 1e-9:
            os.kill(os.getpid(), signal.SIGKILL)
        return self.inner(t, state, info)

    @property
    def planned_landing_time(self) -> float:
        return self.inner.planned_landing_time

    def predicted_path(self, t: float, state: Any) -> np.ndarray:
        return self.inner.predicted_path(t, state)


def baseline_killable(scenario: Any) -> Killable:
    """The baseline controller, killed at AIRSHIP_TEST_KILL_AT_S (see :class:`Killable`)."""
    from airship_dt_control.ros.controllers import build_controller

    return Killable(build_controller("baseline", scenario), scenario)


def descend_killable(scenario: Any) -> Killable:
    """:func:`descend`, killed at AIRSHIP_TEST_KILL_AT_S (see :class:`Killable`)."""
    return Killable(descend(scenario), scenario)
