"""The main window: lays out the connect bar, the workspace (tabs of documents), the docks, menus and the
status bar, and forwards; each panel is its own module, the named layouts are layouts.py's, the menus and
toolbars menus.py's, the status bar's word on jobs job_messages.py's."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QByteArray, Qt, Slot
from PySide6.QtGui import QCloseEvent
from PySide6.QtWidgets import (
    QDockWidget,
    QMainWindow,
    QMessageBox,
    QVBoxLayout,
    QWidget,
)

from app import __version__
from app.device.messages import Mode
from app.editor.autosave import Autosave, RestoreOffer, offer_restore
from app.editor.documents import DocumentTabs, RecentFiles
from app.editor.problems_panel import ProblemsPanel
from app.ui import settings as keys
from app.ui.connect_bar import ConnectBar
from app.ui.connection_controller import ConnectionController
from app.ui.connection_status import ConnectionStatus
from app.ui.console_panel import ConsolePanel
from app.ui.context import StudioContext
from app.ui.controller_parameters import ControllerParameterReader
from app.ui.device_panel import DevicePanel
from app.ui.job_messages import JobMessages
from app.ui.jog_panel import JogPanel
from app.ui.layouts import LayoutSwitcher, first_size, scrolling
from app.ui.menus import WindowMenus
from app.ui.monitor_views import MonitorViews
from app.ui.parameter_source_label import ParameterSourceLabel
from app.ui.parameters.parameter_tabs import build_parameter_tabs
from app.ui.position_panel import PositionPanel
from app.ui.run_monitor import RunMonitor, RunToolbar, running_editor
from app.ui.safety_panel import SafetyPanel
from app.ui.slot_actions import SlotActions
from app.ui.speed_panel import SpeedPanel
from app.ui.teach_action import insert_taught_line
from app.ui.try_on_simulator import TrialLauncher, TryOnSimulator
from app.ui.user_folders import data_folder
from app.widgets.elided_label import ElidedLabel


class MainWindow(QMainWindow):
    def __init__(
        self, context: StudioContext, simulator_url: str, autosave_folder: Path | None = None
    ) -> None:
        super().__init__()
        self._context = context
        self.setWindowTitle(self.tr("RobotAnno Studio"))
        self.setObjectName("main_window")
        self.resize(first_size(self.screen().availableGeometry().size()))  # a saved geometry wins

        self.connect_bar = ConnectBar(simulator_url, self)
        self.status = ConnectionStatus(self)
        central = QWidget(self)
        column = QVBoxLayout(central)
        column.setContentsMargins(0, 0, 0, 0)
        self.connection = ConnectionController(context, self.connect_bar, self.status, central)
        column.addWidget(self.connection.banner)
        # The workspace: tabs of documents (programs now; parameter files, the arm view, plots later).
        recent = RecentFiles(lambda: context.settings.get(keys.RECENT_FILES),
                             lambda paths: context.settings.set(keys.RECENT_FILES, paths))  # fmt: skip
        self.documents = DocumentTabs(recent, central)
        # Esc closes a find bar only where it cannot be needed to stop the arm: no controller, or one known
        # to be idle (nothing moves in idle mode); in any other mode, or one not known, Esc stops.
        self.documents.find_closes_on_escape = lambda: (
            not context.session.state.is_open or context.session.mode is Mode.IDLE
        )
        self.documents.set_parameters(context.robot.parameters)
        self.documents.new_document()
        self.documents.drops.watch(self)  # files dropped anywhere on the window open
        self.autosave = Autosave(self.documents, autosave_folder or data_folder() / "autosave", self)
        column.addWidget(self.documents, 1)
        self.setCentralWidget(central)

        self.device_panel = DevicePanel(context, self)
        self.mode_buttons = self.device_panel.mode_buttons
        self.safety_panel = SafetyPanel(context, self)
        left, right = Qt.DockWidgetArea.LeftDockWidgetArea, Qt.DockWidgetArea.RightDockWidgetArea
        self.docks: dict[str, QDockWidget] = {}
        self.jog_panel = JogPanel(context, self)
        self.speed_panel = SpeedPanel(context, self)
        self.position_panel = PositionPanel(context, self)
        self._add_dock(self.tr("Device"), "device_dock", self.device_panel, left)
        self._add_dock(self.tr("Jog"), "jog_dock", self.jog_panel, left)
        self._add_dock(self.tr("Position"), "position_dock", self.position_panel, right)
        self._add_dock(self.tr("Speed"), "speed_dock", self.speed_panel, right)
        self._add_dock(self.tr("Safety"), "safety_dock", self.safety_panel, right)
        self.console = ConsolePanel(context, self)
        self.console.confirm_motion = self.device_panel.motion_confirmed  # !RUN asks as the Run button does
        bottom = Qt.DockWidgetArea.BottomDockWidgetArea
        self._add_dock(self.tr("Console"), "console_dock", self.console, bottom)
        self.problems = ProblemsPanel(self)
        self.problems.set_editor(self.documents.current_editor())
        self._add_dock(self.tr("Problems"), "problems_dock", self.problems, bottom)
        # Uploads, read-backs, the slot manager and backups; what this PC wrote where is kept in slots.json.
        self.slot_actions = SlotActions(context, self.documents, data_folder() / "slots.json",
                                        data_folder() / "backups", lambda: self.parameter_reader.firmware,
                                        self)  # fmt: skip
        self._add_dock(self.tr("Slots"), "slots_dock", self.slot_actions.manager, right)
        self.tabifyDockWidget(self.docks["console_dock"], self.docks["problems_dock"])
        self.tabifyDockWidget(self.docks["speed_dock"], self.docks["safety_dock"])
        self.docks["speed_dock"].raise_()
        # The run monitor: the running program's tab follows the echoed lines; its toolbar above the tabs.
        self.run_monitor = RunMonitor(context.bridge, lambda mode: running_editor(self.documents, mode), self)
        pause, resume = self.device_panel.pause, self.device_panel.resume
        stop = self.mode_buttons.button(Mode.IDLE)  # leaves run mode: pause, then 0x10 until idle
        self.run_toolbar = RunToolbar(pause, resume, stop, self.run_monitor, central)
        column.insertWidget(column.indexOf(self.documents), self.run_toolbar)
        self.trials = TrialLauncher(context, self.documents, self)

        # Elided where the window is narrow: a status text never widens the window.
        self._servo = ElidedLabel(parent=self)
        self._servo.setObjectName("servo_state")
        self._safety = ElidedLabel(parent=self)
        self._safety.setObjectName("safety_summary")
        self.parameter_reader = ControllerParameterReader(context, self)
        self.parameter_source = ParameterSourceLabel(context.robot, self.parameter_reader, self)
        self.statusBar().addPermanentWidget(self.status)
        self.statusBar().addPermanentWidget(self.documents.encoding_box)
        self.statusBar().addPermanentWidget(self.parameter_source)
        self.statusBar().addPermanentWidget(self._servo)
        self.statusBar().addPermanentWidget(self._safety)
        # A message is cut at the status bar's edge: the whole of it stays readable in the tooltip.
        self.statusBar().messageChanged.connect(self._show_message_tooltip)

        # Parameter files as tabs beside the programs, with the controller's side (read, compare, commission).
        self.parameter_tabs = build_parameter_tabs(self)
        # The 3D arm view (with the path preview of the program tab) and the joint plots, as docks.
        self.monitor = MonitorViews(self)
        self.layouts = LayoutSwitcher(self, self.docks, context.settings)
        menus = WindowMenus(self)
        self.estop_action, self.read_parameters_action = menus.estop_action, menus.read_parameters_action
        self.try_action, self.view_menu, self.help_menu = menus.try_action, menus.view_menu, menus.help_menu
        self.toolbar, self.layout_toolbar = menus.toolbar, menus.layout_toolbar
        self.speed_panel.speed_confirmed.connect(self.jog_panel.set_speed_values)
        self.position_panel.line_taught.connect(self._insert_taught_line)
        self.connection.disconnecting.connect(self.jog_panel.stop_all_motion)
        self.device_panel.servo_changed.connect(self._show_servo)
        context.robot.changed.connect(self._show_safety)
        context.robot.changed.connect(self._share_parameters)
        self.documents.current_changed.connect(self._follow_document)
        self.autosave.failed.connect(self._show_autosave_failure)
        self.job_messages = JobMessages(context.bridge, self.statusBar(), self)
        self.device_panel.estop_sent.connect(self.job_messages.show_emergency_stop)
        context.bridge.mode_changed.connect(self.status.show_mode)
        context.bridge.health_changed.connect(self.status.show_health)
        self._show_servo(None)
        self._show_safety()
        self._restore_layout()

    @property
    def context(self) -> StudioContext:
        return self._context

    # --- layout ---------------------------------------------------------------------------------
    def _add_dock(self, title: str, name: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(name)
        dock.setWidget(scrolling(widget))  # a short dock scrolls its panel rather than squeezing it
        self.addDockWidget(area, dock)
        self.docks[name] = dock
        return dock

    def _restore_layout(self) -> None:
        geometry = self._context.settings.get(keys.WINDOW_GEOMETRY)
        if geometry:
            self.restoreGeometry(QByteArray(geometry))
        self.layouts.restore()

    def save_layout(self) -> None:
        settings = self._context.settings
        settings.set(keys.WINDOW_GEOMETRY, bytes(self.saveGeometry().data()))
        self.layouts.save()
        settings.sync()

    # --- menus ----------------------------------------------------------------------------------
    @Slot()
    def show_about(self) -> None:
        firmware = self.parameter_reader.firmware or self.tr("not known (not connected, or not answered)")
        text = self.tr("RobotAnno Studio {version}\nKinematics: {backend}\nController firmware: {firmware}")
        QMessageBox.about(
            self,
            self.tr("About RobotAnno Studio"),
            text.format(version=__version__, backend=self._context.robot.kinematics.name, firmware=firmware),
        )

    # --- status bar -----------------------------------------------------------------------------
    @Slot(str)
    def _show_message_tooltip(self, message: str) -> None:
        self.statusBar().setToolTip(message)

    @Slot(object)
    def _show_servo(self, on: bool | None) -> None:
        text = {None: self.tr("Servo: unknown"), True: self.tr("Servo: on"), False: self.tr("Servo: off")}[on]
        self._servo.setText(text)

    @Slot()
    def _show_safety(self) -> None:
        self._safety.setText(self.safety_panel.summary())
        self._safety.setStyleSheet("color: #b26a00;" if self._context.robot.guard.active else "")

    @Slot(str)
    def _insert_taught_line(self, line: str) -> None:
        editor = self.documents.current_editor() or self.documents.new_document().editor
        insert_taught_line(editor.view, line)

    # --- documents ------------------------------------------------------------------------------
    @Slot()
    def _share_parameters(self) -> None:
        self.documents.set_parameters(self._context.robot.parameters)

    @Slot(object)
    def _follow_document(self, _document: object) -> None:
        self.problems.set_editor(self.documents.current_editor() or self.parameter_tabs.current_page())

    @property
    def trial(self) -> TryOnSimulator | None:
        return self.trials.trial

    @Slot()
    def try_on_simulator(self) -> None:
        self.trials.launch()

    @Slot(str)
    def _show_autosave_failure(self, text: str) -> None:
        self.statusBar().showMessage(text, 30_000)

    def offer_restore(self) -> RestoreOffer | None:
        return offer_restore(self.autosave, self)

    def closeEvent(self, event: QCloseEvent) -> None:
        # The user cancelled, or a save failed: the window stays.
        if not (self.parameter_tabs.close_all() and self.documents.close_all()):
            event.ignore()
            return
        self.jog_panel.stop_all_motion()  # a held jog never outlives the window
        self.trials.shutdown()  # the private simulator's threads end with the window
        self.console.shutdown()
        self.save_layout()
        super().closeEvent(event)
