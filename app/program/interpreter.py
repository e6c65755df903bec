"""Running a parsed program one instruction at a time: `Interpreter.step()` does what takes no time and
returns what the machine must do (a move, a wait, a pause, the program's end, a fault).

No threads, no sleeps: the simulated controller interleaves the steps with its clock, the dry run with
its estimate of time. Integer instructions follow C on a 32-bit controller (the vendor's examples translate
C): values are truncated toward zero to integers (a float register read by an integer instruction too),
`DIV` truncates toward zero, results wrap to 32 bits; a float that does not fit saturates, NaN reads 0.
Floats are Python floats. Lines sent over serial while a program runs are `inject`ed and run at the next
instruction boundary, before the program's next instruction."""

from __future__ import annotations

import math
import operator
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

from app.program import actions as act
from app.program import instructions as ins
from app.program.actions import FaultKind, Outcome
from app.program.machine import (
    PORTS_IN,
    PORTS_OUT,
    REGISTER_COUNT,
    V_CLOCK,
    V_INPUTS,
    V_OUTPUTS,
    V_SENSORS,
    ProgramMachine,
)
from app.program.markpos import MarkTransform
from app.program.parsed import ParsedLine, Program
from app.program.parser import parse_line
from app.robot.kinematics.base import Pose

CALL_DEPTH_MAX = 32  # nested ACALLs; one more is `ALM CALL STACK`
RUN_SLOTS = range(0, 121)  # FLTAB=0 … FLTAB=120
VALUE_LIMIT = 1e9  # a motion target or a time beyond this is no value a line can mean
INT_MIN, INT_MAX = -(2**31), 2**31 - 1
_INT_SPAN = 2**32

_COMPARE: dict[ins.Comparison, Callable[[float, float], bool]] = {
    ins.Comparison.GE: operator.ge,
    ins.Comparison.LE: operator.le,
    ins.Comparison.EQ: operator.eq,
    ins.Comparison.NE: operator.ne,
    ins.Comparison.GT: operator.gt,
    ins.Comparison.LT: operator.lt,
}
_POSE_AXES = frozenset(ins.POSE_AXES)
_CARTESIAN_AXES = frozenset(ins.CARTESIAN_AXES)


def wrap_int(value: int) -> int:
    """An integer result as a 32-bit register holds it."""
    if INT_MIN <= value <= INT_MAX:
        return value
    return (value - INT_MIN) % _INT_SPAN + INT_MIN


def to_int(value: int | float) -> int:
    """A register's value as an integer instruction reads it: truncated toward zero; a float beyond 32 bits
    saturates and NaN reads 0 (as an ARM float-to-int conversion does)."""
    if type(value) is int:
        return value  # type: ignore[return-value]
    if value != value:
        return 0
    if value >= INT_MAX:
        return INT_MAX
    if value <= INT_MIN:
        return INT_MIN
    return int(value)


def to_float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def c_divide(a: int, b: int) -> int:
    """a / b truncated toward zero, as C divides integers (b not 0)."""
    q = abs(a) // abs(b)
    return wrap_int(q if (a < 0) == (b < 0) else -q)


class _BadLine(Exception):
    """Found while compiling an instruction: it cannot run as written (`ERR <line>` when reached)."""


@dataclass(slots=True)
class _Op:
    run: Callable[[], Outcome | None]
    first: bool  # the line's first instruction: the line is echoed before it runs
    echo: str  # the line trimmed, without its comment
    line: int | None  # 1-based line number in the program; None on a serial line
    source: object | None  # what inject() was given with a serial line


@dataclass(frozen=True, slots=True)
class StepOrigin:
    """Where the instruction of the last step came from: its line as quoted (trimmed, without comment),
    what `inject` was given with a serial line, the program's line number (None for a serial line)."""

    quote: str
    source: object | None
    line: int | None


@dataclass(slots=True)
class _Injected:
    ops: list[_Op]
    index: int = 0


def line_echo(line: ParsedLine) -> str:
    """The line as the controller echoes and quotes it: trimmed, without its comment."""
    text = line.text if line.comment_start is None else line.text[: line.comment_start]
    return text.strip()


