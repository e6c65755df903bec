"""Which mode switches and commands the device panel offers now, and why the others are unavailable.

Pure logic (no widgets), so the rules are tested on their own: the panel maps each `Unavailable` reason to a
translated tooltip that says why and what to do.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from app.device.events import SessionState
from app.device.messages import Mode


class Unavailable(Enum):
    NOT_CONNECTED = "not connected"
    NOT_RESPONDING = "not responding"
    MODE_UNKNOWN = "mode unknown"
    BUSY = "busy"  # a mode change or file transfer is under way
    RESETTING = "resetting"  # reset ends in idle by itself
    ALREADY = "already"
    NEEDS_DEBUG = "needs debug"
    NEEDS_RUN_OR_HOMING = "needs run or homing"


@dataclass(frozen=True, slots=True)
class PanelSituation:
    state: SessionState
    mode: Mode | None
    busy: bool


def _link_reason(s: PanelSituation) -> Unavailable | None:
    if not s.state.is_open:
        return Unavailable.NOT_CONNECTED
    if s.state is SessionState.NOT_RESPONDING:
        return Unavailable.NOT_RESPONDING
    if s.mode is None:
        return Unavailable.MODE_UNKNOWN
    if s.busy:
        return Unavailable.BUSY
    return None


def mode_switch(s: PanelSituation, target: Mode) -> Unavailable | None:
    """None where a click on `target` is offered: the session then runs the whole sequence (stop first,
    through idle, confirm) of protocol.md section 2."""
    reason = _link_reason(s)
    if reason is not None:
        return reason
    if s.mode is Mode.RESET:
        return Unavailable.RESETTING
    if s.mode is target:
        return Unavailable.ALREADY
    return None


def debug_command(s: PanelSituation) -> Unavailable | None:
    """Servo, brake, clear alarm, clear position: debug-mode commands (section 3)."""
    reason = _link_reason(s)
    if reason is not None:
        return reason
    return None if s.mode is Mode.DEBUG else Unavailable.NEEDS_DEBUG


def pause_or_continue(s: PanelSituation) -> Unavailable | None:
    reason = _link_reason(s)
    if reason is not None and reason is not Unavailable.BUSY:
        return reason
    return None if s.mode in (Mode.RUN, Mode.HOMING) else Unavailable.NEEDS_RUN_OR_HOMING


def emergency_stop(s: PanelSituation) -> Unavailable | None:
    """Always offered while the port is open, whatever the controller answers."""
    return None if s.state.is_open else Unavailable.NOT_CONNECTED
