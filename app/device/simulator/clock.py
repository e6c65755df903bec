"""Time for the simulated controller: a manual clock that tests advance, and the wall clock used live."""

from __future__ import annotations

import time
from typing import Protocol


class Clock(Protocol):
    """Seconds on a monotonic scale; only differences matter."""

    def now(self) -> float: ...

    @property
    def is_manual(self) -> bool: ...


class ManualClock:
    """Moves only when told to: a test steps the simulation deterministically with `advance`."""

    def __init__(self, start: float = 0.0) -> None:
        self._now = start

    def now(self) -> float:
        return self._now

    @property
    def is_manual(self) -> bool:
        return True

    def advance(self, seconds: float) -> None:
        if seconds < 0:
            raise ValueError(f"a clock cannot go back ({seconds} s)")
        self._now += seconds


class WallClock:
    """Real time (time.monotonic): a ticker thread keeps the simulation level with it."""

    def now(self) -> float:
        return time.monotonic()

    @property
    def is_manual(self) -> bool:
        return False
