"""The window fits a laptop: its minimum size, every panel reachable in every named layout, the layouts
remembered and reset, messages that never widen the window, and the connect bar naming the port in use;
no stray tab bar after a switch, a dock opened from the menu in front, the jog pad and the plots fitting
their docks, and the arm all in the view at first sight."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from PySide6.QtCore import QCoreApplication, QRect, Qt
from PySide6.QtGui import QScreen
from PySide6.QtWidgets import QDockWidget, QScrollArea, QTabBar, QWidget
from studio_fixtures import close_window, open_window, studio_settings, tcp_simulator

from app.device.events import SessionState
from app.device.simulator.tcp_server import TcpServer
from app.ui import settings as keys
from app.ui.layouts import DEFAULTS, Layout
from app.ui.main_window import MainWindow
from app.widgets.elided_label import ElidedLabel
from app.widgets.jog_pad import JogKey

LAPTOP = (1366, 697)  # the client area of a 1366x768 screen at 100 % with Windows's taskbar
FULL_HD_150 = (1280, 649)  # 1920x1080 at 150 %: logical 1280x720, less the title bar and the taskbar


def _settle() -> None:
    for _ in range(3):  # a dock move posts its relayout
        QCoreApplication.processEvents()


def _fully_shown(widget: QWidget) -> bool:
    """Shown and not cut by its scroll area, its dock or the window's edge."""
    window = widget.window()
    rect = QRect(widget.mapTo(window, widget.rect().topLeft()), widget.size())
    return (
        widget.isVisible()
        and widget.visibleRegion().boundingRect() == widget.rect()
        and window.rect().contains(rect)
    )


def _reachable(window: MainWindow, dock: QDockWidget) -> bool:
    """Docked, open, and either in front or one tab click away, its panel in a scroll area."""
    area = window.dockWidgetArea(dock)
    scroll = dock.widget()
    in_front = dock.isVisible() and not dock.visibleRegion().isEmpty()
    tabbed = bool(window.tabifiedDockWidgets(dock))
    return (
        area is not Qt.DockWidgetArea.NoDockWidgetArea
        and not dock.isFloating()
        and not dock.isHidden()
        and (in_front or tabbed)
        and isinstance(scroll, QScrollArea)
        and scroll.widgetResizable()
    )


def test_the_minimum_size_fits_a_laptop_in_every_layout(window: MainWindow) -> None:
    for layout in Layout:
        window.layouts.switch_to(layout)
        _settle()
        hint = window.minimumSizeHint()
        assert hint.width() <= 1280 and hint.height() <= 680, (layout, hint)
        assert all(_reachable(window, dock) for dock in window.docks.values()), layout
        assert window.layouts.actions[layout].isChecked()


@pytest.mark.parametrize("client", [LAPTOP, FULL_HD_150])
def test_jog_stop_console_and_status_bar_are_on_a_laptop_screen(window: MainWindow, client) -> None:
    window.resize(*client)
    _settle()
    assert window.size().toTuple() == client  # nothing asked for more
    pad = window.jog_panel.pad
    for joint in range(1, 7):
        for sign in (-1, +1):
            assert _fully_shown(pad.button(JogKey(joint, sign))), (joint, sign)
    assert _fully_shown(pad.stop_button)
    assert _fully_shown(window.console.command)
    assert _fully_shown(window.statusBar())
    assert _fully_shown(window.parameter_source)  # the status bar's widgets are elided, not pushed out
    assert _fully_shown(window.status.state)
    teach = window.position_panel.teach_button
    if client == FULL_HD_150:  # the Position dock is shorter than its panel there: Teach is a scroll away
        window.docks["position_dock"].widget().ensureWidgetVisible(teach)
        _settle()
    assert _fully_shown(teach)
    assert _fully_shown(window.documents.current_editor().view)


