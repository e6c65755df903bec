"""Esc stops the arm while a modal question blocks the window, and does not answer the question."""

from __future__ import annotations

from PySide6.QtCore import Qt, QTimer
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QMessageBox
from studio_fixtures import connect_sim

from app.device.link import Direction
from app.device.messages import Mode
from app.ui.main_window import MainWindow


def _press_escape_in_the_dialog_then_cancel(window: MainWindow, seen: dict[str, object]) -> QTimer:
    def act() -> None:
        box = QApplication.activeModalWidget()
        if not isinstance(box, QMessageBox):
            return  # not shown yet: the timer comes again
        timer.stop()
        QTest.keyClick(box, Qt.Key.Key_Escape)
        seen["still_open"] = box.isVisible()
        seen["status"] = window.statusBar().currentMessage()
        box.button(QMessageBox.StandardButton.Cancel).click()

    timer = QTimer(window)
    timer.timeout.connect(act)
    timer.start(20)
    return timer


def test_escape_in_a_question_stops_the_arm_and_leaves_the_question_open(qtbot, window, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    sent: list[bytes] = []
    bridge = window.context.bridge
    bridge.traffic.connect(lambda t: sent.append(t.data) if t.direction is Direction.OUT else None)
    seen: dict[str, object] = {}
    timer = _press_escape_in_the_dialog_then_cancel(window, seen)
    window.mode_buttons.button(Mode.RESET).click()  # asks; returns once the dialog is answered
    timer.stop()
    assert seen["still_open"] is True  # Esc did not answer the question
    assert str(seen["status"]).startswith("Emergency stop sent:")
    qtbot.waitUntil(lambda: b"\x10" in sent, timeout=3000)
    assert b"\x15" not in sent  # Cancel: the reset never went out


def test_without_a_connection_escape_closes_a_question_as_usual(qtbot, window) -> None:
    closed: dict[str, bool] = {}

    def act() -> None:
        box = QApplication.activeModalWidget()
        if isinstance(box, QMessageBox):
            timer.stop()
            QTest.keyClick(box, Qt.Key.Key_Escape)
            closed["closed"] = not box.isVisible()

    timer = QTimer(window)
    timer.timeout.connect(act)
    timer.start(20)
    QMessageBox.question(window, "Question", "Close me with Esc")
    timer.stop()
    assert closed["closed"] is True
