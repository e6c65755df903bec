"""The grammar of one line: recursive descent over its tokens into typed instructions or Invalid nodes."""

from __future__ import annotations

from types import MappingProxyType

from app.findings import Text
from app.program import instructions as ins
from app.program.instructions import Axis, Instruction, Invalid
from app.program.lexer import index_value
from app.program.tokens import Token, TokenKind

# Enum members looked up on their class cost ~0.2 µs each in Python 3.11: the grammar uses these names.
_ASSIGN = TokenKind.ASSIGN
_AXIS = TokenKind.AXIS
_COLON = TokenKind.COLON
_COMMA = TokenKind.COMMA
_COMPARE = TokenKind.COMPARE
_ERROR = TokenKind.ERROR
_HEX_BYTE = TokenKind.HEX_BYTE
_IMMEDIATE = TokenKind.IMMEDIATE
_INSTRUCTION = TokenKind.INSTRUCTION
_KEYWORD = TokenKind.KEYWORD
_LABEL_DEF = TokenKind.LABEL_DEF
_LABEL_REF = TokenKind.LABEL_REF
_MEMORY = TokenKind.MEMORY
_NUMBER = TokenKind.NUMBER
_OPERATOR = TokenKind.OPERATOR
_PORT = TokenKind.PORT
_QUESTION = TokenKind.QUESTION
_REGISTER = TokenKind.REGISTER
_RELATIVE = TokenKind.RELATIVE
_TEXT = TokenKind.TEXT
_AXES = MappingProxyType({a.value: a for a in Axis})
_JOINT_SET = frozenset(ins.JOINT_AXES)
_CARTESIAN_SET = frozenset(ins.CARTESIAN_AXES)
_JOINT_MOTIONS = MappingProxyType({"G00": ins.Motion.JOINT_PTP, "G01": ins.Motion.JOINT_LINE})
_CARTESIAN_MOTIONS = MappingProxyType(
    {m.value: m for m in ins.Motion if m.value in ("G20", "G21", "G40", "G41")}
)
_ARC_MOTIONS = MappingProxyType({"G22": ins.Motion.ARC_SECOND_POINT, "G23": ins.Motion.ARC_THIRD_POINT})
_UNDEFINED = frozenset({"G02", "G03", "G04"})
_SETTINGS = MappingProxyType({s.value: s for s in ins.SettingName})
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
_COM2_BYTES = frozenset({0x10, 0x12, 0x13, 0x14, 0x15, 0x18})
_MARK_KEYS = ("X1", "Y1", "X2", "Y2")
_G07_WORDS = "VE AC DE VPP VP _h0 RCM GCM UNIT MARKPOS MARKPOS_HERE P"


class _Rejected(Exception):
    """Raised inside the parse of one instruction; becomes its Invalid node."""

    def __init__(self, code: str, message: Text, start: int, end: int, replacement: str | None = None):
        super().__init__(code)
        self.node = Invalid(code, message, start, end, replacement)


def _shown(token: Token) -> str:
    text = token.text
    return text if len(text) <= 24 else text[:21] + "…"


def _malformed(en: str, zh: str, token: Token, replacement: str | None = None) -> _Rejected:
    return _Rejected("P002", Text(en, zh), token.start, token.end, replacement)


def _unknown(en: str, zh: str, token: Token) -> _Rejected:
    return _Rejected("P001", Text(en, zh), token.start, token.end)


