"""A program file on disk: its text, encoding (GBK or UTF-8), line end and optional `FILE=` header."""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

from app.findings import Text
from app.program.header import HEADER_LINES, HeaderKind, body_length, parse_header
from app.robot.params import charset
from app.robot.params.atomic_file import write_atomic

# A slot holds far less (the controller's flash); a larger file is no program, and reading it whole on the
# GUI thread would not be instant any more.
MAX_PROGRAM_BYTES = 2 * 1024 * 1024
_LINE_ENDS = re.compile(r"\r\n|\r|\n")
# How a new header spells a slot: the protocol's own spelling (`WR=oq`, `WR=ST`); any case is read.
_SPELLING = {"OQ": "oq"}


class LineEnd(Enum):
    CRLF = "\r\n"
    LF = "\n"


class ProgramFileError(ValueError):
    """A file that cannot be opened or saved as it stands; `message` says why in both languages."""

    def __init__(self, message: Text) -> None:
        super().__init__(message.en)
        self.message = message


class UndecodableFile(ProgramFileError):
    """The bytes are not text in the encoding (detected or chosen): nothing was opened."""

    def __init__(self, encoding: str, line: int, col: int, byte: int) -> None:
        name = encoding_name(encoding)
        super().__init__(
            Text(
                f"byte 0x{byte:02X} at line {line}, column {col} is not {name} text",
                f"第 {line} 行第 {col} 列的字节 0x{byte:02X} 不是 {name} 文本",
            )
        )
        self.encoding, self.line, self.col, self.byte = encoding, line, col, byte


class UnencodableCharacter(ProgramFileError):
    """A character that the chosen encoding lacks: nothing was written. Line and column (1-based) count
    the text as the editor shows it (no header); line 0 is the header's name."""

    def __init__(self, encoding: str, line: int, col: int, char: str) -> None:
        name = encoding_name(encoding)
        en_place, zh_place = (
            (f"line {line}, column {col}", f"第 {line} 行第 {col} 列")
            if line
            else (f"column {col} of the file's name", f"文件名第 {col} 个字符")
        )
        super().__init__(
            Text(
                f"the character {char!r} at {en_place} cannot be written in {name}",
                f"{zh_place}的字符 {char!r} 无法用 {name} 编码保存",
            )
        )
        self.encoding, self.line, self.col, self.char = encoding, line, col, char


class FileTooLarge(ProgramFileError):
    def __init__(self, size: int) -> None:
        super().__init__(
            Text(
                f"the file has {size} bytes: too large for a program (at most {MAX_PROGRAM_BYTES})",
                f"文件有 {size} 字节，作为程序太大（最多 {MAX_PROGRAM_BYTES}）",
            )
        )
        self.size = size


def encoding_name(encoding: str) -> str:
    """The encoding as the window shows it: "gbk" -> "GBK", "utf-8" -> "UTF-8"."""
    return {charset.GBK: "GBK", charset.UTF8: "UTF-8"}.get(encoding, encoding)


def slot_spelling(slot: str) -> str:
    """A slot as a new header writes it (`OQ` -> `oq`); others as they are (`T_5`, `ST`, `INI`)."""
    return _SPELLING.get(slot.upper(), slot.upper())


