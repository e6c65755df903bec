"""The run monitor against the connected simulated controller: a program uploaded and run with RCM=1 (the
vendor's parameter file) is followed line by line in its editor, PRINT output shows in the console, and
the run toolbar pauses, continues and stops it through the Device panel's buttons."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from motion_fixtures import MotionStudio, open_studio
from PySide6.QtWidgets import QLabel, QToolButton

from app.device.file_transfer import upload
from app.device.messages import Mode
from app.device.protocol import Slot
from app.editor.program_editor import ProgramEditor
from app.ui.console_panel import ConsolePanel
from app.ui.device_panel import DevicePanel
from app.ui.run_monitor import RunMonitor, RunToolbar

COUNT_TWICE = """G08 MOV V1=#0
G08 LOOP:
G08 ACALL STEP
G08 IF V1<#2 AJMP LOOP   // twice round
G08 PRINT V1

G08 EXIT
G08 STEP:
G08 ADD V1=V1+#1
G06 T=100
G08 END
"""
# The order the controller runs it (worked out by hand from the flow, blank line 6 never runs).
COUNT_TWICE_LINES = [1, 2, 3, 8, 9, 10, 11, 4, 2, 3, 8, 9, 10, 11, 4, 5, 7]


class Bench:
    def __init__(self, qtbot, studio: MotionStudio, tmp_path: Path) -> None:
        self.studio = studio
        self.editor = ProgramEditor()
        self.device = DevicePanel(studio.context)
        self.console = ConsolePanel(studio.context, log_folder=tmp_path / "log")
        for widget in (self.editor, self.device, self.console):
            qtbot.addWidget(widget)
        self.monitor = RunMonitor(studio.context.bridge, lambda mode: self.editor)
        self.toolbar = RunToolbar(
            self.device.pause, self.device.resume, self.device.mode_buttons.button(Mode.IDLE), self.monitor
        )
        qtbot.addWidget(self.toolbar)
        self.followed: list[int | None] = []
        self.monitor.line_followed.connect(self.followed.append)

    def run(self, text: str) -> None:
        self.editor.set_text(text)
        session = self.studio.session
        assert upload(session, Slot.run(0), "monitor", text).result(10).verified
        assert session.set_mode(Mode.RUN).result(5) is Mode.RUN

    def advance_until(self, qtbot, done, seconds: float = 10.0, step: float = 0.05) -> None:
        for _ in range(round(seconds / step)):
            if done():
                return
            self.studio.advance(step)
            qtbot.wait(1)  # the GUI thread takes in what the controller sent meanwhile
        assert done()


@pytest.fixture
def bench(qtbot, tmp_path) -> Iterator[Bench]:
    studio = open_studio(tmp_path)
    made = Bench(qtbot, studio, tmp_path)
    yield made
    made.console.shutdown()
    studio.close()


def test_the_editor_follows_the_run_line_by_line_and_print_output_shows_in_the_console(qtbot, bench) -> None:
    bench.run(COUNT_TWICE)
    controller = bench.studio.controller
    bench.advance_until(qtbot, lambda: controller.mode is Mode.IDLE)
    qtbot.waitUntil(lambda: len(bench.followed) >= len(COUNT_TWICE_LINES), timeout=5000)
    assert bench.followed[: len(COUNT_TWICE_LINES)] == COUNT_TWICE_LINES
    # once the session hears of idle mode, the mark goes
    qtbot.waitUntil(lambda: bench.followed[-1] is None, timeout=5000)
    assert bench.editor.view.run_line() is None
    assert bench.toolbar.line.text() == ""
    printed = lambda: [row for row in bench.console.model.rows_text() if row.endswith("V1=2")]  # noqa: E731
    qtbot.waitUntil(lambda: len(printed()) > 0, timeout=5000)
    assert len(printed()) == 1  # shown once, as the controller sent it


def test_the_run_toolbar_pauses_continues_and_stops_through_the_device_panel(qtbot, bench) -> None:
    loop = "G08 AGAIN:\nG06 T=200\nG08 ADD V2=V2+#1\nG08 AJMP AGAIN\n"
    bench.run(loop)
    controller = bench.studio.controller
    toolbar = bench.toolbar
    bench.advance_until(qtbot, lambda: bench.followed.count(2) >= 2)
    qtbot.waitUntil(toolbar.pause.isEnabled, timeout=5000)
    assert toolbar.pause.toolTip() == bench.device.pause.toolTip()
    toolbar.pause.click()
    qtbot.waitUntil(lambda: controller.paused, timeout=5000)
    marked = bench.editor.view.run_line()
    assert marked in (1, 2, 3, 4)
    assert toolbar.line.text() == f"Executing line {marked}"
    count = len(bench.followed)
    bench.studio.advance(1.0)
    qtbot.wait(20)
    assert len(bench.followed) == count  # paused: nothing ran
    toolbar.resume.click()
    qtbot.waitUntil(lambda: not controller.paused, timeout=5000)
    bench.advance_until(qtbot, lambda: len(bench.followed) > count + 4)
    assert toolbar.stop.isEnabled()
    toolbar.stop.click()  # the Idle mode button's: pause, then 0x10 until idle
    bench.advance_until(qtbot, lambda: controller.mode is Mode.IDLE)
    qtbot.waitUntil(lambda: bench.editor.view.run_line() is None, timeout=5000)
    qtbot.waitUntil(lambda: not toolbar.stop.isEnabled(), timeout=5000)  # in idle already


def test_the_executing_line_is_kept_in_view_without_moving_the_cursor(qtbot) -> None:
    editor = ProgramEditor()
    qtbot.addWidget(editor)
    editor.resize(500, 300)
    editor.show()
    editor.set_text("\n".join(f"G06 T={n}" for n in range(1, 401)))
    view = editor.view
    view.show_run_line(300)
    first = view.firstVisibleBlock().blockNumber() + 1
    shown = view.viewport().height() // view.fontMetrics().height()
    assert first <= 300 < first + shown
    assert view.textCursor().blockNumber() == 0  # the technician's cursor stays where it was
    view.show_run_line(301)
    assert view.firstVisibleBlock().blockNumber() + 1 == first  # in view already: no scrolling
    assert view.run_line() == 301


def test_the_main_window_follows_the_run_in_the_current_tab_and_offers_the_trial(
    qtbot, window, tmp_path
) -> None:
    from studio_fixtures import connect_sim

    connect_sim(qtbot, window, tmp_path)
    editor = window.documents.current_editor()
    assert editor is not None
    editor.set_text("G08 AGAIN:\nG06 T=100\nG08 AJMP AGAIN\n")
    session = window.context.session
    assert session.link is not None
    controller = session.link.port.controller
    assert upload(session, Slot.run(0), "loop", editor.text()).result(10).verified
    assert session.set_mode(Mode.RUN).result(5) is Mode.RUN
    for _ in range(100):
        controller.advance(0.05)
        qtbot.wait(1)
        if editor.view.run_line() is not None:
            break
    assert editor.view.run_line() in (1, 2, 3)
    toolbar = window.run_toolbar
    assert toolbar.line.text().startswith("Executing line")
    layout = window.centralWidget().layout()
    assert layout.indexOf(toolbar) == layout.indexOf(window.documents) - 1  # just above the tabs
    qtbot.waitUntil(toolbar.pause.isEnabled, timeout=5000)
    window.try_on_simulator()
    assert window.trial is not None and window.trial.isVisible()
    assert (
        window.trial.findChild(QLabel, "simulator_notice").text()
        == "Simulator — no real controller is touched"
    )


def test_upload_and_try_on_simulator_are_at_hand_above_the_editor(qtbot, window, tmp_path) -> None:
    from studio_fixtures import connect_sim

    buttons = {button.text(): button for button in window.run_toolbar.buttons.findChildren(QToolButton)}
    upload_button, try_button = buttons["Upload…"], buttons["Try on simulator"]
    assert not upload_button.isEnabled()  # as the Slots menu's action: not connected
    assert try_button.isEnabled()  # the trial needs no controller
    connect_sim(qtbot, window, tmp_path)
    qtbot.waitUntil(upload_button.isEnabled, timeout=5000)
    window.documents.current_editor().set_text("G00 J1=10\n")
    upload_button.click()
    dialog = window.slot_actions.upload_dialog
    assert dialog is not None and dialog.isVisible()
    dialog.close()
