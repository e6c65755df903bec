"""Read a controller slot back: the job (`SlotReader`), and the small dialog that picks the slot."""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import QObject, Signal, Slot
from PySide6.QtWidgets import (
    QDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.device import conventions
from app.device.events import JobFinished
from app.device.file_transfer import read_back
from app.device.protocol import Slot as ControllerSlot
from app.ui.context import StudioContext
from app.ui.job_follower import JobFollower, TransferProgress
from app.ui.language import message_language
from app.ui.slot_choice import ALL_SLOTS, choose, chosen, slot_combo


@dataclass(frozen=True, slots=True)
class SlotRead:
    slot: ControllerSlot
    body: bytes


class SlotReader(QObject):
    """`read(slot)` runs a read-back job; `done` carries what the slot holds, `failed` why not (one read
    at a time: `busy`)."""

    done = Signal(object)  # SlotRead
    failed = Signal(str)
    progressed = Signal(object)  # TransferProgress

    def __init__(self, context: StudioContext, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._slot: ControllerSlot | None = None
        self.follower = JobFollower(context.bridge, self)
        self.follower.finished.connect(self._on_finished)
        self.follower.progressed.connect(self.progressed)

    @property
    def busy(self) -> bool:
        return self.follower.running

    def read(self, slot: ControllerSlot) -> bool:
        """Start reading `slot`; False where a read runs already or there is no connection."""
        if self.busy or not self._context.session.state.is_open:
            return False
        self._slot = slot
        self.follower.follow(read_back(self._context.session, slot, conventions.SLOT_READ_MAX_BYTES))
        return True

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        job, slot = self.follower.last_job, self._slot
        if event.ok and job is not None and slot is not None:
            self.done.emit(SlotRead(slot, job.result(0)))
        else:
            self.failed.emit(event.error.pick(message_language()))


class ReadSlotDialog(QDialog):
    """Pick a slot, read it; on success the dialog closes and `reader.done` has carried the bytes."""

    def __init__(self, context: StudioContext, reader: SlotReader, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("read_slot_dialog")
        self.setWindowTitle(self.tr("Read a slot"))
        self._context = context
        self.reader = reader
        self.slot = slot_combo(ALL_SLOTS, self, self.tr("Choose a slot…"))
        self.slot.setObjectName("read_slot")
        choose(self.slot, ControllerSlot.run(0))
        self.progress = QProgressBar(self)
        self.progress.setRange(0, 1000)
        self.status = QLabel(self)
        self.status.setObjectName("read_status")
        self.status.setWordWrap(True)
        self.read_button = QPushButton(self.tr("&Read into a new tab"), self)
        self.read_button.setObjectName("read_start")
        self.read_button.setDefault(True)
        close = QPushButton(self.tr("C&lose"), self)
        close.clicked.connect(self.reject)
        form = QFormLayout()
        form.addRow(self.tr("Slot:"), self.slot)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.read_button)
        buttons.addWidget(close)
        column = QVBoxLayout(self)
        column.addLayout(form)
        column.addWidget(self.progress)
        column.addWidget(self.status)
        column.addLayout(buttons)
        self.read_button.clicked.connect(self.start)
        reader.done.connect(self._on_done)
        reader.failed.connect(self._on_failed)
        reader.progressed.connect(self._on_progress)

    @Slot()
    def start(self) -> None:
        slot = chosen(self.slot)
        if slot is None:
            self.status.setText(self.tr("Choose the slot to read."))
            return
        if not self.reader.read(slot):
            self.status.setText(self.tr("Not connected, or a read is under way."))
            return
        self.read_button.setEnabled(False)
        self.status.setText(self.tr("Reading {slot}…").format(slot=slot))

    @Slot(object)
    def _on_progress(self, progress: TransferProgress) -> None:
        self.progress.setValue(round(progress.fraction * 1000))

    @Slot(object)
    def _on_done(self, _read: SlotRead) -> None:
        self.read_button.setEnabled(True)
        self.accept()

    @Slot(str)
    def _on_failed(self, reason: str) -> None:
        self.read_button.setEnabled(True)
        self.status.setText(self.tr("Reading failed: {error}").format(error=reason))
