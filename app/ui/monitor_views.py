"""The 3D arm view and the joint plots as docks of the main window: built from the robot model (rebuilt when
it changes), following the session's positions on their own timers, and the path preview of the program
being edited; the main window only lays them out."""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QObject, QStandardPaths, Qt, QTimer, Slot
from PySide6.QtWidgets import QDockWidget, QMenu, QVBoxLayout, QWidget

from app.device.session import Session
from app.editor.path_preview import PathPreview
from app.ui import settings as keys
from app.ui.context import StudioContext
from app.ui.layouts import scrolling
from app.widgets.arm_view import ArmView, CameraPreset
from app.widgets.elided_label import ElidedLabel
from app.widgets.pulse_plot import PulsePlot, limits_in_pulses

if TYPE_CHECKING:
    from app.ui.main_window import MainWindow

FOLLOW_MS = 33  # the arm view reads the latest position at ~30 Hz (it glides between readings itself)


class ArmPanel(QWidget):
    """The arm view with a line below it saying whether the position shown is live or since when stale."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.view = ArmView(self)
        self.view.setObjectName("arm_view")
        self.position_state = ElidedLabel(parent=self)
        self.position_state.setObjectName("arm_position_state")
        column = QVBoxLayout(self)
        column.setContentsMargins(0, 0, 0, 0)
        column.setSpacing(2)
        column.addWidget(self.view, 1)
        column.addWidget(self.position_state)


class ShownPositionAge:
    """Since when the newest reading the views show is no longer current (wall time; None: live). The
    session's own staleness while it holds that reading; once it has forgotten it (a reconnect, a soft
    reset), while the views still show it: the staleness seen last, else the time of that reading."""

    def __init__(self, session: Session, wall_offset: float) -> None:
        self._session = session
        self._wall_offset = wall_offset  # the session's monotonic seconds + this = the wall clock
        self._stale_seen: float | None = None
        self._read_at: float | None = None  # monotonic: the newest whole reading seen

    def stale_since(self) -> float | None:
        positions = self._session.positions
        if positions.complete:
            self._stale_seen, self._read_at = positions.stale_since, positions.time
            return positions.stale_since
        if self._stale_seen is not None:
            return self._stale_seen
        latest = self._session.history.latest()
        read_at = max(self._read_at or -math.inf, latest[0] if latest is not None else -math.inf)
        return None if read_at == -math.inf else read_at + self._wall_offset

    def held_until(self) -> float:
        """The session's monotonic time up to which the newest reading holds (inf: it still does): the
        plots' `held_until`."""
        since = self.stale_since()
        return math.inf if since is None else since - self._wall_offset


class ArmFollower(QObject):
    """Puts the session's newest joint positions on the arm view on a timer while `active` (no signal per
    reading), and says under it whether they are live, stale (since when) or not read yet."""

    def __init__(
        self, context: StudioContext, panel: ArmPanel, age: ShownPositionAge, parent: QObject | None = None
    ) -> None:
        super().__init__(parent)
        self._context = context
        self._panel = panel
        self._age = age
        self._shown: tuple[int | None, ...] | None = None
        self._drawn = False  # a reading has been put on the view (it keeps it, also across rebuilds)
        self._timer = QTimer(self)
        self._timer.setInterval(FOLLOW_MS)
        self._timer.timeout.connect(self.follow)
        context.robot.changed.connect(self.rebuild)
        self.rebuild()
        self._timer.start()

    @Slot(bool)
    def set_active(self, active: bool) -> None:
        """Follow only while the view can be seen (a dock behind another tab costs nothing)."""
        if active:
            self._timer.start()
            self.follow()
        else:
            self._timer.stop()

    @Slot()
    def rebuild(self) -> None:
        """The parameters changed: the arm is built anew and the position read again in their degrees."""
        robot = self._context.robot
        self._panel.view.set_kinematics(robot.kinematics, robot.parameters)
        self._shown = None
        self.follow()

    @Slot()
    def follow(self) -> None:
        positions = self._context.session.positions
        if positions.complete and positions.pulses != self._shown:
            degrees = positions.degrees(self._context.robot.parameters)
            joints = [float(d) for d in degrees if d is not None]
            self._panel.view.set_joints(joints, animate=self._shown is not None)  # jumps to a first reading
            self._shown = positions.pulses
            self._drawn = True
        # A reading forgotten by the session (a reconnect) still stands on the view: stale, not "not read".
        self._show_state(positions.complete or self._drawn, self._age.stale_since())

    def known_joints(self) -> tuple[float, ...] | None:
        """Where the session last read the arm (°, J1…J6), None until all six are known: where the path
        preview starts (stale or live: the last place known beats the power-on pose)."""
        positions = self._context.session.positions
        if not positions.complete:
            return None
        return tuple(float(d) for d in positions.degrees(self._context.robot.parameters) if d is not None)

    def _show_state(self, known: bool, stale_since: float | None) -> None:
        if not known:
            text = self.tr("Position: not read from the controller")
        elif stale_since is not None:
            when = time.strftime("%H:%M:%S", time.localtime(stale_since))
            text = self.tr("Position stale since {time}: the arm may have moved since").format(time=when)
        else:
            text = self.tr("Position: live")
        label = self._panel.position_state
        if label.text() != text:
            label.setText(text)
            label.setStyleSheet("color: #b26a00;" if known and stale_since is not None else "")


