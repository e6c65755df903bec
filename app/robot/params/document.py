"""The lossless Parameter.ini document: every byte kept, values read and changed in place, saved safely."""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass, replace
from pathlib import Path

from app.findings import Text
from app.resources import vendor_parameter_ini
from app.robot.params import charset
from app.robot.params.atomic_file import write_atomic
from app.robot.params.header import HEADER_LINES, FileHeader, looks_like_header_start, parse_header
from app.robot.params.model import SPEC_BY_KEY, RobotParameters
from app.robot.params.syntax import KEY_RE, LineKind, LineSyntax, Problem, parse_line
from app.robot.params.value_text import format_value, parse_number

CRLF = b"\r\n"
LF = b"\n"


@dataclass(frozen=True, slots=True)
class Line:
    """One line as stored: its bytes (line 1 keeps a BOM), its line end, its decoded text (no BOM)."""

    raw: bytes
    eol: bytes
    text: str
    syntax: LineSyntax

    @property
    def kind(self) -> LineKind:
        return self.syntax.kind


@dataclass(frozen=True, slots=True)
class Entry:
    """A `key=value` line. `line` is 1-based in the file as opened; columns are 1-based characters of the
    decoded line, `end_col` exclusive (an empty value has col == end_col)."""

    key: str
    value: str
    line: int
    col: int
    end_col: int
    key_col: int
    comment: str | None
    semicolon: bool


