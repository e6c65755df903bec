"""Parameter files as tabs of the window's workspace: opened by File > Open, a drop or the Parameters menu,
saved exactly (only the value edited changes on disk, the previous file kept as .bak), closed asking where
unsaved, and the file in use (the controller's after connecting) edited and commissioned from its tab."""

from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QTimer, QUrl
from PySide6.QtGui import QDragEnterEvent, QDropEvent, QKeySequence
from PySide6.QtWidgets import QApplication, QFileDialog, QMessageBox
from sim_state import parameter_file, sim_state
from studio_fixtures import close_window, connect_sim, open_window
from test_documents_window import _answer
from test_parameter_page import _type_in_field

from app.robot.params.atomic_file import backup_path
from app.robot.params.document import ParamDocument, vendor_document
from app.ui.main_window import MainWindow
from app.ui.parameters.commission_dialog import Phase
from app.ui.parameters.parameter_page import ParameterPage
from app.ui.user_folders import DATA_FOLDER_VARIABLE


def _file_with_unknown_key(tmp_path: Path, name: str = "Parameter.ini") -> tuple[Path, bytes]:
    doc = vendor_document()
    doc.add("_myOwnKey", "42")  # a key the form does not know, kept as it is
    data = doc.to_bytes()  # the header states the body's length: no warning about it
    path = tmp_path / name
    path.write_bytes(data)
    return path, data


def _menu_actions(window: MainWindow, title: str) -> dict[str, object]:
    menu = next(a.menu() for a in window.menuBar().actions() if a.text() == title)
    return {a.text(): a for a in menu.actions() if a.text()}


def _current_page(window: MainWindow) -> ParameterPage:
    page = window.parameter_tabs.current_page()
    assert page is not None and window.documents.currentWidget() is page
    return page


def test_an_ini_opened_by_file_open_is_a_parameter_tab(window: MainWindow, tmp_path, monkeypatch) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    chosen: list[str] = []

    def open_names(_parent, _caption, _folder, filters):
        chosen.append(filters)
        return [str(path)], ""

    monkeypatch.setattr(QFileDialog, "getOpenFileNames", open_names)
    programs = window.documents.documents()
    _menu_actions(window, "&File")["&Open…"].trigger()
    assert "Parameter files (*.ini *.INI)" in chosen[0]
    page = _current_page(window)
    assert page.file.path == path and page.file.document.to_bytes() == data and not page.file.unsaved
    tabs, index = window.documents, window.documents.indexOf(page)
    assert tabs.tabText(index) == "Parameter.ini" and str(path) in tabs.tabToolTip(index)
    assert window.documents.current_document() is None  # program actions have nothing to act on
    assert window.documents.documents() == programs  # the program tabs are as they were
    assert path.resolve() in window.documents.recent_files()
    window.documents.open_file(path)  # again, as from the recent files: the tab open already
    assert window.parameter_tabs.pages() == [page] and _current_page(window) is page
    assert page.form.editor("_h0").line_edit.text() == "203"
    assert "_myOwnKey" in page.form.other_keys_text()


def test_an_ini_dropped_on_the_window_opens_as_a_parameter_tab(window: MainWindow, tmp_path) -> None:
    path, _data = _file_with_unknown_key(tmp_path, "dropped.INI")
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(path))])
    at, copy = QPointF(5, 5), Qt.DropAction.CopyAction
    buttons, keys = Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier
    QApplication.sendEvent(window, QDragEnterEvent(at, copy, mime, buttons, keys))
    QApplication.sendEvent(window, QDropEvent(at, copy, mime, buttons, keys))
    assert _current_page(window).file.path == path


