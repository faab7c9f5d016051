"""The differential-transformation (automatic Taylor series) engine.

Layers, bottom up:

* :mod:`.expr`: the spectrum/expression type and the elementary functions
  (dispatching on floats, arrays and traced expressions);
* :mod:`.model`: a model f(t, x, u, p) written once, traced into a graph;
* :mod:`.codegen`: the graph compiled into a numba kernel of recurrences
  (the spectral model, eq. 9 of the paper), cached on disk;
* :mod:`.integrator`: :class:`TaylorIntegrator` with fixed and adaptive
  steps, dense output, events, running-cost quadrature (eq. 3 and 6),
  sensitivities and batch propagation.
"""

from .errors import DTError, ModelDefinitionError, NonAnalyticOperationError
from .expr import (
    Expr,
    atan,
    atan2,
    cos,
    exp,
    log,
    power,
    sign_square,
    sin,
    sqrt,
    square,
    tan,
    tanh,
    where,
)
from .integrator import (
    EventHit,
    Outcome,
    Propagation,
    Sensitivity,
    TaylorIntegrator,
    propagate_batch,
    taylor_order,
)
from .model import Event, Model, Vars

__all__ = [
    "DTError",
    "Event",
    "EventHit",
    "Expr",
    "Model",
    "ModelDefinitionError",
    "NonAnalyticOperationError",
    "Outcome",
    "Propagation",
    "Sensitivity",
    "TaylorIntegrator",
    "Vars",
    "atan",
    "atan2",
    "cos",
    "exp",
    "log",
    "power",
    "propagate_batch",
    "sign_square",
    "sin",
    "sqrt",
    "square",
    "tan",
    "tanh",
    "taylor_order",
    "where",
]
