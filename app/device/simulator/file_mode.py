"""File mode (0x11): three-line upload headers, exact-length bodies, read-back, the 2 s timeout."""

from __future__ import annotations

from collections.abc import Callable
from enum import Enum, auto
from typing import Protocol

from app.device import conventions
from app.device.messages import ControlByte
from app.device.simulator.slots import (
    BadHeader,
    ReadRequest,
    Slot,
    UploadRequest,
    parse_first_line,
    parse_length,
)

HEADER_LINE_MAX = 256
_CONTROL = frozenset(b.value for b in ControlByte if b is not ControlByte.STOP)
_LF, _CR = 0x0A, 0x0D


class SlotFlash(Protocol):
    def read_body(self, slot: Slot) -> bytes: ...

    def write_file(self, slot: Slot, name: bytes, body: bytes) -> None:
        """Store a complete upload (and apply it where it is the parameter file)."""
        ...


class Phase(Enum):
    READY = auto()  # no transfer under way
    TARGET = auto()  # header line 1
    NAME = auto()  # header line 2
    LENGTH = auto()  # header line 3
    BODY = auto()


class FileTransfer:
    """Bytes arriving in file mode. `wants_idle` turns true once a 0x10 may take effect."""

    def __init__(self, flash: SlotFlash, send: Callable[[bytes], None]) -> None:
        self._flash = flash
        self._send = send
        self.reset()

    def reset(self) -> None:
        """Drop whatever transfer is under way (the slot keeps what it held)."""
        self.phase = Phase.READY
        self._line = bytearray()
        self._slot: Slot | None = None
        self._name = b""
        self._length = 0
        self._body = bytearray()
        self._last_byte_at = 0.0
        self._idle_requested = False
        self.wants_idle = False

    @property
    def in_transfer(self) -> bool:
        return self.phase is not Phase.READY

    def on_byte(self, byte: int, now: float) -> None:
        if self.phase is Phase.BODY:
            self._last_byte_at = now
            self._body.append(byte)
            if len(self._body) == self._length:
                self._store()
            return
        if byte in _CONTROL:
            # not text: 0x05 is not answered here, mode bytes count only in idle, 0x10 after the transfer
            if byte == ControlByte.IDLE:
                self._idle_requested = True
                self.wants_idle = not self.in_transfer
            return
        if self.phase is Phase.READY:
            if byte in (_CR, _LF):
                return  # blank lines between transfers carry nothing
            self.phase = Phase.TARGET
        self._last_byte_at = now
        if byte != _LF:
            self._line.append(byte)
            if len(self._line) > HEADER_LINE_MAX:
                self._finish(conventions.format_error(conventions.ERR_HEADER))
            return
        line = bytes(self._line).removesuffix(b"\r")
        self._line.clear()
        self._on_header_line(line)

    def tick(self, now: float) -> None:
        if self.in_transfer and now - self._last_byte_at >= conventions.FILE_TIMEOUT_S - 1e-9:
            self._finish(conventions.format_error(conventions.ERR_TIMEOUT))

    def _on_header_line(self, line: bytes) -> None:
        if self.phase is Phase.TARGET:
            request = parse_first_line(line)
            if isinstance(request, BadHeader):
                self._finish(conventions.format_error(conventions.ERR_HEADER))
            elif isinstance(request, ReadRequest):
                body = self._flash.read_body(request.slot)
                self._send(body[: request.size])
                self._finish(None)
            elif isinstance(request, UploadRequest):
                self._slot = request.slot
                self.phase = Phase.NAME
        elif self.phase is Phase.NAME:
            self._name = line
            self.phase = Phase.LENGTH
        elif self.phase is Phase.LENGTH:
            length = parse_length(line)
            if length is None:
                self._finish(conventions.format_error(conventions.ERR_HEADER))
                return
            self._length = length
            self.phase = Phase.BODY
            if length == 0:
                self._store()

    def _store(self) -> None:
        assert self._slot is not None
        self._flash.write_file(self._slot, self._name, bytes(self._body))
        self._finish(conventions.OK_TEXT)

    def _finish(self, reply: str | None) -> None:
        if reply is not None:
            self._send(reply.encode("ascii") + conventions.EOL)
        idle = self._idle_requested
        self.reset()
        self._idle_requested = idle
        self.wants_idle = idle
