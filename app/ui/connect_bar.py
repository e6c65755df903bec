"""The connect control: ports with readable names (the simulated controller first), encoding, connect."""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor

from PySide6.QtCore import QObject, QTimer, Signal, Slot
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QPushButton, QWidget

from app.device import conventions
from app.device.ports import PortInfo, list_serial_ports, simulator_port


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


class ConnectBar(QWidget):
    """Asks to connect (`connect_requested(url, encoding)`) or disconnect; shows what is offered."""

    connect_requested = Signal(str, str)
    disconnect_requested = Signal()

    def __init__(self, simulator_url: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._simulator_url = simulator_url
        self.ports = QComboBox(self)
        self.ports.setObjectName("ports")
        self.ports.setMinimumContentsLength(28)
        self.encoding = QComboBox(self)
        self.encoding.setObjectName("encoding")
        for name in conventions.WIRE_ENCODINGS:
            self.encoding.addItem(name.upper(), name)
        self.encoding.setToolTip(self.tr("Character encoding on the wire (GBK for Chinese comments)"))
        self.refresh = QPushButton(self.tr("Refresh"), self)
        self.refresh.setToolTip(self.tr("Look for serial ports again"))
        self.button = QPushButton(self.tr("Connect"), self)
        self.button.setObjectName("connect")
        layout = QHBoxLayout(self)
        layout.setContentsMargins(4, 0, 4, 0)
        layout.addWidget(QLabel(self.tr("Port:"), self))
        layout.addWidget(self.ports, 1)
        layout.addWidget(self.refresh)
        layout.addWidget(QLabel(self.tr("Encoding:"), self))
        layout.addWidget(self.encoding)
        layout.addWidget(self.button)
        self._connected = False
        self._scanner = PortScanner(self)
        self._scanner.found.connect(self.show_ports)
        self.refresh.clicked.connect(self._scanner.scan)
        self.button.clicked.connect(self._on_button)
        self.show_ports([])
        self._scanner.scan()

    @Slot(list)
    def show_ports(self, ports: list[PortInfo]) -> None:
        current = self.ports.currentData()
        self.ports.clear()
        sim = simulator_port()
        self.ports.addItem(self.tr("Simulated controller"), self._simulator_url)
        for port in ports:
            if port.device != sim.device:
                self.ports.addItem(port.description, port.device)
        index = self.ports.findData(current)
        self.ports.setCurrentIndex(max(index, 0))

    def selected_url(self) -> str:
        return str(self.ports.currentData())

    def set_connected(self, connected: bool) -> None:
        self._connected = connected
        self.button.setText(self.tr("Disconnect") if connected else self.tr("Connect"))
        self.ports.setEnabled(not connected)
        self.encoding.setEnabled(not connected)

    @Slot()
    def _on_button(self) -> None:
        if self._connected:
            self.disconnect_requested.emit()
        else:
            self.connect_requested.emit(self.selected_url(), str(self.encoding.currentData()))
