"""What a register (`Vn`, section 6), a memory word (`Un`) and an I/O port operand are, in English and
Chinese: the tooltips over operands, beside `instruction_help` for instructions and keywords."""

from __future__ import annotations

from types import MappingProxyType

from app.findings import Text
from app.program.line_checks import CONTROLLER_REGISTERS, REGISTER_MAX, UNASSIGNED_REGISTERS

# (low, high, English, Chinese): `{n}` is the register's offset in its range, `{p}` a port number.
_REGISTER_RANGES = (
    (0, 127, "free for programs", "用户运算单元，程序可自由使用"),
    (140, 140, "the speed timing value (the controller writes it)", "速度定时值（控制器自动更改）"),
    (
        141,
        141,
        "the smoothing value of G41 and G06 DEGREE (the program sets it)",
        "G41、G06 DEGREE 的平滑值（停止速度，人为修改）",
    ),
    (
        142,
        142,
        "the pulse-width threshold, 4–400 (the program sets it; _prmTPUL)",
        "脉宽阀值，范围 4~400（人为修改；_prmTPUL）",
    ),
    (
        143,
        143,
        "the running pulse width, 0–400 (the controller writes it)",
        "运行脉宽，范围 0~400（自动修改）",
    ),
    (
        144,
        159,
        "input i{n:02d} (P{n}) after G06 SCAN=I: 0 lit, 1 dark",
        "G06 SCAN=I 读入的输入口 i{n:02d}（P{n}）：灯亮 0，灯灭 1",
    ),
    (160, 175, "output O{n:02d} (P{n}) after G06 SCAN=O", "G06 SCAN=O 读入的输出口 O{n:02d}（P{n}）"),
    (
        176,
        179,
        "clock value {n} of 4 after G06 SCAN=RTC",
        "G06 SCAN=RTC 读入的系统时钟值（第 {n} 个，共 4 个）",
    ),
    (180, 180, "the STA button, live", "STA 按键实时值"),
    (181, 181, "the STO button, live", "STO 按键实时值"),
    (182, 182, "the RST button, live", "RST 按键实时值"),
    (183, 183, "the STA button, latched (the program clears it)", "STA 按键记忆值（由程序清除）"),
    (184, 184, "the STO button, latched (the program clears it)", "STO 按键记忆值（由程序清除）"),
    (185, 185, "the RST button, latched (the program clears it)", "RST 按键记忆值（由程序清除）"),
    (
        186,
        186,
        "1: inputs i03/i04 cancel the running instruction (default 0: off)",
        "1：输入口 i03 或 i04 作指令取消（默认 0：不启用）",
    ),
    (
        187,
        187,
        "0: limit switches and drive alarms active (default 1: inactive)",
        "0：限位与伺服报警启用（默认 1：不启用）",
    ),
    (188, 188, "0: soft limits active (default 1: inactive)", "0：软限位停止启用（默认 1：不启用）"),
    (189, 189, "0: input capture active (default 1: inactive)", "0：输入信号捕获启用（默认 1：不启用）"),
    (192, 197, "HOME sensor HM{n} (P{p}) after G06 SCAN=I", "G06 SCAN=I 读入的 HOME 感应器 HM{n}（P{p}）"),
    (198, 203, "limit switch LP{n} (P{p}) after G06 SCAN=I", "G06 SCAN=I 读入的限位开关 LP{n}（P{p}）"),
    (204, 207, "drive alarm ALM{n} (P{p}) after G06 SCAN=I", "G06 SCAN=I 读入的驱动器报警 ALM{n}（P{p}）"),
    (
        256,
        271,
        "capture enable of input i{n:02d} (1: on; needs V189=0)",
        "输入口 i{n:02d} 捕获使能（1：打开；V189=0 生效）",
    ),
    (
        288,
        303,
        "capture duration of input i{n:02d}, ms (the program clears it)",
        "输入口 i{n:02d} 捕获时长，毫秒（需程序清零）",
    ),
    (400, 511, "free for programs", "用户运算单元，程序可自由使用"),
)
# The first port of each range above whose ports are not its offsets (the sensors are P16–P31).
_FIRST_PORT = MappingProxyType({192: 16, 198: 22, 204: 28})
_READ_ONLY = tuple((low, high) for low, high, *_ in CONTROLLER_REGISTERS)


def register_help(index: int) -> Text:
    """What register V`index` is (section 6): free, a system register (read-only where the controller
    writes it), unassigned, or not there at all."""
    name = f"V{index}"
    if index > REGISTER_MAX:
        return Text(
            f"{name}: no such register (V0–V{REGISTER_MAX})", f"{name}：不存在（单元为 V0–V{REGISTER_MAX}）"
        )
    for low, high in UNASSIGNED_REGISTERS:
        if low <= index <= high:
            return Text(
                f"{name}: not assigned by the controller (V{low}–V{high}); "
                "programs have V0–V127 and V400–V511",
                f"{name}：控制器未分配（V{low}–V{high}）；用户单元为 V0–V127、V400–V511",
            )
    for low, high, en, zh in _REGISTER_RANGES:
        if low <= index <= high:
            n = index - low
            port = _FIRST_PORT.get(low, 0) + n
            en, zh = en.format(n=n, p=port), zh.format(n=n, p=port)
            if any(a <= index <= b for a, b in _READ_ONLY):
                return Text(
                    f"{name}: {en}. Read-only system register: a program should not write it.",
                    f"{name}：{zh}。只读系统单元：程序不应写它。",
                )
            if low in (0, 400):
                return Text(f"{name}: {en} (V0–V127, V400–V511).", f"{name}：{zh}（V0–V127、V400–V511）。")
            return Text(f"{name}: {en}. System register.", f"{name}：{zh}。系统单元。")
    return Text(f"{name}: not described by the vendor", f"{name}：厂家未说明")


def memory_help(address: int) -> Text:
    return Text(
        f"U{address}: a memory word of the controller, read and written by G30 EQ01–EQ05 only.",
        f"U{address}：控制器的存储器，只能由 G30 EQ01–EQ05 读写。",
    )


def port_help(port: str, output: bool) -> Text:
    """`P1.1` after `O=` (output) or `I=` (input): the port and the level."""
    number, _, level = port.upper().removeprefix("P").partition(".")
    high = level == "1"
    if output:
        return Text(
            f"{port}: output P{number} set {'high' if high else 'low'}",
            f"{port}：输出口 P{number} 置为{'高' if high else '低'}电平",
        )
    return Text(
        f"{port}: wait until input P{number} is {'high' if high else 'low'}",
        f"{port}：等待输入口 P{number} 为{'高' if high else '低'}电平",
    )
