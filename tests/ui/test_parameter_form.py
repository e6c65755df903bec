"""The parameter form alone: R codes on their fields, edits handed on as typed or chosen, risky changes
marked, VE and joint speeds, the pulses helper, the sketch and the bars, and a size that fits beside a raw
view in a window of 1366×768."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QInputMethodEvent
from PySide6.QtWidgets import QApplication, QLineEdit, QToolButton

from app.findings import Finding, Severity, Text
from app.robot.params.document import ParamDocument, vendor_document
from app.robot.params.model import SPEC_BY_KEY
from app.robot.params.risk import RiskKind
from app.robot.params.validate import validate
from app.ui.language import message_language
from app.ui.parameters.field_editors import DirectionEditor, FlagEditor, NumberEditor
from app.ui.parameters.parameter_form import ParameterForm

VENDOR_TEXT = vendor_document().text()


def _doc(text: str = VENDOR_TEXT, **values: str) -> ParamDocument:
    doc = ParamDocument.from_bytes(text.encode("gbk"))
    for key, value in values.items():
        doc.set(key, value)
    return doc


def _appended(lines: str) -> str:
    """The vendor's text with lines added at the end, its header's length still right."""
    doc = ParamDocument.from_bytes((VENDOR_TEXT + lines).encode("gbk"))
    return doc.to_bytes().decode("gbk")


def _line_replaced(old_start: str, new: str | None) -> str:
    """The vendor's text with the line starting `old_start` replaced (None: removed)."""
    lines = VENDOR_TEXT.splitlines(keepends=True)
    out = []
    for line in lines:
        if line.startswith(old_start):
            if new is not None:
                out.append(new + "\r\n")
        else:
            out.append(line)
    return "".join(out)


class Page:
    """What the parameter page does with the form: every edit set in the document and shown again."""

    def __init__(self, form: ParameterForm, doc: ParamDocument, baseline: ParamDocument | None = None):
        self.form, self.doc, self.baseline = form, doc, baseline
        self.edits: list[tuple[str, str]] = []
        form.value_edited.connect(self.on_edit)
        self.show()

    def on_edit(self, key: str, text: str) -> None:
        self.edits.append((key, text))
        self.doc.set(key, text)
        self.show()

    def show(self) -> None:
        self.form.show_document(self.doc, validate(self.doc), self.baseline)


@pytest.fixture
def form(qtbot) -> ParameterForm:
    widget = ParameterForm()
    qtbot.addWidget(widget)
    widget.resize(480, 640)
    widget.show()
    qtbot.waitExposed(widget)
    return widget


def _focus(qtbot, widget) -> None:
    widget.window().activateWindow()
    widget.setFocus()
    qtbot.waitUntil(widget.hasFocus, timeout=3000)


def _with_problems(form: ParameterForm) -> set[str]:
    return {key for key in form.field_keys() if form.editor(key).problem_text()}


# --- findings on their fields --------------------------------------------------------------------------
FIELD_CASES = [
    ("R002", "_vp", lambda: _doc(_line_replaced("_vp=", None))),
    ("R003", "_j1pul", lambda: _doc(_j1pul="１２")),
    ("R004", "_dir3", lambda: _doc(_dir3="2")),
    ("R005", "_j2pul", lambda: _doc(_j2pul="1.5")),
    ("R006", "_sLn0", lambda: _doc(_sLn0="200")),  # not below _sLp0=175
    ("R007", "_rePosJ2", lambda: _doc(_rePosJ2="100")),  # outside ±90
    ("R008", "_prmTPUL", lambda: _doc(_prmTPUL="500")),
    ("R009", "_h2", lambda: _doc(_h2="0")),
    ("R010", "_ac", lambda: _doc(_appended("_ac=5;\r\n"))),
    ("R011", "_de", lambda: _doc(_de="0")),
]


@pytest.mark.parametrize(("code", "key", "make"), FIELD_CASES, ids=[c[0] for c in FIELD_CASES])
def test_each_r_code_of_a_field_appears_on_that_field_with_its_message(form, code, key, make) -> None:
    doc = make()
    findings = validate(doc)
    mine = [f for f in findings if f.code == code]
    assert len(mine) == 1
    form.show_document(doc, findings, None)
    editor = form.editor(key)
    assert editor.problem_text() == f"{code}: {mine[0].message.pick(message_language())}"
    assert editor.problem.isVisible()
    assert editor.marked_error() and editor.frame.mark() is not None
    assert _with_problems(form) == {key}
    # Mended, the mark goes.
    form.show_document(vendor_document(), [], None)
    assert editor.problem_text() == "" and not editor.marked_error() and editor.frame.mark() is None
    assert not editor.problem.isVisible()


