"""Random text never makes the lexer, the parser or the checker raise, and tokens always tile the line."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from app.program.checker import check
from app.program.lexer import lex_line
from app.program.parser import parse_line, parse_program
from app.robot.params.document import vendor_parameters

_PARAMS = vendor_parameters()
# The language's own characters, the full-width slips, CJK, control characters and the rest.
_ALPHABET = st.one_of(
    st.sampled_from(list("GgJjVvUuPpXYZABCDTtIOHE0123456789#=':?,.+-*/<>!_ ()\t")),
    st.sampled_from(list("：，＝＃（）？０１９ＡＧｇ\u3000。‘’《》标签注释")),
    st.characters(codec="utf-8"),
    st.sampled_from(["\x00", "\x18", "\r", "\x0b", "\u2028", "\ufeff", "\udc80"]),
)
_WORDS = st.sampled_from(
    ["G00 ", "G20 ", "G06 ", "G07 ", "G08 ", "G09 ", "G30 ", "EQ01 ", "MOV ", "IF ", "IF_ELSE ", "AJMP ",
     "ACALL ", "J1=", "X=", "V10", "#5", "P1.1", "COM2=", "DEGREE=", "REPOS=", "//", "LABEL:", "MARKPOS ",
     "9" * 400, "P" + "9" * 400 + ".1", "V" + "9" * 30, "#" + "9" * 400, "1" * 30 + "H", "FLTAB="]
)  # fmt: skip
_LINE = st.lists(st.one_of(_ALPHABET, _WORDS), max_size=40).map("".join)


@settings(max_examples=400, deadline=None)
@given(_LINE)
def test_tokens_tile_the_line(text: str) -> None:
    tokens = lex_line(text)
    position = 0
    for token in tokens:
        assert position <= token.start < token.end <= len(text)
        assert text[token.start : token.end] == token.text
        assert text[position : token.start].strip(" \t") == ""  # only blanks between tokens
        position = token.end
    assert text[position:].strip(" \t") == ""


@settings(max_examples=300, deadline=None)
@given(_LINE)
def test_parse_line_never_raises(text: str) -> None:
    parsed = parse_line(text, 7)
    assert parsed.number == 7 and parsed.text == text
    for node in parsed.instructions:
        assert 0 <= node.start <= node.end <= len(text)


@settings(max_examples=150, deadline=None)
@given(st.lists(_LINE, max_size=12), st.sampled_from(["\n", "\r\n", "\r"]), st.booleans())
def test_program_and_checker_never_raise(lines: list[str], eol: str, header: bool) -> None:
    text = eol.join((["WR=T_1", "name", "5"] if header else []) + lines)
    program = parse_program(text)
    for finding in check(program, _PARAMS):
        assert finding.line >= 1 and finding.col >= 1
        assert finding.message.en and finding.message.zh
        if finding.fix is not None:
            assert finding.fix.col <= finding.fix.end_col
