"""What each listed key of Parameter.ini means to a technician: group, label, meaning, unit, range."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from app.findings import Text
from app.robot.params.document import vendor_document
from app.robot.params.model import JOINTS, LISTED_KEYS
from app.robot.params.ranges import rule_in_words


class GroupId(Enum):
    """The groups of the form, in the order it shows them (protocol.md section 7)."""

    DH = "dh"
    MOTOR_DIR = "motor_dir"
    JOINT_PUL = "joint_pul"
    VELOCITY = "velocity"
    MODE = "mode"
    REPOS = "repos"
    LIMIT = "limit"
    IRQ = "irq"


@dataclass(frozen=True)
class FieldInfo:
    """One key as the form explains it. `choices` maps a flag's or direction's value text to plain words."""

    key: str
    group: GroupId
    label: Text
    meaning: Text
    unit: str
    range: Text | None
    default: str | None
    choices: tuple[tuple[str, Text], ...] = ()


_GROUP_OF_SECTION = {
    "DH_PARAMETER": GroupId.DH,
    "MOTOR_DIR": GroupId.MOTOR_DIR,
    "JOINT_PUL": GroupId.JOINT_PUL,
    "VELOCITY": GroupId.VELOCITY,
    "MODE": GroupId.MODE,
    "REPOS": GroupId.REPOS,
    "LIMIT": GroupId.LIMIT,
    "IRQ": GroupId.IRQ,
}

_GROUP_TITLES = {
    GroupId.DH: Text("DH parameters (arm lengths)", "DH 参数（臂长）"),
    GroupId.MOTOR_DIR: Text("Motor directions", "电机方向"),
    GroupId.JOINT_PUL: Text("Pulses per revolution", "每圈脉冲数"),
    GroupId.VELOCITY: Text("Velocity", "速度"),
    GroupId.MODE: Text("Mode", "模式"),
    GroupId.REPOS: Text("Power-on angles", "上电角度"),
    GroupId.LIMIT: Text("Soft limits", "软件限位"),
    GroupId.IRQ: Text("Interrupts and safety", "中断与安全"),
}

# Every length feeds the kinematic model (protocol.md section 8): Cartesian moves and the Cartesian
# teach output are computed from it, so a wrong length sends G21/G41 moves to wrong places.
_DH_EFFECT = Text(
    " Cartesian moves (G21, G41) and Cartesian positions are computed from it.",
    "直角坐标运动（G21、G41）和直角坐标位置都由它计算。",
)
_DH: dict[str, tuple[Text, Text]] = {
    "_h0": (
        Text("Base height, base to J2", "底座高度（底座到 J2）"),
        Text(
            "Height of J2's axis above the base's mounting face. The vendor allows a virtual value: "
            "it raises or lowers every Cartesian position by the same amount.",
            "J2 轴线到底座安装面的高度。厂家允许填虚拟值：所有直角坐标位置的高度随之整体升降。",
        ),
    ),
    "_d1": (
        Text("J1 to J2 offset", "J1 到 J2 的偏距"),
        Text(
            "How far J2's axis lies forward of J1's axis (the turning axis of the base).",
            "J2 轴线在 J1 轴线（底座旋转轴）前方的水平距离。",
        ),
    ),
    "_h2": (
        Text("Upper arm length, J2 to J3", "大臂长度（J2 到 J3）"),
        Text(
            "Distance from J2's axis to J3's axis along the upper arm.", "沿大臂从 J2 轴线到 J3 轴线的距离。"
        ),
    ),
    "_d3": (
        Text("Forearm offset, J3 to J4", "小臂偏距（J3 到 J4）"),
        Text(
            "How far the forearm's own axis (J4) lies from J3's axis, across the forearm.",
            "小臂自身轴线（J4）与 J3 轴线之间的横向距离。",
        ),
    ),
    "_h4": (
        Text("Forearm length, J3 to the wrist (J5)", "小臂长度（J3 到腕部 J5）"),
        Text(
            "Distance along the forearm from J3 to the wrist centre, where J5 turns.",
            "沿小臂从 J3 到腕部中心（J5 旋转处）的距离。",
        ),
    ),
    "_h5": (
        Text("Wrist to flange, J5 to J6", "腕部到法兰（J5 到 J6）"),
        Text(
            "Distance from the wrist centre (J5) to the tool flange, where J6 turns.",
            "腕部中心（J5）到工具法兰（J6 旋转处）的距离。",
        ),
    ),
    "_d6": (
        Text("Tool length, flange to tool tip", "工具长度（法兰到工具端点）"),
        Text(
            "Distance from the flange to the tool centre point. The vendor allows a virtual value: "
            "set it to the tool that is mounted.",
            "法兰到工具中心点的距离。厂家允许填虚拟值：按实际安装的工具填写。",
        ),
    ),
}

_VELOCITY: dict[str, tuple[Text, Text]] = {
    "_ac": (
        Text("Acceleration", "加速度"),
        Text(
            "How quickly the motors speed up at the start of a move (the same as G07 AC=).",
            "运动开始时电机加速的快慢（与 G07 AC= 相同）。",
        ),
    ),
    "_de": (
        Text("Deceleration", "减速度"),
        Text(
            "How quickly the motors slow down at the end of a move (the same as G07 DE=).",
            "运动结束时电机减速的快慢（与 G07 DE= 相同）。",
        ),
    ),
    "_vpp": (
        Text("Full speed (VPP)", "满高速（VPP）"),
        Text(
            "The top speed of the motors. The running speed VE is _vp percent of it: VE = VPP·VP/100.",
            "电机的最高速度。运行速度 VE 为它的 _vp 百分比：VE = VPP·VP/100。",
        ),
    ),
    "_vp": (
        Text("Speed percentage (VP)", "速度百分比（VP）"),
        Text(
            "The running speed VE as a percentage of _vpp (VE = VPP·VP/100); a program can change it "
            "with G07 VP=.",
            "运行速度 VE 占 _vpp 的百分比（VE = VPP·VP/100）；程序可用 G07 VP= 修改。",
        ),
    ),
}

_JOINT_CHOICES = (("1", Text("forward", "正向")), ("-1", Text("reversed", "反向")))


def _mode_fields() -> dict[str, tuple[Text, Text, tuple[tuple[str, Text], ...]]]:
    return {
        "_pve": (
            Text("Unused (_pve)", "未用（_pve）"),
            Text(
                "The vendor marks this value unused; the controller ignores it. It is kept as it is.",
                "厂家注明此值未用，控制器不读取它；原样保留。",
            ),
            (),
        ),
        "_getCodeMode": (
            Text("Teach output", "示教输出"),
            Text(
                "Whether a position taught in debug mode is reported as six joint angles (0) or as "
                "Cartesian X Y Z A B C (1); the same as G07 GCM=.",
                "调试模式下示教的位置以六个关节角度（0）还是直角坐标 X Y Z A B C（1）输出；"
                "与 G07 GCM= 相同。",
            ),
            (
                ("0", Text("teach output: joint angles", "示教输出：关节角度")),
                ("1", Text("teach output: Cartesian", "示教输出：直角坐标")),
            ),
        ),
        "_runCodeMode": (
            Text("Echo program lines", "打印运行指令"),
            Text(
                "Whether the controller prints each program line just before it runs it (1); the same "
                "as G07 RCM=. The application follows a running program by this echo.",
                "控制器是否在执行每行程序前将其打印出来（1）；与 G07 RCM= 相同。"
                "本软件靠这些回显跟踪运行中的程序。",
            ),
            (
                ("0", Text("program lines: not echoed", "运行指令：不打印")),
                ("1", Text("program lines: echoed", "运行指令：打印")),
            ),
        ),
        "_prmTPUL": (
            Text("Pulse-width threshold (V142)", "脉宽阈值（V142）"),
            Text(
                "The limit for the widest step pulse the controller uses while it adjusts the pulse "
                "width in motion (register V142, set by hand; V143 is the width in use).",
                "控制器在运动中调节脉冲宽度时的最大宽度阈值（寄存器 V142，人为设定；V143 为当前运行脉宽）。",
            ),
            (),
        ),
        "_prmVLIM": (
            Text("G41 smoothing value (V141)", "G41 平滑值（V141）"),
            Text(
                "Smoothing of G41 and G06 DEGREE moves: the stop speed they slow down to (register V141, "
                "set by hand).",
                "G41 与 G06 DEGREE 运动的平滑值，即减速到的停止速度（寄存器 V141，人为设定）。",
            ),
            (),
        ),
    }


def _irq_fields() -> dict[str, tuple[Text, Text, tuple[tuple[str, Text], ...]]]:
    return {
        "_iIRQ": (
            Text("Limit switches and drive alarms", "限位开关与驱动器报警"),
            Text(
                "Whether the limit-switch inputs and the servo drives' alarm signals stop the arm "
                "(register V187). 0: on, a switch or an alarm stops the motion; 1: off, they are ignored.",
                "限位开关输入和伺服驱动器报警信号是否停止机械臂（寄存器 V187）。"
                "0：启用，限位或报警时停止运动；1：关闭，忽略这些信号。",
            ),
            (
                (
                    "0",
                    Text("limit switches and drive alarms: stop the arm", "限位开关与驱动器报警：停止机械臂"),
                ),
                ("1", Text("limit switches and drive alarms: ignored", "限位开关与驱动器报警：忽略")),
            ),
        ),
        "_sIRQ": (
            Text("Soft limits", "软件限位"),
            Text(
                "Whether the controller stops each joint at its soft limits _sLn/_sLp (register V188). "
                "0: enforced; 1: not enforced, a joint can be driven past them.",
                "控制器是否在软件限位 _sLn/_sLp 处停止各关节（寄存器 V188）。"
                "0：启用；1：不启用，关节可越过限位。",
            ),
            (
                ("0", Text("soft limits: enforced", "软件限位：启用")),
                ("1", Text("soft limits: not enforced", "软件限位：不启用")),
            ),
        ),
        "_flagSoftRst": (
            Text("Reset by 0x18", "串口重启控制器（0x18）"),
            Text(
                "Whether the byte 0x18 resets the controller through output o14, a relay wired to the "
                "controller's reset (needs that relay and firmware 180521 or later). With 1 the emergency "
                "stop adds 0x18 after the stop bytes; with 0 it sends the stop bytes only.",
                "字节 0x18 是否通过输出口 o14（接到控制器复位端的继电器）重启控制器（需要该继电器及 180521 "
                "或更新的固件）。为 1 时急停在停止字节之后再发送 0x18；为 0 时只发送停止字节。",
            ),
            (
                (
                    "0",
                    Text(
                        "0x18 reset: off, the emergency stop sends stop bytes only",
                        "0x18 重启：关闭，急停只发送停止字节",
                    ),
                ),
                (
                    "1",
                    Text(
                        "0x18 reset: on, the emergency stop also resets the controller",
                        "0x18 重启：启用，急停同时重启控制器",
                    ),
                ),
            ),
        ),
        "_brkMotorEn": (
            Text("Motor brake", "抱闸"),
            Text(
                "Whether the brake holds the joints while the servo is off (1). With 0 nothing holds a "
                "joint with the servo off: an arm can sag or fall under its own weight.",
                "伺服关闭时抱闸是否锁住关节（1）。为 0 时伺服关闭后关节无制动：机械臂可能因自重下垂或跌落。",
            ),
            (
                ("0", Text("brake: not used", "抱闸：不使用")),
                ("1", Text("brake: holds the joints while the servo is off", "抱闸：伺服关闭时锁住关节")),
            ),
        ),
    }


def _build() -> dict[str, FieldInfo]:
    vendor = vendor_document()
    texts: dict[str, tuple[Text, Text, tuple[tuple[str, Text], ...]]] = {}
    for key, (label, meaning) in _DH.items():
        texts[key] = (label, Text(meaning.en + _DH_EFFECT.en, meaning.zh + _DH_EFFECT.zh), ())
    for j in range(1, JOINTS + 1):
        texts[f"_dir{j}"] = (
            Text(f"J{j} motor direction", f"J{j} 电机方向"),
            Text(
                f"Flips the direction signal J{j}'s driver gets: set it so that a positive jog turns J{j} "
                "its positive way. Angles and position counters do not change with it.",
                f"翻转 J{j} 驱动器的方向信号：应使正向点动时 J{j} 朝正方向转动。角度和位置计数不受它影响。",
            ),
            _JOINT_CHOICES,
        )
        texts[f"_j{j}pul"] = (
            Text(f"J{j} pulses per revolution", f"J{j} 每圈脉冲数"),
            Text(
                f"Pulses for one full turn of J{j} (motor steps × driver microsteps × gear ratio). Every "
                f"angle of J{j} is converted with it: a wrong value turns J{j} further or less than "
                "commanded.",
                f"J{j} 转一整圈所需的脉冲数（电机步数 × 驱动器细分 × 减速比）。J{j} 的所有角度都按它换算："
                f"值不对时 J{j} 转动的角度与指令不符。",
            ),
            (),
        )
        texts[f"_rePosJ{j}"] = (
            Text(f"J{j} power-on angle", f"J{j} 上电角度"),
            Text(
                f"The angle the controller takes J{j} to be at when it starts or is reset: its position "
                "counter starts here wherever the arm stands, so park the arm in this pose before power-off.",
                f"控制器上电或复位时认定的 J{j} 角度：无论机械臂实际位置如何，位置计数都从此开始，"
                "所以断电前应让机械臂停在此姿态。",
            ),
            (),
        )
    for key, (label, meaning) in _VELOCITY.items():
        texts[key] = (label, meaning, ())
    texts.update(_mode_fields())
    texts.update(_irq_fields())
    for j in range(JOINTS):
        for prefix, en, zh, far_en, far_zh in (
            ("_sLp", "positive", "正向", "Largest", "最大"),
            ("_sLn", "negative", "负向", "Smallest", "最小"),
        ):
            texts[f"{prefix}{j}"] = (
                Text(f"J{j + 1} {en} soft limit", f"J{j + 1} {zh}软件限位"),
                Text(
                    f"{far_en} angle J{j + 1} may reach. The controller stops the joint there while soft "
                    "limits are enforced (_sIRQ=0); the application's jog pad and program checker keep to "
                    "it as well.",
                    f"J{j + 1} 允许到达的{far_zh}角度。软件限位启用（_sIRQ=0）时控制器在此停止该关节；"
                    "本软件的点动和程序检查也遵守它。",
                ),
                (),
            )
    return {
        spec.key: FieldInfo(
            key=spec.key,
            group=_GROUP_OF_SECTION[spec.section],
            label=texts[spec.key][0],
            meaning=texts[spec.key][1],
            unit=spec.unit,
            range=rule_in_words(spec.key),
            default=_STATED_DEFAULTS.get(spec.key, vendor.get(spec.key)),
            choices=texts[spec.key][2],
        )
        for spec in LISTED_KEYS
    }


# Where the vendor's comments state a default, it is that (its example file sets _flagSoftRst=1 and
# _brkMotorEn=0 against its own "默认 0" / "默认 1"); elsewhere the example file's value.
_STATED_DEFAULTS = {"_iIRQ": "1", "_sIRQ": "1", "_flagSoftRst": "0", "_brkMotorEn": "1"}

_FIELDS = _build()


def field_info(key: str) -> FieldInfo:
    """The explanation of a listed key; KeyError for any other key."""
    return _FIELDS[key]


def _display_order(group: GroupId) -> tuple[str, ...]:
    keys = [spec.key for spec in LISTED_KEYS if _GROUP_OF_SECTION[spec.section] is group]
    if group is GroupId.LIMIT:
        # Per joint, negative before positive, as a bar from left to right reads.
        keys = [f"{side}{j}" for j in range(JOINTS) for side in ("_sLn", "_sLp")]
    return tuple(keys)


GROUPS: tuple[tuple[GroupId, Text, tuple[str, ...]], ...] = tuple(
    (group, _GROUP_TITLES[group], _display_order(group)) for group in GroupId
)
