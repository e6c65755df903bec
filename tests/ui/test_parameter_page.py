"""A parameter file's page: the form and the raw text edit one document, each change only where it is
made, unknown keys kept, problems marked, the upload refused while an error remains."""

from __future__ import annotations

from PySide6.QtCore import QEvent, Qt
from PySide6.QtGui import QHelpEvent, QTextCursor
from PySide6.QtWidgets import QApplication, QToolTip

from app.findings import Severity
from app.robot.params.document import ParamDocument, vendor_document
from app.ui.parameters.parameter_document import ParameterFileDocument
from app.ui.parameters.parameter_page import ParameterPage
from app.ui.parameters.raw_view import view_text

UNKNOWN = b"_myOwnKey=42; //not the vendor's\r\n"


def _document(extra: bytes = UNKNOWN) -> ParamDocument:
    return ParamDocument.from_bytes(vendor_document().to_bytes() + extra)


def _page(qtbot, doc: ParamDocument | None = None) -> ParameterPage:
    page = ParameterPage(ParameterFileDocument(doc or _document(), "Parameter.ini"))
    qtbot.addWidget(page)
    page.resize(1100, 600)
    page.show()
    return page


def _type_in_field(qtbot, page: ParameterPage, key: str, text: str) -> None:
    """As a technician does: select the field's text, type, press Enter."""
    line_edit = page.form.editor(key).line_edit
    line_edit.setFocus()
    line_edit.selectAll()
    qtbot.keyClicks(line_edit, text)
    qtbot.keyClick(line_edit, Qt.Key.Key_Return)


def _type_in_raw(qtbot, page: ParameterPage, line: int, text: str) -> None:
    """At the end of 1-based `line` of the raw view, then the view is left (its text taken at once).
    Beyond Latin-1 the text goes in as an input method puts it (QTest types Latin-1 only)."""
    raw = page.raw
    raw.setFocus()
    cursor = QTextCursor(raw.document().findBlockByNumber(line - 1))
    cursor.movePosition(QTextCursor.MoveOperation.EndOfBlock)
    raw.setTextCursor(cursor)
    if text.isascii():
        qtbot.keyClicks(raw, text)
    else:
        raw.insertPlainText(text)
    assert raw.pending
    raw.flush()  # as leaving it does; the pause's own timer is tested on its own


def _hover_raw_line(qtbot, page: ParameterPage, line: int) -> None:
    raw = page.raw
    rect = raw.cursorRect(QTextCursor(raw.document().findBlockByNumber(line - 1)))
    at = rect.center()
    QApplication.sendEvent(
        raw.viewport(), QHelpEvent(QEvent.Type.ToolTip, at, raw.viewport().mapToGlobal(at))
    )
    qtbot.waitUntil(QToolTip.isVisible, timeout=3000)


def _differing_lines(before: str, after: str) -> list[tuple[str, str]]:
    old, new = before.split("\n"), after.split("\n")
    assert len(old) == len(new)
    return [(a, b) for a, b in zip(old, new, strict=True) if a != b]


def test_a_field_edit_changes_that_value_in_the_raw_view_and_nothing_else(qtbot) -> None:
    page = _page(qtbot)
    before = page.raw.toPlainText()
    assert before == view_text(page.file.document.text())
    _type_in_field(qtbot, page, "_sLp1", "120")
    assert page.file.document.get("_sLp1") == "120"
    changed = [("_sLp1=90 //第 2 轴....", "_sLp1=120 //第 2 轴....")]
    assert _differing_lines(before, page.raw.toPlainText()) == changed
    assert page.raw.toPlainText() == view_text(page.file.document.text())
    assert "_myOwnKey=42; //not the vendor's" in page.raw.toPlainText()  # the unknown key stays
    assert page.file.document.get("_myOwnKey") == "42" and page.file.unsaved


def test_a_field_edit_keeps_the_raw_views_cursor_scroll_and_undo(qtbot) -> None:
    page = _page(qtbot)
    raw = page.raw
    raw.resize(raw.width(), 200)
    last = raw.document().blockCount()
    raw.setTextCursor(QTextCursor(raw.document().findBlockByNumber(last - 2)))
    raw.ensureCursorVisible()
    scrolled = raw.verticalScrollBar().value()
    assert scrolled > 0
    cursor_before = raw.textCursor().position()
    _type_in_field(qtbot, page, "_h0", "204")  # line 5: far above the cursor
    assert raw.textCursor().position() == cursor_before
    assert raw.verticalScrollBar().value() == scrolled
    assert raw.document().isUndoAvailable()
    raw.undo()  # the form's edit undone in the raw view reaches the document and the form
    raw.flush()
    assert page.file.document.get("_h0") == "203"
    assert page.form.editor("_h0").line_edit.text() == "203"


