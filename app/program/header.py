"""The optional three-line header of a program file: `WR=T_5` (or `FILE=T_5`), a name, the body's length.

Detected as the Parameter.ini document detects its own (app/robot/params/header.py), for the slots of
programs: ST, T_0 … T_120, oq (and INI, so that a parameter file opened here keeps its header)."""

from __future__ import annotations

import re
from collections.abc import Sequence

from app.robot.params.header import HEADER_LINES, FileHeader, HeaderKind

__all__ = ["HEADER_LINES", "FileHeader", "HeaderKind", "body_length", "parse_header"]

# re.ASCII: with IGNORECASE alone, the Kelvin sign would match "K" and full-width digits would match \d.
_KIND_RE = re.compile(r"\s*(FILE|WR)\s*=\s*([A-Za-z0-9_,]+)\s*;?\s*(?://.*)?", re.ASCII | re.IGNORECASE)
_LENGTH_RE = re.compile(r"\s*(\d+)\s*;?\s*(?://.*)?", re.ASCII)
_SLOT_RE = re.compile(r"ST|INI|OQ|T_(?:[0-9]|[1-9][0-9]|1[01][0-9]|120)", re.ASCII)
_LINE_ENDS = re.compile(r"\r\n|\r|\n")
COMMENT_MARK = "//"


def looks_like_header_start(text: str) -> bool:
    """Whether a first line reads `WR=…` or `FILE=…`, complete header or not."""
    return _KIND_RE.fullmatch(text) is not None


def parse_header(texts: Sequence[str]) -> FileHeader | None:
    """The header in the first three lines, or None where they are not one (slot upper case)."""
    if len(texts) < HEADER_LINES:
        return None
    kind = _KIND_RE.fullmatch(texts[0])
    length = _LENGTH_RE.fullmatch(texts[2])
    if kind is None or length is None or _SLOT_RE.fullmatch(kind.group(2).upper()) is None:
        return None
    mark = texts[1].find(COMMENT_MARK)
    name = (texts[1] if mark < 0 else texts[1][:mark]).strip()
    digits = length.group(1)
    return FileHeader(
        kind=HeaderKind(kind.group(1).upper()),
        slot=kind.group(2).upper(),
        name=name,
        stated_length=int(digits) if len(digits) <= 18 else 10**18,
        length_start=length.start(1),
        length_end=length.end(1),
    )


def body_length(body: str, encoding: str = "gbk") -> int:
    """Bytes of the body as an upload sends it: CR LF line ends, encoded (a character the encoding
    lacks counts as one byte; the upload itself refuses such a body)."""
    return len(_LINE_ENDS.sub("\r\n", body).encode(encoding, "replace"))
