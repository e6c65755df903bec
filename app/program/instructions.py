"""The typed instructions of the program language (protocol.md section 5), one frozen dataclass each.

Every node carries `start` and `end`: 0-based character columns of its span in its line (end exclusive).
Nodes hold no line number, so the parse of a line's text is the same wherever the line stands."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum, StrEnum

from app.findings import Text

# --- operands ------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Number:
    """A bare number, where the vendor writes one (`J1=0`, `T=500`, `DEGREE=35.2`)."""

    value: int | float
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Immediate:
    """`#12`, `#-3.5`."""

    value: int | float
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Register:
    """`V10`: its value is known only when the program runs."""

    index: int
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Memory:
    """`U30100`: a memory word (G30 only)."""

    address: int
    start: int
    end: int


Value = Number | Immediate | Register
Operand = Number | Immediate | Register | Memory


def constant(operand: Operand) -> int | float | None:
    """The number an operand stands for where the text alone says it (a number or an immediate)."""
    if isinstance(operand, Number | Immediate):
        return operand.value
    return None


# --- axes and targets ----------------------------------------------------------------------------


class Axis(StrEnum):
    """A StrEnum: the checker keys sets and tables by axis, and a str hashes at C speed."""

    J1 = "J1"
    J2 = "J2"
    J3 = "J3"
    J4 = "J4"
    J5 = "J5"
    J6 = "J6"
    X = "X"
    Y = "Y"
    Z = "Z"
    A = "A"
    B = "B"
    C = "C"
    D = "D"

    @property
    def joint(self) -> int | None:
        """1…6 for J1…J6, None for a Cartesian axis."""
        return int(self[1]) if self[0] == "J" else None


JOINT_AXES = (Axis.J1, Axis.J2, Axis.J3, Axis.J4, Axis.J5, Axis.J6)
CARTESIAN_AXES = (Axis.X, Axis.Y, Axis.Z, Axis.A, Axis.B, Axis.C, Axis.D)
POSE_AXES = CARTESIAN_AXES[:6]  # what a Cartesian move must name; D is auxiliary


@dataclass(frozen=True, slots=True)
class AxisTarget:
    """`J1=0`, `J2'4` (relative: an apostrophe in place of `=`), `X=V10`, `J1=U30100` (G30 EQ01)."""

    axis: Axis
    relative: bool
    value: Operand
    start: int
    end: int


# --- motion --------------------------------------------------------------------------------------


class Motion(Enum):
    JOINT_PTP = "G00"  # joints, point to point with acceleration
    JOINT_LINE = "G01"  # joints, linear
    CARTESIAN_PTP = "G20"  # Cartesian target, point to point with acceleration
    CARTESIAN_LINE = "G21"  # Cartesian straight line
    ARC_SECOND_POINT = "G22"  # second point of a three-point arc
    ARC_THIRD_POINT = "G23"  # third point of a three-point arc
    CARTESIAN_PTP_DIRECT = "G40"  # Cartesian target, point to point without acceleration
    CARTESIAN_LINE_SMOOTH = "G41"  # Cartesian line with acceleration, smoothed by V141


@dataclass(frozen=True, slots=True)
class JointMove:
    """G00, G01: any subset of J1…J6 (a joint left out keeps its angle)."""

    motion: Motion
    targets: tuple[AxisTarget, ...]
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class CartesianMove:
    """G20, G21, G40, G41: X Y Z (mm) A B C (°) D (auxiliary)."""

    motion: Motion
    targets: tuple[AxisTarget, ...]
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class ArcPoint:
    """G22 (second point) or G23 (third point) of the arc that a later `G06 DEGREE=` runs."""

    motion: Motion
    targets: tuple[AxisTarget, ...]
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class UndefinedInstruction:
    """G02, G03, G04: listed by the vendor without a definition. The rest of the instruction is not read."""

    code: str
    start: int
    end: int


# --- G30 memory ----------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class MemoryRead:
    """`G30 EQ01 J1=U30100 J2=U30120`: targets read from memory words."""

    targets: tuple[AxisTarget, ...]
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class MemoryWrite:
    """`G30 EQ02 U30500=10`."""

    address: Memory
    value: Value
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class MemoryQuery:
    """`G30 EQ03 ASK=U30500`."""

    address: Memory
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class MemoryToRegister:
    """`G30 EQ04 V10=U300100`."""

    register: Register
    address: Memory
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class RegisterToMemory:
    """`G30 EQ05 U300100=V10`."""

    address: Memory
    register: Register
    start: int
    end: int


# --- G06 I/O, time, arcs, homing -----------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Wait:
    """`G06 T=500` / `G06 t=V400`: wait that many milliseconds."""

    duration: Value
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Port:
    """`P1.1`: port 1, level 1 (high); `P2.0`: port 2, level 0 (low)."""

    number: int
    level: int
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class WaitInput:
    """`G06 I=P1.1`: wait until input 1 is at the level."""

    port: Port
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class SetOutput:
    """`G06 O=P1.1`: drive output 1 to the level."""

    port: Port
    start: int
    end: int


class ScanSource(Enum):
    INPUTS = "I"  # to V144–V159
    OUTPUTS = "O"  # to V160–V175
    CLOCK = "RTC"  # to V176–V179


@dataclass(frozen=True, slots=True)
class Scan:
    """`G06 SCAN=I` / `SCAN=O` / `SCAN=RTC`."""

    source: ScanSource
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class RunArc:
    """`G06 DEGREE=ARC` (degrees None: the three-point arc to its third point) or `G06 DEGREE=35.2`."""

    degrees: Value | None
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class SeekHome:
    """`G06 REPOS=J1` (+ direction, until the HOME sensor reads low), `-J1` (− direction), `JH1` and
    `-JH1` (until it reads high). Joint # uses sensor HM(#−1)."""

    joint: int
    direction: int  # +1 or -1
    until_high: bool
    start: int
    end: int


