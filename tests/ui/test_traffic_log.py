"""The traffic log: lines land in traffic.log in the log folder, files rotate, the folder opens on request."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from PySide6.QtCore import QObject, QUrl, Slot
from PySide6.QtGui import QDesktopServices

from app.ui.traffic_log import LOG_FILE_NAME, LogFolderOpener, TrafficLog, default_log_folder


def test_lines_written_land_in_the_log_file(tmp_path) -> None:
    log = TrafficLog(tmp_path / "log")
    try:
        log.write(["2024-05-01 12:00:00.000 OUT user   P=VE", "2024-05-01 12:00:00.001 IN         VE=1"])
        log.write([])
        log.write(["2024-05-01 12:00:01.000 OUT user   注释"])
        log.flush()
        lines = (tmp_path / "log" / LOG_FILE_NAME).read_text(encoding="utf-8").splitlines()
        assert lines[0].startswith("=== RobotAnno Studio console started ")
        assert lines[1:] == [
            "2024-05-01 12:00:00.000 OUT user   P=VE",
            "2024-05-01 12:00:00.001 IN         VE=1",
            "2024-05-01 12:00:01.000 OUT user   注释",
        ]
        assert log.path == tmp_path / "log" / LOG_FILE_NAME
    finally:
        log.stop()


def test_the_log_rotates_and_keeps_a_bounded_number_of_files(tmp_path) -> None:
    log = TrafficLog(tmp_path, max_bytes=2_000, backup_count=2)
    try:
        for batch in range(30):
            log.write(f"2024-05-01 12:00:{batch:02d}.{i:03d} IN         J1={i}" for i in range(5))
        log.flush()
    finally:
        log.stop()
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [LOG_FILE_NAME, f"{LOG_FILE_NAME}.1", f"{LOG_FILE_NAME}.2"]
    assert all((tmp_path / n).stat().st_size <= 2_000 for n in names)
    newest = (tmp_path / LOG_FILE_NAME).read_text(encoding="utf-8").splitlines()
    assert newest[-1] == "2024-05-01 12:00:29.004 IN         J1=4"


def test_stop_writes_what_is_queued_and_later_lines_are_dropped(tmp_path) -> None:
    log = TrafficLog(tmp_path)
    log.write(["last before stop"])
    log.stop()
    log.write(["after stop"])
    log.stop()  # twice is harmless
    log.flush()
    text = (tmp_path / LOG_FILE_NAME).read_text(encoding="utf-8")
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
