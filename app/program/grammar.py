"""The grammar of one line: recursive descent over its tokens into typed instructions or Invalid nodes.

The line and its dispatch on the instruction code; each group's grammar has a module of its own: motion
and G30 (grammar_motion), G06 G07 G09 (grammar_control), G08 (grammar_flow), over the token cursor and
operands of grammar_operands."""

from __future__ import annotations

from app.program import instructions as ins
from app.program.grammar_control import ControlGrammar
from app.program.grammar_flow import DATA_KEYWORDS, FlowGrammar
from app.program.grammar_motion import MOTION_CODES, MotionGrammar
from app.program.grammar_operands import INSTRUCTION, KEYWORD, Rejected, malformed, shown, unknown
from app.program.instructions import Instruction
from app.program.tokens import Token

__all__ = ["DATA_KEYWORDS", "LineGrammar", "read_tokens"]

_UNDEFINED = frozenset({"G02", "G03", "G04"})


class LineGrammar(MotionGrammar, ControlGrammar, FlowGrammar):
    """Recursive descent over the significant tokens of one line."""

    def parse(self) -> list[Instruction]:
        out: list[Instruction] = []
        while self.i < self.n:
            token = self.toks[self.i]
            starts_data = bool(out) and token.kind is KEYWORD and token.value in DATA_KEYWORDS
            if token.kind is not INSTRUCTION and not starts_data:
                if out:
                    out.append(
                        malformed(
                            f"unexpected `{shown(token)}`: an instruction ends before it",
                            f"多余的 `{shown(token)}`：前面的指令已结束",
                            token,
                        ).node
                    )
                else:
                    out.append(
                        unknown(
                            f"a line starts with an instruction (G00 … G41), not `{shown(token)}`",
                            f"行首应为指令（G00 … G41），而不是 `{shown(token)}`",
                            token,
                        ).node
                    )
                self.skip_to_instruction()
                continue
            try:
                node = self.data(self.take()) if starts_data else self.instruction(self.take())
            except Rejected as rejected:
                out.append(rejected.node)
                self.skip_to_instruction()
                continue
            out.append(node)
            if isinstance(node, ins.Label) and self.i < self.n:
                after = self.toks[self.i]
                out.append(
                    malformed(
                        f"nothing may follow a label on its line: `{shown(after)}`",
                        f"标签所在行不能再有其他内容：`{shown(after)}`",
                        after,
                    ).node
                )
                break
        return out

    def skip_to_instruction(self) -> None:
        while self.i < self.n and self.toks[self.i].kind is not INSTRUCTION:
            self.i += 1

    def instruction(self, g: Token) -> Instruction:
        code = g.value
        if code in MOTION_CODES:
            return self.move(g)
        if code == "G06":
            return self.g06(g)
        if code == "G07":
            return self.g07(g)
        if code == "G08":
            return self.g08(g)
        if code == "G09":
            return self.g09(g)
        if code == "G30":
            return self.g30(g)
        if code in _UNDEFINED:
            end = g.end
            while self.i < self.n and self.toks[self.i].kind is not INSTRUCTION:
                end = self.take().end
            return ins.UndefinedInstruction(str(code), g.start, end)
        raise unknown(f"unknown instruction `{shown(g)}`", f"未知指令 `{shown(g)}`", g)


def read_tokens(tokens: list[Token], text: str) -> tuple[Instruction, ...]:
    """The instructions of a line from its tokens (comment left out); `text` is the line they came from."""
    return tuple(LineGrammar(tokens, text).parse())
