"""The connect control: ports with readable names (the simulated controller first), encoding, connect."""

from __future__ import annotations

from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QPushButton, QWidget

from app.device import conventions
from app.device.ports import PortIdentity, PortInfo, find_by_identity
from app.ui.port_scanner import PortScanner


class ConnectBar(QWidget):
    """Asks to connect (`connect_requested(PortInfo, encoding)`) or disconnect; shows what is offered."""

    connect_requested = Signal(object, str)
    disconnect_requested = Signal()

    def __init__(self, simulator_url: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._simulator = PortInfo(simulator_url, self.tr("Simulated controller"))
        self._offered: list[PortInfo] = []
        self._wanted: tuple[str, PortIdentity | None] | None = None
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
        self.scanner = PortScanner(self)
        self.scanner.found.connect(self.show_ports)
        self.refresh.clicked.connect(self.scanner.scan)
        self.button.clicked.connect(self._on_button)
        self.show_ports([])
        self.scanner.scan()

    @Slot(list)
    def show_ports(self, ports: list[PortInfo]) -> None:
        current = self.selected_port()
        self._offered = [self._simulator, *(p for p in ports if not p.is_simulator)]
        self.ports.clear()
        for port in self._offered:
            self.ports.addItem(port.description, port.device)
        if self._wanted is not None:
            self._select(*self._wanted)
        else:
            self._select(current.device, current.identity)

    def remember(self, url: str, identity: PortIdentity | None) -> None:
        """Select this port whenever it is offered (by USB identity where known: COM numbers change)."""
        self._wanted = (url, identity)
        self._select(url, identity)

    def _select(self, url: str, identity: PortIdentity | None) -> None:
        found = find_by_identity(identity, self._offered) if identity is not None else None
        device = found.device if found is not None else url
        index = self.ports.findData(device)
        if index < 0 and url.startswith("sim:"):
            index = 0
        elif index < 0 and url and identity is None:
            # A port no scan lists (socket://…, a plain COM port named on the command line) is offered by
            # its name, so that the bar shows the port in use and not the simulator in the first row. A USB
            # adapter not plugged in is not: it is found again by its identity when it comes back.
            self._offered.append(PortInfo(url, url, identity))
            self.ports.addItem(url, url)
            index = self.ports.count() - 1
        self.ports.setCurrentIndex(max(index, 0))

    def selected_port(self) -> PortInfo:
        index = self.ports.currentIndex()
        return self._offered[index] if 0 <= index < len(self._offered) else self._simulator

    def offered(self) -> list[PortInfo]:
        return list(self._offered)

    def set_encoding(self, encoding: str) -> None:
        self.encoding.setCurrentIndex(max(self.encoding.findData(encoding), 0))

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
            self.connect_requested.emit(self.selected_port(), str(self.encoding.currentData()))
