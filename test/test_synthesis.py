"""DT control synthesis: the program family and its limits, the SQP solver on a problem
with a known answer, the supervisor's transitions, the exact Jacobian of S(A) against
central differences, and the closed-loop calm landing solved every cycle to touchdown.

The synthesis model compiles once (a minute or two cold, then from the disk cache); the
closed-loop landing of the default scenario is simulated once for the module.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_dt_control.synthesis import DTLandingController
from airship_dt_control.synthesis.config import SolverConfig, SupervisorConfig
from airship_dt_control.synthesis.problem import ProblemEvaluation
from airship_dt_control.synthesis.program import ChannelLimits, ProgramLayout, de_casteljau
from airship_dt_control.synthesis.solver import SQPSolver
from airship_dt_control.synthesis.supervisor import Phase, after_solve, next_phase
from airship_sim.control import CycleMode, SolveStatus
from airship_sim.scenario import load_scenario
from airship_sim.simulation import simulate

LAYOUT = ProgramLayout((0.0, 60.0, 120.0), 0, (2, 2, 1, 1))
LIMITS = ChannelLimits(lower=(0.0, -0.5, -0.35, -0.5), upper=(2.09, 1.0, 0.35, 1.0),
                       swivel_rate=0.08)


# -- the program family (eq. 10) -------------------------------------------------------
def test_bernstein_programs_are_continuous_and_held_after_touchdown() -> None:
    rng = np.random.default_rng(3)
    a = rng.uniform(-0.4, 0.9, LAYOUT.size)
    a[LAYOUT.t_index] = 170.0
    for boundary in (60.0, 120.0):
        left, right = LAYOUT.evaluate(a, boundary - 1e-9), LAYOUT.evaluate(a, boundary + 1e-9)
        np.testing.assert_allclose(left, right, atol=1e-7)
    np.testing.assert_allclose(LAYOUT.evaluate(a, 170.0), LAYOUT.evaluate(a, 200.0))
    # at the ends of a segment a Bernstein polynomial takes its end coefficients
    b = a[LAYOUT.indices(1, 0)]
    assert LAYOUT.evaluate(a, 60.0)[0] == pytest.approx(b[0])
    assert de_casteljau([1.0, 3.0, 2.0], 0.5) == pytest.approx(0.25 + 1.5 + 0.5)


def test_coefficients_within_the_limit_constraints_keep_every_command_inside() -> None:
    rng = np.random.default_rng(4)
    a = LAYOUT.constant(np.array([1.0, 0.3, 0.0, 0.1]), 170.0)
    c, lo, hi = LAYOUT.limit_constraints(a, LIMITS, 130.0, 400.0)
    for _ in range(200):
        d = rng.normal(0.0, 0.5, a.size)
        d[LAYOUT.t_index] = rng.uniform(-30.0, 100.0)
        if np.all(c @ d >= lo - 1e-12) and np.all(c @ d <= hi + 1e-12):
            trial = a + d
            ts = np.linspace(0.0, trial[LAYOUT.t_index], 2001)
            vals = np.array([LAYOUT.evaluate(trial, t) for t in ts])
            assert np.all(vals >= np.array(LIMITS.lower) - 1e-12)
            assert np.all(vals <= np.array(LIMITS.upper) + 1e-12)
            rate = np.abs(np.diff(vals[:, 0]) / np.diff(ts))
            assert np.max(rate) <= LIMITS.swivel_rate * (1 + 1e-6)
    # a step that leaves the box is refused by the constraints
    d = np.zeros(a.size)
    d[LAYOUT.indices(0, 1)[0]] = 0.8  # lever 0.3 -> 1.1
    assert np.any(c @ d > hi)


def test_advancing_past_a_segment_keeps_the_program() -> None:
    rng = np.random.default_rng(5)
    a = rng.uniform(0.0, 0.9, LAYOUT.size)
    a[LAYOUT.t_index] = 170.0
    new, b = LAYOUT.advance(a, 61.0)
    assert new.first == 1 and b.size < a.size
    for t in (61.0, 100.0, 130.0, 170.0):
        np.testing.assert_allclose(new.evaluate(b, t), LAYOUT.evaluate(a, t), atol=1e-12)


def test_control_cost_derivatives_match_central_differences() -> None:
    rng = np.random.default_rng(6)
    a = rng.uniform(0.0, 0.9, LAYOUT.size)
    a[LAYOUT.t_index] = 170.0
    w, r = np.array([0.0, 0.3, 1.0, 0.3]), np.array([2.0, 1.0, 0.0, 1.0])
    _, grad, hess = LAYOUT.control_cost(a, w, r)
    for j in range(a.size):
        h = 1e-6 * max(1.0, abs(a[j]))
        e = np.zeros(a.size)
        e[j] = h
        fd = (LAYOUT.control_cost(a + e, w, r)[0] - LAYOUT.control_cost(a - e, w, r)[0]) / 2 / h
        assert grad[j] == pytest.approx(fd, rel=1e-6, abs=1e-8)
        fd_grad = (LAYOUT.control_cost(a + e, w, r)[1]
                   - LAYOUT.control_cost(a - e, w, r)[1]) / 2 / h
        np.testing.assert_allclose(hess[:, j], fd_grad, rtol=1e-5, atol=1e-7)


# -- the solver ------------------------------------------------------------------------
def _quadratic_problem(a: np.ndarray, derivatives: bool = True) -> ProblemEvaluation:
    """min (x - 2)^2 + (y - 2)^2 s.t. x - y = 1 (so x = 2.5, y = 1.5 unconstrained)."""
    cost = float((a[0] - 2) ** 2 + (a[1] - 2) ** 2)
    grad = 2.0 * (a - 2.0)
    s = np.array([a[0] - a[1] - 1.0])
    return ProblemEvaluation(a, True, s, np.array([[1.0, -1.0]]), cost, grad, np.zeros(1),
                             hessian=2.0 * np.eye(2) if derivatives else None)


def test_sqp_meets_the_kkt_conditions_with_an_active_limit() -> None:
    solver = SQPSolver(SolverConfig(constraint_tol=1e-10, optimality_tol=1e-10))

    def limits(a: np.ndarray):
        c = np.eye(2)
        return c, np.array([-10.0, -10.0]) - a, np.array([2.2, 10.0]) - a   # x <= 2.2

    res = solver.solve(_quadratic_problem, np.array([0.0, 0.0]), limits, np.zeros(2),
                       np.ones(2), max_iterations=20, radius=10.0)
    assert res.status is SolveStatus.CONVERGED
    np.testing.assert_allclose(res.a, [2.2, 1.2], atol=1e-9)


# -- the supervisor --------------------------------------------------------------------
def test_supervisor_freezes_near_touchdown_and_replans_an_overrun() -> None:
    cfg = SupervisorConfig(freeze_time=2.5, overrun_grace=3.0)
    assert next_phase(Phase.COLD_START, 0.0, 180.0, cfg) is Phase.COLD_START
    assert after_solve(Phase.COLD_START, True) is Phase.TRACKING
    assert after_solve(Phase.COLD_START, False) is Phase.COLD_START
    assert next_phase(Phase.TRACKING, 100.0, 180.0, cfg) is Phase.TRACKING
    assert next_phase(Phase.TRACKING, 178.0, 180.0, cfg) is Phase.FROZEN
    assert next_phase(Phase.FROZEN, 182.0, 180.0, cfg) is Phase.FROZEN
    assert next_phase(Phase.FROZEN, 183.5, 180.0, cfg) is Phase.REPLAN
    assert after_solve(Phase.REPLAN, True) is Phase.TRACKING


# -- the closed loop -------------------------------------------------------------------
@pytest.fixture(scope="module")
def scenario():
    return load_scenario()


@pytest.fixture(scope="module")
def landing(scenario):
    ctl = DTLandingController(scenario)
    res = simulate(scenario, ctl)
    return ctl, res


def test_calm_air_landing_meets_the_touchdown_figures(landing) -> None:
    ctl, res = landing
    td = res.touchdown
    assert res.outcome == "touchdown" and td is not None
    assert td.sink_rate <= 0.1, td
    assert abs(td.along_track_error) <= 1.0, td
    assert abs(math.degrees(td.pitch)) <= 2.0, td
    assert abs(td.ground_speed) <= 0.3, td
    assert abs(td.time - ctl.planned_landing_time) <= 10.0
    assert res.actuator_limits_exceeded == 0


def test_every_cycle_solves_until_the_frozen_last_seconds(landing) -> None:
    ctl, res = landing
    assert len(ctl.reports) == len(res.t) - 1
    frozen = [r for r in ctl.reports if r.mode is CycleMode.PROGRAM]
    solved = [r for r in ctl.reports if r.mode is not CycleMode.PROGRAM]
    assert all(r.time_to_go < ctl.config.supervisor.freeze_time for r in frozen)
    assert all(r.status is not SolveStatus.NONE and r.evaluations >= 1 for r in solved)
    assert ctl.reports[0].status is SolveStatus.CONVERGED
    assert max(r.time for r in solved) > res.touchdown.time - 3.0


def test_jacobian_of_terminal_conditions_matches_central_differences(landing) -> None:
    ctl, res = landing
    rep = next(r for r in ctl.reports if r.time >= 150.0 and r.program.size)
    state = res.states[int(np.argmin(np.abs(res.t - rep.time)))]
    a = rep.program
    final = ctl.layout
    layout = ProgramLayout(final.starts, final.segment_at(rep.time), final.degrees)
    assert layout.size == a.size
    ev = ctl.problem.evaluate(layout, a, rep.time, state, ctl.setting())
    for j in (0, a.size // 2, a.size - 1):
        h = 1e-5 * max(1.0, abs(a[j]))
        e = np.zeros(a.size)
        e[j] = h
        plus = ctl.problem.evaluate(layout, a + e, rep.time, state, ctl.setting(),
                                    derivatives=False)
        minus = ctl.problem.evaluate(layout, a - e, rep.time, state, ctl.setting(),
                                     derivatives=False)
        fd = (plus.constraints - minus.constraints) / (2 * h)
        np.testing.assert_allclose(ev.constraint_jacobian[:, j], fd, rtol=1e-4,
                                   atol=1e-4 * max(1.0, float(np.max(np.abs(fd)))))


def test_a_forced_solver_failure_is_survived_and_reported(scenario) -> None:
    ctl = DTLandingController(scenario)
    ctl.force_failure_at = {5}
    from airship_sim.simulation import AirshipSimulator

    sim = AirshipSimulator(scenario)
    for k in range(8):
        cmd = ctl(sim.time, sim.state.copy(), sim.control_info())
        sim.advance(sim.time + 0.1, cmd)
        if k == 4:
            assert ctl.last_report.mode is CycleMode.FORCED_FAILURE
    assert ctl.reports[4].mode is CycleMode.FORCED_FAILURE
    assert ctl.a is not None and ctl.last_report.mode is not CycleMode.FORCED_FAILURE
