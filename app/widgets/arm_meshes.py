"""The arm's solids as triangle arrays (NumPy, no Qt): links as boxes, joint housings, axis triads."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.robot.kinematics.geometry import JOINT_AXES

# Faces of a unit cube [-0.5, 0.5]³ as triangles (12 × 3 corners), wound outwards.
_CUBE_CORNERS = np.array(
    [[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)], dtype=np.float32
)
_CUBE_FACES = np.array(
    [
        [0, 1, 3], [0, 3, 2],  # -x
        [4, 6, 7], [4, 7, 5],  # +x
        [0, 4, 5], [0, 5, 1],  # -y
        [2, 3, 7], [2, 7, 6],  # +y
        [0, 2, 6], [0, 6, 4],  # -z
        [1, 5, 7], [1, 7, 3],  # +z
    ]
)  # fmt: skip
_CYLINDER_SIDES = 20
# Each link's thickness as a share of the arm's reach: the column, upper arm, forearm, wrist, flange, tool.
_LINK_WIDTHS = (0.11, 0.10, 0.085, 0.075, 0.065, 0.055, 0.03)
_MIN_LENGTH = 1e-6


@dataclass(frozen=True, slots=True)
class ArmShape:
    """What is drawn of one arm, each piece in its own frame: `links[k]` in frame k (0 the base, 1…6 the
    joints: the solid from that frame's origin to the next one's), `housings[j]` the joint J(j+1)'s
    cylinder in its frame, `axes[j]` the ends of its axis line, `triad` the TCP's axes length (mm)."""

    links: tuple[np.ndarray, ...]  # each (n, 3, 3) triangles
    housings: tuple[np.ndarray, ...]
    axes: tuple[np.ndarray, ...]  # each (2, 3)
    triad: float
    reach: float


def box(centre: Sequence[float], size: Sequence[float]) -> np.ndarray:
    """Triangles (12, 3, 3) of an axis-aligned box."""
    corners = _CUBE_CORNERS * np.asarray(size, dtype=np.float32) + np.asarray(centre, dtype=np.float32)
    return corners[_CUBE_FACES]


def cylinder(axis: Sequence[float], radius: float, start: float, end: float) -> np.ndarray:
    """Triangles of a capped cylinder along a unit `axis` through the origin, from `start` to `end` on it."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    helper = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(a, helper)
    u /= np.linalg.norm(u)
    v = np.cross(a, u)
    angles = np.linspace(0.0, 2 * np.pi, _CYLINDER_SIDES, endpoint=False)
    ring = radius * (np.outer(np.cos(angles), u) + np.outer(np.sin(angles), v))
    bottom, top = ring + start * a, ring + end * a
    nxt = np.roll(np.arange(_CYLINDER_SIDES), -1)
    i = np.arange(_CYLINDER_SIDES)
    sides = np.concatenate(
        [
            np.stack([bottom[i], bottom[nxt], top[nxt]], axis=1),
            np.stack([bottom[i], top[nxt], top[i]], axis=1),
        ]
    )
    centre_bottom = np.broadcast_to(start * a, bottom.shape)
    centre_top = np.broadcast_to(end * a, top.shape)
    caps = np.concatenate(
        [
            np.stack([centre_bottom, bottom[nxt], bottom[i]], axis=1),
            np.stack([centre_top, top[i], top[nxt]], axis=1),
        ]
    )
    return np.concatenate([sides, caps]).astype(np.float32)


def link_boxes(offset: Sequence[float], width: float) -> np.ndarray:
    """Boxes from the origin to `offset` (in the frame the link hangs in): along Z first, then X, then Y, each
    component one box of the given thickness, so that an offset such as J2's (d1, 0, h0) reads as a column
    and a shoulder."""
    pieces = []
    at = np.zeros(3)
    for index in (2, 0, 1):
        step = float(offset[index])
        if abs(step) < _MIN_LENGTH:
            continue
        end = at.copy()
        end[index] += step
        # Past the far end by half the width, and past the near end at an elbow, so the corners close.
        back = width / 2 if pieces else 0.0
        low, high = at[index] - math.copysign(back, step), end[index] + math.copysign(width / 2, step)
        centre, size = at.copy(), np.full(3, width)
        centre[index], size[index] = (low + high) / 2, abs(high - low)
        pieces.append(box(centre, size))
        at = end
    if not pieces:
        return np.zeros((0, 3, 3), dtype=np.float32)
    return np.concatenate(pieces)


def local_offsets(frames: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Each frame's next origin in that frame's own axes: frames[k]⁻¹ · origin[k+1] for k = 0 … n-2."""
    out = []
    for here, there in itertools.pairwise(frames):
        rotation, origin = here[:3, :3], here[:3, 3]
        out.append(rotation.T @ (there[:3, 3] - origin))
    return out


def arm_shape(zero_frames: Sequence[np.ndarray], reach: float) -> ArmShape:
    """The solids of an arm whose base, J1…J6 and TCP frames at all joints 0 are `zero_frames` (eight 4×4)."""
    reach = max(float(reach), 1.0)
    offsets = local_offsets(zero_frames)
    # offsets[0] is base → J1 (a pedestal), offsets[k] is Jk → J(k+1), offsets[6] J6 → TCP (the tool).
    links = []
    for k, offset in enumerate(offsets):
        width = _LINK_WIDTHS[k] * reach
        if k == 0:
            links.append(cylinder((0.0, 0.0, 1.0), 0.16 * reach, 0.0, 0.04 * reach))
        else:
            links.append(link_boxes(offset, width))
    housings = []
    axes = []
    for j, axis in enumerate(JOINT_AXES):
        width = _LINK_WIDTHS[min(j + 1, len(_LINK_WIDTHS) - 1)] * reach
        radius, half = 0.75 * width, 0.8 * width
        start, end = (0.0, 2 * half) if j == 0 else (-half, half)  # J1's housing sits on the pedestal
        housings.append(cylinder(axis, radius, start, end))
        line = 1.6 * half
        a = np.asarray(axis, dtype=np.float32)
        axes.append(np.array([a * (start - line * 0.5), a * (end + line * 0.5)], dtype=np.float32))
    return ArmShape(tuple(links), tuple(housings), tuple(axes), triad=0.12 * reach, reach=reach)


def triad_lines(length: float) -> tuple[np.ndarray, np.ndarray]:
    """Points (6, 3) and colours (6, 4) of three axis lines from the origin: X red, Y green, Z blue."""
    points = np.zeros((6, 3), dtype=np.float32)
    colours = np.zeros((6, 4), dtype=np.float32)
    for i in range(3):
        points[2 * i + 1, i] = length
        colours[2 * i : 2 * i + 2, i] = 1.0
        colours[2 * i : 2 * i + 2, 3] = 1.0
    return points, colours
