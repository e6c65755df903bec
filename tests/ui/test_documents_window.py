"""The program documents in the main window: File menu, the Problems dock following the tab, quitting."""

from __future__ import annotations

from PySide6.QtCore import QMimeData, QPointF, Qt, QTimer, QUrl
from PySide6.QtGui import QDragEnterEvent, QDropEvent, QKeySequence
from PySide6.QtWidgets import QApplication, QMessageBox

from app.robot.params.document import vendor_parameters
from app.ui.main_window import MainWindow


def _answer(button: QMessageBox.StandardButton) -> None:
    box = QApplication.activeModalWidget()
    if not isinstance(box, QMessageBox):
        QTimer.singleShot(10, lambda: _answer(button))
        return
    box.button(button).click()


def test_the_file_menu_has_the_document_actions_with_their_shortcuts(window: MainWindow) -> None:
    file_menu = window.menuBar().actions()[0].menu()
    shortcuts = {a.text(): a.shortcut().toString() for a in file_menu.actions()}
    assert shortcuts["&New"] == QKeySequence(QKeySequence.StandardKey.New).toString() == "Ctrl+N"
    assert shortcuts["&Open…"] == "Ctrl+O" and shortcuts["&Save"] == "Ctrl+S"
    assert shortcuts["Save &as…"] == "Ctrl+Shift+S" and shortcuts["&Close tab"] == "Ctrl+W"
    assert window.documents.recent_menu.menuAction() in file_menu.actions()
    assert window.documents.encoding_box.isVisible()  # in the status bar


def test_the_problems_dock_follows_the_current_tab_and_a_click_goes_to_the_line(qtbot, window) -> None:
    docs = window.documents
    empty = docs.current_document()
    faulty = docs.new_document("G06 T=500\nG00 J9=0\n", title="faulty")
    model = window.problems.model
    qtbot.waitUntil(lambda: model.rowCount() > 0, timeout=5000)
    assert model.finding(0).line == 2
    docs.setCurrentWidget(empty.editor)
    assert model.rowCount() == 0
    docs.setCurrentWidget(faulty.editor)
    assert model.rowCount() > 0
    window.problems.table.clicked.emit(model.index(0, 0))
    assert faulty.editor.view.textCursor().blockNumber() == 1


def test_new_parameters_reach_the_open_editors(window: MainWindow) -> None:
    params = vendor_parameters()
    window.context.robot.set_parameters(params)
    # LiveCheck keeps them to itself; its own tests show what they do to the findings.
    assert window.documents.current_editor().live_check._params is params


def test_quitting_with_an_unsaved_program_asks_and_cancel_keeps_the_window(qtbot, window) -> None:
    window.documents.current_editor().view.insertPlainText("G06 T=1")
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Cancel))
    window.close()
    assert window.isVisible() and window.documents.current_document().unsaved
    QTimer.singleShot(0, lambda: _answer(QMessageBox.StandardButton.Discard))
    window.close()
    assert not window.isVisible()


def test_a_file_dropped_on_the_window_opens_in_a_tab(window: MainWindow, tmp_path) -> None:
    path = tmp_path / "dropped.txt"
    path.write_bytes(b"G06 T=1\r\n")
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(path))])
    buttons, keys = Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier
    QApplication.sendEvent(
        window, QDragEnterEvent(QPointF(5, 5), Qt.DropAction.CopyAction, mime, buttons, keys)
    )
    QApplication.sendEvent(window, QDropEvent(QPointF(5, 5), Qt.DropAction.CopyAction, mime, buttons, keys))
    assert window.documents.current_document().path == path
    assert window.documents.current_editor().text() == "G06 T=1\n"


def test_the_new_and_close_tab_actions_work_from_the_menu(window: MainWindow) -> None:
    actions = {a.text(): a for a in window.menuBar().actions()[0].menu().actions()}
    before = len(window.documents.documents())
    actions["&New"].trigger()  # a QAction passes `checked`: it must not become the new tab's text
    assert len(window.documents.documents()) == before + 1 and window.documents.current_editor().text() == ""
    actions["&Close tab"].trigger()
    assert len(window.documents.documents()) == before


def test_a_new_or_opened_tab_takes_the_keyboard_from_the_console(qtbot, window: MainWindow, tmp_path) -> None:
    # Typed after Ctrl+N, a program must land in the new tab; left in the console (its send line, when
    # connected: Enter sends it to the controller) it is lost or worse.
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    window.docks["console_dock"].raise_()
    window.console.search.setFocus()
    qtbot.waitUntil(window.console.search.hasFocus, timeout=3000)
    actions = {a.text(): a for a in window.menuBar().actions()[0].menu().actions()}
    actions["&New"].trigger()
    qtbot.waitUntil(lambda: _typing_goes_to(window.documents.current_editor().view), timeout=3000)
    window.console.search.setFocus()
    qtbot.waitUntil(window.console.search.hasFocus, timeout=3000)
    path = tmp_path / "opened.txt"
    path.write_bytes(b"G06 T=5\r\n")
    window.documents.open_file(path)
    qtbot.waitUntil(lambda: _typing_goes_to(window.documents.current_editor().view), timeout=3000)


def _typing_goes_to(widget) -> bool:
    return QApplication.focusWidget() is widget


def test_esc_closes_the_find_bar_only_while_the_controller_is_known_idle(qtbot, window, tmp_path) -> None:
    from PySide6.QtTest import QTest
    from studio_fixtures import connect_sim

    from app.device.messages import Mode

    connect_sim(qtbot, window, tmp_path)
    stops: list[str] = []
    window.device_panel.estop_sent.connect(stops.append)
    editor = window.documents.current_editor()
    bar = editor.find_bar
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    bar.open_find()
    bar.find_field.setFocus()
    qtbot.waitUntil(bar.find_field.hasFocus, timeout=3000)
    QTest.keyClick(bar.find_field, Qt.Key.Key_Escape)
    assert stops == [] and not bar.isVisible()  # idle: nothing moves, Esc closes the search
    assert window.context.session.set_mode(Mode.DEBUG).result(10) is Mode.DEBUG
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.DEBUG).isChecked(), timeout=3000)
    bar.open_find()
    bar.find_field.setFocus()
    qtbot.waitUntil(bar.find_field.hasFocus, timeout=3000)
    QTest.keyClick(bar.find_field, Qt.Key.Key_Escape)
    assert len(stops) == 1 and bar.isVisible()  # debug mode: the arm may move, Esc is the stop
