"""The support log's files: one per session (a new part past a size), pruned by age and total size.

A file is never renamed: on Windows a rename fails while another program (an editor, a virus scanner,
the technician's mail client) holds the file open, and `RotatingFileHandler` then drops records. A file
that cannot be deleted for the same reason is left for the next pruning.
"""

from __future__ import annotations

import contextlib
import logging
import re
import time
from collections.abc import Callable
from datetime import datetime
from pathlib import Path
from typing import TextIO

TRAFFIC = "traffic"
SUFFIX = ".log"


def _ours(kind: str) -> re.Pattern[str]:
    """Our files of `kind`, and those of the earlier RotatingFileHandler (traffic.log, traffic.log.1 …)."""
    return re.compile(rf"^{re.escape(kind)}(-[0-9_-]+(\.part\d+)?)?\.log(\.\d+)?$")


class SessionLogFiles(logging.Handler):
    """Writes each record to this session's file, flushed at once; past `max_bytes` it goes on in a new
    part (`….part2.log`). Keeps the folder under `max_total_bytes` and `max_age_days`, deleting the
    oldest files first, never the one being written.

    Raises OSError where the folder cannot be created or the first file opened."""

    def __init__(
        self,
        folder: Path,
        max_bytes: int,
        max_total_bytes: int,
        max_age_days: float,
        now: Callable[[], datetime] = datetime.now,
        kind: str = TRAFFIC,
    ) -> None:
        super().__init__()
        self._ours = _ours(kind)
        self._folder = folder
        self._max_bytes = max_bytes
        self._max_total = max_total_bytes
        self._max_age_s = max_age_days * 86_400
        self._stem = f"{kind}-{now():%Y-%m-%d_%H-%M-%S}"
        self._part = 0
        folder.mkdir(parents=True, exist_ok=True)
        self._path, self._stream = self._open_next()
        self._written = 0
        self.prune()

    @property
    def path(self) -> Path:
        """The file being written."""
        return self._path

    def emit(self, record: logging.LogRecord) -> None:
        try:
            text = self.format(record) + "\n"
            size = len(text.encode("utf-8"))
            if self._written and self._written + size > self._max_bytes:
                self._next_part()
            self._stream.write(text)
            self._stream.flush()  # a support log must hold what happened before a crash
            self._written += size
        except Exception:  # logging's contract: a handler reports its failure, never raises
            self.handleError(record)

    def flush(self) -> None:
        with contextlib.suppress(OSError, ValueError):
            self._stream.flush()

    def close(self) -> None:
        with contextlib.suppress(OSError):
            self._stream.close()
        super().close()

    def _next_part(self) -> None:
        try:
            path, stream = self._open_next()
        except OSError:
            return  # the current file takes the record, longer than wanted; a new part is tried next time
        old = self._stream
        self._path, self._stream, self._written = path, stream, 0
        with contextlib.suppress(OSError):
            old.close()
        self.prune()

    def _open_next(self) -> tuple[Path, TextIO]:
        """The next free name of this session, created exclusively: two starts in the same second (or a
        file left by an earlier one) never share a file."""
        while True:
            self._part += 1
            name = self._stem + (f".part{self._part}" if self._part > 1 else "") + SUFFIX
            path = self._folder / name
            try:
                return path, open(path, "x", encoding="utf-8")
            except FileExistsError:
                continue

    def prune(self) -> None:
        """Delete files older than the age limit, then the oldest while the folder is over its size."""
        files = []
        for path in self._folder.iterdir():
            if path == self._path or not self._ours.match(path.name):
                continue
            try:
                info = path.stat()
            except OSError:
                continue
            files.append((info.st_mtime, path.name, path, info.st_size))
        files.sort()
        total = self._written + sum(size for *_, size in files)
        cutoff = time.time() - self._max_age_s
        for mtime, _, path, size in files:
            if mtime >= cutoff and total <= self._max_total:
                break
            try:
                path.unlink()
            except OSError:
                continue  # held open elsewhere (Windows) or already gone: the next pruning tries again
            total -= size
