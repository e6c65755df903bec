"""Closed-form inverse kinematics of the section 8 arm: up to eight exact solutions.

J4, J5 and J6 turn about axes through one point, the wrist centre (J5's origin: J4's axis runs along h4
to it, J6's axis leaves it along h5), so the wrist centre depends on J1–J3 only. J1 points the arm's
plane at it (two ways: front or back); in that plane J2 and J3 form a two-link arm, the second link
running from J3 to the wrist centre across the d3 step (two elbows); the wrist's Z-Y-Z angles follow
(two wrists)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from app.robot.kinematics.geometry import ArmGeometry

# Below this sine of J5 the J4 and J6 axes count as aligned: only their sum (or difference) is defined.
_WRIST_SINGULAR_SIN = 1e-9
# Wrist centre this close to J1's axis (mm): J1 is free, keep the seed's.
_SHOULDER_SINGULAR_MM = 1e-9
# Rounding tolerance on the elbow's cosine at full stretch or full fold.
_ELBOW_COS_SLACK = 1e-9


def supports(geometry: ArmGeometry) -> bool:
    """The two-link solution needs both links (R009 makes h2 and h4 non-zero in a valid file)."""
    return geometry.h2 > 0.0 and geometry.forearm_length > 0.0


def _wrap(angle: float) -> float:
    return math.remainder(angle, math.tau)


def _split_aligned(
    total: float, seed4: float, seed6: float, j4_range: tuple[float, float]
) -> tuple[float, float]:
    """J4, J6 with J4 + J6 = total (mod 2π) nearest the seed: the change shared equally, J4 kept in range."""
    delta = _wrap(total - seed4 - seed6)
    q4 = min(max(seed4 + delta / 2.0, j4_range[0]), j4_range[1])
    return q4, seed4 + seed6 + delta - q4


def solutions(
    geometry: ArmGeometry,
    rotation: np.ndarray,
    position: Sequence[float],
    seed: Sequence[float],
    j4_range: tuple[float, float] = (-math.pi, math.pi),
) -> list[tuple[float, ...]]:
    """Every joint solution (rad) of a TCP pose, ignoring limits. `seed` (rad) fills the angles that a
    singular pose leaves free; `j4_range` (rad) bounds J4 when the wrist is aligned."""
    g = geometry
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation.tolist()
    px, py, pz = (float(v) for v in position)
    wx, wy, wz = px - g.wrist_to_tcp * r02, py - g.wrist_to_tcp * r12, pz - g.wrist_to_tcp * r22

    if math.hypot(wx, wy) < _SHOULDER_SINGULAR_MM:
        shoulders = (float(seed[0]), _wrap(float(seed[0]) + math.pi))
    else:
        front = math.atan2(wy, wx)
        shoulders = (front, _wrap(front + math.pi))

    h2, l2, lean = g.h2, g.forearm_length, g.forearm_angle
    found: list[tuple[float, ...]] = []
    for q1 in shoulders:
        c1, s1 = math.cos(q1), math.sin(q1)
        # The wrist centre in the arm's plane, from J2: r forward, s up; a joint turning θ about −Y
        # points a link that was straight up to (−sin θ, cos θ).
        r = c1 * wx + s1 * wy - g.d1
        s = wz - g.h0
        cos_elbow = (r * r + s * s - h2 * h2 - l2 * l2) / (2.0 * h2 * l2)
        if abs(cos_elbow) > 1.0 + _ELBOW_COS_SLACK:
            continue
        elbow = math.acos(min(max(cos_elbow, -1.0), 1.0))
        elbows = (elbow, -elbow) if elbow > 0.0 else (elbow,)
        direction = math.atan2(-r, s)
        for gamma in elbows:
            q2 = _wrap(direction - math.atan2(l2 * math.sin(gamma), h2 + l2 * math.cos(gamma)))
            q3 = _wrap(gamma - lean)
            c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
            # Columns of the J3 frame's rotation Rz(q1)·Ry(−q23); m = R3ᵀ·R = Rz(q4)·Ry(−q5)·Rz(q6).
            x3 = (c1 * c23, s1 * c23, s23)
            y3 = (-s1, c1, 0.0)
            z3 = (-c1 * s23, -s1 * s23, c23)
            m02 = x3[0] * r02 + x3[1] * r12 + x3[2] * r22
            m12 = y3[0] * r02 + y3[1] * r12
            m22 = z3[0] * r02 + z3[1] * r12 + z3[2] * r22
            m20 = z3[0] * r00 + z3[1] * r10 + z3[2] * r20
            m21 = z3[0] * r01 + z3[1] * r11 + z3[2] * r21
            sin5 = math.hypot(m02, m12)
            if sin5 > _WRIST_SINGULAR_SIN:
                q4 = math.atan2(m12, m02)
                q6 = math.atan2(m21, -m20)
                q5 = math.atan2(sin5, m22)
                found.append((q1, q2, q3, q4, -q5, q6))
                found.append((q1, q2, q3, _wrap(q4 + math.pi), q5, _wrap(q6 + math.pi)))
                continue
            m00 = x3[0] * r00 + x3[1] * r10 + x3[2] * r20
            m10 = y3[0] * r00 + y3[1] * r10
            if m22 > 0.0:
                # m = Rz(q4 + q6)
                q4, q6 = _split_aligned(math.atan2(m10, m00), float(seed[3]), float(seed[5]), j4_range)
                found.append((q1, q2, q3, q4, 0.0, q6))
            else:
                # m = Rz(q4)·Ry(π)·Rz(q6) = Rz(q4 − q6)·Ry(π)
                q4, minus_q6 = _split_aligned(
                    math.atan2(-m10, -m00), float(seed[3]), -float(seed[5]), j4_range
                )
                found.append((q1, q2, q3, q4, math.pi, -minus_q6))
    return found
