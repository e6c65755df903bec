"""The window on the kinematics backend in use (scripts/test.sh runs it on Pinocchio and on NumPy): the
About box names it, and the connected arm's pose is shown from it."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QApplication, QMessageBox
from studio_fixtures import close_window, connect_sim, open_window

from app.device.messages import Mode
from app.robot.kinematics import available_backends, make_kinematics

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too


def _read_and_close_the_dialog(texts: list[str]) -> None:
    box = QApplication.activeModalWidget()
    if not isinstance(box, QMessageBox):
        QTimer.singleShot(10, lambda: _read_and_close_the_dialog(texts))  # not shown yet
        return
    texts.append(box.text())
    box.accept()


def test_the_about_box_names_the_backend_and_the_pose_comes_from_it(qtbot, tmp_path) -> None:
    window = open_window(qtbot, tmp_path)
    try:
        expected = available_backends()[0]  # "numpy" where Pinocchio is absent or switched off
        assert window.context.robot.kinematics.name == expected
        texts: list[str] = []
        QTimer.singleShot(0, lambda: _read_and_close_the_dialog(texts))
        window.show_about()  # modal: returns once the timer has read and closed it
        assert len(texts) == 1 and f"Kinematics: {expected}" in texts[0]
        connect_sim(qtbot, window, tmp_path)
        window.mode_buttons.button(Mode.DEBUG).click()
        panel = window.position_panel
        qtbot.waitUntil(panel.read_button.isEnabled, timeout=5000)
        qtbot.mouseClick(panel.read_button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: panel.cartesian["X"].text() != "—", timeout=5000)
        controller = window.context.session.link.port.controller
        pose = make_kinematics(controller.parameters, expected).fk(controller.joints_deg)
        shown = [panel.cartesian[name].text() for name in "XYZABC"]
        assert shown == [f"{value:.3f}" for value in pose.as_tuple()]
    finally:
        close_window(window)
