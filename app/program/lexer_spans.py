"""The spans of a line's tokens (where each starts and ends, and its kind), as `lex_line` gives them, faster.

A highlighter needs only the spans of the tokens it colours, not their values. Three ways, the
first that applies: the commonest shapes (an instruction with `KEY=value` targets, a comment line, a label)
by one regex match and string slicing; any other ASCII line without the lexer's context rules (COM2,
ENC…, `?`) by the lexer's own regex with its sign and label rules; the rest by the lexer. The tests hold
all three to the lexer's tokens."""

from __future__ import annotations

import re

from app.program.lexer import _LABEL_CALLERS, _OPERAND_KINDS, _PATTERN, classify_word, lex_line
from app.program.tokens import TokenKind

Span = tuple[int, int, TokenKind]  # start, end (exclusive), kind

# The kinds a span is given for: what a reader tells apart (no blanks, names, `=`, operators, commas).
SPAN_KINDS = frozenset(
    {
        TokenKind.INSTRUCTION,
        TokenKind.KEYWORD,
        TokenKind.AXIS,
        TokenKind.REGISTER,
        TokenKind.MEMORY,
        TokenKind.IMMEDIATE,
        TokenKind.NUMBER,
        TokenKind.HEX_BYTE,
        TokenKind.PORT,
        TokenKind.LABEL_DEF,
        TokenKind.LABEL_REF,
        TokenKind.TEXT,
        TokenKind.COMMENT,
        TokenKind.FULLWIDTH,
        TokenKind.ERROR,
    }
)
_INSTRUCTION = TokenKind.INSTRUCTION
_AXIS = TokenKind.AXIS
_NUMBER = TokenKind.NUMBER
_PORT = TokenKind.PORT
_COMMENT = TokenKind.COMMENT
_LABEL_DEF = TokenKind.LABEL_DEF
_LABEL_REF = TokenKind.LABEL_REF
_KEYWORD = TokenKind.KEYWORD
_ERROR = TokenKind.ERROR
_OPERATOR = TokenKind.OPERATOR
_NAME = TokenKind.NAME
# `G00 J1=10 J2=-3.5`, `G06 O=P3.1`, `G06 T=500`: single blanks, keys the lexer always reads as axes
# (J0 … J99, X Y Z A B C D T I O), plain numbers (a sign right after `=` is theirs) or ports.
_TARGETS = re.compile(r"G[0-9]+(?: (?:J[0-9]+|[XYZABCDTIO])=(?:-?[0-9]+(?:\.[0-9]+)?|P[0-9]+\.[0-9]+))+")
_LABEL = re.compile(r"(G[0-9]+) [A-Za-z_][A-Za-z0-9_]*:")
_CONTEXT = ("COM2", "ENC")  # words after which the lexer reads the rest of the line as text


def token_spans(text: str) -> list[Span]:
    """The spans of the lexer's tokens of SPAN_KINDS: what `line_spans` must give."""
    return [(t.start, t.end, t.kind) for t in lex_line(text) if t.kind in SPAN_KINDS]


def line_spans(text: str, words: dict[str, TokenKind] | None = None) -> list[Span]:
    """The spans of a line's tokens of SPAN_KINDS; `words` caches the kind of each word (a dict the caller
    keeps)."""
    if _TARGETS.fullmatch(text) is not None:
        return _target_spans(text)
    if text.startswith("//"):
        return [(0, len(text), _COMMENT)]
    if _LABEL.fullmatch(text) is not None:
        code = text.index(" ")
        return [(0, code, _INSTRUCTION), (code + 1, len(text), _LABEL_DEF)]
    if text.isascii() and "?" not in text:
        upper = text.upper()
        if not any(word in upper for word in _CONTEXT):
            return _scanned_spans(text, {} if words is None else words)
    return token_spans(text)


def _target_spans(text: str) -> list[Span]:
    parts = text.split(" ")
    pos = len(parts[0])
    spans: list[Span] = [(0, pos, _INSTRUCTION)]
    append = spans.append
    for part in parts[1:]:
        pos += 1
        eq = part.index("=")
        end = pos + len(part)
        append((pos, pos + eq, _AXIS))
        append((pos + eq + 1, end, _PORT if part[eq + 1] == "P" else _NUMBER))
        pos = end
    return spans


def _scanned_spans(text: str, words: dict[str, TokenKind]) -> list[Span]:
    """The lexer's regex over a line that needs none of its context rules but two: the sign of a number (a
    `+` or `-` touching it and following no operand), and the label named right after AJMP or ACALL."""
    spans: list[Span] = []
    append = spans.append
    last: TokenKind | None = None  # the kind of the token before, and of the one before that
    before: TokenKind | None = None
    sign_end = -1  # where a `+` or `-` just seen ends
    caller = False  # the token before is AJMP or ACALL
    for m in _PATTERN.finditer(text):
        group = m.lastgroup
        after_caller, caller = caller, False
        if group == "word" or group == "uword":
            start, end = m.span(group)
            word = m.group(group)
            if word[-1] == ":":
                kind = _LABEL_DEF  # no `?` on the line: a label
            elif after_caller:
                kind = _LABEL_REF
            else:
                kind = words.get(word)  # type: ignore[assignment]
                if kind is None:
                    kind = words[word] = classify_word(word.upper())[0]
                caller = kind is _KEYWORD and word.upper() in _LABEL_CALLERS
            if kind is not _NAME:
                append((start, end, kind))
        elif group == "number":
            start, end = m.span(group)
            kind = _NUMBER
            if sign_end == start and before not in _OPERAND_KINDS:
                start -= 1  # the sign is the number's: the two are one token
                last = before
            append((start, end, kind))
        elif group == "operator":
            end = m.end()
            sign_end = end if text[end - 1] in "+-" else -1
            before, last = last, _OPERATOR
            continue
        elif group == "junk" or group == "error":
            start, end = m.span(group)
            kind = _ERROR
            if spans and spans[-1][2] is _ERROR and spans[-1][1] == start:
                start = spans.pop()[0]  # one ERROR token for a run of unreadable text
            append((start, end, kind))
        elif group in _GROUP_KINDS:
            kind = _GROUP_KINDS[group]
            append((*m.span(group), kind))
        else:
            kind = TokenKind.ASSIGN  # assign, compare, relative, colon, comma: no operand, no colour
        before, last = last, kind
        sign_end = -1
    return spans


_GROUP_KINDS = {
    "port": _PORT,
    "immediate": TokenKind.IMMEDIATE,
    "comment": _COMMENT,
    "hex": TokenKind.HEX_BYTE,
}
