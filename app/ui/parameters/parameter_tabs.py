"""Parameter files as tabs of the workspace, beside the programs: open, save, save as, close asking, the
Parameters menu's actions, and each page's controller entries handed to the controller's side."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QObject, Qt, Signal, Slot
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget

from app.device.commissioning import Commissioned, parameter_backup_folder
from app.device.events import StateChanged
from app.editor.documents import UNSAVED_MARK, Choice, DocumentTabs
from app.robot.params.document import ParamDocument, diff
from app.ui.context import StudioContext
from app.ui.parameters.controller_io import ParameterControllerIO
from app.ui.parameters.parameter_document import ParameterFileDocument, copy_document
from app.ui.parameters.parameter_page import ParameterPage
from app.ui.robot_model import ParameterOrigin
from app.ui.user_folders import data_folder

if TYPE_CHECKING:
    from app.ui.main_window import MainWindow

SUFFIX = ".ini"


class ParameterTabs(QObject):
    """The parameter pages among `tabs`' tabs (DocumentTabs hands them its .ini files and, where one is
    current, File > Save, Save as and Close). `actions` are the Parameters menu's. `error_shown(str)`: a file
    that could not be opened or saved, the text the user was shown."""

    error_shown = Signal(str)

    def __init__(
        self, tabs: DocumentTabs, context: StudioContext, io: ParameterControllerIO, parent: QWidget
    ) -> None:
        super().__init__(parent)
        self._tabs = tabs
        self._context = context
        self.controller_io = io
        self._window = parent
        self._pages: list[ParameterPage] = []
        self._commissioning: ParameterPage | None = None
        tabs.other_tabs = self
        tabs.tabCloseRequested.connect(self._on_close_requested)
        tabs.currentChanged.connect(self._on_current)
        io.commissioned.connect(self._on_commissioned)
        context.bridge.state_changed.connect(self._on_state)
        self.open_action = self._action(self.tr("&Open parameter file…"), self.open_dialog)
        self.edit_in_use_action = self._action(self.tr("&Edit the parameters in use"), self.edit_in_use)
        self.read_action = self._action(self.tr("&Read from controller"), self.read_from_controller)
        self.commission_action = self._action(self.tr("&Commission to controller…"), self.commission_current)
        self.restore_action = self._action(
            self.tr("Re&store previous parameters…"), self.controller_io.restore_previous
        )
        self.actions = [
            self.open_action,
            self.edit_in_use_action,
            self.read_action,
            self.commission_action,
            self.restore_action,
        ]
        self._show_actions()

    def _action(self, text: str, slot: object) -> QAction:
        action = QAction(text, self._window)  # the window's, as its menu entries' are
        action.triggered.connect(slot)
        return action

    # --- the pages -----------------------------------------------------------------------------------
    def pages(self) -> list[ParameterPage]:
        """In tab order."""
        return sorted(self._pages, key=self._tabs.indexOf)

    def current_page(self) -> ParameterPage | None:
        widget = self._tabs.currentWidget()
        return widget if isinstance(widget, ParameterPage) and widget in self._pages else None

    def page_for_path(self, path: Path) -> ParameterPage | None:
        return next((p for p in self._pages if p.file.path is not None and _same(p.file.path, path)), None)

    # --- DocumentTabs' other tabs ---------------------------------------------------------------------
    def opens(self, path: Path) -> bool:
        return Path(path).suffix.lower() == SUFFIX

    def owns(self, widget: QWidget | None) -> bool:
        return widget in self._pages

    def file_filter(self) -> str:
        return self.tr("Parameter files (*.ini *.INI)")

    @Slot()
    def save_current(self) -> None:
        self.save()

    @Slot()
    def save_current_as(self) -> None:
        self.save_as()

    @Slot()
    def close_current(self) -> None:
        self.close_page()

    # --- opening -------------------------------------------------------------------------------------
    @Slot()
    def open_dialog(self) -> None:
        paths, _ = QFileDialog.getOpenFileNames(
            self._window, self.tr("Open parameter file"), self._folder(), self._dialog_filter()
        )
        for path in paths:
            self.open_file(Path(path))

    def open_file(self, path: Path) -> ParameterPage | None:
        """Open (or go to where open already) a parameter file; None, the reason shown, where it cannot."""
        path = Path(path)
        open_already = self.page_for_path(path)
        if open_already is not None:
            self._tabs.setCurrentWidget(open_already)
            return open_already
        try:
            document = ParamDocument.load(path)  # a few kB: read at once, as programs are
        except FileNotFoundError:
            self._tabs.forget_recent(path)
            self._show_error(self.tr("The file {path} does not exist (any more).").format(path=path))
            return None
        except OSError as error:
            self._show_error(self.tr("Cannot open {path}: {reason}").format(path=path, reason=error))
            return None
        self._tabs.remember_recent(path)
        return self.open_document(document, path.name, path)

    def open_document(
        self,
        document: ParamDocument,
        title: str,
        path: Path | None = None,
        baseline: ParamDocument | None = None,
    ) -> ParameterPage:
        """A new tab editing `document` (risky changes judged against `baseline`, else the file as given)."""
        page = ParameterPage(ParameterFileDocument(document, title, path, baseline), self._tabs)
        page.file.setParent(page)
        page.set_connected(self._context.session.state.is_open)
        # The page is named in each connection: the toolbar's entries act on their own page, current or not.
        page.save_action.triggered.connect(lambda _checked=False: self.save(page))
        page.save_as_action.triggered.connect(lambda _checked=False: self.save_as(page))
        page.read_requested.connect(lambda: self.read_into(page))
        page.compare_file_requested.connect(lambda: self.controller_io.compare_with_file(*_shown(page)))
        page.compare_controller_requested.connect(
            lambda: self.controller_io.compare_with_controller(*_shown(page))
        )
        page.commission_requested.connect(lambda: self.commission(page))
        page.file.changed.connect(self._on_file_changed)
        self._tabs.drops.watch(page.raw.viewport())  # a file dropped on the raw text opens, as on an editor
        self._pages.append(page)
        self._tabs.addTab(page, "")
        self._show_title(page)
        self._tabs.setCurrentWidget(page)
        return page

    @Slot()
    def edit_in_use(self) -> ParameterPage | None:
        """A tab with a copy of the file the parameters in use were read from, named by where it came from;
        its baseline is that file. Goes to that tab where it is open already."""
        robot = self._context.robot
        source, document = robot.source, robot.document
        if document is None:
            self._show_error(self.tr("The file of the parameters in use is not known: open it from disk."))
            return None
        if source.origin is ParameterOrigin.FILE and source.path is not None:
            open_already = self.page_for_path(source.path)
            if open_already is not None:
                self._tabs.setCurrentWidget(open_already)
                return open_already
            return self.open_document(copy_document(document), source.path.name, source.path, document)
        title = self._source_title(source.origin)
        open_already = next((p for p in self._pages if p.file.path is None and p.file.title == title), None)
        if open_already is not None:
            self._tabs.setCurrentWidget(open_already)
            return open_already
        return self.open_document(copy_document(document), title, None, document)

    def _source_title(self, origin: ParameterOrigin) -> str:
        if origin is ParameterOrigin.CONTROLLER:
            return self.tr("Controller parameters")
        return self.tr("Vendor example")

    # --- saving --------------------------------------------------------------------------------------
    def save(self, page: ParameterPage | None = None) -> bool:
        """Save to its file (asking for one where it has none); False where not saved."""
        page = page or self.current_page()
        if page is None:
            return False
        page.take_edits()  # Ctrl+S straight after typing saves what was typed
        if page.file.path is None:
            return self.save_as(page)
        return self._save_to(page, page.file.path)

    def save_as(self, page: ParameterPage | None = None, path: Path | None = None) -> bool:
        """Save under a new name (`path` None: asked); False where not saved."""
        page = page or self.current_page()
        if page is None:
            return False
        page.take_edits()
        if path is None:
            suggested = str(page.file.path or Path(self._folder()) / "Parameter.ini")
            chosen, _ = QFileDialog.getSaveFileName(
                self._window, self.tr("Save parameter file as"), suggested, self._dialog_filter()
            )
            if not chosen:
                return False
            path = Path(chosen)
        return self._save_to(page, path)

    def _save_to(self, page: ParameterPage, path: Path) -> bool:
        try:
            page.file.save(path)
        except OSError as error:
            reason = error.strerror or error
            self._show_error(self.tr("Not saved to {path}: {reason}").format(path=path, reason=reason))
            return False
        self._tabs.remember_recent(path)
        return True

    # --- closing -------------------------------------------------------------------------------------
    def close_page(self, page: ParameterPage | None = None) -> bool:
        """Close a tab; where unsaved, asks Save / Discard / Cancel. False where it stays open."""
        page = page or self.current_page()
        if page is None:
            return False
        page.take_edits()
        if page.file.unsaved:
            choice = self.ask_unsaved([page])
            if choice is Choice.CANCEL or (choice is Choice.SAVE and not self.save(page)):
                return False
        self._remove(page)
        return True

    def close_all(self) -> bool:
        """Before quitting: one question for all unsaved pages. False where the user cancelled (or a save
        failed): then nothing is closed."""
        for page in self._pages:
            page.take_edits()
        unsaved = [p for p in self.pages() if p.file.unsaved]
        if unsaved:
            choice = self.ask_unsaved(unsaved)
            if choice is Choice.CANCEL:
                return False
            if choice is Choice.SAVE and not all(self.save(p) for p in unsaved):
                return False
        for page in self.pages():
            self._remove(page)
        return True

    def ask_unsaved(self, pages: list[ParameterPage]) -> Choice:
        """Save / Discard / Cancel for these pages (Cancel the default)."""
        if len(pages) == 1:
            text = self.tr("{name} has unsaved changes. Save them?").format(name=pages[0].file.title)
        else:
            names = "\n".join(f"  {p.file.title}" for p in pages)
            text = self.tr("These parameter files have unsaved changes. Save them?") + "\n" + names
        buttons = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self._window,
            self.tr("Unsaved changes"),
            text,
            buttons.Save | buttons.Discard | buttons.Cancel,
            buttons.Cancel,
        )
        return {buttons.Save: Choice.SAVE, buttons.Discard: Choice.DISCARD}.get(answer, Choice.CANCEL)

    def _remove(self, page: ParameterPage) -> None:
        self._pages.remove(page)
        if self._commissioning is page:
            self._commissioning = None
        index = self._tabs.indexOf(page)
        if index >= 0:
            self._tabs.removeTab(index)
        page.deleteLater()

    @Slot(int)
    def _on_close_requested(self, index: int) -> None:
        widget = self._tabs.widget(index)
        if isinstance(widget, ParameterPage) and widget in self._pages:
            self.close_page(widget)

    # --- the controller ------------------------------------------------------------------------------
    @Slot()
    def read_from_controller(self) -> None:
        """The controller's file in a tab of its own ("Controller parameters"), as read: its baseline."""
        self.controller_io.read(self._show_controller_file)

    @Slot(object)
    def show_controller_file(self, document: ParamDocument) -> None:
        """A file read from the controller (by this tab's owner, or on connect where it had errors)."""
        self._show_controller_file(document)

    def _show_controller_file(self, document: ParamDocument) -> None:
        title = self._source_title(ParameterOrigin.CONTROLLER)
        page = next((p for p in self._pages if p.file.path is None and p.file.title == title), None)
        if page is not None and not page.file.unsaved:
            page.file.replace(document, None, title, copy_document(document))
            self._tabs.setCurrentWidget(page)
        else:
            self.open_document(document, title, None, copy_document(document))

    def read_into(self, page: ParameterPage) -> None:
        """The controller's file into `page` (asked first where the page has unsaved changes)."""
        if page.file.unsaved:
            buttons = QMessageBox.StandardButton
            answer = QMessageBox.question(
                self._window,
                self.tr("Unsaved changes"),
                self.tr("Replace the unsaved changes of {name} with the controller's file?").format(
                    name=page.file.title
                ),
                buttons.Yes | buttons.Cancel,
                buttons.Cancel,
            )
            if answer != buttons.Yes:
                return

        def show(document: ParamDocument) -> None:
            if page in self._pages:  # closed meanwhile: nothing to show it in
                title = self._source_title(ParameterOrigin.CONTROLLER)
                page.file.replace(document, None, title, copy_document(document))

        self.controller_io.read(show)

    @Slot()
    def commission_current(self) -> None:
        page = self.current_page()
        if page is not None:
            self.commission(page)

    def commission(self, page: ParameterPage) -> None:
        """The commissioning dialog for `page`'s document; refused while it has errors."""
        page.take_edits()
        if page.file.has_errors:
            return  # its Upload entry says why it is off
        self._commissioning = page
        self.controller_io.commission(page.file.document, page.file.title)

    @Slot(object)
    def _on_commissioned(self, result: Commissioned) -> None:
        # Risky changes are judged against what the controller now holds: the page commissioned, and any
        # other holding the same values, start from it.
        for page in self._pages:
            if page is self._commissioning or not diff(page.file.document, result.document):
                page.file.set_baseline(copy_document(result.document))
        self._commissioning = None

    # --- showing -------------------------------------------------------------------------------------
    @Slot(object)
    def _on_state(self, _event: StateChanged) -> None:
        connected = self._context.session.state.is_open
        for page in self._pages:
            page.set_connected(connected)
        self._show_actions()

    @Slot()
    def _on_file_changed(self) -> None:
        file = self.sender()
        page = next((p for p in self._pages if p.file is file), None)
        if page is not None:
            self._show_title(page)
        self._show_actions()

    @Slot(int)
    def _on_current(self, _index: int) -> None:
        self._show_actions()

    def _show_actions(self) -> None:
        connected = self._context.session.state.is_open
        page = self.current_page()
        self.read_action.setEnabled(connected)
        self.restore_action.setEnabled(connected)
        self.commission_action.setEnabled(connected and page is not None and not page.file.has_errors)

    def _show_title(self, page: ParameterPage) -> None:
        index = self._tabs.indexOf(page)
        if index < 0:
            return
        file = page.file
        self._tabs.setTabText(index, file.title + (UNSAVED_MARK if file.unsaved else ""))
        where = str(file.path) if file.path is not None else self.tr("Not saved yet")
        self._tabs.setTabToolTip(index, self.tr("Parameter file: {where}").format(where=where))

    def _show_error(self, text: str) -> None:
        # Not modal, as the program tabs' box: the window goes on (a connected arm's stop stays at hand).
        ok = QMessageBox.StandardButton.Ok
        box = QMessageBox(QMessageBox.Icon.Warning, self.tr("Parameter file"), text, ok, self._window)
        box.setObjectName("file_error_box")
        box.setModal(False)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        box.show()
        self.error_shown.emit(text)

    def _dialog_filter(self) -> str:
        return ";;".join([self.file_filter(), self.tr("All files (*)")])

    def _folder(self) -> str:
        recent = self._tabs.recent_files()
        return str(recent[0].parent) if recent else ""


def build_parameter_tabs(window: MainWindow) -> ParameterTabs:
    """The parameter tabs in `window`'s workspace, with the controller's side (backups in the data folder)."""
    context = window.context
    reader = window.parameter_reader
    io = ParameterControllerIO(
        context, window, lambda: reader.firmware, parameter_backup_folder(data_folder())
    )
    tabs = ParameterTabs(window.documents, context, io, window)
    reader.mend_requested.connect(tabs.show_controller_file)
    return tabs


def _shown(page: ParameterPage) -> tuple[ParamDocument, str]:
    page.take_edits()
    return page.file.document, page.file.title


def _same(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve()
    except OSError:
        return a == b
