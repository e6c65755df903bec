"""Try on simulator: the editor's program runs on a private simulated controller with inputs toggled from
the panel and a summary at the end; the connected controller hears nothing of it."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import pytest
from motion_fixtures import MotionStudio, open_studio
from PySide6.QtWidgets import QWidget

from app.device.messages import Mode
from app.editor.program_editor import ProgramEditor
from app.ui.try_on_simulator import SPEEDS, TryOnSimulator

WAITS_FOR_P1 = """G08 MOV V3=#1
G06 I=P1.1   // until input 1 is high
G08 ADD V1=V1+#5
G08 PRINT V1
"""
BEYOND_A_LIMIT = "G00 J2=45\nG00 J2=120  // J2 stops at +90\nG00 J1=10\n"


def _threads() -> set[str]:
    """The threads running, but the editor's own live check (its worker outlives a check, not the test)."""
    return {t.name for t in threading.enumerate() if not t.name.startswith("live-check")}


class Trial:
    def __init__(self, qtbot, studio: MotionStudio) -> None:
        self.studio = studio
        self.editor = ProgramEditor()
        qtbot.addWidget(self.editor)
        self.panel = TryOnSimulator(studio.context, self.editor)
        qtbot.addWidget(self.panel)
        self.panel.show()
        self.panel.speed.setCurrentIndex(SPEEDS.index(50.0))
        self.marked: list[int | None] = []

    def run(self, qtbot, text: str) -> None:
        self.editor.set_text(text)
        self.panel.run_button.click()
        qtbot.waitUntil(lambda: self.panel.monitor is not None, timeout=2000)
        assert self.panel.monitor is not None
        self.panel.monitor.line_followed.connect(self.marked.append)


@pytest.fixture
def trial(qtbot, tmp_path) -> Iterator[Trial]:
    before = _threads()
    studio = open_studio(tmp_path)
    made = Trial(qtbot, studio)
    yield made
    made.panel.close()
    studio.close()
    qtbot.waitUntil(lambda: _threads() <= before, timeout=5000)  # no thread of the trial left



def test_a_wait_for_an_input_goes_on_once_it_is_toggled_in_the_panel(qtbot, trial) -> None:
    panel = trial.panel
    panel.inputs[1].setChecked(False)  # i01 low: `G06 I=P1.1` waits
    trial.run(qtbot, WAITS_FOR_P1)
    qtbot.waitUntil(lambda: trial.editor.view.run_line() == 2, timeout=10_000)
    controller = panel.controller
    assert controller is not None
    waiting_since = controller.now
    qtbot.waitUntil(lambda: controller.now > waiting_since + 3.0, timeout=10_000)  # 3 s simulated
    assert trial.editor.view.run_line() == 2 and panel.summary is None  # still waiting
    panel.inputs[1].setChecked(True)
    qtbot.waitUntil(lambda: panel.summary is not None, timeout=10_000)
    summary = panel.summary
    assert summary is not None
    assert summary.failure == "" and not summary.stopped
    assert summary.lines == 4
    assert (1, 0, 5) in summary.registers and (3, 0, 1) in summary.registers
    assert summary.seconds is not None and summary.seconds > 3.0
    assert summary.alarms == ()
    assert [m for m in trial.marked if m is not None] == [1, 2, 3, 4]
    assert "Lines executed: 4" in panel.report.toPlainText()
    assert "V1: 0 → 5" in panel.report.toPlainText()
    assert panel.controller is None and trial.editor.view.run_line() is None
    # the connected controller: no upload, no program line, no mode change reached it
    sent = trial.studio.traffic.lines()
    assert not [line for line in sent if "WR=" in line or "G06" in line or "G08" in line]
    assert trial.studio.controller.slot("T_0") is None
    assert trial.studio.controller.mode is Mode.IDLE


def test_a_move_beyond_a_soft_limit_ends_the_trial_with_the_alarm(qtbot, trial) -> None:
    trial.run(qtbot, BEYOND_A_LIMIT)
    qtbot.waitUntil(lambda: trial.panel.summary is not None, timeout=15_000)
    summary = trial.panel.summary
    assert summary is not None
    assert summary.alarms == ("ALM LIMIT J2+",)
    assert summary.lines == 2  # the third line never ran
    assert not summary.stopped and summary.failure == ""
    report = trial.panel.report.toPlainText()
    assert "ALM LIMIT J2+" in report
    assert "_sIRQ=1" in report  # the vendor's file: the arm's own controller would not have stopped it


def test_stop_ends_a_program_that_loops_for_ever_and_closing_leaves_nothing_running(qtbot, trial) -> None:
    trial.run(qtbot, "G08 AGAIN:\nG06 T=100\nG08 ADD V7=V7+#1\nG08 AJMP AGAIN\n")
    qtbot.waitUntil(lambda: trial.marked.count(3) >= 3, timeout=10_000)
    assert trial.panel.stop_button.isEnabled()
    trial.panel.stop_button.click()
    qtbot.waitUntil(lambda: trial.panel.summary is not None, timeout=15_000)
    summary = trial.panel.summary
    assert summary is not None and summary.stopped
    assert summary.lines >= 9
    assert [n for n, _, _ in summary.registers] == [7]
    assert trial.panel.run_button.isEnabled() and not trial.panel.stop_button.isEnabled()


def test_closing_the_panel_mid_run_stops_the_private_controller(qtbot, trial) -> None:
    trial.run(qtbot, "G08 AGAIN:\nG06 T=100\nG08 AJMP AGAIN\n")
    qtbot.waitUntil(lambda: len(trial.marked) >= 3, timeout=10_000)
    trial.panel.close()
    assert trial.panel.controller is None
    assert trial.panel.summary is not None and trial.panel.summary.stopped
    assert "sim-paced-ticker" not in _threads()


def test_closing_the_programs_tab_stops_the_trial_and_run_is_no_longer_offered(qtbot, trial) -> None:
    tab = QWidget()  # the tab widget that owns the editor, as DocumentTabs does
    qtbot.addWidget(tab)
    editor = ProgramEditor(tab)
    editor.set_text("G08 AGAIN:\nG06 T=100\nG08 AJMP AGAIN\n")
    panel = TryOnSimulator(trial.studio.context, editor)
    qtbot.addWidget(panel)
    panel.speed.setCurrentIndex(SPEEDS.index(50.0))
    panel.run_button.click()
    qtbot.waitUntil(lambda: panel.controller is not None and panel.stop_button.isEnabled(), timeout=10_000)
    editor.deleteLater()  # its tab closed
    qtbot.waitUntil(lambda: panel.summary is not None, timeout=15_000)
    assert panel.summary.stopped
    assert not panel.run_button.isEnabled()
    panel.run()  # a click that was already on its way: nothing happens, nothing raises
    assert panel.controller is None
    panel.close()
