"""The lexer: kinds, values and columns of tokens, full-width characters, and context within a line."""

from __future__ import annotations

import pytest

from app.program.lexer import lex_line
from app.program.tokens import TokenKind as K


def kinds(text: str) -> list[tuple[K, str]]:
    return [(t.kind, t.text) for t in lex_line(text)]


def values(text: str) -> list[object]:
    return [t.value for t in lex_line(text)]


def test_instructions_are_normalised() -> None:
    assert values("G00 g01 GG6 gg9 G41") == ["G00", "G01", "G06", "G09", "G41"]
    assert [t.kind for t in lex_line("G05 G6 G123")] == [K.INSTRUCTION] * 3
    assert values("G05 G6") == ["G05", "G6"]  # not guessed: the parser reports them


def test_keywords_axes_registers_memory_ports() -> None:
    assert kinds("MOV mov IF_ELSE EQ01 ENCRD") == [
        (K.KEYWORD, w) for w in ("MOV", "mov", "IF_ELSE", "EQ01", "ENCRD")
    ]
    assert values("J1 x VE _h0 _H0 t T I O vp X1 JH3 J7") == [
        "J1", "X", "VE", "_h0", "_h0", "T", "T", "I", "O", "VP", "X1", "JH3", "J7",
    ]  # fmt: skip
    assert [t.kind for t in lex_line("J1 x VE _h0 t vp X1 JH3")] == [K.AXIS] * 8
    assert [(t.kind, t.value) for t in lex_line("V10 v0 U30100 P1.1 p14.0 P3")] == [
        (K.REGISTER, 10), (K.REGISTER, 0), (K.MEMORY, 30100),
        (K.PORT, "P1.1"), (K.PORT, "P14.0"), (K.PORT, "P3"),
    ]  # fmt: skip


def test_numbers_immediates_and_signs() -> None:
    assert [(t.kind, t.value) for t in lex_line("J3=-90 #12 #-3.5 35.2 .5 #+2")] == [
        (K.AXIS, "J3"), (K.ASSIGN, None), (K.NUMBER, -90), (K.IMMEDIATE, 12), (K.IMMEDIATE, -3.5),
        (K.NUMBER, 35.2), (K.NUMBER, 0.5), (K.IMMEDIATE, 2),
    ]  # fmt: skip
    # after an operand a sign is an operator: a subtraction, not a negative number
    assert kinds("V0-3") == [(K.REGISTER, "V0"), (K.OPERATOR, "-"), (K.NUMBER, "3")]
    assert kinds("J2'-4") == [(K.AXIS, "J2"), (K.RELATIVE, "'"), (K.NUMBER, "-4")]
    assert kinds("REPOS=-J1") == [(K.KEYWORD, "REPOS"), (K.ASSIGN, "="), (K.OPERATOR, "-"), (K.AXIS, "J1")]
    assert kinds("12abc #x") == [(K.ERROR, "12abc"), (K.ERROR, "#"), (K.AXIS, "x")]


def test_columns_are_zero_based_and_exclusive() -> None:
    tokens = lex_line("  G00\tJ1=10 //c")
    assert [(t.start, t.end) for t in tokens] == [(2, 5), (6, 8), (8, 9), (9, 11), (12, 15)]
    for token in tokens:
        assert "  G00\tJ1=10 //c"[token.start : token.end] == token.text


def test_comparisons_including_the_slips() -> None:
    ops = [
        t.text
        for t in lex_line("V1>=V2 V1<=V2 V1==V2 V1!=V2 V1>V2 V1<V2 V1=>V2 V1=<V2 V1<>V2")
        if t.kind is K.COMPARE
    ]
    assert ops == [">=", "<=", "==", "!=", ">", "<", "=>", "=<", "<>"]


def test_labels_and_the_colon_of_if_else() -> None:
    assert kinds("G08 LOOP:") == [(K.INSTRUCTION, "G08"), (K.LABEL_DEF, "LOOP:")]
    assert lex_line("G08 LOOP:")[1].value == "LOOP"
    assert kinds("G08 标签:")[1] == (K.LABEL_DEF, "标签:")
    assert kinds("G08 IF_ELSE V0<V1?AJMP L1:ACALL L2")[-5:] == [
        (K.KEYWORD, "AJMP"), (K.LABEL_REF, "L1"), (K.COLON, ":"), (K.KEYWORD, "ACALL"), (K.LABEL_REF, "L2"),
    ]  # fmt: skip
    # whatever word follows AJMP or ACALL names a label
    assert kinds("AJMP END ACALL V10")[1::2] == [(K.LABEL_REF, "END"), (K.LABEL_REF, "V10")]


def test_com2_text_is_verbatim_up_to_a_comment() -> None:
    assert kinds("G09 COM2=G00 J1=10 J3=-90  // to the other arm") == [
        (K.INSTRUCTION, "G09"), (K.KEYWORD, "COM2"), (K.ASSIGN, "="), (K.TEXT, "G00 J1=10 J3=-90"),
        (K.COMMENT, "// to the other arm"),
    ]  # fmt: skip
    assert kinds("G09 COM2 10H") == [(K.INSTRUCTION, "G09"), (K.KEYWORD, "COM2"), (K.HEX_BYTE, "10H")]
    assert lex_line("G09 COM2 18H")[2].value == 0x18
    assert kinds("G09 ENC RD 1,2")[1:] == [(K.KEYWORD, "ENC"), (K.TEXT, "RD 1,2")]
    # COM2 outside G09 is a word like any other
    assert (K.TEXT, "x") not in kinds("G08 COM2=x")


def test_comments() -> None:
    assert kinds("G06 T=401//RCCD")[-1] == (K.COMMENT, "//RCCD")
    assert kinds("// 注释：全角也可以") == [(K.COMMENT, "// 注释：全角也可以")]


@pytest.mark.parametrize(
    ("text", "ascii_form"),
    [
        ("：", ":"), ("，", ","), ("＝", "="), ("＃", "#"), ("（", "("), ("）", ")"), ("？", "?"),
        ("０１２３４５６７８９", "0123456789"), ("ＡＪＭＰ", "AJMP"), ("ｇ", "g"), ("\u3000", " "),
        ("。", "."),
        ("‘", "'"), ("’", "'"), ("《", "<"), ("》", ">"),
    ],
)  # fmt: skip
def test_full_width_characters_are_their_own_tokens(text: str, ascii_form: str) -> None:
    tokens = lex_line(f"G08 A{text}B")
    wide = [t for t in tokens if t.kind is K.FULLWIDTH]
    assert [(t.text, t.value, t.start) for t in wide] == [(text, ascii_form, 5)]


def test_a_run_of_full_width_characters_is_one_token() -> None:
    assert kinds("G00 J1＝１０") == [(K.INSTRUCTION, "G00"), (K.AXIS, "J1"), (K.FULLWIDTH, "＝１０")]


def test_control_characters_and_odd_spaces_are_errors() -> None:
    assert kinds("G00\x00J1\u00a0=\r") == [
        (K.INSTRUCTION, "G00"), (K.ERROR, "\x00"), (K.AXIS, "J1"), (K.ERROR, "\u00a0"), (K.ASSIGN, "="),
        (K.ERROR, "\r"),
    ]  # fmt: skip


def test_blank_lines_give_no_tokens() -> None:
    assert lex_line("") == []
    assert lex_line(" \t  ") == []
