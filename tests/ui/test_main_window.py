"""The first window: connects to the simulated controller and shows its mode; mode buttons switch it."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from app.device.messages import Mode
from app.ui.application import build_window, create_application
from app.ui.main_window import MainWindow


@pytest.fixture
def window(qtbot, tmp_path) -> Iterator[MainWindow]:
    create_application([])
    win, session = build_window()
    qtbot.addWidget(win)
    win.show()
    yield win
    session.close()


def _connect(qtbot, win: MainWindow, url: str) -> None:
    index = win.connect_bar.ports.findData(url)
    if index < 0:
        win.connect_bar.ports.addItem(url, url)
        index = win.connect_bar.ports.findData(url)
    win.connect_bar.ports.setCurrentIndex(index)
    win.connect_bar.button.click()


def test_window_connects_to_the_simulator_and_shows_the_mode(qtbot, window: MainWindow, tmp_path) -> None:
    assert window.connect_bar.ports.itemText(0) == "Simulated controller"
    _connect(qtbot, window, f"sim://?state={tmp_path}")
    qtbot.waitUntil(lambda: window.status.mode.text() == "Mode: Idle", timeout=5000)
    assert window.status.state.text() == "Connected"
    assert window.mode_buttons.button(Mode.IDLE).isChecked()
    assert window.connect_bar.button.text() == "Disconnect"


def test_mode_button_switches_the_controller(qtbot, window: MainWindow, tmp_path) -> None:
    _connect(qtbot, window, f"sim://?state={tmp_path}")
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.IDLE).isChecked(), timeout=5000)
    window.mode_buttons.button(Mode.DEBUG).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isChecked(), timeout=5000)
    assert window.status.mode.text() == "Mode: Debug"
    window.connect_bar.button.click()  # disconnect
    qtbot.waitUntil(lambda: window.status.state.text() == "Disconnected", timeout=5000)
    assert not window.mode_buttons.button(Mode.IDLE).isEnabled()


def test_a_port_that_cannot_be_opened_is_reported(qtbot, window: MainWindow) -> None:
    _connect(qtbot, window, "/dev/ttyDOES-NOT-EXIST")
    qtbot.waitUntil(lambda: "/dev/ttyDOES-NOT-EXIST" in window.status.state.toolTip(), timeout=5000)
    assert window.status.state.text() == "Disconnected"
    assert "/dev/ttyDOES-NOT-EXIST" in window.status.state.toolTip()
