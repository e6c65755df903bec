"""The device dock: mode buttons under the panel rules, pause and continue, servo, brake, alarms, position
counters, and the emergency stop."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import Signal, Slot
from PySide6.QtWidgets import (
    QGridLayout,
    QGroupBox,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.device.emergency_stop import EStopPart
from app.device.events import JobFinished, SessionState, StateChanged
from app.device.messages import Mode
from app.device.position_trust import PositionTrust
from app.ui.context import StudioContext
from app.ui.mode_rules import (
    PanelSituation,
    Unavailable,
    debug_command,
    emergency_stop,
    mode_switch,
    pause_or_continue,
)
from app.ui.motion_confirmation import MOVING_MODES, Answer, ConnectionMemory, ask, motion_question
from app.widgets.mode_buttons import ModeButtons, mode_name


class DevicePanel(QWidget):
    """Asks the session for mode changes and debug commands; `servo_changed(bool | None)` reports the servo
    state as last commanded (the controller does not report it)."""

    servo_changed = Signal(object)
    estop_sent = Signal(str)  # what the emergency stop sent, worded for the status bar

    def __init__(self, context: StudioContext, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._session = context.session
        self._state = SessionState.DISCONNECTED
        self._mode: Mode | None = None
        self._busy_job: int | None = None
        self.servo_on: bool | None = None
        self.known_run_program: str | None = None  # the name of T_0's program, once slot names are tracked
        self._unasked = ConnectionMemory()

        self.mode_buttons = ModeButtons(self)
        modes = QGroupBox(self.tr("Mode"), self)
        QVBoxLayout(modes).addWidget(self.mode_buttons)

        self.pause = self._button(self.tr("Pause"), "pause", self._session.pause)
        self.resume = self._button(self.tr("Continue"), "resume", self._session.resume)
        run = QGroupBox(self.tr("Run and homing"), self)
        run_layout = QGridLayout(run)
        run_layout.addWidget(self.pause, 0, 0)
        run_layout.addWidget(self.resume, 0, 1)

        self.servo_on_button = self._button(self.tr("Servo on"), "servo_on", lambda: self._servo(True))
        self.servo_off_button = self._button(self.tr("Servo off"), "servo_off", lambda: self._servo(False))
        self.brake_release = self._button(
            self.tr("Release brake"), "brake_release", lambda: self._session.brake_released(True)
        )
        self.brake_engage = self._button(
            self.tr("Engage brake"), "brake_engage", lambda: self._session.brake_released(False)
        )
        self.clear_alarm = self._button(self.tr("Clear alarm"), "clear_alarm", self._session.clear_alarm)
        self.clear_position = self._button(self.tr("Clear position…"), "clear_position", self._clear_position)
        debug = QGroupBox(self.tr("Drives (debug mode)"), self)
        grid = QGridLayout(debug)
        for index, button in enumerate(
            (self.servo_on_button, self.servo_off_button, self.brake_release, self.brake_engage,
             self.clear_alarm, self.clear_position)
        ):  # fmt: skip
            grid.addWidget(button, index // 2, index % 2)

        self.estop = QPushButton(self.tr("EMERGENCY STOP"), self)
        self.estop.setObjectName("emergency_stop")
        self.estop.setMinimumHeight(64)
        self.estop.setStyleSheet(
            "QPushButton { background: #c62828; color: white; font-size: 16pt; font-weight: bold; }"
            "QPushButton:disabled { background: #e0a0a0; }"
        )
        self.estop.clicked.connect(self.emergency_stop)

        layout = QVBoxLayout(self)
        layout.addWidget(self.estop)
        layout.addWidget(modes)
        layout.addWidget(run)
        layout.addWidget(debug)
        layout.addStretch(1)

        self.mode_buttons.mode_requested.connect(self._request_mode)
        context.bridge.state_changed.connect(self._on_state)
        context.bridge.mode_changed.connect(self._on_mode)
        context.bridge.job_finished.connect(self._on_job_finished)
        context.robot.changed.connect(self._refresh)  # the e-stop's tooltip follows the parameter file
        self._refresh()

    def _button(self, text: str, name: str, slot: Callable[[], None]) -> QPushButton:
        button = QPushButton(text, self)
        button.setObjectName(name)
        button.clicked.connect(slot)
        return button

    # --- what is offered ------------------------------------------------------------------------
    def _situation(self) -> PanelSituation:
        return PanelSituation(self._state, self._mode, self._busy_job is not None)

    def _why(self, reason: Unavailable) -> str:
        return {
            Unavailable.NOT_CONNECTED: self.tr("Not connected: choose a port and press Connect."),
            Unavailable.NOT_RESPONDING: self.tr(
                "The controller does not answer: check the cable and the power, or wait for it."
            ),
            Unavailable.MODE_UNKNOWN: self.tr("Waiting for the controller to report its mode."),
            Unavailable.BUSY: self.tr("A mode change or file transfer is under way: wait for it to finish."),
            Unavailable.RESETTING: self.tr("Resetting: the arm drives to zero, then idles by itself."),
            Unavailable.ALREADY: self.tr("The controller is in this mode."),
            Unavailable.NEEDS_DEBUG: self.tr("Only in debug mode: switch to Debug first."),
            Unavailable.NEEDS_RUN_OR_HOMING: self.tr("Only while a program runs (run or homing mode)."),
        }[reason]

    def _offer(self, button: QPushButton, reason: Unavailable | None, tip: str) -> None:
        button.setEnabled(reason is None)
        button.setToolTip(tip if reason is None else self._why(reason))

    def _refresh(self) -> None:
        s = self._situation()
        for mode in Mode:
            reason = mode_switch(s, mode)
            tip = self.tr("Switch to {mode} mode (0x{byte}); the controller is stopped first where needed.")
            button = self.mode_buttons.button(mode)
            # The current mode's button stays readable (checked), only not clickable.
            self._offer(button, reason, tip.format(mode=mode_name(mode), byte=f"{mode.value:02X}"))
        self.mode_buttons.show_mode(self._mode)
        run = pause_or_continue(s)
        self._offer(self.pause, run, self.tr("Pause the program (0x30)"))
        self._offer(self.resume, run, self.tr("Continue the program"))
        debug = debug_command(s)
        self._offer(self.servo_on_button, debug, self.tr("Enable the servo drives (SVON=1)"))
        self._offer(self.servo_off_button, debug, self.tr("Disable the servo drives (SVON=0)"))
        self._offer(self.brake_release, debug, self.tr("Release the motor brakes (SVBM=1)"))
        self._offer(self.brake_engage, debug, self.tr("Engage the motor brakes (SVBM=0)"))
        self._offer(self.clear_alarm, debug, self.tr("Clear the drives' alarms (CLR=SV_ALM)"))
        self._offer(self.clear_position, debug, self.tr("Set the position counters to zero (CLR=ST_PUL)"))
        params = self._context.robot.parameters
        how = (
            self.tr(
                "Sends the stop of the current mode (0 in debug, 0x30 in run and homing, both where the mode "
                "is unknown), then idle (0x10), then soft reset (0x18), enabled in the parameter file"
            )
            if params.soft_reset_enabled
            else self.tr(
                "Sends the stop of the current mode (0 in debug, 0x30 in run and homing, both where the mode "
                "is unknown), then idle (0x10); soft reset (0x18) is off in the parameter file"
            )
        )
        self._offer(self.estop, emergency_stop(s), self.tr("{how}. Key: Esc").format(how=how))

    # --- actions --------------------------------------------------------------------------------
    @Slot()
    def emergency_stop(self) -> None:
        self.estop_sent.emit(self.describe_emergency_stop(self._session.emergency_stop()))

    def describe_emergency_stop(self, parts: tuple[EStopPart, ...]) -> str:
        if not parts:
            return self.tr("Emergency stop: not connected, nothing was sent.")
        names = {
            EStopPart.STOP_BYTE: self.tr("0x30 (pause)"),
            EStopPart.STOP_LINE: self.tr("0 (stop)"),
            EStopPart.IDLE: self.tr("0x10 (idle)"),
            EStopPart.SOFT_RESET: self.tr("0x18 (soft reset)"),
        }
        sent = ", ".join(names[part] for part in parts)
        return self.tr("Emergency stop sent: {parts}.").format(parts=sent)

    @Slot(object)
    def _request_mode(self, mode: Mode) -> None:
        if mode_switch(self._situation(), mode) is not None or not self._motion_wanted(mode):
            return
        self._busy_job = self._session.set_mode(mode).id
        self._refresh()

    def confirm_motion(self, mode: Mode) -> Answer:
        """Asks before a mode that moves the arm by itself; tests replace it on the instance."""
        degrees = self._session.positions.degrees(self._context.robot.parameters)
        not_homed = self._session.position_trust is PositionTrust.NOT_HOMED
        return ask(self, motion_question(mode, degrees, self.known_run_program, not_homed))

    def motion_confirmed(self, mode: Mode) -> bool:
        """Whether the technician wants `mode`'s motion (asked unless answered "don't ask again" on this
        connection; always while not homed). Also for the console's raw mode bytes."""
        if mode not in MOVING_MODES:
            return True  # idle, debug and file mode move nothing by themselves (not homed or not)
        not_homed = self._session.position_trust is PositionTrust.NOT_HOMED and mode is not Mode.HOMING
        if not self._unasked.needs_asking(mode) and not not_homed:  # not homed: asked every time
            return True
        connection = self._unasked.connection
        answer = self.confirm_motion(mode)
        # The dialog runs its own event loop: the link may have closed meanwhile.
        if answer is Answer.CANCEL or connection != self._unasked.connection:
            return False
        if answer is Answer.YES_UNTIL_DISCONNECT:
            self._unasked.remember(mode)
        return True

    def _motion_wanted(self, mode: Mode) -> bool:
        # The dialog runs its own event loop: the mode may have changed meanwhile.
        return self.motion_confirmed(mode) and mode_switch(self._situation(), mode) is None

    def _servo(self, on: bool) -> None:
        self._session.servo(on)
        self.servo_on = on
        self.servo_changed.emit(on)

    def confirm_clear_position(self) -> bool:
        """Asks the technician; tests replace it on the instance."""
        answer = QMessageBox.question(
            self,
            self.tr("Clear position"),
            self.tr(
                "Set all position counters to zero where the arm stands now? The controller then takes this "
                "pose as its zero position; homing and programs depend on it."
            ),
        )
        return answer == QMessageBox.StandardButton.Yes

    @Slot()
    def _clear_position(self) -> None:
        if self.confirm_clear_position():
            self._session.clear_position()

    # --- session events -------------------------------------------------------------------------
    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._state = event.state
        self._unasked.note_state(event.state)
        if not event.state.is_open:
            self._mode = None
            self._busy_job = None
            self.servo_on = None
            self.servo_changed.emit(None)
        self._refresh()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        self._mode = mode
        self._refresh()

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if event.job_id == self._busy_job:
            self._busy_job = None
            self._refresh()
