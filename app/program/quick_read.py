"""The commonest well-formed lines read without tokens: motion, labels, calls, waits, outputs, settings, data.

Most lines of a taught program have one of a few shapes; read by one regex each they cost a fraction of the
general way. Anything else, any doubt, goes the general way (lexer and grammar): a shape here only accepts
what the grammar reads without a finding, and the tests hold both ways to one result. The nodes are built
by `builder`, which skips the dataclasses' generated `__init__` (the parser builds its lines so too)."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import fields
from types import MappingProxyType
from typing import Any

from app.program import instructions as ins
from app.program.instructions import Axis, Instruction
from app.program.tokens import Token

Read = tuple[tuple[Instruction, ...], int | None, tuple[Token, ...]]
_NO_TOKENS: tuple[Token, ...] = ()  # these forms hold no full-width slip


def _setters(cls: type) -> list[Callable[[object, object], None]] | None:
    """The slot setters of a frozen, slotted dataclass in field order; None where storing into the slots
    would skip something its `__init__` does (a `__post_init__`) or the class has no slots of its own."""
    if hasattr(cls, "__post_init__") or "__slots__" not in vars(cls):
        return None
    return [getattr(cls, f.name).__set__ for f in fields(cls)]


def builder(cls: type) -> Callable[..., Any]:
    """A constructor of the frozen, slotted dataclass `cls` taking its fields in order, as `cls(...)` does
    but without the generated `__init__`: that sets each field through `object.__setattr__` and costs
    twice as much as storing into the slots directly. A class with a `__post_init__` gets its own
    constructor, so nothing its `__init__` checks is skipped."""
    setters = _setters(cls)
    if setters is None:
        return cls
    return _slot_storer(cls, setters)


def _slot_storer(cls: type, setters: list[Callable[[object, object], None]]) -> Callable[..., Any]:
    """`build(v0, v1, …)`: a new `cls` with each value stored by its setter, one statement a setter (a
    loop over them costs more than twice as much). Written as source and compiled, as the dataclasses
    module makes the `__init__` it generates, so that one text serves every count of fields."""
    count = range(len(setters))
    stores = "".join(f"        s{k}(o, v{k})\n" for k in count)
    source = (
        f"def make(new, cls, {', '.join(f's{k}' for k in count)}):\n"
        f"    def build({', '.join(f'v{k}' for k in count)}):\n"
        "        o = new(cls)\n"
        f"{stores}"
        "        return o\n"
        "    return build\n"
    )
    namespace: dict[str, Any] = {}
    exec(source, namespace)
    return namespace["make"](object.__new__, cls, *setters)  # type: ignore[no-any-return]


def _plain_target_builder() -> Callable[[Axis, int | float, int, int, int], ins.AxisTarget]:
    """`AxisTarget(axis, False, Number(value, value_start, end), start, end)` in one call, built as
    `builder` builds: the two nodes of every taught target."""
    number_setters, target_setters = _setters(ins.Number), _setters(ins.AxisTarget)
    if number_setters is None or target_setters is None:
        return lambda axis, value, value_start, start, end: ins.AxisTarget(
            axis, False, ins.Number(value, value_start, end), start, end
        )
    new = object.__new__
    number_cls, target_cls = ins.Number, ins.AxisTarget
    n_value, n_start, n_end = number_setters
    t_axis, t_relative, t_value, t_start, t_end = target_setters

    def build(axis: Axis, value: int | float, value_start: int, start: int, end: int) -> ins.AxisTarget:
        number = new(number_cls)
        n_value(number, value)
        n_start(number, value_start)
        n_end(number, end)
        target = new(target_cls)
        t_axis(target, axis)
        t_relative(target, False)
        t_value(target, number)
        t_start(target, start)
        t_end(target, end)
        return target  # type: ignore[no-any-return]

    return build


_plain_target = _plain_target_builder()
_number = builder(ins.Number)
_register = builder(ins.Register)
_immediate = builder(ins.Immediate)
_target = builder(ins.AxisTarget)
_joint_move = builder(ins.JointMove)
_cartesian_move = builder(ins.CartesianMove)
_arc_point = builder(ins.ArcPoint)
_port = builder(ins.Port)
_wait_input = builder(ins.WaitInput)
_set_output = builder(ins.SetOutput)
_wait = builder(ins.Wait)
_setting = builder(ins.Setting)
_label = builder(ins.Label)
_label_ref = builder(ins.LabelRef)
_call = builder(ins.Call)
_jump = builder(ins.Jump)
_move = builder(ins.Move)
_arithmetic = builder(ins.Arithmetic)
_condition = builder(ins.Condition)
_branch = builder(ins.Branch)
_if_then = builder(ins.IfThen)

# Digits as the lexer reads a number (a bound on their count keeps every int an int, as there).
_DIGITS = r"(?:[0-9]{1,15}(?:\.[0-9]{1,15})?|\.[0-9]{1,15})"
_NUMBER = rf"-?{_DIGITS}"
_IMMEDIATE = rf"\#[+-]?{_DIGITS}"
_REG = r"V[0-9]{1,15}"
_BARE_VALUE = rf"{_NUMBER}|{_IMMEDIATE}|{_REG}"  # what `T=` and G07 settings take
_DATA_VALUE = rf"{_IMMEDIATE}|{_REG}"  # what MOV, ADD … and IF take
_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_TAIL = r"[ \t]*(//.*)?"  # the last group of every shape: the comment
_FLAGS = re.ASCII | re.DOTALL

# Motion as the teach pendant writes it: every axis in order, single blanks, numbers (D optional);
# its joint points always with decimals. Groups: the code, each value, the comment. The number is the
# lexer's (any length, as there).
_LEX_NUMBER = r"-?[0-9]*\.?[0-9]+"
_MAX_INT_CHARS = 18  # the lexer's: a longer digit string reads as a float
_TAUGHT_JOINTS = re.compile(
    r"(G0[01])" + "".join(rf" J{j}=(-?[0-9]*\.[0-9]+)" for j in range(1, 7)) + _TAIL, _FLAGS
)
_TAUGHT_POSE = re.compile(
    r"(G2[0-3]|G4[01])" + "".join(rf" {a}=({_LEX_NUMBER})" for a in "XYZABC") + rf"(?: D=({_LEX_NUMBER}))?"
    + _TAIL,
    _FLAGS,
)  # fmt: skip
# Motion with its targets in the order of the axes, each at most once: one match gives every target;
# groups per axis: blanks, mark, value.
_JOINT_LINE = re.compile(
    r"([ \t]*)(G0[01])" + "".join(rf"(?:([ \t]+)J{j}([='])({_NUMBER}|{_REG}))?" for j in range(1, 7)) + _TAIL,
    _FLAGS,
)
_CARTESIAN_LINE = re.compile(
    r"([ \t]*)(G2[0-3]|G4[01])"
    + "".join(rf"(?:([ \t]+){a}([='])({_NUMBER}|{_REG}))?" for a in "XYZABCD")
    + _TAIL,
    _FLAGS,
)
# Any other order (or a repeated axis, which the checker reports): one match per target.
_MOTION = re.compile(
    r"[ \t]*(G(?:0[01]|2[0-3]|4[01]))"
    rf"((?:[ \t]+(?:J[1-6]|[XYZABCD])[='](?:{_NUMBER}|{_REG}))+){_TAIL}",
    _FLAGS,
)
_TARGET = re.compile(rf"(J[1-6]|[XYZABCD])([='])(?:({_NUMBER})|V([0-9]+))", re.ASCII)
_AXES = MappingProxyType({a.value: (a, a.joint is not None) for a in Axis})
_JOINT_ORDER = tuple((a, len(a.value) + 1) for a in ins.JOINT_AXES)
_CARTESIAN_ORDER = tuple((a, len(a.value) + 1) for a in ins.CARTESIAN_AXES)
_JOINT_MOTIONS = MappingProxyType({"G00": ins.Motion.JOINT_PTP, "G01": ins.Motion.JOINT_LINE})
_CARTESIAN_MOTIONS = MappingProxyType(
    {m.value: m for m in ins.Motion if m.value in ("G20", "G21", "G40", "G41")}
)
_ARC_MOTIONS = MappingProxyType({"G22": ins.Motion.ARC_SECOND_POINT, "G23": ins.Motion.ARC_THIRD_POINT})
_JOINT_SIX = ins.JOINT_AXES
_POSE_SIX, _D = ins.CARTESIAN_AXES[:6], ins.CARTESIAN_AXES[6]

_BLANK = re.compile(r"[ \t]*(//.*)?", re.DOTALL)
_LABEL = re.compile(rf"[ \t]*G08[ \t]+({_NAME}):[ \t]*", re.ASCII)
_G08_WORD = re.compile(rf"[ \t]*G08[ \t]+({_NAME})", re.ASCII)
_BRANCH_LINE = re.compile(rf"([ \t]*)G08[ \t]+(ACALL|AJMP)[ \t]+({_NAME}){_TAIL}", _FLAGS)
_BARE_LINE = re.compile(rf"([ \t]*)G08[ \t]+(END|STO|EXIT){_TAIL}", _FLAGS)
_MOVE_LINE = re.compile(rf"([ \t]*)G08[ \t]+MOV(F?)[ \t]+({_REG})[ \t]*=[ \t]*({_DATA_VALUE}){_TAIL}", _FLAGS)
_ARITHMETIC_LINE = re.compile(
    rf"([ \t]*)G08[ \t]+(ADD|SUBB|MUL|DIV)(F?)[ \t]+({_REG})[ \t]*=[ \t]*({_DATA_VALUE})"
    rf"[ \t]*([-+*/])[ \t]*({_DATA_VALUE}){_TAIL}",
    _FLAGS,
)
_IF_LINE = re.compile(
    rf"([ \t]*)G08[ \t]+IF(F?)[ \t]+({_DATA_VALUE})[ \t]*(>=|<=|==|!=|>|<)[ \t]*({_DATA_VALUE})"
    rf"[ \t]+(ACALL|AJMP)[ \t]+({_NAME}){_TAIL}",
    _FLAGS,
)
_PORT_LINE = re.compile(rf"([ \t]*)G06[ \t]+([IO])=(P([0-9]{{1,15}})\.([01])){_TAIL}", _FLAGS)
_WAIT_LINE = re.compile(rf"([ \t]*)G06[ \t]+T=({_BARE_VALUE}){_TAIL}", _FLAGS)
_SETTING_LINE = re.compile(rf"([ \t]*)G07[ \t]+([A-Z]+)=({_BARE_VALUE}){_TAIL}", _FLAGS)

_ARITHMETIC = MappingProxyType(
    {"ADD": ins.ArithmeticOp.ADD, "SUBB": ins.ArithmeticOp.SUBTRACT,
     "MUL": ins.ArithmeticOp.MULTIPLY, "DIV": ins.ArithmeticOp.DIVIDE}
)  # fmt: skip
_COMPARISONS = MappingProxyType({c.value: c for c in ins.Comparison})
_BRANCH_KINDS = MappingProxyType({k.value: k for k in ins.BranchKind})
_SETTINGS = MappingProxyType({s.value: s for s in ins.SettingName if s.value.isupper()})
_DATA_WORDS = frozenset({"MOV", "MOVF", "ADD", "ADDF", "SUBB", "SUBBF", "MUL", "MULF", "DIV", "DIVF"})


def quick_read(text: str) -> Read | None:
    """The instructions, comment column and FULLWIDTH tokens (none) of a line of one of the commonest
    forms, as `read_by_tokens` gives them; else None."""
    read = _BY_CODE.get(text[:3])
    if read is None:
        blank = _BLANK.fullmatch(text)
        if blank is not None:
            return (), blank.start(1) if blank.group(1) is not None else None, _NO_TOKENS
        read = _BY_CODE.get(text.lstrip(" \t")[:3])
        if read is None:
            return None
    return read(text)


def _comment(m: re.Match[str]) -> int | None:
    """The column of the comment, the last group of every shape."""
    start = m.start(m.re.groups)
    return start if start >= 0 else None


def _value(text: str, start: int, end: int) -> ins.Number | ins.Immediate | ins.Register:
    """A number, an immediate or a register, as the grammar reads the text the shapes allow."""
    head = text[0]
    if head == "V":
        return _register(int(text[1:]), start, end)  # type: ignore[no-any-return]
    if head == "#":
        digits = text[1:]
        return _immediate(float(digits) if "." in digits else int(digits), start, end)  # type: ignore[no-any-return]
    return _number(float(text) if "." in text else int(text), start, end)  # type: ignore[no-any-return]


def _whole(value: ins.Number | ins.Immediate | ins.Register) -> bool:
    """Whether an operand suits an integer instruction (the grammar rejects `#1.5` there)."""
    return type(value) is not ins.Immediate or float(value.value).is_integer()  # type: ignore[union-attr]


# --- motion --------------------------------------------------------------------------------------


def _read_joints(text: str) -> Read | None:
    m = _TAUGHT_JOINTS.fullmatch(text)
    if m is not None:
        # A taught joint point, the commonest line of all: `␣Jn=` is four characters, each value has a
        # decimal point.
        code, v1, v2, v3, v4, v5, v6, comment = m.groups()
        targets = _six_targets(_JOINT_SIX, 3, float, v1, v2, v3, v4, v5, v6)
        move = _joint_move(_JOINT_MOTIONS[code], targets, 0, targets[5].end)
        return (move,), None if comment is None else m.start(8), _NO_TOKENS
    m = _JOINT_LINE.fullmatch(text)
    if m is not None:
        return _ordered(m, _JOINT_ORDER, _joint_move, _JOINT_MOTIONS)
    return _read_motion(text)


def _read_cartesian(text: str) -> Read | None:
    m = _TAUGHT_POSE.fullmatch(text)
    if m is not None:
        # A taught Cartesian point: `␣X=` is three characters, D is optional.
        code, vx, vy, vz, va, vb, vc, vd, comment = m.groups()
        value = _lexed_number
        targets = _six_targets(_POSE_SIX, 2, value, vx, vy, vz, va, vb, vc)
        end = targets[5].end
        if vd is not None:
            s7 = end + 1
            end = s7 + 2 + len(vd)
            targets += (_plain_target(_D, value(vd), s7 + 2, s7, end),)
        if code in _ARC_MOTIONS:
            node = _arc_point(_ARC_MOTIONS[code], targets, 0, end)
        else:
            node = _cartesian_move(_CARTESIAN_MOTIONS[code], targets, 0, end)
        return (node,), None if comment is None else m.start(9), _NO_TOKENS
    m = _CARTESIAN_LINE.fullmatch(text)
    if m is None:
        return _read_motion(text)
    if m.group(2) in _ARC_MOTIONS:
        return _ordered(m, _CARTESIAN_ORDER, _arc_point, _ARC_MOTIONS)
    return _ordered(m, _CARTESIAN_ORDER, _cartesian_move, _CARTESIAN_MOTIONS)


def _six_targets(
    axes: tuple[Axis, ...], key: int, read: Callable[[str], int | float],
    v1: str, v2: str, v3: str, v4: str, v5: str, v6: str,
) -> tuple[ins.AxisTarget, ...]:  # fmt: skip
    """The plain targets of six `axes` after a three-character code, one blank before each, `key`
    characters of axis and `=` before each value; written out for the six (a loop costs a fifth more)."""
    a1, a2, a3, a4, a5, a6 = axes
    plain = _plain_target
    s1 = 4
    e1 = s1 + key + len(v1)
    s2 = e1 + 1
    e2 = s2 + key + len(v2)
    s3 = e2 + 1
    e3 = s3 + key + len(v3)
    s4 = e3 + 1
    e4 = s4 + key + len(v4)
    s5 = e4 + 1
    e5 = s5 + key + len(v5)
    s6 = e5 + 1
    e6 = s6 + key + len(v6)
    return (
        plain(a1, read(v1), s1 + key, s1, e1),
        plain(a2, read(v2), s2 + key, s2, e2),
        plain(a3, read(v3), s3 + key, s3, e3),
        plain(a4, read(v4), s4 + key, s4, e4),
        plain(a5, read(v5), s5 + key, s5, e5),
        plain(a6, read(v6), s6 + key, s6, e6),
    )


def _lexed_number(text: str) -> int | float:
    """The value of a number as the lexer reads it: an int without a decimal point (and not too long)."""
    return float(text) if "." in text or len(text) > _MAX_INT_CHARS else int(text)


def _ordered(
    m: re.Match[str],
    order: tuple[tuple[Axis, int], ...],
    node: Callable[..., Instruction],
    motions: MappingProxyType[str, ins.Motion],
) -> Read | None:
    groups = m.groups()
    lead = groups[0]
    pos = len(lead) + 3
    targets = []
    append = targets.append
    number, register, target = _number, _register, _target
    index = 2
    for axis, width in order:
        blanks = groups[index]
        if blanks is not None:
            value = groups[index + 2]
            start = pos + len(blanks)
            value_start = start + width
            pos = value_start + len(value)
            if value[0] == "V":
                operand = register(int(value[1:]), value_start, pos)
            else:
                operand = number(float(value) if "." in value else int(value), value_start, pos)
            append(target(axis, groups[index + 1] == "'", operand, start, pos))
        index += 3
    if not targets:
        return None  # the grammar reports a motion without a target
    return (node(motions[groups[1]], tuple(targets), len(lead), pos),), _comment(m), _NO_TOKENS


def _read_motion(text: str) -> Read | None:
    m = _MOTION.fullmatch(text)
    if m is None:
        return None
    code = m.group(1)
    joints = code in _JOINT_MOTIONS
    targets = []
    for t in _TARGET.finditer(text, m.start(2), m.end(2)):
        name, mark, number, register = t.groups()
        axis, is_joint = _AXES[name]
        if is_joint is not joints:
            return None
        start, end = t.span()
        if number is not None:
            value = _number(float(number) if "." in number else int(number), start + len(name) + 1, end)
        else:
            value = _register(int(register), start + len(name) + 1, end)
        targets.append(_target(axis, mark == "'", value, start, end))
    found = tuple(targets)
    node: Instruction
    if joints:
        node = _joint_move(_JOINT_MOTIONS[code], found, m.start(1), end)
    elif code in _CARTESIAN_MOTIONS:
        node = _cartesian_move(_CARTESIAN_MOTIONS[code], found, m.start(1), end)
    else:
        node = _arc_point(_ARC_MOTIONS[code], found, m.start(1), end)
    return (node,), m.start(3) if m.group(3) is not None else None, _NO_TOKENS


# --- G06 and G07 ---------------------------------------------------------------------------------


def _read_g06(text: str) -> Read | None:
    m = _PORT_LINE.fullmatch(text)
    if m is not None:
        lead, key, _, number, level, _ = m.groups()
        port = _port(int(number), int(level), *m.span(3))
        node = (_wait_input if key == "I" else _set_output)(port, len(lead), port.end)
        return (node,), _comment(m), _NO_TOKENS
    m = _WAIT_LINE.fullmatch(text)
    if m is not None:
        value = _value(m.group(2), *m.span(2))
        return (_wait(value, len(m.group(1)), value.end),), _comment(m), _NO_TOKENS
    return None


def _read_g07(text: str) -> Read | None:
    m = _SETTING_LINE.fullmatch(text)
    if m is None:
        return None
    lead, word, text_value, _ = m.groups()
    name = _SETTINGS.get(word)
    if name is None:
        return None
    value = _value(text_value, *m.span(3))
    return (_setting(name, value, len(lead), value.end),), _comment(m), _NO_TOKENS


# --- G08 -----------------------------------------------------------------------------------------


def _read_g08(text: str) -> Read | None:
    word = _G08_WORD.match(text)
    if word is None:
        return None
    shape = _G08_SHAPES.get(word.group(1))
    if shape is not None:
        read = shape(text)
        if read is not None:
            return read
    label = _LABEL.fullmatch(text)
    if label is not None:
        return (_label(label.group(1), *label.span(1)),), None, _NO_TOKENS
    return None


def _read_branch(text: str) -> Read | None:
    m = _BRANCH_LINE.fullmatch(text)
    if m is None:
        return None
    lead, word, name, _ = m.groups()
    target = _label_ref(name, *m.span(3))
    return ((_call if word == "ACALL" else _jump)(target, len(lead), target.end),), _comment(m), _NO_TOKENS


def _read_bare(text: str) -> Read | None:
    m = _BARE_LINE.fullmatch(text)
    if m is None:
        return None
    kind = {"END": ins.End, "STO": ins.Pause, "EXIT": ins.Exit}[m.group(2)]
    return (kind(len(m.group(1)), m.end(2)),), _comment(m), _NO_TOKENS


def _read_move(text: str) -> Read | None:
    m = _MOVE_LINE.fullmatch(text)
    if m is None:
        return None
    lead, f, dest_text, source_text, _ = m.groups()
    floating = f == "F"
    dest = _register(int(dest_text[1:]), *m.span(3))
    source = _value(source_text, *m.span(4))
    if not floating and not _whole(source):
        return None
    return (_move(dest, source, floating, len(lead), source.end),), _comment(m), _NO_TOKENS


def _read_arithmetic(text: str) -> Read | None:
    m = _ARITHMETIC_LINE.fullmatch(text)
    if m is None:
        return None
    lead, word, f, dest_text, left_text, sign, right_text, _ = m.groups()
    op = _ARITHMETIC[word]
    if sign != op.value:
        return None
    floating = f == "F"
    dest = _register(int(dest_text[1:]), *m.span(4))
    left = _value(left_text, *m.span(5))
    right = _value(right_text, *m.span(7))
    if not floating and not (_whole(left) and _whole(right)):
        return None
    return (_arithmetic(op, dest, left, right, floating, len(lead), right.end),), _comment(m), _NO_TOKENS


def _read_if(text: str) -> Read | None:
    m = _IF_LINE.fullmatch(text)
    if m is None:
        return None
    lead, f, left_text, comparison, right_text, word, name, _ = m.groups()
    floating = f == "F"
    left = _value(left_text, *m.span(3))
    right = _value(right_text, *m.span(5))
    if not floating and not (_whole(left) and _whole(right)):
        return None
    condition = _condition(left, _COMPARISONS[comparison], right, floating, left.start, right.end)
    target = _label_ref(name, *m.span(7))
    then = _branch(_BRANCH_KINDS[word], target, m.start(6), target.end)
    return (_if_then(condition, then, len(lead), then.end),), _comment(m), _NO_TOKENS


_G08_SHAPES: MappingProxyType[str, Callable[[str], Read | None]] = MappingProxyType(
    {"ACALL": _read_branch, "AJMP": _read_branch, "END": _read_bare, "STO": _read_bare, "EXIT": _read_bare}
    | dict.fromkeys(("MOV", "MOVF"), _read_move)
    | dict.fromkeys(_DATA_WORDS - {"MOV", "MOVF"}, _read_arithmetic)
    | {"IF": _read_if, "IFF": _read_if}
)
_BY_CODE: MappingProxyType[str, Callable[[str], Read | None]] = MappingProxyType(
    dict.fromkeys(("G00", "G01"), _read_joints)
    | dict.fromkeys(("G20", "G21", "G22", "G23", "G40", "G41"), _read_cartesian)
    | {"G06": _read_g06, "G07": _read_g07, "G08": _read_g08}
)