def test_each_layout_is_remembered_and_reset(qtbot, tmp_path) -> None:
    win = open_window(qtbot, tmp_path)
    win.layouts.actions[Layout.PROGRAM].trigger()
    _settle()
    assert win.dockWidgetArea(win.docks["device_dock"]) is Qt.DockWidgetArea.RightDockWidgetArea
    win.docks["safety_dock"].hide()
    win.layouts.actions[Layout.JOG_AND_TEACH].trigger()  # its own default: Jog on the left, Safety open
    _settle()
    assert win.dockWidgetArea(win.docks["jog_dock"]) is Qt.DockWidgetArea.LeftDockWidgetArea
    assert not win.docks["safety_dock"].isHidden()
    win.layouts.actions[Layout.PROGRAM].trigger()
    _settle()
    assert win.docks["safety_dock"].isHidden()  # as it was left
    close_window(win)
    assert win.context.settings.get(keys.CURRENT_LAYOUT) == Layout.PROGRAM.value

    again = open_window(qtbot, tmp_path)
    try:
        _settle()
        assert again.layouts.current is Layout.PROGRAM and again.layouts.actions[Layout.PROGRAM].isChecked()
        assert again.docks["safety_dock"].isHidden()
        again.layouts.reset_action.trigger()
        _settle()
        assert all(_reachable(again, dock) for dock in again.docks.values())
        again.layouts.actions[Layout.MONITOR].trigger()
        _settle()
        again.layouts.actions[Layout.PROGRAM].trigger()
        _settle()
        assert not again.docks["safety_dock"].isHidden()  # the reset is remembered too
    finally:
        close_window(again)


def test_the_layouts_are_in_the_view_menu_and_the_toolbar(window: MainWindow) -> None:
    actions = [*window.layouts.actions.values(), window.layouts.reset_action]
    assert all(action in window.view_menu.actions() for action in actions)
    assert all(action in window.layout_toolbar.actions() for action in actions)


def test_a_long_reason_leaves_the_window_width_unchanged(qtbot, window: MainWindow) -> None:
    window.resize(1280, 680)
    _settle()
    width = window.width()
    reason = "the controller went away: " + "connection reset by peer " * 15
    reason = reason[:400]
    banner = window.connection.banner
    banner.show_lost(reason)
    window.status.show_port("socket://" + "very-long-host-name." * 20 + "example:5000")
    window.statusBar().showMessage("The upload failed: " + reason)
    _settle()
    assert banner.isVisible()
    assert window.width() == width and window.minimumSizeHint().width() <= 1280
    assert banner.message.text().startswith("Connection lost (the controller went away")
    assert banner.message.elided()
    assert reason in banner.message.toolTip()  # the whole of it, where the label is cut
    assert window.statusBar().toolTip() == "The upload failed: " + reason


@pytest.fixture
def tcp_url(tmp_path) -> Iterator[tuple[TcpServer, str]]:
    with tcp_simulator(tmp_path / "sim") as sim:
        yield sim.server, sim.url


def test_the_connect_bar_shows_the_socket_in_use_and_its_loss_fits(
    qtbot, window: MainWindow, tcp_url
) -> None:
    server, url = tcp_url
    window.resize(1280, 680)
    _settle()
    width = window.width()
    window.connection.connect_named(url, "gbk")  # as --connect takes it: a port no scan lists
    qtbot.waitUntil(lambda: window.context.session.state is SessionState.ONLINE, timeout=5000)
    qtbot.waitUntil(lambda: not window.parameter_reader.reading, timeout=10_000)
    bar = window.connect_bar
    assert bar.ports.currentText() == url and bar.selected_port().device == url
    assert window.status.port.text() == url and window.status.port.toolTip() == url
    server.stop()  # the TCP controller goes away
    qtbot.waitUntil(lambda: window.connection.banner.isVisible(), timeout=5000)
    _settle()
    assert window.width() == width
    assert bar.ports.currentText() == url  # still the port to reconnect to


def test_an_elided_label_shows_its_whole_text_in_the_tooltip(qtbot) -> None:
    label = ElidedLabel("Parameters: not confirmed for this controller (file Parameter.ini)")
    qtbot.addWidget(label)
    label.setToolTip("Parameter file C:/robot/Parameter.ini")
    label.resize(label.minimumSizeHint().width(), label.minimumSizeHint().height())
    label.grab()  # paints it
    assert label.elided()
    assert label.toolTip() == f"{label.text()}\nParameter file C:/robot/Parameter.ini"
    label.resize(label.sizeHint().width() + 10, label.sizeHint().height())
    label.grab()
    assert not label.elided() and label.toolTip() == "Parameter file C:/robot/Parameter.ini"
    assert label.minimumSizeHint().width() < label.sizeHint().width() / 4  # it never asks for its whole text


def test_the_emergency_stop_is_on_screen_in_every_layout(window: MainWindow) -> None:
    button = window.toolbar.widgetForAction(window.estop_action)
    assert button.objectName() == "toolbar_emergency_stop" and "#c62828" in button.styleSheet()
    for action in window.layouts.actions.values():
        action.trigger()
        QCoreApplication.processEvents()
        assert button.isVisible() and button.visibleRegion().boundingRect().size() == button.size()