class ParamDocument:
    """A Parameter.ini held line by line with its original bytes.

    Unchanged lines are written back byte for byte; `set` rewrites only the characters of one value.
    Where a key is defined more than once the last definition counts (`values`, `get`, `set`,
    `line_of`); the validator reports the others (R010)."""

    def __init__(
        self,
        lines: list[Line],
        encoding: str,
        bom: bool,
        original: bytes,
        disk_body_length: int | None = None,
    ) -> None:
        """`disk_body_length`: the body length the header's stated length is checked against (default:
        the body of `lines`)."""
        self._lines = lines
        self._encoding = encoding
        self._bom = bom
        self._original = original
        self._header = parse_header([ln.text for ln in lines[:HEADER_LINES]])
        self._disk_body_length = self._body_length() if disk_body_length is None else disk_body_length

    # --- reading ---------------------------------------------------------------------------------
    @classmethod
    def from_bytes(cls, data: bytes, encoding: str | None = None) -> ParamDocument:
        """Any bytes at all: undecodable ones are kept and written back as they were. `encoding` ("gbk",
        "utf-8" or an alias) overrides detection; an unknown name raises ValueError."""
        enc = charset.detect_encoding(data) if encoding is None else charset.normalize_encoding(encoding)
        bom = enc == charset.UTF8 and data.startswith(charset.BOM)
        lines: list[Line] = []
        parts = data.split(LF)
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            if last and not part:
                break
            if last:
                raw, eol = part, b""
            elif part.endswith(b"\r"):
                raw, eol = part[:-1], CRLF
            else:
                raw, eol = part, LF
            text = charset.decode(raw[len(charset.BOM) :] if i == 0 and bom else raw, enc)
            lines.append(Line(raw, eol, text, parse_line(text)))
        _mark_header(lines)
        return cls(lines, enc, bom, data)

    @classmethod
    def load(cls, path: str | os.PathLike[str], encoding: str | None = None) -> ParamDocument:
        """Read a file; OSError where it cannot be read (its content never raises)."""
        return cls.from_bytes(Path(path).read_bytes(), encoding)

    # --- the file as a whole ---------------------------------------------------------------------
    @property
    def encoding(self) -> str:
        """The text encoding: "gbk" or "utf-8"."""
        return self._encoding

    @property
    def has_bom(self) -> bool:
        return self._bom

    @property
    def original_bytes(self) -> bytes:
        """The bytes as read (or as last saved)."""
        return self._original

    @property
    def header(self) -> FileHeader | None:
        """The header as found in the file (its `stated_length` may be stale: see `header_length_ok`)."""
        return self._header

    @property
    def header_length_ok(self) -> bool:
        """False where the file as read states a length other than its body's; saving corrects it."""
        return self._header is None or self._header.stated_length == self._disk_body_length

    @property
    def body_length(self) -> int:
        """The byte length of the body (all after the header's third line) as it would be saved now."""
        return self._body_length()

    @property
    def is_modified(self) -> bool:
        return self.to_bytes() != self._original

    @property
    def line_end(self) -> bytes:
        """The line end most lines use (CR LF in a tie or an empty file); new lines get it."""
        crlf = sum(1 for ln in self._lines if ln.eol == CRLF)
        lf = sum(1 for ln in self._lines if ln.eol == LF)
        return LF if lf > crlf else CRLF

    def lines(self) -> tuple[Line, ...]:
        return tuple(self._lines)

    def text(self) -> str:
        """The whole file decoded (no BOM), line ends as in the file: for a raw-text view."""
        return "".join(ln.text + ln.eol.decode("ascii") for ln in self._lines)

    def to_bytes(self, fix_length: bool = True) -> bytes:
        """The file as it would be saved. With `fix_length` the header states the body's real length;
        an unchanged document with a right (or no) header gives back exactly the bytes it was read from."""
        lines = self._lines
        if fix_length and self._header is not None:
            lines = [*lines]
            h = self._header
            lines[2] = self._with_text_span(2, h.length_start, h.length_end, str(self._body_length()))
        return b"".join(ln.raw + ln.eol for ln in lines)

    def body_bytes(self) -> bytes:
        """The body as uploaded to the controller's slot INI: no header and no BOM, in the document's
        encoding, every line ending in CR LF (the wire's line end; a last line without one gets it)."""
        out = []
        for i, ln in enumerate(self._lines[self._body_start() :], start=self._body_start()):
            raw = ln.raw[len(charset.BOM) :] if i == 0 and self._bom else ln.raw
            out.append(raw + (CRLF if ln.eol or raw else b""))
        return b"".join(out)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write atomically, the header's length recomputed, the previous file kept as NAME.bak.
        Afterwards the document is what is on disk. OSError propagates; the file is then untouched."""
        data = self.to_bytes()
        write_atomic(path, data)
        saved = ParamDocument.from_bytes(data, self._encoding)
        self._lines, self._original, self._header = saved._lines, saved._original, saved._header
        self._disk_body_length = saved._disk_body_length

    # --- values ----------------------------------------------------------------------------------
    def entries(self) -> tuple[Entry, ...]:
        """Every `key=value` line in file order, duplicates included."""
        return tuple(self._entry(i) for i, ln in enumerate(self._lines) if ln.kind is LineKind.ENTRY)

    def values(self) -> dict[str, str]:
        """`key -> value text`, in file order of first appearance; the last definition of a key wins."""
        out: dict[str, str] = {}
        for ln in self._lines:
            if ln.kind is LineKind.ENTRY:
                out[ln.syntax.key] = ln.syntax.value
        return out

    def get(self, key: str) -> str | None:
        i = self._last_index(key)
        return None if i is None else self._lines[i].syntax.value

    def line_of(self, key: str) -> int:
        """The 1-based line of the key's (last) definition; KeyError where the key is absent."""
        i = self._last_index(key)
        if i is None:
            raise KeyError(key)
        return i + 1

    def parameters(self, base: RobotParameters | None = None) -> RobotParameters:
        """Typed values (model.py); ParameterError for a missing or unreadable key unless `base` fills it."""
        return RobotParameters.from_values(self.values(), base)

    # --- changes ---------------------------------------------------------------------------------
    def set(self, key: str, value: str | float | int) -> None:
        """Change the value of the key's (last) definition; only the value's characters change.
        KeyError where the key is absent; ValueError for a value that would break the line (`;`, `//`,
        a line end, a character the document's encoding cannot hold, a number that is not finite)."""
        i = self._last_index(key)
        if i is None:
            raise KeyError(key)
        text = self._checked(format_value(value))
        syntax = self._lines[i].syntax
        changed = self._with_text_span(i, syntax.value_start, syntax.value_end, text)
        if changed.syntax.key != key or changed.syntax.value != text:
            raise ValueError(f"{text!r} would change the meaning of line {i + 1}, not only {key}'s value")
        self._lines[i] = changed

    def add(self, key: str, value: str | float | int) -> int:
        """Add `key=value` as a new line and return its 1-based line number. A listed key goes after the
        last entry of its section, any other key at the end. ValueError where the key is already
        defined or is not a key."""
        if KEY_RE.fullmatch(key) is None:
            raise ValueError(f"not a parameter key: {key!r}")
        if self._last_index(key) is not None:
            raise ValueError(f"{key} is already defined on line {self.line_of(key)}")
        entries = [ln for ln in self._lines if ln.kind is LineKind.ENTRY]
        semicolon = sum(ln.syntax.semicolon for ln in entries) * 2 > len(entries)
        text = f"{key}={self._checked(format_value(value))}{';' if semicolon else ''}"
        at = self.insertion_line(key)
        if at > 0 and not self._lines[at - 1].eol:
            self._lines[at - 1] = replace(self._lines[at - 1], eol=self.line_end)
            eol = b""
        else:
            eol = self.line_end
        self._lines.insert(at, Line(charset.encode(text, self._encoding), eol, text, parse_line(text)))
        return at + 1

    def with_text(self, text: str) -> ParamDocument:
        """A new document whose decoded text is `text` (lines ended by LF or CR LF), for a raw-text view.

        Every line whose text is unchanged keeps its exact bytes and line end, matched line by line so
        that inserting or deleting lines keeps the rest; new and changed lines are written in this
        document's encoding with its usual line end; a BOM stays. `original_bytes` stays this
        document's, so `is_modified` still compares with the file as read. UnencodableText (a
        ValueError) where a line holds a character the encoding cannot write."""
        texts, last_has_eol = _split_lines(text)
        old = [ln.text for ln in self._lines]
        kept: list[tuple[bytes, bytes] | None] = [None] * len(texts)
        matcher = difflib.SequenceMatcher(None, old, texts, autojunk=False)
        for tag, i1, _, j1, j2 in matcher.get_opcodes():
            if tag == "equal":
                for k in range(j2 - j1):
                    ln = self._lines[i1 + k]
                    raw = ln.raw[len(charset.BOM) :] if i1 + k == 0 and self._bom else ln.raw
                    kept[j1 + k] = (raw, ln.eol)
        parts: list[bytes] = []
        for n, line_text in enumerate(texts):
            raw, eol = kept[n] or (self._encoded(n + 1, line_text), b"")
            wants_eol = n < len(texts) - 1 or last_has_eol
            # A kept line that was last (without a line end) may now be followed by others, or be last.
            parts.append(raw + ((eol or self.line_end) if wants_eol else b""))
        data = (charset.BOM if self._bom else b"") + b"".join(parts)
        parsed = ParamDocument.from_bytes(data, self._encoding)
        # As after `set`, a body edited in place is checked against the header as read; a header whose
        # stated length was retyped (or is new) is checked against the body it now heads.
        was, now = self._header, parsed._header
        same = was is not None and now is not None and now.stated_length == was.stated_length
        disk = self._disk_body_length if same else None
        return ParamDocument(parsed._lines, self._encoding, parsed._bom, self._original, disk)

    def insertion_line(self, key: str) -> int:
        """The 1-based line after which `add` puts `key` (0: at the very start of the body)."""
        spec = SPEC_BY_KEY.get(key)
        if spec is not None:
            for i in range(len(self._lines) - 1, -1, -1):
                ln = self._lines[i]
                other = SPEC_BY_KEY.get(ln.syntax.key) if ln.kind is LineKind.ENTRY else None
                if other is not None and other.section == spec.section:
                    return i + 1
        return len(self._lines)

    # --- internals -------------------------------------------------------------------------------
    def _entry(self, i: int) -> Entry:
        s = self._lines[i].syntax
        return Entry(
            s.key, s.value, i + 1, s.value_start + 1, s.value_end + 1, s.key_start + 1, s.comment, s.semicolon
        )

    def _last_index(self, key: str) -> int | None:
        for i in range(len(self._lines) - 1, -1, -1):
            ln = self._lines[i]
            if ln.kind is LineKind.ENTRY and ln.syntax.key == key:
                return i
        return None

    def _body_start(self) -> int:
        return HEADER_LINES if self._header is not None else 0

    def _body_length(self) -> int:
        return sum(len(ln.raw) + len(ln.eol) for ln in self._lines[self._body_start() :])

    def _encoded(self, line: int, text: str) -> bytes:
        try:
            return charset.encode(text, self._encoding)
        except UnicodeEncodeError as error:
            raise UnencodableText(line, text[error.start], self._encoding) from None

    def _checked(self, text: str) -> str:
        try:
            text.encode(self._encoding)
        except UnicodeEncodeError:
            raise ValueError(f"{text!r} cannot be written in {self._encoding}") from None
        return text

    def _with_text_span(self, index: int, start: int, end: int, new: str) -> Line:
        """Line `index` with characters [start, end) replaced; the bytes around them stay as they were."""
        line = self._lines[index]
        if line.text[start:end] == new:
            return line
        bom = len(charset.BOM) if index == 0 and self._bom else 0
        head = bom + len(charset.encode(line.text[:start], self._encoding))
        tail = bom + len(charset.encode(line.text[:end], self._encoding))
        raw = line.raw[:head] + charset.encode(new, self._encoding) + line.raw[tail:]
        text = line.text[:start] + new + line.text[end:]
        syntax = line.syntax if line.kind is LineKind.HEADER else parse_line(text)
        return Line(raw, line.eol, text, syntax)

    def __repr__(self) -> str:
        header = "with" if self._header is not None else "no"
        return f"<ParamDocument {len(self._lines)} lines, {self._encoding}, {header} header>"


