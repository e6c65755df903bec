"""Take the README's screenshots: the real window, connected to the simulated controller and jogged to a
pose, rendered on the display Qt is given (run under `xvfb-run -a -s "-screen 0 1366x768x24"`; `laptop`
as the argument takes the 1366x768 one alone, `monitor` the 3D view with a path and the plots). Writes
docs/screenshots/*.png. The Chinese one needs a CJK font (Debian: fonts-wqy-microhei).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication

from app.device.messages import Mode
from app.device.ports import PortInfo
from app.ui.application import build_context, build_window, create_application, install_translator
from app.ui.settings import Settings

OUT = Path(__file__).resolve().parents[1] / "docs" / "screenshots"
POSE = {1: 30.0, 2: -20.0, 3: -60.0, 4: 15.0, 5: -80.0, 6: 45.0}


def settle(app: QApplication, seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        time.sleep(0.01)


def close(window) -> None:
    for document in window.documents.documents():
        document.set_unsaved(False)  # the taught lines: no question about saving them
    window.close()


def shoot(lang: str, name: str) -> None:
    app = create_application(sys.argv)
    translator = install_translator(app, lang)
    with tempfile.TemporaryDirectory() as home:
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.resize(1400, 900)
        window.show()
        sim = window.connect_bar.offered()[0]
        window.connection.connect_port(PortInfo(f"sim://?state={home}", sim.description), "gbk")
        settle(app, 1.0)
        context.session.set_mode(Mode.DEBUG).result(10)  # after the parameter read-back on connect
        context.session.move_joints(POSE)
        settle(app, 6.0)  # the simulator moves in real time here
        window.speed_panel.read_from_controller()
        window.position_panel.teach.action.trigger()
        settle(app, 1.5)
        OUT.mkdir(parents=True, exist_ok=True)
        window.grab().save(str(OUT / name))
        close(window)
        context.session.close()
    if translator is not None:
        app.removeTranslator(translator)
    print(OUT / name)


def shoot_parameter_choice(name: str) -> None:
    """A controller whose parameter file has an error: the choice it leaves, the example named in amber."""
    from app.robot.params.document import vendor_document

    app = create_application(sys.argv)
    with tempfile.TemporaryDirectory() as home:
        doc = vendor_document()
        doc.set("_sLp1", -200)  # J2's positive soft limit below its negative one (R012)
        (Path(home) / "slots").mkdir()
        (Path(home) / "slots" / "INI.slot").write_bytes(b"Parameter.ini\n" + doc.body_bytes())
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.resize(1366, 768)
        window.show()
        window.connection.connect_port(PortInfo(f"sim://?state={home}", "Simulated controller"), "gbk")
        end = time.monotonic() + 10
        while window.parameter_reader.choice_dialog is None and time.monotonic() < end:
            settle(app, 0.1)
        settle(app, 0.5)
        app.primaryScreen().grabWindow(0).save(str(OUT / name))
        close(window)
        context.session.close()
    print(OUT / name)


def shoot_laptop(name: str) -> None:
    """The window as a 1366x768 laptop shows it (run under `-screen 0 1366x768x24`): the client area left
    by the title bar and the taskbar, the default layout, connected and jogged to a pose."""
    app = create_application(sys.argv)
    with tempfile.TemporaryDirectory() as home:
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.move(0, 0)
        window.resize(1366, 697)
        window.show()
        window.connection.connect_port(PortInfo(f"sim://?state={home}", "Simulated controller"), "gbk")
        settle(app, 1.0)
        context.session.set_mode(Mode.DEBUG).result(10)
        context.session.move_joints(POSE)
        settle(app, 6.0)
        window.position_panel.teach.action.trigger()
        settle(app, 1.5)
        grab_window(app, window, name)
        close(window)
        context.session.close()


def shoot_editor(name: str) -> None:
    """The Program layout at 1366x768 (run under `-screen 0 1366x768x24`): the vendor's loop example in an
    editor tab, coloured, its full-width colons underlined and listed in Problems."""
    from app.ui.layouts import Layout

    app = create_application(sys.argv)
    example = Path(__file__).resolve().parents[1] / "tests" / "program" / "data" / "vendor_c_loop_4.txt"
    with tempfile.TemporaryDirectory() as home:
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.move(0, 0)
        window.resize(1366, 697)
        window.show()
        window.layouts.switch_to(Layout.PROGRAM)
        window.documents.open_file(example)
        window.connection.connect_port(PortInfo(f"sim://?state={home}", "Simulated controller"), "gbk")
        settle(app, 2.0)
        window.docks["problems_dock"].raise_()
        editor = window.documents.current_editor()
        editor.view.go_to_line(4)
        settle(app, 1.0)
        grab_window(app, window, name)
        close(window)
        context.session.close()


def shoot_parameters(name: str, dialog_name: str) -> None:
    """The parameter form at 1366x768: the controller's file opened from the Parameters menu, J2's positive
    soft limit widened (risky, marked amber) and a full-width digit typed into _vp (R003 on its field); then
    the commissioning dialog's review of a widened limit and a flipped motor."""
    from app.ui.layouts import Layout
    from app.ui.user_folders import DATA_FOLDER_VARIABLE

    app = create_application(sys.argv)
    with tempfile.TemporaryDirectory() as home:
        # The commissioning's backup goes to a data folder of its own, not the user's (its path is shown).
        os.environ[DATA_FOLDER_VARIABLE] = str(Path(home) / "data")
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.move(0, 0)
        window.resize(1366, 697)
        window.show()
        window.layouts.switch_to(Layout.PROGRAM)
        window.connection.connect_port(PortInfo(f"sim://?state={home}", "Simulated controller"), "gbk")
        settle(app, 2.0)
        page = window.parameter_tabs.edit_in_use()
        assert page is not None
        page.file.set_value("_sLp1", "100")
        page.file.set_value("_vp", "１0")
        page.form.focus_key("_sLp1")  # the soft-limit group in view, J2's widened limit amber
        settle(app, 0.5)
        # The raw view scrolled to _vp's line, its R003 marked there (the form cannot show both at once).
        page.raw.verticalScrollBar().setValue(page.file.document.line_of("_vp") - 6)
        settle(app, 1.0)
        grab_window(app, window, name)
        page.file.set_value("_vp", "10")
        page.file.set_value("_dir6", "1")
        window.parameter_tabs.commission(page)
        settle(app, 4.0)
        dialog = window.parameter_tabs.controller_io.dialog
        if dialog is not None:
            dialog.grab().save(str(OUT / dialog_name))
            print(OUT / dialog_name)
            dialog.reject()
        page.file.set_raw_text(page.file.baseline.text())
        close(window)
        context.session.close()


