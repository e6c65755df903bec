"""A dry run of a program for the editor's path preview: its moves' targets (joints and TCP poses) and how
long each takes at the speed settings in force, without a controller, loops bounded by a step limit (and
where asked, a move limit, or the first move that leaves the run in a state it was in).

Joint moves and point-to-point Cartesian moves are timed exactly as the simulated controller runs them
(the VE/AC/DE trapezoid of the joint with the longest travel in pulses); straight lines and arcs are
estimated from a few solved points (the controller solves one every UNIT mm). Inputs are assumed at the
levels given (a wait for another level is noted and passed), HOME seeks are noted and take no time, STO
is passed over."""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, MutableMapping, MutableSequence, Sequence
from dataclasses import dataclass, replace
from enum import Enum

from app.program import actions as act
from app.program.arc import arc_path
from app.program.instructions import Axis, Motion, SettingName
from app.program.interpreter import Interpreter, line_echo
from app.program.machine import PORTS_IN, PORTS_OUT, REGISTER_COUNT
from app.program.parsed import Program
from app.robot.kinematics.base import Kinematics, Pose
from app.robot.motion_time import joint_move_time, trapezoid_time
from app.robot.params.model import RobotParameters

STEP_LIMIT = 100_000
LINE_MM_S = 100.0  # a straight line runs at VP % of this (protocol.md section 3)
TURN_DEG_S = 45.0  # a pure turn of the tool, the same
_SAMPLES = 8  # points solved along a line or an arc to estimate its joint speeds
_LINES = frozenset({Motion.CARTESIAN_LINE, Motion.CARTESIAN_LINE_SMOOTH})


class MoveKind(Enum):
    JOINT = "joint"  # G00 G01, G30 EQ01 with joints
    POINT_TO_POINT = "point to point"  # G20 G40, G30 EQ01 with X…C
    LINE = "line"  # G21 G41
    ARC = "arc"  # G06 DEGREE=


class StopReason(Enum):
    END = "end"  # the last line ran
    EXIT = "exit"  # G08 EXIT
    FAULT = "fault"  # a line that cannot run (the controller would pause there)
    STEP_LIMIT = "step limit"  # still running after the step limit (a loop)
    MOVE_LIMIT = "move limit"  # still running after the move limit
    REPEATS = "repeats"  # back in a state it was in after an earlier move: from here it repeats itself


@dataclass(frozen=True, slots=True)
class PlannedMove:
    """One move: the line it comes from, when it starts and how long it takes (s), the joints (°) and
    TCP pose it ends at (pose None without kinematics), and for an arc the poses along it. `reachable`
    False (only where the dry run keeps going past such a move): the pose (or a point of the arc) is out
    of reach; the arm stays where it was (`joints`) and the move takes no time."""

    line: int | None
    kind: MoveKind
    code: str  # G00 … G41, or `G06 DEGREE`
    start_s: float
    seconds: float
    joints: tuple[float, ...]
    pose: Pose | None
    within_limits: bool
    path: tuple[Pose, ...] = ()
    reachable: bool = True


@dataclass(frozen=True, slots=True)
class Note:
    """Something the dry run passed over that a real run would not: `line` and what."""

    line: int | None
    text: str


@dataclass(frozen=True, slots=True)
class Printed:
    line: int | None
    register: int
    value: int | float
    floating: bool


@dataclass(frozen=True, slots=True)
class DryRun:
    moves: tuple[PlannedMove, ...]
    total_s: float
    steps: int
    stop: StopReason
    fault: act.Fault | None
    notes: tuple[Note, ...]
    printed: tuple[Printed, ...]
    registers: tuple[int | float, ...]


@dataclass
class _Speeds:
    ve: float
    ac: float
    de: float
    vpp: float
    vp: float
    unit_mm: float = 1.0