class Interpreter:
    """Runs `program` against `machine`. Call `step()` until it returns something other than None; carry
    that out; call `step()` again. After a `ProgramEnd`, `restart()` runs the file again."""

    def __init__(
        self, program: Program | None, machine: ProgramMachine, *, call_depth: int = CALL_DEPTH_MAX
    ) -> None:
        self._m = machine
        self._regs = machine.registers
        self._memory = machine.memory
        self._depth = call_depth
        self._stack: list[int] = []
        self._pc = 0
        self._ops: list[_Op] = []
        self._labels: dict[str, int] = {}
        self._compiled: dict[int, tuple[Program, list[_Op], dict[str, int]]] = {}
        self._injected: deque[_Injected] = deque()
        self._last: tuple[_Injected | None, int] | None = None
        self._current: _Op | None = None
        self._jumped = False
        self._arc_second: Pose | None = None
        self._arc_third: Pose | None = None
        self._mark_template: tuple[float, float, float, float] | None = None
        self._mark: MarkTransform | None = None
        self.steps = 0
        self._load(program, None)

    # --- the program ---------------------------------------------------------------------------
    def _load(self, program: Program | None, slot: int | None) -> None:
        if program is None:
            self._program, self._ops, self._labels = None, [], {}
            return
        cached = self._compiled.get(slot if slot is not None else -1)
        if cached is not None and cached[0] is program:
            _, ops, labels = cached
        else:
            ops, labels = self._compile_program(program)
            self._compiled[slot if slot is not None else -1] = (program, ops, labels)
        self._program, self._ops, self._labels = program, ops, labels

    def _compile_program(self, program: Program) -> tuple[list[_Op], dict[str, int]]:
        ops: list[_Op] = []
        first_op_of_line: dict[int, int] = {}
        for line in program.lines:
            if not line.instructions:
                continue
            first_op_of_line[line.number] = len(ops)
            echo = line_echo(line)
            for k, instruction in enumerate(line.instructions):
                ops.append(_Op(self._compile(instruction), k == 0, echo, line.number, None))
        labels = {name: first_op_of_line[number] for name, number in program.labels.items()}
        return ops, labels

    @property
    def program(self) -> Program | None:
        return self._program

    @property
    def empty(self) -> bool:
        """No instruction to run: no program, or one of blank and comment lines only."""
        return not self._ops

    @property
    def line(self) -> int | None:
        """The program line of the instruction that runs next (None at the end)."""
        return self._ops[self._pc].line if self._pc < len(self._ops) else None

    @property
    def origin(self) -> StepOrigin | None:
        op = self._current
        return None if op is None else StepOrigin(op.echo, op.source, op.line)

    @property
    def call_depth(self) -> int:
        return len(self._stack)

    @property
    def has_injected(self) -> bool:
        return bool(self._injected)

    def restart(self) -> None:
        """From the first line of the running file again, no call outstanding."""
        self._pc = 0
        self._stack.clear()

    def inject(self, text: str, source: object | None = None) -> None:
        """A line sent over serial: it runs at the next instruction boundary, before the program goes on.
        Its jumps and calls act on the program (a call returns to where the program was). Not echoed."""
        parsed = parse_line(text, 0)
        ops = [_Op(self._compile(i), False, line_echo(parsed), None, source) for i in parsed.instructions]
        if ops:
            self._injected.append(_Injected(ops))

    def drop_injected(self) -> None:
        self._injected.clear()

    def rewind(self) -> None:
        """Run the instruction of the last step again on the next step (a pause with `0` interrupted it)."""
        if self._last is None:
            return
        injected, index = self._last
        if injected is None:
            self._pc = index
        else:
            injected.index = index
            if not self._injected or self._injected[0] is not injected:
                self._injected.appendleft(injected)
        self._last = None

    # --- stepping ------------------------------------------------------------------------------
    def step(self) -> Outcome | None:
        """Execute one instruction; None where it took no time and asks nothing of the machine."""
        self.steps += 1
        if self._injected:
            return self._step_injected()
        pc = self._pc
        ops = self._ops
        if pc >= len(ops):
            self._last = None
            return act.ProgramEnd()
        op = ops[pc]
        self._pc = pc + 1
        self._last = (None, pc)
        self._current = op
        if op.first:
            self._m.echo(op.echo)
        return op.run()

    def _step_injected(self) -> Outcome | None:
        line = self._injected[0]
        index = line.index
        op = line.ops[index]
        line.index = index + 1
        self._last = (line, index)
        self._current = op
        self._jumped = False
        outcome = op.run()
        done = self._jumped or line.index >= len(line.ops)
        if done and self._injected and self._injected[0] is line:
            self._injected.popleft()
        return outcome

    def _fault(self, reason: str, kind: FaultKind = FaultKind.LINE, slot: int | None = None) -> act.Fault:
        op = self._current
        assert op is not None
        return act.Fault(kind, reason, op.echo, op.source, op.line, slot)

    # --- compiling one instruction -------------------------------------------------------------
    def _compile(self, instruction: ins.Instruction) -> Callable[[], Outcome | None]:
        compile_one = _COMPILERS.get(type(instruction))
        try:
            if compile_one is None:
                raise _BadLine(f"{type(instruction).__name__} cannot run")
            return compile_one(self, instruction)
        except _BadLine as bad:
            reason = str(bad)
            return lambda: self._fault(reason)

    def _register(self, register: ins.Register) -> int:
        if not 0 <= register.index < REGISTER_COUNT:
            raise _BadLine(f"register V{register.index} does not exist (V0–V511)")
        return register.index

    def _int_value(self, value: ins.Value) -> Callable[[], int]:
        regs = self._regs
        if isinstance(value, ins.Register):
            index = self._register(value)

            def read() -> int:
                v = regs[index]
                return v if type(v) is int else to_int(v)  # type: ignore[return-value]

            return read
        constant = wrap_int(value.value) if isinstance(value.value, int) else to_int(value.value)
        return lambda: constant

    def _float_value(self, value: ins.Value | ins.Memory) -> Callable[[], float]:
        regs = self._regs
        if isinstance(value, ins.Register):
            index = self._register(value)
            return lambda: to_float(regs[index])
        if isinstance(value, ins.Memory):
            memory, address = self._memory, value.address
            return lambda: to_float(memory.get(address, 0))
        constant = to_float(value.value)
        return lambda: constant

    def _raw_value(self, value: ins.Value) -> Callable[[], int | float]:
        """A value as it is (an int or a float), for memory words."""
        regs = self._regs
        if isinstance(value, ins.Register):
            index = self._register(value)
            return lambda: regs[index]
        constant = wrap_int(value.value) if isinstance(value.value, int) else value.value
        return lambda: constant

    def _bounded(self, values: list[float]) -> bool:
        return all(-VALUE_LIMIT < v < VALUE_LIMIT for v in values)

    # --- motion --------------------------------------------------------------------------------
    def _c_joint_move(self, node: ins.JointMove) -> Callable[[], Outcome | None]:
        joints = [t.axis.joint for t in node.targets]
        if len(set(joints)) != len(joints) or None in joints:
            raise _BadLine("a joint named twice")
        getters = [self._float_value(t.value) for t in node.targets]
        relative = [t.relative for t in node.targets]
        motion = node.motion
        goal = act.JointGoal

        def run() -> Outcome:
            values = [g() for g in getters]
            if not self._bounded(values):
                return self._fault("a joint target out of range")
            goals = tuple(goal(j, v, r) for j, v, r in zip(joints, values, relative, strict=True))  # type: ignore[arg-type]
            return act.MoveJoints(motion, goals)

        return run

    def _cartesian_goals(
        self, targets: tuple[ins.AxisTarget, ...], allow_relative: bool
    ) -> Callable[[], list[act.AxisGoal] | None]:
        axes = [t.axis for t in targets]
        if len(set(axes)) != len(axes):
            raise _BadLine("an axis named twice")
        if not set(axes) >= _POSE_AXES or not set(axes) <= _CARTESIAN_AXES:
            raise _BadLine("a Cartesian target needs X Y Z A B C")
        if not allow_relative and any(t.relative for t in targets):
            raise _BadLine("an arc point cannot be relative")
        getters = [self._float_value(t.value) for t in targets]
        relative = [t.relative for t in targets]

        def read() -> list[act.AxisGoal] | None:
            values = {a: g() for a, g in zip(axes, getters, strict=True)}
            if not self._bounded(list(values.values())):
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

    def _c_cartesian_move(self, node: ins.CartesianMove) -> Callable[[], Outcome | None]:
        read = self._cartesian_goals(node.targets, allow_relative=True)
        motion = node.motion

        def run() -> Outcome:
            goals = read()
            if goals is None:
                return self._fault("a Cartesian target out of range")
            return act.MoveCartesian(motion, tuple(goals))

        return run

    def _c_arc_point(self, node: ins.ArcPoint) -> Callable[[], Outcome | None]:
        read = self._cartesian_goals(node.targets, allow_relative=False)
        second = node.motion is ins.Motion.ARC_SECOND_POINT

        def run() -> Outcome | None:
            goals = read()
            if goals is None:
                return self._fault("an arc point out of range")
            v = {g.axis: g.value for g in goals}
            pose = Pose(v[ins.Axis.X], v[ins.Axis.Y], v[ins.Axis.Z], v[ins.Axis.A], v[ins.Axis.B],
                        v[ins.Axis.C], v.get(ins.Axis.D, 0.0))  # fmt: skip
            if second:
                self._arc_second = pose
            else:
                self._arc_third = pose
            return None

        return run

    def _c_run_arc(self, node: ins.RunArc) -> Callable[[], Outcome | None]:
        degrees = None if node.degrees is None else self._float_value(node.degrees)

        def run() -> Outcome:
            second, third = self._arc_second, self._arc_third
            if second is None or third is None:
                return self._fault("DEGREE= needs G22 and G23 before it")
            self._arc_second = self._arc_third = None
            sweep = None if degrees is None else degrees()
            if sweep is not None and not -VALUE_LIMIT < sweep < VALUE_LIMIT:
                return self._fault("DEGREE= out of range")
            return act.MoveArc(second, third, sweep)

        return run

    def _c_memory_read(self, node: ins.MemoryRead) -> Callable[[], Outcome | None]:
        axes = [t.axis for t in node.targets]
        if all(a.joint is not None for a in axes):
            joints = [a.joint for a in axes]
            if len(set(joints)) != len(joints):
                raise _BadLine("a joint named twice")
            getters = [self._float_value(t.value) for t in node.targets]

            def run_joints() -> Outcome:
                values = [g() for g in getters]
                if not self._bounded(values):
                    return self._fault("a memory word out of range for a joint")
                goals = tuple(act.JointGoal(j, v, False) for j, v in zip(joints, values, strict=True))  # type: ignore[arg-type]
                return act.MoveJoints(ins.Motion.JOINT_PTP, goals)

            return run_joints
        if any(a.joint is not None for a in axes):
            raise _BadLine("joints and Cartesian axes in one G30 EQ01")
        read = self._cartesian_goals(node.targets, allow_relative=False)

        def run_cartesian() -> Outcome:
            goals = read()
            if goals is None:
                return self._fault("a memory word out of range for a Cartesian target")
            return act.MoveCartesian(ins.Motion.CARTESIAN_PTP, tuple(goals))

        return run_cartesian

    def _c_memory_write(self, node: ins.MemoryWrite) -> Callable[[], Outcome | None]:
        memory, address, get = self._memory, node.address.address, self._raw_value(node.value)

        def run() -> None:
            memory[address] = get()

        return run

    def _c_memory_query(self, node: ins.MemoryQuery) -> Callable[[], Outcome | None]:
        memory, address, m = self._memory, node.address.address, self._m
        return lambda: m.report_memory(address, memory.get(address, 0))

    def _c_memory_to_register(self, node: ins.MemoryToRegister) -> Callable[[], Outcome | None]:
        memory, address = self._memory, node.address.address
        regs, index = self._regs, self._register(node.register)

        def run() -> None:
            regs[index] = memory.get(address, 0)

        return run

    def _c_register_to_memory(self, node: ins.RegisterToMemory) -> Callable[[], Outcome | None]:
        memory, address = self._memory, node.address.address
        regs, index = self._regs, self._register(node.register)

        def run() -> None:
            memory[address] = regs[index]

        return run

    # --- G06 -----------------------------------------------------------------------------------
    def _c_wait(self, node: ins.Wait) -> Callable[[], Outcome | None]:
        get = self._float_value(node.duration)

        def run() -> Outcome:
            ms = get()
            if not 0.0 <= ms < VALUE_LIMIT:
                return self._fault("a wait of a negative or endless time")
            return act.WaitTime(ms / 1000.0)

        return run

    def _c_wait_input(self, node: ins.WaitInput) -> Callable[[], Outcome | None]:
        if not 0 <= node.port.number < PORTS_IN:
            raise _BadLine(f"input port P{node.port.number} does not exist (P0–P31)")
        wait = act.WaitForInput(node.port.number, node.port.level == 1)
        return lambda: wait

    def _c_set_output(self, node: ins.SetOutput) -> Callable[[], Outcome | None]:
        if not 0 <= node.port.number < PORTS_OUT:
            raise _BadLine(f"output port P{node.port.number} does not exist (P0–P15)")
        m, port, high = self._m, node.port.number, node.port.level == 1
        return lambda: m.set_output(port, high)

    def _c_scan(self, node: ins.Scan) -> Callable[[], Outcome | None]:
        m, regs = self._m, self._regs
        if node.source is ins.ScanSource.INPUTS:

            def scan_inputs() -> None:
                levels = m.input_levels()
                for i in range(16):
                    regs[V_INPUTS + i] = 1 if levels[i] else 0
                for i in range(16, PORTS_IN):
                    regs[V_SENSORS + i - 16] = 1 if levels[i] else 0

            return scan_inputs
        if node.source is ins.ScanSource.OUTPUTS:

            def scan_outputs() -> None:
                for i, level in enumerate(m.output_levels()[:PORTS_OUT]):
                    regs[V_OUTPUTS + i] = 1 if level else 0

            return scan_outputs

        def scan_clock() -> None:
            for i, value in enumerate(m.clock_values()):
                regs[V_CLOCK + i] = value

        return scan_clock

    def _c_seek_home(self, node: ins.SeekHome) -> Callable[[], Outcome | None]:
        seek = act.SeekHome(node.joint, node.direction, node.until_high)
        return lambda: seek

    # --- G07 -----------------------------------------------------------------------------------
    def _c_setting(self, node: ins.Setting) -> Callable[[], Outcome | None]:
        get, m, name = self._float_value(node.value), self._m, node.name

        def run() -> Outcome | None:
            value = get()
            if not math.isfinite(value) or not m.apply_setting(name, value):
                return self._fault(f"{name.value} out of range")
            return None

        return run

    def _c_mark(self, node: ins.MarkPosition) -> Callable[[], Outcome | None]:
        getters = [self._float_value(node.value_of(k)) for k in ("X1", "Y1", "X2", "Y2")]  # type: ignore[arg-type]
        here = node.here

        def run() -> Outcome | None:
            x1, y1, x2, y2 = (g() for g in getters)
            points = (x1, y1, x2, y2)
            if not self._bounded(list(points)):
                return self._fault("a mark point out of range")
            if here:
                self._mark_template, self._mark = points, None
                return None
            template = self._mark_template
            if template is None:
                return self._fault("MARKPOS needs MARKPOS_HERE before it")
            mark = MarkTransform.between(template, points)
            if mark is None:
                return self._fault("the two mark points coincide")
            self._mark = mark
            return None

        return run

    def _c_calibrate(self, node: ins.CalibrateJoint) -> Callable[[], Outcome | None]:
        get, m, joint = self._float_value(node.value), self._m, node.joint

        def run() -> Outcome | None:
            value = get()
            if not -VALUE_LIMIT < value < VALUE_LIMIT or not m.calibrate_joint(joint, value):
                return self._fault("a calibration value out of range")
            return None

        return run

    # --- G08 flow ------------------------------------------------------------------------------
    def _c_label(self, node: ins.Label) -> Callable[[], Outcome | None]:
        return lambda: None

    def _go(self, kind: ins.BranchKind, name: str) -> Outcome | None:
        target = self._labels.get(name)
        if target is None:
            return self._fault(f"no label {name}")
        if kind is ins.BranchKind.CALL:
            if len(self._stack) >= self._depth:
                return self._fault("call stack overflow", FaultKind.CALL_STACK)
            self._stack.append(self._pc)
        self._pc = target
        self._jumped = True
        return None

    def _c_call(self, node: ins.Call) -> Callable[[], Outcome | None]:
        name, go, kind = node.target.name, self._go, ins.BranchKind.CALL
        return lambda: go(kind, name)

    def _c_jump(self, node: ins.Jump) -> Callable[[], Outcome | None]:
        name, go, kind = node.target.name, self._go, ins.BranchKind.JUMP
        return lambda: go(kind, name)

    def _c_end(self, node: ins.End) -> Callable[[], Outcome | None]:
        stack = self._stack

        def run() -> None:
            # [our reading] an END with no call outstanding is passed over: the vendor's examples run
            # from the top into parts that end in END (the input-capture example's CSH, then INSCAN)
            if stack:
                self._pc = stack.pop()
                self._jumped = True

        return run

    def _c_file_jump(self, node: ins.FileJump) -> Callable[[], Outcome | None]:
        get, m = self._int_value(node.slot), self._m

        def run() -> Outcome | None:
            slot = get()
            if slot not in RUN_SLOTS:
                return self._fault(f"FLTAB={slot}: the run files are T_0 … T_120")
            program = m.run_file(slot)
            if program is None:
                return self._fault(f"T_{slot} holds no program", FaultKind.EMPTY_FILE, slot)
            self._load(program, slot)
            self._pc = 0
            self._stack.clear()
            self._jumped = True
            return None

        return run

    def _condition(self, condition: ins.Condition) -> Callable[[], bool]:
        compare = _COMPARE[condition.op]
        value = self._float_value if condition.floating else self._int_value
        left, right = value(condition.left), value(condition.right)
        return lambda: compare(left(), right())

    def _c_if(self, node: ins.IfThen) -> Callable[[], Outcome | None]:
        test, go = self._condition(node.condition), self._go
        kind, name = node.then.kind, node.then.target.name

        def run() -> Outcome | None:
            return go(kind, name) if test() else None

        return run

    def _c_if_else(self, node: ins.IfElse) -> Callable[[], Outcome | None]:
        test, go = self._condition(node.condition), self._go
        then = (node.then.kind, node.then.target.name)
        otherwise = (node.otherwise.kind, node.otherwise.target.name)

        def run() -> Outcome | None:
            return go(*then) if test() else go(*otherwise)

        return run

    def _c_pause(self, node: ins.Pause) -> Callable[[], Outcome | None]:
        pause = act.PauseProgram()
        return lambda: pause

    def _c_exit(self, node: ins.Exit) -> Callable[[], Outcome | None]:
        done = act.ExitProgram()
        return lambda: done

    # --- G08 data ------------------------------------------------------------------------------
    def _c_move(self, node: ins.Move) -> Callable[[], Outcome | None]:
        regs, dest = self._regs, self._register(node.dest)
        get = self._float_value(node.source) if node.floating else self._int_value(node.source)

        def run() -> None:
            regs[dest] = get()

        return run

    def _c_print(self, node: ins.Print) -> Callable[[], Outcome | None]:
        regs, index, m, floating = self._regs, self._register(node.register), self._m, node.floating

        def run() -> None:
            v = regs[index]
            m.print_value(index, to_float(v) if floating else to_int(v), floating)

        return run

    def _c_convert(self, node: ins.Convert) -> Callable[[], Outcome | None]:
        regs, index = self._regs, self._register(node.register)
        convert: Callable[[int | float], int | float] = to_float if node.to_float else to_int

        def run() -> None:
            regs[index] = convert(regs[index])

        return run

    def _c_arithmetic(self, node: ins.Arithmetic) -> Callable[[], Outcome | None]:
        regs, dest = self._regs, self._register(node.dest)
        op = node.op
        if node.floating:
            fl, fr = self._float_value(node.left), self._float_value(node.right)
            if op is ins.ArithmeticOp.DIVIDE:

                def divf() -> Outcome | None:
                    b = fr()
                    if b == 0.0:
                        return self._fault("division by zero")
                    regs[dest] = fl() / b
                    return None

                return divf
            f_apply = {ins.ArithmeticOp.ADD: operator.add, ins.ArithmeticOp.SUBTRACT: operator.sub,
                       ins.ArithmeticOp.MULTIPLY: operator.mul}[op]  # fmt: skip

            def float_op() -> None:
                regs[dest] = f_apply(fl(), fr())

            return float_op
        il, ir = self._int_value(node.left), self._int_value(node.right)
        if op is ins.ArithmeticOp.DIVIDE:

            def div() -> Outcome | None:
                b = ir()
                if b == 0:
                    return self._fault("division by zero")
                regs[dest] = c_divide(il(), b)
                return None

            return div
        if op is ins.ArithmeticOp.ADD:

            def add() -> None:
                r = il() + ir()
                regs[dest] = r if INT_MIN <= r <= INT_MAX else wrap_int(r)

            return add
        i_apply = operator.sub if op is ins.ArithmeticOp.SUBTRACT else operator.mul

        def int_op() -> None:
            regs[dest] = wrap_int(i_apply(il(), ir()))

        return int_op

    def _c_sqrt(self, node: ins.SquareRoot) -> Callable[[], Outcome | None]:
        regs, dest = self._regs, self._register(node.dest)
        if node.floating:
            fget = self._float_value(node.source)

            def sqrtf() -> Outcome | None:
                x = fget()
                if x < 0.0:
                    return self._fault("square root of a negative number")
                regs[dest] = math.sqrt(x)
                return None

            return sqrtf
        iget = self._int_value(node.source)

        def sqrt() -> Outcome | None:
            x = iget()
            if x < 0:
                return self._fault("square root of a negative number")
            regs[dest] = math.isqrt(x)
            return None

        return sqrt

    # --- G09 -----------------------------------------------------------------------------------
    def _c_copyright(self, node: ins.Copyright) -> Callable[[], Outcome | None]:
        return self._m.copyright  # type: ignore[return-value]

    def _c_send_text(self, node: ins.SendText) -> Callable[[], Outcome | None]:
        m, text = self._m, node.text
        return lambda: m.send_com2(text)

    def _c_send_byte(self, node: ins.SendByte) -> Callable[[], Outcome | None]:
        m, value = self._m, node.value
        return lambda: m.send_com2(value)

    def _c_encoder(self, node: ins.EncoderCommand) -> Callable[[], Outcome | None]:
        m, text = self._m, node.text
        return lambda: m.encoder_command(text)

    def _c_undefined(self, node: ins.UndefinedInstruction) -> Callable[[], Outcome | None]:
        raise _BadLine(f"{node.code} is listed by the vendor without a definition")

    def _c_invalid(self, node: ins.Invalid) -> Callable[[], Outcome | None]:
        raise _BadLine(node.message.en)


