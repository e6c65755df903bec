"""The parameter form as a technician uses it: the help line takes little room, a field focused from
elsewhere comes into view, the raw view's cursor shows its field, the wheel scrolls past the choices
without changing them, undo stops at the file as opened, and an edit typed just before Save or Upload is
in what is saved or uploaded."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QTextCursor, QWheelEvent
from PySide6.QtWidgets import QApplication, QWidget
from sim_state import parameter_file, sim_state
from studio_fixtures import close_window, connect_sim, open_window
from test_parameter_tabs import _file_with_unknown_key

from app.robot.params.document import ParamDocument, vendor_document
from app.robot.params.validate import validate
from app.ui.main_window import MainWindow
from app.ui.parameters.parameter_document import ParameterFileDocument
from app.ui.parameters.parameter_form import ParameterForm
from app.ui.parameters.parameter_page import ParameterPage
from app.ui.user_folders import DATA_FOLDER_VARIABLE


@pytest.fixture
def form(qtbot) -> ParameterForm:
    widget = ParameterForm()
    qtbot.addWidget(widget)
    widget.resize(700, 300)  # about what the Program layout leaves it at 1366x768
    widget.show()
    qtbot.waitExposed(widget)
    widget.show_document(vendor_document(), [], None)
    return widget


def _page(qtbot, doc: ParamDocument | None = None) -> ParameterPage:
    page = ParameterPage(ParameterFileDocument(doc or vendor_document(), "Parameter.ini"))
    qtbot.addWidget(page)
    page.resize(1100, 330)
    page.show()
    qtbot.waitExposed(page)
    return page


def _in_view(form: ParameterForm, widget: QWidget) -> bool:
    """Wholly inside the form's viewport (under the help line)."""
    top_left = widget.mapTo(form.viewport(), QPoint(0, 0))
    return form.viewport().rect().contains(top_left) and form.viewport().rect().contains(
        top_left + QPoint(widget.width() - 1, widget.height() - 1)
    )


def _activate(qtbot, widget: QWidget) -> None:
    """Its window active, so that focus events come."""
    widget.window().activateWindow()
    qtbot.waitUntil(widget.window().isActiveWindow, timeout=3000)


def _on_screen(widget: QWidget) -> QPoint:
    return widget.mapToGlobal(QPoint(0, 0))


# --- the help line -------------------------------------------------------------------------------------
def test_the_help_line_is_one_line_high_for_one_line_and_two_at_most_the_rest_in_its_tooltip(
    qtbot, form
) -> None:
    spacing = form.help_line.fontMetrics().lineSpacing()
    assert form.help_line.text() == "Click a field to read what it means."
    assert form.help_line.height() <= spacing + 8
    assert form.viewport().geometry().top() <= spacing + 8 + form.frameWidth()
    form.resize(260, 300)  # narrow: _h0's meaning needs more than two lines
    _activate(qtbot, form)
    form.focus_key("_h0")
    qtbot.waitUntil(lambda: form.help_text().startswith("Base height, base to J2 (_h0): "), timeout=3000)
    full, shown = form.help_text(), form.help_line.text()
    assert shown.count("\n") == 1 and shown.endswith("…")
    assert full.startswith(shown.split("\n")[0])
    assert form.help_line.toolTip() == full
    assert form.help_line.height() <= 2 * spacing + 8
    assert form.viewport().geometry().top() == form.help_line.geometry().bottom() + 1


def test_the_help_line_growing_moves_nothing_under_the_pointer(qtbot, form) -> None:
    form.verticalScrollBar().setValue(200)
    toggle = form.editor("_dir2").toggle
    button_at = _on_screen(toggle)
    lines_before = form.help_line.height()
    _activate(qtbot, form)
    form.editor("_dir2").toggle.setFocus(Qt.FocusReason.MouseFocusReason)  # as the press of a click does
    qtbot.waitUntil(lambda: form.help_text().startswith("J2 motor direction"), timeout=3000)
    assert form.help_line.height() > lines_before  # a second line for the meaning
    assert _on_screen(toggle) == button_at


