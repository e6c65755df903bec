"""The cursor over one line's tokens, how a rejected instruction becomes its Invalid node, and the operands.

The instruction groups' grammars (grammar_motion, grammar_control, grammar_flow) build on `TokenCursor`;
`grammar.LineGrammar` joins them."""

from __future__ import annotations

from typing import TypeVar

from app.findings import Text
from app.program import instructions as ins
from app.program.instructions import Invalid
from app.program.lexer import index_value
from app.program.tokens import Token, TokenKind

# Enum members looked up on their class cost ~0.2 µs each in Python 3.11: the grammar uses these names.
ASSIGN = TokenKind.ASSIGN
AXIS = TokenKind.AXIS
COLON = TokenKind.COLON
COMMA = TokenKind.COMMA
COMPARE = TokenKind.COMPARE
HEX_BYTE = TokenKind.HEX_BYTE
IMMEDIATE = TokenKind.IMMEDIATE
INSTRUCTION = TokenKind.INSTRUCTION
KEYWORD = TokenKind.KEYWORD
LABEL_DEF = TokenKind.LABEL_DEF
LABEL_REF = TokenKind.LABEL_REF
MEMORY = TokenKind.MEMORY
NUMBER = TokenKind.NUMBER
OPERATOR = TokenKind.OPERATOR
PORT = TokenKind.PORT
QUESTION = TokenKind.QUESTION
REGISTER = TokenKind.REGISTER
RELATIVE = TokenKind.RELATIVE
TEXT = TokenKind.TEXT
_ERROR = TokenKind.ERROR
_Word = TypeVar("_Word", ins.Register, ins.Memory)


class Rejected(Exception):
    """Raised inside the parse of one instruction; becomes its Invalid node."""

    def __init__(self, code: str, message: Text, start: int, end: int, replacement: str | None = None):
        super().__init__(code)
        self.node = Invalid(code, message, start, end, replacement)


def shown(token: Token) -> str:
    """A token's text as a message quotes it: cut short where it is long."""
    text = token.text
    return text if len(text) <= 24 else text[:21] + "…"


def malformed(en: str, zh: str, token: Token, replacement: str | None = None) -> Rejected:
    return Rejected("P002", Text(en, zh), token.start, token.end, replacement)


def unknown(en: str, zh: str, token: Token) -> Rejected:
    return Rejected("P001", Text(en, zh), token.start, token.end)


class TokenCursor:
    """The significant tokens of one line, a position among them, and the operands read there."""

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
            raise malformed(en.format(after.text), zh.format(after.text), token or self.end_token())
        self.i += 1
        return token

    def named(self, after: Token) -> str:
        """How a message names what came before a missing or bad operand: `T=` rather than `=`."""
        if after.kind in (ASSIGN, RELATIVE) and self.i >= 2 and self.toks[self.i - 1] is after:
            return self.toks[self.i - 2].text + after.text
        return after.text

    def operation(self, en: str, zh: str) -> Token:
        """The token after an instruction's code, not taken; P002 saying `en`, `zh` where the line ends."""
        token = self.peek()
        if token is None:
            raise malformed(en, zh, self.end_token())
        return token

    def expect_assign(self, after: Token) -> Token:
        return self.expect(ASSIGN, after, "`{}` needs `=` and a value", "`{}` 后面需要 `=` 和数值")

    # --- operands --------------------------------------------------------------------------------
    def value(
        self, after: Token, *, bare: bool = True, memory: bool = False, integer: bool = False
    ) -> ins.Operand:
        """A number (where `bare`), an immediate, a register, or a memory word (where `memory`)."""
        name = self.named(after)
        token = self.peek()
        if token is None:
            raise malformed(f"`{name}` needs a value", f"`{name}` 后面缺少数值", self.end_token())
        kind = token.kind
        if kind is REGISTER:
            self.i += 1
            return ins.Register(int(token.value), token.start, token.end)  # type: ignore[arg-type]
        if kind is IMMEDIATE:
            self.i += 1
            if integer and not float(token.value).is_integer():  # type: ignore[arg-type]
                raise malformed(
                    f"`{token.text}` is not a whole number: this instruction works on integers "
                    "(its F form on floats)",
                    f"`{token.text}` 不是整数：此指令为整数运算（浮点运算请用带 F 的指令）",
                    token,
                )
            return ins.Immediate(token.value, token.start, token.end)  # type: ignore[arg-type]
        if kind is NUMBER:
            if not bare:
                raise malformed(
                    f"`{token.text}` needs `#` to be an immediate: `#{token.text}`",
                    f"立即数前需加 `#`：`#{token.text}`",
                    token,
                    "#" + token.text,
                )
            self.i += 1
            return ins.Number(token.value, token.start, token.end)  # type: ignore[arg-type]
        if kind is MEMORY:
            if not memory:
                raise malformed(
                    f"memory word `{token.text}` is read and written only by G30",
                    f"存储器单元 `{token.text}` 只能用于 G30",
                    token,
                )
            self.i += 1
            return ins.Memory(int(token.value), token.start, token.end)  # type: ignore[arg-type]
        choices_en = "a number, " if bare else ""
        choices_zh = "数值、" if bare else ""
        raise malformed(
            f"`{shown(token)}` is not a value: write {choices_en}an immediate `#n` or a register `Vn`",
            f"`{shown(token)}` 不是有效数值：应为{choices_zh}立即数 `#n` 或单元 `Vn`",
            token,
        )

    def register(self, after: Token) -> ins.Register:
        return self._numbered(after, REGISTER, ins.Register, "a register `Vn`", "单元 `Vn`")

    def memory_word(self, after: Token) -> ins.Memory:
        return self._numbered(after, MEMORY, ins.Memory, "a memory word `Un`", "存储器单元 `Un`")

    def _numbered(self, after: Token, kind: TokenKind, node: type[_Word], en: str, zh: str) -> _Word:
        """A register or memory word, its number the token's value; P002 naming `en`, `zh` for any else."""
        name = self.named(after)
        token = self.peek()
        if token is None or token.kind is not kind:
            found = token or self.end_token()
            raise malformed(f"`{name}` needs {en}", f"`{name}` 后面需要{zh}", found)
        self.i += 1
        return node(int(token.value), token.start, token.end)  # type: ignore[arg-type]

    def joint_number(self, token: Token) -> int:
        """1…6 from `J3`, `JH3`; P009 for any other number."""
        digits = str(token.value).lstrip("JH")
        if str(token.value) in ("J" + digits, "JH" + digits) and digits in ("1", "2", "3", "4", "5", "6"):
            return int(digits)
        raise Rejected(
            "P009",
            Text(
                f"joint `{token.text}` does not exist: the joints are J1–J6",
                f"关节 `{token.text}` 不存在：关节为 J1–J6",
            ),
            token.start,
            token.end,
        )

    def port(self, after: Token) -> ins.Port:
        name = self.named(after)
        token = self.peek()
        if token is None or token.kind is not PORT:
            raise malformed(
                f"`{name}` needs a port and level such as `P1.1`",
                f"`{name}` 后面需要端口与电平，如 `P1.1`",
                token or self.end_token(),
            )
        self.i += 1
        number, _, level = str(token.value)[1:].partition(".")
        if level not in ("0", "1"):
            raise malformed(
                f"`{token.text}` needs a level: `.1` (high) or `.0` (low), as in `P{number}.1`",
                f"`{token.text}` 需要电平：`.1`（高）或 `.0`（低），如 `P{number}.1`",
                token,
            )
        return ins.Port(index_value(number), int(level), token.start, token.end)
