"""Back up a controller into a folder, and restore chosen slots from one: per slot what would change (a
diff against what the controller holds now), only the ticked ones written, each verified."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtWidgets import (
    QDialog,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QListWidget,
    QListWidgetItem,
    QProgressBar,
    QPushButton,
    QSplitter,
    QVBoxLayout,
    QWidget,
)

from app.device import conventions
from app.device.backup import Backup, BackupError, RestoreItem, backup, load_backup, restore, restore_plan
from app.device.events import JobFinished
from app.device.file_transfer import read_slots
from app.device.protocol import Slot as ControllerSlot
from app.device.slot_records import SlotRecords
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.widgets.diff_view import DiffView, decoded


def _folder_row(dialog: QDialog, edit: QLineEdit, choose: Callable[[], None]) -> QHBoxLayout:
    row = QHBoxLayout()
    row.addWidget(QLabel(dialog.tr("Folder:"), dialog))
    row.addWidget(edit, 1)
    browse = QPushButton(dialog.tr("Choose…"), dialog)
    browse.clicked.connect(choose)
    row.addWidget(browse)
    return row


def _room_for_lines(label: QLabel, lines: int) -> None:
    """A wrapped message with the height of `lines` lines kept for it: a dialog does not grow when a wrapped
    label's text does, so the verdict of a backup (a long folder path) was cut after its first line."""
    label.setWordWrap(True)
    label.setMinimumHeight(label.fontMetrics().lineSpacing() * lines)


