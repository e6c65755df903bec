"""The simulated controller on a TCP port, one client at a time.

A second client is refused (accepted and closed at once); the controller's state is kept from one
client to the next."""

from __future__ import annotations

import contextlib
import socket
import threading

from app.device.simulator.bridge import StreamBridge
from app.device.simulator.cable import SimCable
from app.device.simulator.controller import SimulatedController
from app.device.simulator.options import FaultPlan

ACCEPT_POLL_S = 0.1
CLIENT_GONE_WAIT_S = 0.5  # more than the bridge takes to see a closed connection


class TcpServer:
    def __init__(
        self,
        controller: SimulatedController,
        host: str,
        port: int,
        line_rate: bool = False,
        faults: FaultPlan | None = None,
    ) -> None:
        self._controller = controller
        self._line_rate = line_rate
        self._faults = faults
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        self._listener = socket.create_server((host, port), family=family)
        self._listener.settimeout(ACCEPT_POLL_S)
        self._stop = threading.Event()
        self._bridge: StreamBridge | None = None
        self._client: socket.socket | None = None
        self._thread = threading.Thread(target=self._serve, name="sim-tcp", daemon=True)

    @property
    def address(self) -> tuple[str, int]:
        host, port = self._listener.getsockname()[:2]
        return str(host), int(port)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=3.0)
        self._end_client()
        self._listener.close()

    def _serve(self) -> None:
        while not self._stop.is_set():
            if self._bridge is not None and self._bridge.ended:
                self._end_client()
            try:
                conn, _ = self._listener.accept()
            except TimeoutError:
                continue
            except OSError:
                break
            if self._bridge is not None and self._bridge.wait_ended(CLIENT_GONE_WAIT_S):
                self._end_client()  # the previous client had just left: its end was not seen yet
            if self._bridge is not None:
                conn.close()  # one client at a time
                continue
            self._begin_client(conn)

    def _begin_client(self, conn: socket.socket) -> None:
        conn.settimeout(ACCEPT_POLL_S)
        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

        def receive() -> bytes | None:
            try:
                return conn.recv(4096)
            except TimeoutError:
                return None

        cable = SimCable(self._controller, self._line_rate, self._faults)
        self._client = conn
        self._bridge = StreamBridge(cable, receive, conn.sendall)
        self._bridge.start()

    def _end_client(self) -> None:
        bridge, conn = self._bridge, self._client
        self._bridge, self._client = None, None
        if bridge is not None:
            bridge.stop()
        if conn is not None:
            with contextlib.suppress(OSError):
                conn.close()
