"""Risky changes: a protection off, a direction flipped, pulses per revolution changed, a limit widened."""

from __future__ import annotations

import pytest

from app.robot.params import ParamDocument, diff, vendor_document
from app.robot.params.risk import RiskKind, ordered_diff, risk_of, risky_changes


def edited(**values: str) -> ParamDocument:
    doc = vendor_document()
    for key, value in values.items():
        doc.set(key, value)
    return doc


@pytest.mark.parametrize(
    ("key", "old", "new", "words"),
    [
        ("_iIRQ", "0", "1", "limit switches and drive alarms no longer stop the arm"),
        ("_sIRQ", "0", "1", "soft limits are no longer enforced"),
        ("_flagSoftRst", "1", "0", "the emergency stop falls back to stop bytes"),
        ("_brkMotorEn", "1", "0", "an arm can sag or fall"),
    ],
)
def test_a_protection_turned_off_is_risky(key: str, old: str, new: str, words: str) -> None:
    risk = risk_of(key, old, new)
    assert risk is not None
    assert (risk.key, risk.old, risk.new, risk.kind) == (key, old, new, RiskKind.PROTECTION_OFF)
    assert words in risk.consequence.en
    assert f"{key} {old} → {new}" in risk.consequence.en and f"{key} {old} → {new}" in risk.consequence.zh
    assert risk_of(key, new, old) is None  # turning it back on is not


def test_a_flipped_direction_names_the_joint() -> None:
    risk = risk_of("_dir3", "1", "-1")
    assert risk is not None and risk.kind is RiskKind.DIRECTION_FLIPPED
    assert "J3 moves the other way" in risk.consequence.en and "J3" in risk.consequence.zh
    assert risk_of("_dir3", "-1", "1") is not None
    assert risk_of("_dir3", "1", "1.0") is None


def test_changed_pulses_rescale_the_joint_either_way() -> None:
    for old, new in (("320000", "326400"), ("326400", "320000")):
        risk = risk_of("_j5pul", old, new)
        assert risk is not None and risk.kind is RiskKind.PULSES_CHANGED
        assert "every angle of J5 is rescaled" in risk.consequence.en
        assert f"_j5pul {old} → {new}" in risk.consequence.en


@pytest.mark.parametrize(
    ("key", "old", "new", "joint", "risky"),
    [
        ("_sLp0", "175", "180", "J1", True),
        ("_sLp0", "175", "170", "J1", False),
        ("_sLn0", "-175", "-180", "J1", True),
        ("_sLn0", "-175", "-170", "J1", False),
        ("_sLp5", "359", "360", "J6", True),
        ("_sLn3", "-175", "-175.5", "J4", True),
    ],
)
def test_only_a_widened_soft_limit_is_risky(key: str, old: str, new: str, joint: str, risky: bool) -> None:
    risk = risk_of(key, old, new)
    if not risky:
        assert risk is None
        return
    assert risk is not None and risk.kind is RiskKind.LIMIT_WIDENED
    assert f"{joint} may travel further" in risk.consequence.en and joint in risk.consequence.zh
    side = "positive" if key.startswith("_sLp") else "negative"
    assert side in risk.consequence.en


@pytest.mark.parametrize(
    ("key", "old", "new"),
    [
        ("_iIRQ", "0", "x"),  # not a number: the validator reports it
        ("_iIRQ", None, "1"),  # added
        ("_iIRQ", "0", None),  # removed
        ("_sLp0", "175", "１８０"),  # full-width digits are not a number
        ("_j1pul", "320000", "320000.0"),  # the same number
        ("_h2", "260", "300"),  # a length is not one of the risky kinds
        ("_vp", "10", "100"),
        ("_unknown", "1", "2"),
    ],
)
def test_not_risky(key: str, old: str | None, new: str | None) -> None:
    assert risk_of(key, old, new) is None


def test_risky_changes_of_two_documents_in_diff_order() -> None:
    old = edited(_iIRQ="0")
    new = edited(_iIRQ="1", _h2="300", _dir2="-1", _sLp1="100", _vp="20")
    risks = risky_changes(old, new)
    assert [(r.key, r.kind) for r in risks] == [
        ("_dir2", RiskKind.DIRECTION_FLIPPED),
        ("_iIRQ", RiskKind.PROTECTION_OFF),
        ("_sLp1", RiskKind.LIMIT_WIDENED),
    ]
    assert risky_changes(new, new) == []


def test_ordered_diff_puts_risky_changes_first_keeping_diff_order_within_each_part() -> None:
    old = edited(_iIRQ="0")
    new = edited(_iIRQ="1", _h2="300", _dir2="-1", _sLp1="80", _sLn1="-100", _vp="20")
    pairs = ordered_diff(old, new)
    assert len(pairs) == len(diff(old, new)) and {c for c, _ in pairs} == set(diff(old, new))
    keys = [(change.key, risk is not None) for change, risk in pairs]
    assert keys == [
        ("_dir2", True),
        ("_iIRQ", True),
        ("_sLn1", True),
        ("_h2", False),
        ("_vp", False),
        ("_sLp1", False),  # narrowed: not risky
    ]
    for change, risk in pairs:
        if risk is not None:
            assert (risk.key, risk.old, risk.new) == (change.key, change.old, change.new)


def test_ordered_diff_of_equal_documents_is_empty() -> None:
    assert ordered_diff(vendor_document(), vendor_document()) == []
