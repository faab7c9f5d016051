"""Events located on the step's polynomial, against exact crossing times.

* a falling body z'' = -g from z(0) = h hits z = 0 at sqrt(2h/g) (thrown up with
  v0: the apex at v0/g, the ground at (v0 + sqrt(v0^2 + 2 g h))/g);
* the oscillator x = x0 cos(w t) + v0/w sin(w t): zero crossings up and down
  (non-terminal, recorded), level crossings with direction filters (terminal);
* restarting after a terminal event does not re-trigger it;
* the gradient of a terminal event's time (Propagation.event_time_gradient)
  against its closed form and central finite differences.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from airship_dt_control import dt


def _fall_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [x.v, -p.g]


FALL = dt.Model(
    _fall_rhs, ("z", "v"), (), ("g",),
    events=(dt.Event("apex", lambda t, x, u, p: x.v, direction=-1),
            dt.Event("ground", lambda t, x, u, p: x.z, direction=-1)),
    name="falling_body")
G = 9.81

#: oscillator levels that are never reached (amplitude 1): the event is off
OFF = 10.0


def _osc_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [x.v, -p.omega * p.omega * x.x]


OSC_EV = dt.Model(
    _osc_rhs, ("x", "v"), (), ("omega", "up_level", "down_level", "any_level"),
    events=(
        dt.Event("up", lambda t, x, u, p: x.x, direction=1, terminal=False),
        dt.Event("down", lambda t, x, u, p: x.x, direction=-1, terminal=False),
        dt.Event("any", lambda t, x, u, p: x.x, direction=0, terminal=False),
        dt.Event("stop_up", lambda t, x, u, p: x.x - p.up_level, direction=1),
        dt.Event("stop_down", lambda t, x, u, p: x.x - p.down_level, direction=-1),
        dt.Event("stop_any", lambda t, x, u, p: x.x - p.any_level, direction=0),
    ),
    name="oscillator_events")
W = 1.3


def _osc(x0: float = 1.0, v0: float = 0.0, *, omega: float = W, up: float = OFF,
         down: float = OFF, anyl: float = OFF, tol: float = 1e-15) -> dt.TaylorIntegrator:
    return dt.TaylorIntegrator(OSC_EV, [x0, v0], tol=tol, params={
        "omega": omega, "up_level": up, "down_level": down, "any_level": anyl})


# --- the falling body ---------------------------------------------------------------------
@pytest.mark.parametrize("h", [1.0, 100.0, 12345.0])
def test_falling_body_hits_ground_at_sqrt_2h_over_g(h: float) -> None:
    ta = dt.TaylorIntegrator(FALL, [h, 0.0], params=[G], tol=1e-12)
    res = ta.propagate_until(1e4)
    assert res.outcome is dt.Outcome.TERMINAL_EVENT
    assert res.terminal_event == "ground"
    t_hit = math.sqrt(2.0 * h / G)
    assert abs(res.time - t_hit) <= 1e-12 * max(1.0, t_hit)
    assert res.state[0] == pytest.approx(0.0, abs=1e-12 * h)
    assert res.state[1] == pytest.approx(-G * t_hit, rel=1e-13)
    assert res.events[-1] == dt.EventHit("ground", 1, res.time)
    # v(0) = 0 is the apex itself: it is not a crossing
    assert [e.name for e in res.events] == ["ground"]


def test_thrown_body_apex_then_ground_and_restart_does_not_retrigger() -> None:
    h, v0 = 20.0, 15.0
    ta = dt.TaylorIntegrator(FALL, [h, v0], params=[G], tol=1e-12)
    first = ta.propagate_until(100.0)
    assert first.outcome is dt.Outcome.TERMINAL_EVENT and first.terminal_event == "apex"
    assert abs(first.time - v0 / G) <= 1e-12
    assert first.state[0] == pytest.approx(h + v0**2 / (2 * G), rel=1e-14)
    assert first.state[1] == pytest.approx(0.0, abs=1e-12)
    # restart: the apex is where we stand; the next stop is the ground
    second = ta.propagate_until(100.0)
    assert second.outcome is dt.Outcome.TERMINAL_EVENT and second.terminal_event == "ground"
    t_ground = (v0 + math.sqrt(v0 * v0 + 2.0 * G * h)) / G
    assert abs(second.time - t_ground) <= 1e-12 * t_ground
    assert second.n_steps >= 1 and second.time > first.time + 1.0
    # and from the ground on, the body falls below z = 0 with no more events
    third = ta.propagate_until(10.0)
    assert third.outcome is dt.Outcome.TIME_LIMIT and third.events == ()
    assert third.state[0] == pytest.approx(h + v0 * 10.0 - 0.5 * G * 100.0, rel=1e-13)


def test_falling_body_event_time_gradient() -> None:
    """t_e = (v0 + sqrt(v0^2 + 2 g h)) / g: d/dh, d/dv0 and d/dg, closed form and
    central differences of the engine's event time."""
    h, v0 = 50.0, -3.0  # thrown down: no apex
    sens = dt.Sensitivity(states="all", params=["g"])
    ta = dt.TaylorIntegrator(FALL, [h, v0], params=[G], tol=1e-13)
    res = ta.propagate_until(100.0, sensitivities=sens)
    assert res.terminal_event == "ground" and res.event_time_gradient is not None
    s = math.sqrt(v0 * v0 + 2.0 * G * h)
    exact = np.array([1.0 / s, (1.0 + v0 / s) / G, h / (G * s) - (v0 + s) / G**2])
    np.testing.assert_allclose(res.event_time_gradient, exact, rtol=1e-12)

    def t_event(z0: float, vz0: float, g: float) -> float:
        r = dt.TaylorIntegrator(FALL, [z0, vz0], params=[g], tol=1e-13).propagate_until(100.0)
        assert r.terminal_event == "ground"
        return r.time

    base = (h, v0, G)
    for col in range(3):
        step = 1e-5 * max(1.0, abs(base[col]))
        hi = list(base)
        lo = list(base)
        hi[col] += step
        lo[col] -= step
        fd = (t_event(*hi) - t_event(*lo)) / (2.0 * step)
        assert res.event_time_gradient[col] == pytest.approx(fd, rel=1e-6)
    # the state at the event moves with the event time: z stays 0 for every seed
    assert res.jacobian is not None
    np.testing.assert_allclose(res.jacobian[0], 0.0, atol=1e-12)
    # v(t_e) = v0 - g t_e: dv/dh = -g dt/dh
    assert res.jacobian[1, 0] == pytest.approx(-G * exact[0], rel=1e-12)


