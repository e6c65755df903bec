"""Read from controller in the parameter form: any file the controller holds opens in a tab, one with
errors too (to be mended there), and the robot model keeps the parameters it uses."""

from __future__ import annotations

from sim_state import parameter_file, sim_state
from studio_fixtures import close_window, connect_sim, open_window
from test_parameter_tabs import _menu_actions

from app.robot.params.validate import validate
from app.ui.controller_parameters import ParameterChoice
from app.ui.robot_model import ParameterOrigin
from app.ui.user_folders import DATA_FOLDER_VARIABLE


def test_read_from_controller_opens_a_file_with_errors_to_be_mended(qtbot, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "data"))
    broken = parameter_file({"_sLp1": -200})  # J2's positive soft limit below its negative one
    sim_state(tmp_path / "sim", broken.body_bytes())
    window = open_window(qtbot, tmp_path)
    try:
        connect_sim(qtbot, window, tmp_path)
        reader = window.parameter_reader
        qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
        reader.choice_button(ParameterChoice.USE_EXAMPLE).click()
        robot = window.context.robot
        in_use = robot.parameters
        _menu_actions(window, "&Parameters")["&Read from controller"].trigger()
        tabs = window.parameter_tabs
        qtbot.waitUntil(lambda: tabs.current_page() is not None, timeout=15_000)
        page = tabs.current_page()
        assert page.file.title == "Controller parameters"
        assert page.file.document.body_bytes() == broken.body_bytes()
        codes = {f.code for f in validate(broken) if f.is_error}
        assert codes and {f.code for f in page.file.findings if f.is_error} == codes
        assert any(page.form.editor(k).marked_error() for k in ("_sLp1", "_sLn1"))
        assert not page.upload_action.isEnabled()
        io = tabs.controller_io
        assert io.read_box is None or not io.read_box.isVisible()
        # Only the form has it: what the application uses is as it was.
        assert robot.source.origin is ParameterOrigin.EXAMPLE and robot.parameters == in_use
    finally:
        close_window(window)


def test_read_from_controller_works_in_debug_mode_and_comes_back_to_it(qtbot, tmp_path, monkeypatch) -> None:
    from app.device.messages import Mode

    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "data"))
    window = open_window(qtbot, tmp_path)
    try:
        connect_sim(qtbot, window, tmp_path)
        session = window.context.session
        session.set_mode(Mode.DEBUG).result(10)
        _menu_actions(window, "&Parameters")["&Read from controller"].trigger()
        tabs = window.parameter_tabs
        qtbot.waitUntil(lambda: tabs.current_page() is not None, timeout=15_000)
        assert tabs.current_page().file.title == "Controller parameters"
        qtbot.waitUntil(lambda: session.mode is Mode.DEBUG, timeout=10_000)  # where the technician was
    finally:
        close_window(window)