def test_the_first_start_fits_the_screen_it_opens_on(qtbot, tmp_path, monkeypatch) -> None:
    # No saved geometry yet: at 1280x800 the status bar of a 1366x768 laptop was below the screen's edge.
    laptop = QRect(0, 0, 1366, 728)  # the free area beside Windows's 40 px taskbar
    monkeypatch.setattr(QScreen, "availableGeometry", lambda _screen: laptop)
    window = open_window(qtbot, tmp_path)
    try:
        assert window.width() <= LAPTOP[0] and window.height() <= LAPTOP[1]  # room left for the title bar
        assert window.height() >= window.minimumSizeHint().height()
    finally:
        close_window(window)


def test_a_parameter_tab_leaves_the_window_fitting_a_laptop(window: MainWindow) -> None:
    window.parameter_tabs.edit_in_use()
    page = window.parameter_tabs.current_page()
    assert page is not None
    for layout in Layout:
        window.layouts.switch_to(layout)
        _settle()
        hint = window.minimumSizeHint()
        assert hint.width() <= 1280 and hint.height() <= 680, (layout, hint)
    window.resize(*LAPTOP)
    _settle()
    assert window.size().toTuple() == LAPTOP
    assert _fully_shown(page.toolbar) and _fully_shown(page.status)
    assert page.form.verticalScrollBar().maximum() > 0  # the form scrolls rather than asking for height
    assert page.raw.isVisible() and page.form.isVisible()


@pytest.mark.parametrize("client", [LAPTOP, FULL_HD_150])
def test_the_monitor_layout_shows_the_arm_and_the_plots_on_a_laptop(window: MainWindow, client) -> None:
    window.layouts.switch_to(Layout.MONITOR)
    window.resize(*client)
    _settle()
    assert window.size().toTuple() == client
    monitor = window.monitor
    assert _fully_shown(monitor.arm_panel) and _fully_shown(monitor.arm_panel.position_state)
    assert monitor.arm_view.width() >= 300 and monitor.arm_view.height() >= 150, monitor.arm_view.size()
    assert _fully_shown(monitor.plot)
    assert _fully_shown(window.documents.current_editor().view)
    assert _fully_shown(window.statusBar())
    assert _fully_shown(window.toolbar.widgetForAction(window.estop_action))


def test_the_arm_and_the_plots_in_front_leave_every_layout_fitting_a_laptop(window: MainWindow) -> None:
    for layout in Layout:
        window.layouts.switch_to(layout)
        window.docks["arm_dock"].raise_()
        window.docks["plot_dock"].raise_()
        _settle()
        hint = window.minimumSizeHint()
        assert hint.width() <= 1280 and hint.height() <= 680, (layout, hint)
        window.resize(*LAPTOP)
        _settle()
        assert window.size().toTuple() == LAPTOP, layout
        assert window.monitor.arm_panel.isVisible() and window.monitor.plot.isVisible(), layout


def test_the_arm_and_the_plots_are_in_the_view_menu(window: MainWindow) -> None:
    for name in ("arm_dock", "plot_dock"):
        assert window.docks[name].toggleViewAction() in window.view_menu.actions()


def _shown_tab_bars(window: MainWindow) -> list[tuple[str, ...]]:
    bars = window.findChildren(QTabBar, options=Qt.FindChildOption.FindDirectChildrenOnly)
    shown = [bar for bar in bars if bar.isVisible()]
    return sorted(tuple(sorted(bar.tabText(i) for i in range(bar.count()))) for bar in shown)


def _tab_groups(window: MainWindow) -> list[tuple[str, ...]]:
    groups = set()
    for dock in window.docks.values():
        if buddies := window.tabifiedDockWidgets(dock):
            groups.add(tuple(sorted(d.windowTitle() for d in (dock, *buddies))))
    return sorted(groups)


def test_after_each_switch_only_the_tab_bars_of_the_tab_groups_show(window: MainWindow) -> None:
    # Qt left the tab bar of a group a switch took apart where it was (Speed | Safety under the editor).
    switches = [Layout.MONITOR, Layout.PROGRAM, Layout.MONITOR, Layout.JOG_AND_TEACH, Layout.MONITOR]
    for layout in switches:
        window.layouts.switch_to(layout)
        _settle()
        assert _shown_tab_bars(window) == _tab_groups(window), layout
        assert len(_tab_groups(window)) == sum(len(names) > 1 for _, names, _ in DEFAULTS[layout].stacks)
    window.layouts.reset_action.trigger()
    _settle()
    assert _shown_tab_bars(window) == _tab_groups(window)


