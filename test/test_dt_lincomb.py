"""Fused chains of linear nodes (codegen's linear-combination pass, AIRSHIP_DT_FUSE=1).

Time-varying sums, differences, negations and products or quotients by a node constant
over the step that have a single, linear consumer are written into their consumer's
expression instead of being rows of their own. The tests check

* the plan: shared intermediates and the kernel's outputs (state derivatives, costs,
  events, switch conditions) and the arguments of non-linear operations stay rows;
* that fused and unfused kernels give the same spectra (to 1e-14) and the same
  derivatives;
* that the derivatives through fused nodes match central differences.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from airship_dt_control import dt
from airship_dt_control.dt import codegen


def _rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    # chains of linear nodes with literal and parameter weights, a quotient by a
    # parameter, a shared intermediate (s) and a linear argument of sin/cos
    s = 2.0 * x.a - x.b / p.m + 0.5 * t
    f1 = -(s * p.k) + 3.0 * (x.b - x.c) / p.m - p.k * x.a
    f2 = (s - x.c) * p.m + dt.sin(0.3 * x.a - x.c + p.k)
    f3 = dt.cos(0.3 * x.a - x.c + p.k) * x.b - (x.a + x.b) * 0.25 + s * 1.5
    q = x.a - 2.0 * x.b  # a kink, not a jump: the flow stays differentiable
    return [f1 + 0.1 * f2, f2 - f3 / p.m, f3 + dt.where(q, q, 0.1 * q)]


def _cost(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
    return [(x.a - x.b) * p.k + dt.square(x.c)]


def _model(name: str) -> dt.Model:
    ev = dt.Event("low", lambda t, x, u, p: x.a - 3.0 * x.b + 10.0, direction=-1)
    return dt.Model(_rhs, ("a", "b", "c"), (), ("m", "k"), cost=_cost, events=[ev],
                    name=name)


X0 = [0.4, -0.2, 0.7]
PARAMS = {"m": 1.7, "k": 0.6}


def test_plan_keeps_shared_intermediates_and_outputs(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(codegen, "_FUSE_LINEAR", True)
    tm = _model("lincomb_plan").trace()
    g = tm.graph
    plan = codegen._fusion_plan(tm)
    assert plan.fused, "the model has chains to fuse"
    outputs = {*tm.rhs_nodes, *tm.cost_nodes, *tm.event_nodes,
               *(g.args[s][0] for s in tm.switch_nodes)}
    assert not plan.fused & outputs
    for i in plan.fused:
        users = {j for j in range(len(g)) if i in g.args[j]}
        assert len(users) == 1, f"node {i} has {len(users)} consumers"
        (user,) = users
        assert g.op[user] in ("add", "sub", "neg", "mul", "div")
        assert g.level[i] == 1
    # the sin/cos argument and s (used three times) stay rows
    sin_args = {g.args[i][0] for i, op in enumerate(g.op) if op in ("sin", "cos")}
    assert sin_args and not sin_args & plan.fused
    shared = [i for i in range(len(g)) if g.level[i] == 1 and g.op[i] in ("add", "sub")
              and len({j for j in range(len(g)) if i in g.args[j]}) > 1]
    assert shared and not set(shared) & plan.fused
    # every root inlines a fused node, every fused node reaches a root
    assert all(any(a in plan.fused for a in g.args[r]) for r in plan.roots)


def _run(model: dt.Model, x0: list[float], params: dict[str, float],
         sens: bool) -> tuple[dt.TaylorIntegrator, Any]:
    ta = dt.TaylorIntegrator(model, x0, params=params, tol=1e-14)
    res = ta.propagate_until(
        1.5, sensitivities=dt.Sensitivity(states="all", params=["m", "k"]) if sens else None)
    return ta, res


@pytest.fixture(scope="module")
def pair() -> tuple[dt.Model, dt.Model]:
    mp = pytest.MonkeyPatch()
    plain = _model("lincomb_unfused")
    try:
        mp.setattr(codegen, "_FUSE_LINEAR", False)
        plain.kernel()
    finally:
        mp.undo()
    fused = _model("lincomb_fused")
    try:
        mp.setattr(codegen, "_FUSE_LINEAR", True)
        fused.kernel()
    finally:
        mp.undo()
    assert fused.kernel().path != plain.kernel().path
    return fused, plain


def test_fused_and_unfused_spectra_agree(pair: tuple[dt.Model, dt.Model]) -> None:
    fused, plain = pair
    ta_f, res_f = _run(fused, X0, PARAMS, sens=True)
    ta_p, res_p = _run(plain, X0, PARAMS, sens=True)
    assert res_f.outcome == res_p.outcome
    assert res_f.n_steps == res_p.n_steps
    cf, cp = ta_f.last_step_coefficients, ta_p.last_step_coefficients
    assert cf.shape == cp.shape
    np.testing.assert_allclose(cf, cp, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(res_f.state, res_p.state, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(res_f.cost, res_p.cost, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(res_f.jacobian, res_p.jacobian, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(res_f.cost_jacobian, res_p.cost_jacobian,
                               rtol=1e-13, atol=1e-13)


def test_derivatives_through_fused_nodes_match_central_differences(
        pair: tuple[dt.Model, dt.Model]) -> None:
    fused, _ = pair
    _, res = _run(fused, X0, PARAMS, sens=True)
    jac = np.asarray(res.jacobian)
    eps = 1e-6
    base = [*X0, PARAMS["m"], PARAMS["k"]]
    for j in range(len(base)):
        up, dn = list(base), list(base)
        up[j] += eps
        dn[j] -= eps
        r_up = _run(fused, up[:3], {"m": up[3], "k": up[4]}, sens=False)[1]
        r_dn = _run(fused, dn[:3], {"m": dn[3], "k": dn[4]}, sens=False)[1]
        fd = (np.asarray(r_up.state) - np.asarray(r_dn.state)) / (2 * eps)
        np.testing.assert_allclose(jac[:, j], fd, rtol=1e-6, atol=1e-7,
                                   err_msg=f"direction {j}")


def test_switch_constant_over_the_call_is_no_switch_of_the_step() -> None:
    """A where/sign_square of parameters only takes its branch once per call."""
    def rhs(t: Any, x: dt.Vars, u: dt.Vars, p: dt.Vars) -> list[Any]:
        gain = dt.where(p.s, p.k, -2.0 * p.k) + dt.sign_square(p.k - 1.0)
        return [gain * x.y + dt.where(x.y + 10.0, 0.0, 1.0)]

    model = dt.Model(rhs, ("y",), (), ("s", "k"), name="constant_switches")
    assert len(model.trace().switch_nodes) == 3
    assert model.kernel().n_switches == 1
    for s_val, gain in ((1.0, 0.3 - 0.49), (-1.0, -0.6 - 0.49)):
        ta = dt.TaylorIntegrator(model, [1.0], params={"s": s_val, "k": 0.3}, tol=1e-14)
        res = ta.propagate_until(2.0)
        # y + 10 stays positive: y = exp(gain t)
        assert res.state[0] == pytest.approx(np.exp(gain * 2.0), rel=1e-12)
