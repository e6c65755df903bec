"""Carrying bytes between a cable's host end and a byte stream (a TCP client, a pseudo-terminal)."""

from __future__ import annotations

import threading
from collections.abc import Callable

from serial import SerialException

from app.device.simulator.cable import SimCable

POLL_S = 0.05


class StreamBridge:
    """Two threads: what `receive()` yields goes into the cable, what the cable sends goes to `send()`.
    `receive` returns b"" at the end of the stream and None where nothing came within its own timeout."""

    def __init__(
        self,
        cable: SimCable,
        receive: Callable[[], bytes | None],
        send: Callable[[bytes], None],
        on_end: Callable[[], None] | None = None,
    ) -> None:
        self._cable = cable
        self._receive = receive
        self._send = send
        self._on_end = on_end
        self._stop = threading.Event()
        self._threads = [
            threading.Thread(target=self._inbound, name="sim-in", daemon=True),
            threading.Thread(target=self._outbound, name="sim-out", daemon=True),
        ]

    def start(self) -> None:
        self._cable.open()
        for t in self._threads:
            t.start()

    def stop(self) -> None:
        self._stop.set()
        self._cable.cancel_read()
        for t in self._threads:
            if t is not threading.current_thread() and t.is_alive():
                t.join(timeout=2.0)
        self._cable.close()

    @property
    def ended(self) -> bool:
        return self._stop.is_set()

    def wait_ended(self, timeout: float) -> bool:
        return self._stop.wait(timeout)

    def _end(self) -> None:
        if not self._stop.is_set():
            self._stop.set()
            self._cable.cancel_read()
            if self._on_end is not None:
                self._on_end()

    def _inbound(self) -> None:
        try:
            while not self._stop.is_set():
                data = self._receive()
                if data is None:
                    continue
                if not data:
                    break
                self._cable.write(data)
        except (OSError, SerialException):
            pass
        self._end()

    def _outbound(self) -> None:
        try:
            while not self._stop.is_set():
                first = self._cable.read(1, POLL_S)
                if not first:
                    continue
                self._send(first + self._cable.read(self._cable.in_waiting, 0))
        except (OSError, SerialException):
            pass
        self._end()
