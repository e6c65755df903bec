"""Tooltips over a code view: what the instruction, keyword or register under the mouse is and does."""

from __future__ import annotations

from collections.abc import Callable
from html import escape

from PySide6.QtCore import QEvent, QLocale, QObject, QPoint
from PySide6.QtGui import QHelpEvent, QTextCursor
from PySide6.QtWidgets import QPlainTextEdit, QToolTip

from app.editor.columns import python_index, utf16_positions
from app.program.instruction_help import help_at
from app.program.lexer import lex_line


def window_language() -> str:
    """The language of the window's messages, as `Text.pick` takes it (`zh_CN` once Chinese is installed)."""
    return QLocale().name()


def tooltip_html(text: str) -> str:
    """A help text as a tooltip: its first line (the syntax) bold where it has two; rich text, so Qt wraps
    a long explanation instead of making one screen-wide line."""
    first, newline, rest = text.partition("\n")
    if not newline:
        return f"<p>{escape(text)}</p>"
    return f"<p><b>{escape(first)}</b><br>{escape(rest)}</p>"


class HoverHelp(QObject):
    """Shows the help of the token under the mouse; only the hovered line is lexed, once per tooltip."""

    def __init__(self, view: QPlainTextEdit, language: Callable[[], str] = window_language) -> None:
        super().__init__(view)
        self._view = view
        self._language = language
        view.viewport().installEventFilter(self)

    def text_at(self, point: QPoint) -> str | None:
        """The help of the token at `point` (viewport coordinates) in the window's language, or None."""
        view = self._view
        cursor = view.cursorForPosition(point)
        block = cursor.block()
        text = block.text()
        if not text:
            return None
        column = python_index(text, cursor.positionInBlock())
        tokens = lex_line(text)
        positions = utf16_positions(text)
        for index, token in enumerate(tokens):
            if not token.start <= column <= token.end:
                continue
            start, end = (
                (token.start, token.end)
                if positions is None
                else (positions[token.start], positions[token.end])
            )
            # The cursor is the nearest gap between characters: make sure the mouse is over the token itself.
            left = view.cursorRect(_at(block.position() + start, view)).left()
            right = view.cursorRect(_at(block.position() + end, view)).left()
            if left <= point.x() < right:
                found = help_at(tokens, index)
                return None if found is None else found.pick(self._language())
        return None

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if event.type() != QEvent.Type.ToolTip or not isinstance(event, QHelpEvent):
            return False
        text = self.text_at(event.pos())
        if text is None:
            QToolTip.hideText()
            event.ignore()
        else:
            QToolTip.showText(event.globalPos(), tooltip_html(text), self._view.viewport())
        return True


def _at(position: int, view: QPlainTextEdit) -> QTextCursor:
    cursor = QTextCursor(view.document())
    cursor.setPosition(position)
    return cursor