class LineGrammar:
    """Recursive descent over the significant tokens of one line."""

    def __init__(self, tokens: list[Token], text: str) -> None:
        self.toks = tokens
        self.i = 0
        self.n = len(tokens)
        self.text = text
        self.length = len(text)

    # --- cursor ----------------------------------------------------------------------------------
    def peek(self) -> Token | None:
        return self.toks[self.i] if self.i < self.n else None

    def take(self) -> Token:
        token = self.toks[self.i]
        self.i += 1
        return token

    def at(self, kind: TokenKind, value: object = None) -> bool:
        token = self.peek()
        return token is not None and token.kind is kind and (value is None or token.value == value)

    def end_token(self) -> Token:
        """A zero-width stand-in for the end of the line, for findings about what is missing there."""
        return Token(_ERROR, "", self.length, self.length)

    def expect(self, kind: TokenKind, after: Token, en: str, zh: str) -> Token:
        token = self.peek()
        if token is None or token.kind is not kind:
            raise _malformed(en.format(after.text), zh.format(after.text), token or self.end_token())
        self.i += 1
        return token

    def named(self, after: Token) -> str:
        """How a message names what came before a missing or bad operand: `T=` rather than `=`."""
        if after.kind in (_ASSIGN, _RELATIVE) and self.i >= 2 and self.toks[self.i - 1] is after:
            return self.toks[self.i - 2].text + after.text
        return after.text

    def expect_assign(self, after: Token) -> Token:
        return self.expect(_ASSIGN, after, "`{}` needs `=` and a value", "`{}` 后面需要 `=` 和数值")

    # --- the line --------------------------------------------------------------------------------
    def parse(self) -> list[Instruction]:
        out: list[Instruction] = []
        while self.i < self.n:
            token = self.toks[self.i]
            starts_data = bool(out) and token.kind is _KEYWORD and token.value in DATA_KEYWORDS
            if token.kind is not _INSTRUCTION and not starts_data:
                if out:
                    out.append(
                        _malformed(
                            f"unexpected `{_shown(token)}`: an instruction ends before it",
                            f"多余的 `{_shown(token)}`：前面的指令已结束",
                            token,
                        ).node
                    )
                else:
                    out.append(
                        _unknown(
                            f"a line starts with an instruction (G00 … G41), not `{_shown(token)}`",
                            f"行首应为指令（G00 … G41），而不是 `{_shown(token)}`",
                            token,
                        ).node
                    )
                self.skip_to_instruction()
                continue
            try:
                node = self.data(self.take()) if starts_data else self.instruction(self.take())
            except _Rejected as rejected:
                out.append(rejected.node)
                self.skip_to_instruction()
                continue
            out.append(node)
            if isinstance(node, ins.Label) and self.i < self.n:
                after = self.toks[self.i]
                out.append(
                    _malformed(
                        f"nothing may follow a label on its line: `{_shown(after)}`",
                        f"标签所在行不能再有其他内容：`{_shown(after)}`",
                        after,
                    ).node
                )
                break
        return out

    def skip_to_instruction(self) -> None:
        while self.i < self.n and self.toks[self.i].kind is not _INSTRUCTION:
            self.i += 1

    def instruction(self, g: Token) -> Instruction:
        code = g.value
        if code in _JOINT_MOTIONS:
            targets = self.targets(g, _JOINT_SET)
            return ins.JointMove(_JOINT_MOTIONS[code], targets, g.start, targets[-1].end)
        if code in _CARTESIAN_MOTIONS:
            targets = self.targets(g, _CARTESIAN_SET)
            return ins.CartesianMove(_CARTESIAN_MOTIONS[code], targets, g.start, targets[-1].end)
        if code in _ARC_MOTIONS:
            targets = self.targets(g, _CARTESIAN_SET)
            return ins.ArcPoint(_ARC_MOTIONS[code], targets, g.start, targets[-1].end)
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
            while self.i < self.n and self.toks[self.i].kind is not _INSTRUCTION:
                end = self.take().end
            return ins.UndefinedInstruction(str(code), g.start, end)
        raise _unknown(f"unknown instruction `{_shown(g)}`", f"未知指令 `{_shown(g)}`", g)

    # --- operands --------------------------------------------------------------------------------
    def value(
        self, after: Token, *, bare: bool = True, memory: bool = False, integer: bool = False
    ) -> ins.Operand:
        """A number (where `bare`), an immediate, a register, or a memory word (where `memory`)."""
        name = self.named(after)
        token = self.peek()
        if token is None:
            raise _malformed(f"`{name}` needs a value", f"`{name}` 后面缺少数值", self.end_token())
        kind = token.kind
        if kind is _REGISTER:
            self.i += 1
            return ins.Register(int(token.value), token.start, token.end)  # type: ignore[arg-type]
        if kind is _IMMEDIATE:
            self.i += 1
            if integer and not float(token.value).is_integer():  # type: ignore[arg-type]
                raise _malformed(
                    f"`{token.text}` is not a whole number: this instruction works on integers "
                    "(its F form on floats)",
                    f"`{token.text}` 不是整数：此指令为整数运算（浮点运算请用带 F 的指令）",
                    token,
                )
            return ins.Immediate(token.value, token.start, token.end)  # type: ignore[arg-type]
        if kind is _NUMBER:
            if not bare:
                raise _malformed(
                    f"`{token.text}` needs `#` to be an immediate: `#{token.text}`",
                    f"立即数前需加 `#`：`#{token.text}`",
                    token,
                    "#" + token.text,
                )
            self.i += 1
            return ins.Number(token.value, token.start, token.end)  # type: ignore[arg-type]
        if kind is _MEMORY:
            if not memory:
                raise _malformed(
                    f"memory word `{token.text}` is read and written only by G30",
                    f"存储器单元 `{token.text}` 只能用于 G30",
                    token,
                )
            self.i += 1
            return ins.Memory(int(token.value), token.start, token.end)  # type: ignore[arg-type]
        choices_en = "a number, " if bare else ""
        choices_zh = "数值、" if bare else ""
        raise _malformed(
            f"`{_shown(token)}` is not a value: write {choices_en}an immediate `#n` or a register `Vn`",
            f"`{_shown(token)}` 不是有效数值：应为{choices_zh}立即数 `#n` 或单元 `Vn`",
            token,
        )

    def register(self, after: Token) -> ins.Register:
        name = self.named(after)
        token = self.peek()
        if token is None or token.kind is not _REGISTER:
            found = token or self.end_token()
            raise _malformed(f"`{name}` needs a register `Vn`", f"`{name}` 后面需要单元 `Vn`", found)
        self.i += 1
        return ins.Register(int(token.value), token.start, token.end)  # type: ignore[arg-type]

    def memory_word(self, after: Token) -> ins.Memory:
        name = self.named(after)
        token = self.peek()
        if token is None or token.kind is not _MEMORY:
            found = token or self.end_token()
            raise _malformed(f"`{name}` needs a memory word `Un`", f"`{name}` 后面需要存储器单元 `Un`", found)
        self.i += 1
        return ins.Memory(int(token.value), token.start, token.end)  # type: ignore[arg-type]

    def joint_number(self, token: Token) -> int:
        """1…6 from `J3`, `JH3`; P009 for any other number."""
        digits = str(token.value).lstrip("JH")
        if str(token.value) in ("J" + digits, "JH" + digits) and digits in ("1", "2", "3", "4", "5", "6"):
            return int(digits)
        raise _Rejected(
            "P009",
            Text(
                f"joint `{token.text}` does not exist: the joints are J1–J6",
                f"关节 `{token.text}` 不存在：关节为 J1–J6",
            ),
            token.start,
            token.end,
        )

    # --- motion ----------------------------------------------------------------------------------
    def targets(self, g: Token, allowed: frozenset[Axis], memory: bool = False) -> tuple[ins.AxisTarget, ...]:
        found: list[ins.AxisTarget] = []
        while self.i < self.n:
            token = self.toks[self.i]
            if token.kind is _COMMA and found:
                self.i += 1
                continue
            if token.kind is not _AXIS:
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
                raise _malformed(
                    f"`{token.text}` is not a target of {g.value}: it takes {en}",
                    f"`{token.text}` 不是 {g.value} 的目标：应为 {zh}",
                    token,
                )
            self.i += 1
            mark = self.peek()
            if mark is None or mark.kind not in (_ASSIGN, _RELATIVE) or (memory and mark.kind is _RELATIVE):
                raise _malformed(
                    f"`{token.text}` needs `=` (or `'` for a relative move) and a value",
                    f"`{token.text}` 后面需要 `=`（相对运动用 `'`）和数值",
                    mark or self.end_token(),
                )
            self.i += 1
            value = self.memory_word(mark) if memory else self.value(mark)
            found.append(ins.AxisTarget(axis, mark.kind is _RELATIVE, value, token.start, value.end))
        if not found:
            token = self.peek() or self.end_token()
            example = "J1=0" if allowed is _JOINT_SET else "X=300"
            raise _malformed(
                f"{g.value} needs at least one target such as `{example}`",
                f"{g.value} 至少需要一个目标，如 `{example}`",
                token,
            )
        return tuple(found)

    # --- G30 -------------------------------------------------------------------------------------
    def g30(self, g: Token) -> Instruction:
        token = self.peek()
        if token is None:
            raise _malformed(
                "G30 needs one of EQ01 … EQ05", "G30 后面需要 EQ01 … EQ05 之一", self.end_token()
            )
        if token.kind is not _KEYWORD or not str(token.value).startswith("EQ"):
            raise _unknown(
                f"`{_shown(token)}` is not a G30 operation: EQ01 … EQ05",
                f"`{_shown(token)}` 不是 G30 操作：应为 EQ01 … EQ05",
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
            ask = self.expect(_KEYWORD, token, "`{}` needs `ASK=Un`", "`{}` 后面需要 `ASK=Un`")
            if ask.value != "ASK":
                raise _malformed(f"`{token.text}` needs `ASK=Un`", f"`{token.text}` 后面需要 `ASK=Un`", ask)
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
        raise _unknown(
            f"`{token.text}` is not a G30 operation: EQ01 … EQ05",
            f"`{token.text}` 不是 G30 操作：应为 EQ01 … EQ05",
            token,
        )

    # --- G06 -------------------------------------------------------------------------------------
    def g06(self, g: Token) -> Instruction:
        token = self.peek()
        if token is None:
            raise _malformed(
                "G06 needs an operation: T= I= O= SCAN= DEGREE= REPOS=",
                "G06 后面需要操作：T= I= O= SCAN= DEGREE= REPOS=",
                self.end_token(),
            )
        self.i += 1
        key = token.value
        if token.kind is _AXIS and key == "T":
            value = self.value(self.expect_assign(token))
            return ins.Wait(value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is _AXIS and key in ("I", "O"):
            port = self.port(self.expect_assign(token))
            if key == "I":
                return ins.WaitInput(port, g.start, port.end)
            return ins.SetOutput(port, g.start, port.end)
        if token.kind is _KEYWORD and key == "SCAN":
            self.expect_assign(token)
            source = self.peek()
            scan = {"I": ins.ScanSource.INPUTS, "O": ins.ScanSource.OUTPUTS, "RTC": ins.ScanSource.CLOCK}
            if source is None or source.kind not in (_AXIS, _KEYWORD) or source.value not in scan:
                raise _malformed(
                    "SCAN= takes I, O or RTC", "SCAN= 后面应为 I、O 或 RTC", source or self.end_token()
                )
            self.i += 1
            return ins.Scan(scan[str(source.value)], g.start, source.end)
        if token.kind is _KEYWORD and key == "DEGREE":
            assign = self.expect_assign(token)
            if self.at(_KEYWORD, "ARC"):
                arc = self.take()
                return ins.RunArc(None, g.start, arc.end)
            value = self.value(assign)
            return ins.RunArc(value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is _KEYWORD and key == "REPOS":
            self.expect_assign(token)
            direction = 1
            if self.at(_OPERATOR) and self.toks[self.i].text == "-":
                self.i += 1
                direction = -1
            joint = self.peek()
            if joint is None or joint.kind is not _AXIS or not str(joint.value).startswith("J"):
                raise _malformed(
                    "REPOS= takes J#, -J#, JH# or -JH# (# a joint 1–6)",
                    "REPOS= 后面应为 J#、-J#、JH# 或 -JH#（# 为关节 1–6）",
                    joint or self.end_token(),
                )
            self.i += 1
            number = self.joint_number(joint)
            return ins.SeekHome(number, direction, str(joint.value).startswith("JH"), g.start, joint.end)
        raise _unknown(
            f"`{_shown(token)}` is not a G06 operation: T= I= O= SCAN= DEGREE= REPOS=",
            f"`{_shown(token)}` 不是 G06 操作：应为 T= I= O= SCAN= DEGREE= REPOS=",
            token,
        )

    def port(self, after: Token) -> ins.Port:
        name = self.named(after)
        token = self.peek()
        if token is None or token.kind is not _PORT:
            raise _malformed(
                f"`{name}` needs a port and level such as `P1.1`",
                f"`{name}` 后面需要端口与电平，如 `P1.1`",
                token or self.end_token(),
            )
        self.i += 1
        number, _, level = str(token.value)[1:].partition(".")
        if level not in ("0", "1"):
            raise _malformed(
                f"`{token.text}` needs a level: `.1` (high) or `.0` (low), as in `P{number}.1`",
                f"`{token.text}` 需要电平：`.1`（高）或 `.0`（低），如 `P{number}.1`",
                token,
            )
        return ins.Port(index_value(number), int(level), token.start, token.end)

    # --- G07 -------------------------------------------------------------------------------------
    def g07(self, g: Token) -> Instruction:
        token = self.peek()
        if token is None:
            raise _malformed(
                "G07 needs a setting such as `VP=20`",
                "G07 后面需要参数，如 `VP=20`",
                self.end_token(),
            )
        self.i += 1
        if token.kind is _AXIS and token.value in _SETTINGS:
            value = self.value(self.expect_assign(token))
            return ins.Setting(_SETTINGS[str(token.value)], value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is _KEYWORD and token.value in ("MARKPOS", "MARKPOS_HERE"):
            entries: list[ins.MarkEntry] = []
            while (self.at(_AXIS) and self.toks[self.i].value in _MARK_KEYS) or self.at(_COMMA):
                key = self.take()
                if key.kind is _COMMA:
                    continue
                value = self.value(self.expect_assign(key))
                entries.append(ins.MarkEntry(str(key.value), value, key.start, value.end))  # type: ignore[arg-type]
            missing = [k for k in _MARK_KEYS if all(e.key != k for e in entries)]
            if missing:
                raise _malformed(
                    f"{token.text} needs X1= Y1= X2= Y2=; missing {' '.join(missing)}",
                    f"{token.text} 需要 X1= Y1= X2= Y2=；缺少 {' '.join(missing)}",
                    self.peek() or self.end_token(),
                )
            return ins.MarkPosition(token.value == "MARKPOS_HERE", tuple(entries), g.start, entries[-1].end)
        if token.kind is _KEYWORD and token.value == "P":
            joint = self.peek()
            if joint is None or joint.kind is not _AXIS or not str(joint.value).startswith("J"):
                raise _malformed(
                    "`G07 P` needs a joint: `G07 P J2=90`", "`G07 P` 后面需要关节：`G07 P J2=90`",
                    joint or self.end_token(),
                )  # fmt: skip
            self.i += 1
            number = self.joint_number(joint)
            value = self.value(self.expect_assign(joint))
            return ins.CalibrateJoint(number, value, g.start, value.end)  # type: ignore[arg-type]
        raise _unknown(
            f"`{_shown(token)}` is not a G07 setting: {_G07_WORDS}",
            f"`{_shown(token)}` 不是 G07 参数：应为 {_G07_WORDS}",
            token,
        )

    # --- G08 -------------------------------------------------------------------------------------
    def g08(self, g: Token) -> Instruction:
        token = self.peek()
        if token is None:
            raise _malformed(
                "G08 needs a label `NAME:` or an instruction such as `AJMP NAME`",
                "G08 后面需要标签 `NAME:` 或指令，如 `AJMP NAME`",
                self.end_token(),
            )
        if token.kind is _LABEL_DEF:
            self.i += 1
            name = str(token.value)
            return ins.Label(name, token.start, token.start + len(name))
        if token.kind is not _KEYWORD:
            raise _unknown(
                f"`{_shown(token)}` is not a G08 instruction (a label ends in `:`)",
                f"`{_shown(token)}` 不是 G08 指令（标签以 `:` 结尾）",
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
            self.expect(_QUESTION, token, "`{}` needs `?` after its condition", "`{}` 的条件后面需要 `?`")
            then = self.branch(condition.end)
            self.expect(
                _COLON, token, "`{}` needs `:` between its two branches", "`{}` 的两个分支之间需要 `:`"
            )
            otherwise = self.branch(then.end)
            return ins.IfElse(condition, then, otherwise, g.start, otherwise.end)
        raise _unknown(
            f"`{_shown(token)}` is not a G08 instruction", f"`{_shown(token)}` 不是 G08 指令", token
        )

    def label_ref(self, after: Token) -> ins.LabelRef:
        token = self.peek()
        if token is None or token.kind is not _LABEL_REF:
            raise _malformed(
                f"`{after.text}` needs the name of a label", f"`{after.text}` 后面需要标签名",
                token or self.end_token(),
            )  # fmt: skip
        self.i += 1
        return ins.LabelRef(token.text, token.start, token.end)

    def branch(self, position: int) -> ins.Branch:
        token = self.peek()
        if token is None or token.kind is not _KEYWORD or token.value not in ("ACALL", "AJMP"):
            found = token or self.end_token()
            raise _malformed(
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
        if op is None or op.kind not in (_COMPARE, _ASSIGN):
            raise _malformed(
                f"`{keyword.text}` needs a comparison: >= <= == != > <",
                f"`{keyword.text}` 需要比较运算符：>= <= == != > <",
                op or self.end_token(),
            )
        comparison = _COMPARISONS.get(op.text)
        if comparison is None:
            fix = _COMPARISON_FIXES.get(op.text)
            raise _Rejected(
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
        if sign is None or sign.kind is not _OPERATOR or sign.text != op.value:
            raise _malformed(
                f"{word} needs `{op.value}` between its operands: `{word} V1=V2{op.value}V3`",
                f"{word} 的两个操作数之间需要 `{op.value}`：`{word} V1=V2{op.value}V3`",
                sign or self.end_token(),
            )
        self.i += 1
        right = self.value(sign, bare=False, integer=not floating)
        return ins.Arithmetic(op, dest, source, right, floating, begin, right.end)  # type: ignore[arg-type]

    # --- G09 -------------------------------------------------------------------------------------
    def g09(self, g: Token) -> Instruction:
        token = self.peek()
        if token is None or token.kind is not _KEYWORD:
            if token is None:
                raise _malformed(
                    "G09 needs COPYRIGHT, COM2 or ENC…", "G09 后面需要 COPYRIGHT、COM2 或 ENC…",
                    self.end_token(),
                )  # fmt: skip
            raise _unknown(
                f"`{_shown(token)}` is not a G09 instruction", f"`{_shown(token)}` 不是 G09 指令", token
            )
        self.i += 1
        word = str(token.value)
        if word == "COPYRIGHT":
            return ins.Copyright(g.start, token.end)
        if word.startswith("ENC"):
            end = token.end
            if self.at(_TEXT):
                end = self.take().end
            return ins.EncoderCommand(self.text[token.start : end], g.start, end)
        if word == "COM2":
            if self.at(_ASSIGN):
                assign = self.take()
                text = self.peek()
                if text is None or text.kind is not _TEXT:
                    raise _malformed("`COM2=` needs the text to send", "`COM2=` 后面需要要发送的文字", assign)
                self.i += 1
                return ins.SendText(text.text, g.start, text.end)
            byte = self.peek()
            if byte is None or byte.kind is not _HEX_BYTE or byte.value not in _COM2_BYTES:
                raise _malformed(
                    "COM2 needs `=text` or a control byte 10H 12H 13H 14H 15H 18H",
                    "COM2 后面需要 `=文字` 或控制字节 10H 12H 13H 14H 15H 18H",
                    byte or self.end_token(),
                )
            self.i += 1
            return ins.SendByte(int(byte.value), g.start, byte.end)  # type: ignore[arg-type]
        raise _unknown(
            f"`{_shown(token)}` is not a G09 instruction", f"`{_shown(token)}` 不是 G09 指令", token
        )


def read_tokens(tokens: list[Token], text: str) -> tuple[Instruction, ...]:
    """The instructions of a line from its tokens (comment left out); `text` is the line they came from."""
    return tuple(LineGrammar(tokens, text).parse())