def test_a_missing_key_is_named_in_the_file_box_too(form) -> None:
    doc = _doc(_line_replaced("_vp=", None))
    form.show_document(doc, validate(doc), None)
    assert form.file_box.isVisible()
    assert any("R002" in line and "_vp" in line for line in form.file_problems())
    assert form.editor("_vp").line_edit.text() == ""
    assert form.editor("_vp").line_edit.placeholderText() == "missing"


def test_a_limit_beyond_360_is_a_warning_on_its_field(form) -> None:
    doc = _doc(_sLp5="400")
    form.show_document(doc, validate(doc), None)
    editor = form.editor("_sLp5")
    assert editor.problem_text().startswith("R006: _sLp5=400: soft limit of joint 6 lies beyond ±360°")
    assert editor.marked_warning() and not editor.marked_error()
    assert editor.frame.mark().name() == "#b26a00"


FILE_CASES = [
    ("R001", lambda: _doc(_appended("_foo=1;\r\n"))),
    ("R012", lambda: _doc(_appended("hello there\r\n"))),
    ("R013", lambda: _doc(VENDOR_TEXT.replace("\n1546 ", "\n1000 ", 1))),
]


@pytest.mark.parametrize(("code", "make"), FILE_CASES, ids=[c[0] for c in FILE_CASES])
def test_findings_on_no_field_go_to_the_file_box(form, code, make) -> None:
    doc = make()
    findings = validate(doc)
    assert [f.code for f in findings] == [code]
    assert not form.file_box.isVisible()
    form.show_document(doc, findings, None)
    finding = findings[0]
    assert form.file_problems() == [
        f"line {finding.line}: {code}: {finding.message.pick(message_language())}"
    ]
    assert form.file_box.isVisible()
    assert _with_problems(form) == set()
    form.show_document(vendor_document(), [], None)
    assert not form.file_box.isVisible()


def test_keys_the_form_does_not_know_are_listed_read_only(form) -> None:
    doc = _doc(_appended("_foo=1;\r\n_bar=abc\r\n"))
    form.show_document(doc, validate(doc), None)
    assert form.other_box.isVisible()
    assert form.other_keys_text() == "_foo = 1\n_bar = abc"
    assert "_foo" not in form.field_keys()
    assert form.other_box.findChildren(QLineEdit) == []
    form.show_document(vendor_document(), [], None)
    assert not form.other_box.isVisible()


def test_every_listed_key_has_its_field_in_its_kind_of_editor(form) -> None:
    assert set(form.field_keys()) == set(SPEC_BY_KEY)
    assert isinstance(form.editor("_dir1"), DirectionEditor)
    assert isinstance(form.editor("_sIRQ"), FlagEditor)
    assert isinstance(form.editor("_runCodeMode"), FlagEditor)
    assert isinstance(form.editor("_h0"), NumberEditor)
    h0 = form.editor("_h0")
    assert "_h0" in h0.name_label.text() and "Base height" in h0.name_label.text()
    assert h0.unit_label.text() == "mm"
    assert h0.details.text() == "default 203 · 0 or more"
    assert h0.line_edit.toolTip().startswith("Height of J2's axis")
    assert form.editor("_sIRQ").details.text().startswith("default 1 (soft limits: not enforced)")
    assert "Unused" in form.editor("_pve").name_label.text()


# --- edits ---------------------------------------------------------------------------------------------
def test_typing_a_value_emits_it_once_as_typed_on_enter(qtbot, form) -> None:
    page = Page(form, _doc())
    line = form.editor("_h2").line_edit
    _focus(qtbot, line)
    line.selectAll()
    qtbot.keyClicks(line, "250.5")
    qtbot.keyClick(line, Qt.Key.Key_Return)
    assert page.edits == [("_h2", "250.5")]
    assert page.doc.get("_h2") == "250.5"
    _focus(qtbot, form.editor("_h4").line_edit)  # leaving the field hands on nothing more
    assert page.edits == [("_h2", "250.5")]


