"""The arm's kinematics on one chain backend: poses, frames, inverse kinematics within limits, jog steps."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence

import numpy as np

from app.robot.kinematics import closed_form
from app.robot.kinematics.base import CartesianAxis, IkMethod, IkResult, Pose
from app.robot.kinematics.chain import Chain
from app.robot.kinematics.dls import DlsSettings, solve_dls
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.kinematics.jog import jog_target
from app.robot.kinematics.joint_space import (
    LIMIT_TOLERANCE_DEG,
    distance_sq,
    nearest_equivalent,
    nearest_solution,
)
from app.robot.kinematics.orientation import abc_from_matrix, abc_from_rows, matrix_from_abc
from app.robot.kinematics.pose_error import error_sizes, pose_error
from app.robot.params.model import JOINTS, JointLimit, RobotParameters

# A solution counts as reaching its target within these.
POSITION_TOLERANCE_MM = 1e-6
ORIENTATION_TOLERANCE_DEG = 1e-6
# Newton iterations a jog step may take to land exactly on its target.
_JOG_ITERATIONS = 8
# Where Newton cannot start, how far (°) a joint may move in one step when the inverse kinematics stands in;
# more would be a jump to another branch, not a jog.
_JOG_MAX_JUMP_DEG = 30.0
# Starts of the fallback solver besides the seed: closed-form branches, then random joints.
_BRANCH_STARTS = 3
_RESTARTS = 1


class ArmKinematics:
    """Implements `Kinematics` on a `Chain`. Inverse kinematics: the closed form's branches, each joint
    turned by 360° where its range allows, the one within the limits nearest the seed; where none fits,
    damped least squares from the seed and the clamped branches, for the remaining error or a solution
    on a limit that rounding kept the closed form from. Not thread-safe (the chain keeps scratch data)."""

    def __init__(self, params: RobotParameters, chain: Chain) -> None:
        self.name = chain.name
        self._chain = chain
        self._geometry = ArmGeometry.from_dh(params.dh)
        self._closed_form = closed_form.supports(self._geometry)
        self._limits = params.limits
        self._lower = np.radians([limit.negative for limit in params.limits])
        self._upper = np.radians([limit.positive for limit in params.limits])
        self._j4_range = (float(self._lower[3]), float(self._upper[3]))
        self._power_on = tuple(params.power_on_angles)
        self._dls = DlsSettings(
            position_tolerance_mm=POSITION_TOLERANCE_MM,
            orientation_tolerance_rad=math.radians(ORIENTATION_TOLERANCE_DEG),
            length_scale_mm=self._geometry.reach,
            # Where the closed form applies it found every solution: the fallback then only measures how
            # near the target the arm gets within the limits, for which bounded descents suffice.
            free_descent=not self._closed_form,
        )
        self._weights = np.array([1.0, 1.0, 1.0, *([self._geometry.reach] * 3)])

    # --- forward ----------------------------------------------------------------------------------
    def fk(self, joints_deg: Sequence[float]) -> Pose:
        (r00, r01, r02, x), (r10, r11, r12, y), (r20, r21, r22, z), _ = self._chain.tcp_rows(
            _radians(joints_deg)
        )
        a, b, c = abc_from_rows(r00, r01, r02, r10, r11, r12, r20, r21, r22)
        return Pose(x + 0.0, y + 0.0, z + 0.0, a, b, c)

    def frames(self, joints_deg: Sequence[float]) -> list[np.ndarray]:
        return self._chain.frames(_radians(joints_deg))

    # --- inverse ----------------------------------------------------------------------------------
    def ik(self, target: Pose, seed: Sequence[float]) -> IkResult:
        start = _seed(seed)
        rotation = matrix_from_abc(target.a, target.b, target.c)
        position = np.array([target.x, target.y, target.z], dtype=float)
        branches: list[tuple[float, ...]] = []
        if self._closed_form:
            branches = closed_form.solutions(
                self._geometry, rotation, position, _radians(start), self._j4_range
            )
            found = self._nearest_verified(branches, start, rotation, position)
            if found is not None:
                return found
        outcome = solve_dls(
            self._chain, rotation, position, self._fallback_seeds(start, branches), self._lower, self._upper,
            self._dls,
        )  # fmt: skip
        orientation_error = math.degrees(outcome.orientation_error_rad)
        if not outcome.converged:
            return IkResult(
                None, outcome.position_error_mm, orientation_error, IkMethod.DLS, outcome.iterations
            )
        joints = tuple(
            _turned_near(math.degrees(q), s, limit)
            for q, s, limit in zip(outcome.joints, start, self._limits, strict=True)
        )
        return IkResult(
            joints, outcome.position_error_mm, orientation_error, IkMethod.DLS, outcome.iterations
        )

    def reachable(self, target: Pose, seed: Sequence[float] | None = None) -> bool:
        """Whether some joints within the limits reach the target. Where the closed form applies it decides
        alone (it finds every solution), sparing the fallback's search for the remaining error."""
        start = self._power_on if seed is None else _seed(seed)
        rotation = matrix_from_abc(target.a, target.b, target.c)
        position = np.array([target.x, target.y, target.z], dtype=float)
        return self._solution(rotation, position, start) is not None

    def _solution(
        self, rotation: np.ndarray, position: np.ndarray, start: tuple[float, ...]
    ) -> tuple[float, ...] | None:
        """Joints (°) within the limits nearest `start` reaching the placement, or None; without the
        remaining error where that is not needed."""
        if not self._closed_form:
            a, b, c = abc_from_matrix(rotation)
            x, y, z = position.tolist()
            return self.ik(Pose(x, y, z, a, b, c), start).joints
        branches = closed_form.solutions(self._geometry, rotation, position, _radians(start), self._j4_range)
        found = self._nearest_verified(branches, start, rotation, position)
        return None if found is None else found.joints

    def _nearest_verified(
        self,
        branches: list[tuple[float, ...]],
        start: tuple[float, ...],
        rotation: np.ndarray,
        position: np.ndarray,
    ) -> IkResult | None:
        best = nearest_solution(
            (tuple(map(math.degrees, branch)) for branch in branches), start, self._limits
        )
        if best is None:
            return None
        position_error, orientation_error = self._errors(best, rotation, position)
        if not self._within_tolerance(position_error, orientation_error):
            return None
        return IkResult(best, position_error, orientation_error, IkMethod.CLOSED_FORM)

    def _errors(
        self, joints_deg: Sequence[float], rotation: np.ndarray, position: np.ndarray
    ) -> tuple[float, float]:
        reached_rotation, reached_position = self._chain.tcp(_radians(joints_deg))
        return error_sizes(rotation, position, reached_rotation, reached_position)

    @staticmethod
    def _within_tolerance(position_error: float, orientation_error: float) -> bool:
        return position_error <= POSITION_TOLERANCE_MM and orientation_error <= ORIENTATION_TOLERANCE_DEG

    def _fallback_seeds(
        self, start: Sequence[float], branches: list[tuple[float, ...]]
    ) -> Iterator[Sequence[float]]:
        """The seed, the closed form's branches nearest it (the solver clamps them into the limits), then
        random joints within the limits (seeded: the same target always gives the same answer)."""
        seed = _radians(start)
        yield seed
        yield from sorted(branches, key=lambda branch: distance_sq(branch, seed))[:_BRANCH_STARTS]
        rng = np.random.default_rng(20180521)
        lower, upper = np.maximum(self._lower, -math.pi), np.minimum(self._upper, math.pi)
        for _ in range(_RESTARTS):
            yield rng.uniform(lower, upper)

    # --- jogging ----------------------------------------------------------------------------------
    def cartesian_step(
        self, joints_deg: Sequence[float], axis: CartesianAxis, rate: float, dt: float
    ) -> tuple[float, ...] | None:
        """Newton steps on the Jacobian from the current joints onto the exactly moved TCP placement (see
        `jog.jog_target` for what TA TB TC turn), so the arm stays on its branch. Where they cannot start
        (the Jacobian is singular, as with the arm stretched out) the inverse kinematics nearest the
        current joints stands in, if no joint has to jump more than a few degrees. None where neither
        lands (out of reach) or a joint would leave its limits. Meant for small steps (a control tick)."""
        start = _seed(joints_deg)
        q = np.array(_radians(start))
        rotation, position = self._chain.tcp(q)
        target_rotation, target_position = jog_target(rotation, position, axis, rate * dt)
        joints = self._newton(q, target_rotation, target_position)
        if joints is None:
            joints = self._solution(target_rotation, target_position, start)
            if (
                joints is None
                or max(abs(p - s) for p, s in zip(joints, start, strict=True)) > _JOG_MAX_JUMP_DEG
            ):
                return None
        for angle, limit in zip(joints, self._limits, strict=True):
            if not limit.contains(angle, LIMIT_TOLERANCE_DEG):
                return None
        return tuple(limit.clamp(angle) for angle, limit in zip(joints, self._limits, strict=True))

    def follow(self, joints_deg: Sequence[float], target: Pose) -> tuple[float, ...] | None:
        q = np.array(_radians(_seed(joints_deg)))
        position = np.array([target.x, target.y, target.z], dtype=float)
        return self._newton(q, matrix_from_abc(target.a, target.b, target.c), position)

    def _newton(
        self, q: np.ndarray, target_rotation: np.ndarray, target_position: np.ndarray
    ) -> tuple[float, ...] | None:
        """Joints (°) at the target by Newton's method from q (rad), or None where it does not converge."""
        weights = self._weights
        for iteration in range(_JOG_ITERATIONS + 1):
            rotation, position, jacobian = self._chain.tcp_jacobian(q)
            if self._within_tolerance(*error_sizes(target_rotation, target_position, rotation, position)):
                return tuple(math.degrees(v) for v in q.tolist())
            if iteration == _JOG_ITERATIONS:
                break
            dp, dr = pose_error(target_rotation, target_position, rotation, position)
            error = np.concatenate((dp, dr)) * weights
            q = q + np.linalg.lstsq(jacobian * weights[:, None], error, rcond=1e-10)[0]
        return None


def _radians(joints_deg: Sequence[float]) -> list[float]:
    return [math.radians(v) for v in joints_deg]


def _turned_near(angle: float, seed: float, limit: JointLimit) -> float:
    """A joint angle within its limit, turned by 360° nearer the seed where its range allows."""
    equivalent = nearest_equivalent(angle, seed, limit)
    return limit.clamp(angle) if equivalent is None else equivalent


def _seed(seed: Sequence[float]) -> tuple[float, ...]:
    start = tuple(float(v) for v in seed)
    if len(start) != JOINTS:
        raise ValueError(f"a seed has {JOINTS} joint angles, not {len(start)}")
    return start
