"""The debug-mode commands of protocol.md section 3, read into typed commands.

Program lines (in every mode that takes lines) go to the program interpreter (app/program) instead."""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from app.robot.kinematics.base import CartesianAxis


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


class CartesianCode(Enum):
    G20 = 20  # point to point, with acceleration
    G21 = 21  # straight line
    G40 = 40  # point to point, without acceleration
    G41 = 41  # straight line, with acceleration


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


DebugCommand = (
    Servo | Brake | ClearCounters | ClearDriveAlarms | Jog | JogStop | Swing | CartesianJog | SetSpeed
    | SetPulsesPerRev | SetCounter | Query
)  # fmt: skip

QUERY_NAMES = frozenset(
    ["VE", "AC", "DE", *(f"CYCP{j}" for j in range(1, 7)), *(f"J{j}" for j in range(1, 7)),
     "H0", "D1", "H2", "D3", "H4", "H5", "D6"]
)

_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)"
_JOG = re.compile(r"J([1-6])([+\-0<>])")
_CART_JOG = re.compile(r"T([XYZABC])([+-])")
_P_SET = re.compile(rf"P\s+(VE|AC|DE|CYCP([1-6])|J([1-6]))\s*=\s*({_NUMBER})")
_P_QUERY = re.compile(r"P\s*=\s*(\w+)")


def line_text(raw: bytes) -> str:
    """The line as the controller reads it: GBK, without its `//` comment, trimmed."""
    text = raw.decode("gbk", errors="replace")
    cut = text.find("//")
    if cut >= 0:
        text = text[:cut]
    return text.strip()


def parse_debug_line(raw: bytes) -> DebugCommand | None:
    """A debug command of protocol.md section 3; None for anything else (a program line, or nonsense)."""
    return _debug_command(line_text(raw).upper())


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
