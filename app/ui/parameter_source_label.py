"""Status-bar readout of where the parameters in use came from, and of the controller's firmware line.

The vendor's example is shown in amber: its degrees, limits and kinematics are not this controller's."""

from __future__ import annotations

import time

from PySide6.QtCore import Slot
from PySide6.QtWidgets import QWidget

from app.ui.controller_parameters import ControllerParameterReader
from app.ui.robot_model import ParameterOrigin, RobotModel
from app.widgets.elided_label import ElidedLabel

AMBER = "color: #b26a00; font-weight: bold;"


class ParameterSourceLabel(ElidedLabel):
    def __init__(
        self, robot: RobotModel, reader: ControllerParameterReader, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent=parent, min_chars=16)
        self.setObjectName("parameter_source")
        self._robot = robot
        self._reader = reader
        robot.changed.connect(self.refresh)
        reader.status_changed.connect(self.refresh)
        self.refresh()

    @Slot()
    def refresh(self) -> None:
        source = self._robot.source
        reader = self._reader
        warn = source.origin is ParameterOrigin.EXAMPLE
        if source.origin is ParameterOrigin.CONTROLLER:
            read_at = time.strftime("%H:%M:%S", time.localtime(source.read_at or 0.0))
            what = self.tr("controller (read {time})").format(time=read_at)
            where = self.tr("The connected controller's own parameter file, read at {time}")
            where = where.format(time=read_at)
        elif source.origin is ParameterOrigin.FILE and source.path is not None:
            what = self.tr("file {name}").format(name=source.path.name)
            where = self.tr("Parameter file {path}").format(path=str(source.path))
        else:
            what = self.tr("vendor example, not this controller's")
            where = self.tr(
                "The vendor's example Parameter.ini shipped with RobotAnno Studio: degrees, soft limits and "
                "kinematics may not be this arm's."
            )
        if reader.reading:
            what = self.tr("reading from the controller… {count} bytes").format(count=reader.received)
            warn = not reader.confirmed
        elif reader.connected and not reader.confirmed and not warn:
            # Read from, or chosen for, an earlier connection: perhaps another controller's.
            what = self.tr("not confirmed for this controller ({what})").format(what=what)
            warn = True
        firmware = reader.firmware
        firmware_text = (
            self.tr("Firmware: {line}").format(line=firmware) if firmware else self.tr("Firmware: not known")
        )
        self.setText(self.tr("Parameters: {what}").format(what=what))
        self.setToolTip(f"{where}\n{firmware_text}")
        self.setStyleSheet(AMBER if warn else "")
