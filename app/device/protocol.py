"""Builders of every host→controller message (protocol.md sections 2–4), each returning the bytes to send."""

from __future__ import annotations

import math
import operator
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum

from app.device.conventions import (
    EOL,
    RUN_SLOTS,
    TEACH_DECIMALS,
    WIRE_ENCODING_DEFAULT,
    checked_encoding,
)
from app.device.messages import ControlByte
from app.robot.kinematics.base import CartesianAxis, Pose

JOINTS = range(1, 7)

# A line may hold no C0 control character but TAB: CR and LF would split it, 0x18 resets the controller,
# 0x05 and 0x10–0x15 are mode bytes (protocol.md section 1), the rest has no meaning in a line.
_FORBIDDEN_IN_LINE = re.compile(r"[\x00-\x08\x0a-\x1f]")
_STOP_LINES = frozenset({"0", "."})
_LINE_ENDS = re.compile(r"\r\n|\r|\n")
_G07_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|P J[1-6]")
_G07_TEXT_VALUE = re.compile(r"[A-Za-z0-9_.+\-#]+")

SETTABLE_VALUES = frozenset({"VE", "AC", "DE", *(f"CYCP{j}" for j in JOINTS), *(f"J{j}" for j in JOINTS)})
"""Names of `P NAME=n` (section 3): all in pulses, pulses/s or pulses/s²."""

QUERYABLE_VALUES = frozenset(
    {"VE", "AC", "DE", *(f"CYCP{j}" for j in JOINTS), *(f"J{j}" for j in JOINTS)}
    | {"H0", "D1", "H2", "D3", "H4", "H5", "D6"}
)
"""Names of `P=NAME` (section 3)."""

_POSITIVE_VALUES = frozenset({"VE", "AC", "DE", *(f"CYCP{j}" for j in JOINTS)})


class JogDirection(Enum):
    """The last character of a jog line: `J2+`, `J2-`, `J20` (stop)."""

    PLUS = "+"
    MINUS = "-"
    STOP = "0"


class SlotKind(Enum):
    RUN = "run"  # T_0 … T_120; T_0 is also called ST
    PARAMETERS = "parameters"  # INI
    HOMING = "homing"  # oq


@dataclass(frozen=True, slots=True)
class Slot:
    """A storage slot of the controller's flash (protocol.md section 4): a run file, INI or oq."""

    kind: SlotKind
    index: int | None = None  # the k of T_k, only for run files

    def __post_init__(self) -> None:
        if self.kind is SlotKind.RUN:
            if isinstance(self.index, bool) or not isinstance(self.index, int) or self.index not in RUN_SLOTS:
                raise ValueError(f"run slot number must be an integer 0–120, not {self.index!r}")
        elif self.index is not None:
            raise ValueError(f"slot {self.kind.name} takes no number")

    @classmethod
    def run(cls, k: int) -> Slot:
        """Run file T_k, k in 0..120."""
        return cls(SlotKind.RUN, k)

    @classmethod
    def parameters(cls) -> Slot:
        return cls(SlotKind.PARAMETERS)

    @classmethod
    def homing(cls) -> Slot:
        return cls(SlotKind.HOMING)

    @classmethod
    def parse(cls, text: str) -> Slot:
        """`T_5`, `ST` (= T_0), `INI`, `oq`, case-insensitive, blanks around ignored; ValueError otherwise."""
        word = text.strip().upper()
        if word == "ST":
            return cls.run(0)
        if word == "INI":
            return cls.parameters()
        if word == "OQ":
            return cls.homing()
        match = re.fullmatch(r"T_(\d{1,3})", word)
        if match and int(match.group(1)) in RUN_SLOTS:
            return cls.run(int(match.group(1)))
        raise ValueError(f"not a controller slot: {text!r} (expected T_0 … T_120, ST, INI or oq)")

    @property
    def wire_name(self) -> str:
        """What follows `WR=` in an upload header: `T_5`, `T_0` (never `ST`), `INI`, `oq`."""
        if self.kind is SlotKind.PARAMETERS:
            return "INI"
        if self.kind is SlotKind.HOMING:
            return "oq"
        return f"T_{self.index}"

    @property
    def read_back_name(self) -> str:
        """What follows `WR=` in a read-back request: `R` (T_0), `H_k` (T_k, k ≥ 1), `P` (INI), `Q` (oq).

        The vendor lists both `WR=R,n` and `WR=H_0,n` for T_0; `R` is the one named for "the run file",
        so T_0 uses it.
        """
        if self.kind is SlotKind.PARAMETERS:
            return "P"
        if self.kind is SlotKind.HOMING:
            return "Q"
        return "R" if self.index == 0 else f"H_{self.index}"

    def __str__(self) -> str:
        return self.wire_name


# --- encoding -----------------------------------------------------------------------------------



