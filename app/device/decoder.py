"""Streaming decoder of controller→host bytes: mode bytes, text lines and read-back bodies as typed messages.

The decoder behaves as if it read one byte at a time, so any chunking of the same bytes gives the same
messages. Internally one compiled regex finds the mode and garbage bytes, and the text between them is
split at its line ends with `bytes.split`: no per-byte Python loop.

Decisions where protocol.md leaves room:
- A line ends at CR LF, at a bare LF and at a lone CR (a CR followed by anything but LF): a CR is
  taken as the end at once, and an LF right after it ends only an empty line, which is skipped.
- 0x10–0x15 never occur in text, so such a byte is a `ModeReport` wherever it arrives, also between the
  characters of a line; the line carries on around it and is reported when it ends, after the report.
- Other bytes 0x00–0x1F (not TAB, CR, LF) are garbage: they and whatever the current line held before
  them become one `Unknown`, emitted when the next text byte or line end arrives; a fresh line starts
  after the garbage, so a valid line that follows noise on the same line still decodes.
- A line longer than `max_line` bytes: its first `max_line` bytes become an `Unknown`, the rest up to
  the next line end is dropped (mode bytes in it are still reported).
- Raw read-back (`expect_raw`): the next n bytes are `RawData`, uninterpreted. An LF that completes a
  CR LF begun just before `expect_raw` was called still belongs to the text line, not to the body.
"""

from __future__ import annotations

import re

from app.device.conventions import (
    ALM_PREFIX,
    ERR_PREFIX,
    LIMIT_ALARM,
    OK_TEXT,
    TEACH_DECIMALS,
    WIRE_ENCODING_DEFAULT,
    checked_encoding,
)
from app.device.messages import (
    Alarm,
    EchoLine,
    ErrorReply,
    Message,
    Mode,
    ModeReport,
    Ok,
    RawData,
    TeachForm,
    TeachPosition,
    Unknown,
    ValueReply,
)

_CR = 0x0D
_LF = 0x0A
_MODE_FIRST = 0x10
_MODE_LAST = 0x15

_MODE_OR_GARBAGE = re.compile(rb"[\x00-\x08\x0b\x0c\x0e-\x1f]")  # not text, not a line end
_GARBAGE_RUN = re.compile(rb"[\x00-\x08\x0b\x0c\x0e\x0f\x16-\x1f]+")
_MODE_REPORTS = tuple(ModeReport(Mode(b)) for b in range(_MODE_FIRST, _MODE_LAST + 1))  # immutable, shared

_N3 = rf"(-?\d+\.\d{{{TEACH_DECIMALS}}})"
_TEACH_JOINT = re.compile("G00 " + " ".join(f"J{j}={_N3}" for j in range(1, 7)))
_TEACH_CARTESIAN = re.compile("G20 " + " ".join(f"{k}={_N3}" for k in "XYZABCD"))
_VALUE = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)=([+-]?(?:\d+(?:\.\d*)?|\.\d+))")
_ERR_WORD = ERR_PREFIX.rstrip()
_ALM_WORD = ALM_PREFIX.rstrip()
_OK_FIRST, _ERR_FIRST, _ALM_FIRST = OK_TEXT[0], ERR_PREFIX[0], ALM_PREFIX[0]



def _classify(text: str, raw: bytes) -> Message:
    """One decoded, right-stripped, non-empty line as its message."""
    first = text[0]
    if first in "Gg":
        match = _TEACH_JOINT.fullmatch(text)
        if match:
            return TeachPosition(TeachForm.JOINT, tuple(map(float, match.groups())), text)
        match = _TEACH_CARTESIAN.fullmatch(text)
        if match:
            return TeachPosition(TeachForm.CARTESIAN, tuple(map(float, match.groups())), text)
        return EchoLine(text)
    if first == _OK_FIRST and text == OK_TEXT:
        return Ok(text)
    if first == _ERR_FIRST and (text.startswith(ERR_PREFIX) or text == _ERR_WORD):
        return ErrorReply(text[len(ERR_PREFIX) :], text)
    if first == _ALM_FIRST and (text.startswith(ALM_PREFIX) or text == _ALM_WORD):
        detail = text[len(ALM_PREFIX) :]
        limit = LIMIT_ALARM.match(detail)
        if limit:
            joint, side = limit.groups()
            return Alarm(detail, text, int(joint), 1 if side == "+" else -1)
        return Alarm(detail, text)
    match = _VALUE.fullmatch(text)
    if match:
        name, value = match.groups()
        return ValueReply(name, value, text)
    return Unknown(text, raw)


