"""The workspace's program documents: editor tabs and their files (open, save, encoding, recent, drops)."""

from __future__ import annotations

import uuid
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import Enum, auto
from pathlib import Path
from typing import Protocol

from PySide6.QtCore import QEvent, QLocale, QObject, Qt, Signal, Slot
from PySide6.QtGui import QDragEnterEvent, QDropEvent
from PySide6.QtWidgets import QComboBox, QFileDialog, QMenu, QMessageBox, QTabWidget, QWidget

from app.editor.program_editor import ProgramEditor
from app.program.program_file import LineEnd, ProgramFile, ProgramFileError, encoding_name, load
from app.robot.params import charset
from app.robot.params.model import RobotParameters

UNSAVED_MARK = " •"
RECENT_LIMIT = 10
FILE_PATTERNS = "*.txt *.prg *.nc *.pro"


@dataclass(frozen=True)
class RecentFiles:
    """Where the recent files are kept (the window's settings): read and write the list, newest first."""

    load: Callable[[], list[str]]
    store: Callable[[list[str]], None]


class OtherTabs(Protocol):
    """Tabs of another kind in the workspace (parameter files): the files that open as theirs, and the File
    menu's Save, Save as and Close while one of theirs is the current tab."""

    def opens(self, path: Path) -> bool: ...
    def open_file(self, path: Path) -> object: ...
    def owns(self, widget: QWidget | None) -> bool: ...
    def file_filter(self) -> str: ...
    def save_current(self) -> None: ...
    def save_current_as(self) -> None: ...
    def close_current(self) -> None: ...


class Choice(Enum):
    SAVE = auto()
    DISCARD = auto()
    CANCEL = auto()


class ProgramDocument(QObject):
    """One open program: its editor, and how its file is written (path or None, encoding, line end, slot,
    name). `changed` when its title, unsaved state or properties change."""

    changed = Signal()

    def __init__(
        self, editor: ProgramEditor, file: ProgramFile, path: Path | None, title: str, parent: QObject
    ) -> None:
        super().__init__(parent)
        self.editor = editor
        self.path = path
        self.key = uuid.uuid4().hex  # names its autosave files
        self._file = file  # its text is the one last loaded or saved; the editor holds the live text
        self._title = title
        editor.view.document().modificationChanged.connect(self._on_modification)

    @property
    def title(self) -> str:
        return self.path.name if self.path is not None else self._title

    @property
    def encoding(self) -> str:
        return self._file.encoding

    @property
    def line_end(self) -> LineEnd:
        return self._file.line_end

    @property
    def slot(self) -> str | None:
        return self._file.slot

    @property
    def name(self) -> str:
        return self._file.name

    @property
    def unsaved(self) -> bool:
        return self.editor.view.document().isModified()

    def set_unsaved(self, unsaved: bool) -> None:
        self.editor.view.document().setModified(unsaved)

    def properties(self) -> ProgramFile:
        """The file's properties (its text as last loaded or saved)."""
        return self._file

    def as_file(self) -> ProgramFile:
        """The file as it would be saved now: the editor's text with the document's properties."""
        return replace(self._file, text=self.editor.text())

    def set_encoding(self, encoding: str) -> None:
        """Save in this encoding from now on (the text stays as it is): an unsaved change."""
        encoding = charset.normalize_encoding(encoding)
        if encoding == self._file.encoding:
            return
        self._file = replace(self._file, encoding=encoding, bom=False)
        self.set_unsaved(True)
        self.changed.emit()

    def set_slot(self, slot: str | None, name: str = "") -> None:
        """The header's slot and name (None: no header): an unsaved change where they differ."""
        if (slot, name) == (self._file.slot, self._file.name):
            return
        self._file = replace(self._file, slot=slot, name=name if slot is not None else "")
        self.set_unsaved(True)
        self.changed.emit()

    def restore_properties(self, file: ProgramFile, path: Path | None, title: str) -> None:
        """Properties brought back from an autosave."""
        self._file, self.path, self._title = replace(file, text=""), path, title
        self.changed.emit()

    def save(self, path: Path) -> None:
        """Write the file; ProgramFileError or OSError leave the file on disk and this document unchanged."""
        file = self.as_file()
        file.save(path)
        self._file, self.path = file, path
        self.set_unsaved(False)
        self.changed.emit()

    @Slot(bool)
    def _on_modification(self, _modified: bool) -> None:
        self.changed.emit()