class BackupDialog(QDialog):
    """Opened with `open()`; *Back up* reads INI, oq and every slot into a new timestamped folder under the
    chosen one. `last_backup` is the Backup made last."""

    def __init__(
        self,
        context: StudioContext,
        records: SlotRecords,
        folder: Path,
        firmware: Callable[[], str | None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("backup_dialog")
        self.setWindowTitle(self.tr("Back up the controller"))
        self.setMinimumWidth(460)  # the folder's path and the verdict readable, not cut at ~280 px
        self._context = context
        self._records = records
        self._firmware = firmware
        self.last_backup: Backup | None = None
        self.follower = JobFollower(context.bridge, self)
        self.follower.progressed.connect(self._on_progress)
        self.follower.finished.connect(self._on_finished)
        self.folder = QLineEdit(str(folder), self)
        self.folder.setObjectName("backup_folder")
        self.progress = QProgressBar(self)
        self.progress.setObjectName("backup_progress")
        self.status = QLabel(
            self.tr("Reads the parameter file, oq and T_0 … T_120 (about half a minute)."), self
        )
        self.status.setObjectName("backup_status")
        _room_for_lines(self.status, 3)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.start_button = QPushButton(self.tr("&Back up"), self)
        self.start_button.setObjectName("backup_start")
        self.cancel_button = QPushButton(self.tr("&Cancel"), self)
        self.cancel_button.setObjectName("backup_cancel")
        self.close_button = QPushButton(self.tr("C&lose"), self)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (self.start_button, self.cancel_button, self.close_button):
            button.setAutoDefault(False)
            buttons.addWidget(button)
        column = QVBoxLayout(self)
        column.addLayout(_folder_row(self, self.folder, self.choose_folder))
        column.addWidget(self.progress)
        column.addWidget(self.status)
        column.addLayout(buttons)
        self.start_button.clicked.connect(self.start)
        self.cancel_button.clicked.connect(self.follower.cancel)
        self.close_button.clicked.connect(self.reject)
        context.bridge.state_changed.connect(self._refresh)
        self._refresh()

    @Slot()
    def choose_folder(self) -> None:
        path = QFileDialog.getExistingDirectory(self, self.tr("Folder for backups"), self.folder.text())
        if path:
            self.folder.setText(path)

    @Slot()
    def _refresh(self, *_args: object) -> None:
        connected, running = self._context.session.state.is_open, self.follower.running
        self.start_button.setEnabled(connected and not running)
        self.start_button.setToolTip(
            "" if connected else self.tr("Not connected: connect to a controller first.")
        )
        self.cancel_button.setEnabled(running)
        self.close_button.setEnabled(not running)

    @Slot()
    def start(self) -> None:
        if not self.start_button.isEnabled():
            return
        folder = Path(self.folder.text().strip())
        job = backup(self._context.session, folder, self._firmware(), self._records)
        self.follower.follow(job)
        self.progress.setValue(0)
        self.status.setText(self.tr("Reading the controller…"))
        self._refresh()

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        self.progress.setRange(0, max(1, progress.total))
        self.progress.setValue(progress.done)
        self.status.setText(self.tr("Reading slot {done} of {total}…").format(
            done=min(progress.done + 1, progress.total), total=progress.total))  # fmt: skip

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        job = self.follower.last_job
        if event.ok and job is not None:
            made: Backup = job.result(0)
            self.last_backup = made
            self.progress.setValue(self.progress.maximum())
            text = self.tr("Backup written to {folder}: {count} slots holding a file, in {seconds:.0f} s.")
            self.status.setText(
                text.format(folder=made.folder, count=len(made.stored), seconds=made.seconds or 0)
            )
        else:
            self.status.setText(self.tr("The backup failed: {error}").format(
                error=event.error.pick(message_language())))  # fmt: skip
        self._refresh()

    def reject(self) -> None:
        if not self.follower.running:  # Cancel stops a backup; Esc is the emergency stop
            super().reject()


class RestoreDialog(QDialog):
    """Opened with `open()`: *Load* a backup folder, which reads the controller's copies of its slots and
    lists them, changed ones ticked; the selected one's diff below; *Restore ticked* writes only those."""

    restored = Signal()

    def __init__(
        self, context: StudioContext, records: SlotRecords, folder: Path, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.setObjectName("restore_dialog")
        self.setWindowTitle(self.tr("Restore from a backup"))
        self.resize(760, 520)
        self._context = context
        self._records = records
        self.backup: Backup | None = None
        self.plan: list[RestoreItem] = []
        self._reading = False  # the follower follows the read of the controller's copies, else the restore
        self.follower = JobFollower(context.bridge, self)
        self.follower.progressed.connect(self._on_progress)
        self.follower.finished.connect(self._on_finished)
        self.folder = QLineEdit(str(folder), self)
        self.folder.setObjectName("restore_folder")
        self.load_button = QPushButton(self.tr("&Load and compare"), self)
        self.load_button.setObjectName("restore_load")
        self.slots = QListWidget(self)
        self.slots.setObjectName("restore_slots")
        self.diff = DiffView(self)
        self.diff.setObjectName("restore_diff")
        split = QSplitter(Qt.Orientation.Horizontal, self)
        split.addWidget(self.slots)
        split.addWidget(self.diff)
        split.setStretchFactor(1, 2)
        self.progress = QProgressBar(self)
        self.status = QLabel(self)
        self.status.setObjectName("restore_status")
        _room_for_lines(self.status, 3)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.restore_button = QPushButton(self.tr("&Restore ticked"), self)
        self.restore_button.setObjectName("restore_start")
        self.close_button = QPushButton(self.tr("C&lose"), self)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (self.load_button, self.restore_button, self.close_button):
            button.setAutoDefault(False)
            buttons.addWidget(button)
        column = QVBoxLayout(self)
        column.addLayout(_folder_row(self, self.folder, self.choose_folder))
        column.addWidget(split, 1)
        column.addWidget(self.progress)
        column.addWidget(self.status)
        column.addLayout(buttons)
        self.load_button.clicked.connect(self.load)
        self.restore_button.clicked.connect(self.start)
        self.close_button.clicked.connect(self.reject)
        self.slots.currentRowChanged.connect(self._show_diff)
        self.slots.itemChanged.connect(self._refresh)
        context.bridge.state_changed.connect(self._refresh)
        self._refresh()

    @Slot()
    def choose_folder(self) -> None:
        path = QFileDialog.getExistingDirectory(self, self.tr("A backup folder"), self.folder.text())
        if path:
            self.folder.setText(path)

    def ticked(self) -> list[ControllerSlot]:
        return [
            self.plan[row].slot
            for row in range(self.slots.count())
            if self.slots.item(row).checkState() is Qt.CheckState.Checked
        ]

    def item_of(self, slot: ControllerSlot) -> QListWidgetItem:
        return self.slots.item(next(i for i, item in enumerate(self.plan) if item.slot == slot))

    @Slot()
    def _refresh(self, *_args: object) -> None:
        connected, running = self._context.session.state.is_open, self.follower.running
        self.load_button.setEnabled(connected and not running)
        self.restore_button.setEnabled(connected and not running and bool(self.plan) and bool(self.ticked()))
        self.close_button.setEnabled(not running)
        why = "" if connected else self.tr("Not connected: connect to a controller first.")
        self.load_button.setToolTip(why)
        self.restore_button.setToolTip(why)

    @Slot()
    def load(self) -> None:
        """Load the folder's backup, then read the controller's copies of its slots to compare."""
        try:
            self.backup = load_backup(Path(self.folder.text().strip()))
        except BackupError as exc:
            self.backup = None
            self.status.setText(
                self.tr("Not a usable backup: {error}").format(error=exc.text.pick(message_language()))
            )
            return
        self.plan = []
        self.slots.clear()
        self.diff.clear()
        stored = [entry.slot for entry in self.backup.stored]
        self._reading = True
        job = read_slots(self._context.session, stored, conventions.SLOT_READ_MAX_BYTES)
        self.follower.follow(job)
        self.status.setText(
            self.tr("Reading the controller's copies of {count} slots…").format(count=len(stored))
        )
        self._refresh()

    @Slot()
    def start(self) -> None:
        slots = self.ticked()
        if self.backup is None or not slots or not self.restore_button.isEnabled():
            return
        self._reading = False
        self.follower.follow(restore(self._context.session, self.backup, slots, self._records))
        self.status.setText(self.tr("Writing {count} slots…").format(count=len(slots)))
        self._refresh()

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        self.progress.setRange(0, max(1, progress.total))
        self.progress.setValue(progress.done)

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        job = self.follower.last_job
        error = event.error.pick(message_language())
        if self._reading:
            if event.ok and job is not None and self.backup is not None:
                self._show_plan(restore_plan(self.backup, job.result(0), self._context.session.encoding))
            else:
                self.status.setText(self.tr("Reading the controller failed: {error}").format(error=error))
        elif event.ok and job is not None:
            written = job.result(0).written
            for slot in written:
                self._mark_restored(slot)
            self.status.setText(self.tr("Restored and verified: {slots}.").format(
                slots=", ".join(map(str, written))))  # fmt: skip
            self.restored.emit()
        else:
            self.status.setText(self.tr("The restore failed: {error}").format(error=error))
            self.restored.emit()  # what was written before the failure is recorded too
        self.progress.setValue(self.progress.maximum())
        self._refresh()

    def _show_plan(self, plan: list[RestoreItem]) -> None:
        self.plan = plan
        self.slots.blockSignals(True)
        for item in plan:
            entry = QListWidgetItem(self._item_text(item, item.changed))
            entry.setFlags(entry.flags() | Qt.ItemFlag.ItemIsUserCheckable)
            entry.setCheckState(Qt.CheckState.Checked if item.changed else Qt.CheckState.Unchecked)
            self.slots.addItem(entry)
        self.slots.blockSignals(False)
        changed = sum(1 for item in plan if item.changed)
        text = self.tr(
            "{changed} of {count} slots differ from the backup; the changed ones are ticked. "
            "Tick what to restore."
        )
        self.status.setText(text.format(changed=changed, count=len(plan)))
        if plan:
            self.slots.setCurrentRow(0)

    def _item_text(self, item: RestoreItem, changed: bool) -> str:
        state = self.tr("changed") if changed else self.tr("unchanged")
        name = f" “{item.name}”" if item.name else ""
        return f"{item.slot}{name}: {state}"

    def _mark_restored(self, slot: ControllerSlot) -> None:
        index = next(i for i, item in enumerate(self.plan) if item.slot == slot)
        item = self.plan[index]
        row = self.slots.item(index)
        row.setText(self._item_text(item, False) + " " + self.tr("(restored)"))
        row.setCheckState(Qt.CheckState.Unchecked)

    @Slot(int)
    def _show_diff(self, row: int) -> None:
        if not 0 <= row < len(self.plan) or self.backup is None:
            self.diff.clear()
            return
        item = self.plan[row]
        encoding = self._context.session.encoding
        theirs = decoded(item.controller_bytes or b"", encoding)
        ours = decoded(item.backup_bytes, encoding)
        self.diff.show_diff(theirs, ours, self.tr("{slot} (controller)").format(slot=item.slot),
                            self.tr("{slot} (backup)").format(slot=item.slot))  # fmt: skip

    def reject(self) -> None:
        if not self.follower.running:
            super().reject()
