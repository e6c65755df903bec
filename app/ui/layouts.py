"""The named dock layouts (Jog and teach, Program, Monitor): their defaults, switching between them one click
apart, each remembered as it was last left, and Reset layout; a dock opened from a menu comes in front."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from PySide6.QtCore import QByteArray, QCoreApplication, QEvent, QObject, QSize, Qt, Slot
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QDockWidget, QFrame, QMainWindow, QScrollArea, QTabBar, QWidget

from app.ui import settings as keys
from app.ui.settings import Settings

# Bump when docks are added or renamed, or a default changes, so that an old saved state is not applied.
LAYOUT_VERSION = 8

# The window at its first start (no saved geometry), unless the screen's free area is smaller.
FIRST_SIZE = QSize(1280, 800)
_TITLE_BAR = 32  # the frame's, above the client area that resize() sets (Windows 10/11 at 100 %: 31 px)

Area = Qt.DockWidgetArea
_VERTICAL, _HORIZONTAL = Qt.Orientation.Vertical, Qt.Orientation.Horizontal


def first_size(available: QSize) -> QSize:
    """The window's first size on a screen whose free area (less the taskbar) is `available`: a 1366x768
    laptop leaves 728 px, so 800 would put the status bar below the screen's edge."""
    return FIRST_SIZE.boundedTo(QSize(available.width(), available.height() - _TITLE_BAR))


class Layout(Enum):
    JOG_AND_TEACH = "jog_and_teach"
    PROGRAM = "program"
    MONITOR = "monitor"


@dataclass(frozen=True)
class Arrangement:
    """Where the docks go by default: per area, one stack of docks tabbed together (the first raised), and
    the area's width (left, right) or height (bottom) in logical px."""

    stacks: tuple[tuple[Area, tuple[str, ...], int], ...]


# Sized for a 1366x768 laptop (about 626 px between the toolbar and the status bar): the left column takes
# the full height (the window's corners), the console spans below the workspace and the right column, and no
# column holds more than one panel's height; the others wait one tab click away, each in its scroll area.
# Monitor shows the arm (the right column's height) and the plots (bottom, before the console) at once;
# elsewhere the plots wait in the right column, the bottom there being too low for their time axis.
DEFAULTS: dict[Layout, Arrangement] = {
    Layout.JOG_AND_TEACH: Arrangement((
        (Area.LeftDockWidgetArea, ("jog_dock",), 500),
        (Area.RightDockWidgetArea, ("position_dock", "speed_dock", "device_dock", "safety_dock", "slots_dock",
                                    "arm_dock", "plot_dock"), 430),
        (Area.BottomDockWidgetArea, ("console_dock", "problems_dock"), 190),
    )),
    Layout.PROGRAM: Arrangement((
        (Area.RightDockWidgetArea, ("device_dock", "slots_dock", "position_dock", "jog_dock", "speed_dock",
                                    "safety_dock", "arm_dock", "plot_dock"), 420),
        (Area.BottomDockWidgetArea, ("problems_dock", "console_dock"), 220),
    )),
    Layout.MONITOR: Arrangement((
        (Area.LeftDockWidgetArea, ("device_dock", "position_dock", "speed_dock", "jog_dock"), 330),
        (Area.RightDockWidgetArea, ("arm_dock", "safety_dock", "slots_dock"), 430),
        (Area.BottomDockWidgetArea, ("plot_dock", "console_dock", "problems_dock"), 270),
    )),
}  # fmt: skip


def _scroll_home(dock: QDockWidget) -> None:
    area = dock.widget()
    if isinstance(area, QScrollArea):
        area.horizontalScrollBar().setValue(0)


def scrolling(panel: QWidget) -> QScrollArea:
    """The panel in a scroll area, so a short dock scrolls rather than squeezes (or overflows) it."""
    area = QScrollArea()
    area.setWidgetResizable(True)
    area.setFrameShape(QFrame.Shape.NoFrame)
    area.setWidget(panel)
    return area


