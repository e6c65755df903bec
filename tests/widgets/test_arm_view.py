"""The 3D arm view on the virtual display: the arm where its projection says, following the joints, the ghost,
the limit colours, path clicks, camera presets; and the label where OpenGL cannot be had."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QColor, QImage

from app.program.dry_run import MoveKind
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters
from app.widgets import arm_colours, arm_view
from app.widgets.arm_view import ArmView, CameraPreset, opengl_problem

PARAMS = vendor_parameters()
KIN = make_kinematics(PARAMS)
POWER_ON = tuple(PARAMS.power_on_angles)  # 0 0 -90 0 -90 0: the arm up, forearm forward, tool down
LINK_HUE = QColor.fromRgbF(*arm_colours.LINK).hsvHueF()
AMBER_HUE = QColor.fromRgbF(*arm_colours.JOINT_COLOURS[arm_colours.LimitState.NEAR]).hsvHueF()
RED_HUE = QColor.fromRgbF(*arm_colours.JOINT_COLOURS[arm_colours.LimitState.AT]).hsvHueF()


@pytest.fixture
def needs_gl(qapp) -> None:
    problem = opengl_problem()
    if problem is not None:
        pytest.skip(f"needs OpenGL (run under xvfb-run): {problem}")


@pytest.fixture
def view(qtbot, needs_gl) -> Iterator[ArmView]:
    widget = ArmView()
    qtbot.addWidget(widget)
    widget.resize(640, 480)
    widget.show()
    qtbot.waitExposed(widget)
    widget.set_kinematics(KIN, PARAMS)
    widget.set_joints(POWER_ON, animate=False)
    widget.set_camera(CameraPreset.ISO)
    yield widget


def render(view: ArmView) -> QImage:
    image = view.render_image()
    assert not image.isNull()
    return image


def pixels_near(view: ArmView, image: QImage, at: QPointF, radius: int = 2) -> list[QColor]:
    ratio = image.width() / view.gl_widget.width()
    cx, cy = round(at.x() * ratio), round(at.y() * ratio)
    return [
        image.pixelColor(x, y)
        for x in range(cx - radius, cx + radius + 1)
        for y in range(cy - radius, cy + radius + 1)
        if 0 <= x < image.width() and 0 <= y < image.height()
    ]


def has_hue(colours: list[QColor], hue: float, tolerance: float = 0.04) -> bool:
    def near(c: QColor) -> bool:
        distance = abs(c.hsvHueF() - hue)
        return c.hsvSaturationF() > 0.5 and c.valueF() > 0.15 and min(distance, 1 - distance) < tolerance

    return sum(near(c) for c in colours) > len(colours) // 2


def midpoint(frames: list[np.ndarray], a: int, b: int) -> np.ndarray:
    return (frames[a][:3, 3] + frames[b][:3, 3]) / 2


def arm_colour_at(view: ArmView, image: QImage, point: np.ndarray) -> bool:
    at = view.project(point)
    assert at is not None
    return has_hue(pixels_near(view, image, at), LINK_HUE)


@pytest.mark.gui
def test_the_arm_is_drawn_where_its_links_project(view):
    assert view.gl_available
    frames = view.frames()
    image = render(view)
    assert arm_colour_at(view, image, midpoint(frames, 2, 3))  # upper arm, J2 → J3
    assert arm_colour_at(view, image, midpoint(frames, 4, 5))  # forearm, J4 → J5
    assert not arm_colour_at(view, image, np.array([-600.0, 600.0, 0.0]))  # the floor far behind the arm


@pytest.mark.gui
def test_the_arm_glides_to_a_new_position_and_its_tcp_moves_on_screen(view, qtbot):
    before = view.frames()
    tcp_before = view.project(before[7][:3, 3])
    forearm_before = midpoint(before, 4, 5)
    moved = (40.0, *POWER_ON[1:])
    view.set_joints(moved)
    assert view.displayed_joints == POWER_ON  # nothing moves until the follower's timer runs
    qtbot.waitUntil(lambda: not view.gliding, timeout=2000)
    assert view.displayed_joints == pytest.approx(moved)
    after = view.frames()
    tcp_after = view.project(after[7][:3, 3])
    shift = tcp_after - tcp_before
    assert abs(shift.x()) + abs(shift.y()) > 30
    image = render(view)
    assert arm_colour_at(view, image, midpoint(after, 4, 5))
    assert not arm_colour_at(view, image, forearm_before)


@pytest.mark.gui
def test_the_ghost_appears_at_its_target_and_goes(view):
    target = (-70.0, 30.0, -60.0, 0.0, -90.0, 0.0)
    spot = view.project(midpoint(KIN.frames(target), 2, 3))
    plain = pixels_near(view, render(view), spot, radius=0)[0]
    view.set_ghost(target)
    ghosted = pixels_near(view, render(view), spot, radius=0)[0]
    assert max(abs(a - b) for a, b in zip(ghosted.getRgb()[:3], plain.getRgb()[:3], strict=True)) > 20
    assert not has_hue([ghosted], LINK_HUE)  # translucent and pale, not the live arm
    view.set_ghost(None)
    assert pixels_near(view, render(view), spot, radius=0)[0] == plain


@pytest.mark.gui
@pytest.mark.parametrize(
    ("j2", "state"),
    [
        (0.0, arm_colours.LimitState.FREE),
        (80.9, arm_colours.LimitState.FREE),  # the span is 180°: 5 % is 9° from +90
        (81.1, arm_colours.LimitState.NEAR),
        (-81.1, arm_colours.LimitState.NEAR),
        (90.0, arm_colours.LimitState.AT),
        (-95.0, arm_colours.LimitState.AT),
    ],
)
def test_a_joint_turns_amber_near_its_limit_and_red_at_it(view, j2, state):
    view.set_joints((0.0, j2, -90.0, 0.0, -90.0, 0.0), animate=False)
    assert view.joint_colour(2) == QColor.fromRgbF(*arm_colours.JOINT_COLOURS[state])
    assert view.joint_colour(1) == QColor.fromRgbF(*arm_colours.JOINT_COLOURS[arm_colours.LimitState.FREE])
    image = render(view)
    around_j2 = pixels_near(view, image, view.project(view.frames()[2][:3, 3]), radius=4)
    assert has_hue(around_j2, AMBER_HUE) is (state is arm_colours.LimitState.NEAR)
    assert has_hue(around_j2, RED_HUE) is (state is arm_colours.LimitState.AT)


def _path() -> list[tuple]:
    start = np.array(KIN.fk(POWER_ON).as_tuple()[:3])
    first = start + np.array([0.0, 150.0, 0.0])
    second = first + np.array([0.0, 0.0, -150.0])
    return [
        (MoveKind.POINT_TO_POINT, np.array([start, first]), 4, True),
        (MoveKind.LINE, np.array([first, second]), 7, True),
    ]


@pytest.mark.gui
def test_clicking_near_a_path_target_emits_its_line(view, qtbot):
    view.set_path(_path())
    view.fit()
    targets, lines = view.path_targets
    assert lines == (4, 7)
    at = view.project(targets[1])
    near = QPoint(round(at.x()) + 4, round(at.y()) - 3)
    with qtbot.waitSignal(view.point_clicked) as clicked:
        qtbot.mouseClick(view.gl_widget, Qt.MouseButton.LeftButton, pos=near)
    assert clicked.args == [7]
    far = QPoint(round(at.x()) + 40, round(at.y()) + 40)
    with qtbot.assertNotEmitted(view.point_clicked):
        qtbot.mouseClick(view.gl_widget, Qt.MouseButton.LeftButton, pos=far)


@pytest.mark.gui
@pytest.mark.parametrize("preset", list(CameraPreset))
def test_each_camera_preset_fits_the_arm_and_the_path(view, preset):
    view.set_path(_path())
    view.set_camera(preset)
    points = [f[:3, 3] for f in view.frames()] + list(view.path_targets[0])
    width, height = view.gl_widget.width(), view.gl_widget.height()
    for point in points:
        at = view.project(point)
        assert 0 <= at.x() <= width and 0 <= at.y() <= height, (preset, point)


@pytest.mark.gui
def test_the_toolbar_buttons_move_the_camera(view, qtbot):
    qtbot.mouseClick(view.camera_buttons[CameraPreset.TOP], Qt.MouseButton.LeftButton)
    assert view.gl_widget.opts["elevation"] == 90
    qtbot.mouseClick(view.camera_buttons[CameraPreset.FRONT], Qt.MouseButton.LeftButton)
    assert (view.gl_widget.opts["azimuth"], view.gl_widget.opts["elevation"]) == (0, 0)
    base = view.project((0.0, 0.0, 0.0))
    view.gl_widget.pan(50, 0, 0, relative="view")
    qtbot.mouseClick(view.camera_buttons[None], Qt.MouseButton.LeftButton)  # Fit centres the arm again
    assert view.project((0.0, 0.0, 0.0)) == base


def test_a_position_given_before_the_kinematics_is_kept(qtbot):
    widget = ArmView()
    qtbot.addWidget(widget)
    widget.set_joints((10.0, 20.0, -80.0, 0.0, -90.0, 5.0))
    widget.set_kinematics(KIN, PARAMS)
    assert widget.displayed_joints == (10.0, 20.0, -80.0, 0.0, -90.0, 5.0)


@pytest.mark.gui
def test_the_path_is_drawn(view):
    plain = render(view)
    view.set_path(_path())
    view.fit()
    image = render(view)
    targets, _ = view.path_targets
    spot = view.project(targets[1])
    target_yellow = QColor.fromRgbF(*arm_colours.TARGET).hsvHueF()
    assert has_hue(pixels_near(view, image, spot, radius=1), target_yellow, tolerance=0.05)
    assert image != plain


def test_without_opengl_the_view_says_so_and_takes_every_call(qtbot, monkeypatch):
    def no_gl(holder):
        raise RuntimeError("no GL here")

    monkeypatch.setattr(arm_view, "create_gl_view", no_gl)
    monkeypatch.setattr(arm_view, "opengl_problem", lambda: None)
    widget = ArmView()
    qtbot.addWidget(widget)
    assert not widget.gl_available
    assert widget.gl_widget is None
    text = widget.unavailable_text
    assert text.startswith("3D view unavailable: OpenGL no GL here")
    # Qt's software renderer, the fallback to try first, is offered for the next start
    wanted: list[bool] = []
    widget.software_renderer_wanted.connect(lambda: wanted.append(True))
    widget.software_button.click()
    assert wanted == [True]
    widget.set_kinematics(KIN, PARAMS)
    widget.set_joints((0.0, 85.0, -90.0, 0.0, -90.0, 0.0))
    widget.set_ghost(POWER_ON)
    widget.set_path(_path())
    widget.set_camera(CameraPreset.TOP)
    widget.fit()
    assert widget.displayed_joints == (0.0, 85.0, -90.0, 0.0, -90.0, 0.0)
    assert widget.joint_colour(2) == QColor.fromRgbF(*arm_colours.JOINT_COLOURS[arm_colours.LimitState.NEAR])
    assert widget.project((0.0, 0.0, 0.0)) is None


def test_a_display_without_a_context_gives_the_label(qtbot, monkeypatch):
    monkeypatch.setattr(arm_view, "opengl_problem", lambda: "1.1 is older than 2.1")
    widget = ArmView()
    qtbot.addWidget(widget)
    assert not widget.gl_available
    assert "OpenGL 1.1 is older than 2.1" in widget.unavailable_text


@pytest.mark.gui
def test_a_context_that_fails_to_initialise_gives_the_label(qtbot, monkeypatch, needs_gl):
    def too_old(self):
        raise RuntimeError("pyqtgraph.opengl: Requires >= OpenGL 2.1; Found 1.4")

    monkeypatch.setattr(arm_view.GLViewMixin, "initializeGL", too_old)
    widget = ArmView()
    qtbot.addWidget(widget)
    widget.set_kinematics(KIN, PARAMS)
    widget.resize(320, 240)
    widget.show()
    qtbot.waitUntil(lambda: not widget.gl_available, timeout=2000)
    assert "Requires >= OpenGL 2.1" in widget.unavailable_text
    widget.set_joints(POWER_ON)  # still takes calls
