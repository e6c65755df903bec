"""The lexer's fast ways to a line's token spans give what its tokens give."""

from __future__ import annotations

import random
from pathlib import Path

from app.program.lexer_spans import line_spans, token_spans
from app.program.tokens import TokenKind

DATA = Path(__file__).resolve().parent / "data"
FRAGMENTS = (
    "G00", "G08", "g06", " ", "  ", "\t", "J1", "J7", "=", "-", "+", "5", "12.5", ".5", "V1", "#3", "#-2",
    "P1.1", "X", "Y1", "X3", "T", "//c", ":", "LAB", "LAB:", "*", "/", "3H", "10H", "'", ",", ">=", "<",
    "U30100", "EQ01", "@", "9A", "_h0", "MOV", "DEGREE", "G6", "GG6", "a", "ｊ", "：", "标签", "?",
    "ACALL", "AJMP", "COM2", "ENC1", "\U0001f600",
)  # fmt: skip


def test_the_vendor_examples_and_random_lines_give_the_spans_of_the_lexers_tokens() -> None:
    lines = [line for path in sorted(DATA.glob("*.txt")) for line in path.read_text("utf-8").splitlines()]
    rng = random.Random(20180521)
    lines += ["".join(rng.choice(FRAGMENTS) for _ in range(rng.randint(1, 10))) for _ in range(20000)]
    words: dict[str, TokenKind] = {}
    assert [line_spans(line, words) for line in lines] == [token_spans(line) for line in lines]


def test_the_commonest_shapes_take_the_shortcut() -> None:
    assert line_spans("G00 J1=10 J3=-90.5") == [
        (0, 3, TokenKind.INSTRUCTION),
        (4, 6, TokenKind.AXIS),
        (7, 9, TokenKind.NUMBER),
        (10, 12, TokenKind.AXIS),
        (13, 18, TokenKind.NUMBER),  # the sign with its number
    ]
    assert line_spans("G06 O=P3.1") == [
        (0, 3, TokenKind.INSTRUCTION),
        (4, 5, TokenKind.AXIS),
        (6, 10, TokenKind.PORT),
    ]
    assert line_spans("G08 V0-3") == token_spans("G08 V0-3")  # a subtraction: the 3 has no sign
    assert line_spans("G08 V0-3")[-1] == (7, 8, TokenKind.NUMBER)


def test_the_word_after_ajmp_or_acall_is_a_label_without_the_lexer() -> None:
    for line in ("G08 IF V1>=#5 ACALL ALARM", "G08 acall V1", "G08 AJMP -3 X", "G08 AJMP X:", "G08 ACALL+X"):
        assert line_spans(line) == token_spans(line), line
    assert line_spans("G08 IF V1>=#5 ACALL ALARM")[-1] == (20, 25, TokenKind.LABEL_REF)
    assert line_spans("G08 acall V1")[-1] == (10, 12, TokenKind.LABEL_REF)  # a label, not a register
