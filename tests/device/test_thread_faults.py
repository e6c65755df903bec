"""Threads that cannot die silently: a callback's bug in the link's reader and writer, the job runner and the
session's poller is logged with its traceback, reported once, and the thread goes on."""

from __future__ import annotations

import logging
import threading
from collections.abc import Iterator

import pytest
import serial
from session_harness import Recorded, SimSession, connected_session, wait_until

from app.device.events import HealthChanged, InternalError, JobFinished, JobKind, JobProgress, TrafficPassed
from app.device.faults import Fault, FaultWatch
from app.device.jobs import JobRunner
from app.device.link import Link, Traffic
from app.device.session import Session, SessionOptions
from app.robot.params.document import vendor_parameters


def _errors(caplog: pytest.LogCaptureFixture, where: str) -> list[logging.LogRecord]:
    return [r for r in caplog.records if r.levelno >= logging.ERROR and r.getMessage().startswith(where)]


class Reported:
    """A FaultWatch's report: what it was told, with a condition to wait on."""

    def __init__(self) -> None:
        self.faults: list[Fault] = []
        self.cond = threading.Condition()

    def __call__(self, fault: Fault) -> None:
        with self.cond:
            self.faults.append(fault)
            self.cond.notify_all()


# --- the watch itself -------------------------------------------------------------------------------


class FakeClock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def _raise(exc: Exception) -> Exception:
    try:
        raise exc
    except Exception as caught:
        return caught  # with its traceback, as a thread's `except` sees it


def test_a_failure_repeating_is_reported_once_and_logged_now_and_then(caplog) -> None:
    clock, reported = FakeClock(), Reported()
    watch = FaultWatch(logging.getLogger("test.faults"), reported, every=1000, quiet_s=60.0, clock=clock)
    for _ in range(2500):  # 50 ms apart would be two minutes; here all at once
        watch.caught("link reader: on_receive", _raise(ValueError("listener bug")))
    assert reported.faults == [Fault("link reader: on_receive", "ValueError: listener bug")]
    logged = _errors(caplog, "link reader: on_receive")
    assert len(logged) == 3  # the first, then after 1000 and 2000 more
    assert logged[0].exc_info is not None and logged[0].exc_info[0] is ValueError  # with its traceback
    assert "1000 more times (2001 in all)" in logged[2].getMessage()
    clock.now = 61.0
    watch.caught("link reader: on_receive", _raise(ValueError("listener bug")))
    assert len(_errors(caplog, "link reader: on_receive")) == 4  # a quiet minute: said again, with the count
    assert "500 more times (2501 in all)" in _errors(caplog, "link reader: on_receive")[3].getMessage()
    assert watch.count() == 2501
    assert len(reported.faults) == 1


def test_other_kinds_are_reported_each_once(caplog) -> None:
    reported = Reported()
    watch = FaultWatch(logging.getLogger("test.faults"), reported)
    for _ in range(3):
        watch.caught("session poller", _raise(ValueError("a")))
        watch.caught("session poller", _raise(KeyError("b")))
        watch.caught("job runner: emit", _raise(ValueError("a")))
    assert [f.where for f in reported.faults] == ["session poller", "session poller", "job runner: emit"]
    assert [f.error for f in reported.faults] == ["ValueError: a", "KeyError: 'b'", "ValueError: a"]
    assert watch.count("session poller") == 6


def test_a_reporter_that_raises_is_logged_never_raised(caplog) -> None:
    calls = []

    def report(fault: Fault) -> None:
        calls.append(fault)
        raise RuntimeError("the listener is broken too")

    watch = FaultWatch(logging.getLogger("test.faults"), report)
    for _ in range(3):
        watch.caught("session listener", _raise(ValueError("x")))
    assert len(calls) == 1  # no second report, no recursion
    assert len(_errors(caplog, "reporting a failure of session listener")) == 1


# --- the link's threads -----------------------------------------------------------------------------


def test_a_reader_callback_that_raises_is_reported_once_and_reading_goes_on(caplog) -> None:
    received, lost = bytearray(), []
    cond = threading.Condition()
    failures = 5

    def on_receive(data: bytes) -> None:
        nonlocal failures
        with cond:
            if failures:
                failures -= 1
                raise ValueError("listener bug")
            received.extend(data)
            cond.notify_all()

    reported = Reported()
    faults = FaultWatch(logging.getLogger("test.link"), reported)
    link = Link.open("loop://", on_receive=on_receive, on_lost=lost.append, faults=faults)
    try:
        for n in range(1, 6):  # one read each: the loop port hands back what was written
            link.send(b"x")
            assert wait_until(lambda n=n: faults.count() == n)
        link.send(b"after")
        with cond:
            assert cond.wait_for(lambda: bytes(received) == b"after", 5)
        assert link.is_open and lost == []
    finally:
        link.close()
    assert reported.faults == [Fault("link reader: on_receive", "ValueError: listener bug")]
    assert len(_errors(caplog, "link reader: on_receive")) == 1


