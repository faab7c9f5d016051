"""DT control synthesis: exact Jacobians of S(A), convergence of (12)-(13), failures.

The synthesis model compiles once (about a minute cold, then from the disk cache).
"""

from __future__ import annotations

import numpy as np
import pytest

from airship_dt_control.synthesis import DTLandingController, SynthesisConfig
from airship_sim import dynamics as dyn
from airship_sim.scenario import load_scenario


@pytest.fixture(scope="module")
def scenario():
    return load_scenario()


@pytest.fixture(scope="module")
def start_state(scenario):
    ini = scenario.initial
    ug = scenario.wind_config.mean_ug_mps
    return dyn.pack_state(u=ini.airspeed + ug, z_e=-ini.altitude, mu_side=ini.side_swivel,
                          lever_side=ini.side_lever)


@pytest.fixture(scope="module")
def solved(scenario, start_state):
    ctl = DTLandingController(scenario, SynthesisConfig(first_max_iterations=80))
    cmd = ctl.commands(0.0, start_state)
    return ctl, cmd


def _evaluate(ctl, a, state):
    t_eff = ctl.landing_time(0.0)
    return ctl.problem.evaluate(a, 0.0, state, t_eff, ctl._segments(0.0, t_eff),
                                ctl.fixed_inputs())


def test_first_solve_meets_the_terminal_conditions(solved):
    ctl, _ = solved
    rep = ctl.last_report
    assert rep.constraint_norm <= 1e-8, rep
    assert np.isfinite(rep.optimality_norm)


def test_commands_are_within_the_actuator_limits(solved, scenario):
    _, cmd = solved
    lim = scenario.actuator_limits
    assert lim.side_swivel_min <= cmd["mu_side_cmd"] <= lim.side_swivel_max
    assert lim.lever_min <= cmd["lever_side_cmd"] <= lim.lever_max
    assert abs(cmd["elevator"]) <= lim.elevator


def test_jacobian_of_terminal_conditions_matches_central_differences(solved, scenario,
                                                                    start_state):
    # a tight planning tolerance, so that the differences are not swamped by
    # truncation noise (1e-9 / 1e-6 would be 1e-3); same kernel, higher order
    good, _ = solved
    ctl = DTLandingController(scenario, SynthesisConfig(planning_tol=1e-14))
    a = good.a.copy()
    ev = _evaluate(ctl, a, start_state)
    jac = ev.constraint_jacobian
    grad = ev.cost_gradient
    for j in range(a.size):
        step = 1e-6 * max(1.0, abs(a[j]))
        ap, am = a.copy(), a.copy()
        ap[j] += step
        am[j] -= step
        ep, em = _evaluate(ctl, ap, start_state), _evaluate(ctl, am, start_state)
        fd = (ep.constraints - em.constraints) / (2 * step)
        fd_cost = (ep.cost - em.cost) / (2 * step)
        scale = np.maximum(np.abs(fd), 1e-3 * np.max(np.abs(jac), axis=1))
        assert np.all(np.abs(jac[:, j] - fd) <= 1e-6 * scale + 1e-9), (j, jac[:, j], fd)
        assert grad[j] == pytest.approx(fd_cost, rel=1e-5, abs=1e-8)


def test_a_forced_solver_failure_is_survived_and_reported(scenario, start_state, solved):
    good, _ = solved
    ctl = DTLandingController(scenario, SynthesisConfig(max_iterations=1))
    ctl.a = good.a.copy()
    ctl.last_good = good.a.copy()
    ctl.force_failure_at = {1}
    cmd = ctl.commands(0.1, start_state)
    rep = ctl.last_report
    assert rep.mode == "FORCED_FAILURE"
    expected = ctl.program_commands(0.1)
    assert cmd == expected  # the last good program, within its limits
    cmd2 = ctl.commands(0.2, start_state)
    assert ctl.last_report.mode in ("SOLVED", "NOT_CONVERGED")
    assert all(np.isfinite(v) for v in cmd2.values())
