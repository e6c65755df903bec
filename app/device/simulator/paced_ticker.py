"""Runs a manual-clock simulated controller at a chosen pace: `speed` simulated seconds per wall second.

The wall-clock ticker keeps a controller level with real time; this one lets a program be tried faster
than real (or at real speed) on a private controller. Where the simulation cannot keep up (a 2-core
machine, a long advance), it falls behind rather than skipping: no tick is ever left out."""

from __future__ import annotations

import logging
import threading
import time

from app.device.faults import FaultWatch
from app.device.simulator.controller import SimulatedController

PERIOD_S = 0.01
MAX_STEP_S = 0.25  # simulated seconds in one advance: the lock is not held for long at a time
SPEED_RANGE = (0.1, 100.0)
_log = logging.getLogger(__name__)


class PacedTicker:
    def __init__(
        self, controller: SimulatedController, speed: float = 1.0, period_s: float = PERIOD_S
    ) -> None:
        if not controller.clock.is_manual:
            raise ValueError("a paced ticker needs a controller on a manual clock")
        self._controller = controller
        self._period = period_s
        self._speed = _clamped(speed)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.faults = FaultWatch(_log)

    @property
    def speed(self) -> float:
        return self._speed

    def set_speed(self, speed: float) -> None:
        """From the next period on (any thread)."""
        self._speed = _clamped(speed)

    def start(self) -> None:
        if self._thread is not None:
            return
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="sim-paced-ticker", daemon=True)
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
        last = time.monotonic()
        while not self._stop.wait(self._period):
            now = time.monotonic()
            owed, last = (now - last) * self._speed, now
            try:
                self._controller.advance(min(owed, MAX_STEP_S))
            except Exception as exc:  # a bug in one advance must not stop the clock: the run would freeze
                self.faults.caught("simulator paced ticker", exc)


def _clamped(speed: float) -> float:
    low, high = SPEED_RANGE
    return max(low, min(float(speed), high))
