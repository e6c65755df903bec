"""Speed, acceleration, deceleration (`P VE=` `P AC=` `P DE=`): sent while dragging, confirmed by `P=VE`."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import Enum
from functools import partial

from PySide6.QtCore import QObject, Qt, QTimer, Signal, Slot
from PySide6.QtWidgets import (
    QComboBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSlider,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app.device.events import JobFinished, StateChanged
from app.device.jobs import Job
from app.device.messages import Mode, ValueReply
from app.robot.params.model import RobotParameters
from app.ui import settings as keys
from app.ui.context import StudioContext

SPEED_NAMES = ("VE", "AC", "DE")
SEND_INTERVAL_S = 0.1  # at most 10 lines a second while a slider is dragged
COMMIT_DELAY_MS = 150  # keys or wheel steps on a slider: one line at the end of a burst
VE_MIN = 100
ACCEL_MIN = 1_000
ACCEL_MAX = 1_000_000
_PRESET_ORDER = ("slow", "normal", "fast")
# A value sent during a move waits for the move's end, while its query is answered at once with the value
# before it: a different answer is asked again this often, so many times (a move of the jog pad ends well
# within those 15 s).
RECHECK_MS = 500
RECHECKS = 30


@dataclass(frozen=True, slots=True)
class SpeedValues:
    """VE (pulses/s), AC and DE (pulses/s²) as the controller confirmed them; None where not confirmed."""

    ve: int | None = None
    ac: int | None = None
    de: int | None = None

    def get(self, name: str) -> int | None:
        return {"VE": self.ve, "AC": self.ac, "DE": self.de}[name]

    def with_value(self, name: str, value: int | None) -> SpeedValues:
        return replace(self, **{name.lower(): value})


class Confirmation(Enum):
    UNKNOWN = "unknown"  # nothing sent or read yet
    PENDING = "pending"  # sent; the query is under way
    CONFIRMED = "confirmed"
    DIFFERENT = "different"  # the controller reports another value
    NO_REPLY = "no reply"


class SendThrottle(QObject):
    """Passes on at most one value per `interval_s`; a value offered too soon goes out when the interval
    ends, so the last value of a pause in the drag is never lost."""

    def __init__(
        self,
        send: Callable[[int], None],
        interval_s: float = SEND_INTERVAL_S,
        clock: Callable[[], float] = time.monotonic,
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self._send = send
        self._interval = interval_s
        self._clock = clock
        self._last = -float("inf")
        self._pending: int | None = None
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._flush)

    def offer(self, value: int) -> None:
        now = self._clock()
        if now - self._last >= self._interval:
            self._pending = None
            self._timer.stop()
            self._emit(value, now)
            return
        self._pending = value
        if not self._timer.isActive():
            wait = self._interval - (now - self._last)
            self._timer.start(max(1, int(wait * 1000) + 1))

    def cancel(self) -> None:
        self._pending = None
        self._timer.stop()

    def _emit(self, value: int, now: float) -> None:
        self._last = now
        self._send(value)

    @Slot()
    def _flush(self) -> None:
        value, self._pending = self._pending, None
        if value is not None:
            now = self._clock()
            if now - self._last < self._interval:  # a timer may fire a little early
                self.offer(value)
                return
            self._emit(value, now)


def _fastest_joint(params: RobotParameters) -> int:
    """The joint that turns fastest at a given pulse rate: the one with the fewest pulses per revolution."""
    return min(range(1, 7), key=lambda j: params.pulses_per_rev[j - 1])


class SpeedControl(QWidget):
    """Slider and spin box of one value; emits `value_sent(name, value, final)` as it is to go out."""

    value_sent = Signal(str, int, bool)

    def __init__(self, name: str, minimum: int, maximum: int, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.name = name
        self.slider = QSlider(Qt.Orientation.Horizontal, self)
        self.slider.setObjectName(f"slider_{name}")
        self.slider.setRange(minimum, maximum)
        self.slider.setSingleStep(max(1, (maximum - minimum) // 200))
        self.slider.setPageStep(max(1, (maximum - minimum) // 20))
        self.spin = QSpinBox(self)
        self.spin.setObjectName(f"spin_{name}")
        self.spin.setRange(minimum, maximum)
        self.spin.setKeyboardTracking(False)  # one value when typing ends, not one per digit
        self.spin.setGroupSeparatorShown(True)
        self.spin.setSuffix(self.tr(" pulses/s") if name == "VE" else self.tr(" pulses/s²"))
        self.joint_speed = QLabel(self)
        self.joint_speed.setObjectName(f"joint_speed_{name}")
        self.confirmation = QLabel(self)
        self.confirmation.setObjectName(f"confirmation_{name}")
        self.state = Confirmation.UNKNOWN
        self._throttle = SendThrottle(lambda v: self.value_sent.emit(self.name, v, False), parent=self)
        self._commit_timer = QTimer(self)
        self._commit_timer.setSingleShot(True)
        self._commit_timer.setInterval(COMMIT_DELAY_MS)
        self._commit_timer.timeout.connect(self.commit)
        self.slider.valueChanged.connect(self._on_slider)
        self.slider.sliderReleased.connect(self.commit)
        self.spin.valueChanged.connect(self._on_spin)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.slider, 2)
        layout.addWidget(self.spin, 1)

    @property
    def value(self) -> int:
        return self.spin.value()

    def show_value(self, value: int) -> None:
        """Set without sending (a value read from the controller or a preset about to be committed)."""
        for widget in (self.slider, self.spin):
            widget.blockSignals(True)
            widget.setValue(value)
            widget.blockSignals(False)

    @Slot(int)
    def _on_slider(self, value: int) -> None:
        self.spin.blockSignals(True)
        self.spin.setValue(value)
        self.spin.blockSignals(False)
        self.show_confirmation(Confirmation.UNKNOWN)
        if self.slider.isSliderDown():
            self._throttle.offer(value)
        else:
            self._commit_timer.start()

    @Slot(int)
    def _on_spin(self, value: int) -> None:
        self.slider.blockSignals(True)
        self.slider.setValue(value)
        self.slider.blockSignals(False)
        self.show_confirmation(Confirmation.UNKNOWN)
        self._commit_timer.start()

    @Slot()
    def commit(self) -> None:
        """The final value: sent once, then confirmed."""
        self._throttle.cancel()
        self._commit_timer.stop()
        self.value_sent.emit(self.name, self.value, True)

    def show_confirmation(self, state: Confirmation, reported: int | None = None) -> None:
        self.state = state
        texts = {
            Confirmation.UNKNOWN: (self.tr("not confirmed"), "color: #666;"),
            Confirmation.PENDING: (self.tr("confirming…"), "color: #666;"),
            Confirmation.CONFIRMED: (self.tr("✔ confirmed"), "color: #2e7d32; font-weight: bold;"),
            Confirmation.DIFFERENT: (
                self.tr("✘ controller has {value}").format(value=reported),
                "color: #b00020; font-weight: bold;",
            ),
            Confirmation.NO_REPLY: (
                self.tr("✘ no reply: not confirmed"),
                "color: #b00020; font-weight: bold;",
            ),
        }
        text, style = texts[state]
        self.confirmation.setText(text)
        self.confirmation.setStyleSheet(style)


class SpeedPanel(QWidget):
    """VE, AC and DE of the controller (debug mode only). `speed_confirmed` carries the values the
    controller confirmed, for the jog pad's stop-before-the-limit estimate."""

    speed_confirmed = Signal(object)  # SpeedValues

    def __init__(self, context: StudioContext, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._session = context.session
        self._connected = context.session.state.is_open
        self._mode: Mode | None = context.session.mode
        self._queries: dict[int, tuple[Job, str, int | None, int]] = {}  # id -> job, name, sent, rechecks
        self._latest: dict[str, int] = {}  # name -> id of the newest query (older answers are stale)
        self._confirmed = SpeedValues()
        params = context.robot.parameters
        ve_max = max(int(params.vpp), *(p.get("VE", 0) for p in self._presets().values()))
        accel_max = max(ACCEL_MAX, int(2 * max(params.ac, params.de)))
        self.controls: dict[str, SpeedControl] = {
            "VE": SpeedControl("VE", VE_MIN, ve_max, self),
            "AC": SpeedControl("AC", ACCEL_MIN, accel_max, self),
            "DE": SpeedControl("DE", ACCEL_MIN, accel_max, self),
        }
        titles = {
            "VE": self.tr("Speed VE"),
            "AC": self.tr("Acceleration AC"),
            "DE": self.tr("Deceleration DE"),
        }
        grid = QGridLayout()
        for row, name in enumerate(SPEED_NAMES):
            control = self.controls[name]
            control.value_sent.connect(self._send)
            grid.addWidget(QLabel(titles[name], self), row, 0)
            grid.addWidget(control, row, 1)
            grid.addWidget(control.joint_speed, row, 2)
            grid.addWidget(control.confirmation, row, 3)
        grid.setColumnStretch(1, 1)
        self.presets = QComboBox(self)
        self.presets.setObjectName("speed_presets")
        self.apply_preset = QPushButton(self.tr("Apply"), self)
        self.apply_preset.setObjectName("apply_preset")
        self.apply_preset.setToolTip(self.tr("Send the preset's VE, AC and DE to the controller"))
        self.save_preset = QPushButton(self.tr("Save current values"), self)
        self.save_preset.setObjectName("save_preset")
        self.save_preset.setToolTip(self.tr("Store the values shown above as this preset"))
        self.apply_preset.clicked.connect(self.apply_selected_preset)
        self.save_preset.clicked.connect(self.save_selected_preset)
        presets_row = QHBoxLayout()
        presets_row.addWidget(QLabel(self.tr("Preset:"), self))
        presets_row.addWidget(self.presets, 1)
        presets_row.addWidget(self.apply_preset)
        presets_row.addWidget(self.save_preset)
        self.hint = QLabel(
            self.tr("P commands are debug commands: switch to debug mode to change them."), self
        )
        self.hint.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addLayout(grid)
        layout.addLayout(presets_row)
        layout.addWidget(self.hint)
        layout.addStretch(1)

        self._fill_presets()
        for name in SPEED_NAMES:
            self.controls[name].show_value(int(self._parameter_value(name)))
            self.controls[name].show_confirmation(Confirmation.UNKNOWN)
        for control in self.controls.values():
            control.slider.valueChanged.connect(self._show_joint_speeds)
            control.spin.valueChanged.connect(self._show_joint_speeds)
        context.bridge.state_changed.connect(self._on_state)
        context.bridge.mode_changed.connect(self._on_mode)
        context.bridge.job_finished.connect(self._on_job_finished)
        context.robot.changed.connect(self._show_joint_speeds)
        self._show_joint_speeds()
        self._update_available()

    # --- values ---------------------------------------------------------------------------------
    def _parameter_value(self, name: str) -> float:
        params = self._context.robot.parameters
        return {"VE": params.ve, "AC": params.ac, "DE": params.de}[name]

    @property
    def confirmed(self) -> SpeedValues:
        return self._confirmed

    def _set_confirmed(self, name: str, value: int | None) -> None:
        values = self._confirmed.with_value(name, value)
        if values != self._confirmed:
            self._confirmed = values
            self.speed_confirmed.emit(values)

    @Slot()
    def _show_joint_speeds(self, *_args: object) -> None:
        params = self._context.robot.parameters
        joint = _fastest_joint(params)
        tip = self.tr("Joint speed of the fastest joint, J{joint} ({pulses} pulses per revolution)").format(
            joint=joint, pulses=params.pulses_per_rev[joint - 1]
        )
        for name, control in self.controls.items():
            degrees = params.pulses_to_degrees(joint, control.value)
            unit = "°/s" if name == "VE" else "°/s²"
            control.joint_speed.setText(
                self.tr("J{joint}: {value} {unit}").format(joint=joint, value=f"{degrees:.2f}", unit=unit)
            )
            control.joint_speed.setToolTip(tip)

    # --- sending and confirming -----------------------------------------------------------------
    @Slot(str, int, bool)
    def _send(self, name: str, value: int, final: bool) -> None:
        if not self._available():
            return
        self._session.set_value(name, value)
        self._set_confirmed(name, None)
        if final:
            self._ask(name, value)
        else:
            self.controls[name].show_confirmation(Confirmation.UNKNOWN)

    def _ask(self, name: str, expected: int | None, rechecks: int = RECHECKS) -> None:
        job = self._session.query(name)
        self._queries[job.id] = (job, name, expected, rechecks)
        self._latest[name] = job.id
        if rechecks == RECHECKS:  # a recheck leaves the difference shown until it is resolved
            self.controls[name].show_confirmation(Confirmation.PENDING)

    def _recheck(self, name: str, expected: int, rechecks: int, job_id: int) -> None:
        if self._latest.get(name) == job_id and self._available():  # no newer value went out since
            self._ask(name, expected, rechecks)

    def read_from_controller(self) -> None:
        """`P=VE`, `P=AC`, `P=DE`: show what the controller holds (on entering debug mode)."""
        if self._available():
            for name in SPEED_NAMES:
                self._ask(name, None)

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        entry = self._queries.pop(event.job_id, None)
        if entry is None:
            return
        job, name, expected, rechecks = entry
        if self._latest.get(name) != event.job_id:
            return  # a newer value went out since: this answer is stale
        control = self.controls[name]
        reply = None if job.future.exception(0) is not None else job.future.result(0)
        number = reply.number if isinstance(reply, ValueReply) else None
        if number is None:
            control.show_confirmation(Confirmation.NO_REPLY)
            self._set_confirmed(name, None)
            return
        reported = round(number)
        if expected is None:
            control.show_value(max(control.slider.minimum(), min(reported, control.slider.maximum())))
            self._show_joint_speeds()
        if expected is None or reported == expected:
            control.show_confirmation(Confirmation.CONFIRMED)
            self._set_confirmed(name, reported)
        else:
            control.show_confirmation(Confirmation.DIFFERENT, reported)
            self._set_confirmed(name, reported)
            if expected is not None and rechecks > 0:
                recheck = partial(self._recheck, name, expected, rechecks - 1, event.job_id)
                QTimer.singleShot(RECHECK_MS, self, recheck)

    # --- presets --------------------------------------------------------------------------------
    def _presets(self) -> dict[str, dict[str, int]]:
        """The stored presets, leaving out any entry that is not three positive VE AC DE numbers."""
        stored = self._context.settings.get(keys.SPEED_PRESETS)
        return {
            str(name): {k: int(v) for k, v in values.items() if k in SPEED_NAMES}
            for name, values in stored.items()
            if isinstance(values, dict)
            and all(isinstance(values.get(k), int) and values[k] > 0 for k in SPEED_NAMES)
        }

    def _fill_presets(self) -> None:
        names = {"slow": self.tr("Slow"), "normal": self.tr("Normal"), "fast": self.tr("Fast")}
        stored = self._presets()
        order = [k for k in _PRESET_ORDER if k in stored]
        order += sorted(k for k in stored if k not in _PRESET_ORDER)
        current = self.presets.currentData()
        self.presets.clear()
        for key in order:
            self.presets.addItem(names.get(key, key), key)
        index = self.presets.findData(current if current is not None else "normal")
        self.presets.setCurrentIndex(max(index, 0))

    def preset_index(self, key: str) -> int:
        return self.presets.findData(key)

    @Slot()
    def apply_selected_preset(self) -> None:
        values = self._presets().get(self.presets.currentData(), {})
        for name in SPEED_NAMES:
            if name in values:
                control = self.controls[name]
                value = max(control.slider.minimum(), min(int(values[name]), control.slider.maximum()))
                control.show_value(value)
                control.commit()
        self._show_joint_speeds()

    @Slot()
    def save_selected_preset(self) -> None:
        key = self.presets.currentData()
        if key is None:
            return
        stored = dict(self._presets())
        stored[key] = {name: self.controls[name].value for name in SPEED_NAMES}
        self._context.settings.set(keys.SPEED_PRESETS, stored)

    # --- availability ---------------------------------------------------------------------------
    def _available(self) -> bool:
        return self._connected and self._mode is Mode.DEBUG

    def _update_available(self) -> None:
        available = self._available()
        for control in self.controls.values():
            control.setEnabled(available)
        self.apply_preset.setEnabled(available)
        self.hint.setVisible(not available)

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._connected = event.state.is_open
        if not self._connected:
            self._mode = None
            self._confirmed = SpeedValues()
            self.speed_confirmed.emit(self._confirmed)
            for control in self.controls.values():
                control.show_confirmation(Confirmation.UNKNOWN)
        self._update_available()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        entered = mode is Mode.DEBUG and self._mode is not Mode.DEBUG
        self._mode = mode
        self._update_available()
        if entered:
            self.read_from_controller()
