"""The Slots menu through the main window against sim://: upload from the current tab, a slot read into a
new tab, the slot manager's drift mark, and a backup restored through the dialogs."""

from __future__ import annotations

import json

import pytest
from studio_fixtures import close_window, connect_sim, open_window

from app.device.file_transfer import upload
from app.device.messages import Mode
from app.device.protocol import Slot
from app.ui.main_window import MainWindow
from app.ui.user_folders import DATA_FOLDER_VARIABLE

PROGRAM = "G06 T=500 // 第一\nG06 T=200\n"


@pytest.fixture
def studio(qtbot, tmp_path, monkeypatch):
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "data"))  # slots.json and backups of its own
    window = open_window(qtbot, tmp_path)
    yield window
    close_window(window)


def _controller(window: MainWindow):
    link = window.context.session.link
    assert link is not None
    return link.port.controller


def _behind_its_back(qtbot, window: MainWindow, slot: Slot, text: str) -> None:
    """Write a slot as another PC would: outside the window, its records untouched."""
    assert upload(window.context.session, slot, "other", text).result(10).verified
    qtbot.waitUntil(lambda: window.context.session.mode is Mode.IDLE)


def _upload_current(qtbot, window: MainWindow, slot: Slot, text: str) -> None:
    window.documents.current_editor().set_text(text)
    window.slot_actions.upload_action.trigger()
    dialog = window.slot_actions.upload_dialog
    qtbot.waitUntil(lambda: dialog.start_button.isEnabled() or dialog.slot.currentIndex() < 0, timeout=5000)
    dialog.slot.setCurrentIndex(
        next(i for i in range(dialog.slot.count()) if dialog.slot.itemData(i) == slot)
    )
    dialog.name.setText("mine")
    qtbot.waitUntil(dialog.start_button.isEnabled, timeout=5000)
    with qtbot.waitSignal(dialog.uploaded, timeout=10_000):
        dialog.start_button.click()
    dialog.close_button.click()


def test_slot_actions_need_a_connection(qtbot, studio, tmp_path) -> None:
    actions = studio.slot_actions
    assert not actions.upload_action.isEnabled()
    assert actions.upload_action.toolTip() == "Not connected: connect to a controller first"
    assert actions.upload_action.shortcut().toString() == "Ctrl+U"
    assert "&Slots" in [a.text() for a in studio.menuBar().actions()]
    connect_sim(qtbot, studio, tmp_path)
    assert all(action.isEnabled() for action in actions.actions)


def test_upload_from_the_current_tab_is_recorded_and_shown_in_the_slot_manager(
    qtbot, studio, tmp_path
) -> None:
    connect_sim(qtbot, studio, tmp_path)
    _upload_current(qtbot, studio, Slot.run(6), PROGRAM)
    body = PROGRAM.replace("\n", "\r\n").encode("gbk")
    assert _controller(studio).slot("T_6").body == body
    records = json.loads((tmp_path / "data" / "slots.json").read_text(encoding="utf-8"))
    assert "T_6" in json.dumps(records)
    manager = studio.slot_actions.manager
    assert manager.cell(Slot.run(6), manager.NAME) == "mine"
    assert manager.cell(Slot.run(6), manager.SIZE) == str(len(body))
    assert manager.cell(Slot.run(6), manager.LAST).startswith("written ")
    # The tab now holds T_6's program: the run monitor follows it when T_6 runs, the next upload names it.
    document = studio.documents.current_document()
    assert (document.slot, document.name) == ("T_6", "mine")
    assert studio.documents.document_for_slot("T_6") is document


def test_a_slot_is_read_into_a_new_tab(qtbot, studio, tmp_path) -> None:
    connect_sim(qtbot, studio, tmp_path)
    _behind_its_back(qtbot, studio, Slot.run(5), PROGRAM)
    tabs = studio.documents.count()
    studio.slot_actions.read_action.trigger()
    dialog = studio.slot_actions.read_dialog
    dialog.slot.setCurrentIndex(5)
    dialog.read_button.click()
    qtbot.waitUntil(lambda: studio.documents.count() == tabs + 1, timeout=10_000)
    document = studio.documents.current_document()
    assert document.title == "T_5 (controller)"
    assert document.slot == "T_5"
    assert document.editor.text() == PROGRAM
    assert not dialog.isVisible()


