"""The raw text of a parameter file, editable: kept in step with the document, its problem lines marked."""

from __future__ import annotations

from collections.abc import Iterable

from PySide6.QtCore import QEvent, QTimer, Signal, Slot
from PySide6.QtGui import (
    QColor,
    QFocusEvent,
    QFontDatabase,
    QHelpEvent,
    QTextCharFormat,
    QTextCursor,
    QTextFormat,
)
from PySide6.QtWidgets import QPlainTextEdit, QTextEdit, QToolTip, QWidget

from app.findings import Finding, Severity
from app.robot.params.syntax import LineKind, parse_line
from app.ui.language import message_language

PAUSE_MS = 300  # typing pauses this long before the text is taken, as the program editor's live check does
_MARK = {Severity.ERROR: QColor("#d32f2f"), Severity.WARNING: QColor("#f9a825")}  # the program editor's
_TINT = {Severity.ERROR: QColor("#fde7e7"), Severity.WARNING: QColor("#fff4d6")}
# The cursor's line, visible while the form has the focus (the cursor itself is drawn only in a focused view);
# blue, since the program editor's pale yellow would read as a warning's tint here.
_CURSOR_LINE = QColor("#e6effc")


def view_text(text: str) -> str:
    """A document's text as the view holds it: one line end, LF (the document keeps its own)."""
    return text.replace("\r\n", "\n")


