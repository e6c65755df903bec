"""The benchmark record: a name, a unit, a target, and a function that measures and returns one figure."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Benchmark:
    name: str
    unit: str
    target: str  # as printed, e.g. "< 150" or ">= 0.95"; "" where there is none
    measure: Callable[[], float]


def benchmark(name: str, unit: str, target: str = "") -> Callable[[Callable[[], float]], Benchmark]:
    """Decorate a function of no arguments that returns the figure."""

    def wrap(fn: Callable[[], float]) -> Benchmark:
        return Benchmark(name, unit, target, fn)

    return wrap


def median_seconds(fn: Callable[[], object], repeat: int, warmup: int = 3) -> float:
    """Median wall time of one call of `fn`, in seconds."""
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples)


def meets(value: float, target: str) -> bool | None:
    """Whether a figure meets a target such as `< 150` or `>= 0.95`; None where there is no target."""
    target = target.strip()
    for op in ("<=", ">=", "<", ">"):
        if target.startswith(op):
            bound = float(target[len(op) :])
            return {"<=": value <= bound, ">=": value >= bound, "<": value < bound, ">": value > bound}[op]
    return None
