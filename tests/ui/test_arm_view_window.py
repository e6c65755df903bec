"""The window's Arm dock against the simulated controller: the view follows a jog (its joints reach the
simulator's), says whether the position is live, is rebuilt when the parameters change, and the plots get
the jog's samples from the session's history."""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import replace

import pytest
from studio_fixtures import close_window, connect_sim, open_window

from app.device.messages import Mode
from app.device.protocol import JogDirection
from app.device.simulator.controller import SimulatedController
from app.ui.main_window import MainWindow
from app.widgets.pulse_plot import PlotView

TOLERANCE_DEG = 0.01  # a pulse of the vendor's J2 is ~0.001°


@pytest.fixture
def connected(qtbot, tmp_path) -> Iterator[tuple[MainWindow, SimulatedController]]:
    window = open_window(qtbot, tmp_path)
    try:
        connect_sim(qtbot, window, tmp_path)
        session = window.context.session
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        assert session.link is not None
        yield window, session.link.port.controller
    finally:
        close_window(window)


def _jog(qtbot, controller: SimulatedController, window: MainWindow, joint: int, seconds: float) -> None:
    """Holds `joint`'s jog for `seconds` of simulated time, then lets it stop."""

    def moving_after(step: float) -> bool:  # time passes only in small steps, as the bytes arrive
        controller.advance(step)
        return not controller.at_rest

    session = window.context.session
    session.jog(joint, JogDirection.PLUS)
    qtbot.waitUntil(lambda: moving_after(0.01), timeout=5000)
    for _ in range(round(seconds / 0.05)):
        controller.advance(0.05)
    session.jog_stop(joint)
    qtbot.waitUntil(lambda: not moving_after(0.02), timeout=5000)


def _matches(window: MainWindow, controller: SimulatedController) -> bool:
    shown = window.monitor.arm_view.displayed_joints
    return all(abs(a - b) <= TOLERANCE_DEG for a, b in zip(shown, controller.joints_deg, strict=True))


def test_the_view_follows_a_jog_to_the_simulators_joints(qtbot, connected) -> None:
    window, controller = connected
    window.docks["arm_dock"].raise_()  # the view follows while it can be seen
    view, state = window.monitor.arm_view, window.monitor.arm_panel.position_state
    before = view.displayed_joints
    _jog(qtbot, controller, window, 2, 1.0)
    j2 = controller.joints_deg[1]
    assert abs(j2 - before[1]) > 1.0  # the jog moved J2 far enough to tell
    qtbot.waitUntil(lambda: _matches(window, controller) and not view.gliding, timeout=10_000)
    assert view.displayed_joints[0] == pytest.approx(before[0], abs=TOLERANCE_DEG)  # J1 stayed
    qtbot.waitUntil(lambda: state.text() == "Position: live", timeout=10_000)  # (a poll thread may lag)
    # The plots pull the same readings from the session's history: J2 ends where the simulator has it.
    qtbot.waitUntil(lambda: len(window.context.session.history) > 0, timeout=5000)
    _time, pulses = window.context.session.history.latest()
    assert pulses[1] == pytest.approx(controller.joints_pulses[1], abs=1)


def test_the_view_says_so_before_any_position_is_read(qtbot, window) -> None:
    assert window.monitor.arm_panel.position_state.text() == "Position: not read from the controller"
    params = window.context.robot.parameters
    assert window.monitor.arm_view.displayed_joints == pytest.approx(params.power_on_angles)


def test_the_arm_is_built_anew_when_the_parameters_change(qtbot, window) -> None:
    robot = window.context.robot
    view = window.monitor.arm_view
    tcp_before = view.frames()[-1][:3, 3].copy()
    longer = replace(robot.parameters, dh=replace(robot.parameters.dh, h2=robot.parameters.dh.h2 + 100.0))
    robot.set_parameters(longer)
    tcp_after = view.frames()[-1][:3, 3]
    expected = robot.kinematics.frames(view.displayed_joints)[-1][:3, 3]
    assert tcp_after == pytest.approx(expected)
    assert abs(float(((tcp_after - tcp_before) ** 2).sum()) ** 0.5) > 50.0


