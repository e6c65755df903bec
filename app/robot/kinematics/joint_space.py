"""Choosing among joint solutions: 360° equivalents within the limits, and the one nearest a seed."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from app.robot.params.model import JointLimit

# Angles this close outside a limit (°) count as on it: closed-form solutions of poses taken at a limit
# land a rounding error away from it.
LIMIT_TOLERANCE_DEG = 1e-7


def nearest_equivalent(angle: float, seed: float, limit: JointLimit) -> float | None:
    """The angle + k·360° nearest `seed` within `limit` (°), or None where no turn of it fits."""
    return _nearest_turn(angle, seed, limit.negative, limit.positive)


def _nearest_turn(angle: float, seed: float, lo: float, hi: float) -> float | None:
    k_low = math.ceil((lo - LIMIT_TOLERANCE_DEG - angle) / 360.0)
    k_high = math.floor((hi + LIMIT_TOLERANCE_DEG - angle) / 360.0)
    if k_low > k_high:
        return None
    k = round((seed - angle) / 360.0)
    k = k_low if k < k_low else k_high if k > k_high else k
    moved = angle + 360.0 * k
    return lo if moved < lo else hi if moved > hi else moved


def distance_sq(first: Sequence[float], second: Sequence[float]) -> float:
    """Squared joint-space distance (°²)."""
    return sum((a - b) ** 2 for a, b in zip(first, second, strict=True))


def nearest_solution(
    candidates: Iterable[Sequence[float]], seed: Sequence[float], limits: Sequence[JointLimit]
) -> tuple[float, ...] | None:
    """Of the candidates (°), each joint turned by the multiple of 360° that brings it nearest the seed,
    the one within the limits nearest the seed; None where none fits. The per-joint choice is optimal
    since the squared distance is a sum over joints."""
    bounds = [(limit.negative, limit.positive) for limit in limits]
    best: tuple[float, ...] | None = None
    best_distance = math.inf
    for candidate in candidates:
        moved: list[float] = []
        distance = 0.0
        for angle, start, (lo, hi) in zip(candidate, seed, bounds, strict=True):
            if lo <= angle <= hi and abs(angle - start) <= 180.0:
                turned: float | None = angle  # already the nearest turn: the common case, kept cheap
            else:
                turned = _nearest_turn(angle, start, lo, hi)
                if turned is None:
                    break
            distance += (turned - start) ** 2
            if distance >= best_distance:
                break
            moved.append(turned)
        else:
            best, best_distance = tuple(moved), distance
    return best
