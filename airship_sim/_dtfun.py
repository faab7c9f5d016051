"""The DT engine's elementary functions, re-exported for the physics modules.

Physics is written only with + - * /, ** and these functions, so that the same
code runs on floats and on traced expressions (see airship_dt_control.dt.expr).
"""

from __future__ import annotations

from typing import Any

from airship_dt_control.dt import cos, sign_square, sin, sqrt, where

__all__ = ["clamp", "cos", "sign_square", "sin", "sqrt", "where"]


def clamp(x: Any, low: Any, high: Any) -> Any:
    """x limited to [low, high] with two switches (events at x = high and x = low)."""
    return where(x - high, high, where(low - x, low, x))
