"""Checking a parsed program: every P code of checks.md, each finding with its place, message and fix."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

from app.findings import Finding, Fix, Text, sort_findings
from app.program import instructions as ins
from app.program.codes import SEVERITY
from app.program.header import HEADER_LINES, FileHeader, body_length
from app.program.line_checks import LineFinding, line_findings, replace_text
from app.program.motion_check import MotionCheck
from app.program.parsed import ParsedLine, Program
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
    flow, referenced = _flow_findings(program)
    motion = MotionCheck(params, kinematics, referenced)
    visit = motion.visit
    joint_move = motion.joint_move
    joint = ins.JointMove
    moving = MotionCheck.KINDS
    # A line's own findings follow from its text and its instructions (shared between lines of the same
    # text by the parser; the first line's may differ: an incomplete header): each text is checked once
    # for the instructions it comes with.
    seen: dict[str, tuple[tuple[ins.Instruction, ...], tuple[LineFinding, ...]]] = {}

    def own(line: ParsedLine) -> None:
        known = seen.get(line.text)
        if known is None or known[0] is not line.instructions:
            known = seen[line.text] = (line.instructions, line_findings(line, encoding))
        for item in known[1]:
            findings.append(materialise(item, line.number))

    for line in program.lines:
        instructions = line.instructions
        if len(instructions) == 1 and type(instructions[0]) is joint and not line.fullwidth:
            # The commonest line: the motion check tells whether it can have findings of its own.
            if joint_move(line, instructions[0], findings):  # type: ignore[arg-type]
                own(line)
            continue
        if instructions or line.fullwidth:  # a blank or comment line has nothing to say
            own(line)
        for instruction in instructions:
            if type(instruction) in moving:
                visit(line, instruction, findings)
    findings += flow
    findings += _header_findings(program, encoding)
    return sort_findings(findings)


def materialise(item: LineFinding, number: int) -> Finding:
    """A line's finding placed on line `number`."""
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
    return flow_findings([(line.number, line.instructions) for line in program.lines], program.labels)


def flow_findings(
    lines: Iterable[tuple[int, tuple[ins.Instruction, ...]]], labels: Mapping[str, int]
) -> tuple[list[Finding], frozenset[str]]:
    """P006, P007, P008 and P018, and the names of the labels something jumps to or calls, from the
    lines' numbers and instructions. `labels` maps each label to the line of its first definition; of
    `lines` only those that branch, end, define a label or name an arc point count: the others may be
    left out."""
    out: list[Finding] = []
    last_end = 0
    arc_points: set[ins.Motion] = set()
    refs: list[tuple[int, ins.LabelRef, bool]] = []
    joint = ins.JointMove
    for number, instructions in lines:
        for instruction in instructions:
            kind = type(instruction)
            if kind is joint:
                continue  # the commonest, and nothing to do here
            if kind in _BRANCHING:
                refs += ((number, ref, calls) for ref, calls in _branches(instruction))
            elif kind is ins.End:
                last_end = number
            elif kind is ins.Label:
                first = labels.get(instruction.name)  # type: ignore[union-attr]
                if first is not None and first != number:
                    out.append(_duplicate_label(instruction, number, first))  # type: ignore[arg-type]
            elif kind is ins.ArcPoint:
                arc_points.add(instruction.motion)  # type: ignore[union-attr]
            elif kind is ins.RunArc:
                missing = [
                    m.value
                    for m in (ins.Motion.ARC_SECOND_POINT, ins.Motion.ARC_THIRD_POINT)
                    if m not in arc_points
                ]
                if missing:
                    out.append(_arc_without_points(instruction, number, missing))  # type: ignore[arg-type]
                arc_points = set()
    for number, ref, calls in refs:
        defined = labels.get(ref.name)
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


def _duplicate_label(label: ins.Label, number: int, first: int) -> Finding:
    return Finding(
        "P007",
        SEVERITY["P007"],
        number,
        label.start + 1,
        Text(
            f"label `{label.name}` is already defined on line {first}",
            f"标签 `{label.name}` 已在第 {first} 行定义",
        ),
    )


def _arc_without_points(arc: ins.RunArc, number: int, missing: list[str]) -> Finding:
    return Finding(
        "P018",
        SEVERITY["P018"],
        number,
        arc.start + 1,
        Text(
            "G06 DEGREE= runs an arc through the points of G22 and G23, but since the "
            f"last arc there was no {' and no '.join(missing)}",
            "G06 DEGREE= 经过 G22 与 G23 给出的点走圆弧，但自上一段圆弧以来没有 " + " 和 ".join(missing),
        ),
    )


def _header_findings(program: Program, encoding: str) -> list[Finding]:
    return header_findings(program.header, program.body, encoding)


def header_findings(header: FileHeader | None, body: str, encoding: str) -> list[Finding]:
    """P023: the length a header states against the body's."""
    if header is None:
        return []
    real = body_length(body, encoding)
    if real == header.stated_length:
        return []
    line = HEADER_LINES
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
