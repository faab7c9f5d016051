"""Models: a right-hand side f(t, x, u, p) written once, traced into a graph.

A :class:`Model` holds the plain Python function of the equations of motion
(eq. 4 of the paper: dx/dt = f(t, x, u, v)), the names of its states, inputs
and parameters, optional running-cost integrands (the Phi of eq. 6) and events.
The same function is

* evaluated on floats by :meth:`Model.rhs_float` (checks, RK4 and DOP853
  comparators), and
* traced on :class:`~.expr.Expr` values by :meth:`Model.trace`, which gives the
  graph that :mod:`.codegen` compiles into the spectral model (eq. 9).

Inputs u and parameters p are both runtime values, constant over a call of the
integrator: they change between calls without recompiling. Inputs are the
commands and disturbances (thrust, swivel angle, gust coefficients, ...);
parameters are vehicle and segment data and control-law coefficients A.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import ModelDefinitionError
from .expr import Expr, Graph

__all__ = ["Event", "Model", "TracedModel", "Vars"]


class Vars(Sequence[Any]):
    """A read-only vector with names: ``v[0]``, ``v["theta"]`` and ``v.theta``.

    The model function receives its states, inputs and parameters as Vars,
    holding floats when evaluated and :class:`Expr` when traced.
    """

    __slots__ = ("_index", "_names", "_values")

    def __init__(self, names: Sequence[str], values: Sequence[Any]) -> None:
        if len(names) != len(values):
            raise ValueError(f"{len(values)} values for {len(names)} names {list(names)}")
        object.__setattr__(self, "_names", tuple(names))
        object.__setattr__(self, "_values", tuple(values))
        object.__setattr__(self, "_index", {n: i for i, n in enumerate(names)})

    def __len__(self) -> int:
        return len(self._values)

    def __getitem__(self, key: Any) -> Any:
        if isinstance(key, str):
            try:
                return self._values[self._index[key]]
            except KeyError:
                raise KeyError(f"no variable named {key!r}; names are {list(self._names)}") \
                    from None
        return self._values[key]

    def __getattr__(self, name: str) -> Any:
        try:
            return self._values[self._index[name]]
        except KeyError:
            raise AttributeError(
                f"no variable named {name!r}; names are {list(self._names)}"
            ) from None

    def __iter__(self) -> Iterator[Any]:
        return iter(self._values)

    @property
    def names(self) -> tuple[str, ...]:
        return self._names

    def __repr__(self) -> str:
        body = ", ".join(f"{n}={v!r}" for n, v in zip(self._names, self._values, strict=True))
        return f"Vars({body})"


RhsFunction = Callable[[Any, Vars, Vars, Vars], Sequence[Any]]
ScalarFunction = Callable[[Any, Vars, Vars, Vars], Any]


@dataclass(frozen=True)
class Event:
    """A zero crossing g(t, x, u, p) = 0, located on each step's polynomial.

    ``direction`` +1 counts only crossings from negative to positive, -1 only
    from positive to negative, 0 both. A ``terminal`` event ends the
    propagation at the crossing (with outcome TERMINAL_EVENT); a non-terminal
    one is recorded and the propagation goes on.
    """

    name: str
    function: ScalarFunction
    direction: int = 0
    terminal: bool = True

    def __post_init__(self) -> None:
        if self.direction not in (-1, 0, 1):
            raise ValueError(f"event {self.name!r}: direction must be -1, 0 or +1, "
                             f"got {self.direction!r}")
        if not callable(self.function):
            raise TypeError(f"event {self.name!r}: function is not callable")


@dataclass(frozen=True)
class TracedModel:
    """A model's graph with the node indices of what the kernel must compute.

    ``state_nodes``/``param_nodes``/``time_node`` are the leaves; ``rhs_nodes``
    the derivatives of the states, ``cost_nodes`` the running-cost integrands
    (integrated as quadrature states), ``event_nodes`` the event functions and
    ``switch_nodes`` the nodes whose branch is fixed per step (sgnsq, where).
    """

    graph: Graph
    n_states: int
    n_params: int  # inputs first, then parameters
    time_node: int
    state_nodes: tuple[int, ...]
    param_nodes: tuple[int, ...]
    rhs_nodes: tuple[int, ...]
    cost_nodes: tuple[int, ...]
    event_nodes: tuple[int, ...]
    switch_nodes: tuple[int, ...]


@dataclass
class Model:
    """An ODE dx/dt = f(t, x, u, p) written once over the engine's spectrum type.

    Parameters
    ----------
    rhs:
        ``rhs(t, x, u, p) -> sequence`` of dx/dt, one entry per state, written
        with ``+ - * /``, ``**`` and the functions of :mod:`airship_dt_control.dt`.
    state_names, input_names, param_names:
        Names of the entries of x, u and p (also their order).
    cost:
        Optional ``cost(t, x, u, p) -> sequence`` of running-cost integrands Phi
        (eq. 6). Their integrals over a propagation are carried as extra
        quadrature states (eq. 3) that take no part in step-size control.
    events:
        Zero crossings to locate on the series (see :class:`Event`).
    name:
        A name for messages and for the kernel cache.
    """

    rhs: RhsFunction
    state_names: Sequence[str]
    input_names: Sequence[str] = ()
    param_names: Sequence[str] = ()
    cost: Callable[[Any, Vars, Vars, Vars], Sequence[Any]] | None = None
    events: Sequence[Event] = ()
    name: str = "model"
    _traced: TracedModel | None = field(default=None, init=False, repr=False)
    _kernel: Any = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        self.state_names = tuple(self.state_names)
        self.input_names = tuple(self.input_names)
        self.param_names = tuple(self.param_names)
        self.events = tuple(self.events)
        all_names = [*self.state_names, *self.input_names, *self.param_names]
        if len(set(all_names)) != len(all_names):
            dup = sorted({n for n in all_names if all_names.count(n) > 1})
            raise ModelDefinitionError(f"model {self.name!r}: duplicate names {dup}")
        if not self.state_names:
            raise ModelDefinitionError(f"model {self.name!r}: no states")
        ev_names = [e.name for e in self.events]
        if len(set(ev_names)) != len(ev_names):
            raise ModelDefinitionError(f"model {self.name!r}: duplicate event names")

    @property
    def n_states(self) -> int:
        return len(self.state_names)

    @property
    def n_inputs(self) -> int:
        return len(self.input_names)

    @property
    def n_params(self) -> int:
        return len(self.param_names)

    @property
    def n_costs(self) -> int:
        return len(self.trace().cost_nodes)

    def kernel(self) -> Any:
        """The compiled kernel of this model (built once, then from the disk cache)."""
        if self._kernel is None:
            from .codegen import build_kernel

            self.trace()
            self._kernel = build_kernel(
                self.trace(), tuple(e.direction for e in self.events),
                tuple(e.terminal for e in self.events))
        return self._kernel

    # -- float evaluation ------------------------------------------------------
    def _vars(self, x: Any, u: Any, p: Any) -> tuple[Vars, Vars, Vars]:
        return (Vars(self.state_names, [float(v) for v in x]),
                Vars(self.input_names, [float(v) for v in u]),
                Vars(self.param_names, [float(v) for v in p]))

    def rhs_float(self, t: float, x: Any, u: Any = (), p: Any = ()) -> np.ndarray:
        """f(t, x, u, p) evaluated on floats, as an array of the state's length."""
        xv, uv, pv = self._vars(x, u, p)
        out = self.rhs(float(t), xv, uv, pv)
        return np.array([float(v) for v in out], dtype=float)

    def cost_float(self, t: float, x: Any, u: Any = (), p: Any = ()) -> np.ndarray:
        """The running-cost integrands Phi(t, x, u, p) on floats."""
        if self.cost is None:
            return np.zeros(0)
        xv, uv, pv = self._vars(x, u, p)
        return np.array([float(v) for v in self.cost(float(t), xv, uv, pv)], dtype=float)

    def event_float(self, index: int, t: float, x: Any, u: Any = (), p: Any = ()) -> float:
        """Event function ``index`` on floats."""
        xv, uv, pv = self._vars(x, u, p)
        return float(self.events[index].function(float(t), xv, uv, pv))

    # -- tracing ----------------------------------------------------------------
    def trace(self) -> TracedModel:
        """Trace rhs, cost and events into one graph (cached on the model)."""
        if self._traced is not None:
            return self._traced
        g = Graph()
        t = Expr(g, g.node("time"))
        xs = [Expr(g, g.node("state", (), i)) for i in range(self.n_states)]
        n_u = self.n_inputs
        us = [Expr(g, g.node("param", (), i)) for i in range(n_u)]
        ps = [Expr(g, g.node("param", (), n_u + i)) for i in range(self.n_params)]
        xv, uv, pv = (Vars(self.state_names, xs), Vars(self.input_names, us),
                      Vars(self.param_names, ps))

        def as_nodes(values: Any, what: str, expected: int | None) -> tuple[int, ...]:
            try:
                seq = list(values)
            except TypeError:
                raise ModelDefinitionError(
                    f"model {self.name!r}: {what} returned {type(values).__name__}, "
                    f"expected a sequence") from None
            if expected is not None and len(seq) != expected:
                raise ModelDefinitionError(
                    f"model {self.name!r}: {what} returned {len(seq)} values for "
                    f"{expected} states {list(self.state_names)}")
            nodes = []
            for k, v in enumerate(seq):
                if isinstance(v, Expr):
                    nodes.append(v.i)
                elif isinstance(v, (int, float, np.floating, np.integer)) and math.isfinite(v):
                    nodes.append(g.const(float(v)))
                else:
                    raise ModelDefinitionError(
                        f"model {self.name!r}: {what} entry {k} is {v!r}, not an "
                        f"expression or a finite number")
            return tuple(nodes)

        rhs_nodes = as_nodes(self.rhs(t, xv, uv, pv), "rhs", self.n_states)
        cost_nodes = (as_nodes(self.cost(t, xv, uv, pv), "cost", None)
                      if self.cost is not None else ())
        event_nodes = tuple(
            as_nodes([e.function(t, xv, uv, pv)], f"event {e.name!r}", 1)[0]
            for e in self.events)
        switch_nodes = tuple(i for i, op in enumerate(g.op) if op in ("sgnsq", "where"))
        self._traced = TracedModel(
            graph=g, n_states=self.n_states, n_params=n_u + self.n_params,
            time_node=t.i, state_nodes=tuple(x.i for x in xs),
            param_nodes=tuple(v.i for v in [*us, *ps]), rhs_nodes=rhs_nodes,
            cost_nodes=cost_nodes, event_nodes=event_nodes, switch_nodes=switch_nodes)
        return self._traced
