"""A parsed program: its lines with their instructions, the on-disk header it had, and its labels."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from app.program.header import HEADER_LINES, FileHeader
from app.program.instructions import Instruction
from app.program.tokens import Token


@dataclass(frozen=True, slots=True)
class ParsedLine:
    """One line: `number` is 1-based in the file as opened (header included). `fullwidth` holds the
    FULLWIDTH tokens (each with its ASCII value); the instructions were read from the line with those
    replaced, so a slip like `G08 LABEL1：` still defines its label (and is reported as P003)."""

    number: int
    text: str
    instructions: tuple[Instruction, ...]
    comment_start: int | None  # 0-based column of `//`
    fullwidth: tuple[Token, ...]


@dataclass(frozen=True, slots=True)
class Program:
    """`lines` are the body's lines (after the header, where there is one), in order. `labels` maps each
    label to the line number of its first definition. `body` is the text after the header, line ends as
    given: what an upload sends (with CR LF)."""

    lines: tuple[ParsedLine, ...]
    header: FileHeader | None
    body: str
    labels: Mapping[str, int]

    @property
    def first_line(self) -> int:
        """The number of the body's first line: 4 after a header, else 1."""
        return HEADER_LINES + 1 if self.header is not None else 1

    def line(self, number: int) -> ParsedLine:
        """The line of that number (as in `ParsedLine.number`); IndexError where the body has none."""
        index = number - self.first_line
        if not 0 <= index < len(self.lines):
            raise IndexError(f"line {number} is not in the program's body")
        return self.lines[index]

    def instructions(self) -> Iterator[tuple[ParsedLine, Instruction]]:
        """Every instruction with its line, in order."""
        for line in self.lines:
            for instruction in line.instructions:
                yield line, instruction
