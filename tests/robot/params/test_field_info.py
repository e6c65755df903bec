"""The form's explanation of every listed key: complete, grouped once, ranges and defaults as sourced."""

from __future__ import annotations

import pytest

from app.findings import Text
from app.robot.params import vendor_document
from app.robot.params.field_info import GROUPS, FieldInfo, GroupId, field_info
from app.robot.params.model import LISTED_KEYS, KeyKind


def test_every_listed_key_has_its_explanation_in_both_languages() -> None:
    for spec in LISTED_KEYS:
        info = field_info(spec.key)
        assert isinstance(info, FieldInfo) and info.key == spec.key
        for text in (info.label, info.meaning):
            assert text.en.strip() and text.zh.strip(), spec.key
            assert text.en != text.zh, spec.key
        assert any("\u4e00" <= ch <= "\u9fff" for ch in info.meaning.zh), spec.key
        assert info.unit == spec.unit


def test_every_key_is_in_exactly_one_group_and_groups_come_in_the_agreed_order() -> None:
    assert [group for group, _, _ in GROUPS] == list(GroupId)
    shown = [key for _, _, keys in GROUPS for key in keys]
    assert sorted(shown) == sorted(spec.key for spec in LISTED_KEYS)
    assert len(shown) == len(set(shown))
    for group, title, keys in GROUPS:
        assert title.en and title.zh
        assert all(field_info(key).group is group for key in keys)


def test_limits_are_shown_per_joint_negative_first() -> None:
    limit_keys = dict((group, keys) for group, _, keys in GROUPS)[GroupId.LIMIT]
    assert limit_keys[:4] == ("_sLn0", "_sLp0", "_sLn1", "_sLp1")
    assert limit_keys[-1] == "_sLp5"


def test_unlisted_key_raises_key_error() -> None:
    with pytest.raises(KeyError):
        field_info("_nosuch")


def test_default_is_the_vendor_file_value_text_unless_its_comments_state_another() -> None:
    vendor = vendor_document()
    for spec in LISTED_KEYS:
        if spec.key not in ("_flagSoftRst", "_brkMotorEn"):
            assert field_info(spec.key).default == vendor.get(spec.key)
    assert field_info("_h5").default == "64.5"
    # the default the vendor's comments state, where they state one (its example file sets other values)
    assert field_info("_flagSoftRst").default == "0" and vendor.get("_flagSoftRst") == "1"
    assert field_info("_brkMotorEn").default == "1" and vendor.get("_brkMotorEn") == "0"


def test_labels_name_their_joint_and_limits_count_joints_from_one() -> None:
    assert field_info("_sLp0").label == Text("J1 positive soft limit", "J1 正向软件限位")
    assert "J6" in field_info("_sLn5").label.en
    assert "J3" in field_info("_rePosJ3").label.en and "J3" in field_info("_j3pul").label.zh
    assert "J2" in field_info("_h2").label.en and "J3" in field_info("_h2").label.en


@pytest.mark.parametrize(
    ("key", "en", "zh"),
    [
        ("_prmTPUL", "a whole number from 4 to 400", "4～400 的整数"),
        ("_vp", "from 1 to 100", "1～100"),
        ("_j1pul", "a whole number 1 or more", "不小于 1 的整数"),
        ("_prmVLIM", "0 or more", "不小于 0"),
        ("_iIRQ", "0 or 1", "0 或 1"),
        ("_dir4", "-1 or 1", "-1 或 1"),
        ("_ac", "above 0", "大于 0"),
        ("_h2", "above 0", "大于 0"),
        ("_h0", "0 or more", "不小于 0"),
        ("_rePosJ2", "within J2's soft limits", "在 J2 的软件限位之内"),
    ],
)
def test_ranges_in_words(key: str, en: str, zh: str) -> None:
    assert field_info(key).range == Text(en, zh)


def test_limit_range_names_the_other_side() -> None:
    rng = field_info("_sLn2").range
    assert rng is not None and "below _sLp2" in rng.en and "-360" in rng.en and "_sLp2" in rng.zh
    rng = field_info("_sLp0").range
    assert rng is not None and "above _sLn0" in rng.en


def test_unused_key_has_no_range() -> None:
    assert field_info("_pve").range is None


def test_flags_and_directions_have_plain_word_choices_for_each_value() -> None:
    for spec in LISTED_KEYS:
        choices = field_info(spec.key).choices
        if spec.kind is KeyKind.FLAG:
            assert [value for value, _ in choices] == ["0", "1"], spec.key
        elif spec.kind is KeyKind.DIRECTION:
            assert choices == (("1", Text("forward", "正向")), ("-1", Text("reversed", "反向")))
        else:
            assert choices == (), spec.key
    assert dict(field_info("_sIRQ").choices) == {
        "0": Text("soft limits: enforced", "软件限位：启用"),
        "1": Text("soft limits: not enforced", "软件限位：不启用"),
    }


def test_meanings_say_what_the_value_does_to_the_arm() -> None:
    assert "J2" in field_info("_h2").meaning.en and "J3" in field_info("_h2").meaning.en
    assert "V142" in field_info("_prmTPUL").meaning.en
    assert "V141" in field_info("_prmVLIM").meaning.en and "G41" in field_info("_prmVLIM").meaning.en
    # The instruction's own name (the vendor's register list misspells it DGREE).
    assert (
        "G06 DEGREE" in field_info("_prmVLIM").meaning.en
        and "G06 DEGREE" in field_info("_prmVLIM").meaning.zh
    )
    iirq = field_info("_iIRQ").meaning
    assert "limit-switch" in iirq.en and "1: off" in iirq.en and "V187" in iirq.zh
    soft_rst = field_info("_flagSoftRst").meaning.en
    assert all(word in soft_rst for word in ("0x18", "o14", "relay", "180521", "emergency stop"))
    assert "fall" in field_info("_brkMotorEn").meaning.en
    assert "VE = VPP·VP/100" in field_info("_vp").meaning.en
