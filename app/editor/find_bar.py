"""The find and replace bar under a code view: plain text, whole words or regular expressions, matches marked.

Esc and the emergency stop: Esc is the window's emergency stop (an application shortcut). The bar closes
on an Esc that reaches it, and an Esc reaches it only where no shortcut took it: so inside the main window
Esc always stops the arm and the bar stays open (its close button closes it). `close_on_escape` may let
the bar take Esc first, and the window passes "no controller connected" there, never more: an Esc meant
to stop a moving arm must not be spent on closing a search."""

from __future__ import annotations

import re
from bisect import bisect_left
from collections.abc import Callable
from dataclasses import dataclass

from PySide6.QtCore import QEvent, Qt, QTimer, Slot
from PySide6.QtGui import QAction, QColor, QKeyEvent, QKeySequence, QTextCursor
from PySide6.QtWidgets import (
    QGridLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QStyle,
    QTextEdit,
    QToolButton,
    QWidget,
)

from app.editor.code_view import CodeView
from app.editor.columns import utf16_positions

# More marks than this slow every repaint (extra selections are drawn per keystroke); the count and the
# next/previous steps still cover every match, only the ones farthest from the cursor go unmarked.
MAX_MARKS = 1000
RECOUNT_MS = 200  # after an edit, the matches are found again once typing pauses this long
MATCH_COLOUR = QColor("#ffcc80")
_ERROR = "#d32f2f"


@dataclass(frozen=True, slots=True)
class SearchOptions:
    case_sensitive: bool = False
    whole_word: bool = False
    regex: bool = False


def compile_search(text: str, options: SearchOptions) -> re.Pattern[str]:
    """The pattern for `text` (Python `re` syntax where `options.regex`); raises re.error where invalid."""
    pattern = text if options.regex else re.escape(text)
    if options.whole_word:
        pattern = rf"(?<!\w)(?:{pattern})(?!\w)"
    flags = re.MULTILINE | (0 if options.case_sensitive else re.IGNORECASE)
    return re.compile(pattern, flags)


def find_spans(text: str, pattern: re.Pattern[str]) -> list[tuple[int, int]]:
    """[start, end) of each non-empty match in `text`, in Python indices (empty matches mark nothing)."""
    return [m.span() for m in pattern.finditer(text) if m.end() > m.start()]


