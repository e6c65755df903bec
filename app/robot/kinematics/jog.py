"""Where a Cartesian jog (`TX+` … `TC-`) takes the TCP in one step.

TX, TY, TZ move the TCP along the base axes. The turns keep the TCP where it is and change one of the
A B C angles, and nothing else: TA turns the tool about the base Z axis (A changes), TB tilts the tool
axis in its vertical plane, about the horizontal axis Rz(A)·Y (B changes), TC turns the tool about its
own axis (C changes)."""

from __future__ import annotations

import math

import numpy as np

from app.robot.kinematics.base import CartesianAxis
from app.robot.kinematics.orientation import abc_from_matrix, rot_y, rot_z

_LINEAR = {
    CartesianAxis.X: np.array([1.0, 0.0, 0.0]),
    CartesianAxis.Y: np.array([0.0, 1.0, 0.0]),
    CartesianAxis.Z: np.array([0.0, 0.0, 1.0]),
}


def jog_target(
    rotation: np.ndarray, position: np.ndarray, axis: CartesianAxis, amount: float
) -> tuple[np.ndarray, np.ndarray]:
    """The TCP placement after jogging `amount` mm (X Y Z) or degrees (A B C) along `axis`."""
    if axis.is_linear:
        return rotation, position + amount * _LINEAR[axis]
    turn = math.radians(amount)
    if axis is CartesianAxis.A:
        return rot_z(turn) @ rotation, position
    if axis is CartesianAxis.C:
        return rotation @ rot_z(turn), position
    # Rz(A)·Ry(B + t)·Rz(C) = [Rz(A)·Ry(t)·Rz(−A)]·R, with A read off the tool axis (also where
    # B is 0 or 180, as the A B C conversion reports it there).
    a = math.radians(abc_from_matrix(rotation)[0])
    return rot_z(a) @ rot_y(turn) @ rot_z(-a) @ rotation, position
