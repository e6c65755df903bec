"""The device dock: the controller's mode (buttons) and, in later issues, servo, brake and alarms."""

from __future__ import annotations

from PySide6.QtWidgets import QGroupBox, QVBoxLayout, QWidget

from app.widgets.mode_buttons import ModeButtons


class DevicePanel(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.mode_buttons = ModeButtons(self)
        box = QGroupBox(self.tr("Mode"), self)
        inner = QVBoxLayout(box)
        inner.addWidget(self.mode_buttons)
        layout = QVBoxLayout(self)
        layout.addWidget(box)
        layout.addStretch(1)