class RawView(QPlainTextEdit):
    """`text_edited(str)`: the technician's text, after a pause in typing or on leaving the view. Texts put
    in by `show_text` are not reported back. `key_chosen(str)`: the technician put the cursor on a line
    defining that key (a click, the arrow keys)."""

    text_edited = Signal(str)
    key_chosen = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("raw_view")
        self.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))  # the program editor's
        self.setLineWrapMode(QPlainTextEdit.LineWrapMode.NoWrap)
        self._showing = False
        self._findings: list[Finding] = []
        self._marks: dict[int, Severity] = {}
        self._pause = QTimer(self)
        self._pause.setSingleShot(True)
        self._pause.setInterval(PAUSE_MS)
        self._pause.timeout.connect(self._report)
        self._chosen_line = -1  # the block last reported by key_chosen
        self._cursor_line = 0
        self._selections: list[QTextEdit.ExtraSelection] = []  # the findings' marks
        self.textChanged.connect(self._on_text_changed)
        self.cursorPositionChanged.connect(self._on_cursor_moved)

    # --- the document's text in ----------------------------------------------------------------------
    def show_text(self, text: str) -> None:
        """Replace only the characters that differ, as one undo step: the cursor, the scroll position and
        the undo history stay usable. An edit not yet reported is overwritten."""
        self._pause.stop()
        new, old = view_text(text), self.toPlainText()
        if new == old:
            return
        start = _common_prefix(old, new)
        end = _common_suffix(old[start:], new[start:])
        cursor = QTextCursor(self.document())
        cursor.setPosition(_utf16(old[:start]))
        cursor.setPosition(_utf16(old[: len(old) - end]), QTextCursor.MoveMode.KeepAnchor)
        self._showing = True
        try:
            cursor.beginEditBlock()
            cursor.insertText(new[start : len(new) - end])
            cursor.endEditBlock()
            if not old:
                # The file coming in is no edit: undoing every edit must stop at it, not empty the view.
                self.document().clearUndoRedoStacks()
        finally:
            self._showing = False

    def go_to_line(self, line: int) -> None:
        """Put the cursor at the start of 1-based `line` and scroll it into view (the focus stays)."""
        block = self.document().findBlockByNumber(line - 1)
        if not block.isValid():
            return
        cursor = self.textCursor()
        cursor.setPosition(block.position())
        self.setTextCursor(cursor)
        self.ensureCursorVisible()

    # --- the technician's text out ---------------------------------------------------------------------
    @Slot()
    def _on_text_changed(self) -> None:
        if not self._showing:
            self._pause.start()

    def flush(self) -> None:
        """Report an edit still waiting for its pause at once."""
        if self._pause.isActive():
            self._pause.stop()
            self._report()

    @Slot()
    def _report(self) -> None:
        self.text_edited.emit(self.toPlainText())

    @property
    def pending(self) -> bool:
        """An edit typed and not yet reported."""
        return self._pause.isActive()

    def focusOutEvent(self, event: QFocusEvent) -> None:
        self.flush()  # the form the technician turns to shows what they typed here
        super().focusOutEvent(event)

    def focusInEvent(self, event: QFocusEvent) -> None:
        self._chosen_line = -1  # a click on the line already current shows its field again
        super().focusInEvent(event)
        self._on_cursor_moved()

    @Slot()
    def _on_cursor_moved(self) -> None:
        self._show_selections()
        if not self.hasFocus() or self._showing:
            return  # moved by the form (go_to_line) or by a text put in: nothing the technician chose
        block = self.textCursor().block()
        if block.blockNumber() == self._chosen_line:
            return
        self._chosen_line = block.blockNumber()
        syntax = parse_line(block.text())
        if syntax.kind is LineKind.ENTRY:
            self.key_chosen.emit(syntax.key)

    # --- findings ------------------------------------------------------------------------------------
    def show_findings(self, findings: Iterable[Finding]) -> None:
        """A wavy underline from each finding's column to its line's end, the line tinted; earlier ones go."""
        self._findings = list(findings)
        document = self.document()
        marks: dict[int, Severity] = {}
        selections: list[QTextEdit.ExtraSelection] = []
        for finding in self._findings:
            block = document.findBlockByNumber(finding.line - 1)
            if not block.isValid():
                continue
            if marks.get(finding.line) is not Severity.ERROR:
                marks[finding.line] = finding.severity
            start = min(_utf16(block.text()[: max(0, finding.col - 1)]), max(0, block.length() - 1))
            underline = QTextEdit.ExtraSelection()
            underline.format = QTextCharFormat()
            underline.format.setUnderlineStyle(QTextCharFormat.UnderlineStyle.SpellCheckUnderline)
            underline.format.setUnderlineColor(_MARK[finding.severity])
            underline.cursor = QTextCursor(document)
            underline.cursor.setPosition(block.position() + start)
            end = block.position() + block.length() - 1
            underline.cursor.setPosition(end, QTextCursor.MoveMode.KeepAnchor)
            selections.append(underline)
        for line, severity in marks.items():
            tint = QTextEdit.ExtraSelection()
            tint.format = QTextCharFormat()
            tint.format.setBackground(_TINT[severity])
            tint.format.setProperty(QTextFormat.Property.FullWidthSelection, True)
            tint.cursor = QTextCursor(document.findBlockByNumber(line - 1))
            selections.insert(0, tint)  # under the underlines
        self._marks = marks
        self._selections = selections
        self._show_selections()

    def _show_selections(self) -> None:
        line = QTextEdit.ExtraSelection()
        line.format = QTextCharFormat()
        line.format.setBackground(_CURSOR_LINE)
        line.format.setProperty(QTextFormat.Property.FullWidthSelection, True)
        line.cursor = QTextCursor(self.textCursor().block())
        self._cursor_line = self.textCursor().blockNumber() + 1
        # Under a problem line's tint: the problem is what the line has to say first.
        self.setExtraSelections([line, *self._selections])

    def cursor_line_marked(self) -> int:
        """The 1-based line drawn as the cursor's (for tests)."""
        return self._cursor_line

    def marks(self) -> dict[int, Severity]:
        """1-based line -> the most severe finding marked on it."""
        return dict(self._marks)

    def messages_at(self, line: int) -> list[str]:
        """The findings' messages on 1-based `line`, in the window's language."""
        lang = message_language()
        return [f"{f.code} {f.message.pick(lang)}" for f in self._findings if f.line == line]

    def viewportEvent(self, event: QEvent) -> bool:
        # The pointer over a marked line says what is wrong there, as the form's field does.
        if event.type() == QEvent.Type.ToolTip:
            assert isinstance(event, QHelpEvent)
            messages = self.messages_at(self.cursorForPosition(event.pos()).blockNumber() + 1)
            if messages:
                QToolTip.showText(event.globalPos(), "\n".join(messages), self.viewport())
            else:
                QToolTip.hideText()
            return True
        return super().viewportEvent(event)


def _common_prefix(a: str, b: str) -> int:
    n = min(len(a), len(b))
    i = 0
    while i < n and a[i] == b[i]:
        i += 1
    return i


def _common_suffix(a: str, b: str) -> int:
    n = min(len(a), len(b))
    i = 0
    while i < n and a[-1 - i] == b[-1 - i]:
        i += 1
    return i


def _utf16(text: str) -> int:
    """Qt's positions count UTF-16 units: a character outside the BMP is two."""
    return len(text.encode("utf-16-le")) // 2