@dataclass(frozen=True, slots=True)
class ProgramFile:
    """The program's text with `\\n` line ends (as an editor holds it) and how the file writes it.

    `slot` None: no header. `header_lines`: the header's three lines as found, written back as they were
    where kind, slot and name are unchanged, the length alone renewed."""

    text: str = ""
    encoding: str = charset.GBK
    line_end: LineEnd = LineEnd.CRLF
    bom: bool = False
    slot: str | None = None
    name: str = ""
    header_kind: HeaderKind = HeaderKind.FILE
    header_lines: tuple[str, str, str] | None = None

    @classmethod
    def from_bytes(cls, data: bytes, encoding: str | None = None) -> ProgramFile:
        """The file's content; `encoding` ("gbk", "utf-8" or an alias) overrides detection. Raises
        UndecodableFile where the bytes are not text in that encoding."""
        enc = charset.detect_encoding(data) if encoding is None else charset.normalize_encoding(encoding)
        bom = enc == charset.UTF8 and data.startswith(charset.BOM)
        raw = data[len(charset.BOM) :] if bom else data
        try:
            decoded = raw.decode(enc)
        except UnicodeDecodeError as error:
            line, col = _place(raw, error.start, enc)
            raise UndecodableFile(enc, line, col, raw[error.start]) from None
        crlf = decoded.count("\r\n")
        line_end = LineEnd.LF if decoded.count("\n") - crlf > crlf else LineEnd.CRLF
        lines = _LINE_ENDS.split(decoded)
        header = parse_header(lines[:HEADER_LINES])
        if header is None:
            return cls(_LINE_ENDS.sub("\n", decoded), enc, line_end, bom)
        return cls(
            "\n".join(lines[HEADER_LINES:]),
            enc,
            line_end,
            bom,
            header.slot,
            header.name,
            header.kind,
            (lines[0], lines[1], lines[2]),
        )

    @property
    def has_header(self) -> bool:
        return self.slot is not None

    def body_bytes(self) -> bytes:
        """The body as an upload sends it: no header, no BOM, CR LF line ends. Raises UnencodableCharacter."""
        return self._encoded(self.text.replace("\n", "\r\n"))

    def body_length(self) -> int:
        """The length the header states: the body's bytes as uploaded (CR LF line ends, protocol.md
        section 4), whatever line end the file on disk uses."""
        return body_length(self.text, self.encoding)

    def to_bytes(self) -> bytes:
        """The file as saved: BOM, header with the body's real length, text in the file's line end.
        Raises UnencodableCharacter (naming the place) where the encoding lacks a character."""
        eol = self.line_end.value
        body = self._encoded(self.text.replace("\n", eol))  # first: its places are the editor's lines
        head = charset.BOM if self.bom else b""
        if self.slot is not None:
            head += self._encoded_header("".join(line + eol for line in self._header()))
        return head + body

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write atomically (the previous file kept as NAME.bak); on any error the file is untouched."""
        write_atomic(path, self.to_bytes())

    def _header(self) -> tuple[str, str, str]:
        assert self.slot is not None
        length = str(self.body_length())
        found = parse_header(self.header_lines) if self.header_lines is not None else None
        if (
            found is not None
            and self.header_lines is not None
            and (found.kind, found.slot, found.name) == (self.header_kind, self.slot.upper(), self.name)
        ):
            third = self.header_lines[2]
            return (
                self.header_lines[0],
                self.header_lines[1],
                third[: found.length_start] + length + third[found.length_end :],
            )
        return (f"{self.header_kind.value}={slot_spelling(self.slot)}", self.name, length)

    def _encoded(self, text: str) -> bytes:
        try:
            return text.encode(self.encoding)
        except UnicodeEncodeError as error:
            before = self.text[: _text_index(self.text, text, error.start)]
            line = before.count("\n") + 1
            col = len(before) - (before.rfind("\n") + 1) + 1
            raise UnencodableCharacter(self.encoding, line, col, text[error.start]) from None

    def _encoded_header(self, text: str) -> bytes:
        try:
            return text.encode(self.encoding)
        except UnicodeEncodeError:
            for col, char in enumerate(self.name, start=1):  # the slot and the length are ASCII
                try:
                    char.encode(self.encoding)
                except UnicodeEncodeError:
                    raise UnencodableCharacter(self.encoding, 0, col, char) from None
            raise


def load(path: str | os.PathLike[str], encoding: str | None = None) -> ProgramFile:
    """Read a program file. OSError where it cannot be read; ProgramFileError where it is no text in
    that encoding or too large. Small, so read at once (on the GUI thread too)."""
    target = Path(path)
    size = target.stat().st_size
    if size > MAX_PROGRAM_BYTES:
        raise FileTooLarge(size)
    return ProgramFile.from_bytes(target.read_bytes(), encoding)


def _place(raw: bytes, offset: int, encoding: str) -> tuple[int, int]:
    """1-based line and column (in characters) of byte `offset`."""
    start = raw.rfind(b"\n", 0, offset) + 1
    line = raw.count(b"\n", 0, offset) + 1
    col = len(raw[start:offset].decode(encoding, charset.LOSSLESS)) + 1
    return line, col


def _text_index(text: str, written: str, index: int) -> int:
    """The index in `text` (`\\n` line ends) of index `index` of `written` (its line ends widened)."""
    widened = len(written) - len(text)
    if widened == 0:
        return index
    # Each `\n` became two characters: count the line ends before `index` in the written form.
    ends = written.count("\r\n", 0, index)
    return index - ends
