"""The section 8 chain in closed form on plain floats and NumPy: the backend that runs everywhere."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from app.robot.kinematics.geometry import ArmGeometry

Vec = tuple[float, float, float]


def _comb(u: Vec, a: float, v: Vec, b: float) -> Vec:
    return (u[0] * a + v[0] * b, u[1] * a + v[1] * b, u[2] * a + v[2] * b)


def _step(p: Vec, length: float, u: Vec) -> Vec:
    return (p[0] + length * u[0], p[1] + length * u[1], p[2] + length * u[2])


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _placement(x: Vec, y: Vec, z: Vec, p: Vec) -> tuple[float, ...]:
    """The sixteen entries of a 4×4 placement, row by row."""
    return (
        x[0], y[0], z[0], p[0],
        x[1], y[1], z[1], p[1],
        x[2], y[2], z[2], p[2],
        0.0, 0.0, 0.0, 1.0,
    )  # fmt: skip


_IDENTITY = (1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)


class NumpyChain:
    """Frames written out for the fixed axis pattern of section 8 (Z, −Y, −Y, Z, −Y, Z), so that one
    evaluation costs a few dozen multiplications instead of six 4×4 matrix products."""

    name = "numpy"

    def __init__(self, geometry: ArmGeometry) -> None:
        self._g = geometry

    def _solve(self, q: Sequence[float]) -> tuple[list[tuple[Vec, Vec, Vec]], list[Vec], Vec]:
        """Columns (x, y, z) of the J1…J6 frame rotations, their origins, and the TCP position."""
        g = self._g
        q1, q2, q3, q4, q5, q6 = q
        c1, s1 = math.cos(q1), math.sin(q1)
        c2, s2 = math.cos(q2), math.sin(q2)
        c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
        c4, s4 = math.cos(q4), math.sin(q4)
        c5, s5 = math.cos(q5), math.sin(q5)
        c6, s6 = math.cos(q6), math.sin(q6)
        y1: Vec = (-s1, c1, 0.0)
        r1 = ((c1, s1, 0.0), y1, (0.0, 0.0, 1.0))
        # A rotation q about −Y is Ry(−q): x → (cos q, 0, sin q), z → (−sin q, 0, cos q).
        r2 = ((c1 * c2, s1 * c2, s2), y1, (-c1 * s2, -s1 * s2, c2))
        x3: Vec = (c1 * c23, s1 * c23, s23)
        z3: Vec = (-c1 * s23, -s1 * s23, c23)
        r3 = (x3, y1, z3)
        x4, y4 = _comb(x3, c4, y1, s4), _comb(x3, -s4, y1, c4)
        r4 = (x4, y4, z3)
        x5, z5 = _comb(x4, c5, z3, s5), _comb(x4, -s5, z3, c5)
        r5 = (x5, y4, z5)
        r6 = (_comb(x5, c6, y4, s6), _comb(x5, -s6, y4, c6), z5)
        p2: Vec = (g.d1 * c1, g.d1 * s1, g.h0)
        p3 = _step(p2, g.h2, r2[2])
        p4 = _step(p3, -g.d3, x3)
        p5 = _step(p4, g.h4, z3)
        p6 = _step(p5, g.h5, z5)
        tcp = _step(p6, g.d6, z5)
        return [r1, r2, r3, r4, r5, r6], [(0.0, 0.0, 0.0), p2, p3, p4, p5, p6], tcp

    def tcp(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        rotations, _, p = self._solve(q)
        x, y, z = rotations[5]
        return np.array([x, y, z]).T, np.array(p)

    def tcp_rows(self, q: Sequence[float]) -> list[list[float]]:
        rotations, _, p = self._solve(q)
        x, y, z = rotations[5]
        return [
            [x[0], y[0], z[0], p[0]],
            [x[1], y[1], z[1], p[1]],
            [x[2], y[2], z[2], p[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]

    def tcp_jacobian(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        rotations, origins, p = self._solve(q)
        r1, r2, r3, r4, r5, r6 = rotations
        y2 = r2[1]
        minus_y2: Vec = (-y2[0], -y2[1], -y2[2])
        minus_y4: Vec = (-r4[1][0], -r4[1][1], -r4[1][2])
        axes = (r1[2], minus_y2, minus_y2, r3[2], minus_y4, r5[2])
        columns = []
        for axis, origin in zip(axes, origins, strict=True):
            lever: Vec = (p[0] - origin[0], p[1] - origin[1], p[2] - origin[2])
            columns.append((*_cross(axis, lever), *axis))
        x, y, z = r6
        return np.array([x, y, z]).T, np.array(p), np.array(columns).T

    def frames(self, q: Sequence[float]) -> list[np.ndarray]:
        rotations, origins, p = self._solve(q)
        entries = list(_IDENTITY)
        for r, o in zip(rotations, origins, strict=True):
            entries += _placement(*r, o)
        entries += _placement(*rotations[5], p)
        # One flat array for all eight is several times cheaper than eight nested-list conversions.
        return list(np.array(entries).reshape(8, 4, 4))