class PreviewMachine:
    """The machine of a dry run (also a plain machine for running programs in tests): registers as at
    power-on, memory words, output levels, inputs at fixed levels, time as the dry run counts it."""

    def __init__(
        self,
        params: RobotParameters,
        inputs: Sequence[bool] | None = None,
        files: Mapping[int, Program] | None = None,
    ) -> None:
        self.params = params
        self._registers: list[int | float] = [0] * REGISTER_COUNT
        self._registers[141], self._registers[142] = params.prm_vlim, params.prm_tpul
        self._registers[187] = 0 if params.sensor_limits_enforced else 1
        self._registers[188] = 0 if params.soft_limits_enforced else 1
        self._registers[189] = 1
        self._memory: dict[int, int | float] = {}
        self.inputs = list(inputs) if inputs is not None else [True] * PORTS_IN
        self.outputs = [False] * PORTS_OUT
        self.speeds = _Speeds(params.ve, params.ac, params.de, params.vpp, params.vp)
        self.files = dict(files or {})
        self.now_s = 0.0
        self.printed: list[Printed] = []
        self.sent: list[str | int] = []
        self.echoed: list[str] = []
        self.calibrations: dict[int, float] = {}
        self.h0_changed = False
        self.line: int | None = None

    @property
    def registers(self) -> MutableSequence[int | float]:
        return self._registers

    @property
    def memory(self) -> MutableMapping[int, int | float]:
        return self._memory

    def echo(self, text: str) -> None:
        self.echoed.append(text)

    def print_value(self, register: int, value: int | float, floating: bool) -> None:
        self.printed.append(Printed(self.line, register, value, floating))

    def report_memory(self, address: int, value: int | float) -> None:
        pass

    def copyright(self) -> None:
        pass

    def send_com2(self, data: str | int) -> None:
        self.sent.append(data)

    def encoder_command(self, text: str) -> None:
        pass

    def set_output(self, port: int, high: bool) -> None:
        self.outputs[port] = high

    def input_levels(self) -> Sequence[bool]:
        return self.inputs

    def output_levels(self) -> Sequence[bool]:
        return self.outputs

    def clock_values(self) -> tuple[int, int, int, int]:
        ms = int(self.now_s * 1000.0)
        return ms // 3_600_000 % 24, ms // 60_000 % 60, ms // 1000 % 60, ms % 1000

    def apply_setting(self, name: SettingName, value: float) -> bool:
        s = self.speeds
        if name in (SettingName.VE, SettingName.AC, SettingName.DE, SettingName.VPP) and value <= 0:
            return False
        if (name is SettingName.VP and not 0 < value <= 100) or (
            name in (SettingName.RCM, SettingName.GCM) and value not in (0, 1)
        ):
            return False
        if (name is SettingName.UNIT and value <= 0) or (name is SettingName.H0 and value < 0):
            return False
        if name in (SettingName.VE, SettingName.AC, SettingName.DE):
            setattr(s, name.value.lower(), value)
        elif name is SettingName.VPP:
            s.vpp, s.ve = value, value * s.vp / 100.0
        elif name is SettingName.VP:
            s.vp, s.ve = value, s.vpp * value / 100.0
        elif name is SettingName.UNIT:
            s.unit_mm = value
        elif name is SettingName.H0:
            self.params = replace(self.params, dh=replace(self.params.dh, h0=value))
            self.h0_changed = True
        return True

    def calibrate_joint(self, joint: int, value: float) -> bool:
        self.calibrations[joint] = value * 360.0 / self.params.pulses_per_rev[joint - 1]
        return True

    def run_file(self, slot: int) -> Program | None:
        return self.files.get(slot)

    def state(self) -> tuple[object, ...]:
        """What of the machine can change what a program does next: inputs are fixed, and the time reaches
        a program only through the registers a clock read fills."""
        s = self.speeds
        return (tuple(self._registers), tuple(sorted(self._memory.items())), tuple(self.outputs),
                (s.ve, s.ac, s.de, s.vpp, s.vp, s.unit_mm), self.params.dh.h0)  # fmt: skip


