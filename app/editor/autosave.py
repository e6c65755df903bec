"""Unsaved buffers copied to the data folder every few seconds, and offered back after a crash or a kill."""

from __future__ import annotations

import contextlib
import json
from dataclasses import dataclass, replace
from pathlib import Path

from PySide6.QtCore import QObject, QTimer, Signal, Slot
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QLabel,
    QListWidget,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.editor.documents import DocumentTabs, ProgramDocument
from app.program.header import HeaderKind
from app.program.program_file import LineEnd, ProgramFile
from app.robot.params.atomic_file import write_atomic

INTERVAL_MS = 5000
TEXT_SUFFIX = ".txt"
META_SUFFIX = ".json"


@dataclass(frozen=True, slots=True)
class AutosavedBuffer:
    """A buffer found in the autosave folder: its text and what the document knew of its file."""

    key: str
    text: str
    file: ProgramFile  # properties only (its text is empty)
    path: Path | None
    title: str


def _meta(document: ProgramDocument) -> dict[str, object]:
    file = document.properties()
    return {
        "path": str(document.path) if document.path is not None else None,
        "title": document.title,
        "encoding": file.encoding,
        "line_end": file.line_end.name,
        "bom": file.bom,
        "slot": file.slot,
        "name": file.name,
        "header_kind": file.header_kind.value,
        "header_lines": list(file.header_lines) if file.header_lines is not None else None,
    }


def _file_of(meta: dict[str, object]) -> ProgramFile:
    """The properties in a sidecar; what is missing or unreadable takes the default (the text matters)."""
    file = ProgramFile()
    with contextlib.suppress(KeyError, ValueError, TypeError):
        file = replace(file, encoding=str(meta["encoding"]))
        file = replace(file, line_end=LineEnd[str(meta["line_end"])], bom=bool(meta["bom"]))
        slot = meta["slot"]
        file = replace(file, slot=str(slot) if slot else None, name=str(meta["name"] or ""))
        file = replace(file, header_kind=HeaderKind(str(meta["header_kind"])))
        lines = meta["header_lines"]
        if isinstance(lines, list) and len(lines) == 3:
            file = replace(file, header_lines=(str(lines[0]), str(lines[1]), str(lines[2])))
    return file


