"""Splitting one line of a program into tokens: one compiled regex, a little line-local context, no errors."""

from __future__ import annotations

import re
from types import MappingProxyType

from app.program.fullwidth import FULLWIDTH_CLASS, to_ascii
from app.program.tokens import Token, TokenKind

# A word character is any Unicode letter, digit or underscore except the full-width forms, so that labels
# may be Chinese while a full-width letter stays a slip of its own.
_W = rf"[^\W{FULLWIDTH_CLASS}]"
_NUM = r"(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)"
# Blanks before a token are part of its match (fewer matches, and blanks make no token). Alternatives
# in the order of how often they occur (a port before the word it would otherwise start), an ASCII word
# early, any other word late.
_PATTERN = re.compile(
    rf"""[ \t]*(?:
    (?P<port>[Pp][0-9]+\.[0-9]+(?!{_W}))
    |(?P<word>[A-Za-z_][A-Za-z0-9_]*(?!{_W}):?)
    |(?P<assign>=(?![=<>]))
    |(?P<number>{_NUM}(?!{_W}))
    |(?P<immediate>\#[+-]?{_NUM}(?!{_W}))
    |(?P<comment>//.*)
    |(?P<compare><>|>=|<=|==|!=|=>|=<|>|<)
    |(?P<relative>')
    |(?P<operator>[-+*/])
    |(?P<question>\?)
    |(?P<colon>:)
    |(?P<comma>,)
    |(?P<hex>[0-9]+[Hh](?!{_W}))
    |(?P<junk>[0-9]{_W}*)
    |(?P<uword>[^\W\d{FULLWIDTH_CLASS}]{_W}*:?)
    |(?P<fullwidth>[{FULLWIDTH_CLASS}]+)
    |(?P<error>[^ \t])
    )""",
    re.VERBOSE | re.DOTALL,
)

_G_CODE = re.compile(r"G(?:G([0-9])|([0-9]+))", re.ASCII)
_NUMBERED = re.compile(r"(V|U|P|J|JH|EQ)([0-9]+)", re.ASCII)
_KEYWORDS = frozenset(
    [
        "MOV", "MOVF", "PRINT", "PRINTF", "INT", "FLOAT", "ADD", "SUBB", "MUL", "DIV", "SQRT",
        "ADDF", "SUBBF", "MULF", "DIVF", "SQRTF", "AJMP", "ACALL", "END", "IF", "IF_ELSE", "IFF",
        "IF_ELSEF", "FLTAB", "STO", "EXIT", "DEGREE", "ARC", "REPOS", "SCAN", "RTC", "ASK",
        "COPYRIGHT", "COM2", "MARKPOS", "MARKPOS_HERE", "P",
    ]
)  # fmt: skip
_KEYS = MappingProxyType(
    {
        k.upper(): k
        for k in ("X", "Y", "Z", "A", "B", "C", "D", "X1", "Y1", "X2", "Y2", "VE", "AC", "DE", "VPP", "VP",
                  "_h0", "RCM", "GCM", "UNIT", "T", "I", "O")
    }
)  # fmt: skip
_LABEL_CALLERS = frozenset({"AJMP", "ACALL"})
# A NamedTuple's own constructor is a Python function; tuple.__new__ makes the same token at half the cost.
_new = tuple.__new__
_MAX_INT_DIGITS = 18  # longer digit strings become floats: int() of thousands of digits raises