class _Planner:
    def __init__(
        self, machine: PreviewMachine, kinematics: Kinematics | None, start: Sequence[float] | None
    ) -> None:
        self.m = machine
        self.kin = kinematics
        first = start if start is not None else machine.params.power_on_angles
        self.joints = tuple(float(v) for v in first)
        self.moves: list[PlannedMove] = []
        self.notes: list[Note] = []
        self.keep_going = False  # past an unreachable target (a move recorded as not reached)

    def _kinematics(self) -> Kinematics | None:
        if self.m.h0_changed and self.kin is not None:
            from app.robot.kinematics.backends import make_kinematics

            self.m.h0_changed = False
            try:
                self.kin = make_kinematics(self.m.params)
            except (ImportError, RuntimeError, ValueError):
                self.kin = None
        return self.kin

    def _pose(self, joints: Sequence[float]) -> Pose | None:
        kin = self._kinematics()
        return kin.fk(joints) if kin is not None else None

    def _within_limits(self, joints: Sequence[float]) -> bool:
        return all(self.m.params.limits[j].contains(a) for j, a in enumerate(joints))

    def _record(self, line: int | None, kind: MoveKind, code: str, seconds: float, joints: tuple[float, ...],
                pose: Pose | None, path: tuple[Pose, ...] = (), reachable: bool = True) -> None:  # fmt: skip
        self.moves.append(PlannedMove(line, kind, code, self.m.now_s, seconds, joints, pose,
                                      self._within_limits(joints), path, reachable))  # fmt: skip
        self.m.now_s += seconds
        self.joints = joints

    def _ppr(self) -> tuple[int, ...]:
        return self.m.params.pulses_per_rev

    def calibrate(self) -> None:
        if self.m.calibrations:
            joints = list(self.joints)
            for joint, angle in self.m.calibrations.items():
                joints[joint - 1] = angle
            self.m.calibrations.clear()
            self.joints = tuple(joints)

    def joint_move(self, line: int | None, move: act.MoveJoints) -> None:
        target = list(self.joints)
        for g in move.goals:
            target[g.joint - 1] = target[g.joint - 1] + g.value if g.relative else g.value
        s = self.m.speeds
        seconds = joint_move_time(self.joints, target, self._ppr(), s.ve, s.ac, s.de)
        joints = tuple(target)
        self._record(line, MoveKind.JOINT, move.motion.value, seconds, joints, self._pose(joints))

    def cartesian_move(self, line: int | None, move: act.MoveCartesian) -> str | None:
        """None, or why the move cannot be made."""
        kin = self._kinematics()
        if kin is None:
            return "no kinematics for a Cartesian move"
        here = kin.fk(self.joints)
        v = {Axis.X: here.x, Axis.Y: here.y, Axis.Z: here.z, Axis.A: here.a, Axis.B: here.b, Axis.C: here.c,
             Axis.D: here.d}  # fmt: skip
        for g in move.goals:
            v[g.axis] = v[g.axis] + g.value if g.relative else g.value
        pose = Pose(v[Axis.X], v[Axis.Y], v[Axis.Z], v[Axis.A], v[Axis.B], v[Axis.C], v[Axis.D])
        solved = kin.ik(pose, self.joints).joints
        if solved is None:
            kind = MoveKind.LINE if move.motion in _LINES else MoveKind.POINT_TO_POINT
            return self._unreachable(line, kind, move.motion.value, pose, (), "the target is out of reach")
        s = self.m.speeds
        if move.motion in (Motion.CARTESIAN_PTP, Motion.CARTESIAN_PTP_DIRECT):
            accel = s.ac if move.motion is Motion.CARTESIAN_PTP else math.inf
            decel = s.de if move.motion is Motion.CARTESIAN_PTP else math.inf
            seconds = joint_move_time(self.joints, solved, self._ppr(), s.ve, accel, decel)
            self._record(line, MoveKind.POINT_TO_POINT, move.motion.value, seconds, solved, pose)
            return None
        length = math.dist((here.x, here.y, here.z), (pose.x, pose.y, pose.z))
        extent = length if length > 1e-9 else _turn_deg(here, pose)
        full = LINE_MM_S if length > 1e-9 else TURN_DEG_S
        samples = [self.joints, solved]
        seconds = self._path_time(extent, full, samples, move.motion is Motion.CARTESIAN_LINE_SMOOTH)
        self._record(line, MoveKind.LINE, move.motion.value, seconds, solved, pose)
        return None

    def arc(self, line: int | None, move: act.MoveArc) -> str | None:
        kin = self._kinematics()
        if kin is None:
            return "no kinematics for an arc"
        here = kin.fk(self.joints)
        path = arc_path(here, move.second, move.third, move.degrees, self.m.speeds.unit_mm)
        if path is None:
            return "the three arc points lie on one line"
        samples = [self.joints]
        step = max(len(path.poses) // _SAMPLES, 1)
        for pose in [*path.poses[step::step], path.poses[-1]]:
            solved = kin.ik(pose, samples[-1]).joints
            if solved is None:
                why = "a point of the arc is out of reach"
                return self._unreachable(line, MoveKind.ARC, "G06 DEGREE", path.poses[-1], path.poses, why)
            samples.append(solved)
        seconds = self._path_time(path.length, LINE_MM_S, samples, True)
        self._record(line, MoveKind.ARC, "G06 DEGREE", seconds, samples[-1], path.poses[-1], path.poses)
        return None

    def _unreachable(
        self, line: int | None, kind: MoveKind, code: str, pose: Pose, path: tuple[Pose, ...], why: str
    ) -> str | None:
        """`why`, or with `keep_going` None: the move recorded as not reached and a note of it."""
        if not self.keep_going:
            return why
        self._record(line, kind, code, 0.0, self.joints, pose, path, reachable=False)
        self.notes.append(Note(line, f"{why}: the arm stays where it was"))
        return None

    def _path_time(
        self, extent: float, full: float, samples: list[Sequence[float]], accelerate: bool
    ) -> float:
        """As the controller runs a path: at VP % of `full`, slower where a joint would exceed VE."""
        if extent <= 1e-9:
            return 0.0
        s = self.m.speeds
        ppr = self._ppr()
        per_unit = 0.0
        segment = extent / (len(samples) - 1)
        for a, b in itertools.pairwise(samples):
            travel = max(abs(y - x) * ppr[j] / 360.0 for j, (x, y) in enumerate(zip(a, b, strict=True)))
            per_unit = max(per_unit, travel / segment)
        speed = full * s.vp / 100.0
        if per_unit > 0:
            speed = min(speed, s.ve / per_unit)
        if not accelerate or per_unit == 0:
            return extent / speed
        return trapezoid_time(extent, speed, s.ac / per_unit, s.de / per_unit)


def _turn_deg(a: Pose, b: Pose) -> float:
    from app.robot.kinematics.orientation import matrix_from_abc

    r = matrix_from_abc(a.a, a.b, a.c).T @ matrix_from_abc(b.a, b.b, b.c)
    return math.degrees(math.acos(max(-1.0, min(1.0, (float(r.trace()) - 1.0) / 2.0))))


def dry_run(
    program: Program,
    params: RobotParameters,
    *,
    kinematics: Kinematics | None = None,
    start_joints: Sequence[float] | None = None,
    inputs: Sequence[bool] | None = None,
    files: Mapping[int, Program] | None = None,
    step_limit: int = STEP_LIMIT,
    keep_going: bool = False,
    move_limit: int | None = None,
    stop_on_repeat: bool = False,
) -> DryRun:
    """Run `program` without a controller from `start_joints` (default: the power-on angles). `kinematics`:
    the arm's (default: built from `params`; without it Cartesian moves are faults). `inputs`: the levels
    of P0–P31 (default all high). `files`: the run files FLTAB may jump to. `keep_going`: an unreachable
    target (or arc point) is recorded as a move not reached and the run goes on (the path preview marks
    it), instead of ending the run as the controller would. `move_limit`: stop after that many moves.
    `stop_on_repeat`: stop after a move that leaves the run where an earlier one left it (the same place in
    the program, joints and machine state): a loop that would only draw the same moves again. Never raises
    for any program."""
    if kinematics is None:
        from app.robot.kinematics.backends import make_kinematics

        try:
            kinematics = make_kinematics(params)
        except (ImportError, RuntimeError, ValueError):
            kinematics = None
    machine = PreviewMachine(params, inputs, files)
    planner = _Planner(machine, kinematics, start_joints)
    planner.keep_going = keep_going
    interpreter = Interpreter(program, machine)
    stop, fault = StopReason.STEP_LIMIT, None
    seen: set[tuple[object, ...]] = set()  # the states after each move, with stop_on_repeat
    while interpreter.steps < step_limit:
        machine.line = interpreter.line
        line = machine.line
        outcome = interpreter.step()
        if outcome is None:
            planner.calibrate()
            continue
        problem: str | None = None
        match outcome:
            case act.MoveJoints():
                planner.joint_move(line, outcome)
            case act.MoveCartesian():
                problem = planner.cartesian_move(line, outcome)
            case act.MoveArc():
                problem = planner.arc(line, outcome)
            case act.WaitTime(seconds):
                machine.now_s += seconds
            case act.WaitForInput(port, high):
                if bool(machine.inputs[port]) != high:
                    planner.notes.append(Note(line, f"waits for P{port}.{int(high)}: passed over"))
            case act.SeekHome(joint=joint):
                planner.notes.append(Note(line, f"seeks the HOME sensor of J{joint}: not simulated"))
            case act.PauseProgram():
                planner.notes.append(Note(line, "STO: the program pauses here"))
            case act.ExitProgram():
                stop = StopReason.EXIT
                break
            case act.ProgramEnd():
                stop = StopReason.END
                break
            case act.Fault():
                stop, fault = StopReason.FAULT, outcome
                break
        if problem is not None:
            stop = StopReason.FAULT
            fault = act.Fault(act.FaultKind.LINE, problem, _quote(interpreter.program, line), None, line)
            break
        if isinstance(outcome, act.MoveJoints | act.MoveCartesian | act.MoveArc):
            if move_limit is not None and len(planner.moves) >= move_limit:
                stop = StopReason.MOVE_LIMIT
                break
            if stop_on_repeat:
                state = (interpreter.place, planner.joints, machine.state())
                if state in seen:
                    stop = StopReason.REPEATS
                    break
                seen.add(state)
    return DryRun(tuple(planner.moves), machine.now_s, interpreter.steps, stop, fault, tuple(planner.notes),
                  tuple(machine.printed), tuple(machine.registers))  # fmt: skip


def _quote(program: Program | None, line: int | None) -> str:
    if program is None or line is None:
        return ""
    try:
        return line_echo(program.line(line))
    except IndexError:
        return ""
