"""The landing-controller contract: what the simulator gives a controller, what a
controller answers, and what it reports about each cycle.

Used alike by the offline loop (:func:`airship_sim.simulation.simulate`), the campaign,
the paper figure and the ROS controller node, so that every one of them runs the very
same control law. A light module (no engine, no numba).

- :class:`Command`: the actuator commands held over a control tick, as the controller
  asked for them (before any clamping to the actuator limits).
- :class:`ControlInfo`: what a controller sees besides (t, state).
- :class:`CycleMode`: what flew the ship in a cycle.
- :class:`CycleReport`: one cycle's figures (solver residuals, iterations, wall time).
- :class:`LandingController`: the Protocol every landing controller implements.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from airship_sim.scenario import Scenario
    from airship_sim.vehicle import MassProperties

__all__ = ["NOMINAL_MODES", "Command", "ControlInfo", "CycleMode", "CycleReport",
           "LandingController", "SolveStatus"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Command:
    """Actuator commands held over a tick: swivels [rad] (side: 0 forward, pi/2 up;
    rear: 0 aft, pi/2 thrusting up), levers [1] (fraction of T_max(V)), elevator [rad]
    (> 0 trailing edge down)."""

    side_swivel: float = 0.0
    side_lever: float = 0.0
    rear_swivel: float = 0.0
    rear_lever: float = 0.0
    elevator: float = 0.0

    def as_array(self) -> FloatArray:
        return np.array([self.side_swivel, self.side_lever, self.rear_swivel,
                         self.rear_lever, self.elevator], dtype=float)


@dataclass(frozen=True)
class ControlInfo:
    """What a controller sees besides (t, state): the scenario, the tick index, the
    time to go to the scenario's landing time T [s], the current mass properties, whether
    the ballast has dropped, and the wind at t [m/s, earth axes] as the ship's air data
    give it."""

    scenario: Scenario
    tick: int
    time_to_go: float
    mass: MassProperties
    ballast_dropped: bool
    wind_u: float
    wind_w: float


class SolveStatus(StrEnum):
    """How a solve of the landing problem ended."""

    #: |S| and |dL/dA| within their tolerances
    CONVERGED = "CONVERGED"
    #: the iteration or time budget ended first (the last iterate is flown)
    MAX_ITERATIONS = "MAX_ITERATIONS"
    #: no step reduced the merit function (the last accepted iterate is flown)
    LINE_SEARCH_FAILED = "LINE_SEARCH_FAILED"
    #: the QP subproblem had no solution (its constraints are inconsistent)
    QP_INFEASIBLE = "QP_INFEASIBLE"
    #: a planning propagation failed (the state or the program is unusable)
    PROPAGATION_FAILED = "PROPAGATION_FAILED"
    #: no solve this cycle
    NONE = "NONE"


class CycleMode(StrEnum):
    """What flew the ship in one control cycle."""

    #: the DT controller: this cycle's solve of (12)-(13) converged
    SOLVED = "SOLVED"
    #: the DT controller: the solve ended outside its tolerances; its iterate is flown
    NOT_CONVERGED = "NOT_CONVERGED"
    #: the DT controller: the time to go is too short for the actuators to act; the last
    #: converged program is flown as it stands (a property of the horizon)
    PROGRAM = "PROGRAM"
    #: the DT controller: the solve failed; the last good program is flown
    HOLD = "HOLD"
    #: a test hook's forced solver failure, handled like HOLD
    FORCED_FAILURE = "FORCED_FAILURE"
    #: the baseline: tracking the along-track and altitude references
    APPROACH = "APPROACH"
    #: the baseline: over the set distance, on the altitude reference
    HOVER = "HOVER"
    #: the baseline: its terminal descent law
    FINAL_DESCENT = "FINAL_DESCENT"
    #: a controller that reports no mode of its own
    OK = "OK"


#: the modes of a landing that goes as designed; any other is worth a warning
NOMINAL_MODES = frozenset({CycleMode.SOLVED, CycleMode.PROGRAM, CycleMode.APPROACH,
                           CycleMode.HOVER, CycleMode.FINAL_DESCENT, CycleMode.OK})


@dataclass
class CycleReport:
    """What one control cycle did.

    time [s]; mode; status of the solve; iterations (QP steps) and evaluations
    (propagations with sensitivities); solve_ms [ms] the cycle's wall time, every
    iteration counted; constraint_norm ||S||_inf [m, m/s, rad] and optimality_norm
    ||dL/dA||_inf (the KKT residual, cost units) at the program flown; time_to_go [s] to
    the planned touchdown landing_time [s]; cost I; message; program A flown.
    """

    time: float
    mode: CycleMode
    solve_ms: float = 0.0
    status: SolveStatus = SolveStatus.NONE
    iterations: int = 0
    evaluations: int = 0
    constraint_norm: float = math.nan
    optimality_norm: float = math.nan
    time_to_go: float = math.nan
    landing_time: float = math.nan
    cost: float = math.nan
    message: str = ""
    program: FloatArray = field(default_factory=lambda: np.zeros(0))


@runtime_checkable
class LandingController(Protocol):
    """A landing controller: called once per control tick with (t [s], state
    (:data:`airship_sim.dynamics.STATE_NAMES`), info), it returns the commands to hold
    over the tick. ``reports`` holds a report per call, ``last_report`` the latest;
    ``planned_landing_time`` [s] is the touchdown time its first plan set (the scenario's
    T for a controller without a plan); ``predicted_path`` the rows (t [s], x_E [m],
    altitude [m]) its current plan predicts from (t, state), empty without a plan."""

    reports: list[CycleReport]
    last_report: CycleReport | None

    def __call__(self, t: float, state: FloatArray, info: ControlInfo) -> Command: ...

    @property
    def planned_landing_time(self) -> float: ...

    def predicted_path(self, t: float, state: FloatArray) -> FloatArray: ...
