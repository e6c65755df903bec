"""The controller's modes and control bytes, and the typed messages it sends to the host."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum, IntEnum


class Mode(IntEnum):
    """The controller's modes, valued by the control byte that selects them (protocol.md section 2)."""

    IDLE = 0x10
    FILE = 0x11
    HOMING = 0x12
    RUN = 0x13
    DEBUG = 0x14
    RESET = 0x15


class ControlByte(IntEnum):
    """Single bytes sent alone, never followed by CR LF (protocol.md section 1)."""

    QUERY = 0x05
    IDLE = 0x10
    FILE = 0x11
    HOMING = 0x12
    RUN = 0x13
    DEBUG = 0x14
    RESET = 0x15
    SOFT_RESET = 0x18
    STOP = 0x30  # the character '0'

    @property
    def label(self) -> str:
        """`0x14 DEBUG`: how the console names it."""
        return f"0x{self.value:02X} {self.name}"


class TeachForm(Enum):
    JOINT = "joint"  # G00 J1=… J6=…
    CARTESIAN = "cartesian"  # G20 X= Y= Z= A= B= C= D=


@dataclass(frozen=True, slots=True)
class ModeReport:
    """The raw byte answering 0x05."""

    mode: Mode


@dataclass(frozen=True, slots=True)
class TeachPosition:
    """Teach output after `0`: six joint angles (°) or X Y Z (mm) A B C (°) D."""

    form: TeachForm
    values: tuple[float, ...]
    text: str


@dataclass(frozen=True, slots=True)
class ValueReply:
    """`NAME=value`: a reply to `P=NAME`, or a PRINT/PRINTF line (`V10=5`)."""

    name: str
    value: str
    text: str

    @property
    def number(self) -> float | None:
        try:
            return float(self.value)
        except ValueError:
            return None


@dataclass(frozen=True, slots=True)
class EchoLine:
    """A program line echoed as it runs (RCM=1), or any other line that starts with `G`."""

    text: str


@dataclass(frozen=True, slots=True)
class Ok:
    text: str = "OK"


@dataclass(frozen=True, slots=True)
class ErrorReply:
    """`ERR …`: `detail` is what follows `ERR ` (the refused line, `header`, `timeout`, `SERVO OFF`)."""

    detail: str
    text: str


@dataclass(frozen=True, slots=True)
class Alarm:
    """`ALM …`, e.g. `ALM LIMIT J2+`: joint (1–6) and side (+1/−1) where the alarm names them."""

    detail: str
    text: str
    joint: int | None = None
    side: int | None = None


@dataclass(frozen=True, slots=True)
class Unknown:
    """Anything else, kept verbatim for the console: a text line, or bytes that are not text."""

    text: str
    raw: bytes


@dataclass(frozen=True, slots=True)
class RawData:
    """A chunk of a file body read back in file mode (delivered while the decoder expects raw bytes)."""

    data: bytes


Message = ModeReport | TeachPosition | ValueReply | EchoLine | Ok | ErrorReply | Alarm | Unknown | RawData
