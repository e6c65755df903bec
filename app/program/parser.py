"""Reading a program into typed instructions: `parse_line` for one line, `parse_program` for a file."""

from __future__ import annotations

import gc
import re
from collections.abc import Iterator
from contextlib import contextmanager
from types import MappingProxyType

from app.findings import Text
from app.program import instructions as ins
from app.program.fullwidth import to_ascii
from app.program.grammar import read_tokens
from app.program.header import HEADER_LINES, looks_like_header_start, parse_header
from app.program.instructions import Instruction, Invalid
from app.program.lexer import lex_line
from app.program.parsed import ParsedLine, Program
from app.program.quick_read import builder, quick_read
from app.program.tokens import Token, TokenKind

_COMMENT = TokenKind.COMMENT
_FULLWIDTH = TokenKind.FULLWIDTH
_LINE_SPLIT = re.compile(r"\r\n|\r|\n")
# str.splitlines ends lines at these too, an editor (and the controller) does not.
_OTHER_LINE_ENDS = "\v\f\x1c\x1d\x1e\x85\u2028\u2029"


_Read = tuple[tuple[Instruction, ...], int | None, tuple[Token, ...]]
_parsed_line = builder(ParsedLine)


def _read(text: str) -> _Read:
    return quick_read(text) or read_by_tokens(text)


def read_by_tokens(text: str) -> _Read:
    """A line read the general way, through its tokens, whatever its shape: the instructions, the column
    of its comment and its FULLWIDTH tokens. `parse_line` takes a shortcut for the commonest shapes."""
    tokens = lex_line(text)
    fullwidth = tuple(t for t in tokens if t.kind is _FULLWIDTH)
    if fullwidth:
        tokens = lex_line(to_ascii(text))
    comment = None
    if tokens and tokens[-1].kind is _COMMENT:
        comment = tokens[-1].start
        tokens = tokens[:-1]
    return read_tokens(tokens, to_ascii(text) if fullwidth else text), comment, fullwidth


def parse_line(text: str, line_no: int) -> ParsedLine:
    """One line (without its line end) at 1-based line number `line_no`. Never raises."""
    instructions, comment, fullwidth = _read(text)
    return ParsedLine(line_no, text, instructions, comment, fullwidth)


def split_lines(text: str) -> list[str]:
    """Lines as an editor numbers them: CR LF, LF and a lone CR each end one; a final line end opens no
    further line."""
    if text and not any(mark in text for mark in _OTHER_LINE_ENDS):
        return text.splitlines()  # the same lines, five times as fast
    lines = _LINE_SPLIT.split(text)
    if len(lines) > 1 and lines[-1] == "":
        lines.pop()
    return lines


def parse_program(text: str, previous: Program | None = None) -> Program:
    """A whole program as opened: a leading `WR=`/`FILE=` header is taken off and kept; line numbers count
    the file as opened. Never raises. `previous`, the parse of an earlier version of the same file (the
    editor's, before an edit), lends the instructions of every line whose text is unchanged."""
    with _collector_kept_off():
        return _parse_program(text, previous)


@contextmanager
def _collector_kept_off() -> Iterator[None]:
    """Python's cycle collector kept off a parse's nodes: some ten per line, all kept, none in a cycle.
    Run every 700 new objects, the collector would walk them again and again while they are built, then
    once more in each of its two young generations, and find nothing (a seventh of the lint time of a
    long program). So it is paused while they are built; after, the nodes (with whatever else is young)
    go straight to the oldest generation, gc.freeze then gc.unfreeze (two list splices), which the
    collector walks only in a full collection, as any long-lived object. Where the caller paused the
    collector, or froze objects of its own (unfreezing would release them), it is left alone."""
    if not gc.isenabled():
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        if gc.get_freeze_count() == 0:
            gc.freeze()
            gc.unfreeze()
        gc.enable()


def _parse_program(text: str, previous: Program | None) -> Program:
    lines = split_lines(text)
    header = parse_header(lines[:HEADER_LINES])
    first = 0
    body = text
    if header is not None:
        first = HEADER_LINES
        for _ in range(HEADER_LINES):
            m = _LINE_SPLIT.search(body)
            body = body[m.end() :] if m is not None else ""
    # Identical lines parse alike and nodes hold no line number: each distinct text is read once.
    seen: dict[str, _Read] = {}
    if previous is not None:
        for old in previous.lines:
            if old.number != 1:  # line 1 may carry the finding of an incomplete header instead
                seen[old.text] = (old.instructions, old.comment_start, old.fullwidth)
    parsed: list[ParsedLine] = []
    append = parsed.append
    labels: dict[str, int] = {}
    label = ins.Label
    make = _parsed_line
    number = first
    body_lines = lines[first:] if first else lines
    if first == 0 and looks_like_header_start(lines[0]):
        read = _read(lines[0])
        append(make(1, lines[0], (_incomplete_header(lines[0]),), read[1], read[2]))
        body_lines = lines[1:]
        number = 1
    for line in body_lines:
        number += 1
        read = seen.get(line)
        if read is None:
            read = seen[line] = quick_read(line) or read_by_tokens(line)
        instructions = read[0]
        append(make(number, line, instructions, read[1], read[2]))
        for instruction in instructions:
            if type(instruction) is label:
                labels.setdefault(instruction.name, number)  # type: ignore[union-attr]
    return Program(tuple(parsed), header, body, MappingProxyType(labels))


def _incomplete_header(line: str) -> Invalid:
    return Invalid(
        "P001",
        Text(
            "a header needs three lines: `WR=slot` (ST, T_0 … T_120, oq), the file's name, "
            "its length in bytes",
            "文件头需要三行：`WR=文件`（ST、T_0 … T_120、oq）、文件名、长度（字节）",
        ),
        0,
        len(line.rstrip()),
    )
