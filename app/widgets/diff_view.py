"""A read-only unified diff of two texts (what was sent and what came back, a backup and the controller)."""

from __future__ import annotations

import difflib

from PySide6.QtGui import QColor, QFontDatabase, QTextCharFormat, QTextCursor
from PySide6.QtWidgets import QLabel, QPlainTextEdit, QVBoxLayout, QWidget

_ADDED = QColor("#e6ffec")
_REMOVED = QColor("#ffebe9")
_HUNK = QColor("#ddf4ff")


def unified_diff(old: str, new: str, old_name: str, new_name: str) -> list[str]:
    """The lines of a unified diff, each without its line end; empty where the texts are the same."""
    return list(
        difflib.unified_diff(old.splitlines(), new.splitlines(), old_name, new_name, lineterm="", n=2)
    )


def decoded(data: bytes, encoding: str) -> str:
    """Bytes as the editor would show them: a byte the encoding lacks (a corrupted one) shown as U+FFFD."""
    return data.decode(encoding, errors="replace").replace("\r\n", "\n")


class DiffView(QWidget):
    """`show_diff` fills it; the summary line above says how many lines differ, or that none do."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.summary = QLabel(self)
        self.summary.setObjectName("diff_summary")
        self.summary.setWordWrap(True)
        self.text = QPlainTextEdit(self)
        self.text.setObjectName("diff_text")
        self.text.setReadOnly(True)
        self.text.setLineWrapMode(QPlainTextEdit.LineWrapMode.NoWrap)
        self.text.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.summary)
        layout.addWidget(self.text, 1)
        self.lines: list[str] = []

    def show_diff(self, old: str, new: str, old_name: str, new_name: str) -> None:
        self.lines = unified_diff(old, new, old_name, new_name)
        changed = sum(
            1 for line in self.lines[2:] if line[:1] in "+-" and not line.startswith(("+++", "---"))
        )
        if not self.lines:
            self.summary.setText(self.tr("No difference: {old} and {new} are the same.").format(
                old=old_name, new=new_name))  # fmt: skip
        else:
            self.summary.setText(self.tr("{count} lines differ between {old} and {new}.").format(
                count=changed, old=old_name, new=new_name))  # fmt: skip
        self.text.clear()
        cursor = QTextCursor(self.text.document())
        for index, line in enumerate(self.lines):
            fmt = QTextCharFormat()
            if line.startswith("@@"):
                fmt.setBackground(_HUNK)
            elif line.startswith("+") and index >= 2:
                fmt.setBackground(_ADDED)
            elif line.startswith("-") and index >= 2:
                fmt.setBackground(_REMOVED)
            if index:
                cursor.insertBlock()
            cursor.insertText(line, fmt)
        self.text.moveCursor(QTextCursor.MoveOperation.Start)

    def clear(self) -> None:
        self.lines = []
        self.summary.clear()
        self.text.clear()