def test_a_pause_in_typing_hands_the_value_on(qtbot, form) -> None:
    page = Page(form, _doc())
    line = form.editor("_vp").line_edit
    _focus(qtbot, line)
    line.selectAll()
    qtbot.keyClicks(line, "25")
    assert page.edits == []
    qtbot.waitUntil(lambda: page.edits == [("_vp", "25")], timeout=3000)
    qtbot.keyClick(line, Qt.Key.Key_Return)
    assert page.edits == [("_vp", "25")]
    assert form.ve_label.text() == "VE = _vpp·_vp/100 = 25000 pulses/s"


def test_a_full_width_digit_reaches_the_document_and_gets_r003_on_the_field(qtbot, form) -> None:
    page = Page(form, _doc())
    line = form.editor("_j1pul").line_edit
    _focus(qtbot, line)
    line.selectAll()
    # A Chinese input method in full-width mode commits its characters (QTest can only type Latin-1).
    commit = QInputMethodEvent()
    commit.setCommitString("３２")
    QApplication.sendEvent(line, commit)
    qtbot.keyClicks(line, "0000")
    qtbot.keyClick(line, Qt.Key.Key_Return)
    assert page.edits == [("_j1pul", "３２0000")]
    assert page.doc.get("_j1pul") == "３２0000"
    assert line.text() == "３２0000"
    editor = form.editor("_j1pul")
    assert editor.problem_text().startswith("R003: _j1pul=３２0000: the value is not a number")
    assert editor.marked_error()


def test_show_document_emits_nothing_and_keeps_the_cursor_of_the_field_being_typed_in(qtbot, form) -> None:
    page = Page(form, _doc())
    line = form.editor("_h2").line_edit
    _focus(qtbot, line)
    line.setCursorPosition(1)
    qtbot.keyClicks(line, "5")  # 2|60 -> 25|60
    assert (line.text(), line.cursorPosition()) == ("2560", 2)
    qtbot.waitUntil(lambda: page.edits == [("_h2", "2560")], timeout=3000)
    assert (line.text(), line.cursorPosition()) == ("2560", 2)
    # A change elsewhere (the raw view) while the field is being typed in.
    page.doc.set("_h4", "300")
    page.show()
    assert (line.text(), line.cursorPosition()) == ("2560", 2)
    assert line.hasFocus()
    assert form.editor("_h4").line_edit.text() == "300"
    assert page.edits == [("_h2", "2560")]
    # Typed on before the pause is over: the document, shown again, still holds the earlier text.
    qtbot.keyClicks(line, "1")
    page.show()
    assert (line.text(), line.cursorPosition()) == ("25160", 3)
    qtbot.waitUntil(lambda: page.edits == [("_h2", "2560"), ("_h2", "25160")], timeout=3000)
    assert (line.text(), line.cursorPosition()) == ("25160", 3)


def test_show_document_updates_fields_not_being_edited_without_emitting(qtbot, form) -> None:
    edits: list[tuple[str, str]] = []
    form.value_edited.connect(lambda key, text: edits.append((key, text)))
    form.show_document(_doc(), [], None)
    form.show_document(_doc(_h0="210", _dir1="1", _sIRQ="0", _iIRQ="5"), [], None)
    assert form.editor("_h0").line_edit.text() == "210"
    assert form.editor("_dir1").toggle.text() == "+1 forward"
    assert form.editor("_sIRQ").combo.currentText() == "soft limits: enforced"
    assert form.editor("_iIRQ").combo.currentText() == "invalid: 5"
    assert edits == []


def test_a_direction_toggle_emits_the_other_direction(qtbot, form) -> None:
    page = Page(form, _doc())
    toggle = form.editor("_dir1").toggle
    assert toggle.text() == "−1 reversed" and toggle.isChecked()
    toggle.click()
    assert page.edits == [("_dir1", "1")]
    assert toggle.text() == "+1 forward" and not toggle.isChecked()
    toggle.click()
    assert page.edits == [("_dir1", "1"), ("_dir1", "-1")]


def test_an_invalid_direction_shows_as_such_and_a_click_makes_it_forward(qtbot, form) -> None:
    page = Page(form, _doc(_dir4="0"))
    toggle = form.editor("_dir4").toggle
    assert toggle.text() == "invalid: 0"
    assert form.editor("_dir4").problem_text().startswith("R004")
    toggle.click()
    assert page.edits == [("_dir4", "1")]
    assert toggle.text() == "+1 forward"
    assert form.editor("_dir4").problem_text() == ""


