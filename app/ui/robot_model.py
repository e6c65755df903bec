"""The parameter file in use, with the kinematics and the motion guard built from it, for every panel."""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal

from app.device.motion_guard import MotionGuard
from app.robot.kinematics import Kinematics, make_kinematics
from app.robot.params.model import RobotParameters


class RobotModel(QObject):
    """Replace the parameters with `set_parameters`; `changed` tells every panel to re-read them."""

    changed = Signal()

    def __init__(self, params: RobotParameters, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._params = params
        self._kinematics = make_kinematics(params)
        self._guard = MotionGuard(params)

    @property
    def parameters(self) -> RobotParameters:
        return self._params

    @property
    def kinematics(self) -> Kinematics:
        return self._kinematics

    @property
    def guard(self) -> MotionGuard:
        return self._guard

    def set_parameters(self, params: RobotParameters) -> None:
        self._params = params
        self._kinematics = make_kinematics(params)
        self._guard = self._guard.with_parameters(params)
        self.changed.emit()

    def set_v188(self, v188: int | None) -> None:
        """V188 read from the controller: its live soft-limit switch."""
        self._guard = self._guard.with_v188(v188)
        self.changed.emit()
