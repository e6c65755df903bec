"""Closing the window takes under a second whatever a worker is doing (a console save, the traffic log's
writer), and loses nothing: what was logged before reaches the file, a save held up finishes whole."""

from __future__ import annotations

import threading
import time
import uuid
from collections.abc import Iterator
from logging.handlers import QueueListener

import pytest
from PySide6.QtCore import QCoreApplication
from studio_fixtures import open_window

from app.device.events import TrafficPassed
from app.device.link import Direction, Origin, Traffic
from app.ui import console_panel
from app.ui.main_window import MainWindow

HELD_S = 10.0  # how long a held worker would wait if the test never let it go


@pytest.fixture
def window(qtbot, tmp_path) -> Iterator[MainWindow]:
    win = open_window(qtbot, tmp_path)
    yield win
    win.context.session.close()


def _marker() -> bytes:
    """A record of traffic no other test writes (the traffic log's folder is the user's, shared)."""
    return f"P=MARK{uuid.uuid4().hex[:12].upper()}\r\n".encode()


def _post_traffic(window: MainWindow, data: bytes) -> None:
    """As the link's writer does: through the session's listener, queued to the GUI thread."""
    window.context.bridge.post(TrafficPassed(Traffic(time.monotonic(), Direction.OUT, data, Origin.USER)))


def _timed_close(window: MainWindow) -> float:
    start = time.monotonic()
    window.close()
    return time.monotonic() - start


def _wait(predicate, timeout: float = 5.0) -> bool:
    """Wall time, for the workers let go after the window closed (no event loop runs them)."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.01)
    return True


def _log_text(window: MainWindow) -> str:
    log = window.console.traffic_log
    assert log is not None
    return log.path.read_text(encoding="utf-8")


def _threads_named(prefix: str) -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith(prefix)]


def test_a_save_held_up_does_not_hold_up_closing_and_finishes_whole(qtbot, window, tmp_path, monkeypatch):
    gate = threading.Event()
    write_atomic = console_panel.write_atomic

    def held_write(path, data, keep_backup=True):
        gate.wait(HELD_S)  # a network drive that does not answer
        write_atomic(path, data, keep_backup=keep_backup)

    monkeypatch.setattr(console_panel, "write_atomic", held_write)
    marker = _marker()
    _post_traffic(window, marker)
    qtbot.waitUntil(lambda: window.console.model.rowCount() > 0, timeout=5000)
    target = tmp_path / "console.txt"
    target.write_text("the previous save\n", encoding="utf-8")
    window.console.save_to(target)

    assert _timed_close(window) < 1.0
    assert target.read_text(encoding="utf-8") == "the previous save\n"  # untouched while held
    assert marker.decode().strip() in _log_text(window)  # the log was written and closed meanwhile

    gate.set()
    assert _wait(lambda: not _threads_named("console-save"))
    saved = target.read_text(encoding="utf-8")
    assert saved.endswith(f"OUT user   {marker.decode().strip()}\n")  # the whole save, in one step
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".console.txt")] == []  # no temporary


def test_a_log_writer_held_up_does_not_hold_up_closing_and_writes_everything(window, monkeypatch):
    gate = threading.Event()
    handle = QueueListener.handle

    def held_handle(self, record):
        gate.wait(HELD_S)  # the disk of the log folder is slow to answer
        handle(self, record)

    monkeypatch.setattr(QueueListener, "handle", held_handle)
    markers = [_marker() for _ in range(3)]
    for marker in markers[:2]:
        window.console.traffic_log.write([marker.decode().strip()])  # already queued to the writer
    _post_traffic(window, markers[2])
    QCoreApplication.processEvents()  # collected by the panel, not flushed yet: that happens at the close

    assert _timed_close(window) < 1.0

    gate.set()
    assert _wait(lambda: not _threads_named("log-stop"))
    text = _log_text(window)
    assert all(marker.decode().strip() in text for marker in markers)
