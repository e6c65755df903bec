"""What one step of the interpreter asks of the machine: a move, a wait, a pause, the program's end, a fault.

Values are resolved (registers read, the MARKPOS correction applied) when the step runs; relative targets
stay relative, since only the machine knows where the arm will stand when the move starts."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from app.program.instructions import Axis, Motion
from app.robot.kinematics.base import Pose


@dataclass(frozen=True, slots=True)
class JointGoal:
    joint: int  # 1…6
    value: float  # degrees; added to the current angle where `relative`
    relative: bool


@dataclass(frozen=True, slots=True)
class MoveJoints:
    """G00 / G01 (and G30 EQ01 with joint targets, as a G00): joints not named keep their angle."""

    motion: Motion
    goals: tuple[JointGoal, ...]


@dataclass(frozen=True, slots=True)
class AxisGoal:
    axis: Axis  # X Y Z (mm), A B C (°), D
    value: float
    relative: bool


@dataclass(frozen=True, slots=True)
class MoveCartesian:
    """G20 / G21 / G40 / G41 (and G30 EQ01 with X…C, as a G20): X Y Z A B C always named, D optional."""

    motion: Motion
    goals: tuple[AxisGoal, ...]


@dataclass(frozen=True, slots=True)
class MoveArc:
    """`G06 DEGREE=`: the circle through the current point, `second` (G22) and `third` (G23); `degrees`
    None runs to the third point through the second, else that many degrees along the circle."""

    second: Pose
    third: Pose
    degrees: float | None


@dataclass(frozen=True, slots=True)
class WaitTime:
    seconds: float


@dataclass(frozen=True, slots=True)
class WaitForInput:
    """`G06 I=P1.1`: until port 1 (P0–P15 inputs, P16–P21 HOME, P22–P27 limit switches, P28–P31 drive
    alarms) is high (`high` True) or low."""

    port: int
    high: bool


@dataclass(frozen=True, slots=True)
class SeekHome:
    """`G06 REPOS=J2` (direction +1, until the HOME sensor reads low), `-J2`, `JH2`, `-JH2` (until high)."""

    joint: int
    direction: int
    until_high: bool


@dataclass(frozen=True, slots=True)
class PauseProgram:
    """`G08 STO`: the program pauses as after the STO button; a continue goes on with the next instruction."""


@dataclass(frozen=True, slots=True)
class ExitProgram:
    """`G08 EXIT`: stop, and the controller goes idle."""


@dataclass(frozen=True, slots=True)
class ProgramEnd:
    """The last instruction of the running file has run (run mode starts it again, homing mode ends)."""


class FaultKind(Enum):
    LINE = "line"  # the line cannot run as written: `ERR <line>`
    CALL_STACK = "call stack"  # ACALL beyond the call depth: `ALM CALL STACK`
    EMPTY_FILE = "empty file"  # FLTAB to a slot that holds no program: `ALM FLTAB T_#`


@dataclass(frozen=True, slots=True)
class Fault:
    """A run-time error. `quote`: the line as the controller shows it (trimmed, without its comment);
    `source`: what `Interpreter.inject` was given with a serial line (None for a line of the program);
    `line`: the program's 1-based line number (None for a serial line); `slot`: for EMPTY_FILE."""

    kind: FaultKind
    reason: str
    quote: str
    source: object | None
    line: int | None
    slot: int | None = None

    @property
    def from_program(self) -> bool:
        return self.line is not None


MotionRequest = MoveJoints | MoveCartesian | MoveArc
Action = MotionRequest | WaitTime | WaitForInput | SeekHome | PauseProgram | ExitProgram
Outcome = Action | ProgramEnd | Fault
