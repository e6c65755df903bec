"""Connect and disconnect as the connect bar asks, remember the port by USB identity, reconnect on loss."""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal, Slot

from app.device.events import SessionState, StateChanged
from app.device.ports import PortIdentity, PortInfo, find_device
from app.ui import settings as keys
from app.ui.connect_bar import ConnectBar
from app.ui.connection_status import ConnectionStatus
from app.ui.context import StudioContext
from app.ui.reconnect import LostBanner, Reconnector


class ConnectionController(QObject):
    """`disconnecting` fires just before a disconnect, so a held jog is stopped while the port is open."""

    disconnecting = Signal()

    def __init__(
        self, context: StudioContext, bar: ConnectBar, status: ConnectionStatus, banner_parent: QObject
    ) -> None:
        super().__init__(bar)
        self._context = context
        self._bar = bar
        self._status = status
        self.reconnector = Reconnector(context.session, context.bridge, parent=self)
        self.reconnector.enabled = context.settings.get(keys.AUTO_RECONNECT)
        self.banner = LostBanner(self.reconnector, banner_parent)  # type: ignore[arg-type]
        identity = PortIdentity.from_text(context.settings.get(keys.LAST_PORT_IDENTITY))
        last_url = context.settings.get(keys.LAST_PORT_URL)
        if last_url or identity:
            bar.remember(last_url, identity)
        bar.set_encoding(context.settings.get(keys.ENCODING))
        self._named: tuple[str, str] | None = None  # a port named on the command line, until listed
        bar.scanner.found.connect(self._on_ports_listed)
        bar.connect_requested.connect(self.connect_port)
        bar.disconnect_requested.connect(self.disconnect)
        context.bridge.state_changed.connect(self._on_state)

    def connect_named(self, device: str, encoding: str) -> None:
        """Connect to a port named on the command line (`--connect COM3`) once the bar's scan has listed
        it, so that its USB identity is remembered and a renumbered adapter is found again; by its name
        alone where the scan does not list it (a plain COM port, a socket:// URL)."""
        self._named = (device, encoding)
        self._status.show_port(device)
        self._bar.scanner.scan()  # where the bar's own first scan still runs, its result is the one used

    @Slot(list)
    def _on_ports_listed(self, ports: list[PortInfo]) -> None:
        if self._named is None:
            return
        device, encoding = self._named
        self.connect_port(find_device(device, ports) or PortInfo(device, device), encoding)

    @Slot(object, str)
    def connect_port(self, port: PortInfo, encoding: str) -> None:
        self._named = None  # whatever was asked last wins
        settings = self._context.settings
        settings.set(keys.LAST_PORT_URL, port.device)
        settings.set(keys.LAST_PORT_IDENTITY, port.identity.to_text() if port.identity else "")
        settings.set(keys.ENCODING, encoding)
        self._bar.remember(port.device, port.identity)
        self.reconnector.set_identity(port.identity)
        self._status.show_port(port.description, port.device)
        self._context.session.connect(port.device, encoding)

    @Slot()
    def disconnect(self) -> None:
        self._named = None
        self.reconnector.cancel()
        self.disconnecting.emit()
        self._context.session.disconnect()

    def set_auto_reconnect(self, on: bool) -> None:
        self.reconnector.enabled = on
        self._context.settings.set(keys.AUTO_RECONNECT, on)
        if not on:
            self.reconnector.cancel()

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._status.show_state(event)
        # While a reconnect is pending, the bar offers Disconnect (which also cancels it).
        state = event.state
        pending = state is SessionState.LOST and self.reconnector.enabled
        self._bar.set_connected(state.is_open or state is SessionState.CONNECTING or pending)
        if event.state is SessionState.LOST:
            self.banner.show_lost(event.reason)
        elif event.state.is_open or event.state is SessionState.DISCONNECTED:
            self.banner.hide()
