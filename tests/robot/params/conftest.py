"""Test material: the vendor's Parameter.ini and its variants in other encodings, line ends and headers."""

from __future__ import annotations

import re
from collections.abc import Callable

import pytest

from app.resources import vendor_parameter_ini

Variant = Callable[[str, bool, str], bytes]


def vendor_variant(encoding: str, header: bool, eol: str) -> bytes:
    """The vendor's file re-encoded, with the given line end, with or without its header. A kept header
    states the real length of the body as written here (counted independently of the code under test)."""
    lines = vendor_parameter_ini().decode("gbk").split("\r\n")
    assert lines[-1] == ""  # the vendor's file ends with a line end
    if not header:
        return eol.join(lines[3:]).encode(encoding)
    body = eol.join(lines[3:]).encode(encoding)
    lines[2] = re.sub(r"^\d+", str(len(body)), lines[2])
    return (eol.join(lines[:3]) + eol).encode(encoding) + body


def line_number(data: bytes, start: bytes) -> int:
    """1-based number of the first line that begins with `start` (line ends: LF or CR LF)."""
    for number, line in enumerate(data.split(b"\n"), start=1):
        if line.startswith(start):
            return number
    raise AssertionError(f"no line starts with {start!r}")


@pytest.fixture
def vendor_bytes() -> bytes:
    return vendor_parameter_ini()


@pytest.fixture
def variant() -> Variant:
    return vendor_variant


@pytest.fixture
def line_at() -> Callable[[bytes, bytes], int]:
    return line_number