class FindBar(QWidget):
    """Find (Ctrl+F), replace (Ctrl+H), next and previous (F3, Shift+F3) in one CodeView. Its shortcuts
    are added to `shortcuts_on` (the editor holding the view) so that they work from the view too."""

    def __init__(self, view: CodeView, shortcuts_on: QWidget, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._view = view
        self._pattern: re.Pattern[str] | None = None
        self._starts: list[int] = []  # document positions (UTF-16) of the matches, ascending
        self._ends: list[int] = []
        self._stale = False  # the text changed since the matches were found
        self.close_on_escape: Callable[[], bool] | None = None

        self.find_field = QLineEdit(self)
        self.find_field.setPlaceholderText(self.tr("Find"))
        self.find_field.setClearButtonEnabled(True)
        self.replace_field = QLineEdit(self)
        self.replace_field.setPlaceholderText(self.tr("Replace with"))
        self.previous_button = self._tool(
            self.tr("Previous match (Shift+F3)"), QStyle.StandardPixmap.SP_ArrowUp
        )
        self.next_button = self._tool(self.tr("Next match (F3)"), QStyle.StandardPixmap.SP_ArrowDown)
        self.case_button = self._toggle("Aa", self.tr("Match case"))
        self.word_button = self._toggle("W", self.tr("Whole word"))
        self.regex_button = self._toggle(".*", self.tr("Regular expression (Python syntax)"))
        self.close_button = self._tool(
            self.tr("Close the find bar"), QStyle.StandardPixmap.SP_DialogCloseButton
        )
        self.status = QLabel(self)
        # A long error message must not widen the editor (and the window): it is cut, whole in the tooltip.
        self.status.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.status.setMinimumWidth(self.fontMetrics().horizontalAdvance("0000 of 0000") + 8)
        self.replace_button = QPushButton(self.tr("Replace"), self)
        self.replace_all_button = QPushButton(self.tr("Replace all"), self)

        grid = QGridLayout(self)
        grid.setContentsMargins(4, 2, 4, 2)
        grid.setVerticalSpacing(2)
        grid.addWidget(self.find_field, 0, 0)
        grid.addWidget(self.previous_button, 0, 1)
        grid.addWidget(self.next_button, 0, 2)
        grid.addWidget(self.case_button, 0, 3)
        grid.addWidget(self.word_button, 0, 4)
        grid.addWidget(self.regex_button, 0, 5)
        grid.addWidget(self.status, 0, 6)
        grid.addWidget(self.close_button, 0, 7)
        grid.addWidget(self.replace_field, 1, 0)
        grid.addWidget(self.replace_button, 1, 1, 1, 3)
        grid.addWidget(self.replace_all_button, 1, 4, 1, 3)
        grid.setColumnStretch(0, 3)
        grid.setColumnStretch(6, 1)
        self._replace_row = (self.replace_field, self.replace_button, self.replace_all_button)

        self.find_field.textChanged.connect(self._on_pattern_edited)
        self.find_field.returnPressed.connect(self.find_next)
        self.replace_field.returnPressed.connect(self.replace_one)
        for button in (self.case_button, self.word_button, self.regex_button):
            button.toggled.connect(self._on_pattern_edited)
        self.previous_button.clicked.connect(self.find_previous)
        self.next_button.clicked.connect(self.find_next)
        self.close_button.clicked.connect(self.close_bar)
        self.replace_button.clicked.connect(self.replace_one)
        self.replace_all_button.clicked.connect(self.replace_all)
        self._recount = QTimer(self)
        self._recount.setSingleShot(True)
        self._recount.setInterval(RECOUNT_MS)
        self._recount.timeout.connect(self._refresh)
        view.document().contentsChanged.connect(self._on_text_edited)
        view.cursorPositionChanged.connect(self._show_count)

        self.find_action = self._shortcut(shortcuts_on, self.tr("Find…"), "Ctrl+F", self.open_find)
        self.replace_action = self._shortcut(shortcuts_on, self.tr("Replace…"), "Ctrl+H", self.open_replace)
        self.next_action = self._shortcut(shortcuts_on, self.tr("Find next"), "F3", self.find_next)
        self.previous_action = self._shortcut(
            shortcuts_on, self.tr("Find previous"), "Shift+F3", self.find_previous
        )
        self.hide()

    def _tool(self, tip: str, icon: QStyle.StandardPixmap) -> QToolButton:
        button = QToolButton(self)
        button.setIcon(self.style().standardIcon(icon))
        button.setToolTip(tip)
        button.setAccessibleName(tip)
        button.setAutoRaise(True)
        return button

    def _toggle(self, text: str, tip: str) -> QToolButton:
        button = QToolButton(self)
        button.setText(text)
        button.setToolTip(tip)
        button.setAccessibleName(tip)
        button.setCheckable(True)
        button.setAutoRaise(True)
        return button

    def _shortcut(self, host: QWidget, text: str, keys: str, slot: object) -> QAction:
        action = QAction(text, host)
        action.setShortcut(QKeySequence(keys))
        # Only in the editor holding the focus: several editors (tabs) each have their own bar.
        action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        action.triggered.connect(slot)
        host.addAction(action)
        return action

    # --- opening and closing ------------------------------------------------------------------------

    @property
    def options(self) -> SearchOptions:
        return SearchOptions(
            self.case_button.isChecked(), self.word_button.isChecked(), self.regex_button.isChecked()
        )

    def set_options(self, options: SearchOptions) -> None:
        self.case_button.setChecked(options.case_sensitive)
        self.word_button.setChecked(options.whole_word)
        self.regex_button.setChecked(options.regex)

    @Slot()
    def open_find(self) -> None:
        """Show the bar (without the replace row), the selection or the word at the cursor as the text."""
        self._open(replace=False)

    @Slot()
    def open_replace(self) -> None:
        self._open(replace=True)

    def _open(self, replace: bool) -> None:
        for widget in self._replace_row:
            widget.setVisible(replace)
        selected = self._view.textCursor().selectedText()
        if selected and "\u2029" not in selected:  # a selection across lines is no search text
            self.find_field.setText(selected)
        self.show()
        self._refresh()
        self.find_field.setFocus()
        self.find_field.selectAll()

    @Slot()
    def close_bar(self) -> None:
        """Hide the bar and its marks; the focus goes back to the text, the last match stays selected."""
        self.hide()
        self._recount.stop()
        self._view.show_search_marks([])
        self._view.setFocus()

    def event(self, event: QEvent) -> bool:
        # An Esc is taken before the shortcuts only where the window says that is safe (see the module).
        if (
            event.type() == QEvent.Type.ShortcutOverride
            and isinstance(event, QKeyEvent)
            and event.key() == Qt.Key.Key_Escape
            and self.close_on_escape is not None
            and self.close_on_escape()
        ):
            event.accept()
            return True
        return super().event(event)

    def keyPressEvent(self, event: QKeyEvent) -> None:
        if event.key() == Qt.Key.Key_Escape:
            self.close_bar()
            return
        super().keyPressEvent(event)

    # --- the matches ---------------------------------------------------------------------------------

    def match_count(self) -> int:
        self._ensure_fresh()
        return len(self._starts)

    def matches(self) -> list[tuple[int, int]]:
        """[start, end) document positions of every match."""
        self._ensure_fresh()
        return list(zip(self._starts, self._ends, strict=True))

    def current_index(self) -> int | None:
        """0-based index of the match that is the view's selection, or None."""
        cursor = self._view.textCursor()
        i = bisect_left(self._starts, cursor.selectionStart())
        if i < len(self._starts) and (self._starts[i], self._ends[i]) == (
            cursor.selectionStart(),
            cursor.selectionEnd(),
        ):
            return i
        return None

    @Slot()
    def _on_pattern_edited(self) -> None:
        self._refresh()
        if self._starts:
            # As you type, the first match from where the selection starts (so a match stays selected).
            self._select(self._first_from(self._view.textCursor().selectionStart()))

    @Slot()
    def _on_text_edited(self) -> None:
        if not self.isHidden() and self._pattern is not None:
            self._stale = True
            self._recount.start()  # a timer restart: the search waits until typing pauses

    def _ensure_fresh(self) -> None:
        if self._stale:
            self._refresh()

    @Slot()
    def _refresh(self) -> None:
        """Compile the pattern and find every match; an invalid pattern is said in red, nothing raises."""
        self._recount.stop()
        self._stale = False
        self._starts, self._ends = [], []
        self._pattern = None
        text = self.find_field.text()
        if not text or self.isHidden():
            self._set_error(None)
            self._view.show_search_marks([])
            self._show_count()
            return
        try:
            self._pattern = compile_search(text, self.options)
        except re.error as exc:
            self._set_error(self.tr("Invalid pattern: {error}").format(error=str(exc)))
            self._view.show_search_marks([])
            return
        self._set_error(None)
        plain = self._view.toPlainText()
        spans = find_spans(plain, self._pattern)
        positions = utf16_positions(plain)
        if positions is not None:
            spans = [(positions[a], positions[b]) for a, b in spans]
        self._starts = [a for a, _ in spans]
        self._ends = [b for _, b in spans]
        self._mark()
        self._show_count()

    def _mark(self) -> None:
        """Marks for the matches nearest the cursor, MAX_MARKS at most."""
        centre = bisect_left(self._starts, self._view.textCursor().position())
        first = max(0, min(centre - MAX_MARKS // 2, len(self._starts) - MAX_MARKS))
        document = self._view.document()
        marks = []
        for start, end in zip(
            self._starts[first : first + MAX_MARKS], self._ends[first : first + MAX_MARKS], strict=True
        ):
            selection = QTextEdit.ExtraSelection()
            selection.format.setBackground(MATCH_COLOUR)
            selection.cursor = QTextCursor(document)
            selection.cursor.setPosition(start)
            selection.cursor.setPosition(end, QTextCursor.MoveMode.KeepAnchor)
            marks.append(selection)
        self._view.show_search_marks(marks)

    def _set_error(self, message: str | None) -> None:
        red = f"color: {_ERROR};" if message is not None else ""
        self.find_field.setStyleSheet(f"QLineEdit {{ {red} }}" if red else "")
        self.status.setStyleSheet(red)
        if message is not None:
            self.status.setText(message)
            self.status.setToolTip(message)
        else:
            self.status.setToolTip("")

    @Slot()
    def _show_count(self) -> None:
        if self.isHidden() or self._pattern is None:
            if self._pattern is None and not self.find_field.text():
                self.status.setText("")
            return
        total = len(self._starts)
        current = self.current_index()
        if total == 0:
            text = self.tr("No matches")
        elif current is None:
            text = self.tr("{total} matches").format(total=total)
        else:
            text = self.tr("{current} of {total}").format(current=current + 1, total=total)
        self.status.setText(text)
        self.status.setToolTip(text)

    # --- moving ---------------------------------------------------------------------------------------

    def _first_from(self, position: int) -> int:
        i = bisect_left(self._starts, position)
        return i if i < len(self._starts) else 0  # past the last match: from the top again

    def _select(self, index: int) -> None:
        cursor = QTextCursor(self._view.document())
        cursor.setPosition(self._starts[index])
        cursor.setPosition(self._ends[index], QTextCursor.MoveMode.KeepAnchor)
        self._view.setTextCursor(cursor)
        self._view.ensureCursorVisible()
        self._show_count()

    @Slot()
    def find_next(self) -> None:
        if self.isHidden():
            self.open_find()
        self._ensure_fresh()
        if self._starts:
            cursor = self._view.textCursor()
            self._select(
                self._first_from(cursor.selectionEnd() if cursor.hasSelection() else cursor.position())
            )

    @Slot()
    def find_previous(self) -> None:
        if self.isHidden():
            self.open_find()
        self._ensure_fresh()
        if self._starts:
            i = bisect_left(self._starts, self._view.textCursor().selectionStart()) - 1
            self._select(i if i >= 0 else len(self._starts) - 1)  # before the first: from the bottom

    # --- replacing --------------------------------------------------------------------------------

    def _replacement(self, match: re.Match[str]) -> str:
        """What replaces `match`: the replace field, with `\\1` and `\\g<name>` expanded for a regular
        expression; raises re.error for a bad group reference."""
        template = self.replace_field.text()
        return match.expand(template) if self.options.regex else template

    @Slot()
    def replace_one(self) -> None:
        """Replace the selected match, then select the next; without a match selected, find the next."""
        self._ensure_fresh()
        index = self.current_index()
        if index is None:
            self.find_next()
            return
        cursor = self._view.textCursor()
        plain = self._view.toPlainText()
        positions = utf16_positions(plain)
        start = (
            cursor.selectionStart() if positions is None else bisect_left(positions, cursor.selectionStart())
        )
        # Matched again in the whole text, so that look-arounds and anchors see what is around the match.
        match = self._pattern.search(plain, start) if self._pattern is not None else None
        if match is None or match.start() != start:
            self.find_next()
            return
        try:
            replacement = self._replacement(match)
        except re.error as exc:
            self._set_error(self.tr("Invalid replacement: {error}").format(error=str(exc)))
            return
        end = cursor.selectionStart() + len(replacement.encode("utf-16-le")) // 2
        cursor.insertText(replacement)
        self._refresh()
        if self._starts:
            self._select(self._first_from(end))

    @Slot()
    def replace_all(self) -> int:
        """Replace every match as one step to undo; the number replaced (nothing where the replacement is
        invalid: it is said in red)."""
        self._ensure_fresh()
        if not self._starts or self._pattern is None:
            return 0
        document = self._view.document()
        plain = self._view.toPlainText()
        positions = utf16_positions(plain)
        try:
            # All replacements first: a bad group reference leaves the text untouched.
            edits = []
            for match in self._pattern.finditer(plain):
                start, end = match.span()
                if end > start:
                    if positions is not None:
                        start, end = positions[start], positions[end]
                    edits.append((start, end, self._replacement(match)))
        except re.error as exc:
            self._set_error(self.tr("Invalid replacement: {error}").format(error=str(exc)))
            return 0
        cursor = QTextCursor(document)
        cursor.beginEditBlock()
        for start, end, replacement in reversed(edits):  # from the end: earlier positions stay valid
            cursor.setPosition(start)
            cursor.setPosition(end, QTextCursor.MoveMode.KeepAnchor)
            cursor.insertText(replacement)
        cursor.endEditBlock()
        self._refresh()
        self.status.setText(self.tr("{count} replaced").format(count=len(edits)))
        return len(edits)
