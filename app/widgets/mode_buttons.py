"""The controller's six modes as buttons; the current mode (from polling) is the checked one."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, Signal, Slot
from PySide6.QtWidgets import QButtonGroup, QGridLayout, QPushButton, QWidget

from app.device.messages import Mode


def mode_name(mode: Mode | None) -> str:
    """The mode as a technician reads it, translated."""
    names = {
        Mode.IDLE: QCoreApplication.translate("Modes", "Idle"),
        Mode.FILE: QCoreApplication.translate("Modes", "File"),
        Mode.HOMING: QCoreApplication.translate("Modes", "Homing"),
        Mode.RUN: QCoreApplication.translate("Modes", "Run"),
        Mode.DEBUG: QCoreApplication.translate("Modes", "Debug"),
        Mode.RESET: QCoreApplication.translate("Modes", "Reset"),
    }
    return names[mode] if mode is not None else QCoreApplication.translate("Modes", "unknown")


class ModeButtons(QWidget):
    """Clicking asks for a mode (`mode_requested`); `show_mode` reflects what the controller reports."""

    mode_requested = Signal(object)  # Mode

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._group = QButtonGroup(self)
        self._group.setExclusive(True)
        self._buttons: dict[Mode, QPushButton] = {}
        layout = QGridLayout(self)
        for index, mode in enumerate(Mode):
            button = QPushButton(mode_name(mode), self)
            button.setCheckable(True)
            button.setMinimumHeight(36)
            button.setObjectName(f"mode_{mode.name.lower()}")
            tip = self.tr("Switch the controller to this mode (0x{byte})")
            button.setToolTip(tip.format(byte=f"{mode.value:02X}"))
            self._group.addButton(button, mode.value)
            self._buttons[mode] = button
            layout.addWidget(button, index // 3, index % 3)
        # The mode the controller reports stands out: that is what a technician checks before a jog.
        self.setStyleSheet("QPushButton:checked { background: #2e7d32; color: white; font-weight: bold; }")
        self._group.idClicked.connect(self._on_clicked)
        self._shown: Mode | None = None
        self.show_mode(None)

    def button(self, mode: Mode) -> QPushButton:
        return self._buttons[mode]

    @Slot(int)
    def _on_clicked(self, value: int) -> None:
        self.show_mode(self._shown)  # the check follows the controller, not the click
        self.mode_requested.emit(Mode(value))

    @Slot(object)
    def show_mode(self, mode: Mode | None) -> None:
        self._shown = mode
        self._group.setExclusive(False)
        for m, button in self._buttons.items():
            button.setChecked(m is mode)
        self._group.setExclusive(True)