# --- the oscillator: non-terminal crossings and direction filters ---------------------------
def test_non_terminal_crossings_recorded_with_exact_times() -> None:
    """x = cos(w t): down crossings at w t = pi/2 + 2 n pi, up at 3 pi/2 + 2 n pi."""
    ta = _osc()
    t_end = 30.0
    res = ta.propagate_until(t_end)
    assert res.outcome is dt.Outcome.TIME_LIMIT and res.terminal_event is None
    zeros = [(math.pi / 2 + n * math.pi) / W for n in range(20)]
    zeros = [z for z in zeros if z < t_end]
    downs, ups = zeros[0::2], zeros[1::2]
    got: dict[str, list[float]] = {"up": [], "down": [], "any": []}
    for e in res.events:
        got[e.name].append(e.time)
    assert set(got) == {"up", "down", "any"} and len(res.events) == 2 * len(zeros)
    np.testing.assert_allclose(got["down"], downs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got["up"], ups, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got["any"], zeros, rtol=0, atol=1e-12)
    assert res.state[0] == pytest.approx(math.cos(W * t_end), abs=1e-13)


def test_non_terminal_events_across_calls_and_from_a_zero() -> None:
    """Starting on a zero (x0 = 0) is no crossing; a crossing at a call boundary
    is recorded once."""
    ta = _osc(0.0, W)  # x = sin(w t)
    t1 = math.pi / W  # exactly the first zero after t = 0
    r1 = ta.propagate_until(t1)
    r2 = ta.propagate_until(2.5 * math.pi / W)
    times = [e.time for e in (*r1.events, *r2.events) if e.name == "any"]
    np.testing.assert_allclose(times, [math.pi / W, 2 * math.pi / W], rtol=0, atol=1e-12)
    assert all(e.time > 1e-9 for e in r1.events)


