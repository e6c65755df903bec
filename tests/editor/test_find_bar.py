"""The find and replace bar: plain, whole-word and regex search, the count, replace one and all, Esc."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QKeySequence, QTextFormat
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QWidget

from app.editor.find_bar import MATCH_COLOUR, SearchOptions
from app.editor.program_editor import ProgramEditor

PROGRAM = "G00 J1=10\nG08 MOV V10=#1\nG00 J1=V10\nG08 MOV V100=#2\n// v10 in a comment\n"


def _editor(qtbot, text: str = PROGRAM) -> ProgramEditor:
    editor = ProgramEditor(debounce_ms=10_000)  # no check runs: these tests are about the bar
    qtbot.addWidget(editor)
    editor.resize(700, 400)
    editor.set_text(text)
    editor.show()
    return editor


def _search(editor: ProgramEditor, text: str, options: SearchOptions | None = None) -> None:
    bar = editor.find_bar
    bar.open_find()
    if options is not None:
        bar.set_options(options)
    bar.find_field.setText(text)


def _selected(editor: ProgramEditor) -> tuple[int, str]:
    cursor = editor.view.textCursor()
    return cursor.blockNumber() + 1, cursor.selectedText()


def _marks(editor: ProgramEditor) -> list[str]:
    """The texts the view marks as matches (not the current line, not the findings' underlines)."""
    selections = editor.view.extraSelections()
    return [s.cursor.selectedText() for s in selections if s.format.background().color() == MATCH_COLOUR]


def test_find_counts_marks_and_steps_through_matches(qtbot) -> None:
    editor = _editor(qtbot)
    _search(editor, "v10")
    bar = editor.find_bar
    assert bar.isVisible() and not bar.replace_field.isVisible()
    assert bar.match_count() == 4  # V10 twice, V100 (no whole word), v10 in the comment
    assert _marks(editor) == ["V10", "V10", "V10", "v10"]
    assert _selected(editor) == (2, "V10")
    assert bar.status.text() == "1 of 4"
    bar.find_next()
    assert _selected(editor) == (3, "V10") and bar.status.text() == "2 of 4"
    bar.find_previous()
    bar.find_previous()  # before the first: round to the last
    assert _selected(editor) == (5, "v10") and bar.status.text() == "4 of 4"
    bar.find_next()  # after the last: round to the first
    assert bar.status.text() == "1 of 4"
    editor.view.go_to_line(1)
    assert bar.status.text() == "4 matches"  # no match selected


def test_match_case_and_whole_word(qtbot) -> None:
    editor = _editor(qtbot)
    _search(editor, "v10", SearchOptions(case_sensitive=True))
    assert editor.find_bar.match_count() == 1
    _search(editor, "V10", SearchOptions(whole_word=True))
    comment = PROGRAM.index("v10 in")
    # Not V100; the v10 of the comment too.
    assert editor.find_bar.matches() == [(18, 21), (32, 35), (comment, comment + 3)]
    _search(editor, "V10", SearchOptions(case_sensitive=True, whole_word=True))
    assert editor.find_bar.match_count() == 2


def test_regular_expressions_and_an_invalid_one(qtbot) -> None:
    editor = _editor(qtbot)
    _search(editor, r"V\d{3}", SearchOptions(regex=True))
    assert editor.find_bar.match_count() == 1 and _selected(editor) == (4, "V100")
    editor.find_bar.find_field.setText("MOV V(1")  # unbalanced: an error in red, never an exception
    bar = editor.find_bar
    assert bar.status.text().startswith("Invalid pattern: missing ), unterminated subpattern")
    assert "d32f2f" in bar.status.styleSheet() and "d32f2f" in bar.find_field.styleSheet()
    assert bar.match_count() == 0 and _marks(editor) == []
    bar.find_next()  # nothing to go to, nothing raised
    bar.regex_button.setChecked(False)  # the same text, literally: no match, no error
    assert bar.status.text() == "No matches" and bar.find_field.styleSheet() == ""


def test_replace_one_then_all_as_one_undo_step(qtbot) -> None:
    editor = _editor(qtbot)
    bar = editor.find_bar
    bar.open_replace()
    assert bar.replace_field.isVisible()
    bar.set_options(SearchOptions(whole_word=True, case_sensitive=True))
    bar.find_field.setText("V10")
    bar.replace_field.setText("V11")
    bar.replace_one()  # the selected match on line 2, then the next is selected
    assert editor.text().splitlines()[1] == "G08 MOV V11=#1"
    assert _selected(editor) == (3, "V10")
    editor.view.document().clearUndoRedoStacks()
    before = editor.text()
    bar.find_field.setText("J1")
    assert bar.replace_all() == 2
    assert editor.text() == before.replace("J1=", "V11=")
    assert bar.match_count() == 0
    editor.view.undo()  # one step takes every replacement back
    assert editor.text() == before
    assert not editor.view.document().isUndoAvailable()


def test_regex_replacement_expands_groups_and_refuses_a_bad_one(qtbot) -> None:
    editor = _editor(qtbot)
    bar = editor.find_bar
    bar.open_replace()
    bar.set_options(SearchOptions(regex=True, case_sensitive=True))
    bar.find_field.setText(r"MOV (V\d+)=#(\d+)")
    bar.replace_field.setText(r"MOV \1=#\2\2")
    assert bar.replace_all() == 2
    assert "G08 MOV V10=#11" in editor.text() and "G08 MOV V100=#22" in editor.text()
    before = editor.text()
    bar.find_field.setText(r"J(1)")
    bar.replace_field.setText(r"J\3")
    assert bar.replace_all() == 0
    assert editor.text() == before  # nothing half replaced
    assert bar.status.text().startswith("Invalid replacement: invalid group reference 3")


def test_marks_live_beside_the_current_line_and_findings(qtbot) -> None:
    editor = _editor(qtbot)
    editor.live_check.check_now()
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=5000)
    editor.set_text("G08 AJMP NOWHERE\nG00 J1=10\n")  # a jump to a missing label: an underline
    editor.live_check.check_now()
    qtbot.waitUntil(lambda: bool(editor.view.underlines()), timeout=5000)
    _search(editor, "J1")
    selections = editor.view.extraSelections()
    assert selections[0].format.property(QTextFormat.Property.FullWidthSelection)  # the current line
    assert _marks(editor)[0] == "J1"
    assert editor.view.underlines()  # still there
    editor.find_bar.close_bar()
    assert _marks(editor) == [] and not editor.find_bar.isVisible() and editor.view.underlines()


