"""Syntax highlighting of a program: the lexer's tokens of each line mapped to character formats."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from types import MappingProxyType

from PySide6.QtCore import SIGNAL, SLOT, QObject, QTimer, Signal, Slot
from PySide6.QtGui import (
    QColor,
    QFont,
    QSyntaxHighlighter,
    QTextBlock,
    QTextCharFormat,
    QTextCursor,
    QTextDocument,
    QTextLayout,
)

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
# QSyntaxHighlighter colours the blocks an edit touches from the document's contentsChange, a private slot.
_CHANGE = SIGNAL("contentsChange(int,int,int)")
_REFORMAT = SLOT("_q_reformatBlocks(int,int,int)")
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

    A new text is set `detached` and then coloured by `colour_new_text`: the first screen at once, the rest
    by a pass in slices of the event loop without holding up the window (a line costs about 20 µs).

    The format ranges of each text are kept (CACHE_LINES texts' worth), so a block coloured again (an
    undo, a replace in many lines) costs only its setFormat calls."""

    finished = Signal()  # the progressive pass coloured its last line
    coloured = Signal(int, int)  # a slice of the pass: its first and last 0-based block, not repainted

    def __init__(self, document: QTextDocument) -> None:
        self._formats = token_formats()  # before the base class, which may highlight at once
        self._next: QTextCursor | None = None  # where the pass goes on: blocks from there wait for it
        self._slice_lines = 200
        self._lists: dict[str, list[QTextLayout.FormatRange]] = {}  # by text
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
        return self._next is not None

    @contextmanager
    def detached(self) -> Iterator[None]:
        """Edits within are not coloured: for a new text, then coloured by `colour_new_text`. Through
        QSyntaxHighlighter every block of it would cost a call of highlightBlock (~3 µs a line)."""
        document = self.document()
        self._pass.stop()
        self._next = None
        off = QObject.disconnect(document, _CHANGE, self, _REFORMAT)
        try:
            yield
        finally:
            if off:
                QObject.connect(document, _CHANGE, self, _REFORMAT)

    def colour_new_text(self, at_once: int | None = FIRST_SCREEN_LINES, start_pass: bool = True) -> None:
        """Colour the document's first `at_once` lines now (all where None), the rest by the progressive
        pass: started now, or by `start_pass` (after the first screen is painted, say)."""
        document = self.document()
        rest, _ = self._colour(document.firstBlock(), document.blockCount() if at_once is None else at_once)
        if rest.isValid():
            self._next = QTextCursor(rest)  # moves with edits above it
            if start_pass:
                self._pass.start()
        else:
            self.finished.emit()

    @Slot()
    def start_pass(self) -> None:
        if self._next is not None and not self._pass.isActive():
            self._pass.start()

    @Slot()
    def _continue_pass(self) -> None:
        document = self.document()
        if self._next is None or document is None:
            self._pass.stop()
            return
        block = document.findBlock(self._next.position())
        started = time.perf_counter()
        first = block.blockNumber()
        rest, last = self._colour(block, self._slice_lines, quiet=True)
        if rest.isValid():
            self._next.setPosition(rest.position())
        else:
            self._next = None
            self._pass.stop()
        if first >= 0:
            self.coloured.emit(first, last.blockNumber())
        if self._next is None:
            self.finished.emit()
        spent = time.perf_counter() - started
        # The next slice sized to take about PASS_SLICE_S, as fast as this machine colours.
        self._slice_lines = max(20, min(5000, round(self._slice_lines * PASS_SLICE_S / max(spent, 1e-4))))

    def _colour(self, block: QTextBlock, count: int, quiet: bool = False) -> tuple[QTextBlock, QTextBlock]:
        """Colour `count` blocks from `block`; the block after them (invalid at the end) and the last one.

        The formats are set on the blocks' layouts directly and the run marked for layout once: through
        rehighlightBlock Qt lays out each block anew as it is coloured (~30 µs a line), while a change of
        many blocks only drops their layouts, remade when they are shown. `quiet`: the views are not told
        to repaint (they would repaint whole, ~8 ms a slice); `coloured` says which blocks to."""
        document = self.document()
        if not block.isValid():
            return block, block
        first = block.position()
        ranges_of = self._format_ranges
        last = block
        n = 0
        while block.isValid() and n < count:
            block.layout().setFormats(ranges_of(block.text()))
            last = block
            block = block.next()
            n += 1
        layout = document.documentLayout()
        was_blocked = layout.blockSignals(quiet) if quiet else False
        try:
            document.markContentsDirty(first, last.position() + last.length() - first)
        finally:
            if quiet:
                layout.blockSignals(was_blocked)
        return block, last

    def highlightBlock(self, text: str) -> None:
        if self._next is not None and self.currentBlock().position() >= self._next.position():
            return  # the progressive pass colours it in its turn
        set_format = self.setFormat
        for r in self._format_ranges(text):
            set_format(r.start, r.length, r.format)

    def _format_ranges(self, text: str) -> list[QTextLayout.FormatRange]:
        """The format ranges of a text's spans, kept per text: start and length in Qt's UTF-16 units.
        A range is made once for all lines (by start, end and the kind's value: a TokenKind's hash is
        Python code, its value's is not)."""
        out = self._lists.get(text)
        if out is not None:
            return out
        positions = utf16_positions(text)
        made = self._ranges
        out = []
        append = out.append
        for start, end, kind in line_spans(text, self._words):
            if positions is not None:
                start, end = positions[start], positions[end]
            key = (start, end, kind._value_)
            r = made.get(key)
            if r is None:
                r = made[key] = QTextLayout.FormatRange()
                r.start, r.length, r.format = start, end - start, self._by_value[kind._value_]
            append(r)
        if len(self._lists) >= CACHE_LINES:
            self._lists.clear()
        self._lists[text] = out
        return out
