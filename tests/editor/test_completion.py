"""Completion in the program editor, and the help tooltips over instructions and registers."""

from __future__ import annotations

from PySide6.QtCore import QPoint, Qt
from PySide6.QtGui import QAction, QHelpEvent, QKeySequence, QTextCursor
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QToolTip, QWidget

from app.editor.completion import ProgramCompleter, labels_in
from app.editor.hover_help import HoverHelp
from app.editor.program_editor import ProgramEditor
from app.program.instruction_help import KEYWORDS, register_help

PROGRAM = "G08 PICK_UP:\nG00 J1=10\nG08 END\nG08 放下:\nG08 END\n"


def _editor(qtbot, text: str = PROGRAM, parent: QWidget | None = None) -> ProgramEditor:
    editor = ProgramEditor(parent, debounce_ms=10_000)
    if parent is None:
        qtbot.addWidget(editor)
        editor.resize(700, 400)
    editor.set_text(text)
    (parent or editor).show()
    editor.activateWindow()
    qtbot.waitUntil(editor.isActiveWindow, timeout=3000)
    editor.view.setFocus()
    qtbot.waitUntil(editor.view.hasFocus, timeout=3000)
    editor.view.moveCursor(QTextCursor.MoveOperation.End)
    return editor


def _popup_words(editor: ProgramEditor) -> list[str]:
    return editor.completion.completions() if editor.completion.popup_visible else []


def test_two_typed_letters_open_the_popup_with_keywords(qtbot) -> None:
    editor = _editor(qtbot)
    QTest.keyClicks(editor.view, "G08 M")
    assert not editor.completion.popup_visible  # one letter: not yet
    QTest.keyClicks(editor.view, "U")
    qtbot.waitUntil(lambda: editor.completion.popup_visible, timeout=3000)
    assert _popup_words(editor) == ["MUL", "MULF"]
    QTest.keyClicks(editor.view, "LF")
    assert not editor.completion.popup_visible  # MULF is written out: nothing left to offer
    QTest.keyClick(editor.view, Qt.Key.Key_Space)
    QTest.keyClicks(editor.view, "ac")  # lower case finds them; Enter takes the first, not a new line
    qtbot.waitUntil(lambda: _popup_words(editor) == ["ACALL", "AC"], timeout=3000)
    QTest.keyClicks(editor.view, "a")
    assert _popup_words(editor) == ["ACALL"]
    QTest.keyClick(editor.completion.completer.popup(), Qt.Key.Key_Return)
    assert not editor.completion.popup_visible
    assert editor.text().endswith("\nG08 MULF ACALL")
    QTest.keyClick(editor.view, Qt.Key.Key_Space)
    QTest.keyClicks(editor.view, "zz")
    assert not editor.completion.popup_visible  # nothing starts so


def test_instruction_codes_and_registers_on_ctrl_space(qtbot) -> None:
    editor = _editor(qtbot)
    QTest.keyClicks(editor.view, "G0")  # typed on every line: no popup by itself
    assert not editor.completion.popup_visible
    QTest.keyClick(editor.view, Qt.Key.Key_Space, Qt.KeyboardModifier.ControlModifier)
    assert _popup_words(editor) == ["G00", "G01", "G06", "G07", "G08", "G09"]  # G02–G04: unsupported
    QTest.keyClick(editor.view, Qt.Key.Key_Backspace)
    codes = ["G00", "G01", "G06", "G07", "G08", "G09", "G20", "G21", "G22", "G23", "G30", "G40", "G41"]
    assert _popup_words(editor) == [*codes, "GCM"]
    QTest.keyClicks(editor.view, "2")
    assert _popup_words(editor) == ["G20", "G21", "G22", "G23"]  # the popup follows the typing
    QTest.keyClick(editor.completion.completer.popup(), Qt.Key.Key_Tab)
    assert editor.text().endswith("\nG20")
    QTest.keyClicks(editor.view, " X=V18")
    QTest.keyClick(editor.view, Qt.Key.Key_Space, Qt.KeyboardModifier.ControlModifier)
    assert _popup_words(editor) == ["V18", *(f"V{i}" for i in range(180, 190))]
    assert editor.text().endswith("\nG20 X=V18")  # Ctrl+Space types nothing


def test_labels_of_the_file_and_registers_are_offered(qtbot) -> None:
    editor = _editor(qtbot)
    QTest.keyClicks(editor.view, "G08 AJMP PI")
    qtbot.waitUntil(lambda: editor.completion.popup_visible, timeout=3000)
    assert _popup_words(editor) == ["PICK_UP"]
    QTest.keyClick(editor.completion.completer.popup(), Qt.Key.Key_Tab)
    assert editor.text().endswith("G08 AJMP PICK_UP")
    # A label added since is there the next time the popup opens.
    editor.view.appendPlainText("G08 PLACE:\nG08 ACALL ")
    editor.view.moveCursor(QTextCursor.MoveOperation.End)
    QTest.keyClicks(editor.view, "pl")
    qtbot.waitUntil(lambda: editor.completion.popup_visible, timeout=3000)
    assert _popup_words(editor) == ["PLACE"]
    QTest.keyClick(editor.completion.completer.popup(), Qt.Key.Key_Return)
    assert editor.text().endswith("G08 ACALL PLACE")


