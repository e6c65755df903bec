"""Reading many slots of a controller that answers late: each slot keeps its own bytes."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from session_harness import Recorded, SimSession, connected_session, wait_until

from app.device import conventions, protocol
from app.device.events import SessionEvent
from app.device.file_transfer import read_slots, upload
from app.device.jobs import JobFailed
from app.device.protocol import Slot
from app.device.session import Session, SessionOptions

# Each byte 0.12 s late either way: a WR= request is answered 0.24 s after it has left the port, later than
# the fixed READ_EMPTY_QUIET_S (0.2 s) after which a slot that has sent nothing is taken as empty.
LATENCY_S = 0.12


@pytest.fixture
def slow(tmp_path) -> Iterator[SimSession]:
    assert 2 * LATENCY_S > conventions.READ_EMPTY_QUIET_S
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual&latency={LATENCY_S}")
    yield bench
    bench.session.close()


def test_a_late_answer_is_not_taken_for_the_next_slot(slow) -> None:
    session = slow.session
    upload(session, Slot.run(1), "one", "G06 T=1\n").result(20)
    upload(session, Slot.run(3), "three", "G06 T=3\n").result(20)
    slots = [Slot.run(1), Slot.run(2), Slot.run(3), Slot.run(4)]
    got = read_slots(session, slots, 1000).result(60)
    # Before: T_1 read as empty and its program given to T_2 (and T_3's to T_4), which a backup would then
    # have written into T_2 on a restore.
    assert got == {
        Slot.run(1): protocol.upload_body("G06 T=1\n"),
        Slot.run(2): b"",
        Slot.run(3): protocol.upload_body("G06 T=3\n"),
        Slot.run(4): b"",
    }


class _SlowerFrom(Recorded):
    """Records events; once the host writes `request`, the cable's latency becomes `latency` (a controller
    that answers later in the middle of a batch, after the batch has measured its timings)."""

    def __init__(self, request: bytes, latency: float) -> None:
        super().__init__()
        self.cable = None
        self._request, self._latency = request, latency

    def __call__(self, event: SessionEvent) -> None:
        super().__call__(event)
        traffic = getattr(event, "traffic", None)
        if self.cable is not None and traffic is not None and traffic.data.startswith(self._request):
            self.cable.set_latency(self._latency)  # before the request reaches the port
            self.cable = None


def test_a_late_answer_to_the_last_slot_fails_the_batch_naming_it(tmp_path) -> None:
    # The batch measures 2 x 0.12 s on INI and waits 3 x that (~0.75 s); from T_1's request on the answer
    # takes 2 x 0.5 s: T_1 is taken as empty and its bytes come in the quiet period after it.
    events = _SlowerFrom(protocol.read_back(Slot.run(1), 1000), 0.5)
    session = Session(events, SessionOptions(poll_hz=20.0))
    try:
        session.connect(f"sim://?state={tmp_path}&clock=manual&latency={LATENCY_S}").result(5)
        assert session.link is not None and wait_until(lambda: session.mode is not None)
        upload(session, Slot.run(1), "one", "G06 T=1\n").result(20)
        events.cable = session.link.port.cable
        job = read_slots(session, [Slot.run(2), Slot.run(1)], 1000)
        # Before: {T_2: b"", T_1: b""}, a program slot reported empty (and backed up as such).
        with pytest.raises(JobFailed, match=r"after T_1 \(the last slot read\)"):
            job.result(60)
        assert events.cable is None  # the latency did change at T_1's request
    finally:
        session.close()
