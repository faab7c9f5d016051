"""Bad input raises clear exceptions; expected numerical endings are outcomes.

* a NaN or infinite initial state, input or parameter: ValueError naming the
  index (and the name);
* wrong shapes, unknown names in a dict, bad options: ValueError;
* operations without a differential transformation in a model (abs, <, bool,
  math.floor, np.abs): TypeError naming the operation;
* a right-hand side with the wrong number of entries: ModelDefinitionError;
* divergence (x' = x^2 past its pole, x' = x^3 from a huge x0) and max_steps:
  NON_FINITE / STEP_LIMIT outcomes, never exceptions.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from airship_dt_control import dt
from airship_dt_control.dt import examples


def _growth_rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [p.a * x.x * x.x + p.b * x.x * x.x * x.x]


#: the same structure as test_dt_exact.GROWTH: the same (cached) kernel
GROWTH = dt.Model(_growth_rhs, ("x",), (), ("a", "b"), name="polynomial_growth")
VEHICLE = examples.longitudinal_vehicle()


def _vehicle(state: Any = examples.VEHICLE_STATE0, inputs: Any = None,
             params: Any = None) -> dt.TaylorIntegrator:
    return dt.TaylorIntegrator(
        VEHICLE, state, inputs=examples.vehicle_inputs() if inputs is None else inputs,
        params=examples.VEHICLE_PARAMS if params is None else params)


# --- non-finite values name their index ----------------------------------------------------
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_initial_state_names_the_index(bad: float) -> None:
    state = list(examples.VEHICLE_STATE0)
    state[4] = bad
    with pytest.raises(ValueError, match=r"state: entry 4 \(z\) is not finite"):
        _vehicle(state)
    ta = _vehicle()
    with pytest.raises(ValueError, match=r"entry 4 \(z\)"):
        ta.state = state


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_parameter_and_input_name_the_index(bad: float) -> None:
    params = dict(examples.VEHICLE_PARAMS)
    params["rho"] = bad
    i = VEHICLE.param_names.index("rho")
    with pytest.raises(ValueError, match=rf"params: entry {i} \(rho\) is not finite"):
        _vehicle(params=params)
    with pytest.raises(ValueError, match=r"inputs: entry 1 \(mu\) is not finite"):
        _vehicle(inputs=[3000.0, bad])
    with pytest.raises(ValueError, match=r"params: entry 1 \(b\) is not finite"):
        dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, bad])
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, 0.0])
    with pytest.raises(ValueError, match=r"entry 0 \(a\)"):
        ta.params = [bad, 0.0]


def test_batch_non_finite_entries_name_row_and_column() -> None:
    states = np.tile(examples.VEHICLE_STATE0, (4, 1))
    states[2, 1] = math.nan
    with pytest.raises(ValueError, match=r"states\[2, 1\] \(w\) is not finite"):
        dt.propagate_batch(VEHICLE, states, 1.0, inputs=examples.vehicle_inputs().values(),
                           params=list(examples.VEHICLE_PARAMS.values()))
    params = np.tile(list(examples.VEHICLE_PARAMS.values()), (4, 1))
    params[3, 0] = math.inf
    with pytest.raises(ValueError, match=r"params\[3, 0\] \(mass\) is not finite"):
        dt.propagate_batch(VEHICLE, np.tile(examples.VEHICLE_STATE0, (4, 1)), 1.0,
                           inputs=list(examples.vehicle_inputs().values()), params=params)


# --- shapes, names and options ----------------------------------------------------------------
def test_wrong_shapes_are_clear_errors() -> None:
    with pytest.raises(ValueError, match=r"state: expected shape \(6,\).*got shape \(5,\)"):
        _vehicle(examples.VEHICLE_STATE0[:5])
    with pytest.raises(ValueError, match=r"expected shape \(6,\).*got shape \(1, 6\)"):
        _vehicle([examples.VEHICLE_STATE0])
    with pytest.raises(ValueError, match=r"params: expected shape \(11,\)"):
        _vehicle(params=[1.0, 2.0])
    with pytest.raises(ValueError, match=r"inputs: 2 values are needed"):
        dt.TaylorIntegrator(VEHICLE, examples.VEHICLE_STATE0,
                            params=examples.VEHICLE_PARAMS)
    with pytest.raises(ValueError, match=r"cannot read"):
        _vehicle(["a", 1, 2, 3, 4, 5])
    with pytest.raises(ValueError, match=r"states: expected shape \(N, 6\), got \(6,\)"):
        dt.propagate_batch(VEHICLE, examples.VEHICLE_STATE0, 1.0)
    with pytest.raises(ValueError, match=r"params: expected shape \(11,\) or \(3, 11\)"):
        dt.propagate_batch(VEHICLE, np.tile(examples.VEHICLE_STATE0, (3, 1)), 1.0,
                           inputs=[1.0, 0.0], params=np.ones((2, 11)))
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, 0.0])
    with pytest.raises(ValueError, match="non-empty 1-D"):
        ta.propagate_grid(np.ones((2, 2)))
    with pytest.raises(ValueError, match="sorted"):
        ta.propagate_grid([0.1, 0.05])


def test_unknown_and_missing_names_in_dicts() -> None:
    params = {**examples.VEHICLE_PARAMS, "bogus": 1.0}
    with pytest.raises(ValueError, match=r"params: unknown names \['bogus'\]"):
        _vehicle(params=params)
    params = dict(examples.VEHICLE_PARAMS)
    del params["rho"]
    with pytest.raises(ValueError, match=r"missing values for \['rho'\]"):
        _vehicle(params=params)
    with pytest.raises(ValueError, match=r"inputs: unknown names \['thrsut'\]"):
        _vehicle(inputs={"thrsut": 1.0, "mu": 0.0})
    ta = _vehicle()
    with pytest.raises(ValueError, match="unknown input or parameter 'drag'"):
        ta.propagate_for(1.0, sensitivities=dt.Sensitivity(params=["drag"]))
    with pytest.raises(ValueError, match="unknown state 'alpha'"):
        ta.propagate_for(1.0, sensitivities=dt.Sensitivity(states=["alpha"]))
    with pytest.raises(ValueError, match="index 6 out of range"):
        ta.propagate_for(1.0, sensitivities=dt.Sensitivity(states=[6]))


def test_bad_options() -> None:
    with pytest.raises(ValueError, match="tol must be in"):
        dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, 0.0], tol=0.0)
    with pytest.raises(ValueError, match="both fixed_step and order"):
        dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, 0.0], order=5)
    with pytest.raises(ValueError, match="fixed_step must be finite"):
        dt.TaylorIntegrator(GROWTH, [1.0], params=[1.0, 0.0], order=5, fixed_step=-1.0)
    with pytest.raises(TypeError, match=r"model must be a dt\.Model"):
        dt.TaylorIntegrator("model", [1.0])  # type: ignore[arg-type]
    ta = dt.TaylorIntegrator(GROWTH, [0.5], params=[1.0, 0.0], time=1.0)
    with pytest.raises(ValueError, match="before the current time"):
        ta.propagate_until(0.5)
    with pytest.raises(ValueError, match="max_steps"):
        ta.propagate_until(2.0, max_steps=0)
    with pytest.raises(ValueError, match="time must be finite"):
        ta.time = math.nan
    with pytest.raises(ValueError, match="direction must be"):
        dt.Event("e", lambda t, x, u, p: x.x, direction=2)


# --- operations without a transformation ----------------------------------------------------
def _rhs_with(op: Callable[[Any], Any]) -> Callable[..., list[Any]]:
    def rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
        return [op(x.x)]

    return rhs


def _branch(v: Any) -> Any:
    if v:  # a truth test on a traced value
        return v
    return -v


@pytest.mark.parametrize(("op", "message"), [
    (abs, r"abs\(\)"),
    (lambda v: v < 0.0, "comparison"),
    (lambda v: 1.0 if v > 0.0 else -1.0, "comparison"),
    (bool, "truth test"),
    (_branch, "truth test"),
    (math.floor, r"floor\(\)"),
    (round, r"round\(\)"),
    (np.abs, "numpy.absolute"),
    (np.sign, "numpy.sign"),
    (lambda v: v % 2.0, "modulo"),
    (float, r"float\(\) conversion"),
])
def test_non_analytic_operation_raises_type_error_naming_it(op: Callable[[Any], Any],
                                                             message: str) -> None:
    model = dt.Model(_rhs_with(op), ("x",), name="non_analytic")
    with pytest.raises(TypeError, match=message) as info:
        dt.TaylorIntegrator(model, [1.0])
    assert isinstance(info.value, dt.NonAnalyticOperationError)
    # the float evaluation of the same function still works
    assert np.all(np.isfinite(model.rhs_float(0.0, [1.0]) * 0.0))


def test_rhs_with_the_wrong_number_of_entries() -> None:
    def rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
        return [x.v]

    model = dt.Model(rhs, ("x", "v"), name="short_rhs")
    with pytest.raises(dt.ModelDefinitionError, match="returned 1 values for 2 states"):
        dt.TaylorIntegrator(model, [1.0, 0.0])

    def rhs_none(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> Any:
        return None

    with pytest.raises(dt.ModelDefinitionError, match="expected a sequence"):
        dt.TaylorIntegrator(dt.Model(rhs_none, ("x",), name="none_rhs"), [1.0])

    def rhs_nan(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
        return [math.nan]

    with pytest.raises(dt.ModelDefinitionError, match="not an expression or a finite"):
        dt.TaylorIntegrator(dt.Model(rhs_nan, ("x",), name="nan_rhs"), [1.0])
    with pytest.raises(dt.ModelDefinitionError, match="duplicate names"):
        dt.Model(rhs, ("x", "x"))


# --- divergence is an outcome ------------------------------------------------------------------
def test_past_the_pole_ends_as_an_outcome() -> None:
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 1.0, "b": 0.0}, tol=1e-12)
    res = ta.propagate_until(2.0)
    assert res.outcome in (dt.Outcome.NON_FINITE, dt.Outcome.STEP_LIMIT)
    assert not res.ok
    # the numerical pole is shifted by the integration error (~1e-14 here): the
    # propagation ends with the last finite state, just at it
    assert abs(res.time - 1.0) < 1e-12 and np.all(np.isfinite(res.state))
    assert res.state[0] > 1e12


def test_cubic_blow_up_from_a_huge_state_is_non_finite() -> None:
    ta = dt.TaylorIntegrator(GROWTH, [1e200], params={"a": 0.0, "b": 1.0})
    res = ta.propagate_until(1.0)
    assert res.outcome is dt.Outcome.NON_FINITE
    assert res.state[0] == 1e200 and res.time == 0.0
    # x' = x^3, x0 = 1: pole at t = 1/2
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 0.0, "b": 1.0})
    res = ta.propagate_until(1.0, max_steps=100_000)
    assert res.outcome in (dt.Outcome.NON_FINITE, dt.Outcome.STEP_LIMIT)
    assert abs(res.time - 0.5) < 1e-12 and res.state[0] > 1e6


def test_max_steps_gives_step_limit() -> None:
    ta = dt.TaylorIntegrator(GROWTH, [1.0], params={"a": 1.0, "b": 0.0}, tol=1e-12)
    res = ta.propagate_until(0.99, max_steps=3)
    assert res.outcome is dt.Outcome.STEP_LIMIT and res.n_steps == 3
    assert 0.0 < res.time < 0.99
    assert res.state[0] == pytest.approx(1.0 / (1.0 - res.time), rel=1e-12)
    # and it goes on from there
    res2 = ta.propagate_until(0.99)
    assert res2.outcome is dt.Outcome.TIME_LIMIT
    assert res2.state[0] == pytest.approx(100.0, rel=1e-10)
