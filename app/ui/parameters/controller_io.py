"""The parameter form's side of the controller: read its file, compare with it or with a file on disk,
commission a file to it and restore the previous one, each in a non-modal window of its own."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QObject, Qt, Signal, Slot
from PySide6.QtWidgets import (
    QDialog,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.device.backup import FOLDER_PREFIX, Backup, BackupError, load_backup
from app.device.controller_parameters import read_parameter_file
from app.device.events import JobFinished
from app.robot.params.document import ParamDocument
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.ui.parameters.commission_dialog import CommissionDialog, CommissionTarget, backup_target, backup_time
from app.ui.parameters.compare_dialog import CompareDialog
from app.widgets.background import BackgroundCall, Outcome

_BACKUP_NAME = re.compile(re.escape(FOLDER_PREFIX) + r"(\d{8}-\d{6})(?:-(\d+))?$")


def newest_backup_folder(parent: Path) -> Path | None:
    """The newest `backup-YYYYmmdd-HHMMSS[-n]` folder in `parent` (by its name's time, then n); None where
    there is none."""
    try:
        folders = [p for p in parent.iterdir() if p.is_dir()]
    except OSError:
        return None
    stamped = []
    for folder in folders:
        match = _BACKUP_NAME.match(folder.name)
        if match:
            stamped.append(((match.group(1), int(match.group(2) or 1)), folder))
    return max(stamped)[1] if stamped else None


class ReadBox(QDialog):
    """A small non-modal window while the controller's parameter file is read: bytes received, Cancel;
    a failure stays in it, in the window's language, until closed."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("parameter_read_box")
        self.setWindowTitle(self.tr("Read the controller's parameters"))
        self.setModal(False)
        self.setMinimumWidth(380)
        self.status = QLabel(self.tr("Reading the controller's parameter file…"), self)
        self.status.setObjectName("parameter_read_status")
        self.status.setWordWrap(True)
        self.status.setMinimumHeight(self.status.fontMetrics().lineSpacing() * 3)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.progress = QProgressBar(self)
        self.progress.setRange(0, 0)
        self.cancel_button = QPushButton(self.tr("&Cancel"), self)
        self.close_button = QPushButton(self.tr("C&lose"), self)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (self.cancel_button, self.close_button):
            button.setAutoDefault(False)
            buttons.addWidget(button)
        column = QVBoxLayout(self)
        column.addWidget(self.status)
        column.addWidget(self.progress)
        column.addLayout(buttons)
        self.close_button.clicked.connect(self.reject)
        self.running = True
        self._show_buttons()

    def _show_buttons(self) -> None:
        self.cancel_button.setVisible(self.running)
        self.close_button.setVisible(not self.running)

    def show_received(self, done: int) -> None:
        self.status.setText(
            self.tr("Reading the controller's parameter file… {count} bytes").format(count=done)
        )

    def show_failure(self, text: str) -> None:
        self.running = False
        self.progress.setRange(0, 1)
        self.progress.setValue(0)
        self.status.setText(text)
        self.status.setStyleSheet("color: #c62828;")
        self._show_buttons()

    def reject(self) -> None:
        if not self.running:  # Cancel stops the read; Esc is the emergency stop
            super().reject()


class ParameterControllerIO(QObject):
    """`commissioned(Commissioned)` after a verified upload or restore (the robot model already uses it).
    The windows open now are `dialog` (commissioning), `compare_dialog`, `read_box` and `message`."""

    commissioned = Signal(object)  # app.device.commissioning.Commissioned

    def __init__(
        self,
        context: StudioContext,
        parent: QWidget,
        firmware: Callable[[], str | None],
        backup_parent: Path,
    ) -> None:
        super().__init__(parent)
        self._context = context
        self._parent = parent
        self._firmware = firmware
        self.backup_parent = backup_parent
        self.dialog: CommissionDialog | None = None
        self.compare_dialog: CompareDialog | None = None
        self.read_box: ReadBox | None = None
        self.message: QMessageBox | None = None
        self._on_read: Callable[[ParamDocument], None] | None = None
        self.reader = JobFollower(context.bridge, self)
        self.reader.progressed.connect(self._on_read_progress)
        self.reader.finished.connect(self._on_read_finished)
        self._file = BackgroundCall("parameter-compare", self)
        self._file.finished.connect(self._on_file_loaded)
        self._file_compare: tuple[ParamDocument, str, Path] | None = None

    # --- reading -------------------------------------------------------------------------------------
    def read(self, on_read: Callable[[ParamDocument], None]) -> None:
        """Read the controller's parameter file (twice, compared) and hand it to `on_read`, whatever it holds
        (a file with errors opens to be mended; the robot model keeps what it uses); ignored while a read is
        under way."""
        if self.reader.running:
            return
        box = self._new_read_box()
        if not self._context.session.state.is_open:
            box.show_failure(self.tr("Not connected: connect to a controller first."))
            return
        self._on_read = on_read
        self.reader.follow(read_parameter_file(self._context.session))
        box.cancel_button.clicked.connect(self.reader.cancel)

    def _new_read_box(self) -> ReadBox:
        if self.read_box is not None:
            self.read_box.close()
            self.read_box.deleteLater()
        self.read_box = ReadBox(self._parent)
        self.read_box.show()
        return self.read_box

    @Slot(object)
    def _on_read_progress(self, progress: TransferProgress) -> None:
        if self.read_box is not None:
            self.read_box.show_received(progress.done)

    @Slot(object)
    def _on_read_finished(self, event: JobFinished) -> None:
        on_read, self._on_read = self._on_read, None
        box = self.read_box
        job = self.reader.last_job
        if not event.ok or job is None:
            if box is not None:
                text = self.tr("Reading the controller's parameter file failed: {error}")
                box.show_failure(text.format(error=event.error.pick(message_language())))
            return
        if box is not None:
            box.running = False
            box.close()
        document: ParamDocument = job.result(0)
        if on_read is not None:
            on_read(document)

    # --- comparing -----------------------------------------------------------------------------------
    def compare_with_controller(self, doc: ParamDocument, title: str) -> None:
        """Read the controller's file, then show what differs from it to `doc`."""
        self.read(lambda controller: self._show_compare(self.tr("Controller"), controller, title, doc))

    def choose_file(self) -> Path | None:
        """Asks for a Parameter.ini to compare with; tests replace it on the instance."""
        path, _ = QFileDialog.getOpenFileName(
            self._parent,
            self.tr("Compare with a parameter file"),
            "",
            self.tr("Parameter files (*.ini *.INI);;All files (*)"),
        )
        return Path(path) if path else None

    def compare_with_file(self, doc: ParamDocument, title: str, path: Path | None = None) -> None:
        """Show what differs from the file at `path` (asked where None) to `doc`; read on a worker."""
        path = path if path is not None else self.choose_file()
        if path is None or self._file.busy:
            return
        self._file_compare = (doc, title, path)
        self._file.start(lambda: ParamDocument.load(path))

    @Slot(object)
    def _on_file_loaded(self, outcome: Outcome) -> None:
        assert self._file_compare is not None
        doc, title, path = self._file_compare
        self._file_compare = None
        if outcome.error is not None:
            self._show_message(
                self.tr("{file} cannot be read: {error}").format(file=path, error=outcome.error)
            )
            return
        self._show_compare(path.name, outcome.value, title, doc)

    def _show_compare(
        self, left_title: str, left: ParamDocument, right_title: str, right: ParamDocument
    ) -> None:
        if self.compare_dialog is not None:
            self.compare_dialog.close()
            self.compare_dialog.deleteLater()
        self.compare_dialog = CompareDialog(left_title, left, right_title, right, self._parent)
        self.compare_dialog.show()

    # --- commissioning -------------------------------------------------------------------------------
    def commission(self, doc: ParamDocument, title: str) -> None:
        """Open the commissioning of `doc` (a copy: the tab may be edited meanwhile)."""
        copy = ParamDocument.from_bytes(doc.to_bytes(), doc.encoding)
        self._open(CommissionTarget(copy, title))

    def restore_previous(self) -> None:
        """Restore the newest backup of the parameter file, the same way as a commissioning."""
        folder = newest_backup_folder(self.backup_parent)
        if folder is None:
            text = self.tr("There is no backup of the controller's parameter file yet in {folder}: one is "
                           "kept each time a file is uploaded from the parameter form.")  # fmt: skip
            self._show_message(text.format(folder=self.backup_parent))
            return
        try:
            backup: Backup = load_backup(folder)
        except BackupError as exc:
            text = self.tr("The newest backup cannot be used: {error}")
            self._show_message(text.format(error=exc.text.pick(message_language())))
            return
        title = self.tr("Backup of {created}").format(created=backup_time(backup.created))
        target = backup_target(backup, title)
        if target is None:
            self._show_message(self.tr("The newest backup, {folder}, holds no parameter file.").format(
                folder=folder))  # fmt: skip
            return
        self._open(target)

    def _open(self, target: CommissionTarget) -> None:
        if self.dialog is not None:
            if self.dialog.follower.running:  # one commissioning at a time: the one under way comes forward
                self.dialog.raise_()
                self.dialog.activateWindow()
                return
            self.dialog.close()
            self.dialog.deleteLater()
        self.dialog = CommissionDialog(
            self._context, target, self.backup_parent, self._firmware, self._parent
        )
        self.dialog.commissioned.connect(self.commissioned)
        self.dialog.show()

    def _show_message(self, text: str) -> None:
        if self.message is not None:
            self.message.close()
            self.message.deleteLater()
        box = QMessageBox(QMessageBox.Icon.Information, self.tr("Parameters"), text, parent=self._parent)
        box.setObjectName("parameter_io_message")
        box.setWindowModality(Qt.WindowModality.NonModal)
        self.message = box
        box.show()
