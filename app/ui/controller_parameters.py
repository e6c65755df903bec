"""On connect, the controller's own parameter file becomes the one in use; where it cannot be read, the
technician chooses: retry, open a Parameter.ini from disk, or go on with the vendor's example (named as
such in the status bar). The firmware line is asked once a connection, as soon as the controller is in
debug mode (at connect, or when the technician first enters it: idle mode ignores lines)."""

from __future__ import annotations

from enum import Enum, auto
from pathlib import Path
from typing import cast

from PySide6.QtCore import QObject, Qt, Signal, Slot
from PySide6.QtWidgets import QAbstractButton, QFileDialog, QMessageBox, QWidget

from app.device.controller_parameters import (
    ControllerParameters,
    UnusableControllerFile,
    read_firmware,
    read_parameters,
)
from app.device.events import JobFinished, JobKind, JobProgress, SessionState, StateChanged
from app.device.jobs import Job
from app.device.messages import Mode
from app.robot.params.document import ParamDocument, vendor_document
from app.robot.params.model import RobotParameters
from app.robot.params.usable import UnusableParameters, usable_parameters
from app.ui.context import StudioContext
from app.ui.language import message_language
from app.ui.robot_model import ParameterOrigin, ParameterSource
from app.widgets.background import BackgroundCall, Outcome


class ParameterChoice(Enum):
    MEND = auto()  # open the controller's file, errors and all, in the parameter form
    RETRY = auto()
    OPEN_FILE = auto()
    USE_EXAMPLE = auto()


def load_parameter_file(path: Path) -> tuple[ParamDocument, RobotParameters]:
    """For the worker thread: a Parameter.ini on disk and its typed values; OSError or UnusableParameters."""
    document = ParamDocument.load(path)
    return document, usable_parameters(document)


