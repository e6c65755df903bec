"""Serial ports listed on a worker thread (it can take a while on Windows), delivered on the GUI thread."""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal, Slot

from app.device.ports import PortInfo, list_serial_ports
from app.ui.background import BackgroundCall, Outcome


class PortScanner(QObject):
    """Lists serial ports on a worker thread; `found` fires on the GUI thread."""

    found = Signal(list)  # list[PortInfo]

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._call = BackgroundCall("port-scan", self)
        self._call.finished.connect(self._on_finished)

    def scan(self) -> None:
        self._call.start(_list_ports)

    @Slot(object)
    def _on_finished(self, outcome: Outcome) -> None:
        self.found.emit(outcome.value if outcome.error is None else [])


def _list_ports() -> list[PortInfo]:
    try:
        return list_serial_ports()
    except OSError:
        return []