def test_a_raw_edit_reaches_the_form_and_unknown_keys_survive_it(qtbot) -> None:
    page = _page(qtbot)
    line = page.file.document.line_of("_h2")
    _type_in_raw(qtbot, page, line, " //longer arm")  # a comment: the value stays
    assert page.file.document.lines()[line - 1].text == "_h2=260; //longer arm"
    assert page.file.document.get("_h2") == "260"
    raw = page.raw
    text = raw.toPlainText().replace("_h2=260;", "_h2=275;") + "_anotherKey=7;\n"
    raw.selectAll()
    raw.insertPlainText(text)  # as a paste does
    raw.flush()
    assert page.form.editor("_h2").line_edit.text() == "275"
    assert page.file.document.get("_myOwnKey") == "42" and page.file.document.get("_anotherKey") == "7"
    assert "_myOwnKey" in page.form.other_keys_text() and "_anotherKey" in page.form.other_keys_text()
    assert raw.toPlainText() == text  # the raw view is not rewritten under the technician
    assert page.file.document.to_bytes().endswith(UNKNOWN + b"_anotherKey=7;\r\n")  # its own line end


def test_the_raw_text_is_taken_after_a_pause_in_typing(qtbot) -> None:
    page = _page(qtbot)
    raw = page.raw
    raw.setFocus()
    raw.setTextCursor(QTextCursor(raw.document().findBlockByNumber(page.file.document.line_of("_h0") - 1)))
    for _ in range(len("_h0=203")):
        raw.moveCursor(QTextCursor.MoveOperation.Right)
    with qtbot.waitSignal(raw.text_edited, timeout=3000):
        qtbot.keyClick(raw, Qt.Key.Key_Backspace)
        qtbot.keyClicks(raw, "5")
        assert page.file.document.get("_h0") == "203"  # not at each key
    assert page.file.document.get("_h0") == "205" and page.form.editor("_h0").line_edit.text() == "205"


def test_upload_is_refused_while_an_error_remains_and_offered_once_mended(qtbot) -> None:
    page = _page(qtbot)
    page.set_connected(True)
    assert page.upload_action.isEnabled()
    _type_in_field(qtbot, page, "_h2", "abc")
    assert not page.upload_action.isEnabled()
    assert "errors" in page.upload_action.toolTip()
    # The header's stale length (R013) and the unknown key (R001) are warnings: they do not stop it.
    assert page.status.text() == "Errors: 1, warnings: 2. Upload refused until the errors are mended."
    assert page.form.editor("_h2").marked_error() and "R003" in page.form.editor("_h2").problem_text()
    line = page.file.document.line_of("_h2")
    assert page.raw.marks() == {3: Severity.WARNING, line: Severity.ERROR, 62: Severity.WARNING}
    assert any("R003" in message for message in page.raw.messages_at(line))
    _hover_raw_line(qtbot, page, line)
    assert "R003 _h2=abc: the value is not a number" in QToolTip.text()
    _type_in_field(qtbot, page, "_h2", "260")
    assert page.upload_action.isEnabled() and page.status.text() == "Warnings: 2, no errors."
    assert line not in page.raw.marks() and not page.form.editor("_h2").marked_error()
    page.set_connected(False)
    assert not page.upload_action.isEnabled() and "Not connected" in page.upload_action.toolTip()


def test_an_error_typed_in_the_raw_view_is_marked_there_and_blocks_the_upload(qtbot) -> None:
    page = _page(qtbot)
    page.set_connected(True)
    _type_in_raw(qtbot, page, page.file.document.line_of("_j3pul"), "x")  # `_j3pul=…;x`: not a line it reads
    assert not page.upload_action.isEnabled()
    assert page.file.document.line_of("_j3pul") in page.raw.marks()


def test_a_refused_value_is_said_and_the_document_stays(qtbot) -> None:
    page = _page(qtbot)
    _type_in_field(qtbot, page, "_h0", "1;2")
    assert page.form_message.isVisible() and "cannot contain “;”" in page.form_message.text()
    assert page.file.document.get("_h0") == "203" and not page.file.unsaved
    _type_in_field(qtbot, page, "_h0", "204")
    assert not page.form_message.isVisible()


def test_text_the_encoding_cannot_hold_is_refused_and_left_in_the_raw_view(qtbot) -> None:
    page = _page(qtbot)
    _type_in_raw(qtbot, page, 5, " //✓")  # not in GBK
    assert page.raw_message.isVisible() and "cannot be written in GBK" in page.raw_message.text()
    assert "✓" in page.raw.toPlainText()  # what was typed stays, to be mended
    assert not page.file.unsaved
    cursor = page.raw.textCursor()
    cursor.deletePreviousChar()
    page.raw.setTextCursor(cursor)
    page.raw.flush()
    assert not page.raw_message.isVisible() and page.file.unsaved  # ` //` taken


def test_focusing_a_field_puts_the_raw_views_cursor_on_its_line(qtbot) -> None:
    page = _page(qtbot, vendor_document())
    assert page.status.text() == "No problems found."
    page.form.key_focused.emit("_sLn4")
    line = page.file.document.line_of("_sLn4")
    assert page.raw.textCursor().blockNumber() + 1 == line
    page.form.key_focused.emit("_notThere")  # a key without a line: the cursor stays
    assert page.raw.textCursor().blockNumber() + 1 == line


def test_a_missing_listed_key_typed_in_the_form_is_added(qtbot) -> None:
    text = vendor_document().to_bytes().replace(b"_vp=", b"_vpx=")
    page = _page(qtbot, ParamDocument.from_bytes(text))
    assert page.file.has_errors  # R002: _vp missing
    _type_in_field(qtbot, page, "_vp", "64")
    assert page.file.document.get("_vp") == "64"
    assert "_vp=64" in page.raw.toPlainText()
