"""Host lines the simulated controller understands, read into typed commands.

The debug-mode commands of protocol.md section 3 and the program lines that act without a program
(G00/G01 joint moves, G06 T=, G07 settings, G09 COPYRIGHT, G20/G21/G40/G41 Cartesian moves). Anything
else reads as Unparsed."""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from app.robot.kinematics.base import CartesianAxis


@dataclass(frozen=True, slots=True)
class Operand:
    """A number (`12`, `#12.5`) or a register (`V10`)."""

    number: float | None = None
    register: int | None = None


@dataclass(frozen=True, slots=True)
class Servo:
    on: bool


@dataclass(frozen=True, slots=True)
class Brake:
    released: bool


@dataclass(frozen=True, slots=True)
class ClearCounters:
    """`CLR=ST_PUL`"""


@dataclass(frozen=True, slots=True)
class ClearDriveAlarms:
    """`CLR=SV_ALM`"""


@dataclass(frozen=True, slots=True)
class Jog:
    joint: int
    direction: int  # +1 / −1


@dataclass(frozen=True, slots=True)
class JogStop:
    joint: int


@dataclass(frozen=True, slots=True)
class Swing:
    joint: int
    side: int  # −1: `J#<` (0 … −90°), +1: `J#>` (0 … +90°)


@dataclass(frozen=True, slots=True)
class CartesianJog:
    axis: CartesianAxis
    direction: int


class Speed(Enum):
    VE = "VE"
    AC = "AC"
    DE = "DE"


@dataclass(frozen=True, slots=True)
class SetSpeed:
    """`P VE=n` / `P AC=n` / `P DE=n`"""

    which: Speed
    value: float


@dataclass(frozen=True, slots=True)
class SetPulsesPerRev:
    """`P CYCP#=n`"""

    joint: int
    pulses: int


@dataclass(frozen=True, slots=True)
class SetCounter:
    """`P J#=n` (also `G07 P J#=n`): joint #'s position counter to n pulses."""

    joint: int
    pulses: int


@dataclass(frozen=True, slots=True)
class Query:
    """`P=NAME`, NAME upper case."""

    name: str


@dataclass(frozen=True, slots=True)
class JointTarget:
    joint: int
    operand: Operand
    relative: bool  # `J2'4`


@dataclass(frozen=True, slots=True)
class JointMove:
    """`G00` (with acceleration) / `G01` (linear in joint space: the same synchronised path here)."""

    code: int
    targets: tuple[JointTarget, ...]


class CartesianCode(Enum):
    G20 = 20  # point to point, with acceleration
    G21 = 21  # straight line
    G40 = 40  # point to point, without acceleration
    G41 = 41  # straight line, with acceleration


@dataclass(frozen=True, slots=True)
class CartesianMove:
    code: CartesianCode
    values: tuple[tuple[str, Operand], ...]  # ("X", …) … ("D", …), in the order written


@dataclass(frozen=True, slots=True)
class WaitTime:
    """`G06 T=500` / `G06 t=V400`: milliseconds."""

    operand: Operand


class Setting(Enum):
    """`G07 NAME=value`"""

    VE = "VE"
    AC = "AC"
    DE = "DE"
    VPP = "VPP"
    VP = "VP"
    RCM = "RCM"
    GCM = "GCM"
    H0 = "_H0"
    UNIT = "UNIT"


@dataclass(frozen=True, slots=True)
class SetSetting:
    setting: Setting
    operand: Operand


@dataclass(frozen=True, slots=True)
class Copyright:
    """`G09 COPYRIGHT`"""


@dataclass(frozen=True, slots=True)
class Unparsed:
    """Not a line this controller can act on: answered `ERR <the line>`."""


DebugCommand = (
    Servo | Brake | ClearCounters | ClearDriveAlarms | Jog | JogStop | Swing | CartesianJog | SetSpeed
    | SetPulsesPerRev | SetCounter | Query
)  # fmt: skip
ProgramCommand = JointMove | CartesianMove | WaitTime | SetSetting | SetCounter | Copyright
Command = DebugCommand | ProgramCommand | Unparsed

QUERY_NAMES = frozenset(
    ["VE", "AC", "DE", *(f"CYCP{j}" for j in range(1, 7)), *(f"J{j}" for j in range(1, 7)),
     "H0", "D1", "H2", "D3", "H4", "H5", "D6"]
)

_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)"
_OPERAND = re.compile(rf"(?:#?({_NUMBER})|V(\d{{1,3}}))")
_JOG = re.compile(r"J([1-6])([+\-0<>])")
_CART_JOG = re.compile(r"T([XYZABC])([+-])")
_P_SET = re.compile(rf"P\s+(VE|AC|DE|CYCP([1-6])|J([1-6]))\s*=\s*({_NUMBER})")
_P_QUERY = re.compile(r"P\s*=\s*(\w+)")
_GCODE = re.compile(r"G(\d\d)\b\s*(.*)")
_JOINT_TARGET = re.compile(r"J([1-6])\s*([='])\s*(\S+)")
_AXIS_VALUE = re.compile(r"([XYZABCD])\s*=\s*(\S+)")
_SETTING = re.compile(r"(\w+)\s*=\s*(\S+)")
_WAIT = re.compile(r"T\s*=\s*(\S+)")


