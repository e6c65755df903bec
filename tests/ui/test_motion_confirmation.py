"""Reset, Run and Homing ask before they move the arm, by button and by shortcut; Cancel sends nothing; "don't
ask again" lasts until the link closes. Against the simulated controller."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt, QTimer
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QMessageBox
from studio_fixtures import connect_sim

from app.device.events import SessionState
from app.device.link import Direction
from app.device.messages import Mode
from app.device.position_trust import PositionTrust
from app.ui.main_window import MainWindow
from app.ui.motion_confirmation import MOVING_MODES, Answer, ConnectionMemory, motion_question

SHORTCUT_KEYS = {Mode.HOMING: Qt.Key.Key_3, Mode.RUN: Qt.Key.Key_4, Mode.RESET: Qt.Key.Key_6}
QUIET_MODES = (Mode.IDLE, Mode.FILE, Mode.DEBUG)


class Answers:
    """Stands in for the dialog: records each mode asked about and answers `answer`."""

    def __init__(self, answer: Answer) -> None:
        self.answer = answer
        self.asked: list[Mode] = []

    def __call__(self, mode: Mode) -> Answer:
        self.asked.append(mode)
        return self.answer


@pytest.fixture
def sent(window: MainWindow) -> list[bytes]:
    out: list[bytes] = []
    window.context.bridge.traffic.connect(
        lambda t: out.append(t.data) if t.direction is Direction.OUT else None
    )
    return out


def _answer(window: MainWindow, answer: Answer) -> Answers:
    answers = Answers(answer)
    window.device_panel.confirm_motion = answers
    return answers


def _request(qtbot, window: MainWindow, mode: Mode, by: str) -> None:
    if by == "button":
        window.mode_buttons.button(mode).click()
        return
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    QTest.keyClick(window, SHORTCUT_KEYS[mode], Qt.KeyboardModifier.ControlModifier)


def _settled(window: MainWindow, mode: Mode) -> bool:
    """In `mode`, and its mode change over (other modes offered again)."""
    buttons = window.mode_buttons
    return buttons.button(mode).isChecked() and any(buttons.button(m).isEnabled() for m in Mode)


def _reach(qtbot, window: MainWindow, mode: Mode) -> None:
    window.mode_buttons.button(mode).click()
    qtbot.waitUntil(lambda: _settled(window, mode), timeout=10000)


def _mode_bytes(sent: list[bytes], mode: Mode) -> int:
    """Mode bytes sent: each goes out on its own."""
    return sent.count(bytes([mode.value]))


@pytest.mark.parametrize("by", ["button", "shortcut"])
@pytest.mark.parametrize("mode", [Mode.RESET, Mode.RUN, Mode.HOMING])
def test_cancel_asks_and_sends_nothing(qtbot, window: MainWindow, tmp_path, sent, mode, by) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.CANCEL)
    start = len(sent)
    _request(qtbot, window, mode, by)
    assert answers.asked == [mode]
    assert window.mode_buttons.button(Mode.DEBUG).isEnabled()  # no mode change under way
    # Bytes go out in order: once debug mode is confirmed, a mode byte sent before it would be recorded.
    _reach(qtbot, window, Mode.DEBUG)
    assert _mode_bytes(sent[start:], Mode.DEBUG) == 1
    assert _mode_bytes(sent, mode) == 0
    assert answers.asked == [mode]


@pytest.mark.parametrize("by", ["button", "shortcut"])
@pytest.mark.parametrize("mode", [Mode.RESET, Mode.RUN, Mode.HOMING])
def test_yes_changes_the_mode(qtbot, window: MainWindow, tmp_path, sent, mode: Mode, by: str) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.YES)
    start = len(sent)
    _request(qtbot, window, mode, by)
    assert answers.asked == [mode]
    controller = window.context.session.link.port.controller
    qtbot.waitUntil(lambda: _mode_bytes(sent[start:], mode) == 1, timeout=5000)
    qtbot.waitUntil(lambda: controller.bytes_received >= len(b"".join(sent)), timeout=5000)
    assert controller.mode is mode  # the manual clock holds the reset drive short of 0°


def test_idle_file_and_debug_ask_nothing(qtbot, window: MainWindow, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.CANCEL)
    _reach(qtbot, window, Mode.DEBUG)
    _reach(qtbot, window, Mode.FILE)
    _reach(qtbot, window, Mode.IDLE)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=3000)
    QTest.keyClick(window, Qt.Key.Key_5, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(lambda: _settled(window, Mode.DEBUG), timeout=10000)
    assert answers.asked == []


def test_dont_ask_again_holds_until_a_disconnect(qtbot, window: MainWindow, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.YES_UNTIL_DISCONNECT)
    _reach(qtbot, window, Mode.RUN)
    _reach(qtbot, window, Mode.IDLE)
    _reach(qtbot, window, Mode.RUN)
    assert answers.asked == [Mode.RUN]
    _reach(qtbot, window, Mode.IDLE)
    _reach(qtbot, window, Mode.HOMING)  # the answer was about Run only
    assert answers.asked == [Mode.RUN, Mode.HOMING]
    _reach(qtbot, window, Mode.IDLE)
    window.connection.disconnect()
    qtbot.waitUntil(lambda: window.status.state.text() == "Disconnected", timeout=5000)  # the window saw it
    connect_sim(qtbot, window, tmp_path)
    _reach(qtbot, window, Mode.RUN)
    assert answers.asked == [Mode.RUN, Mode.HOMING, Mode.RUN]


def test_a_yes_given_while_the_link_closed_sends_nothing(qtbot, window: MainWindow, tmp_path, sent) -> None:
    connect_sim(qtbot, window, tmp_path)
    panel = window.device_panel

    def disconnect_then_yes(mode: Mode) -> Answer:
        window.connection.disconnect()  # while the dialog is open, the link goes
        qtbot.waitUntil(lambda: window.status.state.text() == "Disconnected", timeout=5000)
        connect_sim(qtbot, window, tmp_path)
        return Answer.YES_UNTIL_DISCONNECT

    panel.confirm_motion = disconnect_then_yes
    window.mode_buttons.button(Mode.RUN).click()
    answers = _answer(window, Answer.CANCEL)
    window.mode_buttons.button(Mode.RUN).click()  # asked again: the earlier answer belonged to another link
    assert answers.asked == [Mode.RUN]
    _reach(qtbot, window, Mode.DEBUG)
    assert _mode_bytes(sent, Mode.RUN) == 0


def test_the_real_dialog_names_the_program_and_the_stop_and_cancel_sends_nothing(
    qtbot, window: MainWindow, tmp_path, sent
) -> None:
    connect_sim(qtbot, window, tmp_path)
    seen: dict[str, object] = {}

    def answer_the_dialog() -> None:
        box = QApplication.activeModalWidget()
        if not isinstance(box, QMessageBox):
            return  # not shown yet: the timer comes again
        timer.stop()
        seen.update(
            name=box.objectName(),
            text=box.text(),
            check=box.checkBox().text(),
            default=box.defaultButton() is box.button(QMessageBox.StandardButton.Cancel),
        )
        box.button(QMessageBox.StandardButton.Cancel).click()

    timer = QTimer(window)
    timer.timeout.connect(answer_the_dialog)
    timer.start(20)
    window.mode_buttons.button(Mode.RUN).click()  # returns once the dialog is answered
    timer.stop()
    assert seen["name"] == "motion_confirmation"
    assert "T_0" in seen["text"] and "EMERGENCY STOP" in seen["text"] and "Esc" in seen["text"]
    assert seen["check"] == "Don't ask again until I disconnect"
    assert seen["default"] is True
    _reach(qtbot, window, Mode.DEBUG)
    assert _mode_bytes(sent, Mode.RUN) == 0


def test_the_texts_say_what_moves() -> None:
    reset = motion_question(Mode.RESET, (12.34, -5.0, None, 0.0, 90.0, -180.0), None).text
    assert "every joint to 0°" in reset and "J1 12.3°" in reset and "J3 ?°" in reset and "J6 -180.0°" in reset
    assert "not known" in motion_question(Mode.RESET, (None,) * 6, None).text
    assert "the program in slot T_0" in motion_question(Mode.RUN, (None,) * 6, None).text
    assert "“Palletising” in slot T_0" in motion_question(Mode.RUN, (None,) * 6, "Palletising").text
    assert "homing file oq" in motion_question(Mode.HOMING, (None,) * 6, None).text
    for mode in MOVING_MODES:
        assert "EMERGENCY STOP" in motion_question(mode, (None,) * 6, None).text
    with pytest.raises(ValueError):
        motion_question(Mode.DEBUG, (None,) * 6, None)


def test_the_memory_lasts_while_the_link_is_open() -> None:
    memory = ConnectionMemory()
    assert not any(memory.needs_asking(mode) for mode in QUIET_MODES)
    memory.remember(Mode.RUN)
    assert not memory.needs_asking(Mode.RUN) and memory.needs_asking(Mode.RESET)
    memory.note_state(SessionState.NOT_RESPONDING)  # still the same connection
    assert not memory.needs_asking(Mode.RUN)
    memory.note_state(SessionState.LOST)
    assert memory.needs_asking(Mode.RUN)


def test_not_homed_warns_and_reset_names_its_missing_stop() -> None:
    run = motion_question(Mode.RUN, (None,) * 6, None, not_homed=True).text
    assert run.startswith("Warning: the positions are not homed") and "Run homing first" in run
    assert "not homed" not in motion_question(Mode.HOMING, (None,) * 6, None, not_homed=True).text
    assert "not homed" not in motion_question(Mode.RUN, (None,) * 6, None).text
    reset = motion_question(Mode.RESET, (None,) * 6, None).text
    assert "no stop of reset mode" in reset and "0x18" in reset


def test_not_homed_is_asked_every_time_whatever_was_answered(qtbot, window: MainWindow, tmp_path) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.YES_UNTIL_DISCONNECT)
    _reach(qtbot, window, Mode.RUN)
    _reach(qtbot, window, Mode.IDLE)
    window.device_panel.emergency_stop()  # the vendor's file has _flagSoftRst=1: 0x18, counters restart
    qtbot.waitUntil(lambda: window.context.session.position_trust is PositionTrust.NOT_HOMED, timeout=5000)
    qtbot.waitUntil(lambda: _settled(window, Mode.IDLE), timeout=10000)
    _reach(qtbot, window, Mode.RUN)
    assert answers.asked == [Mode.RUN, Mode.RUN]  # "don't ask again" does not cover an arm not homed


def test_the_consoles_raw_mode_bytes_ask_too(qtbot, window: MainWindow, tmp_path, sent) -> None:
    connect_sim(qtbot, window, tmp_path)
    answers = _answer(window, Answer.CANCEL)
    console = window.console
    assert not console.send_command("!RESET")
    assert not console.send_command("!0x13")
    assert "not confirmed" in console.message.text()
    assert answers.asked == [Mode.RESET, Mode.RUN]
    assert console.send_command("!DEBUG")  # moves nothing: not asked
    assert answers.asked == [Mode.RESET, Mode.RUN]
    _reach(qtbot, window, Mode.DEBUG)
    assert b"\x15" not in sent and b"\x13" not in sent
