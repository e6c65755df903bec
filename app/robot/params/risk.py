"""Which value changes of Parameter.ini are risky for the arm, and what each would do, in plain words."""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from app.findings import Text
from app.robot.params.document import KeyChange, ParamDocument, diff
from app.robot.params.value_text import parse_number


class RiskKind(Enum):
    PROTECTION_OFF = "protection off"
    DIRECTION_FLIPPED = "direction flipped"
    PULSES_CHANGED = "pulses changed"
    LIMIT_WIDENED = "limit widened"


@dataclass(frozen=True)
class RiskyChange:
    """A change of one key that needs a second, explicit confirmation naming its consequence."""

    key: str
    old: str | None
    new: str | None
    kind: RiskKind
    consequence: Text


# key -> (the value that turns the protection on, the value that turns it off, what off means)
_PROTECTIONS: dict[str, tuple[float, float, Text]] = {
    "_iIRQ": (
        0,
        1,
        Text(
            "limit switches and drive alarms no longer stop the arm",
            "限位开关和驱动器报警不再停止机械臂",
        ),
    ),
    "_sIRQ": (
        0,
        1,
        Text(
            "soft limits are no longer enforced: a joint can be driven past them",
            "软件限位不再生效：关节可能被驱动越过限位",
        ),
    ),
    "_flagSoftRst": (
        1,
        0,
        Text(
            "0x18 no longer resets the controller: the emergency stop falls back to stop bytes only",
            "0x18 不再重启控制器：急停只能发送停止字节",
        ),
    ),
    "_brkMotorEn": (
        1,
        0,
        Text(
            "the brake no longer holds the joints while the servo is off: an arm can sag or fall",
            "伺服关闭时抱闸不再锁住关节：机械臂可能下垂或跌落",
        ),
    ),
}
_DIR_RE = re.compile(r"_dir([1-6])")
_PUL_RE = re.compile(r"_j([1-6])pul")
_LIMIT_RE = re.compile(r"_sL([pn])([0-5])")  # joint index 0…5 is J1…J6


def risk_of(key: str, old: str | None, new: str | None) -> RiskyChange | None:
    """The risk of changing `key` from `old` to `new`, or None. Only a change between two readable numbers
    can be risky: a missing or unreadable value is the validator's to report."""
    if old is None or new is None:
        return None
    a, b = parse_number(old), parse_number(new)
    if a is None or b is None or a == b:
        return None
    change = f"{key} {old.strip()} → {new.strip()}"

    def risky(kind: RiskKind, en: str, zh: str) -> RiskyChange:
        return RiskyChange(key, old, new, kind, Text(f"{change}: {en}", f"{change}：{zh}"))

    if key in _PROTECTIONS:
        on, off, what = _PROTECTIONS[key]
        if a == on and b == off:
            return risky(RiskKind.PROTECTION_OFF, what.en, what.zh)
        return None
    if m := _DIR_RE.fullmatch(key):
        if a * b >= 0:
            return None
        j = m.group(1)
        return risky(
            RiskKind.DIRECTION_FLIPPED,
            f"J{j} moves the other way for the same command; a jog or a program drives it backwards",
            f"同样的指令下 J{j} 反向转动；点动或程序会使它朝相反方向运动",
        )
    if m := _PUL_RE.fullmatch(key):
        j = m.group(1)
        return risky(
            RiskKind.PULSES_CHANGED,
            f"every angle of J{j} is rescaled: positions, limits and programs in degrees move J{j} to "
            "other places",
            f"J{j} 的所有角度都按新值换算：以度表示的位置、限位和程序会把 J{j} 带到别的位置",
        )
    if m := _LIMIT_RE.fullmatch(key):
        positive, j = m.group(1) == "p", int(m.group(2)) + 1
        if (b > a) if positive else (b < a):
            side_en, side_zh = ("positive", "正向") if positive else ("negative", "负向")
            return risky(
                RiskKind.LIMIT_WIDENED,
                f"J{j} may travel further in the {side_en} direction; check that the mechanics allow it",
                f"J{j} {side_zh}可以转得更远；请确认机械结构允许",
            )
    return None


def risky_changes(old: ParamDocument, new: ParamDocument) -> list[RiskyChange]:
    """The risky ones among `diff(old, new)`, in its order."""
    return [risk for _, risk in _with_risks(diff(old, new)) if risk is not None]


def ordered_diff(old: ParamDocument, new: ParamDocument) -> list[tuple[KeyChange, RiskyChange | None]]:
    """Every change with its risk: the risky ones first, each part in `diff` order."""
    pairs = _with_risks(diff(old, new))
    return [p for p in pairs if p[1] is not None] + [p for p in pairs if p[1] is None]


def _with_risks(changes: list[KeyChange]) -> list[tuple[KeyChange, RiskyChange | None]]:
    return [(c, risk_of(c.key, c.old, c.new)) for c in changes]
