"""The byte link to a controller: any pyserial URL, a reader thread, a queued writer thread, urgent bytes.

No call into a Link waits on the port: `send` queues, a writer thread writes. Stop and emergency-stop bytes
go through `send_urgent`, ahead of anything queued. A port that vanishes ends in one `on_lost` call, never
an exception in the caller. Only the reader thread closes the port (pyserial's cancel_read is racy). A
callback that raises is logged and reported once (faults.py), and the thread goes on.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import socket
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import TypeVar

import serial

from app.device import conventions
from app.device.faults import FaultWatch
from app.device.messages import ControlByte

SOFT_RESET = bytes([ControlByte.SOFT_RESET])
_log = logging.getLogger(__name__)
T = TypeVar("T")


class Origin(Enum):
    """Who asked for bytes to be sent: shown in the console, filterable."""

    USER = "user"
    POLL = "poll"
    JOG = "jog"
    UPLOAD = "upload"
    SYSTEM = "system"


class Direction(Enum):
    OUT = "out"
    IN = "in"


@dataclass(frozen=True, slots=True)
class Traffic:
    """Bytes that passed the link, with the monotonic time they left or arrived."""

    time: float
    direction: Direction
    data: bytes
    origin: Origin | None = None


class LinkError(Exception):
    """The port could not be opened; the message says which port and why."""


@dataclass(eq=False)
class _Outgoing:
    data: bytes
    origin: Origin
    ticket: int
    urgent: bool = False  # written even while the link closes (a stop must not be lost)
    sent: int = 0
    cancelled: bool = False
    done: threading.Event = field(default_factory=threading.Event)


def open_serial(url: str) -> serial.SerialBase:
    """Open any pyserial URL at 115200 8N1 with a short read timeout; `sim://` is our simulator."""
    if url.startswith("sim://"):
        from app.device.simulator import register_url_scheme

        register_url_scheme()
    try:
        port = serial.serial_for_url(url, do_not_open=True)
        port.baudrate = conventions.BAUD_RATE
        port.bytesize = serial.EIGHTBITS
        port.parity = serial.PARITY_NONE
        port.stopbits = serial.STOPBITS_ONE
        port.timeout = 0.05
        port.write_timeout = None
        port.open()
    except (serial.SerialException, OSError, ValueError) as exc:
        raise LinkError(f"{url}: {exc}") from exc
    return port


class Link:
    """An open port with its reader and writer threads. Callbacks run on those threads."""

    CHUNK = 256  # bytes a write; ~22 ms at the line rate, so urgent bytes wait little

    def __init__(
        self,
        port: serial.SerialBase,
        *,
        on_receive: Callable[[bytes], None],
        on_lost: Callable[[str], None],
        on_traffic: Callable[[Traffic], None] | None = None,
        clock: Callable[[], float] = time.monotonic,
        faults: FaultWatch | None = None,
    ) -> None:
        self._port = port
        self._on_receive = on_receive
        self._on_lost = on_lost
        self._on_traffic = on_traffic
        self._clock = clock
        self._faults = faults if faults is not None else FaultWatch(_log)
        self._lock = threading.Condition()
        self._queue: deque[_Outgoing] = deque()
        self._urgent: deque[_Outgoing] = deque()
        self._tickets = itertools.count(1)
        self._items: dict[int, _Outgoing] = {}
        self._closing = False
        self._lost_reported = False
        self._reader = threading.Thread(target=self._read_loop, name="link-reader", daemon=True)
        self._writer = threading.Thread(target=self._write_loop, name="link-writer", daemon=True)
        self._writer.start()  # first: a reader failing at once joins the writer, which must have started
        self._reader.start()

    @classmethod
    def open(cls, url: str, **callbacks) -> Link:
        """Open `url` and start the threads; raises LinkError with a readable reason."""
        return cls(open_serial(url), **callbacks)

    @property
    def port(self) -> serial.SerialBase:
        """The pyserial object (tests reach the simulator through `link.port.controller`)."""
        return self._port

    @property
    def is_open(self) -> bool:
        return not self._closing and not self._lost_reported

    # --- sending --------------------------------------------------------------------------------
    def send(self, data: bytes, origin: Origin = Origin.USER) -> int:
        """Queue bytes; returns a ticket for `cancel` and `wait_sent`. Never blocks on the port."""
        item = _Outgoing(data, origin, next(self._tickets))
        with self._lock:
            if self._closing or self._lost_reported:
                item.cancelled = True
                item.done.set()
                return item.ticket
            self._queue.append(item)
            self._items[item.ticket] = item
            self._lock.notify_all()
        return item.ticket

    def send_urgent(self, data: bytes, origin: Origin = Origin.USER, *, discard_queued: bool = False) -> None:
        """Stop or emergency-stop bytes: written before anything queued. `discard_queued` drops the queue
        (motion requested before an emergency stop must not follow it)."""
        self.send_urgent_many((data,), origin, discard_queued=discard_queued)

    def send_urgent_many(
        self, parts: Sequence[bytes], origin: Origin = Origin.USER, *, discard_queued: bool = False
    ) -> None:
        """Several urgent messages queued in one step, so that they go out back to back: nothing another
        thread sends meanwhile gets between them (an emergency stop's stop, 0x10 and 0x18)."""
        items = [_Outgoing(data, origin, next(self._tickets), urgent=True) for data in parts]
        with self._lock:
            if self._closing or self._lost_reported:
                return
            if discard_queued:
                for queued in self._queue:
                    queued.cancelled = True
                    queued.done.set()
                self._queue.clear()
            self._urgent.extend(items)
            self._lock.notify_all()

    def cancel(self, ticket: int) -> None:
        """Drop a queued message, or the unsent rest of one being written."""
        with self._lock:
            item = self._items.get(ticket)
            if item is not None:
                item.cancelled = True
                if item in self._queue:
                    self._queue.remove(item)
                    item.done.set()
                self._lock.notify_all()

    def wait_sent(self, ticket: int, timeout: float | None = None) -> bool:
        """For worker threads (never the GUI thread): wait until a message has left or was dropped."""
        with self._lock:
            item = self._items.get(ticket)
        return True if item is None else item.done.wait(timeout)

    def sent_bytes(self, ticket: int) -> int:
        with self._lock:
            item = self._items.get(ticket)
            return 0 if item is None else item.sent

    def pending(self) -> int:
        with self._lock:
            return len(self._queue) + len(self._urgent)

    # --- closing --------------------------------------------------------------------------------
    def close(self, timeout: float = 1.0) -> None:
        """Stop both threads and close the port; bounded in time, safe to call twice or after a loss."""
        with self._lock:
            self._closing = True
            self._lock.notify_all()
        me = threading.current_thread()
        for thread in (self._writer, self._reader):
            if thread is not me:
                thread.join(timeout)

    # --- threads --------------------------------------------------------------------------------
    def _call(self, where: str, callback: Callable[[T], None], argument: T) -> None:
        """A callback's bug must not end the thread that calls it (the port would close unreported)."""
        try:
            callback(argument)
        except Exception as exc:
            self._faults.caught(where, exc)

    def _next_item(self) -> _Outgoing | None:
        with self._lock:
            while not self._closing and not self._lost_reported and not self._queue and not self._urgent:
                self._lock.wait()
            if self._lost_reported:
                return None
            if self._urgent:  # stop bytes sent just before a close still go out
                return self._urgent.popleft()
            if self._closing:
                return None
            return self._queue.popleft()

    def _write(self, data: bytes, origin: Origin) -> None:
        # Recorded as the bytes go to the port, before a fast answer can be recorded ahead of them.
        if self._on_traffic is not None:
            traffic = Traffic(self._clock(), Direction.OUT, data, origin)
            self._call("link writer: on_traffic", self._on_traffic, traffic)
        self._port.write(data)

    def _write_loop(self) -> None:
        try:
            while (item := self._next_item()) is not None:
                self._write_item(item)
        except (serial.SerialException, OSError, ValueError, TypeError) as exc:
            self._report_lost(f"write failed: {exc}")
        except Exception as exc:  # a port that fails in a way pyserial does not document: lost all the same
            self._faults.caught("link writer: write", exc)
            self._report_lost(f"write failed: {exc}")

    def _write_item(self, item: _Outgoing) -> None:
        try:
            while item.sent < len(item.data):
                with self._lock:
                    if item.cancelled or (self._closing and not item.urgent):
                        return
                    # Only 0x18 may cut into a message being written (the controller acts on it even
                    # mid-body); any other byte would land inside a line or a file body, so other urgent
                    # bytes wait for the message's end: messages are single lines, except file uploads.
                    # It cuts in only once the message has begun, and not past other urgent bytes waiting:
                    # urgent bytes keep the order they were asked in (an emergency stop's stop, 0x10, 0x18).
                    urgent = []
                    while item.sent and self._urgent and self._urgent[0].data == SOFT_RESET:
                        urgent.append(self._urgent.popleft())
                for u in urgent:
                    self._write(u.data, u.origin)
                    u.sent = len(u.data)
                    u.done.set()
                chunk = item.data[item.sent : item.sent + self.CHUNK]
                self._write(chunk, item.origin)
                item.sent += len(chunk)
        finally:
            item.done.set()
            with self._lock:
                self._items.pop(item.ticket, None)

    def _read_loop(self) -> None:
        port = self._port
        try:
            while not self._closing and not self._lost_reported:
                try:
                    data = port.read(max(1, port.in_waiting))
                except (serial.SerialException, OSError, TypeError, AttributeError) as exc:
                    # Windows: after a USB unplug is_open stays True and the next read raises.
                    self._report_lost(f"read failed: {exc}")
                    break
                except Exception as exc:  # undocumented: the port cannot be read, which is a loss too
                    self._faults.caught("link reader: read", exc)
                    self._report_lost(f"read failed: {exc}")
                    break
                if data:
                    if self._on_traffic is not None:
                        traffic = Traffic(self._clock(), Direction.IN, data)
                        self._call("link reader: on_traffic", self._on_traffic, traffic)
                    self._call("link reader: on_receive", self._on_receive, data)
        finally:
            if threading.current_thread() is not self._writer:
                self._writer.join(1.0)  # let the last urgent bytes out before the port closes
            close_port(port)

    def _report_lost(self, reason: str) -> None:
        with self._lock:
            if self._lost_reported or self._closing:
                return
            self._lost_reported = True
            for item in (*self._queue, *self._urgent):
                item.cancelled = True
                item.done.set()
            self._queue.clear()
            self._urgent.clear()
            self._lock.notify_all()
        self._call("link: on_lost", self._on_lost, reason)


def close_port(port: serial.SerialBase) -> None:
    """Close `port`, whatever state it is in. pyserial's `socket://` shuts its socket down before closing
    it and skips the close where the shutdown raises (the peer is gone): that socket is closed here, or its
    handle would leak with every lost TCP controller."""
    sock = getattr(port, "_socket", None)
    with contextlib.suppress(serial.SerialException, OSError):
        port.close()
    if isinstance(sock, socket.socket):
        sock.close()
