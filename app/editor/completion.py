"""Completion in a code view: instructions, keywords, the file's labels and registers, each with its help.

The popup opens on Ctrl+Space, or by itself once a word starts with two letters. A keystroke costs a
flag and, after a typed character, a look at the text before the cursor on its line; the labels are read
from the text only when the popup opens."""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator

from PySide6.QtCore import QEvent, QObject, QPoint, Qt, Slot
from PySide6.QtGui import QKeyEvent, QStandardItem, QStandardItemModel, QTextCursor
from PySide6.QtWidgets import QCompleter, QPlainTextEdit, QToolTip

from app.editor.hover_help import tooltip_html, window_language
from app.findings import Text
from app.program.instruction_help import (
    INSTRUCTIONS,
    KEYWORDS,
    LABEL,
    SETTINGS,
    Help,
    register_help,
)
from app.program.lexer import lex_line
from app.program.line_checks import REGISTER_MAX, UNASSIGNED_REGISTERS
from app.program.tokens import TokenKind

MIN_PREFIX = 2  # letters that start a word before the popup opens by itself
_WORD_BEFORE = re.compile(r"\w+$")
_UNSUPPORTED = frozenset({"G02", "G03", "G04"})  # read but flagged by the checker: not offered
_ACCEPT_KEYS = frozenset({Qt.Key.Key_Return, Qt.Key.Key_Enter, Qt.Key.Key_Tab})
_KIND_ROLE = Qt.ItemDataRole.UserRole + 1


def completion_words() -> Iterator[tuple[str, Help | Text, str]]:
    """(word, help, kind) of everything offered but the labels, in the popup's order: instructions,
    keywords and settings (not the one-letter T I O X …), then the registers that exist and are assigned."""
    for code, found in INSTRUCTIONS.items():
        if code not in _UNSUPPORTED:
            yield code, found, "instruction"
    for word, found in KEYWORDS.items():
        if word != "ENC":  # ENC… is a family of the encoder's own commands, not one word
            yield word, found, "keyword"
    for word, found in SETTINGS.items():
        if len(word) >= MIN_PREFIX:
            yield word, found, "setting"
    for index in range(REGISTER_MAX + 1):
        if not any(low <= index <= high for low, high in UNASSIGNED_REGISTERS):
            yield f"V{index}", register_help(index), "register"


def labels_in(text: str) -> list[str]:
    """The labels `G08 NAME:` defined in a program's text, in order, each once."""
    found: dict[str, None] = {}
    for line in text.splitlines():
        if ":" not in line:  # most lines: no label, no lexing
            continue
        for token in lex_line(line):
            if token.kind is TokenKind.LABEL_DEF:
                found.setdefault(str(token.value))
    return list(found)


