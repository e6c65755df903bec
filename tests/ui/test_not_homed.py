"""After an emergency stop with 0x18 (the vendor's file has `_flagSoftRst=1`) positions are "not homed":
shown so, Cartesian jogs and teaching refused, joint jogs allowed; confirming the power-on pose restores
them."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QHBoxLayout, QWidget

from app.device.messages import Mode
from app.device.position_trust import PositionTrust
from app.robot.kinematics.base import CartesianAxis
from app.ui.jog_panel import JogPanel
from app.ui.position_panel import PositionPanel
from app.widgets.jog_pad import JogKey, JogMode

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

X_PLUS = JogKey(CartesianAxis.X, +1)
Z_MINUS = JogKey(CartesianAxis.Z, -1)
J2_PLUS = JogKey(2, +1)


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _panels(qtbot, studio: MotionStudio) -> tuple[JogPanel, PositionPanel]:
    window = QWidget()
    qtbot.addWidget(window)
    studio.windows.append(window)
    jog, position = JogPanel(studio.context, window), PositionPanel(studio.context, window)
    layout = QHBoxLayout(window)
    layout.addWidget(jog)
    layout.addWidget(position)
    window.show()
    qtbot.waitExposed(window)
    return jog, position


def _debug(qtbot, studio: MotionStudio, jog: JogPanel) -> None:
    enter_debug_mode(studio)
    qtbot.waitUntil(lambda: jog.pad.button(J2_PLUS).isEnabled(), timeout=5000)
    qtbot.waitUntil(lambda: studio.session.positions.complete, timeout=5000)


def _soft_reset(qtbot, studio: MotionStudio, position: PositionPanel) -> None:
    assert studio.context.robot.parameters.soft_reset_enabled
    assert not position.not_homed.isVisible() and not position.power_on_pose.isVisible()
    studio.session.emergency_stop()
    qtbot.waitUntil(lambda: studio.controller.soft_resets == 1, timeout=5000)
    qtbot.waitUntil(position.not_homed.isVisible, timeout=5000)
    assert studio.session.position_trust is PositionTrust.NOT_HOMED
    assert position.power_on_pose.isVisible()
    qtbot.waitUntil(lambda: studio.session.mode is Mode.IDLE, timeout=5000)


def _flush(qtbot, studio: MotionStudio) -> None:
    """Until a query sent now has gone out: whatever was queued before it has gone out too."""
    before = studio.traffic.count("P=VE")
    studio.session.send_line("P=VE")
    qtbot.waitUntil(lambda: studio.traffic.count("P=VE") == before + 1, timeout=3000)


def test_cartesian_jogs_and_teaching_are_refused_until_the_power_on_pose_is_confirmed(qtbot, studio) -> None:
    jog, position = _panels(qtbot, studio)
    _debug(qtbot, studio, jog)
    _soft_reset(qtbot, studio, position)
    # `P J#=` needs debug mode; the panel hears of idle through the GUI thread's event queue, a moment later.
    qtbot.waitUntil(lambda: not position.power_on_pose.isEnabled(), timeout=5000)
    _debug(qtbot, studio, jog)
    qtbot.waitUntil(position.power_on_pose.isEnabled, timeout=5000)

    jog.pad.set_jog_mode(JogMode.STEP)
    jog.pad.tabs.setCurrentIndex(1)
    sent = len(studio.traffic.lines())
    qtbot.mouseClick(jog.pad.button(Z_MINUS), Qt.MouseButton.LeftButton)
    assert "not homed" in jog.pad.message.text()
    jog.pad.set_jog_mode(JogMode.HOLD)
    qtbot.mousePress(jog.pad.button(X_PLUS), Qt.MouseButton.LeftButton)
    qtbot.mouseRelease(jog.pad.button(X_PLUS), Qt.MouseButton.LeftButton)
    assert "not homed" in jog.pad.message.text()
    teach_lines = studio.traffic.count("0")
    position.teach_button.click()
    assert "not homed" in position.teach_message.text()
    _flush(qtbot, studio)
    motion = [line for line in studio.traffic.lines()[sent:] if line.startswith(("G", "T"))]
    assert motion == [] and studio.traffic.count("0") == teach_lines

    # Joint jogs stay: they bring the arm to a known pose.
    jog.pad.set_jog_mode(JogMode.STEP)
    jog.pad.tabs.setCurrentIndex(0)
    jog.pad.set_step(5.0)
    qtbot.mouseClick(jog.pad.button(J2_PLUS), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: "G00 J2'5.000" in studio.traffic.lines(), timeout=3000)
    studio.advance_until_at_rest()

    asked: list[bool] = []
    position.confirm_power_on_pose = lambda: asked.append(True) or True
    position.power_on_pose.click()
    assert asked == [True]
    qtbot.waitUntil(lambda: not position.not_homed.isVisible(), timeout=5000)
    assert studio.session.position_trust is PositionTrust.TRUSTED
    params = studio.context.robot.parameters
    j2_zero = f"P J2={params.degrees_to_pulses(2, 0.0)}"
    qtbot.waitUntil(lambda: j2_zero in studio.traffic.lines(), timeout=3000)
    studio.advance(0.1)
    assert studio.controller.joints_deg == pytest.approx(params.power_on_angles)

    qtbot.waitUntil(lambda: studio.session.positions.degrees(params)[1] == pytest.approx(0.0), timeout=5000)
    jog.pad.tabs.setCurrentIndex(1)
    sent = len(studio.traffic.lines())
    qtbot.mouseClick(jog.pad.button(Z_MINUS), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: any(line.startswith("G") for line in studio.traffic.lines()[sent:]), timeout=3000)
    assert "not homed" not in jog.pad.message.text()
    before = studio.traffic.count("0")
    position.teach_button.click()
    qtbot.waitUntil(lambda: studio.traffic.count("0") == before + 1, timeout=3000)


def test_a_refused_confirmation_keeps_positions_not_homed(qtbot, studio) -> None:
    jog, position = _panels(qtbot, studio)
    _soft_reset(qtbot, studio, position)
    _debug(qtbot, studio, jog)
    qtbot.waitUntil(position.power_on_pose.isEnabled, timeout=5000)
    position.confirm_power_on_pose = lambda: False
    position.power_on_pose.click()
    _flush(qtbot, studio)
    assert studio.session.position_trust is PositionTrust.NOT_HOMED
    assert position.not_homed.isVisible()
    assert not any(line.startswith("P J") for line in studio.traffic.lines())
