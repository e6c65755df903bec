"""Teach against the simulated controller: `0` sent, the teach line taken, the program line inserted."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QPlainTextEdit, QVBoxLayout, QWidget
from studio_fixtures import close_window, connect_sim, open_window

from app.device.messages import Mode, TeachForm
from app.ui.position_panel import PositionPanel
from app.ui.teach_action import insert_taught_line

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

POWER_ON_JOINT_LINE = "G00 J1=0.000 J2=0.000 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000"
POWER_ON_CARTESIAN_LINE = "G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000"


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _window(qtbot, studio: MotionStudio, debug: bool = True) -> tuple[PositionPanel, QPlainTextEdit]:
    """The panel beside a program text, wired as the main window wires them."""
    window = QWidget()
    qtbot.addWidget(window)
    studio.windows.append(window)
    panel = PositionPanel(studio.context, window)
    editor = QPlainTextEdit(window)
    layout = QVBoxLayout(window)
    layout.addWidget(panel)
    layout.addWidget(editor)
    panel.line_taught.connect(lambda line: insert_taught_line(editor, line))
    window.show()
    qtbot.waitExposed(window)
    if debug:
        enter_debug_mode(studio)
        qtbot.waitUntil(panel.teach_action.isEnabled, timeout=5000)
    return panel, editor


def _teach(qtbot, studio: MotionStudio, panel: PositionPanel, editor: QPlainTextEdit, lines: int) -> None:
    before = studio.traffic.count("0")
    panel.teach_button.click()
    qtbot.waitUntil(lambda: editor.toPlainText().count("\n") == lines, timeout=5000)
    assert studio.traffic.count("0") == before + 1


def test_teach_inserts_the_joint_line(qtbot, studio) -> None:
    panel, editor = _window(qtbot, studio)
    _teach(qtbot, studio, panel, editor, 1)
    assert editor.toPlainText() == POWER_ON_JOINT_LINE + "\n"
    studio.session.move_joints({1: 12.5, 2: -20.25})
    qtbot.waitUntil(lambda: "G00 J1=12.500 J2=-20.250" in studio.traffic.lines(), timeout=3000)
    studio.advance_until_at_rest()
    _teach(qtbot, studio, panel, editor, 2)
    assert editor.toPlainText().splitlines() == [
        POWER_ON_JOINT_LINE,
        "G00 J1=12.500 J2=-20.250 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000",
    ]
    assert "Taught" in panel.teach_message.text()


def test_teach_inserts_the_cartesian_line_computed_by_our_kinematics(qtbot, studio) -> None:
    panel, editor = _window(qtbot, studio)
    panel.teach_form.setCurrentIndex(panel.teach_form.findData(TeachForm.CARTESIAN))
    _teach(qtbot, studio, panel, editor, 1)
    assert editor.toPlainText() == POWER_ON_CARTESIAN_LINE + "\n"


def test_a_cartesian_teach_output_becomes_a_joint_line_by_inverse_kinematics(qtbot, studio) -> None:
    panel, editor = _window(qtbot, studio)
    studio.session.send_line("G07 GCM=1")  # the controller teaches in Cartesian form
    panel.teach_form.setCurrentIndex(panel.teach_form.findData(TeachForm.JOINT))
    _teach(qtbot, studio, panel, editor, 1)
    assert editor.toPlainText() == POWER_ON_JOINT_LINE + "\n"


def test_ctrl_t_teaches_and_the_form_is_remembered(qtbot, studio) -> None:
    panel, editor = _window(qtbot, studio)
    window = panel.window()
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    panel.teach_form.setCurrentIndex(panel.teach_form.findData(TeachForm.CARTESIAN))
    qtbot.keyClick(editor, Qt.Key.Key_T, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(lambda: editor.toPlainText() == POWER_ON_CARTESIAN_LINE + "\n", timeout=5000)
    assert panel.teach_action.shortcut().toString() == "Ctrl+T"
    again = PositionPanel(studio.context)
    qtbot.addWidget(again)
    assert again.teach.form is TeachForm.CARTESIAN


def test_teach_needs_debug_mode(qtbot, studio) -> None:
    panel, _editor = _window(qtbot, studio, debug=False)
    qtbot.waitUntil(lambda: studio.session.mode is not None, timeout=5000)
    assert not panel.teach_action.isEnabled()
    panel.teach_action.trigger()
    studio.round_trip()
    assert studio.traffic.count("0") == 0


def test_taught_lines_go_in_at_the_cursor_as_lines_of_their_own(qtbot) -> None:
    editor = QPlainTextEdit()
    qtbot.addWidget(editor)
    editor.setPlainText("G06 T=500\nG00 J1=0")
    cursor = editor.textCursor()
    cursor.setPosition(4)  # inside the first line
    editor.setTextCursor(cursor)
    insert_taught_line(editor, "A")
    insert_taught_line(editor, "B")
    assert editor.toPlainText() == "G06 T=500\nA\nB\nG00 J1=0"
    cursor.setPosition(len("G06 T=500\nA\nB\n"))  # at the start of the last line
    editor.setTextCursor(cursor)
    insert_taught_line(editor, "C")
    assert editor.toPlainText() == "G06 T=500\nA\nB\nC\nG00 J1=0"


def test_teach_in_the_window_goes_into_the_current_tab_at_the_cursor_or_a_new_tab(qtbot, tmp_path) -> None:
    window = open_window(qtbot, tmp_path)
    try:
        connect_sim(qtbot, window, tmp_path)
        assert window.context.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        qtbot.waitUntil(window.position_panel.teach_action.isEnabled, timeout=5000)
        documents = window.documents
        first = documents.current_document()
        second = documents.new_document("G06 T=500\nG00 J1=0\n", title="pick")
        cursor = second.editor.view.textCursor()
        cursor.setPosition(3)  # inside the first line: the point goes in after it
        second.editor.view.setTextCursor(cursor)
        window.position_panel.teach_button.click()
        qtbot.waitUntil(lambda: POWER_ON_JOINT_LINE in second.editor.text(), timeout=5000)
        assert second.editor.text() == f"G06 T=500\n{POWER_ON_JOINT_LINE}\nG00 J1=0\n"
        assert second.unsaved and first.editor.text() == ""
        for document in documents.documents():
            document.set_unsaved(False)
            documents.close_document(document)
        assert documents.current_editor() is None
        window.position_panel.teach_button.click()  # no tab open: one is made for it
        qtbot.waitUntil(lambda: documents.current_editor() is not None, timeout=5000)
        assert documents.current_editor().text() == POWER_ON_JOINT_LINE + "\n"
    finally:
        close_window(window)