class MonitorViews(QObject):
    """The Arm and Plots docks of `window` (in `window.docks` as `arm_dock` and `plot_dock`), the follower
    of the live position, and the path preview of the current program tab."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self._window = window
        context = window.context
        self.arm_panel = ArmPanel(window)
        self.arm_view = self.arm_panel.view
        self.plot = PulsePlot(context.session.history, window)
        self.position_age = ShownPositionAge(context.session, self.plot.wall_offset)
        self.plot.set_held_until(self.position_age.held_until)
        self.plot.export.folder = self._export_folder()
        self.follower = ArmFollower(context, self.arm_panel, self.position_age, self)
        self.preview = PathPreview(
            self.arm_view, context.robot.parameters, self, start_joints=self.follower.known_joints
        )
        right, bottom = Qt.DockWidgetArea.RightDockWidgetArea, Qt.DockWidgetArea.BottomDockWidgetArea
        self.arm_dock = self._add_dock(self.tr("Arm"), "arm_dock", self.arm_panel, right)
        self.plot_dock = self._add_dock(self.tr("Plots"), "plot_dock", self.plot, bottom)
        # Both work only while the Arm dock can be seen (a dry run holds the interpreter as it runs): the dock
        # says so when the window is shown and whenever it comes in front or goes behind another tab.
        self.follower.set_active(False)
        self.preview.set_active(False)
        self.arm_dock.visibilityChanged.connect(self.follower.set_active)
        self.arm_dock.visibilityChanged.connect(self.preview.set_active)
        context.robot.changed.connect(self._share_parameters)
        window.documents.current_changed.connect(self._follow_document)
        window.position_panel.teach.point_taught.connect(self.preview.show_taught)
        self.arm_view.software_renderer_wanted.connect(self._use_software_opengl)
        self.plot.exported.connect(self._on_plot_exported)
        self.plot.export_failed.connect(self._on_plot_export_failed)
        self.camera_menu = self._camera_menu()
        self._share_parameters()
        self._follow_document(None)

    def _add_dock(self, title: str, name: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self._window)
        dock.setObjectName(name)
        dock.setWidget(scrolling(widget))  # as every dock: it scrolls rather than squeezing the window
        self._window.addDockWidget(area, dock)
        self._window.docks[name] = dock
        return dock

    def _camera_menu(self) -> QMenu:
        """The View menu's Arm camera entries: the presets and Fit, as the view's own buttons."""
        menu = QMenu(self.tr("Arm &camera"), self._window)
        names = {
            CameraPreset.FRONT: self.tr("&Front"),
            CameraPreset.SIDE: self.tr("&Side"),
            CameraPreset.TOP: self.tr("&Top"),
            CameraPreset.ISO: self.tr("&Iso"),
        }
        for preset, name in names.items():
            action = menu.addAction(name)
            action.triggered.connect(lambda _checked=False, chosen=preset: self.show_camera(chosen))
        menu.addAction(self.tr("Fit the arm and the &path"), self.show_fit)
        return menu

    def show_camera(self, preset: CameraPreset) -> None:
        self.arm_dock.show()
        self.arm_dock.raise_()
        self.arm_view.set_camera(preset)

    @Slot()
    def show_fit(self) -> None:
        self.arm_dock.show()
        self.arm_dock.raise_()
        self.arm_view.fit()

    @Slot()
    def _use_software_opengl(self) -> None:
        self._window.context.settings.set(keys.SOFTWARE_OPENGL, True)
        self.arm_view.software_button.setEnabled(False)
        self.arm_view.software_button.setText(self.tr("The software renderer is used from the next start"))

    def _export_folder(self) -> Path:
        """Where the plot's export dialogs start: the folder of the last export, else the user's Documents."""
        saved = self._window.context.settings.get(keys.EXPORT_FOLDER)
        if saved and Path(saved).is_dir():
            return Path(saved)
        return Path(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.DocumentsLocation))

    @Slot(object)
    def _on_plot_exported(self, path: Path) -> None:
        self._window.statusBar().showMessage(self.tr("Plot exported to {file}").format(file=path), 15_000)
        folder = Path(path).parent.resolve()
        self._window.context.settings.set(keys.EXPORT_FOLDER, str(folder))
        self.plot.export.folder = folder

    @Slot(str)
    def _on_plot_export_failed(self, reason: str) -> None:
        self._window.statusBar().showMessage(reason, 30_000)  # it names the file and the error

    def _share_parameters(self) -> None:
        params = self._window.context.robot.parameters
        self.plot.set_limits(limits_in_pulses(params))
        self.preview.set_parameters(params)

    @Slot(object)
    def _follow_document(self, _document: object) -> None:
        self.preview.set_editor(self._window.documents.current_editor())
