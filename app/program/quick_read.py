"""The commonest well-formed lines read without tokens: plain motion lines, labels, blank and comment lines.

Most lines of a taught program are motion lines; read by one regex they cost a third of the general way.
Anything else, any doubt, goes the general way (lexer and grammar); the tests hold both to one result."""

from __future__ import annotations

import re
from types import MappingProxyType

from app.program import instructions as ins
from app.program.instructions import Axis, Instruction

_DIGITS = r"(?:[0-9]{1,15}(?:\.[0-9]{1,15})?|\.[0-9]{1,15})"
_MOTION = re.compile(
    r"[ \t]*(G(?:0[01]|2[0-3]|4[01]))"
    rf"((?:[ \t]+(?:J[1-6]|[XYZABCD])[='](?:-?{_DIGITS}|V[0-9]{{1,4}}))+)[ \t]*(//.*)?",
    re.ASCII | re.DOTALL,
)
_TARGET = re.compile(rf"(J[1-6]|[XYZABCD])([='])(?:(-?{_DIGITS})|V([0-9]+))", re.ASCII)
_AXES = MappingProxyType({a.value: (a, a.joint is not None) for a in Axis})
_LABEL = re.compile(r"[ \t]*G08[ \t]+([A-Za-z_][A-Za-z0-9_]*):[ \t]*", re.ASCII)
_BLANK = re.compile(r"[ \t]*(//.*)?", re.DOTALL)
_JOINT_MOTIONS = MappingProxyType({"G00": ins.Motion.JOINT_PTP, "G01": ins.Motion.JOINT_LINE})
_CARTESIAN_MOTIONS = MappingProxyType(
    {m.value: m for m in ins.Motion if m.value in ("G20", "G21", "G40", "G41")}
)
_ARC_MOTIONS = MappingProxyType({"G22": ins.Motion.ARC_SECOND_POINT, "G23": ins.Motion.ARC_THIRD_POINT})


def quick_read(text: str) -> tuple[tuple[Instruction, ...], int | None] | None:
    """The instructions and comment column of a line of one of the commonest forms, else None."""
    blank = _BLANK.fullmatch(text)
    if blank is not None:
        return (), blank.start(1) if blank.group(1) is not None else None
    label = _LABEL.fullmatch(text)
    if label is not None:
        return (ins.Label(label.group(1), label.start(1), label.end(1)),), None
    m = _MOTION.fullmatch(text)
    if m is None:
        return None
    code = m.group(1)
    joints = code in _JOINT_MOTIONS
    targets = []
    number_node, register_node, target_node = ins.Number, ins.Register, ins.AxisTarget
    for t in _TARGET.finditer(text, m.start(2), m.end(2)):
        name, mark, number, register = t.groups()
        axis, is_joint = _AXES[name]
        if is_joint is not joints:
            return None
        start, end = t.span()
        if number is not None:
            value = number_node(float(number) if "." in number else int(number), start + len(name) + 1, end)
        else:
            value = register_node(int(register), start + len(name) + 1, end)
        targets.append(target_node(axis, mark == "'", value, start, end))
    found = tuple(targets)
    node: Instruction
    if joints:
        node = ins.JointMove(_JOINT_MOTIONS[code], found, m.start(1), end)
    elif code in _CARTESIAN_MOTIONS:
        node = ins.CartesianMove(_CARTESIAN_MOTIONS[code], found, m.start(1), end)
    else:
        node = ins.ArcPoint(_ARC_MOTIONS[code], found, m.start(1), end)
    return (node,), m.start(3) if m.group(3) is not None else None