def test_a_flag_combo_offers_plain_words_and_emits_the_value_chosen(qtbot, form) -> None:
    page = Page(form, _doc())
    combo = form.editor("_sIRQ").combo
    assert [combo.itemText(i) for i in range(combo.count())] == [
        "soft limits: enforced",
        "soft limits: not enforced",
    ]
    assert combo.currentText() == "soft limits: not enforced"
    _focus(qtbot, combo)
    qtbot.keyClick(combo, Qt.Key.Key_Up)
    assert page.edits == [("_sIRQ", "0")]
    assert page.doc.get("_sIRQ") == "0"
    combo.setCurrentIndex(1)
    assert page.edits == [("_sIRQ", "0"), ("_sIRQ", "1")]


def test_an_invalid_flag_adds_an_item_naming_it_until_a_word_is_chosen(qtbot, form) -> None:
    page = Page(form, _doc(_brkMotorEn="2"))
    combo = form.editor("_brkMotorEn").combo
    assert combo.count() == 3 and combo.currentText() == "invalid: 2"
    assert form.editor("_brkMotorEn").problem_text().startswith("R008")
    combo.setCurrentIndex(combo.findText("brake: holds the joints while the servo is off"))
    assert page.edits == [("_brkMotorEn", "1")]
    assert combo.count() == 2 and combo.currentText() == "brake: holds the joints while the servo is off"
    assert form.editor("_brkMotorEn").problem_text() == ""


# --- risky changes -------------------------------------------------------------------------------------
RISK_CASES = [
    ("_sIRQ", "0", "1", RiskKind.PROTECTION_OFF, "soft limits are no longer enforced"),
    ("_flagSoftRst", None, "0", RiskKind.PROTECTION_OFF, "0x18 no longer resets the controller"),
    ("_dir2", None, "-1", RiskKind.DIRECTION_FLIPPED, "J2 moves the other way"),
    ("_j3pul", None, "163200", RiskKind.PULSES_CHANGED, "every angle of J3 is rescaled"),
    ("_sLp1", None, "120", RiskKind.LIMIT_WIDENED, "J2 may travel further in the positive direction"),
    ("_sLn4", None, "-130", RiskKind.LIMIT_WIDENED, "J5 may travel further in the negative direction"),
]


@pytest.mark.parametrize(
    ("key", "before", "after", "kind", "consequence"),
    RISK_CASES,
    ids=[f"{c[3].name}{c[0]}" for c in RISK_CASES],
)
def test_a_risky_change_is_marked_with_its_consequence(form, key, before, after, kind, consequence) -> None:
    before_values = {key: before} if before is not None else {}
    baseline = _doc(**before_values)
    doc = _doc(**before_values)
    doc.set(key, after)
    form.show_document(doc, validate(doc), baseline)
    editor = form.editor(key)
    assert editor.marked_risky() and editor.risk().kind is kind
    assert consequence in editor.risk_line.text() and editor.risk_line.isVisible()
    assert consequence in editor.input.toolTip()
    assert editor.frame.mark() is not None
    assert [k for k in form.field_keys() if form.editor(k).marked_risky()] == [key]
    # Without a baseline nothing is risky.
    form.show_document(doc, validate(doc), None)
    assert not editor.marked_risky() and not editor.risk_line.isVisible()
    assert consequence not in editor.input.toolTip()


def test_a_narrowed_limit_or_a_protection_turned_on_is_not_risky(form) -> None:
    doc = _doc(_sLp1="80", _sLn1="-80", _sIRQ="0", _iIRQ="0")
    form.show_document(doc, validate(doc), vendor_document())
    assert [k for k in form.field_keys() if form.editor(k).marked_risky()] == []


# --- derived values --------------------------------------------------------------------------------------
def _speeds(form: ParameterForm) -> list[str]:
    return [label.text() for label in form.speed_labels]