def test_a_traffic_callback_that_raises_does_not_stop_the_writer(caplog) -> None:
    received = bytearray()
    cond = threading.Condition()

    def on_receive(data: bytes) -> None:
        with cond:
            received.extend(data)
            cond.notify_all()

    def on_traffic(t: Traffic) -> None:
        raise TypeError("traffic view bug")  # a TypeError used to be taken for a lost port

    lost: list[str] = []
    link = Link.open("loop://", on_receive=on_receive, on_lost=lost.append, on_traffic=on_traffic)
    try:
        for k in range(10):
            link.send(f"P VE={k}\r\n".encode())
        expected = b"".join(f"P VE={k}\r\n".encode() for k in range(10))
        with cond:
            assert cond.wait_for(lambda: bytes(received) == expected, 5)
        assert link.is_open and lost == []
    finally:
        link.close()
    assert len(_errors(caplog, "link writer: on_traffic")) == 1
    assert len(_errors(caplog, "link reader: on_traffic")) == 1


class VanishingPort(serial.SerialBase):
    """Reads raise as pyserial does on Windows after the USB adapter is pulled."""

    def open(self) -> None:
        self.is_open = True

    def _reconfigure_port(self) -> None:
        pass

    def close(self) -> None:
        self.is_open = False

    @property
    def in_waiting(self) -> int:
        return 0

    def read(self, size: int = 1) -> bytes:
        raise serial.SerialException("ClearCommError failed (PermissionError(13, 'Access is denied.'))")


def test_an_on_lost_that_raises_still_ends_the_link(caplog) -> None:
    def on_lost(reason: str) -> None:
        raise RuntimeError("lost handler bug")

    port = VanishingPort(timeout=0.05)
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=on_lost)
    assert wait_until(lambda: not port.is_open)  # the reader ended and closed the port
    assert not link.is_open
    link.close()
    assert len(_errors(caplog, "link: on_lost")) == 1


# --- the job runner ---------------------------------------------------------------------------------


def test_jobs_go_on_when_their_events_cannot_be_delivered(caplog) -> None:
    delivered: list[object] = []

    def emit(event: object) -> None:
        if isinstance(event, JobFinished | JobProgress):
            raise ValueError("listener bug")
        delivered.append(event)

    reported = Reported()
    runner = JobRunner(emit, FaultWatch(logging.getLogger("test.jobs"), reported))
    try:

        def work(job) -> int:
            runner.progress(job, 1, 2)  # a failing progress event does not fail the job
            return job.id * 10

        first = runner.submit(JobKind.QUERY, work)
        failing = runner.submit(JobKind.QUERY, lambda job: 1 / 0)
        last = runner.submit(JobKind.QUERY, work)
        assert first.result(5) == 10
        with pytest.raises(ZeroDivisionError):
            failing.result(5)
        assert last.result(5) == 30  # the thread outlived three failed emits
    finally:
        runner.stop()
    assert reported.faults == [Fault("job runner: emit", "ValueError: listener bug")]
    assert len(_errors(caplog, "job runner: emit")) == 1


# --- the session ------------------------------------------------------------------------------------


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def test_a_listener_that_raises_is_reported_once_and_the_session_goes_on(tmp_path, caplog) -> None:
    recorded = Recorded()

    def listener(event: object) -> None:
        recorded(event)
        if isinstance(event, TrafficPassed):
            raise ValueError("console bug")  # every byte in and out

    session = Session(listener, SessionOptions(poll_hz=20.0), parameters=vendor_parameters())
    try:
        session.connect(f"sim://?state={tmp_path}&clock=manual").result(5)
        assert wait_until(lambda: session.mode is not None)
        answered = session.health[0]
        assert wait_until(lambda: session.health[0] >= answered + 3)  # polls still answered
        assert session.faults.count("session listener") > 5
    finally:
        session.close()
    assert recorded.of(InternalError) == [InternalError("session listener", "ValueError: console bug")]
    assert len(_errors(caplog, "session listener")) == 1


def test_a_bug_in_a_poll_is_reported_once_and_polling_goes_on(sim, monkeypatch, caplog) -> None:
    session = sim.session
    ask = session.log.ask
    failures = 3

    def flaky(data: bytes, send):
        nonlocal failures
        if data == b"\x05" and failures:
            failures -= 1
            raise RuntimeError("poll bug")
        return ask(data, send)

    monkeypatch.setattr(session.log, "ask", flaky)
    assert wait_until(lambda: failures == 0)
    answered = session.health[0]
    assert wait_until(lambda: session.health[0] >= answered + 2)
    assert sim.events.of(InternalError) == [InternalError("session poller", "RuntimeError: poll bug")]
    assert len(_errors(caplog, "session poller")) == 1
    assert sim.events.of(HealthChanged)  # the poller's own events still flow