# --- G07 settings --------------------------------------------------------------------------------


class SettingName(Enum):
    VE = "VE"  # speed, pulses/s
    AC = "AC"  # acceleration, pulses/s²
    DE = "DE"  # deceleration, pulses/s²
    VPP = "VPP"  # top speed, pulses/s
    VP = "VP"  # speed as % of VPP (also written `vp=V10`)
    H0 = "_h0"  # base height, mm
    RCM = "RCM"  # 1: echo each executed line
    GCM = "GCM"  # 1: teach output Cartesian, 0: joints
    UNIT = "UNIT"  # interpolation step, mm


@dataclass(frozen=True, slots=True)
class Setting:
    """`G07 VE=250000`, `G07 vp=V10`, `G07 UNIT=1.0` …"""

    name: SettingName
    value: Value
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class MarkEntry:
    """One of X1 Y1 X2 Y2 of a MARKPOS line."""

    key: str
    value: Value
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class MarkPosition:
    """`G07 MARKPOS_HERE X1= Y1= X2= Y2=` (here: the template's mark points) or `G07 MARKPOS …` (match)."""

    here: bool
    entries: tuple[MarkEntry, ...]
    start: int
    end: int

    def value_of(self, key: str) -> Value | None:
        return next((e.value for e in self.entries if e.key == key), None)


@dataclass(frozen=True, slots=True)
class CalibrateJoint:
    """`G07 P J2=90`: calibrate joint 2's angle."""

    joint: int
    value: Value
    start: int
    end: int


# --- G08 flow ------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Label:
    """`G08 NAME:`; start and end span the name without its colon."""

    name: str
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class LabelRef:
    """The name of a label after ACALL or AJMP."""

    name: str
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Call:
    """`G08 ACALL NAME`: run from the label to the next `G08 END`, then come back."""

    target: LabelRef
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Jump:
    """`G08 AJMP NAME`."""

    target: LabelRef
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class End:
    """`G08 END`: the end of a called part."""

    start: int
    end: int


