"""`G06 REPOS`: a joint seeks its HOME sensor, and `G06 I=`: a wait for an input level.

[convention] A seek runs the joint at VE (speeding up with AC) in the given direction and stops at once
where the sensor reads the wanted level, so the joint stands on the sensor's edge. It gives up after
SEEK_TRAVEL_DEG of travel (`ALM HOME J#`), or at an enforced soft limit (`ALM LIMIT J#±`)."""

from __future__ import annotations

import math
from collections.abc import Callable
from enum import Enum, auto

from app.device.simulator.motion import LimitReached, Limits, MotionEvent, integrate_velocity

SEEK_TRAVEL_DEG = 360.0


class SeekOutcome(Enum):
    RUNNING = auto()
    FOUND = auto()
    NOT_FOUND = auto()  # the whole travel without the sensor changing
    LIMIT = auto()  # stopped at a soft limit
    STOPPED = auto()  # paused or halted on the way


class HomeSeek:
    def __init__(
        self,
        joint: int,
        direction: int,
        wanted_high: bool,
        sensor: Callable[[float], bool],
        ve: float,
        ac: float,
        de: float,
        pulses_per_rev: int,
        limits: Callable[[], Limits | None],
    ) -> None:
        """`sensor(pulses)`: the level (True high) of the joint's HOME sensor at that position."""
        self.joint = joint
        self._j = joint - 1
        self._direction = 1 if direction > 0 else -1
        self._wanted = wanted_high
        self._sensor = sensor
        self._target = math.copysign(ve, self._direction)
        self._ac, self._de = ac, de
        self._travel_max = SEEK_TRAVEL_DEG * pulses_per_rev / 360.0
        self._limits = limits
        self._v = 0.0
        self._travelled = 0.0
        self._started = False
        self.outcome = SeekOutcome.RUNNING

    @property
    def joints(self) -> frozenset[int]:
        return frozenset((self._j,))

    @property
    def finished(self) -> bool:
        return self.outcome is not SeekOutcome.RUNNING

    def stop(self) -> None:
        if not self.finished:
            self._target = 0.0

    def halt(self) -> None:
        if not self.finished:
            self.outcome = SeekOutcome.STOPPED

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        if self.finished:
            return []
        p = positions[self._j]
        if not self._started:
            self._started = True
            if self._sensor(p) == self._wanted:
                self.outcome = SeekOutcome.FOUND
                return []
        new, self._v = integrate_velocity(p, self._v, self._target, self._ac, self._de, dt)
        limits = self._limits()
        if limits is not None:
            lo, hi = limits[self._j]
            if new > hi or new < lo:
                positions[self._j] = min(max(new, lo), hi)
                self.outcome = SeekOutcome.LIMIT
                return [LimitReached(self.joint, self._direction)]
        positions[self._j] = new
        self._travelled += abs(new - p)
        if self._sensor(new) == self._wanted:
            self.outcome = SeekOutcome.FOUND
        elif self._target == 0.0 and self._v == 0.0:
            self.outcome = SeekOutcome.STOPPED
        elif self._travelled >= self._travel_max:
            self.outcome = SeekOutcome.NOT_FOUND
        return []


class InputWait:
    """`G06 I=P1.1`: done once `level()` is the wanted one; moves nothing."""

    def __init__(self, level: Callable[[], bool], wanted_high: bool) -> None:
        self._level = level
        self._wanted = wanted_high
        self._done = False

    @property
    def joints(self) -> frozenset[int]:
        return frozenset()

    @property
    def finished(self) -> bool:
        return self._done or self._level() == self._wanted

    def stop(self) -> None:
        self._done = True

    def halt(self) -> None:
        self._done = True

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        return []
