"""Each check of checks.md table P on lines that must give it and lines that must not."""

from __future__ import annotations

from dataclasses import replace

import pytest

from app.findings import Finding, Severity
from app.program.checker import check
from app.program.fixes import apply_fixes
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.document import vendor_parameters
from app.robot.params.model import JointLimit, RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

PARAMS = (
    vendor_parameters()
)  # J1 ±175, J2 ±90, J3 −180…30, J4 ±175, J5 ±120, J6 ±359; power-on 0 0 −90 0 −90 0


@pytest.fixture(scope="module")
def kinematics() -> Kinematics:
    return make_kinematics(PARAMS)


def findings(
    text: str, params: RobotParameters | None = None, kin: Kinematics | None = None
) -> list[Finding]:
    return check(parse_program(text), params, kin)


def codes(text: str, params: RobotParameters | None = None, kin: Kinematics | None = None) -> list[str]:
    return [f.code for f in findings(text, params, kin)]


def places(text: str, code: str, params: RobotParameters | None = None, kin: Kinematics | None = None):
    return [(f.line, f.col) for f in findings(text, params, kin) if f.code == code]


# --- parse errors become findings ----------------------------------------------------------------


def test_p001_unknown_instruction() -> None:
    assert places("G05 X=1\nG08 FOO\nG07 XYZ=1\n", "P001") == [(1, 1), (2, 5), (3, 5)]
    assert codes("G00 J1=0\nG08 END\nG07 VP=20\n") == []


def test_p002_malformed_operand_with_the_immediate_fix() -> None:
    found = findings("G08 MOV V10=12\nG06 T=\nG00 J1=abc\n")
    assert [(f.code, f.line, f.col) for f in found] == [("P002", 1, 13), ("P002", 2, 7), ("P002", 3, 8)]
    fix = found[0].fix
    assert fix is not None and (fix.line, fix.col, fix.end_col, fix.replacement) == (1, 13, 15, "#12")
    assert found[1].fix is None
    assert codes("G08 MOV V10=#12\nG06 T=500\nG00 J1=V3\n") == []


def test_p009_joint_number() -> None:
    assert places("G00 J7=0\nG00 J0=5\nG06 REPOS=J8\n", "P009") == [(1, 5), (2, 5), (3, 11)]
    assert codes("G00 J6=0\nG06 REPOS=-JH6\n") == []


def test_p022_comparison_operator_with_fix() -> None:
    found = findings("G08 L:\nG08 IF V1=>V2 AJMP L\nG08 IF V1=V2 AJMP L\nG08 IF V1=<#3 AJMP L\n")
    assert [(f.code, f.line, f.col, f.fix.replacement if f.fix else None) for f in found] == [
        ("P022", 2, 10, ">="),
        ("P022", 3, 10, "=="),
        ("P022", 4, 10, "<="),
    ]
    assert codes("G08 L:\nG08 IF V1>=V2 AJMP L\nG08 IF V1!=#3 AJMP L\n") == []


# --- what one line says --------------------------------------------------------------------------


def test_p003_full_width_with_fixes() -> None:
    found = findings("G08 LOOP：\nG00　J1＝１０\nG08 AJMP LOOP\n")
    p003 = [f for f in found if f.code == "P003"]
    assert [(f.line, f.col, f.fix.replacement) for f in p003 if f.fix] == [
        (1, 9, ":"),
        (2, 4, " "),
        (2, 7, "=10"),
    ]
    assert all(f.is_error for f in p003)
    assert [f.code for f in found] == ["P003"] * 3  # the line still reads as meant: no P006 for LOOP
    assert codes("G08 LOOP:\nG00 J1=10 //　全角注释：可以\nG08 AJMP LOOP\n") == []


def test_p004_label_length_in_bytes() -> None:
    assert places("G08 ABCDEFGHIJKLMN:\nG08 ABCDEFGHIJKLMNO:\n", "P004") == [(2, 5)]
    # seven Chinese characters are 14 bytes in GBK, eight are 16
    assert places("G08 一二三四五六七:\nG08 一二三四五六七八:\n", "P004") == [(2, 5)]


