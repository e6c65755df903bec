"""Every check of checks.md R001–R013, each at its line and column; none on the vendor's own file."""

from __future__ import annotations

import pytest

from app.findings import Fix, Severity
from app.robot.params import ParamDocument, validate

ERROR, WARNING = Severity.ERROR, Severity.WARNING


def edited(vendor: bytes, old: str, new: str) -> bytes:
    """The vendor's file with one piece of text replaced (GBK); the header length is kept right."""
    old_b, new_b = old.encode("gbk"), new.encode("gbk")
    assert vendor.count(old_b) == 1, old
    data = vendor.replace(old_b, new_b)
    head, body = data.split(b"\r\n", 3)[:3], data.split(b"\r\n", 3)[3]
    length = head[2].split(b" ", 1)
    return b"\r\n".join([head[0], head[1], str(len(body)).encode() + b" " + length[1], body])


def appended(vendor: bytes, text: str) -> bytes:
    """The vendor's file with lines added at its end; the header length is kept right."""
    last = "_sLn5=-359 //第 6 轴....\r\n"
    return edited(vendor, last, last + text)


def codes(data: bytes) -> list[tuple[str, Severity, int, int]]:
    return [(f.code, f.severity, f.line, f.col) for f in validate(ParamDocument.from_bytes(data))]


def test_vendor_file_has_no_finding(vendor_bytes: bytes) -> None:
    assert validate(ParamDocument.from_bytes(vendor_bytes)) == []


@pytest.mark.parametrize("encoding", ["gbk", "utf-8"])
@pytest.mark.parametrize("header", [True, False])
@pytest.mark.parametrize("eol", ["\r\n", "\n"])
def test_vendor_variants_have_no_finding(variant, encoding: str, header: bool, eol: str) -> None:
    assert validate(ParamDocument.from_bytes(variant(encoding, header, eol))) == []


def test_r001_unknown_key_is_a_warning_at_the_key(vendor_bytes: bytes, line_at) -> None:
    data = appended(vendor_bytes, "  _mine=1\r\n")
    assert codes(data) == [("R001", WARNING, line_at(data, b"  _mine"), 3)]


def test_r001_offers_the_listed_spelling_when_only_the_case_differs(vendor_bytes: bytes, line_at) -> None:
    data = edited(vendor_bytes, "_prmTPUL=120;", "_prmtpul=120;")
    line = line_at(data, b"_prmtpul")
    findings = validate(ParamDocument.from_bytes(data))
    assert [(f.code, f.line, f.col) for f in findings] == [("R001", line, 1), ("R002", line + 1, 1)]
    fix = findings[0].fix
    assert isinstance(fix, Fix)
    assert (fix.line, fix.col, fix.end_col, fix.replacement) == (line, 1, 9, "_prmTPUL")
    assert "_prmTPUL" in findings[0].message.en and "_prmTPUL" in findings[0].message.zh


def test_r002_missing_key_points_where_it_belongs(vendor_bytes: bytes, line_at) -> None:
    data = edited(vendor_bytes, "_vp=10; //速度程度\r\n", "")
    findings = validate(ParamDocument.from_bytes(data))
    assert [(f.code, f.severity, f.line, f.col) for f in findings] == [
        ("R002", ERROR, line_at(data, b"_vpp="), 1)
    ]
    assert "_vp " in findings[0].message.en and "_vp" in findings[0].message.zh


@pytest.mark.parametrize("value", ["64,5", "６４.5", "", "1e2", "inf", "0x10"])
def test_r003_value_not_a_number(vendor_bytes: bytes, line_at, value: str) -> None:
    data = edited(vendor_bytes, "_h5=64.5;", f"_h5={value};")
    assert codes(data) == [("R003", ERROR, line_at(data, b"_h5="), 5)]
    message = validate(ParamDocument.from_bytes(data))[0].message
    assert "_h5" in message.en and "_h5" in message.zh
    assert value in message.en and value in message.zh
    if value == "６４.5":
        assert "full-width character '６': type '6'" in message.en and "全角" in message.zh


