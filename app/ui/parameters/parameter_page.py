"""One parameter file's tab: a toolbar, the form beside the raw text, a line saying what stops an upload."""

from __future__ import annotations

from collections.abc import Iterable
from contextlib import suppress

from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QMenu, QSplitter, QToolBar, QToolButton, QVBoxLayout, QWidget

from app.findings import Finding, Fix, Text
from app.program.fixes import apply_fixes
from app.ui.language import message_language
from app.ui.parameters.parameter_document import ParameterFileDocument
from app.ui.parameters.parameter_form import ParameterForm
from app.ui.parameters.raw_view import RawView
from app.widgets.elided_label import ElidedLabel

_ERROR_STYLE = "color: #c62828;"
_OK_STYLE = "color: #2e7d32;"


class ParameterPage(QWidget):
    """The form and the raw view edit `file` together; the toolbar's controller entries are signals (the
    tabs' owner has the controller). Save and Save as are `save_action` and `save_as_action`."""

    read_requested = Signal()
    compare_file_requested = Signal()
    compare_controller_requested = Signal()
    commission_requested = Signal()
    findings_changed = Signal(object)  # tuple[Finding, ...]: the Problems panel follows them

    def __init__(self, file: ParameterFileDocument, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("parameter_page")
        self.file = file
        self._connected = False
        self._from_raw = False  # the document changes by the raw view's text: that view is left alone
        self.toolbar = QToolBar(self)
        self.toolbar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        self.save_action = self.toolbar.addAction(self.tr("Save"))
        self.save_as_action = self.toolbar.addAction(self.tr("Save as…"))
        self.toolbar.addSeparator()
        self.read_action = self._signal_action(self.tr("Read from controller"), self.read_requested)
        self.compare_menu = QMenu(self)
        self.compare_file_action = self.compare_menu.addAction(self.tr("A file…"))
        self.compare_file_action.triggered.connect(self.compare_file_requested)
        self.compare_controller_action = self.compare_menu.addAction(self.tr("The controller"))
        self.compare_controller_action.triggered.connect(self.compare_controller_requested)
        self.compare_button = QToolButton(self.toolbar)
        self.compare_button.setText(self.tr("Compare with"))
        self.compare_button.setMenu(self.compare_menu)
        self.compare_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.toolbar.addWidget(self.compare_button)
        self.upload_action = self._signal_action(self.tr("Upload to controller…"), self.commission_requested)
        self.toolbar.addSeparator()
        # The form is taller than its room: the status line counts the problems, this goes to them.
        self.next_problem_action = self.toolbar.addAction(self.tr("Next problem"))
        self.next_problem_action.setToolTip(self.tr("Go to the next field with a problem"))
        self.next_problem_action.triggered.connect(self.go_to_next_problem)
        self._focused_key: str | None = None  # the field last focused: the next problem is after it

        self.form = ParameterForm(self)
        self.raw = RawView(self)
        self.form_message = self._message_label("form_message")
        self.raw_message = self._message_label("raw_message")
        self.splitter = QSplitter(Qt.Orientation.Horizontal, self)
        self.splitter.setChildrenCollapsible(False)
        self.splitter.addWidget(_column(self.form, self.form_message))
        self.splitter.addWidget(_column(self.raw, self.raw_message))
        self.splitter.setStretchFactor(0, 3)
        self.splitter.setStretchFactor(1, 2)
        self.status = ElidedLabel(parent=self)
        self.status.setObjectName("parameter_status")
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(2)
        layout.addWidget(self.toolbar)
        layout.addWidget(self.splitter, 1)
        layout.addWidget(self.status)

        self.form.value_edited.connect(self._on_value_edited)
        self.form.key_focused.connect(self._on_key_focused)
        self.raw.text_edited.connect(self._on_raw_edited)
        self.raw.key_chosen.connect(self.form.show_key)
        file.changed.connect(self._refresh)
        self._refresh()

    def _signal_action(self, text: str, signal: Signal) -> QAction:
        action = self.toolbar.addAction(text)
        action.triggered.connect(signal)
        return action

    def _message_label(self, name: str) -> ElidedLabel:
        label = ElidedLabel(parent=self)
        label.setObjectName(name)
        label.setStyleSheet(_ERROR_STYLE)
        label.hide()
        return label

    def set_connected(self, connected: bool) -> None:
        """Whether a controller is there to read from, compare with and upload to."""
        self._connected = connected
        self._show_actions()

    def take_edits(self) -> None:
        """What is typed and not yet taken (the raw view's and the form's pauses) into the document now:
        before it is saved, compared or uploaded, the file is what the technician sees."""
        self.raw.flush()
        self.form.flush()

    # --- edits ---------------------------------------------------------------------------------------
    @Slot(str, str)
    def _on_value_edited(self, key: str, text: str) -> None:
        self.raw.flush()  # what was typed there first, so the form's edit lands on it
        self._show_refusal(self.form_message, self.file.set_value(key, text))

    @Slot(str)
    def _on_key_focused(self, key: str) -> None:
        self._focused_key = key
        # A listed key the file lacks has no line: its place is the File box's R002.
        with suppress(KeyError):
            self.raw.go_to_line(self.file.document.line_of(key))

    @Slot(str)
    def _on_raw_edited(self, text: str) -> None:
        self._from_raw = True
        try:
            refusal = self.file.set_raw_text(text)
        finally:
            self._from_raw = False
        self._show_refusal(self.raw_message, refusal)

    @Slot()
    def go_to_next_problem(self) -> None:
        """The next field with a finding after the one last focused (errors and warnings, in the form's
        order, round again at the end); the File box where only it has some."""
        form = self.form
        order = form.field_keys()
        keys = [key for key in order if form.editor(key).problem_text()]
        if not keys:
            if form.file_problems():
                form.ensureWidgetVisible(form.file_box)
            return
        here = order.index(self._focused_key) if self._focused_key in order else -1
        self._focused_key = next((key for key in keys if order.index(key) > here), keys[0])
        form.focus_key(self._focused_key)

    # --- the Problems panel's source -----------------------------------------------------------------
    @property
    def findings(self) -> tuple[Finding, ...]:
        return tuple(self.file.findings)

    def go_to(self, line: int, _col: int) -> None:
        """A finding chosen in the Problems panel: the field of the key on that line, else the raw line."""
        key = next((e.key for e in self.file.document.entries() if e.line == line), None)
        if key is not None and key in self.form.field_keys():
            self._focused_key = key
            self.form.focus_key(key)
        else:
            self.raw.go_to_line(line)
            self.raw.setFocus()

    def apply_fixes(self, fixes: Iterable[Fix]) -> bool:
        """Fixes of findings (R001's key spelling, R013's length) applied through the raw text, so that
        every other line keeps its bytes."""
        self.take_edits()
        text = self.file.document.text()  # its own line ends, the last line's too
        self._show_refusal(self.raw_message, self.file.set_raw_text(apply_fixes(text, fixes)))
        return True

    def fixes_like(self, finding: Finding) -> list[Fix]:
        return [f.fix for f in self.file.findings if f.code == finding.code and f.fix is not None]

    def _show_refusal(self, label: ElidedLabel, refusal: Text | None) -> None:
        label.setText(refusal.pick(message_language()) if refusal is not None else "")
        label.setVisible(refusal is not None)

    # --- showing -------------------------------------------------------------------------------------
    @Slot()
    def _refresh(self) -> None:
        file = self.file
        self.form.show_document(file.document, file.findings, file.baseline)
        if not self._from_raw:
            self.raw.show_text(file.document.text())
        self.raw.show_findings(file.findings)
        self._show_status()
        self._show_actions()
        self.findings_changed.emit(self.findings)

    def _show_status(self) -> None:
        errors, warnings = self.file.counts()
        if errors:
            text = self.tr(
                "Errors: {errors}, warnings: {warnings}. Upload refused until the errors are mended."
            )
        elif warnings:
            text = self.tr("Warnings: {warnings}, no errors.")
        else:
            text = self.tr("No problems found.")
        self.status.setText(text.format(errors=errors, warnings=warnings))
        self.next_problem_action.setEnabled(bool(errors or warnings))
        self.status.setStyleSheet(_ERROR_STYLE if errors else _OK_STYLE if not warnings else "")

    def _show_actions(self) -> None:
        not_connected = self.tr("Not connected: connect to a controller first")
        for action in (self.read_action, self.compare_controller_action):
            action.setEnabled(self._connected)
            action.setToolTip("" if self._connected else not_connected)
        errors, _ = self.file.counts()
        self.upload_action.setEnabled(self._connected and not errors)
        if errors:
            tip = self.tr("The file has errors ({errors}): mend them before uploading").format(errors=errors)
        elif not self._connected:
            tip = not_connected
        else:
            tip = self.tr("Back up the controller's file, show the changes, upload and verify")
        self.upload_action.setToolTip(tip)


def _column(view: QWidget, message: QWidget) -> QWidget:
    column = QWidget()
    layout = QVBoxLayout(column)
    layout.setContentsMargins(0, 0, 0, 0)
    layout.setSpacing(2)
    layout.addWidget(view, 1)
    layout.addWidget(message)
    return column
