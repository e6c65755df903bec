"""A StudioContext and main window against the simulated controller, for GUI tests (imported explicitly)."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QSettings

from app.device.events import JobKind
from app.device.messages import Mode
from app.device.ports import PortInfo
from app.device.simulator.controller import SimulatedController
from app.device.simulator.factory import make_controller
from app.device.simulator.options import ClockKind, SimOptions
from app.device.simulator.tcp_server import TcpServer
from app.editor.documents import Choice
from app.ui.application import build_context, build_window, create_application
from app.ui.main_window import MainWindow
from app.ui.settings import Settings


def studio_settings(tmp_path: Path) -> Settings:
    return Settings(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat))


def open_window(qtbot, tmp_path: Path, connect: str | None = None) -> MainWindow:
    """A shown main window with its own settings file; `connect` as `--connect` takes it."""
    create_application([])
    context = build_context(studio_settings(tmp_path))
    window = build_window(context, connect, tmp_path / "autosave")
    # pytest-qt closes the window at teardown before the fixtures' own closing: it must not ask either.
    qtbot.addWidget(window, before_close_func=_forget_unsaved)
    window.show()
    return window


def _forget_unsaved(window: MainWindow) -> None:
    for document in window.documents.documents():
        document.set_unsaved(False)  # a question about unsaved programs would block here (tested on its own)
    window.parameter_tabs.ask_unsaved = lambda _pages: Choice.DISCARD  # and about parameter files


def close_window(window: MainWindow) -> None:
    _forget_unsaved(window)
    window.close()
    window.context.session.close()


def connect_sim(qtbot, window: MainWindow, tmp_path: Path, options: str = "&clock=manual") -> None:
    """Connects the window to `sim://` (state in `tmp_path/sim`) and waits until the jobs the window starts
    on connect are over and the controller idles."""
    port = PortInfo(f"sim://?state={tmp_path / 'sim'}{options}", "Simulated controller")
    window.connection.connect_port(port, "gbk")
    qtbot.waitUntil(lambda: window.mode_buttons.button(Mode.IDLE).isChecked(), timeout=20_000)
    # Jobs run one after another: once this one is done, those submitted on connect are done too.
    window.context.session.submit(JobKind.QUERY, lambda job: None).result(30)
    QCoreApplication.processEvents()  # what those jobs posted to the bridge meanwhile
    buttons = window.mode_buttons
    qtbot.waitUntil(
        lambda: buttons.button(Mode.IDLE).isChecked() and buttons.button(Mode.DEBUG).isEnabled(), timeout=5000
    )


@dataclass
class TcpSimulator:
    """A simulated controller behind a TCP port (`socket://` in the app), set up before a window connects."""

    controller: SimulatedController
    server: TcpServer
    url: str


@contextmanager
def tcp_simulator(state: Path) -> Iterator[TcpSimulator]:
    controller = make_controller(SimOptions(state, ClockKind.WALL))
    server = TcpServer(controller, "127.0.0.1", 0)
    server.start()
    host, port = server.address
    try:
        yield TcpSimulator(controller, server, f"socket://{host}:{port}")
    finally:
        server.stop()