MONITOR_PROGRAM = """G00 J1=0 J2=0 J3=-90 J4=0 J5=-90 J6=0
G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0
G21 X=200 Y=0 Z=200 A=-180 B=150 C=0 D=0
G22 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0
G23 X=400 Y=0 Z=200 A=-180 B=150 C=300 D=0
G06 DEGREE=300
G21 X=250 Y=-400 Z=700 A=-180 B=150 C=0 D=0
G00 J1=30 J2=-20 J3=-60 J4=15 J5=-80 J6=45
"""


def shoot_monitor(name: str) -> None:
    """The Monitor layout at 1366x768 (run under `-screen 0 1366x768x24`): the arm jogged to a pose and
    back part of the way (a ramp in the plots), a program's path preview in the 3D view (joint moves dashed,
    lines solid, the arc in its colour, an unreachable line red and in Problems), the ghost at the line under
    the cursor."""
    from app.ui.layouts import Layout

    app = create_application(sys.argv)
    with tempfile.TemporaryDirectory() as home:
        settings = Settings(QSettings(str(Path(home) / "settings.ini"), QSettings.Format.IniFormat))
        context = build_context(settings)
        window = build_window(context, None, Path(home) / "autosave")
        window.move(0, 0)
        window.resize(1366, 697)
        window.show()
        window.layouts.switch_to(Layout.MONITOR)
        editor = window.documents.current_editor()
        editor.set_text(MONITOR_PROGRAM)
        window.connection.connect_port(PortInfo(f"sim://?state={home}", "Simulated controller"), "gbk")
        settle(app, 1.0)
        context.session.set_mode(Mode.DEBUG).result(10)
        context.session.move_joints(POSE)
        settle(app, 6.0)
        context.session.move_joints({1: -10.0, 2: 0.0, 3: -80.0})
        settle(app, 4.0)
        editor.view.go_to_line(2)  # the ghost at G20's target
        window.monitor.plot.set_window_minutes(1)
        window.monitor.arm_view.fit()
        settle(app, 1.5)
        grab_window(app, window, name)
        close(window)
        context.session.close()


def grab_window(app: QApplication, window, name: str) -> None:
    frame = window.frameGeometry()
    shot = app.primaryScreen().grabWindow(0, frame.x(), frame.y(), frame.width(), frame.height())
    shot.save(str(OUT / name))
    print(OUT / name)


if __name__ == "__main__":
    if sys.argv[1:] == ["parameters"]:
        shoot_parameters("parameters-1366x768.png", "commission-review.png")
        sys.exit(0)
    if sys.argv[1:] == ["monitor"]:
        shoot_monitor("monitor-1366x768.png")
        sys.exit(0)
    if sys.argv[1:] == ["laptop"]:
        shoot_laptop("main-window-1366x768.png")
        shoot_editor("editor-1366x768.png")
        sys.exit(0)
    shoot_parameter_choice("parameter-choice.png")
    shoot("en", "main-window.png")
    shoot("zh_CN", "main-window-zh.png")
    shoot_laptop("main-window-1366x768.png")
