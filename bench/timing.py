"""Wall-clock timing shared by the benchmarks."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

__all__ = ["best_time"]


def best_time(fn: Callable[[], Any], repeats: int, min_time: float = 0.0) -> float:
    """The best wall time of ``fn()`` [s] over at least ``repeats`` calls, the calls
    spanning at least ``min_time`` seconds in all (so that short runs meet as many
    moments of a shared machine's load as long ones)."""
    best = float("inf")
    n = 0
    start = time.perf_counter()
    while n < repeats or time.perf_counter() - start < min_time:
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
        n += 1
    return best
