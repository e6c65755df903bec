"""The hold-jog state machine: one jog at a time, started on press, stopped on release or any safety stop."""

from __future__ import annotations

from collections.abc import Callable
from enum import Enum

from PySide6.QtCore import QObject, QTimer, Signal, Slot

from app.widgets.jog_pad import JogKey


class HoldState(Enum):
    IDLE = "idle"
    HOLDING = "holding"


class StopReason(Enum):
    """Why a hold ended; everything but RELEASED is shown to the person jogging."""

    RELEASED = "released"
    SECOND_KEY = "second key"
    FOCUS_LOST = "focus lost"
    DEACTIVATED = "window deactivated"
    DISCONNECTED = "disconnected"
    EXIT = "exit"
    MAX_HOLD = "maximum hold time"
    LIMIT = "soft limit ahead"
    MODE_CHANGED = "mode changed"
    STOP_BUTTON = "stop button"
    HIDDEN = "panel hidden"


class HoldJog(QObject):
    """`start(key)` returns False where the jog was refused (nothing was sent); `stop(key)` sends the stop.
    A press while another key is held stops the held one and starts nothing: two keys at once are a slip,
    not a wish. A press of the held key again (auto-repeat) does nothing."""

    stopped = Signal(object, object)  # JogKey, StopReason

    def __init__(
        self,
        start: Callable[[JogKey], bool],
        stop: Callable[[JogKey], None],
        max_hold_s: float,
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self._start = start
        self._stop = stop
        self._state = HoldState.IDLE
        self._held: JogKey | None = None
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._on_timeout)
        self.set_max_hold(max_hold_s)

    @property
    def state(self) -> HoldState:
        return self._state

    @property
    def held(self) -> JogKey | None:
        return self._held

    def set_max_hold(self, seconds: float) -> None:
        self._timer.setInterval(max(1, round(seconds * 1000)))

    def press(self, key: JogKey) -> None:
        if self._state is HoldState.HOLDING:
            if key != self._held:
                self.stop(StopReason.SECOND_KEY)
            return
        if not self._start(key):
            return
        self._held = key
        self._state = HoldState.HOLDING
        self._timer.start()

    def release(self, key: JogKey) -> None:
        if self._state is HoldState.HOLDING and key == self._held:
            self.stop(StopReason.RELEASED)

    def stop(self, reason: StopReason) -> None:
        """Send the stop of the held jog, if any."""
        if self._state is not HoldState.HOLDING or self._held is None:
            return
        key, self._held = self._held, None
        self._state = HoldState.IDLE
        self._timer.stop()
        self._stop(key)
        self.stopped.emit(key, reason)

    @Slot()
    def _on_timeout(self) -> None:
        self.stop(StopReason.MAX_HOLD)
