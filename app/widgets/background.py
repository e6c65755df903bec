"""One function at a time on a worker thread, its outcome delivered on the GUI thread (files, port lists).

The worker only fills a future, which a timer of this object collects: nothing is emitted from the
worker thread, so closing a window while a call runs is harmless (tech-notes.md, Qt and threads).
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

from PySide6.QtCore import QObject, QTimer, Signal, Slot

COLLECT_MS = 20


@dataclass(frozen=True, slots=True)
class Outcome:
    """What the call returned, or the exception it raised (then `value` is None)."""

    value: Any
    error: Exception | None = None


class BackgroundCall(QObject):
    """`start(fn)` runs `fn()` on the worker; `finished(Outcome)` fires on the GUI thread."""

    finished = Signal(object)  # Outcome

    def __init__(self, name: str, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix=name)
        self._pending: Future[Any] | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(COLLECT_MS)
        self._timer.timeout.connect(self._collect)

    @property
    def busy(self) -> bool:
        return self._pending is not None

    def start(self, fn: Callable[[], Any]) -> bool:
        """False (and nothing started) while an earlier call has not finished."""
        if self._pending is not None:
            return False
        self._pending = self._pool.submit(fn)
        self._timer.start()
        return True

    @Slot()
    def _collect(self) -> None:
        future = self._pending
        if future is None or not future.done():
            return
        self._pending = None
        self._timer.stop()
        error = future.exception()
        if error is not None and not isinstance(error, Exception):
            raise error  # KeyboardInterrupt and the like are not outcomes
        self.finished.emit(Outcome(None if error is not None else future.result(), error))
