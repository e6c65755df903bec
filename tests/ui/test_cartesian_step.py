"""The jog pad's Cartesian step against the simulated controller: a straight G21 line, refused where the arm
cannot follow the line."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import replace

import numpy as np
import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QVBoxLayout, QWidget

from app.robot.kinematics.base import CartesianAxis, Pose
from app.robot.kinematics.orientation import axis_angle, matrix_from_abc
from app.ui.jog_panel import JogPanel, cartesian_step_pose
from app.widgets.jog_pad import JogKey, JogMode

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

ON_LINE_MM = 0.5
# From `JOGGED`, a 10° B turn run as one joint move drifts the TCP 0.27 mm, an A turn 0.017 mm (a C turn is
# J6 alone either way); turned about the tool point a degree at a time, it stays within 5 µm.
TURN_IN_PLACE_MM = 0.01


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


def _turn(first: Pose, second: Pose) -> float:
    """The angle (°) between the orientations of two poses."""
    r0, r1 = matrix_from_abc(first.a, first.b, first.c), matrix_from_abc(second.a, second.b, second.c)
    return math.degrees(axis_angle(r0.T @ r1)[1])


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
    studio.round_trip()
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
    studio.round_trip()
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


JOGGED = (12.3, 8.7, -81.1, 5.4, -97.3, 3.3)  # where a few joint jogs left the arm: no round pose


@pytest.mark.parametrize("axis", [CartesianAxis.A, CartesianAxis.B, CartesianAxis.C])
def test_a_turn_step_from_a_jogged_pose_turns_the_tool_about_its_point(qtbot, studio, axis) -> None:
    panel = _panel(qtbot, studio)
    _stand_at(qtbot, studio, JOGGED)
    _set_step(panel, 10.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    _click(qtbot, panel, JogKey(axis, +1))
    qtbot.waitUntil(lambda: bool(_lines(studio)), timeout=3000)
    # the host steps from its position readout (whole pulses), a few microns from the controller's own pose
    readout = studio.session.positions.degrees(studio.context.robot.parameters)
    target = cartesian_step_pose(kinematics.fk([float(d) for d in readout if d is not None]), axis, 10.0)
    [sent] = _lines(studio)
    assert sent == (
        f"G21 X={target.x:.3f} Y={target.y:.3f} Z={target.z:.3f} "
        f"A={target.a:.3f} B={target.b:.3f} C={target.c:.3f} D=0.000"
    )
    samples = []
    studio.advance(0.01)
    while not studio.controller.at_rest:
        samples.append(_xyz(kinematics.fk(studio.controller.joints_deg)))
        studio.advance(0.01)
    assert len(samples) > 5
    drift = max(float(np.linalg.norm(p - _xyz(before))) for p in samples)
    assert drift <= TURN_IN_PLACE_MM
    after = kinematics.fk(studio.controller.joints_deg)
    assert _turn(after, target) == pytest.approx(0.0, abs=0.01)


def test_a_b_step_at_the_tool_down_pose_sends_b_within_0_to_180(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)  # at the power-on pose: A 0, B 180, C 0
    _set_step(panel, 5.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    assert before.b == pytest.approx(180.0)
    _click(qtbot, panel, JogKey(CartesianAxis.B, +1))
    qtbot.waitUntil(lambda: bool(_lines(studio)), timeout=3000)
    # B 185 is B 175 with A and C turned half round: the same rotation, in the controller's ranges
    assert _lines(studio) == ["G21 X=368.000 Y=0.000 Z=438.500 A=180.000 B=175.000 C=180.000 D=0.000"]
    studio.advance_until_at_rest()
    after = kinematics.fk(studio.controller.joints_deg)
    assert _turn(after, replace(before, b=185.0)) == pytest.approx(0.0, abs=0.01)
    assert _xyz(after) == pytest.approx(_xyz(before), abs=0.01)


def test_an_a_step_past_180_sends_a_from_minus_180(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    _stand_at(qtbot, studio, (0.0, 0.0, -90.0, 0.0, -90.0, -175.0))  # tool down, A 175
    _set_step(panel, 10.0)
    kinematics = studio.context.robot.kinematics
    before = kinematics.fk(studio.controller.joints_deg)
    assert before.a == pytest.approx(175.0)
    _click(qtbot, panel, JogKey(CartesianAxis.A, +1))
    qtbot.waitUntil(lambda: bool(_lines(studio)), timeout=3000)
    assert _lines(studio) == ["G21 X=368.000 Y=0.000 Z=438.500 A=-175.000 B=180.000 C=0.000 D=0.000"]
    studio.advance_until_at_rest()
    after = kinematics.fk(studio.controller.joints_deg)
    assert after.a == pytest.approx(-175.0, abs=0.01)
    assert studio.controller.joints_deg[5] == pytest.approx(-185.0, abs=0.01)  # J6 turned on, not back


@pytest.mark.parametrize(
    ("start", "axis", "amount", "expected"),
    [
        (Pose(368.0, 0.0, 438.5, 0.0, 180.0, 0.0), CartesianAxis.B, 5.0, (180.0, 175.0, 180.0)),
        (Pose(368.0, 0.0, 438.5, 30.0, 3.0, 20.0), CartesianAxis.B, -5.0, (-150.0, 2.0, -160.0)),
        (Pose(368.0, 0.0, 438.5, 175.0, 150.0, 0.0), CartesianAxis.A, 10.0, (-175.0, 150.0, 0.0)),
        (Pose(368.0, 0.0, 438.5, -175.0, 150.0, -178.0), CartesianAxis.C, -7.0, (-175.0, 150.0, 175.0)),
        (Pose(368.0, 0.0, 438.5, 170.0, 150.0, 0.0), CartesianAxis.A, 10.0, (180.0, 150.0, 0.0)),
        (Pose(368.0, 0.0, 438.5, -170.0, 150.0, 0.0), CartesianAxis.A, -10.0, (180.0, 150.0, 0.0)),
        (Pose(368.0, 0.0, 438.5, -169.9996, 150.0, 0.0), CartesianAxis.A, -10.0, (180.0, 150.0, 0.0)),
    ],
)
def test_a_turn_step_pose_is_the_rotation_in_the_controllers_ranges(start, axis, amount, expected) -> None:
    moved = replace(start, **{axis.value.lower(): getattr(start, axis.value.lower()) + amount})
    target = cartesian_step_pose(start, axis, amount)
    assert (target.a, target.b, target.c) == pytest.approx(expected, abs=1e-9)
    assert 0.0 <= target.b <= 180.0 and -180.0 < target.a <= 180.0 and -180.0 < target.c <= 180.0
    assert _turn(target, moved) == pytest.approx(0.0, abs=1e-3)  # up to the three decimals
    assert _xyz(target) == pytest.approx(_xyz(start))
