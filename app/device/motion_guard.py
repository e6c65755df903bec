"""Soft limits enforced by the host while the controller does not enforce them (`_sIRQ=1`, V188=1).

Every jog and move the application sends passes through `MotionGuard` first. A hold-jog is also stopped
ahead of the limit: `must_stop` looks one position-poll period ahead and adds the braking distance.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from app.findings import Text
from app.program.instructions import JointMove, constant
from app.program.parser import parse_line
from app.robot.params.model import RobotParameters

MARGIN_DEG = 0.05  # a joint this close to its limit counts as at it


@dataclass(frozen=True, slots=True)
class Refusal:
    """Why a motion was not sent: the joint, the side (+1/−1) of the limit, and a message."""

    joint: int
    side: int
    limit_deg: float
    message: Text


class MotionGuard:
    def __init__(self, params: RobotParameters, v188: int | None = None) -> None:
        self._params = params
        self._v188 = v188

    @property
    def params(self) -> RobotParameters:
        return self._params

    @property
    def controller_enforces(self) -> bool:
        """V188 is the live switch where it was read; otherwise the parameter file's `_sIRQ` says."""
        if self._v188 is not None:
            return self._v188 == 0
        return self._params.soft_limits_enforced

    @property
    def active(self) -> bool:
        return not self.controller_enforces

    def with_v188(self, v188: int | None) -> MotionGuard:
        return MotionGuard(self._params, v188)

    def with_parameters(self, params: RobotParameters) -> MotionGuard:
        return MotionGuard(params, self._v188)

    def _refusal(self, joint: int, side: int, target: float) -> Refusal:
        limit = self._params.limit(joint)
        bound = limit.positive if side > 0 else limit.negative
        side_en, side_zh = ("positive", "正") if side > 0 else ("negative", "负")
        return Refusal(
            joint,
            side,
            bound,
            Text(
                f"J{joint} to {target:.3f}° would pass its {side_en} soft limit "
                f"{bound:g}° (enforced by RobotAnno Studio: soft limits are off in the controller)",
                f"J{joint} 到 {target:.3f}° 将超出{side_zh}软限位 {bound:g}°"
                f"（控制器软限位已关闭，由 RobotAnno Studio 执行）",
            ),
        )

    def check_jog(self, joint: int, side: int, angle_deg: float) -> Refusal | None:
        """A hold-jog of `joint` towards `side` from `angle_deg`."""
        if not self.active:
            return None
        limit = self._params.limit(joint)
        if side > 0 and angle_deg >= limit.positive - MARGIN_DEG:
            return self._refusal(joint, side, angle_deg)
        if side < 0 and angle_deg <= limit.negative + MARGIN_DEG:
            return self._refusal(joint, side, angle_deg)
        return None

    def check_move(self, targets_deg: Mapping[int, float]) -> Refusal | None:
        """A move to absolute joint targets (a step jog is its target: current angle plus the step)."""
        if not self.active:
            return None
        for joint, target in sorted(targets_deg.items()):
            limit = self._params.limit(joint)
            if target > limit.positive + 1e-9:
                return self._refusal(joint, +1, target)
            if target < limit.negative - 1e-9:
                return self._refusal(joint, -1, target)
        return None

    def check_line(self, text: str, joints_deg: Sequence[float | None]) -> Refusal | None:
        """A program line typed for sending (the console): its joint targets, absolute or relative to
        `joints_deg`, checked as a move. Targets held in registers are unknown here and pass."""
        if not self.active:
            return None
        targets: dict[int, float] = {}
        for instruction in parse_line(text, 1).instructions:
            if not isinstance(instruction, JointMove):
                continue
            for target in instruction.targets:
                joint, value = target.axis.joint, constant(target.value)
                if joint is None or value is None:
                    continue
                if target.relative:
                    base = joints_deg[joint - 1]
                    if base is None:
                        continue
                    value += base
                targets[joint] = float(value)
        return self.check_move(targets) if targets else None

    def joint_speed_deg_s(self, joint: int, ve: float) -> float:
        return self._params.pulses_to_degrees(joint, ve)

    def must_stop(
        self, joint: int, side: int, angle_deg: float, ve: float, de: float, lookahead_s: float
    ) -> bool:
        """Whether a hold-jog at speed VE must be stopped now to come to rest before the limit, given the
        next position report is `lookahead_s` away and the controller brakes at DE."""
        if not self.active:
            return False
        speed = abs(self.joint_speed_deg_s(joint, ve))
        braking = speed * speed / (2.0 * abs(self.joint_speed_deg_s(joint, de))) if de else 0.0
        ahead = angle_deg + side * (speed * lookahead_s + braking)
        limit = self._params.limit(joint)
        return ahead >= limit.positive - MARGIN_DEG if side > 0 else ahead <= limit.negative + MARGIN_DEG
