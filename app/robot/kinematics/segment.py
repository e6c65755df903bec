"""Straight Cartesian segments (G21/G41, the jog pad's Cartesian step): poses along one, and the joints that
follow it, or where and why the arm cannot.

The simulated controller runs its lines on `line_path`; the host checks a line on the same points before
sending it."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum

import numpy as np

from app.robot.kinematics.base import Kinematics, Pose
from app.robot.kinematics.joint_space import LIMIT_TOLERANCE_DEG
from app.robot.kinematics.orientation import abc_from_matrix, axis_angle, matrix_from_abc, rotation_about
from app.robot.params.model import JointLimit

LINE_POINTS_MAX = 2000  # a line is cut into at most this many steps, whatever its length
TURN_STEP_DEG = 1.0  # the tool's orientation gets a point at least every degree of its turn
# A line moving the TCP less than this is a pure turn: the G21 line carries three decimals, so a turn from an
# unrounded start to its rounded target moves the TCP by up to √3 · 0.0005 mm, and that is no line to follow.
PURE_TURN_MM = 1e-3


@dataclass(frozen=True, slots=True)
class LinePath:
    """`poses[0]` is the start, `poses[-1]` the target; `lengths[i]` is the path coordinate of `poses[i]`:
    mm along the line, or degrees of the tool's turn where the line is a pure turn (`turn`)."""

    poses: tuple[Pose, ...]
    lengths: tuple[float, ...]
    turn: bool

    @property
    def extent(self) -> float:
        return self.lengths[-1]


def line_path(start: Pose, target: Pose, unit_mm: float) -> LinePath:
    """Poses on the straight line from `start` to `target`, the orientation turning evenly about one axis
    (the short way), at least every `unit_mm` along the line and every `TURN_STEP_DEG` of the turn, so that
    a line that both moves and turns is sampled finely enough for both. A line moving the TCP less than
    `PURE_TURN_MM` is a pure turn (the TCP stays, its path coordinate is degrees). At most
    `LINE_POINTS_MAX` steps; D is the target's all along."""
    p0 = np.array([start.x, start.y, start.z])
    p1 = np.array([target.x, target.y, target.z])
    r0 = matrix_from_abc(start.a, start.b, start.c)
    k, angle = axis_angle(r0.T @ matrix_from_abc(target.a, target.b, target.c))
    length = float(np.linalg.norm(p1 - p0))
    turn_deg = math.degrees(angle)
    turn = length < PURE_TURN_MM
    extent = turn_deg if turn else length
    if extent <= 1e-9:
        return LinePath((start, start), (0.0, 0.0), turn)
    steps = math.ceil(turn_deg / TURN_STEP_DEG)
    if not turn:
        steps = max(steps, math.ceil(length / unit_mm))
    count = min(max(steps, 1), LINE_POINTS_MAX)
    poses = [start]
    for i in range(1, count + 1):
        f = i / count
        p = p0 + (p1 - p0) * f
        a, b, c = abc_from_matrix(r0 @ rotation_about(k, angle * f))
        poses.append(Pose(float(p[0]), float(p[1]), float(p[2]), a, b, c, target.d))
    lengths = [extent * i / count for i in range(count + 1)]
    lengths[-1] = extent
    return LinePath(tuple(poses), tuple(lengths), turn)


class Obstacle(Enum):
    """Why the arm cannot follow a line past some point."""

    OUT_OF_REACH = "out of reach"  # no joints reach the point
    JOINT_LIMIT = "joint limit"  # the arm's own posture would carry a joint past its limit there
    POSTURE_FLIP = "posture flip"  # the point is reached only in another posture: a joint would jump


@dataclass(frozen=True, slots=True)
class Blocked:
    """The first point of a line the arm cannot take: `along` its path coordinate (mm, or ° of a turn).
    For a joint limit: the joint, the side (+1/−1) of its limit, the limit and the angle it would need;
    for a posture flip: the joint that jumps most and that jump (°)."""

    obstacle: Obstacle
    pose: Pose
    along: float
    joint: int | None = None
    side: int = 0
    limit_deg: float | None = None
    angle_deg: float | None = None


@dataclass(frozen=True, slots=True)
class FollowedLine:
    """Joints (°) of each pose of `path` as far as the arm follows it (the start's first); `blocked` says
    where and why it stops short, None where it follows the whole line."""

    path: LinePath
    joints: tuple[tuple[float, ...], ...]
    blocked: Blocked | None

    @property
    def end(self) -> tuple[float, ...]:
        return self.joints[-1]


def follow_line(
    kinematics: Kinematics,
    start_deg: Sequence[float],
    path: LinePath,
    limits: Sequence[JointLimit],
    max_jump_deg: float,
) -> FollowedLine:
    """Solves each point of `path` seeded at the one before, as the controller does, and stops at the first
    one the arm cannot take within `limits` without some joint jumping more than `max_jump_deg` from the
    point before. Where it stops, the arm's own posture followed on without limits (Newton steps, no joint
    jumping either) tells a joint limit on the way from a posture flip or the edge of the reach."""
    joints = [tuple(float(v) for v in start_deg)]
    for pose, along in zip(path.poses[1:], path.lengths[1:], strict=True):
        seed = joints[-1]
        solved = kinematics.ik(pose, seed).joints
        if solved is not None and _jump(solved, seed)[1] <= max_jump_deg:
            joints.append(solved)
            continue
        followed = kinematics.follow(seed, pose)
        if followed is not None and _jump(followed, seed)[1] <= max_jump_deg:
            beyond = _beyond_limit(followed, limits)
            if beyond is not None:
                joint, side = beyond
                limit = limits[joint - 1]
                bound = limit.positive if side > 0 else limit.negative
                blocked = Blocked(Obstacle.JOINT_LIMIT, pose, along, joint, side, bound, followed[joint - 1])
                return FollowedLine(path, tuple(joints), blocked)
            joints.append(followed)  # the closed form missed it (a singular wrist): the posture holds
            continue
        if solved is not None:
            joint, jump = _jump(solved, seed)
            blocked = Blocked(Obstacle.POSTURE_FLIP, pose, along, joint, angle_deg=jump)
            return FollowedLine(path, tuple(joints), blocked)
        return FollowedLine(path, tuple(joints), Blocked(Obstacle.OUT_OF_REACH, pose, along))
    return FollowedLine(path, tuple(joints), None)


def _jump(joints: Sequence[float], seed: Sequence[float]) -> tuple[int, float]:
    """The joint (1–6) that moves most from `seed` to `joints`, and by how much (°)."""
    moves = [abs(a - b) for a, b in zip(joints, seed, strict=True)]
    index = max(range(len(moves)), key=moves.__getitem__)
    return index + 1, moves[index]


def _beyond_limit(joints: Sequence[float], limits: Sequence[JointLimit]) -> tuple[int, int] | None:
    """The joint (1–6) furthest beyond its limit and the side (+1/−1) of that limit, or None."""
    worst: tuple[int, int] | None = None
    worst_excess = LIMIT_TOLERANCE_DEG
    for joint, (angle, limit) in enumerate(zip(joints, limits, strict=True), start=1):
        excess, side = max((angle - limit.positive, 1), (limit.negative - angle, -1))
        if excess > worst_excess:
            worst, worst_excess = (joint, side), excess
    return worst
