"""Try on simulator: the current editor's program run once in a private simulated controller (its own
session on its own `sim://` with a temporary state folder; the connected controller is never touched),
with the parameter file in use, at real or faster speed, inputs to toggle, the run monitor following it
and a summary at the end.

The trial runs the program once: a `GG8 EXIT` (the `G08 EXIT` spelled so that its echo matches no line of
the program) is added after its last line, where run mode would start the file again. RCM is set to 1 in
the trial's parameter file so that every line is echoed, and soft limits are enforced (`_sIRQ=0`) even
where the file turns them off: a move beyond them is then reported instead of made, and the summary says
that the arm would not have been stopped. The main window keeps one trial open at a time (TrialLauncher)."""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from enum import Enum, auto

from PySide6.QtCore import QObject, Slot
from PySide6.QtGui import QCloseEvent
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QMainWindow,
    QPlainTextEdit,
    QPushButton,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app.device import protocol
from app.device.events import JobFinished, JobKind
from app.device.file_transfer import upload
from app.device.jobs import Job
from app.device.messages import Alarm, EchoLine, ErrorReply, Message, Mode, TeachPosition
from app.device.protocol import Slot as ControllerSlot
from app.device.session import Session, SessionOptions
from app.device.simulator.controller import SimulatedController
from app.device.simulator.paced_ticker import PacedTicker
from app.editor.documents import DocumentTabs
from app.editor.program_editor import ProgramEditor
from app.robot.params.document import vendor_document
from app.robot.params.model import RobotParameters
from app.ui.context import StudioContext
from app.ui.language import message_language
from app.ui.run_monitor import RunMonitor
from app.ui.session_bridge import SessionBridge

END_OF_TRIAL = "GG8 EXIT"
SPEEDS = (1.0, 2.0, 5.0, 10.0, 50.0)
INPUTS = 16  # i00 … i15
_POLL_HZ = 20.0  # the end of the run is seen sooner than at the window's 4 Hz


def trial_parameter_file(params: RobotParameters) -> bytes:
    """The body of a parameter file with `params`' values, echo on (RCM=1) and soft limits enforced."""
    document = vendor_document()
    for key, value in params.values().items():
        if document.get(key) is None:
            document.add(key, value)
        else:
            document.set(key, value)
    document.set("_runCodeMode", 1)
    document.set("_sIRQ", 0)
    return document.body_bytes()


def trial_body(text: str) -> str:
    """The program as the trial uploads it: once through, then EXIT."""
    return text + ("" if not text or text.endswith("\n") else "\n") + END_OF_TRIAL + "\n"


@dataclass(frozen=True, slots=True)
class TrialSummary:
    lines: int  # lines executed (echoed)
    seconds: float | None  # simulated time from entering run mode to idle
    registers: tuple[tuple[int, int | float, int | float], ...]  # (number, before, after) of those changed
    alarms: tuple[str, ...]  # ALM and ERR lines, as the controller sent them
    stopped: bool  # by the Stop button, not by the program
    failure: str = ""  # why the trial could not run


class _Stage(Enum):
    READY = auto()
    STARTING = auto()  # connecting, uploading, entering run mode
    RUNNING = auto()
    STOPPING = auto()


