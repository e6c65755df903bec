"""The jog pad's Cartesian step against the simulated controller: a straight G21 line, refused where the arm
cannot follow the line."""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np
import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QVBoxLayout, QWidget

from app.robot.kinematics.base import CartesianAxis, Pose
from app.ui.jog_panel import JogPanel
from app.widgets.jog_pad import JogKey, JogMode

ON_LINE_MM = 0.5


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _panel(qtbot, studio: MotionStudio) -> JogPanel:
    window = QWidget()
    qtbot.addWidget(window)
    studio.windows.append(window)
    panel = JogPanel(studio.context, window)
    QVBoxLayout(window).addWidget(panel)
    window.show()
    qtbot.waitExposed(window)
    panel.pad.set_jog_mode(JogMode.STEP)
    panel.pad.tabs.setCurrentIndex(1)
    enter_debug_mode(studio)
    qtbot.waitUntil(lambda: panel.pad.button(JogKey(CartesianAxis.X, +1)).isEnabled(), timeout=5000)
    qtbot.waitUntil(lambda: studio.session.positions.complete, timeout=5000)
    return panel


def _set_step(panel: JogPanel, size: float) -> None:
    """A step size the pad's list may lack (the issue's 50 mm), chosen in the pad's own list."""
    combo = panel.pad.step_size
    if combo.findData(size) < 0:
        combo.addItem(f"{size:g}", size)
    combo.setCurrentIndex(combo.findData(size))
    assert panel.pad.step == size


def _stand_at(qtbot, studio: MotionStudio, joints: Sequence[float]) -> None:
    """The arm moved (G00) to `joints`, at rest, and the host's position readout showing it."""
    studio.session.move_joints(dict(enumerate(joints, start=1)))
    qtbot.waitUntil(lambda: any(line.startswith("G00 J1=") for line in studio.traffic.lines()), timeout=3000)
    studio.advance_until_at_rest()
    params = studio.context.robot.parameters

    def reported() -> bool:
        degrees = studio.session.positions.degrees(params)
        return all(d is not None and abs(d - j) < 1e-3 for d, j in zip(degrees, joints, strict=True))

    qtbot.waitUntil(reported, timeout=5000)


def _off_segment(point: np.ndarray, start: np.ndarray, end: np.ndarray) -> float:
    """Distance (mm) of `point` from the segment start–end."""
    direction = end - start
    f = float(np.clip((point - start) @ direction / (direction @ direction), 0.0, 1.0))
    return float(np.linalg.norm(point - (start + f * direction)))


def _xyz(pose: Pose) -> np.ndarray:
    return np.array([pose.x, pose.y, pose.z])


def _lines(studio: MotionStudio) -> list[str]:
    """The G21 lines sent."""
    return [line for line in studio.traffic.lines() if line.startswith("G21 ")]


def _click(qtbot, panel: JogPanel, key: JogKey) -> None:
    qtbot.mouseClick(panel.pad.button(key), Qt.MouseButton.LeftButton)


def test_a_50_mm_step_along_x_keeps_the_tcp_on_the_straight_segment(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _set_step(panel, 50.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    _click(qtbot, panel, JogKey(CartesianAxis.X, +1))
    qtbot.waitUntil(lambda: bool(_lines(studio)), timeout=3000)
    [sent] = [line for line in studio.traffic.lines() if line.startswith("G2") or line.startswith("G00")]
    assert sent == (
        f"G21 X={before.x + 50:.3f} Y={before.y:.3f} Z={before.z:.3f} "
        f"A={before.a:.3f} B={before.b:.3f} C={before.c:.3f} D=0.000"
    )
    assert "straight" in panel.pad.message.text()
    start, end = _xyz(before), _xyz(before) + np.array([50.0, 0.0, 0.0])
    samples = []
    studio.advance(0.01)
    while not studio.controller.at_rest:
        samples.append(_xyz(kinematics.fk(studio.controller.joints_deg)))
        studio.advance(0.01)
    samples.append(_xyz(kinematics.fk(studio.controller.joints_deg)))
    assert len(samples) > 20  # the line was watched on its way, not only at its ends
    worst = max(_off_segment(point, start, end) for point in samples)
    assert worst <= ON_LINE_MM
    assert samples[-1] == pytest.approx(end, abs=0.01)
    after = kinematics.fk(studio.controller.joints_deg)
    assert (after.a, after.b, after.c) == pytest.approx((before.a, before.b, before.c), abs=0.01)


def test_a_step_clicked_while_one_is_under_way_starts_where_that_one_ends(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _set_step(panel, 10.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    _click(qtbot, panel, JogKey(CartesianAxis.X, +1))
    _click(qtbot, panel, JogKey(CartesianAxis.X, +1))
    qtbot.waitUntil(lambda: len(_lines(studio)) == 2, timeout=3000)
    second = _lines(studio)[1]
    assert second.startswith(f"G21 X={before.x + 20:.3f} Y={before.y:.3f} Z={before.z:.3f} ")
    studio.advance_until_at_rest()
    assert _xyz(kinematics.fk(studio.controller.joints_deg)) == pytest.approx(
        _xyz(before) + np.array([20.0, 0.0, 0.0]), abs=0.01
    )


def test_a_step_whose_line_leaves_the_reach_is_refused_and_nothing_is_sent(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _stand_at(qtbot, studio, (0.0, -30.0, -5.0, 0.0, -55.0, 0.0))  # the arm nearly stretched
    _set_step(panel, 10.0)
    sent = len(studio.traffic.lines())
    _click(qtbot, panel, JogKey(CartesianAxis.X, +1))
    text = panel.pad.message.text()
    assert "TX+ step refused" in text
    assert "reach" in text
    assert "6.0 mm into the line" in text
    qtbot.wait(50)
    assert not any(line.startswith("G") for line in studio.traffic.lines()[sent:])


def test_a_step_whose_line_passes_a_joint_limit_names_the_joint(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    # forearm bent back near J3's +30° limit: going down in this posture needs J3 beyond it, while the
    # target itself is reachable in another posture of the arm
    _stand_at(qtbot, studio, (0.0, 0.0, 25.0, 0.0, -90.0, 0.0))
    _set_step(panel, 10.0)
    sent = len(studio.traffic.lines())
    _click(qtbot, panel, JogKey(CartesianAxis.Z, -1))
    text = panel.pad.message.text()
    assert "TZ- step refused" in text
    assert "J3 would pass its positive limit 30°" in text
    qtbot.wait(50)
    assert not any(line.startswith("G") for line in studio.traffic.lines()[sent:])


def test_a_turn_step_turns_the_tool_in_place(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _set_step(panel, 10.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    _click(qtbot, panel, JogKey(CartesianAxis.A, +1))
    qtbot.waitUntil(lambda: bool(_lines(studio)), timeout=3000)
    samples = []
    studio.advance(0.01)
    while not studio.controller.at_rest:
        samples.append(_xyz(kinematics.fk(studio.controller.joints_deg)))
        studio.advance(0.01)
    assert len(samples) > 5
    assert max(float(np.linalg.norm(p - _xyz(before))) for p in samples) <= ON_LINE_MM
    after = kinematics.fk(studio.controller.joints_deg)
    assert after.a == pytest.approx(before.a + 10.0, abs=0.01)
