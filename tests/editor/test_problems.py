"""Live checking, the Problems panel and the quick fixes, on the vendor's loop example among others."""

from __future__ import annotations

import threading
from pathlib import Path

from PySide6.QtCore import Qt
from PySide6.QtGui import QTextCursor
from PySide6.QtWidgets import QVBoxLayout, QWidget

from app.editor.live_check import DEBOUNCE_MS, LiveCheck
from app.editor.problems_panel import ProblemsModel, ProblemsPanel
from app.editor.program_editor import ProgramEditor
from app.findings import Severity
from app.robot.params.document import vendor_parameters

DATA = Path(__file__).resolve().parents[1] / "program" / "data"
VENDOR_LOOP = (DATA / "vendor_c_loop_1.txt").read_text(encoding="utf-8")
_kept: list[QWidget] = []  # the window owns the editor and the panel: it must outlive the helper's return
FAST_MS = 30  # a short pause after typing keeps these tests quick; the default is tested on its own


def _editor(qtbot, text: str, debounce_ms: int = FAST_MS) -> tuple[ProgramEditor, ProblemsPanel]:
    window = QWidget()  # one window as in the application: focus moves within it
    editor = ProgramEditor(window, debounce_ms=debounce_ms)
    panel = ProblemsPanel(window)
    layout = QVBoxLayout(window)
    layout.addWidget(editor)
    layout.addWidget(panel)
    qtbot.addWidget(window)
    _kept[:] = [window]
    panel.set_editor(editor)
    editor.set_text(text)
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=5000)
    return editor, panel


def _rows(panel: ProblemsPanel) -> list[tuple[str, int]]:
    model = panel.model
    return [
        (model.data(model.index(r, ProblemsModel.CODE)), model.data(model.index(r, ProblemsModel.LINE)))
        for r in range(model.rowCount())
    ]


def _select(panel: ProblemsPanel, code: str, line: int) -> None:
    row = _rows(panel).index((code, line))
    panel.table.setCurrentIndex(panel.model.index(row, 0))


def test_the_vendor_loop_example_shows_its_fullwidth_colons(qtbot) -> None:
    editor, panel = _editor(qtbot, VENDOR_LOOP)
    assert _rows(panel) == [("P003", 4), ("P001", 6), ("P003", 7), ("P003", 8), ("P001", 10)]
    model = panel.model
    message = model.data(model.index(0, ProblemsModel.MESSAGE))
    assert "full-width `：`" in message
    assert "replace with ASCII `:`" in model.data(model.index(0, 0), Qt.ItemDataRole.ToolTipRole)
    # the colons are underlined where they stand, and their lines marked in the gutter
    underlined = {(line, start) for line, start, _, _ in editor.view.underlines()}
    assert {(4, 10), (7, 8), (8, 29)} <= underlined
    assert editor.view.marks()[4] is Severity.ERROR


def test_a_quick_fix_clears_one_colon_and_fix_all_clears_the_rest_in_one_undo_step(qtbot) -> None:
    editor, panel = _editor(qtbot, VENDOR_LOOP)
    assert not panel.fix_button.isEnabled()  # nothing selected
    _select(panel, "P001", 6)
    assert not panel.fix_button.isEnabled()  # no fix for that one
    _select(panel, "P003", 4)
    assert panel.fix_button.isEnabled() and panel.fix_all_button.isEnabled()
    panel.fix_button.click()
    assert editor.view.document().findBlockByNumber(3).text() == "G08 LABEL1:"
    qtbot.waitUntil(lambda: [r for r in _rows(panel) if r[0] == "P003"] == [("P003", 7), ("P003", 8)])
    _select(panel, "P003", 8)
    panel.fix_all_button.click()
    qtbot.waitUntil(lambda: _rows(panel) == [("P001", 6), ("P001", 10)])
    assert "：" not in editor.text()
    assert editor.text() == VENDOR_LOOP.replace("：", ":")
    editor.view.undo()  # the whole file's fixes are one step
    assert editor.text().count("：") == 2


def test_a_fix_is_refused_once_the_text_changed_since_the_check(qtbot) -> None:
    editor, panel = _editor(qtbot, VENDOR_LOOP)
    _select(panel, "P003", 4)
    cursor = QTextCursor(editor.view.document())
    cursor.insertText("G08 MOV V9=#1\n")  # every line moves down one: the fix's line no longer holds
    before = editor.text()
    assert editor.apply_fixes([panel.selected().fix]) is False
    assert editor.text() == before
    qtbot.waitUntil(lambda: editor.live_check.current)
    assert [r for r in _rows(panel) if r[0] == "P003"] == [("P003", 5), ("P003", 8), ("P003", 9)]


