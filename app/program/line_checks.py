"""What one line says by itself: P003 P004 P005 P011–P016 P019–P021, and the parse errors of its nodes."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from app.findings import Text
from app.program import instructions as ins
from app.program.parsed import ParsedLine

LABEL_MAX_BYTES = 14  # "shorter than 15 bytes"
REGISTER_MAX = 511
UNASSIGNED_REGISTERS = ((128, 139), (208, 255), (272, 287), (304, 399))
CONTROLLER_REGISTERS = (
    (140, 140, "the speed timing value", "速度定时值"),
    (143, 143, "the running pulse width", "运行脉宽"),
    (144, 159, "the inputs after SCAN=I", "SCAN=I 读入的输入口"),
    (176, 179, "the clock after SCAN=RTC", "SCAN=RTC 读入的时钟"),
    (180, 182, "the live state of the STA/STO/RST buttons", "STA/STO/RST 按键的实时值"),
    (192, 197, "the HOME sensors", "HOME 感应器"),
    (198, 203, "the limit switches", "限位开关"),
    (204, 207, "the drive alarms", "驱动器报警"),
)
INPUT_PORTS = 32  # I=P0 … P31
OUTPUT_PORTS = 16  # O=P0 … P15
RUN_FILE_MAX = 120
# Below this a register is the program's own, and nothing is said of it.
_FIRST_SPECIAL_REGISTER = min(low for low, *_ in (*UNASSIGNED_REGISTERS, *CONTROLLER_REGISTERS))


@dataclass(frozen=True, slots=True)
class Repair:
    """A fix before it has a line number: replace columns [start, end) (0-based) of the line."""

    start: int
    end: int
    replacement: str
    description: Text


@dataclass(frozen=True, slots=True)
class LineFinding:
    """A finding that the text of one line alone gives, before it has a line number."""

    code: str
    start: int  # 0-based column
    message: Text
    repair: Repair | None = None


def replace_text(replacement: str) -> Text:
    return Text(f"replace with `{replacement}`", f"替换为 `{replacement}`")


def line_findings(line: ParsedLine, encoding: str) -> tuple[LineFinding, ...]:
    """The findings of one line in order of its text; `encoding` measures labels in bytes (P004)."""
    out = [_fullwidth(t.text, str(t.value), t.start, t.end) for t in line.fullwidth]
    for instruction in line.instructions:
        kind = type(instruction)
        if kind is ins.JointMove or kind is ins.CartesianMove or kind is ins.ArcPoint:
            _target_findings(instruction, out)  # type: ignore[arg-type]
        elif kind is ins.Label:
            out += _label_findings(instruction, line, encoding)  # type: ignore[arg-type]
        else:
            out += _instruction_findings(instruction, line, encoding)
    return tuple(out)


def _fullwidth(text: str, ascii_text: str, start: int, end: int) -> LineFinding:
    shown = "".join("U+3000" if c == "\u3000" else c for c in text)
    ascii_shown = ascii_text.replace(" ", "space")
    return LineFinding(
        "P003",
        start,
        Text(
            f"full-width `{shown}` where ASCII `{ascii_shown}` is meant (switch the input method to English)",
            f"全角字符 `{shown}` 应为半角 `{ascii_shown}`（请把输入法切换为英文）",
        ),
        Repair(
            start, end, ascii_text, Text(f"replace with ASCII `{ascii_shown}`", f"替换为半角 `{ascii_shown}`")
        ),
    )


def _instruction_findings(
    instruction: ins.Instruction, line: ParsedLine, encoding: str
) -> Iterator[LineFinding]:
    kind = type(instruction)
    if kind is ins.Invalid:
        bad: ins.Invalid = instruction  # type: ignore[assignment]
        if bad.replacement is None:
            yield LineFinding(bad.code, bad.start, bad.message)
        else:
            repair = Repair(bad.start, bad.end, bad.replacement, replace_text(bad.replacement))
            yield LineFinding(bad.code, bad.start, bad.message, repair)
        return
    if kind is ins.Label:
        yield from _label_findings(instruction, line, encoding)  # type: ignore[arg-type]
        return
    if kind is ins.UndefinedInstruction:
        code = instruction.code  # type: ignore[union-attr]
        yield LineFinding(
            "P015",
            instruction.start,
            Text(
                f"{code} is listed by the vendor without a definition: what it does is unknown",
                f"{code} 在厂家文档中只列出而无说明：其作用未知",
            ),
        )
        return
    if kind is ins.MemoryRead:
        found: list[LineFinding] = []
        _target_findings(instruction, found)  # type: ignore[arg-type]
        yield from found
    elif kind is ins.MarkPosition:
        yield from _duplicates((e.key, e.start) for e in instruction.entries)  # type: ignore[union-attr]
    yield from _value_findings(instruction)
    for register, written in _register_uses(instruction):
        if register.index >= _FIRST_SPECIAL_REGISTER:
            yield from _register_findings(register, written)


def _label_findings(label: ins.Label, line: ParsedLine, encoding: str) -> Iterator[LineFinding]:
    size = len(label.name.encode(encoding, "replace"))
    if size > LABEL_MAX_BYTES:
        yield LineFinding(
            "P004",
            label.start,
            Text(
                f"label `{label.name}` is {size} bytes long: a label must be shorter than 15 bytes",
                f"标签 `{label.name}` 长 {size} 个字节：标签长度需小于 15 个字节",
            ),
        )
    if line.comment_start is not None:
        yield LineFinding(
            "P005",
            line.comment_start,
            Text(
                "no comment may follow a label: put it on a line of its own",
                "标签后面禁止加注释：请把注释放在单独一行",
            ),
            # from the label's colon on: the blanks before the comment go with it
            Repair(label.end + 1, len(line.text), "", Text("remove the comment", "删除注释")),
        )


def _target_findings(
    move: ins.JointMove | ins.CartesianMove | ins.ArcPoint | ins.MemoryRead, out: list[LineFinding]
) -> None:
    """P019, P016 and the registers (P011) of a motion line: the commonest line, so kept direct."""
    targets = move.targets
    if len(targets) > 1 and len({t.axis for t in targets}) < len(targets):
        out += _duplicates((t.axis, t.start) for t in targets)
    for target in targets:
        value = target.value
        if type(value) is ins.Register and value.index >= _FIRST_SPECIAL_REGISTER:
            out += _register_findings(value, False)
    kind = type(move)
    if kind is ins.CartesianMove or kind is ins.ArcPoint:
        named = {t.axis for t in targets}
        if len(named) < 6 or not named.issuperset(ins.POSE_AXES):
            missing = [a.value for a in ins.POSE_AXES if a not in named]
            if missing:
                code = move.motion.value  # type: ignore[union-attr]
                out.append(
                    LineFinding(
                        "P016",
                        move.start,
                        Text(
                            f"{code} needs all of X Y Z A B C: {' '.join(missing)} missing",
                            f"{code} 需要 X Y Z A B C 全部给出：缺少 {' '.join(missing)}",
                        ),
                    )
                )


def _duplicates(keys: Iterable[tuple[str, int]]) -> Iterator[LineFinding]:
    seen: set[str] = set()
    for key, start in keys:
        if key in seen:
            yield LineFinding(
                "P019",
                start,
                Text(f"`{key}` is given twice in one instruction", f"同一条指令中 `{key}` 出现了两次"),
            )
        seen.add(key)


def _value_findings(instruction: ins.Instruction) -> Iterator[LineFinding]:
    kind = type(instruction)
    if kind is ins.WaitInput or kind is ins.SetOutput:
        port = instruction.port  # type: ignore[union-attr]
        inputs = kind is ins.WaitInput
        count = INPUT_PORTS if inputs else OUTPUT_PORTS
        if port.number >= count:
            what_en, what_zh = ("input", "输入") if inputs else ("output", "输出")
            yield LineFinding(
                "P013",
                port.start,
                Text(
                    f"{what_en} port P{port.number} does not exist: {what_en}s are P0–P{count - 1}",
                    f"{what_zh}口 P{port.number} 不存在：{what_zh}口为 P0–P{count - 1}",
                ),
            )
    elif kind is ins.FileJump:
        slot = ins.constant(instruction.slot)  # type: ignore[union-attr]
        if slot is not None and not (float(slot).is_integer() and 0 <= slot <= RUN_FILE_MAX):
            yield LineFinding(
                "P014",
                instruction.slot.start,  # type: ignore[union-attr]
                Text(
                    f"run file T_{_number(slot)} does not exist: FLTAB takes 0–120",
                    f"运行文件 T_{_number(slot)} 不存在：FLTAB 的范围为 0–120",
                ),
            )
    elif kind is ins.Setting:
        yield from _setting_findings(instruction)  # type: ignore[arg-type]
    elif kind is ins.Wait:
        duration = ins.constant(instruction.duration)  # type: ignore[union-attr]
        if duration is not None and duration < 0:
            yield LineFinding(
                "P020",
                instruction.duration.start,  # type: ignore[union-attr]
                Text(
                    f"a wait of {_number(duration)} ms: T= must not be negative",
                    f"延时 {_number(duration)} 毫秒：T= 不能为负",
                ),
            )
    elif kind is ins.Arithmetic:
        right = instruction.right  # type: ignore[union-attr]
        if instruction.op is ins.ArithmeticOp.DIVIDE and type(right) is ins.Immediate and right.value == 0:  # type: ignore[union-attr]
            yield LineFinding(
                "P021", right.start, Text("division by the immediate zero `#0`", "除数为立即数零 `#0`")
            )


def _setting_findings(setting: ins.Setting) -> Iterator[LineFinding]:
    value = ins.constant(setting.value)
    if value is None:
        return
    name = setting.name
    rule: tuple[str, str] | None = None
    if name is ins.SettingName.VP and not 1 <= value <= 100:
        rule = ("VP is a percentage of VPP: 1–100", "VP 为 VPP 的百分比：1–100")
    elif name in (ins.SettingName.RCM, ins.SettingName.GCM) and value not in (0, 1):
        rule = (f"{name.value} is 0 or 1", f"{name.value} 只能为 0 或 1")
    elif name is ins.SettingName.UNIT and not value > 0:
        rule = ("UNIT, the interpolation step in mm, must be above 0", "UNIT（插补精度，毫米）必须大于 0")
    if rule is not None:
        yield LineFinding(
            "P020",
            setting.value.start,
            Text(
                f"{name.value}={_number(value)} is out of range: {rule[0]}",
                f"{name.value}={_number(value)} 超出范围：{rule[1]}",
            ),
        )


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() and abs(value) < 1e15 else str(value)


def _register_uses(instruction: ins.Instruction) -> Iterator[tuple[ins.Register, bool]]:
    """Every register an instruction names, with whether it writes it."""
    kind = type(instruction)
    values: tuple[object, ...] = ()
    if kind is ins.Move or kind is ins.SquareRoot:
        yield instruction.dest, True  # type: ignore[union-attr]
        values = (instruction.source,)  # type: ignore[union-attr]
    elif kind is ins.Arithmetic:
        yield instruction.dest, True  # type: ignore[union-attr]
        values = (instruction.left, instruction.right)  # type: ignore[union-attr]
    elif kind is ins.Convert or kind is ins.MemoryToRegister:
        yield instruction.register, True  # type: ignore[union-attr]
    elif kind is ins.Print or kind is ins.RegisterToMemory:
        values = (instruction.register,)  # type: ignore[union-attr]
    elif kind is ins.IfThen or kind is ins.IfElse:
        values = (instruction.condition.left, instruction.condition.right)  # type: ignore[union-attr]
    elif kind is ins.Wait:
        values = (instruction.duration,)  # type: ignore[union-attr]
    elif kind is ins.RunArc:
        values = (instruction.degrees,)  # type: ignore[union-attr]
    elif kind in (ins.Setting, ins.CalibrateJoint, ins.MemoryWrite):
        values = (instruction.value,)  # type: ignore[union-attr]
    elif kind is ins.FileJump:
        values = (instruction.slot,)  # type: ignore[union-attr]
    elif kind is ins.MarkPosition:
        values = tuple(e.value for e in instruction.entries)  # type: ignore[union-attr]
    for value in values:
        if type(value) is ins.Register:
            yield value, False  # type: ignore[misc]


def _register_findings(register: ins.Register, written: bool) -> Iterator[LineFinding]:
    index = register.index
    if index > REGISTER_MAX:
        yield LineFinding(
            "P011",
            register.start,
            Text(
                f"register V{index} does not exist: registers are V0–V511",
                f"单元 V{index} 不存在：单元为 V0–V511",
            ),
        )
        return
    for low, high in UNASSIGNED_REGISTERS:
        if low <= index <= high:
            yield LineFinding(
                "P011",
                register.start,
                Text(
                    f"register V{index} is not assigned by the controller (V{low}–V{high} are unused); "
                    "programs have V0–V127 and V400–V511",
                    f"单元 V{index} 未被控制器分配（V{low}–V{high} 未使用）；用户单元为 V0–V127、V400–V511",
                ),
            )
            return
    if not written:
        return
    for low, high, what_en, what_zh in CONTROLLER_REGISTERS:
        if low <= index <= high:
            yield LineFinding(
                "P012",
                register.start,
                Text(
                    f"V{index} holds {what_en}: the controller writes it, a program should not",
                    f"V{index} 存放{what_zh}：由控制器写入，程序不应写它",
                ),
            )
            return