class TryOnSimulator(QDialog):
    """A small window: run the editor's program on a private simulator; `summary` once a trial is over."""

    def __init__(self, context: StudioContext, editor: ProgramEditor, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("try_on_simulator")
        self.setWindowTitle(self.tr("Try on simulator"))
        self._context = context
        self._editor: ProgramEditor | None = editor
        editor.destroyed.connect(self._on_editor_gone)  # its tab closed: nothing more to run from here
        self._stage = _Stage.READY
        self._session: Session | None = None
        self._bridge: SessionBridge | None = None
        self._controller: SimulatedController | None = None
        self._ticker: PacedTicker | None = None
        self._folder: tempfile.TemporaryDirectory[str] | None = None
        self.monitor: RunMonitor | None = None
        self._jobs: dict[int, Job] = {}
        self._connect_id = self._snapshot_id = self._run_id = -1
        self._before: tuple[int | float, ...] = ()
        self._echoes = 0
        self._alarms: list[str] = []
        self._stopped = False
        self.summary: TrialSummary | None = None

        notice = QLabel(self.tr("Simulator — no real controller is touched"), self)
        notice.setObjectName("simulator_notice")
        notice.setStyleSheet(
            "QLabel { background: #e3f2fd; color: #0d47a1; font-weight: bold; padding: 4px; }"
        )
        notice.setWordWrap(True)
        self.speed = QComboBox(self)
        for speed in SPEEDS:
            self.speed.addItem(self.tr("Real time") if speed == 1.0 else f"{speed:g}×", speed)
        self.speed.currentIndexChanged.connect(self._on_speed)
        self.run_button = QPushButton(self.tr("Run"), self)
        self.run_button.setObjectName("try_run")
        self.run_button.clicked.connect(self.run)
        self.continue_button = QPushButton(self.tr("Continue"), self)
        self.continue_button.setToolTip(self.tr("Continue after a pause of the program (STO)"))
        self.continue_button.clicked.connect(self._continue)
        self.stop_button = QPushButton(self.tr("Stop"), self)
        self.stop_button.setObjectName("try_stop")
        self.stop_button.clicked.connect(self.stop)
        controls = QHBoxLayout()
        controls.addWidget(QLabel(self.tr("Speed:"), self))
        controls.addWidget(self.speed)
        controls.addStretch(1)
        for button in (self.run_button, self.continue_button, self.stop_button):
            controls.addWidget(button)

        inputs = QGroupBox(self.tr("Inputs (pressed: high, reads 1)"), self)
        grid = QGridLayout(inputs)
        self.inputs: list[QToolButton] = []
        for index in range(INPUTS):
            button = QToolButton(inputs)
            button.setText(f"i{index:02d}")
            button.setCheckable(True)
            button.setChecked(True)  # an open input reads 1, as the controller's own do
            button.setToolTip(self.tr("Input {n} (P{n}): high while pressed in").format(n=index))
            button.toggled.connect(self._on_input)
            grid.addWidget(button, index // 8, index % 8)
            self.inputs.append(button)

        self.status = QLabel(self)
        self.status.setObjectName("try_status")
        self.status.setWordWrap(True)
        self.report = QPlainTextEdit(self)
        self.report.setObjectName("try_summary")
        self.report.setReadOnly(True)
        self.report.setMaximumHeight(140)
        layout = QVBoxLayout(self)
        layout.addWidget(notice)
        layout.addLayout(controls)
        layout.addWidget(inputs)
        layout.addWidget(self.status)
        layout.addWidget(self.report)
        self._refresh()

    @property
    def controller(self) -> SimulatedController | None:
        """The private simulated controller while a trial runs."""
        return self._controller

    # --- the trial --------------------------------------------------------------------------------
    @Slot()
    def run(self) -> None:
        if self._stage is not _Stage.READY or self._editor is None:
            return
        params = self._context.robot.parameters
        body = trial_body(self._editor.text())
        try:
            protocol.upload_body(body)  # a character the wire's encoding lacks: said now, nothing started
        except ValueError as exc:
            self._say(self.tr("Not started: {reason}").format(reason=exc))
            return
        self.summary = None
        self.report.clear()
        self._echoes, self._alarms, self._stopped, self._before = 0, [], False, ()
        self._folder = tempfile.TemporaryDirectory(prefix="robotanno-trial-")
        self._bridge = bridge = SessionBridge(self)
        bridge.job_finished.connect(self._on_job_finished)
        bridge.mode_changed.connect(self._on_mode)
        bridge.message_received.connect(self._on_message)
        self.monitor = RunMonitor(bridge, lambda mode: self._editor, self)
        self._session = session = Session(bridge.post, SessionOptions(poll_hz=_POLL_HZ), parameters=params)
        jobs = [
            session.connect(f"sim://?state={self._folder.name}&clock=manual"),
            upload(session, ControllerSlot.parameters(), "Parameter.ini", trial_parameter_file(params)),
            upload(session, ControllerSlot.run(0), "trial", body),
            session.submit(JobKind.QUERY, self._registers_now),
            session.set_mode(Mode.RUN),
        ]
        self._jobs = {job.id: job for job in jobs}
        self._connect_id, self._snapshot_id, self._run_id = jobs[0].id, jobs[3].id, jobs[4].id
        self._stage = _Stage.STARTING
        self._say(self.tr("Starting the simulator…"))
        self._refresh()

    @Slot()
    def stop(self) -> None:
        if self._stage is _Stage.STARTING:
            self._stopped = True
            self._finish(self.tr("stopped before the program started"))
        elif self._stage is _Stage.RUNNING:
            self._stopped = True
            self._leave_run_mode()

    def _leave_run_mode(self) -> None:
        """Pause and idle, as the window's Idle button does (mode_change); the end is seen in idle."""
        assert self._session is not None
        job = self._session.set_mode(Mode.IDLE)
        self._jobs[job.id] = job
        self._stage = _Stage.STOPPING
        self._say(self.tr("Stopping…"))
        self._refresh()

    def shutdown(self) -> None:
        """The private controller and its session gone, no thread left (the window closes)."""
        if self._stage is not _Stage.READY:
            self._stopped = True
            self._finish(self.tr("the window was closed"))
        self._teardown()

    def closeEvent(self, event: QCloseEvent) -> None:
        self.shutdown()
        super().closeEvent(event)

    def _registers_now(self, job: Job) -> tuple[int | float, ...]:
        """On the job thread, after the uploads and before run mode: the registers a program starts with."""
        controller = self._controller_of_session()
        return controller.registers() if controller is not None else ()

    def _controller_of_session(self) -> SimulatedController | None:
        session = self._session
        link = session.link if session is not None else None
        return getattr(link.port, "controller", None) if link is not None else None

    # --- what the private session says ------------------------------------------------------------
    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        job = self._jobs.pop(event.job_id, None)
        if job is None or self._stage is _Stage.READY:
            return
        if event.job_id == self._run_id:
            self._run_started(event)
            return
        if not event.ok:
            self._finish(self.tr("failed: {error}").format(error=event.error.pick(message_language())))
            return
        if event.job_id == self._connect_id:
            self._controller = self._controller_of_session()
            if self._controller is None:
                self._finish(self.tr("failed: no simulated controller behind the private port"))
                return
            for index, button in enumerate(self.inputs):
                self._controller.set_input(index, button.isChecked())
            self._ticker = PacedTicker(self._controller, float(self.speed.currentData()))
            self._ticker.start()
        elif event.job_id == self._snapshot_id:
            self._before = job.result(0)
        self._check_end()

    def _run_started(self, event: JobFinished) -> None:
        span = self._controller.program_span if self._controller is not None else None
        # A program that takes no time may be over before 0x05 confirms run mode: the job then fails, but
        # the controller did run it.
        if not event.ok and span is None:
            self._finish(self.tr("failed: {error}").format(error=event.error.pick(message_language())))
            return
        if self._stage is _Stage.STARTING:
            self._stage = _Stage.RUNNING
            self._say(self.tr("Running on the simulator…"))
            self._refresh()
        self._check_end()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        self._check_end()

    @Slot(object)
    def _on_message(self, message: Message) -> None:
        if self._stage not in (_Stage.STARTING, _Stage.RUNNING, _Stage.STOPPING):
            return
        if isinstance(message, EchoLine | TeachPosition) and message.text != END_OF_TRIAL:
            self._echoes += 1
        elif isinstance(message, Alarm | ErrorReply):
            self._alarms.append(message.text)
            # The controller pauses the program on an alarm: the trial is over there.
            if self._stage is _Stage.RUNNING:
                self._leave_run_mode()

    def _check_end(self) -> None:
        if self._stage not in (_Stage.RUNNING, _Stage.STOPPING) or self._controller is None:
            return
        span = self._controller.program_span
        if span is not None and span[1] is not None:
            self._finish("")

    # --- the end ----------------------------------------------------------------------------------
    def _finish(self, failure: str) -> None:
        controller = self._controller
        span = controller.program_span if controller is not None else None
        after = controller.registers() if controller is not None else ()
        seconds = span[1] - span[0] if span is not None and span[1] is not None else None
        changed = tuple(
            (n, b, a) for n, (b, a) in enumerate(zip(self._before, after, strict=False)) if a != b
        )
        self.summary = TrialSummary(
            self._echoes, seconds, changed, tuple(self._alarms), self._stopped, failure
        )
        self._teardown()
        self.report.setPlainText(self._describe(self.summary))
        self._say(self.tr("Trial over: no real controller was touched."))

    def _teardown(self) -> None:
        self._stage = _Stage.READY
        if self.monitor is not None:
            self.monitor.clear()
            self.monitor = None
        if self._ticker is not None:
            self._ticker.stop()
            self._ticker = None
        if self._session is not None:
            self._session.close()
            self._session = None
        if self._bridge is not None:
            self._bridge.deleteLater()  # events still queued to it are dropped with it
            self._bridge = None
        if self._folder is not None:
            self._folder.cleanup()
            self._folder = None
        self._controller = None
        self._jobs = {}
        self._refresh()

    def _describe(self, summary: TrialSummary) -> str:
        out: list[str] = []
        if summary.failure:
            out.append(self.tr("The trial ended: {why}.").format(why=summary.failure))
        elif summary.stopped:
            out.append(self.tr("Stopped with the Stop button."))
        out.append(self.tr("Lines executed: {n}").format(n=summary.lines))
        if summary.seconds is not None:
            out.append(self.tr("Time taken (simulated): {s} s").format(s=f"{summary.seconds:.2f}"))
        if summary.registers:
            changes = ", ".join(f"V{n}: {b:g} → {a:g}" for n, b, a in summary.registers)
            out.append(self.tr("Registers changed: {changes}").format(changes=changes))
        else:
            out.append(self.tr("Registers changed: none"))
        if summary.alarms:
            out.append(self.tr("Alarms: {alarms}").format(alarms="; ".join(summary.alarms)))
            if not self._context.robot.parameters.soft_limits_enforced:
                out.append(
                    self.tr(
                        "Soft limits are off in the parameter file (_sIRQ=1): on the arm, the controller "
                        "would not stop a move beyond them."
                    )
                )
        else:
            out.append(self.tr("Alarms: none"))
        return "\n".join(out)

    # --- controls ---------------------------------------------------------------------------------
    @Slot()
    def _continue(self) -> None:
        if self._session is not None and self._stage is _Stage.RUNNING:
            self._session.resume()

    @Slot(int)
    def _on_speed(self, index: int) -> None:
        if self._ticker is not None:
            self._ticker.set_speed(float(self.speed.itemData(index)))

    @Slot(bool)
    def _on_input(self, high: bool) -> None:
        if self._controller is None:
            return
        for index, button in enumerate(self.inputs):
            # The simulator's lock is held at most one short advance (PacedTicker.MAX_STEP_S of ticks).
            self._controller.set_input(index, button.isChecked())

    @Slot()
    def _on_editor_gone(self) -> None:
        self._editor = None
        self.stop()
        self._say(self.tr("The program's tab was closed: open it again and try it from there."))
        self._refresh()

    def _refresh(self) -> None:
        active = self._stage is not _Stage.READY
        self.run_button.setEnabled(not active and self._editor is not None)
        self.stop_button.setEnabled(self._stage in (_Stage.STARTING, _Stage.RUNNING))
        self.continue_button.setEnabled(self._stage is _Stage.RUNNING)

    def _say(self, text: str) -> None:
        self.status.setText(text)


class TrialLauncher(QObject):
    """Opens the trial of `documents`' current tab in a window over `window`, one at a time: a new trial
    ends the one open, and `shutdown` ends the last (the main window closes)."""

    def __init__(self, context: StudioContext, documents: DocumentTabs, window: QMainWindow) -> None:
        super().__init__(window)
        self._context = context
        self._documents = documents
        self._window = window
        self.trial: TryOnSimulator | None = None

    @Slot()
    def launch(self) -> None:
        """The current tab's program on a private simulator, in a window of its own."""
        editor = self._documents.current_editor()
        if editor is None:
            self._window.statusBar().showMessage(self.tr("Try on simulator: open a program first."), 10_000)
            return
        if self.trial is not None:
            self.trial.shutdown()
            self.trial.deleteLater()
        self.trial = TryOnSimulator(self._context, editor, self._window)
        self.trial.show()

    def shutdown(self) -> None:
        """The open trial's private simulator and its threads ended."""
        if self.trial is not None:
            self.trial.shutdown()