def test_a_field_edit_saved_changes_exactly_that_value_on_disk(qtbot, window, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    _type_in_field(qtbot, page, "_sLp1", "95")  # as long as the 90 it replaces: the header's length stays
    tabs = window.documents
    assert tabs.tabText(tabs.indexOf(page)) == "Parameter.ini •"
    assert path.read_bytes() == data  # nothing written before Save
    _menu_actions(window, "&File")["&Save"].trigger()
    assert path.read_bytes() == data.replace(b"_sLp1=90 ", b"_sLp1=95 ")
    assert backup_path(path).read_bytes() == data  # the previous file kept
    assert not page.file.unsaved and tabs.tabText(tabs.indexOf(page)) == "Parameter.ini"


def test_a_raw_edit_saved_from_the_pages_toolbar_keeps_every_other_byte(qtbot, window, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    raw = page.raw
    raw.setFocus()
    qtbot.waitUntil(raw.hasFocus, timeout=3000)
    block = raw.document().findBlockByNumber(page.file.document.line_of("_myOwnKey") - 1)
    cursor = raw.textCursor()
    cursor.setPosition(block.position() + len("_myOwnKey=42"))
    raw.setTextCursor(cursor)
    qtbot.keyClicks(raw, "0")  # 42 -> 420, by hand
    assert raw.pending
    page.form.editor("_h0").line_edit.setFocus()  # leaving the raw view takes its text at once
    assert not raw.pending
    assert page.form.editor("_h0").line_edit.text() == "203" and "420" in page.form.other_keys_text()
    page.save_action.trigger()
    saved = path.read_bytes()
    body = data.split(b"\r\n", 3)[3]
    assert saved.split(b"\r\n", 3)[3] == body.replace(b"_myOwnKey=42", b"_myOwnKey=420")
    assert saved.split(b"\r\n")[2].startswith(str(len(body) + 1).encode())  # the header's length, corrected
    assert ParamDocument.load(path).get("_myOwnKey") == "420"


def test_save_as_writes_a_new_file_and_the_tab_follows_it(window, tmp_path, monkeypatch) -> None:
    page = window.parameter_tabs.open_document(vendor_document(), "Vendor example")
    target = tmp_path / "copy.ini"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *_args: (str(target), ""))
    _menu_actions(window, "&File")["&Save"].trigger()  # no file yet: asks where
    assert target.read_bytes() == vendor_document().to_bytes()
    assert page.file.path == target and page.file.title == "copy.ini"


def test_a_file_that_cannot_be_saved_is_said_and_stays_unsaved(qtbot, window, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    _type_in_field(qtbot, page, "_h0", "204")
    shown: list[str] = []
    window.parameter_tabs.error_shown.connect(shown.append)
    assert not window.parameter_tabs.save_as(page, tmp_path / "no-such-folder" / "x.ini")
    assert shown and shown[0].startswith(f"Not saved to {tmp_path / 'no-such-folder' / 'x.ini'}")
    assert page.file.unsaved and page.file.path == path and path.read_bytes() == data


def test_closing_an_unsaved_parameter_tab_asks(qtbot, window, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    _type_in_field(qtbot, page, "_h0", "204")
    tabs = window.documents
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Cancel))
    tabs.tabCloseRequested.emit(tabs.indexOf(page))
    assert window.parameter_tabs.pages() == [page]
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Cancel))
    window.close()  # quitting asks too; Cancel keeps the window
    assert window.isVisible() and window.parameter_tabs.pages() == [page]
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Discard))
    _menu_actions(window, "&File")["&Close tab"].trigger()
    assert window.parameter_tabs.pages() == [] and path.read_bytes() == data
    assert tabs.indexOf(page) == -1


def test_closing_a_saved_parameter_tab_asks_nothing(window, tmp_path) -> None:
    path, _data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    window.documents.close_current()  # a question would block here
    assert window.parameter_tabs.pages() == []


def test_a_missing_file_is_said_and_leaves_the_recent_files(window, tmp_path) -> None:
    path = tmp_path / "gone.ini"
    window.documents.remember_recent(path)
    shown: list[str] = []
    window.parameter_tabs.error_shown.connect(shown.append)
    window.documents.open_file(path)
    assert shown == [f"The file {path} does not exist (any more)."]
    assert window.parameter_tabs.pages() == [] and path.resolve() not in window.documents.recent_files()


