"""What every kinematics backend offers: poses in mm and degrees, forward and inverse kinematics."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Protocol

import numpy as np


@dataclass(frozen=True, slots=True)
class Pose:
    """TCP pose in the base frame: X Y Z (mm), A B C Z-Y-Z Euler angles (°), D auxiliary (carried through)."""

    x: float
    y: float
    z: float
    a: float
    b: float
    c: float
    d: float = 0.0

    def as_tuple(self) -> tuple[float, float, float, float, float, float]:
        return (self.x, self.y, self.z, self.a, self.b, self.c)


class CartesianAxis(Enum):
    """The six Cartesian jog directions of `TX+` … `TC-`."""

    X = "X"
    Y = "Y"
    Z = "Z"
    A = "A"
    B = "B"
    C = "C"

    @property
    def is_linear(self) -> bool:
        return self in (CartesianAxis.X, CartesianAxis.Y, CartesianAxis.Z)


class IkMethod(Enum):
    CLOSED_FORM = "closed-form"
    DLS = "dls"  # damped least squares, the numeric fallback


@dataclass(frozen=True, slots=True)
class IkResult:
    """Joint angles (°) nearest the seed within the limits, or `joints is None` when unreachable."""

    joints: tuple[float, ...] | None
    position_error_mm: float
    orientation_error_deg: float
    method: IkMethod
    iterations: int = 0

    @property
    def reachable(self) -> bool:
        return self.joints is not None


class Kinematics(Protocol):
    """Implemented by the Pinocchio and the NumPy backend; both pass the same tests."""

    name: str

    def fk(self, joints_deg: Sequence[float]) -> Pose: ...

    def frames(self, joints_deg: Sequence[float]) -> list[np.ndarray]:
        """4×4 placements (mm) of the base, J1…J6 frames and the TCP: eight matrices, for drawing the arm."""
        ...

    def ik(self, target: Pose, seed: Sequence[float]) -> IkResult: ...

    def reachable(self, target: Pose, seed: Sequence[float] | None = None) -> bool: ...

    def cartesian_step(
        self, joints_deg: Sequence[float], axis: CartesianAxis, rate: float, dt: float
    ) -> tuple[float, ...] | None:
        """Joints after moving the TCP along a base axis at `rate` mm/s (X Y Z) or turning it at `rate` °/s
        (A B C) for `dt` seconds; None where that would leave the reachable space or the joint limits."""
        ...

    def follow(self, joints_deg: Sequence[float], target: Pose) -> tuple[float, ...] | None:
        """Joints (°) at `target` reached from `joints_deg` by Newton steps, so in the same posture, the joint
        limits not applied (to tell which joint a short move would carry past its limit); None where the
        steps do not converge. Meant for short moves."""
        ...