@dataclass(frozen=True, slots=True)
class FileJump:
    """`G08 FLTAB=5`: continue in run file T_5."""

    slot: Value
    start: int
    end: int


class Comparison(Enum):
    GE = ">="
    LE = "<="
    EQ = "=="
    NE = "!="
    GT = ">"
    LT = "<"


@dataclass(frozen=True, slots=True)
class Condition:
    """`V0>=V1`, `V20==#0`; floating for IFF and IF_ELSEF."""

    left: Value
    op: Comparison
    right: Value
    floating: bool
    start: int
    end: int


class BranchKind(Enum):
    CALL = "ACALL"
    JUMP = "AJMP"


@dataclass(frozen=True, slots=True)
class Branch:
    """`ACALL NAME` or `AJMP NAME` inside a condition."""

    kind: BranchKind
    target: LabelRef
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class IfThen:
    """`G08 IF V0>=V1 ACALL X` (and IFF)."""

    condition: Condition
    then: Branch
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class IfElse:
    """`G08 IF_ELSE V0<V1?AJMP A:AJMP B` (and IF_ELSEF)."""

    condition: Condition
    then: Branch
    otherwise: Branch
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Pause:
    """`G08 STO`: the program pauses as after the STO button."""

    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Exit:
    """`G08 EXIT`: stop and go idle."""

    start: int
    end: int


# --- G08 data ------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Move:
    """`MOV V10=#12`, `MOV V10=V12`; floating for MOVF."""

    dest: Register
    source: Value
    floating: bool
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Print:
    """`PRINT V1` (integer form), `PRINTF V1` (floating)."""

    register: Register
    floating: bool
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class Convert:
    """`INT V1` (float to integer, to_float False) or `FLOAT V1` (integer to float)."""

    register: Register
    to_float: bool
    start: int
    end: int


class ArithmeticOp(Enum):
    ADD = "+"
    SUBTRACT = "-"
    MULTIPLY = "*"
    DIVIDE = "/"


@dataclass(frozen=True, slots=True)
class Arithmetic:
    """`ADD V0=V0+#3`, `SUBB`, `MUL`, `DIV` and the F forms (floating)."""

    op: ArithmeticOp
    dest: Register
    left: Value
    right: Value
    floating: bool
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class SquareRoot:
    """`SQRT V1=V2`, `SQRTF`."""

    dest: Register
    source: Value
    floating: bool
    start: int
    end: int


# --- G09 -----------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Copyright:
    """`G09 COPYRIGHT`: the controller names its firmware."""

    start: int
    end: int


@dataclass(frozen=True, slots=True)
class SendText:
    """`G09 COM2=text`: the text, verbatim up to a `//` comment, goes out on serial port 2."""

    text: str
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class SendByte:
    """`G09 COM2 10H`: that control byte goes out on serial port 2."""

    value: int
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class EncoderCommand:
    """`G09 ENC…`: absolute-encoder commands, passed through unchecked."""

    text: str
    start: int
    end: int


# --- what could not be read ----------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Invalid:
    """An instruction that could not be read: the finding it gives (P001, P002, P009, P022) and the span
    of the offending text. `replacement`, where the repair is mechanical, replaces that span."""

    code: str
    message: Text
    start: int
    end: int
    replacement: str | None = None


Instruction = (
    JointMove | CartesianMove | ArcPoint | UndefinedInstruction
    | MemoryRead | MemoryWrite | MemoryQuery | MemoryToRegister | RegisterToMemory
    | Wait | WaitInput | SetOutput | Scan | RunArc | SeekHome
    | Setting | MarkPosition | CalibrateJoint
    | Label | Call | Jump | End | FileJump | IfThen | IfElse | Pause | Exit
    | Move | Print | Convert | Arithmetic | SquareRoot
    | Copyright | SendText | SendByte | EncoderCommand
    | Invalid
)  # fmt: skip
