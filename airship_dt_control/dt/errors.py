"""Exceptions of the DT engine.

Expected numerical endings of a propagation (time limit, step limit, non-finite
state, terminal event) are :class:`~airship_dt_control.dt.integrator.Outcome`
values, never exceptions. The exceptions here are for misuse and bad input.
"""

from __future__ import annotations

__all__ = ["DTError", "ModelDefinitionError", "NonAnalyticOperationError"]


class DTError(Exception):
    """Base class of the engine's errors."""


class NonAnalyticOperationError(DTError, TypeError):
    """An operation the engine cannot transform was applied to a traced value.

    Raised, for example, by ``abs(x)``, ``x < 0`` or ``math.floor(x)`` on a
    traced expression: none has a differential transformation. The message
    names the operation and the analytic form to use instead.
    """


class ModelDefinitionError(DTError, ValueError):
    """A model function returned something that is not a valid right-hand side."""