def test_edits_recount_after_a_pause(qtbot) -> None:
    editor = _editor(qtbot)
    _search(editor, "MOV")
    assert editor.find_bar.match_count() == 2
    assert editor.find_bar.status.text() == "1 of 2"
    editor.view.appendPlainText("G08 MOV V1=#3")
    assert editor.find_bar.status.text() == "1 of 2"  # not at each keystroke
    qtbot.waitUntil(lambda: editor.find_bar.status.text() == "1 of 3", timeout=3000)
    assert _marks(editor) == ["MOV", "MOV", "MOV"]


def _focused(qtbot, editor: ProgramEditor, widget: QWidget) -> None:
    editor.activateWindow()
    qtbot.waitUntil(editor.isActiveWindow, timeout=3000)
    widget.setFocus()
    qtbot.waitUntil(widget.hasFocus, timeout=3000)


def test_the_shortcuts(qtbot) -> None:
    editor = _editor(qtbot)
    _focused(qtbot, editor, editor.view)
    QTest.keyClick(editor.view, Qt.Key.Key_F, Qt.KeyboardModifier.ControlModifier)
    bar = editor.find_bar
    assert bar.isVisible() and bar.find_field.hasFocus() and not bar.replace_field.isVisible()
    QTest.keyClicks(bar.find_field, "G00")
    assert _selected(editor) == (1, "G00")
    QTest.keyClick(bar.find_field, Qt.Key.Key_F3)
    assert _selected(editor) == (3, "G00")
    QTest.keyClick(bar.find_field, Qt.Key.Key_F3, Qt.KeyboardModifier.ShiftModifier)
    assert _selected(editor) == (1, "G00")
    QTest.keyClick(bar.find_field, Qt.Key.Key_Escape)  # no emergency stop in this window: Esc closes
    assert not bar.isVisible() and editor.view.hasFocus()
    QTest.keyClick(editor.view, Qt.Key.Key_H, Qt.KeyboardModifier.ControlModifier)
    assert bar.isVisible() and bar.replace_field.isVisible()
    assert bar.find_field.text() == "G00"  # the selection


def _window_with_estop(qtbot) -> tuple[QWidget, ProgramEditor, list[bool]]:
    window = QWidget()
    qtbot.addWidget(window)
    editor = ProgramEditor(window, debounce_ms=10_000)
    editor.set_text(PROGRAM)
    stops: list[bool] = []
    estop = QAction("Emergency stop", window)  # as the main window's: Esc, application-wide
    estop.setShortcut(QKeySequence("Esc"))
    estop.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
    estop.triggered.connect(lambda: stops.append(True))
    window.addAction(estop)
    window.resize(700, 400)
    window.show()
    return window, editor, stops


def test_escape_still_stops_the_arm_and_the_bar_stays_open(qtbot) -> None:
    _window, editor, stops = _window_with_estop(qtbot)
    editor.find_bar.open_find()
    field = editor.find_bar.find_field
    _focused(qtbot, editor, field)
    QTest.keyClick(field, Qt.Key.Key_Escape)
    assert stops == [True]
    assert editor.find_bar.isVisible()  # the close button closes it
    editor.find_bar.close_button.click()
    assert not editor.find_bar.isVisible()


def test_escape_closes_the_bar_only_where_the_window_allows(qtbot) -> None:
    _window, editor, stops = _window_with_estop(qtbot)
    connected = [True]
    editor.find_bar.close_on_escape = lambda: not connected[0]
    editor.find_bar.open_find()
    field = editor.find_bar.find_field
    _focused(qtbot, editor, field)
    QTest.keyClick(field, Qt.Key.Key_Escape)
    assert stops == [True] and editor.find_bar.isVisible()  # connected: the stop, not the bar
    connected[0] = False
    QTest.keyClick(field, Qt.Key.Key_Escape)
    assert stops == [True] and not editor.find_bar.isVisible()