def test_r003_of_full_width_digits_has_the_fix_that_writes_them_in_ascii(vendor_bytes: bytes) -> None:
    data = edited(vendor_bytes, "_h5=64.5;", "_h5=６４.5;")
    doc = ParamDocument.from_bytes(data)
    (finding,) = validate(doc)
    assert finding.fix is not None and finding.fix.replacement == "64.5"
    assert finding.fix.description.en == "write 64.5"
    doc.set("_h5", finding.fix.replacement)
    assert doc.to_bytes() == vendor_bytes and validate(doc) == []
    # a value that is no number in ASCII either offers nothing
    assert validate(ParamDocument.from_bytes(edited(vendor_bytes, "_h5=64.5;", "_h5=6４,5;")))[0].fix is None


@pytest.mark.parametrize("value", ["0", "2", "-2", "0.5"])
def test_r004_motor_direction(vendor_bytes: bytes, line_at, value: str) -> None:
    data = edited(vendor_bytes, "_dir2=1;", f"_dir2={value};")
    assert codes(data) == [("R004", ERROR, line_at(data, b"_dir2="), 7)]


@pytest.mark.parametrize("value", ["0", "-326400", "3264.5"])
def test_r005_pulses_per_revolution(vendor_bytes: bytes, line_at, value: str) -> None:
    data = edited(vendor_bytes, "_j2pul=326400;", f"_j2pul={value};")
    assert codes(data) == [("R005", ERROR, line_at(data, b"_j2pul="), 8)]


def test_r006_negative_limit_not_below_the_positive_one(vendor_bytes: bytes, line_at) -> None:
    data = edited(vendor_bytes, "_sLn1=-90 ", "_sLn1=90 ")
    assert codes(data) == [("R006", ERROR, line_at(data, b"_sLn1="), 7)]
    message = validate(ParamDocument.from_bytes(data))[0].message
    assert "_sLn1=90" in message.en and "_sLp1=90" in message.zh


def test_r006_limit_beyond_a_turn_is_a_warning(vendor_bytes: bytes, line_at) -> None:
    data = edited(vendor_bytes, "_sLp5=359 ", "_sLp5=361 ")
    assert codes(data) == [("R006", WARNING, line_at(data, b"_sLp5="), 7)]


@pytest.mark.parametrize("value", ["45", "-181"])
def test_r007_power_on_angle_outside_the_limits(vendor_bytes: bytes, line_at, value: str) -> None:
    data = edited(vendor_bytes, "_rePosJ3=-90;", f"_rePosJ3={value};")
    assert codes(data) == [("R007", ERROR, line_at(data, b"_rePosJ3="), 10)]
    message = validate(ParamDocument.from_bytes(data))[0].message
    assert f"_rePosJ3={value}" in message.en and f"_rePosJ3={value}" in message.zh


@pytest.mark.parametrize(
    ("old", "new", "col"),
    [
        ("_prmTPUL=120;", "_prmTPUL=401;", 10),
        ("_prmTPUL=120;", "_prmTPUL=3;", 10),
        ("_prmTPUL=120;", "_prmTPUL=12.5;", 10),
        ("_vp=10;", "_vp=0;", 5),
        ("_vp=10;", "_vp=100.5;", 5),
        ("_prmVLIM=2000;", "_prmVLIM=-1;", 10),
        ("_getCodeMode=0;", "_getCodeMode=2;", 14),
        ("\n_sIRQ=1 ", "\n_sIRQ=0.5 ", 7),
    ],
)
def test_r008_value_outside_its_range(vendor_bytes: bytes, line_at, old: str, new: str, col: int) -> None:
    data = edited(vendor_bytes, old, new)
    key = old.strip().split("=")[0]
    assert codes(data) == [("R008", ERROR, line_at(data, f"{key}=".encode()), col)]


