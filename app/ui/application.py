"""The composition root of the GUI: settings, session, bridge, translations and the main window."""

from __future__ import annotations

import math
import sys
from importlib.resources import as_file
from pathlib import Path
from urllib.parse import quote

from PySide6.QtCore import QCoreApplication, QLocale, QSettings, Qt, QTranslator
from PySide6.QtWidgets import QApplication, QMessageBox

from app import __version__
from app.command_line import display_language
from app.device.position_history import MAX_RATE_HZ
from app.device.session import Session, SessionOptions
from app.resources import resource
from app.robot.params.document import vendor_document
from app.ui import settings as keys
from app.ui.app_icon import application_icon
from app.ui.context import StudioContext
from app.ui.error_log import start_error_log
from app.ui.main_window import MainWindow
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import Settings
from app.ui.single_instance import SingleInstance
from app.ui.user_folders import APP_NAME, ORGANISATION, data_folder, log_folder


def simulator_url(state_dir: Path) -> str:
    """The built-in simulated controller, keeping its slots and parameters in the user's data folder."""
    return f"sim://?state={quote(str(state_dir))}"


def install_translator(app: QApplication, lang: str | None) -> QTranslator | None:
    """Chinese from the shipped .qm where the user's display language (or --lang) asks for it; English is
    the source. The command line picks its language by the same function."""
    name = lang or display_language()
    if not name.lower().startswith("zh"):
        QLocale.setDefault(QLocale(QLocale.Language.English, QLocale.Country.UnitedStates))
        return None
    translator = QTranslator(app)
    with as_file(resource("translations/robotanno_zh_CN.qm")) as qm:
        if not translator.load(str(qm)):
            return None
    app.installTranslator(translator)
    QLocale.setDefault(QLocale(QLocale.Language.Chinese, QLocale.Country.China))
    return translator


def wants_software_opengl() -> bool:
    """The technician chose Qt's software OpenGL for the 3D view (it takes effect only before the
    QApplication exists, hence read from the store directly)."""
    return Settings(QSettings(ORGANISATION, APP_NAME)).get(keys.SOFTWARE_OPENGL)


def create_application(argv: list[str]) -> QApplication:
    # Several GL views in one process need shared contexts, set before the QApplication exists.
    QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)
    if QApplication.instance() is None and wants_software_opengl():
        QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_UseSoftwareOpenGL)
    app = QApplication.instance() or QApplication(argv)
    app.setApplicationName(APP_NAME)
    app.setOrganizationName(ORGANISATION)
    app.setApplicationVersion(__version__)
    app.setStyle("Fusion")  # the same look on every Windows PC and in our screenshots
    app.setWindowIcon(application_icon())  # every window's, and the taskbar's
    return app  # type: ignore[return-value]


def build_context(settings: Settings | None = None) -> StudioContext:
    """Settings, session and its bridge, and the robot model from the vendor's parameter file."""
    example = vendor_document()
    params = example.parameters()
    bridge = SessionBridge()
    settings = settings or Settings()
    session = Session(bridge.post, session_options(settings), parameters=params)
    robot = RobotModel(params, document=example)

    def share_parameters() -> None:  # the session picks its emergency stop by them
        session.parameters = robot.parameters

    robot.changed.connect(share_parameters)
    return StudioContext(session, bridge, settings, robot)


def session_options(settings: Settings) -> SessionOptions:
    """The session's position polling as the settings have it (a rate out of 1–50 Hz is brought into it)."""
    hz = settings.get(keys.POSITION_POLL_HZ)
    hz = min(max(hz, 1.0), MAX_RATE_HZ) if math.isfinite(hz) else SessionOptions().position_hz
    return SessionOptions(position_hz=hz, poll_positions_in_programs=settings.get(keys.POSITIONS_IN_PROGRAMS))


def build_window(
    context: StudioContext, connect: str | None = None, autosave_folder: Path | None = None
) -> MainWindow:
    """The window for a context; connects at once where `connect` names a URL (`sim://`: the built-in
    simulated controller with its state in the user's data folder). Unsaved programs are autosaved to
    `autosave_folder` (default: `autosave` in the data folder)."""
    state = data_folder() / "simulator"
    state.mkdir(parents=True, exist_ok=True)
    sim_url = simulator_url(state)
    window = MainWindow(context, sim_url, autosave_folder)
    context.bridge.setParent(window)
    context.robot.setParent(window)
    if connect:
        encoding = context.settings.get(keys.ENCODING)
        if connect.rstrip("/") in ("sim:", "sim"):
            window.connection.connect_port(window.connect_bar.offered()[0], encoding)
        else:
            window.connection.connect_named(connect, encoding)
    return window


def run_gui(connect: str | None = None, lang: str | None = None) -> int:
    app = create_application(sys.argv)
    install_translator(app, lang)
    instance = SingleInstance(data_folder())
    if not instance.claim():
        return _already_running(instance)
    instance.listen()  # before the window is built: a second start meanwhile waits for its answer
    error_log = start_error_log(log_folder())
    context = build_context()
    window = build_window(context, connect)
    instance.show_on_request(window)
    window.show()
    # Only now, this the one instance holding the lock: whatever is in the autosave folder was left by a
    # run that ended without saving (a crash or a kill), never by a window still open.
    window.offer_restore()
    try:
        return app.exec()
    finally:
        context.session.close()
        instance.release()
        if error_log is not None:
            error_log.stop()


def _already_running(instance: SingleInstance) -> int:
    """A second start: the first window comes to the front, and this one ends (0) with a word; 1 where the
    first did not answer."""
    raised = instance.ask_to_raise()
    text = instance.already_running(raised)
    if sys.stdout is not None:
        print(text)
    elif not raised:  # started without a console (the gui-script on Windows): a box, or nothing is seen
        QMessageBox.warning(None, APP_NAME, text)
    return 0 if raised else 1
