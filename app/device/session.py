"""The controller as the application sees it: link state, current mode, link health, commands and jobs.

Threads: the link's reader feeds the decoder here (`_on_bytes`); a poller thread sends `0x05` and `P=J#`
(`session_polling.py`); a job thread runs long operations (mode changes, uploads, read-backs). Every method
is safe to call from the GUI thread and returns at once. Events go to one `listener`, called from those
threads; the Qt bridge in `app/ui/` queues them to the GUI thread. A bug caught in any of those threads (a
listener that raises included) is logged with its traceback and reported once as an `InternalError`; the
thread goes on.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TypeVar

import serial

from app.device import conventions, protocol
from app.device.decoder import Decoder
from app.device.emergency_stop import EStopPart, emergency_stop_parts
from app.device.events import (
    TRANSITIONS,
    HealthChanged,
    InternalError,
    JobKind,
    MessageReceived,
    ModeChanged,
    PositionChanged,
    PositionTrustChanged,
    SessionEvent,
    SessionState,
    StateChanged,
    TrafficPassed,
)
from app.device.faults import Fault, FaultWatch
from app.device.jobs import Job, JobFailed, JobRunner
from app.device.link import Direction, Link, LinkError, Origin, Traffic, open_serial
from app.device.messages import ControlByte, Message, Mode, ModeReport, TeachPosition, ValueReply
from app.device.motion_commands import MotionCommands
from app.device.motion_lines import moves_arm
from app.device.position_history import MAX_RATE_HZ, PositionHistory
from app.device.position_polling import PositionPolling
from app.device.position_trust import PositionTrust, TrustWatch
from app.device.positions import POSITION_QUERY_NAMES, JointPositions, PositionTracker, closes_reading
from app.device.replies import MODE_QUERY, MessageLog, answered_kind
from app.device.session_polling import SessionPolling, is_mode_report
from app.findings import Text
from app.robot.params.model import RobotParameters

M = TypeVar("M", bound=Message)  # the kind of reply a job waits for
_log = logging.getLogger(__name__)
# Jobs that write or read a file in file mode: only while one runs is file mode sure (and not polled).
_TRANSFER_JOBS = frozenset(
    {JobKind.UPLOAD, JobKind.READ_BACK, JobKind.READ_PARAMETERS, JobKind.BACKUP, JobKind.RESTORE}
)
# Modes in which the controller ignores lines, so `P=` queries go unanswered (protocol.md section 2).
_DEAF_TO_LINES = frozenset({Mode.IDLE, Mode.FILE, Mode.RESET})


@dataclass(frozen=True, slots=True)
class SessionOptions:
    poll_hz: float = conventions.POLL_HZ_DEFAULT
    position_hz: float = 10.0  # `P=J#` rounds per second while positions are polled (position_polling.py)
    # `P=J#` also in run and homing mode (until found unanswered there). Off by default: that the controller
    # answers them while a program runs is a convention of protocol.md not yet checked on hardware, and the
    # lines would land in the program's serial input; teach and echo output (RCM=1) are read in any case.
    poll_positions_in_programs: bool = False
    encoding: str = conventions.WIRE_ENCODING_DEFAULT
    # Monotonic seconds for when positions stood still or turned stale: a test steps it by hand.
    clock: Callable[[], float] = time.monotonic


class Session(MotionCommands):
    """One controller connection at a time. Construct, `connect(url)`, use, `close()`."""

    def __init__(
        self,
        listener: Callable[[SessionEvent], None],
        options: SessionOptions = SessionOptions(),
        parameters: RobotParameters | None = None,
    ) -> None:
        self._listener = listener
        self._options = options
        self._encoding = options.encoding
        self.parameters = parameters  # the parameter file in use (e-stop, host-enforced limits)
        self._lock = threading.RLock()
        self._state = SessionState.DISCONNECTED
        self._mode: Mode | None = None
        self._link: Link | None = None
        self._url = ""
        self._decoder = Decoder(self._encoding)
        self.log = MessageLog()
        self._file_cut_at: float | None = None  # when a link last ended in file mode (see _await_cut_body)
        self._positions = PositionTracker()
        self._trust = TrustWatch()
        self._position_polling = PositionPolling(
            options.clock,
            poll_programs=options.poll_positions_in_programs,
            period_s=1.0 / options.position_hz,
        )
        self.history = PositionHistory(rate_hz=max(MAX_RATE_HZ, options.position_hz))  # every whole reading
        self._port: serial.SerialBase | None = None  # kept after a loss, to reopen the same adapter
        self._closer: threading.Thread | None = None
        self.faults = FaultWatch(_log, self._report_fault)  # shared by the link, the jobs and the poller
        self._jobs = JobRunner(self._emit, self.faults)
        self._polling = SessionPolling(
            self,
            self._lock,
            self._position_polling,
            poll_hz=options.poll_hz,
            position_hz=options.position_hz,
            emit=self._emit,
            set_state=self._set_state,
            transfer_running=self._transfer_running,
        )
        self._polling.start()

    # --- state ----------------------------------------------------------------------------------
    @property
    def state(self) -> SessionState:
        return self._state

    @property
    def mode(self) -> Mode | None:
        return self._mode

    @property
    def url(self) -> str:
        return self._url

    @property
    def encoding(self) -> str:
        return self._encoding

    @property
    def link(self) -> Link | None:
        return self._link

    @property
    def health(self) -> tuple[int, int]:
        return self._polling.health

    def _emit(self, event: SessionEvent) -> None:
        try:
            self._listener(event)
        except Exception as exc:  # the session's own bookkeeping goes on (messages logged, state kept)
            self.faults.caught("session listener", exc)

    def _report_fault(self, fault: Fault) -> None:
        self._listener(InternalError(fault.where, fault.error))  # unguarded: FaultWatch catches a failure

    def _set_state(self, state: SessionState, reason: str = "") -> None:
        with self._lock:
            if state is self._state:
                return
            if state not in TRANSITIONS[self._state]:
                raise RuntimeError(f"session: no transition {self._state.name} -> {state.name}")
            self._state = state
        self._emit(StateChanged(state, reason))

    def _set_mode(self, mode: Mode | None) -> None:
        with self._lock:
            if mode is self._mode:
                return
            before, self._mode = self._mode, mode
            self._polling.mode_changed()
            self.log.values_answered(mode not in _DEAF_TO_LINES)
        self._position_polling.mode_seen(mode)
        self._emit(ModeChanged(mode))
        self._emit_trust(self._trust.mode_seen(before, mode))

    def _emit_trust(self, changed: PositionTrust | None) -> None:
        if changed is not None:
            self._emit(PositionTrustChanged(changed))

    # --- connecting -----------------------------------------------------------------------------
    def connect(self, url: str, encoding: str | None = None) -> Job:
        """Open the port on the job thread; the outcome arrives as StateChanged (with a reason on failure)."""
        with self._lock:
            if self._state is not SessionState.DISCONNECTED and self._state is not SessionState.LOST:
                self._detach_link()
                self._set_state(SessionState.DISCONNECTED, "reconnecting")
            self._port = None
            self._trust.connected_afresh()  # "not homed" stays: a new connection does not home the arm
            self._set_state(SessionState.CONNECTING)
            self._url = url
            self._encoding = encoding or self._options.encoding
            self._decoder = Decoder(self._encoding)
        return self._jobs.submit(JobKind.CONNECT, lambda job: self._open(job, url))

    def _open(self, job: Job, url: str) -> None:
        self._await_closed()
        self._await_cut_body(job)
        try:
            port = open_serial(url)
        except LinkError as exc:
            self._set_state(SessionState.DISCONNECTED, str(exc))
            raise JobFailed(str(exc)) from exc
        self._start_link(port)

    def reconnect(self, device: str | None = None) -> Job:
        """After a loss: reopen the same adapter (under a new name where Windows renumbered it).
        Fails, and stays lost, while it is not back."""

        def work(job: Job) -> None:
            port = self._port
            if port is None or self._state is not SessionState.LOST:
                raise JobFailed(Text("nothing to reconnect", "没有可重连的端口"))
            self._await_closed()
            self._await_cut_body(job)
            try:
                if device is not None and device != port.port:
                    port.port = device
                port.open()
            except (serial.SerialException, OSError, ValueError) as exc:
                raise JobFailed(
                    Text(f"{port.port} is not back yet: {exc}", f"{port.port} 尚未恢复：{exc}")
                ) from exc
            self._set_state(SessionState.CONNECTING)
            self._start_link(port)

        return self._jobs.submit(JobKind.RECONNECT, work)

    def _start_link(self, port: serial.SerialBase) -> None:
        link = Link(
            port,
            on_receive=self._on_bytes,
            on_lost=self._on_lost,
            on_traffic=self._on_traffic,
            faults=self.faults,
        )
        with self._lock:
            self._port = port
            self._link = link
            self._polling.link_started()
            self._mode = None
            self._decoder = Decoder(self._encoding)
        self.log.values_answered(True)  # the mode is not known: debug, run and homing answer `P=`
        self.log.forget()  # nothing sent on the last link will be answered on this one
        self._positions.forget()
        self._position_polling.forget()
        self._set_state(SessionState.ONLINE)
        self._send_query(Origin.POLL)

    def disconnect(self) -> None:
        """Close the port (a hold-jog is stopped first by the caller's stop; see jog_stop_all)."""
        self._jobs.cancel_all()
        with self._lock:
            self._detach_link()
            self._port = None
            if self._state is not SessionState.DISCONNECTED:
                self._set_state(SessionState.DISCONNECTED)

    def _detach_link(self) -> None:
        """Stop using the link at once. Its threads end and the port closes on a closer thread, so the
        caller (the GUI thread) never waits on the port; the next open waits for that first."""
        link, self._link = self._link, None
        self._note_link_end()
        self._set_mode(None)
        if link is not None:
            closer = threading.Thread(target=link.close, name="link-close", daemon=True)
            closer.start()
            self._closer = closer

    def _await_closed(self, timeout: float = 2.0) -> None:
        closer = self._closer
        if closer is not None:
            closer.join(timeout)

    def _note_link_end(self) -> None:
        with self._lock:
            if self._mode is Mode.FILE:
                self._file_cut_at = time.monotonic()

    def _await_cut_body(self, job: Job) -> None:
        """Inside a connect job, before the port opens: where the last link ended in file mode (a transfer
        cut by a lost port or a disconnect), wait until the controller has dropped a body it may have been
        receiving (ERR timeout, protocol.md section 4). Until then every byte is a body byte: the polls of
        the new link, and the 0x10 of `SessionPolling.leave_stale_file_mode`, would keep the transfer alive
        and at last be stored in the slot as its end."""
        cut = self._file_cut_at
        if cut is not None:
            job.pause(cut + conventions.FILE_CUT_QUIET_S - time.monotonic())

    def close(self) -> None:
        """End the session for good: port closed, threads stopped (bounded in time)."""
        self.disconnect()
        self._await_closed()
        self._polling.stop()
        self.log.wake()
        self._jobs.stop()
        self._polling.join(1.0)

    def _on_lost(self, reason: str) -> None:
        with self._lock:
            if self._state.is_open:
                self._link = None
                self._note_link_end()
                self._set_mode(None)
                self._set_state(SessionState.LOST, reason)
        self._jobs.cancel_all()  # after the state: a job cancelled by the loss finds it LOST and says so

    # --- incoming -------------------------------------------------------------------------------
    def _on_traffic(self, traffic: Traffic) -> None:
        self._emit(TrafficPassed(traffic))
        if traffic.direction is Direction.OUT:
            # Every byte the host writes passes here (e-stop, mode changes, the console's raw bytes).
            self._polling.written(traffic)
            if (
                traffic.origin is not Origin.POLL
                and self._mode is not Mode.FILE
                and not self._transfer_running()
                and moves_arm(traffic.data)
            ):
                self._position_polling.motion_sent()  # jogs, steps, moves typed or taught: positions polled
            params = self.parameters
            changed = self._trust.sent(traffic.data, params is None or params.soft_reset_enabled)
            if changed is PositionTrust.NOT_HOMED:
                # The counters restart at `_rePosJ#`: what was read before no longer holds.
                self._positions.forget()
                self._position_polling.forget()
                self._emit(PositionChanged(self._positions.current()))
            self._emit_trust(changed)

    def _on_bytes(self, data: bytes) -> None:
        with self._lock:
            messages = self._decoder.feed(data)
        for message in messages:
            if isinstance(message, ModeReport):
                report_health = self._polling.mode_reported()
                self._set_mode(message.mode)
                if self._state is SessionState.NOT_RESPONDING:
                    self._set_state(SessionState.ONLINE)
                if report_health:
                    self._emit(HealthChanged(*self._polling.health))
            now = time.monotonic()
            positions = self._positions.update(message, now, self.parameters)
            if positions is not None:
                self._position_polling.reading(positions.pulses, polled=isinstance(message, ValueReply))
                if positions.complete and closes_reading(message):
                    self.history.append(now, positions.pulses)
            self.log.add(message)  # counts off the query it answers
            self._emit(MessageReceived(message))
            if positions is not None:
                self._emit(PositionChanged(positions))

    # --- polling (session_polling.py) -----------------------------------------------------------
    def _transfer_running(self) -> bool:
        return self._jobs.running_kind in _TRANSFER_JOBS

    def _send_query(self, origin: Origin) -> None:
        self.send(protocol.control(ControlByte.QUERY), origin)

    def request_positions(self) -> None:
        """Positions polled now, in debug mode, until they have stood still for a second (the jog pad's
        need before a jog): no standing request, so polling ends when nothing moves."""
        self._position_polling.request()

    @property
    def polling_positions(self) -> bool:
        """Whether `P=J#` rounds go out now."""
        return self._polling.polling_positions

    @property
    def position_hz(self) -> float:
        """`P=J#` rounds per second while positions are polled."""
        return self._options.position_hz

    @property
    def positions(self) -> JointPositions:
        """The newest positions, with since when they are stale where the arm may have moved since."""
        return replace(self._positions.current(), stale_since=self._position_polling.stale_since())

    @property
    def position_trust(self) -> PositionTrust:
        return self._trust.trust

    def suspend_polling(self, job: Job, settle: float = 0.5) -> None:
        """No more polls; returns once every 0x05 sent is answered (or `settle` s have passed), so that
        a mode report arriving afterwards answers a query of the caller's own."""
        self._polling.suspend(job, settle)

    def resume_polling(self) -> None:
        self._polling.resume()

    # --- sending --------------------------------------------------------------------------------
    def send(self, data: bytes, origin: Origin = Origin.USER) -> int | None:
        """Queue raw bytes (console, commands). None when not connected. Queries in them (`0x05`,
        `P=NAME`) are counted, so that their replies are not taken for the answer to another query."""
        link = self._link
        return None if link is None else self.log.ask(data, lambda d: link.send(d, origin)).ticket

    def send_line(self, text: str, origin: Origin = Origin.USER) -> int | None:
        return self.send(protocol.line(text, self._encoding), origin)

    # --- emergency stop -------------------------------------------------------------------------
    def emergency_stop(self) -> tuple[EStopPart, ...]:
        """Ahead of everything queued (which is dropped; running jobs are cancelled): the stop of the current
        mode, 0x10, and 0x18 only in addition where the parameter file has `_flagSoftRst=1`, since 0x18
        alone stops nothing on a board without the o14 relay (the table is in `emergency_stop.py`).
        Without 0x18, run and homing mode (and a mode not known) are then left for idle by a mode change:
        the 0x10 right after the pause is ignored while the arm brakes, and Continue would restart it.
        Returns what was sent, in order; nothing when not connected."""
        link = self._link
        if link is None or not link.is_open:
            return ()
        transfer = self._transfer_running()  # before the cancel, which ends it
        self._jobs.cancel_all()
        mode = self._mode
        if mode is Mode.FILE and not transfer:
            # Only a transfer keeps the controller in file mode; without one it may have left it by other
            # means (the console's 0x10 then 0x13, its own buttons) and be running: send every stop.
            mode = None
        params = self.parameters
        soft_reset = params is not None and params.soft_reset_enabled
        parts = emergency_stop_parts(mode, soft_reset)
        # In one step: nothing another thread sends may get between the parts.
        link.send_urgent_many([part.wire for part in parts], Origin.USER, discard_queued=True)
        # Value queries dropped from the queue (or wiped by a soft reset) will not be answered.
        self.log.forget_values()
        if mode is None and self._mode is Mode.FILE:
            self.note_mode(None)  # not known: polls and the mode change below ask it
        if not soft_reset and mode in (Mode.RUN, Mode.HOMING, None):
            self.set_mode(Mode.IDLE)  # 0x30 again, then 0x10 until 0x05 reports idle (mode_change.py)
        return parts

    def confirm_power_on_pose(self) -> bool:
        """The technician says the arm stands at its power-on pose: in debug mode the counters are set to
        the power-on angles (`P J#=n`: joint jogs since the reset moved them) and trusted again. False,
        and nothing sent, outside debug mode."""
        link, params = self._link, self.parameters
        if link is None or params is None or self._mode is not Mode.DEBUG:
            return False
        for joint, angle in enumerate(params.power_on_angles, start=1):
            link.send(protocol.set_value(f"J{joint}", params.degrees_to_pulses(joint, angle)), Origin.USER)
        self.send(b"".join(protocol.query(name) for name in POSITION_QUERY_NAMES))  # counted: replies.py
        self._emit_trust(self._trust.confirmed())
        return True

    # --- jobs -----------------------------------------------------------------------------------
    def submit(self, kind: JobKind, work: Callable[[Job], object]) -> Job:
        return self._jobs.submit(kind, work)

    def progress(self, job: Job, done: int, total: int, detail: str = "") -> None:
        self._jobs.progress(job, done, total, detail)

    def require_link(self) -> Link:
        link = self._link
        if link is None or not self._state.is_open:
            raise JobFailed(Text("not connected", "未连接"))
        return link

    def ask_mode(self, job: Job, timeout: float = 0.5, *, again: bool = True) -> Mode | None:
        """Send 0x05 and wait for its answer; None when none came (file mode, or no controller).
        Answers to earlier queries still on the line are passed over. Where the answer does not come
        (one lost on the line leaves one query too many counted), the latest answer seen counts. On a link
        where nothing has answered yet, asked once more after 0x10 (`leave_stale_file_mode`, in
        session_polling.py)."""
        link = self.require_link()
        asked = self.log.ask(protocol.control(ControlByte.QUERY), lambda d: link.send(d, Origin.SYSTEM))
        reply = self.wait_for(job, is_mode_report, asked.mark, timeout, asked.ahead[MODE_QUERY])
        if isinstance(reply, ModeReport):
            return reply.mode
        latest = [m for _, m in self.log.since(asked.mark) if isinstance(m, ModeReport)]
        if latest:
            return latest[-1].mode
        if again and self._polling.leave_stale_file_mode():
            return self.ask_mode(job, timeout, again=False)
        return None

    def query(self, name: str, timeout: float = 1.0) -> Job:
        """`P=NAME`; the job's result is the ValueReply."""

        def work(job: Job) -> ValueReply:
            return self.send_and_await(
                job,
                protocol.query(name),
                ValueReply,
                timeout,
                Text(
                    f"no reply to P={name} within {timeout:g} s",
                    f"{timeout:g} 秒内没有收到 P={name} 的应答",
                ),
            )

        return self.submit(JobKind.QUERY, work)

    def teach(self, timeout: float = 5.0) -> Job:
        """Send `0` and take the teach line; the job's result is the TeachPosition."""

        def work(job: Job) -> TeachPosition:
            return self.send_and_await(
                job,
                protocol.stop_line(),  # `0` as a line, in order: after the lines sent before it
                TeachPosition,
                timeout,
                Text(
                    f"no teach position within {timeout:g} s: is the controller in debug mode?",
                    f"{timeout:g} 秒内没有收到示教位置：控制器是否处于调试模式？",
                ),
            )

        return self.submit(JobKind.TEACH, work)

    def set_mode(self, target: Mode) -> Job:
        from app.device.mode_change import change_mode

        return self.submit(JobKind.MODE_CHANGE, lambda job: change_mode(self, job, target))

    # --- decoder access for file transfers ------------------------------------------------------
    def expect_raw(self, n: int) -> None:
        with self._lock:
            self._decoder.expect_raw(n)

    def end_raw(self) -> None:
        with self._lock:
            self._decoder.end_raw()

    def note_mode(self, mode: Mode | None) -> None:
        """A job that knows the mode without 0x05 (file mode is silent) records it."""
        if mode is Mode.FILE:
            self.log.forget(MODE_QUERY)  # the 0x05 that found file mode silent is answered by nobody
        self._set_mode(mode)

    def wait_for(
        self, job: Job, accept: Callable[[Message], bool], since: int, timeout: float, skip: int = 0
    ) -> Message | None:
        """The first message after `since` that `accept`s once `skip` such have passed (MessageLog)."""
        reply = self.log.wait_for(accept, since, timeout, lambda: job.cancelled, skip)
        job.check_cancelled()
        return reply

    def send_and_await(
        self,
        job: Job,
        line: bytes,
        reply_type: type[M],
        timeout: float,
        no_reply: Text,
        matches: Callable[[M], bool] | None = None,
    ) -> M:
        """Send `line` (queued after what went before) and return the first `reply_type` message after it
        that `matches`; JobFailed saying `no_reply` where none came within `timeout`. Where `line` is one
        query (`P=NAME`, 0x05), the reply is the one to it: replies to the same query sent before and still
        on the line are passed over, and a reply that comes after the timeout is taken by nobody."""
        link = self.require_link()
        asked = self.log.ask(line, lambda d: link.send(d, Origin.USER))
        kind = asked.kind

        def accept(m: Message) -> bool:
            return (
                isinstance(m, reply_type)
                and (kind is None or answered_kind(m) == kind)
                and (matches is None or matches(m))
            )

        reply = self.wait_for(job, accept, asked.mark, timeout, 0 if kind is None else asked.ahead[kind])
        if not isinstance(reply, reply_type):
            raise JobFailed(no_reply)
        return reply
