"""Which line of a program an echoed line (RCM=1) is: the run monitor's guess, made without Qt.

The controller echoes each line trimmed and without its comment just before it runs, and never says its
number; the same text may stand on several lines (`G08 END`, `G06 T=100`). So an echo is matched against
the program's executable lines in the order the flow makes likely: the line after the current one (after a
`G08 END`, the line after the call it returns from; after the last line, the first, as run mode starts
its file again), then the targets of the current line's jumps and calls, then the current line itself (a
pause with `0` runs the interrupted line again, echoed again), then the whole file from the current line
on. An echo that matches nothing (a line of another file after FLTAB, or no program line at all) leaves
the current line as it was."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from enum import Enum, auto

from app.program import instructions as ins
from app.program.interpreter import CALL_DEPTH_MAX, line_echo
from app.program.parser import parse_program


def echo_key(text: str) -> str:
    """What two echoes of one line have in common: case and runs of blanks do not count (a controller
    that upper-cases or squeezes what it echoes still matches)."""
    return " ".join(text.split()).casefold()


class _Step(Enum):
    """How the flow reached a candidate line from the current one."""

    NEXT = auto()
    RESTART = auto()  # after the last line: run mode starts its file again
    RETURN = auto()  # after G08 END, back to the line after the call
    CALL = auto()
    JUMP = auto()
    AGAIN = auto()
    SEARCH = auto()


@dataclass(frozen=True, slots=True)
class _Line:
    number: int  # 1-based in the text given
    key: str
    jumps: tuple[int, ...]  # line numbers of AJMP targets
    calls: tuple[int, ...]  # line numbers of ACALL targets
    ends_call: bool  # G08 END: returns to the line after the call


class RunFollower:
    """Feed it the echoes in the order they arrive (`follow`); `line` is the executing line (None before the
    first match). Built for one text: a new text needs a new follower."""

    def __init__(self, text: str) -> None:
        program = parse_program(text)
        lines: list[_Line] = []
        for parsed in program.lines:
            if not parsed.instructions:
                continue  # blank and comment lines are not echoed
            jumps: list[int] = []
            calls: list[int] = []
            for instruction in parsed.instructions:
                for kind, name in _branches(instruction):
                    target = program.labels.get(name)
                    if target is not None:
                        (calls if kind is ins.BranchKind.CALL else jumps).append(target)
            ends = any(isinstance(i, ins.End) for i in parsed.instructions)
            lines.append(_Line(parsed.number, echo_key(line_echo(parsed)), tuple(jumps), tuple(calls), ends))
        self._lines = lines
        self._index = {line.number: k for k, line in enumerate(lines)}
        self._current: int | None = None  # index into _lines
        self._returns: list[int] = []  # indexes of the lines calls return to, innermost last

    @property
    def line(self) -> int | None:
        return None if self._current is None else self._lines[self._current].number

    @property
    def lines(self) -> tuple[int, ...]:
        """The numbers of the lines that can be echoed (those with an instruction)."""
        return tuple(line.number for line in self._lines)

    def reset(self) -> None:
        """A new run starts: no current line, no call outstanding."""
        self._current = None
        self._returns.clear()

    def follow(self, echo: str) -> int | None:
        """The line `echo` is (it becomes the current line), or None where no line matches (unchanged)."""
        key = echo_key(echo)
        if not key or not self._lines:
            return None
        for index, how in self._candidates():
            if self._lines[index].key == key:
                self._moved(index, how)
                return self._lines[index].number
        return None

    # --- the guesses ------------------------------------------------------------------------------
    def _candidates(self) -> Iterator[tuple[int, _Step]]:
        count = len(self._lines)
        current = self._current
        if current is None:
            yield from ((k, _Step.SEARCH) for k in range(count))
            return
        line = self._lines[current]
        if line.ends_call and self._returns:
            yield self._returns[-1], _Step.RETURN
        following = current + 1
        yield (following, _Step.NEXT) if following < count else (0, _Step.RESTART)
        yield from ((self._index[n], _Step.CALL) for n in line.calls if n in self._index)
        yield from ((self._index[n], _Step.JUMP) for n in line.jumps if n in self._index)
        yield current, _Step.AGAIN
        yield from (((current + 1 + k) % count, _Step.SEARCH) for k in range(count))

    def _moved(self, index: int, how: _Step) -> None:
        current = self._current
        if how is _Step.RETURN:
            self._returns.pop()
        elif how is _Step.RESTART:
            self._returns.clear()
        elif how is _Step.CALL and current is not None:
            self._returns.append(current + 1 if current + 1 < len(self._lines) else 0)
            del self._returns[:-CALL_DEPTH_MAX]  # the controller calls no deeper
        self._current = index


def _branches(instruction: ins.Instruction) -> list[tuple[ins.BranchKind, str]]:
    match instruction:
        case ins.Call(target=target):
            return [(ins.BranchKind.CALL, target.name)]
        case ins.Jump(target=target):
            return [(ins.BranchKind.JUMP, target.name)]
        case ins.IfThen(then=then):
            return [(then.kind, then.target.name)]
        case ins.IfElse(then=then, otherwise=otherwise):
            return [(then.kind, then.target.name), (otherwise.kind, otherwise.target.name)]
    return []
