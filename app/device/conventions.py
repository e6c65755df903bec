"""Every point the vendor leaves open, settled in one place (protocol.md **[convention]**).

The simulated controller produces exactly these; the host side parses them. Real hardware may differ:
adapting the application to such a controller starts here.
"""

from __future__ import annotations

import codecs
import re
from collections.abc import Sequence

# --- link ---------------------------------------------------------------------------------------
BAUD_RATE = 115_200
LINE_RATE_BYTES_PER_S = 11_520  # 10 bits a byte on the wire
WIRE_ENCODING_DEFAULT = "gbk"
WIRE_ENCODINGS = ("gbk", "utf-8")
EOL = b"\r\n"


def checked_encoding(encoding: str) -> str:
    """The codec's canonical name ("gbk", "utf-8"); ValueError for any other wire encoding."""
    try:
        name = codecs.lookup(encoding).name
    except LookupError:
        name = ""
    if name not in WIRE_ENCODINGS:
        raise ValueError(f"wire encoding must be one of {', '.join(WIRE_ENCODINGS)}, not {encoding!r}")
    return name

# --- modes --------------------------------------------------------------------------------------
POLL_HZ_DEFAULT = 4.0
UNANSWERED_POLLS_LIMIT = 3  # then the controller is reported not responding
# After this many unanswered polls on a new link, 0x10 is sent once: file mode, left by a transfer that a
# lost connection cut off, answers no 0x05 (protocol.md section 2); nothing else takes it out.
STALE_FILE_MODE_POLLS = 2
MODE_CONFIRM_TIMEOUT_S = 1.5  # a mode change not shown by 0x05 within this is reported failed
RESET_TARGET_DEG = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # reset drives every joint to 0°

# --- debug-mode replies -------------------------------------------------------------------------
TEACH_DECIMALS = 3
OK_TEXT = "OK"
ERR_PREFIX = "ERR "
ALM_PREFIX = "ALM "
ERR_HEADER = "header"
ERR_TIMEOUT = "timeout"
ERR_SERVO_OFF = "SERVO OFF"
COPYRIGHT_TEXT = "ROBOTANNO 180521"
# A query whose reply has not come this long is no longer waited for (its reply was lost). Far longer than
# a late reply takes (a controller that answers only once the move in progress ends: seconds), so that a
# late reply is still recognised as late and not taken by a later query of the same name.
QUERY_FORGET_S = 30.0
SOFT_LIMIT_TOLERANCE_DEG = 0.5
CARTESIAN_JOG_MM_S = 100.0  # at VP 100 %
CARTESIAN_JOG_DEG_S = 45.0  # at VP 100 %

# --- files --------------------------------------------------------------------------------------
FILE_TIMEOUT_S = 2.0  # a header or body that stops arriving this long is dropped with ERR timeout
# A link that ended in file mode may have cut a body: nothing goes out on the next link until this long
# after, or its first polls would be body bytes (bytes still in the adapter's buffer: the margin).
FILE_CUT_QUIET_S = FILE_TIMEOUT_S + 1.0
RUN_SLOTS = range(0, 121)  # T_0 … T_120
PARAMETER_READ_MAX_BYTES = 16_384  # asked of `WR=P,n`: the controller sends min(n, stored length)
SLOT_READ_MAX_BYTES = 65_536  # asked of a run or homing slot by a backup: more than a program holds
# Reading many slots in a row (backup, read all): an empty slot sends nothing at all, so it is taken as
# empty where no byte has come this long after the request has left the port, and a body as complete
# where no further byte has come this long. Check on hardware how soon a controller starts to answer
# (the vendor says nothing): USB adapters deliver in 16 ms slices, a flash read may add some.
READ_EMPTY_QUIET_S = 0.2
READ_END_QUIET_S = 0.2
FIRMWARE_TIMEOUT_S = 1.0  # `G09 COPYRIGHT` is answered by one text line, or the firmware is unknown


_LENGTH_NAME = re.compile(r"[HD][0-9]")  # H0 D1 H2 D3 H4 H5 D6: mm, three decimals


def _num(value: float) -> str:
    text = f"{value:.{TEACH_DECIMALS}f}"
    return "0.000" if text == "-0.000" else text


def format_teach_joint(joints_deg: Sequence[float]) -> str:
    """`G00 J1=0.000 J2=0.000 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000`"""
    return "G00 " + " ".join(f"J{i}={_num(v)}" for i, v in enumerate(joints_deg, start=1))


def format_teach_cartesian(x: float, y: float, z: float, a: float, b: float, c: float, d: float = 0.0) -> str:
    """`G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000`"""
    parts = zip("XYZABCD", (x, y, z, a, b, c, d), strict=True)
    return "G20 " + " ".join(f"{k}={_num(v)}" for k, v in parts)


def format_value(name: str, value: float | int | str) -> str:
    """Reply to `P=NAME`: pulses and counts as integers, lengths with three decimals."""
    if isinstance(value, str):
        return f"{name}={value}"
    if isinstance(value, int) or (float(value).is_integer() and not _LENGTH_NAME.fullmatch(name)):
        return f"{name}={int(value)}"
    return f"{name}={_num(float(value))}"


def format_print(register: int, value: int) -> str:
    return f"V{register}={value}"


def format_printf(register: int, value: float) -> str:
    return f"V{register}={value:.3f}"


def format_limit_alarm(joint: int, side: int) -> str:
    """`ALM LIMIT J2+` (side +1) / `ALM LIMIT J2-` (side −1)."""
    return f"{ALM_PREFIX}LIMIT J{joint}{'+' if side > 0 else '-'}"


def format_cartesian_limit_alarm(axis: str, side: int) -> str:
    """`ALM LIMIT TX+`: a Cartesian jog stopped at the edge of the reachable space or a soft limit."""
    return f"{ALM_PREFIX}LIMIT T{axis}{'+' if side > 0 else '-'}"


def format_error(detail: str) -> str:
    return f"{ERR_PREFIX}{detail}"


LIMIT_ALARM = re.compile(r"^LIMIT\s+J([1-6])([+-])$")
