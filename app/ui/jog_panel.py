"""The jog dock: the jog pad wired to the session, step and hold jogs, soft-limit checks, safety stops.

Every jog passes the motion guard (host-enforced soft limits) first. A hold is stopped on release and also
on focus loss, window deactivation, a second key, disconnect, exit (`stop_all_motion`), after the maximum
hold time, and ahead of a soft limit as the polled positions approach it.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import replace

from PySide6.QtCore import QEvent, QObject, Qt, Slot
from PySide6.QtGui import QHideEvent, QShowEvent
from PySide6.QtWidgets import QApplication, QMessageBox, QVBoxLayout, QWidget

from app.device.conventions import TEACH_DECIMALS
from app.device.events import StateChanged
from app.device.messages import Alarm, ErrorReply, Message, Mode
from app.device.motion_guard import Refusal
from app.device.position_trust import NOT_HOMED_REFUSAL, PositionTrust
from app.device.positions import JointPositions
from app.device.protocol import JogDirection
from app.robot.kinematics.base import CartesianAxis, Pose
from app.robot.kinematics.orientation import abc_from_matrix, matrix_from_abc
from app.robot.kinematics.segment import Blocked, Obstacle, follow_line, line_path
from app.ui import settings as keys
from app.ui.context import StudioContext
from app.ui.hold_jog import HoldJog, HoldState, StopReason
from app.ui.language import message_language
from app.ui.speed_panel import SpeedValues
from app.widgets.jog_pad import JogKey, JogMode, JogPad

SWING_END_DEG = 90.0  # `J#>` swings between 0° and +90°, `J#<` between 0° and −90°
MAX_STEP_JUMP_DEG = 30.0  # a Cartesian step needing more of a joint would flip the arm, not nudge it
LINE_CHECK_STEP_MM = 1.0  # a step's line is checked on the points of the controller's default UNIT
REACHED_DEG = 0.01  # a step target this close counts as reached
SETTLED_S = 1.0  # a step target not reached this long after it was sent, with the arm at rest: given up


class JogPanel(QWidget):
    """The jog pad with its session. `stop_all_motion()` is for the main window's closeEvent and must be
    called before a disconnect; `confirm_swing` is the seam tests override."""

    def __init__(self, context: StudioContext, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._session = context.session
        settings = context.settings
        self.pad = JogPad(self)
        try:
            self.pad.set_jog_mode(JogMode(settings.get(keys.JOG_MODE)))
        except ValueError:
            self.pad.set_jog_mode(JogMode.STEP)
        self.pad.set_step(settings.get(keys.JOG_STEP))
        self.pad.set_keyboard_enabled(settings.get(keys.KEYBOARD_JOG))
        self.hold = HoldJog(self._start_hold, self._stop_hold, settings.get(keys.MAX_HOLD_S), self)
        self._speed = SpeedValues()
        self._connected = context.session.state.is_open
        self._mode: Mode | None = context.session.mode
        self._previous: tuple[float | None, ...] | None = None  # degrees of the report before the last
        self._targets: dict[int, float] = {}  # step targets sent and not reached yet (°)
        self._targets_sent_at = 0.0
        self._swinging = False  # a swing runs until stopped: no other jog meanwhile
        self._watched_window: QWidget | None = None
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.pad)

        self.pad.hold_pressed.connect(self.hold.press)
        self.pad.hold_released.connect(self.hold.release)
        self.pad.step_requested.connect(self._step)
        self.pad.swing_requested.connect(self._swing)
        self.pad.stop_requested.connect(self._stop_button)
        self.pad.debug_requested.connect(self._request_debug)
        self.pad.jog_mode_changed.connect(self._on_jog_mode)
        self.pad.step_changed.connect(lambda size: settings.set(keys.JOG_STEP, size))
        self.pad.keyboard_toggled.connect(lambda on: settings.set(keys.KEYBOARD_JOG, on))
        self.hold.stopped.connect(self._on_hold_stopped)
        bridge = context.bridge
        bridge.state_changed.connect(self._on_state)
        bridge.mode_changed.connect(self._on_mode)
        bridge.positions_changed.connect(self._on_positions)
        bridge.message_received.connect(self._on_message)
        app = QApplication.instance()
        if isinstance(app, QApplication):
            app.focusChanged.connect(self._on_focus_changed)
            app.applicationStateChanged.connect(self._on_application_state)
        # The guard needs a current position before any jog: positions are polled in debug mode.
        self._session.request_positions()
        self._update_available()

    # --- public ---------------------------------------------------------------------------------
    def stop_all_motion(self) -> None:
        """Stop a hold-jog and any step or swing this pad started (the main window's closeEvent, and before
        a disconnect: after one nothing can be sent)."""
        moving = bool(self._targets) or self._swinging
        self.hold.stop(StopReason.EXIT)
        if moving and self._connected and self._mode is Mode.DEBUG:
            self._session.stop_motion()
        self._forget_motion()

    def confirm_swing(self, joint: int, positive: bool) -> bool:
        """Asks before a repeated swing: it runs until stopped."""
        end = "+90" if positive else "−90"
        answer = QMessageBox.question(
            self,
            self.tr("Swing J{joint}").format(joint=joint),
            self.tr(
                "J{joint} will swing between 0° and {end}° again and again until you press Stop. "
                "Is the arm's whole path clear?"
            ).format(joint=joint, end=end),
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No,
            QMessageBox.StandardButton.No,
        )
        return answer == QMessageBox.StandardButton.Yes

    @Slot(object)
    def set_speed_values(self, values: SpeedValues) -> None:
        """The speed panel's confirmed VE / DE: the braking estimate of the stop before a limit uses them."""
        self._speed = values

    # --- availability ---------------------------------------------------------------------------
    def _jog_available(self) -> bool:
        return self._connected and self._mode is Mode.DEBUG

    def _update_available(self) -> None:
        self.pad.set_jog_available(self._jog_available())
        self.pad.show_debug_hint(not self._jog_available(), self._connected)

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._connected = event.state.is_open
        if not self._connected:
            self.hold.stop(StopReason.DISCONNECTED)
            self._mode = None
            self._forget_motion()
            self._previous = None
        self._update_available()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        if mode is not Mode.DEBUG:
            self.hold.stop(StopReason.MODE_CHANGED)
            self._forget_motion()
        elif self._mode is not Mode.DEBUG:
            self._session.request_positions()
        self._mode = mode
        self._update_available()

    @Slot()
    def _request_debug(self) -> None:
        if self._connected:
            self._session.set_mode(Mode.DEBUG)

    @Slot(object)
    def _on_jog_mode(self, mode: JogMode) -> None:
        self.hold.stop(StopReason.RELEASED)
        self._context.settings.set(keys.JOG_MODE, mode.value)

    def _forget_motion(self) -> None:
        self._targets.clear()
        self._swinging = False

    def _refuse_while_swinging(self) -> bool:
        if self._swinging:
            self.pad.show_message(self.tr("A swing is running: press Stop first."), warning=True)
        return self._swinging

    def _refuse_not_homed(self, key: JogKey) -> bool:
        """Cartesian jogs move by our kinematics of the counters: after a soft reset these name the power-on
        pose wherever the arm stands. Joint jogs stay: they are how the arm is brought to a known pose."""
        refused = not isinstance(key.target, int) and self._session.position_trust is PositionTrust.NOT_HOMED
        if refused:
            self.pad.show_message(NOT_HOMED_REFUSAL.pick(message_language()), warning=True)
        return refused

    # --- what we know of the arm ----------------------------------------------------------------
    def _degrees(self) -> tuple[float | None, ...]:
        return self._session.positions.degrees(self._context.robot.parameters)

    def _base_degrees(self) -> tuple[float | None, ...]:
        """Where the arm will be once the steps under way have arrived."""
        current = list(self._degrees())
        for joint, target in self._targets.items():
            current[joint - 1] = target
        return tuple(current)

    def _speeds(self) -> tuple[float, float]:
        params = self._context.robot.parameters
        ve = self._speed.ve if self._speed.ve is not None else params.ve
        de = self._speed.de if self._speed.de is not None else params.de
        return float(ve), float(de)

    def _refuse(self, refusal: Refusal) -> None:
        self.pad.show_message(refusal.message.pick(message_language()), warning=True)

    def _position_unknown(self) -> None:
        self.pad.show_message(
            self.tr("The arm's position is not known yet: wait for the position readout, then jog again."),
            warning=True,
        )

    # --- hold -----------------------------------------------------------------------------------
    def _start_hold(self, key: JogKey) -> bool:
        if not self._jog_available() or self._refuse_while_swinging() or self._refuse_not_homed(key):
            return False
        guard = self._context.robot.guard
        degrees = self._degrees()
        direction = JogDirection.PLUS if key.side > 0 else JogDirection.MINUS
        if isinstance(key.target, int):
            angle = degrees[key.target - 1]
            if guard.active:
                if angle is None:
                    self._position_unknown()
                    return False
                refusal = guard.check_jog(key.target, key.side, angle)
                if refusal is not None:
                    self._refuse(refusal)
                    return False
            self._session.jog(key.target, direction)
        else:
            if guard.active:
                if any(d is None for d in degrees):
                    self._position_unknown()
                    return False
                joints = [float(d) for d in degrees if d is not None]
                step = self._context.robot.kinematics.cartesian_step(joints, key.target, 1.0, 1.0)
                if step is None:
                    self.pad.show_message(
                        self.tr("{line} refused: the arm cannot move that way from here (out of reach or at "
                                "a soft limit)").format(line=key.wire_name),
                        warning=True,
                    )  # fmt: skip
                    return False
            self._session.cartesian_jog(key.target, direction)
        self._targets.clear()
        self._previous = degrees
        self._session.request_positions()
        self.pad.show_message(self.tr("Jogging {line}…").format(line=key.wire_name))
        return True

    def _stop_hold(self, key: JogKey) -> None:
        if isinstance(key.target, int):
            self._session.jog_stop(key.target)
        else:
            self._session.stop_motion()  # the protocol has no Cartesian stop line but `0`

    @Slot(object, object)
    def _on_hold_stopped(self, key: JogKey, reason: StopReason) -> None:
        texts = {
            StopReason.RELEASED: self.tr("{line} stopped."),
            StopReason.SECOND_KEY: self.tr("{line} stopped: a second jog key was pressed."),
            StopReason.FOCUS_LOST: self.tr("{line} stopped: the jog pad lost the keyboard focus."),
            StopReason.DEACTIVATED: self.tr("{line} stopped: the window was deactivated."),
            StopReason.DISCONNECTED: self.tr("{line} ended: disconnected."),
            StopReason.EXIT: self.tr("{line} stopped."),
            StopReason.MAX_HOLD: self.tr("{line} stopped: held longer than {seconds:g} s."),
            StopReason.LIMIT: self.tr("{line} stopped ahead of the soft limit."),
            StopReason.MODE_CHANGED: self.tr("{line} stopped: the controller left debug mode."),
            StopReason.STOP_BUTTON: self.tr("{line} stopped."),
            StopReason.HIDDEN: self.tr("{line} stopped: the jog pad was hidden."),
        }
        seconds = self._context.settings.get(keys.MAX_HOLD_S)
        text = texts[reason].format(line=key.wire_name, seconds=seconds)
        self.pad.show_message(text, warning=reason not in (StopReason.RELEASED, StopReason.STOP_BUTTON))

    # --- steps ----------------------------------------------------------------------------------
    @Slot(object)
    def _step(self, key: JogKey) -> None:
        if not self._jog_available() or self._refuse_while_swinging() or self._refuse_not_homed(key):
            return
        size = self.pad.step
        if isinstance(key.target, int):
            self._joint_step(key.target, key.side * size)
        else:
            self._cartesian_step(key.target, key.side * size)

    def _joint_step(self, joint: int, amount: float) -> None:
        guard = self._context.robot.guard
        base = self._base_degrees()[joint - 1]
        if guard.active:
            if base is None:
                self._position_unknown()
                return
            refusal = guard.check_move({joint: base + amount})
            if refusal is not None:
                self._refuse(refusal)
                return
        self._session.move_joints({joint: amount}, relative=True)
        if base is not None:
            self._expect({joint: base + amount})
        sign = "+" if amount > 0 else "−"
        text = self.tr("J{joint} {sign}{step} ° step sent.")
        self.pad.show_message(text.format(joint=joint, sign=sign, step=f"{abs(amount):g}"))

    def _cartesian_step(self, axis: CartesianAxis, amount: float) -> None:
        """A straight G21 line to the moved pose, checked first on the points the controller will take."""
        base = self._base_degrees()
        if any(d is None for d in base):
            self._position_unknown()
            return
        joints = tuple(float(d) for d in base if d is not None)
        robot = self._context.robot
        line = f"T{axis.value}{'+' if amount > 0 else '-'}"
        start = robot.kinematics.fk(joints)
        target = cartesian_step_pose(start, axis, amount)
        path = line_path(start, target, LINE_CHECK_STEP_MM)
        followed = follow_line(robot.kinematics, joints, path, robot.parameters.limits, MAX_STEP_JUMP_DEG)
        if followed.blocked is not None:
            self.pad.show_message(self._blocked_text(line, followed.blocked, path.turn), warning=True)
            return
        for point in followed.joints[1:]:
            refusal = robot.guard.check_move(dict(enumerate(point, start=1)))
            if refusal is not None:
                self._refuse(refusal)
                return
        self._session.move_linear(target)
        self._expect(dict(enumerate(followed.end, start=1)))
        unit = "mm" if axis.is_linear else "°"
        self.pad.show_message(
            self.tr("{line} {step} {unit} step sent (a straight G21 line).").format(
                line=line, step=f"{abs(amount):g}", unit=unit
            )
        )

    def _blocked_text(self, line: str, blocked: Blocked, turn: bool) -> str:
        """Why a Cartesian step was refused, naming the first point of its line the arm cannot take."""
        where = self.tr("{along} {unit} into the line, at X {x} Y {y} Z {z} mm").format(
            along=f"{blocked.along:.1f}",
            unit="°" if turn else "mm",
            x=f"{blocked.pose.x:.1f}",
            y=f"{blocked.pose.y:.1f}",
            z=f"{blocked.pose.z:.1f}",
        )
        if blocked.obstacle is Obstacle.JOINT_LIMIT:
            text = (
                self.tr("{line} step refused: {where}, J{joint} would pass its positive limit {limit}°.")
                if blocked.side > 0
                else self.tr("{line} step refused: {where}, J{joint} would pass its negative limit {limit}°.")
            )
            return text.format(line=line, where=where, joint=blocked.joint, limit=f"{blocked.limit_deg:g}")
        if blocked.obstacle is Obstacle.POSTURE_FLIP:
            text = self.tr(
                "{line} step refused: {where}, the straight line needs J{joint} to jump by {jump}° (another "
                "posture of the arm)."
            )
            return text.format(line=line, where=where, joint=blocked.joint, jump=f"{blocked.angle_deg:.0f}")
        text = self.tr("{line} step refused: the straight line leaves the arm's reach {where}.")
        return text.format(line=line, where=where)

    def _expect(self, targets: Mapping[int, float]) -> None:
        self._targets.update(targets)
        self._targets_sent_at = time.monotonic()
        self._session.request_positions()

    # --- swings and stop ------------------------------------------------------------------------
    @Slot(int, bool)
    def _swing(self, joint: int, positive: bool) -> None:
        if not self._jog_available() or self._refuse_while_swinging() or self.hold.held is not None:
            return
        if not self.confirm_swing(joint, positive):
            return
        end = SWING_END_DEG if positive else -SWING_END_DEG
        for target in (end, 0.0):
            refusal = self._context.robot.guard.check_move({joint: target})
            if refusal is not None:
                self._refuse(refusal)
                return
        self._session.swing(joint, positive)
        self._swinging = True
        self.pad.show_message(self.tr("J{joint} swinging: press Stop to end it.").format(joint=joint))

    @Slot()
    def _stop_button(self) -> None:
        self.hold.stop(StopReason.STOP_BUTTON)
        self._session.stop_motion()
        self._forget_motion()

    # --- positions ------------------------------------------------------------------------------
    @Slot(object)
    def _on_positions(self, positions: JointPositions) -> None:
        degrees = positions.degrees(self._context.robot.parameters)
        previous, self._previous = self._previous, degrees
        held = self.hold.held
        if held is not None and self._must_stop(held, degrees, previous):
            self.hold.stop(StopReason.LIMIT)
        self._settle_targets(degrees, previous, positions.time)

    def _must_stop(
        self, key: JogKey, degrees: Sequence[float | None], previous: Sequence[float | None] | None
    ) -> bool:
        guard = self._context.robot.guard
        ve, de = self._speeds()
        period = 1.0 / self._session.position_hz  # polled while it jogs: the guard looks a period ahead
        if isinstance(key.target, int):
            angle = degrees[key.target - 1]
            return angle is not None and guard.must_stop(
                key.target, key.side, angle, ve, de, lookahead_s=period
            )
        # A Cartesian jog moves any joint, each in the direction it was seen to go; VE bounds its speed.
        if previous is None:
            return False
        for joint, (now, before) in enumerate(zip(degrees, previous, strict=True), start=1):
            if now is None or before is None or now == before:
                continue
            side = 1 if now > before else -1
            if guard.must_stop(joint, side, now, ve, de, lookahead_s=period):
                return True
        return False

    def _settle_targets(
        self, degrees: Sequence[float | None], previous: Sequence[float | None] | None, when: float
    ) -> None:
        for joint, target in list(self._targets.items()):
            angle = degrees[joint - 1]
            if angle is not None and abs(angle - target) <= REACHED_DEG:
                del self._targets[joint]
        at_rest = previous is not None and tuple(degrees) == tuple(previous)
        if self._targets and at_rest and when - self._targets_sent_at > SETTLED_S:
            self._targets.clear()  # refused or interrupted: the measured position counts again

    @Slot(object)
    def _on_message(self, message: Message) -> None:
        if isinstance(message, Alarm | ErrorReply) and self._mode is Mode.DEBUG:
            if isinstance(message, Alarm):
                self.hold.stop(StopReason.LIMIT)
            self._forget_motion()
            self.pad.show_message(self.tr("Controller: {text}").format(text=message.text), warning=True)

    # --- safety stops ---------------------------------------------------------------------------
    @Slot(QWidget, QWidget)
    def _on_focus_changed(self, _old: QWidget | None, new: QWidget | None) -> None:
        if self.hold.state is HoldState.HOLDING and (new is None or not self.isAncestorOf(new)):
            self.hold.stop(StopReason.FOCUS_LOST)

    @Slot(Qt.ApplicationState)
    def _on_application_state(self, state: Qt.ApplicationState) -> None:
        if state != Qt.ApplicationState.ApplicationActive:
            self.hold.stop(StopReason.DEACTIVATED)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        # getattr: a window being destroyed may still deliver events while this wrapper is torn down
        if watched is getattr(self, "_watched_window", None) and event.type() == QEvent.Type.WindowDeactivate:
            self.hold.stop(StopReason.DEACTIVATED)
        return super().eventFilter(watched, event)

    def showEvent(self, event: QShowEvent) -> None:
        super().showEvent(event)
        window = self.window()
        if window is not self._watched_window:
            if self._watched_window is not None:
                self._watched_window.removeEventFilter(self)
            window.installEventFilter(self)
            self._watched_window = window

    def hideEvent(self, event: QHideEvent) -> None:
        self.hold.stop(StopReason.HIDDEN)
        super().hideEvent(event)


def cartesian_step_pose(start: Pose, axis: CartesianAxis, amount: float) -> Pose:
    """The pose `amount` mm further along X/Y/Z, or with its angle A/B/C `amount` ° further, than `start`,
    rounded as the G21 line carries it (three decimals), so that the host checks the line that is sent.

    A turned angle is written back through its rotation: 5° B+ at B 180° is B 175° with A and C turned half
    round, A past 180° comes back from −180°, as the controller's angles go (B in [0°, 180°])."""
    field = axis.value.lower()
    moved = replace(start, **{field: getattr(start, field) + amount})
    if not axis.is_linear:
        a, b, c = abc_from_matrix(matrix_from_abc(moved.a, moved.b, moved.c))
        moved = replace(moved, a=a, b=b, c=c)
    x, y, z, a, b, c, d = (round(value, TEACH_DECIMALS) for value in (*moved.as_tuple(), moved.d))
    # −180.000 is the angle 180.000, written the way `normalize_deg` reads it
    a, c = (180.0 if value == -180.0 else value for value in (a, c))
    return Pose(x, y, z, a, b, c, d)
