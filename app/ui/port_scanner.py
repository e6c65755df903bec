"""Serial ports listed on a worker thread (it can take a while on Windows), delivered on the GUI thread."""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor

from PySide6.QtCore import QObject, QTimer, Signal, Slot

from app.device.ports import PortInfo, list_serial_ports


class PortScanner(QObject):
    """Lists serial ports on a worker thread (it can take a while on Windows); `found` fires on the GUI
    thread. The thread only fills a future, which a timer of this object collects: nothing is emitted from
    the thread, so closing the window while a scan runs is harmless."""

    found = Signal(list)  # list[PortInfo]

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="port-scan")
        self._pending: Future[list[PortInfo]] | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(50)
        self._timer.timeout.connect(self._collect)

    def scan(self) -> None:
        if self._pending is None:
            self._pending = self._pool.submit(_list_ports)
            self._timer.start()

    @Slot()
    def _collect(self) -> None:
        if self._pending is None or not self._pending.done():
            return
        ports, self._pending = self._pending.result(), None
        self._timer.stop()
        self.found.emit(ports)


def _list_ports() -> list[PortInfo]:
    try:
        return list_serial_ports()
    except OSError:
        return []
