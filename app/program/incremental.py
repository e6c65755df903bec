"""Checking a program again after an edit: only the lines that changed, and the lines their effect reaches.

`IncrementalCheck.update(text)` gives what `checker.check(parse_program(text), …)` gives, at a fraction of
its cost where an edit touched a few lines: each line's reading and its own findings are kept by its
text; the motion check (joint angles followed in file order) is resumed from the state before the first
changed line and stopped where its state meets the one it had there before the edit; the file-wide label
pass runs over the few lines that branch, end or define a label or an arc point."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace
from itertools import compress
from types import MappingProxyType

from app.findings import Finding, sort_findings
from app.program import instructions as ins
from app.program.checker import flow_findings, header_findings, materialise
from app.program.header import HEADER_LINES, FileHeader, looks_like_header_start, parse_header
from app.program.line_checks import LineFinding, line_findings
from app.program.motion_check import MotionCheck, MotionState
from app.program.parsed import ParsedLine, Program
from app.program.parser import _incomplete_header, _read, split_lines
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.model import RobotParameters

_Read = tuple[tuple[ins.Instruction, ...], int | None, tuple]
_LINE_SPLIT = re.compile(r"\r\n|\r|\n")
# What the label pass looks at (checker.flow_findings); a line with none of these is left out of it.
_FLOW_KINDS = frozenset(
    {ins.Call, ins.Jump, ins.IfThen, ins.IfElse, ins.End, ins.Label, ins.ArcPoint, ins.RunArc}
)
_NONE: tuple[Finding, ...] = ()
_CHUNK = 256  # lines compared at once (in C) looking for the first and the last that changed
# The label pass's findings, the labels something names, and the (number, instructions) it looked at.
_FlowResult = tuple[list[Finding], frozenset[str], list[tuple[int, tuple[ins.Instruction, ...]]]]
_PRUNE_SLACK = 2000  # texts seen but no longer in the file kept before the caches are pruned


class IncrementalCheck:
    """The findings of one file as it is edited, for one set of parameters and one encoding. Not
    thread-safe: one thread at a time may use it (it may be handed from one to another)."""

    def __init__(
        self,
        params: RobotParameters | None = None,
        kinematics: Kinematics | None = None,
        encoding: str = "gbk",
    ) -> None:
        if kinematics is None and params is not None:
            kinematics = make_kinematics(params)
        self._params = params
        self._kinematics = kinematics
        self._encoding = encoding
        self._reachable: dict[tuple[float, ...], bool] = {}  # the reach of poses, kept from check to check
        self._reads: dict[str, _Read] = {}
        self._own: dict[str, tuple[LineFinding, ...]] = {}
        # The body's lines (after a header) and, line by line, what is known of each.
        self._first = 0  # the number of header lines: body line i is line first + 1 + i
        self._header: FileHeader | None = None
        self._body = ""
        self._texts: list[str] = []
        self._line_reads: list[_Read] = []
        self._flow: list[bool] = []  # the line counts in the label pass
        self._states: list[MotionState] = []  # the motion check's state before the line
        self._out: list[list[Finding] | tuple[Finding, ...]] = []  # the line's findings, in check's order
        self._referenced: frozenset[str] = frozenset()
        self._flow_result: _FlowResult | None = None
        # By the latest update: the lines read again, and the lines the motion check followed again.
        self.lines_read = 0
        self.lines_followed = 0

    def made_for(self, params: RobotParameters | None, encoding: str) -> bool:
        """Whether it checks against these parameters (the very object) and this encoding."""
        return params is self._params and encoding == self._encoding

    def update(self, text: str) -> tuple[Finding, ...]:
        """The findings of `text`, a version of the file (any edit of the previous one, or a new text)."""
        lines = split_lines(text)
        header = parse_header(lines[:HEADER_LINES])
        first = HEADER_LINES if header is not None else 0
        if first != self._first:  # every line's number moves: nothing kept holds
            self._first = first
            self._texts, self._line_reads, self._flow, self._states, self._out = [], [], [], [], []
            self._flow_result = None
        self._header = header
        body = text
        if header is not None:
            for _ in range(HEADER_LINES):
                m = _LINE_SPLIT.search(body)
                body = body[m.end() :] if m is not None else ""
        self._body = body
        body_lines = lines[first:] if first else lines
        old = self._texts
        n_old, n_new = len(old), len(body_lines)
        p, s = _unchanged_ends(old, body_lines)
        if p == 0 and first == 0:  # a line moved to or from line 1, which reads apart (a header's start)
            s = max(0, min(s, n_old - 1, n_new - 1))
        changed = range(p, n_new - s)
        reads = [self._read_line(i, body_lines[i]) for i in changed]
        kinds = _FLOW_KINDS
        self._texts[p : n_old - s] = body_lines[p : n_new - s]
        self._line_reads[p : n_old - s] = reads
        flows = [any(type(x) in kinds for x in read[0]) for read in reads]
        # The label pass again only where a line it looks at changed, or moved.
        again = n_new != n_old or any(flows) or any(self._flow[p : n_old - s]) or self._flow_result is None
        self._flow[p : n_old - s] = flows
        if again:
            self._flow_result = self._flow_pass()
        flow, referenced, flow_lines = self._flow_result
        self._follow(p, n_new - s, n_new - n_old, referenced, flow_lines)
        self._referenced = referenced
        self.lines_read = len(changed)
        if len(self._reads) > 2 * n_new + _PRUNE_SLACK:
            self._prune()
        return self._assemble(flow)

    def program(self) -> Callable[[], Program]:
        """A maker of the parse of the text of the latest update (built when called, from a copy)."""
        texts, reads = list(self._texts), list(self._line_reads)
        header, body, first = self._header, self._body, self._first
        return lambda: _program(texts, reads, header, body, first)

    # --- steps of an update ---------------------------------------------------------------------

    def _read_line(self, index: int, text: str) -> _Read:
        if index == 0 and self._first == 0 and looks_like_header_start(text):
            read = _read(text)  # line 1 reads as an incomplete header, whatever it holds
            return (_incomplete_header(text),), read[1], read[2]
        read = self._reads.get(text)
        if read is None:
            read = self._reads[text] = _read(text)
        return read

    def _flow_pass(self) -> _FlowResult:
        """The label pass over the lines that count in it, with the labels something names."""
        first = self._first + 1
        reads = self._line_reads
        lines = [(first + i, reads[i][0]) for i in compress(range(len(reads)), self._flow)]
        labels: dict[str, int] = {}
        label = ins.Label
        for number, instructions in lines:  # an incomplete header's line 1 holds no label: its read says so
            for instruction in instructions:
                if type(instruction) is label:
                    labels.setdefault(instruction.name, number)  # type: ignore[union-attr]
        flow, referenced = flow_findings(lines, MappingProxyType(labels))
        return flow, referenced, lines

    def _follow(
        self,
        start: int,
        changed_end: int,
        delta: int,
        referenced: frozenset[str],
        flow_lines: list[tuple[int, tuple[ins.Instruction, ...]]],
    ) -> None:
        """Run the motion check again from `start` (the first changed line, or an earlier label now
        jumped to or no longer) past the changed lines, until its state is what it was there before."""
        must_pass = changed_end
        renamed = referenced ^ self._referenced
        if renamed:
            for number, instructions in flow_lines:
                if any(type(x) is ins.Label and x.name in renamed for x in instructions):  # type: ignore[union-attr]
                    index = number - self._first - 1
                    start = min(start, index)
                    must_pass = max(must_pass, index + 1)
        check = MotionCheck(self._params, self._kinematics, referenced, self._reachable)
        old_states = self._states  # one more than the old lines: the last is the state after them
        if old_states:
            check.resume(old_states[start])
        n_new = len(self._texts)
        states: list[MotionState] = []
        outs: list[list[Finding] | tuple[Finding, ...]] = []
        j = start
        while True:
            state = check.state()
            if j >= must_pass and 0 <= j - delta < len(old_states) and state == old_states[j - delta]:
                break  # from here on every line is as it was, and so is what the check knows
            states.append(state)
            if j == n_new:
                j += 1
                break
            outs.append(self._line_findings(j, check))
            j += 1
        self._states[start : j - delta] = states
        lines_end = min(j, n_new)
        self._out[start : lines_end - delta] = outs
        self.lines_followed = lines_end - start

    def _line_findings(self, index: int, check: MotionCheck) -> list[Finding] | tuple[Finding, ...]:
        """One line's findings, in the order `checker.check` makes them."""
        text = self._texts[index]
        instructions, comment, fullwidth = self._line_reads[index]
        line = ParsedLine(self._first + 1 + index, text, instructions, comment, fullwidth)
        out: list[Finding] = []
        if len(instructions) == 1 and type(instructions[0]) is ins.JointMove and not fullwidth:
            if check.joint_move(line, instructions[0], out):  # type: ignore[arg-type]
                self._own_findings(line, out)
            return out or _NONE
        if instructions or fullwidth:
            self._own_findings(line, out)
        moving = MotionCheck.KINDS
        for instruction in instructions:
            if type(instruction) in moving:
                check.visit(line, instruction, out)
        return out or _NONE

    def _own_findings(self, line: ParsedLine, out: list[Finding]) -> None:
        if line.number == 1:  # its instructions may not be its text's (an incomplete header)
            own = line_findings(line, self._encoding)
        else:
            own = self._own.get(line.text)  # type: ignore[assignment]
            if own is None:
                own = self._own[line.text] = line_findings(line, self._encoding)
        out += (materialise(item, line.number) for item in own)

    def _assemble(self, flow: list[Finding]) -> tuple[Finding, ...]:
        findings: list[Finding] = []
        outs = self._out
        first = self._first + 1
        for i in list(compress(range(len(outs)), outs)):
            out = outs[i]
            number = first + i
            if out[0].line != number:  # a line that moved with lines added or removed above it
                out = outs[i] = [_renumbered(f, number) for f in out]
            findings += out
        findings += flow
        findings += header_findings(self._header, self._body, self._encoding)
        return tuple(sort_findings(findings))

    def _prune(self) -> None:
        """Forget the texts no longer in the file (each keystroke leaves one behind)."""
        keep = set(self._texts)
        self._reads = {t: r for t, r in self._reads.items() if t in keep}
        self._own = {t: f for t, f in self._own.items() if t in keep}


