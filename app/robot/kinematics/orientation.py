"""Rotation matrices and the controller's A B C angles (Z-Y-Z Euler, degrees) of protocol.md section 8."""

from __future__ import annotations

import math

import numpy as np

# Below this sin B the tool axis counts as straight up or down, where only A ± C is defined.
_GIMBAL_SIN = 1e-9


def normalize_deg(angle: float) -> float:
    """The same angle in (−180°, 180°]; −0.0 becomes 0.0 so that it never prints as `-0.000`."""
    wrapped = math.remainder(angle, 360.0)
    if wrapped <= -180.0:
        wrapped += 360.0
    return wrapped + 0.0


def rot_z(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def matrix_from_abc(a_deg: float, b_deg: float, c_deg: float) -> np.ndarray:
    """R = Rz(A) · Ry(B) · Rz(C)."""
    ca, sa = math.cos(math.radians(a_deg)), math.sin(math.radians(a_deg))
    cb, sb = math.cos(math.radians(b_deg)), math.sin(math.radians(b_deg))
    cc, sc = math.cos(math.radians(c_deg)), math.sin(math.radians(c_deg))
    return np.array(
        [
            [ca * cb * cc - sa * sc, -ca * cb * sc - sa * cc, ca * sb],
            [sa * cb * cc + ca * sc, -sa * cb * sc + ca * cc, sa * sb],
            [-sb * cc, sb * sc, cb],
        ]
    )


def abc_from_rows(
    r00: float, r01: float, r02: float, r10: float, r11: float, r12: float, r20: float, r21: float, r22: float
) -> tuple[float, float, float]:
    """A, B, C (°) of a rotation given by its entries: B in [0, 180], A and C in (−180, 180]; where B is 0
    or 180 only A ± C is defined, so C is 0 and the whole turn is in A."""
    sin_b = math.hypot(r02, r12)
    b = math.atan2(sin_b, r22)
    if sin_b > _GIMBAL_SIN:
        a = math.atan2(r12, r02)
        c = math.atan2(r21, -r20)
    elif r22 > 0.0:
        # R = Rz(A + C)
        a, c = math.atan2(r10, r00), 0.0
    else:
        # R = Rz(A − C) · Ry(180°) = [[−cos, −sin, 0], [−sin, cos, 0], [0, 0, −1]]
        a, c = math.atan2(-r10, -r00), 0.0
    return normalize_deg(math.degrees(a)), math.degrees(b) + 0.0, normalize_deg(math.degrees(c))


def abc_from_matrix(rotation: np.ndarray) -> tuple[float, float, float]:
    """A, B, C (°) of a 3×3 rotation matrix; see `abc_from_rows`."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation.tolist()
    return abc_from_rows(r00, r01, r02, r10, r11, r12, r20, r21, r22)


def axis_angle(rotation: np.ndarray) -> tuple[np.ndarray, float]:
    """Unit axis and angle (rad, 0…π) of a 3×3 rotation matrix; the axis is +Z where there is no turn."""
    angle = math.acos(max(-1.0, min(1.0, (float(np.trace(rotation)) - 1.0) / 2.0)))
    if angle < 1e-12:
        return np.array([0.0, 0.0, 1.0]), 0.0
    if math.pi - angle < 1e-6:
        # half-turn: the axis is the column of R + I of largest norm
        m = rotation + np.eye(3)
        k = m[:, int(np.argmax(np.linalg.norm(m, axis=0)))]
        return k / np.linalg.norm(k), angle
    r = rotation
    k = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2.0 * math.sin(angle))
    return k, angle


def rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """The rotation matrix of `angle` (rad) about the unit `axis` (Rodrigues' formula)."""
    kx = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * kx + (1.0 - math.cos(angle)) * (kx @ kx)
