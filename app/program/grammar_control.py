"""The grammar of G06, G07 and G09: waits, ports, scans, arcs, homing; settings and calibration; COM2 and ENC.

What a line asks of the controller besides motion (grammar_motion) and the program's flow (grammar_flow)."""

from __future__ import annotations

from types import MappingProxyType

from app.program import instructions as ins
from app.program.grammar_operands import (
    ASSIGN,
    AXIS,
    COMMA,
    HEX_BYTE,
    KEYWORD,
    OPERATOR,
    TEXT,
    TokenCursor,
    malformed,
    shown,
    unknown,
)
from app.program.instructions import Instruction
from app.program.tokens import Token

_SETTINGS = MappingProxyType({s.value: s for s in ins.SettingName})
_COM2_BYTES = frozenset({0x10, 0x12, 0x13, 0x14, 0x15, 0x18})
_MARK_KEYS = ("X1", "Y1", "X2", "Y2")
_G07_WORDS = "VE AC DE VPP VP _h0 RCM GCM UNIT MARKPOS MARKPOS_HERE P"


class ControlGrammar(TokenCursor):
    """G06, G07 and G09 over the cursor of one line."""

    # --- G06 -------------------------------------------------------------------------------------
    def g06(self, g: Token) -> Instruction:
        token = self.operation(
            "G06 needs an operation: T= I= O= SCAN= DEGREE= REPOS=",
            "G06 后面需要操作：T= I= O= SCAN= DEGREE= REPOS=",
        )
        self.i += 1
        key = token.value
        if token.kind is AXIS and key == "T":
            value = self.value(self.expect_assign(token))
            return ins.Wait(value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is AXIS and key in ("I", "O"):
            port = self.port(self.expect_assign(token))
            if key == "I":
                return ins.WaitInput(port, g.start, port.end)
            return ins.SetOutput(port, g.start, port.end)
        if token.kind is KEYWORD and key == "SCAN":
            self.expect_assign(token)
            source = self.peek()
            scan = {"I": ins.ScanSource.INPUTS, "O": ins.ScanSource.OUTPUTS, "RTC": ins.ScanSource.CLOCK}
            if source is None or source.kind not in (AXIS, KEYWORD) or source.value not in scan:
                raise malformed(
                    "SCAN= takes I, O or RTC", "SCAN= 后面应为 I、O 或 RTC", source or self.end_token()
                )
            self.i += 1
            return ins.Scan(scan[str(source.value)], g.start, source.end)
        if token.kind is KEYWORD and key == "DEGREE":
            assign = self.expect_assign(token)
            if self.at(KEYWORD, "ARC"):
                arc = self.take()
                return ins.RunArc(None, g.start, arc.end)
            value = self.value(assign)
            return ins.RunArc(value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is KEYWORD and key == "REPOS":
            self.expect_assign(token)
            direction = 1
            if self.at(OPERATOR) and self.toks[self.i].text == "-":
                self.i += 1
                direction = -1
            joint, number = self.joint(
                "REPOS= takes J#, -J#, JH# or -JH# (# a joint 1–6)",
                "REPOS= 后面应为 J#、-J#、JH# 或 -JH#（# 为关节 1–6）",
            )
            return ins.SeekHome(number, direction, str(joint.value).startswith("JH"), g.start, joint.end)
        raise unknown(
            f"`{shown(token)}` is not a G06 operation: T= I= O= SCAN= DEGREE= REPOS=",
            f"`{shown(token)}` 不是 G06 操作：应为 T= I= O= SCAN= DEGREE= REPOS=",
            token,
        )

    def joint(self, en: str, zh: str) -> tuple[Token, int]:
        """A joint `J#` or `JH#`, taken, and its number 1…6; P002 saying `en`, `zh` where none stands here."""
        joint = self.peek()
        if joint is None or joint.kind is not AXIS or not str(joint.value).startswith("J"):
            raise malformed(en, zh, joint or self.end_token())
        self.i += 1
        return joint, self.joint_number(joint)

    # --- G07 -------------------------------------------------------------------------------------
    def g07(self, g: Token) -> Instruction:
        token = self.operation("G07 needs a setting such as `VP=20`", "G07 后面需要参数，如 `VP=20`")
        self.i += 1
        if token.kind is AXIS and token.value in _SETTINGS:
            value = self.value(self.expect_assign(token))
            return ins.Setting(_SETTINGS[str(token.value)], value, g.start, value.end)  # type: ignore[arg-type]
        if token.kind is KEYWORD and token.value in ("MARKPOS", "MARKPOS_HERE"):
            entries: list[ins.MarkEntry] = []
            while (self.at(AXIS) and self.toks[self.i].value in _MARK_KEYS) or self.at(COMMA):
                key = self.take()
                if key.kind is COMMA:
                    continue
                value = self.value(self.expect_assign(key))
                entries.append(ins.MarkEntry(str(key.value), value, key.start, value.end))  # type: ignore[arg-type]
            missing = [k for k in _MARK_KEYS if all(e.key != k for e in entries)]
            if missing:
                raise malformed(
                    f"{token.text} needs X1= Y1= X2= Y2=; missing {' '.join(missing)}",
                    f"{token.text} 需要 X1= Y1= X2= Y2=；缺少 {' '.join(missing)}",
                    self.peek() or self.end_token(),
                )
            return ins.MarkPosition(token.value == "MARKPOS_HERE", tuple(entries), g.start, entries[-1].end)
        if token.kind is KEYWORD and token.value == "P":
            joint, number = self.joint(
                "`G07 P` needs a joint: `G07 P J2=90`", "`G07 P` 后面需要关节：`G07 P J2=90`"
            )
            value = self.value(self.expect_assign(joint))
            return ins.CalibrateJoint(number, value, g.start, value.end)  # type: ignore[arg-type]
        raise unknown(
            f"`{shown(token)}` is not a G07 setting: {_G07_WORDS}",
            f"`{shown(token)}` 不是 G07 参数：应为 {_G07_WORDS}",
            token,
        )

    # --- G09 -------------------------------------------------------------------------------------
    def g09(self, g: Token) -> Instruction:
        token = self.operation("G09 needs COPYRIGHT, COM2 or ENC…", "G09 后面需要 COPYRIGHT、COM2 或 ENC…")
        if token.kind is not KEYWORD:
            raise unknown(
                f"`{shown(token)}` is not a G09 instruction", f"`{shown(token)}` 不是 G09 指令", token
            )
        self.i += 1
        word = str(token.value)
        if word == "COPYRIGHT":
            return ins.Copyright(g.start, token.end)
        if word.startswith("ENC"):
            end = token.end
            if self.at(TEXT):
                end = self.take().end
            return ins.EncoderCommand(self.text[token.start : end], g.start, end)
        if word == "COM2":
            if self.at(ASSIGN):
                assign = self.take()
                text = self.peek()
                if text is None or text.kind is not TEXT:
                    raise malformed("`COM2=` needs the text to send", "`COM2=` 后面需要要发送的文字", assign)
                self.i += 1
                return ins.SendText(text.text, g.start, text.end)
            byte = self.peek()
            if byte is None or byte.kind is not HEX_BYTE or byte.value not in _COM2_BYTES:
                raise malformed(
                    "COM2 needs `=text` or a control byte 10H 12H 13H 14H 15H 18H",
                    "COM2 后面需要 `=文字` 或控制字节 10H 12H 13H 14H 15H 18H",
                    byte or self.end_token(),
                )
            self.i += 1
            return ins.SendByte(int(byte.value), g.start, byte.end)  # type: ignore[arg-type]
        raise unknown(f"`{shown(token)}` is not a G09 instruction", f"`{shown(token)}` 不是 G09 指令", token)
