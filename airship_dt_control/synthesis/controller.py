"""Closure of program control: the DT landing controller.

Every control cycle the controller takes the current time t and state x(t), re-solves
the terminal conditions S(A) = 0 (eq. 12) with the optimality conditions (eq. 13) for
the program parameters A (:mod:`.problem`, :mod:`.solver`), warm-started from the last
cycle's program, and applies the program's value now, u(t, A) (eq. 10). The open-loop
program so becomes the feedback law u = u(x, t) (eq. 8), from the first cycle to the
touchdown; the supervisor (:mod:`.supervisor`) says when the time to go is too short
for the actuators to act, when the last converged program is flown as it stands.

What the plan takes from measurements besides the state is one input, the plan's wind
(:class:`~.config.DisturbanceConfig`): the measured wind (``ControlInfo.wind_u/_w``,
the ship's air data) through a low-pass filter.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from airship_sim import dynamics as dyn
from airship_sim.control import Command, ControlInfo, CycleMode, CycleReport, SolveStatus
from airship_sim.scenario import Scenario
from airship_sim.simulation import segment_parameters
from airship_sim.vehicle import MassProperties, drop_tank

from .config import SynthesisConfig, load_synthesis_config
from .problem import LandingProblem, PlanSetting, ProblemEvaluation
from .program import ChannelLimits, ProgramLayout
from .solver import SolveResult, SQPSolver
from .supervisor import Phase, after_solve, next_phase

__all__ = ["DTLandingController"]

FloatArray = NDArray[np.float64]
_ACTUATOR_STATES = tuple(dyn.STATE_NAMES.index(n) for n in ("mu_side", "lever_side",
                                                           "lever_rear"))
#: the swivel program's rate stays this fraction of the servo's rate limit
_RATE_MARGIN = 0.9


class DTLandingController:
    """The closed-loop DT landing controller for a scenario (a
    :class:`~airship_sim.control.LandingController`)."""

    def __init__(self, scenario: Scenario, config: SynthesisConfig | None = None) -> None:
        self.scenario = scenario
        self.config = cfg = config if config is not None else load_synthesis_config()
        lim = scenario.actuator_limits
        t_nominal = float(scenario.landing.landing_time)
        starts = [0.0] + [b for b in scenario.landing.segment_boundaries
                          if b < t_nominal - cfg.program.min_last_segment]
        self.layout = ProgramLayout(tuple(starts), 0, cfg.program.degrees)
        elevator = lim.elevator if cfg.program.elevator_free else 0.0
        self.limits = ChannelLimits(
            lower=(lim.side_swivel_min, lim.lever_min, -elevator, lim.lever_min),
            upper=(lim.side_swivel_max, lim.lever_max, elevator, lim.lever_max),
            swivel_rate=_RATE_MARGIN * lim.swivel_rate,
            final_swivel_min=cfg.program.final_swivel_min)
        self._ranges = np.array([lim.side_swivel_max - lim.side_swivel_min,
                                 lim.lever_max - lim.lever_min, 2.0 * lim.elevator,
                                 lim.lever_max - lim.lever_min])
        self.problem = LandingProblem(scenario.vehicle, cfg.program.degrees, cfg.cost,
                                      cfg.touchdown, scenario.landing.target_distance,
                                      lim.elevator, lim.swivel_rate, t_nominal,
                                      cfg.solver.planning_tol)
        self.solver = SQPSolver(cfg.solver)
        self.rear_swivel = min(math.pi / 2.0, lim.rear_swivel_max)
        props = MassProperties.from_config(scenario.vehicle).with_heaviness(
            scenario.initial.static_heaviness)
        self._params = segment_parameters(scenario, props, scenario.initial.altitude)
        self._drop_altitude: float | None = None
        self._params_after: FloatArray | None = None
        bd = scenario.ballast_drop
        if bd is not None:
            tank = getattr(scenario.vehicle.ballast, bd.tank)
            after = drop_tank(props, tank, min(1.0, bd.mass / tank.mass))
            self._params_after = segment_parameters(scenario, after, bd.altitude
                                                    if bd.trigger == "altitude"
                                                    else scenario.initial.altitude)
            self._drop_altitude = bd.altitude if bd.trigger == "altitude" else None
            self._drop_time = bd.time if bd.trigger == "time" else None
        else:
            self._drop_time = None
        self._dropped = False
        self.wind = (float(scenario.wind_config.mean_ug_mps), 0.0)
        self._wind_time: float | None = None
        self.phase = Phase.COLD_START
        self.a: FloatArray | None = None
        self._radius = cfg.solver.trust_radius
        self._lost_cycles = 0
        self._planned: float | None = None
        self.reports: list[CycleReport] = []
        self.last_report: CycleReport | None = None
        #: cycle numbers whose solve is made to fail (tests of the fallback)
        self.force_failure_at: set[int] = set()
        self._cycle = 0

    # -- the contract ----------------------------------------------------------------
    @property
    def planned_landing_time(self) -> float:
        """The touchdown time [s] of the first converged plan (the scenario's T before)."""
        return self._planned if self._planned is not None else \
            float(self.scenario.landing.landing_time)

    def __call__(self, t: float, state: FloatArray, info: ControlInfo | None = None
                 ) -> Command:
        t0 = time.perf_counter()
        self._cycle += 1
        x = np.asarray(state, dtype=float)
        self._measure(t, info)
        if self.a is not None:
            self.layout, self.a = self._advance(t)
        t_land = float(self.a[self.layout.t_index]) if self.a is not None else math.inf
        self.phase = next_phase(self.phase, t, t_land, self.config.supervisor)
        if self.phase is Phase.FROZEN:
            report = CycleReport(time=t, mode=CycleMode.PROGRAM, time_to_go=t_land - t,
                                 landing_time=t_land)
        else:
            report = self._solve_cycle(t, x)
        report.solve_ms = (time.perf_counter() - t0) * 1e3
        self.last_report = report
        self.reports.append(report)
        return self.command(t + 0.5 / self.scenario.control_rate_hz)

    def command(self, t: float) -> Command:
        """The current program's commands at t (the actuators' rest before a program).
        A cycle at t_k holds its command over the tick [t_k, t_k + 1/f]: it sends the
        program at the tick's midpoint, which holds the program's mean over the tick to
        second order (the plan's commands are continuous, the tick's are held)."""
        if self.a is None:
            return Command(side_swivel=self.limits.lower[0], rear_swivel=self.rear_swivel)
        mu, lever, elevator, rear = self.layout.evaluate(self.a, t)
        return Command(side_swivel=mu, side_lever=lever, rear_swivel=self.rear_swivel,
                       rear_lever=rear, elevator=elevator)

    def predicted_path(self, t: float, state: FloatArray) -> FloatArray:
        """Rows (t [s], x_E [m], CV altitude [m]) the current program predicts."""
        if self.a is None:
            return np.zeros((0, 3))
        return self.problem.predicted_path(self.layout, self.a, t,
                                           np.asarray(state, dtype=float), self.setting())

    # -- the parts of a cycle ----------------------------------------------------------
    def _measure(self, t: float, info: ControlInfo | None) -> None:
        """The ballast-drop notice and the plan's wind from the air data."""
        if info is None:
            return
        if info.ballast_dropped and self.scenario.ballast_drop is not None:
            self._dropped = True
        tau = self.config.disturbance.wind_time_constant
        measured = (float(info.wind_u), float(info.wind_w))
        if self._wind_time is None or tau <= 0.0:
            k = 1.0 if tau <= 0.0 else 0.0
        else:
            k = 1.0 - math.exp(-max(t - self._wind_time, 0.0) / tau)
        self.wind = (self.wind[0] + k * (measured[0] - self.wind[0]),
                     self.wind[1] + k * (measured[1] - self.wind[1]))
        self._wind_time = t

    def setting(self) -> PlanSetting:
        """The plan's wind, rear swivel and mass properties (a drop still ahead)."""
        after = None if self._dropped else self._params_after
        params = self._params_after if (self._dropped and self._params_after is not None) \
            else self._params
        if self._drop_time is not None and not self._dropped:
            after = None  # a drop by time: planned with the mass before it
        return PlanSetting(self.wind[0], self.wind[1], self.rear_swivel, params,
                           self._drop_altitude if after is not None else None, after)

    def _advance(self, t: float) -> tuple[ProgramLayout, FloatArray]:
        assert self.a is not None
        return self.layout.advance(self.a, t)

    def evaluate(self, a: FloatArray, t: float, state: FloatArray,
                 derivatives: bool = True) -> ProblemEvaluation:
        """S(A), I(A) and (with ``derivatives``) their derivatives for program A from
        (t, state)."""
        return self.problem.evaluate(self.layout, a, t, np.asarray(state, dtype=float),
                                     self.setting(), derivatives=derivatives)

    def _cold_guess(self, t: float, x: FloatArray) -> FloatArray:
        mu, lever, rear = (float(x[i]) for i in _ACTUATOR_STATES)
        values = np.clip(np.array([mu, lever, 0.0, rear]), self.limits.lower,
                         self.limits.upper)
        t_land = float(self.scenario.landing.landing_time)
        if self.phase is Phase.REPLAN or t_land < t + self.config.supervisor.replan_horizon:
            t_land = t + self.config.supervisor.replan_horizon
            if self.a is not None:
                values = self.layout.evaluate(self.a, t)
        return self.layout.clip(self.layout.constant(values, t_land), self.limits)

    def _solve_cycle(self, t: float, x: FloatArray) -> CycleReport:
        cfg = self.config
        cold = self.phase in (Phase.COLD_START, Phase.REPLAN)
        a0 = self._cold_guess(t, x) if cold or self.a is None else self.a
        t_min = max(t + cfg.supervisor.freeze_time,
                    self.layout.starts[-1] + cfg.program.min_last_segment)
        a0[self.layout.t_index] = max(a0[self.layout.t_index], t_min)
        t_max = float(self.scenario.max_time)
        metric = cfg.cost.proximal * self.layout.proximal_metric(self._ranges, 10.0)
        if cold:
            metric = np.maximum(metric, 1e-3 * self.layout.proximal_metric(self._ranges,
                                                                           10.0))
        try:
            if self._cycle in self.force_failure_at:
                raise FloatingPointError("forced solver failure (test hook)")
            if not np.all(np.isfinite(x)):
                raise FloatingPointError(f"state is not finite: {x.tolist()}")
            scale = 1.0 / np.sqrt(self.layout.proximal_metric(self._ranges, 10.0))

            def solve(a_start: FloatArray, feasibility: bool) -> SolveResult:
                return self.solver.solve(
                    lambda a, d: self.evaluate(a, t, x, d), a_start,
                    lambda a: self.layout.limit_constraints(a, self.limits, t_min, t_max),
                    metric, scale,
                    max_iterations=cfg.solver.cold_max_iterations if cold
                    else cfg.solver.max_iterations,
                    max_evaluations=10 ** 6 if cold else cfg.solver.max_evaluations,
                    feasibility=feasibility,
                    radius=cfg.solver.cold_radius if cold else self._radius,
                    max_radius=cfg.solver.cold_radius if cold else cfg.solver.trust_radius)

            res: SolveResult = solve(a0, True) if cold else solve(a0, False)
            if cold and res.evaluation.ok:
                evaluations = res.evaluations
                res = solve(res.a, False)
                res.evaluations += evaluations
        except FloatingPointError as exc:
            mode = CycleMode.FORCED_FAILURE if "forced" in str(exc) else CycleMode.HOLD
            t_land = float(self.a[self.layout.t_index]) if self.a is not None else math.nan
            return CycleReport(time=t, mode=mode, status=SolveStatus.PROPAGATION_FAILED,
                               time_to_go=t_land - t, landing_time=t_land, message=str(exc))
        converged = res.status is SolveStatus.CONVERGED
        usable = res.evaluation.ok
        if usable:
            # the QP keeps the box limits to its own tolerance (about 1e-8): the program's
            # coefficients are put exactly inside them
            self.a = self.layout.clip(res.a, self.limits)
            self._radius = res.radius if not cold else cfg.solver.trust_radius
            if self._planned is None and converged:
                self._planned = float(res.a[self.layout.t_index])
        lost = not usable or res.constraint_norm > cfg.supervisor.lost_constraint_norm
        self._lost_cycles = self._lost_cycles + 1 if lost and not cold else 0
        self.phase = after_solve(self.phase, usable, self._lost_cycles, cfg.supervisor)
        mode = CycleMode.SOLVED if converged else (
            CycleMode.NOT_CONVERGED if usable else CycleMode.HOLD)
        t_land = float(res.a[self.layout.t_index])
        return CycleReport(time=t, mode=mode, status=res.status, iterations=res.iterations,
                           evaluations=res.evaluations, constraint_norm=res.constraint_norm,
                           optimality_norm=res.optimality_norm, time_to_go=t_land - t,
                           landing_time=t_land, cost=res.evaluation.cost,
                           message=res.evaluation.message, program=res.a.copy())

    def with_config(self, **sections: Any) -> DTLandingController:
        """A new controller with some sections of the settings replaced."""
        return DTLandingController(self.scenario, replace(self.config, **sections))
