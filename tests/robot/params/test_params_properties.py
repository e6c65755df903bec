"""Properties over generated files: the parser never raises, and an unchanged document saves to its bytes."""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import given, settings
from hypothesis import strategies as st

from app.robot.params import ParamDocument, validate
from app.robot.params.model import LISTED_KEYS

SETTINGS = settings(max_examples=150, deadline=None, derandomize=True, database=None)

# Pieces a technician's file is made of, so that random files often hit the grammar's corners.
TOKENS = [
    b"\r\n", b"\n", b"\r", b"=", b";", b"//", b"////", b":", b" ", b"\t", b"FILE=INI", b"WR=INI", b"wr=ini",
    b"_h0", b"_vp", b"_sLn0", b"Parameter.ini", b"1546", b"0", b"-90", b"64.5", b"\xef\xbb\xbf",
    b"\xa3\xbb", b"\xa3\xbd", "默认".encode("gbk"), "默认".encode(), b"\xff", b"\x80", b"\xe4\xb8",
]  # fmt: skip
structured_bytes = st.lists(st.sampled_from(TOKENS) | st.binary(max_size=6), max_size=60).map(b"".join)
any_text = st.text(max_size=120).map(lambda t: t.encode("utf-8", "surrogatepass"))
any_bytes = st.binary(max_size=300) | structured_bytes | any_text


@SETTINGS
@given(data=any_bytes, encoding=st.sampled_from([None, "gbk", "utf-8"]))
def test_any_bytes_parse_validate_and_round_trip(data: bytes, encoding: str | None) -> None:
    doc = ParamDocument.from_bytes(data, encoding)
    assert doc.to_bytes(fix_length=False) == data
    if doc.header is None or doc.header_length_ok:
        assert doc.to_bytes() == data
    validate(doc)
    doc.values()
    doc.entries()
    doc.text()
    assert doc.body_bytes().count(b"\n") == doc.body_bytes().count(b"\r\n")


# --- structured files ------------------------------------------------------------------------------
CHINESE = "可为虚拟值马达方向机构细分加速度默认使能开关软件限位第轴"
comment_text = st.text(alphabet=st.sampled_from("abc XYZ019.,=;:/()~" + CHINESE), max_size=12)
spaces = st.text(alphabet=st.sampled_from(" \t\u3000"), max_size=2)
keys = st.sampled_from([s.key for s in LISTED_KEYS]) | st.from_regex(r"_[a-z][a-z0-9_]{0,6}", fullmatch=True)
numbers = st.from_regex(r"-?[0-9]{1,6}(\.[0-9]{1,3})?", fullmatch=True)
values = numbers | st.from_regex(r"[a-z0-9.+-]{0,5}", fullmatch=True)


@dataclass(frozen=True)
class EntryLine:
    lead: str
    key: str
    before_eq: str
    after_eq: str
    value: str
    tail: str  # `;`, spaces, comment: all after the value

    @property
    def text(self) -> str:
        return f"{self.lead}{self.key}{self.before_eq}={self.after_eq}{self.value}{self.tail}"

    def with_value(self, value: str) -> str:
        return f"{self.lead}{self.key}{self.before_eq}={self.after_eq}{value}{self.tail}"


@st.composite
def entry_lines(draw: st.DrawFn) -> EntryLine:
    value = draw(values)
    semicolon = draw(st.booleans())
    comment = draw(st.none() | comment_text)
    # Spaces after an empty value without `;` would make its place ambiguous (before or after them).
    gap = draw(st.sampled_from(["", " ", "  "])) if value or semicolon else ""
    tail = (";" if semicolon else "") + gap + (f"//{comment}" if comment else "")
    return EntryLine(draw(spaces), draw(keys), draw(spaces), draw(spaces), value, tail)


other_lines = st.one_of(
    spaces,
    st.builds(lambda s, c: f"{s}//{c}", spaces, comment_text),
    st.builds(lambda n, c: f"////{n}: //{c}", st.sampled_from(["DH_PARAMETER", "LIMIT"]), comment_text),
)


@st.composite
def files(draw: st.DrawFn) -> tuple[bytes, list[EntryLine | str], bool, str, str]:
    lines: list[EntryLine | str] = draw(st.lists(entry_lines() | other_lines, max_size=25))
    encoding = draw(st.sampled_from(["gbk", "utf-8"]))
    eol = draw(st.sampled_from(["\r\n", "\n"]))
    final_eol = draw(st.booleans())
    body_text = eol.join(ln.text if isinstance(ln, EntryLine) else ln for ln in lines)
    body = (body_text + (eol if final_eol else "")).encode(encoding)
    header = draw(st.booleans())
    head = f"FILE=INI //文件路径{eol}Parameter.ini{eol}{len(body)}{eol}" if header else ""
    data = head.encode(encoding) + body
    return data, lines, header, encoding, eol


@SETTINGS
@given(files())
def test_generated_files_round_trip_and_read_as_written(file: tuple) -> None:
    data, lines, header, encoding, _ = file
    doc = ParamDocument.from_bytes(data, encoding)
    assert doc.to_bytes() == data
    assert (doc.header is not None) is header
    expected: dict[str, str] = {}
    for ln in lines:
        if isinstance(ln, EntryLine):
            expected[ln.key] = ln.value
    assert doc.values() == expected


@SETTINGS
@given(files(), st.data())
def test_changing_one_value_changes_only_its_line(file: tuple, data: st.DataObject) -> None:
    raw, lines, header, encoding, eol = file
    entries = [(i, ln) for i, ln in enumerate(lines) if isinstance(ln, EntryLine)]
    last = {ln.key: (i, ln) for i, ln in entries}
    if not last:
        return
    key = data.draw(st.sampled_from(sorted(last)))
    new = data.draw(st.from_regex(r"-?[0-9]{1,7}", fullmatch=True))
    index, entry = last[key]
    doc = ParamDocument.from_bytes(raw, encoding)
    doc.set(key, new)
    offset = 3 if header else 0
    assert doc.line_of(key) == index + offset + 1
    before = raw.decode(encoding).split(eol)
    after = doc.to_bytes().decode(encoding).split(eol)
    changed = [i for i, (x, y) in enumerate(zip(before, after, strict=True)) if x != y]
    assert after[index + offset] == entry.with_value(new)
    assert set(changed) - {index + offset} <= ({2} if header else set())
    if header:
        assert int(after[2]) == len(eol.join(after[3:]).encode(encoding))