def test_p005_comment_after_label_with_fix() -> None:
    found = findings("G08 LOOP: // loop\nG08 AJMP LOOP\n")
    assert [(f.code, f.line, f.col) for f in found] == [("P005", 1, 11)]
    assert found[0].fix is not None
    assert apply_fixes("G08 LOOP: // loop\n", [found[0].fix]) == "G08 LOOP:\n"
    assert codes("// loop\nG08 LOOP:\nG08 AJMP LOOP // back\n") == []


def test_p011_register_ranges() -> None:
    text = "G08 MOV V600=#1\nG08 MOV V130=V210\nG00 J1=V390\nG06 t=V399\n"
    assert places(text, "P011") == [(1, 9), (2, 9), (2, 14), (3, 8), (4, 7)]
    assert codes("G08 MOV V0=V127\nG08 MOV V400=V511\nG08 MOV V1=V144\nG06 t=V295\nG00 J1=V303\n") == []


def test_p012_writes_to_controller_registers_only() -> None:
    text = "G08 MOV V144=#1\nG08 ADD V140=V1+#1\nG08 INT V181\nG30 EQ04 V200=U1\nG08 SQRT V207=V1\n"
    found = [f for f in findings(text) if f.code == "P012"]
    assert [(f.line, f.col) for f in found] == [(1, 9), (2, 9), (3, 9), (4, 10), (5, 10)]
    assert all(f.severity is Severity.WARNING for f in found)
    # reading them is what they are for; V183 (latched button) and V160 (outputs) are the program's
    assert codes("G06 SCAN=I\nG08 MOV V1=V144\nG08 IF V180==#1 AJMP X\nG08 X:\nG08 MOV V183=#0\n") == []
    assert codes("G08 MOV V160=#0\n") == []


def test_p013_ports() -> None:
    assert places("G06 O=P16.1\nG06 I=P32.0\n", "P013") == [(1, 7), (2, 7)]
    assert codes("G06 O=P15.1\nG06 O=P0.0\nG06 I=P31.1\n") == []


def test_p014_fltab() -> None:
    assert places("G08 FLTAB=121\nG08 FLTAB=#-1\nG08 FLTAB=2.5\n", "P014") == [(1, 11), (2, 11), (3, 11)]
    assert codes("G08 FLTAB=0\nG08 FLTAB=#120\nG08 FLTAB=V3\n") == []


def test_p015_undefined_instructions_warn() -> None:
    found = findings("G02 X=1\nG03\nG04 A=2\n")
    assert [(f.code, f.severity, f.line) for f in found] == [
        ("P015", Severity.WARNING, 1),
        ("P015", Severity.WARNING, 2),
        ("P015", Severity.WARNING, 3),
    ]


def test_p016_cartesian_move_missing_an_axis() -> None:
    text = "G20 X=300 Y=100 Z=500 A=0 B=180\nG21 X=1 Y=2 Z=3 A=0 C=0 D=0\nG22 X=300\n"
    found = [f for f in findings(text) if f.code == "P016"]
    assert [(f.line, f.col) for f in found] == [(1, 1), (2, 1), (3, 1)]
    assert "C" in found[0].message.en and "B" in found[1].message.en
    assert codes("G20 X=300 Y=100 Z=500 A=0 B=180 C=0\nG41 X=V1 Y=2 Z=3 A=0 B=0 C=0 D=0\n") == []


def test_p019_same_axis_twice() -> None:
    text = "G00 J1=0 J1=5\nG20 X=1 Y=1 Z=1 A=0 B=0 C=0 X=2\nG07 MARKPOS X1=0 Y1=0 X2=1 Y2=1 X1=3\n"
    assert places(text, "P019") == [(1, 10), (2, 29), (3, 33)]
    assert codes("G00 J1=0 J2=0\nG00 J1=0\nG00 J1=5\n") == []


def test_p020_ranges() -> None:
    text = "G07 VP=0\nG07 VP=101\nG07 RCM=2\nG07 GCM=-1\nG07 UNIT=0\nG06 T=-5\n"
    assert places(text, "P020") == [(1, 8), (2, 8), (3, 9), (4, 9), (5, 10), (6, 7)]
    assert codes("G07 VP=1\nG07 VP=100\nG07 RCM=0\nG07 GCM=1\nG07 UNIT=0.5\nG06 T=0\nG07 vp=V10\n") == []


