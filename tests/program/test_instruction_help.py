"""Every instruction and keyword the language reads has help in both languages; so has every register."""

from __future__ import annotations

import re

import pytest

from app.program import instruction_help as ih
from app.program import lexer
from app.program.grammar import DATA_KEYWORDS
from app.program.grammar_motion import MOTION_CODES
from app.program.instructions import SettingName
from app.program.lexer import classify_word, lex_line
from app.program.line_checks import CONTROLLER_REGISTERS, UNASSIGNED_REGISTERS
from app.program.tokens import TokenKind

_CJK = re.compile(r"[\u4e00-\u9fff]")


def _assert_both_languages(found: ih.Help | object, word: str) -> None:
    assert found is not None, f"no help for {word}"
    en, zh = found.pick("en"), found.pick("zh_CN")  # type: ignore[attr-defined]
    assert en.strip() and not _CJK.search(en), f"{word}: English help missing or not English: {en!r}"
    assert _CJK.search(zh), f"{word}: Chinese help missing: {zh!r}"


def _lexer_words(kind: TokenKind) -> list[str]:
    return sorted(word for word, (k, _) in lexer._KNOWN_WORDS.items() if k is kind)


def test_every_instruction_code_the_lexer_knows_has_help() -> None:
    codes = _lexer_words(TokenKind.INSTRUCTION)
    assert "G06" in codes and "G41" in codes
    for code in [*codes, "G02", "G03", "G04", *MOTION_CODES]:  # G02–G04: read, and flagged unsupported
        _assert_both_languages(ih.keyword_help(code), code)


def test_every_keyword_the_lexer_and_grammar_know_has_help() -> None:
    eq = [f"EQ0{n}" for n in range(1, 6)]
    words = [*_lexer_words(TokenKind.KEYWORD), *DATA_KEYWORDS, *eq, "ENCPOS"]
    for word in words:
        assert classify_word(word)[0] is TokenKind.KEYWORD
        _assert_both_languages(ih.keyword_help(word), word)


def test_every_setting_operation_and_axis_has_help() -> None:
    for setting in SettingName:
        _assert_both_languages(ih.SETTINGS.get(setting.value), setting.value)
    for operation in ("T", "I", "O"):
        _assert_both_languages(ih.G06_OPERATIONS.get(operation), operation)
    for axis in ("J1", "J6", "X", "Y", "Z", "A", "B", "C", "D", "X1", "Y1", "X2", "Y2"):
        _assert_both_languages(ih.AXES.get(axis), axis)


def test_every_register_has_help_in_both_languages() -> None:
    for index in range(0, 520):
        _assert_both_languages(ih.register_help(index), f"V{index}")


@pytest.mark.parametrize(
    ("line", "word", "expected"),
    [
        ("G06 T=500", "G06", "milliseconds"),
        ("G06 t=V400", "t", "milliseconds"),
        ("G06 I=P1.1", "G06", "Wait until input"),
        ("G06 I=P1.1", "P1.1", "input P1 is high"),
        ("G06 O=P2.0", "P2.0", "output P2 set low"),
        ("GG6 SCAN=RTC", "GG6", "V176–V179"),
        ("G07 VE=250000", "VE", "pulses per second"),
        ("G07 vp=V10", "G07", "VE = VPP·VP/100"),
        ("G08 LOOP:", "LOOP:", "label"),
        ("G08 AJMP LOOP", "LOOP", "Jump"),
        ("G08 IF_ELSE V0<V1?AJMP A:ACALL B", "G08", "before the colon"),
        ("G20 X=1 Y=2 Z=3 A=0 B=180 C=0 D=0 MOV V20=#1", "MOV", "Integer move"),
        ("G20 X=1 Y=2 Z=3 A=0 B=180 C=0 D=0", "G20", "Cartesian move"),
        ("G30 EQ04 V10=U300100", "U300100", "memory word"),
        ("G09 ENCREAD 1", "ENCREAD", "absolute-encoder"),
    ],
)
def test_help_at_reads_the_form_from_the_line(line: str, word: str, expected: str) -> None:
    tokens = lex_line(line)
    index = next(i for i, t in enumerate(tokens) if t.text == word)
    found = ih.help_at(tokens, index)
    assert found is not None and expected in found.pick("en")


def test_numbers_and_signs_have_no_help() -> None:
    tokens = lex_line("G00 J1=10")
    assert ih.help_at(tokens, len(tokens) - 1) is None  # the number
    assert ih.help_at(tokens, 2) is None  # `=`


def test_register_help_follows_section_6() -> None:
    assert "free for programs" in ih.register_help(5).pick("en")
    assert "free for programs" in ih.register_help(511).pick("en")
    assert "input i03 (P3)" in ih.register_help(147).pick("en")
    assert "HOME sensor HM0 (P16)" in ih.register_help(192).pick("en")
    assert "soft limits" in ih.register_help(188).pick("en")
    assert "STO button, latched" in ih.register_help(184).pick("en")
    assert "no such register" in ih.register_help(512).pick("en")
    assert "只读" in ih.register_help(145).pick("zh")


def test_register_help_agrees_with_the_checker() -> None:
    # What the checker flags as read-only (P012) or unassigned (P011) the tooltip says, and nothing else.
    read_only = {i for low, high, *_ in CONTROLLER_REGISTERS for i in range(low, high + 1)}
    unassigned = {i for low, high in UNASSIGNED_REGISTERS for i in range(low, high + 1)}
    for index in range(512):
        text = ih.register_help(index).pick("en")
        assert ("Read-only" in text) == (index in read_only), text
        assert ("not assigned" in text) == (index in unassigned), text
