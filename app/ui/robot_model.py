"""The parameter file in use, where it came from, with the kinematics and the motion guard built from it,
for every panel."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum, auto
from pathlib import Path

from PySide6.QtCore import QObject, Signal

from app.device.motion_guard import MotionGuard
from app.robot.kinematics import Kinematics, make_kinematics
from app.robot.params.document import ParamDocument
from app.robot.params.model import RobotParameters


class ParameterOrigin(Enum):
    CONTROLLER = auto()  # read back from the connected controller
    FILE = auto()  # a Parameter.ini the technician opened
    EXAMPLE = auto()  # the vendor's example shipped with the application: not this controller's


@dataclass(frozen=True, slots=True)
class ParameterSource:
    origin: ParameterOrigin
    path: Path | None = None  # FILE
    read_at: float | None = None  # CONTROLLER: seconds since the epoch

    @classmethod
    def example(cls) -> ParameterSource:
        return cls(ParameterOrigin.EXAMPLE)


class RobotModel(QObject):
    """Replace the parameters with `set_parameters`; `changed` tells every panel to re-read them."""

    changed = Signal()

    def __init__(
        self,
        params: RobotParameters,
        parent: QObject | None = None,
        source: ParameterSource | None = None,
        document: ParamDocument | None = None,
    ) -> None:
        super().__init__(parent)
        self._params = params
        self._source = source or ParameterSource.example()
        self._document = document
        self._kinematics = make_kinematics(params)
        self._guard = MotionGuard(params)

    @property
    def parameters(self) -> RobotParameters:
        return self._params

    @property
    def source(self) -> ParameterSource:
        return self._source

    @property
    def document(self) -> ParamDocument | None:
        """The file the parameters in use were read from (the controller's, a file, the example), as read;
        None where not known. The parameter form opens a copy of it."""
        return self._document

    @property
    def kinematics(self) -> Kinematics:
        return self._kinematics

    @property
    def guard(self) -> MotionGuard:
        return self._guard

    def set_parameters(
        self,
        params: RobotParameters,
        source: ParameterSource | None = None,
        document: ParamDocument | None = None,
    ) -> None:
        """`source` None keeps the one named now (a change made in place); with a new source, `document` is
        the file it was read from (None: not known)."""
        self._params = params
        if source is not None:
            self._source = source
            self._document = document
        self._kinematics = make_kinematics(params)
        self._guard = self._guard.with_parameters(params)
        self.changed.emit()

    def set_v188(self, v188: int | None) -> None:
        """V188 read from the controller: its live soft-limit switch."""
        self._guard = self._guard.with_v188(v188)
        self.changed.emit()