class ControllerParameterReader(QObject):
    """`status_changed` fires when reading starts, progresses or ends, and when the firmware line is known.
    `choice_dialog` is the open failure dialog (None when none is open): tests click its buttons."""

    status_changed = Signal()
    mend_requested = Signal(object)  # ParamDocument: the controller's file with errors, to open in the form

    def __init__(self, context: StudioContext, dialog_parent: QWidget) -> None:
        super().__init__(dialog_parent)
        self._context = context
        self._parent = dialog_parent
        self._state = context.session.state
        self._read_job: Job | None = None
        self._firmware_job: Job | None = None
        self._firmware_asked = False  # on this connection
        self.firmware: str | None = None
        # Whether the parameters in use were established for the present connection (read from it, or
        # chosen by the technician since it began): another controller's must not pass for this one's.
        self.confirmed = False
        self._reason = ""  # why the last read failed, to ask again
        self._broken: ParamDocument | None = None  # the controller's file, where that read found errors in it
        self.received = 0  # bytes of the file received so far, while reading
        self.choice_dialog: QMessageBox | None = None
        self._buttons: dict[object, ParameterChoice] = {}
        self._file = BackgroundCall("parameter-file", self)
        self._file.finished.connect(self._on_file_loaded)
        self._file_path: Path | None = None
        bridge = context.bridge
        bridge.state_changed.connect(self._on_state)
        bridge.job_finished.connect(self._on_job_finished)
        bridge.job_progress.connect(self._on_progress)
        bridge.mode_changed.connect(self._on_mode)

    @property
    def reading(self) -> bool:
        return self._read_job is not None

    @property
    def connected(self) -> bool:
        return self._state.is_open

    # --- reading from the controller -------------------------------------------------------------
    @Slot()
    def read(self) -> None:
        """Read the connected controller's parameter file (again); ignored while a read is under way."""
        if self._read_job is not None or not self._context.session.state.is_open:
            return
        self._close_choice()
        self.received = 0
        self._read_job = read_parameters(self._context.session)
        self.status_changed.emit()

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        previous, self._state = self._state, event.state
        if event.state is SessionState.ONLINE and previous is SessionState.CONNECTING:
            # A new connection may be another controller: its own file, and its own firmware.
            self.firmware = None
            self._firmware_asked = False
            self.confirmed = False
            self._read_job = None
            self.read()
        elif not event.state.is_open:
            self._read_job = self._firmware_job = None
            self.status_changed.emit()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        if mode is Mode.DEBUG and not self._firmware_asked:
            self._firmware_asked = True
            self._firmware_job = read_firmware(self._context.session)

    @Slot(object)
    def _on_progress(self, event: JobProgress) -> None:
        if self._read_job is not None and event.job_id == self._read_job.id:
            self.received = event.done
            self.status_changed.emit()

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if self._read_job is not None and event.job_id == self._read_job.id:
            job, self._read_job = self._read_job, None
            self.status_changed.emit()
            if event.ok:
                result: ControllerParameters = job.result(0)
                source = ParameterSource(ParameterOrigin.CONTROLLER, read_at=result.read_at)
                self.confirmed = True
                self._context.robot.set_parameters(result.parameters, source, result.document)
            elif event.kind is JobKind.READ_PARAMETERS and self._context.session.state.is_open:
                self.offer_choice(event.error.pick(message_language()), _broken_file(job))
        elif self._firmware_job is not None and event.job_id == self._firmware_job.id:
            job, self._firmware_job = self._firmware_job, None
            self.firmware = job.result(0) if event.ok else None
            self._firmware_asked = self.firmware is not None  # asked again the next time, where unanswered
            self.status_changed.emit()

    # --- the technician's choice -----------------------------------------------------------------
    def offer_choice(self, reason: str, broken: ParamDocument | None = None) -> None:
        """A question that leaves the window usable (bring the controller to idle, then Retry) and blocks
        nothing: the answer arrives in `apply_choice`. Esc does not answer it: Esc is the emergency stop."""
        self._close_choice()
        self._reason = reason
        self._broken = broken
        box = QMessageBox(QMessageBox.Icon.Warning, self.tr("Parameters not read"), "", parent=self._parent)
        box.setObjectName("parameter_choice")
        box.setWindowModality(Qt.WindowModality.NonModal)
        box.setText(
            self.tr("No usable parameter file: {reason}").format(reason=reason)
        )
        box.setInformativeText(
            self.tr(
                "Degrees, soft limits, kinematics and the emergency stop are computed from the parameter "
                "file. Retry, open this controller's Parameter.ini from disk, or go on with the vendor's "
                "example (not this controller's values)."
            )
        )
        role = QMessageBox.ButtonRole
        self._buttons = {
            box.addButton(self.tr("Retry"), role.AcceptRole): ParameterChoice.RETRY,
            box.addButton(self.tr("Open a file…"), role.ActionRole): ParameterChoice.OPEN_FILE,
            box.addButton(self.tr("Use the vendor's example"), role.ActionRole): ParameterChoice.USE_EXAMPLE,
        }
        if broken is not None:  # the controller holds a file with errors: mending it is the way out
            mend = box.addButton(self.tr("Mend it in the parameter form"), role.ActionRole)
            self._buttons[mend] = ParameterChoice.MEND
        retry = self.choice_button(ParameterChoice.RETRY)
        retry.setEnabled(self._context.session.state.is_open)
        box.setDefaultButton(retry)  # type: ignore[arg-type]
        # No escape button: Esc must never pick an option (with two action buttons Qt finds none).
        box.setEscapeButton(cast(QAbstractButton, None))
        box.buttonClicked.connect(self._on_choice_clicked)
        self.choice_dialog = box
        box.show()

    def choice_button(self, choice: ParameterChoice) -> QAbstractButton:
        """The dialog's button for `choice` (for tests and screenshots)."""
        return next(button for button, c in self._buttons.items() if c is choice)

    @Slot(object)
    def _on_choice_clicked(self, button: object) -> None:
        choice = self._buttons.get(button)
        self._close_choice()
        if choice is not None:
            self.apply_choice(choice)

    def _close_choice(self) -> None:
        box, self.choice_dialog = self.choice_dialog, None
        self._buttons = {}
        if box is not None:
            box.buttonClicked.disconnect(self._on_choice_clicked)
            box.close()
            box.deleteLater()

    def apply_choice(self, choice: ParameterChoice) -> None:
        match choice:
            case ParameterChoice.MEND:
                if self._broken is not None:
                    self.mend_requested.emit(self._broken)
            case ParameterChoice.RETRY:
                self.read()
            case ParameterChoice.OPEN_FILE:
                self.open_file()
            case ParameterChoice.USE_EXAMPLE:
                self.confirmed = True  # chosen for this connection, and named in amber all the same
                example = vendor_document()
                self._context.robot.set_parameters(example.parameters(), ParameterSource.example(), example)

    # --- a file from disk ------------------------------------------------------------------------
    def choose_file(self) -> Path | None:
        """Asks for a Parameter.ini; tests replace it on the instance."""
        path, _ = QFileDialog.getOpenFileName(
            self._parent,
            self.tr("Open a parameter file"),
            "",
            self.tr("Parameter files (*.ini *.INI);;All files (*)"),
        )
        return Path(path) if path else None

    @Slot()
    def open_file(self, path: Path | None = None) -> None:
        """Use a Parameter.ini from disk (read and checked on a worker thread)."""
        path = path if path is not None else self.choose_file()
        if path is None or self._file.busy:
            if path is None and self._context.session.state.is_open and not self.confirmed and self._reason:
                self.offer_choice(self._reason)  # still no usable file for this controller: ask again
            return
        self._file_path = path
        self._file.start(lambda: load_parameter_file(path))

    @Slot(object)
    def _on_file_loaded(self, outcome: Outcome) -> None:
        path = self._file_path
        assert path is not None
        error = outcome.error
        if error is None:
            self.confirmed = True
            document, parameters = outcome.value
            source = ParameterSource(ParameterOrigin.FILE, path)
            self._context.robot.set_parameters(parameters, source, document)
            return
        detail = error.text.pick(message_language()) if isinstance(error, UnusableParameters) else str(error)
        self.offer_choice(self.tr("{file}: {detail}").format(file=path.name, detail=detail))


def _broken_file(job: Job) -> ParamDocument | None:
    """The controller's file where the read failed on the file's own errors (not on the line or the mode)."""
    try:
        job.result(0)
    except UnusableControllerFile as exc:
        return exc.document
    except Exception:  # the read failed otherwise: there is no file to mend
        return None
    return None
