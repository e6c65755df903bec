"""Following joint targets through a program in file order: soft limits (P010) and reach (P017).

The state is what the text alone tells: the power-on angles at the top, then every absolute target. A
relative target (`J2'4`) is checked from the last known angle of its joint. Whatever the text cannot
tell makes a joint unknown, and an unknown joint is not checked: a register target, a Cartesian move or
an arc (which joints reach it is the controller's choice), G30 reads, homing, calibration, a label that
something jumps to, and the line after a call, a condition or a jump."""

from __future__ import annotations

import math
from collections.abc import Collection
from types import MappingProxyType

from app.findings import Finding, Text
from app.program import instructions as ins
from app.program.codes import SEVERITY
from app.program.parsed import ParsedLine
from app.robot.kinematics.base import Kinematics, Pose
from app.robot.params.model import JOINTS, RobotParameters

_POSE_DECIMALS = 6  # poses equal to a micrometre and a millionth of a degree share one answer
_TOLERANCE = 1e-9  # JointLimit.contains's
_JOINT_INDEX = MappingProxyType({axis: i for i, axis in enumerate(ins.JOINT_AXES)})
_FORGETTING = frozenset(
    {ins.MemoryRead, ins.RunArc, ins.Call, ins.Jump, ins.IfThen, ins.IfElse, ins.FileJump, ins.Exit}
)
_CONSTANTS = frozenset({ins.Number, ins.Immediate})  # what ins.constant reads
_FAR_MM = 1e5  # no arm of this kind reaches 100 m: such a target needs no inverse kinematics


# The joint angles known (None: unknown) and the kinematics still in use (None after an H0 setting).
MotionState = tuple[tuple[float | None, ...], Kinematics | None]


def _deg(value: float) -> str:
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


