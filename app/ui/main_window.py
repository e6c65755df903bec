"""The main window: lays out the connect bar, the workspace (tabs of documents), the docks, menus and the
status bar, and forwards; each panel is its own module, the named layouts are layouts.py's."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QByteArray, Qt, Slot
from PySide6.QtGui import QAction, QCloseEvent, QKeySequence
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QMainWindow,
    QMessageBox,
    QVBoxLayout,
    QWidget,
)

from app import __version__
from app.device.events import InternalError, JobFinished, JobKind
from app.device.messages import Mode
from app.editor.autosave import Autosave, RestoreOffer
from app.editor.documents import DocumentTabs, RecentFiles
from app.editor.problems_panel import ProblemsPanel
from app.editor.program_editor import ProgramEditor
from app.ui import settings as keys
from app.ui.connect_bar import ConnectBar
from app.ui.connection_controller import ConnectionController
from app.ui.connection_status import ConnectionStatus
from app.ui.console_panel import ConsolePanel
from app.ui.context import StudioContext
from app.ui.controller_parameters import ControllerParameterReader
from app.ui.device_panel import DevicePanel
from app.ui.escape_stop import EscapeStop
from app.ui.jog_panel import JogPanel
from app.ui.language import message_language
from app.ui.layouts import LayoutSwitcher, first_size, scrolling
from app.ui.parameter_source_label import ParameterSourceLabel
from app.ui.position_panel import PositionPanel
from app.ui.run_monitor import RunMonitor, RunToolbar
from app.ui.safety_panel import SafetyPanel
from app.ui.slot_actions import SlotActions
from app.ui.speed_panel import SpeedPanel
from app.ui.teach_action import insert_taught_line
from app.ui.try_on_simulator import TryOnSimulator
from app.ui.user_folders import data_folder
from app.widgets.elided_label import ElidedLabel
from app.widgets.mode_buttons import mode_name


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
        self.run_monitor = RunMonitor(context.bridge, self._running_editor, self)
        pause, resume = self.device_panel.pause, self.device_panel.resume
        stop = self.mode_buttons.button(Mode.IDLE)  # leaves run mode: pause, then 0x10 until idle
        self.run_toolbar = RunToolbar(pause, resume, stop, self.run_monitor, central)
        column.insertWidget(column.indexOf(self.documents), self.run_toolbar)
        self.trial: TryOnSimulator | None = None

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

        self.layouts = LayoutSwitcher(self, self.docks, context.settings)
        self._build_menus()
        self.speed_panel.speed_confirmed.connect(self.jog_panel.set_speed_values)
        self.position_panel.line_taught.connect(self._insert_taught_line)
        self.connection.disconnecting.connect(self.jog_panel.stop_all_motion)
        self.device_panel.servo_changed.connect(self._show_servo)
        self.device_panel.estop_sent.connect(self._show_emergency_stop)
        self._estop_text = ""
        context.robot.changed.connect(self._show_safety)
        context.robot.changed.connect(self._share_parameters)
        self.documents.current_changed.connect(self._follow_document)
        self.autosave.failed.connect(self._show_autosave_failure)
        self._failure_shown: tuple[JobKind, str] | None = None  # the job failure the status bar shows
        context.bridge.job_finished.connect(self._on_job_finished)
        context.bridge.internal_error.connect(self._show_internal_error)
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
    def _action(self, text: str, slot, shortcut: QKeySequence | str | None = None) -> QAction:
        action = QAction(text, self)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        action.triggered.connect(slot)
        return action

    def _build_menus(self) -> None:
        bar = self.menuBar()
        file_menu = bar.addMenu(self.tr("&File"))
        docs = self.documents
        file_menu.addAction(self._action(self.tr("&New"), docs.new_tab, QKeySequence.StandardKey.New))
        file_menu.addAction(self._action(self.tr("&Open…"), docs.open_dialog, QKeySequence.StandardKey.Open))
        file_menu.addMenu(docs.recent_menu)
        file_menu.addAction(self._action(self.tr("&Save"), docs.save_current, QKeySequence.StandardKey.Save))
        file_menu.addAction(self._action(self.tr("Save &as…"), docs.save_current_as, "Ctrl+Shift+S"))
        file_menu.addAction(self._action(self.tr("&Close tab"), docs.close_current, "Ctrl+W"))
        file_menu.addSeparator()
        file_menu.addAction(self._action(self.tr("Use a &parameter file…"), self.parameter_reader.open_file))
        file_menu.addAction(self._action(self.tr("&Quit"), self.close, QKeySequence.StandardKey.Quit))

        connection = bar.addMenu(self.tr("&Connection"))
        connection.addAction(self._action(self.tr("&Connect / disconnect"), self.connect_bar.button.click,
                                          "Ctrl+K"))  # fmt: skip
        connection.addAction(self._action(self.tr("&Refresh ports"), self.connect_bar.scanner.scan, "F5"))
        auto = self._action(self.tr("Reconnect &automatically"), self.connection.set_auto_reconnect)
        auto.setCheckable(True)
        auto.setChecked(self.connection.reconnector.enabled)
        connection.addAction(auto)

        controller = bar.addMenu(self.tr("C&ontroller"))
        self.estop_action = self._action(self.tr("&Emergency stop"), self.device_panel.emergency_stop, "Esc")
        # Esc stops the arm wherever the focus is inside the application, also while a question is open.
        self.estop_action.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        self._escape_stop = EscapeStop(
            self.device_panel.emergency_stop, lambda: self._context.session.state.is_open, self
        )
        application = QApplication.instance()
        if application is not None:
            application.installEventFilter(self._escape_stop)
        controller.addAction(self.estop_action)
        controller.addSeparator()
        for index, mode in enumerate(Mode, start=1):
            button = self.mode_buttons.button(mode)
            action = self._action(self.tr("{mode} mode").format(mode=mode_name(mode)), button.click,
                                  f"Ctrl+{index}")  # fmt: skip
            controller.addAction(action)
        controller.addAction(self.position_panel.teach_action)
        self.read_parameters_action = self._action(
            self.tr("&Read the controller's parameters"), self.parameter_reader.read
        )
        controller.addAction(self.read_parameters_action)
        controller.addSeparator()
        controller.addAction(self._action(self.tr("&Pause"), self.device_panel.pause.click, "F7"))
        controller.addAction(self._action(self.tr("C&ontinue"), self.device_panel.resume.click, "F8"))
        self.try_action = self._action(self.tr("&Try on simulator…"), self.try_on_simulator)
        controller.addAction(self.try_action)
        self.run_toolbar.add_action(self.slot_actions.upload_action, self.tr("Upload…"))
        self.run_toolbar.add_action(self.try_action, self.tr("Try on simulator"))

        slots_menu = bar.addMenu(self.tr("&Slots"))
        slots_menu.addActions(self.slot_actions.actions)
        slots_menu.addAction(self.docks["slots_dock"].toggleViewAction())

        self.toolbar = self.addToolBar(self.tr("Connection"))
        self.toolbar.setObjectName("connection_toolbar")
        self.toolbar.addWidget(self.connect_bar)
        self.toolbar.addAction(self.estop_action)
        # In every layout, also where the Device dock with the big button is behind another tab.
        estop_button = self.toolbar.widgetForAction(self.estop_action)
        estop_button.setObjectName("toolbar_emergency_stop")
        estop_button.setStyleSheet(
            "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 4px 10px; }"
        )

        self.layout_toolbar = self.addToolBar(self.tr("Layouts"))
        self.layout_toolbar.setObjectName("layout_toolbar")
        self.view_menu = bar.addMenu(self.tr("&View"))
        for action in self.layouts.actions.values():
            self.layout_toolbar.addAction(action)
            self.view_menu.addAction(action)
        self.layout_toolbar.addAction(self.layouts.reset_action)
        self.view_menu.addAction(self.layouts.reset_action)
        self.view_menu.addSeparator()
        for dock in self.docks.values():
            self.view_menu.addAction(dock.toggleViewAction())

        self.help_menu = bar.addMenu(self.tr("&Help"))
        self.help_menu.addAction(self.console.open_log_folder_action)
        self.help_menu.addAction(self._action(self.tr("&About RobotAnno Studio"), self.show_about))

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

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if not event.ok:
            text = self.tr("{job} failed: {error}")
            error = event.error.pick(message_language())
            message = text.format(job=self._job_name(event.kind), error=error)
            # An emergency stop cancels the jobs under way: their failures must not hide what it sent.
            if self._estop_text and self.statusBar().currentMessage().startswith(self._estop_text):
                message = f"{self._estop_text} {message}"
            # Shown for a while, then gone: a stale failure must not look like the present state.
            self.statusBar().showMessage(message, 15_000)
            self._failure_shown = (event.kind, message)
        elif self._failure_shown == (event.kind, self.statusBar().currentMessage()):
            # A failure still shown is over once a job of its kind succeeds: it must not stand beside a
            # panel's "confirmed" as if it were the present state.
            self.statusBar().clearMessage()

    @Slot(object)
    def _show_internal_error(self, event: InternalError) -> None:
        # Once per kind of failure (faults.py): the window goes on, but the technician should tell support.
        text = self.tr("Internal error in {where}: {error}. The application goes on; the details are logged.")
        self.statusBar().showMessage(text.format(where=event.where, error=event.text), 30_000)

    @Slot(str)
    def _show_emergency_stop(self, text: str) -> None:
        self._estop_text = text
        self.statusBar().showMessage(text, 30_000)

    def _job_name(self, kind: JobKind) -> str:
        return {
            JobKind.CONNECT: self.tr("Connecting"),
            JobKind.RECONNECT: self.tr("Reconnecting"),
            JobKind.MODE_CHANGE: self.tr("The mode change"),
            JobKind.UPLOAD: self.tr("The upload"),
            JobKind.READ_BACK: self.tr("The read-back"),
            JobKind.QUERY: self.tr("The query"),
            JobKind.TEACH: self.tr("Teaching"),
            JobKind.READ_PARAMETERS: self.tr("Reading the controller's parameter file"),
            JobKind.FIRMWARE: self.tr("Asking the firmware version"),
            JobKind.BACKUP: self.tr("The backup"),
            JobKind.RESTORE: self.tr("The restore"),
        }[kind]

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
        self.problems.set_editor(self.documents.current_editor())

    def _running_editor(self, mode: Mode | None) -> ProgramEditor | None:
        """The tab the run monitor follows: the one holding the running file (oq in homing mode, else the run
        file T_0, also called ST), or the current tab where no tab holds it."""
        for slot in ("OQ",) if mode is Mode.HOMING else ("T_0", "ST"):
            document = self.documents.document_for_slot(slot)
            if document is not None:
                return document.editor
        return self.documents.current_editor()

    @Slot()
    def try_on_simulator(self) -> None:
        """The current tab's program on a private simulator, in a window of its own (one at a time)."""
        editor = self.documents.current_editor()
        if editor is None:
            self.statusBar().showMessage(self.tr("Try on simulator: open a program first."), 10_000)
            return
        if self.trial is not None:
            self.trial.shutdown()
            self.trial.deleteLater()
        self.trial = TryOnSimulator(self._context, editor, self)
        self.trial.show()

    @Slot(str)
    def _show_autosave_failure(self, text: str) -> None:
        self.statusBar().showMessage(text, 30_000)

    def offer_restore(self) -> RestoreOffer | None:
        """At start (this the only instance): the buffers a crash or a kill left unsaved, offered back in a
        dialog that does not block the window. None where there are none."""
        if not self.autosave.found:
            return None
        offer = RestoreOffer(self.autosave, self)
        offer.setModal(False)
        offer.show()
        return offer

    def closeEvent(self, event: QCloseEvent) -> None:
        if not self.documents.close_all():  # the user cancelled, or a save failed: the window stays
            event.ignore()
            return
        self.jog_panel.stop_all_motion()  # a held jog never outlives the window
        if self.trial is not None:
            self.trial.shutdown()  # the private simulator's threads end with the window
        self.console.shutdown()
        self.save_layout()
        super().closeEvent(event)