def test_the_parameters_menu_has_its_entries(window: MainWindow) -> None:
    entries = _menu_actions(window, "&Parameters")
    assert list(entries) == [
        "&Open parameter file…",
        "&Edit the parameters in use",
        "&Read from controller",
        "&Commission to controller…",
        "Re&store previous parameters…",
    ]
    assert not entries["&Read from controller"].isEnabled()  # not connected
    assert not entries["&Commission to controller…"].isEnabled()


def test_edit_the_parameters_in_use_names_the_vendor_example_before_connecting(window: MainWindow) -> None:
    _menu_actions(window, "&Parameters")["&Edit the parameters in use"].trigger()
    page = _current_page(window)
    assert page.file.title == "Vendor example" and page.file.path is None
    assert page.file.document.to_bytes() == vendor_document().to_bytes()
    assert page.file.document is not window.context.robot.document  # a copy: the one in use stays as read
    assert not page.upload_action.isEnabled()  # not connected


# --- with the simulated controller --------------------------------------------------------------------
OWN = {"_sLp1": 80, "_j2pul": 288000}


@pytest.fixture
def connected(qtbot, tmp_path, monkeypatch):
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "data"))  # the backups go there
    sim_state(tmp_path / "sim", parameter_file(OWN).body_bytes())
    window = open_window(qtbot, tmp_path)
    connect_sim(qtbot, window, tmp_path)
    yield window
    close_window(window)


def test_edit_the_parameters_in_use_after_connecting_opens_the_controllers_file(connected) -> None:
    window = connected
    entries = _menu_actions(window, "&Parameters")
    entries["&Edit the parameters in use"].trigger()
    page = _current_page(window)
    robot = window.context.robot
    assert page.file.title == "Controller parameters" and page.file.path is None
    assert page.file.document.body_bytes() == parameter_file(OWN).body_bytes()
    assert page.file.document.to_bytes() == robot.document.to_bytes()
    assert page.form.editor("_sLp1").line_edit.text() == "80"
    assert page.upload_action.isEnabled() and entries["&Commission to controller…"].isEnabled()
    entries["&Edit the parameters in use"].trigger()  # again: the tab open already
    assert window.parameter_tabs.pages() == [page]


def test_read_from_controller_replaces_the_pages_file(qtbot, connected, tmp_path) -> None:
    window = connected
    path, _data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None and page.read_action.isEnabled()
    page.read_action.trigger()
    qtbot.waitUntil(lambda: page.file.path is None, timeout=15_000)
    assert page.file.title == "Controller parameters" and not page.file.unsaved
    assert page.file.document.body_bytes() == parameter_file(OWN).body_bytes()
    assert page.form.editor("_sLp1").line_edit.text() == "80"


def test_commissioning_from_the_tab_makes_the_controllers_new_file_its_baseline(qtbot, connected) -> None:
    window = connected
    _menu_actions(window, "&Parameters")["&Edit the parameters in use"].trigger()
    page = _current_page(window)
    _type_in_field(qtbot, page, "_sLp1", "85")  # wider than the controller's 80: risky
    assert page.form.editor("_sLp1").marked_risky()
    page.upload_action.trigger()
    dialog = window.parameter_tabs.controller_io.dialog
    assert dialog is not None
    qtbot.waitUntil(lambda: dialog.phase is not Phase.READING, timeout=15_000)
    assert dialog.phase is Phase.REVIEW, dialog.status.text()
    dialog.upload_button.click()
    for check in dialog.risk_checks:
        check.setCheckState(Qt.CheckState.Checked)  # a QCheckBox or a checkable item alike
    dialog.risky_button.click()
    qtbot.waitUntil(lambda: dialog.phase is not Phase.WRITING, timeout=15_000)
    assert dialog.phase is Phase.VERIFIED, dialog.status.text()
    assert page.file.baseline.get("_sLp1") == "85"
    assert not page.form.editor("_sLp1").marked_risky()  # judged against what the controller holds now
    assert window.context.robot.parameters.limit(2).positive == 85
    dialog.close_button.click()


