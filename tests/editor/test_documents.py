"""Program documents in tabs: unsaved marks, closing asks, recent files, file drops, the encoding saved."""

from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QTimer, QUrl
from PySide6.QtGui import QDragEnterEvent, QDropEvent
from PySide6.QtWidgets import QApplication, QMessageBox

from app.editor.documents import UNSAVED_MARK, DocumentTabs, RecentFiles

PROGRAM = "// 取料\nG00 J1=10\nG06 T=500\n"


class _Store:
    def __init__(self) -> None:
        self.paths: list[str] = []

    def load(self) -> list[str]:
        return list(self.paths)

    def store(self, paths: list[str]) -> None:
        self.paths = list(paths)


@pytest.fixture
def tabs(qtbot) -> DocumentTabs:
    store = _Store()
    widget = DocumentTabs(RecentFiles(store.load, store.store))
    widget.store = store  # type: ignore[attr-defined]
    qtbot.addWidget(widget)
    widget.show()
    return widget


def _type(tabs: DocumentTabs, text: str) -> None:
    view = tabs.current_editor().view
    view.setFocus()
    view.insertPlainText(text)


def _answer(button: QMessageBox.StandardButton, asked: list[str]) -> None:
    """Click `button` of the question once it is up (it blocks the caller in its own event loop)."""
    box = QApplication.activeModalWidget()
    if not isinstance(box, QMessageBox):
        QTimer.singleShot(10, lambda: _answer(button, asked))
        return
    asked.append(box.text())
    box.button(button).click()


def test_a_new_document_is_marked_unsaved_once_edited(tabs) -> None:
    document = tabs.new_document()
    assert tabs.current_document() is document and tabs.documents() == [document]
    assert not document.unsaved and not tabs.tabText(0).endswith(UNSAVED_MARK)
    _type(tabs, "G06 T=1")
    assert document.unsaved and tabs.tabText(0) == document.title + UNSAVED_MARK
    tabs.current_editor().view.undo()
    assert not document.unsaved and tabs.tabText(0) == document.title


def test_save_clears_the_mark_and_the_tooltip_names_path_encoding_and_slot(tabs, tmp_path) -> None:
    document = tabs.new_document(PROGRAM, title="T_5", slot="T_5", name="pick")
    assert tabs.document_for_slot("t_5") is document
    _type(tabs, "G06 T=1\n")
    path = tmp_path / "pick.txt"
    assert tabs.save_as(document, path)
    assert not document.unsaved and tabs.tabText(0) == "pick.txt"
    tip = tabs.tabToolTip(0)
    assert str(path) in tip and "GBK" in tip and "T_5" in tip
    body = ("G06 T=1\n" + PROGRAM).replace("\n", "\r\n").encode("gbk")
    assert path.read_bytes() == f"FILE=T_5\r\npick\r\n{len(body)}\r\n".encode() + body


def test_closing_an_unsaved_tab_asks_and_cancel_keeps_it(tabs, tmp_path) -> None:
    document = tabs.new_document()
    _type(tabs, "G06 T=1")
    asked: list[str] = []
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Cancel, asked))
    assert not tabs.close_document(document)
    assert asked and document in tabs.documents()
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Discard, asked))
    closed = []
    tabs.document_closed.connect(closed.append)
    assert tabs.close_document(document)
    assert len(asked) == 2 and tabs.documents() == [] and closed == [document]
    assert tabs.current_editor() is None


def test_closing_a_saved_tab_asks_nothing_and_save_on_close_writes(tabs, tmp_path) -> None:
    path = tmp_path / "p.txt"
    path.write_bytes(b"G06 T=1\r\n")
    document = tabs.open_file(path)
    assert tabs.close_document(document)  # no question: a modal box would block here
    document = tabs.open_file(path)
    _type(tabs, "// more\n")
    asked: list[str] = []
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Save, asked))
    assert tabs.close_document(document)
    assert path.read_bytes() == b"// more\r\nG06 T=1\r\n"


def test_quitting_asks_once_for_all_unsaved(tabs) -> None:
    tabs.new_document(title="one")
    _type(tabs, "a")
    tabs.new_document(title="two")
    _type(tabs, "b")
    tabs.new_document(title="three")  # not edited
    asked: list[str] = []
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Cancel, asked))
    assert not tabs.close_all() and len(tabs.documents()) == 3
    assert "one" in asked[0] and "two" in asked[0] and "three" not in asked[0]
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Discard, asked))
    assert tabs.close_all() and tabs.documents() == [] and len(asked) == 2


