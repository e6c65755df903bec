"""The application's own log: warnings and errors from any thread, with tracebacks, in a file per session."""

from __future__ import annotations

import logging
import threading

from app.ui.error_log import ErrorLog, start_error_log


def test_warnings_from_any_thread_reach_the_file_with_their_traceback(tmp_path) -> None:
    log = ErrorLog(tmp_path)
    log.start()
    try:
        logging.getLogger("app.device.link").info("not kept: below WARNING")

        def worker() -> None:
            try:
                raise ZeroDivisionError("in a callback")
            except ZeroDivisionError:
                logging.getLogger("app.device.link").exception("link reader: on_receive raised")

        thread = threading.Thread(target=worker, name="link-reader")
        thread.start()
        thread.join()
    finally:
        log.stop()
    text = log.path.read_text(encoding="utf-8")
    assert log.path.name.startswith("errors-") and log.path.parent == tmp_path
    assert "ERROR link-reader app.device.link: link reader: on_receive raised" in text
    assert "ZeroDivisionError: in a callback" in text and "Traceback" in text
    assert "not kept" not in text
    assert log._handler not in logging.getLogger().handlers


def test_an_unwritable_folder_leaves_the_application_without_it(tmp_path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert start_error_log(blocker / "log") is None