class LayoutSwitcher(QObject):
    """Owns the layout actions (`actions`, checkable, one per layout; `reset_action`) that the window puts
    in its toolbar and View menu, and saves and restores each layout's state in the settings."""

    def __init__(self, window: QMainWindow, docks: dict[str, QDockWidget], settings: Settings) -> None:
        super().__init__(window)
        self._window = window
        self._docks = docks
        self._settings = settings
        # The left column (Jog, the tallest panel) takes the full height; the console spans the rest below.
        window.setCorner(Qt.Corner.BottomLeftCorner, Area.LeftDockWidgetArea)
        window.setCorner(Qt.Corner.BottomRightCorner, Area.BottomDockWidgetArea)
        names = {
            Layout.JOG_AND_TEACH: self.tr("&Jog and teach"),
            Layout.PROGRAM: self.tr("&Program"),
            Layout.MONITOR: self.tr("&Monitor"),
        }
        tips = {
            Layout.JOG_AND_TEACH: self.tr("Jog, the pose and teaching beside the program"),
            Layout.PROGRAM: self.tr("The program large, the device and the console beside it"),
            Layout.MONITOR: self.tr("The arm, its plots, the pose and the device, to watch a run"),
        }
        group = QActionGroup(self)
        group.setExclusive(True)
        self.actions: dict[Layout, QAction] = {}
        for index, layout in enumerate(Layout, start=1):
            action = QAction(names[layout], self)
            action.setObjectName(f"layout_{layout.value}")
            action.setCheckable(True)
            action.setToolTip(tips[layout])
            action.setShortcut(f"Alt+{index}")
            action.triggered.connect(lambda _checked=False, chosen=layout: self.switch_to(chosen))
            group.addAction(action)
            self.actions[layout] = action
        self.reset_action = QAction(self.tr("&Reset layout"), self)
        self.reset_action.setObjectName("layout_reset")
        self.reset_action.setToolTip(self.tr("Put the panels of this layout back where they were at first"))
        self.reset_action.triggered.connect(self.reset)
        for dock in docks.values():
            # Shown again from a menu (View, Slots), a closed dock goes back to its tab group: in front of it.
            dock.toggleViewAction().triggered.connect(lambda shown, d=dock: d.raise_() if shown else None)
            # A panel wider than its dock scrolls; each time it comes in front it starts at its left edge, so
            # a button is where it was the last time (a click on J1+ never lands on what scrolled there).
            dock.visibilityChanged.connect(lambda shown, d=dock: _scroll_home(d) if shown else None)
        try:
            self.current = Layout(settings.get(keys.CURRENT_LAYOUT))
        except ValueError:
            self.current = Layout.JOG_AND_TEACH

    def restore(self) -> None:
        """At start: the layout in use last time, as it was left."""
        self._show(self.current)

    def save(self) -> None:
        """The current layout's state into the settings (on every switch and when the window closes)."""
        state = bytes(self._window.saveState(LAYOUT_VERSION).data())
        self._settings.set(keys.LAYOUT_STATES[self.current.value], state)
        self._settings.set(keys.CURRENT_LAYOUT, self.current.value)

    @Slot()
    def switch_to(self, layout: Layout) -> None:
        if layout is not self.current:
            self.save()
        self._show(layout)
        self._settings.set(keys.CURRENT_LAYOUT, layout.value)

    @Slot()
    def reset(self) -> None:
        self._settings.set(keys.LAYOUT_STATES[self.current.value], b"")
        self.apply_default(self.current)
        self._drop_retired_tab_bars()

    def _show(self, layout: Layout) -> None:
        self.current = layout
        self.actions[layout].setChecked(True)
        state = self._settings.get(keys.LAYOUT_STATES[layout.value])
        if not state or not self._window.restoreState(QByteArray(state), LAYOUT_VERSION):
            self.apply_default(layout)
        self._drop_retired_tab_bars()

    def _drop_retired_tab_bars(self) -> None:
        # Qt retires the tab bar of each tab group a switch takes apart with deleteLater: until control goes
        # back to the event loop it stays where it was, drawn over the new layout (for good where the loop
        # does not run, as in the screenshot script). Laid out now, they are deleted now; a bar in use has
        # no deletion pending and stays.
        self._window.layout().activate()
        for bar in self._window.findChildren(QTabBar, options=Qt.FindChildOption.FindDirectChildrenOnly):
            QCoreApplication.sendPostedEvents(bar, QEvent.Type.DeferredDelete)

    def apply_default(self, layout: Layout) -> None:
        window = self._window
        for dock in self._docks.values():
            dock.setFloating(False)
            window.removeDockWidget(dock)
        for area, names, extent in DEFAULTS[layout].stacks:
            first = self._docks[names[0]]
            window.addDockWidget(area, first)
            first.show()
            for name in names[1:]:
                window.tabifyDockWidget(first, self._docks[name])
                self._docks[name].show()
            first.raise_()
            across = _VERTICAL if area is Area.BottomDockWidgetArea else _HORIZONTAL
            window.resizeDocks([first], [extent], across)
