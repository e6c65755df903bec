"""The 3D view's colours; how near its soft limit a joint runs: amber within 5 % of the span, red at it."""

from __future__ import annotations

from enum import Enum

from app.robot.params.model import JointLimit

NEAR_SHARE = 0.05  # of the span between the limits
AT_TOLERANCE_DEG = 1e-6

Rgba = tuple[float, float, float, float]

BACKGROUND: Rgba = (0.16, 0.17, 0.20, 1.0)
LINK: Rgba = (0.22, 0.50, 0.90, 1.0)  # steel blue: the arm
PEDESTAL: Rgba = (0.45, 0.47, 0.52, 1.0)
GHOST_ALPHA = 0.28
GHOST: Rgba = (0.75, 0.85, 1.0, GHOST_ALPHA)
AXIS_LINE: Rgba = (0.95, 0.95, 0.95, 0.8)
GRID: Rgba = (0.55, 0.57, 0.62, 0.45)
PATH_DASHED: Rgba = (0.85, 0.85, 0.85, 1.0)
PATH_SOLID: Rgba = (0.20, 0.90, 0.90, 1.0)
PATH_ARC: Rgba = (0.95, 0.45, 0.95, 1.0)
PATH_UNREACHABLE: Rgba = (1.0, 0.15, 0.15, 1.0)
TARGET: Rgba = (1.0, 1.0, 0.35, 1.0)


class LimitState(Enum):
    FREE = "free"
    NEAR = "near"  # within NEAR_SHARE of the span from a limit
    AT = "at"  # on a limit or past it


JOINT_COLOURS: dict[LimitState, Rgba] = {
    LimitState.FREE: (0.62, 0.64, 0.68, 1.0),
    LimitState.NEAR: (1.0, 0.70, 0.0, 1.0),  # amber
    LimitState.AT: (0.92, 0.10, 0.10, 1.0),
}


def limit_state(angle: float, limit: JointLimit) -> LimitState:
    if angle >= limit.positive - AT_TOLERANCE_DEG or angle <= limit.negative + AT_TOLERANCE_DEG:
        return LimitState.AT
    margin = NEAR_SHARE * abs(limit.positive - limit.negative)
    if angle >= limit.positive - margin or angle <= limit.negative + margin:
        return LimitState.NEAR
    return LimitState.FREE
