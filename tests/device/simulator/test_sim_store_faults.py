"""The simulator's state folder when a replace fails for a while (an antivirus scanner holding the file on
Windows): the clock goes on, the arm keeps moving, the position is written once the file can be replaced."""

from __future__ import annotations

import json
import logging
import os
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from sim_wire import debug, open_sim

from app.device.simulator.clock import WallClock
from app.device.simulator.controller import SimulatedController
from app.device.simulator.store import POSITION_RETRY_S, FolderStore
from app.device.simulator.ticker import Ticker

POSITION = "position.json"


class HeldFile:
    """`os.replace` onto `name` raises what `error` makes while `held`, for `failures` calls at most."""

    def __init__(self, name: str, failures: int | None, error: Callable[[str], Exception]) -> None:
        self.name = name
        self.failures = failures
        self.error = error
        self.refused = 0
        self.lock = threading.Lock()
        self._replace = os.replace

    def __call__(self, src, dst, **kwargs) -> None:
        with self.lock:
            held = Path(dst).name == self.name and (self.failures is None or self.refused < self.failures)
            if held:
                self.refused += 1
        if held:
            raise self.error(str(dst))
        self._replace(src, dst, **kwargs)

    def release(self) -> None:
        with self.lock:
            self.failures = self.refused


def _access_denied(path: str) -> Exception:
    return PermissionError(13, "Access is denied", path)


def _joints_stored(state: Path) -> list[float] | None:
    try:
        return json.loads((state / POSITION).read_text())["joints_deg"]
    except (OSError, ValueError):
        return None


def _wait(predicate: Callable[[], bool], timeout: float = 10.0) -> bool:
    """Wall time, for the ticker's thread; the manual-clock test below needs none."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.01)
    return True


def _store_errors(caplog: pytest.LogCaptureFixture) -> list[logging.LogRecord]:
    return [r for r in caplog.records if r.levelno >= logging.ERROR and POSITION in r.getMessage()]


def test_moves_complete_while_the_position_file_is_held_and_it_is_written_after(
    state_dir: Path, monkeypatch, caplog
) -> None:
    held = HeldFile(POSITION, failures=None, error=_access_denied)
    monkeypatch.setattr(os, "replace", held)
    ser = open_sim(state_dir)
    try:
        debug(ser, "G00 J1=10")
        ser.controller.advance(5.0)
        assert ser.controller.joints_deg[0] == pytest.approx(10.0)
        assert held.refused >= 3 and _joints_stored(state_dir) is None  # held at rest: not written
        debug(ser, "G00 J1=20")  # the clock goes on: the next move runs as well
        ser.controller.advance(5.0)
        assert ser.controller.joints_deg[0] == pytest.approx(20.0)
        # Three tries a chance, a chance every POSITION_RETRY_S at rest: not three on every 1 ms tick.
        assert held.refused % 3 == 0 and held.refused <= 3 * 22
        assert _joints_stored(state_dir) is None
        held.release()
        ser.controller.advance(POSITION_RETRY_S + 0.01)
        assert _joints_stored(state_dir) == pytest.approx([20.0, 0.0, -90.0, 0.0, -90.0, 0.0])
    finally:
        ser.close()
    assert len(_store_errors(caplog)) == 1  # reported once, not at every chance


def test_the_ticker_keeps_the_simulator_running_while_the_file_is_held(tmp_path: Path, monkeypatch) -> None:
    held = HeldFile(POSITION, failures=None, error=_access_denied)
    monkeypatch.setattr(os, "replace", held)
    ser = open_sim(tmp_path / "state", clock="wall")
    try:
        debug(ser, "G00 J1=0.5")
        assert _wait(lambda: ser.controller.joints_deg[0] == pytest.approx(0.5))
        assert _wait(lambda: held.refused >= 6)  # a few chances at rest, all refused
        assert _joints_stored(tmp_path / "state") is None
        debug(ser, "G00 J1=0.25")  # the clock still runs: a second move completes
        assert _wait(lambda: ser.controller.joints_deg[0] == pytest.approx(0.25))
        held.release()
        assert _wait(lambda: (_joints_stored(tmp_path / "state") or [None])[0] == pytest.approx(0.25))
    finally:
        ser.close()


def test_a_bug_escaping_a_tick_does_not_stop_the_clock(tmp_path: Path, monkeypatch, caplog) -> None:
    clock = WallClock()
    held = HeldFile(POSITION, failures=50, error=lambda path: RuntimeError(f"not an OSError: {path}"))
    monkeypatch.setattr(os, "replace", held)
    controller = SimulatedController(FolderStore(tmp_path, clock.now), clock)
    ticker = Ticker(controller)
    ticker.start()
    try:
        assert _wait(lambda: held.refused == 50)  # every tick at rest raised out of the controller
        start = controller.now
        assert _wait(lambda: controller.now > start + 0.05)  # and time still passes
        assert _wait(lambda: _joints_stored(tmp_path) is not None)
    finally:
        ticker.stop()
    assert ticker.faults.count("simulator ticker") == 50
    assert len([r for r in caplog.records if r.getMessage().startswith("simulator ticker")]) == 1