# --- focus and scrolling -------------------------------------------------------------------------------
def test_a_field_focused_from_elsewhere_is_scrolled_into_view(qtbot, form) -> None:
    editor = form.editor("_sLp1")
    assert not _in_view(form, editor)
    _activate(qtbot, form)
    editor.line_edit.setFocus()  # as a finding or another view puts it there
    qtbot.waitUntil(editor.line_edit.hasFocus, timeout=3000)
    assert _in_view(form, editor)
    form.focus_key("_h0")
    assert form.editor("_h0").line_edit.hasFocus() and _in_view(form, form.editor("_h0"))


def test_a_field_focused_while_its_window_is_not_active_is_still_explained(qtbot) -> None:
    form = ParameterForm()  # not shown: no focus event comes
    qtbot.addWidget(form)
    form.focus_key("_vp")
    assert form.help_text().startswith("Speed percentage (VP) (_vp): ")


def test_a_field_clicked_is_not_scrolled_from_under_the_pointer(qtbot, form) -> None:
    editor = form.editor("_dir3")
    form.ensureWidgetVisible(editor, 0, 0)  # at the bottom edge, within the usual margin
    _activate(qtbot, form)
    at = _on_screen(editor.toggle)
    editor.toggle.setFocus(Qt.FocusReason.MouseFocusReason)
    qtbot.waitUntil(editor.toggle.hasFocus, timeout=3000)
    assert _on_screen(editor.toggle) == at


def test_a_click_on_a_raw_line_scrolls_the_form_to_its_field(qtbot) -> None:
    page = _page(qtbot)
    raw, form = page.raw, page.form
    line = page.file.document.line_of("_sLp4")
    assert not _in_view(form, form.editor("_sLp4"))
    page.raw.go_to_line(line)  # the line in view, as the technician scrolled to it
    rect = raw.cursorRect(QTextCursor(raw.document().findBlockByNumber(line - 1)))
    _activate(qtbot, page)
    qtbot.mouseClick(raw.viewport(), Qt.MouseButton.LeftButton, pos=rect.center() + QPoint(40, 0))
    qtbot.waitUntil(lambda: _in_view(form, form.editor("_sLp4")), timeout=3000)
    assert raw.hasFocus() and raw.textCursor().blockNumber() + 1 == line  # the cursor where clicked
    assert form.help_text().startswith("J5 positive soft limit (_sLp4)")
    qtbot.keyClick(raw, Qt.Key.Key_Up)  # the arrow keys too
    qtbot.waitUntil(lambda: _in_view(form, form.editor("_sLn3")), timeout=3000)


def test_the_line_of_the_focused_field_is_marked_in_the_raw_view(qtbot) -> None:
    page = _page(qtbot)
    _activate(qtbot, page)
    page.form.focus_key("_vp")
    qtbot.waitUntil(page.form.editor("_vp").line_edit.hasFocus, timeout=3000)
    assert not page.raw.hasFocus()  # its cursor is not drawn: the line is marked instead
    assert page.raw.cursor_line_marked() == page.file.document.line_of("_vp")


# --- edits that are not meant, and edits that must not be lost ------------------------------------------
def test_the_wheel_scrolls_the_form_past_a_choice_without_changing_it(qtbot, form) -> None:
    edits: list[tuple[str, str]] = []
    form.value_edited.connect(lambda key, text: edits.append((key, text)))
    combo = form.editor("_getCodeMode").combo
    form.ensureWidgetVisible(combo)
    bar = form.verticalScrollBar()
    assert 0 < bar.value() < bar.maximum()
    value, index = bar.value(), combo.currentIndex()
    at = QPointF(combo.rect().center())
    wheel = QWheelEvent(
        at,
        QPointF(combo.mapToGlobal(at.toPoint())),
        QPoint(0, 0),
        QPoint(0, -120),
        Qt.MouseButton.NoButton,
        Qt.KeyboardModifier.NoModifier,
        Qt.ScrollPhase.NoScrollPhase,
        False,
    )
    QApplication.sendEvent(combo, wheel)
    assert combo.currentIndex() == index and edits == []
    # Left to its parents: a wheel turned by hand (a spontaneous event) goes on to the form, which scrolls.
    assert not wheel.isAccepted() and bar.value() == value
    combo.setFocus()  # clicked first: then the wheel is the combo's
    _activate(qtbot, form)
    qtbot.waitUntil(combo.hasFocus, timeout=3000)
    QApplication.sendEvent(combo, wheel)
    assert combo.currentIndex() != index and edits