def test_recent_files_newest_first_at_most_ten_and_a_missing_one_says_so(tabs, tmp_path) -> None:
    paths = []
    for n in range(12):
        path = tmp_path / f"p{n}.txt"
        path.write_text(f"G06 T={n}\n")
        paths.append(path)
        tabs.open_file(path)
    recent = tabs.recent_files()
    assert recent == [p.resolve() for p in reversed(paths)][:10]
    tabs.recent_menu.aboutToShow.emit()
    assert [a.text() for a in tabs.recent_menu.actions()] == [str(p) for p in recent]
    paths[11].unlink()
    for document in tabs.documents():
        tabs.close_document(document)
    errors: list[str] = []
    tabs.error_shown.connect(errors.append)
    tabs.recent_menu.actions()[0].trigger()
    assert errors and "does not exist" in errors[0] and str(paths[11].name) in errors[0]
    assert paths[11].resolve() not in tabs.recent_files() and tabs.documents() == []
    tabs.recent_menu.aboutToShow.emit()
    tabs.recent_menu.actions()[0].trigger()
    assert tabs.current_document().path == paths[10].resolve() or tabs.current_document().path == paths[10]


def _drop(widget, paths: list[Path]) -> bool:
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(p)) for p in paths])
    pos = QPointF(10, 10)
    enter = QDragEnterEvent(pos, Qt.DropAction.CopyAction, mime, Qt.MouseButton.LeftButton,
                            Qt.KeyboardModifier.NoModifier)  # fmt: skip
    QApplication.sendEvent(widget, enter)
    drop = QDropEvent(pos, Qt.DropAction.CopyAction, mime, Qt.MouseButton.LeftButton,
                      Qt.KeyboardModifier.NoModifier)  # fmt: skip
    QApplication.sendEvent(widget, drop)
    return enter.isAccepted() and drop.isAccepted()


def test_files_dropped_on_the_tabs_or_an_editor_are_opened(tabs, tmp_path) -> None:
    first, second = tmp_path / "a.txt", tmp_path / "b.txt"
    first.write_bytes(b"G06 T=1\r\n")
    second.write_bytes("// 中文\n".encode("gbk"))
    assert _drop(tabs, [first])
    assert [d.title for d in tabs.documents()] == ["a.txt"]
    assert _drop(tabs.current_editor().view.viewport(), [second])
    assert [d.title for d in tabs.documents()] == ["a.txt", "b.txt"]
    assert tabs.current_editor().text() == "// 中文\n" and tabs.current_document().encoding == "gbk"
    assert not tabs.current_document().unsaved


def test_the_encoding_box_follows_the_tab_and_a_change_changes_the_saved_bytes(tabs, tmp_path) -> None:
    gbk, utf8 = tmp_path / "gbk.txt", tmp_path / "utf8.txt"
    gbk.write_bytes("// 中\r\n".encode("gbk"))
    utf8.write_bytes("// 中\n".encode())
    first = tabs.open_file(gbk)
    assert tabs.encoding_box.currentText() == "GBK"
    tabs.open_file(utf8)
    assert tabs.encoding_box.currentText() == "UTF-8"
    tabs.setCurrentWidget(first.editor)
    assert tabs.encoding_box.currentText() == "GBK"
    tabs.encoding_box.setCurrentIndex(tabs.encoding_box.findData("utf-8"))
    tabs.encoding_box.activated.emit(tabs.encoding_box.currentIndex())
    assert first.encoding == "utf-8" and first.unsaved
    assert tabs.save(first)
    assert gbk.read_bytes() == "// 中\r\n".encode()
    assert "UTF-8" in tabs.tabToolTip(tabs.indexOf(first.editor))


def test_a_file_that_cannot_be_opened_or_saved_is_reported_and_nothing_changes(tabs, tmp_path) -> None:
    errors: list[str] = []
    tabs.error_shown.connect(errors.append)
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"\xff\xfe\xff")
    assert tabs.open_file(bad) is None and tabs.documents() == []
    assert "line 1, column 1" in errors[-1]
    path = tmp_path / "p.txt"
    path.write_bytes(b"G06 T=1\r\n")
    document = tabs.open_file(path)
    _type(tabs, "// \U0001f600")
    assert not tabs.save(document)
    assert "line 1, column 4" in errors[-1] and document.unsaved
    assert path.read_bytes() == b"G06 T=1\r\n"


def test_parameters_reach_every_editor_new_ones_too(tabs) -> None:
    from app.robot.params.document import vendor_parameters

    params = vendor_parameters()
    first = tabs.new_document()
    tabs.set_parameters(params)
    second = tabs.new_document()
    # LiveCheck keeps them to itself; its own tests show what they do to the findings.
    assert first.editor.live_check._params is params and second.editor.live_check._params is params


def test_opening_a_file_replaces_the_blank_untitled_tab_but_never_one_with_text(tabs, tmp_path) -> None:
    first, second = tmp_path / "a.txt", tmp_path / "b.txt"
    first.write_bytes(b"G00 J1=10\r\n")
    second.write_bytes(b"G00 J1=20\r\n")
    tabs.new_document()
    assert tabs.open_file(first) is not None
    assert [d.title for d in tabs.documents()] == ["a.txt"]  # the blank Untitled made way
    tabs.new_document()
    _type(tabs, "G00 J2=5")
    tabs.open_file(second)
    assert len(tabs.documents()) == 3 and tabs.documents()[1].editor.text() == "G00 J2=5"
