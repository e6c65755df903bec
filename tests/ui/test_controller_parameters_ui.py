"""The window uses the connected controller's own parameter file, names its source, and lets the
technician choose where it cannot be read, never falling back to the vendor's example silently."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication
from sim_state import parameter_file, sim_state, sim_url
from studio_fixtures import tcp_simulator

from app.device.messages import Mode, TeachForm, TeachPosition
from app.device.ports import PortInfo
from app.device.simulator.controller import SimulatedController
from app.ui.controller_parameters import ParameterChoice
from app.ui.main_window import MainWindow
from app.ui.robot_model import ParameterOrigin

OWN = {"_j2pul": 288000, "_sLp0": 45, "_sLn0": -45, "_rePosJ2": 10}


def _connect(qtbot, window: MainWindow, url: str) -> None:
    window.connection.connect_port(PortInfo(url, "controller under test"), "gbk")
    qtbot.waitUntil(lambda: window.context.session.state.is_open, timeout=5000)


def _wait_read(qtbot, window: MainWindow) -> None:
    robot = window.context.robot
    qtbot.waitUntil(lambda: robot.source.origin is ParameterOrigin.CONTROLLER, timeout=10_000)


def test_the_controllers_own_file_is_used_everywhere_and_named(qtbot, window, tmp_path) -> None:
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    assert "vendor example" in window.parameter_source.text()
    body = parameter_file(OWN).body_bytes()
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", body)))
    _wait_read(qtbot, window)
    robot = window.context.robot
    assert robot.source.origin is ParameterOrigin.CONTROLLER
    assert robot.document is not None and robot.document.body_bytes() == body  # the form edits this file
    assert window.parameter_source.text().startswith("Parameters: controller (read ")
    assert window.parameter_source.styleSheet() == ""
    assert "Firmware: not known" in window.parameter_source.toolTip()  # asked in debug mode (lines)
    assert robot.parameters.pulses_per_rev[1] == 288000
    assert window.context.session.parameters is robot.parameters  # the e-stop decides by these

    # Degrees from this controller's pulses: J2 starts at its own power-on angle 10°.
    window.context.session.set_mode(Mode.DEBUG).result(5)
    qtbot.waitUntil(window.position_panel.read_button.isEnabled, timeout=5000)
    window.position_panel.read_positions()
    qtbot.waitUntil(lambda: window.position_panel.degrees[1].text() == "10.000", timeout=5000)
    assert window.position_panel.pulses[1].text() == str(288000 * 10 // 360)

    # The host guard guards this controller's narrower J1 range (soft limits are off in the controller).
    assert robot.guard.active
    refusal = robot.guard.check_move({1: 50.0})
    assert refusal is not None and refusal.limit_deg == 45
    assert robot.guard.check_move({1: 40.0}) is None

    # FK of our model agrees with the controller's own Cartesian teach output.
    controller = window.context.session.link.port.controller
    joints = controller.joints_deg
    # The firmware line, once a connection, as soon as the controller is in debug mode.
    qtbot.waitUntil(lambda: window.parameter_reader.firmware == "ROBOTANNO 180521", timeout=5000)
    assert "Firmware: ROBOTANNO 180521" in window.parameter_source.toolTip()
    window.context.session.send_line("G07 GCM=1")
    taught = window.context.session.teach().result(5)
    assert isinstance(taught, TeachPosition) and taught.form is TeachForm.CARTESIAN
    pose = robot.kinematics.fk(list(joints))
    assert taught.values[:3] == pytest.approx((pose.x, pose.y, pose.z), abs=0.01)


def test_a_file_with_an_error_ends_in_the_choice_and_the_example_is_named(qtbot, window, tmp_path) -> None:
    body = parameter_file({"_sLp1": -200}).body_bytes()
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", body)))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    assert "R0" in reader.choice_dialog.text()  # names the check that failed, with its line
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    assert "not this controller" in window.parameter_source.text()
    assert "#b26a00" in window.parameter_source.styleSheet()  # amber
    reader.choice_button(ParameterChoice.USE_EXAMPLE).click()
    assert reader.choice_dialog is None
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    assert "not this controller" in window.parameter_source.text()


def test_a_file_with_an_error_can_be_mended_in_the_parameter_form(qtbot, window, tmp_path) -> None:
    body = parameter_file({"_sLp1": -200}).body_bytes()
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", body)))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    reader.choice_button(ParameterChoice.MEND).click()
    page = window.parameter_tabs.current_page()
    assert page is not None and page.file.document.body_bytes() == body  # the controller's file as it is
    assert page.form.editor("_sLn1").marked_error()  # R006: the negative limit is not below the positive one
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE  # nothing in use changed


def test_a_read_that_fails_on_the_line_offers_no_file_to_mend(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", b"")))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    with pytest.raises(StopIteration):
        reader.choice_button(ParameterChoice.MEND)


def test_open_a_file_from_disk_instead(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", b"")))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    good = tmp_path / "Parameter.ini"
    good.write_bytes(parameter_file(OWN).to_bytes())
    reader.choose_file = lambda: good
    reader.choice_button(ParameterChoice.OPEN_FILE).click()
    robot = window.context.robot
    qtbot.waitUntil(lambda: robot.source.origin is ParameterOrigin.FILE, timeout=5000)
    assert robot.source.path == good
    assert robot.document is not None and robot.document.to_bytes() == good.read_bytes()
    assert robot.parameters.pulses_per_rev[1] == 288000
    assert window.parameter_source.text() == "Parameters: file Parameter.ini"
    assert str(good) in window.parameter_source.toolTip()


def test_a_bad_file_from_disk_is_refused_and_the_choice_offered_again(qtbot, window, tmp_path) -> None:
    bad = tmp_path / "Parameter.ini"
    bad.write_bytes(parameter_file({"_dir1": 3}).to_bytes())
    reader = window.parameter_reader
    reader.open_file(bad)
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=5000)
    assert "Parameter.ini" in reader.choice_dialog.text() and "R0" in reader.choice_dialog.text()
    assert not reader.choice_button(ParameterChoice.RETRY).isEnabled()  # not connected: nothing to retry
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    reader.choice_button(ParameterChoice.USE_EXAMPLE).click()


@pytest.fixture
def tcp_controller(tmp_path) -> Iterator[tuple[SimulatedController, str]]:
    """A simulated controller behind a TCP port, set up by the test before the window connects."""
    with tcp_simulator(tmp_path / "sim") as sim:
        yield sim.controller, sim.url


def test_a_controller_that_does_not_answer_ends_in_the_choice_and_retry_reads_again(
    qtbot, window, tcp_controller, monkeypatch
) -> None:
    controller, url = tcp_controller
    hear = controller.receive
    monkeypatch.setattr(controller, "receive", lambda data: None)  # deaf: nothing it is sent arrives
    _connect(qtbot, window, url)
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    assert "0x05" in reader.choice_dialog.text()
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    monkeypatch.setattr(controller, "receive", hear)  # the cable is plugged in properly
    reader.choice_button(ParameterChoice.RETRY).click()
    qtbot.waitUntil(lambda: window.context.robot.source.origin is ParameterOrigin.CONTROLLER, timeout=10_000)


def test_a_program_running_at_connect_is_not_stopped_for_it(qtbot, window, tcp_controller) -> None:
    controller, url = tcp_controller
    controller.receive(b"\x13")  # run mode (an empty T_0 runs nothing; the mode stays)
    assert controller.mode is Mode.RUN
    _connect(qtbot, window, url)
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    assert "run mode" in reader.choice_dialog.text()
    assert controller.mode is Mode.RUN
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE
    reader.choice_button(ParameterChoice.USE_EXAMPLE).click()
    assert reader.choice_dialog is None


def test_another_controller_does_not_pass_for_the_one_read_before(
    qtbot, window, tmp_path, tcp_controller
) -> None:
    body = parameter_file(OWN).body_bytes()
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "first", body)))
    _wait_read(qtbot, window)
    window.connection.disconnect()
    qtbot.waitUntil(lambda: not window.context.session.state.is_open, timeout=5000)
    controller, url = tcp_controller
    controller.receive(b"\x13")  # the second controller runs a program: its file cannot be read
    _connect(qtbot, window, url)
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    label = window.parameter_source
    assert label.text().startswith("Parameters: not confirmed for this controller (controller (read ")
    assert "#b26a00" in label.styleSheet()


def test_the_choice_leaves_the_window_usable_and_esc_picks_nothing(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", b"")))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    assert QApplication.activeModalWidget() is None  # the technician can bring the controller to idle
    box = reader.choice_dialog
    QTest.keyClick(box, Qt.Key.Key_Escape)
    assert reader.choice_dialog is box and box.isVisible()  # Esc answered nothing
    assert window.context.robot.source.origin is ParameterOrigin.EXAMPLE


def test_a_cancelled_file_dialog_asks_again(qtbot, window, tmp_path) -> None:
    _connect(qtbot, window, sim_url(sim_state(tmp_path / "sim", b"")))
    reader = window.parameter_reader
    qtbot.waitUntil(lambda: reader.choice_dialog is not None, timeout=10_000)
    reader.choose_file = lambda: None
    reader.choice_button(ParameterChoice.OPEN_FILE).click()
    assert reader.choice_dialog is not None  # still no usable file for this controller: asked again
    assert "no parameter file" in reader.choice_dialog.text()
    reader.choice_button(ParameterChoice.USE_EXAMPLE).click()
    assert reader.choice_dialog is None and reader.confirmed
