"""The grammar of motion: the targets of G00 G01 G20 … G23 G40 G41, and the memory words of G30."""

from __future__ import annotations

from types import MappingProxyType

from app.program import instructions as ins
from app.program.grammar_operands import (
    ASSIGN,
    AXIS,
    COMMA,
    KEYWORD,
    RELATIVE,
    TokenCursor,
    malformed,
    shown,
    unknown,
)
from app.program.instructions import Axis, Instruction
from app.program.tokens import Token

_AXES = MappingProxyType({a.value: a for a in Axis})
_JOINT_SET = frozenset(ins.JOINT_AXES)
_CARTESIAN_SET = frozenset(ins.CARTESIAN_AXES)
_JOINT_MOTIONS = MappingProxyType({"G00": ins.Motion.JOINT_PTP, "G01": ins.Motion.JOINT_LINE})
_CARTESIAN_MOTIONS = MappingProxyType(
    {m.value: m for m in ins.Motion if m.value in ("G20", "G21", "G40", "G41")}
)
_ARC_MOTIONS = MappingProxyType({"G22": ins.Motion.ARC_SECOND_POINT, "G23": ins.Motion.ARC_THIRD_POINT})
MOTION_CODES = frozenset(_JOINT_MOTIONS.keys() | _CARTESIAN_MOTIONS.keys() | _ARC_MOTIONS.keys())


class MotionGrammar(TokenCursor):
    """Moves and G30 over the cursor of one line."""

    def move(self, g: Token) -> Instruction:
        """A G00 … G41 of MOTION_CODES and its targets."""
        code = g.value
        if code in _JOINT_MOTIONS:
            targets = self.targets(g, _JOINT_SET)
            return ins.JointMove(_JOINT_MOTIONS[code], targets, g.start, targets[-1].end)
        targets = self.targets(g, _CARTESIAN_SET)
        if code in _CARTESIAN_MOTIONS:
            return ins.CartesianMove(_CARTESIAN_MOTIONS[code], targets, g.start, targets[-1].end)
        return ins.ArcPoint(_ARC_MOTIONS[code], targets, g.start, targets[-1].end)

    def targets(self, g: Token, allowed: frozenset[Axis], memory: bool = False) -> tuple[ins.AxisTarget, ...]:
        found: list[ins.AxisTarget] = []
        while self.i < self.n:
            token = self.toks[self.i]
            if token.kind is COMMA and found:
                self.i += 1
                continue
            if token.kind is not AXIS:
                break
            axis = _AXES.get(str(token.value))
            if axis is None and str(token.value).startswith("J") and str(token.value)[1:].isdigit():
                self.joint_number(token)
            if axis is None or axis not in allowed:
                if allowed is _JOINT_SET:
                    en, zh = "joints J1–J6", "关节 J1–J6"
                elif memory:
                    en, zh = "joints J1–J6 and X Y Z A B C D", "关节 J1–J6 与 X Y Z A B C D"
                else:
                    en, zh = "X Y Z A B C D", "X Y Z A B C D"
                raise malformed(
                    f"`{token.text}` is not a target of {g.value}: it takes {en}",
                    f"`{token.text}` 不是 {g.value} 的目标：应为 {zh}",
                    token,
                )
            self.i += 1
            mark = self.peek()
            if mark is None or mark.kind not in (ASSIGN, RELATIVE) or (memory and mark.kind is RELATIVE):
                raise malformed(
                    f"`{token.text}` needs `=` (or `'` for a relative move) and a value",
                    f"`{token.text}` 后面需要 `=`（相对运动用 `'`）和数值",
                    mark or self.end_token(),
                )
            self.i += 1
            value = self.memory_word(mark) if memory else self.value(mark)
            found.append(ins.AxisTarget(axis, mark.kind is RELATIVE, value, token.start, value.end))
        if not found:
            token = self.peek() or self.end_token()
            example = "J1=0" if allowed is _JOINT_SET else "X=300"
            raise malformed(
                f"{g.value} needs at least one target such as `{example}`",
                f"{g.value} 至少需要一个目标，如 `{example}`",
                token,
            )
        return tuple(found)

    # --- G30 -------------------------------------------------------------------------------------
    def g30(self, g: Token) -> Instruction:
        token = self.operation("G30 needs one of EQ01 … EQ05", "G30 后面需要 EQ01 … EQ05 之一")
        if token.kind is not KEYWORD or not str(token.value).startswith("EQ"):
            raise unknown(
                f"`{shown(token)}` is not a G30 operation: EQ01 … EQ05",
                f"`{shown(token)}` 不是 G30 操作：应为 EQ01 … EQ05",
                token,
            )
        self.i += 1
        eq = token.value
        if eq == "EQ01":
            targets = self.targets(token, _JOINT_SET | _CARTESIAN_SET, memory=True)
            return ins.MemoryRead(targets, g.start, targets[-1].end)
        if eq == "EQ02":
            address = self.memory_word(token)
            assign = self.expect_assign(self.toks[self.i - 1])
            value = self.value(assign)
            return ins.MemoryWrite(address, value, g.start, value.end)  # type: ignore[arg-type]
        if eq == "EQ03":
            ask = self.expect(KEYWORD, token, "`{}` needs `ASK=Un`", "`{}` 后面需要 `ASK=Un`")
            if ask.value != "ASK":
                raise malformed(f"`{token.text}` needs `ASK=Un`", f"`{token.text}` 后面需要 `ASK=Un`", ask)
            address = self.memory_word(self.expect_assign(ask))
            return ins.MemoryQuery(address, g.start, address.end)
        if eq == "EQ04":
            register = self.register(token)
            address = self.memory_word(self.expect_assign(self.toks[self.i - 1]))
            return ins.MemoryToRegister(register, address, g.start, address.end)
        if eq == "EQ05":
            address = self.memory_word(token)
            register = self.register(self.expect_assign(self.toks[self.i - 1]))
            return ins.RegisterToMemory(address, register, g.start, register.end)
        raise unknown(
            f"`{token.text}` is not a G30 operation: EQ01 … EQ05",
            f"`{token.text}` 不是 G30 操作：应为 EQ01 … EQ05",
            token,
        )
