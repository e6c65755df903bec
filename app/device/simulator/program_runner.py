"""The program interpreter inside the simulated controller: the file of run or homing mode, and the
program lines that arrive over serial (in debug mode too), stepped one instruction at a time.

[convention] Run-time errors: a line that cannot run as written (it does not parse, a value out of range,
a division by zero, a jump to a missing label, an arc without its points) is answered `ERR <line>`; a
call beyond CALL_DEPTH_MAX nested calls `ALM CALL STACK`; `FLTAB` to an empty slot `ALM FLTAB T_#`; a
HOME seek that never finds its sensor `ALM HOME J#`; a refused move its usual answer (`ERR SERVO OFF`,
`ALM LIMIT J#±`, `ERR <line>` out of reach). Where the line is the program's (run or homing mode) the
program then pauses as after `.`: the mode byte continues with the next instruction, `0x10` leaves. A
serial line's error pauses nothing. Serial lines are not echoed (RCM echoes the program's lines)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum, auto

from app.device import conventions
from app.device.simulator.machine import Machine
from app.device.simulator.motion import Activity
from app.device.simulator.program_machine import SimProgramMachine, seek_failed, wire_text
from app.program import actions as act
from app.program.interpreter import Interpreter, StepOrigin
from app.program.parsed import Program

PROGRAM_STEPS_PER_TICK = 20  # [convention] a program instruction takes about 50 µs of controller time


class StepEvent(Enum):
    NOTHING = auto()  # an instruction ran that takes no time
    ACTIVITY = auto()  # wait for `activity`
    PAUSE = auto()  # STO, or an error of a program line: pause as after `.`
    EXIT = auto()  # G08 EXIT: idle
    END = auto()  # the running file has ended


@dataclass(frozen=True, slots=True)
class Stepped:
    event: StepEvent
    activity: Activity | None = None


_NOTHING = Stepped(StepEvent.NOTHING)
_PAUSE = Stepped(StepEvent.PAUSE)


def fault_text(fault: act.Fault, quote: bytes) -> bytes:
    if fault.kind is act.FaultKind.CALL_STACK:
        return f"{conventions.ALM_PREFIX}CALL STACK".encode("ascii")
    if fault.kind is act.FaultKind.EMPTY_FILE:
        return f"{conventions.ALM_PREFIX}FLTAB T_{fault.slot}".encode("ascii")
    return conventions.ERR_PREFIX.encode("ascii") + quote


class ProgramRunner:
    def __init__(
        self,
        machine: Machine,
        send_line: Callable[[bytes], None],
        run_file: Callable[[int], Program | None],
        now: Callable[[], float],
    ) -> None:
        self._send = send_line
        self._machine = SimProgramMachine(machine, send_line, run_file, now)
        self._interpreter = Interpreter(None, self._machine)
        self._activity_from_program = False

    @property
    def interpreter(self) -> Interpreter:
        return self._interpreter

    def load(self, program: Program | None) -> None:
        """Run `program` from its first line (None: only serial lines); registers and memory are kept."""
        self._interpreter = Interpreter(program, self._machine)

    @property
    def has_injected(self) -> bool:
        return self._interpreter.has_injected

    @property
    def empty(self) -> bool:
        return self._interpreter.empty

    def inject(self, line: bytes) -> None:
        self._interpreter.inject(line.decode(conventions.WIRE_ENCODING_DEFAULT, errors="replace"), line)

    def drop_injected(self) -> None:
        self._interpreter.drop_injected()

    def rewind(self) -> None:
        self._interpreter.rewind()

    def restart(self) -> None:
        self._interpreter.restart()

    def step(self, program_mode: bool) -> Stepped:
        """One instruction. `program_mode`: run or homing mode (STO and a program line's errors pause)."""
        interpreter = self._interpreter
        outcome = interpreter.step()
        if outcome is None:
            return _NOTHING
        if isinstance(outcome, act.ProgramEnd):
            return Stepped(StepEvent.END)
        origin = interpreter.origin
        assert origin is not None
        from_program = program_mode and origin.line is not None
        match outcome:
            case act.Fault():
                self._send(fault_text(outcome, _quote(origin)))
                return _PAUSE if from_program else _NOTHING
            case act.PauseProgram():
                return _PAUSE if program_mode else _NOTHING
            case act.ExitProgram():
                return Stepped(StepEvent.EXIT)
        activity, refused = self._machine.perform(outcome, _quote(origin))
        if refused:
            return _PAUSE if from_program else _NOTHING
        if activity is None:
            return _NOTHING
        self._activity_from_program = from_program
        return Stepped(StepEvent.ACTIVITY, activity)

    def finished(self, activity: Activity) -> bool:
        """What `activity` (from `step`) ended in is answered; True where the program must pause."""
        alarm = seek_failed(activity)
        if alarm is None:
            return False
        if alarm:
            self._send(alarm.encode("ascii"))
        return self._activity_from_program


def _quote(origin: StepOrigin) -> bytes:
    """A serial line is quoted as it came; a program line trimmed, without its comment."""
    return origin.source if isinstance(origin.source, bytes) else wire_text(origin.quote)
