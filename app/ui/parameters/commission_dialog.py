"""Commissioning a parameter file to the controller, step by step: read the controller's file (kept as a
backup), the changes by key (risky ones first, each needing its own tick), upload, read back, apply in the
application; a failure says what the controller holds now and offers Retry and Restore previous. Restoring
a backup goes the same way, without a new backup."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime
from enum import Enum, auto
from pathlib import Path

from PySide6.QtCore import Qt, QUrl, Signal, Slot
from PySide6.QtGui import QDesktopServices
from PySide6.QtWidgets import (
    QDialog,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QListView,
    QListWidget,
    QListWidgetItem,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.device import conventions
from app.device.backup import Backup
from app.device.commissioning import (
    Commissioned,
    CommissionFailed,
    CommissionRefused,
    ControllerFileState,
    Prepared,
    commission,
    prepare_commissioning,
    restore_previous,
)
from app.device.events import JobFinished
from app.device.file_transfer import read_back
from app.device.jobs import Job
from app.device.messages import Mode
from app.device.protocol import Slot as ControllerSlot
from app.robot.params.document import ParamDocument
from app.robot.params.risk import RiskyChange, ordered_diff
from app.robot.params.validate import validate
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.ui.parameters.compare_dialog import Change, ChangesTable
from app.ui.robot_model import ParameterOrigin, ParameterSource

GREEN, RED = "color: #2e7d32;", "color: #c62828;"


@dataclass(frozen=True)
class CommissionTarget:
    """What is to be written to INI: a document (`backup` None: a backup of the controller's file is taken
    first), or the parameter file of `backup` (restoring it)."""

    document: ParamDocument
    title: str
    backup: Backup | None = None

    @property
    def restoring(self) -> bool:
        return self.backup is not None


def backup_target(backup: Backup, title: str) -> CommissionTarget | None:
    """The backup's parameter file as a target; None where the backup holds none."""
    body = backup.bodies.get(ControllerSlot.parameters())
    if not body:
        return None
    return CommissionTarget(ParamDocument.from_bytes(body, backup.encoding), title, backup)


class Phase(Enum):
    REFUSED = auto()  # not started: not connected, or the file has errors
    READING = auto()  # step 1: the controller's file (and the backup)
    REVIEW = auto()  # steps 2 and 3: the changes shown, the upload offered (first confirmation)
    CONFIRMING = auto()  # the second confirmation: a tick per risky change
    SAME = auto()  # the controller already holds this file: nothing to upload
    WRITING = auto()  # step 4: upload and read-back
    VERIFIED = auto()
    READ_FAILED = auto()
    WRITE_FAILED = auto()


