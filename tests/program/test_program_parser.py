"""The parser on each form of protocol.md section 5, on combined lines, on errors, and on whole files."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.program import instructions as ins
from app.program.instructions import Axis, Motion
from app.program.parser import parse_line, parse_program


def one(text: str) -> ins.Instruction:
    parsed = parse_line(text, 1).instructions
    assert len(parsed) == 1, parsed
    return parsed[0]


def invalid(text: str) -> ins.Invalid:
    node = one(text)
    assert isinstance(node, ins.Invalid), node
    return node


# --- motion --------------------------------------------------------------------------------------


def test_g00_absolute_joints() -> None:
    node = one("G00 J1=0 J2=0 J3=-90 J4=0 J5=-90 J6=0 //带加减速")
    assert isinstance(node, ins.JointMove)
    assert node.motion is Motion.JOINT_PTP
    assert [(t.axis, t.relative, t.value) for t in node.targets] == [
        (Axis.J1, False, ins.Number(0, 7, 8)),
        (Axis.J2, False, ins.Number(0, 12, 13)),
        (Axis.J3, False, ins.Number(-90, 17, 20)),
        (Axis.J4, False, ins.Number(0, 24, 25)),
        (Axis.J5, False, ins.Number(-90, 29, 32)),
        (Axis.J6, False, ins.Number(0, 36, 37)),
    ]
    assert (node.start, node.end) == (0, 37)


def test_g00_relative_and_register_targets_any_subset() -> None:
    node = one("G00 J2'4 J3'V10 J4=V11 J5=-90")
    assert isinstance(node, ins.JointMove)
    assert [(t.axis, t.relative, t.value) for t in node.targets] == [
        (Axis.J2, True, ins.Number(4, 7, 8)),
        (Axis.J3, True, ins.Register(10, 12, 15)),
        (Axis.J4, False, ins.Register(11, 19, 22)),
        (Axis.J5, False, ins.Number(-90, 26, 29)),
    ]


def test_g01_is_a_linear_joint_move() -> None:
    node = one("G01 J1=0 J2=0 J3=-90 J4=0 J5=-90 J6=0")
    assert isinstance(node, ins.JointMove) and node.motion is Motion.JOINT_LINE


@pytest.mark.parametrize(
    ("code", "motion"),
    [
        ("G20", Motion.CARTESIAN_PTP),
        ("G21", Motion.CARTESIAN_LINE),
        ("G40", Motion.CARTESIAN_PTP_DIRECT),
        ("G41", Motion.CARTESIAN_LINE_SMOOTH),
    ],
)
def test_cartesian_moves(code: str, motion: Motion) -> None:
    node = one(f"{code} X=300 Y=VXX Z=500.5 A=0 B=180 C=V3 D=0".replace("VXX", "V12"))
    assert isinstance(node, ins.CartesianMove) and node.motion is motion
    assert [t.axis for t in node.targets] == [Axis.X, Axis.Y, Axis.Z, Axis.A, Axis.B, Axis.C, Axis.D]
    assert node.targets[1].value == ins.Register(12, 12, 15)
    assert node.targets[2].value == ins.Number(500.5, 18, 23)


def test_arc_points_and_degree_forms() -> None:
    second = one("G22 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0")
    third = one("G23 X=400 Y=0 Z=200 A=-180 B=150 C=300 D=0")
    assert isinstance(second, ins.ArcPoint) and second.motion is Motion.ARC_SECOND_POINT
    assert isinstance(third, ins.ArcPoint) and third.motion is Motion.ARC_THIRD_POINT
    assert one("G06 DEGREE=ARC") == ins.RunArc(None, 0, 14)
    assert one("G06 DEGREE=35.2") == ins.RunArc(ins.Number(35.2, 11, 15), 0, 15)
    assert one("G06 DEGREE=V7") == ins.RunArc(ins.Register(7, 11, 13), 0, 13)


@pytest.mark.parametrize("code", ["G02", "G03", "G04"])
def test_listed_but_undefined_instructions(code: str) -> None:
    node = one(f"{code} X=1 Y=2")
    assert node == ins.UndefinedInstruction(code, 0, 11)


def test_lower_case_and_gg_forms() -> None:
    assert one("g00 j1=5") == one("G00 J1=5")
    assert one("GG6 O=P1.1") == one("G06 O=P1.1")
    assert one("gg6 o=p1.1") == one("G06 O=P1.1")


# --- G30 memory ----------------------------------------------------------------------------------


def test_g30_forms() -> None:
    read = one("G30 EQ01 J1=U30100,J2=U30120 J3=U30140")
    assert isinstance(read, ins.MemoryRead)
    assert [(t.axis, t.value) for t in read.targets] == [
        (Axis.J1, ins.Memory(30100, 12, 18)),
        (Axis.J2, ins.Memory(30120, 22, 28)),
        (Axis.J3, ins.Memory(30140, 32, 38)),
    ]
    assert one("G30 EQ02 U30500=10") == ins.MemoryWrite(
        ins.Memory(30500, 9, 15), ins.Number(10, 16, 18), 0, 18
    )
    assert one("G30 EQ02 U3060=12.25") == ins.MemoryWrite(
        ins.Memory(3060, 9, 14), ins.Number(12.25, 15, 20), 0, 20
    )
    assert one("G30 EQ03 ASK=U30500") == ins.MemoryQuery(ins.Memory(30500, 13, 19), 0, 19)
    assert one("G30 EQ04 V10=U300100") == ins.MemoryToRegister(
        ins.Register(10, 9, 12), ins.Memory(300100, 13, 20), 0, 20
    )
    assert one("G30 EQ05 U300100=V10") == ins.RegisterToMemory(
        ins.Memory(300100, 9, 16), ins.Register(10, 17, 20), 0, 20
    )


def test_memory_words_only_in_g30() -> None:
    bad = invalid("G00 J1=U30100")
    assert bad.code == "P002" and (bad.start, bad.end) == (7, 13)
    assert invalid("G30 EQ01 J1=5").code == "P002"
    assert invalid("G30 EQ06 J1=U1").code == "P001"


# --- G06 -----------------------------------------------------------------------------------------


def test_g06_waits_ports_and_scans() -> None:
    assert one("G06 T=500") == ins.Wait(ins.Number(500, 6, 9), 0, 9)
    assert one("G06 t=V400") == ins.Wait(ins.Register(400, 6, 10), 0, 10)
    assert one("G06 I=P1.1") == ins.WaitInput(ins.Port(1, 1, 6, 10), 0, 10)
    assert one("G06 I=P2.0") == ins.WaitInput(ins.Port(2, 0, 6, 10), 0, 10)
    assert one("G06 O=P14.0") == ins.SetOutput(ins.Port(14, 0, 6, 11), 0, 11)
    assert one("G06 SCAN=I") == ins.Scan(ins.ScanSource.INPUTS, 0, 10)
    assert one("G06 SCAN=O") == ins.Scan(ins.ScanSource.OUTPUTS, 0, 10)
    assert one("G06 SCAN=RTC") == ins.Scan(ins.ScanSource.CLOCK, 0, 12)


@pytest.mark.parametrize(
    ("text", "joint", "direction", "high"),
    [
        ("G06 REPOS=J1", 1, 1, False),
        ("G06 REPOS=-J1", 1, -1, False),
        ("G06 REPOS=JH6", 6, 1, True),
        ("G06 REPOS=-JH3", 3, -1, True),
    ],
)
def test_g06_repos(text: str, joint: int, direction: int, high: bool) -> None:
    node = one(text)
    assert isinstance(node, ins.SeekHome)
    assert (node.joint, node.direction, node.until_high) == (joint, direction, high)


def test_g06_errors() -> None:
    assert invalid("G06 T=").code == "P002"
    assert invalid("G06 T=").message.en == "`T=` needs a value"
    assert invalid("G06 O=P1").code == "P002"  # a port needs its level
    assert invalid("G06 O=P1.2").code == "P002"
    assert invalid("G06 SCAN=X").code == "P002"
    assert invalid("G06 REPOS=J7").code == "P009"
    assert invalid("G06 FOO=1").code == "P001"


# --- G07 -----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("G07 VE=250000", ins.SettingName.VE),
        ("G07 AC=250000", ins.SettingName.AC),
        ("G07 DE=250000", ins.SettingName.DE),
        ("G07 VPP=250000", ins.SettingName.VPP),
        ("G07 VP=20", ins.SettingName.VP),
        ("G07 vp=V10", ins.SettingName.VP),
        ("G07 _h0=210", ins.SettingName.H0),
        ("G07 RCM=1", ins.SettingName.RCM),
        ("G07 GCM=0", ins.SettingName.GCM),
        ("G07 UNIT=1.0", ins.SettingName.UNIT),
    ],
)
def test_g07_settings(text: str, name: ins.SettingName) -> None:
    node = one(text)
    assert isinstance(node, ins.Setting) and node.name is name


def test_g07_markpos_and_calibration() -> None:
    here = one("G07 MARKPOS_HERE X1=0 Y1=0 X2=100 Y2=100")
    assert isinstance(here, ins.MarkPosition) and here.here
    assert [e.key for e in here.entries] == ["X1", "Y1", "X2", "Y2"]
    assert here.value_of("X2") == ins.Number(100, 30, 33)
    match = one("G07 MARKPOS X1=10 Y1=10 X2=110 Y2=110")
    assert isinstance(match, ins.MarkPosition) and not match.here
    assert invalid("G07 MARKPOS X1=10 Y1=10 X2=110").code == "P002"
    assert one("G07 P J2=90") == ins.CalibrateJoint(2, ins.Number(90, 9, 11), 0, 11)
    assert invalid("G07 P J0=90").code == "P009"


def test_g07_unknown_setting_is_p001() -> None:
    bad = invalid("G07 XYZ=1")
    assert bad.code == "P001" and (bad.start, bad.end) == (4, 7)


# --- G08 flow ------------------------------------------------------------------------------------


def test_labels_calls_jumps() -> None:
    assert one("G08 LOOP:") == ins.Label("LOOP", 4, 8)
    assert one("G08 标签:") == ins.Label("标签", 4, 6)
    assert one("G08 ACALL LOOP") == ins.Call(ins.LabelRef("LOOP", 10, 14), 0, 14)
    assert one("G08 AJMP LOOP") == ins.Jump(ins.LabelRef("LOOP", 9, 13), 0, 13)
    assert one("G08 END") == ins.End(0, 7)
    assert one("G08 STO") == ins.Pause(0, 7)
    assert one("G08 EXIT") == ins.Exit(0, 8)
    assert one("G08 FLTAB=5") == ins.FileJump(ins.Number(5, 10, 11), 0, 11)
    assert one("G08 FLTAB=#5") == ins.FileJump(ins.Immediate(5, 10, 12), 0, 12)


def test_a_label_stands_alone() -> None:
    parsed = parse_line("G08 LOOP: G00 J1=0", 1).instructions
    assert isinstance(parsed[0], ins.Label)
    assert isinstance(parsed[1], ins.Invalid) and parsed[1].code == "P002"
    # a comment after a label parses (P005 is the checker's)
    assert parse_line("G08 LOOP: //x", 1).comment_start == 10


def test_if_forms() -> None:
    node = one("G08 IF V20==#0 AJMP CCD2A")
    assert node == ins.IfThen(
        ins.Condition(ins.Register(20, 7, 10), ins.Comparison.EQ, ins.Immediate(0, 12, 14), False, 7, 14),
        ins.Branch(ins.BranchKind.JUMP, ins.LabelRef("CCD2A", 20, 25), 15, 25),
        0,
        25,
    )
    for op in (">=", "<=", "==", "!=", ">", "<"):
        cond = one(f"G08 IF V1{op}V2 ACALL X")
        assert isinstance(cond, ins.IfThen) and cond.condition.op.value == op
        assert cond.then.kind is ins.BranchKind.CALL
    floating = one("G08 IFF V1>#2.5 AJMP X")
    assert isinstance(floating, ins.IfThen) and floating.condition.floating


def test_if_else_forms() -> None:
    node = one("G08 IF_ELSE V0<V1?AJMP LABEL1:ACALL LABEL2")
    assert isinstance(node, ins.IfElse)
    assert node.then == ins.Branch(ins.BranchKind.JUMP, ins.LabelRef("LABEL1", 23, 29), 18, 29)
    assert node.otherwise == ins.Branch(ins.BranchKind.CALL, ins.LabelRef("LABEL2", 36, 42), 30, 42)
    floating = one("G08 IF_ELSEF V0<V1?AJMP A:AJMP B")
    assert isinstance(floating, ins.IfElse) and floating.condition.floating
    assert invalid("G08 IF_ELSE V0<V1?AMMP A:AJMP B").code == "P002"
    assert invalid("G08 IF_ELSE V0<V1 AJMP A:AJMP B").code == "P002"


@pytest.mark.parametrize(("op", "fix"), [("=>", ">="), ("=<", "<="), ("=", "=="), ("<>", "!=")])
def test_bad_comparisons_are_p022_with_a_fix(op: str, fix: str) -> None:
    bad = invalid(f"G08 IF V1{op}V2 AJMP X")
    assert bad.code == "P022" and bad.replacement == fix
    assert (bad.start, bad.end) == (9, 9 + len(op))


# --- G08 data ------------------------------------------------------------------------------------


def test_data_instructions() -> None:
    assert one("G08 MOV V10=#12") == ins.Move(
        ins.Register(10, 8, 11), ins.Immediate(12, 12, 15), False, 0, 15
    )
    assert one("G08 MOV V10=V12") == ins.Move(ins.Register(10, 8, 11), ins.Register(12, 12, 15), False, 0, 15)
    assert one("G08 MOVF V10=#12.5") == ins.Move(
        ins.Register(10, 9, 12), ins.Immediate(12.5, 13, 18), True, 0, 18
    )
    assert one("G08 PRINT V1") == ins.Print(ins.Register(1, 10, 12), False, 0, 12)
    assert one("G08 PRINTF V1") == ins.Print(ins.Register(1, 11, 13), True, 0, 13)
    assert one("G08 INT V1") == ins.Convert(ins.Register(1, 8, 10), False, 0, 10)
    assert one("G08 FLOAT V1") == ins.Convert(ins.Register(1, 10, 12), True, 0, 12)
    assert one("G08 SQRT V1=V2") == ins.SquareRoot(
        ins.Register(1, 9, 11), ins.Register(2, 12, 14), False, 0, 14
    )
    assert one("G08 SQRTF V1=#2") == ins.SquareRoot(
        ins.Register(1, 10, 12), ins.Immediate(2, 13, 15), True, 0, 15
    )


@pytest.mark.parametrize(
    ("word", "sign", "op", "floating"),
    [
        ("ADD", "+", ins.ArithmeticOp.ADD, False),
        ("SUBB", "-", ins.ArithmeticOp.SUBTRACT, False),
        ("MUL", "*", ins.ArithmeticOp.MULTIPLY, False),
        ("DIV", "/", ins.ArithmeticOp.DIVIDE, False),
        ("ADDF", "+", ins.ArithmeticOp.ADD, True),
        ("SUBBF", "-", ins.ArithmeticOp.SUBTRACT, True),
        ("MULF", "*", ins.ArithmeticOp.MULTIPLY, True),
        ("DIVF", "/", ins.ArithmeticOp.DIVIDE, True),
    ],
)
def test_arithmetic(word: str, sign: str, op: ins.ArithmeticOp, floating: bool) -> None:
    node = one(f"G08 {word} V0=V1{sign}#3")
    assert isinstance(node, ins.Arithmetic)
    assert (node.op, node.floating) == (op, floating)
    assert (node.dest.index, node.left, node.right.value) == (
        0,
        ins.Register(1, 8 + len(word), 10 + len(word)),
        3,
    )


def test_arithmetic_with_the_wrong_operator_is_p002() -> None:
    assert invalid("G08 ADD V0=V1-V2").code == "P002"


@pytest.mark.parametrize(
    ("text", "column", "replacement"),
    [
        ("G08 MOV V10=12", 12, "#12"),
        ("G08 IF V0>50 AJMP LABEL2", 10, "#50"),
        ("G08 ADD V0=V0+3", 14, "#3"),
        ("G08 SUBB V0=V0-3", 15, "#3"),
        ("G08 IF V0>=-5 AJMP X", 11, "#-5"),
    ],
)
def test_bare_number_where_an_immediate_is_required(text: str, column: int, replacement: str) -> None:
    bad = invalid(text)
    assert (bad.code, bad.start, bad.replacement) == ("P002", column, replacement)


def test_integer_instructions_refuse_fractions() -> None:
    assert invalid("G08 MOV V1=#1.5").code == "P002"
    assert invalid("G08 ADD V1=V2+#0.5").code == "P002"
    assert isinstance(one("G08 ADDF V1=V2+#0.5"), ins.Arithmetic)


# --- G09 -----------------------------------------------------------------------------------------


def test_g09_forms() -> None:
    assert one("G09 COPYRIGHT") == ins.Copyright(0, 13)
    text = one("G09 COM2=G00 J1=10 J2=10 J3=-90 J4=0 J5=0 J6=0")
    assert text == ins.SendText("G00 J1=10 J2=10 J3=-90 J4=0 J5=0 J6=0", 0, 46)
    assert one("G09 COM2=a = b  // note") == ins.SendText("a = b", 0, 14)
    for byte in ("10H", "12H", "13H", "14H", "15H", "18H"):
        assert one(f"G09 COM2 {byte}") == ins.SendByte(int(byte[:2], 16), 0, 12)
    assert invalid("G09 COM2 11H").code == "P002"
    assert invalid("G09 COM2=").code == "P002"
    assert one("G09 ENCRD 1,2") == ins.EncoderCommand("ENCRD 1,2", 0, 13)
    assert invalid("G09 FOO").code == "P001"


# --- combined lines ------------------------------------------------------------------------------


def test_motion_with_a_trailing_register_move() -> None:
    parsed = parse_line("G20 X=300 Y=200 Z=270 A=0 B=150 C=0 D=0 MOV V20=#1", 1).instructions
    assert [type(i) for i in parsed] == [ins.CartesianMove, ins.Move]
    assert parsed[1] == ins.Move(ins.Register(20, 44, 47), ins.Immediate(1, 48, 50), False, 40, 50)


def test_two_instructions_on_a_line() -> None:
    parsed = parse_line("G08 MOV V400=#2000 G06 t=V400", 1).instructions
    assert parsed == (
        ins.Move(ins.Register(400, 8, 12), ins.Immediate(2000, 13, 18), False, 0, 18),
        ins.Wait(ins.Register(400, 25, 29), 19, 29),
    )


def test_trailing_junk_after_an_instruction_is_p002() -> None:
    parsed = parse_line("G00 J1=0 foo", 1).instructions
    assert isinstance(parsed[0], ins.JointMove)
    assert isinstance(parsed[1], ins.Invalid) and parsed[1].code == "P002" and parsed[1].start == 9


# --- errors --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "code", "start"),
    [
        ("G05 X=1", "P001", 0),
        ("G08 FOO", "P001", 4),
        ("MOV V10=#1", "P001", 0),
        ("....", "P001", 0),
        ("G00 J1=abc", "P002", 7),
        ("G00 J1=", "P002", 7),
        ("G00", "P002", 3),
        ("G00 X=300", "P002", 4),
        ("G20 J1=0", "P002", 4),
        ("G00 J7=1", "P009", 4),
        ("G00 J0=1", "P009", 4),
        ("G08 AJMP", "P002", 8),
        ("G08 PRINT #1", "P002", 10),
    ],
)
def test_parse_errors(text: str, code: str, start: int) -> None:
    bad = invalid(text)
    assert (bad.code, bad.start) == (code, start)
    assert bad.message.en and bad.message.zh


def test_full_width_slips_parse_as_meant() -> None:
    parsed = parse_line("G08 LABEL1：", 4)
    assert parsed.instructions == (ins.Label("LABEL1", 4, 10),)
    assert [(t.text, t.value, t.start) for t in parsed.fullwidth] == [("：", ":", 10)]
    wide = parse_line("Ｇ００　Ｊ１＝１０", 1)
    assert wide.instructions == parse_line("G00 J1=10", 1).instructions


# --- whole programs ------------------------------------------------------------------------------


def test_program_header_is_stripped_and_line_numbers_count_it() -> None:
    program = parse_program("WR=T_5\r\npick\r\n20\r\nG08 MAIN:\r\nG00 J1=0\r\nG08 AJMP MAIN\r\n")
    assert program.header is not None
    assert (program.header.slot, program.header.name, program.header.stated_length) == ("T_5", "pick", 20)
    assert [line.number for line in program.lines] == [4, 5, 6]
    assert program.labels == {"MAIN": 4}
    assert program.body == "G08 MAIN:\r\nG00 J1=0\r\nG08 AJMP MAIN\r\n"
    assert program.line(5).text == "G00 J1=0"
    assert program.first_line == 4


def test_program_without_header() -> None:
    program = parse_program("G08 A:\nG08 B:\nG08 A:\n")
    assert program.header is None
    assert [line.number for line in program.lines] == [1, 2, 3]
    assert program.labels == {"A": 1, "B": 2}


@pytest.mark.parametrize("first", ["wr=ST", "FILE=T_120", "WR=oq", "WR=T_0 //run file"])
def test_header_forms(first: str) -> None:
    assert parse_program(f"{first}\nname\n9\nG08 END\n").header is not None


def test_an_incomplete_header_is_reported_on_line_1() -> None:
    program = parse_program("WR=T_5\nG00 J1=0\n")
    assert program.header is None
    bad = program.lines[0].instructions[0]
    assert isinstance(bad, ins.Invalid) and bad.code == "P001"
    assert parse_program("WR=T_121\nx\n9\n").header is None


@pytest.mark.parametrize("first", ["WR=T_05", "WR=T_121", "WR=T_", "FILE=X", "WR=ST,1", "WR=T_5,6"])
def test_a_first_line_naming_no_program_slot_opens_no_header(first: str) -> None:
    program = parse_program(f"{first}\nname\n9\nG08 END\n")
    assert program.header is None
    assert program.lines[0].number == 1


def test_a_header_slot_of_either_case_reads_in_upper_case() -> None:
    program = parse_program("file = t_7 //run file\nname // a comment\n 9 ;\nG08 END\n")
    assert program.header is not None
    assert (program.header.slot, program.header.name, program.header.stated_length) == ("T_7", "name", 9)


def test_an_absurdly_long_stated_length_reads_without_raising() -> None:
    digits = "9" * 5000  # more digits than int() converts
    program = parse_program(f"WR=T_5\nx\n{digits}\nG08 END\n")
    assert program.header is not None
    assert (program.header.length_start, program.header.length_end) == (0, len(digits))
    assert program.header.stated_length > len("G08 END\r\n")


def test_line_ends_cr_lf_lf_and_lone_cr_each_end_a_line() -> None:
    program = parse_program("G08 A:\r\nG08 B:\nG08 C:\rG08 D:")
    assert [line.text for line in program.lines] == ["G08 A:", "G08 B:", "G08 C:", "G08 D:"]
    assert parse_program("").lines == (parse_line("", 1),)


# --- the token-free reading of common lines agrees with the general one ----------------------------

_CODES = ("G00", "G01", "G20", "G21", "G22", "G23", "G40", "G41")
_JOINTS = ["J1", "J2", "J3", "J4", "J5", "J6"]
_CARTESIAN = ["X", "Y", "Z", "A", "B", "C", "D"]
_VALUE = st.one_of(
    st.decimals(min_value=-10000, max_value=10000, places=3, allow_nan=False).map(str),
    st.integers(min_value=-99999, max_value=99999).map(str),
    st.integers(min_value=0, max_value=9999).map(lambda n: f"V{n}"),
    st.sampled_from([".5", "-.25", "1.", "007", "V0012", "1" * 16, "-0"]),
)


@settings(max_examples=300, deadline=None)
@given(st.data(), st.sampled_from([" ", "  ", "\t"]), st.sampled_from(["", " ", " //c", "//注释"]))
def test_plain_motion_lines_read_alike_both_ways(data: st.DataObject, gap: str, tail: str) -> None:
    code = data.draw(st.sampled_from(_CODES))
    family = _JOINTS if code in ("G00", "G01") else _CARTESIAN
    axes = st.sampled_from(family) | st.sampled_from(_JOINTS + _CARTESIAN)  # now and then a wrong one
    targets = data.draw(
        st.lists(st.tuples(axes, st.sampled_from(["=", "'"]), _VALUE), min_size=1, max_size=8)
    )
    line = code + "".join(gap + axis + mark + value for axis, mark, value in targets) + tail
    # Lower case never takes the token-free way; the lexer normalises it to the same instructions.
    general = parse_line(line.lower(), 1)
    fast = parse_line(line, 1)
    assert _case_blind(fast.instructions) == _case_blind(general.instructions)
    assert fast.comment_start == general.comment_start


@pytest.mark.parametrize(
    "line",
    [
        "G00 J1=-12.345 J2=23.456 J3=-90.123 J4=10.000 J5=-45.678 J6=120.001",
        "G21 X=300 Y=V12 Z=500 A=0 B=180 C=0 D=0 //c",
        "G00 J2'4 J3'V10",
        "G08 LOOP:",
        "  // a comment",
        "",
    ],
)
def test_the_token_free_way_takes_the_common_lines(line: str) -> None:
    """Pins that the equivalence above is exercised: these lines do not go through the lexer."""
    from app.program.quick_read import quick_read

    assert quick_read(line) is not None


def _case_blind(nodes: tuple[ins.Instruction, ...]) -> list[object]:
    """Error messages quote the text as written; everything else must be equal."""
    return [(n.code, n.start, n.end, n.replacement) if isinstance(n, ins.Invalid) else n for n in nodes]


def test_reparse_after_an_edit_lends_unchanged_lines() -> None:
    before = parse_program("WR=T_1\nx\n30\nG08 A:\nG00 J1=0\nG08 AJMP A\n")
    after = parse_program("WR=T_1\nx\n30\nG08 A:\nG00 J1=5\nG00 J1=0\nG08 AJMP A\n", before)
    assert after == parse_program("WR=T_1\nx\n30\nG08 A:\nG00 J1=5\nG00 J1=0\nG08 AJMP A\n")
    assert after.lines[2].instructions is before.lines[1].instructions  # G00 J1=0, now one line lower
    assert after.labels == {"A": 4}
    # what stood on line 1 is not lent: there it may be the finding of an incomplete header
    broken = parse_program("WR=T_1\nG08 END\n")
    assert isinstance(parse_program("G08 END\nWR=T_1\n", broken).lines[1].instructions[0], ins.Invalid)
    assert parse_program("G08 END\nWR=T_1\n", broken) == parse_program("G08 END\nWR=T_1\n")
