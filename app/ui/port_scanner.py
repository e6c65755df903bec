"""Serial ports listed on a worker thread (it can take a while on Windows), delivered on the GUI thread."""

from __future__ import annotations

import logging

from PySide6.QtCore import QObject, Signal, Slot

from app.device.faults import FaultWatch
from app.device.ports import PortInfo, list_serial_ports
from app.widgets.background import BackgroundCall, Outcome

_log = logging.getLogger(__name__)


class PortScanner(QObject):
    """Lists serial ports on a worker thread; `found` fires on the GUI thread, with no ports where the listing
    raised (pyserial's Windows lister has raised AttributeError): logged once per kind, later scans run."""

    found = Signal(list)  # list[PortInfo]

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._call = BackgroundCall("port-scan", self)
        self._call.finished.connect(self._on_finished)
        self._faults = FaultWatch(_log)

    def scan(self) -> None:
        self._call.start(_list_ports)

    @Slot(object)
    def _on_finished(self, outcome: Outcome) -> None:
        if outcome.error is not None:
            self._faults.caught("port scan", outcome.error)  # its traceback is the worker's
        self.found.emit(outcome.value if outcome.error is None else [])


def _list_ports() -> list[PortInfo]:
    try:
        return list_serial_ports()
    except OSError:
        return []
