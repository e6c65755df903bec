"""The serial line between a host and the simulated controller, as the host's UART sees it.

Line rate, a small transmit buffer, injected faults, and a cable that can be pulled (`unplug`) and put
back (`replug`)."""

from __future__ import annotations

import math
import random
import threading
import time
from collections import deque

from serial import SerialException, SerialTimeoutException

from app.device import conventions
from app.device.simulator.controller import SimulatedController
from app.device.simulator.options import FaultPlan

TX_BUFFER_BYTES = 64  # a USB adapter's UART FIFO: write() blocks once this is full
BYTE_TIME_S = 1.0 / conventions.LINE_RATE_BYTES_PER_S
PUMP_PERIOD_S = 0.001


class _Dice:
    """The faults of one direction, from its own generator so that the two directions never disturb
    each other's sequence."""

    def __init__(self, plan: FaultPlan, salt: int) -> None:
        self._plan = plan
        self._rng = random.Random(None if plan.seed is None else plan.seed * 2 + salt)

    def apply(self, byte: int) -> int | None:
        plan = self._plan
        if plan.drop and self._rng.random() < plan.drop:
            return None
        if plan.corrupt and self._rng.random() < plan.corrupt:
            return byte ^ (1 << self._rng.randrange(8))
        return byte


class _Wire:
    """Bytes under way in one direction, each with the (wall) time it leaves the UART and arrives."""

    def __init__(self, line_rate: bool, latency: float) -> None:
        self._byte_time = BYTE_TIME_S if line_rate else 0.0
        self._latency = latency
        self._queue: deque[tuple[float, float, int]] = deque()  # (clocked out, arrives, byte)
        self._last_out = float("-inf")

    @property
    def immediate(self) -> bool:
        return self._byte_time == 0.0 and self._latency == 0.0

    def push(self, byte: int, now: float) -> None:
        out = max(now, self._last_out) + self._byte_time
        self._last_out = out
        self._queue.append((out, out + self._latency, byte))

    def set_latency(self, latency: float) -> None:
        self._latency = latency  # bytes under way keep their time; none overtakes another (a FIFO)

    def due(self, now: float) -> bytes:
        out = bytearray()
        while self._queue and self._queue[0][1] <= now:
            out.append(self._queue.popleft()[2])
        return bytes(out)

    def unsent(self, now: float) -> int:
        """Bytes still in the transmit buffer (not yet clocked out onto the line)."""
        if self._byte_time == 0.0 or not self._queue:
            return 0
        # Those not yet out are the last ones queued, one byte time apart: no need to walk the queue.
        waiting = math.ceil((self._last_out - now) / self._byte_time - 1e-9)
        return min(len(self._queue), max(0, waiting))

    def clear(self) -> None:
        self._queue.clear()
        self._last_out = float("-inf")


