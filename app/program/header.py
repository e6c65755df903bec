"""The optional three-line header of a program file: `WR=T_5` (or `FILE=T_5`), a name, the body's length.

Read by the Parameter.ini document's own reader (app/robot/params/header.py), for the slots of programs:
ST, T_0 … T_120, oq (and INI, so that a parameter file opened here keeps its header)."""

from __future__ import annotations

import re
from collections.abc import Sequence

from app.robot.params.header import (
    HEADER_LINES,
    FileHeader,
    HeaderKind,
    looks_like_header_start,
    parse_header_for_slots,
)

__all__ = [
    "HEADER_LINES",
    "FileHeader",
    "HeaderKind",
    "body_length",
    "looks_like_header_start",
    "parse_header",
]

PROGRAM_SLOTS = frozenset({"ST", "INI", "OQ"} | {f"T_{n}" for n in range(121)})
_LINE_ENDS = re.compile(r"\r\n|\r|\n")


def parse_header(texts: Sequence[str]) -> FileHeader | None:
    """The header in the first three lines, or None where they are not one (slot upper case)."""
    return parse_header_for_slots(texts, PROGRAM_SLOTS)


def body_length(body: str, encoding: str = "gbk") -> int:
    """Bytes of the body as an upload sends it: CR LF line ends, encoded (a character the encoding
    lacks counts as one byte; the upload itself refuses such a body)."""
    return len(_LINE_ENDS.sub("\r\n", body).encode(encoding, "replace"))
