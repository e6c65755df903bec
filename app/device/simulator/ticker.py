"""Keeps a wall-clock controller level with real time from a background thread."""

from __future__ import annotations

import logging
import threading

from app.device.faults import FaultWatch
from app.device.simulator.controller import SimulatedController

TICK_PERIOD_S = 0.005  # the simulation still steps in 1 ms ticks; this is how often it catches up
_log = logging.getLogger(__name__)


class Ticker:
    def __init__(self, controller: SimulatedController, period_s: float = TICK_PERIOD_S) -> None:
        self._controller = controller
        self._period = period_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.faults = FaultWatch(_log)

    def start(self) -> None:
        if self._thread is not None:
            return
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="sim-ticker", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        thread, self._thread = self._thread, None
        if thread is None:
            return
        self._stop.set()
        if thread is not threading.current_thread():
            thread.join(timeout=2.0)

    @property
    def running(self) -> bool:
        return self._thread is not None

    def _run(self) -> None:
        while not self._stop.wait(self._period):
            try:
                self._controller.catch_up()
            except Exception as exc:  # a bug in one tick must not stop the clock: the simulator would freeze
                self.faults.caught("simulator ticker", exc)
