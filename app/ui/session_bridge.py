"""Turns the session's events, emitted on worker threads, into Qt signals delivered on the GUI thread."""

from __future__ import annotations

from PySide6.QtCore import QObject, Qt, Signal, Slot

from app.device.events import (
    HealthChanged,
    InternalError,
    JobFinished,
    JobProgress,
    MessageReceived,
    ModeChanged,
    PositionChanged,
    PositionTrustChanged,
    SessionEvent,
    StateChanged,
    TrafficPassed,
)


class SessionBridge(QObject):
    """`post` may be called from any thread; the typed signals below fire on the GUI thread."""

    state_changed = Signal(object)  # StateChanged
    mode_changed = Signal(object)  # Mode | None
    health_changed = Signal(int, int)  # answered, missed in a row
    message_received = Signal(object)  # a decoded Message
    positions_changed = Signal(object)  # JointPositions
    position_trust_changed = Signal(object)  # PositionTrust
    traffic = Signal(object)  # Traffic
    job_progress = Signal(object)  # JobProgress
    job_finished = Signal(object)  # JobFinished
    internal_error = Signal(object)  # InternalError

    _posted = Signal(object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        # A bound slot of an object living in the GUI thread: Qt queues the call there (tech-notes.md).
        self._posted.connect(self._dispatch, Qt.ConnectionType.QueuedConnection)

    def post(self, event: SessionEvent) -> None:
        """The session's listener: called on the link's, the poller's or the job thread."""
        self._posted.emit(event)

    @Slot(object)
    def _dispatch(self, event: SessionEvent) -> None:
        match event:
            case StateChanged():
                self.state_changed.emit(event)
            case ModeChanged(mode=mode):
                self.mode_changed.emit(mode)
            case HealthChanged(answered=answered, missed=missed):
                self.health_changed.emit(answered, missed)
            case MessageReceived(message=message):
                self.message_received.emit(message)
            case PositionChanged(positions=positions):
                self.positions_changed.emit(positions)
            case PositionTrustChanged(trust=trust):
                self.position_trust_changed.emit(trust)
            case TrafficPassed(traffic=traffic):
                self.traffic.emit(traffic)
            case JobProgress():
                self.job_progress.emit(event)
            case JobFinished():
                self.job_finished.emit(event)
            case InternalError():
                self.internal_error.emit(event)
