"""Commissioning a parameter file from the window to the simulated controller: the backup on disk, the
changes by key with the risky ones first, both confirmations, upload, read-back, the application and the
controller moving by the new file; a cable pulled mid-upload; restoring the previous file; comparing."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from round_trip import round_trip
from sim_state import parameter_file
from studio_fixtures import close_window, connect_sim, open_window

from app.device.backup import load_backup
from app.device.commissioning import Commissioned, ControllerFileState, parameter_backup_folder
from app.device.events import SessionState
from app.device.messages import Mode
from app.device.protocol import Slot
from app.device.simulator.controller import SimulatedController
from app.robot.params.document import ParamDocument, vendor_document
from app.ui.hold_jog import HoldState
from app.ui.main_window import MainWindow
from app.ui.parameters.commission_dialog import CommissionDialog, Phase
from app.ui.parameters.controller_io import ParameterControllerIO, newest_backup_folder
from app.ui.robot_model import ParameterOrigin
from app.ui.user_folders import DATA_FOLDER_VARIABLE, data_folder
from app.widgets.jog_pad import JogKey, JogMode

pytestmark = pytest.mark.kinematics  # the jog at the end runs on the backend in use

# J2's positive soft limit widened 90 -> 100 and J6's motor turned round: two risky changes; the soft
# limits enforced by the controller (_sIRQ 1 -> 0 turns a protection on: not risky).
NEW = {"_sLp1": 100, "_sIRQ": 0, "_dir6": 1}


@dataclass
class Bench:
    window: MainWindow
    io: ParameterControllerIO
    data: Path

    @property
    def controller(self) -> SimulatedController:
        link = self.window.context.session.link
        assert link is not None
        return link.port.controller

    def controller_ini(self) -> bytes:
        stored = self.controller.slot(Slot.parameters())
        return b"" if stored is None else stored.body


def _bench(qtbot, tmp_path: Path, monkeypatch, options: str = "&clock=manual") -> Bench:
    data = tmp_path / "data"
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(data))
    window = open_window(qtbot, tmp_path)
    connect_sim(qtbot, window, tmp_path, options)
    reader = window.parameter_reader
    io = ParameterControllerIO(
        window.context, window, lambda: reader.firmware, parameter_backup_folder(data_folder())
    )
    return Bench(window, io, data)


@pytest.fixture
def bench(qtbot, tmp_path, monkeypatch) -> Iterator[Bench]:
    made = _bench(qtbot, tmp_path, monkeypatch)
    yield made
    close_window(made.window)


def _review(
    qtbot, io: ParameterControllerIO, doc: ParamDocument, title: str = "Parameter.ini"
) -> CommissionDialog:
    io.commission(doc, title)
    dialog = io.dialog
    assert dialog is not None and dialog.isVisible() and not dialog.isModal()
    qtbot.waitUntil(lambda: dialog.phase is not Phase.READING, timeout=15_000)
    assert dialog.phase is Phase.REVIEW, dialog.status.text()
    return dialog


def _confirm_both(dialog: CommissionDialog) -> None:
    dialog.upload_button.click()
    assert dialog.phase is Phase.CONFIRMING
    for item in dialog.risk_checks:
        item.setCheckState(Qt.CheckState.Checked)
    dialog.risky_button.click()
    assert dialog.phase is Phase.WRITING


def _changed_program_limit_finding(window: MainWindow) -> bool:
    editor = window.documents.current_editor()
    assert editor is not None
    return editor.live_check.current and any(f.code == "P010" for f in editor.findings)


def test_the_full_path_backup_diff_two_confirmations_upload_verify_and_the_arm_obeys(qtbot, bench) -> None:
    window, io = bench.window, bench.io
    robot = window.context.robot
    previous = bench.controller_ini()
    assert previous == vendor_document().body_bytes() and robot.parameters.limit(2).positive == 90
    # The checker of the program tab knows the limits in use: J2 at 95° is past the vendor's 90°.
    editor = window.documents.current_editor()
    assert editor is not None
    editor.view.setPlainText("G00 J1=0 J2=95 J3=-90 J4=0 J5=-90 J6=0\n")
    qtbot.waitUntil(lambda: _changed_program_limit_finding(window), timeout=5000)
    doc = parameter_file(NEW)
    local = doc.to_bytes()
    done: list[Commissioned] = []
    io.commissioned.connect(done.append)

    dialog = _review(qtbot, io, doc)
    # Step 1: the controller's file is kept on disk, named, and its folder can be opened.
    folders = list(parameter_backup_folder(bench.data).iterdir())
    assert len(folders) == 1 and folders[0].name.startswith("backup-")
    backup = load_backup(folders[0])
    assert backup.bodies[Slot.parameters()] == previous
    assert dialog.backup_label.text() == f"Backup kept: {folders[0]}"
    opened: list[Path] = []
    dialog.show_folder = opened.append
    dialog.open_backup_button.click()
    assert opened == [folders[0]]

    # Step 2: the changes by key, the risky ones first and marked with their consequence.
    rows = dialog.table.row_texts()
    assert [row[0] for row in rows] == ["_dir6", "_sLp1", "_sIRQ"]
    assert rows[0][1:3] == ("-1", "1") and rows[1][1:3] == ("90", "100") and rows[2][1:3] == ("1", "0")
    assert rows[0][3] and rows[1][3] and not rows[2][3]
    assert dialog.table.risky_rows() == [0, 1]
    assert "risky (marked, listed first): 2" in dialog.status.text()

    # Step 3: the first confirmation asks the second, which needs every risky change ticked.
    assert dialog.upload_button.isVisible() and dialog.upload_button.isEnabled()
    dialog.upload_button.click()
    assert dialog.phase is Phase.CONFIRMING
    # A box to tick per risky change, naming it and its consequence.
    assert [item.text() for item in dialog.risk_checks] == [rows[0][3], rows[1][3]]
    assert dialog.risk_checks[1].text().startswith("_sLp1 90 → 100: J2 may travel further")
    assert dialog.risky_button.isVisible() and not dialog.risky_button.isEnabled()
    dialog.risky_button.click()
    dialog.upload_risky()
    dialog.risk_checks[0].setCheckState(Qt.CheckState.Checked)
    assert not dialog.risky_button.isEnabled()
    dialog.upload_risky()
    assert dialog.phase is Phase.CONFIRMING
    round_trip(window.context.session)
    assert bench.controller_ini() == previous  # nothing was sent without the second confirmation
    dialog.risk_checks[1].setCheckState(Qt.CheckState.Checked)
    assert dialog.risky_button.isEnabled()
    dialog.risky_button.click()

    # Step 4: upload and read-back, then the application uses the file.
    assert dialog.phase is Phase.WRITING
    dialog.reject()  # Esc (or Close) does not end the dialog while it writes
    assert dialog.isVisible()
    qtbot.waitUntil(lambda: dialog.phase is not Phase.WRITING, timeout=15_000)
    length = len(doc.body_bytes())
    assert dialog.status.text() == (
        f"Verified: the controller holds the new file ({length} bytes, read back identical)."
    )
    assert bench.controller_ini() == doc.body_bytes()
    assert len(done) == 1 and done[0] is dialog.result
    assert robot.source.origin is ParameterOrigin.CONTROLLER
    assert robot.document is not None and robot.document.body_bytes() == doc.body_bytes()
    assert robot.parameters.limit(2).positive == 100 and robot.parameters.directions[5] == 1
    assert robot.guard.controller_enforces and not robot.guard.active
    assert window.context.session.parameters is robot.parameters
    assert doc.to_bytes() == local  # the tab's document is as it was
    qtbot.waitUntil(lambda: not _changed_program_limit_finding(window) and editor.live_check.current,
                    timeout=5000)  # fmt: skip
    assert dialog.close_button.isEnabled()
    dialog.close_button.click()
    assert not dialog.isVisible()

    # The controller enforces the new limit: a held jog of J2 past it stops at 100°, not at 90°.
    session = window.context.session
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    controller = bench.controller
    session.move_joints({2: 95.0})
    round_trip(session)
    _advance_until_at_rest(controller)
    assert controller.joints_deg[1] == pytest.approx(95.0, abs=1e-3)
    pad = window.jog_panel.pad
    pad.set_jog_mode(JogMode.HOLD)
    qtbot.waitUntil(lambda: pad.button(JogKey(2, +1)).isEnabled(), timeout=5000)
    qtbot.waitUntil(lambda: session.positions.complete, timeout=5000)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    qtbot.mousePress(pad.button(JogKey(2, +1)), Qt.MouseButton.LeftButton)
    assert window.jog_panel.hold.state is HoldState.HOLDING, pad.message.text()
    round_trip(session)
    for _ in range(100):  # 5° at the jog's speed takes well under 10 s
        controller.advance(0.1)
        if controller.at_rest and controller.joints_deg[1] > 96:
            break
    qtbot.mouseRelease(pad.button(JogKey(2, +1)), Qt.MouseButton.LeftButton)
    assert 99.5 <= controller.joints_deg[1] <= 100.0 + 1e-6


def _advance_until_at_rest(controller: SimulatedController, limit_s: float = 30.0) -> None:
    waited = 0.0
    controller.advance(0.05)
    while not controller.at_rest and waited < limit_s:
        controller.advance(0.1)
        waited += 0.1
    assert controller.at_rest


def test_a_cable_pulled_mid_upload_says_what_the_controller_holds_and_retry_finishes(
    qtbot, tmp_path, monkeypatch
) -> None:
    bench = _bench(qtbot, tmp_path, monkeypatch, "&clock=manual&line_rate=1")
    try:
        window, io = bench.window, bench.io
        robot = window.context.robot
        previous = bench.controller_ini()
        # Long comments make the body take most of a second on the line: time to pull the cable within it.
        padded = parameter_file({"_sLp1": 100}).to_bytes() + b"// commissioning note\r\n" * 300
        doc = ParamDocument.from_bytes(ParamDocument.from_bytes(padded).to_bytes())
        local = doc.to_bytes()
        dialog = _review(qtbot, io, doc)
        controller = bench.controller  # the session forgets its link once the port is lost
        start = controller.bytes_received
        _confirm_both(dialog)
        qtbot.waitUntil(lambda: controller.bytes_received > start + 2000, timeout=10_000)
        assert dialog.phase is Phase.WRITING
        window.connection.reconnector._interval = 1  # a short countdown for the test
        port = window.context.session.link.port
        port.cable.unplug()
        qtbot.waitUntil(lambda: dialog.phase is not Phase.WRITING, timeout=15_000)

        assert dialog.phase is Phase.WRITE_FAILED
        assert dialog.failure_state is ControllerFileState.UNKNOWN  # nothing can be read on a pulled cable
        text = dialog.status.text()
        assert "the connection was lost" in text
        assert text.endswith(dialog.state_text(ControllerFileState.UNKNOWN))
        assert controller.slot(Slot.parameters()).body == previous  # a slot is never left half-written
        assert doc.to_bytes() == local
        assert robot.parameters.limit(2).positive == 90
        assert dialog.retry_button.isVisible() and dialog.restore_button.isVisible()
        assert not dialog.retry_button.isEnabled()
        assert dialog.retry_button.toolTip() == "Not connected: connect to a controller first."

        # The controller drops the incomplete body 2 s after its last byte (its clock is the test's).
        controller.advance(2.5)
        assert controller.slot(Slot.parameters()).body == previous
        port.cable.replug()
        qtbot.waitUntil(lambda: window.context.session.state is SessionState.ONLINE, timeout=10_000)
        # The controller was left in file mode, where 0x05 goes unanswered: the session takes it out with one
        # 0x10, and the parameter file is read again as on every connect.

        def idle() -> bool:
            controller.advance(0.05)  # the controller's time runs while the app waits
            return window.context.session.mode is Mode.IDLE

        qtbot.waitUntil(idle, timeout=10_000)
        assert controller.mode is Mode.IDLE
        qtbot.waitUntil(lambda: window.parameter_reader.confirmed, timeout=30_000)  # read twice anew
        assert window.parameter_reader.choice_dialog is None
        qtbot.waitUntil(dialog.retry_button.isEnabled, timeout=5000)
        dialog.retry_button.click()
        assert dialog.phase is Phase.WRITING
        qtbot.waitUntil(lambda: dialog.phase is not Phase.WRITING, timeout=20_000)
        assert dialog.phase is Phase.VERIFIED, dialog.status.text()
        assert bench.controller_ini() == doc.body_bytes()
        assert robot.parameters.limit(2).positive == 100
    finally:
        close_window(bench.window)


def test_restore_previous_goes_the_same_way_back_to_the_backup(qtbot, bench) -> None:
    window, io = bench.window, bench.io
    previous = bench.controller_ini()
    dialog = _review(qtbot, io, parameter_file(NEW))
    _confirm_both(dialog)
    qtbot.waitUntil(lambda: dialog.phase is Phase.VERIFIED, timeout=15_000)
    done: list[Commissioned] = []
    io.commissioned.connect(done.append)

    io.restore_previous()
    restoring = io.dialog
    assert restoring is not None and restoring is not dialog and restoring.target.restoring
    assert restoring.windowTitle() == "Restore the previous parameter file"
    qtbot.waitUntil(lambda: restoring.phase is not Phase.READING, timeout=15_000)
    assert restoring.phase is Phase.REVIEW
    assert restoring.backup_label.text().startswith("Restoring the backup of ")
    rows = restoring.table.row_texts()
    # Turning J6's motor back is a direction flip too; narrowing the limit and switching the controller's
    # soft limits off again are changes, the latter a risky one.
    assert [row[0] for row in rows] == ["_dir6", "_sIRQ", "_sLp1"]
    assert rows[0][1:3] == ("1", "-1") and rows[1][1:3] == ("0", "1") and rows[2][1:3] == ("100", "90")
    assert restoring.table.risky_rows() == [0, 1]
    _confirm_both(restoring)
    qtbot.waitUntil(lambda: restoring.phase is not Phase.WRITING, timeout=15_000)
    assert restoring.phase is Phase.VERIFIED, restoring.status.text()
    assert restoring.status.text().startswith("Verified: the controller holds the previous file again (")
    assert bench.controller_ini() == previous
    assert window.context.robot.parameters.limit(2).positive == 90
    assert len(done) == 1


def test_refusals_and_a_file_the_controller_already_holds(qtbot, bench, tmp_path) -> None:
    io = bench.io
    # Nothing to restore yet.
    io.restore_previous()
    assert io.dialog is None and io.message is not None
    assert io.message.text().startswith("There is no backup of the controller's parameter file yet in ")
    # A file with an error is refused before anything is read.
    io.commission(parameter_file({"_sLp1": -200}), "broken.ini")
    dialog = io.dialog
    assert dialog is not None and dialog.phase is Phase.REFUSED
    assert dialog.status.text().startswith("Errors in this file: ")
    assert not dialog.upload_button.isVisible() and not dialog.retry_button.isVisible()
    assert not list(parameter_backup_folder(bench.data).glob("backup-*"))
    # The controller's own file: nothing to upload.
    dialog = _review_same(qtbot, io, vendor_document())
    assert dialog.status.text() == "The controller already holds this file: there is nothing to upload."
    assert not dialog.upload_button.isVisible() and not dialog.table.isVisible()
    # Not connected: refused.
    bench.window.connection.disconnect()
    qtbot.waitUntil(lambda: not bench.window.context.session.state.is_open, timeout=5000)
    io.commission(parameter_file(NEW), "Parameter.ini")
    assert io.dialog is not None and io.dialog.phase is Phase.REFUSED
    assert io.dialog.status.text() == "Not connected: connect to a controller first."
    read: list[ParamDocument] = []
    io.read(read.append)
    assert io.read_box is not None and io.read_box.isVisible() and not read
    assert io.read_box.status.text() == "Not connected: connect to a controller first."
    assert io.read_box.close_button.isVisible() and not io.read_box.cancel_button.isVisible()


def test_the_newest_backup_is_found_by_its_time_then_its_number(tmp_path) -> None:
    assert newest_backup_folder(tmp_path / "none") is None
    for name in ("backup-20240101-120000", "backup-20240101-120000-2", "backup-20240101-120000-10",
                 "backup-20231231-235959-99", "backup-later", "notes"):  # fmt: skip
        (tmp_path / name).mkdir()
    assert newest_backup_folder(tmp_path) == tmp_path / "backup-20240101-120000-10"


def _review_same(qtbot, io: ParameterControllerIO, doc: ParamDocument) -> CommissionDialog:
    io.commission(doc, "Parameter.ini")
    dialog = io.dialog
    assert dialog is not None
    qtbot.waitUntil(lambda: dialog.phase is not Phase.READING, timeout=15_000)
    assert dialog.phase is Phase.SAME, dialog.status.text()
    return dialog


def test_compare_with_a_file_and_with_the_controller(qtbot, bench, tmp_path) -> None:
    io = bench.io
    doc = parameter_file({"_sLp1": 100, "_h2": 261})
    other = tmp_path / "other.ini"
    parameter_file({"_h2": 250}).save(other)
    asked: list[bool] = []

    def choose() -> Path:
        asked.append(True)
        return other

    io.choose_file = choose
    io.compare_with_file(doc, "Parameter.ini")
    qtbot.waitUntil(lambda: io.compare_dialog is not None, timeout=5000)
    compare = io.compare_dialog
    assert asked == [True] and compare.isVisible() and not compare.isModal()
    rows = compare.table.row_texts()
    assert rows == [("_sLp1", "90", "100", rows[0][3]), ("_h2", "250", "261", "")]
    assert rows[0][3]  # widening the limit is risky: its consequence is named
    assert compare.table.horizontalHeaderItem(1).text() == "other.ini"
    assert compare.table.horizontalHeaderItem(2).text() == "Parameter.ini"

    io.compare_with_controller(doc, "Parameter.ini")
    assert io.read_box is not None and io.read_box.isVisible()
    qtbot.waitUntil(lambda: io.compare_dialog is not compare, timeout=10_000)
    assert not io.read_box.isVisible()
    rows = io.compare_dialog.table.row_texts()
    assert [row[:3] for row in rows] == [("_sLp1", "90", "100"), ("_h2", "260", "261")]
    assert io.compare_dialog.table.horizontalHeaderItem(1).text() == "Controller"
    # The same file as the controller's: no difference.
    io.compare_with_controller(vendor_document(), "Parameter.ini")
    previous = io.compare_dialog
    qtbot.waitUntil(lambda: io.compare_dialog is not previous, timeout=10_000)
    assert io.compare_dialog.summary.text().startswith("No difference: ")
    assert not io.compare_dialog.table.isVisible()


def test_a_backups_time_reads_as_this_pcs_local_time() -> None:
    from datetime import datetime

    from app.ui.parameters.commission_dialog import backup_time

    when = datetime(2026, 12, 18, 7, 37, 3).astimezone()
    assert backup_time(when.isoformat(timespec="seconds")) == "2026-12-18 07:37:03"
    assert backup_time("written by hand") == "written by hand"
