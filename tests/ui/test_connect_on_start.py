"""`--connect COM3` at start: the port as the scan lists it, so its USB identity is remembered."""

from __future__ import annotations

import pytest
from studio_fixtures import close_window, open_window

from app.device.events import SessionState
from app.device.ports import PortIdentity, PortInfo
from app.ui import port_scanner
from app.ui import settings as keys

CH340 = PortIdentity(0x1A86, 0x7523, None, "1-4.2")


@pytest.fixture
def listed(monkeypatch: pytest.MonkeyPatch) -> list[PortInfo]:
    """What the scan finds: a CH340 on COM3, and a plain COM1."""
    ports = [PortInfo("COM3", "CH340 USB serial (COM3)", CH340), PortInfo("COM1", "serial port (COM1)")]
    monkeypatch.setattr(port_scanner, "list_serial_ports", lambda: list(ports))
    return ports


def test_connect_at_start_keeps_the_adapters_usb_identity(qtbot, tmp_path, listed) -> None:
    window = open_window(qtbot, tmp_path, "COM3")
    try:
        settings = window.context.settings
        # COM3 cannot be opened on this machine: the attempt ends in a failure naming it.
        qtbot.waitUntil(lambda: "COM3" in window.status.state.toolTip(), timeout=5000)
        assert settings.get(keys.LAST_PORT_URL) == "COM3"
        assert PortIdentity.from_text(settings.get(keys.LAST_PORT_IDENTITY)) == CH340
        assert window.status.port.text() == "CH340 USB serial (COM3)"
        assert window.connection.reconnector._identity == CH340
        assert window.connect_bar.selected_port().device == "COM3"
    finally:
        close_window(window)


def test_a_port_the_scan_does_not_list_is_opened_by_its_name(qtbot, tmp_path, listed) -> None:
    window = open_window(qtbot, tmp_path, "socket://127.0.0.1:1")
    try:
        qtbot.waitUntil(lambda: window.context.session.state is SessionState.DISCONNECTED
                        and "127.0.0.1" in window.status.state.toolTip(), timeout=5000)  # fmt: skip
        assert window.context.settings.get(keys.LAST_PORT_URL) == "socket://127.0.0.1:1"
        assert window.context.settings.get(keys.LAST_PORT_IDENTITY) == ""
    finally:
        close_window(window)


def test_a_port_chosen_before_the_scan_ends_is_not_overridden(qtbot, tmp_path, listed) -> None:
    window = open_window(qtbot, tmp_path, "COM3")
    try:
        chosen = PortInfo(f"sim://?state={tmp_path / 'sim'}&clock=manual", "Simulated controller")
        window.connection.connect_port(chosen, "gbk")  # before the GUI thread has seen the scan's result
        qtbot.waitUntil(lambda: window.context.session.state is SessionState.ONLINE, timeout=5000)
        with qtbot.waitSignal(window.connect_bar.scanner.found, timeout=5000):
            window.connect_bar.scanner.scan()
        assert window.context.settings.get(keys.LAST_PORT_URL) == chosen.device
        assert window.context.session.state is SessionState.ONLINE
    finally:
        close_window(window)
