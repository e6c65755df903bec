"""Damped least squares on the TCP Jacobian: the inverse kinematics that works for any chain.

Levenberg–Marquardt with adaptive damping (less after a step that helped, more after one that did not).
From each seed it first descends freely and keeps the solution where whole turns bring every joint
within its limits; else it descends again with the joints held within the limits (a joint on a limit
that the step pushes outwards is held there and the step solved for the others). Free descents find
some solution more often; bounded ones end nearest the target within the limits. Restarts from further
seeds while a start fails."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from app.robot.kinematics.chain import Chain
from app.robot.kinematics.pose_error import pose_error

_EYE = np.eye(6)
_UNBOUNDED_LOW = np.full(6, -np.inf)
_UNBOUNDED_HIGH = np.full(6, np.inf)
# Free solutions this close (rad) outside a limit count as on it.
_TURN_SLACK = 1e-9


@dataclass(frozen=True, slots=True)
class DlsOutcome:
    """The best joints (rad) found, their remaining errors, and the iterations spent over all starts."""

    joints: tuple[float, ...]
    position_error_mm: float
    orientation_error_rad: float
    iterations: int
    converged: bool


@dataclass(frozen=True, slots=True)
class DlsSettings:
    position_tolerance_mm: float = 1e-6
    orientation_tolerance_rad: float = math.radians(1e-6)
    length_scale_mm: float = 500.0  # weighs 1 rad of orientation error like this many mm
    max_iterations: int = 60  # per start
    initial_damping: float = 1e-3  # relative to the mean diagonal of JᵀJ
    max_damping: float = 1e4
    stall_iterations: int = 6  # a start ends when its error fell by less than 1e-6 over this many
    free_descent: bool = True  # try each seed without bounds first (see the module's docstring)


def solve_dls(
    chain: Chain,
    target_rotation: np.ndarray,
    target_position: np.ndarray,
    seeds: Iterable[Sequence[float]],
    lower: np.ndarray,
    upper: np.ndarray,
    settings: DlsSettings = DlsSettings(),
) -> DlsOutcome:
    """Try each seed (rad) in turn until one reaches the target within the limits; else the outcome that
    came nearest it within the limits."""
    best: DlsOutcome | None = None
    spent = 0
    for seed in seeds:
        if settings.free_descent:
            free = _descend(
                chain, target_rotation, target_position, seed, _UNBOUNDED_LOW, _UNBOUNDED_HIGH, settings
            )
            spent += free.iterations
            turned = _turned_into(free.joints, lower, upper) if free.converged else None
            if turned is not None:
                return DlsOutcome(turned, free.position_error_mm, free.orientation_error_rad, spent, True)
        outcome = _descend(chain, target_rotation, target_position, seed, lower, upper, settings)
        spent += outcome.iterations
        if best is None or _cost(outcome, settings) < _cost(best, settings):
            best = outcome
        if outcome.converged:
            break
    if best is None:
        raise ValueError("solve_dls needs at least one seed")
    return DlsOutcome(best.joints, best.position_error_mm, best.orientation_error_rad, spent, best.converged)


def _turned_into(joints: Sequence[float], lower: np.ndarray, upper: np.ndarray) -> tuple[float, ...] | None:
    """The joints (rad), each turned by the fewest whole turns that bring it within its limits; None where
    some joint fits at no turn."""
    turned = []
    for q, lo, hi in zip(joints, lower.tolist(), upper.tolist(), strict=True):
        k_low = math.ceil((lo - _TURN_SLACK - q) / math.tau)
        k_high = math.floor((hi + _TURN_SLACK - q) / math.tau)
        if k_low > k_high:
            return None
        k = min(max(0, k_low), k_high)
        turned.append(min(max(q + math.tau * k, lo), hi))
    return tuple(turned)


def _cost(outcome: DlsOutcome, settings: DlsSettings) -> float:
    return outcome.position_error_mm + settings.length_scale_mm * outcome.orientation_error_rad


def _descend(
    chain: Chain,
    target_rotation: np.ndarray,
    target_position: np.ndarray,
    seed: Sequence[float],
    lower: np.ndarray,
    upper: np.ndarray,
    settings: DlsSettings,
) -> DlsOutcome:
    scale = settings.length_scale_mm
    weights = np.array([1.0, 1.0, 1.0, scale, scale, scale])
    position_goal = settings.position_tolerance_mm**2
    orientation_goal = settings.orientation_tolerance_rad**2

    def evaluate(q: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        rotation, position, jacobian = chain.tcp_jacobian(q)
        dp, dr = pose_error(target_rotation, target_position, rotation, position)
        return jacobian * weights[:, None], np.concatenate((dp, dr * scale)), float(dp @ dp), float(dr @ dr)

    q = np.minimum(np.maximum(np.asarray(seed, dtype=float), lower), upper)
    jacobian, error, dp2, dr2 = evaluate(q)
    cost = float(error @ error)
    damping = settings.initial_damping
    reference_cost, since_reference = cost, 0
    iterations = 0
    while iterations < settings.max_iterations and not (dp2 <= position_goal and dr2 <= orientation_goal):
        iterations += 1
        step = _damped_step(jacobian, error, damping, q, lower, upper)
        trial = np.minimum(np.maximum(q + step, lower), upper)
        t_jacobian, t_error, t_dp2, t_dr2 = evaluate(trial)
        t_cost = float(t_error @ t_error)
        if t_cost < cost:
            q, jacobian, error, dp2, dr2, cost = trial, t_jacobian, t_error, t_dp2, t_dr2, t_cost
            damping = max(damping / 10.0, 1e-9)
        else:
            damping *= 10.0
            if damping > settings.max_damping:
                break
        since_reference += 1
        if cost < reference_cost * (1.0 - 1e-6):
            reference_cost, since_reference = cost, 0
        elif since_reference >= settings.stall_iterations:
            break
    return DlsOutcome(
        tuple(q.tolist()),
        math.sqrt(dp2),
        math.sqrt(dr2),
        iterations,
        dp2 <= position_goal and dr2 <= orientation_goal,
    )


def _damped_step(
    jacobian: np.ndarray,
    error: np.ndarray,
    damping: float,
    q: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
) -> np.ndarray:
    """(JᵀJ + μI)⁻¹Jᵀe, with the joints that sit on a limit and would be pushed past it held still."""
    normal = jacobian.T @ jacobian
    gradient = jacobian.T @ error
    mu = damping * max(float(normal.trace()) / 6.0, 1e-12)
    step = np.linalg.solve(normal + mu * _EYE, gradient)
    blocked = ((q <= lower) & (step < 0.0)) | ((q >= upper) & (step > 0.0))
    if blocked.any():
        # With the held joints' rows and columns cleared, the damping alone pins their step to zero.
        free = (~blocked).astype(float)
        step = np.linalg.solve(normal * np.outer(free, free) + mu * _EYE, gradient * free)
    return step
