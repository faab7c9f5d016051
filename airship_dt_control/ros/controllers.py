"""Controller plumbing shared by the controller node and the replay check (pure, no rclpy).

- :func:`build_controller`: ``"dt"`` and ``"baseline"``
  (:func:`airship_dt_control.synthesis.factory.make_controller`, kinds
  :data:`~airship_dt_control.synthesis.factory.KINDS`), or ``"package.module:factory"``
  (any factory ``f(scenario) -> LandingController``; tests use this for their own
  controllers).
- :class:`ControllerAdapter`: one control cycle of a
  :class:`airship_sim.control.LandingController`, called as ``controller(t, state, info)``,
  so that a node runs the very control law of the offline loop. The controller's
  ``last_report`` gives the cycle's report values (diagnostics) when the call made a new
  one; otherwise the cycle's mode is :attr:`~airship_sim.control.CycleMode.PROGRAM` (the
  current program flown without a solve). ``predicted_path(t, state)`` every n-th cycle;
  ``planned_landing_time`` [s] every cycle (``landing_time_planned``).
- :func:`control_info`: the :class:`airship_sim.control.ControlInfo` a controller sees,
  rebuilt from what is on the topics (tick, ballast-drop event, wind).
"""

from __future__ import annotations

import importlib
import math
import time
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, is_dataclass
from enum import Enum
from typing import Any

import numpy as np
from numpy.typing import NDArray

from airship_sim.control import NOMINAL_MODES, Command, ControlInfo, CycleMode, LandingController
from airship_sim.ros.messages import OK, WARN, ActuatorCommand
from airship_sim.scenario import Scenario
from airship_sim.vehicle import MassProperties, drop_tank

__all__ = ["ControllerAdapter", "CycleResult", "actuator_command", "build_controller",
           "control_info", "mode_level"]

FloatArray = NDArray[np.float64]


def build_controller(kind: str, scenario: Scenario) -> LandingController:
    """The controller ``kind`` (see the module docstring) for ``scenario``; ValueError if
    the kind is unknown or its factory cannot be imported."""
    from airship_dt_control.synthesis.factory import KINDS, make_controller

    if kind in KINDS:
        controller: LandingController = make_controller(kind, scenario)
        return controller
    if ":" in kind:
        modname, _, attr = kind.partition(":")
        try:
            factory = getattr(importlib.import_module(modname), attr)
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"controller {kind!r}: {exc}") from None
        made: LandingController = factory(scenario)
        return made
    raise ValueError(f"controller {kind!r}: expected one of {', '.join(KINDS)} or "
                     f"package.module:factory")


def mode_level(mode: str) -> int:
    """The diagnostic level (:data:`airship_sim.ros.messages.OK` or ``WARN``) of a cycle's
    mode: OK for :data:`airship_sim.control.NOMINAL_MODES`, WARN for any other."""
    return OK if mode in NOMINAL_MODES else WARN


def control_info(scenario: Scenario, t: float, tick: int, ballast_dropped: bool,
                 wind_u: float, wind_w: float) -> ControlInfo:
    """The ControlInfo at time t [s]: mass properties of the loading (after the scenario's
    ballast drop when it has happened), wind (earth axes, m/s) as the simulator published it."""
    mass = MassProperties.from_config(scenario.vehicle).with_heaviness(
        scenario.initial.static_heaviness)
    bd = scenario.ballast_drop
    dropped = ballast_dropped if bd is not None else True
    if bd is not None and ballast_dropped:
        tank = getattr(scenario.vehicle.ballast, bd.tank)
        mass = drop_tank(mass, tank, bd.mass / tank.mass)
    return ControlInfo(scenario=scenario, tick=tick,
                       time_to_go=scenario.landing.landing_time - t, mass=mass,
                       ballast_dropped=dropped, wind_u=wind_u, wind_w=wind_w)


def actuator_command(cmd: Command) -> ActuatorCommand:
    """A controller's :class:`~airship_sim.control.Command` as the ROS command entries."""
    return ActuatorCommand(mu_side_cmd=float(cmd.side_swivel),
                           lever_side_cmd=float(cmd.side_lever),
                           mu_rear_cmd=float(cmd.rear_swivel),
                           lever_rear_cmd=float(cmd.rear_lever),
                           elevator=float(cmd.elevator))


@dataclass
class CycleResult:
    """One control cycle: the command, report values (for diagnostics), mode, the wall time
    of the call [ms], and the predicted path rows (t [s], x_e [m], altitude [m]) or None."""

    command: ActuatorCommand
    values: dict[str, Any] = field(default_factory=dict)
    mode: str = CycleMode.OK.value
    cycle_ms: float = 0.0
    path: FloatArray | None = None


def _report_values(report: Any) -> dict[str, Any]:
    """The scalar fields of a cycle report (a dataclass such as
    :class:`~airship_sim.control.CycleReport`, or a mapping); enums as their values."""
    if is_dataclass(report) and not isinstance(report, type):
        items = {f.name: getattr(report, f.name) for f in fields(report)}
    elif isinstance(report, Mapping):
        items = dict(report)
    else:
        items = dict(vars(report))
    out: dict[str, Any] = {}
    for k, v in items.items():
        if isinstance(v, Enum):
            v = v.value
        if isinstance(v, (np.floating, np.integer)):
            v = v.item()
        if isinstance(v, (int, float, str, bool)):
            out[k] = v
    return out


class ControllerAdapter:
    """Runs one cycle of a :class:`~airship_sim.control.LandingController` (see the module
    docstring).

    ``path_every``: ask ``predicted_path`` every n-th cycle (it costs a propagation; 0:
    never). A path that cannot be predicted is no failure of the cycle: the path is None
    and ``path_error`` in the values says why.
    """

    def __init__(self, controller: LandingController, *, path_every: int = 10) -> None:
        if not callable(controller):
            raise ValueError(f"controller {controller!r} is not callable")
        self.controller = controller
        self.path_every = max(int(path_every), 0)
        self.cycles = 0
        self._last_report: Any = None

    def __call__(self, t: float, state: Any, info: ControlInfo) -> CycleResult:
        c = self.controller
        x = np.asarray(state, dtype=float)
        self.cycles += 1
        t0 = time.perf_counter()
        cmd = c(t, x, info)
        cycle_ms = (time.perf_counter() - t0) * 1e3
        report = c.last_report
        fresh = report is not None and report is not self._last_report
        self._last_report = report
        values: dict[str, Any] = (_report_values(report) if fresh
                                  else {"mode": CycleMode.PROGRAM.value})
        mode = str(values.get("mode", CycleMode.OK.value))
        values["mode"] = mode
        values["landing_time_planned"] = self.planned_landing_time(info)
        path: FloatArray | None = None
        if self.path_every and (self.cycles - 1) % self.path_every == 0:
            try:
                path = np.asarray(c.predicted_path(t, x), dtype=float)
            except Exception as exc:  # the path is for display: the cycle stands without it
                values["path_error"] = f"{type(exc).__name__}: {exc}"
            if path is not None and len(path) == 0:
                path = None
        values.setdefault("time_to_go", info.time_to_go)
        values = {k: (v if not (isinstance(v, float) and math.isnan(v)) else "nan")
                  for k, v in values.items()}
        return CycleResult(actuator_command(cmd), values, mode, cycle_ms, path)

    def planned_landing_time(self, info: ControlInfo) -> float:
        """The controller's ``planned_landing_time`` [s] (the contract's property); the
        scenario's landing time T when it is not finite."""
        planned = float(self.controller.planned_landing_time)
        return planned if math.isfinite(planned) else float(
            info.scenario.landing.landing_time)
