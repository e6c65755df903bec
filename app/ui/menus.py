"""The main window's menu bar and toolbars, built from its parts: each entry forwards to a part's own slot."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import QObject, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QApplication, QMenu

from app.device.messages import Mode
from app.ui.escape_stop import EscapeStop
from app.widgets.mode_buttons import mode_name

if TYPE_CHECKING:
    from app.ui.main_window import MainWindow


class WindowMenus(QObject):
    """The menus and toolbars of `window`; the actions and bars others reach are kept as attributes."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self._window = window
        bar = window.menuBar()
        self._file_menu(bar.addMenu(self.tr("&File")))
        self._connection_menu(bar.addMenu(self.tr("&Connection")))
        self._controller_menu(bar.addMenu(self.tr("C&ontroller")))
        slots_menu = bar.addMenu(self.tr("&Slots"))
        slots_menu.addActions(window.slot_actions.actions)
        slots_menu.addAction(window.docks["slots_dock"].toggleViewAction())
        self._parameters_menu(bar.addMenu(self.tr("&Parameters")))
        self._toolbars()
        self.view_menu = bar.addMenu(self.tr("&View"))
        for action in window.layouts.actions.values():
            self.layout_toolbar.addAction(action)
            self.view_menu.addAction(action)
        self.layout_toolbar.addAction(window.layouts.reset_action)
        self.view_menu.addAction(window.layouts.reset_action)
        self.view_menu.addSeparator()
        for dock in window.docks.values():
            self.view_menu.addAction(dock.toggleViewAction())
        self.view_menu.addMenu(window.monitor.camera_menu)
        self.help_menu = bar.addMenu(self.tr("&Help"))
        self.help_menu.addAction(window.console.open_log_folder_action)
        self.help_menu.addAction(self._action(self.tr("&About RobotAnno Studio"), window.show_about))

    def _action(
        self, text: str, slot: Callable[..., object], shortcut: QKeySequence | str | None = None
    ) -> QAction:
        # Owned by the window, as a menu entry's shortcut belongs to the window it acts in.
        action = QAction(text, self._window)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        action.triggered.connect(slot)
        return action

    def _file_menu(self, menu: QMenu) -> None:
        docs, window = self._window.documents, self._window
        menu.addAction(self._action(self.tr("&New"), docs.new_tab, QKeySequence.StandardKey.New))
        menu.addAction(self._action(self.tr("&Open…"), docs.open_dialog, QKeySequence.StandardKey.Open))
        menu.addMenu(docs.recent_menu)
        menu.addAction(self._action(self.tr("&Save"), docs.save_current, QKeySequence.StandardKey.Save))
        menu.addAction(self._action(self.tr("Save &as…"), docs.save_current_as, "Ctrl+Shift+S"))
        menu.addAction(self._action(self.tr("&Close tab"), docs.close_current, "Ctrl+W"))
        menu.addSeparator()
        menu.addAction(self._action(self.tr("Use a &parameter file…"), window.parameter_reader.open_file))
        menu.addAction(self._action(self.tr("&Quit"), window.close, QKeySequence.StandardKey.Quit))

    def _parameters_menu(self, menu: QMenu) -> None:
        tabs = self._window.parameter_tabs
        menu.addActions([tabs.open_action, tabs.edit_in_use_action])
        menu.addSeparator()
        menu.addActions([tabs.read_action, tabs.commission_action, tabs.restore_action])

    def _connection_menu(self, menu: QMenu) -> None:
        window = self._window
        menu.addAction(
            self._action(self.tr("&Connect / disconnect"), window.connect_bar.button.click, "Ctrl+K")
        )
        menu.addAction(self._action(self.tr("&Refresh ports"), window.connect_bar.scanner.scan, "F5"))
        auto = self._action(self.tr("Reconnect &automatically"), window.connection.set_auto_reconnect)
        auto.setCheckable(True)
        auto.setChecked(window.connection.reconnector.enabled)
        menu.addAction(auto)

    def _controller_menu(self, menu: QMenu) -> None:
        window = self._window
        device = window.device_panel
        self.estop_action = self._action(self.tr("&Emergency stop"), device.emergency_stop, "Esc")
        # Esc stops the arm wherever the focus is inside the application, also while a question is open.
        self.estop_action.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        self._escape_stop = EscapeStop(
            device.emergency_stop, lambda: window.context.session.state.is_open, window
        )
        application = QApplication.instance()
        if application is not None:
            application.installEventFilter(self._escape_stop)
        menu.addAction(self.estop_action)
        menu.addSeparator()
        for index, mode in enumerate(Mode, start=1):
            button = window.mode_buttons.button(mode)
            action = self._action(self.tr("{mode} mode").format(mode=mode_name(mode)), button.click,
                                  f"Ctrl+{index}")  # fmt: skip
            menu.addAction(action)
        menu.addAction(window.position_panel.teach_action)
        self.read_parameters_action = self._action(
            self.tr("&Read the controller's parameters"), window.parameter_reader.read
        )
        menu.addAction(self.read_parameters_action)
        menu.addSeparator()
        menu.addAction(self._action(self.tr("&Pause"), device.pause.click, "F7"))
        menu.addAction(self._action(self.tr("C&ontinue"), device.resume.click, "F8"))
        self.try_action = self._action(self.tr("&Try on simulator…"), window.try_on_simulator)
        menu.addAction(self.try_action)
        window.run_toolbar.add_action(window.slot_actions.upload_action, self.tr("Upload…"))
        window.run_toolbar.add_action(self.try_action, self.tr("Try on simulator"))

    def _toolbars(self) -> None:
        window = self._window
        self.toolbar = window.addToolBar(self.tr("Connection"))
        self.toolbar.setObjectName("connection_toolbar")
        self.toolbar.addWidget(window.connect_bar)
        self.toolbar.addAction(self.estop_action)
        # In every layout, also where the Device dock with the big button is behind another tab.
        estop_button = self.toolbar.widgetForAction(self.estop_action)
        estop_button.setObjectName("toolbar_emergency_stop")
        estop_button.setStyleSheet(
            "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 4px 10px; }"
        )
        self.layout_toolbar = window.addToolBar(self.tr("Layouts"))
        self.layout_toolbar.setObjectName("layout_toolbar")
