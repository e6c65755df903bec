"""Which text encoding a Parameter.ini is in (GBK or UTF-8, detected or chosen), decoded losslessly."""

from __future__ import annotations

import codecs

GBK = "gbk"
UTF8 = "utf-8"
ENCODINGS = (GBK, UTF8)
BOM = codecs.BOM_UTF8
# Undecodable bytes become lone surrogates and encode back to the very same bytes, so any file round-trips.
LOSSLESS = "surrogateescape"

_ALIASES = {"gbk": GBK, "gb2312": GBK, "utf-8": UTF8, "utf-8-sig": UTF8}


def normalize_encoding(name: str) -> str:
    """`GBK`, `cp936`, `gb2312` -> "gbk"; `utf8`, `UTF-8`, `utf-8-sig` -> "utf-8"; others raise ValueError."""
    try:
        canonical = codecs.lookup(name).name
    except LookupError:
        raise ValueError(f"unknown encoding {name!r}: a parameter file is GBK or UTF-8") from None
    if canonical not in _ALIASES:
        raise ValueError(f"encoding {name!r} not supported: a parameter file is GBK or UTF-8")
    return _ALIASES[canonical]


def detect_encoding(data: bytes) -> str:
    """UTF-8 where the bytes carry a BOM or decode strictly as UTF-8 with some non-ASCII text, else GBK.

    Plain ASCII is reported as GBK, the controller's wire encoding: both read it the same. Bytes that
    neither decodes cleanly go to the one with fewer undecodable bytes (GBK on a tie)."""
    if data.startswith(BOM):
        return UTF8
    if data.isascii():
        return GBK
    try:
        data.decode(UTF8)
        return UTF8
    except UnicodeDecodeError:
        pass
    try:
        data.decode(GBK)
        return GBK
    except UnicodeDecodeError:
        pass
    return UTF8 if _undecodable(data, UTF8) < _undecodable(data, GBK) else GBK


def _undecodable(data: bytes, encoding: str) -> int:
    return sum(1 for ch in data.decode(encoding, LOSSLESS) if "\udc80" <= ch <= "\udcff")


def decode(raw: bytes, encoding: str) -> str:
    return raw.decode(encoding, LOSSLESS)


def encode(text: str, encoding: str) -> bytes:
    return text.encode(encoding, LOSSLESS)


def shown(text: str) -> str:
    """Text fit for a message: undecodable bytes written as `\\xNN` (a lone surrogate cannot be printed)."""
    if not any("\udc80" <= ch <= "\udcff" for ch in text):
        return text
    return "".join(f"\\x{ord(ch) - 0xDC00:02X}" if "\udc80" <= ch <= "\udcff" else ch for ch in text)
