"""The shortcuts of a lint give what the general way gives: the token-free reading of the commonest lines
(or it steps aside), nodes built without `__init__`, lines split by `str.splitlines`, the cycle collector
left as found, the motion check handed only what it acts on."""

from __future__ import annotations

import dataclasses
import gc
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.findings import Finding
from app.program import instructions as ins
from app.program.checker import check
from app.program.motion_check import MotionCheck
from app.program.parsed import ParsedLine
from app.program.parser import parse_line, parse_program, read_by_tokens, split_lines
from app.program.quick_read import builder, quick_read
from app.robot.params.document import vendor_parameters

_BLANK = st.sampled_from([" ", "  ", "\t", " \t"])
_TAIL = st.sampled_from(["", " ", "\t", " //c", "//x", "  // 注释 G00 J1=5"])
_GOOD_NUMBER = st.one_of(
    st.decimals(min_value=-10000, max_value=10000, places=3, allow_nan=False).map(str),
    st.integers(min_value=-99999, max_value=99999).map(str),
    st.sampled_from([".5", "-.25", "007", "-0", "1" * 16, "1" * 19, "-" + "9" * 18]),
)
_NUMBER = _GOOD_NUMBER | st.sampled_from(["1.", "5.5.5", "1e5", "+5", "--5", "-", "."])
_GOOD_REGISTER = st.integers(min_value=0, max_value=600).map(lambda n: f"V{n}") | st.just("V0012")
_REGISTER = _GOOD_REGISTER | st.sampled_from(["V" + "9" * 16, "v3", "V", "V1x"])
_GOOD_IMMEDIATE = (
    st.integers(-999, 999).map(lambda n: f"#{n}")
    | _GOOD_NUMBER.map(lambda n: "#" + n)
    | st.sampled_from(["#+3", "#-0.5", "#1.0", "#1.5", "#.5"])
)
_IMMEDIATE = _GOOD_IMMEDIATE | st.sampled_from(["#", "# 5", "#5a", "#1."])
_GOOD_VALUE = st.one_of(_GOOD_NUMBER, _GOOD_REGISTER, _GOOD_IMMEDIATE)
_VALUE = st.one_of(_NUMBER, _REGISTER, _IMMEDIATE)
_NAME = st.sampled_from(
    ["ST1", "MAIN", "ALARM", "_x9", "END", "P1", "P1.1", "V10", "9A", "标签", "S:", "A B"]
)


def _same_both_ways(line: str) -> bool:
    """Asserts agreement where the token-free way reads the line; whether it did."""
    fast = quick_read(line)
    if fast is None:
        return False
    assert fast == read_by_tokens(line), line
    return True


def _pick(data: st.DataObject, good: bool, well: st.SearchStrategy[str], odd: st.SearchStrategy[str]) -> str:
    """Mostly the well-formed choice on a well-formed line, anything on another."""
    return data.draw(well if good else well | odd)


@settings(max_examples=250, deadline=None)
@given(st.data(), _BLANK, _TAIL)
def test_motion_lines_read_alike_both_ways(data: st.DataObject, gap: str, tail: str) -> None:
    code = data.draw(st.sampled_from(["G00", "G01", "G20", "G21", "G22", "G23", "G40", "G41"]))
    family = ins.JOINT_AXES if code in ("G00", "G01") else ins.CARTESIAN_AXES
    shape = data.draw(st.sampled_from(["taught", "in order", "any"]))
    lead = data.draw(st.sampled_from(["", " ", "\t"]))
    if shape == "taught":  # every axis in order, one blank, numbers: as the teach pendant writes
        axes = [a.value for a in family][: data.draw(st.sampled_from([6, 7]))]
        targets = [(a, "=", data.draw(_GOOD_NUMBER)) for a in axes]
        gap, lead = " ", ""
    else:
        names = st.sampled_from([a.value for a in family])
        if shape == "in order":
            axes = [a.value for a in family if data.draw(st.booleans())]
        else:
            axes = data.draw(st.lists(names | st.sampled_from([a.value for a in ins.Axis]), max_size=8))
        good = data.draw(st.booleans())
        value = st.one_of(_GOOD_NUMBER, _GOOD_REGISTER)
        targets = [
            (
                a,
                _pick(data, good, st.sampled_from(["=", "'"]), st.just("==")),
                _pick(data, good, value, _VALUE),
            )
            for a in axes
        ]
    line = lead + code + "".join(gap + a + mark + v for a, mark, v in targets) + tail
    _same_both_ways(line)