def test_ctrl_space_opens_the_popup_for_a_word_of_one_letter(qtbot) -> None:
    editor = _editor(qtbot)
    editor.view.insertPlainText("G08 放")  # QTest types ASCII only
    assert not editor.completion.popup_visible
    QTest.keyClick(editor.view, Qt.Key.Key_Space, Qt.KeyboardModifier.ControlModifier)
    assert _popup_words(editor) == ["放下"]


def test_no_popup_for_numbers_and_for_a_word_already_complete(qtbot) -> None:
    editor = _editor(qtbot)
    QTest.keyClicks(editor.view, "G00 J1=12")
    assert not editor.completion.popup_visible
    QTest.keyClick(editor.view, Qt.Key.Key_Return)
    QTest.keyClicks(editor.view, "G08 EXIT")  # only EXIT matches, and it is written out
    assert not editor.completion.popup_visible
    assert editor.text().endswith("G00 J1=12\nG08 EXIT")


def test_each_item_explains_itself_in_the_window_language(qtbot) -> None:
    view_lang = ["en"]
    editor = _editor(qtbot)
    completer = ProgramCompleter(editor.view, language=lambda: view_lang[0])
    assert completer.detail("MOV") == KEYWORDS["MOV"].pick("en")
    assert "Integer move" in completer.detail("MOV")
    assert completer.detail("V188") == register_help(188).pick("en")
    view_lang[0] = "zh_CN"
    assert "整数传送" in completer.detail("MOV")
    assert "软限位" in completer.detail("V188")
    completer.open_popup()
    tooltips = {
        completer.model.item(r).text(): completer.model.item(r).toolTip()
        for r in range(completer.model.rowCount())
    }
    assert "整数传送" in tooltips["MOV"] and "<b>G08 MOV V10=#12</b>" in tooltips["MOV"]
    assert "标签" in tooltips["PICK_UP"]
    completer.completer.popup().hide()


def test_labels_in_reads_definitions_only() -> None:
    text = "G08 A1:\nG08 AJMP B2\nG08 IF_ELSE V0<V1?AJMP X:AJMP Y\n// G08 C3:\nG08 A1:\n"
    assert labels_in(text) == ["A1"]


def test_escape_with_the_popup_open_still_stops_the_arm(qtbot) -> None:
    window = QWidget()
    qtbot.addWidget(window)
    window.resize(700, 400)
    stops: list[bool] = []
    estop = QAction("Emergency stop", window)
    estop.setShortcut(QKeySequence("Esc"))
    estop.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
    estop.triggered.connect(lambda: stops.append(True))
    window.addAction(estop)
    editor = _editor(qtbot, parent=window)
    QTest.keyClicks(editor.view, "MO")
    qtbot.waitUntil(lambda: editor.completion.popup_visible, timeout=3000)
    QTest.keyClick(editor.completion.completer.popup(), Qt.Key.Key_Escape)
    assert stops == [True]
    editor.completion.completer.popup().hide()


def _point(editor: ProgramEditor, line: int, column: int) -> QPoint:
    """The middle of the character at 1-based `line`, 0-based `column`, in the viewport."""
    view = editor.view
    cursor = QTextCursor(view.document().findBlockByNumber(line - 1))
    cursor.setPosition(cursor.position() + column)
    left = view.cursorRect(cursor)
    return QPoint(left.left() + view.fontMetrics().horizontalAdvance("M") // 2, left.center().y())


def _hover(qtbot, editor: ProgramEditor, line: int, column: int) -> str | None:
    """The tooltip shown after a tooltip event over the character at `line`, `column`."""
    view = editor.view
    point = _point(editor, line, column)
    event = QHelpEvent(QHelpEvent.Type.ToolTip, point, view.viewport().mapToGlobal(point))
    QApplication.sendEvent(view.viewport(), event)
    return QToolTip.text() if QToolTip.isVisible() else None


def test_hovering_an_instruction_or_register_shows_its_help(qtbot) -> None:
    editor = _editor(qtbot, "G06 T=500\nG08 MOV V188=#0\nG00 J1=10\n")
    tip = _hover(qtbot, editor, 1, 1)
    assert tip is not None and "<b>G06 T=500 | G06 t=V400</b>" in tip and "milliseconds" in tip
    assert editor.hover_help.text_at(editor.view.cursorRect(QTextCursor(editor.view.document())).center())
    tip = _hover(qtbot, editor, 2, 10)  # the 1 of V188
    assert tip is not None and "V188: 0: soft limits active (default 1: inactive)" in tip
    assert editor.hover_help.text_at(_point(editor, 3, 8)) is None  # a number: nothing to say
    assert "Joint 1" in (editor.hover_help.text_at(_point(editor, 3, 4)) or "")
    QToolTip.hideText()


def test_hover_in_chinese(qtbot) -> None:
    editor = _editor(qtbot, "G08 MOV V147=#0\n")
    hover = HoverHelp(editor.view, language=lambda: "zh_CN")
    cursor = QTextCursor(editor.view.document().findBlockByNumber(0))
    cursor.setPosition(10)
    point = editor.view.cursorRect(cursor).center() + QPoint(2, 0)
    assert hover.text_at(point) == register_help(147).pick("zh")
    cursor.setPosition(1)
    assert "整数传送" in (hover.text_at(editor.view.cursorRect(cursor).center() + QPoint(2, 0)) or "")
    assert hover.text_at(QPoint(editor.view.viewport().width() - 5, point.y())) is None  # past the line's end
