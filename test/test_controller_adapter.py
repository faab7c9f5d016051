"""The controller node's plumbing without ROS processes: build_controller, the adapter
that runs one LandingController cycle (report values, mode, planned landing time,
predicted path every n-th cycle) and the diagnostic level of a mode."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
import ros_test_controllers as rtc

from airship_dt_control.ros.controllers import (
    ControllerAdapter,
    build_controller,
    control_info,
    mode_level,
)
from airship_sim.control import (
    NOMINAL_MODES,
    Command,
    ControlInfo,
    CycleMode,
    CycleReport,
    LandingController,
    SolveStatus,
)
from airship_sim.ros.messages import OK, WARN, ActuatorCommand
from airship_sim.scenario import load_scenario, scenario_dir

SC = load_scenario(scenario_dir() / "short_landing.yaml")
X0 = np.zeros(10)


def _info(t: float = 0.0) -> ControlInfo:
    return control_info(SC, t, 0, False, 0.0, 0.0)


class Planner:
    """A LandingController that reports a solve on every ``solve_every``-th call."""

    def __init__(self, planned: float = 140.5, solve_every: int = 2,
                 path_fails: bool = False) -> None:
        self.reports: list[CycleReport] = []
        self.last_report: CycleReport | None = None
        self.calls = 0
        self.path_calls = 0
        self.solve_every = solve_every
        self.path_fails = path_fails
        self._planned = planned

    def __call__(self, t: float, state: Any, info: ControlInfo) -> Command:
        if self.calls % self.solve_every == 0:
            self.last_report = CycleReport(time=t, mode=CycleMode.SOLVED,
                                           status=SolveStatus.CONVERGED, iterations=3,
                                           constraint_norm=1e-9, landing_time=self._planned,
                                           program=np.ones(4))
            self.reports.append(self.last_report)
        self.calls += 1
        return Command(1.0, 0.5, 0.0, -0.25, 0.1)

    @property
    def planned_landing_time(self) -> float:
        return self._planned

    def predicted_path(self, t: float, state: Any) -> np.ndarray:
        self.path_calls += 1
        if self.path_fails:
            raise RuntimeError("no plan")
        return np.array([[t, 0.0, 50.0], [t + 1.0, 10.0, 49.0]])


def test_build_controller_takes_the_factory_kinds_and_module_factories() -> None:
    from airship_dt_control.synthesis.baseline import BaselineController

    assert isinstance(build_controller("baseline", SC), BaselineController)
    ctl = build_controller("ros_test_controllers:hold", SC)
    assert isinstance(ctl, rtc.Fixed)
    for bad in ("nope", "ros_test_controllers:no_such_factory", "no_such_module:f"):
        with pytest.raises(ValueError, match="controller"):
            build_controller(bad, SC)


def test_the_test_controllers_satisfy_the_contract() -> None:
    for name in ("hold", "descend", "beyond", "descend_killable"):
        ctl = getattr(rtc, name)(SC)
        assert isinstance(ctl, LandingController), name
        cmd = ctl(0.0, X0, _info())
        assert isinstance(cmd, Command)
        assert ctl.last_report is ctl.reports[-1] and len(ctl.reports) == 1
        assert math.isfinite(ctl.planned_landing_time)
        assert ctl.predicted_path(0.0, X0).shape == (0, 3)
    assert rtc.beyond(SC).planned_landing_time == rtc.BEYOND_PLANNED_LANDING_TIME
    assert rtc.hold(SC).planned_landing_time == SC.landing.landing_time


def test_the_adapter_reports_a_fresh_report_and_else_the_program() -> None:
    ctl = Planner(solve_every=2)
    adapter = ControllerAdapter(ctl, path_every=3)
    res = [adapter(0.1 * k, X0, _info(0.1 * k)) for k in range(7)]
    assert res[0].command == ActuatorCommand(1.0, 0.5, 0.0, -0.25, 0.1)
    v = res[0].values
    assert res[0].mode == "SOLVED" and v["mode"] == "SOLVED"
    assert type(v["mode"]) is str and v["status"] == "CONVERGED"  # plain text, not enums
    assert v["iterations"] == 3 and v["constraint_norm"] == 1e-9
    assert v["optimality_norm"] == "nan" and "program" not in v
    assert [r.mode for r in res] == ["SOLVED", "PROGRAM"] * 3 + ["SOLVED"]
    assert res[1].values["mode"] == CycleMode.PROGRAM
    assert all(r.values["landing_time_planned"] == 140.5 for r in res)
    assert all(r.values["time_to_go"] == pytest.approx(SC.landing.landing_time - 0.1 * k)
               for k, r in enumerate(res) if r.mode == "PROGRAM")
    # the path on cycles 1, 4, 7 only
    assert ctl.path_calls == 3
    assert [r.path is not None for r in res] == [True, False, False, True, False, False, True]
    np.testing.assert_array_equal(res[3].path[0], [0.30000000000000004, 0.0, 50.0])
    assert all(r.cycle_ms >= 0.0 for r in res)


def test_a_path_that_cannot_be_predicted_does_not_fail_the_cycle() -> None:
    adapter = ControllerAdapter(Planner(path_fails=True), path_every=1)
    res = adapter(0.0, X0, _info())
    assert res.path is None and res.values["path_error"] == "RuntimeError: no plan"
    assert res.command.lever_side_cmd == 0.5
    never = Planner()
    ControllerAdapter(never, path_every=0)(0.0, X0, _info())
    assert never.path_calls == 0


def test_a_planned_landing_time_that_is_not_finite_falls_back_to_the_scenario() -> None:
    nan_plan = ControllerAdapter(Planner(planned=math.nan), path_every=0)
    assert nan_plan(0.0, X0, _info()).values["landing_time_planned"] == \
        SC.landing.landing_time


def test_nominal_modes_are_ok_and_every_other_a_warning() -> None:
    for mode in CycleMode:
        assert mode_level(mode) == (OK if mode in NOMINAL_MODES else WARN), mode
        assert mode_level(str(mode.value)) == mode_level(mode)
    for mode in ("SOLVED", "PROGRAM", "APPROACH", "HOVER", "FINAL_DESCENT", "OK"):
        assert mode_level(mode) == OK, mode
    for mode in ("NOT_CONVERGED", "HOLD", "FORCED_FAILURE", "SOMETHING_NEW"):
        assert mode_level(mode) == WARN, mode