@settings(max_examples=300, deadline=None)
@given(st.data(), _BLANK, _TAIL)
def test_g08_lines_read_alike_both_ways(data: st.DataObject, gap: str, tail: str) -> None:
    good = data.draw(st.booleans())
    maybe_gap = data.draw(st.sampled_from(["", " "]))
    data_value = st.one_of(_GOOD_IMMEDIATE, _GOOD_REGISTER)
    value = _pick(data, good, data_value, _VALUE)
    other = _pick(data, good, data_value, _VALUE)
    name = _pick(data, good, st.sampled_from(["ST1", "MAIN", "_x9", "END", "P1", "V10"]), _NAME)
    register = _pick(data, good, _GOOD_REGISTER, _REGISTER)
    shape = data.draw(st.integers(min_value=0, max_value=5))
    if shape == 0:
        word = _pick(data, good, st.sampled_from(["ACALL", "AJMP"]), st.sampled_from(["acall", "CALL"]))
        rest = f"{word}{gap}{name}"
    elif shape == 1:
        rest = _pick(data, good, st.sampled_from(["END", "STO", "EXIT"]), st.sampled_from(["END:", "ENDS"]))
    elif shape == 2:
        word = _pick(data, good, st.sampled_from(["MOV", "MOVF"]), st.just("MOVE"))
        rest = f"{word}{gap}{register}{maybe_gap}={maybe_gap}{value}"
    elif shape == 3:
        ops = {"ADD": "+", "SUBB": "-", "MUL": "*", "DIV": "/"}
        word = data.draw(st.sampled_from(sorted(ops)))
        op = _pick(data, good, st.just(ops[word]), st.sampled_from(["+", "-", "*", "/", "//", "+-"]))
        word += data.draw(st.sampled_from(["", "F"]))
        rest = f"{word}{gap}{register}{maybe_gap}={maybe_gap}{value}{maybe_gap}{op}{maybe_gap}{other}"
    elif shape == 4:
        word = _pick(data, good, st.sampled_from(["IF", "IFF"]), st.just("IF_ELSE"))
        op = _pick(
            data,
            good,
            st.sampled_from([">=", "<=", "==", "!=", ">", "<"]),
            st.sampled_from(["=>", "<>", "="]),
        )
        branch = _pick(data, good, st.sampled_from(["ACALL", "AJMP"]), st.just("ACALL:"))
        rest = f"{word}{gap}{value}{maybe_gap}{op}{maybe_gap}{other}{gap}{branch}{gap}{name}"
    else:
        rest = name + ":"
    _same_both_ways(data.draw(st.sampled_from(["", " "])) + "G08" + gap + rest + tail)


@settings(max_examples=300, deadline=None)
@given(st.data(), _BLANK, _TAIL)
def test_g06_and_g07_lines_read_alike_both_ways(data: st.DataObject, gap: str, tail: str) -> None:
    good = data.draw(st.booleans())
    bare_value = st.one_of(_GOOD_NUMBER, _GOOD_REGISTER, _GOOD_IMMEDIATE)
    if data.draw(st.booleans()):
        key = _pick(data, good, st.sampled_from(["T", "I", "O"]), st.sampled_from(["t", "X"]))
        level = _pick(data, good, st.sampled_from(["0", "1"]), st.just("2"))
        port = f"P{data.draw(st.integers(min_value=0, max_value=40))}.{level}"
        odd = st.one_of(_VALUE, st.sampled_from(["P1", "p1.1", "P1.1x"]))
        value = _pick(data, good, st.just(port) if key in "IO" else bare_value, odd)
        line = f"G06{gap}{key}={value}"
    else:
        names = st.sampled_from([s.value for s in ins.SettingName])
        name = _pick(data, good, names, st.sampled_from(["VPX", "vp", "MARKPOS"]))
        line = f"G07{gap}{name}={_pick(data, good, bare_value, _VALUE)}"
    _same_both_ways(line + tail)


