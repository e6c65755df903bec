"""The error between two TCP placements: position (mm) and the rotation vector between orientations (rad)."""

from __future__ import annotations

import math

import numpy as np


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Axis × angle (rad) of a rotation matrix, angle in [0, π]: the logarithm of SO(3)."""
    (e00, e01, e02), (e10, e11, e12), (e20, e21, e22) = rotation.tolist()
    cos_angle = min(max((e00 + e11 + e22 - 1.0) / 2.0, -1.0), 1.0)
    skew = np.array([e21 - e12, e02 - e20, e10 - e01]) / 2.0
    sin_angle = math.sqrt(float(skew @ skew))
    angle = math.atan2(sin_angle, cos_angle)
    if sin_angle > 1e-6:
        return skew * (angle / sin_angle)
    if cos_angle > 0.0:
        return skew
    # Near a half turn the skew part vanishes; the symmetric part (1 − cos)·a·aᵀ gives the axis.
    symmetric = (rotation + rotation.T) / 2.0 - cos_angle * np.eye(3)
    k = int(np.argmax(np.diag(symmetric)))
    axis = symmetric[:, k] / math.sqrt(max(symmetric[k, k] * (1.0 - cos_angle), 1e-300))
    if float(axis @ skew) < 0.0:
        axis = -axis
    return axis * angle


def pose_error(
    target_rotation: np.ndarray, target_position: np.ndarray, rotation: np.ndarray, position: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """What takes the current placement to the target: a translation (mm) and a rotation vector (rad),
    both in base axes (the rotation applied on the left, as the Jacobian's angular rows are)."""
    return target_position - position, rotation_vector(target_rotation @ rotation.T)


def error_sizes(
    target_rotation: np.ndarray, target_position: np.ndarray, rotation: np.ndarray, position: np.ndarray
) -> tuple[float, float]:
    """Distance (mm) and rotation angle (°) between two placements."""
    (e00, e01, e02), (e10, e11, e12), (e20, e21, e22) = (target_rotation @ rotation.T).tolist()
    sin_angle = 0.5 * math.sqrt((e21 - e12) ** 2 + (e02 - e20) ** 2 + (e10 - e01) ** 2)
    angle = math.atan2(sin_angle, (e00 + e11 + e22 - 1.0) / 2.0)
    return math.dist(target_position.tolist(), position.tolist()), math.degrees(angle)
