"""The Slots menu's actions: upload the current program, read a slot into a tab, back up and restore; the
slot manager panel they share, and the records (`slots.json`) of what this PC wrote and read."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QObject, Slot
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QWidget

from app.device.events import StateChanged
from app.device.protocol import Slot as ControllerSlot
from app.device.protocol import SlotKind
from app.device.slot_records import SlotRecords
from app.editor.documents import DocumentTabs, ProgramDocument
from app.ui.backup_dialog import BackupDialog, RestoreDialog
from app.ui.context import StudioContext
from app.ui.read_slot import ReadSlotDialog, SlotRead, SlotReader
from app.ui.slot_choice import as_slot
from app.ui.slot_manager import SlotManagerPanel
from app.ui.upload_dialog import UploadDialog, Uploaded
from app.widgets.diff_view import decoded


class SlotActions(QObject):
    """`actions` in menu order; the dialogs open (non-modal) are kept as attributes, for tests and so that
    a second click brings the open one forward instead of a second upload."""

    def __init__(
        self,
        context: StudioContext,
        documents: DocumentTabs,
        records_path: Path,
        backups_folder: Path,
        firmware: Callable[[], str | None],  # the firmware line, for the backup manifest
        window: QWidget,
    ) -> None:
        super().__init__(window)
        self._context = context
        self._documents = documents
        self._window = window
        self._firmware = firmware
        self.backups_folder = backups_folder
        self.records = SlotRecords(records_path)
        self.manager = SlotManagerPanel(context, self.records)
        self.manager.open_requested.connect(self.read_into_tab)
        self.manager.upload_requested.connect(self.upload_to)
        self.reader = SlotReader(context, self)
        self.reader.done.connect(self._on_read)
        self.reader.failed.connect(self._on_read_failed)
        self.upload_dialog: UploadDialog | None = None
        self.read_dialog: ReadSlotDialog | None = None
        self.backup_dialog: BackupDialog | None = None
        self.restore_dialog: RestoreDialog | None = None

        self.upload_action = self._action(self.tr("&Upload current program…"), self.upload_current, "Ctrl+U")
        self.read_action = self._action(self.tr("&Read a slot into a tab…"), self.read_slot)
        self.backup_action = self._action(self.tr("&Back up controller…"), self.back_up)
        self.restore_action = self._action(self.tr("Re&store from backup…"), self.restore)
        self.actions = [self.upload_action, self.read_action, self.backup_action, self.restore_action]
        self._tips = {
            self.upload_action: self.tr(
                "Upload the program of the current tab to a controller slot (verified)"
            ),
            self.read_action: self.tr("Read a controller slot into a new tab"),
            self.backup_action: self.tr("Read the parameter file, oq and every slot into a backup folder"),
            self.restore_action: self.tr("Write chosen slots of a backup back to the controller"),
        }
        context.bridge.state_changed.connect(self._on_state)
        self._on_state(None)

    def _action(self, text: str, slot, shortcut: str | None = None) -> QAction:
        action = QAction(text, self)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        action.triggered.connect(slot)
        return action

    @Slot(object)
    def _on_state(self, _event: StateChanged | None) -> None:
        connected = self._context.session.state.is_open
        why = self.tr("Not connected: connect to a controller first")
        for action, tip in self._tips.items():
            action.setEnabled(connected)
            action.setToolTip(tip if connected else why)
            action.setStatusTip(tip if connected else why)

    # --- upload ---------------------------------------------------------------------------------
    @Slot()
    def upload_current(self, slot: ControllerSlot | None = None) -> UploadDialog | None:
        """The upload dialog for the current tab's program (to `slot`, else the one its header names)."""
        document = self._documents.current_document()
        if document is None:
            self._tell(self.tr("No program open to upload: open or write one first."))
            return None
        if self.upload_dialog is not None and self.upload_dialog.isVisible():
            self.upload_dialog.raise_()
            self.upload_dialog.activateWindow()
            return self.upload_dialog
        target = slot or as_slot(document.slot)
        if target is not None and target.kind is SlotKind.PARAMETERS:
            target = None  # the parameter file goes through its own form
        name = document.name or (document.path.stem if document.path is not None else "")
        if not name and target is not None:
            name = target.wire_name
        if self.upload_dialog is not None:
            self.upload_dialog.deleteLater()  # closed: detached from its editor, nothing more to show
        dialog = UploadDialog(self._context, document.editor, target, name, self._window)
        dialog.uploaded.connect(lambda done, doc=document: self._on_uploaded(done, doc))
        self.upload_dialog = dialog
        dialog.open()
        return dialog

    @Slot(object)
    def upload_to(self, slot: ControllerSlot) -> None:
        self.upload_current(slot)

    def _on_uploaded(self, done: Uploaded, document: ProgramDocument) -> None:
        self.records.note_written(done.slot, done.name, done.body, document.path)
        self.manager.note_written(done.slot, done.body)
        # The tab now holds that slot's program: the run monitor follows it when that slot runs, and the
        # next upload and the saved header name it. (The tab may have been closed meanwhile.)
        if document in self._documents.documents():
            document.set_slot(done.slot.wire_name.upper(), done.name)

    # --- read -----------------------------------------------------------------------------------
    @Slot()
    def read_slot(self) -> ReadSlotDialog:
        if self.read_dialog is None:
            self.read_dialog = ReadSlotDialog(self._context, self.reader, self._window)
        self.read_dialog.open()
        return self.read_dialog

    @Slot(object)
    def read_into_tab(self, slot: ControllerSlot) -> bool:
        """Read `slot` now; it opens in a new tab when it has come."""
        started = self.reader.read(slot)
        if started:
            self._tell(self.tr("Reading {slot}…").format(slot=slot))
        return started

    @Slot(object)
    def _on_read(self, read: SlotRead) -> None:
        text = decoded(read.body, self._context.session.encoding)
        title = self.tr("{slot} (controller)").format(slot=read.slot)
        self._documents.new_document(text, title=title, slot=read.slot.wire_name)
        self.manager.note_controller(read.slot, read.body)
        self._tell(self.tr("{slot} read: {length} bytes.").format(slot=read.slot, length=len(read.body)))

    @Slot(str)
    def _on_read_failed(self, reason: str) -> None:
        self._tell(self.tr("Reading the slot failed: {error}").format(error=reason))

    # --- backup and restore ---------------------------------------------------------------------
    @Slot()
    def back_up(self) -> BackupDialog:
        if self.backup_dialog is None:
            self.backup_dialog = BackupDialog(
                self._context, self.records, self.backups_folder, self._firmware, self._window
            )
        self.backup_dialog.open()
        return self.backup_dialog

    @Slot()
    def restore(self) -> RestoreDialog:
        if self.restore_dialog is None:
            self.restore_dialog = RestoreDialog(
                self._context, self.records, self.backups_folder, self._window
            )
            self.restore_dialog.restored.connect(self.manager.refresh)
        self.restore_dialog.open()
        return self.restore_dialog

    def _tell(self, text: str) -> None:
        status = getattr(self._window, "statusBar", None)
        if status is not None:
            status().showMessage(text, 10_000)
