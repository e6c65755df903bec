"""The pulses-per-revolution helper: steps × microsteps × gear, OK only for a positive whole result."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLineEdit

from app.ui.parameters.pulses_helper import PulsesHelper, whole_pulses


@pytest.fixture
def helper(qtbot) -> PulsesHelper:
    dialog = PulsesHelper(2, 326400)
    qtbot.addWidget(dialog)
    dialog.show()
    return dialog


def type_into(qtbot, field: QLineEdit, text: str) -> None:
    field.selectAll()
    qtbot.keyClick(field, Qt.Key.Key_Delete)
    qtbot.keyClicks(field, text)


def test_it_opens_on_the_files_value(helper):
    assert "J2" in helper.windowTitle()
    assert helper.motor_steps.text() == "200" and helper.microsteps.text() == "16"
    assert helper.gear_ratio.text() == "102"  # 326400 / (200 × 16)
    assert helper.result_value() == 326400
    assert "326400" in helper.current_label.text()
    assert helper.ok_button.isEnabled()


def test_200_steps_16_microsteps_50_gear_give_160000_and_ok_returns_it(qtbot, helper):
    type_into(qtbot, helper.motor_steps, "200")
    type_into(qtbot, helper.microsteps, "16")
    type_into(qtbot, helper.gear_ratio, "50")
    assert helper.result_value() == 160000
    assert "160000" in helper.result_label.text()
    assert helper.problem_text() == ""
    assert helper.ok_button.isEnabled()
    with qtbot.waitSignal(helper.accepted):
        qtbot.mouseClick(helper.ok_button, Qt.MouseButton.LeftButton)
    assert helper.result_value() == 160000


def test_a_half_gear_ratio_that_comes_out_whole_is_taken(qtbot, helper):
    type_into(qtbot, helper.gear_ratio, "50.5")
    assert helper.result_value() == 161600
    type_into(qtbot, helper.gear_ratio, "33.3")  # 106559.99999999999 in floating point
    assert helper.result_value() == 106560


def test_a_fractional_result_is_refused_with_the_reason(qtbot, helper):
    type_into(qtbot, helper.motor_steps, "201")
    type_into(qtbot, helper.microsteps, "3")
    type_into(qtbot, helper.gear_ratio, "50.5")
    assert helper.result_value() is None
    assert not helper.ok_button.isEnabled()
    problem = helper.problem_text()
    assert "must be whole" in problem and "30451.5" in problem
    assert "30451.5" in helper.result_label.text()
    type_into(qtbot, helper.microsteps, "4")  # 201 × 4 × 50.5 = 40602: whole again
    assert helper.result_value() == 40602
    assert helper.ok_button.isEnabled() and helper.problem_text() == ""


@pytest.mark.parametrize(
    ("field", "text", "words"),
    [
        ("gear_ratio", "", "Enter the gear ratio"),
        ("gear_ratio", "0", "above zero"),
        ("microsteps", "-16", "above zero"),
        ("motor_steps", "abc", "above zero"),
        ("motor_steps", "1e3", "above zero"),  # not a plain decimal
    ],
)
def test_a_field_that_is_not_a_positive_number_disables_ok(qtbot, helper, field, text, words):
    type_into(qtbot, getattr(helper, field), text)
    assert helper.result_value() is None
    assert not helper.ok_button.isEnabled()
    assert words in helper.problem_text()


def test_without_a_readable_value_in_the_file_the_gear_ratio_is_asked_for(qtbot):
    dialog = PulsesHelper(4, None)
    qtbot.addWidget(dialog)
    assert dialog.gear_ratio.text() == ""
    assert dialog.result_value() is None and not dialog.ok_button.isEnabled()
    assert "gear ratio" in dialog.problem_text()
    type_into(qtbot, dialog.gear_ratio, "100")
    assert dialog.result_value() == 320000


def test_whole_pulses():
    assert whole_pulses(160000.0) == 160000
    assert whole_pulses(200 * 16 * 33.3) == 106560
    assert whole_pulses(160000.32) is None
    assert whole_pulses(0.5) is None
