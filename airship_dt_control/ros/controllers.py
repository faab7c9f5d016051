"""Controller plumbing shared by the controller node and the replay check (pure, no rclpy).

- :func:`build_controller`: ``"dt"`` (airship_dt_control.synthesis.DTLandingController),
  ``"baseline"`` (``airship_dt_control.synthesis.factory.make_controller("baseline", sc)``
  when that module exists, else airship_dt_control.synthesis.baseline's factory), or
  ``"package.module:factory"`` (any factory ``f(scenario) -> controller``; tests use this for
  their own controllers).
- :class:`ControllerAdapter`: one control cycle through the offline interface
  ``controller(t, state, info) -> Command`` (airship_sim.simulation), so that a node runs
  the very control law of the offline loop (for the DT controller: its re-solve schedule,
  terminal hold and ballast-drop notification), or, for a controller with only
  ``commands(t, state)``, that. A controller's ``last_report`` (when it has one) gives
  the cycle's report values (diagnostics) when the cycle made a new one, else the mode
  is the controller's ``phase(t)`` when it has one (the DT controller: ``PROGRAM``,
  ``TERMINAL_HOLD`` or ``FINAL_DESCENT``), else ``PROGRAM`` (the current program applied
  without a solve); ``predicted_path(t, state)`` the path when there is one.
- :func:`control_info`: the :class:`airship_sim.simulation.ControlInfo` a controller sees,
  rebuilt from what is on the topics (tick, ballast-drop event, wind).
"""

from __future__ import annotations

import importlib
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any

import numpy as np

from airship_dt_control import modes
from airship_dt_control.modes import NOMINAL_MODES
from airship_sim.ros.messages import COMMAND_NAMES, OK, WARN, ActuatorCommand
from airship_sim.scenario import Scenario
from airship_sim.simulation import ControlInfo
from airship_sim.vehicle import MassProperties, drop_tank

__all__ = ["ControllerAdapter", "CycleResult", "build_controller", "command_from_result",
           "control_info", "mode_level"]

KINDS = ("dt", "baseline")


def build_controller(kind: str, scenario: Scenario) -> Any:
    """The controller object for ``kind`` (see the module docstring); ValueError if unknown."""
    if kind == "dt":
        from airship_dt_control.synthesis import DTLandingController

        return DTLandingController(scenario)
    if kind == "baseline":
        try:
            factory_mod = importlib.import_module("airship_dt_control.synthesis.factory")
        except ImportError:
            factory_mod = None
        make = getattr(factory_mod, "make_controller", None)
        if make is not None:
            return make("baseline", scenario)
        try:
            mod = importlib.import_module("airship_dt_control.synthesis.baseline")
        except ImportError as exc:
            raise ValueError(f"controller 'baseline' is not available: {exc}") from None
        for name in ("BaselineController", "BaselineLandingController", "baseline_controller",
                     "make_baseline_controller", "make_controller"):
            factory = getattr(mod, name, None)
            if factory is not None:
                return factory(scenario)
        raise ValueError("airship_dt_control.synthesis.baseline has no controller factory")
    if ":" in kind:
        modname, _, attr = kind.partition(":")
        try:
            factory = getattr(importlib.import_module(modname), attr)
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"controller {kind!r}: {exc}") from None
        return factory(scenario)
    raise ValueError(f"controller {kind!r}: expected dt, baseline or package.module:factory")


def mode_level(mode: str) -> int:
    """The diagnostic level (:data:`airship_sim.ros.messages.OK` or ``WARN``) of a
    cycle's mode: OK for :data:`airship_dt_control.modes.NOMINAL_MODES`, WARN for any other."""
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


def command_from_result(result: Any) -> ActuatorCommand:
    """A controller's answer -> ActuatorCommand: a simulation.Command (side_swivel, ...), a
    mapping or object with the *_cmd names, or a (command, report) pair."""
    if isinstance(result, tuple) and len(result) == 2:
        result = result[0]
    if hasattr(result, "side_swivel"):
        return ActuatorCommand(mu_side_cmd=float(result.side_swivel),
                               lever_side_cmd=float(result.side_lever),
                               mu_rear_cmd=float(result.rear_swivel),
                               lever_rear_cmd=float(result.rear_lever),
                               elevator=float(result.elevator))
    if isinstance(result, Mapping):
        return ActuatorCommand(**{n: float(result.get(n, 0.0)) for n in COMMAND_NAMES})
    return ActuatorCommand.from_any(result)


@dataclass
class CycleResult:
    """One control cycle: the command, report values (for diagnostics), mode, the wall time
    of the call [ms], and the predicted path rows (t, x_e, altitude) or None."""

    command: ActuatorCommand
    values: dict[str, Any] = field(default_factory=dict)
    mode: str = modes.OK
    cycle_ms: float = 0.0
    path: Any = None


def _report_values(report: Any) -> dict[str, Any]:
    if report is None:
        return {}
    if is_dataclass(report):
        items = {f.name: getattr(report, f.name) for f in fields(report)}
    elif isinstance(report, Mapping):
        items = dict(report)
    else:
        items = dict(vars(report))
    out: dict[str, Any] = {}
    for k, v in items.items():
        if k == "path":
            continue
        if isinstance(v, (np.floating, np.integer)):
            v = v.item()
        if isinstance(v, (int, float, str, bool)):
            out[k] = v
    return out


class ControllerAdapter:
    """Runs one controller cycle on either interface (see the module docstring).

    ``path_every``: ask ``predicted_path`` every n-th cycle (it costs a propagation); a
    report that carries a non-empty ``path`` is used every cycle.
    """

    def __init__(self, controller: Any, *, path_every: int = 10) -> None:
        self.controller = controller
        self.path_every = max(int(path_every), 0)
        self.cycles = 0
        self._last_report: Any = None
        self._commands_only = not callable(controller) and hasattr(controller, "commands")
        if not callable(controller) and not self._commands_only:
            raise ValueError(f"controller {controller!r} is not callable and has no commands()")

    def __call__(self, t: float, state: Any, info: ControlInfo) -> CycleResult:
        c = self.controller
        x = np.asarray(state, dtype=float)
        self.cycles += 1
        t0 = time.perf_counter()
        result = c.commands(t, x) if self._commands_only else c(t, x, info)
        cycle_ms = (time.perf_counter() - t0) * 1e3
        report = getattr(c, "last_report", None)
        if report is None and isinstance(result, tuple) and len(result) == 2:
            report = result[1]
        cmd = command_from_result(result)
        fresh = report is not None and report is not self._last_report
        self._last_report = report
        if report is not None and not fresh:
            # no solve this cycle: the controller's phase when it tells one
            phase = getattr(c, "phase", None)
            values: dict[str, Any] = {"mode": phase(t) if callable(phase) else modes.PROGRAM}
        else:
            values = _report_values(report)
        mode = str(values.get("mode", modes.OK))
        path = getattr(report, "path", None)
        if path is not None and len(path) == 0:
            path = None
        if path is None and self.path_every and hasattr(c, "predicted_path") \
                and (self.cycles - 1) % self.path_every == 0:
            try:
                path = c.predicted_path(t, x)
            except (ValueError, FloatingPointError, np.linalg.LinAlgError):
                path = None
            if path is not None and len(path) == 0:
                path = None
        values.setdefault("time_to_go", info.time_to_go)
        values = {k: (v if not (isinstance(v, float) and math.isnan(v)) else "nan")
                  for k, v in values.items()}
        return CycleResult(cmd, values, mode, cycle_ms, path)


ControllerFactory = Callable[[Scenario], Any]