# Enum members looked up on their class cost ~0.2 µs each in Python 3.11: the hot loop uses these names.
_INSTRUCTION = TokenKind.INSTRUCTION
_KEYWORD = TokenKind.KEYWORD
_AXIS = TokenKind.AXIS
_ASSIGN = TokenKind.ASSIGN
_REGISTER = TokenKind.REGISTER
_MEMORY = TokenKind.MEMORY
_IMMEDIATE = TokenKind.IMMEDIATE
_NUMBER = TokenKind.NUMBER
_PORT = TokenKind.PORT
_LABEL_DEF = TokenKind.LABEL_DEF
_LABEL_REF = TokenKind.LABEL_REF
_NAME = TokenKind.NAME
_COMPARE = TokenKind.COMPARE
_OPERATOR = TokenKind.OPERATOR
_QUESTION = TokenKind.QUESTION
_COLON = TokenKind.COLON
_TEXT = TokenKind.TEXT
_COMMENT = TokenKind.COMMENT
_ERROR = TokenKind.ERROR
_SIMPLE = MappingProxyType(
    {
        "relative": TokenKind.RELATIVE,
        "operator": _OPERATOR,
        "question": _QUESTION,
        "colon": _COLON,
        "comma": TokenKind.COMMA,
    }
)
_KNOWN_WORDS = MappingProxyType(
    {**{k: (_KEYWORD, k) for k in _KEYWORDS}, **{k: (_AXIS, v) for k, v in _KEYS.items()}}
    | {f"J{j}": (_AXIS, f"J{j}") for j in range(1, 7)}
    | {f"G{g:02d}": (_INSTRUCTION, f"G{g:02d}") for g in (0, 1, 6, 7, 8, 9, 20, 21, 22, 23, 30, 40, 41)}
)
# After these a sign belongs to the operator, not to the number (`V0-3` is a subtraction).
_OPERAND_KINDS = frozenset({_REGISTER, _MEMORY, _IMMEDIATE, _NUMBER, _NAME, _AXIS, _LABEL_REF, _PORT})


def number_value(text: str) -> int | float:
    """The value of a number as the lexer reads it: int without a decimal point, else float."""
    if "." in text or len(text) > _MAX_INT_DIGITS:
        return float(text)
    return int(text)


def index_value(digits: str) -> int:
    """A register number or address; an absurdly long one stays absurd without int() of it raising."""
    return int(digits) if len(digits) <= _MAX_INT_DIGITS else 10**_MAX_INT_DIGITS


def classify_word(upper: str) -> tuple[TokenKind, str | int]:
    """Kind and normalised value of a word, given in upper case, out of context."""
    known = _KNOWN_WORDS.get(upper)
    if known is not None:
        return known
    numbered = _NUMBERED.fullmatch(upper)
    if numbered is not None:
        prefix, digits = numbered.groups()
        if prefix == "V":
            return _REGISTER, index_value(digits)
        if prefix == "U":
            return _MEMORY, index_value(digits)
        if prefix == "P":
            return _PORT, upper
        if prefix == "EQ":
            return _KEYWORD, upper
        return _AXIS, upper  # J1 … and JH1 …, J0 and J7 too: the parser names those
    code = _G_CODE.fullmatch(upper)
    if code is not None:
        if code.group(1) is not None:
            return _INSTRUCTION, "G0" + code.group(1)
        return _INSTRUCTION, upper  # G05, G6, G123: the parser reports what it does not know
    if upper.startswith("ENC"):
        return _KEYWORD, upper
    return _NAME, upper


