"""ParamDocument.with_text: a raw-text edit keeps every unchanged line's bytes, the BOM and the baseline."""

from __future__ import annotations

from dataclasses import dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.robot.params import ParamDocument, validate, vendor_document
from app.robot.params.charset import BOM
from app.robot.params.document import UnencodableText

SETTINGS = settings(max_examples=150, deadline=None, derandomize=True, database=None)


def lf_text(doc: ParamDocument) -> str:
    """The document as a raw-text view holds it: each line's text, ended by LF only."""
    lines = doc.lines()
    ends = bool(lines) and bool(lines[-1].eol)
    return "\n".join(ln.text for ln in lines) + ("\n" if ends else "")


# --- the whole file back ---------------------------------------------------------------------------
@pytest.mark.parametrize("encoding", ["gbk", "utf-8"])
@pytest.mark.parametrize("header", [True, False])
@pytest.mark.parametrize("eol", ["\r\n", "\n"])
def test_own_text_gives_the_same_bytes(variant, encoding: str, header: bool, eol: str) -> None:
    data = variant(encoding, header, eol)
    doc = ParamDocument.from_bytes(data, encoding)
    for text in (doc.text(), lf_text(doc)):
        again = doc.with_text(text)
        assert again.to_bytes(fix_length=False) == doc.to_bytes(fix_length=False) == data
        assert not again.is_modified
        assert again.values() == doc.values() and again.encoding == encoding


def test_mixed_line_ends_and_undecodable_bytes_survive() -> None:
    data = b"_h0=203;\r\n_d1=80;\n// \xff\xfe odd\r\n_h2=260"
    doc = ParamDocument.from_bytes(data, "gbk")
    assert doc.with_text(doc.text()).to_bytes() == data
    assert doc.with_text(lf_text(doc)).to_bytes() == data


# --- edits -----------------------------------------------------------------------------------------
def test_changing_one_line_changes_only_its_bytes(vendor_bytes: bytes) -> None:
    doc = vendor_document()
    new = doc.with_text(lf_text(doc).replace("_h2=260;", "_h2=300; //长一点"))
    want = vendor_bytes.replace(b"_h2=260;", "_h2=300; //长一点".encode("gbk"))
    assert new.to_bytes(fix_length=False) == want
    assert new.get("_h2") == "300"
    assert doc.get("_h2") == "260"  # the old document is untouched


def test_inserting_and_deleting_lines_keeps_every_other_line(vendor_bytes: bytes) -> None:
    doc = vendor_document()
    lines = lf_text(doc).split("\n")
    at = lines.index("_d3=80;")
    lines.insert(at, "_extra=5 //新")
    del lines[lines.index("_sLp3=175 //第 4 轴....")]
    new = doc.with_text("\n".join(lines))
    want = vendor_bytes.replace(b"_d3=80;", "_extra=5 //新\r\n_d3=80;".encode("gbk"))
    want = want.replace("_sLp3=175 //第 4 轴....\r\n".encode("gbk"), b"")
    assert new.to_bytes(fix_length=False) == want
    assert new.get("_extra") == "5" and new.get("_sLp3") is None


def test_new_and_changed_lines_get_the_usual_line_end() -> None:
    doc = ParamDocument.from_bytes(b"a=1\r\nb=2\nc=3\r\nd=4")
    assert doc.line_end == b"\r\n"
    new = doc.with_text("a=1\nb=20\nc=3\nd=4\ne=5")
    assert new.to_bytes() == b"a=1\r\nb=20\r\nc=3\r\nd=4\r\ne=5"  # b changed, d no longer last
    assert doc.with_text("a=1\nb=2\nc=3\nd=4\n").to_bytes() == b"a=1\r\nb=2\nc=3\r\nd=4\r\n"
    assert doc.with_text("a=1\nb=2").to_bytes() == b"a=1\r\nb=2"  # the last line loses its line end
    lf = ParamDocument.from_bytes(b"a=1\nb=2\n")
    assert lf.with_text("a=1\nx=9\nb=2\n").to_bytes() == b"a=1\nx=9\nb=2\n"