class CommissionDialog(QDialog):
    """Non-modal (`show()`): starts reading at once where it may. `commissioned` after a verified upload,
    once the application uses the file. `phase`, `table`, `risk_checks` and the buttons are for tests."""

    commissioned = Signal(object)  # Commissioned

    def __init__(
        self,
        context: StudioContext,
        target: CommissionTarget,
        backup_parent: Path,
        firmware: Callable[[], str | None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("commission_dialog")
        self.setModal(False)
        self.resize(720, 520)  # the changes readable; fits 1366x768
        self._context = context
        self.target = target
        self._backup_parent = backup_parent
        self._firmware = firmware
        self.phase = Phase.REFUSED
        self.current: ParamDocument | None = None  # the controller's file as read in step 1
        self._current_bytes: bytes | None = None  # its bytes, to name what it holds after a failure
        self.backup: Backup | None = target.backup  # the backup taken in step 1 (or the one restored)
        self.changes: list[Change] = []
        self.result: Commissioned | None = None
        self.failure_state: ControllerFileState | None = None
        self.show_folder: Callable[[Path], object] = lambda path: QDesktopServices.openUrl(
            QUrl.fromLocalFile(str(path))
        )  # tests replace it
        self.follower = JobFollower(context.bridge, self)
        self.follower.progressed.connect(self._on_progress)
        self.follower.finished.connect(self._on_finished)

        self.step = QLabel(self)
        self.step.setObjectName("commission_step")
        self.step.setStyleSheet("font-weight: bold;")
        self.progress = QProgressBar(self)
        self.progress.setObjectName("commission_progress")
        self.status = QLabel(self)
        self.status.setObjectName("commission_status")
        self.status.setWordWrap(True)
        # A dialog does not grow with a wrapped label's text: room for the longest (a failure and its state).
        self.status.setMinimumHeight(self.status.fontMetrics().lineSpacing() * 3)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.backup_label = QLabel(self)
        self.backup_label.setObjectName("commission_backup")
        self.backup_label.setWordWrap(True)
        self.backup_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.open_backup_button = QPushButton(self.tr("Open the &folder"), self)
        self.open_backup_button.setObjectName("commission_open_backup")
        self.open_backup_button.clicked.connect(self.open_backup_folder)
        backup_row = QHBoxLayout()
        backup_row.addWidget(self.backup_label, 1)
        backup_row.addWidget(self.open_backup_button)
        self.table = ChangesTable(self)

        self.risk_box = QGroupBox(self.tr("Risky changes: tick each one to confirm that you mean it"), self)
        self.risk_box.setObjectName("commission_risks")
        # A list rather than check boxes: its items wrap a long consequence, and many of them scroll rather
        # than make the dialog taller.
        self.risk_list = QListWidget(self.risk_box)
        self.risk_list.setObjectName("commission_risk_list")
        self.risk_list.setWordWrap(True)
        self.risk_list.setResizeMode(QListView.ResizeMode.Adjust)
        self.risk_list.setMaximumHeight(self.fontMetrics().lineSpacing() * 7)
        self.risk_list.itemChanged.connect(self._refresh)
        QVBoxLayout(self.risk_box).addWidget(self.risk_list)
        self.risk_checks: list[QListWidgetItem] = []  # one a risky change, in the table's order

        self.upload_button = QPushButton(self.tr("&Upload to the controller"), self)
        self.upload_button.setObjectName("commission_upload")
        self.risky_button = QPushButton(self.tr("Upload &with these risky changes"), self)
        self.risky_button.setObjectName("commission_upload_risky")
        self.retry_button = QPushButton(self.tr("&Retry"), self)
        self.retry_button.setObjectName("commission_retry")
        self.restore_button = QPushButton(self.tr("Restore &previous"), self)
        self.restore_button.setObjectName("commission_restore")
        self.close_button = QPushButton(self.tr("C&lose"), self)
        self.close_button.setObjectName("commission_close")
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (
            self.upload_button,
            self.risky_button,
            self.retry_button,
            self.restore_button,
            self.close_button,
        ):
            button.setAutoDefault(False)
            buttons.addWidget(button)

        column = QVBoxLayout(self)
        column.addWidget(self.step)
        column.addWidget(self.progress)
        column.addWidget(self.status)
        column.addLayout(backup_row)
        column.addWidget(self.table, 1)
        column.addWidget(self.risk_box)
        column.addLayout(buttons)

        self.upload_button.clicked.connect(self.confirm_upload)
        self.risky_button.clicked.connect(self.upload_risky)
        self.retry_button.clicked.connect(self.retry)
        self.restore_button.clicked.connect(self.restore_previous)
        self.close_button.clicked.connect(self.reject)
        context.bridge.state_changed.connect(self._refresh)
        context.bridge.mode_changed.connect(self._refresh)
        self._begin()

    # --- what may happen now ------------------------------------------------------------------------
    def _blocker(self) -> str:
        """Why the controller cannot be read or written now; empty where it can."""
        session = self._context.session
        if not session.state.is_open:
            return self.tr("Not connected: connect to a controller first.")
        if session.mode in (Mode.RUN, Mode.HOMING):
            return self.tr("The controller is running a program or homing: file mode would stop it. Stop it "
                           "first (Idle).")  # fmt: skip
        return ""

    def _errors_text(self) -> str:
        errors = [finding for finding in validate(self.target.document) if finding.is_error]
        if not errors:
            return ""
        first = errors[0]
        text = self.tr("Errors in this file: {count} (marked on the form). Fix them before uploading; the "
                       "first, on line {line}: {message}")  # fmt: skip
        return text.format(count=len(errors), line=first.line, message=first.message.pick(message_language()))

    @property
    def risky(self) -> list[RiskyChange]:
        return [risk for _change, risk in self.changes if risk is not None]

    @Slot()
    def _refresh(self, *_args: object) -> None:
        phase, blocker = self.phase, self._blocker()
        restoring = self.target.restoring
        if restoring:
            self.setWindowTitle(self.tr("Restore the previous parameter file"))
        else:
            self.setWindowTitle(self.tr("Upload parameters to the controller"))
        self.upload_button.setVisible(phase is Phase.REVIEW)
        self.upload_button.setEnabled(not blocker)
        self.risky_button.setVisible(phase is Phase.CONFIRMING)
        ticked = all(item.checkState() is Qt.CheckState.Checked for item in self.risk_checks)
        self.risky_button.setEnabled(not blocker and ticked)
        self.risk_box.setVisible(phase is Phase.CONFIRMING)
        self.retry_button.setVisible(phase in (Phase.READ_FAILED, Phase.WRITE_FAILED))
        self.retry_button.setEnabled(not blocker)
        can_restore = (
            phase is Phase.WRITE_FAILED
            and not restoring
            and self.backup is not None
            and backup_target(self.backup, "") is not None
        )
        self.restore_button.setVisible(can_restore)
        self.restore_button.setEnabled(not blocker)
        for button in (self.upload_button, self.risky_button, self.retry_button, self.restore_button):
            button.setToolTip(blocker)
        self.close_button.setEnabled(not self.follower.running)
        self.table.setVisible(phase not in (Phase.REFUSED, Phase.READING, Phase.READ_FAILED, Phase.SAME))
        has_backup = self.backup is not None and phase is not Phase.REFUSED
        self.backup_label.setVisible(has_backup)
        self.open_backup_button.setVisible(has_backup)
        self.progress.setVisible(phase in (Phase.READING, Phase.WRITING, Phase.VERIFIED, Phase.WRITE_FAILED))

    def _set_phase(self, phase: Phase, step: str, status: str, style: str = "") -> None:
        self.phase = phase
        self.step.setText(step)
        self.status.setText(status)
        self.status.setStyleSheet(style)
        self._refresh()

    # --- step 1: reading the controller's file ------------------------------------------------------
    def _begin(self) -> None:
        # Refused for good where not connected or the file has errors; a program running is a moment's
        # matter (Retry once it is stopped).
        refusal = self._blocker() if not self._context.session.state.is_open else self._errors_text()
        if refusal:
            self._set_phase(Phase.REFUSED, self.tr("Not uploaded"), refusal, RED)
            return
        self._read()

    def _read(self) -> None:
        step = self.tr("Step 1 of 4: reading the controller's file")
        blocker = self._blocker()
        if blocker:
            self._set_phase(Phase.READ_FAILED, step, blocker, RED)
            return
        session = self._context.session
        self.current, self._current_bytes, self.changes = None, None, []
        self.result, self.failure_state = None, None
        if self.target.restoring:
            job = read_back(session, ControllerSlot.parameters(), conventions.PARAMETER_READ_MAX_BYTES)
            status = self.tr("Reading the controller's parameter file, to show what the restore changes…")
        else:
            self.backup = None
            try:
                job = prepare_commissioning(
                    session, self.target.document, self._backup_parent, self._firmware()
                )
            except CommissionRefused as exc:  # the file cannot be sent as it is: nothing to retry
                self._set_phase(
                    Phase.REFUSED, self.tr("Not uploaded"), exc.text.pick(message_language()), RED
                )
                return
            status = self.tr("Reading the controller's parameter file, kept as a backup before anything is "
                             "written…")  # fmt: skip
        self._start(job)
        self._show_backup()
        self._set_phase(Phase.READING, step, status)

    def _show_backup(self) -> None:
        backup = self.backup
        if backup is None:
            self.backup_label.clear()
        elif self.target.restoring:
            self.backup_label.setText(self.tr("Restoring the backup of {created}: {folder}").format(
                created=backup_time(backup.created), folder=backup.folder))  # fmt: skip
        else:
            self.backup_label.setText(self.tr("Backup kept: {folder}").format(folder=backup.folder))

    @Slot()
    def open_backup_folder(self) -> None:
        if self.backup is not None:
            self.show_folder(self.backup.folder)

    def _on_read(self, value: object) -> None:
        if isinstance(value, Prepared):
            self.current, self.backup, self.changes = value.current, value.backup, list(value.changes)
            self._current_bytes = value.backup.bodies.get(ControllerSlot.parameters())
        else:
            assert isinstance(value, bytes)
            self._current_bytes = value
            self.current = ParamDocument.from_bytes(value, self._context.session.encoding)
            self.changes = ordered_diff(self.current, self.target.document)
        self._show_backup()
        self.table.show_changes(self.changes, self.tr("Controller now"), self.target.title)
        step = self.tr("Step 2 of 4: what changes on the controller")
        if not self.changes and self.current.body_bytes() == self.target.document.body_bytes():
            self._set_phase(Phase.SAME, step, self.tr("The controller already holds this file: there is "
                                                      "nothing to upload."), GREEN)  # fmt: skip
            return
        risky = len(self.risky)
        if not self.changes:
            text = self.tr(
                "No value differs; only comments, spacing or order do. Upload the file all the same?"
            )
        elif risky:
            text = self.tr("Values that change: {count}; risky (marked, listed first): {risky}. Each risky "
                           "change needs its own confirmation after Upload.")  # fmt: skip
        else:
            text = self.tr("Values that change: {count}; none of them is risky.")
        self._set_phase(Phase.REVIEW, step, text.format(count=len(self.changes), risky=risky))

    # --- step 3: the confirmations ---------------------------------------------------------------------
    @Slot()
    def confirm_upload(self) -> None:
        """The first confirmation: uploads at once, or asks the second where risky changes exist."""
        if self.phase is not Phase.REVIEW or self._blocker():
            return
        if not self.risky:
            self._write()
            return
        self.risk_list.blockSignals(True)
        self.risk_list.clear()
        self.risk_checks = []
        lang = message_language()
        for risk in self.risky:
            item = QListWidgetItem(risk.consequence.pick(lang))  # it names the key, the change and its effect
            item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsUserCheckable)
            item.setCheckState(Qt.CheckState.Unchecked)
            self.risk_list.addItem(item)
            self.risk_checks.append(item)
        self.risk_list.blockSignals(False)
        self._set_phase(
            Phase.CONFIRMING,
            self.tr("Step 3 of 4: confirm the risky changes"),
            self.tr(
                "These changes can make the arm move in a way it did not before. Tick each one, then upload."
            ),
        )

    @Slot()
    def upload_risky(self) -> None:
        """The second confirmation: only with every risky change ticked."""
        if self.phase is Phase.CONFIRMING and self.risky_button.isEnabled():
            self._write()

    # --- step 4: upload and read-back ----------------------------------------------------------------
    def _write(self) -> None:
        if self._blocker():
            return
        session = self._context.session
        self.failure_state = None
        try:
            if self.target.backup is not None:
                job = restore_previous(session, self.target.backup, self._current_bytes)
            else:
                job = commission(session, self.target.document, self._current_bytes)
        except CommissionRefused as exc:
            self._set_phase(Phase.REFUSED, self.tr("Not uploaded"), exc.text.pick(message_language()), RED)
            return
        self._start(job)
        self._set_phase(
            Phase.WRITING,
            self.tr("Step 4 of 4: upload and read-back"),
            self.tr("Uploading to INI, then reading it back to compare byte for byte…"),
        )

    def _start(self, job: Job) -> None:
        self.progress.setRange(0, 0)  # busy until the first progress report
        self.progress.resetFormat()
        self.follower.follow(job)

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        self.progress.setRange(0, max(1, progress.total))
        self.progress.setValue(min(progress.done, progress.total))

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        job = self.follower.last_job
        assert job is not None
        self.progress.setRange(0, 1)
        self.progress.setValue(1 if event.ok else 0)
        error = event.error.pick(message_language())
        if self.phase is Phase.READING:
            if event.ok:
                self._on_read(job.result(0))
            else:
                text = self.tr("Reading the controller's parameter file failed: {error}. Nothing was "
                               "written.").format(error=error)  # fmt: skip
                self._set_phase(Phase.READ_FAILED, self.tr("Step 1 of 4: reading the controller's file"),
                                text, RED)  # fmt: skip
        elif self.phase is Phase.WRITING:
            if event.ok:
                self._on_written(job.result(0))
            else:
                failure = job.future.exception(0)
                state = (
                    failure.state if isinstance(failure, CommissionFailed) else ControllerFileState.UNKNOWN
                )
                self.failure_state = state
                text = f"{error[:1].upper()}{error[1:]}\n{self.state_text(state)}"
                self._set_phase(Phase.WRITE_FAILED, self.tr("Step 4 of 4: upload and read-back"), text, RED)

    def _on_written(self, result: Commissioned) -> None:
        self.result = result
        length = len(result.document.body_bytes())
        if self.target.restoring:
            text = self.tr("Verified: the controller holds the previous file again ({length} bytes, read "
                           "back identical).")  # fmt: skip
        else:
            text = self.tr(
                "Verified: the controller holds the new file ({length} bytes, read back identical)."
            )
        # The application moves by it from now on: the robot model, the jog guard, the checker's limits.
        source = ParameterSource(ParameterOrigin.CONTROLLER, read_at=result.read_at)
        self._context.robot.set_parameters(result.parameters, source, result.document)
        done = self.tr("Done: the robot model, the jog limits and the program checks use this file now")
        self._set_phase(Phase.VERIFIED, done, text.format(length=length), GREEN)
        self.commissioned.emit(result)

    def state_text(self, state: ControllerFileState) -> str:
        """What the controller holds after a failure, in words (the failure's message says it too, amid
        the reason: this line stands alone, under it)."""
        if self.target.restoring:
            previous = self.tr("What the controller holds now: the file it held before the restore.")
            new = self.tr("What the controller holds now: the backup's file.")
        else:
            previous = self.tr("What the controller holds now: its previous parameter file, unchanged.")
            new = self.tr("What the controller holds now: the new parameter file.")
        return {
            ControllerFileState.PREVIOUS: previous,
            ControllerFileState.NEW: new,
            ControllerFileState.OTHER: self.tr(
                "What the controller holds now: neither file, another one. Restore the previous file before "
                "moving the arm."
            ),
            ControllerFileState.UNKNOWN: self.tr(
                "What the controller holds now: not known. Once it is connected, retry, or restore the "
                "previous file, before moving the arm."
            ),
        }[state]

    # --- after a failure -----------------------------------------------------------------------------
    @Slot()
    def retry(self) -> None:
        if self.phase is Phase.READ_FAILED:
            self._read()
        elif self.phase is Phase.WRITE_FAILED:
            self._write()

    @Slot()
    def restore_previous(self) -> None:
        """Restore the backup taken in step 1, the same way: the controller's file read, the changes shown,
        confirmed, uploaded and verified."""
        if self.phase is not Phase.WRITE_FAILED or self.backup is None or self._blocker():
            return
        title = self.tr("Backup of {created}").format(created=backup_time(self.backup.created))
        target = backup_target(self.backup, title)
        if target is None:
            return
        self.target = target
        self._read()

    def reject(self) -> None:
        """Close, but not while a job runs (Esc is the emergency stop)."""
        if not self.follower.running:
            super().reject()


def backup_time(created: str) -> str:
    """A backup's ISO 8601 time as a technician reads it: `2026-12-18 07:37:03`, in this PC's time zone."""
    try:
        return datetime.fromisoformat(created).astimezone().strftime("%Y-%m-%d %H:%M:%S")
    except ValueError:
        return created  # a manifest written by hand: shown as it is
