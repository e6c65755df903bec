"""The motion instructions compiled to run: joint, Cartesian and arc moves, G30 moves to memory words,
REPOS homing, and the MARKPOS transform that shifts the Cartesian targets after it."""

from __future__ import annotations

from collections.abc import Callable

from app.program import actions as act
from app.program import instructions as ins
from app.program.actions import Outcome
from app.program.markpos import MarkTransform
from app.program.operands import VALUE_LIMIT, BadLine, Operands, Run, bounded
from app.robot.kinematics.base import Pose

_POSE_AXES = frozenset(ins.POSE_AXES)
_CARTESIAN_AXES = frozenset(ins.CARTESIAN_AXES)


class MotionInstructions:
    """Compiles the instructions that ask the machine to move. Holds what they leave for the ones after
    them: the arc's second and third points (G22, G23) and the MARKPOS transform."""

    def __init__(self, operands: Operands) -> None:
        self._o = operands
        self._arc_second: Pose | None = None
        self._arc_third: Pose | None = None
        self._mark_template: tuple[float, float, float, float] | None = None
        self._mark: MarkTransform | None = None

    def joint_move(self, node: ins.JointMove) -> Run:
        joints = [t.axis.joint for t in node.targets]
        if len(set(joints)) != len(joints) or None in joints:
            raise BadLine("a joint named twice")
        getters = [self._o.float_value(t.value) for t in node.targets]
        relative = [t.relative for t in node.targets]
        motion, fault = node.motion, self._o.fault
        goal = act.JointGoal

        def run() -> Outcome:
            values = [g() for g in getters]
            if not bounded(values):
                return fault("a joint target out of range")
            goals = tuple(goal(j, v, r) for j, v, r in zip(joints, values, relative, strict=True))  # type: ignore[arg-type]
            return act.MoveJoints(motion, goals)

        return run

    def _cartesian_goals(
        self, targets: tuple[ins.AxisTarget, ...], allow_relative: bool
    ) -> Callable[[], list[act.AxisGoal] | None]:
        axes = [t.axis for t in targets]
        if len(set(axes)) != len(axes):
            raise BadLine("an axis named twice")
        if not set(axes) >= _POSE_AXES or not set(axes) <= _CARTESIAN_AXES:
            raise BadLine("a Cartesian target needs X Y Z A B C")
        if not allow_relative and any(t.relative for t in targets):
            raise BadLine("an arc point cannot be relative")
        getters = [self._o.float_value(t.value) for t in targets]
        relative = [t.relative for t in targets]

        def read() -> list[act.AxisGoal] | None:
            values = {a: g() for a, g in zip(axes, getters, strict=True)}
            if not bounded(list(values.values())):
                return None
            mark = self._mark
            rel = dict(zip(axes, relative, strict=True))
            if mark is not None:
                x, y = values[ins.Axis.X], values[ins.Axis.Y]
                if rel[ins.Axis.X] and rel[ins.Axis.Y]:
                    values[ins.Axis.X], values[ins.Axis.Y] = mark.offset(x, y)
                elif not rel[ins.Axis.X] and not rel[ins.Axis.Y]:
                    values[ins.Axis.X], values[ins.Axis.Y] = mark.point(x, y)
                if not rel[ins.Axis.A]:
                    values[ins.Axis.A] += mark.turn_deg
            return [act.AxisGoal(a, values[a], rel[a]) for a in axes]

        return read

    def cartesian_move(self, node: ins.CartesianMove) -> Run:
        read = self._cartesian_goals(node.targets, allow_relative=True)
        motion, fault = node.motion, self._o.fault

        def run() -> Outcome:
            goals = read()
            if goals is None:
                return fault("a Cartesian target out of range")
            return act.MoveCartesian(motion, tuple(goals))

        return run

    def arc_point(self, node: ins.ArcPoint) -> Run:
        read = self._cartesian_goals(node.targets, allow_relative=False)
        second, fault = node.motion is ins.Motion.ARC_SECOND_POINT, self._o.fault

        def run() -> Outcome | None:
            goals = read()
            if goals is None:
                return fault("an arc point out of range")
            v = {g.axis: g.value for g in goals}
            pose = Pose(v[ins.Axis.X], v[ins.Axis.Y], v[ins.Axis.Z], v[ins.Axis.A], v[ins.Axis.B],
                        v[ins.Axis.C], v.get(ins.Axis.D, 0.0))  # fmt: skip
            if second:
                self._arc_second = pose
            else:
                self._arc_third = pose
            return None

        return run

    def run_arc(self, node: ins.RunArc) -> Run:
        degrees = None if node.degrees is None else self._o.float_value(node.degrees)
        fault = self._o.fault

        def run() -> Outcome:
            second, third = self._arc_second, self._arc_third
            if second is None or third is None:
                return fault("DEGREE= needs G22 and G23 before it")
            self._arc_second = self._arc_third = None
            sweep = None if degrees is None else degrees()
            if sweep is not None and not -VALUE_LIMIT < sweep < VALUE_LIMIT:
                return fault("DEGREE= out of range")
            return act.MoveArc(second, third, sweep)

        return run

    def memory_read(self, node: ins.MemoryRead) -> Run:
        axes = [t.axis for t in node.targets]
        fault = self._o.fault
        if all(a.joint is not None for a in axes):
            joints = [a.joint for a in axes]
            if len(set(joints)) != len(joints):
                raise BadLine("a joint named twice")
            getters = [self._o.float_value(t.value) for t in node.targets]

            def run_joints() -> Outcome:
                values = [g() for g in getters]
                if not bounded(values):
                    return fault("a memory word out of range for a joint")
                goals = tuple(act.JointGoal(j, v, False) for j, v in zip(joints, values, strict=True))  # type: ignore[arg-type]
                return act.MoveJoints(ins.Motion.JOINT_PTP, goals)

            return run_joints
        if any(a.joint is not None for a in axes):
            raise BadLine("joints and Cartesian axes in one G30 EQ01")
        read = self._cartesian_goals(node.targets, allow_relative=False)

        def run_cartesian() -> Outcome:
            goals = read()
            if goals is None:
                return fault("a memory word out of range for a Cartesian target")
            return act.MoveCartesian(ins.Motion.CARTESIAN_PTP, tuple(goals))

        return run_cartesian

    def seek_home(self, node: ins.SeekHome) -> Run:
        seek = act.SeekHome(node.joint, node.direction, node.until_high)
        return lambda: seek

    def mark(self, node: ins.MarkPosition) -> Run:
        getters = [self._o.float_value(node.value_of(k)) for k in ("X1", "Y1", "X2", "Y2")]  # type: ignore[arg-type]
        here, fault = node.here, self._o.fault

        def run() -> Outcome | None:
            x1, y1, x2, y2 = (g() for g in getters)
            points = (x1, y1, x2, y2)
            if not bounded(list(points)):
                return fault("a mark point out of range")
            if here:
                self._mark_template, self._mark = points, None
                return None
            template = self._mark_template
            if template is None:
                return fault("MARKPOS needs MARKPOS_HERE before it")
            mark = MarkTransform.between(template, points)
            if mark is None:
                return fault("the two mark points coincide")
            self._mark = mark
            return None

        return run
