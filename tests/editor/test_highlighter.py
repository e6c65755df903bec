"""The highlighter colours sample lines by the lexer's token kinds."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QTextCharFormat, QTextDocument

from app.editor.highlighter import FIRST_SCREEN_LINES, ProgramHighlighter
from app.editor.program_editor import ProgramEditor
from app.program.lexer_spans import SPAN_KINDS
from app.program.tokens import TokenKind

_kept: list[QTextDocument] = []  # the highlighter is the document's child: the document must outlive it


def _ranges(text: str) -> tuple[ProgramHighlighter, list[tuple[str, object]]]:
    """The highlighter of a one-line document and (covered text, format) of each format range."""
    document = QTextDocument()
    _kept[:] = [document]
    highlighter = ProgramHighlighter(document)
    document.setPlainText(text)
    highlighter.rehighlight()  # a new highlighter's first pass is queued on a timer: run it now
    block = document.firstBlock()
    out = [(text[r.start : r.start + r.length], QTextCharFormat(r.format)) for r in block.layout().formats()]
    return highlighter, out


def _kinds(text: str) -> list[tuple[str, TokenKind]]:
    highlighter, ranges = _ranges(text)
    styled = [kind for kind in TokenKind if highlighter.format_of(kind) is not None]
    return [(covered, next(k for k in styled if highlighter.format_of(k) == fmt)) for covered, fmt in ranges]


def test_a_joint_move_colours_instruction_axes_and_numbers(qapp) -> None:
    assert _kinds("G00 J1=10 J3=-90.5 // home") == [
        ("G00", TokenKind.INSTRUCTION),
        ("J1", TokenKind.AXIS),
        ("10", TokenKind.NUMBER),
        ("J3", TokenKind.AXIS),
        ("-90.5", TokenKind.NUMBER),
        ("// home", TokenKind.COMMENT),
    ]


def test_labels_registers_and_immediates(qapp) -> None:
    assert _kinds("G08 IF_ELSE V0<V1?AJMP LABEL1:AJMP LABEL2") == [
        ("G08", TokenKind.INSTRUCTION),
        ("IF_ELSE", TokenKind.KEYWORD),
        ("V0", TokenKind.REGISTER),
        ("V1", TokenKind.REGISTER),
        ("AJMP", TokenKind.KEYWORD),
        ("LABEL1", TokenKind.LABEL_REF),
        ("AJMP", TokenKind.KEYWORD),
        ("LABEL2", TokenKind.LABEL_REF),
    ]
    assert _kinds("G08 LABEL2:") == [("G08", TokenKind.INSTRUCTION), ("LABEL2:", TokenKind.LABEL_DEF)]
    assert _kinds("G08 MOV V0=#2") == [
        ("G08", TokenKind.INSTRUCTION),
        ("MOV", TokenKind.KEYWORD),
        ("V0", TokenKind.REGISTER),
        ("#2", TokenKind.IMMEDIATE),
    ]


def test_a_fullwidth_colon_stands_out_on_red(qapp) -> None:
    highlighter, ranges = _ranges("G08 LABEL1：")
    assert ranges[-1][0] == "："
    fmt = ranges[-1][1]
    assert fmt == highlighter.format_of(TokenKind.FULLWIDTH)
    assert fmt.background().color().name() == "#d32f2f"


def test_text_after_a_character_beyond_the_bmp_is_placed_in_utf16_units(qapp) -> None:
    # The emoji is one Python character but two UTF-16 units: the comment after it starts one unit later.
    highlighter, _ = _ranges("G09 COM2=\U0001f600 // x")
    comment = highlighter.format_of(TokenKind.COMMENT)
    block = highlighter.document().firstBlock()
    assert [(r.start, r.length) for r in block.layout().formats() if r.format == comment] == [(12, 4)]


def test_a_long_text_is_coloured_first_screen_first_then_progressively(qtbot) -> None:
    editor = ProgramEditor()
    qtbot.addWidget(editor)
    lines = 5000
    editor.set_text("\n".join(f"G00 J1={n}" for n in range(lines)))
    document = editor.view.document()
    assert editor.highlighter.in_progress
    QCoreApplication.processEvents()  # one turn of the event loop: the first screen and one slice
    assert document.findBlockByNumber(FIRST_SCREEN_LINES - 1).layout().formats() != []
    assert document.findBlockByNumber(lines - 1).layout().formats() == []  # 5,000 lines take many slices
    qtbot.waitUntil(lambda: not editor.highlighter.in_progress, timeout=20000)
    assert all(document.findBlockByNumber(n).layout().formats() for n in (0, 2500, lines - 1))


def test_every_kind_the_lexer_gives_a_span_for_has_its_format_and_the_highlighter_no_pattern(qapp) -> None:
    import inspect

    import app.editor.highlighter as module

    highlighter, _ = _ranges("G00")
    assert {kind for kind in TokenKind if highlighter.format_of(kind) is not None} == SPAN_KINDS
    assert "re.compile" not in inspect.getsource(module)  # the lexer's spans are its only source
