"""Uploading an editor's program from the GUI against sim://: verified by read-back, refused with errors
(and the override), cancelled mid-body with the slot kept, a diff where the controller holds other bytes."""

from __future__ import annotations

import pytest
from PySide6.QtWidgets import QMessageBox
from studio_fixtures import connect_sim

from app.device.file_transfer import upload
from app.device.messages import Mode
from app.device.protocol import Slot
from app.editor.program_editor import ProgramEditor
from app.ui.main_window import MainWindow
from app.ui.upload_dialog import UploadDialog, Uploaded

CLEAN = "G06 T=500 // 等待\nG06 T=200\n"
WITH_ERROR = "G06 T=500\nG08 AJMP NOWHERE\n"  # a jump to a label the file lacks


def _controller(window: MainWindow):
    link = window.context.session.link
    assert link is not None
    return link.port.controller


def _dialog(
    qtbot, window: MainWindow, text: str, slot: Slot | None = None, name: str = "demo"
) -> UploadDialog:
    editor = ProgramEditor(window, debounce_ms=20)
    editor.set_text(text)
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=5000)
    dialog = UploadDialog(window.context, editor, slot, name, window)
    dialog.open()
    return dialog


def _finished(dialog: UploadDialog) -> bool:
    return not dialog.follower.running and dialog.close_button.isEnabled()


@pytest.mark.parametrize("slot", [Slot.run(5), Slot.homing()], ids=["program", "oq"])
def test_an_upload_from_the_gui_is_read_back_and_verified(qtbot, window, tmp_path, slot) -> None:
    connect_sim(qtbot, window, tmp_path)
    dialog = _dialog(qtbot, window, CLEAN, slot, "pick")
    body = CLEAN.replace("\n", "\r\n").encode("gbk")
    assert dialog.header.text() == f"WR={slot.wire_name}, pick, {len(body)} bytes (GBK)"
    assert dialog.problems.text() == "The checker reports no errors."
    assert not dialog.override.isVisible()
    with qtbot.waitSignal(dialog.uploaded, timeout=10_000) as done:
        dialog.start_button.click()
        assert not dialog.close_button.isEnabled()  # no closing while it runs; Cancel stops it
    assert done.args == [Uploaded(slot, "pick", body)]
    assert _controller(window).slot(slot).body == body
    assert _controller(window).slot(slot).name == b"pick"
    assert dialog.status.text() == (
        f"Uploaded and verified: {slot.wire_name} holds “pick”, {len(body)} bytes, the same as sent."
    )
    assert dialog.progress.value() == 1000
    assert dialog.diff.isHidden()


def test_upload_is_refused_while_the_checker_reports_errors_unless_overridden(
    qtbot, window, tmp_path
) -> None:
    connect_sim(qtbot, window, tmp_path)
    dialog = _dialog(qtbot, window, WITH_ERROR, Slot.run(7))
    assert dialog.problems.text() == "Errors the checker reports in this program: 1."
    assert not dialog.start_button.isEnabled()
    assert "Fix them" in dialog.start_button.toolTip()
    assert dialog.override.isVisible()
    dialog.start_button.click()
    assert dialog.confirmation is None and not dialog.follower.running

    dialog.override.setChecked(True)
    assert dialog.start_button.isEnabled()
    dialog.start_button.click()
    box = dialog.confirmation
    assert box is not None and "in this program: 1." in box.text()
    box.button(QMessageBox.StandardButton.No).click()  # asked, and declined: nothing is sent
    qtbot.waitUntil(lambda: dialog.confirmation is None)
    assert not dialog.follower.running and _controller(window).slot("T_7") is None

    dialog.start_button.click()
    with qtbot.waitSignal(dialog.uploaded, timeout=10_000):
        dialog.confirmation.button(QMessageBox.StandardButton.Yes).click()
    assert _controller(window).slot("T_7").body == WITH_ERROR.replace("\n", "\r\n").encode()