class UnencodableText(ValueError):
    """A line of a new text holds a character the document's encoding cannot write."""

    def __init__(self, line: int, char: str, encoding: str) -> None:
        name = "GBK" if encoding == charset.GBK else "UTF-8"
        code = f"U+{ord(char):04X}"
        super().__init__(f"line {line}: the character {char!r} ({code}) cannot be written in {name}")
        self.line = line
        self.char = char
        self.encoding = encoding
        self.message = Text(
            en=f"line {line}: the character '{char}' ({code}) cannot be written in {name}",
            zh=f"第 {line} 行：字符“{char}”（{code}）无法用 {name} 编码保存",
        )


def _split_lines(text: str) -> tuple[list[str], bool]:
    """The line texts of `text` (split at LF, a CR before it dropped, as `from_bytes` does) and whether
    the last line has a line end."""
    parts = text.split("\n")
    last_has_eol = parts[-1] == ""
    if last_has_eol:
        parts.pop()
    followed = len(parts) if last_has_eol else len(parts) - 1  # parts[:followed] had an LF after them
    return [p[:-1] if i < followed and p.endswith("\r") else p for i, p in enumerate(parts)], last_has_eol


def _mark_header(lines: list[Line]) -> None:
    """Mark the header lines, or a first line that starts a header it does not complete."""
    if parse_header([ln.text for ln in lines[:HEADER_LINES]]) is not None:
        for i in range(HEADER_LINES):
            lines[i] = replace(lines[i], syntax=LineSyntax(LineKind.HEADER, comment=lines[i].syntax.comment))
    elif lines and looks_like_header_start(lines[0].text):
        broken = LineSyntax(LineKind.INVALID, comment=lines[0].syntax.comment, problem=Problem.BROKEN_HEADER)
        lines[0] = replace(lines[0], syntax=broken)


@dataclass(frozen=True, slots=True)
class KeyChange:
    """A key whose value differs between two documents; None on the side where it is missing."""

    key: str
    old: str | None
    new: str | None


def diff(a: ParamDocument, b: ParamDocument) -> list[KeyChange]:
    """What differs by key: keys of `a` in its order, then keys only in `b`. Two values that are the same
    number (`100000` and `100000.0`) do not differ."""
    old, new = a.values(), b.values()
    changes = []
    for key in [*old, *(k for k in new if k not in old)]:
        x, y = old.get(key), new.get(key)
        if x == y:
            continue
        if x is not None and y is not None:
            nx, ny = parse_number(x), parse_number(y)
            if nx is not None and nx == ny:
                continue
        changes.append(KeyChange(key, x, y))
    return changes


def vendor_document() -> ParamDocument:
    """The vendor's example Parameter.ini shipped in app/resources."""
    return ParamDocument.from_bytes(vendor_parameter_ini())


def vendor_parameters() -> RobotParameters:
    return vendor_document().parameters()

