"""Autosave and crash recovery: a buffer left unsaved by a window that never closed is offered back."""

from __future__ import annotations

import json

import shiboken6
from PySide6.QtCore import QCoreApplication, QEvent
from studio_fixtures import close_window, open_window, studio_settings

from app.editor.autosave import META_SUFFIX, TEXT_SUFFIX
from app.ui.application import build_context, build_window, create_application
from app.ui.main_window import MainWindow


def _doomed_window(tmp_path) -> MainWindow:
    """A window as open_window builds it, but not handed to qtbot: it will die without being closed."""
    create_application([])
    window = build_window(build_context(studio_settings(tmp_path)), None, tmp_path / "autosave")
    window.show()
    return window


def _kill(window: MainWindow) -> None:
    """A crash or a kill: the window goes without its closeEvent (no question, no clean-up)."""
    window.autosave.timer.stop()
    window.context.session.close()
    shiboken6.delete(window)
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


def _type(window, text: str) -> None:
    view = window.documents.current_editor().view
    view.setFocus()
    view.insertPlainText(text)


def _files(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


def test_an_unsaved_buffer_is_offered_back_after_the_window_died_without_closing(qtbot, tmp_path) -> None:
    folder = tmp_path / "autosave"
    first = _doomed_window(tmp_path)
    first.documents.current_document().set_slot("T_7", "weld")
    _type(first, "// 焊接\nG06 T=500\n")
    first.autosave.timer.setInterval(20)  # the real 5 s would only slow the test
    key = first.documents.current_document().key
    qtbot.waitUntil(lambda: (folder / (key + TEXT_SUFFIX)).exists(), timeout=5000)
    meta = json.loads((folder / (key + META_SUFFIX)).read_text(encoding="utf-8"))
    assert meta["slot"] == "T_7" and meta["name"] == "weld" and meta["path"] is None
    _kill(first)
    assert _files(folder) == sorted([key + TEXT_SUFFIX, key + META_SUFFIX])

    second = open_window(qtbot, tmp_path)
    try:
        assert [b.text for b in second.autosave.found] == ["// 焊接\nG06 T=500\n"]
        offer = second.offer_restore()
        assert offer is not None and offer.isVisible() and not offer.isModal()
        assert offer.list.count() == 1 and "never saved" in offer.list.item(0).text()
        offer.restore_button.click()
        restored = second.documents.current_document()
        assert restored.editor.text() == "// 焊接\nG06 T=500\n"
        assert restored.unsaved and second.documents.tabText(second.documents.currentIndex()).endswith("•")
        assert (restored.slot, restored.name) == ("T_7", "weld")
        assert second.offer_restore() is None  # offered once
        # Saved now: the autosave goes, and the next start offers nothing.
        assert second.documents.save_as(restored, tmp_path / "weld.txt")
        assert _files(folder) == []
        assert (tmp_path / "weld.txt").read_bytes().startswith(b"FILE=T_7\r\nweld\r\n")
    finally:
        close_window(second)


def test_discarding_the_offer_removes_the_buffers_and_a_clean_close_leaves_none(qtbot, tmp_path) -> None:
    folder = tmp_path / "autosave"
    first = _doomed_window(tmp_path)
    _type(first, "G06 T=1\n")
    first.autosave.write_now()
    assert len(_files(folder)) == 2
    _kill(first)

    second = open_window(qtbot, tmp_path)
    offer = second.offer_restore()
    offer.discard_button.click()
    assert _files(folder) == [] and len(second.documents.documents()) == 1
    _type(second, "G06 T=2\n")
    second.autosave.write_now()
    assert len(_files(folder)) == 2
    second.documents.current_document().set_unsaved(False)  # as after Discard in the quit question
    second.autosave.write_now()
    assert _files(folder) == []  # no longer unsaved: nothing to restore
    _type(second, "G06 T=3\n")
    second.autosave.write_now()
    close_window(second)  # its changes discarded: a clean close
    assert _files(folder) == []


def test_an_autosave_that_cannot_write_says_so_once(qtbot, tmp_path) -> None:
    blocker = tmp_path / "autosave"
    blocker.write_text("a file where the folder should be")
    window = open_window(qtbot, tmp_path)
    try:
        failures: list[str] = []
        window.autosave.failed.connect(failures.append)
        _type(window, "G06 T=1\n")
        window.autosave.write_now()
        _type(window, "G06 T=2\n")
        window.autosave.write_now()
        assert len(failures) == 1 and "Autosave failed" in window.statusBar().currentMessage()
        assert window.documents.current_editor().text().startswith("G06 T=1")  # the text is all there
    finally:
        close_window(window)
