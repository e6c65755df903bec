"""The controller's file slots (T_0…T_120, INI, oq) and the first line of a file-mode transfer."""

from __future__ import annotations

import re
from dataclasses import dataclass

from app.device.conventions import RUN_SLOTS
from app.device.protocol import Slot

INI = Slot.parameters()
HOMING = Slot.homing()
RUN_FILE = Slot.run(0)


def all_slots() -> tuple[Slot, ...]:
    return (*(Slot.run(i) for i in RUN_SLOTS), INI, HOMING)


@dataclass(frozen=True, slots=True)
class UploadRequest:
    slot: Slot


@dataclass(frozen=True, slots=True)
class ReadRequest:
    slot: Slot
    size: int


@dataclass(frozen=True, slots=True)
class BadHeader:
    """A first line that names no slot (or a read-back whose size is not a number)."""

    line: bytes


FileRequest = UploadRequest | ReadRequest | BadHeader

_READ = re.compile(r"(R|P|Q|H_(\d{1,3}))\s*,\s*(\d+)")


def header_text(line: bytes) -> str:
    """A header line without its `//` comment and surrounding blanks (the vendor's files carry comments
    there: `1546 //文件长度`)."""
    text = line.decode("gbk", errors="replace")
    cut = text.find("//")
    if cut >= 0:
        text = text[:cut]
    return text.strip()


def parse_slot_name(name: str) -> Slot | None:
    """`ST`, `T_0`…`T_120`, `INI`, `oq`, case-insensitive; None for anything else."""
    try:
        return Slot.parse(name)
    except ValueError:
        return None


def parse_first_line(line: bytes) -> FileRequest:
    """`WR=T_5` (upload), `WR=R,100` / `WR=H_5,100` / `WR=P,100` / `WR=Q,100` (read back)."""
    text = header_text(line)
    key, sep, rest = text.partition("=")
    if not sep or key.strip().upper() != "WR":
        return BadHeader(line)
    rest = rest.strip()
    m = _READ.fullmatch(rest.upper())
    if m:
        which, run_index, size = m.group(1), m.group(2), int(m.group(3))
        if which == "R":
            return ReadRequest(RUN_FILE, size)
        if which == "P":
            return ReadRequest(INI, size)
        if which == "Q":
            return ReadRequest(HOMING, size)
        if int(run_index) in RUN_SLOTS:
            return ReadRequest(Slot.run(int(run_index)), size)
        return BadHeader(line)
    slot = parse_slot_name(rest)
    return UploadRequest(slot) if slot is not None else BadHeader(line)


def parse_length(line: bytes) -> int | None:
    """The third header line: a whole number of bytes, or None."""
    text = header_text(line)
    return int(text) if text.isascii() and text.isdigit() else None
