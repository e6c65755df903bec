"""Runs a manual-clock simulated controller at a chosen pace: `speed` simulated seconds per wall second.

The wall-clock ticker keeps a controller level with real time; this one lets a program be tried faster
than real (or at real speed) on a private controller. Where the simulation cannot keep up (a 2-core
machine, a long advance), it falls behind rather than skipping: no tick is ever left out."""

from __future__ import annotations

import time

from app.device.simulator.controller import SimulatedController
from app.device.simulator.ticker import TickerThread

PERIOD_S = 0.01
MAX_STEP_S = 0.25  # simulated seconds in one advance: the lock is not held for long at a time
SPEED_RANGE = (0.1, 100.0)


class PacedTicker(TickerThread):
    """Advances a manual-clock controller by `speed` simulated seconds per wall second, at most
    MAX_STEP_S at a time (*Try on simulator*); `set_speed` changes the pace while it runs."""

    _THREAD_NAME = "sim-paced-ticker"
    _WHERE = "simulator paced ticker"

    def __init__(
        self, controller: SimulatedController, speed: float = 1.0, period_s: float = PERIOD_S
    ) -> None:
        if not controller.clock.is_manual:
            raise ValueError("a paced ticker needs a controller on a manual clock")
        super().__init__(period_s)
        self._controller = controller
        self._speed = _clamped(speed)
        self._last = time.monotonic()

    @property
    def speed(self) -> float:
        return self._speed

    def set_speed(self, speed: float) -> None:
        """From the next period on (any thread)."""
        self._speed = _clamped(speed)

    def _started(self) -> None:
        self._last = time.monotonic()

    def _tick(self) -> None:
        now = time.monotonic()
        owed, self._last = (now - self._last) * self._speed, now
        self._controller.advance(min(owed, MAX_STEP_S))


def _clamped(speed: float) -> float:
    low, high = SPEED_RANGE
    return max(low, min(float(speed), high))
