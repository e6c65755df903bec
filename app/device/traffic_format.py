"""How traffic on the link is shown as text: records split into lines and control bytes, named and stamped.

A `Traffic` record is whatever one read or one write on the port moved: an incoming chunk may hold several
lines, half a line, mode bytes in between; an upload goes out in 256-byte pieces. `TrafficSplitter` turns
records into `TrafficEntry` values, one per line or control byte, joining a line that spans records (an
unfinished line waits for its end, or is shown as it is by `flush` once it has waited long enough).

Rules where the bytes leave room:
- Out: a record of exactly one control-byte value is that control byte (`b"0"` is `0x30 STOP`; `b"0\\r\\n"`
  is the stop *line* `0`), unless it continues unfinished text of the same origin (a byte of an upload).
- In: 0x10–0x15 never occur in text (protocol.md section 1), so each is a mode byte (`0x14 DEBUG`)
  wherever it arrives; the text around it carries on.
- Lines end at CR LF, LF or a lone CR, as the decoder reads them; a CR at the end of a record waits for
  the next byte to know whether an LF follows.
- Polls, for the "hide polls" filter: what the poller sent (Origin.POLL); a mode byte that came in a
  record of nothing but mode bytes, or that answers a 0x05 the poller sent (0x05 are answered in the
  order sent; a 0x10 forgets those outstanding, as file mode leaves some unanswered); and a `NAME=value`
  line answering a polled `P=NAME`. Over an instant line (the simulator) an answer can be recorded
  before its query: a mode byte alone is still hidden, a `NAME=value` line then shows.
"""

from __future__ import annotations

import codecs
import re
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime
from enum import Enum

from app.device.link import Direction, Origin, Traffic
from app.device.messages import ControlByte, Mode

_MODE_BYTE = re.compile(rb"[\x10-\x15]")
_MODE_BYTES = bytes(range(Mode.IDLE, Mode.RESET + 1))
_LINE_END = re.compile(rb"\r\n|\n|\r")
_CONTROL_VALUES = frozenset(b.value for b in ControlByte)
_POLLED_QUERY = re.compile(rb"P=([A-Za-z0-9_]+)\r?\n?$")
_VALUE_NAME = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)=")
_AWAITED_CAP = 64  # polled names whose answers never came are forgotten beyond this


class EntryKind(Enum):
    CONTROL = "control"  # a control byte the host sent alone
    MODE = "mode"  # a mode byte from the controller (0x10–0x15)
    LINE = "line"  # a text line with its line end
    TEXT = "text"  # bytes without a line end (a line cut short, a body without a final CR LF)


@dataclass(frozen=True, slots=True)
class TrafficEntry:
    """One row of the console: a line or a control byte, with the monotonic time it was complete."""

    time: float
    direction: Direction
    origin: Origin | None
    kind: EntryKind
    data: bytes  # the bytes as they passed, line end included (mode bytes inside a line excluded)
    text: str  # what the console shows for it: `P=VE`, `0x14 DEBUG`
    poll: bool = False

    @property
    def hex(self) -> str:
        """`50 3D 56 45 0D 0A`"""
        return self.data.hex(" ").upper()


def escape_text(text: str) -> str:
    """Non-printable characters as `\\xNN` (`\\uNNNN` above 0xFF), so nothing invisible hides in a row."""
    if text.isprintable():
        return text
    return "".join(
        c if c.isprintable() else (f"\\x{ord(c):02x}" if ord(c) < 0x100 else f"\\u{ord(c):04x}") for c in text
    )


def line_text(data: bytes, encoding: str) -> str:
    """A line's bytes as text: its line end stripped, decoded, undecodable bytes and controls as `\\xNN`."""
    if data.endswith(b"\r\n"):
        data = data[:-2]
    elif data.endswith((b"\n", b"\r")):
        data = data[:-1]
    try:
        codecs.lookup(encoding)
    except LookupError:
        encoding = "ascii"
    return escape_text(data.decode(encoding, errors="backslashreplace"))


def format_time(wall: float, *, with_date: bool = False) -> str:
    """`12:34:56.789` (local time, milliseconds), or `2024-05-01 12:34:56.789` with the date."""
    return RowFormatter(0.0).time(wall, with_date=with_date)


def format_entry(
    entry: TrafficEntry, clock_offset: float, *, hex_view: bool = False, with_date: bool = False
) -> str:
    """`12:34:56.789 OUT user   P=VE`: wall-clock time (monotonic time + `clock_offset`), direction, origin,
    then the text or the bytes in hex."""
    return RowFormatter(clock_offset).row(entry, hex_view=hex_view, with_date=with_date)


class RowFormatter:
    """`format_entry` for many rows: it remembers the clock text of the last second it formatted, so
    that 50,000 rows (a search, a save) cost little more than joining their strings."""

    def __init__(self, clock_offset: float) -> None:
        self.clock_offset = clock_offset  # wall clock = monotonic time + offset
        self._seconds: dict[bool, tuple[int, str]] = {}

    def time(self, wall: float, *, with_date: bool = False) -> str:
        seconds, millis = divmod(round(wall * 1000), 1000)
        last = self._seconds.get(with_date)
        if last is not None and last[0] == seconds:
            stamp = last[1]
        else:
            stamp = datetime.fromtimestamp(seconds).strftime("%Y-%m-%d %H:%M:%S" if with_date else "%H:%M:%S")
            self._seconds[with_date] = (seconds, stamp)
        return f"{stamp}.{millis:03d}"

    def row(self, entry: TrafficEntry, *, hex_view: bool = False, with_date: bool = False) -> str:
        stamp = self.time(entry.time + self.clock_offset, with_date=with_date)
        arrow = "OUT" if entry.direction is Direction.OUT else "IN"
        who = entry.origin.value if entry.origin is not None else ""
        body = entry.hex if hex_view else entry.text
        return f"{stamp} {arrow:<3} {who:<6} {body}"


