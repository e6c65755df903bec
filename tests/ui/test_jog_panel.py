"""The jog dock against the simulated controller: hold and step jogs, safety stops, host-enforced limits."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio, studio_settings
from PySide6.QtCore import QEvent, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication, QLineEdit, QVBoxLayout, QWidget

from app.device.messages import Mode
from app.device.position_polling import STILL_S
from app.device.session import SessionOptions
from app.device.simulator.clock import ManualClock
from app.robot.kinematics.base import CartesianAxis
from app.ui import settings as keys
from app.ui.hold_jog import HoldState
from app.ui.jog_panel import JogPanel
from app.widgets.jog_pad import JogKey, JogMode

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

J1_PLUS = JogKey(1, +1)
J2_PLUS = JogKey(2, +1)


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _panel(qtbot, studio: MotionStudio, mode: JogMode = JogMode.HOLD, debug: bool = True) -> JogPanel:
    """A jog panel in a window of its own, beside a line edit that can take the focus."""
    window = QWidget()
    qtbot.addWidget(window)
    studio.windows.append(window)
    panel = JogPanel(studio.context, window)
    window.other = QLineEdit(window)
    layout = QVBoxLayout(window)
    layout.addWidget(panel)
    layout.addWidget(window.other)
    window.show()
    qtbot.waitExposed(window)
    panel.pad.set_jog_mode(mode)
    if debug:
        enter_debug_mode(studio)
        qtbot.waitUntil(lambda: panel.pad.button(J1_PLUS).isEnabled(), timeout=5000)
        qtbot.waitUntil(lambda: studio.session.positions.complete, timeout=5000)
    return panel


def _activate(qtbot, panel: JogPanel) -> None:
    window = panel.window()
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)


def _press_hold(qtbot, studio: MotionStudio, panel: JogPanel, key: JogKey = J1_PLUS) -> None:
    qtbot.mousePress(panel.pad.button(key), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: studio.traffic.count(key.wire_name) == 1, timeout=3000)
    assert panel.hold.state is HoldState.HOLDING


def _wait_position(qtbot, studio: MotionStudio, joint: int, angle: float) -> None:
    params = studio.context.robot.parameters

    def reported() -> bool:
        degrees = studio.session.positions.degrees(params)[joint - 1]
        return degrees is not None and abs(degrees - angle) < 1e-3

    qtbot.waitUntil(reported, timeout=5000)


def _move_to(qtbot, studio: MotionStudio, joint: int, angle: float) -> None:
    studio.session.move_joints({joint: angle})
    qtbot.waitUntil(lambda: f"G00 J{joint}={angle:.3f}" in studio.traffic.lines(), timeout=3000)
    studio.advance_until_at_rest()
    _wait_position(qtbot, studio, joint, angle)


def _settle(qtbot, studio: MotionStudio) -> tuple[float, ...]:
    """Joints once the arm has braked to a stop and a further second changed nothing."""
    studio.advance(1.5)
    stopped = studio.controller.joints_deg
    studio.advance(1.0)
    assert studio.controller.joints_deg == stopped
    return stopped


def test_hold_moves_exactly_that_joint_and_release_stops_it(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    before = studio.controller.joints_deg
    _press_hold(qtbot, studio, panel)
    studio.advance(0.5)
    moving = studio.controller.joints_deg
    assert moving[0] > before[0] + 1.0
    assert moving[1:] == before[1:]
    qtbot.mouseRelease(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    stopped = _settle(qtbot, studio)
    assert stopped[0] > moving[0]
    assert stopped[1:] == before[1:]
    assert studio.traffic.count("J1+") == 1
    assert panel.hold.state is HoldState.IDLE


def test_time_let_pass_after_a_release_waits_for_its_stop_to_arrive(qtbot, studio) -> None:
    # The link records a line just before it writes it, and the write needs the controller's lock. Held
    # here as a running `advance` holds it, the `J10` is seen as sent but cannot arrive: if time passed
    # now, J1 would jog on for all of it (the flaky settle of the hold tests). It brakes where released.
    panel = _panel(qtbot, studio)
    _press_hold(qtbot, studio, panel)
    studio.advance(0.5)
    released = studio.controller.joints_deg
    with studio.controller.lock:
        qtbot.mouseRelease(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
        studio.advance(1.5)
    stopped = _settle(qtbot, studio)
    params = studio.controller.parameters
    braking_deg = params.pulses_to_degrees(1, params.ve**2 / (2.0 * params.de))  # from VE at most
    assert released[0] < stopped[0] <= released[0] + braking_deg


def test_cartesian_hold_sends_the_jog_and_stop_all_on_release(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    panel.pad.tabs.setCurrentIndex(1)
    key = JogKey(CartesianAxis.X, +1)
    _press_hold(qtbot, studio, panel, key)
    studio.advance(0.3)
    qtbot.mouseRelease(panel.pad.button(key), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: studio.traffic.count("0") == 1, timeout=3000)
    _settle(qtbot, studio)


def test_focus_loss_during_a_hold_stops_it(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _activate(qtbot, panel)
    _press_hold(qtbot, studio, panel)
    studio.advance(0.2)
    panel.window().other.setFocus()
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    assert panel.hold.state is HoldState.IDLE
    _settle(qtbot, studio)


def test_window_deactivation_during_a_hold_stops_it(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _press_hold(qtbot, studio, panel)
    QApplication.sendEvent(panel.window(), QEvent(QEvent.Type.WindowDeactivate))
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    assert panel.hold.state is HoldState.IDLE


def test_exit_during_a_hold_sends_the_stop(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _press_hold(qtbot, studio, panel)
    studio.advance(0.2)
    panel.stop_all_motion()
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    _settle(qtbot, studio)


def test_disconnect_during_a_hold_sends_the_stop_first(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _press_hold(qtbot, studio, panel)
    studio.advance(0.2)
    panel.stop_all_motion()  # what the main window does before it disconnects
    studio.session.disconnect()  # the urgent stop still leaves before the port closes
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    _settle(qtbot, studio)
    qtbot.waitUntil(lambda: not panel.pad.button(J1_PLUS).isEnabled(), timeout=3000)


def test_the_maximum_hold_time_stops_the_jog(qtbot, studio, tmp_path) -> None:
    studio.context.settings.set(keys.MAX_HOLD_S, 0.2)
    panel = _panel(qtbot, studio)
    _press_hold(qtbot, studio, panel)
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    assert "0.2 s" in panel.pad.message.text()
    qtbot.mouseRelease(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
    studio.round_trip()
    assert studio.traffic.count("J10") == 1  # the release after the stop sends nothing more


def _key(panel: JogPanel, kind: QEvent.Type, key: Qt.Key, text: str, repeat: bool = False) -> None:
    QApplication.sendEvent(panel.pad, QKeyEvent(kind, key, Qt.KeyboardModifier.NoModifier, text, repeat))


def test_keyboard_hold_ignores_auto_repeat_and_a_second_key_stops(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _key(panel, QEvent.Type.KeyPress, Qt.Key.Key_Q, "q")
    studio.round_trip()
    assert studio.traffic.count("J1+") == 0, "keyboard jogging is off until enabled"
    panel.pad.keyboard.setChecked(True)
    assert "(Q)" in panel.pad.button(J1_PLUS).text()
    _key(panel, QEvent.Type.KeyPress, Qt.Key.Key_Q, "q")
    qtbot.waitUntil(lambda: studio.traffic.count("J1+") == 1, timeout=3000)
    for _ in range(5):
        _key(panel, QEvent.Type.KeyRelease, Qt.Key.Key_Q, "q", repeat=True)
        _key(panel, QEvent.Type.KeyPress, Qt.Key.Key_Q, "q", repeat=True)
    _key(panel, QEvent.Type.KeyPress, Qt.Key.Key_W, "w")  # J2+ while J1+ is held
    qtbot.waitUntil(lambda: studio.traffic.count("J10") == 1, timeout=3000)
    assert studio.traffic.count("J1+") == 1
    assert studio.traffic.count("J2+") == 0
    assert "second" in panel.pad.message.text()


def test_step_jog_moves_the_joint_by_the_step(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, JogMode.STEP)
    panel.pad.set_step(5.0)
    before = studio.controller.joints_deg
    qtbot.mouseClick(panel.pad.button(J2_PLUS), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: "G00 J2'5.000" in studio.traffic.lines(), timeout=3000)
    studio.advance_until_at_rest()
    after = studio.controller.joints_deg
    assert after[1] == pytest.approx(before[1] + 5.0, abs=1e-3)
    assert [a for i, a in enumerate(after) if i != 1] == [b for i, b in enumerate(before) if i != 1]


def test_cartesian_step_moves_the_tool_by_the_step(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, JogMode.STEP)
    panel.pad.tabs.setCurrentIndex(1)
    panel.pad.set_step(10.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    qtbot.mouseClick(panel.pad.button(JogKey(CartesianAxis.Z, -1)), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: any(line.startswith("G21 X=") for line in studio.traffic.lines()), timeout=3000)
    studio.advance_until_at_rest()
    after = kinematics.fk(studio.controller.joints_deg)
    assert after.z == pytest.approx(before.z - 10.0, abs=0.01)
    assert (after.x, after.y) == pytest.approx((before.x, before.y), abs=0.01)
    assert (after.a, after.b, after.c) == pytest.approx((before.a, before.b, before.c), abs=0.01)


def test_steps_beyond_the_host_enforced_limit_are_refused(qtbot, studio) -> None:
    assert studio.context.robot.guard.active  # the vendor's file has _sIRQ=1: the host enforces the limits
    panel = _panel(qtbot, studio, JogMode.STEP)
    _move_to(qtbot, studio, 1, 174.5)
    qtbot.mouseClick(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
    assert "soft limit" in panel.pad.message.text()
    assert "175" in panel.pad.message.text()
    studio.round_trip()
    assert not any(line.startswith("G00 J1'") for line in studio.traffic.lines())
    qtbot.mouseClick(panel.pad.button(JogKey(1, -1)), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: "G00 J1'-1.000" in studio.traffic.lines(), timeout=3000)


def test_hold_at_the_limit_is_refused(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _move_to(qtbot, studio, 1, 175.0)
    qtbot.mousePress(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
    assert panel.hold.state is HoldState.IDLE
    assert "soft limit" in panel.pad.message.text()
    qtbot.mouseRelease(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)
    studio.round_trip()
    assert studio.traffic.count("J1+") == 0


def test_a_hold_is_stopped_before_the_host_enforced_limit(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _move_to(qtbot, studio, 1, 170.0)
    _press_hold(qtbot, studio, panel)
    session = studio.session
    for _ in range(100):
        if studio.traffic.count("J10"):
            break
        studio.advance(0.05)
        seen = session.positions.time
        qtbot.waitUntil(lambda seen=seen: session.positions.time > seen, timeout=3000)
    assert studio.traffic.count("J10") == 1
    assert "soft limit" in panel.pad.message.text()
    stopped = _settle(qtbot, studio)
    assert 172.0 < stopped[0] <= 175.0


def test_swing_asks_first_and_is_refused_beyond_a_limit(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, JogMode.STEP)
    asked: list[tuple[int, bool]] = []
    answer = [False]

    def confirm(joint: int, positive: bool) -> bool:
        asked.append((joint, positive))
        return answer[0]

    panel.confirm_swing = confirm
    panel.pad.swing_button(2, True).click()
    answer[0] = True
    panel.pad.swing_button(3, True).click()  # J3 between 0° and +90°: its limit is +30°
    assert "soft limit" in panel.pad.message.text()
    panel.pad.swing_button(2, False).click()
    qtbot.waitUntil(lambda: studio.traffic.count("J2<") == 1, timeout=3000)
    assert asked == [(2, True), (3, True), (2, False)]
    assert studio.traffic.count("J2>") == 0 and studio.traffic.count("J3>") == 0
    qtbot.mouseClick(panel.pad.button(J1_PLUS), Qt.MouseButton.LeftButton)  # no other jog while it swings
    assert "Stop" in panel.pad.message.text()
    panel.stop_all_motion()
    qtbot.waitUntil(lambda: studio.traffic.count("0") == 1, timeout=3000)
    assert not any(line.startswith("G00") for line in studio.traffic.lines())


def test_outside_debug_mode_the_pad_offers_the_switch(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, debug=False)
    qtbot.waitUntil(lambda: studio.session.mode is Mode.IDLE, timeout=5000)
    qtbot.waitUntil(lambda: panel.pad.debug_hint.isVisible(), timeout=3000)
    assert not panel.pad.button(J1_PLUS).isEnabled()
    assert panel.pad.debug_button.isEnabled()
    qtbot.mouseClick(panel.pad.debug_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: studio.controller.mode is Mode.DEBUG, timeout=5000)
    qtbot.waitUntil(lambda: panel.pad.button(J1_PLUS).isEnabled(), timeout=5000)
    assert not panel.pad.debug_hint.isVisible()


def test_settings_keep_the_jog_mode_step_and_keyboard(qtbot, tmp_path) -> None:
    settings = studio_settings(tmp_path)
    bench = open_studio(tmp_path, settings)
    try:
        panel = _panel(qtbot, bench, JogMode.HOLD, debug=False)
        panel.pad.set_step(10.0)
        panel.pad.keyboard.setChecked(True)
        again = JogPanel(bench.context)
        qtbot.addWidget(again)
        assert again.pad.jog_mode is JogMode.HOLD
        assert math.isclose(again.pad.step, 10.0)
        assert again.pad.keyboard_enabled
    finally:
        bench.close()


def test_the_pads_positions_are_polled_until_the_arm_stands_still_not_for_ever(qtbot, tmp_path) -> None:
    clock = ManualClock()  # the session's: when the positions have stood still
    bench = open_studio(tmp_path, options=SessionOptions(clock=clock.now))
    try:
        _panel(qtbot, bench)  # in debug mode: it asked for the positions it guards jogs with, and has them
        session = bench.session
        assert session.positions.complete
        clock.advance(0.9 * STILL_S)
        assert session.polling_positions
        clock.advance(0.2 * STILL_S)
        assert not session.polling_positions  # a second of stillness
    finally:
        bench.close()


def test_the_stop_before_a_limit_looks_one_of_the_sessions_poll_periods_ahead(qtbot, tmp_path) -> None:
    bench = open_studio(tmp_path, options=SessionOptions(position_hz=2.0))  # a position every 0.5 s
    try:
        panel = _panel(qtbot, bench)
        params = bench.context.robot.parameters
        guard = bench.context.robot.guard
        # From 171° a hold must stop at once where the next position is half a second away, not at 10 Hz.
        assert guard.must_stop(1, +1, 171.0, params.ve, params.de, lookahead_s=0.5)
        assert not guard.must_stop(1, +1, 171.5, params.ve, params.de, lookahead_s=0.1)
        _move_to(qtbot, bench, 1, 171.0)
        _press_hold(qtbot, bench, panel)
        session = bench.session
        bench.advance(0.05)
        seen = session.positions.time
        qtbot.waitUntil(lambda: session.positions.time > seen, timeout=5000)
        qtbot.waitUntil(lambda: bench.traffic.count("J10") == 1, timeout=3000)
        assert "soft limit" in panel.pad.message.text()
        assert _settle(qtbot, bench)[0] < 172.0
    finally:
        bench.close()
