"""Syntax highlighting of a program: the lexer's tokens of each line mapped to character formats."""

from __future__ import annotations

import time
from types import MappingProxyType

from PySide6.QtCore import QTimer, Slot
from PySide6.QtGui import QColor, QFont, QSyntaxHighlighter, QTextCharFormat, QTextDocument

from app.editor.columns import utf16_positions
from app.program.lexer import lex_line
from app.program.tokens import TokenKind

# colour, bold, italic, one distinct style per kind; kinds not named here keep the plain format.
_STYLE = MappingProxyType(
    {
        TokenKind.INSTRUCTION: ("#1f4fb4", True, False),
        TokenKind.KEYWORD: ("#7a3db8", True, False),
        TokenKind.AXIS: ("#8a5a00", False, False),
        TokenKind.REGISTER: ("#00796b", False, False),
        TokenKind.MEMORY: ("#0277bd", False, False),
        TokenKind.IMMEDIATE: ("#bf5b00", False, False),
        TokenKind.NUMBER: ("#b03a2e", False, False),
        TokenKind.HEX_BYTE: ("#ad1457", False, False),
        TokenKind.PORT: ("#2e7d32", False, False),
        TokenKind.LABEL_DEF: ("#c2185b", True, False),
        TokenKind.LABEL_REF: ("#c2185b", False, False),
        TokenKind.TEXT: ("#5d4037", False, False),
        TokenKind.COMMENT: ("#6a737d", False, True),
        TokenKind.FULLWIDTH: ("#ffffff", True, False),
        TokenKind.ERROR: ("#d32f2f", False, False),
    }
)
FIRST_SCREEN_LINES = 150  # more than a tall window shows
PASS_SLICE_S = 0.020  # the pass's share of the event loop per turn: a key waits at most this long for it
# Full-width slips are invisible to the eye in most fonts: a red background makes them stand out.
_FULLWIDTH_BACKGROUND = "#d32f2f"


def token_formats() -> dict[TokenKind, QTextCharFormat]:
    """The character format of each token kind that has one."""
    formats: dict[TokenKind, QTextCharFormat] = {}
    for kind, (colour, bold, italic) in _STYLE.items():
        fmt = QTextCharFormat()
        fmt.setForeground(QColor(colour))
        if bold:
            fmt.setFontWeight(QFont.Weight.Bold)
        if italic:
            fmt.setFontItalic(True)
        formats[kind] = fmt
    formats[TokenKind.FULLWIDTH].setBackground(QColor(_FULLWIDTH_BACKGROUND))
    return formats


class ProgramHighlighter(QSyntaxHighlighter):
    """Colours each block (line) by its tokens; it keeps no state between lines, as the lexer needs none.

    After `highlight_progressively`, a new text is coloured from the top in slices of the event loop: the
    first screen at once, the rest without holding up the window (lexing costs tens of µs a line)."""

    def __init__(self, document: QTextDocument) -> None:
        self._formats = token_formats()  # before the base class, which may highlight at once
        self._limit: int | None = None  # blocks from this number on wait for the progressive pass
        self._slice_end = 0  # the first block after the slice being coloured
        self._slice_lines = 200
        self._generation = 0
        self._in_slice = False  # an edit's block, coloured meanwhile, must not run on into the slice
        super().__init__(document)
        self._pass = QTimer(self)
        self._pass.setInterval(0)
        self._pass.timeout.connect(self._continue_pass)

    def format_of(self, kind: TokenKind) -> QTextCharFormat | None:
        return self._formats.get(kind)

    @property
    def in_progress(self) -> bool:
        """The progressive pass has lines still to colour."""
        return self._limit is not None

    def highlight_progressively(self, first_screen: int = FIRST_SCREEN_LINES) -> None:
        """Call before setting a new text: its first `first_screen` lines are coloured with it, the rest
        by the pass that follows."""
        self._limit = first_screen
        self._slice_end = 0
        self._pass.start()

    @Slot()
    def _continue_pass(self) -> None:
        document = self.document()
        if self._limit is None or document is None:
            self._pass.stop()
            return
        block = document.findBlockByNumber(self._limit)
        if not block.isValid():
            self._limit = None
            self._pass.stop()
            return
        # One rehighlightBlock colours a whole slice: a block whose state changes makes Qt colour the next
        # one too, so each block of the slice but its last takes a new state (its pass number).
        self._slice_end = block.blockNumber() + self._slice_lines
        self._limit = self._slice_end
        self._generation += 1
        started = time.perf_counter()
        self._in_slice = True
        try:
            self.rehighlightBlock(block)
        finally:
            self._in_slice = False
        spent = time.perf_counter() - started
        # The next slice sized to take about PASS_SLICE_S, as fast as this machine lexes.
        self._slice_lines = max(20, min(5000, round(self._slice_lines * PASS_SLICE_S / max(spent, 1e-4))))

    def highlightBlock(self, text: str) -> None:
        number = self.currentBlock().blockNumber()
        if self._limit is not None:
            if number >= self._limit:
                return  # the progressive pass colours it in its turn
            if self._in_slice and number < self._slice_end - 1:
                self.setCurrentBlockState(self._generation)
        formats = self._formats
        positions = utf16_positions(text)
        for token in lex_line(text):
            fmt = formats.get(token.kind)
            if fmt is None:
                continue
            if positions is None:
                self.setFormat(token.start, token.end - token.start, fmt)
            else:
                start = positions[token.start]
                self.setFormat(start, positions[token.end] - start, fmt)
