"""The link: queued writes, urgent bytes first, cancel, traffic records, a lost port, bounded close."""

from __future__ import annotations

import threading
import time

import pytest
import serial

from app.device.link import Direction, Link, LinkError, Origin, Traffic, open_serial


class Recorder:
    def __init__(self) -> None:
        self.received = bytearray()
        self.lost: list[str] = []
        self.traffic: list[Traffic] = []
        self.cond = threading.Condition()

    def on_receive(self, data: bytes) -> None:
        with self.cond:
            self.received += data
            self.cond.notify_all()

    def on_lost(self, reason: str) -> None:
        with self.cond:
            self.lost.append(reason)
            self.cond.notify_all()

    def on_traffic(self, t: Traffic) -> None:
        with self.cond:
            self.traffic.append(t)

    def wait(self, predicate, timeout: float = 5.0) -> bool:
        with self.cond:
            return self.cond.wait_for(predicate, timeout)


def eventually(predicate, timeout: float = 5.0) -> bool:
    """Until `predicate()` holds (for what a writer thread does on a port that records nothing)."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.001)
    return True


def _loop_link(rec: Recorder) -> Link:
    return Link.open("loop://", on_receive=rec.on_receive, on_lost=rec.on_lost, on_traffic=rec.on_traffic)


def test_bytes_are_written_in_order_and_recorded() -> None:
    rec = Recorder()
    link = _loop_link(rec)
    try:
        link.send(b"P VE=1000\r\n", Origin.USER)
        link.send(b"\x05", Origin.POLL)
        assert rec.wait(lambda: bytes(rec.received) == b"P VE=1000\r\n\x05")
        out = [t for t in rec.traffic if t.direction is Direction.OUT]
        assert [(t.data, t.origin) for t in out] == [(b"P VE=1000\r\n", Origin.USER), (b"\x05", Origin.POLL)]
    finally:
        link.close()


class SlowPort(serial.SerialBase):
    """A port whose writes take time, as at 115200 baud: lets a test see what overtakes what."""

    def __init__(self) -> None:
        self.written = bytearray()
        self.gate = threading.Event()
        self.writing = threading.Event()  # set once a write has begun (and waits at the gate)
        super().__init__(timeout=0.05)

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
        time.sleep(0.01)
        return b""

    def write(self, data: bytes) -> int:
        self.writing.set()
        self.gate.wait(5)
        self.written += data
        return len(data)


def test_urgent_bytes_overtake_the_queue_but_never_split_a_line() -> None:
    port = SlowPort()
    port.open()
    rec = Recorder()
    link = Link(port, on_receive=rec.on_receive, on_lost=rec.on_lost)
    try:
        link.send(b"G00 J1=10.000\r\n")
        assert port.writing.wait(5)  # taken by the writer, blocked on the port
        tickets = [link.send(f"G00 J1={k}.000\r\n".encode()) for k in range(5)]
        link.send_urgent(b"J10\r\n", Origin.JOG)
        port.gate.set()
        assert link.wait_sent(tickets[-1], 5)  # the last one queued: everything is written
        lines = bytes(port.written).split(b"\r\n")
        assert lines[0] == b"G00 J1=10.000"
        assert lines[1] == b"J10"  # ahead of the five queued moves
        assert lines[2:7] == [f"G00 J1={k}.000".encode() for k in range(5)]
    finally:
        link.close()


def test_emergency_stop_discards_queued_motion() -> None:
    port = SlowPort()
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=lambda r: None)
    try:
        link.send(b"J1+\r\n")
        assert port.writing.wait(5)  # the writer is blocked on the port with it
        tickets = [link.send(b"J2+\r\n") for _ in range(3)]
        link.send_urgent(b"\x18", discard_queued=True)
        port.gate.set()
        # Discarded ones are done at once; were they written instead, they would be done only after it.
        assert all(link.wait_sent(t, 5) for t in tickets)
        assert eventually(lambda: b"\x18" in port.written)
        assert link.pending() == 0
        assert bytes(port.written) == b"J1+\r\n\x18"
    finally:
        link.close()


def test_soft_reset_cuts_into_a_long_upload() -> None:
    port = SlowPort()
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=lambda r: None)
    try:
        body = b"x" * (Link.CHUNK * 8)
        ticket = link.send(body, Origin.UPLOAD)
        assert port.writing.wait(5)  # its first chunk is being written
        link.send_urgent(b"\x18")
        port.gate.set()
        assert link.wait_sent(ticket, 5)
        assert eventually(lambda: len(port.written) == len(body) + 1)
        written = bytes(port.written)
        assert written.index(b"\x18") < len(body)  # not after the whole body
        assert written.replace(b"\x18", b"") == body
    finally:
        link.close()


def test_cancel_drops_a_queued_message() -> None:
    port = SlowPort()
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=lambda r: None)
    try:
        link.send(b"A\r\n")
        assert port.writing.wait(5)
        ticket = link.send(b"B\r\n")
        last = link.send(b"C\r\n")
        link.cancel(ticket)
        port.gate.set()
        assert link.wait_sent(last, 5)  # written after B's turn: B would be in by now
        assert bytes(port.written) == b"A\r\nC\r\n"
        assert link.wait_sent(ticket, 0.1)
    finally:
        link.close()


class VanishingPort(SlowPort):
    """Reads raise as pyserial does on Windows after the USB adapter is pulled."""

    def read(self, size: int = 1) -> bytes:
        time.sleep(0.01)
        raise serial.SerialException("ClearCommError failed (PermissionError(13, 'Access is denied.'))")


def test_a_vanished_port_ends_in_one_lost_event_and_sends_become_no_ops() -> None:
    port = VanishingPort()
    port.open()
    rec = Recorder()
    link = Link(port, on_receive=rec.on_receive, on_lost=rec.on_lost)
    assert rec.wait(lambda: rec.lost)
    link.send(b"J1+\r\n")  # no exception in the caller
    link.send_urgent(b"\x18")
    link.close()
    assert len(rec.lost) == 1 and "Access is denied" in rec.lost[0]
    assert not port.is_open  # the reader thread closed it


def test_close_is_bounded_in_time() -> None:
    port = SlowPort()  # its write blocks until the gate opens
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=lambda r: None)
    link.send(b"J1+\r\n")
    t0 = time.monotonic()
    link.close(timeout=0.5)
    assert time.monotonic() - t0 < 1.5
    port.gate.set()


def test_opening_a_missing_port_says_which_and_why() -> None:
    with pytest.raises(LinkError, match="/dev/does-not-exist"):
        open_serial("/dev/does-not-exist")


def test_a_stop_sent_just_before_close_still_goes_out() -> None:
    port = SlowPort()
    port.open()
    link = Link(port, on_receive=lambda d: None, on_lost=lambda r: None)
    link.send(b"J1+\r\n")
    assert port.writing.wait(5)  # the writer is blocked on the port with it
    link.send(b"J2+\r\n")  # queued: dropped by the close
    link.send_urgent(b"J10\r\n")
    closing = threading.Thread(target=link.close)
    closing.start()  # close() begins while the writer is still blocked
    assert eventually(lambda: not link.is_open)
    port.gate.set()
    closing.join(5)
    assert bytes(port.written) == b"J1+\r\nJ10\r\n"
    assert not port.is_open
