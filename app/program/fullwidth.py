"""The full-width characters a Chinese input method slips into code, and their ASCII equivalents."""

from __future__ import annotations

from types import MappingProxyType

# U+FF01–FF5E are the full-width forms of ASCII 0x21–0x7E; the rest are what an input method in Chinese
# mode types for space . ' < > (the ideographic space and full stop, curly quotes, angle quotes).
_EXTRA = (
    ("\u3000", " "),
    ("\u3002", "."),
    ("\u2018", "'"),
    ("\u2019", "'"),
    ("\u300a", "<"),
    ("\u300b", ">"),
)
FULLWIDTH_CLASS = "\uff01-\uff5e" + "".join(wide for wide, _ in _EXTRA)
_TABLE = MappingProxyType(
    {**{c: c - 0xFEE0 for c in range(0xFF01, 0xFF5F)}, **{ord(wide): narrow for wide, narrow in _EXTRA}}
)


def to_ascii(text: str) -> str:
    """Every full-width character replaced by its ASCII equivalent, one character for one: columns stay."""
    return text.translate(_TABLE)
