"""The main window against the simulated controller: connect, modes by the rules, emergency stop, a pulled
port and its reconnection, the port remembered, the layout kept."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from round_trip import PollWitness
from studio_fixtures import close_window, connect_sim, open_window

from app.device import conventions
from app.device.events import JobKind, SessionState
from app.device.link import Direction
from app.device.messages import Mode
from app.device.ports import PortInfo
from app.ui import settings as keys
from app.ui.main_window import MainWindow
from app.ui.motion_confirmation import Answer


def _connect_sim(qtbot, win: MainWindow, tmp_path, options: str = "&clock=manual") -> None:
    connect_sim(qtbot, win, tmp_path, options)  # past the parameter read-back on connect


@pytest.fixture
def traffic(window: MainWindow) -> list[bytes]:
    out: list[bytes] = []
    window.context.bridge.traffic.connect(
        lambda t: out.append(t.data) if t.direction is Direction.OUT else None
    )
    return out


def test_connects_and_shows_the_mode(qtbot, window: MainWindow, tmp_path) -> None:
    assert window.connect_bar.ports.itemText(0) == "Simulated controller"
    _connect_sim(qtbot, window, tmp_path)
    assert window.status.state.text() == "Connected"
    assert window.status.mode.text() == "Mode: Idle"
    assert window.connect_bar.button.text() == "Disconnect"
    assert not window.mode_buttons.button(Mode.IDLE).isEnabled()  # already there
    assert window.mode_buttons.button(Mode.DEBUG).isEnabled()


def test_controls_wait_for_a_connection_and_say_why(window: MainWindow) -> None:
    button = window.mode_buttons.button(Mode.DEBUG)
    assert not button.isEnabled()
    assert "Connect" in button.toolTip()
    assert not window.device_panel.estop.isEnabled()
    assert not window.device_panel.servo_on_button.isEnabled()


def test_mode_buttons_switch_and_debug_commands_follow(qtbot, window: MainWindow, tmp_path) -> None:
    _connect_sim(qtbot, window, tmp_path)
    assert not window.device_panel.servo_off_button.isEnabled()
    assert "debug mode" in window.device_panel.servo_off_button.toolTip()
    window.mode_buttons.button(Mode.DEBUG).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isChecked(), timeout=5000)
    qtbot.waitUntil(lambda: window.device_panel.servo_off_button.isEnabled(), timeout=5000)
    window.device_panel.servo_off_button.click()
    assert window.findChild(type(window.status.mode), "servo_state").text() == "Servo: off"
    controller = window.context.session.link.port.controller
    qtbot.waitUntil(lambda: not controller.machine.settings.servo_on, timeout=5000)


def test_run_to_idle_goes_through_stop(qtbot, window: MainWindow, tmp_path, traffic) -> None:
    _connect_sim(qtbot, window, tmp_path)
    window.device_panel.confirm_motion = lambda mode: Answer.YES  # Run asks first (test_motion_confirmation)
    window.mode_buttons.button(Mode.RUN).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.RUN).isChecked(), timeout=5000)
    assert window.device_panel.pause.isEnabled()
    before = len(traffic)
    window.mode_buttons.button(Mode.IDLE).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.IDLE).isChecked(), timeout=10000)
    after = [d for d in traffic[before:] if d != b"\x05"]
    assert after[0] == b"0" and b"\x10" in after


def test_file_mode_is_polled_without_a_fault(qtbot, window: MainWindow, tmp_path, traffic) -> None:
    _connect_sim(qtbot, window, tmp_path)
    window.mode_buttons.button(Mode.FILE).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.FILE).isChecked(), timeout=5000)
    polls = traffic.count(b"\x05")
    witness = PollWitness(conventions.POLL_HZ_DEFAULT)  # the window's session polls at this rate
    try:
        qtbot.waitUntil(witness.after(4), timeout=10_000)  # past UNANSWERED_POLLS_LIMIT poll periods
    finally:
        witness.close()
    # Polled while no transfer runs (an answer would show that the controller left file mode; none goes
    # out during a transfer: tests/device/test_emergency_stop_modes.py), and its silence is no fault.
    assert traffic.count(b"\x05") > polls
    assert window.mode_buttons.button(Mode.FILE).isChecked()
    assert window.status.state.text() == "Connected"


def test_escape_sends_the_emergency_stop_from_anywhere(qtbot, window: MainWindow, tmp_path, traffic) -> None:
    _connect_sim(qtbot, window, tmp_path)
    # Jobs run one after another: past this one, those started on connect (file mode) are over: idle.
    window.context.session.submit(JobKind.QUERY, lambda job: None).result(30)
    qtbot.waitUntil(lambda: window.context.session.mode is Mode.IDLE, timeout=5000)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    window.documents.current_editor().view.setFocus()
    QTest.keyClick(window.documents.current_editor().view, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: b"\x18" in traffic, timeout=3000)  # the vendor's file has _flagSoftRst=1
    # 0x18 only after the stop and 0x10: alone it stops nothing where o14 has no relay to NRST.
    stop = [d for d in traffic if d != b"\x05"]
    assert stop[stop.index(b"\x18") - 3 : stop.index(b"\x18") + 1] == [b"0", b"0\r\n", b"\x10", b"\x18"]
    assert window.statusBar().currentMessage().startswith("Emergency stop sent: 0x30 (pause), 0 (stop)")


def test_a_pulled_port_disables_controls_and_reconnects(qtbot, window: MainWindow, tmp_path) -> None:
    _connect_sim(qtbot, window, tmp_path)
    window.connection.reconnector._interval = 1  # a short countdown for the test
    port = window.context.session.link.port
    port.cable.unplug()
    qtbot.waitUntil(lambda: window.status.state.text() == "Port lost", timeout=5000)
    assert window.connection.banner.isVisible()
    assert not window.mode_buttons.button(Mode.DEBUG).isEnabled()
    assert not window.device_panel.estop.isEnabled()
    qtbot.waitUntil(lambda: "Reconnecting in" in window.connection.banner.message.text(), timeout=3000)
    qtbot.waitSignal(  # one attempt fails while the cable is out
        window.context.bridge.job_finished,
        check_params_cb=lambda e: e.kind is JobKind.RECONNECT and not e.ok,
        timeout=5000,
    ).wait()
    assert window.context.session.state is SessionState.LOST
    qtbot.waitUntil(lambda: "Reconnecting in" in window.connection.banner.message.text(), timeout=3000)
    port.cable.replug()
    qtbot.waitUntil(lambda: window.status.state.text() == "Connected", timeout=8000)
    # A reconnected controller may be another one: its parameter file is read again.
    qtbot.waitUntil(lambda: not window.parameter_reader.reading, timeout=10_000)
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.IDLE).isChecked(), timeout=20_000)
    assert not window.connection.banner.isVisible()


def test_cancel_stops_reconnecting(qtbot, window: MainWindow, tmp_path) -> None:
    _connect_sim(qtbot, window, tmp_path)
    window.context.session.link.port.cable.unplug()
    qtbot.waitUntil(lambda: window.connection.banner.isVisible(), timeout=5000)
    window.connection.banner.cancel.click()
    assert not window.connection.reconnector.active
    assert "Not reconnecting" in window.connection.banner.message.text()


def test_a_port_that_cannot_be_opened_is_reported(qtbot, window: MainWindow) -> None:
    window.connection.connect_port(PortInfo("/dev/ttyDOES-NOT-EXIST", "missing"), "gbk")
    qtbot.waitUntil(lambda: "/dev/ttyDOES-NOT-EXIST" in window.status.state.toolTip(), timeout=5000)
    assert window.status.state.text() == "Disconnected"


def test_the_port_and_layout_are_remembered(qtbot, tmp_path) -> None:
    win = open_window(qtbot, tmp_path)
    _connect_sim(qtbot, win, tmp_path)
    win.docks["safety_dock"].hide()
    close_window(win)
    assert win.context.settings.get(keys.LAST_PORT_URL).startswith("sim://")
    again = open_window(qtbot, tmp_path)
    try:
        assert again.connect_bar.selected_port().device.startswith("sim://")
        assert not again.docks["safety_dock"].isVisible()
    finally:
        close_window(again)


def test_a_failure_in_the_status_bar_is_cleared_by_the_next_success_of_its_kind(
    qtbot, window: MainWindow, tmp_path
) -> None:
    _connect_sim(qtbot, window, tmp_path)
    window.mode_buttons.button(Mode.DEBUG).click()
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isChecked(), timeout=5000)
    session, bar = window.context.session, window.statusBar()
    session.submit(JobKind.TEACH, lambda job: None).result(30)  # jobs run in turn: the earlier ones are over
    with session.link.port.controller.lock:  # the controller takes nothing in: the query gets no reply
        session.query("DE", timeout=0.2)
        qtbot.waitUntil(lambda: "The query failed: no reply to P=DE" in bar.currentMessage(), timeout=5000)
    failure = bar.currentMessage()
    with qtbot.waitSignal(window.context.bridge.job_finished, timeout=5000):
        session.teach()  # another kind of job: the query's failure stays
    assert bar.currentMessage() == failure
    with qtbot.waitSignal(window.context.bridge.job_finished, timeout=5000):
        session.query("DE")
    qtbot.waitUntil(lambda: bar.currentMessage() == "", timeout=5000)