class Decoder:
    """Turns the controller's byte stream into messages. Not thread-safe: its owner holds a lock."""

    def __init__(self, encoding: str = WIRE_ENCODING_DEFAULT, max_line: int = 4096) -> None:
        if isinstance(max_line, bool) or not isinstance(max_line, int) or max_line < 1:
            raise ValueError(f"max_line must be a positive integer, not {max_line!r}")
        self._encoding = checked_encoding(encoding)
        self._max_line = max_line
        self._buf = bytearray()  # the line so far, never longer than max_line
        self._garbled = False  # the line so far ends in garbage bytes
        self._discarding = False  # dropping the rest of an overlong line
        self._after_cr = False  # the last byte decoded as text was CR
        self._raw_remaining = 0

    @property
    def encoding(self) -> str:
        return self._encoding

    def set_encoding(self, encoding: str) -> None:
        """`gbk` or `utf-8`; applies to every line completed from now on, the one under way included."""
        self._encoding = checked_encoding(encoding)

    @property
    def max_line(self) -> int:
        return self._max_line

    @property
    def buffered(self) -> int:
        """Bytes of the unfinished line held (at most `max_line`)."""
        return len(self._buf)

    @property
    def raw_remaining(self) -> int:
        """Bytes still to be delivered as `RawData`."""
        return self._raw_remaining

    def expect_raw(self, n: int) -> None:
        """Deliver the next n bytes as `RawData` chunks, uninterpreted (a read-back file body).

        A line begun before stays pending and goes on after the raw bytes."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"expect_raw needs a byte count >= 0, not {n!r}")
        self._raw_remaining = n

    def end_raw(self) -> int:
        """Stop expecting raw bytes (the controller sent fewer than asked); returns how many never came."""
        missing, self._raw_remaining = self._raw_remaining, 0
        return missing

    def reset(self) -> None:
        """Forget everything under way (a new connection): the partial line, raw mode."""
        self._buf.clear()
        self._garbled = self._discarding = self._after_cr = False
        self._raw_remaining = 0

    def feed(self, data: bytes) -> list[Message]:
        """Decode the next chunk of bytes as received; returns the messages it completes, in order."""
        chunk = bytes(data)
        if not chunk:
            return []
        out: list[Message] = []
        pos = 0
        if self._raw_remaining:
            if self._after_cr and chunk[0] == _LF:
                pos = 1
            take = min(self._raw_remaining, len(chunk) - pos)
            if take:
                out.append(RawData(chunk[pos : pos + take]))
                self._raw_remaining -= take
                pos += take
        self._after_cr = False
        if pos < len(chunk):
            self._feed_text(chunk, pos, out)
        return out

    # --- text -----------------------------------------------------------------------------------

    def _feed_text(self, data: bytes, pos: int, out: list[Message]) -> None:
        search = _MODE_OR_GARBAGE.search
        n = len(data)
        while pos < n:
            found = search(data, pos)
            stop = n if found is None else found.start()
            if stop > pos:
                self._lines(data[pos:stop], out)
            if found is None:
                break
            byte = data[stop]
            if _MODE_FIRST <= byte <= _MODE_LAST:
                out.append(_MODE_REPORTS[byte - _MODE_FIRST])
                pos = stop + 1
            else:
                run = _GARBAGE_RUN.match(data, stop)
                assert run is not None  # the byte at `stop` is garbage
                self._append_garbage(data[stop : run.end()], out)
                pos = run.end()
        self._after_cr = data[n - 1] == _CR

    def _lines(self, region: bytes, out: list[Message]) -> None:
        """Text bytes and line ends only: split at once, every CR, LF or CR LF ending a line."""
        if b"\r" in region:
            region = region.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        pieces = region.split(b"\n")
        rest = pieces.pop()
        if pieces:
            first = 0
            if self._buf or self._discarding:
                if pieces[0]:
                    self._append_text(pieces[0], out)
                self._end_line(out)
                first = 1
            max_line = self._max_line
            append = out.append
            for piece in pieces[first:]:
                if not piece:
                    continue
                if len(piece) > max_line:
                    append(self._unknown(piece[:max_line]))
                elif piece.isascii():  # the common case, inlined: it is most of the decoder's time
                    text = piece.decode("ascii").rstrip()
                    if text:
                        append(_classify(text, piece))
                else:
                    self._emit_line(piece, out)
        if rest:
            self._append_text(rest, out)

    def _append_text(self, segment: bytes, out: list[Message]) -> None:
        if self._discarding:
            return
        if self._garbled:
            out.append(self._unknown(bytes(self._buf)))
            self._buf.clear()
            self._garbled = False
        self._append(segment, out)

    def _append_garbage(self, run: bytes, out: list[Message]) -> None:
        if self._discarding:
            return
        self._garbled = True
        self._append(run, out)

    def _append(self, segment: bytes, out: list[Message]) -> None:
        room = self._max_line - len(self._buf)
        if len(segment) <= room:
            self._buf += segment
            return
        self._buf += segment[:room]
        out.append(self._unknown(bytes(self._buf)))
        self._buf.clear()
        self._garbled = False
        self._discarding = True

    def _end_line(self, out: list[Message]) -> None:
        if self._discarding:
            self._discarding = False
            return
        raw = bytes(self._buf)
        self._buf.clear()
        if self._garbled:
            self._garbled = False
            out.append(self._unknown(raw))
        elif raw:
            self._emit_line(raw, out)

    def _emit_line(self, raw: bytes, out: list[Message]) -> None:
        try:
            # both wire encodings extend ASCII, and the ASCII codec is ten times faster than GBK's
            text = (raw.decode("ascii") if raw.isascii() else raw.decode(self._encoding)).rstrip()
        except UnicodeDecodeError:
            out.append(self._unknown(raw))
            return
        if text:
            out.append(_classify(text, raw))

    def _unknown(self, raw: bytes) -> Unknown:
        return Unknown(raw.decode(self._encoding, errors="replace").rstrip(" \t"), raw)
