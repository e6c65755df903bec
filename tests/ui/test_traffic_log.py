"""The traffic log: lines land in the session's file in the log folder, files are pruned, none is lost when
Windows will not rename a file held open, and the folder opens on request."""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

import pytest
from PySide6.QtCore import QObject, QUrl, Slot
from PySide6.QtGui import QDesktopServices

from app.ui.traffic_log import LogFolderOpener, TrafficLog, default_log_folder


def test_lines_written_land_in_the_log_file(tmp_path) -> None:
    log = TrafficLog(tmp_path / "log")
    try:
        log.write(["2024-05-01 12:00:00.000 OUT user   P=VE", "2024-05-01 12:00:00.001 IN         VE=1"])
        log.write([])
        log.write(["2024-05-01 12:00:01.000 OUT user   注释"])
        log.flush()
        lines = log.path.read_text(encoding="utf-8").splitlines()
        assert lines[0].startswith("=== RobotAnno Studio console started ")
        assert lines[1:] == [
            "2024-05-01 12:00:00.000 OUT user   P=VE",
            "2024-05-01 12:00:00.001 IN         VE=1",
            "2024-05-01 12:00:01.000 OUT user   注释",
        ]
        assert log.path.parent == tmp_path / "log"
        assert re.fullmatch(r"traffic-\d{4}-\d\d-\d\d_\d\d-\d\d-\d\d\.log", log.path.name)
    finally:
        log.stop()


def _lines(folder: Path) -> list[str]:
    """Every line of the log files, oldest file first (parts are written one after another)."""
    files = sorted(folder.glob("traffic-*.log"), key=lambda p: (p.stat().st_mtime_ns, p.name))
    return [line for f in files for line in f.read_text(encoding="utf-8").splitlines()]


def test_a_full_file_goes_on_in_a_new_part_and_the_folder_keeps_its_size(tmp_path) -> None:
    log = TrafficLog(tmp_path, max_bytes=2_000, max_total_bytes=6_000)
    try:
        for batch in range(60):
            log.write(f"2024-05-01 12:00:{batch:02d}.{i:03d} IN         J1={i}" for i in range(5))
        log.flush()
    finally:
        log.stop()
    files = list(tmp_path.iterdir())
    assert 3 <= len(files) <= 4  # the oldest parts deleted
    assert all(f.stat().st_size <= 2_000 for f in files)
    assert sum(f.stat().st_size for f in files) <= 6_000 + 2_000  # the current part counts once it is full
    assert all(re.fullmatch(r"traffic-[\d_-]+(\.part\d+)?\.log", f.name) for f in files)
    lines = _lines(tmp_path)
    assert lines[-1] == "2024-05-01 12:00:59.004 IN         J1=4"
    assert log.path.name.endswith(".log") and ".part" in log.path.name
    # What is kept is the newest records, none missing in between.
    first = lines.index(next(line for line in lines if line.endswith(" J1=0")))
    batches = [line.split(".")[0] for line in lines[first:]]
    assert batches == sorted(batches) and len(lines[first:]) % 5 == 0


def _windows_rename_error(*args: object, **kwargs: object) -> None:
    error = PermissionError(13, "The process cannot access the file: it is being used by another process")
    error.winerror = 32  # type: ignore[attr-defined]
    raise error


def test_no_record_is_lost_while_windows_refuses_to_rename_a_file_held_open(tmp_path, monkeypatch) -> None:
    # RotatingFileHandler kept 38 of these 100 lines (issue 9).
    monkeypatch.setattr(os, "rename", _windows_rename_error)
    monkeypatch.setattr(os, "replace", _windows_rename_error)
    log = TrafficLog(tmp_path, max_bytes=500, max_total_bytes=1_000_000)
    try:
        for i in range(100):
            log.write([f"2024-05-01 12:00:00.{i:03d} IN         J1={i}"])
        log.flush()
    finally:
        log.stop()
    lines = [line for line in _lines(tmp_path) if not line.startswith("===")]
    assert lines == [f"2024-05-01 12:00:00.{i:03d} IN         J1={i}" for i in range(100)]
    assert len(list(tmp_path.iterdir())) > 5  # it did go on in new parts


