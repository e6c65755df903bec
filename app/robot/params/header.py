"""The optional three-line header of Parameter.ini: `FILE=INI` (or `WR=INI`), a name, the body's length."""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from enum import StrEnum

from app.robot.params.syntax import COMMENT_MARK

PARAMETER_SLOT = "INI"
_PARAMETER_SLOTS = frozenset({PARAMETER_SLOT})
HEADER_LINES = 3
# A longer stated length reads as 10**18, absurd all the same: int() of thousands of digits raises.
_LENGTH_DIGITS = 18
# re.ASCII: with IGNORECASE alone, the Kelvin sign would match "K" and full-width digits would match \d.
_KIND_RE = re.compile(r"\s*(FILE|WR)\s*=\s*([A-Za-z0-9_,]+)\s*;?\s*(?://.*)?", re.ASCII | re.IGNORECASE)
_LENGTH_RE = re.compile(r"\s*(\d+)\s*;?\s*(?://.*)?", re.ASCII)


class HeaderKind(StrEnum):
    FILE = "FILE"  # a file on disk
    WR = "WR"  # the upload form


@dataclass(frozen=True, slots=True)
class FileHeader:
    """The header as written in the file. `stated_length` is the length found there, right or not."""

    kind: HeaderKind
    slot: str
    name: str
    stated_length: int
    length_start: int  # 0-based character offset of the length's digits on line 3
    length_end: int


def looks_like_header_start(text: str) -> bool:
    """Whether a first line reads `FILE=…` or `WR=…`, complete header or not."""
    return _KIND_RE.fullmatch(text) is not None


def parse_header(texts: Sequence[str]) -> FileHeader | None:
    """The header in the first three decoded lines, or None where they are not an INI header."""
    return parse_header_for_slots(texts, _PARAMETER_SLOTS)


def parse_header_for_slots(texts: Sequence[str], slots: Collection[str]) -> FileHeader | None:
    """The header in the first three decoded lines, or None where they are not a header naming one of
    `slots` (given in upper case; the file's spelling of the slot may be of either case)."""
    if len(texts) < HEADER_LINES:
        return None
    kind = _KIND_RE.fullmatch(texts[0])
    length = _LENGTH_RE.fullmatch(texts[2])
    if kind is None or length is None:
        return None
    slot = kind.group(2).upper()
    if slot not in slots:
        return None
    mark = texts[1].find(COMMENT_MARK)
    name = (texts[1] if mark < 0 else texts[1][:mark]).strip()
    digits = length.group(1)
    return FileHeader(
        kind=HeaderKind(kind.group(1).upper()),
        slot=slot,
        name=name,
        stated_length=int(digits) if len(digits) <= _LENGTH_DIGITS else 10**_LENGTH_DIGITS,
        length_start=length.start(1),
        length_end=length.end(1),
    )
