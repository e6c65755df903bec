"""Typed events a Session emits; the Qt bridge re-emits them as signals queued to the GUI thread."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from app.device.link import Traffic
from app.device.messages import Message, Mode
from app.device.position_trust import PositionTrust
from app.device.positions import JointPositions
from app.findings import Text


class SessionState(Enum):
    """The link to the controller as the application sees it."""

    DISCONNECTED = "disconnected"
    CONNECTING = "connecting"
    ONLINE = "online"  # port open, controller answering (or in file mode, where it does not poll)
    NOT_RESPONDING = "not responding"  # port open, polls unanswered
    LOST = "lost"  # the port vanished (USB adapter pulled)

    @property
    def is_open(self) -> bool:
        return self in (SessionState.ONLINE, SessionState.NOT_RESPONDING)


# The one transition table of the session; anything else is a programming error.
TRANSITIONS: dict[SessionState, frozenset[SessionState]] = {
    SessionState.DISCONNECTED: frozenset({SessionState.CONNECTING}),
    SessionState.CONNECTING: frozenset({SessionState.ONLINE, SessionState.DISCONNECTED}),
    SessionState.ONLINE: frozenset(
        {SessionState.NOT_RESPONDING, SessionState.LOST, SessionState.DISCONNECTED}
    ),
    SessionState.NOT_RESPONDING: frozenset(
        {SessionState.ONLINE, SessionState.LOST, SessionState.DISCONNECTED}
    ),
    SessionState.LOST: frozenset({SessionState.CONNECTING, SessionState.DISCONNECTED}),
}


NO_ERROR = Text("", "")


class JobKind(Enum):
    CONNECT = "connect"
    RECONNECT = "reconnect"
    MODE_CHANGE = "mode change"
    UPLOAD = "upload"
    READ_BACK = "read back"
    QUERY = "query"
    TEACH = "teach"
    READ_PARAMETERS = "read parameters"
    FIRMWARE = "firmware"
    BACKUP = "backup"
    RESTORE = "restore"


@dataclass(frozen=True, slots=True)
class StateChanged:
    state: SessionState
    reason: str = ""


@dataclass(frozen=True, slots=True)
class ModeChanged:
    mode: Mode | None


@dataclass(frozen=True, slots=True)
class HealthChanged:
    answered: int
    missed: int  # polls unanswered in a row


@dataclass(frozen=True, slots=True)
class MessageReceived:
    message: Message


@dataclass(frozen=True, slots=True)
class PositionChanged:
    positions: JointPositions


@dataclass(frozen=True, slots=True)
class PositionTrustChanged:
    """Whether the position counters can be trusted changed (a soft reset, homing, a confirmed pose)."""

    trust: PositionTrust


@dataclass(frozen=True, slots=True)
class TrafficPassed:
    traffic: Traffic


@dataclass(frozen=True, slots=True)
class JobProgress:
    job_id: int
    kind: JobKind
    done: int
    total: int
    detail: str = ""  # what is being done now, where a job says (the slot a backup reads: "T_5")


@dataclass(frozen=True, slots=True)
class JobFinished:
    job_id: int
    kind: JobKind
    ok: bool
    error: Text = NO_ERROR


@dataclass(frozen=True, slots=True)
class InternalError:
    """A bug caught in one of the session's threads, which went on: reported once per kind (faults.py)."""

    where: str  # "link reader: on_receive", "session poller", "job runner: emit"
    text: str  # the exception, "ValueError: …"; its traceback is in the log


SessionEvent = (
    StateChanged
    | ModeChanged
    | HealthChanged
    | MessageReceived
    | PositionChanged
    | PositionTrustChanged
    | TrafficPassed
    | JobProgress
    | JobFinished
    | InternalError
)