def _unchanged_ends(old: list[str], new: list[str]) -> tuple[int, int]:
    """How many lines at the start, and then at the end, are the same in both."""
    limit = min(len(old), len(new))
    p = 0
    while p < limit:  # a chunk at a time, compared in C, then line by line within the one that differs
        end = min(p + _CHUNK, limit)
        if old[p:end] == new[p:end]:
            p = end
            continue
        while old[p] == new[p]:
            p += 1
        break
    n_old, n_new = len(old), len(new)
    s = 0
    room = limit - p
    while s < room:
        size = min(_CHUNK, room - s)
        if old[n_old - s - size : n_old - s] == new[n_new - s - size : n_new - s]:
            s += size
            continue
        while old[n_old - 1 - s] == new[n_new - 1 - s]:
            s += 1
        break
    return p, s


def _renumbered(finding: Finding, number: int) -> Finding:
    fix = finding.fix
    return replace(finding, line=number, fix=None if fix is None else replace(fix, line=number))


def _program(
    texts: list[str], reads: list[_Read], header: FileHeader | None, body: str, first: int
) -> Program:
    lines = tuple(ParsedLine(first + 1 + i, t, *r) for i, (t, r) in enumerate(zip(texts, reads, strict=True)))
    labels: dict[str, int] = {}
    for line in lines:
        for instruction in line.instructions:
            if type(instruction) is ins.Label:
                labels.setdefault(instruction.name, line.number)  # type: ignore[union-attr]
    return Program(lines, header, body, MappingProxyType(labels))
