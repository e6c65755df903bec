"""Forward and inverse kinematics of the arm, on Pinocchio where it installs, else on NumPy."""

from app.robot.kinematics.backends import (
    BACKEND_VARIABLE,
    Backend,
    BackendUnavailable,
    available_backends,
    forced_backend,
    make_kinematics,
)
from app.robot.kinematics.base import CartesianAxis, IkResult, Kinematics, Pose

__all__ = [
    "BACKEND_VARIABLE",
    "Backend",
    "BackendUnavailable",
    "CartesianAxis",
    "IkResult",
    "Kinematics",
    "Pose",
    "available_backends",
    "forced_backend",
    "make_kinematics",
]
