"""The application's own log: warnings and errors of every module (with their tracebacks: a callback that
failed in a worker thread, a port lister that raised) to a file per session beside the traffic log, written
off the thread that logged them. On Windows the window has no console, so without it nothing is seen."""

from __future__ import annotations

import logging
import queue
import threading
from logging.handlers import QueueHandler, QueueListener
from pathlib import Path

from app.ui.log_files import SessionLogFiles

KIND = "errors"
MAX_BYTES = 2 * 1024 * 1024
MAX_TOTAL_BYTES = 10 * 1024 * 1024
MAX_AGE_DAYS = 30
FORMAT = "%(asctime)s %(levelname)s %(threadName)s %(name)s: %(message)s"
STOP_WAIT_S = 0.5


class ErrorLog:
    """Installed on the root logger by `start`; `stop` writes what is queued (waiting at most STOP_WAIT_S)
    and removes it again."""

    def __init__(self, folder: Path, level: int = logging.WARNING) -> None:
        self._file = SessionLogFiles(folder, MAX_BYTES, MAX_TOTAL_BYTES, MAX_AGE_DAYS, kind=KIND)
        self._file.setFormatter(logging.Formatter(FORMAT))
        self._queue: queue.SimpleQueue[logging.LogRecord] = queue.SimpleQueue()
        self._handler = QueueHandler(self._queue)
        self._handler.setLevel(level)
        self._listener = QueueListener(self._queue, self._file, respect_handler_level=False)
        self._level = level

    @property
    def path(self) -> Path:
        return self._file.path

    def start(self) -> None:
        root = logging.getLogger()
        if root.level > self._level or root.level == logging.NOTSET:
            root.setLevel(self._level)
        root.addHandler(self._handler)
        self._listener.start()

    def stop(self) -> None:
        logging.getLogger().removeHandler(self._handler)
        self._listener.enqueue_sentinel()
        thread: threading.Thread | None = getattr(self._listener, "_thread", None)
        if thread is not None:
            thread.join(STOP_WAIT_S)  # a writer stuck on a disk finishes on its own (daemon thread)
        self._file.close()


def start_error_log(folder: Path) -> ErrorLog | None:
    """The log, started; None where its folder cannot be written (the application runs on without it)."""
    try:
        log = ErrorLog(folder)
    except OSError:
        return None
    log.start()
    return log