def test_a_dock_opened_again_from_the_menu_comes_in_front(window: MainWindow) -> None:
    for layout in Layout:
        window.layouts.switch_to(layout)
        _settle()
        for name, dock in window.docks.items():
            dock.close()
            _settle()
            assert dock.toggleViewAction() in window.view_menu.actions()
            dock.toggleViewAction().trigger()
            _settle()
            assert dock.isVisible() and not dock.visibleRegion().isEmpty(), (layout, name)
            assert _reachable(window, dock), (layout, name)


def _jog_widgets(window: MainWindow) -> list[QWidget]:
    pad = window.jog_panel.pad
    keys_ = [JogKey(joint, sign) for joint in range(1, 7) for sign in (-1, +1)]
    swings = [pad.swing_button(joint, positive) for joint in range(1, 7) for positive in (False, True)]
    return [*(pad.button(key) for key in keys_), *swings, pad.stop_button, pad.step_size, pad.keyboard]


def test_the_jog_pad_fits_the_width_of_its_dock_in_every_layout(window: MainWindow) -> None:
    # At 330 px (Monitor) J1< … J6> and the step size were a sideways scroll away.
    for layout in Layout:
        window.layouts.switch_to(layout)
        window.resize(*LAPTOP)
        window.docks["jog_dock"].raise_()
        _settle()
        scroll = window.docks["jog_dock"].widget()
        assert isinstance(scroll, QScrollArea) and scroll.horizontalScrollBar().maximum() == 0, layout
        viewport = scroll.viewport()
        for widget in _jog_widgets(window):
            left = widget.mapTo(viewport, widget.rect().topLeft()).x()
            assert left >= 0 and left + widget.width() <= viewport.width(), (layout, widget.objectName())
            if layout is not Layout.PROGRAM:  # a full-height column there: no scrolling down either
                assert _fully_shown(widget), (layout, widget.objectName())


def test_a_panel_wider_than_its_dock_comes_in_front_at_its_left_edge(window: MainWindow) -> None:
    window.layouts.switch_to(Layout.MONITOR)
    window.resize(*LAPTOP)
    position = window.docks["position_dock"]
    position.raise_()
    _settle()
    bar = position.widget().horizontalScrollBar()
    assert bar.maximum() > 0  # the pose table is wider than the Monitor's left column
    bar.setValue(bar.maximum())
    window.docks["device_dock"].raise_()
    _settle()
    position.raise_()
    _settle()
    assert bar.value() == 0


def test_the_plots_in_front_have_room_for_their_time_axis_in_every_layout(window: MainWindow) -> None:
    plot = window.monitor.plot
    for layout in Layout:
        window.layouts.switch_to(layout)
        window.resize(*LAPTOP)
        window.docks["plot_dock"].raise_()
        _settle()
        assert _fully_shown(plot), layout  # not cut by its dock's scroll area: the time axis shows
        assert plot.visibleRegion().boundingRect().height() >= 220, (layout, plot.size())


@pytest.mark.parametrize("layout", [Layout.MONITOR, Layout.JOG_AND_TEACH])
def test_at_first_sight_the_arm_is_all_in_the_view(qtbot, tmp_path, layout: Layout) -> None:
    # The first camera was fitted before the view had a size: the base and the upper arm were cut off.
    settings = studio_settings(tmp_path)
    settings.set(keys.CURRENT_LAYOUT, layout.value)
    settings.sync()
    win = open_window(qtbot, tmp_path)
    try:
        win.resize(*LAPTOP)
        win.docks["arm_dock"].raise_()  # behind the Position tab in Jog and teach
        view = win.monitor.arm_view
        qtbot.waitUntil(lambda: not view.visibleRegion().isEmpty())
        _settle()
        if view.gl_widget is None:
            pytest.skip("no OpenGL on this display")
        width, height = view.gl_widget.width(), view.gl_widget.height()
        for frame in view.frames():
            at = view.project(frame[:3, 3])
            assert at is not None and 0 <= at.x() <= width and 0 <= at.y() <= height, (layout, at)
    finally:
        close_window(win)