class ProgramCompleter(QObject):
    """Completion for one CodeView; `language` gives the tooltips' language when the popup opens."""

    def __init__(self, view: QPlainTextEdit, language: Callable[[], str] = window_language) -> None:
        super().__init__(view)
        self._view = view
        self._language = language
        self._built_for: str | None = None
        self._label_rows = 0  # label rows, right after the instructions and keywords
        self._first_label_row = 0
        self._typed = False  # the last key typed a character: look whether a word is being written
        self._prefix = ""
        self._labels_read_at: tuple[int, int] | None = None  # (line, column) of the word they were read for
        self.model = QStandardItemModel(self)
        self.completer = QCompleter(self.model, self)
        self.completer.setWidget(view)
        self.completer.setCompletionMode(QCompleter.CompletionMode.PopupCompletion)
        self.completer.setCaseSensitivity(Qt.CaseSensitivity.CaseInsensitive)
        self.completer.setModelSorting(QCompleter.ModelSorting.UnsortedModel)
        self.completer.setFilterMode(Qt.MatchFlag.MatchStartsWith)
        self.completer.setMaxVisibleItems(10)
        self.completer.highlighted[str].connect(self._show_detail)
        # After QCompleter's own filter, so this one runs first: Enter and Tab complete instead of reaching
        # the text (QCompleter hands every key to the view before its own default handling).
        self.completer.popup().installEventFilter(self)
        view.installEventFilter(self)
        view.cursorPositionChanged.connect(self._on_cursor_moved)

    @property
    def popup_visible(self) -> bool:
        return self.completer.popup().isVisible()

    def detail(self, word: str) -> str | None:
        """The help of an item of the popup (as its tooltip shows it, without the markup)."""
        self._ensure_model()
        for row in range(self.model.rowCount()):
            item = self.model.item(row)
            if item.text() == word:
                return item.data(Qt.ItemDataRole.UserRole)
        return None

    def completions(self) -> list[str]:
        """What the popup offers for the word being typed."""
        model = self.completer.completionModel()
        return [model.index(row, 0).data() for row in range(model.rowCount())]

    # --- the model -----------------------------------------------------------------------------------

    def _ensure_model(self) -> None:
        language = self._language()
        if language == self._built_for:
            return
        self.model.clear()
        self._label_rows = 0
        for word, found, kind in completion_words():
            self.model.appendRow(_item(word, found.pick(language), kind))
            if kind != "register":
                self._first_label_row = self.model.rowCount()
        self._built_for = language

    def _refresh_labels(self) -> None:
        self._ensure_model()
        if self._label_rows:
            self.model.removeRows(self._first_label_row, self._label_rows)
        labels = labels_in(self._view.toPlainText())
        help_text = LABEL.pick(self._built_for or "en")
        for offset, name in enumerate(labels):
            self.model.insertRow(self._first_label_row + offset, _item(name, help_text, "label"))
        self._label_rows = len(labels)

    # --- opening, following the typing, inserting -------------------------------------------------

    def open_popup(self, forced: bool = True) -> bool:
        """Open the popup for the word before the cursor (`forced`: also for a short or no word, Ctrl+Space).
        False where nothing is offered."""
        prefix = self._word_before_cursor()
        if not forced and not _opens_by_itself(prefix):
            self.completer.popup().hide()
            return False
        cursor = self._view.textCursor()
        word = (cursor.blockNumber(), cursor.positionInBlock() - len(prefix))
        # The labels once per word typed: while a word that matches nothing grows, the text is not read
        # again at each key (a 10,000-line file takes milliseconds).
        if forced or (not self.popup_visible and word != self._labels_read_at):
            self._refresh_labels()
            self._labels_read_at = word
        return self._show(prefix, forced)

    def _show(self, prefix: str, forced: bool) -> bool:
        self._prefix = prefix
        self.completer.setCompletionPrefix(prefix)
        count = self.completer.completionCount()
        exact_only = count == 1 and self.completer.currentCompletion().upper() == prefix.upper()
        if count == 0 or (exact_only and not forced):
            self.completer.popup().hide()
            return False
        popup = self.completer.popup()
        popup.setCurrentIndex(self.completer.completionModel().index(0, 0))
        rect = self._view.cursorRect()
        rect.setWidth(popup.sizeHintForColumn(0) + popup.verticalScrollBar().sizeHint().width() + 8)
        self.completer.complete(rect)
        return True

    def _word_before_cursor(self) -> str:
        cursor = self._view.textCursor()
        before = cursor.block().text()[: cursor.positionInBlock()]
        found = _WORD_BEFORE.search(before)
        return found.group() if found is not None else ""

    @Slot()
    def _on_cursor_moved(self) -> None:
        if not (self._typed or self.popup_visible):
            return  # the cost of every other keystroke and click
        typed, self._typed = self._typed, False
        if self.popup_visible:
            prefix = self._word_before_cursor()
            if not prefix:
                self.completer.popup().hide()
            else:
                self._show(prefix, forced=False)
        elif typed:
            self.open_popup(forced=False)

    def insert(self, word: str) -> None:
        """Replace the word before the cursor (the popup's prefix) with `word`."""
        cursor = self._view.textCursor()
        prefix = self._word_before_cursor()
        cursor.movePosition(
            QTextCursor.MoveOperation.Left, QTextCursor.MoveMode.KeepAnchor, _utf16_len(prefix)
        )
        cursor.insertText(word)
        self._view.setTextCursor(cursor)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        kind = event.type()
        if not isinstance(event, QKeyEvent):
            return False
        if watched is self._view and kind == QEvent.Type.KeyPress:
            if event.key() == Qt.Key.Key_Space and event.modifiers() == Qt.KeyboardModifier.ControlModifier:
                self.open_popup(forced=True)
                return True
            text = event.text()
            self._typed = bool(text) and (text.isalnum() or text == "_")
            return False
        accept = event.key() in _ACCEPT_KEYS and event.modifiers() == Qt.KeyboardModifier.NoModifier
        if (
            watched is self.completer.popup()
            and kind == QEvent.Type.KeyPress
            and accept
            and self.popup_visible
        ):
            index = self.completer.popup().currentIndex()
            self.completer.popup().hide()
            if index.isValid():
                self.insert(index.data())
            return True
        # Esc is never taken here: the window's emergency stop has it (QCompleter hides the popup on an Esc
        # that no shortcut took).
        return False

    @Slot(str)
    def _show_detail(self, word: str) -> None:
        # Keys move through the list without a mouse to hover: the current item's help beside the popup.
        popup = self.completer.popup()
        index = popup.currentIndex()
        tip = index.data(Qt.ItemDataRole.ToolTipRole) if index.isValid() else None
        if tip and popup.isVisible():
            top = popup.visualRect(index).top()
            QToolTip.showText(popup.mapToGlobal(QPoint(popup.width(), top)), tip, popup)


def _opens_by_itself(prefix: str) -> bool:
    """Two letters start the word: `MO`, `PI`, `_h`. Not `G0`, `V1`, `J1`: a technician types those on
    every line, where a popup would cost each line a few milliseconds and be in the way (Ctrl+Space
    offers them)."""
    head = prefix[:MIN_PREFIX]
    return len(head) == MIN_PREFIX and all(c.isalpha() or c == "_" for c in head)


def _item(word: str, help_text: str, kind: str) -> QStandardItem:
    item = QStandardItem(word)
    item.setEditable(False)
    item.setData(help_text, Qt.ItemDataRole.UserRole)
    item.setToolTip(tooltip_html(help_text))
    item.setData(kind, _KIND_ROLE)
    return item


def _utf16_len(text: str) -> int:
    return len(text.encode("utf-16-le")) // 2