def lex_line(text: str) -> list[Token]:
    """The tokens of one line (without its line end), blanks left out. Never raises: characters that
    form no token become ERROR tokens, full-width ones FULLWIDTH tokens (value: their ASCII form).

    Context within the line: the word after AJMP or ACALL is a LABEL_REF; `NAME:` is a LABEL_DEF unless a
    `?` came before it (then it is the `:` of IF_ELSE); after `G09 COM2=` and `G09 ENC…` the rest of the
    line up to a `//` comment is one TEXT token; a `+` or `-` that touches a number and follows no
    operand is the number's sign (`J3=-90`, but `V0-3`)."""
    tokens: list[Token] = []
    append = tokens.append
    question = False
    pos = 0
    length = len(text)
    while pos < length:
        rest_is_text = False
        for m in _PATTERN.finditer(text, pos):
            group = m.lastgroup
            end = m.end()
            if group == "word" or group == "uword":
                start = m.start(group)
                word = m.group(group)
                if word[-1] == ":":
                    word = word[:-1]
                    if not question:
                        append(_new(Token, (_LABEL_DEF, word + ":", start, end, word)))
                        continue
                    end -= 1
                kind, value = classify_word(word.upper())
                if tokens and tokens[-1].kind is _KEYWORD and tokens[-1].value in _LABEL_CALLERS:
                    kind, value = _LABEL_REF, word
                elif kind is _NAME:
                    value = word
                append(_new(Token, (kind, word, start, end, value)))
                if end != m.end():
                    append(_new(Token, (_COLON, ":", end, end + 1, None)))
                elif kind is _KEYWORD and value.startswith("ENC") and _after_g09(tokens):  # type: ignore[union-attr]
                    pos, rest_is_text = end, True
                    break
            elif group == "assign":
                append(_new(Token, (_ASSIGN, "=", end - 1, end, None)))
                if _is_com2(tokens):
                    pos, rest_is_text = end, True
                    break
            elif group == "number":
                start = m.start(group)
                word = m.group(group)
                if tokens and _sign_belongs_to(tokens, start):
                    sign = tokens.pop()
                    word = sign.text + word
                    start = sign.start
                append(_new(Token, (_NUMBER, word, start, end, number_value(word))))
            elif group == "immediate":
                word = m.group(group)
                append(_new(Token, (_IMMEDIATE, word, end - len(word), end, number_value(word[1:]))))
            elif group == "comment":
                word = m.group(group)
                append(_new(Token, (_COMMENT, word, end - len(word), end, None)))
            elif group == "port":
                word = m.group(group)
                append(_new(Token, (_PORT, word, end - len(word), end, word.upper())))
            elif group == "compare":
                word = m.group(group)
                append(_new(Token, (_COMPARE, word, end - len(word), end, word)))
            elif group == "hex":
                word = m.group(group)
                append(_new(Token, (TokenKind.HEX_BYTE, word, end - len(word), end, int(word[-9:-1], 16))))
            elif group == "fullwidth":
                word = m.group(group)
                append(_new(Token, (TokenKind.FULLWIDTH, word, end - len(word), end, to_ascii(word))))
            elif group == "junk" or group == "error":
                start = m.start(group)
                if tokens and tokens[-1].kind is _ERROR and tokens[-1].end == start:
                    last = tokens.pop()  # one ERROR token for a run of unreadable text
                    append(_new(Token, (_ERROR, last.text + m.group(group), last.start, end, None)))
                else:
                    append(_new(Token, (_ERROR, m.group(group), start, end, None)))
            else:
                kind = _SIMPLE[group]  # type: ignore[index]
                append(_new(Token, (kind, text[end - 1], end - 1, end, None)))
                if kind is _QUESTION:
                    question = True
        else:
            break
        if rest_is_text:
            pos = _append_text(text, pos, tokens)
    return tokens


def _append_text(text: str, pos: int, tokens: list[Token]) -> int:
    """The TEXT token from `pos` to the comment (or the end), trailing blanks left out; then the comment.
    After `COM2=` the text starts right at `pos`; after `ENC…` at its first non-blank."""
    mark = text.find("//", pos)
    stop = len(text) if mark < 0 else mark
    start = pos
    if tokens[-1].kind is _KEYWORD:
        while start < stop and text[start] in " \t":
            start += 1
    body = text[start:stop].rstrip(" \t")
    if body:
        tokens.append(_new(Token, (_TEXT, body, start, start + len(body), body)))
    if mark >= 0:
        tokens.append(_new(Token, (_COMMENT, text[mark:], mark, len(text), None)))
    return len(text)


def _after_g09(tokens: list[Token]) -> bool:
    return len(tokens) >= 2 and tokens[-2].kind is _INSTRUCTION and tokens[-2].value == "G09"


def _is_com2(tokens: list[Token]) -> bool:
    """`G09 COM2=`: the ASSIGN just appended follows COM2, which follows G09."""
    return (
        len(tokens) >= 3
        and tokens[-2].kind is _KEYWORD
        and tokens[-2].value == "COM2"
        and tokens[-3].kind is _INSTRUCTION
        and tokens[-3].value == "G09"
    )


def _sign_belongs_to(tokens: list[Token], start: int) -> bool:
    """Whether the `+` or `-` just before a number at `start` is its sign: it touches the number and no
    operand stands before it."""
    sign = tokens[-1]
    if sign.kind is not _OPERATOR or sign.end != start or sign.text not in ("+", "-"):
        return False
    return len(tokens) < 2 or tokens[-2].kind not in _OPERAND_KINDS