def test_behind_another_tab_the_view_waits_and_catches_up_when_shown(qtbot, connected) -> None:
    window, controller = connected
    window.docks["position_dock"].raise_()  # the Arm dock is tabbed behind it in the first layout
    qtbot.waitUntil(lambda: window.monitor.arm_panel.visibleRegion().isEmpty())  # a tab behind: not hidden
    view = window.monitor.arm_view
    before = view.displayed_joints
    _jog(qtbot, controller, window, 2, 1.0)
    session = window.context.session
    qtbot.waitUntil(lambda: abs((session.positions.pulses[1] or 0) - controller.joints_pulses[1]) <= 1)
    assert view.displayed_joints == before
    window.docks["arm_dock"].raise_()
    qtbot.waitUntil(lambda: _matches(window, controller), timeout=10_000)


def test_in_homing_mode_without_position_polls_the_view_says_since_when_the_position_is_stale(
    qtbot, connected
) -> None:
    window, controller = connected
    window.docks["arm_dock"].raise_()
    state = window.monitor.arm_panel.position_state
    _jog(qtbot, controller, window, 2, 0.5)  # a reading to be stale
    qtbot.waitUntil(lambda: state.text() == "Position: live", timeout=5000)
    assert window.context.session.set_mode(Mode.HOMING).result(5) is Mode.HOMING  # the arm runs on its own
    qtbot.waitUntil(lambda: state.text().startswith("Position stale since "), timeout=5000)
    stale_since = window.context.session.positions.stale_since
    assert stale_since is not None
    assert time.strftime("%H:%M:%S", time.localtime(stale_since)) in state.text()


def test_the_view_menu_turns_the_arm_camera_and_brings_the_arm_in_front(qtbot, window) -> None:
    menu = window.monitor.camera_menu
    assert menu.menuAction() in window.view_menu.actions()
    window.docks["position_dock"].raise_()
    top = next(a for a in menu.actions() if a.text() == "&Top")
    top.trigger()
    qtbot.waitUntil(lambda: not window.monitor.arm_panel.visibleRegion().isEmpty())
    scene = window.monitor.arm_view.gl_widget
    if scene is None:
        pytest.skip("no OpenGL on this display")
    assert (scene.opts["azimuth"], scene.opts["elevation"]) == (-90.0, 90.0)


def test_asking_for_the_software_renderer_is_kept_for_the_next_start(qtbot, tmp_path, monkeypatch) -> None:
    from PySide6.QtCore import QSettings

    from app.ui import application
    from app.ui import settings as keys
    from app.ui.settings import Settings
    from app.widgets import arm_view

    def no_gl(holder):
        raise RuntimeError("no GL here")

    monkeypatch.setattr(arm_view, "create_gl_view", no_gl)
    monkeypatch.setattr(arm_view, "opengl_problem", lambda: None)
    window = open_window(qtbot, tmp_path)
    try:
        view = window.monitor.arm_view
        assert not view.gl_available
        view.software_button.click()
        assert window.context.settings.get(keys.SOFTWARE_OPENGL) is True
        assert not view.software_button.isEnabled()
        store = Settings(QSettings(str(tmp_path / "next.ini"), QSettings.Format.IniFormat))
        store.set(keys.SOFTWARE_OPENGL, True)
        monkeypatch.setattr(
            application,
            "QSettings",
            lambda *_: QSettings(str(tmp_path / "next.ini"), QSettings.Format.IniFormat),
        )
        assert application.wants_software_opengl()  # read before the next QApplication exists
    finally:
        close_window(window)


