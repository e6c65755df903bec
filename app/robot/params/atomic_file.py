"""Write a file so that it always holds either its old or its new content, keeping the old one as NAME.bak."""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from pathlib import Path

BACKUP_SUFFIX = ".bak"
NEW_FILE_MODE = 0o644


class ReadOnlyFile(PermissionError):
    """The file to be replaced (or its NAME.bak) is read-only: refused before anything was written."""

    def __init__(self, path: Path) -> None:
        super().__init__(errno.EACCES, "the file is read-only", str(path))
        self.path = path


def backup_path(path: Path) -> Path:
    """`Parameter.ini` -> `Parameter.ini.bak`, in the same folder."""
    return path.with_name(path.name + BACKUP_SUFFIX)


def write_atomic(path: str | os.PathLike[str], data: bytes, keep_backup: bool = True) -> None:
    """Replace the file at `path` by `data` in one step.

    The new content goes to a temporary file in the same folder (so that the final rename stays on one
    file system), is flushed and synced, and then renamed over the target. A previous file is first
    copied to NAME.bak the same way, so the target itself never disappears. On any error the target is
    left as it was and the temporary file is removed; the OSError propagates. A read-only target (or
    backup) raises ReadOnlyFile before anything is written."""
    target = Path(path)
    backup = keep_backup and target.is_file()
    _refuse_read_only(target)
    if backup:
        _refuse_read_only(backup_path(target))
        _replace_with(backup_path(target), target.read_bytes())
    _replace_with(target, data)


def _refuse_read_only(path: Path) -> None:
    """Windows will not replace a read-only file, and would leave the new content in a read-only
    temporary it cannot remove either; POSIX would replace it silently. Both are refused up front. No
    write bit at all is how Windows's read-only attribute reads here; os.access covers POSIX users
    (it says yes to root, hence the bits)."""
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return
    if stat.S_ISREG(mode) and (not mode & 0o222 or not os.access(path, os.W_OK)):
        raise ReadOnlyFile(path)


def _replace_with(target: Path, data: bytes) -> None:
    # mkstemp creates the file private (0600); the file it replaces keeps its permissions (writable, as
    # read-only targets were refused: a read-only temporary could not be removed on Windows).
    mode = stat.S_IMODE(target.stat().st_mode) | stat.S_IWUSR if target.exists() else NEW_FILE_MODE
    fd, temp_name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        try:
            handle = os.fdopen(fd, "wb")
        except BaseException:
            os.close(fd)  # fdopen did not take the descriptor over
            raise
        with handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        # By name once the handle is closed, so that a chmod that raises leaves no descriptor open.
        os.chmod(temp_name, mode)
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
