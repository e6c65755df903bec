"""Upload the program of an editor tab to a slot: slot and name, the header's length, refusal while the
checker finds errors (with an override), progress with bytes/s and time left, cancel, and the read-back's
verdict with a diff where the controller holds other bytes."""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication, Qt, Signal, Slot
from PySide6.QtWidgets import (
    QCheckBox,
    QDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.device import protocol
from app.device.events import JobFinished
from app.device.file_transfer import VerifyFailed, upload
from app.device.jobs import JobCancelled
from app.device.messages import Mode
from app.device.protocol import Slot as ControllerSlot
from app.editor.program_editor import ProgramEditor
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.ui.slot_choice import UPLOAD_SLOTS, choose, chosen, slot_combo
from app.widgets.diff_view import DiffView, decoded


@dataclass(frozen=True, slots=True)
class Uploaded:
    """What a verified upload put in a slot: for the slot records."""

    slot: ControllerSlot
    name: str
    body: bytes


def rate_text(progress: TransferProgress) -> str:
    """`1,150 B/s, 4 s left` once known; empty before."""
    if progress.bytes_per_s is None or progress.seconds_left is None:
        return ""
    return QCoreApplication.translate("TransferRate", "{rate} B/s, {left} s left").format(
        rate=f"{progress.bytes_per_s:,.0f}", left=f"{progress.seconds_left:.0f}"
    )


class UploadDialog(QDialog):
    """Opened with `open()` (never `exec()`: the window goes on); `uploaded` after a verified upload.
    `confirmation` is the open question of the errors override (tests click its buttons)."""

    uploaded = Signal(object)  # Uploaded

    def __init__(
        self,
        context: StudioContext,
        editor: ProgramEditor,
        slot: ControllerSlot | None,
        name: str,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("upload_dialog")
        self.setWindowTitle(self.tr("Upload a program"))
        # At its natural ~300 px the header line wrapped and its form row cut it in half.
        self.setMinimumWidth(460)
        self._context = context
        self._editor: ProgramEditor | None = editor
        self._message_length = 0  # bytes of header and body: the progress of the sending phase
        self._body = b""
        self._started: tuple[ControllerSlot, str] | None = None
        self._problem_shown = False  # the status says why the upload cannot start (taken back once it can)
        self.confirmation: QMessageBox | None = None
        self.follower = JobFollower(context.bridge, self)
        self.follower.progressed.connect(self._on_progress)
        self.follower.finished.connect(self._on_finished)

        self.slot = slot_combo(UPLOAD_SLOTS, self, self.tr("Choose a slot…"))
        self.slot.setObjectName("upload_slot")
        choose(self.slot, slot)
        self.name = QLineEdit(name, self)
        self.name.setObjectName("upload_name")
        self.header = QLabel(self)
        self.header.setObjectName("upload_header")
        self.header.setWordWrap(True)
        form = QFormLayout()
        form.addRow(self.tr("Slot:"), self.slot)
        form.addRow(self.tr("Name:"), self.name)
        form.addRow(self.tr("Header:"), self.header)

        self.problems = QLabel(self)
        self.problems.setObjectName("upload_problems")
        self.problems.setWordWrap(True)
        self.override = QCheckBox(self.tr("Upload in spite of the errors"), self)
        self.override.setObjectName("upload_override")
        self.progress = QProgressBar(self)
        self.progress.setObjectName("upload_progress")
        self.progress.setRange(0, 1000)
        self.progress.setValue(0)
        self.rate = QLabel(self)
        self.rate.setObjectName("upload_rate")
        self.status = QLabel(self)
        self.status.setObjectName("upload_status")
        self.status.setWordWrap(True)
        # A dialog does not grow with a wrapped label's text: room for the longest verdict (a failed verify).
        self.status.setMinimumHeight(self.status.fontMetrics().lineSpacing() * 3)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.diff = DiffView(self)
        self.diff.setObjectName("upload_diff")
        self.diff.hide()

        self.start_button = QPushButton(self.tr("&Upload"), self)
        self.start_button.setObjectName("upload_start")
        self.start_button.setDefault(True)
        self.cancel_button = QPushButton(self.tr("&Cancel upload"), self)
        self.cancel_button.setObjectName("upload_cancel")
        self.close_button = QPushButton(self.tr("C&lose"), self)
        self.close_button.setObjectName("upload_close")
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (self.start_button, self.cancel_button, self.close_button):
            button.setAutoDefault(False)
            buttons.addWidget(button)

        column = QVBoxLayout(self)
        column.addLayout(form)
        column.addWidget(self.problems)
        column.addWidget(self.override)
        column.addWidget(self.progress)
        column.addWidget(self.rate)
        column.addWidget(self.status)
        column.addWidget(self.diff, 1)
        column.addLayout(buttons)

        self.start_button.clicked.connect(self.start)
        self.cancel_button.clicked.connect(self.cancel)
        self.close_button.clicked.connect(self.reject)
        self.slot.currentIndexChanged.connect(self._refresh)
        self.name.textChanged.connect(self._refresh)
        self.override.toggled.connect(self._refresh)
        editor.view.textChanged.connect(self._refresh)
        editor.findings_changed.connect(self._refresh)
        editor.destroyed.connect(self._on_editor_gone)
        context.bridge.state_changed.connect(self._refresh)
        context.bridge.mode_changed.connect(self._refresh)
        self.finished.connect(self._detach)
        if not editor.live_check.current:
            editor.live_check.check_now()  # the verdict of the text as it stands, not of an older one
        self._refresh()

    # --- what would be sent -------------------------------------------------------------------------
    def errors(self) -> int:
        """Errors the checker reports in the text (as of its latest check)."""
        editor = self._editor
        return 0 if editor is None else sum(1 for finding in editor.findings if finding.is_error)

    def _problem(self) -> str:
        """Why the upload cannot start now; empty where it can."""
        if not self._context.session.state.is_open:
            return self.tr("Not connected: connect to a controller first.")
        if self._context.session.mode in (Mode.RUN, Mode.HOMING):
            return self.tr("The controller is running a program or homing: an upload would stop it. Stop it "
                           "first (Idle).")  # fmt: skip
        if chosen(self.slot) is None:
            return self.tr("Choose the slot to write.")
        if not self.name.text().strip():
            return self.tr("The file needs a name: the controller stores it with the program.")
        if self._editor is None or not self._editor.live_check.current:
            return self.tr("Checking the program…")
        if self.errors() and not self.override.isChecked():
            return self.tr("Errors the checker reports: {count}. Fix them (see Problems), or tick the "
                           "override.").format(count=self.errors())  # fmt: skip
        return ""

    @Slot()
    def _detach(self, *_args: object) -> None:
        """Closed: this dialog no longer looks at the editor (the tab may close while it is kept)."""
        self._editor = None

    @Slot()
    def _on_editor_gone(self) -> None:
        """The tab was closed: there is nothing left to upload (one under way goes on, its text was taken)."""
        self._editor = None
        if not self.follower.running:
            self.close()

    @Slot()
    def _refresh(self, *_args: object) -> None:
        if self._editor is None:
            return
        running = self.follower.running
        slot = chosen(self.slot)
        encoding = self._context.session.encoding
        try:
            self._body = protocol.upload_body(self._editor.text(), encoding)
            cannot = ""
        except ValueError as exc:
            self._body = b""
            cannot = self.tr("This program cannot be sent: {reason}").format(reason=exc)
        name = self.name.text().strip()
        if cannot:
            self.header.setText(cannot)
        else:
            self.header.setText(self.tr("WR={slot}, {name}, {length} bytes ({encoding})").format(
                slot=slot.wire_name if slot is not None else "…", name=name or "…",
                length=len(self._body), encoding=encoding.upper()))  # fmt: skip
        errors = self.errors()
        self.problems.setText(
            self.tr("Errors the checker reports in this program: {count}.").format(count=errors) if errors
            else self.tr("The checker reports no errors.")
        )  # fmt: skip
        self.problems.setStyleSheet("color: #c62828;" if errors else "")
        self.override.setVisible(bool(errors) or self.override.isChecked())
        problem = cannot or self._problem()
        self.start_button.setEnabled(not running and not problem)
        self.start_button.setToolTip(problem)
        self.cancel_button.setEnabled(running)
        self.close_button.setEnabled(not running)
        for widget in (self.slot, self.name, self.override):
            widget.setEnabled(not running)
        if not running and not self._started:
            if problem:
                self.status.setText(problem)
            elif self._problem_shown:
                self.status.clear()  # the advice is followed: it must not stand beside an enabled Upload
            self._problem_shown = bool(problem)

    # --- the upload -------------------------------------------------------------------------------
    @Slot()
    def start(self) -> None:
        """Upload now, or first ask for the override's confirmation where the checker reports errors."""
        if not self.start_button.isEnabled():
            return
        errors = self.errors()
        if errors:
            self._confirm_override(errors)
        else:
            self._upload()

    def _confirm_override(self, errors: int) -> None:
        box = QMessageBox(QMessageBox.Icon.Warning, self.tr("Upload with errors?"), "", parent=self)
        box.setObjectName("upload_override_confirmation")
        box.setText(self.tr("Errors the checker reports in this program: {count}. The controller may stop "
                            "on them or move in a way you did not mean. Upload all the same?")
                    .format(count=errors))  # fmt: skip
        box.setStandardButtons(QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No)
        box.setDefaultButton(QMessageBox.StandardButton.No)
        box.finished.connect(self._on_confirmed)
        self.confirmation = box
        box.open()

    @Slot(int)
    def _on_confirmed(self, result: int) -> None:
        box, self.confirmation = self.confirmation, None
        if box is not None:
            box.deleteLater()
        if result == QMessageBox.StandardButton.Yes and self.start_button.isEnabled():
            self._upload()

    def _upload(self) -> None:
        slot = chosen(self.slot)
        if slot is None or self._editor is None:
            return
        name = self.name.text().strip()
        text = self._editor.text()
        session = self._context.session
        try:
            self._message_length = len(protocol.upload(slot, name, text, session.encoding))
            job = upload(session, slot, name, text)
        except ValueError as exc:
            self.status.setText(self.tr("This program cannot be sent: {reason}").format(reason=exc))
            return
        self._started = (slot, name)
        self.diff.hide()
        self.diff.clear()
        self.progress.setValue(0)
        self.rate.clear()
        self.status.setText(self.tr("Sending to {slot}…").format(slot=slot))
        self.follower.follow(job)
        self._refresh()

    @Slot()
    def cancel(self) -> None:
        if not self.follower.running or self._started is None:
            return
        self.follower.cancel()
        self.cancel_button.setEnabled(False)
        text = self.tr("Cancelling: the controller drops the incomplete file after its 2 s timeout, and "
                       "{slot} keeps what it held.")  # fmt: skip
        self.status.setText(text.format(slot=self._started[0]))

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        if self._started is None:
            return
        slot = self._started[0]
        self.progress.setValue(round(progress.fraction * 1000))
        self.progress.setFormat(f"{progress.done:,} / {progress.total:,} B")
        self.rate.setText(rate_text(progress))
        if self.cancel_button.isEnabled():  # not once a cancel was asked: its text stays
            sending = progress.total == self._message_length
            text = self.tr("Sending to {slot}…") if sending else self.tr("Verifying: reading {slot} back…")
            self.status.setText(text.format(slot=slot))

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        assert self._started is not None
        slot, name = self._started
        job_error = event.error.pick(message_language())
        self._started = None
        self.rate.clear()
        if event.ok:
            self.progress.setValue(1000)
            text = self.tr("Uploaded and verified: {slot} holds “{name}”, {length} bytes, the same as sent.")
            self.status.setText(text.format(slot=slot, name=name, length=len(self._body)))
            self.status.setStyleSheet("color: #2e7d32;")
            self.uploaded.emit(Uploaded(slot, name, self._body))
        else:
            self.status.setStyleSheet("color: #c62828;")
            failure = self._failure(event)
            if isinstance(failure, JobCancelled):
                self.status.setText(self.tr("Upload cancelled: {slot} keeps what it held before.")
                                    .format(slot=slot))  # fmt: skip
            elif isinstance(failure, VerifyFailed):
                text = self.tr("The controller's copy differs from the program ({error}): the diff shows "
                               "where. Upload again.")  # fmt: skip
                self.status.setText(text.format(error=job_error))
                encoding = self._context.session.encoding
                controller = self.tr("{slot} (controller)").format(slot=slot)
                sent, received = decoded(failure.sent, encoding), decoded(failure.back, encoding)
                self.diff.show_diff(sent, received, self.tr("sent"), controller)
                self.diff.show()
            else:
                self.status.setText(self.tr("Upload failed: {error}").format(error=job_error))
        self._refresh()

    def _failure(self, event: JobFinished) -> BaseException | None:
        """The exception the job ended with (it has ended: its future is done)."""
        job = self.follower.last_job
        if job is None or job.id != event.job_id or not job.future.done():
            return None
        return job.future.exception(0)

    def reject(self) -> None:
        """Close, but not while an upload runs (Cancel stops it; Esc is the emergency stop)."""
        if self.follower.running:
            return
        super().reject()
