"""How a parameter value is written: which texts are numbers, and the text a number is written back as."""

from __future__ import annotations

import math
import re
from decimal import Decimal

# Plain decimals as the vendor writes them (`-90`, `64.5`, `100000.0`). Python's float() would also take
# `1e5`, `inf`, `1_000` and full-width digits, which a controller's parser cannot be trusted with.
_NUMBER_RE = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)", re.ASCII)
_FORBIDDEN = ("\r", "\n", ";", "//")


def parse_number(text: str) -> float | None:
    """The value as a number, or None where it is not a plain decimal."""
    stripped = text.strip()
    return float(stripped) if _NUMBER_RE.fullmatch(stripped) else None


def is_whole(number: float) -> bool:
    return number == int(number)


def format_value(value: str | float | int) -> str:
    """The text of a value for `key=value`: numbers in plain decimal form (never `1e-05`).

    Raises ValueError for a number that is not finite, or a text that would break the line."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{value!r} cannot be written as a parameter value")
        if value == 0:
            return "0.0"
        text = repr(value)
        return format(Decimal(text), "f") if "e" in text or "E" in text else text
    text = value.strip()
    for bad in _FORBIDDEN:
        if bad in text:
            raise ValueError(f"a value cannot contain {bad!r}: {text!r}")
    return text