def test_fixing_the_error_lifts_the_refusal(qtbot, window, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    dialog = _dialog(qtbot, window, WITH_ERROR, Slot.run(7))
    assert not dialog.start_button.isEnabled()
    dialog._editor.set_text(CLEAN)
    qtbot.waitUntil(dialog.start_button.isEnabled, timeout=5000)
    assert dialog.problems.text() == "The checker reports no errors."


def test_cancel_in_mid_upload_leaves_the_slot_as_it_was_and_says_so(qtbot, window, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path, "&clock=manual&line_rate=1")
    controller = _controller(window)
    old = "G06 T=1 // old\n"
    assert upload(window.context.session, Slot.run(3), "old", old).result(10).verified
    qtbot.waitUntil(lambda: window.context.session.mode is Mode.IDLE)
    long_text = "G06 T=100 // a line of the long program\n" * 500  # about 20 kB: 1.8 s at the line rate
    dialog = _dialog(qtbot, window, long_text, Slot.run(3), "new")
    received = controller.bytes_received
    dialog.start_button.click()
    qtbot.waitUntil(lambda: controller.bytes_received - received > 4000, timeout=10_000)  # a part is there
    assert dialog.rate.text().endswith("s left")
    dialog.cancel_button.click()
    assert "keeps what it held" in dialog.status.text()

    def dropped() -> bool:  # the controller's 2 s timeout, on its manual clock
        controller.advance(0.5)
        return _finished(dialog)

    qtbot.waitUntil(dropped, timeout=15_000)
    assert dialog.status.text() == "Upload cancelled: T_3 keeps what it held before."
    assert controller.slot("T_3").body == old.replace("\n", "\r\n").encode()
    assert controller.bytes_received - received < len(long_text) + 2 * 500  # the rest was never sent


def test_a_read_back_that_differs_shows_the_diff(qtbot, window, tmp_path, monkeypatch) -> None:
    connect_sim(qtbot, window, tmp_path)
    controller = _controller(window)
    receive = controller.receive
    # one byte altered on the way to the controller: it stores (and reads back) what it got
    monkeypatch.setattr(controller, "receive", lambda data: receive(data.replace(b"T=200", b"T=900")))
    dialog = _dialog(qtbot, window, CLEAN, Slot.run(2))
    dialog.start_button.click()
    qtbot.waitUntil(lambda: _finished(dialog), timeout=10_000)
    assert dialog.status.text() == (
        "The controller's copy differs from the program (verification failed: T_2 holds 30 bytes that "
        "differ from the 30 sent): the diff shows where. Upload again."
    )
    assert dialog.diff.isVisible()
    assert "-G06 T=200" in dialog.diff.lines and "+G06 T=900" in dialog.diff.lines
    assert dialog.diff.summary.text() == "2 lines differ between sent and T_2 (controller)."


def test_upload_needs_a_connection_a_slot_and_a_name(qtbot, window, tmp_path) -> None:
    dialog = _dialog(qtbot, window, CLEAN, None, "")
    assert not dialog.start_button.isEnabled()
    assert dialog.start_button.toolTip() == "Not connected: connect to a controller first."
    connect_sim(qtbot, window, tmp_path)
    qtbot.waitUntil(lambda: dialog.start_button.toolTip() == "Choose the slot to write.")
    assert "INI" not in [dialog.slot.itemText(i) for i in range(dialog.slot.count())][-1]
    assert dialog.slot.count() == 122  # T_0 … T_120 and oq
    dialog.slot.setCurrentIndex(4)
    assert dialog.start_button.toolTip().startswith("The file needs a name")
    dialog.name.setText("x")
    assert dialog.start_button.isEnabled()


def test_upload_is_refused_before_it_starts_while_a_program_runs(qtbot, window, tmp_path) -> None:
    # Entering file mode would stop the running program: the dialog says so instead of a failed job.
    connect_sim(qtbot, window, tmp_path)
    session = window.context.session
    assert upload(session, Slot.run(0), "loop", "G08 AGAIN:\nG06 T=100\nG08 AJMP AGAIN\n").result(10).verified
    session.set_mode(Mode.RUN).result(10)
    dialog = _dialog(qtbot, window, CLEAN, Slot.run(4))
    qtbot.waitUntil(lambda: session.mode is Mode.RUN, timeout=5000)
    qtbot.waitUntil(lambda: "running a program" in dialog.start_button.toolTip(), timeout=5000)
    assert not dialog.start_button.isEnabled()
    assert "running a program" in dialog.status.text()
    session.set_mode(Mode.IDLE).result(10)
    qtbot.waitUntil(dialog.start_button.isEnabled, timeout=5000)
    assert "running a program" not in dialog.status.text()


def test_ticking_the_override_takes_back_the_advice_to_tick_it(qtbot, window, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    dialog = _dialog(qtbot, window, WITH_ERROR, Slot.run(7))
    assert "tick the override" in dialog.status.text()
    dialog.override.setChecked(True)
    assert dialog.start_button.isEnabled()
    assert "tick the override" not in dialog.status.text()
