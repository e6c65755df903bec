"""Whether the controller's position counters can be trusted: lost by a soft reset, regained by homing.

After 0x18 (where `_flagSoftRst=1`) the counters restart at the power-on angles `_rePosJ#` wherever the
arm stands (protocol.md section 1). The host cannot tell whether the board reset (a relay on o14 may be
missing), so a 0x18 sent to a controller that enables it counts as a reset. Trust comes back with a
homing run that ended by itself (homing mode went to idle with no stop, 0x10 or 0x18 sent meanwhile), or
when the technician confirms the arm stands at its power-on pose.
"""

from __future__ import annotations

import threading
from enum import Enum, auto

from app.device.messages import ControlByte, Mode
from app.findings import Text

_STOP_STARTS = (b"0", b".")


class PositionTrust(Enum):
    TRUSTED = auto()
    NOT_HOMED = auto()  # the counters restarted at the power-on angles, wherever the arm stood


NOT_HOMED_REFUSAL = Text(
    "Positions are not homed: the controller was soft-reset (0x18) and counts from its power-on angles "
    "again. Run homing first, or confirm in the Position panel that the arm stands at its power-on pose.",
    "位置未回零：控制器已软复位（0x18），计数器从上电角度重新计数。请先执行回零，"
    "或在位置面板中确认机械臂处于上电姿态。",
)
"""Why Cartesian jogs and teaching are refused while not homed."""


def _interrupts_homing(data: bytes) -> bool:
    """A stop (`0` or `.` at a line's start), 0x10 or 0x18 in what the host wrote: a homing run that sees
    one has not run to its end as written (a `.` even skips an instruction)."""
    if ControlByte.IDLE in data or ControlByte.SOFT_RESET in data:
        return True
    return any(piece.lstrip(b"\r")[:1] in _STOP_STARTS for piece in data.split(b"\n"))


class TrustWatch:
    """Fed what the host writes and the modes it sees; each call returns the new trust where it changed."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._trust = PositionTrust.TRUSTED
        self._homing_clean = False  # in homing mode, with nothing sent that interrupts it

    @property
    def trust(self) -> PositionTrust:
        with self._lock:
            return self._trust

    def _set(self, trust: PositionTrust) -> PositionTrust | None:
        if trust is self._trust:
            return None
        self._trust = trust
        return trust

    def sent(self, data: bytes, soft_reset_enabled: bool) -> PositionTrust | None:
        """Bytes the host writes, one message as the link writes it."""
        with self._lock:
            if self._homing_clean and _interrupts_homing(data):
                self._homing_clean = False
            if ControlByte.SOFT_RESET in data and soft_reset_enabled:
                return self._set(PositionTrust.NOT_HOMED)
            return None

    def mode_seen(self, before: Mode | None, after: Mode | None) -> PositionTrust | None:
        """The mode the controller reported changed from `before` to `after`."""
        with self._lock:
            if after is Mode.HOMING:
                self._homing_clean = True
                return None
            completed = self._homing_clean and before is Mode.HOMING and after is Mode.IDLE
            self._homing_clean = False
            return self._set(PositionTrust.TRUSTED) if completed else None

    def confirmed(self) -> PositionTrust | None:
        """The technician confirmed the arm stands at its power-on pose."""
        with self._lock:
            return self._set(PositionTrust.TRUSTED)

    def connected_afresh(self) -> PositionTrust | None:
        """A new connection: a homing run seen on the last one is not followed any more. "Not homed" stays:
        disconnecting does not make counters true that restarted wherever the arm stood (only homing or the
        technician's confirmation does); a new watch (a new session) starts trusted."""
        with self._lock:
            self._homing_clean = False
            return None