def line_text(raw: bytes) -> str:
    """The line as the controller reads it: GBK, without its `//` comment, trimmed."""
    text = raw.decode("gbk", errors="replace")
    cut = text.find("//")
    if cut >= 0:
        text = text[:cut]
    return text.strip()


def parse_operand(text: str) -> Operand | None:
    m = _OPERAND.fullmatch(text.upper())
    if m is None:
        return None
    if m.group(2) is not None:
        return Operand(register=int(m.group(2)))
    return Operand(number=float(m.group(1)))


def parse_debug_line(raw: bytes) -> Command:
    """A line in debug mode: a debug command, or else a program line."""
    text = line_text(raw).upper()
    command = _debug_command(text)
    return command if command is not None else parse_program_line(raw)


def _debug_command(text: str) -> DebugCommand | None:
    if text in ("SVON=1", "SVON=0"):
        return Servo(text.endswith("1"))
    if text in ("SVBM=1", "SVBM=0"):
        return Brake(text.endswith("1"))
    if text == "CLR=ST_PUL":
        return ClearCounters()
    if text == "CLR=SV_ALM":
        return ClearDriveAlarms()
    if m := _JOG.fullmatch(text):
        joint, op = int(m.group(1)), m.group(2)
        if op == "0":
            return JogStop(joint)
        if op in "<>":
            return Swing(joint, -1 if op == "<" else 1)
        return Jog(joint, 1 if op == "+" else -1)
    if m := _CART_JOG.fullmatch(text):
        return CartesianJog(CartesianAxis(m.group(1)), 1 if m.group(2) == "+" else -1)
    if m := _P_SET.fullmatch(text):
        return _p_set(m)
    if m := _P_QUERY.fullmatch(text):
        return Query(m.group(1)) if m.group(1) in QUERY_NAMES else None
    return None


def _p_set(m: re.Match[str]) -> DebugCommand | None:
    value = float(m.group(4))
    if m.group(2):
        return SetPulsesPerRev(int(m.group(2)), int(value)) if value.is_integer() and value > 0 else None
    if m.group(3):
        return SetCounter(int(m.group(3)), int(value)) if value.is_integer() else None
    return SetSpeed(Speed(m.group(1)), value) if value > 0 else None


def parse_program_line(raw: bytes) -> Command:
    """The program lines that need no program around them; others read as Unparsed (the program
    interpreter of a later issue takes over the rest)."""
    text = line_text(raw)
    upper = text.upper()
    if upper.startswith("GG") and upper[2:3].isdigit():
        upper = "G0" + upper[2:]
    m = _GCODE.fullmatch(upper)
    if m is None:
        return Unparsed()
    code, rest = int(m.group(1)), m.group(2).strip()
    if code in (0, 1):
        return _joint_move(code, rest)
    if code in (20, 21, 40, 41):
        return _cartesian_move(CartesianCode(code), rest)
    if code == 6:
        w = _WAIT.fullmatch(rest)
        operand = parse_operand(w.group(1)) if w else None
        if operand is None or (operand.number is not None and operand.number < 0):
            return Unparsed()
        return WaitTime(operand)
    if code == 7:
        return _setting(rest)
    if code == 9 and rest == "COPYRIGHT":
        return Copyright()
    return Unparsed()


def _tokens(rest: str) -> list[str]:
    # operands are separated by blanks, commas too in the vendor's examples (`J1=U30100,J2=U30120`)
    spaced = re.sub(r"\s*([='])\s*", r"\1", rest)
    return [t for t in re.split(r"[\s,]+", spaced) if t]


def _joint_move(code: int, rest: str) -> Command:
    targets: list[JointTarget] = []
    for token in _tokens(rest):
        m = _JOINT_TARGET.fullmatch(token)
        operand = parse_operand(m.group(3)) if m else None
        if m is None or operand is None:
            return Unparsed()
        joint = int(m.group(1))
        if any(t.joint == joint for t in targets):
            return Unparsed()
        targets.append(JointTarget(joint, operand, m.group(2) == "'"))
    return JointMove(code, tuple(targets)) if targets else Unparsed()


def _cartesian_move(code: CartesianCode, rest: str) -> Command:
    values: list[tuple[str, Operand]] = []
    for token in _tokens(rest):
        m = _AXIS_VALUE.fullmatch(token)
        operand = parse_operand(m.group(2)) if m else None
        if m is None or operand is None or any(k == m.group(1) for k, _ in values):
            return Unparsed()
        values.append((m.group(1), operand))
    if not set("XYZABC") <= {k for k, _ in values}:
        return Unparsed()
    return CartesianMove(code, tuple(values))


def _setting(rest: str) -> Command:
    m = re.fullmatch(rf"P\s+J([1-6])\s*=\s*({_NUMBER})", rest)
    if m:
        value = float(m.group(2))
        return SetCounter(int(m.group(1)), int(value)) if value.is_integer() else Unparsed()
    m = _SETTING.fullmatch(rest)
    if m is None:
        return Unparsed()
    try:
        setting = Setting(m.group(1))
    except ValueError:
        return Unparsed()
    operand = parse_operand(m.group(2))
    return SetSetting(setting, operand) if operand is not None else Unparsed()
