"""Reconnecting by itself when the same adapter comes back after a loss, with a visible countdown and a
cancel; the banner that shows it."""

from __future__ import annotations

from PySide6.QtCore import QObject, QTimer, Signal, Slot
from PySide6.QtWidgets import QFrame, QHBoxLayout, QPushButton, QWidget

from app.device.events import JobFinished, JobKind, SessionState, StateChanged
from app.device.ports import PortIdentity, PortInfo, find_by_identity
from app.device.session import Session
from app.ui.port_scanner import PortScanner
from app.ui.session_bridge import SessionBridge
from app.widgets.elided_label import ElidedLabel


class Reconnector(QObject):
    """After a loss, tries again every `interval_s` seconds: for a USB adapter, once a port with its
    identity is listed again (under whatever COM number); for the simulator and other URLs, by reopening
    the same port. `countdown(seconds)` each second; `stopped()` on success or cancel."""

    countdown = Signal(int)
    attempting = Signal()
    stopped = Signal()

    def __init__(self, session: Session, bridge: SessionBridge, interval_s: int = 3,
                 parent: QObject | None = None) -> None:  # fmt: skip
        super().__init__(parent)
        self._session = session
        self._interval = interval_s
        self._left = 0
        self._identity: PortIdentity | None = None
        self.enabled = True
        self._timer = QTimer(self)
        self._timer.setInterval(1000)
        self._timer.timeout.connect(self._tick)
        self._scanner = PortScanner(self)
        self._scanner.found.connect(self._on_ports)
        bridge.state_changed.connect(self._on_state)
        bridge.job_finished.connect(self._on_job_finished)

    @property
    def active(self) -> bool:
        return self._timer.isActive() or self._left > 0

    def set_identity(self, identity: PortIdentity | None) -> None:
        """The USB identity of the port in use (None: not a USB adapter)."""
        self._identity = identity

    @Slot()
    def cancel(self) -> None:
        self._timer.stop()
        self._left = 0
        self.stopped.emit()

    @Slot()
    def attempt_now(self) -> None:
        self._timer.stop()
        self._left = 0
        self.attempting.emit()
        if self._identity is not None:
            self._scanner.scan()
        else:
            self._session.reconnect()

    def _restart(self) -> None:
        self._left = self._interval
        self.countdown.emit(self._left)
        self._timer.start()

    @Slot()
    def _tick(self) -> None:
        self._left -= 1
        if self._left > 0:
            self.countdown.emit(self._left)
        else:
            self.attempt_now()

    @Slot(list)
    def _on_ports(self, ports: list[PortInfo]) -> None:
        if self._session.state is not SessionState.LOST or self._identity is None:
            return
        found = find_by_identity(self._identity, ports)
        if found is None:
            self._restart()
        else:
            self._session.reconnect(found.device)

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        if event.state is SessionState.LOST and self.enabled:
            self._restart()
        elif event.state is SessionState.ONLINE or event.state is SessionState.DISCONNECTED:
            if self.active:
                self._timer.stop()
                self._left = 0
            self.stopped.emit()

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if event.kind is JobKind.RECONNECT and not event.ok and self._session.state is SessionState.LOST:
            self._restart()


class LostBanner(QFrame):
    """Shown at once when the port vanishes: what happened, the countdown, Cancel and Reconnect now."""

    def __init__(self, reconnector: Reconnector, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("lost_banner")
        self.setStyleSheet("#lost_banner { background: #fff3cd; border: 1px solid #c69500; }")
        self.message = ElidedLabel(parent=self, min_chars=20)  # a long reason must not widen the window
        self.message.setObjectName("lost_message")
        self.cancel = QPushButton(self.tr("Cancel"), self)
        self.now = QPushButton(self.tr("Reconnect now"), self)
        layout = QHBoxLayout(self)
        layout.addWidget(self.message, 1)
        layout.addWidget(self.now)
        layout.addWidget(self.cancel)
        self._reason = ""
        self.cancel.clicked.connect(reconnector.cancel)
        self.cancel.clicked.connect(self._on_cancelled)
        self.now.clicked.connect(reconnector.attempt_now)
        reconnector.countdown.connect(self._on_countdown)
        reconnector.attempting.connect(self._on_attempt)
        self.hide()

    def show_lost(self, reason: str) -> None:
        self._reason = reason
        text = self.tr("Connection lost ({reason}). Every control that sends is disabled.")
        self.message.setText(text.format(reason=reason))
        self.cancel.setEnabled(True)
        self.show()

    @Slot(int)
    def _on_countdown(self, seconds: int) -> None:
        self.message.setText(
            self.tr("Connection lost ({reason}). Reconnecting in {seconds} s…").format(
                reason=self._reason, seconds=seconds
            )
        )

    @Slot()
    def _on_attempt(self) -> None:
        text = self.tr("Connection lost ({reason}). Looking for the port…")
        self.message.setText(text.format(reason=self._reason))

    @Slot()
    def _on_cancelled(self) -> None:
        text = self.tr("Connection lost ({reason}). Not reconnecting: press Connect to try again.")
        self.message.setText(text.format(reason=self._reason))
        self.cancel.setEnabled(False)