@pytest.mark.parametrize(
    "line",
    [
        "G00 J1=114.957 J2=-55.950 J3=-87.787 J4=-85.258 J5=-6.881 J6=-177.169",
        "G21 X=326.378 Y=57.762 Z=285.083 A=-5.25 B=159.888 C=-43.382 D=0",
        "G20 X=300 Y=V12 Z=500 A=0 B=180 C=0 //c",
        "G00 J2'-4 J3'2",
        "G00 J3=1 J1=2",
        "G08 ACALL ST1",
        "G08 AJMP MAIN",
        "G08 END",
        "G08 ADD V0=V0+#1",
        "G08 MOV V0=#0",
        "G08 IF V12>=#36 ACALL ALARM",
        "G06 O=P14.1",
        "G06 I=P7.1",
        "G06 T=500",
        "G07 VP=30",
        "G08 ST1:",
    ],
)
def test_the_shapes_of_a_taught_program_take_the_token_free_way(line: str) -> None:
    """Pins that the agreement above is exercised: these lines do not go through the lexer."""
    assert _same_both_ways(line)


@pytest.mark.parametrize(
    "line",
    ["G08 ADD V0=V0-#1", "G08 MOV V1=#1.5", "G06 O=P1.2", "G08 ST1: //c", "G08 IF V1=#2 AJMP A", "G00 J1=1."],
)
def test_lines_with_findings_take_the_general_way(line: str) -> None:
    assert quick_read(line) is None
    assert check(parse_program(line)) != []


_CLASSES = [
    c
    for c in vars(ins).values()
    if isinstance(c, type) and dataclasses.is_dataclass(c) and c.__module__ == ins.__name__
]


@pytest.mark.parametrize("cls", [*_CLASSES, ParsedLine], ids=lambda c: c.__name__)
def test_a_built_node_equals_the_constructed_one(cls: type) -> None:
    values = [object() for _ in dataclasses.fields(cls)]
    built = builder(cls)(*values)
    assert type(built) is cls
    assert built == cls(*values)
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(built, dataclasses.fields(cls)[0].name, 0)


def test_a_class_that_checks_its_fields_keeps_its_constructor() -> None:
    @dataclasses.dataclass(frozen=True, slots=True)
    class Checked:
        a: int
        b: int
        c: int

        def __post_init__(self) -> None:
            raise ValueError

    assert builder(Checked) is Checked


@settings(max_examples=300, deadline=None)
@given(
    st.text(st.sampled_from(list("ab \t\r\n\v\f\x1c\x1d\x1e\x85\u2028\u2029")) | st.characters(), max_size=30)
)
def test_lines_split_where_an_editor_splits_them(text: str) -> None:
    expected = re.split(r"\r\n|\r|\n", text)
    if len(expected) > 1 and expected[-1] == "":
        expected.pop()
    assert split_lines(text) == expected


def test_a_parse_leaves_the_cycle_collector_as_it_found_it() -> None:
    text = "G08 A:\nG00 J1=0.5 J2=1.5 J3=2.5 J4=3.5 J5=4.5 J6=5.5\nG08 AJMP A\n"
    assert gc.isenabled()
    expected = parse_program(text)
    assert gc.isenabled() and gc.get_freeze_count() == 0
    gc.disable()
    try:
        assert parse_program(text) == expected
        assert not gc.isenabled()
    finally:
        gc.enable()
    gc.freeze()  # what a caller froze stays frozen
    try:
        frozen = gc.get_freeze_count()
        assert parse_program(text) == expected
        assert gc.get_freeze_count() == frozen and gc.isenabled()
    finally:
        gc.unfreeze()


@pytest.mark.parametrize(
    "cls",
    [c for c in _CLASSES if c not in MotionCheck.KINDS and c.__name__ != "AxisTarget"],
    ids=lambda c: c.__name__,
)
def test_the_motion_check_skips_only_what_it_ignores(cls: type) -> None:
    """The checker hands the motion check only MotionCheck.KINDS: any other node leaves what it knows."""
    params = vendor_parameters()
    line = parse_line("", 1)
    limit = params.limits[0].positive
    near, step = (
        parse_line(f"G00 J1={limit - 1}", 1).instructions[0],
        parse_line("G00 J1'2", 3).instructions[0],
    )
    motion = MotionCheck(params, None, frozenset())
    out: list[Finding] = []
    motion.visit(line, near, out)
    motion.visit(line, cls(*(object() for _ in dataclasses.fields(cls))), out)
    motion.visit(line, step, out)
    assert [f.code for f in out] == ["P010"]