@pytest.mark.parametrize(("which", "level", "phase"), [
    ("stop_down", 0.5, math.pi / 3),       # x = cos: first down-crossing of 0.5
    ("stop_up", 0.5, 5 * math.pi / 3),     # the down-crossing at pi/3 is filtered out
    ("stop_any", -0.5, 2 * math.pi / 3),   # either way: the first crossing of -0.5
    ("stop_up", -0.5, 4 * math.pi / 3),
    ("stop_down", -0.5, 2 * math.pi / 3),
])
def test_terminal_event_direction_filter(which: str, level: float, phase: float) -> None:
    kw = {"stop_up": "up", "stop_down": "down", "stop_any": "anyl"}[which]
    ta = _osc(**{kw: level})
    res = ta.propagate_until(50.0)
    assert res.outcome is dt.Outcome.TERMINAL_EVENT and res.terminal_event == which
    assert abs(res.time - phase / W) <= 1e-12
    assert res.state[0] == pytest.approx(level, abs=1e-13)
    # non-terminal zero crossings before the stop are recorded too
    n_zero = sum(1 for n in range(4) if (math.pi / 2 + n * math.pi) < phase)
    assert sum(1 for e in res.events if e.name == "any") == n_zero


def test_terminal_restart_does_not_retrigger_immediately() -> None:
    ta = _osc(anyl=0.5)  # stop_any fires at both crossings of 0.5
    r1 = ta.propagate_until(50.0)
    assert r1.terminal_event == "stop_any" and abs(r1.time - math.pi / 3 / W) <= 1e-12
    r2 = ta.propagate_until(50.0)
    assert r2.terminal_event == "stop_any" and abs(r2.time - 5 * math.pi / 3 / W) <= 1e-12
    r3 = ta.propagate_until(50.0)
    assert r3.terminal_event == "stop_any" and abs(r3.time - 7 * math.pi / 3 / W) <= 1e-12
    # step() after a terminal stop makes progress too
    out, h = ta.step()
    assert h > 0.1 and out is dt.Outcome.DONE


def test_oscillator_event_time_gradient_vs_finite_differences() -> None:
    """x0 cos(w t) + v0/w sin(w t) = level: gradient in (x0, v0, w, level)."""
    x0, v0, level = 1.0, 0.3, 0.2
    sens = dt.Sensitivity(states="all", params=["omega", "down_level"])
    res = _osc(x0, v0, down=level, tol=1e-14).propagate_until(50.0, sensitivities=sens)
    assert res.terminal_event == "stop_down" and res.event_time_gradient is not None
    assert res.column_names == ("x0.x", "x0.v", "omega", "down_level")

    def t_event(vals: list[float]) -> float:
        r = _osc(vals[0], vals[1], omega=vals[2], down=vals[3], tol=1e-14).propagate_until(50.0)
        assert r.terminal_event == "stop_down"
        return r.time

    base = [x0, v0, W, level]
    fd = []
    for col in range(4):
        step = 1e-5
        hi, lo = list(base), list(base)
        hi[col] += step
        lo[col] -= step
        fd.append((t_event(hi) - t_event(lo)) / (2 * step))
    np.testing.assert_allclose(res.event_time_gradient, fd, rtol=1e-6)
    # and d t_e / d level = 1 / x'(t_e) exactly
    assert res.event_time_gradient[3] == pytest.approx(1.0 / res.state[1], rel=1e-12)