_COMPILERS: dict[type, Callable[[Interpreter, ins.Instruction], Callable[[], Outcome | None]]] = {
    ins.JointMove: Interpreter._c_joint_move,
    ins.CartesianMove: Interpreter._c_cartesian_move,
    ins.ArcPoint: Interpreter._c_arc_point,
    ins.RunArc: Interpreter._c_run_arc,
    ins.MemoryRead: Interpreter._c_memory_read,
    ins.MemoryWrite: Interpreter._c_memory_write,
    ins.MemoryQuery: Interpreter._c_memory_query,
    ins.MemoryToRegister: Interpreter._c_memory_to_register,
    ins.RegisterToMemory: Interpreter._c_register_to_memory,
    ins.Wait: Interpreter._c_wait,
    ins.WaitInput: Interpreter._c_wait_input,
    ins.SetOutput: Interpreter._c_set_output,
    ins.Scan: Interpreter._c_scan,
    ins.SeekHome: Interpreter._c_seek_home,
    ins.Setting: Interpreter._c_setting,
    ins.MarkPosition: Interpreter._c_mark,
    ins.CalibrateJoint: Interpreter._c_calibrate,
    ins.Label: Interpreter._c_label,
    ins.Call: Interpreter._c_call,
    ins.Jump: Interpreter._c_jump,
    ins.End: Interpreter._c_end,
    ins.FileJump: Interpreter._c_file_jump,
    ins.IfThen: Interpreter._c_if,
    ins.IfElse: Interpreter._c_if_else,
    ins.Pause: Interpreter._c_pause,
    ins.Exit: Interpreter._c_exit,
    ins.Move: Interpreter._c_move,
    ins.Print: Interpreter._c_print,
    ins.Convert: Interpreter._c_convert,
    ins.Arithmetic: Interpreter._c_arithmetic,
    ins.SquareRoot: Interpreter._c_sqrt,
    ins.Copyright: Interpreter._c_copyright,
    ins.SendText: Interpreter._c_send_text,
    ins.SendByte: Interpreter._c_send_byte,
    ins.EncoderCommand: Interpreter._c_encoder,
    ins.UndefinedInstruction: Interpreter._c_undefined,
    ins.Invalid: Interpreter._c_invalid,
}  # type: ignore[dict-item]
