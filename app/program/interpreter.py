"""Running a parsed program one instruction at a time: `Interpreter.step()` does what takes no time and
returns what the machine must do (a move, a wait, a pause, the program's end, a fault).

No threads, no sleeps: the simulated controller interleaves the steps with its clock, the dry run with
its estimate of time. The interpreter compiles each instruction once to a function (data_ops, io_ops,
motion_ops; the flow instructions here, as they move its program counter) and steps through them. Lines
sent over serial while a program runs are `inject`ed and run at the next instruction boundary, before the
program's next instruction."""

from __future__ import annotations

import operator
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

from app.program import actions as act
from app.program import instructions as ins
from app.program.actions import FaultKind, Outcome
from app.program.data_ops import DataInstructions
from app.program.io_ops import IoInstructions
from app.program.machine import ProgramMachine
from app.program.motion_ops import MotionInstructions
from app.program.operands import BadLine, Operands, Run
from app.program.parsed import ParsedLine, Program
from app.program.parser import parse_line

CALL_DEPTH_MAX = 32  # nested ACALLs; one more is `ALM CALL STACK`
RUN_SLOTS = range(0, 121)  # FLTAB=0 … FLTAB=120

_COMPARE: dict[ins.Comparison, Callable[[float, float], bool]] = {
    ins.Comparison.GE: operator.ge,
    ins.Comparison.LE: operator.le,
    ins.Comparison.EQ: operator.eq,
    ins.Comparison.NE: operator.ne,
    ins.Comparison.GT: operator.gt,
    ins.Comparison.LT: operator.lt,
}


@dataclass(slots=True)
class _Op:
    run: Run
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
        self._operands = operands = Operands(machine, machine.registers, machine.memory, self._fault)
        self._compilers = self._dispatch(
            MotionInstructions(operands), DataInstructions(operands), IoInstructions(operands)
        )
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
    def place(self) -> tuple[int, int, tuple[int, ...]]:
        """Where the run stands: the file loaded (by identity), the next instruction, the calls to return
        from. With the machine's state it decides all that runs next (a dry run's loop test compares it)."""
        return id(self._program), self._pc, tuple(self._stack)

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
    def _compile(self, instruction: ins.Instruction) -> Run:
        compile_one = self._compilers.get(type(instruction))
        try:
            if compile_one is None:
                raise BadLine(f"{type(instruction).__name__} cannot run")
            return compile_one(instruction)
        except BadLine as bad:
            reason = str(bad)
            return lambda: self._fault(reason)

    def _dispatch(
        self, motion: MotionInstructions, data: DataInstructions, io: IoInstructions
    ) -> dict[type, Callable[..., Run]]:
        """What compiles each kind of instruction; the flow instructions compile here, as they move the
        program counter."""
        return {
            ins.JointMove: motion.joint_move,
            ins.CartesianMove: motion.cartesian_move,
            ins.ArcPoint: motion.arc_point,
            ins.RunArc: motion.run_arc,
            ins.MemoryRead: motion.memory_read,
            ins.SeekHome: motion.seek_home,
            ins.MarkPosition: motion.mark,
            ins.MemoryWrite: data.memory_write,
            ins.MemoryQuery: data.memory_query,
            ins.MemoryToRegister: data.memory_to_register,
            ins.RegisterToMemory: data.register_to_memory,
            ins.Move: data.move,
            ins.Print: data.print_register,
            ins.Convert: data.convert,
            ins.Arithmetic: data.arithmetic,
            ins.SquareRoot: data.square_root,
            ins.Wait: io.wait,
            ins.WaitInput: io.wait_input,
            ins.SetOutput: io.set_output,
            ins.Scan: io.scan,
            ins.Setting: io.setting,
            ins.CalibrateJoint: io.calibrate,
            ins.Copyright: io.copyright,
            ins.SendText: io.send_text,
            ins.SendByte: io.send_byte,
            ins.EncoderCommand: io.encoder,
            ins.Label: self._c_label,
            ins.Call: self._c_call,
            ins.Jump: self._c_jump,
            ins.End: self._c_end,
            ins.FileJump: self._c_file_jump,
            ins.IfThen: self._c_if,
            ins.IfElse: self._c_if_else,
            ins.Pause: self._c_pause,
            ins.Exit: self._c_exit,
            ins.UndefinedInstruction: self._c_undefined,
            ins.Invalid: self._c_invalid,
        }

    # --- G08 flow ------------------------------------------------------------------------------
    def _c_label(self, node: ins.Label) -> Run:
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

    def _c_call(self, node: ins.Call) -> Run:
        name, go, kind = node.target.name, self._go, ins.BranchKind.CALL
        return lambda: go(kind, name)

    def _c_jump(self, node: ins.Jump) -> Run:
        name, go, kind = node.target.name, self._go, ins.BranchKind.JUMP
        return lambda: go(kind, name)

    def _c_end(self, node: ins.End) -> Run:
        stack = self._stack

        def run() -> None:
            # [our reading] an END with no call outstanding is passed over: the vendor's examples run
            # from the top into parts that end in END (the input-capture example's CSH, then INSCAN)
            if stack:
                self._pc = stack.pop()
                self._jumped = True

        return run

    def _c_file_jump(self, node: ins.FileJump) -> Run:
        get, m = self._operands.int_value(node.slot), self._m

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
        o = self._operands
        value = o.float_value if condition.floating else o.int_value
        left, right = value(condition.left), value(condition.right)
        return lambda: compare(left(), right())

    def _c_if(self, node: ins.IfThen) -> Run:
        test, go = self._condition(node.condition), self._go
        kind, name = node.then.kind, node.then.target.name

        def run() -> Outcome | None:
            return go(kind, name) if test() else None

        return run

    def _c_if_else(self, node: ins.IfElse) -> Run:
        test, go = self._condition(node.condition), self._go
        then = (node.then.kind, node.then.target.name)
        otherwise = (node.otherwise.kind, node.otherwise.target.name)

        def run() -> Outcome | None:
            return go(*then) if test() else go(*otherwise)

        return run

    def _c_pause(self, node: ins.Pause) -> Run:
        pause = act.PauseProgram()
        return lambda: pause

    def _c_exit(self, node: ins.Exit) -> Run:
        done = act.ExitProgram()
        return lambda: done

    def _c_undefined(self, node: ins.UndefinedInstruction) -> Run:
        raise BadLine(f"{node.code} is listed by the vendor without a definition")

    def _c_invalid(self, node: ins.Invalid) -> Run:
        raise BadLine(node.message.en)