@dataclass
class _Unfinished:
    data: bytearray
    origin: Origin | None
    time: float  # when its last byte passed


class TrafficSplitter:
    """Feed records in the order they passed; get entries in the order they became complete."""

    def __init__(self) -> None:
        self._unfinished: dict[Direction, _Unfinished] = {}
        self._awaited: deque[str] = deque(maxlen=_AWAITED_CAP)  # names of `P=NAME` polls not yet answered
        self._queries: deque[Origin | None] = deque(maxlen=_AWAITED_CAP)  # who sent the 0x05 not answered

    @property
    def has_unfinished(self) -> bool:
        return bool(self._unfinished)

    def feed(self, record: Traffic, encoding: str) -> list[TrafficEntry]:
        if record.direction is Direction.OUT:
            return self._feed_out(record, encoding)
        return self._feed_in(record, encoding)

    def feed_all(self, records: Iterable[Traffic], encoding: str) -> list[TrafficEntry]:
        return [entry for record in records for entry in self.feed(record, encoding)]

    def flush(self, encoding: str, before: float | None = None) -> list[TrafficEntry]:
        """Unfinished text whose last byte passed before `before` (all of it where None), as TEXT entries:
        a line whose end never comes is still shown."""
        out: list[TrafficEntry] = []
        for direction, part in list(self._unfinished.items()):
            if before is None or part.time < before:
                del self._unfinished[direction]
                out.append(self._entry(part.time, direction, part.origin, bytes(part.data), encoding))
        return out

    # --- out --------------------------------------------------------------------------------------
    def _feed_out(self, record: Traffic, encoding: str) -> list[TrafficEntry]:
        out: list[TrafficEntry] = []
        part = self._unfinished.get(Direction.OUT)
        if part is not None and part.origin is not record.origin:
            # Text cut short (a cancelled upload) must not run into what another sender wrote.
            del self._unfinished[Direction.OUT]
            out.append(self._entry(part.time, Direction.OUT, part.origin, bytes(part.data), encoding))
            part = None
        data = record.data
        if part is None and len(data) == 1 and data[0] in _CONTROL_VALUES:
            byte = ControlByte(data[0])
            poll = record.origin is Origin.POLL
            if byte is ControlByte.QUERY:
                self._queries.append(record.origin)
            elif byte is ControlByte.IDLE:
                self._queries.clear()
            entry = TrafficEntry(
                record.time, Direction.OUT, record.origin, EntryKind.CONTROL, data, byte.label, poll
            )
            out.append(entry)
            return out
        out += self._add_text(record.time, Direction.OUT, record.origin, data, encoding)
        return out

    # --- in ---------------------------------------------------------------------------------------
    def _feed_in(self, record: Traffic, encoding: str) -> list[TrafficEntry]:
        data = record.data
        only_modes = not data.translate(None, _MODE_BYTES)
        out: list[TrafficEntry] = []
        start = 0
        for match in _MODE_BYTE.finditer(data):
            out += self._add_text(record.time, Direction.IN, None, data[start : match.start()], encoding)
            byte = ControlByte(data[match.start()])
            asked = self._queries.popleft() if self._queries else None
            poll = only_modes or asked is Origin.POLL
            raw = bytes((byte.value,))
            out.append(TrafficEntry(record.time, Direction.IN, None, EntryKind.MODE, raw, byte.label, poll))
            start = match.end()
        out += self._add_text(record.time, Direction.IN, None, data[start:], encoding)
        return out

    # --- text -------------------------------------------------------------------------------------
    def _add_text(
        self, when: float, direction: Direction, origin: Origin | None, data: bytes, encoding: str
    ) -> list[TrafficEntry]:
        if not data:
            return []
        part = self._unfinished.pop(direction, None)
        buffer = bytes(part.data) + data if part is not None else data
        out: list[TrafficEntry] = []
        start = 0
        for match in _LINE_END.finditer(buffer):
            if match.group() == b"\r" and match.end() == len(buffer):
                break  # an LF may follow in the next record
            out.append(self._entry(when, direction, origin, buffer[start : match.end()], encoding))
            start = match.end()
        if start < len(buffer):
            self._unfinished[direction] = _Unfinished(bytearray(buffer[start:]), origin, when)
        return out

    def _entry(
        self, when: float, direction: Direction, origin: Origin | None, data: bytes, encoding: str
    ) -> TrafficEntry:
        ended = data.endswith((b"\n", b"\r"))
        kind = EntryKind.LINE if ended else EntryKind.TEXT
        text = line_text(data, encoding)
        poll = self._is_poll(direction, origin, data, text)
        return TrafficEntry(when, direction, origin, kind, data, text, poll)

    def _is_poll(self, direction: Direction, origin: Origin | None, data: bytes, text: str) -> bool:
        if direction is Direction.OUT:
            if origin is not Origin.POLL:
                return False
            query = _POLLED_QUERY.match(data)
            if query is not None:
                self._awaited.append(query.group(1).decode("ascii").upper())
            return True
        name = _VALUE_NAME.match(text)
        if name is None or not self._awaited:
            return False
        word = name.group(1).upper()
        if word not in self._awaited:
            return False
        # Answers come in the order asked: those asked before this one went unanswered.
        while self._awaited.popleft() != word:
            pass
        return True
