"""Syntax highlighting of a program: the lexer's tokens of each line mapped to character formats."""

from __future__ import annotations

import time
from types import MappingProxyType

from PySide6.QtCore import QTimer, Signal, Slot
from PySide6.QtGui import QColor, QFont, QSyntaxHighlighter, QTextCharFormat, QTextDocument, QTextLayout

from app.editor.columns import utf16_positions
from app.program.lexer_spans import line_spans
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
CACHE_LINES = 20_000  # texts whose formats are kept (cleared when full): a block coloured again is cheap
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
    first screen at once, the rest without holding up the window (a line costs about 10 µs).

    The format runs of each text are kept (a few thousand lines' worth), so a block coloured again (an
    undo, a replace in many lines) costs only its setFormat calls."""

    finished = Signal()  # the progressive pass coloured its last line

    def __init__(self, document: QTextDocument) -> None:
        self._formats = token_formats()  # before the base class, which may highlight at once
        self._limit: int | None = None  # blocks from this number on wait for the progressive pass
        self._slice_lines = 200
        self._runs: dict[str, tuple[tuple[int, int, str], ...]] = {}  # by text: start, length, kind's value
        self._ranges: dict[tuple[int, int, str], QTextLayout.FormatRange] = {}  # made once for all lines
        self._words: dict[str, TokenKind] = {}  # the kind of each word seen
        self._by_value = {kind._value_: fmt for kind, fmt in self._formats.items()}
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
            self.finished.emit()
            return
        # The slice's formats are set on the blocks' layouts directly and the slice marked for layout
        # once: through rehighlightBlock, Qt lays out each block anew as it is coloured (~30 µs a line),
        # while a change of many blocks only drops their layouts, remade when they are shown.
        started = time.perf_counter()
        first = block.position()
        ranges_of = self._format_ranges
        last = block
        count = 0
        while block.isValid() and count < self._slice_lines:
            block.layout().setFormats(ranges_of(block.text()))
            last = block
            block = block.next()
            count += 1
        self._limit = self._limit + count if block.isValid() else None
        document.markContentsDirty(first, last.position() + last.length() - first)
        if self._limit is None:
            self._pass.stop()
            self.finished.emit()
        spent = time.perf_counter() - started
        # The next slice sized to take about PASS_SLICE_S, as fast as this machine colours.
        self._slice_lines = max(20, min(5000, round(self._slice_lines * PASS_SLICE_S / max(spent, 1e-4))))

    def highlightBlock(self, text: str) -> None:
        if self._limit is not None and self.currentBlock().blockNumber() >= self._limit:
            return  # the progressive pass colours it in its turn
        runs = self._runs.get(text)
        if runs is None:
            runs = self._format_runs(text)
        set_format = self.setFormat
        formats = self._by_value
        for start, length, kind in runs:
            set_format(start, length, formats[kind])

    def _format_ranges(self, text: str) -> list[QTextLayout.FormatRange]:
        ranges = self._ranges
        out = []
        for run in self._runs.get(text) or self._format_runs(text):
            r = ranges.get(run)
            if r is None:
                r = ranges[run] = QTextLayout.FormatRange()
                r.start, r.length, r.format = run[0], run[1], self._by_value[run[2]]
            out.append(r)
        return out

    def _format_runs(self, text: str) -> tuple[tuple[int, int, str], ...]:
        """The styled tokens of a text: start and length in Qt's UTF-16 units, and the kind's value (a
        TokenKind's hash is Python code, its value's is not)."""
        positions = utf16_positions(text)
        spans = line_spans(text, self._words)
        if positions is None:
            runs = tuple([(start, end - start, kind._value_) for start, end, kind in spans])
        else:
            runs = tuple([(positions[s], positions[e] - positions[s], kind._value_) for s, e, kind in spans])
        if len(self._runs) >= CACHE_LINES:
            self._runs.clear()
        self._runs[text] = runs
        return runs
