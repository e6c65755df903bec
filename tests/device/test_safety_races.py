"""Races around the emergency stop: its parts leave as one block whatever other threads send, a cancelled
mode change sends no mode byte, and cancelling all jobs reaches the one being handed to the worker."""

from __future__ import annotations

import sys
import threading
from collections.abc import Iterator
from concurrent import futures

import pytest
from session_harness import wait_until
from test_emergency_stop import open_bench

from app.device.emergency_stop import EStopPart
from app.device.events import JobKind, TrafficPassed
from app.device.jobs import Job, JobCancelled, JobRunner
from app.device.link import Direction, Origin
from app.device.messages import Mode
from app.device.mode_change import change_mode


@pytest.fixture
def fast_switching() -> Iterator[None]:
    """Threads take turns far more often than every 5 ms, so that a narrow window between two steps of one
    thread is hit by another within a test's few thousand tries."""
    before = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    yield
    sys.setswitchinterval(before)


def test_the_parts_of_an_emergency_stop_are_contiguous_on_the_wire(tmp_path, fast_switching) -> None:
    bench = open_bench(tmp_path, 0)
    session, events = bench.session, bench.events
    link = session.link
    stop = threading.Event()

    def hammer() -> None:
        # One line at a time, each queued as soon as the one before has left: a send is always about to
        # land in the queue, also between two parts of a stop.
        while not stop.is_set():
            link.wait_sent(session.send_line("P VE=10000"), 5)  # idle mode ignores lines

    seen, idle_bytes = 0, 0

    def idle_bytes_sent() -> int:
        nonlocal seen, idle_bytes
        with events.cond:
            new, seen = events.events[seen:], len(events.events)
        idle_bytes += sum(
            isinstance(e, TrafficPassed)
            and e.traffic.direction is Direction.OUT
            and e.traffic.data == b"\x10"
            for e in new
        )
        return idle_bytes

    thread = threading.Thread(target=hammer, daemon=True)
    thread.start()
    try:
        for press in range(1, 201):
            parts = session.emergency_stop()  # idle: 0x30, `0` CR LF, 0x10
            assert parts == (EStopPart.STOP_BYTE, EStopPart.STOP_LINE, EStopPart.IDLE)
            assert wait_until(lambda press=press: idle_bytes_sent() == press)  # out before the next press
    finally:
        stop.set()
        thread.join(5)
        session.close()
    wanted = [part.wire for part in parts]
    out = [t.data for t in events.traffic_out()]
    starts = [i for i, data in enumerate(out) if data == wanted[0]]
    assert len(starts) == 200
    for i in starts:
        assert out[i : i + len(wanted)] == wanted, f"sent between the stop's parts: {out[i : i + 4]}"


def test_a_mode_change_cancelled_before_its_mode_byte_does_not_send_it(tmp_path) -> None:
    bench = open_bench(tmp_path, 0)
    session, events = bench.session, bench.events
    try:
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE
        job = Job(999, JobKind.MODE_CHANGE)
        job.cancel()  # the emergency stop cancelled it just before it sends its first byte
        before = len(events.traffic_out())
        with pytest.raises(JobCancelled):
            change_mode(session, job, Mode.IDLE)  # file mode is left without a 0x05 first
        link = session.link
        assert link.wait_sent(link.send(b""), 5)  # what the job queued has been written
        later = [t.data for t in events.traffic_out()[before:] if t.origin is not Origin.POLL]
        assert b"\x10" not in b"".join(later)
    finally:
        session.close()


def test_cancel_all_reaches_a_job_being_handed_to_the_worker(fast_switching) -> None:
    runner = JobRunner(lambda event: None)
    try:
        for attempt in range(3000):
            released = threading.Event()
            job = runner.submit(JobKind.QUERY, lambda job, released=released: released.wait(5))
            runner.cancel_all()
            told = job.cancelled  # whether still queued, being taken off the queue, or running
            released.set()
            futures.wait([job.future], 5)
            assert told, f"attempt {attempt}: a job taken off the queue escaped cancel_all"
    finally:
        runner.stop()
