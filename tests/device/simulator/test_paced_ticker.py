"""The paced ticker: a manual-clock controller advanced at `speed` simulated seconds per wall second,
started and stopped as the wall-clock ticker is (they share TickerThread)."""

from __future__ import annotations

import time

import pytest

from app.device.simulator.clock import ManualClock, WallClock
from app.device.simulator.controller import SimulatedController
from app.device.simulator.paced_ticker import SPEED_RANGE, PacedTicker
from app.device.simulator.store import MemoryStore


def _wait(predicate, timeout: float = 10.0) -> bool:
    """Wall time: the ticker's thread is what advances the controller here."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.01)
    return predicate()


def test_it_needs_a_manual_clock() -> None:
    with pytest.raises(ValueError, match="manual clock"):
        PacedTicker(SimulatedController(MemoryStore(), WallClock()))


def test_it_advances_faster_than_real_and_stops() -> None:
    controller = SimulatedController(MemoryStore(), ManualClock())
    ticker = PacedTicker(controller, speed=20.0)
    assert not ticker.running
    ticker.start()
    ticker.start()  # a second start is nothing
    started = time.monotonic()
    try:
        assert ticker.running
        assert _wait(lambda: controller.now >= 2.0)
        assert time.monotonic() - started < 2.0  # 2 simulated seconds took less than 2 wall seconds
    finally:
        ticker.stop()
    assert not ticker.running
    stopped = controller.now  # stop joined the thread: nothing advances it any more
    assert not _wait(lambda: controller.now != stopped, timeout=0.1)
    ticker.set_speed(1e9)
    assert ticker.speed == SPEED_RANGE[1]


def test_a_bug_in_an_advance_is_reported_and_the_clock_goes_on(monkeypatch) -> None:
    controller = SimulatedController(MemoryStore(), ManualClock())
    real = controller.advance
    failures = [3]

    def advance(seconds: float) -> None:
        if failures[0]:
            failures[0] -= 1
            raise RuntimeError("a bug in one advance")
        real(seconds)

    monkeypatch.setattr(controller, "advance", advance)
    ticker = PacedTicker(controller, speed=10.0)
    ticker.start()
    try:
        assert _wait(lambda: controller.now > 0.5)
    finally:
        ticker.stop()
    assert ticker.faults.count("simulator paced ticker") == 3