def test_errors_come_first_and_a_click_goes_to_the_line(qtbot) -> None:
    # A header that states the wrong length is a warning (line 3); the error is on line 6.
    text = "WR=T_1\nTEST\n999\nG00 J1=10\nG00 J2=20\nG08 AJMP NOWHERE\n"
    editor, panel = _editor(qtbot, text)
    assert _rows(panel) == [("P006", 6), ("P023", 3)]
    assert panel.model.finding(1).severity is Severity.WARNING
    panel.window().show()
    qtbot.waitExposed(panel.window())
    index = panel.model.index(1, ProblemsModel.MESSAGE)
    with qtbot.waitSignal(panel.line_chosen) as chosen:
        qtbot.mouseClick(
            panel.table.viewport(), Qt.MouseButton.LeftButton, pos=panel.table.visualRect(index).center()
        )
    assert chosen.args == [3, 1]
    assert editor.view.textCursor().blockNumber() == 2


def test_the_parameters_in_use_feed_the_limit_check(qtbot) -> None:
    editor, panel = _editor(qtbot, "G00 J1=1000\nG08 END\n")
    assert _rows(panel) == []  # no parameters: no limits to hold it to
    editor.set_parameters(vendor_parameters())
    qtbot.waitUntil(lambda: _rows(panel) == [("P010", 1)], timeout=5000)
    editor.set_parameters(None)
    qtbot.waitUntil(lambda: _rows(panel) == [], timeout=5000)


def test_a_new_text_is_checked_on_the_worker_and_typing_once_after_the_pause_on_the_gui_thread(qtbot) -> None:
    # The first check reads the text whole, off the GUI thread; a small edit after it is checked again
    # line by line on the GUI thread, which a check on the worker would hold up all the same (the GIL).
    threads: list[str] = []
    editor = ProgramEditor(debounce_ms=DEBOUNCE_MS)
    qtbot.addWidget(editor)
    first_run = editor.live_check._checker.run

    def first(*args: object):
        threads.append(threading.current_thread().name)
        return first_run(*args)

    editor.live_check._checker.run = first  # type: ignore[method-assign]
    editor.set_text("G00 J1=10\n")
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=5000)
    assert len(threads) == 1 and threads[0].startswith("live-check")
    editor.live_check._checker.run = first_run  # type: ignore[method-assign]
    panel = ProblemsPanel()
    qtbot.addWidget(panel)
    panel.set_editor(editor)
    threads.clear()
    editor.live_check.checked.connect(lambda _result: threads.append("checked"))
    real_run = editor.live_check._checker.run

    def run(*args: object):  # records the thread the check runs on
        threads.append(threading.current_thread().name)
        return real_run(*args)

    editor.live_check._checker.run = run  # type: ignore[method-assign]
    editor.view.moveCursor(QTextCursor.MoveOperation.End)
    qtbot.keyClicks(editor.view, "G08 AJMP X")
    assert editor.live_check.pending and not editor.live_check.current
    assert threads == []  # nothing checked while typing
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=5000)
    assert threads == [threading.main_thread().name, "checked"]
    assert _rows(panel) == [("P006", 2)]


def test_a_result_overtaken_by_an_edit_is_dropped(qtbot) -> None:
    editor, panel = _editor(qtbot, "G00 J1=10\n")
    shown: list[int] = []
    editor.findings_changed.connect(lambda findings: shown.append(len(findings)))
    live: LiveCheck = editor.live_check
    cursor = QTextCursor(editor.view.document())
    cursor.movePosition(QTextCursor.MoveOperation.End)
    cursor.insertText("G08 AJMP A\n" + "// a long edit, checked on the worker\n" * 120)
    live.check_now()  # under way on the worker when the next edit lands
    assert live.running
    cursor.insertText("G08 AJMP B\n")
    qtbot.waitUntil(lambda: live.current, timeout=5000)
    assert shown == [2]  # the findings of the first edit alone were never shown
    assert _rows(panel) == [("P006", 2), ("P006", 123)]


def test_the_panel_follows_the_editor_it_is_given(qtbot) -> None:
    first, panel = _editor(qtbot, "G08 AJMP A\n")
    second = ProgramEditor(debounce_ms=FAST_MS)
    qtbot.addWidget(second)
    second.set_text("G00 J1=10\nG08 AJMP B\n")
    qtbot.waitUntil(lambda: second.live_check.current)
    panel.set_editor(second)
    assert _rows(panel) == [("P006", 2)]
    first.set_text("G08 AJMP A\nG08 AJMP C\n")  # the editor no longer shown changes nothing here
    qtbot.waitUntil(lambda: first.live_check.current)
    assert _rows(panel) == [("P006", 2)]
    panel.set_editor(first)
    assert _rows(panel) == [("P006", 1), ("P006", 2)]
    panel.set_editor(None)
    assert _rows(panel) == [] and not panel.fix_button.isEnabled()
