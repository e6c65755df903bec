"""What each instruction, keyword and register of the language is for, in English and Chinese (tooltips).

From protocol.md sections 5 and 6 and the vendor's `controller-commands.zh.txt`. `help_at` picks the help
of a token from its line's tokens, so that `I` after `G06` is the input wait and `VE` after `G07` the
speed. What a `Vn`, `Un` or port operand is comes from `register_help` (re-exported here)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from types import MappingProxyType

from app.findings import Text
from app.program.register_help import memory_help, port_help, register_help
from app.program.tokens import Token, TokenKind


@dataclass(frozen=True, slots=True)
class Help:
    """One instruction form: how it is written, and what it does with its operands."""

    syntax: str
    text: Text

    def pick(self, lang: str) -> str:
        """The syntax on a line of its own, then the explanation in language `lang`."""
        return f"{self.syntax}\n{self.text.pick(lang)}"


def _h(syntax: str, en: str, zh: str) -> Help:
    return Help(syntax, Text(en, zh))


_VALUES_EN = "Values: a number, an immediate #n or a register Vn."
_VALUES_ZH = "数值可为数字、立即数 #n 或单元 Vn。"

INSTRUCTIONS = MappingProxyType(
    {
        "G00": _h(
            "G00 J1=… J2=… … J6=…",
            "Joint move, point to point with acceleration: each joint named goes to its angle (°); a joint "
            f"left out keeps its angle. J2'4 moves J2 by 4° from where it stands. {_VALUES_EN}",
            "带加减速的关节点到点运动：所列关节走到给定角度（°），未列出的关节不动；J2'4 为相对运动"
            f"（J2 在当前位置上加 4°）。{_VALUES_ZH}",
        ),
        "G01": _h(
            "G01 J1=… … J6=…",
            f"Joint move along a straight line in joint space (linear). J2'4 is relative. {_VALUES_EN}",
            f"关节直线（插补）运动：所列关节走到给定角度（°）；J2'4 为相对运动。{_VALUES_ZH}",
        ),
        "G02": _h(
            "G02",
            "Listed by the vendor without a description: not supported, the checker flags it.",
            "厂家列出但未说明的指令：不支持，检查器会报告。",
        ),
        "G03": _h(
            "G03",
            "Listed by the vendor without a description: not supported, the checker flags it.",
            "厂家列出但未说明的指令：不支持，检查器会报告。",
        ),
        "G04": _h(
            "G04",
            "Listed by the vendor without a description: not supported, the checker flags it.",
            "厂家列出但未说明的指令：不支持，检查器会报告。",
        ),
        "G06": _h(
            "G06 T= | I= | O= | SCAN= | DEGREE= | REPOS=",
            "I/O and time: wait (T=ms), wait for an input (I=P1.1), set an output (O=P1.1), read ports or "
            "the clock into registers (SCAN=), run an arc (DEGREE=), seek a HOME sensor (REPOS=).",
            "输入输出与时间：延时（T=毫秒）、等待输入（I=P1.1）、设置输出（O=P1.1）、把端口或时钟读入单元"
            "（SCAN=）、走圆弧（DEGREE=）、找 HOME 感应器（REPOS=）。",
        ),
        "G07": _h(
            "G07 VE= | AC= | DE= | VPP= | VP= | _h0= | RCM= | GCM= | UNIT= | MARKPOS… | P J#=",
            "Settings: speed, acceleration and deceleration, speed in % of the top speed, base height, echo "
            "of executed lines, teach output form, interpolation step, mark points, joint calibration.",
            "参数设置：速度、加速度与减速度、最高速度的百分比、底座高度、运行指令回显、示教输出形式、"
            "插补精度、MARK 点、关节标定。",
        ),
        "G08": _h(
            "G08 NAME: | ACALL | AJMP | END | IF … | MOV … | STO | EXIT …",
            "Program flow and data: labels, calls and jumps, conditions, jump to another run file, pause, "
            "exit; moves and arithmetic on registers, printing.",
            "程序流程与数据：标签、调用与跳转、条件判断、跳转到其他运行文件、暂停、退出；单元的传送、运算与打印。",
        ),
        "G09": _h(
            "G09 COPYRIGHT | COM2=text | COM2 10H | ENC…",
            "The controller's firmware name, text or a control byte out on serial port 2, absolute-encoder "
            "commands.",
            "询问系统版本、从串口 2 发送文字或控制字节、绝对值编码器专用指令。",
        ),
        "G20": _h(
            "G20 X= Y= Z= A= B= C= D=",
            "Cartesian move, point to point with acceleration: the tool centre point to X Y Z (mm) with "
            f"orientation A B C (°); D is an auxiliary axis. {_VALUES_EN}",
            "带加减速的直角坐标点到点运动：工具中心点走到 X Y Z（毫米），姿态 A B C（°）；D 为附加轴。"
            f"{_VALUES_ZH}",
        ),
        "G21": _h(
            "G21 X= Y= Z= A= B= C= D=",
            f"Cartesian straight line of the tool centre point to X Y Z (mm), A B C (°). {_VALUES_EN}",
            f"直角坐标直线运动：工具中心点沿直线走到 X Y Z（毫米）、A B C（°）。{_VALUES_ZH}",
        ),
        "G22": _h(
            "G22 X= Y= Z= A= B= C= D=",
            "Second point of a three-point arc that starts at the current point; G23 gives the third, then "
            "G06 DEGREE=ARC runs it.",
            "三点圆弧的第二点（起点为当前点）；G23 给出第三点，再由 G06 DEGREE=ARC 运行。",
        ),
        "G23": _h(
            "G23 X= Y= Z= A= B= C= D=",
            "Third point of a three-point arc (after G22); G06 DEGREE=ARC runs the arc to it, G06 DEGREE=n "
            "runs n° of that circle.",
            "三点圆弧的第三点（在 G22 之后）；G06 DEGREE=ARC 走到该点，G06 DEGREE=n 走该圆的 n 度。",
        ),
        "G30": _h(
            "G30 EQ01 … EQ05",
            "Memory words Un: read targets from memory (EQ01), write (EQ02), query (EQ03), memory to "
            "register (EQ04), register to memory (EQ05).",
            "存储器 Un：读取存储器内容作为目标（EQ01）、写（EQ02）、查询（EQ03）、存储器到单元（EQ04）、"
            "单元到存储器（EQ05）。",
        ),
        "G40": _h(
            "G40 X= Y= Z= A= B= C= D=",
            f"Cartesian move, point to point without acceleration, to X Y Z (mm), A B C (°). {_VALUES_EN}",
            f"无加减速的直角坐标点到点运动：走到 X Y Z（毫米）、A B C（°）。{_VALUES_ZH}",
        ),
        "G41": _h(
            "G41 X= Y= Z= A= B= C= D=",
            "Cartesian straight line with acceleration, smoothed by V141, to X Y Z (mm), A B C (°). "
            + _VALUES_EN,
            f"带加减速的直角坐标直线运动（平滑值为 V141）：走到 X Y Z（毫米）、A B C（°）。{_VALUES_ZH}",
        ),
    }
)

_INTEGER_EN = "integer; #n immediates"
_INTEGER_ZH = "整数，立即数为 #n"
_FLOAT_EN = "floating point; #n immediates"
_FLOAT_ZH = "浮点，立即数为 #n"


def _arithmetic(word: str, sign: str, en: str, zh: str, floating: bool) -> Help:
    kind_en, kind_zh = (_FLOAT_EN, _FLOAT_ZH) if floating else (_INTEGER_EN, _INTEGER_ZH)
    return _h(f"G08 {word} V1=V2{sign}V3", f"V1 = V2 {en} V3 ({kind_en}).", f"V1 = V2 {zh} V3（{kind_zh}）。")


KEYWORDS = MappingProxyType(
    {
        # G08 flow
        "ACALL": _h(
            "G08 ACALL NAME",
            "Call: runs from label NAME: to the next G08 END, then continues after this line.",
            "调用：从标签 NAME: 运行到 G08 END，然后回到本行之后继续。",
        ),
        "AJMP": _h("G08 AJMP NAME", "Jump: continue at label NAME:.", "跳转：到标签 NAME: 处继续运行。"),
        "END": _h(
            "G08 END",
            "End of a called part: back to the line after its ACALL.",
            "调用结束：回到 ACALL 之后。",
        ),
        "FLTAB": _h(
            "G08 FLTAB=#",
            "Continue in run file T_# (0–120).",
            "文件跳转：转到 T_# 号运行文件（0–120）运行。",
        ),
        "IF": _h(
            "G08 IF Va>=Vb ACALL NAME",
            "Integer comparison (>= <= == != > <, #n immediates): where true, ACALL or AJMP NAME.",
            "整数比较（>= <= == != > <，立即数为 #n）：成立时 ACALL 或 AJMP 到 NAME。",
        ),
        "IFF": _h(
            "G08 IFF Va>=Vb AJMP NAME",
            "Like IF, comparing floating-point values.",
            "与 IF 相同，按浮点数比较。",
        ),
        "IF_ELSE": _h(
            "G08 IF_ELSE Va>=Vb?ACALL X:AJMP Y",
            "Integer comparison: where true the branch before the colon runs, else the one after it.",
            "整数比较：成立时执行冒号前的分支，否则执行冒号后的分支（ACALL 为调用，AJMP 为跳转）。",
        ),
        "IF_ELSEF": _h(
            "G08 IF_ELSEF Va>=Vb?AJMP X:AJMP Y",
            "Like IF_ELSE, comparing floating-point values.",
            "与 IF_ELSE 相同，按浮点数比较。",
        ),
        "STO": _h(
            "G08 STO", "The program pauses, as after the STO button.", "程序自动暂停（如按下停止键）。"
        ),
        "EXIT": _h("G08 EXIT", "Stop the program and go to idle mode.", "退出运行，进入空闲模式。"),
        # G08 data
        "MOV": _h(
            "G08 MOV V10=#12",
            "Integer move: V10 takes #12 or another register (V10=V12).",
            "整数传送：V10 取立即数 #12 或另一单元的值（V10=V12）。",
        ),
        "MOVF": _h(
            "G08 MOVF V10=#12.5",
            "Floating-point move: V10 takes #12.5 or another register.",
            "浮点传送：V10 取立即数 #12.5 或另一单元的值。",
        ),
        "PRINT": _h("G08 PRINT V1", "Print V1 as an integer (V1=7).", "打印 V1 的值，整数形式（V1=7）。"),
        "PRINTF": _h(
            "G08 PRINTF V1",
            "Print V1 as a floating-point value (V1=12.500).",
            "打印 V1 的值，浮点形式（V1=12.500）。",
        ),
        "INT": _h("G08 INT V1", "Convert V1 from floating point to integer.", "把 V1 由浮点转换为整数。"),
        "FLOAT": _h("G08 FLOAT V1", "Convert V1 from integer to floating point.", "把 V1 由整数转换为浮点。"),
        "ADD": _arithmetic("ADD", "+", "plus", "加", False),
        "SUBB": _arithmetic("SUBB", "-", "minus", "减", False),
        "MUL": _arithmetic("MUL", "*", "times", "乘", False),
        "DIV": _arithmetic("DIV", "/", "divided by", "除以", False),
        "ADDF": _arithmetic("ADDF", "+", "plus", "加", True),
        "SUBBF": _arithmetic("SUBBF", "-", "minus", "减", True),
        "MULF": _arithmetic("MULF", "*", "times", "乘", True),
        "DIVF": _arithmetic("DIVF", "/", "divided by", "除以", True),
        "SQRT": _h(
            "G08 SQRT V1=V2",
            f"V1 = square root of V2 ({_INTEGER_EN}).",
            f"V1 = V2 的平方根（{_INTEGER_ZH}）。",
        ),
        "SQRTF": _h(
            "G08 SQRTF V1=V2", f"V1 = square root of V2 ({_FLOAT_EN}).", f"V1 = V2 的平方根（{_FLOAT_ZH}）。"
        ),
        # G06
        "SCAN": _h(
            "G06 SCAN=I | SCAN=O | SCAN=RTC",
            "Read the inputs into V144–V159 (and the sensors into V192–V207; lit 0, dark 1), the outputs "
            "into V160–V175, or the clock into V176–V179.",
            "读取输入端口值存于 V144–V159（感应器存于 V192–V207；灯亮为 0，灯灭为 1）、输出端口值存于 "
            "V160–V175，或系统时钟值存于 V176–V179。",
        ),
        "RTC": _h("G06 SCAN=RTC", "Read the clock into V176–V179.", "读取系统时钟值，存于 V176–V179。"),
        "DEGREE": _h(
            "G06 DEGREE=ARC | DEGREE=35.2",
            "Run the three-point arc of G22 and G23: to its third point (ARC), or n degrees of that circle.",
            "运行 G22、G23 给出的三点圆弧：走到第三点（ARC），或走该圆的 n 度。",
        ),
        "ARC": _h(
            "G06 DEGREE=ARC",
            "Run the three-point arc to its third point (G23).",
            "机器人走三点圆弧（到 G23 的第三点）。",
        ),
        "REPOS": _h(
            "G06 REPOS=J# | -J# | JH# | -JH#",
            "Joint # seeks its HOME sensor HM(#−1) in + (J#) or − (-J#) direction until it reads low; JH# "
            "and -JH# until it reads high. REPOS=J1 seeks HOME0.",
            "J# 轴从角度增加（J#）或减小（-J#）方向找 HOME(#−1) 感应器，直到低电平；JH#、-JH# 直到高电平。"
            "REPOS=J1 找 HOME0。",
        ),
        # G07
        "MARKPOS_HERE": _h(
            "G07 MARKPOS_HERE X1= Y1= X2= Y2=",
            "The template's two mark points (where the marks are when the program was taught).",
            "模板 MARK 点：示教时两个 MARK 点的位置。",
        ),
        "MARKPOS": _h(
            "G07 MARKPOS X1= Y1= X2= Y2=",
            "The two mark points as found now: later moves are corrected from the template's to these.",
            "匹配 MARK 点：此后的运动按模板 MARK 点到这两点的偏差修正。",
        ),
        "P": _h(
            "G07 P J#=n",
            "Calibrate joint #: set its position counter to n pulses (no motion), as the debug "
            "command P J#=n.",
            "标定 J# 轴角度：把其位置计数设为 n 个脉冲（不运动），与调试指令 P J#=n 相同。",
        ),
        # G09
        "COPYRIGHT": _h(
            "G09 COPYRIGHT",
            "The controller answers with its firmware's name and date (ROBOTANNO 180521).",
            "询问系统版本：控制器回复固件名称与日期（如 ROBOTANNO 180521）。",
        ),
        "COM2": _h(
            "G09 COM2=text | G09 COM2 10H",
            "Send the text (up to a // comment) on serial port 2, or one of the control bytes 10H 12H 13H "
            "14H 15H 18H: this controller can drive another one's COM1.",
            "COM2 口发送文字（到 // 注释为止），或控制字节 10H 12H 13H 14H 15H 18H 之一；"
            "可由此控制器向另一控制器的 COM1 发指令。",
        ),
        "ENC": _h(
            "G09 ENC…",
            "Commands for absolute-encoder servo motors (see the vendor's homing file): passed "
            "through unchecked.",
            "与绝对值伺服电机连接的专用指令（参考厂家回零文件示例）：原样传送，不作检查。",
        ),
        # G30
        "EQ01": _h(
            "G30 EQ01 J1=U30100 J2=U30120 …",
            "Read memory words into targets: each joint or axis named moves to the value in its word.",
            "读取存储器内容作为目标：所列关节或坐标走到对应存储器中的值。",
        ),
        "EQ02": _h("G30 EQ02 U30500=10", "Write a value into a memory word.", "写存储器内容。"),
        "EQ03": _h(
            "G30 EQ03 ASK=U30500",
            "Query a memory word: the controller reports its value.",
            "查询存储器内容：控制器回报其值。",
        ),
        "EQ04": _h(
            "G30 EQ04 V10=U300100", "Copy a memory word into register V10.", "把存储器内容复制到单元 V10。"
        ),
        "EQ05": _h(
            "G30 EQ05 U300100=V10", "Copy register V10 into a memory word.", "把单元 V10 复制到存储器。"
        ),
        "ASK": _h("G30 EQ03 ASK=Un", "The memory word to query.", "要查询的存储器地址。"),
    }
)

G06_OPERATIONS = MappingProxyType(
    {
        "T": _h(
            "G06 T=500 | G06 t=V400",
            "Wait that many milliseconds (500 ms; or the value of V400).",
            "延时若干毫秒（500 毫秒；或 V400 内容毫秒）。",
        ),
        "I": _h(
            "G06 I=P1.1 | G06 I=P2.0",
            "Wait until input P1 is high (.1), or P2 low (.0). Inputs P0–P15; P16–P31 are the HOME sensors, "
            "limit switches and drive alarms.",
            "等待 P1 为高电平（.1）或 P2 为低电平（.0）。输入口 P0–P15；"
            "P16–P31 为 HOME 感应器、限位开关与驱动器报警。",
        ),
        "O": _h(
            "G06 O=P1.1 | G06 O=P2.0",
            "Set output P1 high (.1) or P2 low (.0); outputs P0–P15 (not the same ports as the inputs).",
            "使输出口 P1 为高电平（.1）或 P2 为低电平（.0）；输出口 P0–P15（与输入口不同端口）。",
        ),
    }
)

SETTINGS = MappingProxyType(
    {
        "VE": _h("G07 VE=250000", "Speed, pulses per second.", "速度，脉冲每秒。"),
        "AC": _h("G07 AC=250000", "Acceleration, pulses per second squared.", "加速度，脉冲每秒平方。"),
        "DE": _h("G07 DE=250000", "Deceleration, pulses per second squared.", "减速度，脉冲每秒平方。"),
        "VPP": _h("G07 VPP=250000", "Top speed, pulses per second.", "最高速度，脉冲每秒。"),
        "VP": _h(
            "G07 VP=20 | G07 vp=V10",
            "Speed in % of the top speed: VE = VPP·VP/100 (or the value of V10).",
            "速度为最高速度的百分比：VE=VPP*VP*0.01（或 V10 单元里的值）。",
        ),
        "_h0": _h("G07 _h0=203", "Base height (mm) of the kinematic model.", "底座高度（毫米）改变。"),
        "RCM": _h(
            "G07 RCM=1 | RCM=0",
            "1: each line is echoed just before it runs; 0: not.",
            "1：打印运行指令（每行运行前回显）；0：不打印。",
        ),
        "GCM": _h(
            "G07 GCM=1 | GCM=0",
            "Teach output: 1 Cartesian (G20 X= …), 0 joints (G00 J1= …).",
            "示教输出：1 为直角坐标（G20 X= …），0 为关节坐标（G00 J1= …）。",
        ),
        "UNIT": _h("G07 UNIT=1.0", "Interpolation step of lines and arcs, mm.", "插补精度（单位 mm）。"),
    }
)

AXES = MappingProxyType(
    {
        **{
            f"J{j}": _h(
                f"J{j}=angle | J{j}'delta",
                f"Joint {j}: target angle in degrees (= absolute, ' relative).",
                f"第 {j} 轴：目标角度，单位度（= 为绝对，' 为相对）。",
            )
            for j in range(1, 7)
        },
        "X": _h(
            "X=mm",
            "Tool centre point X, mm (base frame, forward).",
            "工具中心点 X 坐标，毫米（基座坐标，向前）。",
        ),
        "Y": _h(
            "Y=mm",
            "Tool centre point Y, mm (base frame, left).",
            "工具中心点 Y 坐标，毫米（基座坐标，向左）。",
        ),
        "Z": _h(
            "Z=mm", "Tool centre point Z, mm (base frame, up).", "工具中心点 Z 坐标，毫米（基座坐标，向上）。"
        ),
        "A": _h(
            "A=°", "Orientation A: turn about the base Z axis, degrees.", "姿态 A：绕基座 Z 轴转角，度。"
        ),
        "B": _h(
            "B=°",
            "Orientation B: tilt of the tool axis from straight up (180: down), degrees.",
            "姿态 B：工具轴相对竖直向上的倾角（180 为向下），度。",
        ),
        "C": _h(
            "C=°",
            "Orientation C: turn of the tool about its own axis, degrees.",
            "姿态 C：工具绕自身轴的转角，度。",
        ),
        "D": _h("D=value", "Auxiliary axis value, carried through.", "附加轴的值。"),
        **{
            key: _h(
                f"{key}=mm",
                "A mark point coordinate of MARKPOS / MARKPOS_HERE, mm.",
                "MARKPOS / MARKPOS_HERE 的 MARK 点坐标，毫米。",
            )
            for key in ("X1", "Y1", "X2", "Y2")
        },
    }
)

LABEL = _h(
    "G08 NAME:",
    "A label: the target of ACALL and AJMP. Shorter than 15 bytes, nothing after it on its line "
    "(no comment).",
    "标签：ACALL、AJMP 的目标。标签长度需小于 15 个字节，标签后面禁止加注释。",
)

# --- a token in its line ---------------------------------------------------------------------------

_INSTRUCTION = TokenKind.INSTRUCTION


def keyword_help(word: str) -> Help | None:
    """The help of an instruction code or keyword as the lexer normalises it (G06, MOV, EQ01, ENCxx)."""
    upper = word.upper()
    found = INSTRUCTIONS.get(upper) or KEYWORDS.get(upper)
    if found is None and upper.startswith("ENC"):
        found = KEYWORDS["ENC"]
    return found


def help_at(tokens: Sequence[Token], index: int) -> Help | Text | None:
    """The help of `tokens[index]` in its line: the form of an instruction (`G06` before `T=` is the wait),
    a keyword, a setting, an axis, a label, a register, a memory word, a port; None for anything else."""
    token = tokens[index]
    kind = token.kind
    if kind is TokenKind.REGISTER:
        return register_help(int(token.value))  # type: ignore[arg-type]
    if kind is TokenKind.MEMORY:
        return memory_help(int(token.value))  # type: ignore[arg-type]
    if kind is TokenKind.LABEL_DEF:
        return LABEL
    if kind is TokenKind.LABEL_REF and index > 0:
        return keyword_help(str(tokens[index - 1].value))
    instruction = _instruction_before(tokens, index)
    if kind is _INSTRUCTION:
        operation = tokens[index + 1] if index + 1 < len(tokens) else None
        if operation is not None and operation.kind is not _INSTRUCTION:
            form = _form(str(token.value), operation)
            if form is not None:
                return form
        return keyword_help(str(token.value))
    if kind is TokenKind.KEYWORD:
        return keyword_help(str(token.value))
    if kind is TokenKind.AXIS:
        value = str(token.value)
        if instruction == "G06" and index >= 1 and tokens[index - 1].kind is _INSTRUCTION:
            return G06_OPERATIONS.get(value)
        if instruction == "G06" and index >= 2 and tokens[index - 2].value == "SCAN":
            return KEYWORDS["SCAN"]
        if instruction == "G07" and value in SETTINGS:
            return SETTINGS[value]
        return AXES.get(value)
    if kind is TokenKind.PORT and index >= 2 and tokens[index - 2].kind is TokenKind.AXIS:
        key = tokens[index - 2].value
        if key in ("I", "O"):
            return port_help(token.text, output=key == "O")
    return None


def _instruction_before(tokens: Sequence[Token], index: int) -> str | None:
    for i in range(index, -1, -1):
        if tokens[i].kind is _INSTRUCTION:
            return str(tokens[i].value)
    return None


def _form(code: str, operation: Token) -> Help | None:
    """The help of the form an operation gives a group instruction: `G06 T=`, `G07 VE=`, `G08 MOV` …"""
    value = str(operation.value)
    if operation.kind is TokenKind.LABEL_DEF and code == "G08":
        return LABEL
    if operation.kind is TokenKind.AXIS:
        if code == "G06":
            return G06_OPERATIONS.get(value)
        if code == "G07":
            return SETTINGS.get(value)
        return None
    if operation.kind is TokenKind.KEYWORD and code in ("G06", "G07", "G08", "G09", "G30"):
        return keyword_help(value)
    return None
