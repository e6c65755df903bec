"""What the emergency stop sends in each mode: the mode's own stop, 0x10, and 0x18 where it is enabled.

0x18 alone is no stop (protocol.md section 1): it only drives output o14, which halts the arm where a
relay from o14 to the board's NRST is wired, on firmware 180521 or later, and only with `_flagSoftRst=1`
(the vendor's default is 0). So every press first sends the stop that halts motion in the current mode,
then 0x10, and 0x18 only in addition, where this controller's parameter file enables it. Bytes on the wire:

| mode the session knows   | bytes, in this order            |
|--------------------------|---------------------------------|
| debug                    | `0` CR LF, 0x10 (, 0x18)        |
| run, homing              | 0x30, 0x10 (, 0x18)             |
| unknown, idle, reset     | 0x30, `0` CR LF, 0x10 (, 0x18)  |
| file, during a transfer  | (0x18,) 0x10                    |

0x30 *is* the character `0`, so "both" is `00` CR LF: its first byte is the pause of run and homing mode
and, at a line's start, the stop of debug mode; the second `0` is the debug stop as the line the vendor
documents, and its CR LF, an empty line, is ignored in every mode (and leaves the controller's line empty).
Idle is sent both because a mode polled at 4 Hz may be stale, reset because it drives the arm and the
vendor does not say which stop, if any, ends it. In file mode nothing moves and a `0` would be read as a
header or body byte; there 0x18 goes first, as only 0x18 may cut into a body being written. File mode
counts only while a transfer job runs (the session decides): without one the controller may have left it
by other means (the console, its own buttons) and be running, so the mode counts as unknown.
In run and homing mode a 0x10 right after the pause is ignored while the arm decelerates (protocol.md
section 2): without 0x18 the session then changes the mode to idle (0x30, 0x10 repeated until 0x05 says
idle), so that Continue cannot restart the program.
"""

from __future__ import annotations

from enum import Enum

from app.device import protocol
from app.device.messages import ControlByte, Mode


class EStopPart(Enum):
    """One message of an emergency stop."""

    STOP_BYTE = "0x30"  # the pause of run and homing mode, the byte alone
    STOP_LINE = "0"  # `0` CR LF: the stop of debug mode
    IDLE = "0x10"
    SOFT_RESET = "0x18"  # o14: a reset only where the relay to NRST is wired

    @property
    def wire(self) -> bytes:
        if self is EStopPart.STOP_LINE:
            return protocol.stop_line()
        byte = {
            EStopPart.STOP_BYTE: ControlByte.STOP,
            EStopPart.IDLE: ControlByte.IDLE,
            EStopPart.SOFT_RESET: ControlByte.SOFT_RESET,
        }[self]
        return protocol.control(byte)


_STOPS: dict[Mode | None, tuple[EStopPart, ...]] = {
    Mode.DEBUG: (EStopPart.STOP_LINE,),
    Mode.RUN: (EStopPart.STOP_BYTE,),
    Mode.HOMING: (EStopPart.STOP_BYTE,),
    Mode.FILE: (),
}
_BOTH = (EStopPart.STOP_BYTE, EStopPart.STOP_LINE)


def emergency_stop_parts(mode: Mode | None, soft_reset_enabled: bool) -> tuple[EStopPart, ...]:
    """The messages of an emergency stop in `mode` (None: not known), in the order they are to be sent."""
    if mode is Mode.FILE:
        return (EStopPart.SOFT_RESET, EStopPart.IDLE) if soft_reset_enabled else (EStopPart.IDLE,)
    parts = (*_STOPS.get(mode, _BOTH), EStopPart.IDLE)
    return (*parts, EStopPart.SOFT_RESET) if soft_reset_enabled else parts
