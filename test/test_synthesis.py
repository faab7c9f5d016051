"""DT control synthesis: the closed-loop landing, exact Jacobians of S(A), convergence
of (12)-(13) and survived failures.

The synthesis model compiles once (a minute or two cold, then from the disk cache); the
closed-loop landing of the default scenario is simulated once for the module.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_dt_control.synthesis import DTLandingController, SynthesisConfig
from airship_sim.scenario import load_scenario
from airship_sim.simulation import simulate


@pytest.fixture(scope="module")
def scenario():
    return load_scenario()


@pytest.fixture(scope="module")
def landing(scenario):
    ctl = DTLandingController(scenario)
    res = simulate(scenario, ctl)
    return ctl, res


def test_calm_air_landing_meets_the_touchdown_figures(landing, scenario):
    _, res = landing
    td = res.touchdown
    assert res.outcome == "touchdown" and td is not None
    assert td.sink_rate <= 0.1, td
    assert abs(td.along_track_error) <= 1.0, td
    assert abs(math.degrees(td.pitch)) <= 2.0, td
    assert td.within_limits, td.violations


def test_commands_stay_within_the_actuator_limits(landing, scenario):
    _, res = landing
    lim = scenario.actuator_limits
    side_swivel, side_lever, rear_swivel, rear_lever, elevator = res.commands.T
    eps = 1e-12
    assert np.all((side_swivel >= lim.side_swivel_min - eps)
                  & (side_swivel <= lim.side_swivel_max + eps))
    assert np.all((rear_swivel >= lim.rear_swivel_min - eps)
                  & (rear_swivel <= lim.rear_swivel_max + eps))
    for lever in (side_lever, rear_lever):
        assert np.all((lever >= lim.lever_min - eps) & (lever <= lim.lever_max + eps))
    assert np.all(np.abs(elevator) <= lim.elevator + eps)


def test_every_cycle_reports_its_solve(landing):
    from airship_dt_control.synthesis.descent import BRANCHES

    ctl, res = landing
    # the last metres are the final descent's: a report each cycle, no solve
    first = next(i for i, r in enumerate(ctl.reports) if r.mode == "FINAL_DESCENT")
    descent, reps = ctl.reports[first:], ctl.reports[:first]
    assert all(r.mode == "FINAL_DESCENT" and r.iterations == 0 and r.evaluations == 0
               and r.message.split(":")[0] in BRANCHES for r in descent)
    assert descent[0].time == pytest.approx(ctl._descent_from)
    steps = np.diff([r.time for r in descent])
    assert np.allclose(steps, 1.0 / ctl.scenario.control_rate_hz)
    assert res.touchdown.time - descent[-1].time <= 1.0 / ctl.scenario.control_rate_hz
    assert reps and all(r.solve_ms > 0.0 for r in reps)
    assert {r.mode for r in reps} <= {"SOLVED", "TRACKING", "NOT_CONVERGED", "HOLD"}
    # the cold first cycle iterates onto S(A) = 0 (its optimality is reported, not
    # asserted); then one real-time iteration a cycle, each tracking S(A) = 0 closely
    assert reps[0].constraint_norm <= 1e-8, reps[0]
    tracking = [r for r in reps[1:] if r.mode == "TRACKING"]
    assert len(tracking) >= 0.95 * (len(reps) - 1)
    assert all(r.evaluations == 1 for r in reps[1:] if r.mode != "HOLD")
    assert all(r.time_to_go >= 0.0 for r in reps)


def _late_cycle(landing, after=150.0):
    """A cycle late in the landing, with its state from the simulation."""
    ctl, res = landing
    rep = next(r for r in ctl.reports if r.time >= after and r.mode != "HOLD")
    i = int(np.argmin(np.abs(res.t - rep.time)))
    return ctl, rep, res.states[i]


def test_the_solve_converges_to_the_terminal_conditions(landing, scenario):
    ctl, rep, state = _late_cycle(landing)
    fresh = DTLandingController(scenario, SynthesisConfig(max_iterations=40,
                                                          real_time_iteration=False))
    fresh.a = rep.program.copy()
    fresh._t_term = ctl._t_term
    fresh.commands(rep.time, state)
    out = fresh.last_report
    assert out.constraint_norm <= 1e-8, out


def _evaluate(ctl, a, t, state):
    return ctl.evaluate(a, t, state)


def _jacobian_setup(landing, scenario):
    # a tight planning tolerance and a step of 1e-5, so that the differences are not
    # swamped by truncation noise (1e-12 / 1e-5 = 1e-7); same kernel, higher order
    ctl0, rep, state = _late_cycle(landing, after=100.0)
    ctl = DTLandingController(scenario, SynthesisConfig(planning_tol=1e-12))
    ctl._t_term = ctl0._t_term
    return ctl, rep.program.copy(), rep.time, state


def test_jacobian_of_terminal_conditions_matches_central_differences(landing, scenario):
    ctl, a, t, state = _jacobian_setup(landing, scenario)
    ev = _evaluate(ctl, a, t, state)
    jac = ev.constraint_jacobian
    grad = ev.cost_gradient
    checked = 0
    for j in range(a.size):
        # central differences at h and h/2, Richardson-extrapolated (error O(h^4)): the
        # contact time moves by about 0.2 s for h = 1e-5, and its curvature alone left
        # errors of 1e-4 in plain central differences
        diffs = []
        for step in (1e-5 * max(1.0, abs(a[j])), 0.5e-5 * max(1.0, abs(a[j]))):
            ap, am = a.copy(), a.copy()
            ap[j] += step
            am[j] -= step
            ep, em = _evaluate(ctl, ap, t, state), _evaluate(ctl, am, t, state)
            if not (ep.ok and em.ok):
                break
            diffs.append(((ep.constraints - em.constraints) / (2 * step),
                          (ep.cost - em.cost) / (2 * step)))
        if len(diffs) < 2:
            continue
        checked += 1
        fd = (4.0 * diffs[1][0] - diffs[0][0]) / 3.0
        fd_cost = (4.0 * diffs[1][1] - diffs[0][1]) / 3.0
        scale = np.maximum(np.abs(fd), 1e-3 * np.max(np.abs(jac), axis=1))
        assert np.all(np.abs(jac[:, j] - fd) <= 1e-6 * scale + 1e-9), (j, jac[:, j], fd)
        assert grad[j] == pytest.approx(fd_cost, rel=1e-5, abs=1e-8)
    assert checked == a.size, checked


def test_perturbing_a_program_near_its_clamp_keeps_the_planning_propagation_alive(
        landing, scenario):
    # a clamp's switch whose zero lies within the time resolution of t once stalled
    # the engine (steps shorter than ulp(t), into STEP_LIMIT)
    ctl, a, t, state = _jacobian_setup(landing, scenario)
    for j in range(a.size):
        ap = a.copy()
        ap[j] += 1e-5 * max(1.0, abs(a[j]))
        assert _evaluate(ctl, ap, t, state).ok, (j, ctl.problem.coeff_names[j])


def test_a_forced_solver_failure_is_survived_and_reported(landing, scenario):
    _, rep, state = _late_cycle(landing)
    ctl = DTLandingController(scenario, SynthesisConfig(max_iterations=1))
    ctl.a = rep.program.copy()
    ctl.last_good = rep.program.copy()
    ctl.force_failure_at = {1}
    cmd = ctl.commands(rep.time, state)
    assert ctl.last_report.mode == "FORCED_FAILURE"
    assert cmd == ctl.program_commands(rep.time, state)  # the last good program, in limits
    cmd2 = ctl.commands(rep.time + 0.1, state)
    assert ctl.last_report.mode in ("SOLVED", "TRACKING", "NOT_CONVERGED")
    assert all(np.isfinite(v) for v in cmd2.values())



@pytest.fixture(scope="module")
def drop_case():
    """The turbulent scenario without turbulence: a 200 kg ballast drop when the CV
    descends through 40 m (a segment boundary at an event of the plan), cold-started."""
    import dataclasses

    sc = load_scenario("msg_configs/scenarios/turbulent_landing.yaml")
    sc = dataclasses.replace(sc, wind=dataclasses.replace(sc.wind, turbulence="none"))
    from airship_sim.simulation import AirshipSimulator

    x0 = AirshipSimulator(sc).state
    ctl = DTLandingController(sc, SynthesisConfig(planning_tol=1e-13))
    ctl.commands(0.0, x0)
    return ctl, x0


def test_the_cold_start_with_a_ballast_drop_ahead_meets_the_terminal_conditions(drop_case):
    ctl, x0 = drop_case
    rep = ctl.reports[0]
    assert rep.constraint_norm <= 1e-8, rep
    path = ctl.predicted_path(0.0, x0)
    assert path[:, 2].min() < 40.0  # the plan descends through the drop altitude


def test_jacobian_through_a_ballast_drop_event_matches_central_differences(drop_case):
    # the drop's time moves with A: the next segment's seeds carry -f+ dtau/dA
    ctl, x0 = drop_case
    a = ctl.a.copy()
    ev = ctl.evaluate(a, 0.0, x0)
    for j in range(a.size):
        h = 1e-5
        ap, am = a.copy(), a.copy()
        ap[j] += h
        am[j] -= h
        ep, em = ctl.evaluate(ap, 0.0, x0), ctl.evaluate(am, 0.0, x0)
        assert ep.ok and em.ok
        fd = (ep.constraints - em.constraints) / (2 * h)
        scale = max(float(np.max(np.abs(fd))), 1e-6)
        assert np.max(np.abs(ev.constraint_jacobian[:, j] - fd)) <= 1e-6 * scale, j
        fd_cost = (ep.cost - em.cost) / (2 * h)
        assert ev.cost_gradient[j] == pytest.approx(fd_cost, rel=1e-6, abs=1e-9), j
