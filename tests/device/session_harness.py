"""A Session connected to the simulated controller through sim://, with its events recorded for tests."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

from app.device.events import SessionEvent
from app.device.link import Direction, Traffic
from app.device.session import Session, SessionOptions
from app.device.simulator.clock import ManualClock
from app.device.simulator.controller import SimulatedController
from app.robot.params.document import vendor_parameters

T = TypeVar("T")


class Recorded:
    def __init__(self) -> None:
        self.events: list[SessionEvent] = []
        self.cond = threading.Condition()

    def __call__(self, event: SessionEvent) -> None:
        with self.cond:
            self.events.append(event)
            self.cond.notify_all()

    def of(self, kind: type[T]) -> list[T]:
        with self.cond:
            return [e for e in self.events if isinstance(e, kind)]

    def sent(self) -> bytes:
        """Every byte the host wrote, in order."""
        from app.device.events import TrafficPassed

        out = [e.traffic for e in self.of(TrafficPassed) if e.traffic.direction is Direction.OUT]
        return b"".join(t.data for t in out)

    def traffic_out(self) -> list[Traffic]:
        from app.device.events import TrafficPassed

        return [e.traffic for e in self.of(TrafficPassed) if e.traffic.direction is Direction.OUT]


def wait_until(predicate: Callable[[], bool], timeout: float = 5.0, step: float = 0.01) -> bool:
    """Wall time only for the link's threads to deliver; a simulated controller's clock is advanced by the
    tests themselves."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return predicate()


@dataclass
class SimSession:
    """A session, what it emitted, and the simulated controller at the other end of its link; `clock`, where
    given, is the session's own (when positions stood still or turned stale), stepped by the test."""

    session: Session
    events: Recorded
    controller: SimulatedController
    clock: ManualClock | None = None


def connected_session(url: str, poll_hz: float = 20.0, clock: ManualClock | None = None) -> SimSession:
    events = Recorded()
    options = SessionOptions(poll_hz=poll_hz, clock=time.monotonic if clock is None else clock.now)
    session = Session(events, options, parameters=vendor_parameters())
    session.connect(url).result(5)
    assert session.link is not None
    controller = session.link.port.controller
    assert wait_until(lambda: session.mode is not None), "no answer to 0x05"
    return SimSession(session, events, controller, clock)
