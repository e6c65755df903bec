"""Benchmarks of the device layer: upload throughput at the line rate, and jog call to wire latency."""

from __future__ import annotations

import statistics
import tempfile
import threading
import time

from harness import benchmark

from app.device import conventions
from app.device.events import MessageReceived, SessionEvent, TrafficPassed
from app.device.file_transfer import upload
from app.device.link import Direction, Origin
from app.device.messages import Mode, Ok
from app.device.protocol import JogDirection, Slot
from app.device.session import Session, SessionOptions
from app.robot.params.document import vendor_parameters


class _Watch:
    """Times of outgoing bytes and of OK replies, as the session reports them."""

    def __init__(self) -> None:
        self.out: list[tuple[float, bytes, Origin | None]] = []
        self.ok: list[float] = []
        self.cond = threading.Condition()

    def __call__(self, event: SessionEvent) -> None:
        with self.cond:
            if isinstance(event, TrafficPassed) and event.traffic.direction is Direction.OUT:
                self.out.append((event.traffic.time, event.traffic.data, event.traffic.origin))
            elif isinstance(event, MessageReceived) and isinstance(event.message, Ok):
                self.ok.append(time.monotonic())
            self.cond.notify_all()


def _session(url: str) -> tuple[Session, _Watch]:
    watch = _Watch()
    session = Session(watch, SessionOptions(), parameters=vendor_parameters())
    session.connect(url).result(5)
    return session, watch


@benchmark("upload_line_rate_fraction", "fraction", ">= 0.95")
def upload_line_rate_fraction() -> float:
    """A 64 KiB program uploaded with line-rate emulation: effective bytes/s over 11,520."""
    line = "G00 J1=10.000 J2=-20.000 J3=-80.000 J4=0.000 J5=-90.000 J6=0.000 // 点\n"
    body = line * (64 * 1024 // len(line.encode("gbk")) + 1)
    with tempfile.TemporaryDirectory() as state:
        session, watch = _session(f"sim://?state={state}&line_rate=1")
        try:
            job = upload(session, Slot.run(1), "bench", body, verify=False)
            job.result(60)
            with watch.cond:
                uploads = [(t, data) for t, data, origin in watch.out if origin is Origin.UPLOAD]
                start = next(i for i, (_, data) in enumerate(uploads) if data.startswith(b"WR="))
                # Times are taken as each write returns: count from the end of the first chunk.
                first = uploads[start][0]
                sent = sum(len(data) for _, data in uploads[start + 1 :])
                done = watch.ok[-1]
            return sent / (done - first) / conventions.LINE_RATE_BYTES_PER_S
        finally:
            session.close()


def _wait_sent(watch: _Watch, seen: int, expected: bytes) -> float:
    """When `expected` left the writer, among the bytes sent after the first `seen` records."""
    with watch.cond:
        watch.cond.wait_for(lambda: any(d == expected for _, d, _ in watch.out[seen:]), 2)
        return next(t for t, d, _ in watch.out[seen:] if d == expected)


@benchmark("jog_call_to_wire_ms", "ms", "< 1")
def jog_call_to_wire_ms() -> float:
    """Median time from `session.jog()` on this (the calling) thread to its bytes leaving the writer."""
    with tempfile.TemporaryDirectory() as state:
        session, watch = _session(f"sim://?state={state}&clock=manual")
        try:
            session.set_mode(Mode.DEBUG).result(5)
            samples = []
            for k in range(300):
                direction = JogDirection.PLUS if k % 2 == 0 else JogDirection.STOP
                expected = f"J1{direction.value}\r\n".encode()
                with watch.cond:
                    seen = len(watch.out)
                t0 = time.monotonic()
                session.jog(1, direction)
                t1 = _wait_sent(watch, seen, expected)
                samples.append((t1 - t0) * 1000)
            return statistics.median(samples)
        finally:
            session.close()