def test_a_file_with_errors_is_not_commissioned(qtbot, connected) -> None:
    window = connected
    _menu_actions(window, "&Parameters")["&Edit the parameters in use"].trigger()
    page = _current_page(window)
    _type_in_field(qtbot, page, "_h2", "abc")
    commission = _menu_actions(window, "&Parameters")["&Commission to controller…"]
    assert not page.upload_action.isEnabled() and not commission.isEnabled()
    window.parameter_tabs.commission(page)  # also asked for directly: refused
    assert window.parameter_tabs.controller_io.dialog is None


def test_the_keyboard_shortcuts_reach_a_parameter_tab(qtbot, window, tmp_path) -> None:
    path, data = _file_with_unknown_key(tmp_path)
    page = window.parameter_tabs.open_file(path)
    assert page is not None
    _type_in_field(qtbot, page, "_sLp1", "95")
    save = _menu_actions(window, "&File")["&Save"]
    assert save.shortcut() == QKeySequence(QKeySequence.StandardKey.Save)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    qtbot.keyClick(page.form.editor("_sLp1").line_edit, Qt.Key.Key_S, Qt.KeyboardModifier.ControlModifier)
    assert path.read_bytes() == data.replace(b"_sLp1=90 ", b"_sLp1=95 ")


def test_compare_with_the_controller_and_a_file_from_the_pages_toolbar(qtbot, connected, tmp_path) -> None:
    window = connected
    _menu_actions(window, "&Parameters")["&Edit the parameters in use"].trigger()
    page = _current_page(window)
    _type_in_field(qtbot, page, "_sLp1", "75")  # narrower: not risky
    io = window.parameter_tabs.controller_io
    page.compare_controller_action.trigger()
    qtbot.waitUntil(lambda: io.compare_dialog is not None, timeout=15_000)
    assert io.compare_dialog.table.row_texts() == [("_sLp1", "80", "75", "")]
    other = tmp_path / "other.ini"
    other.write_bytes(vendor_document().to_bytes())
    io.choose_file = lambda: other
    page.compare_file_action.trigger()
    qtbot.waitUntil(lambda: io.compare_dialog is not None and io.compare_dialog.table.rowCount() == 2,
                    timeout=5000)  # fmt: skip
    rows = {row[0]: row[1:3] for row in io.compare_dialog.table.row_texts()}
    assert rows == {"_sLp1": ("90", "75"), "_j2pul": ("326400", "288000")}


def test_the_problems_panel_lists_a_parameter_tabs_findings_and_applies_their_fixes(
    window: MainWindow, tmp_path, qtbot
) -> None:
    doc = vendor_document()
    doc.set("_vp", "１0")  # R003 on _vp's field
    text = doc.to_bytes().replace(b"_sIRQ=1", b"_sirq=1", 1)  # R001 (a key misspelt) with its fix, R002
    path = tmp_path / "Parameter.ini"
    path.write_bytes(text)
    window.documents.open_file(path)
    page = _current_page(window)
    problems = window.problems
    codes = [problems.model.finding(row).code for row in range(problems.model.rowCount())]
    assert sorted(codes) == ["R001", "R002", "R003"]
    # a click on R003 goes to the field of the key on its line
    row = codes.index("R003")
    problems.table.clicked.emit(problems.model.index(row, 0))
    assert page.form.help_line.text().startswith("Speed percentage (VP) (_vp)")  # the help names the field
    # R001's fix renames the key: R001 and R002 go, and every other byte of the file stays
    problems.table.selectRow(codes.index("R001"))
    assert problems.fix_button.isEnabled()
    problems.fix_button.click()
    codes = [problems.model.finding(row).code for row in range(problems.model.rowCount())]
    assert codes == ["R003"]
    assert page.file.document.to_bytes() == text.replace(b"_sirq=1", b"_sIRQ=1", 1)
    # a program tab brings the program's findings back
    window.documents.new_document("G00 J1=10：\n")
    qtbot.waitUntil(lambda: problems.model.rowCount() > 0 and problems.model.finding(0).code.startswith("P"))