def _encode(text: str, encoding: str, what: str) -> bytes:
    try:
        return text.encode(checked_encoding(encoding))
    except UnicodeEncodeError as exc:
        before = text[: exc.start]
        line = before.count("\n") + 1
        col = exc.start - (before.rfind("\n") + 1) + 1
        where = f"line {line}, column {col}" if "\n" in text else f"column {col}"
        raise ValueError(
            f"{what}: {text[exc.start : exc.end]!r} at {where} cannot be encoded in {encoding}"
        ) from None


def _refuse_control_chars(text: str, what: str) -> None:
    bad = _FORBIDDEN_IN_LINE.search(text)
    if bad:
        char = bad.group()
        reason = {
            "\r": "a CR would end the line early",
            "\n": "an LF would end the line early",
            "\x18": "0x18 would reset the controller",
        }.get(char, "a control byte has no place in a line")
        raise ValueError(f"{what} {text!r} holds 0x{ord(char):02X} at column {bad.start() + 1}: {reason}")


# --- control bytes and lines --------------------------------------------------------------------


def control(byte: ControlByte) -> bytes:
    """One control byte, sent alone, never followed by CR LF: `control(ControlByte.DEBUG) == b"\\x14"`."""
    return bytes((ControlByte(byte).value,))


def line(text: str, encoding: str = WIRE_ENCODING_DEFAULT) -> bytes:
    """`text` + CR LF, encoded. Refuses control characters (CR, LF, 0x18, mode bytes …), and a first
    character `0` or `.` unless the line is exactly the stop line `0` or the skip line `.`: the controller
    acts on such a first byte at once, so `0.5` or `.x` would stop the arm instead of being read."""
    _refuse_control_chars(text, "line")
    if text[:1] in _STOP_LINES and text not in _STOP_LINES:
        raise ValueError(
            f"line {text!r} starts with {text[0]!r}, which the controller takes as a stop at once; "
            "only the stop line '0' and the skip line '.' may start so"
        )
    return _encode(text, encoding, "line") + EOL


def stop_line() -> bytes:
    """`0` CR LF: stop; on continue the interrupted instruction runs again. In debug mode: stop all motion
    (joint and Cartesian jogs alike) and report the position."""
    return b"0" + EOL


def skip_line() -> bytes:
    """`.` CR LF: stop; on continue execution goes on with the next instruction."""
    return b"." + EOL


# --- debug mode (section 3) ---------------------------------------------------------------------


def _joint(joint: int) -> int:
    if isinstance(joint, bool) or not isinstance(joint, int) or joint not in JOINTS:
        raise ValueError(f"joint must be 1–6, not {joint!r}")
    return joint


def servo(on: bool) -> bytes:
    """`SVON=1` servo enabled / `SVON=0` disabled."""
    return line(f"SVON={int(bool(on))}")


def brake_released(on: bool) -> bytes:
    """`SVBM=1` brake released / `SVBM=0` brake engaged."""
    return line(f"SVBM={int(bool(on))}")


def clear_position() -> bytes:
    """`CLR=ST_PUL`: position counters to zero, no motion."""
    return line("CLR=ST_PUL")


def clear_alarm() -> bytes:
    """`CLR=SV_ALM`: clear the drives' alarms."""
    return line("CLR=SV_ALM")


def jog(joint: int, direction: JogDirection) -> bytes:
    """`J2+` / `J2-`: joint moves until stopped; `J20` stops it."""
    return line(f"J{_joint(joint)}{JogDirection(direction).value}")


def swing(joint: int, positive: bool) -> bytes:
    """`J2>` swings between 0° and +90°, `J2<` between 0° and −90°."""
    return line(f"J{_joint(joint)}{'>' if positive else '<'}")


def cartesian_jog(axis: CartesianAxis, direction: JogDirection) -> bytes:
    """`TX+` … `TC-`. The protocol has no Cartesian stop line: stop a Cartesian jog with `stop_line()`."""
    direction = JogDirection(direction)
    if direction is JogDirection.STOP:
        raise ValueError(
            "the protocol has no Cartesian stop command: stop a Cartesian jog with stop_line() ('0')"
        )
    return line(f"T{CartesianAxis(axis).value}{direction.value}")


def _name(name: str, allowed: frozenset[str], what: str) -> str:
    word = name.strip().upper() if isinstance(name, str) else ""
    if word not in allowed:
        raise ValueError(f"{what} {name!r} is not one of {', '.join(sorted(allowed))}")
    return word


def set_value(name: str, value: int) -> bytes:
    """`P VE=1000`, `P CYCP1=800000`, `P J1=24000`: integer pulses (counts may be negative only for J#)."""
    word = _name(name, SETTABLE_VALUES, "settable value")
    if isinstance(value, bool):
        raise ValueError(f"P {word}= needs an integer number of pulses, not {value!r}")
    try:
        number = operator.index(value)
    except TypeError:
        raise ValueError(f"P {word}= needs an integer number of pulses, not {value!r}") from None
    if word in _POSITIVE_VALUES and number <= 0:
        raise ValueError(f"P {word}= must be positive, not {number}")
    return line(f"P {word}={number}")