def test_the_slot_manager_marks_a_slot_changed_behind_its_back_as_drifted(qtbot, studio, tmp_path) -> None:
    connect_sim(qtbot, studio, tmp_path)
    _upload_current(qtbot, studio, Slot.run(4), PROGRAM)
    _upload_current(qtbot, studio, Slot.run(9), PROGRAM)
    _behind_its_back(qtbot, studio, Slot.run(4), "G06 T=1 // changed on the shop floor\n")
    manager = studio.slot_actions.manager
    manager.read_all_button.click()
    qtbot.waitUntil(lambda: not manager.follower.running, timeout=120_000)
    assert manager.cell(Slot.run(4), manager.STATE) == "Drifted"
    assert "changed since" in manager.table.item(manager.row_of(Slot.run(4)), manager.STATE).toolTip()
    assert manager.cell(Slot.run(9), manager.STATE) == "As read"  # what this PC wrote, still there
    assert manager.cell(Slot.run(8), manager.STATE) == "Empty"
    assert manager.cell(Slot.parameters(), manager.STATE) == "As read"
    assert manager.status.text().endswith("1 drifted.")
    assert studio.context.session.mode is not Mode.FILE


def test_backup_then_restore_through_the_dialogs(qtbot, studio, tmp_path) -> None:
    connect_sim(qtbot, studio, tmp_path)
    original = "G06 T=300 // 原来\n"
    _behind_its_back(qtbot, studio, Slot.run(1), original)
    _behind_its_back(qtbot, studio, Slot.homing(), "G06 T=10\n")
    backup = studio.slot_actions.back_up()
    assert backup.folder.text() == str(tmp_path / "data" / "backups")
    backup.start_button.click()
    qtbot.waitUntil(lambda: backup.last_backup is not None, timeout=120_000)
    made = backup.last_backup
    assert (made.folder / "manifest.json").exists()
    assert {e.slot for e in made.stored} == {Slot.parameters(), Slot.homing(), Slot.run(1)}
    assert str(made.folder) in backup.status.text() and "3 slots holding a file" in backup.status.text()
    backup.close_button.click()

    _behind_its_back(qtbot, studio, Slot.run(1), "G06 T=1 // overwritten\n")
    restore = studio.slot_actions.restore()
    restore.folder.setText(str(made.folder))
    restore.load_button.click()
    qtbot.waitUntil(lambda: len(restore.plan) == 3, timeout=30_000)
    assert restore.ticked() == [Slot.run(1)]  # only the changed one is ticked
    assert restore.item_of(Slot.homing()).text().endswith("unchanged")
    restore.slots.setCurrentRow([item.slot for item in restore.plan].index(Slot.run(1)))
    assert "+G06 T=300 // 原来" in restore.diff.lines and "-G06 T=1 // overwritten" in restore.diff.lines
    restore.restore_button.click()
    qtbot.waitUntil(lambda: not restore.follower.running, timeout=30_000)
    assert restore.status.text() == "Restored and verified: T_1."
    assert _controller(studio).slot("T_1").body == original.replace("\n", "\r\n").encode("gbk")
    assert restore.item_of(Slot.run(1)).text().endswith("(restored)")


def test_the_backup_verdict_is_shown_whole_with_a_long_folder(qtbot, studio) -> None:
    dialog = studio.slot_actions.back_up()
    folder = "C:\\Users\\Technician\\AppData\\Local\\RobotAnno Studio\\backups\\backup-20261218-044120"
    dialog.status.setText(f"Backup written to {folder}: 3 slots holding a file, in 26 s.")
    qtbot.waitUntil(lambda: dialog.status.height() >= dialog.status.heightForWidth(dialog.status.width()))
    qtbot.wait(50)  # a relayout still to come would be seen here
    assert dialog.status.height() >= dialog.status.heightForWidth(dialog.status.width())
    dialog.close_button.click()
