"""The safety posture: which protections are off, from the parameter file in use and V187/V188 when read.

While soft limits are off in the controller the application enforces the file's limits itself on every
jog and move it sends (app/device/motion_guard.py); this panel says so.
"""

from __future__ import annotations

from PySide6.QtCore import Slot
from PySide6.QtWidgets import QFormLayout, QGroupBox, QLabel, QWidget

from app.device.messages import Message, ValueReply
from app.ui.context import StudioContext

_OFF = "color: #b26a00; font-weight: bold;"
_ON = "color: #2e7d32;"


class SafetyPanel(QGroupBox):
    def __init__(self, context: StudioContext, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setTitle(self.tr("Safety"))
        self._robot = context.robot
        self._v187: int | None = None
        self.sensor_limits = QLabel(self)
        self.soft_limits = QLabel(self)
        self.brake = QLabel(self)
        self.soft_reset = QLabel(self)
        self.soft_limits.setObjectName("soft_limits")
        form = QFormLayout(self)
        form.addRow(self.tr("Limit switches, drive alarms:"), self.sensor_limits)
        form.addRow(self.tr("Soft limits:"), self.soft_limits)
        form.addRow(self.tr("Brake:"), self.brake)
        form.addRow(self.tr("Soft reset (0x18):"), self.soft_reset)
        context.robot.changed.connect(self.refresh)
        context.bridge.message_received.connect(self._on_message)
        self.refresh()

    def summary(self) -> str:
        """One line for the status bar."""
        if self._robot.guard.active:
            return self.tr("Soft limits off in the controller: enforced by RobotAnno Studio")
        return self.tr("Soft limits on")

    @staticmethod
    def _show(label: QLabel, text: str, protected: bool) -> None:
        label.setText(text)
        label.setStyleSheet(_ON if protected else _OFF)

    @Slot()
    def refresh(self) -> None:
        params, guard = self._robot.parameters, self._robot.guard
        sensors = self._v187 == 0 if self._v187 is not None else params.sensor_limits_enforced
        source = self.tr("V187") if self._v187 is not None else "_iIRQ"
        self._show(
            self.sensor_limits,
            (self.tr("on ({source})") if sensors else self.tr("OFF ({source})")).format(source=source),
            sensors,
        )
        if guard.controller_enforces:
            self._show(self.soft_limits, self.tr("on in the controller"), True)
        else:
            text = self.tr("OFF in the controller: enforced by this application")
            self._show(self.soft_limits, text, False)
        brake = params.brake_enabled
        self._show(self.brake, self.tr("on") if brake else self.tr("OFF"), brake)
        self._show(
            self.soft_reset,
            self.tr("available") if params.soft_reset_enabled else self.tr("not available: stop and idle"),
            params.soft_reset_enabled,
        )

    @Slot(object)
    def _on_message(self, message: Message) -> None:
        """V187 / V188 arrive as `V187=1` lines (PRINT output of a program, for instance)."""
        if not isinstance(message, ValueReply) or message.number is None:
            return
        name = message.name.upper()
        if name == "V187":
            self._v187 = int(message.number)
            self.refresh()
        elif name == "V188":
            self._robot.set_v188(int(message.number))
