"""Syntax highlighting of a program: the lexer's tokens of each line mapped to character formats."""

from __future__ import annotations

from types import MappingProxyType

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
    """Colours each block (line) by its tokens; it keeps no state between lines, as the lexer needs none."""

    def __init__(self, document: QTextDocument) -> None:
        self._formats = token_formats()  # before the base class, which may highlight at once
        super().__init__(document)

    def format_of(self, kind: TokenKind) -> QTextCharFormat | None:
        return self._formats.get(kind)

    def highlightBlock(self, text: str) -> None:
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