class FileDrops(QObject):
    """An event filter: files dragged onto the widgets it watches are opened."""

    def __init__(self, tabs: DocumentTabs) -> None:
        super().__init__(tabs)
        self._tabs = tabs

    def watch(self, widget: QWidget) -> None:
        widget.setAcceptDrops(True)
        widget.installEventFilter(self)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if event.type() in (QEvent.Type.DragEnter, QEvent.Type.DragMove, QEvent.Type.Drop):
            assert isinstance(event, QDragEnterEvent | QDropEvent)
            paths = local_files(event)
            if not paths:
                return False  # text dragged within an editor goes on as usual
            event.acceptProposedAction()
            if event.type() == QEvent.Type.Drop:
                for path in paths:
                    self._tabs.open_file(path)
            return True
        return False


def local_files(event: QDropEvent) -> list[Path]:
    mime = event.mimeData()
    if not mime.hasUrls():
        return []
    return [Path(url.toLocalFile()) for url in mime.urls() if url.isLocalFile()]


class DocumentTabs(QTabWidget):
    """The program documents as tabs. New, open, save, save as, close (asking where unsaved), the encoding
    box for the status bar, recent files, file drops. `current_changed(ProgramDocument | None)`."""

    current_changed = Signal(object)
    document_saved = Signal(object)  # ProgramDocument
    document_closed = Signal(object)  # ProgramDocument, closed cleanly (saved, or its changes discarded)
    error_shown = Signal(str)  # a file that could not be opened or saved: the text the user was shown

    def __init__(self, recent: RecentFiles, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("documents")
        self.setDocumentMode(True)
        self.setTabsClosable(True)
        self.setMovable(True)
        self._recent = recent
        self._documents: list[ProgramDocument] = []
        self._parameters: RobotParameters | None = None
        # Whether Esc may close a find bar rather than reach the emergency stop (the window says: only while
        # no controller is connected). Given to every editor made from then on.
        self.find_closes_on_escape: Callable[[], bool] | None = None
        self.other_tabs: OtherTabs | None = None  # parameter files open as theirs (current_document() None)
        self._untitled = 0
        self.drops = FileDrops(self)
        self.drops.watch(self)
        self.encoding_box = QComboBox(self)
        self.encoding_box.setObjectName("encoding_box")
        for encoding in charset.ENCODINGS:
            self.encoding_box.addItem(encoding_name(encoding), encoding)
        self.encoding_box.setToolTip(self.tr("The encoding the program is saved in"))
        self.encoding_box.activated.connect(self._on_encoding_chosen)
        self.recent_menu = QMenu(self.tr("Open &recent"), self)
        self.recent_menu.setObjectName("recent_menu")
        self.recent_menu.aboutToShow.connect(self._fill_recent_menu)
        self.currentChanged.connect(self._on_current)
        self.tabCloseRequested.connect(self._on_close_requested)
        self._show_encoding()

    # --- the documents ------------------------------------------------------------------------------
    def documents(self) -> list[ProgramDocument]:
        """In tab order."""
        order = [self.widget(i) for i in range(self.count())]
        return sorted(self._documents, key=lambda d: order.index(d.editor) if d.editor in order else 0)

    def current_document(self) -> ProgramDocument | None:
        return self._document_of(self.currentWidget())

    def current_editor(self) -> ProgramEditor | None:
        document = self.current_document()
        return document.editor if document is not None else None

    def document_for_slot(self, slot: str) -> ProgramDocument | None:
        """The first document whose header names `slot` (any case)."""
        return next((d for d in self.documents() if d.slot is not None and d.slot == slot.upper()), None)

    def document_for_path(self, path: Path) -> ProgramDocument | None:
        return next((d for d in self._documents if d.path is not None and _same(d.path, path)), None)

    def set_parameters(self, params: RobotParameters | None) -> None:
        """The parameter file in use, for every editor's limit and reach checks (new ones too)."""
        self._parameters = params
        for document in self._documents:
            document.editor.set_parameters(params)

    def new_document(
        self, text: str = "", title: str | None = None, slot: str | None = None, name: str | None = None
    ) -> ProgramDocument:
        """A new tab, made current; `slot` and `name` make its header (a slot read from the controller)."""
        file = ProgramFile(slot=slot.upper() if slot else None, name=name or "")
        if title is None:
            self._untitled += 1
            title = self.tr("Untitled {n}").format(n=self._untitled)
        return self._add(file, text, None, title)

    def _add(self, file: ProgramFile, text: str, path: Path | None, title: str) -> ProgramDocument:
        editor = ProgramEditor(self)
        editor.set_parameters(self._parameters)
        editor.find_bar.close_on_escape = self.find_closes_on_escape
        editor.set_text(text)
        editor.view.document().setModified(False)
        self.drops.watch(editor.view.viewport())
        document = ProgramDocument(editor, file, path, title, self)
        document.changed.connect(self._on_document_changed)
        self._documents.append(document)
        self.addTab(editor, "")
        self._show_title(document)
        self.setCurrentWidget(editor)
        # The keys typed next belong to the new tab: left where it was (the console's send line), the focus
        # would take the program and Enter would send it to the controller.
        editor.view.setFocus()
        return document

    # --- the File menu's actions (no arguments: a QAction's `checked` must not land in a parameter) --
    @Slot()
    def new_tab(self) -> None:
        self.new_document()

    @Slot()
    def save_current(self) -> None:
        other = self._other_current()
        if other is not None:
            other.save_current()
        else:
            self.save()

    @Slot()
    def save_current_as(self) -> None:
        other = self._other_current()
        if other is not None:
            other.save_current_as()
        else:
            self.save_as()

    @Slot()
    def close_current(self) -> None:
        other = self._other_current()
        if other is not None:
            other.close_current()
        else:
            self.close_document()

    def _other_current(self) -> OtherTabs | None:
        """The other tabs where the current tab is one of theirs."""
        other = self.other_tabs
        return other if other is not None and other.owns(self.currentWidget()) else None

    # --- files ----------------------------------------------------------------------------------
    @Slot()
    def open_dialog(self) -> None:
        paths, _ = QFileDialog.getOpenFileNames(
            self, self.tr("Open program"), self._folder(), self._file_filter()
        )
        for path in paths:
            self.open_file(Path(path))

    def open_file(self, path: Path, encoding: str | None = None) -> ProgramDocument | None:
        """Open (or go to where open already) a program file; None, and the reason shown, where it cannot.
        A file the other tabs open (a parameter file) opens as theirs: None here."""
        path = Path(path)
        if self.other_tabs is not None and self.other_tabs.opens(path):
            self.other_tabs.open_file(path)
            return None
        open_already = self.document_for_path(path)
        if open_already is not None:
            self.setCurrentWidget(open_already.editor)
            return open_already
        try:
            file = load(path, encoding)  # at most a few hundred kB: read at once on the GUI thread
        except FileNotFoundError:
            self.forget_recent(path)
            self._show_error(self.tr("The file {path} does not exist (any more).").format(path=path))
            return None
        except (OSError, ProgramFileError) as error:
            reason = error.message.pick(QLocale().name()) if isinstance(error, ProgramFileError) else error
            self._show_error(self.tr("Cannot open {path}: {reason}").format(path=path, reason=reason))
            return None
        blank = self.current_document()
        document = self._add(file, file.text, path, path.name)
        if blank is not None and blank.path is None and not blank.unsaved and not blank.editor.text():
            self._remove(blank)  # the empty Untitled tab the window starts with makes way, as in any editor
        self.remember_recent(path)
        return document

    def save(self, document: ProgramDocument | None = None) -> bool:
        """Save to its file (asking for one where it has none); False where not saved."""
        document = document or self.current_document()
        if document is None:
            return False
        if document.path is None:
            return self.save_as(document)
        return self._save_to(document, document.path)

    def save_as(self, document: ProgramDocument | None = None, path: Path | None = None) -> bool:
        """Save under a new name (`path` None: asked); False where not saved."""
        document = document or self.current_document()
        if document is None:
            return False
        if path is None:
            suggested = str(document.path or Path(self._folder()) / f"{document.title}.txt")
            chosen, _ = QFileDialog.getSaveFileName(
                self, self.tr("Save program as"), suggested, self._file_filter()
            )
            if not chosen:
                return False
            path = Path(chosen)
        return self._save_to(document, path)

    def _save_to(self, document: ProgramDocument, path: Path) -> bool:
        try:
            document.save(path)
        except (OSError, ProgramFileError) as error:
            reason = error.message.pick(QLocale().name()) if isinstance(error, ProgramFileError) else error
            self._show_error(self.tr("Not saved to {path}: {reason}").format(path=path, reason=reason))
            return False
        self.remember_recent(path)
        self.document_saved.emit(document)
        return True

    # --- closing --------------------------------------------------------------------------------
    def close_document(self, document: ProgramDocument | None = None) -> bool:
        """Close a tab; where unsaved, asks Save / Discard / Cancel. False where it stays open."""
        document = document or self.current_document()
        if document is None:
            return False
        if document.unsaved:
            choice = self.ask_unsaved([document])
            if choice is Choice.CANCEL or (choice is Choice.SAVE and not self.save(document)):
                return False
        self._remove(document)
        return True

    def close_all(self) -> bool:
        """Before quitting: one question for all unsaved documents. False where the user cancelled (or a save
        failed): then nothing is closed."""
        unsaved = [d for d in self.documents() if d.unsaved]
        if unsaved:
            choice = self.ask_unsaved(unsaved)
            if choice is Choice.CANCEL:
                return False
            if choice is Choice.SAVE and not all(self.save(d) for d in unsaved):
                return False
        for document in self.documents():
            self._remove(document)
        return True

    def ask_unsaved(self, documents: list[ProgramDocument]) -> Choice:
        """Save / Discard / Cancel for these documents (Cancel the default)."""
        names = "\n".join(f"  {d.title}" for d in documents)
        if len(documents) == 1:
            text = self.tr("{name} has unsaved changes. Save them?").format(name=documents[0].title)
        else:
            text = self.tr("These programs have unsaved changes. Save them?") + "\n" + names
        buttons = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self.window(),
            self.tr("Unsaved changes"),
            text,
            buttons.Save | buttons.Discard | buttons.Cancel,
            buttons.Cancel,
        )
        return {buttons.Save: Choice.SAVE, buttons.Discard: Choice.DISCARD}.get(answer, Choice.CANCEL)

    def _remove(self, document: ProgramDocument) -> None:
        index = self.indexOf(document.editor)
        self._documents.remove(document)
        if index >= 0:
            self.removeTab(index)
        self.document_closed.emit(document)
        document.editor.deleteLater()
        document.deleteLater()

    @Slot(int)
    def _on_close_requested(self, index: int) -> None:
        document = self._document_of(self.widget(index))
        if document is not None:
            self.close_document(document)

    # --- recent files ---------------------------------------------------------------------------
    def recent_files(self) -> list[Path]:
        return [Path(p) for p in self._recent.load()]

    def remember_recent(self, path: Path) -> None:
        text = str(path.resolve())
        kept = [p for p in self._recent.load() if p != text]
        self._recent.store([text, *kept][:RECENT_LIMIT])

    def forget_recent(self, path: Path) -> None:
        text = str(path.resolve())
        self._recent.store([p for p in self._recent.load() if p != text])

    @Slot()
    def _fill_recent_menu(self) -> None:
        self.recent_menu.clear()
        paths = self.recent_files()
        for path in paths:
            action = self.recent_menu.addAction(str(path))
            action.triggered.connect(lambda _checked=False, chosen=path: self.open_file(chosen))
        if not paths:
            self.recent_menu.addAction(self.tr("(none)")).setEnabled(False)

    def _file_filter(self) -> str:
        programs = self.tr("Programs ({patterns})").format(patterns=FILE_PATTERNS)
        others = [self.other_tabs.file_filter()] if self.other_tabs is not None else []
        return ";;".join([programs, *others, self.tr("All files (*)")])

    def _folder(self) -> str:
        recent = self.recent_files()
        return str(recent[0].parent) if recent else ""

    # --- showing --------------------------------------------------------------------------------
    def _document_of(self, widget: QWidget | None) -> ProgramDocument | None:
        return next((d for d in self._documents if d.editor is widget), None)

    def _show_title(self, document: ProgramDocument) -> None:
        index = self.indexOf(document.editor)
        if index < 0:
            return
        self.setTabText(index, document.title + (UNSAVED_MARK if document.unsaved else ""))
        line_end = "CR LF" if document.line_end is LineEnd.CRLF else "LF"
        lines = [
            str(document.path) if document.path is not None else self.tr("Not saved yet"),
            self.tr("Encoding: {encoding}, line ends {line_end}").format(
                encoding=encoding_name(document.encoding), line_end=line_end
            ),
        ]
        if document.slot is not None:
            lines.append(self.tr("Slot: {slot} ({name})").format(slot=document.slot, name=document.name))
        self.setTabToolTip(index, "\n".join(lines))

    def _show_encoding(self) -> None:
        document = self.current_document()
        self.encoding_box.setEnabled(document is not None)
        if document is not None:
            self.encoding_box.setCurrentIndex(self.encoding_box.findData(document.encoding))

    def _show_error(self, text: str) -> None:
        # Not modal: the window goes on (a connected arm's stop stays at hand); the box says what happened.
        ok = QMessageBox.StandardButton.Ok
        box = QMessageBox(QMessageBox.Icon.Warning, self.tr("Program file"), text, ok, self.window())
        box.setObjectName("file_error_box")
        box.setModal(False)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        box.show()
        self.error_shown.emit(text)

    @Slot()
    def _on_document_changed(self) -> None:
        document = self.sender()
        if isinstance(document, ProgramDocument):
            self._show_title(document)
            if document is self.current_document():
                self._show_encoding()

    @Slot(int)
    def _on_encoding_chosen(self, index: int) -> None:
        document = self.current_document()
        if document is not None:
            document.set_encoding(self.encoding_box.itemData(index))

    @Slot(int)
    def _on_current(self, _index: int) -> None:
        self._show_encoding()
        self.current_changed.emit(self.current_document())


def _same(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve()
    except OSError:
        return a == b
