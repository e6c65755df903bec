"""The emergency stop in the window: the status bar says what was sent, the button's tooltip how it stops."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QCoreApplication

from app.device.events import JobKind
from app.device.link import Direction, Origin
from app.device.messages import Mode
from app.device.ports import PortInfo
from app.device.position_trust import PositionTrust
from app.robot.params.model import RobotParameters
from app.ui.main_window import MainWindow


@pytest.fixture
def traffic(window: MainWindow) -> list[bytes]:
    out: list[bytes] = []
    window.context.bridge.traffic.connect(
        lambda t: out.append(t.data) if t.direction is Direction.OUT and t.origin is not Origin.POLL else None
    )
    return out


def _connect(qtbot, window: MainWindow, tmp_path) -> None:
    port = PortInfo(f"sim://?state={tmp_path / 'sim'}&clock=manual", "Simulated controller")
    window.connection.connect_port(port, "gbk")
    # Connecting reads the parameter file (file mode, twice): about 1.5 s, much longer on a loaded machine.
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.IDLE).isChecked(), timeout=20_000)
    # Jobs run one after another: past this one, those the window starts on connect are over.
    window.context.session.submit(JobKind.QUERY, lambda job: None).result(30)
    QCoreApplication.processEvents()  # what they posted to the bridge meanwhile
    qtbot.waitUntil(lambda: window.context.session.mode is Mode.IDLE, timeout=5000)


def test_the_status_bar_names_the_bytes_sent_in_debug_mode(qtbot, window, tmp_path, traffic) -> None:
    _connect(qtbot, window, tmp_path)
    assert window.context.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isChecked(), timeout=5000)
    before = len(traffic)
    window.device_panel.estop.click()
    assert window.statusBar().currentMessage() == (
        "Emergency stop sent: 0 (stop), 0x10 (idle), 0x18 (soft reset)."
    )
    qtbot.waitUntil(lambda: b"\x18" in traffic[before:], timeout=3000)
    reset = traffic.index(b"\x18", before)
    assert traffic[reset - 2 : reset + 1] == [b"0\r\n", b"\x10", b"\x18"]  # the debug stop, idle, soft reset


def test_cancelled_jobs_do_not_hide_what_the_emergency_stop_sent(qtbot, window: MainWindow, tmp_path) -> None:
    _connect(qtbot, window, tmp_path)
    session = window.context.session
    shown_since: list[str] = []
    window.statusBar().messageChanged.connect(shown_since.append)
    session.query("VE", timeout=30.0)  # lines in idle mode are ignored: it waits for a reply that never comes
    window.estop_action.trigger()
    shown = window.statusBar().currentMessage()
    assert shown.startswith("Emergency stop sent: ")
    # Read from the messages shown: a query that succeeds soon after (the speed panel's) ends the failure.
    qtbot.waitUntil(lambda: any("cancelled" in m for m in shown_since), timeout=10_000)
    assert next(m for m in shown_since if "cancelled" in m).startswith(shown)


def test_a_query_that_succeeds_after_the_stop_leaves_what_the_stop_sent(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, tmp_path)
    session = window.context.session
    shown_since: list[str] = []
    window.statusBar().messageChanged.connect(shown_since.append)
    queries_ok: list[bool] = []
    window.context.bridge.job_finished.connect(
        lambda e: queries_ok.append(True) if e.kind is JobKind.QUERY and e.ok else None
    )
    session.query("VE", timeout=30.0)
    window.estop_action.trigger()
    shown = window.statusBar().currentMessage()
    qtbot.waitUntil(lambda: any("cancelled" in m for m in shown_since), timeout=10_000)
    assert session.set_mode(Mode.DEBUG).result(10) is Mode.DEBUG
    before = len(queries_ok)
    session.query("VE", timeout=5.0).result(10)
    qtbot.waitUntil(lambda: len(queries_ok) > before, timeout=5000)  # its success has reached the window
    assert window.statusBar().currentMessage() == shown


def test_escape_while_not_connected_says_nothing_was_sent(qtbot, window: MainWindow) -> None:
    window.estop_action.trigger()
    assert window.statusBar().currentMessage() == "Emergency stop: not connected, nothing was sent."


def test_the_tooltip_says_how_the_stop_works_with_this_parameter_file(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, tmp_path)
    tip = window.device_panel.estop.toolTip()
    assert "0 in debug, 0x30 in run and homing" in tip and "then soft reset (0x18)" in tip
    robot = window.context.robot
    robot.set_parameters(RobotParameters.from_values({"_flagSoftRst": "0"}, base=robot.parameters))
    assert "soft reset (0x18) is off in the parameter file" in window.device_panel.estop.toolTip()


def test_debug_mode_is_taken_at_once_after_a_stop_left_positions_not_homed(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, tmp_path)
    session = window.context.session
    window.estop_action.trigger()  # the vendor's file enables 0x18: positions not homed
    qtbot.waitUntil(lambda: session.position_trust is PositionTrust.NOT_HOMED, timeout=10_000)
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isEnabled(), timeout=10_000)
    window.mode_buttons.button(Mode.DEBUG).click()  # debug moves nothing by itself: no question, no error
    qtbot.waitUntil(lambda: session.mode is Mode.DEBUG, timeout=10_000)