@pytest.mark.parametrize(
    ("old", "new"), [("_d3=80;", "_d3=-80;"), ("_h4=288;", "_h4=0;"), ("_h2=260;", "_h2=0;")]
)
def test_r009_negative_or_zero_arm_length(vendor_bytes: bytes, line_at, old: str, new: str) -> None:
    data = edited(vendor_bytes, old, new)
    assert codes(data) == [("R009", ERROR, line_at(data, old[:4].encode()), 5)]


def test_r009_zero_is_fine_for_a_virtual_length(vendor_bytes: bytes) -> None:
    assert codes(edited(vendor_bytes, "_d6=40;", "_d6=0;")) == []


def test_r010_key_defined_twice(vendor_bytes: bytes, line_at) -> None:
    data = appended(vendor_bytes, "_vp=10;\r\n")
    last = data.count(b"\r\n")
    findings = validate(ParamDocument.from_bytes(data))
    assert [(f.code, f.severity, f.line, f.col) for f in findings] == [("R010", ERROR, last, 1)]
    assert str(line_at(data, b"_vp=")) in findings[0].message.en


@pytest.mark.parametrize(("old", "new"), [("_ac=100000.0;", "_ac=0;"), ("_de=100000.0;", "_de=-1;")])
def test_r011_speed_or_acceleration_not_above_zero(vendor_bytes: bytes, line_at, old: str, new: str) -> None:
    data = edited(vendor_bytes, old, new)
    assert codes(data) == [("R011", ERROR, line_at(data, old[:4].encode()), 5)]


def test_r011_zero_top_speed(vendor_bytes: bytes, line_at) -> None:
    data = edited(vendor_bytes, "_vpp=100000.0;", "_vpp=0;")
    assert codes(data) == [("R011", ERROR, line_at(data, b"_vpp="), 6)]


@pytest.mark.parametrize(("line", "col"), [("默认 0;", 1), ("   _h0 203", 4), ("_h0＝203", 1), (";", 1)])
def test_r012_line_that_is_no_entry_comment_or_heading(vendor_bytes: bytes, line: str, col: int) -> None:
    data = appended(vendor_bytes, line + "\r\n")
    findings = validate(ParamDocument.from_bytes(data))
    r012 = [(f.code, f.severity, f.line, f.col) for f in findings if f.code == "R012"]
    assert r012 == [("R012", ERROR, data.count(b"\r\n"), col)]


def test_r012_incomplete_header(vendor_bytes: bytes) -> None:
    data = vendor_bytes.replace(b"\r\n1546 //", b"\r\n//", 1)
    findings = validate(ParamDocument.from_bytes(data))
    assert [(f.code, f.line, f.col) for f in findings] == [("R012", 1, 1), ("R012", 2, 1)]
    assert "FILE=INI" in findings[0].message.en and "文件头" in findings[0].message.zh


def test_r013_stale_header_length_with_its_fix(vendor_bytes: bytes) -> None:
    data = vendor_bytes.replace(b"\r\n1546 //", b"\r\n510 //", 1)
    findings = validate(ParamDocument.from_bytes(data))
    assert [(f.code, f.severity, f.line, f.col) for f in findings] == [("R013", WARNING, 3, 1)]
    assert findings[0].fix == Fix(3, 1, 4, "1546", findings[0].fix.description)
    assert "510" in findings[0].message.en and "1546" in findings[0].message.zh


def test_r013_is_about_the_file_on_disk_not_an_edit_in_progress(vendor_bytes: bytes) -> None:
    doc = ParamDocument.from_bytes(vendor_bytes)
    doc.set("_vpp", "1000000.0")
    assert validate(doc) == []


def test_findings_are_sorted_by_place(vendor_bytes: bytes) -> None:
    data = edited(edited(vendor_bytes, "_sLp5=359 ", "_sLp5=x "), "_h0=203;", "_h0=-1;")
    assert [f.code for f in validate(ParamDocument.from_bytes(data))] == ["R009", "R003"]
