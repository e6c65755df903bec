"""The grammar of G08, the program's flow and data: labels, calls and jumps, conditions, MOV … SQRTF."""

from __future__ import annotations

from types import MappingProxyType

from app.findings import Text
from app.program import instructions as ins
from app.program.grammar_operands import (
    ASSIGN,
    COLON,
    COMPARE,
    KEYWORD,
    LABEL_DEF,
    LABEL_REF,
    OPERATOR,
    QUESTION,
    Rejected,
    TokenCursor,
    malformed,
    shown,
    unknown,
)
from app.program.instructions import Instruction
from app.program.tokens import Token

_COMPARISONS = MappingProxyType({c.value: c for c in ins.Comparison})
_COMPARISON_FIXES = MappingProxyType({"=>": ">=", "=<": "<=", "=": "==", "<>": "!="})
_ARITHMETIC = MappingProxyType(
    {"ADD": ins.ArithmeticOp.ADD, "SUBB": ins.ArithmeticOp.SUBTRACT,
     "MUL": ins.ArithmeticOp.MULTIPLY, "DIV": ins.ArithmeticOp.DIVIDE}
)  # fmt: skip
# G08 instructions that may also follow another instruction on its line (`G20 X=… MOV V20=#1`).
# keyword -> (its integer form, floating)
_DATA_FORMS = MappingProxyType(
    {"PRINT": ("PRINT", False), "PRINTF": ("PRINT", True), "INT": ("INT", False), "FLOAT": ("FLOAT", False)}
    | {k: (k, False) for k in ("MOV", "SQRT", *_ARITHMETIC)}
    | {k + "F": (k, True) for k in ("MOV", "SQRT", *_ARITHMETIC)}
)
DATA_KEYWORDS = frozenset(_DATA_FORMS)


