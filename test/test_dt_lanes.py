"""Derivative lanes and reused work arrays of the compiled kernel.

The derivative recurrences work on blocks of ``LANES`` directions (padded with
zero seeds) and the integrator keeps its spectra between calls without
clearing them. Each direction is an independent chain of the same arithmetic,
so a Jacobian column must not depend on which other directions ride along,
and a call must not depend on what an earlier call left in the arrays.
"""

from __future__ import annotations

import numpy as np

from airship_dt_control import dt
from airship_dt_control.dt import examples

T_END = 60.0
PARAMS = ("thrust", "mu", "c_mq", "mass", "i_y")


def _integrator() -> dt.TaylorIntegrator:
    return dt.TaylorIntegrator(examples.longitudinal_vehicle(), examples.VEHICLE_STATE0,
                               inputs=examples.vehicle_inputs(),
                               params=examples.VEHICLE_PARAMS, tol=1e-12)


def _run(ta: dt.TaylorIntegrator, sens: dt.Sensitivity | None) -> dt.Propagation:
    ta.state, ta.time = examples.VEHICLE_STATE0, 0.0
    return ta.propagate_until(T_END, sensitivities=sens)


def test_jacobian_columns_do_not_depend_on_the_other_directions() -> None:
    ta = _integrator()
    full = _run(ta, dt.Sensitivity(states="all", params=PARAMS))  # 11 directions, 3 blocks
    assert full.jacobian is not None and full.jacobian.shape == (6, 11)
    for col, p in enumerate(PARAMS):
        one = _run(ta, dt.Sensitivity(params=[p]))  # 1 direction padded to a block
        assert one.jacobian is not None
        assert np.array_equal(one.jacobian[:, 0], full.jacobian[:, 6 + col])
        assert np.array_equal(one.state, full.state)
    for s in range(6):
        one = _run(ta, dt.Sensitivity(states=[s]))
        assert one.jacobian is not None
        assert np.array_equal(one.jacobian[:, 0], full.jacobian[:, s])


def test_a_call_does_not_depend_on_what_earlier_calls_left() -> None:
    sens = dt.Sensitivity(states=["u", "theta"], params=["thrust", "c_mq", "mass"])
    fresh = _run(_integrator(), sens)
    ta = _integrator()
    _run(ta, dt.Sensitivity(states="all", params=PARAMS))
    _run(ta, None)
    ta.params = {**examples.VEHICLE_PARAMS, "mass": 12_000.0}
    _run(ta, dt.Sensitivity(params=["mu"]))
    ta.params = examples.VEHICLE_PARAMS
    again = _run(ta, sens)
    assert np.array_equal(again.state, fresh.state)
    assert again.jacobian is not None and fresh.jacobian is not None
    assert np.array_equal(again.jacobian, fresh.jacobian)
    assert np.array_equal(_run(ta, None).state, fresh.state)


def test_generated_derivative_recurrences_are_current() -> None:
    """_duals.py is generated from the templates of _recurrences (regenerate it
    with ``python -m airship_dt_control.dt._recurrences``)."""
    from pathlib import Path

    from airship_dt_control.dt import _recurrences

    path = Path(_recurrences.__file__).with_name("_duals.py")
    assert path.read_text() == _recurrences.duals_module_text()


def test_twelve_directions_through_a_terminal_event_match_one_at_a_time() -> None:
    """12 directions (one group of 12 lanes: the primal and derivative
    recurrences interleaved, the last order of the event's nodes too) against
    each direction alone (a group of 4): the same columns, bit for bit, of the
    Jacobian and of the event time's gradient."""
    ev = dt.Event("cross", lambda t, x, u, p: x.x * x.y - 0.3, direction=0)
    model = examples.kepler(events=(ev,))
    rng = np.random.default_rng(7)
    xs = rng.normal(size=(4, 12))
    ps = rng.normal(size=(1, 12))
    state0 = (1.0, 0.0, 0.0, 1.1)

    def run(cols: slice) -> dt.Propagation:
        ta = dt.TaylorIntegrator(model, state0, params={"mu": 1.0}, tol=1e-12)
        return ta.propagate_until(20.0, sensitivities=dt.Sensitivity(
            state_seed=xs[:, cols], param_seed=ps[:, cols]))

    full = run(slice(0, 12))
    assert full.terminal_event == "cross"
    assert full.jacobian is not None and full.event_time_gradient is not None
    for j in range(12):
        one = run(slice(j, j + 1))
        assert one.jacobian is not None and one.event_time_gradient is not None
        assert np.array_equal(one.state, full.state)
        assert np.array_equal(one.jacobian[:, 0], full.jacobian[:, j])
        assert one.event_time_gradient[0] == full.event_time_gradient[j]
