"""The code view: a plain-text editor with line numbers, marks of findings, comments, go to line and zoom."""

from __future__ import annotations

from collections.abc import Iterable

from PySide6.QtCore import QRect, QSize, Qt, Signal, Slot
from PySide6.QtGui import (
    QAction,
    QColor,
    QFontDatabase,
    QKeySequence,
    QPainter,
    QPaintEvent,
    QTextCharFormat,
    QTextCursor,
    QTextDocument,
    QTextFormat,
    QWheelEvent,
)
from PySide6.QtWidgets import QInputDialog, QPlainTextDocumentLayout, QPlainTextEdit, QTextEdit, QWidget

from app.editor.columns import utf16_positions
from app.findings import Finding, Severity
from app.program.lexer import lex_line

COMMENT = "//"
ZOOM_RANGE = (-6, 24)  # steps of one point from the starting size
# Beyond this many underlines the extra selections cost more per keystroke than they help: the gutter
# marks and the problems list still show every finding.
MAX_UNDERLINES = 2000
_CURRENT_LINE = QColor("#fff8d6")
_RUN_LINE = QColor("#c8e6c9")  # the line a running program executes (run monitor): green, not the cursor's
_MARK = {Severity.ERROR: QColor("#d32f2f"), Severity.WARNING: QColor("#f9a825")}
_GUTTER_PAD = 4  # px either side of the numbers
_MARK_WIDTH = 4  # px: the coloured bar of a line with findings


class _DocumentLayout(QPlainTextDocumentLayout):
    """Qt's plain-text layout, repainting only the line where a change stays within one line."""

    def documentChanged(self, position: int, removed: int, added: int) -> None:
        # This Qt takes a change to reach `removed + added` characters from its start. A key typed in a
        # coloured line is merged with the highlighter's recolouring of that line (removed and added both
        # about its length), so the change seemed to reach into the next lines and the whole view was
        # repainted on every key (~10 ms). What the text now holds is `added` characters from `position`,
        # as later Qt counts it; a change in the number of lines is told apart by Qt all the same.
        super().documentChanged(position, 0, max(1, added))


class _Gutter(QWidget):
    """The line-number area at the view's left, painted by the view."""

    def __init__(self, view: CodeView) -> None:
        super().__init__(view)
        self._view = view

    def sizeHint(self) -> QSize:
        return QSize(self._view.gutter_width(), 0)

    def paintEvent(self, event: QPaintEvent) -> None:
        self._view.paint_gutter(event)