class FlowGrammar(TokenCursor):
    """G08 over the cursor of one line, and the data instructions that may trail another instruction."""

    def g08(self, g: Token) -> Instruction:
        token = self.operation(
            "G08 needs a label `NAME:` or an instruction such as `AJMP NAME`",
            "G08 后面需要标签 `NAME:` 或指令，如 `AJMP NAME`",
        )
        if token.kind is LABEL_DEF:
            self.i += 1
            name = str(token.value)
            return ins.Label(name, token.start, token.start + len(name))
        if token.kind is not KEYWORD:
            raise unknown(
                f"`{shown(token)}` is not a G08 instruction (a label ends in `:`)",
                f"`{shown(token)}` 不是 G08 指令（标签以 `:` 结尾）",
                token,
            )
        word = token.value
        if word in DATA_KEYWORDS:
            self.i += 1
            return self.data(token, g.start)
        self.i += 1
        if word in ("ACALL", "AJMP"):
            target = self.label_ref(token)
            if word == "ACALL":
                return ins.Call(target, g.start, target.end)
            return ins.Jump(target, g.start, target.end)
        if word == "END":
            return ins.End(g.start, token.end)
        if word == "STO":
            return ins.Pause(g.start, token.end)
        if word == "EXIT":
            return ins.Exit(g.start, token.end)
        if word == "FLTAB":
            value = self.value(self.expect_assign(token))
            return ins.FileJump(value, g.start, value.end)  # type: ignore[arg-type]
        if word in ("IF", "IFF"):
            condition = self.condition(token, word == "IFF")
            then = self.branch(condition.end)
            return ins.IfThen(condition, then, g.start, then.end)
        if word in ("IF_ELSE", "IF_ELSEF"):
            condition = self.condition(token, word == "IF_ELSEF")
            self.expect(QUESTION, token, "`{}` needs `?` after its condition", "`{}` 的条件后面需要 `?`")
            then = self.branch(condition.end)
            self.expect(
                COLON, token, "`{}` needs `:` between its two branches", "`{}` 的两个分支之间需要 `:`"
            )
            otherwise = self.branch(then.end)
            return ins.IfElse(condition, then, otherwise, g.start, otherwise.end)
        raise unknown(f"`{shown(token)}` is not a G08 instruction", f"`{shown(token)}` 不是 G08 指令", token)

    def label_ref(self, after: Token) -> ins.LabelRef:
        token = self.peek()
        if token is None or token.kind is not LABEL_REF:
            raise malformed(
                f"`{after.text}` needs the name of a label", f"`{after.text}` 后面需要标签名",
                token or self.end_token(),
            )  # fmt: skip
        self.i += 1
        return ins.LabelRef(token.text, token.start, token.end)

    def branch(self, position: int) -> ins.Branch:
        token = self.peek()
        if token is None or token.kind is not KEYWORD or token.value not in ("ACALL", "AJMP"):
            found = token or self.end_token()
            raise malformed(
                "a condition needs `ACALL NAME` or `AJMP NAME`",
                "条件后面需要 `ACALL NAME` 或 `AJMP NAME`",
                found,
            )
        self.i += 1
        target = self.label_ref(token)
        kind = ins.BranchKind.CALL if token.value == "ACALL" else ins.BranchKind.JUMP
        return ins.Branch(kind, target, token.start, target.end)

    def condition(self, keyword: Token, floating: bool) -> ins.Condition:
        left = self.value(keyword, bare=False, integer=not floating)
        op = self.peek()
        if op is None or op.kind not in (COMPARE, ASSIGN):
            raise malformed(
                f"`{keyword.text}` needs a comparison: >= <= == != > <",
                f"`{keyword.text}` 需要比较运算符：>= <= == != > <",
                op or self.end_token(),
            )
        comparison = _COMPARISONS.get(op.text)
        if comparison is None:
            fix = _COMPARISON_FIXES.get(op.text)
            raise Rejected(
                "P022",
                Text(
                    f"`{op.text}` is not a comparison: use one of >= <= == != > <"
                    + (f" (`{fix}`?)" if fix else ""),
                    f"`{op.text}` 不是比较运算符：应为 >= <= == != > < 之一"
                    + (f"（`{fix}`？）" if fix else ""),
                ),
                op.start,
                op.end,
                fix,
            )
        self.i += 1
        right = self.value(op, bare=False, integer=not floating)
        return ins.Condition(left, comparison, right, floating, left.start, right.end)  # type: ignore[arg-type]

    def data(self, token: Token, start: int | None = None) -> Instruction:
        """MOV … SQRTF, after G08 or trailing another instruction (`start` None: the keyword starts it)."""
        begin = token.start if start is None else start
        word = str(token.value)
        base, floating = _DATA_FORMS[word]
        if base in ("PRINT", "INT", "FLOAT"):
            register = self.register(token)
            if base == "PRINT":
                return ins.Print(register, floating, begin, register.end)
            return ins.Convert(register, base == "FLOAT", begin, register.end)
        dest = self.register(token)
        assign = self.expect_assign(self.toks[self.i - 1])
        source = self.value(assign, bare=False, integer=not floating)
        if base == "MOV":
            return ins.Move(dest, source, floating, begin, source.end)  # type: ignore[arg-type]
        if base == "SQRT":
            return ins.SquareRoot(dest, source, floating, begin, source.end)  # type: ignore[arg-type]
        op = _ARITHMETIC[base]
        sign = self.peek()
        if sign is None or sign.kind is not OPERATOR or sign.text != op.value:
            raise malformed(
                f"{word} needs `{op.value}` between its operands: `{word} V1=V2{op.value}V3`",
                f"{word} 的两个操作数之间需要 `{op.value}`：`{word} V1=V2{op.value}V3`",
                sign or self.end_token(),
            )
        self.i += 1
        right = self.value(sign, bare=False, integer=not floating)
        return ins.Arithmetic(op, dest, source, right, floating, begin, right.end)  # type: ignore[arg-type]