class SimCable:
    """One host end of the controller's serial port. Host calls (`write`, `read`, …) raise
    SerialException once the cable is pulled, until the host opens it again after `replug`.

    Line rate and latency belong to the cable, so they run in real time whatever the controller's clock:
    a manual-clock controller behind a line-rate cable still receives its bytes at 11,520 bytes/s (a
    pump thread delivers them), stamped with the controller's present."""

    def __init__(
        self, controller: SimulatedController, line_rate: bool = False, faults: FaultPlan | None = None
    ) -> None:
        self.controller = controller
        self._lock = controller.lock
        self._changed = threading.Condition(controller.lock)
        plan = faults or FaultPlan()
        self._plan = plan
        self._to_controller = _Wire(line_rate, plan.latency)
        self._to_host = _Wire(line_rate, plan.latency)
        self._dice_out = _Dice(plan, 0)
        self._dice_in = _Dice(plan, 1)
        self._rx = bytearray()
        self._crossed = 0
        self._disconnect_fired = False
        self._plugged = True
        self._open = False
        self._cancel_read = False
        self._cancel_write = False
        self._pump: threading.Thread | None = None

    @property
    def _paced(self) -> bool:
        return not self._to_controller.immediate

    # --- the cable ----------------------------------------------------------------------------
    @property
    def plugged(self) -> bool:
        return self._plugged

    def unplug(self) -> None:
        """Pull the cable: bytes under way are lost, the host's next call raises SerialException."""
        with self._lock:
            self._plugged = False
            self._drop_connection()
        self._join_pump()

    def replug(self) -> None:
        """Put the cable back: the host may open the port again."""
        with self._lock:
            self._plugged = True

    def set_latency(self, seconds: float) -> None:
        """From now on every byte either way arrives `seconds` late: a controller that starts to answer
        later in the middle of a conversation. Only on a cable opened with latency or line rate (its pump
        delivers late bytes), and never 0 (that would hand bytes over ahead of those still under way)."""
        if seconds <= 0 or not self._paced:
            raise ValueError("set_latency needs seconds > 0, on a cable opened with latency or line rate")
        with self._lock:
            self._to_controller.set_latency(seconds)
            self._to_host.set_latency(seconds)

    def _drop_connection(self) -> None:
        if self._open:
            self.controller.attach(None)
        self._open = False
        self._to_controller.clear()
        self._to_host.clear()
        self._rx.clear()
        self._changed.notify_all()

    def _join_pump(self) -> None:
        pump, self._pump = self._pump, None
        if pump is not None and pump is not threading.current_thread():
            pump.join(timeout=2.0)

    # --- the host's side ----------------------------------------------------------------------
    def open(self) -> None:
        self._join_pump()  # a pump of an earlier connection ends on its own once the cable is shut
        with self._lock:
            if not self._plugged:
                raise SerialException("could not open port: the simulated cable is unplugged")
            if self._open:
                return
            self._open = True
            self._rx.clear()
            self.controller.attach(self._from_controller)
            if self._paced:
                self._pump = threading.Thread(target=self._run_pump, name="sim-cable", daemon=True)
                self._pump.start()

    def close(self) -> None:
        with self._lock:
            if self._open:
                self._drop_connection()
        self._join_pump()

    @property
    def is_open(self) -> bool:
        return self._open

    def _check(self) -> None:
        if not self._open:
            raise SerialException("device disconnected: the simulated cable was pulled")

    @property
    def in_waiting(self) -> int:
        with self._lock:
            self._check()
            return len(self._rx)

    @property
    def out_waiting(self) -> int:
        with self._lock:
            self._check()
            return self._to_controller.unsent(time.monotonic())

    def write(self, data: bytes, timeout: float | None = None) -> int:
        """Send `data`; with line rate, block while the transmit buffer is full (at most `timeout` s:
        then SerialTimeoutException), as a UART does."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._lock:
            self._check()
            self._cancel_write = False
            wire = self._to_controller
            batch = bytearray()  # without pacing the controller takes the bytes in one go
            sent = 0
            first = True
            while True:
                now = time.monotonic()
                if not first and deadline is not None and now >= deadline:
                    raise SerialTimeoutException("Write timeout")
                first = False
                # As much as the buffer takes, at once and stamped with one time, as a UART driver copies
                # it: how soon the buffer fills, and so whether the timeout strikes, is the line's doing,
                # never the speed of this loop on a loaded machine.
                room = len(data) - sent if wire.immediate else TX_BUFFER_BYTES - wire.unsent(now)
                for byte in data[sent : sent + max(0, room)]:
                    if not self._cross():
                        self.controller.receive(bytes(batch))
                        raise SerialException("device disconnected: the simulated cable was pulled")
                    sent += 1
                    value = self._dice_out.apply(byte)
                    if value is None:
                        continue
                    if wire.immediate:
                        batch.append(value)
                    else:
                        wire.push(value, now)
                if sent == len(data):
                    break
                if self._cancel_write:
                    return sent
                left = None if deadline is None else max(0.0, deadline - time.monotonic())
                self._changed.wait(PUMP_PERIOD_S if left is None else min(left, PUMP_PERIOD_S))
                self._check()
            if batch:
                self.controller.receive(bytes(batch))
            return sent

    def read(self, size: int, timeout: float | None) -> bytes:
        """Like pyserial: up to `size` bytes, waiting at most `timeout` s (None: until there are `size`)."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._lock:
            self._cancel_read = False
            while True:
                self._check()
                if len(self._rx) >= size or self._cancel_read or timeout == 0:
                    break
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    break
                self._changed.wait(left)
            out = bytes(self._rx[:size])
            del self._rx[:size]
            return out

    def cancel_read(self) -> None:
        with self._lock:
            self._cancel_read = True
            self._changed.notify_all()

    def cancel_write(self) -> None:
        with self._lock:
            self._cancel_write = True
            self._changed.notify_all()

    def reset_input_buffer(self) -> None:
        with self._lock:
            self._check()
            self._rx.clear()

    def reset_output_buffer(self) -> None:
        with self._lock:
            self._check()
            self._to_controller.clear()

    # --- the line -----------------------------------------------------------------------------
    def _cross(self) -> bool:
        """Count a byte onto the line; False (and the cable pulled) once `disconnect_after` is used up."""
        if not self._open:
            return False
        limit = self._plan.disconnect_after
        if limit is not None and not self._disconnect_fired and self._crossed >= limit:
            self._disconnect_fired = True
            self._plugged = False
            self._drop_connection()
            return False
        self._crossed += 1
        return True

    def _from_controller(self, data: bytes) -> None:
        now = time.monotonic()
        for byte in data:
            if not self._cross():
                return
            value = self._dice_in.apply(byte)
            if value is None:
                continue
            if self._to_host.immediate:
                self._rx.append(value)
            else:
                self._to_host.push(value, now)
        self._changed.notify_all()

    def _run_pump(self) -> None:
        while True:
            with self._lock:
                if not self._open:
                    return
                now = time.monotonic()
                arrived = self._to_controller.due(now)
                if arrived:
                    self.controller.receive(arrived)
                if self._open:
                    self._rx += self._to_host.due(now)
                self._changed.notify_all()
            time.sleep(PUMP_PERIOD_S)
