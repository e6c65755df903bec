"""A cancel or an emergency stop in the moment after 0x11 (file mode is confirmed only by 0x05's silence)
leaves neither the controller in file mode nor the session believing another mode."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from session_harness import Recorded, SimSession, wait_until

from app.device.emergency_stop import EStopPart
from app.device.events import SessionEvent, TrafficPassed
from app.device.file_transfer import read_back
from app.device.jobs import JobCancelled
from app.device.link import Direction
from app.device.messages import ControlByte, Mode
from app.device.protocol import Slot
from app.device.session import Session, SessionOptions

FILE_BYTE = bytes([ControlByte.FILE])


class _OnFileByte(Recorded):
    """Records events, and calls `action` (once) as 0x11 goes to the port, within file mode's silence."""

    def __init__(self) -> None:
        super().__init__()
        self.action: Callable[[], None] | None = None
        self.outcome: object = None

    def __call__(self, event: SessionEvent) -> None:
        super().__call__(event)
        action = self.action
        if (
            action is not None
            and isinstance(event, TrafficPassed)
            and event.traffic.direction is Direction.OUT
            and event.traffic.data == FILE_BYTE
        ):
            self.action = None
            self.outcome = action()


def _bench(folder) -> tuple[SimSession, _OnFileByte]:
    events = _OnFileByte()
    session = Session(events, SessionOptions(poll_hz=20.0))
    session.connect(f"sim://?state={folder}&clock=manual").result(5)
    assert session.link is not None
    assert wait_until(lambda: session.mode is Mode.IDLE)
    return SimSession(session, events, session.link.port.controller), events


@pytest.mark.parametrize("found", [Mode.IDLE, Mode.DEBUG])
def test_a_cancel_while_file_mode_is_confirmed_leaves_it_again(tmp_path, found) -> None:
    bench, events = _bench(tmp_path)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(found).result(5) is found
        jobs = []
        events.action = lambda: jobs[0].cancel()
        jobs.append(read_back(session, Slot.run(3), 100))
        with pytest.raises(JobCancelled):
            jobs[0].result(5)

        # Before: the cancel raised before file mode's way out; the controller stayed in file mode
        # while the session, which had not noted it, went on in the mode it had found.
        def left() -> bool:  # queued by the job's way out; written by the link's thread
            sent = events.sent()
            return bytes([ControlByte.IDLE]) in sent[sent.rindex(FILE_BYTE) :]

        assert wait_until(left)
        assert wait_until(lambda: controller.mode is found and session.mode is found)
    finally:
        session.close()


def test_an_emergency_stop_while_file_mode_is_confirmed_sends_no_line(tmp_path) -> None:
    bench, events = _bench(tmp_path)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        events.action = session.emergency_stop
        job = read_back(session, Slot.run(3), 100)
        with pytest.raises(JobCancelled):
            job.result(5)
        # Before: the session still knew debug mode and sent `0` CR LF, a header line in file mode.
        assert events.outcome == (EStopPart.IDLE,)
        mark = events.sent().rindex(FILE_BYTE)
        assert b"0\r\n" not in events.sent()[mark:]
        assert b"\x14" not in events.sent()[mark:]  # the stop's idle is not undone by the mode restore
        assert wait_until(lambda: controller.mode is Mode.IDLE and session.mode is Mode.IDLE)
    finally:
        session.close()
