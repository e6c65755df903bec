"""The position readout against the simulated controller: joints in degrees and pulses, the TCP by forward
kinematics, and the check of the controller's own Cartesian position against our model."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace

import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio
from PySide6.QtCore import Qt

from app.device.messages import Mode, TeachForm
from app.ui.position_panel import PositionPanel

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _panel(qtbot, studio: MotionStudio) -> PositionPanel:
    panel = PositionPanel(studio.context)
    qtbot.addWidget(panel)
    panel.show()
    enter_debug_mode(studio)
    qtbot.waitUntil(panel.read_button.isEnabled, timeout=5000)
    return panel


def _read(qtbot, panel: PositionPanel, joint: int, text: str) -> None:
    qtbot.mouseClick(panel.read_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: panel.degrees[joint - 1].text() == text, timeout=5000)


def test_positions_are_read_only_in_debug_mode_as_the_teach_button(qtbot, studio) -> None:
    panel = PositionPanel(studio.context)
    qtbot.addWidget(panel)
    qtbot.waitUntil(lambda: studio.session.mode is Mode.IDLE, timeout=5000)
    assert not panel.read_button.isEnabled() and not panel.teach_button.isEnabled()
    enter_debug_mode(studio)
    qtbot.waitUntil(lambda: panel.read_button.isEnabled() and panel.teach_button.isEnabled(), timeout=5000)
    assert studio.session.set_mode(Mode.IDLE).result(5) is Mode.IDLE
    qtbot.waitUntil(lambda: not panel.read_button.isEnabled(), timeout=5000)
    assert not panel.teach_button.isEnabled()


def test_joints_and_the_tool_pose_are_shown(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    assert panel.degrees[0].text() == "—"
    _read(qtbot, panel, 3, "-90.000")
    params = studio.context.robot.parameters
    assert [label.text() for label in panel.degrees] == [
        f"{a:.3f}" for a in studio.controller.joints_deg
    ]
    assert panel.pulses[2].text() == str(params.degrees_to_pulses(3, -90.0))
    # protocol.md section 8: the power-on pose puts the TCP at X 368, Y 0, Z 438.5, tool down (B 180)
    shown = {name: label.text() for name, label in panel.cartesian.items()}
    assert shown == {"X": "368.000", "Y": "0.000", "Z": "438.500", "A": "0.000", "B": "180.000", "C": "0.000"}

    studio.session.move_joints({1: 30.0})
    qtbot.waitUntil(lambda: "G00 J1=30.000" in studio.traffic.lines(), timeout=3000)
    studio.advance_until_at_rest()
    _read(qtbot, panel, 1, "30.000")
    reported = studio.session.positions.degrees(params)  # whole pulses: 30° is 26666.67 of J1's
    pose = studio.context.robot.kinematics.fk(reported)
    assert panel.cartesian["Y"].text() == f"{pose.y:.3f}"
    assert float(panel.cartesian["Y"].text()) > 100


def _cartesian_teach(qtbot, studio: MotionStudio, panel: PositionPanel) -> None:
    taught = studio.session.teach().result(5)
    assert taught.form is TeachForm.CARTESIAN
    qtbot.waitUntil(lambda: "mm" in panel.model_check.text(), timeout=5000)


def test_the_controllers_cartesian_position_is_checked_against_our_model(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _read(qtbot, panel, 3, "-90.000")
    studio.session.send_line("G07 GCM=1")  # teach output in Cartesian form
    _cartesian_teach(qtbot, studio, panel)
    assert not panel.model_mismatch
    assert "matches" in panel.model_check.text()

    # Our model now differs from the controller's by 2 mm of upper arm: the arm would be misplaced.
    params = studio.context.robot.parameters
    studio.context.robot.set_parameters(replace(params, dh=replace(params.dh, h2=params.dh.h2 + 2.0)))
    panel.model_check.clear()
    _cartesian_teach(qtbot, studio, panel)
    assert panel.model_mismatch
    assert "2.000 mm" in panel.model_check.text()
    assert "section 9" in panel.model_check.text()
