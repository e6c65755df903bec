"""The allowed values of each listed key in words, for the validator's messages and the form's fields."""

from __future__ import annotations

from app.findings import Text
from app.robot.params.model import SPEC_BY_KEY, KeyKind, KeySpec
from app.robot.params.value_text import is_whole

POSITIVE_KEYS = ("_ac", "_de", "_vpp")  # R011: speeds and accelerations above zero
NONZERO_DH = ("_h2", "_h4")  # R009: upper arm and forearm lengths
LIMIT_SPAN_DEG = 360.0  # R006 warns beyond it


def range_wanted(spec: KeySpec) -> Text | None:
    """The KeySpec's range in words ("from 4 to 400"), or None where the spec sets none. The Chinese
    reads on its own and after 应为 ("should be")."""
    if spec.kind is KeyKind.FLAG:
        return Text(en="0 or 1", zh="0 或 1")
    lo, hi = spec.minimum, spec.maximum
    whole_en, whole_zh = ("a whole number ", " 的整数") if spec.kind is KeyKind.INTEGER else ("", "")
    if lo is not None and hi is not None:
        return Text(en=f"{whole_en}from {lo:g} to {hi:g}", zh=f"{lo:g}～{hi:g}{whole_zh}")
    if lo is not None:
        return Text(en=f"{whole_en}{lo:g} or more", zh=f"不小于 {lo:g}{whole_zh}")
    if hi is not None:
        return Text(en=f"{whole_en}{hi:g} or less", zh=f"不大于 {hi:g}{whole_zh}")
    return None


def in_range(spec: KeySpec, number: float) -> bool:
    """Whether `number` keeps to `range_wanted(spec)`."""
    if spec.kind is KeyKind.FLAG:
        return number in (0, 1)
    if spec.kind is KeyKind.INTEGER and not is_whole(number):
        return False
    above = spec.minimum is None or number >= spec.minimum
    return above and (spec.maximum is None or number <= spec.maximum)


def rule_in_words(key: str) -> Text | None:
    """Everything the validator asks of one listed key's value, in words; None where it asks nothing.
    KeyError for a key that is not listed."""
    spec = SPEC_BY_KEY[key]
    if spec.kind is KeyKind.DIRECTION:
        return Text(en="-1 or 1", zh="-1 或 1")
    if key in POSITIVE_KEYS or key in NONZERO_DH:
        return Text(en="above 0", zh="大于 0")
    if spec.section == "REPOS":
        joint = int(key[-1])
        return Text(en=f"within J{joint}'s soft limits", zh=f"在 J{joint} 的软件限位之内")
    if spec.section == "LIMIT":
        joint, other = int(key[-1]) + 1, ("_sLp" if key.startswith("_sLn") else "_sLn") + key[-1]
        side_en, side_zh = ("below", "小于") if key.startswith("_sLn") else ("above", "大于")
        span = f"{-LIMIT_SPAN_DEG:g}～{LIMIT_SPAN_DEG:g}"
        return Text(
            en=f"from {-LIMIT_SPAN_DEG:g} to {LIMIT_SPAN_DEG:g}, {side_en} {other} (J{joint})",
            zh=f"{span}，且{side_zh} {other}（J{joint}）",
        )
    return range_wanted(spec)
