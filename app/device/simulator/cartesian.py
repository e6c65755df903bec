"""The controller's Cartesian side on the shared kinematics: teach poses, G20…G41 moves, TX…TC jogs.

`make_cartesian_arm` is the one place that reaches for the kinematics."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

from app.device.simulator.motion import JOINTS, CartesianLimitReached, MotionEvent, PathMove
from app.robot.kinematics.base import CartesianAxis, Kinematics, Pose
from app.robot.kinematics.segment import line_path
from app.robot.params.model import RobotParameters

JOG_STEP_S = 0.004  # a Cartesian jog solves the kinematics every few ms, not every tick


def make_cartesian_arm(params: RobotParameters) -> CartesianArm | None:
    """The arm's kinematics for `params`, or None where they cannot be built here: the Cartesian commands
    (GCM=1 teach output, TX…TC jogs, G20/G21/G40/G41) are then answered `ERR <line>`."""
    try:
        from app.robot.kinematics.backends import make_kinematics

        return CartesianArm(make_kinematics(params))
    except (ImportError, RuntimeError, ValueError):
        return None


class CartesianArm:
    def __init__(self, kinematics: Kinematics) -> None:
        self._kin = kinematics

    def pose(self, joints_deg: Sequence[float]) -> Pose:
        return self._kin.fk(joints_deg)

    def solve(self, target: Pose, seed: Sequence[float]) -> tuple[float, ...] | None:
        return self._kin.ik(target, seed).joints

    def jog_step(
        self, joints_deg: Sequence[float], axis: CartesianAxis, rate: float, dt: float
    ) -> tuple[float, ...] | None:
        return self._kin.cartesian_step(joints_deg, axis, rate, dt)

    def line_path(self, start: Pose, target: Pose, unit_mm: float) -> tuple[list[Pose], list[float], bool]:
        """G21/G41: the points of `segment.line_path` (the ones the host checks a line on), their path
        coordinates, and whether it is a pure turn of the tool (then the coordinate is in degrees)."""
        path = line_path(start, target, unit_mm)
        return list(path.poses), list(path.lengths), path.turn

    def solve_path(self, start_deg: Sequence[float], poses: Sequence[Pose]) -> list[tuple[float, ...]] | None:
        """Joint angles of each pose, each solved from the one before; None where one is out of reach."""
        out = []
        seed = tuple(start_deg)
        for pose in poses:
            joints = self.solve(pose, seed)
            if joints is None:
                return None
            out.append(joints)
            seed = joints
        return out

    @staticmethod
    def path_move(
        points: Sequence[Sequence[float]],
        lengths: Sequence[float],
        full_rate: float,
        vp: float,
        ve: float,
        ac: float,
        de: float,
        accelerate: bool,
    ) -> PathMove:
        """A path through `points` (pulses) at VP % of `full_rate` (mm/s, or °/s for a turn) along the
        path coordinate `lengths`, slower where a joint would exceed VE; with AC/DE scaled to the path
        where `accelerate`, else at speed at once (stopping with DE)."""
        if lengths[-1] <= 1e-9:
            return PathMove([points[0], points[0]], [0.0, 0.0], ve, ac, de)
        pulses_per_unit = max(
            max(abs(b - a) for a, b in zip(p, q, strict=True)) / max(l1 - l0, 1e-12)
            for (p, l0), (q, l1) in itertools.pairwise(zip(points, lengths, strict=True))
        )
        speed = full_rate * vp / 100.0
        if pulses_per_unit > 0:
            speed = min(speed, ve / pulses_per_unit)
            unit_ac, unit_de = ac / pulses_per_unit, de / pulses_per_unit
        else:
            unit_ac, unit_de = math.inf, math.inf
        if accelerate:
            return PathMove(points, lengths, speed, unit_ac, unit_de)
        return PathMove(points, lengths, speed, math.inf, math.inf, brake=unit_de)

    @staticmethod
    def _pulses(joints_deg: Sequence[float], ppr: Sequence[int]) -> tuple[float, ...]:
        return tuple(d * ppr[j] / 360.0 for j, d in enumerate(joints_deg))


class CartesianJog:
    """`TX+` … `TC-`: the TCP moves along (or turns about) a base axis at `full_rate`, ramping up and down
    in the times VE takes with AC and DE, slower where a joint would exceed VE; it stops where the next
    step leaves the reachable space or the joint limits, and reports `ALM LIMIT T…`."""

    def __init__(
        self,
        arm: CartesianArm,
        axis: CartesianAxis,
        direction: int,
        full_rate: float,
        ve: float,
        ac: float,
        de: float,
        pulses_per_rev: Sequence[int],
    ) -> None:
        self._arm, self._axis, self._direction = arm, axis, direction
        self._full = full_rate
        self._up = full_rate * ac / ve  # rate change per second while ramping up
        self._down = full_rate * de / ve
        self._ve = ve
        self._ppr = tuple(pulses_per_rev)
        self._rate = 0.0
        self._stopping = False
        self._pending = 0.0
        self._finished = False

    @property
    def joints(self) -> frozenset[int]:
        return frozenset(range(JOINTS))

    @property
    def finished(self) -> bool:
        return self._finished

    def stop(self) -> None:
        self._stopping = True

    def halt(self) -> None:
        self._finished = True

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        if self._finished:
            return []
        self._pending += dt
        if self._pending < JOG_STEP_S - 1e-12:
            return []
        dt, self._pending = self._pending, 0.0
        start_rate = self._rate
        if self._stopping:
            self._rate = max(self._rate - self._down * dt, 0.0)
        else:
            self._rate = min(self._rate + self._up * dt, self._full)
        rate = (start_rate + self._rate) / 2.0
        if rate <= 0.0:
            self._finished = self._stopping
            return []
        joints = [p * 360.0 / self._ppr[j] for j, p in enumerate(positions)]
        moved = self._arm.jog_step(joints, self._axis, self._direction * rate, dt)
        if moved is not None:
            travel = (abs(b - a) * ppr / 360.0 for a, b, ppr in zip(joints, moved, self._ppr, strict=True))
            speed = max(travel) / dt
            if speed > self._ve:
                scale = self._ve / speed
                self._rate *= scale
                moved = self._arm.jog_step(joints, self._axis, self._direction * rate * scale, dt)
        if moved is None:
            self._finished = True
            return [CartesianLimitReached(self._axis.value, self._direction)]
        for j, angle in enumerate(moved):
            positions[j] = angle * self._ppr[j] / 360.0
        if self._stopping and self._rate == 0.0:
            self._finished = True
        return []
