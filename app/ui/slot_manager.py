"""The slot manager: every controller slot with the name, size, hash and last read or write this PC knows
(SlotRecords), *Read all* to fill it from the controller, and a Drifted mark where the controller's copy
differs from what this PC wrote there."""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QProgressBar,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from app.device import conventions
from app.device.events import JobFinished, StateChanged
from app.device.file_transfer import read_slots
from app.device.protocol import Slot as ControllerSlot
from app.device.protocol import SlotKind
from app.device.slot_records import SlotAction, SlotRecord, SlotRecords, content_hash, short_hash
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.ui.slot_choice import ALL_SLOTS, slot_label

_DRIFT_COLOUR = QColor("#b26a00")


class SlotManagerPanel(QWidget):
    """`open_requested(slot)` and `upload_requested(slot)` ask the window to read a slot into a tab or to
    upload the current program there; `note_controller(slot, body)` tells it of a slot read elsewhere."""

    SLOT, NAME, SIZE, HASH, LAST, STATE = range(6)
    open_requested = Signal(object)  # Slot
    upload_requested = Signal(object)  # Slot

    def __init__(self, context: StudioContext, records: SlotRecords, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("slot_manager")
        self._context = context
        self.records = records
        self._controller: dict[ControllerSlot, bytes] = {}  # what the controller held when last read
        self.drifted: set[ControllerSlot] = set()
        self.follower = JobFollower(context.bridge, self)
        self.follower.progressed.connect(self._on_progress)
        self.follower.finished.connect(self._on_read_all)

        self.table = QTableWidget(len(ALL_SLOTS), 6, self)
        self.table.setObjectName("slot_table")
        self.table.setHorizontalHeaderLabels(
            [self.tr("Slot"), self.tr("Name"), self.tr("Size"), self.tr("Hash"), self.tr("Last from this PC"),
             self.tr("State")]
        )  # fmt: skip
        self.table.verticalHeader().hide()
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.table.setMinimumHeight(120)  # the dock scrolls the rest; never a taller window
        self.table.itemSelectionChanged.connect(self._refresh_buttons)
        self.table.itemDoubleClicked.connect(lambda _item: self.open_selected())

        self.read_all_button = QPushButton(self.tr("Read &all"), self)
        self.read_all_button.setObjectName("slot_read_all")
        self.read_all_button.setToolTip(self.tr("Read every slot from the controller (about half a minute)"))
        self.open_button = QPushButton(self.tr("&Open"), self)
        self.open_button.setObjectName("slot_open")
        self.open_button.setToolTip(self.tr("Read the selected slot into a new tab"))
        self.upload_button = QPushButton(self.tr("&Upload current here"), self)
        self.upload_button.setObjectName("slot_upload_here")
        self.upload_button.setToolTip(self.tr("Upload the program of the current tab to the selected slot"))
        self._tips = {b: b.toolTip() for b in (self.read_all_button, self.open_button, self.upload_button)}
        self.progress = QProgressBar(self)
        self.progress.setObjectName("slot_progress")
        self.progress.hide()
        self.status = QLabel(self)
        self.status.setObjectName("slot_status")
        self.status.setWordWrap(True)
        buttons = QHBoxLayout()
        for button in (self.read_all_button, self.open_button, self.upload_button):
            buttons.addWidget(button)
        buttons.addStretch(1)
        column = QVBoxLayout(self)
        column.setContentsMargins(4, 4, 4, 4)
        column.addLayout(buttons)
        column.addWidget(self.progress)
        column.addWidget(self.status)
        column.addWidget(self.table, 1)

        self.read_all_button.clicked.connect(self.read_all)
        self.open_button.clicked.connect(self.open_selected)
        self.upload_button.clicked.connect(self.upload_selected)
        context.bridge.state_changed.connect(self._on_state)
        for row, slot in enumerate(ALL_SLOTS):
            self.table.setItem(row, self.SLOT, QTableWidgetItem(slot_label(slot)))
        self.refresh()

    # --- the table ------------------------------------------------------------------------------
    def row_of(self, slot: ControllerSlot) -> int:
        return ALL_SLOTS.index(slot)

    def cell(self, slot: ControllerSlot, column: int) -> str:
        item = self.table.item(self.row_of(slot), column)
        return item.text() if item is not None else ""

    def selected_slot(self) -> ControllerSlot | None:
        rows = {index.row() for index in self.table.selectionModel().selectedRows()}
        return ALL_SLOTS[min(rows)] if rows else None

    def select(self, slot: ControllerSlot) -> None:
        self.table.selectRow(self.row_of(slot))

    @Slot()
    def refresh(self) -> None:
        """Every row again from the records and the controller's copies read in this session."""
        records = self.records.all()
        for row, slot in enumerate(ALL_SLOTS):
            self._fill(row, slot, records.get(slot))
        self._refresh_buttons()

    def _fill(self, row: int, slot: ControllerSlot, record: SlotRecord | None) -> None:
        body = self._controller.get(slot)
        name = record.name if record is not None and record.name else ""
        if body is not None:
            size, digest = f"{len(body):,}", short_hash(content_hash(body)) if body else ""
        elif record is not None:
            size, digest = f"{record.size:,}", record.short_hash
        else:
            size = digest = ""
        last = ""
        if record is not None:
            when = record.when.replace("T", " ")[:16]
            text = (
                self.tr("written {when}") if record.action is SlotAction.WRITTEN else self.tr("read {when}")
            )
            last = text.format(when=when)
        if slot in self.drifted:
            state = self.tr("Drifted")
        elif body is not None:
            state = self.tr("Empty") if not body else self.tr("As read")
        else:
            state = self.tr("Not read")
        values = [name, size, digest, last, state]
        for column, value in enumerate(values, start=self.NAME):
            item = QTableWidgetItem(value)
            if column == self.SIZE:
                item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            if slot in self.drifted:
                item.setForeground(_DRIFT_COLOUR)
                item.setToolTip(self._drift_tooltip(slot, record))
            self.table.setItem(row, column, item)

    def _drift_tooltip(self, slot: ControllerSlot, record: SlotRecord | None) -> str:
        body = self._controller.get(slot, b"")
        if record is None:
            return ""
        text = self.tr(
            "The controller's {slot} holds {size} bytes ({hash}); this PC wrote {written} bytes "
            "({written_hash}) there on {when}: changed since, by someone or something else."
        )
        return text.format(slot=slot, size=len(body), hash=short_hash(content_hash(body)),
                           written=record.size, written_hash=record.short_hash, when=record.when)  # fmt: skip

    def note_controller(self, slot: ControllerSlot, body: bytes) -> None:
        """The controller's copy of `slot` was read now (here or by an Open): compare, record, show."""
        self._controller[slot] = body
        record = self.records.get(slot)
        drift = record is not None and record.action is SlotAction.WRITTEN and self.records.drift(slot, body)
        if drift:
            # The record of what this PC wrote stays: the mark must not vanish with the next read.
            self.drifted.add(slot)
        else:
            self.drifted.discard(slot)
            if body:
                self.records.note_read(slot, body)
        self._fill(self.row_of(slot), slot, self.records.get(slot))

    def note_written(self, slot: ControllerSlot, body: bytes) -> None:
        """This PC wrote `body` to `slot` and verified it (the record is made by the writer)."""
        self._controller[slot] = body
        self.drifted.discard(slot)
        self._fill(self.row_of(slot), slot, self.records.get(slot))

    # --- actions --------------------------------------------------------------------------------
    @Slot()
    def read_all(self) -> None:
        if self.follower.running or not self._context.session.state.is_open:
            return
        job = read_slots(self._context.session, list(ALL_SLOTS), conventions.SLOT_READ_MAX_BYTES)
        self.follower.follow(job)
        self.progress.setRange(0, len(ALL_SLOTS))
        self.progress.setValue(0)
        self.progress.show()
        self.status.setText(self.tr("Reading every slot…"))
        self._refresh_buttons()

    @Slot()
    def open_selected(self) -> None:
        slot = self.selected_slot()
        if slot is not None and self._connected():
            self.open_requested.emit(slot)

    @Slot()
    def upload_selected(self) -> None:
        slot = self.selected_slot()
        if slot is not None and slot.kind is not SlotKind.PARAMETERS:
            self.upload_requested.emit(slot)

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        self.progress.setValue(progress.done)
        self.status.setText(self.tr("Reading every slot: {done} of {total}…").format(
            done=progress.done, total=progress.total))  # fmt: skip

    @Slot(object)
    def _on_read_all(self, event: JobFinished) -> None:
        self.progress.hide()
        job = self.follower.last_job
        if event.ok and job is not None:
            bodies: dict[ControllerSlot, bytes] = job.result(0)
            for slot, body in bodies.items():
                self.note_controller(slot, body)
            stored = sum(1 for body in bodies.values() if body)
            text = self.tr("Read {count} slots: {stored} hold a file, {drifted} drifted.")
            self.status.setText(text.format(count=len(bodies), stored=stored, drifted=len(self.drifted)))
        else:
            self.status.setText(self.tr("Reading the slots failed: {error}").format(
                error=event.error.pick(message_language())))  # fmt: skip
        self._refresh_buttons()

    @Slot(object)
    def _on_state(self, _event: StateChanged) -> None:
        self._refresh_buttons()

    def _connected(self) -> bool:
        return self._context.session.state.is_open

    def _refresh_buttons(self) -> None:
        connected, busy = self._connected(), self.follower.running
        slot = self.selected_slot()
        why = "" if connected else self.tr("Not connected: connect to a controller first.")
        self.read_all_button.setEnabled(connected and not busy)
        self.open_button.setEnabled(connected and slot is not None)
        self.upload_button.setEnabled(connected and slot is not None and slot.kind is not SlotKind.PARAMETERS)
        for button, tip in self._tips.items():
            button.setToolTip(why or tip)