def test_new_lines_are_written_in_the_documents_encoding() -> None:
    text = "_h0=1 //中文\n"
    assert ParamDocument.from_bytes(b"", "gbk").with_text(text).to_bytes() == text.replace(
        "\n", "\r\n"
    ).encode("gbk")
    assert (
        ParamDocument.from_bytes(b"", "utf-8").with_text(text).to_bytes()
        == b"_h0=1 //\xe4\xb8\xad\xe6\x96\x87\r\n"
    )


def test_a_character_the_encoding_cannot_hold_names_line_and_character() -> None:
    doc = vendor_document()  # GBK
    lines = lf_text(doc).split("\n")
    lines[5] = "_d1=80; // 5 €"
    with pytest.raises(ValueError, match=r"line 6: .*'€'") as caught:
        doc.with_text("\n".join(lines))
    error = caught.value
    assert isinstance(error, UnencodableText) and (error.line, error.char) == (6, "€")
    assert "第 6 行" in error.message.zh and "€" in error.message.en
    utf8 = ParamDocument.from_bytes(doc.text().encode("utf-8"), "utf-8")
    assert "€" in utf8.with_text("\n".join(lines)).text()


def test_a_kept_undecodable_byte_is_written_back_in_a_changed_line() -> None:
    doc = ParamDocument.from_bytes(b"_h0=1 //\xff\r\n", "gbk")
    new = doc.with_text(doc.text().replace("_h0=1", "_h0=2"))
    assert new.to_bytes() == b"_h0=2 //\xff\r\n"


# --- BOM, header, baseline -------------------------------------------------------------------------
def test_the_bom_stays_at_the_start_whatever_happens_to_the_first_line() -> None:
    data = BOM + "_h0=1 //高\r\n_d1=2\r\n".encode()
    doc = ParamDocument.from_bytes(data)
    assert doc.has_bom
    assert (
        doc.with_text("x=0\n_h0=1 //高\n_d1=2\n").to_bytes()
        == BOM + "x=0\r\n_h0=1 //高\r\n_d1=2\r\n".encode()
    )
    assert doc.with_text("_d1=2\n").to_bytes() == BOM + b"_d1=2\r\n"
    assert doc.with_text("_h0=3 //高\n_d1=2\n").to_bytes() == BOM + "_h0=3 //高\r\n_d1=2\r\n".encode()
    empty = doc.with_text("")
    assert empty.has_bom and empty.to_bytes() == BOM and empty.text() == ""


def test_header_is_read_again_from_the_new_text(vendor_bytes: bytes) -> None:
    doc = vendor_document()
    lines = lf_text(doc).split("\n")
    edited = doc.with_text("\n".join([*lines[:5], "_new=1", *lines[5:]]))
    assert edited.header is not None and edited.header_length_ok  # the body edit is corrected on save
    saved = edited.to_bytes()
    assert saved.split(b"\r\n")[2].startswith(str(edited.body_length).encode())
    assert edited.body_length == len(vendor_bytes.split(b"\r\n", 3)[3]) + len(b"_new=1\r\n")
    assert [f.code for f in validate(edited)] == ["R001"]

    retyped = doc.with_text("\n".join([*lines[:2], "999 //文件长度", *lines[3:]]))
    assert retyped.header is not None and retyped.header.stated_length == 999
    assert not retyped.header_length_ok and "R013" in [f.code for f in validate(retyped)]

    headless = doc.with_text("\n".join(lines[3:]))
    assert headless.header is None and headless.get("_h0") == "203"


def test_the_baseline_stays_the_file_as_read(vendor_bytes: bytes) -> None:
    doc = vendor_document()
    changed = doc.with_text(lf_text(doc).replace("_vp=10;", "_vp=20;"))
    assert changed.is_modified and changed.original_bytes == vendor_bytes
    back = changed.with_text(lf_text(doc))
    assert not back.is_modified and back.original_bytes == vendor_bytes
    assert back.to_bytes() == vendor_bytes


# --- properties ------------------------------------------------------------------------------------
any_bytes = st.binary(max_size=300) | st.text(max_size=120).map(lambda t: t.encode("utf-8", "surrogatepass"))