def test_a_file_that_cannot_be_deleted_is_left_for_the_next_pruning(tmp_path, monkeypatch) -> None:
    old = tmp_path / "traffic-2024-01-01_08-00-00.log"
    old.write_text("an old session\n", encoding="utf-8")
    ancient = time.time() - 40 * 86_400
    os.utime(old, (ancient, ancient))
    held = {old}
    real_unlink = Path.unlink

    def unlink(path: Path, missing_ok: bool = False) -> None:
        if path in held:
            _windows_rename_error()
        real_unlink(path, missing_ok)

    monkeypatch.setattr(Path, "unlink", unlink)
    log = TrafficLog(tmp_path, max_age_days=30)
    try:
        log.write(["a line while the old file is held"])
        log.flush()
    finally:
        log.stop()
    assert old.exists()
    assert _lines(tmp_path)[-1] == "a line while the old file is held"
    held.clear()  # the other program let go of it
    TrafficLog(tmp_path, max_age_days=30).stop()
    assert not old.exists()


def test_files_older_than_the_age_limit_are_deleted_and_others_kept(tmp_path) -> None:
    recent = tmp_path / "traffic-2024-05-01_08-00-00.log"
    stale = tmp_path / "traffic-2024-03-01_08-00-00.log"
    earlier_kind = tmp_path / "traffic.log.3"  # left by an earlier version's rotation
    unrelated = tmp_path / "notes.txt"
    for path in (recent, stale, earlier_kind, unrelated):
        path.write_text("x\n", encoding="utf-8")
    for path in (stale, earlier_kind, unrelated):
        then = time.time() - 31 * 86_400
        os.utime(path, (then, then))
    log = TrafficLog(tmp_path, max_age_days=30)
    log.stop()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([recent.name, unrelated.name, log.path.name])


def test_two_sessions_in_the_same_second_write_to_files_of_their_own(tmp_path) -> None:
    first = TrafficLog(tmp_path)
    second = TrafficLog(tmp_path)
    try:
        assert first.path != second.path
        first.write(["first"])
        second.write(["second"])
        first.flush()
        second.flush()
        assert first.path.read_text(encoding="utf-8").splitlines()[-1] == "first"
        assert second.path.read_text(encoding="utf-8").splitlines()[-1] == "second"
    finally:
        first.stop()
        second.stop()


def test_stop_writes_what_is_queued_and_later_lines_are_dropped(tmp_path) -> None:
    log = TrafficLog(tmp_path)
    log.write(["last before stop"])
    log.stop()
    log.write(["after stop"])
    log.stop()  # twice is harmless
    log.flush()
    text = log.path.read_text(encoding="utf-8")
    assert text.splitlines()[-1] == "last before stop"
    assert not log.running


def test_a_folder_that_cannot_be_made_raises_oserror(tmp_path) -> None:
    blocker = tmp_path / "a file"
    blocker.write_text("")
    with pytest.raises(OSError):
        TrafficLog(blocker / "log")


@pytest.mark.skipif(sys.platform != "linux", reason="XDG folders")
def test_the_default_folder_is_the_users_log_folder() -> None:
    folder = default_log_folder()
    assert folder.is_relative_to(os.environ["XDG_STATE_HOME"])
    assert "RobotAnno Studio" in folder.parts


class _UrlCatcher(QObject):
    def __init__(self) -> None:
        super().__init__()
        self.urls: list[QUrl] = []

    @Slot(QUrl)
    def open(self, url: QUrl) -> None:
        self.urls.append(url)


def test_open_log_folder_opens_the_folder(qtbot, tmp_path) -> None:
    catcher = _UrlCatcher()
    QDesktopServices.setUrlHandler("file", catcher, "open")
    try:
        opener = LogFolderOpener(tmp_path / "logs")
        assert opener.action.text() == "Open log folder"
        opener.action.trigger()
        assert [Path(u.toLocalFile()) for u in catcher.urls] == [tmp_path / "logs"]
        assert (tmp_path / "logs").is_dir()
    finally:
        QDesktopServices.unsetUrlHandler("file")