def test_a_point_just_taught_stands_as_the_ghost_until_the_cursor_moves(qtbot, connected) -> None:
    window, controller = connected
    window.docks["arm_dock"].raise_()
    _jog(qtbot, controller, window, 2, 1.0)
    taught = tuple(controller.joints_deg)
    editor = window.documents.current_editor()
    editor.set_text("")
    window.position_panel.teach_button.click()
    qtbot.waitUntil(lambda: editor.text().startswith("G00 J1="), timeout=10_000)
    view = window.monitor.arm_view
    qtbot.waitUntil(lambda: view.ghost_joints is not None, timeout=5000)
    assert view.ghost_joints == pytest.approx(taught, abs=TOLERANCE_DEG)
    editor.go_to(2, 1)  # the empty line after it stays where the teach left the cursor: nothing changes
    assert view.ghost_joints == pytest.approx(taught, abs=TOLERANCE_DEG)
    editor.view.textCursor().insertText("G06 T=100")  # a line without a target typed there: the ghost goes
    assert view.ghost_joints is None
    editor.go_to(1, 1)  # the taught line, once planned, has its own target there
    preview = window.monitor.preview
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    editor.go_to(1, 2)
    assert view.ghost_joints == pytest.approx(taught, abs=TOLERANCE_DEG)


def test_the_path_preview_starts_where_the_session_last_read_the_arm(qtbot, connected) -> None:
    window, controller = connected
    window.docks["arm_dock"].raise_()  # the preview plans while the view can be seen
    _jog(qtbot, controller, window, 2, 1.0)
    session = window.context.session
    qtbot.waitUntil(lambda: abs((session.positions.pulses[1] or 0) - controller.joints_pulses[1]) <= 1)
    here = tuple(controller.joints_deg)
    assert abs(here[1] - window.context.robot.parameters.power_on_angles[1]) > 1.0
    editor = window.documents.current_editor()
    editor.set_text("G00 J1'10\n")  # relative: from where the arm stands, not from the power-on pose
    preview = window.monitor.preview
    qtbot.waitUntil(
        lambda: preview.current and not preview.pending and bool(preview.plan.segments), timeout=10_000
    )
    target = preview.plan.targets[1]
    assert target == pytest.approx((here[0] + 10, *here[1:]), abs=TOLERANCE_DEG)
    pose = window.context.robot.kinematics.fk(here)
    assert preview.plan.segments[0].points[0] == pytest.approx((pose.x, pose.y, pose.z), abs=1e-3)


def test_the_arm_view_says_where_the_path_preview_of_a_loop_stops(qtbot, window) -> None:
    window.docks["arm_dock"].raise_()
    editor = window.documents.current_editor()
    editor.set_text("G08 A:\nG00 J1=30 J2=10\nG00 J1=-30\nG08 AJMP A\n")
    preview = window.monitor.preview
    qtbot.waitUntil(
        lambda: preview.current and not preview.pending and bool(preview.plan.segments), timeout=10_000
    )
    note = window.monitor.arm_view.path_note
    assert note.text() == "Path preview: 3 moves, then the program repeats itself"
    if window.monitor.arm_view.gl_available:
        assert note.isVisible()


def test_after_a_reconnect_in_idle_the_old_reading_shown_is_said_stale_and_held_only_until_then(
    qtbot, connected, tmp_path
) -> None:
    window, controller = connected
    window.docks["arm_dock"].raise_()
    state = window.monitor.arm_panel.position_state
    _jog(qtbot, controller, window, 2, 0.5)
    view = window.monitor.arm_view
    qtbot.waitUntil(lambda: _matches(window, controller) and not view.gliding, timeout=10_000)
    qtbot.waitUntil(lambda: state.text() == "Position: live", timeout=5000)
    shown = view.displayed_joints
    session = window.context.session
    qtbot.waitUntil(lambda: not session.polling_positions, timeout=5000)  # the arm stood still a second
    window.connection.disconnect()
    qtbot.waitUntil(lambda: state.text().startswith("Position stale since "), timeout=5000)
    stale_since = session.positions.stale_since
    assert stale_since is not None
    said = state.text()
    connect_sim(qtbot, window, tmp_path)  # idle: no positions are read there
    assert not session.positions.complete
    window.monitor.follower.follow()
    assert state.text() == said  # the arm still stands at the old reading: stale since the link went
    assert view.displayed_joints == shown
    # The plots hold that reading up to the same moment, not on to now.
    plot = window.monitor.plot
    plot.refresh()
    x, _ = plot.curve(PlotView.PULSES, 2).getData()
    assert x[-1] == pytest.approx(stale_since, abs=1e-3)
    newest, _pulses = session.history.latest()
    assert x[-1] > newest + plot.wall_offset
