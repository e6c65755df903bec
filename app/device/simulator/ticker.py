"""Keeps a wall-clock controller level with real time from a background thread."""

from __future__ import annotations

import logging
import threading

from app.device.faults import FaultWatch
from app.device.simulator.controller import SimulatedController

TICK_PERIOD_S = 0.005  # the simulation still steps in 1 ms ticks; this is how often it catches up
_log = logging.getLogger(__name__)


class TickerThread:
    """A daemon thread calling `_tick` every period until stopped; a tick that raises is logged and
    reported once (FaultWatch), and the clock goes on: a stopped clock would freeze the simulator."""

    _THREAD_NAME = "sim-ticker"
    _WHERE = "simulator ticker"  # what a fault is reported under

    def __init__(self, period_s: float) -> None:
        self._period = period_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.faults = FaultWatch(_log)

    def start(self) -> None:
        if self._thread is not None:
            return
        self._stop.clear()
        self._started()
        self._thread = threading.Thread(target=self._run, name=self._THREAD_NAME, daemon=True)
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

    def _started(self) -> None:
        """Called on `start`, before the first period."""

    def _tick(self) -> None:
        raise NotImplementedError

    def _run(self) -> None:
        while not self._stop.wait(self._period):
            try:
                self._tick()
            except Exception as exc:
                self.faults.caught(self._WHERE, exc)


class Ticker(TickerThread):
    """Keeps a wall-clock controller level with real time."""

    def __init__(self, controller: SimulatedController, period_s: float = TICK_PERIOD_S) -> None:
        super().__init__(period_s)
        self._controller = controller

    def _tick(self) -> None:
        self._controller.catch_up()