class CodeView(QPlainTextEdit):
    """Edits one program's text. Findings shown by `show_findings` are wavy underlines and gutter marks."""

    zoom_changed = Signal(int)  # the zoom step, 0 at the starting size

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        document = QTextDocument(self)
        self._layout = _DocumentLayout(document)  # held here too: its override lives in this wrapper
        document.setDocumentLayout(self._layout)
        self.setDocument(document)
        self.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))
        self.setLineWrapMode(QPlainTextEdit.LineWrapMode.NoWrap)
        self._zoom = 0
        self._marks: dict[int, Severity] = {}  # 0-based block number → the most severe finding there
        self._underlines: list[QTextEdit.ExtraSelection] = []
        self._search_marks: list[QTextEdit.ExtraSelection] = []  # the find bar's matches
        self._run_line: int | None = None  # 0-based block the run monitor shows executing
        self._highlighted_line = -1  # the 0-based block the current line's highlight was put on
        self.gutter = _Gutter(self)
        self.blockCountChanged.connect(self._fit_gutter)
        self.updateRequest.connect(self._scroll_gutter)
        self.cursorPositionChanged.connect(self._on_cursor_moved)
        self._fit_gutter()
        self._refresh_selections()
        self.toggle_comment_action = self._action(self.tr("Toggle comment"), "Ctrl+/", self.toggle_comment)
        self.go_to_line_action = self._action(self.tr("Go to line…"), "Ctrl+G", self.ask_line)
        self.zoom_in_action = self._action(self.tr("Zoom in"), "Ctrl+=", self.zoom_in)
        self.zoom_in_action.setShortcuts([QKeySequence("Ctrl+="), QKeySequence("Ctrl++")])
        self.zoom_out_action = self._action(self.tr("Zoom out"), "Ctrl+-", self.zoom_out)
        self.zoom_reset_action = self._action(self.tr("Reset zoom"), "Ctrl+0", self.reset_zoom)

    def _action(self, text: str, keys: str, slot: object) -> QAction:
        action = QAction(text, self)
        action.setShortcut(QKeySequence(keys))
        action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        action.triggered.connect(slot)
        self.addAction(action)
        return action

    # --- lines --------------------------------------------------------------------------------------

    def go_to_line(self, number: int) -> None:
        """The cursor to the start of 1-based line `number` (clamped to the text), kept in view."""
        block = self.document().findBlockByNumber(max(0, min(number, self.blockCount()) - 1))
        cursor = QTextCursor(block)
        self.setTextCursor(cursor)
        self.centerCursor()
        self.setFocus()

    def go_to(self, line: int, col: int) -> None:
        """The cursor to 1-based `line` and `col` (a finding's place, columns as Python counts them)."""
        self.go_to_line(line)
        cursor = self.textCursor()
        text = cursor.block().text()
        positions = utf16_positions(text)
        index = max(0, min(col - 1, len(text)))
        cursor.setPosition(cursor.block().position() + (index if positions is None else positions[index]))
        self.setTextCursor(cursor)

    @Slot()
    def ask_line(self) -> None:
        line, ok = QInputDialog.getInt(
            self,
            self.tr("Go to line"),
            self.tr("Line (1–%1):").replace("%1", str(self.blockCount())),
            self.textCursor().blockNumber() + 1,
            1,
            self.blockCount(),
        )
        if ok:
            self.go_to_line(line)

    @Slot()
    def toggle_comment(self) -> None:
        """`//` added before every selected line (the current one without a selection), or taken away where
        each non-blank one has it already: one step to undo."""
        cursor = self.textCursor()
        document = self.document()
        first = document.findBlock(cursor.selectionStart())
        last = document.findBlock(cursor.selectionEnd())
        if cursor.hasSelection() and last.position() == cursor.selectionEnd() and last != first:
            last = last.previous()  # a selection ending at a line's start leaves that line alone
        blocks = [first]
        while blocks[-1] != last and blocks[-1].next().isValid():
            blocks.append(blocks[-1].next())
        texts = [b.text() for b in blocks]
        filled = [t for t in texts if t.strip()]
        if not filled:
            return
        remove = all(t.lstrip().startswith(COMMENT) for t in filled)
        indent = min(len(t) - len(t.lstrip()) for t in filled)
        edit = QTextCursor(document)
        edit.beginEditBlock()
        for block, text in zip(blocks, texts, strict=True):
            if not text.strip():
                continue
            if remove:
                at = len(text) - len(text.lstrip())
                length = len(COMMENT) + (1 if text[at + len(COMMENT) : at + len(COMMENT) + 1] == " " else 0)
                edit.setPosition(block.position() + at)
                edit.setPosition(block.position() + at + length, QTextCursor.MoveMode.KeepAnchor)
                edit.removeSelectedText()
            else:
                edit.setPosition(block.position() + indent)
                edit.insertText(COMMENT + " ")
        edit.endEditBlock()

    # --- zoom ---------------------------------------------------------------------------------------

    @property
    def zoom(self) -> int:
        return self._zoom

    def set_zoom(self, step: int) -> None:
        step = max(ZOOM_RANGE[0], min(step, ZOOM_RANGE[1]))
        if step == self._zoom:
            return
        if step > self._zoom:
            self.zoomIn(step - self._zoom)
        else:
            self.zoomOut(self._zoom - step)
        self._zoom = step
        self._fit_gutter()
        self.zoom_changed.emit(step)

    @Slot()
    def zoom_in(self) -> None:
        self.set_zoom(self._zoom + 1)

    @Slot()
    def zoom_out(self) -> None:
        self.set_zoom(self._zoom - 1)

    @Slot()
    def reset_zoom(self) -> None:
        self.set_zoom(0)

    def wheelEvent(self, event: QWheelEvent) -> None:
        # QPlainTextEdit zooms on Ctrl + wheel only when read-only; an editor should too when editable.
        if event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            delta = event.angleDelta().y()
            if delta:
                self.set_zoom(self._zoom + (1 if delta > 0 else -1))
            event.accept()
            return
        super().wheelEvent(event)

    # --- findings -----------------------------------------------------------------------------------

    def show_findings(self, findings: Iterable[Finding]) -> None:
        """Underline each finding and mark its line in the gutter; the findings of an earlier call go."""
        document = self.document()
        marks: dict[int, Severity] = {}
        underlines: list[QTextEdit.ExtraSelection] = []
        formats = {severity: _underline_format(colour) for severity, colour in _MARK.items()}
        for finding in findings:
            number = finding.line - 1
            block = document.findBlockByNumber(number)
            if not block.isValid():
                continue
            if marks.get(number) is not Severity.ERROR:
                marks[number] = finding.severity
            if len(underlines) >= MAX_UNDERLINES:
                continue
            text = block.text()
            start, end = _span(text, finding)
            positions = utf16_positions(text)
            if positions is not None:
                start, end = positions[start], positions[end]
            selection = QTextEdit.ExtraSelection()
            selection.cursor = QTextCursor(document)
            selection.cursor.setPosition(block.position() + start)
            selection.cursor.setPosition(block.position() + end, QTextCursor.MoveMode.KeepAnchor)
            selection.format = formats[finding.severity]
            underlines.append(selection)
        self._marks = marks
        self._underlines = underlines
        self._refresh_selections()
        self.gutter.update()

    def marks(self) -> dict[int, Severity]:
        """The gutter's marks: 1-based line → the most severe finding on it."""
        return {number + 1: severity for number, severity in self._marks.items()}

    def underlines(self) -> list[tuple[int, int, int, Severity]]:
        """Each underline as (1-based line, 0-based start, end in the line's UTF-16 units, severity)."""
        out = []
        for selection in self._underlines:
            cursor = selection.cursor
            block = self.document().findBlock(cursor.selectionStart())
            colour = selection.format.underlineColor()
            severity = next(s for s, c in _MARK.items() if c == colour)
            start = cursor.selectionStart() - block.position()
            out.append((block.blockNumber() + 1, start, cursor.selectionEnd() - block.position(), severity))
        return out

    @Slot()
    def _on_cursor_moved(self) -> None:
        # Typing within a line leaves its highlight where it is (its cursor and the underlines' move with
        # the text by themselves): handing Qt a couple of thousand underlines again costs ~2 ms a key.
        if self.textCursor().blockNumber() != self._highlighted_line:
            self._refresh_selections()

    def _refresh_selections(self) -> None:
        current = QTextEdit.ExtraSelection()
        current.format.setBackground(_CURRENT_LINE)
        current.format.setProperty(QTextFormat.Property.FullWidthSelection, True)
        current.cursor = self.textCursor()
        current.cursor.clearSelection()
        self._highlighted_line = current.cursor.blockNumber()
        # Matches under the underlines: a finding inside a match stays visible.
        self.setExtraSelections([current, *self._run_selection(), *self._search_marks, *self._underlines])

    def show_search_marks(self, marks: list[QTextEdit.ExtraSelection]) -> None:
        """The find bar's highlighted matches, beside the current line and the findings' underlines."""
        self._search_marks = marks
        self._refresh_selections()

    # --- the executing line (run monitor) ----------------------------------------------------------

    def show_run_line(self, number: int | None) -> None:
        """Mark 1-based line `number` as the one executing and scroll it into view (the cursor stays where
        the technician left it); None takes the mark away."""
        block = self.document().findBlockByNumber(number - 1) if number is not None else None
        self._run_line = block.blockNumber() if block is not None and block.isValid() else None
        self._refresh_selections()
        if self._run_line is not None:
            self._scroll_to_block(self._run_line)

    def run_line(self) -> int | None:
        """The 1-based line marked executing, or None."""
        return None if self._run_line is None else self._run_line + 1

    def _run_selection(self) -> list[QTextEdit.ExtraSelection]:
        if self._run_line is None:
            return []
        block = self.document().findBlockByNumber(self._run_line)
        if not block.isValid():
            return []
        selection = QTextEdit.ExtraSelection()
        selection.format.setBackground(_RUN_LINE)
        selection.format.setProperty(QTextFormat.Property.FullWidthSelection, True)
        selection.cursor = QTextCursor(block)
        return [selection]

    def _scroll_to_block(self, number: int) -> None:
        # Without wrapping a vertical scroll step is one line: the first visible line is the bar's value.
        bar = self.verticalScrollBar()
        height = max(1, self.fontMetrics().height())
        shown = max(1, self.viewport().height() // height)
        first = self.firstVisibleBlock().blockNumber()
        if not first <= number < first + shown:
            bar.setValue(max(0, number - shown // 2))

    @Slot(int, int)
    def repaint_blocks(self, first: int, last: int) -> None:
        """Repaint where 0-based blocks `first` … `last` are in view (coloured without a repaint)."""
        top = self.firstVisibleBlock().blockNumber()
        shown = self.viewport().height() // max(1, self.fontMetrics().height()) + 1
        if first <= top + shown and last >= top:
            self.viewport().update()

    # --- the gutter ---------------------------------------------------------------------------------

    def gutter_width(self) -> int:
        digits = len(str(max(1, self.blockCount())))
        return _MARK_WIDTH + 2 * _GUTTER_PAD + self.fontMetrics().horizontalAdvance("9") * max(3, digits)

    @Slot()
    def _fit_gutter(self) -> None:
        self.setViewportMargins(self.gutter_width(), 0, 0, 0)
        self._place_gutter()

    @Slot(QRect, int)
    def _scroll_gutter(self, rect: QRect, dy: int) -> None:
        if dy:
            self.gutter.scroll(0, dy)
        else:
            self.gutter.update(0, rect.y(), self.gutter.width(), rect.height())

    def resizeEvent(self, event: object) -> None:
        super().resizeEvent(event)  # type: ignore[arg-type]
        self._place_gutter()

    def _place_gutter(self) -> None:
        contents = self.contentsRect()
        self.gutter.setGeometry(
            QRect(contents.left(), contents.top(), self.gutter_width(), contents.height())
        )

    def paint_gutter(self, event: QPaintEvent) -> None:
        # Painted whole after every change of the number of lines: the loop keeps to one call per step.
        painter = QPainter(self.gutter)
        area = event.rect()
        painter.fillRect(area, self.palette().window())
        painter.setFont(self.font())
        block = self.firstVisibleBlock()
        top = round(self.blockBoundingGeometry(block).translated(self.contentOffset()).top())
        height = self.fontMetrics().height()
        width = self.gutter.width() - _GUTTER_PAD
        current = self.textCursor().blockNumber()
        number = block.blockNumber()
        plain, highlighted = QColor("#8a8a8a"), self.palette().text().color()
        painter.setPen(plain)
        first, last = area.top(), area.bottom()
        marks = self._marks
        right = Qt.AlignmentFlag.AlignRight
        bounds = self.blockBoundingRect
        while top <= last and block.isValid():
            bottom = top + round(bounds(block).height())
            if bottom >= first and block.isVisible():
                severity = marks.get(number)
                if severity is not None:
                    painter.fillRect(0, top, _MARK_WIDTH, bottom - top, _MARK[severity])
                if number == current:
                    painter.setPen(highlighted)
                    painter.drawText(0, top, width, height, right, str(number + 1))
                    painter.setPen(plain)
                else:
                    painter.drawText(0, top, width, height, right, str(number + 1))
            block = block.next()
            number += 1
            top = bottom
        painter.end()


def _underline_format(colour: QColor) -> QTextCharFormat:
    fmt = QTextCharFormat()
    fmt.setUnderlineStyle(QTextCharFormat.UnderlineStyle.SpellCheckUnderline)
    fmt.setUnderlineColor(colour)
    return fmt


def _span(text: str, finding: Finding) -> tuple[int, int]:
    """The columns [start, end) of a line that a finding is about: its fix's, else the token at its column,
    else the rest of the line (at least one character where the line has one)."""
    start = max(0, min(finding.col - 1, len(text)))
    fix = finding.fix
    if fix is not None and fix.line == finding.line and fix.end_col > fix.col:
        return max(0, min(fix.col - 1, len(text))), max(0, min(fix.end_col - 1, len(text)))
    for token in lex_line(text):
        if token.start == start:
            return start, token.end
    end = len(text.rstrip())
    if end <= start:
        start, end = max(0, min(start, len(text) - 1)), len(text)
    return start, end
