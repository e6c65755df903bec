"""Failures in worker threads, as the window sees them: the port scanner goes on after its lister raised,
the reconnector with it, and a bug caught in a session thread is named once in the status bar."""

from __future__ import annotations

import logging
from collections.abc import Iterator

import pytest
import serial
from studio_fixtures import connect_sim

from app.device.events import SessionState
from app.device.ports import PortIdentity, PortInfo
from app.device.session import Session, SessionOptions
from app.robot.params.document import vendor_parameters
from app.ui import port_scanner
from app.ui.port_scanner import PortScanner
from app.ui.reconnect import Reconnector
from app.ui.session_bridge import SessionBridge

ADAPTER = PortIdentity(0x1A86, 0x7523, None, "1-1.2")


class FlakyLister:
    """`list_serial_ports` as pyserial's Windows lister has behaved: raising for a while, then listing."""

    def __init__(self, failures: list[Exception], ports: list[PortInfo]) -> None:
        self.failures = failures
        self.ports = ports
        self.calls = 0

    def __call__(self) -> list[PortInfo]:
        self.calls += 1
        if self.failures:
            raise self.failures.pop(0)
        return list(self.ports)


def _scan(qtbot, scanner: PortScanner) -> list[PortInfo]:
    with qtbot.waitSignal(scanner.found, timeout=5000) as blocker:
        scanner.scan()
    return blocker.args[0]


def _scan_errors(caplog: pytest.LogCaptureFixture) -> list[logging.LogRecord]:
    return [
        r for r in caplog.records if r.levelno >= logging.ERROR and r.getMessage().startswith("port scan")
    ]


def test_scans_go_on_after_the_lister_raised_and_the_error_is_logged_once(qtbot, monkeypatch, caplog) -> None:
    port = PortInfo("COM3", "CH340 USB serial (COM3)", ADAPTER)
    lister = FlakyLister([AttributeError("'NoneType' object has no attribute 'decode'")] * 3, [port])
    monkeypatch.setattr(port_scanner, "list_serial_ports", lister)
    scanner = PortScanner()
    assert [_scan(qtbot, scanner) for _ in range(3)] == [[], [], []]
    assert _scan(qtbot, scanner) == [port]  # the fourth scan ran, and listed
    assert lister.calls == 4
    (logged,) = _scan_errors(caplog)  # once for the three
    assert logged.exc_info is not None and logged.exc_info[0] is AttributeError
    scanner.deleteLater()


def test_an_oserror_lists_no_ports_without_a_traceback(qtbot, monkeypatch, caplog) -> None:
    monkeypatch.setattr(port_scanner, "list_serial_ports", FlakyLister([OSError("no /dev")], []))
    scanner = PortScanner()
    assert _scan(qtbot, scanner) == []
    assert _scan_errors(caplog) == []  # an expected condition, as before
    scanner.deleteLater()


@pytest.fixture
def lost_session(qtbot, tmp_path) -> Iterator[tuple[Session, SessionBridge, serial.SerialBase]]:
    """A session on sim:// whose cable was pulled, with its bridge and its port."""
    bridge = SessionBridge()
    session = Session(bridge.post, SessionOptions(poll_hz=20.0), parameters=vendor_parameters())
    session.connect(f"sim://?state={tmp_path / 'sim'}&clock=manual").result(5)
    assert session.link is not None
    port = session.link.port
    port.cable.unplug()
    qtbot.waitUntil(lambda: session.state is SessionState.LOST, timeout=5000)
    yield session, bridge, port
    session.close()
    bridge.deleteLater()


def test_the_reconnector_keeps_looking_after_a_scan_raised(qtbot, monkeypatch, lost_session) -> None:
    session, bridge, port = lost_session
    back = PortInfo(port.port, "CH340 USB serial", ADAPTER)
    lister = FlakyLister([AttributeError("lister bug")], [back])
    monkeypatch.setattr(port_scanner, "list_serial_ports", lister)
    reconnector = Reconnector(session, bridge, interval_s=60)
    reconnector.set_identity(ADAPTER)
    countdowns: list[int] = []
    reconnector.countdown.connect(countdowns.append)
    reconnector.attempt_now()
    qtbot.waitUntil(lambda: countdowns == [60], timeout=5000)  # the failed scan counted as "not back yet"
    assert session.state is SessionState.LOST
    port.cable.replug()
    reconnector.attempt_now()
    qtbot.waitUntil(lambda: session.state is SessionState.ONLINE, timeout=5000)
    assert lister.calls == 2
    reconnector.cancel()
    reconnector.deleteLater()


def test_a_bug_in_a_session_thread_is_named_once_in_the_status_bar(
    qtbot, window, tmp_path, monkeypatch
) -> None:
    connect_sim(qtbot, window, tmp_path)
    session = window.context.session
    ask = session.log.ask
    failures = 50

    def flaky(data: bytes, send):
        nonlocal failures
        if data == b"\x05" and failures:
            failures -= 1
            raise RuntimeError("poll bug")
        return ask(data, send)

    shown: list[str] = []
    window.statusBar().messageChanged.connect(shown.append)
    monkeypatch.setattr(session.log, "ask", flaky)
    qtbot.waitUntil(lambda: failures < 45, timeout=5000)
    expected = "Internal error in session poller: RuntimeError: poll bug."
    qtbot.waitUntil(lambda: window.statusBar().currentMessage().startswith(expected), timeout=5000)
    failures = 0
    answered = session.health[0]
    qtbot.waitUntil(lambda: session.health[0] > answered, timeout=5000)  # polling went on
    assert len([m for m in shown if m.startswith("Internal error")]) == 1
