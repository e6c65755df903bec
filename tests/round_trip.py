"""Waiting on the line instead of the wall clock, for tests that check that something did *not* happen."""

from __future__ import annotations

import threading
from collections.abc import Callable

from app.device import protocol
from app.device.events import JobKind, SessionEvent, TrafficPassed
from app.device.link import Direction
from app.device.messages import ControlByte, ModeReport
from app.device.session import Session, SessionOptions
from app.findings import Text


def round_trip(session: Session, timeout: float = 5.0) -> None:
    """Returns once a 0x05 queued now has been answered. The line keeps its order, so by then every byte
    queued before it (and every job submitted before) has reached the controller and been acted on, and
    whatever the controller sent before its answer has arrived. Not in file mode: 0x05 is silent there."""

    def ask(job) -> ModeReport:
        silent = Text("0x05 was not answered", "0x05 没有应答")
        return session.send_and_await(job, protocol.control(ControlByte.QUERY), ModeReport, timeout, silent)

    session.submit(JobKind.QUERY, ask).result(timeout + 5.0)


def flushed(session: Session, timeout: float = 5.0) -> None:
    """Returns once every byte queued so far has been written: the link writes in order, so an empty
    message queued now is done after them. Needs no answer (for a controller made silent)."""
    ticket = session.send(b"")
    assert ticket is not None and session.link is not None
    assert session.link.wait_sent(ticket, timeout), "the link did not write what was queued"


class PollWitness:
    """A second session polling an idle simulated controller at the same rate: once it has sent `n` polls
    more, `n - 1` poll periods at least have passed for the session under test too, however slow the
    machine (both pollers are the same code on alike threads). For checks that a poller stayed silent."""

    def __init__(self, poll_hz: float) -> None:
        self._polls = 0
        self._cond = threading.Condition()
        self.session = Session(self._record, SessionOptions(poll_hz=poll_hz))
        self.session.connect("sim://?clock=manual").result(5)

    def _record(self, event: SessionEvent) -> None:
        if isinstance(event, TrafficPassed) and event.traffic.direction is Direction.OUT:
            with self._cond:
                self._polls += event.traffic.data.count(bytes([ControlByte.QUERY]))
                self._cond.notify_all()

    def after(self, n: int) -> Callable[[], bool]:
        """A condition to wait on (`wait_until`, `qtbot.waitUntil`): `n` more polls from now have gone out."""
        with self._cond:
            start = self._polls

        def passed() -> bool:
            with self._cond:
                return self._polls >= start + n

        return passed

    def wait_polls(self, n: int, timeout: float = 10.0) -> None:
        """Block (not on the GUI thread: use `after` there) until `n` more polls have gone out."""
        with self._cond:
            start = self._polls
            assert self._cond.wait_for(lambda: self._polls >= start + n, timeout), (
                "the witness stopped polling"
            )

    def close(self) -> None:
        self.session.close()
