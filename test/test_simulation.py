"""The tick-driven simulator: ballast drop (eq. 7), touchdown event, limits, the
closed-loop API, and accuracy against scipy DOP853 (DT) and RK4's 4th order."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from airship_sim.control import Command, ControlInfo
from airship_sim.scenario import BallastDropConfig, Scenario, load_scenario, scenario_dir
from airship_sim.simulation import (
    IDX,
    LIMIT_TOL,
    SWIVEL_LIMIT_EPS,
    AirshipSimulator,
    simulate,
    swivel_path,
    swivel_rate_limited_time,
    swivel_time_at,
)
from airship_sim.vehicle import MassProperties, drop_tank


@pytest.fixture(scope="module")
def descent() -> Scenario:
    return load_scenario(scenario_dir() / "landing_descent_600s.yaml")


@pytest.fixture(scope="module")
def mu90() -> Scenario:
    return load_scenario(scenario_dir() / "open_loop_mu90.yaml")


def _err(x: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(x - ref) / np.maximum(np.abs(ref), 1.0)))


def test_ballast_drop_at_altitude_crossing(descent: Scenario) -> None:
    res = simulate(descent)
    drops = [e for e in res.events if e.name == "ballast_drop"]
    assert len(drops) == 1
    ev = drops[0]
    bd = descent.ballast_drop
    assert bd is not None
    # located on the series: the CV is exactly at the drop altitude
    assert -ev.state[IDX["z_e"]] == pytest.approx(bd.altitude, abs=1e-9)
    i = int(np.flatnonzero(res.t == ev.time)[0])
    assert np.all(-res.series("z_e")[:i] > bd.altitude)
    # the ship was sinking and climbs afterwards (less heavy, same thrust)
    h = -res.series("z_e")
    t = res.t
    sink_before = (h[i] - h[i - 30]) / (t[i] - t[i - 30])
    rise_after = (h[-1] - h[i + 100]) / (t[-1] - t[i + 100])
    assert sink_before < -0.2 and rise_after > 0.1
    assert h[-1] > bd.altitude + 20.0


def test_ballast_drop_steps_mass_cg_inertia_velocities_continuous(descent: Scenario) -> None:
    sc = dataclasses.replace(descent, ballast_drop=BallastDropConfig(
        trigger="time", tank="main_tank", mass=350.0, time=20.5))
    sim = AirshipSimulator(sc)
    before = sim.mass
    cmd = Command(side_swivel=math.pi / 2, side_lever=0.33)
    step = sim.advance(20.0, cmd)
    assert not step.events and sim.mass == before
    x_before = step.state
    step = sim.advance(21.0, cmd)
    assert [e.name for e in step.events] == ["ballast_drop"]
    ev = step.events[0]
    assert ev.time == pytest.approx(20.5, abs=1e-12)
    expected = drop_tank(before, sc.vehicle.ballast.main_tank, 0.5)
    assert sim.mass == expected
    assert sim.mass.mass == pytest.approx(before.mass - 350.0)
    tank = sc.vehicle.ballast.main_tank
    assert sim.mass.cg_z == pytest.approx((before.mass * before.cg_z
                                           - 350.0 * tank.position[1]) / sim.mass.mass)
    assert sim.mass.inertia_cv == pytest.approx(
        before.inertia_cv - 350.0 * (tank.position[0] ** 2 + tank.position[1] ** 2))
    # the parameter vector carries the new mass; the state is continuous at the drop
    names = sim._names
    assert sim.params[names.index("mass")] == pytest.approx(expected.mass)
    ref = AirshipSimulator(dataclasses.replace(sc, ballast_drop=None))
    ref.advance(20.0, cmd)
    x_nodrop = ref.advance(20.5, cmd).state
    np.testing.assert_allclose(ev.state, x_nodrop, rtol=1e-10, atol=1e-10)
    assert np.all(np.isfinite(x_before))


def test_touchdown_event_on_the_gear_height(mu90: Scenario) -> None:
    res = simulate(mu90)
    assert res.outcome == "touchdown" and res.events[-1].name == "touchdown"
    sim = AirshipSimulator(mu90)
    x = res.final_state
    assert sim._backend.gear_height(x, sim.params) == pytest.approx(0.0, abs=1e-9)
    assert np.all(-res.series("z_e")[:-1] > 7.0)
    td = res.touchdown
    assert td is not None and td.time == pytest.approx(res.t[-1])
    assert td.sink_rate > 0.5 and not td.within_limits and "sink_rate" in td.violations
    ref = simulate(mu90, integrator="dop853", rtol=1e-13, atol=1e-13, record=False)
    assert td.time == pytest.approx(ref.t[-1], abs=1e-6)
    assert _err(x, ref.final_state) < 1e-8


def test_controller_is_called_at_the_control_rate_and_limits_reported(
        mu90: Scenario) -> None:
    calls: list[float] = []

    def ctrl(t: float, state: np.ndarray, info: ControlInfo) -> Command:
        calls.append(t)
        assert info.time_to_go == pytest.approx(mu90.landing.landing_time - t)
        return Command(side_swivel=math.radians(150.0), side_lever=1.5, elevator=0.5)

    res = simulate(mu90, ctrl, max_time=30.0)
    assert res.outcome == "time_limit"
    np.testing.assert_allclose(np.diff(calls), 0.1, atol=1e-12)
    assert len(calls) == 300
    assert {"command_clamped", "thrust_at_limit", "elevator_at_limit",
            "swivel_rate_limited", "swivel_at_limit"} <= res.limits_hit
    assert res.commands[-1, 0] == pytest.approx(math.radians(120.0))
    assert res.states.shape == (len(res.t), 10) and res.wind.shape == (len(res.t), 2)


def test_dt_matches_dop853_on_the_600s_landing_like_run(descent: Scenario) -> None:
    ref = simulate(descent, integrator="dop853", rtol=1e-13, atol=1e-13, record=False)
    res = simulate(descent, integrator="dt", tol=1e-12, record=False)
    assert res.outcome == ref.outcome == "time_limit" and res.t[-1] == 600.0
    assert [e.name for e in res.events] == [e.name for e in ref.events] == ["ballast_drop"]
    assert res.events[0].time == pytest.approx(ref.events[0].time, abs=1e-8)
    err = _err(res.final_state, ref.final_state)
    assert 0.0 < err < 1e-9


def test_rk4_converges_at_fourth_order(descent: Scenario) -> None:
    ref = simulate(descent, integrator="dop853", rtol=1e-13, atol=1e-13, max_time=100.0,
                   record=False).final_state
    errs = [_err(simulate(descent, integrator="rk4", rk4_step=1.0 / n, max_time=100.0,
                          record=False).final_state, ref) for n in (2, 4, 8)]
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    assert all(3.7 < p < 4.4 for p in orders), (errs, orders)
    dt_err = _err(simulate(descent, max_time=100.0, record=False).final_state, ref)
    assert dt_err < 1e-10


def test_reset_and_bad_use(mu90: Scenario) -> None:
    sim = AirshipSimulator(mu90)
    with pytest.raises(ValueError, match="t_next"):
        sim.advance(0.0, Command())
    sim.advance(0.1, Command())
    first = sim.reset()
    assert first.t == 0.0 and sim.mass == MassProperties.from_config(
        mu90.vehicle).with_heaviness(mu90.initial.static_heaviness)
    with pytest.raises(ValueError, match="integrator"):
        AirshipSimulator(mu90, integrator="euler")


# --- piecewise-analytic runs, segment ticks, exact limit onsets ---------------------------


@pytest.fixture(scope="module")
def segments() -> Scenario:
    return load_scenario(scenario_dir() / "landing_segments_600s.yaml")


def test_dt_matches_dop853_on_the_600s_piecewise_analytic_landing(segments: Scenario) -> None:
    """The headline run of the benchmark: schedule, two analytic gusts, drop at 60 m,
    touchdown; 8 ticks only; DT against DOP853 at 1e-13 (the issue asks 1e-8)."""
    ref = simulate(segments, integrator="dop853", rtol=1e-13, atol=1e-13, record=False,
                   ticks="segments")
    res = simulate(segments, tol=1e-12, record=False, ticks="segments")
    assert res.outcome == ref.outcome == "touchdown"
    assert [e.name for e in res.events] == [e.name for e in ref.events] == [
        "ballast_drop", "touchdown"]
    for a, b in zip(res.events, ref.events, strict=True):
        assert a.time == pytest.approx(b.time, abs=1e-8)
    assert 500.0 < res.events[-1].time < 600.0
    drop = res.events[0]
    bd = segments.ballast_drop
    assert bd is not None and -drop.state[IDX["z_e"]] == pytest.approx(bd.altitude, abs=1e-9)
    assert 0.0 < _err(res.final_state, ref.final_state) < 1e-9
    td = res.touchdown
    assert td is not None and 0.0 < td.sink_rate < 0.5
    assert res.n_steps < 250  # natural steps: seconds long, not capped by 1 s ticks


@pytest.mark.parametrize("order", [18, 24])
def test_dt_at_a_given_order_on_the_piecewise_analytic_landing(segments: Scenario,
                                                              order: int) -> None:
    """The simulator passes ``order`` to the DT (the adaptive mode at a given order): the
    same landing as DOP853 at 1e-13, in fewer steps than the Jorba-Zou rule's at that
    tol (order 18)."""
    ref = simulate(segments, integrator="dop853", rtol=1e-13, atol=1e-13, record=False,
                   ticks="segments")
    jz = simulate(segments, tol=1e-14, record=False, ticks="segments")
    res = simulate(segments, tol=1e-14, order=order, record=False, ticks="segments")
    assert res.outcome == "touchdown"
    assert [e.name for e in res.events] == ["ballast_drop", "touchdown"]
    for a, b in zip(res.events, ref.events, strict=True):
        assert a.time == pytest.approx(b.time, abs=1e-8)
    assert _err(res.final_state, ref.final_state) < 1e-9
    assert res.n_steps < jz.n_steps
    sim = AirshipSimulator(segments, tol=1e-12, order=order)
    sim.advance(1.0, Command(side_swivel=segments.initial.side_swivel))
    assert sim._backend._ig is not None and sim._backend._ig.order == order  # type: ignore[attr-defined]


def test_segment_ticks_equal_control_ticks_without_turbulence(segments: Scenario) -> None:
    """Long ticks lose nothing: the gusts are analytic inputs, the commands constant."""
    long = simulate(segments, ticks="segments", record=False)
    short = simulate(segments, ticks="control", record=False)
    assert _err(long.final_state, short.final_state) < 1e-9
    assert long.events[-1].time == pytest.approx(short.events[-1].time, abs=1e-8)
    with pytest.raises(ValueError, match="turbulence"):
        simulate(load_scenario(scenario_dir() / "landing_descent_600s.yaml"),
                 ticks="segments")
    with pytest.raises(ValueError, match="ticks"):
        simulate(segments, ticks="sometimes")


def test_open_loop_schedule_is_followed(segments: Scenario) -> None:
    res = simulate(segments, max_time=200.0)
    i = int(np.searchsorted(res.t, 150.0))
    sched = segments.open_loop_schedule
    assert len(sched) == 4 and [c.start for c in sched] == [0.0, 150.0, 300.0, 450.0]
    assert res.commands[i, 0] == pytest.approx(sched[0].side_swivel)
    assert res.commands[i + 1, 0] == pytest.approx(sched[1].side_swivel)
    assert res.series("mu_side")[-1] == pytest.approx(sched[1].side_swivel, abs=1e-9)


def test_swivel_closed_form_matches_the_integrated_servo(mu90: Scenario) -> None:
    sim = AirshipSimulator(mu90)
    lim = mu90.actuator_limits
    tau = mu90.vehicle.propulsion.swivel_time_constant
    mu0 = sim.state[IDX["mu_side"]]
    cmd = Command(side_swivel=math.radians(150.0), side_lever=0.3)  # clamped to 120 deg
    t = 0.0
    for t_next in (2.0, 9.0, 11.0, 20.0):
        step = sim.advance(t_next, cmd)
        t = t_next
        expected = swivel_path(mu0, lim.side_swivel_max, lim.swivel_rate, tau, t)
        assert step.state[IDX["mu_side"]] == pytest.approx(expected, abs=1e-10)
    # onset of the end stop: exact (arrival within SWIVEL_LIMIT_EPS), not a tick end
    res = simulate(mu90, lambda t, x, info: cmd, max_time=20.0)
    t_hit = res.limit_first_hit["swivel_at_limit"]
    a = lim.side_swivel_max - mu0
    t_lin = (a - lim.swivel_rate * tau) / lim.swivel_rate
    # (from the integrated swivel at the tick's start; near the stop it moves at
    # eps / tau = 2e-6 rad/s, so a 1e-16 rad state difference is 5e-11 s)
    assert t_hit == pytest.approx(t_lin + tau * math.log(lim.swivel_rate * tau
                                                         / SWIVEL_LIMIT_EPS), abs=1e-9)
    assert abs(swivel_path(mu0, lim.side_swivel_max, lim.swivel_rate, tau, t_hit)
               - lim.side_swivel_max) == pytest.approx(SWIVEL_LIMIT_EPS, rel=1e-6)
    assert res.limit_first_hit["swivel_rate_limited"] == 0.0
    assert res.limit_first_hit["command_clamped"] == 0.0
    assert t_hit % mu90.control_period > 1e-6  # inside a tick
    # an unused rear engine resting at its 0 deg end, commanded there, hits nothing
    quiet = simulate(mu90, lambda t, x, info: Command(side_swivel=math.radians(90.0),
                                                      side_lever=0.3), max_time=20.0)
    assert "swivel_at_limit" not in quiet.limits_hit


def test_commands_beyond_the_limits_are_counted_before_the_clamp(mu90: Scenario) -> None:
    """Every command with an entry beyond its limit by more than LIMIT_TOL counts once;
    commands at the limits (or beyond by less than LIMIT_TOL) count none."""
    lim = mu90.actuator_limits
    beyond = [Command(side_swivel=math.radians(150.0), side_lever=0.3),
              Command(side_swivel=1.0, side_lever=lim.lever_max + 1e-8),
              Command(side_swivel=1.0, side_lever=0.3, rear_lever=lim.lever_min - 0.1),
              Command(side_swivel=1.0, side_lever=0.3, elevator=-lim.elevator - 1e-6),
              Command(side_swivel=1.0, side_lever=0.3, rear_swivel=lim.rear_swivel_max + 1.0)]
    for cmd in beyond:
        res = simulate(mu90, lambda t, x, info, c=cmd: c, max_time=5.0)
        assert res.actuator_limits_exceeded == 50, cmd
    at = Command(side_swivel=lim.side_swivel_max + 0.5 * LIMIT_TOL, side_lever=lim.lever_max,
                 rear_swivel=lim.rear_swivel_min, rear_lever=lim.lever_min,
                 elevator=lim.elevator)
    assert simulate(mu90, lambda t, x, info: at, max_time=5.0).actuator_limits_exceeded == 0
    # every other tick beyond: counted per command, not per tick of the run
    res = simulate(mu90, lambda t, x, info: beyond[0] if info.tick % 2 else at, max_time=5.0)
    assert res.actuator_limits_exceeded == 25
    sim = AirshipSimulator(mu90)
    sim.advance(0.1, beyond[1])
    sim.advance(0.2, at)
    assert sim.limits_exceeded == 1
    sim.reset()
    assert sim.limits_exceeded == 0


def test_time_at_the_limits_against_a_hand_computed_case(mu90: Scenario) -> None:
    """mu90: side swivel 70 deg, tau 0.5 s, 5 deg/s. Commanded to its 120 deg end it moves
    at the rate limit for (50 - 2.5) / 5 = 9.5 s and arrives within SWIVEL_LIMIT_EPS of the
    end tau ln(2.5 deg / eps) later; levers and elevator held at their limits for 20 s."""
    lim = mu90.actuator_limits
    cmd = Command(side_swivel=lim.side_swivel_max, side_lever=lim.lever_max,
                  rear_lever=lim.lever_min, elevator=-lim.elevator)
    res = simulate(mu90, lambda t, x, info: cmd, max_time=20.0)
    assert res.outcome == "time_limit" and res.actuator_limits_exceeded == 0
    t_lin = (math.radians(50.0) - math.radians(2.5)) / math.radians(5.0)
    assert t_lin == pytest.approx(9.5, abs=1e-12)
    arrival = t_lin + 0.5 * math.log(math.radians(2.5) / SWIVEL_LIMIT_EPS)
    assert arrival == pytest.approx(14.8418, abs=1e-4)
    assert res.swivel_rate_limited_time == pytest.approx(9.5, abs=1e-9)
    sat = res.saturated_time
    assert sat["side_swivel"] == pytest.approx(20.0 - arrival, abs=1e-8)
    assert sat["side_lever"] == pytest.approx(20.0, abs=1e-9)
    assert sat["rear_lever"] == pytest.approx(20.0, abs=1e-9)
    assert sat["elevator"] == pytest.approx(20.0, abs=1e-9)
    # within the limits everywhere: no time at any limit
    free = simulate(mu90, lambda t, x, info: Command(side_swivel=math.radians(71.0),
                                                     side_lever=0.3), max_time=5.0)
    assert free.saturated_time == dict.fromkeys(sat, 0.0)
    assert free.swivel_rate_limited_time == 0.0  # 1 deg < rate tau = 2.5 deg
    assert free.actuator_limits_exceeded == 0


def test_swivel_time_at_a_range_end_is_the_closed_forms_band_time() -> None:
    rate, tau, eps = math.radians(5.0), 0.5, SWIVEL_LIMIT_EPS
    top = math.radians(120.0)
    # leaving the end at the rate limit: eps / rate
    assert swivel_time_at(top, math.radians(90.0), top, rate, tau, 0.1) == pytest.approx(
        eps / rate, rel=1e-9)
    # resting at the end it is commanded to: the whole tick; far from it: none
    assert swivel_time_at(top, top, top, rate, tau, 0.1) == 0.1
    assert swivel_time_at(math.radians(60.0), math.radians(90.0), top, rate, tau, 5.0) == 0.0
    # arriving inside a short tick (the exponential phase only: 1 deg < rate tau)
    mu0 = top - math.radians(1.0)
    arrive = tau * math.log(math.radians(1.0) / eps)
    assert swivel_time_at(mu0, top, top, rate, tau, 10.0) == pytest.approx(10.0 - arrive,
                                                                          rel=1e-12)
    assert swivel_rate_limited_time(mu0, top, rate, tau, 10.0) == 0.0
    assert swivel_rate_limited_time(0.0, top, rate, tau, 10.0) == 10.0
    # against the closed form sampled finely
    mu0 = top - math.radians(3.0)
    ts = np.linspace(0.0, 12.0, 240_001)
    inside = np.array([abs(swivel_path(mu0, top, rate, tau, t) - top) <= eps for t in ts])
    sampled = inside.mean() * 12.0
    assert swivel_time_at(mu0, top, top, rate, tau, 12.0) == pytest.approx(sampled, abs=1e-4)


def test_rk4_locates_the_drop_inside_long_legs(segments: Scenario) -> None:
    ref = simulate(segments, ticks="segments", record=False)
    rk = simulate(segments, ticks="segments", integrator="rk4", rk4_step=0.05, record=False)
    assert [e.name for e in rk.events] == ["ballast_drop", "touchdown"]
    for a, b in zip(rk.events, ref.events, strict=True):
        assert a.time == pytest.approx(b.time, abs=1e-6)
    assert _err(rk.final_state, ref.final_state) < 1e-9
