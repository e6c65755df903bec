"""Checking a parsed program: every P code of checks.md, each finding with its place, message and fix."""

from __future__ import annotations

from collections.abc import Iterator

from app.findings import Finding, Fix, Text, sort_findings
from app.program import instructions as ins
from app.program.codes import SEVERITY
from app.program.header import body_length
from app.program.line_checks import LineFinding, line_findings, replace_text
from app.program.motion_check import MotionCheck
from app.program.parsed import Program
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.model import RobotParameters


def check(
    program: Program,
    params: RobotParameters | None = None,
    kinematics: Kinematics | None = None,
    encoding: str = "gbk",
) -> list[Finding]:
    """All findings of a program, sorted by line and column. With `params`, joint targets are held to
    its soft limits (P010) and Cartesian targets to what the arm reaches (P017) through `kinematics`, made
    from `params` where not given. `encoding` is the one an upload uses, for the header length (P023)."""
    if kinematics is None and params is not None:
        kinematics = make_kinematics(params)
    findings: list[Finding] = []
    # A line's own findings follow from its text and its instructions (shared between lines of the same
    # text by the parser; the first line's may differ: an incomplete header): each pair is checked once.
    seen: dict[tuple[str, int], tuple[LineFinding, ...]] = {}
    for line in program.lines:
        key = (line.text, id(line.instructions))
        local = seen.get(key)
        if local is None:
            local = seen[key] = line_findings(line, encoding)
        for item in local:
            findings.append(_materialise(item, line.number))
    flow, referenced = _flow_findings(program)
    findings += flow
    motion = MotionCheck(params, kinematics, referenced)
    visit = motion.visit
    for line in program.lines:
        for instruction in line.instructions:
            visit(line, instruction, findings)
    findings += _header_findings(program, encoding)
    return sort_findings(findings)


def _materialise(item: LineFinding, number: int) -> Finding:
    fix = None
    if item.repair is not None:
        r = item.repair
        fix = Fix(number, r.start + 1, r.end + 1, r.replacement, r.description)
    return Finding(item.code, SEVERITY[item.code], number, item.start + 1, item.message, fix)


# --- what needs the whole file -------------------------------------------------------------------


_BRANCHING = frozenset({ins.Call, ins.Jump, ins.IfThen, ins.IfElse})


def _branches(instruction: ins.Instruction) -> Iterator[tuple[ins.LabelRef, bool]]:
    """The labels an instruction names, with whether it calls (ACALL) them."""
    kind = type(instruction)
    if kind is ins.Call:
        yield instruction.target, True  # type: ignore[union-attr]
    elif kind is ins.Jump:
        yield instruction.target, False  # type: ignore[union-attr]
    elif kind is ins.IfThen:
        then = instruction.then  # type: ignore[union-attr]
        yield then.target, then.kind is ins.BranchKind.CALL
    elif kind is ins.IfElse:
        for branch in (instruction.then, instruction.otherwise):  # type: ignore[union-attr]
            yield branch.target, branch.kind is ins.BranchKind.CALL


def _flow_findings(program: Program) -> tuple[list[Finding], frozenset[str]]:
    """P006, P007, P008 and P018, and the names of the labels something jumps to or calls."""
    out: list[Finding] = []
    last_end = 0
    arc_points: set[ins.Motion] = set()
    refs: list[tuple[int, ins.LabelRef, bool]] = []
    for line, instruction in program.instructions():
        kind = type(instruction)
        if kind in _BRANCHING:
            refs += ((line.number, ref, calls) for ref, calls in _branches(instruction))
        elif kind is ins.End:
            last_end = line.number
        elif kind is ins.Label:
            first = program.labels.get(instruction.name)  # type: ignore[union-attr]
            if first is not None and first != line.number:
                out.append(
                    Finding(
                        "P007",
                        SEVERITY["P007"],
                        line.number,
                        instruction.start + 1,
                        Text(
                            f"label `{instruction.name}` is already defined on line {first}",  # type: ignore[union-attr]
                            f"标签 `{instruction.name}` 已在第 {first} 行定义",  # type: ignore[union-attr]
                        ),
                    )
                )
        elif kind is ins.ArcPoint:
            arc_points.add(instruction.motion)  # type: ignore[union-attr]
        elif kind is ins.RunArc:
            missing = [
                m.value
                for m in (ins.Motion.ARC_SECOND_POINT, ins.Motion.ARC_THIRD_POINT)
                if m not in arc_points
            ]
            if missing:
                out.append(
                    Finding(
                        "P018",
                        SEVERITY["P018"],
                        line.number,
                        instruction.start + 1,
                        Text(
                            "G06 DEGREE= runs an arc through the points of G22 and G23, but since the "
                            f"last arc there was no {' and no '.join(missing)}",
                            "G06 DEGREE= 经过 G22 与 G23 给出的点走圆弧，但自上一段圆弧以来没有 "
                            + " 和 ".join(missing),
                        ),
                    )
                )
            arc_points = set()
    for number, ref, calls in refs:
        defined = program.labels.get(ref.name)
        if defined is None:
            out.append(
                Finding(
                    "P006",
                    SEVERITY["P006"],
                    number,
                    ref.start + 1,
                    Text(
                        f"label `{ref.name}` is not defined in this file",
                        f"本文件中没有定义标签 `{ref.name}`",
                    ),
                )
            )
        elif calls and last_end <= defined:
            out.append(
                Finding(
                    "P008",
                    SEVERITY["P008"],
                    number,
                    ref.start + 1,
                    Text(
                        f"ACALL `{ref.name}` never returns: no `G08 END` after its label (line {defined})",
                        f"ACALL `{ref.name}` 无法返回：标签（第 {defined} 行）之后没有 `G08 END`",
                    ),
                )
            )
    return out, frozenset(ref.name for _, ref, _ in refs)


def _header_findings(program: Program, encoding: str) -> list[Finding]:
    header = program.header
    if header is None:
        return []
    real = body_length(program.body, encoding)
    if real == header.stated_length:
        return []
    line = program.first_line - 1
    text = str(real)
    return [
        Finding(
            "P023",
            SEVERITY["P023"],
            line,
            header.length_start + 1,
            Text(
                f"the header states a length of {header.stated_length} bytes, the body has {real} "
                f"(CR LF line ends, {encoding.upper()}); saving or uploading writes the real length",
                f"文件头给出的长度为 {header.stated_length} 字节，而正文为 {real} 字节"
                f"（CR LF 换行，{encoding.upper()}）；保存或下载时会写入实际长度",
            ),
            Fix(line, header.length_start + 1, header.length_end + 1, text, replace_text(text)),
        )
    ]
