"""The arm's joint positions as the controller last reported them: `J#=pulses` replies and teach output."""

from __future__ import annotations

import threading
from dataclasses import dataclass

from app.device.messages import Message, TeachForm, TeachPosition, ValueReply
from app.robot.params.model import JOINTS, RobotParameters

POSITION_QUERY_NAMES = tuple(f"J{j}" for j in range(1, JOINTS + 1))


@dataclass(frozen=True, slots=True)
class JointPositions:
    """Position counters of J1…J6 in pulses (None: not reported yet), with the monotonic time of the
    newest report; `stale_since` (wall time, as `time.time()`) where the arm may have moved since without
    a report (`Session.positions` fills it in; None: current, as far as the session knows)."""

    pulses: tuple[int | None, ...]
    time: float
    stale_since: float | None = None

    def degrees(self, params: RobotParameters) -> tuple[float | None, ...]:
        return tuple(
            None if p is None else params.pulses_to_degrees(j, p) for j, p in enumerate(self.pulses, start=1)
        )

    @property
    def complete(self) -> bool:
        return all(p is not None for p in self.pulses)


def closes_reading(message: Message) -> bool:
    """The reply that ends a poll round (`J6=`, the last asked), or teach output: a whole reading, the one
    taken into the history."""
    if isinstance(message, ValueReply):
        return message.name.upper() == POSITION_QUERY_NAMES[-1]
    return isinstance(message, TeachPosition) and message.form is TeachForm.JOINT


class PositionTracker:
    """Fed every message; `update` returns the new positions when a message changed them."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._pulses: list[int | None] = [None] * JOINTS
        self._time = 0.0

    def current(self) -> JointPositions:
        with self._lock:
            return JointPositions(tuple(self._pulses), self._time)

    def update(self, message: Message, now: float, params: RobotParameters | None) -> JointPositions | None:
        with self._lock:
            if isinstance(message, ValueReply) and message.name.upper() in POSITION_QUERY_NAMES:
                number = message.number
                if number is None:
                    return None
                self._pulses[int(message.name[1]) - 1] = round(number)
            elif (
                isinstance(message, TeachPosition) and message.form is TeachForm.JOINT and params is not None
            ):
                self._pulses = [params.degrees_to_pulses(j, a) for j, a in enumerate(message.values, start=1)]
            else:
                return None
            self._time = now
            return JointPositions(tuple(self._pulses), now)

    def forget(self) -> None:
        with self._lock:
            self._pulses = [None] * JOINTS
