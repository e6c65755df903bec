"""The lossless document: round trips, encodings, header, typed values, changes of one value."""

from __future__ import annotations

import pytest

from app.robot.params import HeaderKind, LineKind, ParamDocument, diff, vendor_document, vendor_parameters
from app.robot.params.model import LISTED_KEYS, ParameterError

VARIANTS = [
    (encoding, header, eol)
    for encoding in ("gbk", "utf-8")
    for header in (True, False)
    for eol in ("\r\n", "\n")
]


# --- round trips -----------------------------------------------------------------------------------
def test_vendor_file_round_trips_byte_for_byte(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    assert doc.encoding == "gbk"
    assert doc.to_bytes() == vendor_bytes
    assert doc.original_bytes == vendor_bytes
    assert not doc.is_modified


@pytest.mark.parametrize(("encoding", "header", "eol"), VARIANTS)
def test_every_variant_round_trips_and_reads_the_same_values(variant, encoding, header, eol) -> None:
    data = variant(encoding, header, eol)
    doc = ParamDocument.from_bytes(data)
    assert doc.encoding == encoding
    assert doc.to_bytes() == data
    assert (doc.header is not None) is header
    assert doc.values() == vendor_document().values()
    assert doc.parameters() == vendor_parameters()
    assert doc.line_end == eol.encode()


def test_utf8_bom_is_kept_and_not_part_of_the_first_line(variant) -> None:
    data = b"\xef\xbb\xbf" + variant("utf-8", True, "\r\n")
    doc = ParamDocument.from_bytes(data)
    assert doc.encoding == "utf-8" and doc.has_bom
    assert doc.header is not None and doc.header.kind is HeaderKind.FILE
    assert doc.to_bytes() == data
    headerless = ParamDocument.from_bytes(b"\xef\xbb\xbf_h0=203;\r\n")
    assert headerless.entries()[0].col == 5
    assert headerless.body_bytes() == b"_h0=203;\r\n"
    headerless.set("_h0", 7)
    assert headerless.to_bytes() == b"\xef\xbb\xbf_h0=7;\r\n"


def test_mixed_line_ends_and_a_last_line_without_one_round_trip() -> None:
    data = "_h0=1;\r\n_d1=2\n//注释\r\n\n_h2=3".encode("gbk")
    doc = ParamDocument.from_bytes(data)
    assert doc.to_bytes() == data
    assert [ln.kind for ln in doc.lines()] == [
        LineKind.ENTRY, LineKind.ENTRY, LineKind.COMMENT, LineKind.BLANK, LineKind.ENTRY,
    ]  # fmt: skip


def test_undecodable_bytes_survive_a_change_elsewhere_on_their_line() -> None:
    data = b"_h0=203; //\xff\x81\x30\xfe\r\n_x=\x80\r\n"
    doc = ParamDocument.from_bytes(data)
    assert doc.to_bytes() == data
    doc.set("_h0", 5)
    assert doc.to_bytes() == b"_h0=5; //\xff\x81\x30\xfe\r\n_x=\x80\r\n"


def test_encoding_can_be_chosen_and_unknown_names_are_refused(variant) -> None:
    data = variant("utf-8", True, "\r\n")
    as_gbk = ParamDocument.from_bytes(data, encoding="GBK")
    assert as_gbk.encoding == "gbk"
    assert as_gbk.to_bytes(fix_length=False) == data
    assert ParamDocument.from_bytes(variant("gbk", True, "\r\n"), encoding="utf8").encoding == "utf-8"
    with pytest.raises(ValueError, match="latin"):
        ParamDocument.from_bytes(data, encoding="latin-1")


def test_ascii_only_file_reads_as_the_wire_encoding() -> None:
    assert ParamDocument.from_bytes(b"_h0=203;\r\n").encoding == "gbk"


# --- header --------------------------------------------------------------------------------------
def test_vendor_header_is_read_with_its_comments(vendor_bytes: bytes) -> None:
    header = ParamDocument.from_bytes(vendor_bytes).header
    assert header is not None
    assert (header.kind, header.slot, header.name, header.stated_length) == (
        HeaderKind.FILE, "INI", "Parameter.ini", 1546,
    )  # fmt: skip


def test_wr_header_in_lower_case_without_comments() -> None:
    doc = ParamDocument.from_bytes(b"wr=ini\r\nmine\r\n10\r\n_h0=203;\r\n")
    assert doc.header is not None
    assert (doc.header.kind, doc.header.slot, doc.header.name, doc.header.stated_length) == (
        HeaderKind.WR, "INI", "mine", 10,
    )  # fmt: skip
    assert doc.header_length_ok
    assert doc.values() == {"_h0": "203"}


def test_first_line_naming_another_slot_is_no_header() -> None:
    doc = ParamDocument.from_bytes(b"WR=T_5\r\nprog\r\n10\r\n_h0=203;\r\n")
    assert doc.header is None
    assert doc.lines()[0].kind is LineKind.INVALID


def test_stale_header_length_is_seen_and_corrected_only_on_line_3(vendor_bytes: bytes) -> None:
    stale = vendor_bytes.replace(b"\r\n1546 //", b"\r\n1500 //", 1)
    doc = ParamDocument.from_bytes(stale)
    assert not doc.header_length_ok
    assert doc.to_bytes(fix_length=False) == stale
    assert doc.to_bytes() == vendor_bytes


def test_header_length_follows_a_change_of_the_body(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    doc.set("_vpp", "1000000.0")
    lines = doc.to_bytes().split(b"\r\n")
    assert lines[2].startswith(b"1547 //")
    assert int(lines[2].split(b" ")[0]) == len(b"\r\n".join(lines[3:]))


def test_body_bytes_are_the_upload_form(variant, vendor_bytes: bytes) -> None:
    expected = vendor_bytes.split(b"\r\n", 3)[3]
    assert ParamDocument.from_bytes(vendor_bytes).body_bytes() == expected
    assert len(expected) == 1546
    assert ParamDocument.from_bytes(variant("gbk", True, "\n")).body_bytes() == expected
    assert ParamDocument.from_bytes(variant("gbk", False, "\n")).body_bytes() == expected
    assert ParamDocument.from_bytes(b"_h0=1\n_d1=2").body_bytes() == b"_h0=1\r\n_d1=2\r\n"


# --- values --------------------------------------------------------------------------------------
def test_every_listed_key_of_the_vendor_file_has_a_value_and_a_line(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    lines = vendor_bytes.split(b"\r\n")
    for spec in LISTED_KEYS:
        value = doc.get(spec.key)
        assert value is not None
        assert lines[doc.line_of(spec.key) - 1].startswith(f"{spec.key}={value}".encode())


def test_vendor_parameters_are_typed_with_derived_values() -> None:
    p = vendor_parameters()
    assert (p.dh.h0, p.dh.h5, p.dh.d6) == (203.0, 64.5, 40.0)
    assert p.directions == (-1, 1, 1, -1, 1, -1)
    assert p.pulses_per_rev[1] == 326400
    assert p.ve == 10000.0  # VPP 100000 at VP 10 %
    assert p.power_on_angles == (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)
    assert (p.limit(3).negative, p.limit(3).positive) == (-180.0, 30.0)
    assert not p.soft_limits_enforced and p.soft_reset_enabled
    assert p.extra == {}


def test_entries_give_place_value_and_comment(vendor_bytes: bytes) -> None:
    first = ParamDocument.from_bytes(vendor_bytes).entries()[0]
    assert (first.key, first.value, first.line, first.col, first.end_col, first.key_col) == (
        "_h0", "203", 5, 5, 8, 1,
    )  # fmt: skip
    assert first.comment == "可为虚拟值" and first.semicolon


def test_columns_count_characters_not_bytes() -> None:
    doc = ParamDocument.from_bytes("\u3000_h0 =\u3000203;".encode("gbk"))
    entry = doc.entries()[0]
    assert (entry.key_col, entry.col, entry.value) == (2, 8, "203")  # 10 in GBK bytes


def test_last_definition_wins_and_unknown_keys_are_kept() -> None:
    doc = ParamDocument.from_bytes(b"_h0=1;\r\n_mine=abc\r\n_h0=2;\r\n")
    assert doc.values() == {"_h0": "2", "_mine": "abc"}
    assert doc.get("_h0") == "2" and doc.line_of("_h0") == 3
    assert doc.get("_none") is None
    with pytest.raises(KeyError):
        doc.line_of("_none")


def test_parameters_take_missing_keys_from_a_base_only_when_given() -> None:
    doc = ParamDocument.from_bytes(b"_vp=50;\r\n_extra=1\r\n")
    with pytest.raises(ParameterError):
        doc.parameters()
    p = doc.parameters(base=vendor_parameters())
    assert p.vp == 50.0 and p.ve == 50000.0
    assert p.extra == {"_extra": "1"}


# --- changes -------------------------------------------------------------------------------------
def test_a_change_of_the_same_length_alters_exactly_one_line(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    doc.set("_vp", 20)
    before, after = vendor_bytes.split(b"\r\n"), doc.to_bytes().split(b"\r\n")
    changed = [i for i, (x, y) in enumerate(zip(before, after, strict=True)) if x != y]
    assert changed == [doc.line_of("_vp") - 1]
    assert after[changed[0]] == "_vp=20; //速度程度".encode("gbk")


def test_a_longer_value_alters_its_line_and_the_header_length_only(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    doc.set("_sLp5", 359.5)
    before, after = vendor_bytes.split(b"\r\n"), doc.to_bytes().split(b"\r\n")
    changed = [i for i, (x, y) in enumerate(zip(before, after, strict=True)) if x != y]
    assert changed == [2, doc.line_of("_sLp5") - 1]
    assert after[changed[1]] == "_sLp5=359.5 //第 6 轴....".encode("gbk")


def test_change_keeps_spacing_semicolon_and_comment() -> None:
    doc = ParamDocument.from_bytes(b"  _h0 =  203 ;  // base\n")
    doc.set("_h0", "210.5")
    assert doc.to_bytes() == b"  _h0 =  210.5 ;  // base\n"


def test_change_of_a_duplicated_key_rewrites_the_last_definition() -> None:
    doc = ParamDocument.from_bytes(b"_h0=1;\r\n_h0=2;\r\n")
    doc.set("_h0", 3)
    assert doc.to_bytes() == b"_h0=1;\r\n_h0=3;\r\n"


@pytest.mark.parametrize(
    ("value", "written"),
    [(20, "20"), (64.5, "64.5"), (1e-05, "0.00001"), (2e16, "20000000000000000"), (True, "1"), (" 7 ", "7")],
)
def test_numbers_are_written_in_plain_decimals(value, written) -> None:
    doc = ParamDocument.from_bytes(b"_x=0\n")
    doc.set("_x", value)
    assert doc.to_bytes() == f"_x={written}\n".encode()


@pytest.mark.parametrize("value", [float("nan"), float("inf"), "1;2", "1 // 2", "1\r\n_h0=2", "😀", "2/"])
def test_values_that_would_break_the_line_are_refused(value) -> None:
    doc = ParamDocument.from_bytes(b"_x=0//c\n")
    with pytest.raises(ValueError):
        doc.set("_x", value)
    assert doc.to_bytes() == b"_x=0//c\n"


def test_setting_an_absent_key_raises_key_error() -> None:
    with pytest.raises(KeyError):
        vendor_document().set("_nope", 1)


def test_add_places_a_listed_key_after_its_section_in_the_file_style(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes.replace(b"_vp=10; //", b"_vq=10; //"))
    line = doc.add("_vp", 15)
    assert line == doc.line_of("_vp") == doc.line_of("_vpp") + 1
    assert doc.to_bytes().split(b"\r\n")[line - 1] == b"_vp=15;"
    with pytest.raises(ValueError):
        doc.add("_vp", 1)


def test_add_to_a_file_without_a_final_line_end() -> None:
    doc = ParamDocument.from_bytes(b"_a=1\n_b=2")
    assert doc.add("_c", 3) == 3
    assert doc.to_bytes() == b"_a=1\n_b=2\n_c=3"


# --- diff ----------------------------------------------------------------------------------------
def test_diff_is_by_key_with_missing_sides_and_numeric_equality() -> None:
    a = ParamDocument.from_bytes(b"_h0=203;\r\n_ac=100000\r\n_old=1\r\n_vp=10\r\n")
    b = ParamDocument.from_bytes(b"_vp=20\n_ac=100000.0\n_h0=203\n_new=x\n")
    assert [(c.key, c.old, c.new) for c in diff(a, b)] == [
        ("_old", "1", None), ("_vp", "10", "20"), ("_new", None, "x"),
    ]  # fmt: skip
    assert diff(a, a) == []


def test_an_absurdly_long_header_length_is_read_not_raised() -> None:
    from app.robot.params import ParamDocument

    doc = ParamDocument.from_bytes(b"FILE=INI\r\nx\r\n" + b"1" * 5000 + b"\r\n_h0=1;\r\n")
    assert doc.header is not None
    assert not doc.header_length_ok
