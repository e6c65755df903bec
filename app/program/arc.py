"""The three-point arc of `G22`/`G23`/`G06 DEGREE=`: the circle through the current point and the two
given ones, sampled into poses, the tool's orientation turning between the three points' orientations."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.robot.kinematics.base import Pose
from app.robot.kinematics.orientation import abc_from_matrix, axis_angle, matrix_from_abc, rotation_about

POINTS_MAX = 2000
_COLLINEAR = 1e-9  # |AB × AC|² below this (mm⁴, relative to the sides) counts as no circle


@dataclass(frozen=True, slots=True)
class ArcPath:
    """`poses[0]` is the start; `lengths[i]` the distance along the arc (mm) to `poses[i]`."""

    poses: tuple[Pose, ...]
    lengths: tuple[float, ...]
    radius: float
    sweep_deg: float

    @property
    def length(self) -> float:
        return self.lengths[-1]


def _vec(p: Pose) -> np.ndarray:
    return np.array([p.x, p.y, p.z], dtype=float)


class _Turn:
    """From one orientation to another, evenly about one axis, the short way."""

    def __init__(self, a: np.ndarray, b: np.ndarray) -> None:
        self._a = a
        self._k, self._angle = axis_angle(a.T @ b)

    def at(self, f: float) -> np.ndarray:
        return self._a @ rotation_about(self._k, self._angle * f)


def arc_path(start: Pose, second: Pose, third: Pose, degrees: float | None, step_mm: float) -> ArcPath | None:
    """The arc from `start` on the circle through the three points: to `third` through `second` where
    `degrees` is None, else `degrees` along the circle in the sense start → second → third (negative: the
    other way). A point every `step_mm` (at most POINTS_MAX). The orientation is `start`'s at the start,
    `second`'s at the second point, `third`'s at the third, turning evenly between them; beyond the third
    point it stays `third`'s, before the start (a negative sweep) `start`'s. None where the three points
    lie on one line (or two coincide): there is no circle."""
    a, b, c = _vec(start), _vec(second), _vec(third)
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    n2 = float(n @ n)
    scale = float(ab @ ab) * float(ac @ ac)
    if not math.isfinite(n2) or scale == 0.0 or n2 <= _COLLINEAR * scale:
        return None
    center = a + (float(ac @ ac) * np.cross(n, ab) + float(ab @ ab) * np.cross(ac, n)) / (2.0 * n2)
    radius = float(np.linalg.norm(a - center))
    u = (a - center) / radius
    w = np.cross(n / math.sqrt(n2), u)

    def angle_of(p: np.ndarray) -> float:
        d = p - center
        return math.atan2(float(d @ w), float(d @ u)) % (2.0 * math.pi)

    theta2, theta3 = angle_of(b), angle_of(c)
    sweep = theta3 if degrees is None else math.radians(degrees)
    if not math.isfinite(sweep):
        return None
    length = radius * abs(sweep)
    count = min(max(math.ceil(length / step_mm) if step_mm > 0 else POINTS_MAX, 1), POINTS_MAX)
    rotations = [matrix_from_abc(p.a, p.b, p.c) for p in (start, second, third)]
    first_turn, second_turn = _Turn(rotations[0], rotations[1]), _Turn(rotations[1], rotations[2])
    poses = []
    for i in range(count + 1):
        phi = sweep * i / count
        p = center + radius * (math.cos(phi) * u + math.sin(phi) * w)
        if phi <= 0.0:
            r, d = rotations[0], start.d
        elif phi <= theta2:
            f = phi / theta2
            r, d = first_turn.at(f), start.d + (second.d - start.d) * f
        elif phi <= theta3:
            f = (phi - theta2) / (theta3 - theta2)
            r, d = second_turn.at(f), second.d + (third.d - second.d) * f
        else:
            r, d = rotations[2], third.d
        aa, bb, cc = abc_from_matrix(r)
        poses.append(Pose(float(p[0]), float(p[1]), float(p[2]), aa, bb, cc, d))
    poses[0] = start
    lengths = tuple(length * i / count for i in range(count + 1))
    return ArcPath(tuple(poses), lengths, radius, math.degrees(sweep))