def test_undo_in_the_raw_view_stops_at_the_file_as_opened(qtbot) -> None:
    page = _page(qtbot)
    text = page.raw.toPlainText()
    assert not page.raw.document().isUndoAvailable()
    page.raw.undo()
    assert page.raw.toPlainText() == text and not page.raw.pending


def test_a_value_typed_just_before_save_is_saved(qtbot, window: MainWindow, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    _activate(qtbot, window)
    line_edit = page.form.editor("_sLp1").line_edit
    line_edit.setFocus()
    line_edit.selectAll()
    qtbot.keyClicks(line_edit, "95")
    # Ctrl+S before the typing pause is over, the field still focused.
    qtbot.keyClick(line_edit, Qt.Key.Key_S, Qt.KeyboardModifier.ControlModifier)
    assert path.read_bytes() == data.replace(b"_sLp1=90 ", b"_sLp1=95 ")
    assert not page.file.unsaved


def test_raw_text_typed_just_before_the_upload_is_what_is_uploaded(qtbot, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "data"))
    sim_state(tmp_path / "sim", parameter_file({}).body_bytes())
    window = open_window(qtbot, tmp_path)
    try:
        connect_sim(qtbot, window, tmp_path)
        page = window.parameter_tabs.edit_in_use()
        assert page is not None
        raw = page.raw
        cursor = QTextCursor(raw.document().findBlockByNumber(page.file.document.line_of("_sLp1") - 1))
        cursor.movePosition(QTextCursor.MoveOperation.EndOfBlock)
        raw.setTextCursor(cursor)
        raw.setFocus()
        raw.insertPlainText(" //checked")
        assert raw.pending
        page.upload_action.trigger()
        dialog = window.parameter_tabs.controller_io.dialog
        assert dialog is not None
        assert b" //checked" in dialog.target.document.body_bytes()
        dialog.close()
    finally:
        close_window(window)


# --- small things on the form --------------------------------------------------------------------------
def test_a_missing_key_in_the_file_box_has_no_line_number(form) -> None:
    text = vendor_document().to_bytes().replace(b"_vp=", b"_vpx=")
    doc = ParamDocument.from_bytes(text)
    form.show_document(doc, validate(doc), None)
    missing = [line for line in form.file_problems() if "R002" in line]
    assert missing and all(line.startswith("R002: _vp") for line in missing)
    assert any(line.startswith("line ") and "R001" in line for line in form.file_problems())


def test_a_risky_mark_on_a_limit_hugs_its_input_with_the_unit_beside_it(form) -> None:
    base = vendor_document()
    new = vendor_document()
    new.set("_sLp1", "100")
    form.show_document(new, validate(new), base)
    editor = form.editor("_sLp1")
    assert editor.marked_risky()
    assert editor.frame.width() <= editor.line_edit.width() + 8
    assert 0 <= editor.unit_label.x() - editor.frame.geometry().right() <= 10


def test_next_problem_goes_to_each_field_with_a_finding_in_turn(qtbot) -> None:
    doc = vendor_document()
    doc.set("_vp", "１0")  # R003, an error
    doc.set("_sLp5", "400")  # beyond ±360°: a warning
    page = _page(qtbot, doc)
    form, action = page.form, page.next_problem_action
    assert action.isEnabled() and not _in_view(form, form.editor("_sLp5"))
    _activate(qtbot, page)
    gone_to = []
    for _ in range(3):
        action.trigger()
        key = next(k for k in ("_vp", "_sLp5") if form.editor(k).input.hasFocus())
        assert _in_view(form, form.editor(key))
        gone_to.append(key)
    assert gone_to == ["_vp", "_sLp5", "_vp"]
    form.focus_key("_h0")
    action.trigger()  # after the field the technician is in
    assert form.editor("_vp").line_edit.hasFocus()
    page.file.set_value("_vp", "10")
    page.file.set_value("_sLp5", "359")
    assert not action.isEnabled()


def test_next_problem_shows_the_file_box_where_only_it_has_problems(qtbot) -> None:
    page = _page(qtbot, ParamDocument.from_bytes(vendor_document().to_bytes() + b"_myOwnKey=1;\r\n"))
    form = page.form
    assert form.file_problems() and page.next_problem_action.isEnabled()
    form.verticalScrollBar().setValue(form.verticalScrollBar().maximum())
    page.next_problem_action.trigger()
    assert _in_view(form, form.file_box)
