"""The simulated controller on a pseudo-terminal (Linux, macOS): a serial device path any program opens."""

from __future__ import annotations

import contextlib
import os
import select

from app.device.simulator.bridge import POLL_S, StreamBridge
from app.device.simulator.cable import SimCable
from app.device.simulator.controller import SimulatedController


class PtyServer:
    """Holds both ends of the pty open, so that clients may come and go; bytes sent while no client
    listens are dropped, as on a serial line nobody reads."""

    def __init__(self, controller: SimulatedController, line_rate: bool = False) -> None:
        import tty  # POSIX only

        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        os.set_blocking(self._master, False)
        self.path = os.ttyname(self._slave)
        self._bridge = StreamBridge(SimCable(controller, line_rate), self._receive, self._send)

    def start(self) -> None:
        self._bridge.start()

    def stop(self) -> None:
        self._bridge.stop()
        for fd in (self._master, self._slave):
            with contextlib.suppress(OSError):
                os.close(fd)

    def _receive(self) -> bytes | None:
        ready, _, _ = select.select([self._master], [], [], POLL_S)
        if not ready:
            return None
        try:
            return os.read(self._master, 4096) or None
        except (BlockingIOError, InterruptedError):
            return None

    def _send(self, data: bytes) -> None:
        with contextlib.suppress(BlockingIOError):
            os.write(self._master, data)
