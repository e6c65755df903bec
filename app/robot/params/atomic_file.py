"""Write a file so that it always holds either its old or its new content, keeping the old one as NAME.bak."""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from pathlib import Path

BACKUP_SUFFIX = ".bak"
NEW_FILE_MODE = 0o644


def backup_path(path: Path) -> Path:
    """`Parameter.ini` -> `Parameter.ini.bak`, in the same folder."""
    return path.with_name(path.name + BACKUP_SUFFIX)


def write_atomic(path: str | os.PathLike[str], data: bytes, keep_backup: bool = True) -> None:
    """Replace the file at `path` by `data` in one step.

    The new content goes to a temporary file in the same folder (so that the final rename stays on one
    file system), is flushed and synced, and then renamed over the target. A previous file is first
    copied to NAME.bak the same way, so the target itself never disappears. On any error the target is
    left as it was and the temporary file is removed; the OSError propagates."""
    target = Path(path)
    if keep_backup and target.is_file():
        _replace_with(backup_path(target), target.read_bytes())
    _replace_with(target, data)


def _replace_with(target: Path, data: bytes) -> None:
    # mkstemp creates the file private (0600); the file it replaces keeps its permissions.
    mode = stat.S_IMODE(target.stat().st_mode) if target.exists() else NEW_FILE_MODE
    fd, temp_name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        os.chmod(temp_name, mode)
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temp_name, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temp_name)
        raise
    _sync_folder(target.parent)


def _sync_folder(folder: Path) -> None:
    """Make the rename itself durable where the system allows it (POSIX; Windows cannot open folders)."""
    if os.name != "posix":
        return
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
