"""The traffic log a technician sends to support: a file per session in the user's log folder (log_files.py),
written off the GUI thread, and the action that opens that folder."""

from __future__ import annotations

import logging
import queue
import threading
from collections.abc import Iterable
from datetime import datetime
from logging.handlers import QueueHandler, QueueListener
from pathlib import Path

from PySide6.QtCore import QObject, QUrl, Slot
from PySide6.QtGui import QAction, QDesktopServices

from app.ui.log_files import SessionLogFiles
from app.ui.user_folders import log_folder

MAX_BYTES = 5 * 1024 * 1024  # a part of a session's file, small enough to mail
MAX_TOTAL_BYTES = 30 * 1024 * 1024  # the whole folder, oldest files deleted first
MAX_AGE_DAYS = 30


def default_log_folder() -> Path:
    return log_folder()


class TrafficLog:
    """`write` only puts lines on a queue; a QueueListener thread writes them to this session's file
    (`traffic-DATE_TIME.log`, a new part past `max_bytes`; the folder kept under `max_total_bytes` and
    `max_age_days`). Call `stop` when the application ends (it writes what is queued, then closes the file).

    Raises OSError where the folder cannot be created or the file opened."""

    def __init__(
        self,
        folder: Path,
        max_bytes: int = MAX_BYTES,
        max_total_bytes: int = MAX_TOTAL_BYTES,
        max_age_days: float = MAX_AGE_DAYS,
    ) -> None:
        self._folder = folder
        self._file = SessionLogFiles(folder, max_bytes, max_total_bytes, max_age_days)
        self._file.setFormatter(logging.Formatter("%(message)s"))
        self._queue: queue.SimpleQueue[logging.LogRecord] = queue.SimpleQueue()
        # A logger of our own, outside logging's registry: no global state, no propagation to the root.
        self._logger = logging.Logger("robotanno.traffic", logging.INFO)
        self._logger.propagate = False
        self._logger.addHandler(QueueHandler(self._queue))
        self._listener: QueueListener | None = QueueListener(self._queue, self._file)
        self._listener.start()
        stamp = datetime.now().isoformat(sep=" ", timespec="seconds")
        self._logger.info("=== RobotAnno Studio console started %s ===", stamp)

    @property
    def folder(self) -> Path:
        return self._folder

    @property
    def path(self) -> Path:
        """The file being written (a session's next part once the current one is full)."""
        return self._file.path

    @property
    def running(self) -> bool:
        return self._listener is not None

    def write(self, lines: Iterable[str]) -> None:
        """Queue lines (one record for the batch: the GUI thread formats nothing more than the join)."""
        if self._listener is None:
            return
        text = "\n".join(lines)
        if text:
            self._logger.info("%s", text)

    def flush(self) -> None:
        """Wait until everything queued is in the file (for tests and before a technician sends it)."""
        if self._listener is None:
            return
        self._listener.stop()
        self._file.flush()
        self._listener.start()

    def stop(self, timeout: float | None = None) -> bool:
        """Write what is queued and close the file; later writes are dropped. Safe to call twice. With a
        `timeout` (the GUI thread, closing) it waits no longer: a writer held up by a slow disk finishes on a
        daemon thread, and False says so."""
        listener, self._listener = self._listener, None
        if listener is None:
            return True
        finisher = threading.Thread(target=self._finish, args=(listener,), name="log-stop", daemon=True)
        finisher.start()
        finisher.join(timeout)
        return not finisher.is_alive()

    def _finish(self, listener: QueueListener) -> None:
        listener.stop()  # QueueListener.stop joins its thread without a bound
        self._file.close()


class LogFolderOpener(QObject):
    """The "Open log folder" action (the main window puts it in its Help menu)."""

    def __init__(self, folder: Path, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._folder = folder
        self.action = QAction(self.tr("Open log folder"), self)
        tip = self.tr("Show the folder of the traffic log, to send it to support")
        self.action.setToolTip(tip)
        self.action.setStatusTip(tip)
        self.action.triggered.connect(self.open)

    @property
    def folder(self) -> Path:
        return self._folder

    @Slot()
    def open(self) -> bool:
        """Open the folder in the file manager; False where it cannot be created or shown."""
        try:
            self._folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            return False
        return QDesktopServices.openUrl(QUrl.fromLocalFile(str(self._folder)))