@SETTINGS
@given(data=any_bytes, encoding=st.sampled_from([None, "gbk", "utf-8"]))
def test_any_document_given_its_own_text_keeps_its_bytes(data: bytes, encoding: str | None) -> None:
    doc = ParamDocument.from_bytes(data, encoding)
    again = doc.with_text(doc.text())
    assert again.to_bytes(fix_length=False) == doc.to_bytes(fix_length=False) == data
    assert again.is_modified is doc.is_modified


CHARS = "abc XYZ019.,=;:/_-\t中文默认轴"
line_text = st.text(alphabet=st.sampled_from(CHARS), max_size=10)


@dataclass(frozen=True)
class Edit:
    kind: str  # "replace", "insert" or "delete"
    where: float  # place in the file, 0…1
    text: str


edits = st.lists(
    st.builds(Edit, st.sampled_from(["replace", "insert", "delete"]), st.floats(0, 1), line_text), max_size=6
)


@SETTINGS
@given(
    texts=st.lists(line_text, max_size=20),
    eols=st.lists(st.sampled_from([b"\r\n", b"\n"]), min_size=20, max_size=20),
    last_eol=st.booleans(),
    encoding=st.sampled_from(["gbk", "utf-8"]),
    bom=st.booleans(),
    header=st.booleans(),
    changes=edits,
    final_lf=st.booleans(),
)
def test_random_edits_keep_the_bytes_of_every_other_line(
    texts: list[str],
    eols: list[bytes],
    last_eol: bool,
    encoding: str,
    bom: bool,
    header: bool,
    changes: list[Edit],
    final_lf: bool,
) -> None:
    # Lines made unique (a number in each) so that which line is which is beyond doubt.
    old_texts = [f"{t}//{i}" for i, t in enumerate(texts)]
    if header:
        old_texts = ["FILE=INI //h", "Parameter.ini", "10", *old_texts]
    ends = [eols[i % len(eols)] for i in range(len(old_texts))]
    if old_texts and not last_eol:
        ends[-1] = b""
    use_bom = bom and encoding == "utf-8" and bool(old_texts)  # a BOM alone reads as one empty line
    data = (BOM if use_bom else b"") + b"".join(
        t.encode(encoding) + e for t, e in zip(old_texts, ends, strict=True)
    )
    doc = ParamDocument.from_bytes(data, encoding)
    assert [ln.text for ln in doc.lines()] == old_texts

    lines: list[tuple[int | None, str]] = list(enumerate(old_texts))  # (old index or None, text)
    for n, edit in enumerate(changes):
        fresh = f"{edit.text}//new{n}"
        at = min(int(edit.where * len(lines)), max(len(lines) - 1, 0))
        if edit.kind == "insert":
            lines.insert(min(int(edit.where * (len(lines) + 1)), len(lines)), (None, fresh))
        elif lines and edit.kind == "replace":
            lines[at] = (None, fresh)
        elif lines:
            del lines[at]
    new_text = "\n".join(t for _, t in lines) + ("\n" if final_lf and lines else "")

    new = doc.with_text(new_text)
    if use_bom and not lines:
        assert new.to_bytes(fix_length=False) == BOM and new.text() == ""
        return
    assert [ln.text for ln in new.lines()] == [t for _, t in lines]
    assert new.original_bytes == data and new.has_bom is use_bom
    assert new.to_bytes(fix_length=False).startswith(BOM) is use_bom
    for n, ((origin, text), ln) in enumerate(zip(lines, new.lines(), strict=True)):
        raw = ln.raw[len(BOM) :] if n == 0 and use_bom else ln.raw
        last = n == len(lines) - 1
        if origin is None:
            assert raw == text.encode(encoding)
            assert ln.eol == (b"" if last and not final_lf else doc.line_end)
        else:
            assert raw == old_texts[origin].encode(encoding)
            if last and not final_lf:
                assert ln.eol == b""
            elif ends[origin]:
                assert ln.eol == ends[origin]
            else:
                assert ln.eol == doc.line_end
    untouched = len(lines) == len(old_texts) and all(origin == i for i, (origin, _) in enumerate(lines))
    if untouched and (final_lf == last_eol or not lines):
        assert new.to_bytes(fix_length=False) == data
