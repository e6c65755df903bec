"""Status-bar readout of the connection: port, link state, controller mode, polls answered / missed."""

from __future__ import annotations

from PySide6.QtCore import Slot
from PySide6.QtWidgets import QHBoxLayout, QWidget

from app.device.events import SessionState, StateChanged
from app.device.messages import Mode
from app.widgets.elided_label import ElidedLabel
from app.widgets.mode_buttons import mode_name


class ConnectionStatus(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.port = ElidedLabel(parent=self)
        self.state = ElidedLabel(parent=self)
        self.state.setObjectName("link_state")
        self.mode = ElidedLabel(parent=self)
        self.mode.setObjectName("mode")
        self.health = ElidedLabel(parent=self)
        self.health.setObjectName("health")
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        for label in (self.port, self.state, self.mode, self.health):
            layout.addWidget(label)
        self.show_state(StateChanged(SessionState.DISCONNECTED))
        self.show_mode(None)
        self.show_health(0, 0)

    def state_text(self, state: SessionState) -> str:
        return {
            SessionState.DISCONNECTED: self.tr("Disconnected"),
            SessionState.CONNECTING: self.tr("Connecting…"),
            SessionState.ONLINE: self.tr("Connected"),
            SessionState.NOT_RESPONDING: self.tr("Not responding"),
            SessionState.LOST: self.tr("Port lost"),
        }[state]

    def show_port(self, description: str, device: str = "") -> None:
        """The port in use, as people know it; what was opened (`socket://…`, `COM3`) in its tooltip."""
        self.port.setText(description)
        self.port.setToolTip(device or description)

    @Slot(object)
    def show_state(self, event: StateChanged) -> None:
        self.state.setText(self.state_text(event.state))
        self.state.setToolTip(event.reason)

    @Slot(object)
    def show_mode(self, mode: Mode | None) -> None:
        self.mode.setText(self.tr("Mode: {mode}").format(mode=mode_name(mode)))

    @Slot(int, int)
    def show_health(self, answered: int, missed: int) -> None:
        self.health.setText(
            self.tr("Polls: {answered} answered, {missed} missed").format(answered=answered, missed=missed)
        )