def test_p021_division_by_immediate_zero() -> None:
    assert places("G08 DIV V1=V2/#0\nG08 DIVF V1=V2/#0.0\n", "P021") == [(1, 15), (2, 16)]
    assert codes("G08 DIV V1=V2/#3\nG08 DIV V1=#0/V2\nG08 DIV V1=V2/V0\n") == []


# --- what needs the whole file -------------------------------------------------------------------


def test_p006_undefined_label_anywhere_in_the_file() -> None:
    text = "G08 AJMP LATER\nG08 ACALL NOWHERE\nG08 IF_ELSE V1<V2?AJMP LATER:AJMP GONE\nG08 LATER:\nG08 END\n"
    assert places(text, "P006") == [(2, 11), (3, 35)]


def test_p007_label_defined_twice() -> None:
    found = [f for f in findings("G08 A:\nG08 B:\nG08 A:\n") if f.code == "P007"]
    assert [(f.line, f.col) for f in found] == [(3, 5)]
    assert "line 1" in found[0].message.en


def test_p008_acall_needs_an_end_after_the_label() -> None:
    text = "G08 END\nG08 ACALL SUB\nG08 IF V1>#0 ACALL SUB\nG08 AJMP SUB\nG08 SUB:\nG06 T=1\n"
    assert places(text, "P008") == [(2, 11), (3, 20)]  # AJMP needs no END
    assert codes("G08 ACALL SUB\nG08 EXIT\nG08 SUB:\nG06 T=1\nG08 END\n") == []


def test_p018_arc_needs_both_points_since_the_last_arc() -> None:
    pose = "X=300 Y=100 Z=200 A=-180 B=150 C=0 D=0"
    good = f"G21 {pose}\nG22 {pose}\nG23 {pose}\nG06 DEGREE=ARC\nG22 {pose}\nG23 {pose}\nG06 DEGREE=90\n"
    assert codes(good) == []
    bad = f"G06 DEGREE=ARC\nG22 {pose}\nG23 {pose}\nG06 DEGREE=ARC\nG06 DEGREE=30\nG22 {pose}\nG06 DEGREE=1\n"
    assert places(bad, "P018") == [(1, 1), (5, 1), (7, 1)]


def test_p023_stale_header_length_with_fix() -> None:
    body = "G08 MAIN:\r\nG06 T=500 //等待\r\n"
    real = len(body.encode("gbk"))
    found = findings(f"WR=T_1\r\npick\r\n999\r\n{body}")
    assert [(f.code, f.line, f.col, f.severity) for f in found] == [("P023", 3, 1, Severity.WARNING)]
    fixed = apply_fixes(f"WR=T_1\r\npick\r\n999\r\n{body}", [found[0].fix])  # type: ignore[list-item]
    assert fixed == f"WR=T_1\r\npick\r\n{real}\r\n{body}"
    assert codes(fixed) == []
    # an LF file is counted as uploaded: CR LF line ends
    assert codes(f"WR=T_1\npick\n{real}\n" + body.replace("\r\n", "\n")) == []


def test_p023_counts_in_the_upload_encoding() -> None:
    body = "// 注释\n"
    gbk, utf8 = len("// 注释\r\n".encode("gbk")), len("// 注释\r\n".encode())
    program = parse_program(f"FILE=T_2\nx\n{utf8}\n{body}")
    assert [f.code for f in check(program)] == ["P023"]
    assert check(program, encoding="utf-8") == []
    assert [f.code for f in check(parse_program(f"FILE=T_2\nx\n{gbk}\n{body}"))] == []


# --- with a parameter file -----------------------------------------------------------------------


def test_p010_soft_limits(kinematics: Kinematics) -> None:
    text = "G00 J1=176 J2=-90 J3=31\nG01 J5=-121\nG00 J6=359 J4=-175\n"
    found = [f for f in findings(text, PARAMS, kinematics) if f.code == "P010"]
    assert [(f.line, f.col) for f in found] == [(1, 5), (1, 19), (2, 5)]
    assert "175" in found[0].message.en and "176" in found[0].message.en
    assert codes(text) == []  # no parameter file, no limits


