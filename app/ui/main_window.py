"""The main window: lays out the connect bar, the docks and the status bar, and forwards to the session."""

from __future__ import annotations

from PySide6.QtCore import Qt, Slot
from PySide6.QtWidgets import QDockWidget, QLabel, QMainWindow, QPlainTextEdit, QWidget

from app.device.events import JobFinished, SessionState, StateChanged
from app.device.messages import Mode
from app.device.session import Session
from app.ui.connect_bar import ConnectBar
from app.ui.connection_status import ConnectionStatus
from app.ui.device_panel import DevicePanel
from app.ui.session_bridge import SessionBridge


class MainWindow(QMainWindow):
    def __init__(self, session: Session, bridge: SessionBridge, simulator_url: str) -> None:
        super().__init__()
        self._session = session
        self.setWindowTitle(self.tr("RobotAnno Studio"))
        self.setObjectName("main_window")
        self.resize(1100, 700)

        self.connect_bar = ConnectBar(simulator_url, self)
        toolbar = self.addToolBar(self.tr("Connection"))
        toolbar.setObjectName("connection_toolbar")
        toolbar.addWidget(self.connect_bar)

        self.program_text = QPlainTextEdit(self)  # the program editor takes this place in a later issue
        self.program_text.setObjectName("program_text")
        self.program_text.setPlaceholderText(self.tr("Program"))
        self.setCentralWidget(self.program_text)

        self.device_panel = DevicePanel(self)
        self.mode_buttons = self.device_panel.mode_buttons
        self.mode_buttons.set_available(False)
        left = Qt.DockWidgetArea.LeftDockWidgetArea
        self._add_dock(self.tr("Device"), "device_dock", self.device_panel, left)

        self.status = ConnectionStatus(self)
        self.statusBar().addPermanentWidget(self.status)
        self._message = QLabel(self)
        self.statusBar().addWidget(self._message, 1)

        self.connect_bar.connect_requested.connect(self._connect)
        self.connect_bar.disconnect_requested.connect(session.disconnect)
        self.mode_buttons.mode_requested.connect(self._request_mode)
        bridge.state_changed.connect(self._on_state)
        bridge.mode_changed.connect(self.mode_buttons.show_mode)
        bridge.mode_changed.connect(self.status.show_mode)
        bridge.health_changed.connect(self.status.show_health)
        bridge.job_finished.connect(self._on_job_finished)

    def _add_dock(self, title: str, name: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(name)
        dock.setWidget(widget)
        self.addDockWidget(area, dock)
        return dock

    @Slot(str, str)
    def _connect(self, url: str, encoding: str) -> None:
        self.status.show_port(self.connect_bar.ports.currentText())
        self._session.connect(url, encoding)

    @Slot(object)
    def _request_mode(self, mode: Mode) -> None:
        self._session.set_mode(mode)

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self.status.show_state(event)
        self.connect_bar.set_connected(event.state.is_open or event.state is SessionState.CONNECTING)
        self.mode_buttons.set_available(event.state.is_open)
        if event.reason:
            self._message.setText(event.reason)

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if not event.ok:
            text = self.tr("{job} failed: {error}")
            self._message.setText(text.format(job=event.kind.value, error=event.error))
