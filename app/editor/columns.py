"""Python string indices to Qt's UTF-16 positions: they differ after a character beyond the BMP."""

from __future__ import annotations


def utf16_positions(text: str) -> list[int] | None:
    """For each index 0…len(text) of `text`, its position in UTF-16 units; None where they are equal
    (every character in the BMP, the case of nearly every line)."""
    if text.isascii() or all(ord(c) <= 0xFFFF for c in text):
        return None
    positions = [0]
    for c in text:
        positions.append(positions[-1] + (2 if ord(c) > 0xFFFF else 1))
    return positions


def python_index(text: str, utf16: int) -> int:
    """The index into `text` of the character at UTF-16 position `utf16` (a cursor's positionInBlock)."""
    positions = utf16_positions(text)
    if positions is None:
        return utf16
    for index, unit in enumerate(positions):
        if unit >= utf16:
            return index
    return len(text)