def test_p010_follows_relative_moves_from_power_on(kinematics: Kinematics) -> None:
    # J2 starts at 0 (power-on), J3 at −90
    text = "G00 J2'45\nG00 J2'45\nG00 J2'1\nG00 J3'-90\nG00 J3'-1\nG00 J2=0\nG00 J2'-91\n"
    assert places(text, "P010", PARAMS, kinematics) == [(3, 5), (5, 5), (7, 5)]


def test_p010_skips_what_the_text_cannot_tell(kinematics: Kinematics) -> None:
    unknown = [
        "G00 J2=V1\nG00 J2'95\n",  # a register target
        "G20 X=300 Y=100 Z=300 A=0 B=180 C=0\nG00 J2'95\n",  # the IK chooses the joints
        "G06 REPOS=J2\nG00 J2'95\n",  # homing
        "G08 AJMP L\nG08 L:\nG00 J2'95\n",  # jumped to: any state
        "G08 ACALL S\nG00 J2'95\nG08 EXIT\nG08 S:\nG08 END\n",  # after a call
        "G30 EQ01 J2=U100\nG00 J2'95\n",
    ]
    for text in unknown:
        assert "P010" not in codes(text, PARAMS, kinematics), text
    # an unreferenced label does not forget
    assert "P010" in codes("G08 L:\nG00 J2'95\n", PARAMS, kinematics)
    # a register target does not hide an absolute one
    assert "P010" in codes("G00 J2=V1 J3=40\n", PARAMS, kinematics)


def test_p010_uses_the_limits_of_the_file_in_use(kinematics: Kinematics) -> None:
    wide = replace(PARAMS, limits=tuple(JointLimit(-200.0, 200.0) for _ in range(6)))
    assert codes("G00 J1=180\n", wide, kinematics) == []
    assert codes("G00 J1=180\n", PARAMS, kinematics) == ["P010"]


def test_p017_reach(kinematics: Kinematics) -> None:
    reachable = kinematics.fk((10.0, 20.0, -60.0, 5.0, -40.0, 15.0))
    far = "X=3000 Y=0 Z=300 A=0 B=180 C=0"
    pose = (
        f"X={reachable.x:.4f} Y={reachable.y:.4f} Z={reachable.z:.4f} "
        f"A={reachable.a:.4f} B={reachable.b:.4f} C={reachable.c:.4f}"
    )
    text = f"G20 {pose} D=0\nG21 {far}\nG22 {far}\nG20 {far.replace('3000', 'V1')}\nG20 X=3000 Y=0\n"
    found = [f for f in findings(text, PARAMS, kinematics) if f.code == "P017"]
    assert [(f.line, f.col, f.severity) for f in found] == [
        (2, 1, Severity.WARNING),
        (3, 1, Severity.WARNING),
    ]
    assert codes(text) == ["P016"]  # without a parameter file only the missing axes


def test_p017_stops_after_the_base_height_changes(kinematics: Kinematics) -> None:
    assert codes("G07 _h0=500\nG20 X=3000 Y=0 Z=300 A=0 B=180 C=0\n", PARAMS, kinematics) == []


def test_check_makes_its_own_kinematics_from_the_parameters() -> None:
    assert codes("G20 X=3000 Y=0 Z=300 A=0 B=180 C=0\nG00 J1=300\n", PARAMS) == ["P017", "P010"]


def test_findings_are_sorted_and_complete() -> None:
    found = findings("G08 IF V0>50 AJMP X\nG05\nG08 MOV V600=12\n")
    assert [(f.line, f.col) for f in found] == sorted((f.line, f.col) for f in found)
    for f in found:
        assert f.message.en and f.message.zh and f.code.startswith("P")


def test_a_line_repeating_an_incomplete_header_is_judged_on_its_own() -> None:
    found = findings("WR=T_5\nG00 J1=0\nWR=T_5\n")
    assert [(f.code, f.line) for f in found] == [("P001", 1), ("P001", 3)]
    assert "header" in found[0].message.en and "header" not in found[1].message.en