class MotionCheck:
    """Feed it every instruction in file order with `visit`; it appends P010 and P017 findings. It acts
    only on KINDS: a caller may leave the rest out."""

    # What `visit` acts on (keep the two in step).
    KINDS = frozenset(
        {ins.JointMove, ins.CartesianMove, ins.ArcPoint, *_FORGETTING, ins.SeekHome, ins.CalibrateJoint}
        | {ins.Setting, ins.Label}
    )

    def __init__(
        self,
        params: RobotParameters | None,
        kinematics: Kinematics | None,
        referenced_labels: Collection[str],
        reachable: dict[tuple[float, ...], bool] | None = None,
    ) -> None:
        self._limits = params.limits if params is not None else None
        # the tolerance of JointLimit.contains, unrolled: this runs for every joint target
        self._lows = [lim.negative - _TOLERANCE for lim in params.limits] if params is not None else None
        self._highs = [lim.positive + _TOLERANCE for lim in params.limits] if params is not None else None
        self._power_on = tuple(params.power_on_angles) if params is not None else (0.0,) * JOINTS
        self._joints: list[float | None] = list(self._power_on) if params is not None else [None] * JOINTS
        self._kinematics = kinematics
        self._referenced = referenced_labels
        # Whether a pose is reached, by pose: a caller checking the same text again may lend its own.
        self._reachable: dict[tuple[float, ...], bool] = {} if reachable is None else reachable
        # Lines of the same text share their nodes: a Cartesian move's pose is worked out once per node.
        self._poses: dict[int, tuple[float, ...] | None] = {}

    def visit(self, line: ParsedLine, instruction: ins.Instruction, out: list[Finding]) -> None:
        kind = type(instruction)
        if kind is ins.JointMove:
            self.joint_move(line, instruction, out)  # type: ignore[arg-type]
        elif kind is ins.CartesianMove or kind is ins.ArcPoint:
            self._cartesian(line, instruction, out)  # type: ignore[arg-type]
            if kind is ins.CartesianMove:
                self._forget()
        elif kind in _FORGETTING:
            self._forget()
        elif kind is ins.SeekHome or kind is ins.CalibrateJoint:
            self._joints[instruction.joint - 1] = None  # type: ignore[union-attr]
        elif kind is ins.Setting and instruction.name is ins.SettingName.H0:  # type: ignore[union-attr]
            self._kinematics = None  # the base height changed: the model in hand no longer fits
        elif kind is ins.Label and instruction.name in self._referenced:  # type: ignore[union-attr]
            self._forget()

    def state(self) -> MotionState:
        """What the check knows before the next instruction: resume from it to check a program's tail."""
        return tuple(self._joints), self._kinematics

    def resume(self, state: MotionState) -> None:
        self._joints = list(state[0])
        self._kinematics = state[1]

    def _forget(self) -> None:
        self._joints = [None] * JOINTS

    def joint_move(self, line: ParsedLine, move: ins.JointMove, out: list[Finding]) -> bool:
        """Follow a joint move; True where its targets are not plain numbers on distinct joints in
        order (a register, an axis out of order or twice): only then may the line have findings of
        its own (P011, P019), which the caller looks for."""
        joints = self._joints
        lows = self._lows
        highs = self._highs
        index_of = _JOINT_INDEX
        register = ins.Register
        last = -1
        irregular = False
        for target in move.targets:
            index = index_of[target.axis]
            if index <= last:
                irregular = True
            last = index
            value = target.value
            if type(value) is register:
                joints[index] = None  # a register: known only when the program runs
                irregular = True
                continue
            if target.relative:
                base = joints[index]
                if base is None:
                    continue
                angle = base + value.value  # type: ignore[union-attr]
            else:
                base = None
                angle = value.value  # type: ignore[union-attr]
            joints[index] = angle
            if lows is not None and not lows[index] <= angle <= highs[index]:  # type: ignore[index]
                out.append(self._outside(line, target, angle, base))
        return irregular

    def _outside(self, line: ParsedLine, target: ins.AxisTarget, angle: float, base: float | None) -> Finding:
        limit = self._limits[_JOINT_INDEX[target.axis]]  # type: ignore[index]
        name = target.axis.value
        step = angle - base if base is not None else 0.0
        how_en = f" ({_deg(base)}° plus {_deg(step)}°)" if base is not None else ""
        how_zh = f"（{_deg(base)}° 加 {_deg(step)}°）" if base is not None else " "
        span = f"{_deg(limit.negative)}° … {_deg(limit.positive)}°"
        return Finding(
            "P010",
            SEVERITY["P010"],
            line.number,
            target.start + 1,
            Text(
                f"{name} target {_deg(angle)}°{how_en} is outside the soft limits {span} "
                "of the parameter file",
                f"{name} 目标 {_deg(angle)}°{how_zh}超出参数文件的软限位 {span}",
            ),
        )

    def _cartesian(
        self, line: ParsedLine, move: ins.CartesianMove | ins.ArcPoint, out: list[Finding]
    ) -> None:
        kinematics = self._kinematics
        if kinematics is None:
            return
        ident = id(move)
        if ident in self._poses:
            key = self._poses[ident]
        else:
            key = self._poses[ident] = _pose_key(move)
        if key is None:
            return
        reachable = self._reachable.get(key)
        if reachable is None and any(abs(v) > _FAR_MM for v in key[:3]):
            reachable = self._reachable[key] = False
        if reachable is None:
            seed = [self._power_on[i] if j is None else j for i, j in enumerate(self._joints)]
            reachable = self._reachable[key] = kinematics.reachable(Pose(*key), seed)
        if reachable:
            return
        values = {target.axis: target.value.value for target in move.targets}  # type: ignore[union-attr]
        where = " ".join(f"{axis.value}={_deg(float(values[axis]))}" for axis in ins.POSE_AXES)
        out.append(
            Finding(
                "P017",
                SEVERITY["P017"],
                line.number,
                move.start + 1,
                Text(
                    f"the arm cannot reach {where} within the limits of the parameter file",
                    f"在参数文件的限位内，机械臂无法到达 {where}",
                ),
            )
        )


def _pose_key(move: ins.CartesianMove | ins.ArcPoint) -> tuple[float, ...] | None:
    """The pose a move names, as the reach cache keys it; None where the text does not tell all of it
    (a register or a relative target, an axis missing: P016 says that) or a value is not finite."""
    values: dict[ins.Axis, float] = {}
    for target in move.targets:
        value = target.value
        if target.relative or type(value) not in _CONSTANTS:
            return None
        values[target.axis] = float(value.value)  # type: ignore[union-attr]
    try:
        x, y, z, a, b, c = (values[axis] for axis in ins.POSE_AXES)
    except KeyError:
        return None
    finite = math.isfinite
    if not (finite(x) and finite(y) and finite(z) and finite(a) and finite(b) and finite(c)):
        return None
    # A turn by 360° is the same orientation; folding them in keeps absurd angles out of the solver.
    fold = math.fmod
    places = _POSE_DECIMALS
    return (
        round(x, places),
        round(y, places),
        round(z, places),
        round(fold(a, 360.0), places),
        round(fold(b, 360.0), places),
        round(fold(c, 360.0), places),
    )