def test_ve_and_the_joint_speeds_follow_the_values(form) -> None:
    form.show_document(_doc(), [], None)
    assert form.ve_label.text() == "VE = _vpp·_vp/100 = 10000 pulses/s"
    assert _speeds(form) == [
        "J1 11.25 °/s", "J2 11.03 °/s", "J3 11.03 °/s", "J4 11.25 °/s", "J5 11.25 °/s", "J6 11.25 °/s",
    ]  # fmt: skip
    doc = _doc(_vp="50", _j3pul="abc", _j4pul="0")
    form.show_document(doc, validate(doc), None)
    assert form.ve_label.text() == "VE = _vpp·_vp/100 = 50000 pulses/s"
    assert _speeds(form) == [
        "J1 56.25 °/s", "J2 55.15 °/s", "J3 —", "J4 —", "J5 56.25 °/s", "J6 56.25 °/s",
    ]  # fmt: skip
    doc = _doc(_vpp="fast")
    form.show_document(doc, validate(doc), None)
    assert form.ve_label.text() == "VE = _vpp·_vp/100 = — pulses/s"
    assert _speeds(form) == [f"J{j} —" for j in range(1, 7)]


def test_the_pulses_helper_result_becomes_the_value(qtbot, form) -> None:
    page = Page(form, _doc())
    button = form.findChild(QToolButton, "pulses_helper__j2pul")
    button.click()
    helper = form.pulses_helper
    assert helper is not None and helper.isVisible()
    assert helper.windowTitle() == "Pulses per revolution of J2"
    helper.motor_steps.setText("200")
    helper.microsteps.setText("16")
    helper.gear_ratio.setText("50")
    assert helper.ok_button.isEnabled()
    helper.ok_button.click()
    assert page.edits == [("_j2pul", "160000")]
    assert form.editor("_j2pul").line_edit.text() == "160000"
    assert form.editor("_j2pul").marked_risky() is False  # no baseline in this page


def test_the_pulses_helper_cancelled_changes_nothing(qtbot, form) -> None:
    page = Page(form, _doc())
    form.findChild(QToolButton, "pulses_helper__j5pul").click()
    form.pulses_helper.gear_ratio.setText("10")
    form.pulses_helper.reject()
    assert page.edits == []
    assert form.editor("_j5pul").line_edit.text() == "320000"


def test_the_sketch_redraws_from_the_lengths_and_marks_the_focused_one(qtbot, form) -> None:
    focused: list[str] = []
    form.key_focused.connect(focused.append)
    Page(form, _doc(_h2="300", _d3="x"))
    labels = {s.key: s.label for s in form.arm_sketch.sketch_layout().chain}
    assert labels["_h2"] == "_h2 300" and labels["_h0"] == "_h0 203"
    _focus(qtbot, form.editor("_h4").line_edit)
    assert form.arm_sketch.highlight() == "_h4"
    assert focused == ["_h4"]
    assert form.help_line.text().startswith("Forearm length, J3 to the wrist (J5) (_h4): Distance along")
    _focus(qtbot, form.editor("_ac").line_edit)
    assert form.arm_sketch.highlight() is None
    assert focused == ["_h4", "_ac"]


def test_a_bar_per_joint_draws_its_limits_and_power_on_angle(form) -> None:
    form.show_document(_doc(), [], None)
    assert form.limit_bar(1).values() == (-175.0, 175.0, 0.0)
    assert form.limit_bar(3).values() == (-180.0, 30.0, -90.0)
    assert not any(form.limit_bar(j).problem() for j in range(1, 7))
    doc = _doc(_rePosJ2="100")
    form.show_document(doc, validate(doc), None)
    assert form.limit_bar(2).problem() and not form.limit_bar(1).problem()


# --- size ----------------------------------------------------------------------------------------------
def test_the_form_is_narrow_and_scrolls_vertically(qtbot, form) -> None:
    form.show_document(_doc(), [], None)
    hint = form.minimumSizeHint()
    assert hint.width() <= 520 and hint.height() <= 300
    form.resize(hint.width(), 600)
    QApplication.processEvents()
    assert form.horizontalScrollBar().maximum() == 0
    assert form.verticalScrollBar().maximum() > 0
    # Scrolled to the last group, the help line stays in view above it.
    form.ensureWidgetVisible(form.editor("_brkMotorEn"))
    assert form.verticalScrollBar().value() > 0
    assert form.help_line.isVisible() and form.help_line.geometry().top() <= form.viewport().geometry().top()


def test_findings_are_passed_as_given(form) -> None:
    """The form shows the findings it is handed, not its own check of the document."""
    doc = _doc()
    made_up = Finding("R008", Severity.ERROR, doc.line_of("_vp"), 5, Text("x", "x"))
    form.show_document(doc, [made_up], None)
    assert form.editor("_vp").problem_text() == "R008: x"