def query(name: str) -> bytes:
    """`P=VE`: the controller answers `VE=100000`."""
    return line(f"P={_name(name, QUERYABLE_VALUES, 'queryable value')}")


def _decimal(value: float, what: str) -> str:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{what} must be a finite number, not {value!r}")
    text = f"{value:.{TEACH_DECIMALS}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def move_joints(angles: Mapping[int, float] | Sequence[float], relative: bool = False) -> bytes:
    """`G00 J1=10.000 … J6=0.000` (degrees, three decimals). A sequence gives all six joints; a mapping
    {joint: angle} any of them, in joint order. `relative=True` writes `J2'4.000` (move by, not to)."""
    if isinstance(angles, Mapping):
        items = sorted((_joint(j), a) for j, a in angles.items())
    else:
        if len(angles) != len(JOINTS):
            raise ValueError(f"a sequence of joint angles needs all 6 joints, got {len(angles)}")
        items = list(zip(JOINTS, angles, strict=True))
    if not items:
        raise ValueError("a joint move needs at least one joint")
    sep = "'" if relative else "="
    return line("G00 " + " ".join(f"J{j}{sep}{_decimal(a, f'J{j}')}" for j, a in items))


def move_linear(pose: Pose) -> bytes:
    """`G21 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000`: the TCP on a straight line to
    `pose` (mm and degrees, three decimals; D carried as given)."""
    values = zip("XYZABCD", (pose.x, pose.y, pose.z, pose.a, pose.b, pose.c, pose.d), strict=True)
    return line("G21 " + " ".join(f"{name}={_decimal(value, name)}" for name, value in values))


def g07(name: str, value: int | float | str) -> bytes:
    """`G07 VP=20`, `G07 _h0=203.5`, `G07 vp=V10`, `G07 P J1=24000`: change a parameter (section 5)."""
    if not isinstance(name, str) or not _G07_NAME.fullmatch(name):
        raise ValueError(f"G07 parameter name {name!r} is not a name like VP, _h0 or P J1")
    if isinstance(value, str):
        if not _G07_TEXT_VALUE.fullmatch(value):
            raise ValueError(f"G07 {name}= value {value!r} is not a number or register like V10")
        text = value
    elif isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"G07 {name}= value must be a number or a register, not {value!r}")
    elif isinstance(value, int):
        text = str(value)
    elif not math.isfinite(value):
        raise ValueError(f"G07 {name}= value must be finite, not {value!r}")
    elif value.is_integer():
        text = str(int(value))
    else:
        # fixed point: the controller reads no exponents
        text = f"{value:.6f}".rstrip("0").rstrip(".")
    return line(f"G07 {name}={text}")


def copyright() -> bytes:
    """`G09 COPYRIGHT`: the controller answers one line naming its firmware."""
    return line("G09 COPYRIGHT")


# --- file mode (section 4) ----------------------------------------------------------------------


def normalise_line_ends(text: str) -> str:
    """LF, CR LF and lone CR all become CR LF, as the controller stores files."""
    return _LINE_ENDS.sub("\r\n", text)


def upload_body(body: str | bytes, encoding: str = WIRE_ENCODING_DEFAULT) -> bytes:
    """The body bytes exactly as `upload` sends them (a str gets CR LF line ends and is encoded)."""
    data = body if isinstance(body, bytes) else _encode(normalise_line_ends(body), encoding, "file body")
    at = data.find(b"\x18")
    if at >= 0:
        raise ValueError(f"file body holds byte 0x18 at offset {at}: it would reset the controller")
    return data


def upload(slot: Slot, name: str, body: str | bytes, encoding: str = WIRE_ENCODING_DEFAULT) -> bytes:
    """`WR=<slot>` CR LF `<name>` CR LF `<length>` CR LF `<body>`: the length is that of the body as sent.

    Send after `0x11`. The stop rule does not apply in file mode, so the name may begin with `0` or `.`.
    """
    if not isinstance(slot, Slot):
        raise ValueError(f"upload needs a Slot, not {slot!r}")
    if not name:
        raise ValueError("the file name line is empty: the controller would read the length as the name")
    _refuse_control_chars(name, "file name")
    data = upload_body(body, encoding)
    header = f"WR={slot.wire_name}\r\n".encode("ascii") + _encode(name, encoding, "file name") + EOL
    return header + str(len(data)).encode("ascii") + EOL + data


def read_back(slot: Slot, n: int) -> bytes:
    """`WR=R,n` (T_0), `WR=H_k,n` (T_k), `WR=P,n` (INI), `WR=Q,n` (oq): ask for n bytes of a stored body."""
    if not isinstance(slot, Slot):
        raise ValueError(f"read_back needs a Slot, not {slot!r}")
    if isinstance(n, bool) or not isinstance(n, int) or n <= 0:
        raise ValueError(f"read-back length must be a positive integer, not {n!r}")
    return f"WR={slot.read_back_name},{n}".encode("ascii") + EOL