class Autosave(QObject):
    """Every `INTERVAL_MS`, each unsaved document's text goes (atomically) to `folder/KEY.txt` (UTF-8, so
    that any character is kept) with `KEY.json` beside it; both go when the document is saved or closed.
    `found` holds the buffers left by an earlier run (read at construction, before this one writes).
    `failed(str)` once when a write fails, until one succeeds again: the text stays in the editor."""

    failed = Signal(str)

    def __init__(self, tabs: DocumentTabs, folder: Path, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._tabs = tabs
        self._folder = folder
        self._written: dict[str, int] = {}  # document key → the revision of its text last written
        self._failing = False
        self.found: list[AutosavedBuffer] = self._read_found()
        tabs.document_saved.connect(self._on_done)
        tabs.document_closed.connect(self._on_done)
        self.timer = QTimer(self)
        self.timer.setInterval(INTERVAL_MS)
        self.timer.timeout.connect(self.write_now)
        self.timer.start()

    @property
    def folder(self) -> Path:
        return self._folder

    @Slot()
    def write_now(self) -> None:
        """Write each unsaved buffer changed since its last write; remove those that are unsaved no more.
        On the GUI thread: a program is a few kB to a few hundred kB, written in a few ms."""
        for document in self._tabs.documents():
            if not document.unsaved:
                if document.key in self._written:
                    self._remove(document.key)
                continue
            revision = document.editor.view.document().revision()
            if self._written.get(document.key) == revision:
                continue
            try:
                self._folder.mkdir(parents=True, exist_ok=True)
                text = document.editor.text().encode("utf-8", "surrogatepass")
                write_atomic(self._folder / (document.key + TEXT_SUFFIX), text, keep_backup=False)
                meta = json.dumps(_meta(document), ensure_ascii=False, indent=1).encode("utf-8")
                write_atomic(self._folder / (document.key + META_SUFFIX), meta, keep_backup=False)
            except OSError as error:
                if not self._failing:
                    self._failing = True
                    self.failed.emit(
                        self.tr("Autosave failed ({error}): save your programs yourself.").format(error=error)
                    )
                continue  # the other buffers may still be written (one file's trouble is not the folder's)
            self._failing = False
            self._written[document.key] = revision

    def restore(self, buffers: list[AutosavedBuffer]) -> list[ProgramDocument]:
        """Open these buffers as unsaved tabs; their autosave files stay theirs until saved or closed."""
        documents = []
        for buffer in buffers:
            document = self._tabs.new_document(buffer.text, buffer.title)
            document.restore_properties(buffer.file, buffer.path, buffer.title)
            document.key = buffer.key
            document.set_unsaved(True)
            documents.append(document)
        self.found = [b for b in self.found if b not in buffers]
        return documents

    def discard(self, buffers: list[AutosavedBuffer]) -> None:
        """The user does not want them back: their files go."""
        for buffer in buffers:
            self._remove(buffer.key)
        self.found = [b for b in self.found if b not in buffers]

    @Slot(object)
    def _on_done(self, document: ProgramDocument) -> None:
        self._remove(document.key)

    def _remove(self, key: str) -> None:
        self._written.pop(key, None)
        for suffix in (TEXT_SUFFIX, META_SUFFIX):
            with contextlib.suppress(OSError):
                (self._folder / (key + suffix)).unlink(missing_ok=True)

    def _read_found(self) -> list[AutosavedBuffer]:
        try:
            texts = sorted(self._folder.glob("*" + TEXT_SUFFIX), key=lambda p: p.stat().st_mtime)
        except OSError:
            return []
        found = []
        for text_path in texts:
            key = text_path.stem
            try:
                text = text_path.read_bytes().decode("utf-8", "surrogatepass")
            except (OSError, UnicodeDecodeError):
                continue
            meta: dict[str, object] = {}
            with contextlib.suppress(OSError, ValueError):
                loaded = json.loads((self._folder / (key + META_SUFFIX)).read_text(encoding="utf-8"))
                meta = loaded if isinstance(loaded, dict) else {}
            path = meta.get("path")
            title = str(meta.get("title") or key[:8])
            found.append(AutosavedBuffer(key, text, _file_of(meta), Path(str(path)) if path else None, title))
        return found


class RestoreOffer(QDialog):
    """Not modal: lists the buffers an earlier run left unsaved; Restore all or Discard."""

    def __init__(self, autosave: Autosave, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("restore_offer")
        self.setWindowTitle(self.tr("Restore unsaved programs"))
        self._autosave = autosave
        self._buffers = list(autosave.found)
        label = QLabel(self.tr("RobotAnno Studio ended without saving these programs. Restore them?"), self)
        label.setWordWrap(True)
        self.list = QListWidget(self)
        for buffer in self._buffers:
            where = str(buffer.path) if buffer.path is not None else self.tr("never saved")
            lines = buffer.text.count("\n") + 1
            self.list.addItem(self.tr("{title} ({where}, {lines} lines)").format(
                title=buffer.title, where=where, lines=lines
            ))  # fmt: skip
        buttons = QDialogButtonBox(self)
        self.restore_button = QPushButton(self.tr("Restore all"), self)
        self.discard_button = QPushButton(self.tr("Discard"), self)
        buttons.addButton(self.restore_button, QDialogButtonBox.ButtonRole.AcceptRole)
        buttons.addButton(self.discard_button, QDialogButtonBox.ButtonRole.DestructiveRole)
        self.restore_button.clicked.connect(self._restore)
        self.discard_button.clicked.connect(self._discard)
        layout = QVBoxLayout(self)
        layout.addWidget(label)
        layout.addWidget(self.list)
        layout.addWidget(buttons)
        self.restore_button.setDefault(True)

    @Slot()
    def _restore(self) -> None:
        self._autosave.restore(self._buffers)
        self.accept()

    @Slot()
    def _discard(self) -> None:
        self._autosave.discard(self._buffers)
        self.accept()


def offer_restore(autosave: Autosave, parent: QWidget) -> RestoreOffer | None:
    """At start (this the only instance): the buffers a crash or a kill left unsaved, offered back in a
    dialog that does not block `parent`. None where there are none."""
    if not autosave.found:
        return None
    offer = RestoreOffer(autosave, parent)
    offer.setModal(False)
    offer.show()
    return offer
