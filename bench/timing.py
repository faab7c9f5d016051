"""Wall-clock timing shared by the benchmarks."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

__all__ = ["best_time", "best_times_interleaved"]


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


def best_times_interleaved(fns: dict[str, Callable[[], Any]], rounds: int,
                           min_time: float) -> dict[str, float]:
    """The best wall time [s] of each of ``fns`` over ``rounds`` rounds, each round timing
    every function in turn for at least ``min_time`` seconds: a ratio of two of them then
    compares runs that met the same spells of a shared machine's load, where one block
    after the other can put a passing slowdown all on one side."""
    best = {name: float("inf") for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            best[name] = min(best[name], best_time(fn, 1, min_time=min_time))
    return best
