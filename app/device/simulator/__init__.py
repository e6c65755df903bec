"""A RobotAnno controller in software, reachable exactly like hardware (sim://, TCP, pty). No Qt."""

from __future__ import annotations

URL_HANDLER_PACKAGE = "app.device.simulator.urlhandler"


def register_url_scheme() -> None:
    """Make `serial.serial_for_url("sim://…")` open the simulated controller. Safe to call again."""
    import serial

    if URL_HANDLER_PACKAGE not in serial.protocol_handler_packages:
        serial.protocol_handler_packages.append(URL_HANDLER_PACKAGE)
