"""The grammar of one line of Parameter.ini: key=value, `//` comment, `////SECTION:` heading, or blank."""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

COMMENT_MARK = "//"
KEY_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_ENTRY_RE = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*=")
_HEADING_RE = re.compile(r"\s*////\s*([A-Za-z_][A-Za-z0-9_]*)\s*:")


class LineKind(Enum):
    BLANK = "blank"
    COMMENT = "comment"
    HEADING = "heading"
    ENTRY = "entry"
    HEADER = "header"  # one of the three lines FILE=INI / name / length
    INVALID = "invalid"


class Problem(Enum):
    """Why a line is INVALID."""

    NOT_A_LINE = "not a line"  # neither key=value, comment, heading nor blank
    BROKEN_HEADER = "broken header"  # a first line FILE=… / WR=… without a complete INI header


@dataclass(frozen=True, slots=True)
class LineSyntax:
    """What one line says. Offsets are 0-based character positions in the decoded line (end exclusive)."""

    kind: LineKind
    key: str = ""
    key_start: int = 0
    value: str = ""
    value_start: int = 0
    value_end: int = 0
    semicolon: bool = False
    comment: str | None = None  # the text after `//`, stripped
    heading: str = ""
    problem: Problem | None = None


def parse_line(text: str) -> LineSyntax:
    """Classify a decoded line (without its line end). Never raises."""
    mark = text.find(COMMENT_MARK)
    code = text if mark < 0 else text[:mark]
    comment = None if mark < 0 else text[mark + len(COMMENT_MARK) :].strip()
    if not code.strip():
        if comment is None:
            return LineSyntax(LineKind.BLANK)
        heading = _HEADING_RE.match(text)
        if heading:
            return LineSyntax(LineKind.HEADING, comment=comment, heading=heading.group(1))
        return LineSyntax(LineKind.COMMENT, comment=comment)
    entry = _ENTRY_RE.match(code)
    if entry is None:
        return LineSyntax(LineKind.INVALID, comment=comment, problem=Problem.NOT_A_LINE)
    rest = code[entry.end() :]
    start = entry.end() + (len(rest) - len(rest.lstrip()))
    value = rest.strip()
    semicolon = value.endswith(";")
    if semicolon:
        value = value[:-1].rstrip()
    return LineSyntax(
        LineKind.ENTRY,
        key=entry.group(1),
        key_start=entry.start(1),
        value=value,
        value_start=start,
        value_end=start + len(value),
        semicolon=semicolon,
        comment=comment,
    )
