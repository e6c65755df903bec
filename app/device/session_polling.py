"""The session's poller thread: 0x05 at `poll_hz` with the link health it measures, and `P=J#` rounds."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from app.device import conventions, protocol
from app.device.events import HealthChanged, SessionEvent, SessionState
from app.device.jobs import Job
from app.device.link import Origin, Traffic
from app.device.messages import ControlByte, Message, Mode, ModeReport
from app.device.position_polling import PositionPolling
from app.device.positions import POSITION_QUERY_NAMES
from app.device.replies import MODE_QUERY

if TYPE_CHECKING:
    from app.device.session import Session

# What a 0x05 answer or a control byte can be; any other byte written in file mode is file text.
_CONTROL_BYTES = frozenset(b.value for b in ControlByte if b is not ControlByte.STOP)


def is_mode_report(message: Message) -> bool:
    return isinstance(message, ModeReport)


class SessionPolling:
    """Owned by one `Session`, under the session's lock: polls while the link is open, not while a job has
    suspended polling, and in file mode only as far as `_file_mode_polled` allows. When `P=J#` rounds go
    out is `PositionPolling`'s to say. Counts the polls answered and missed (`health`)."""

    def __init__(
        self,
        session: Session,
        lock: threading.RLock,
        position_polling: PositionPolling,
        *,
        poll_hz: float,
        position_hz: float,
        emit: Callable[[SessionEvent], None],
        set_state: Callable[[SessionState, str], None],
        transfer_running: Callable[[], bool],
    ) -> None:
        self._session = session
        self._lock = lock  # the session's: a poll never slips out between its checks and its send
        self._position_polling = position_polling
        self._mode_period = 1.0 / poll_hz
        self._position_period = 1.0 / position_hz
        self._emit = emit
        self._set_state = set_state
        self._transfer_running = transfer_running
        self._answered = 0
        self._missed = 0
        self._poll_outstanding = False
        self._poll_suspended = 0  # jobs that need the line quiet (file mode)
        self._file_text_sent = False  # text written in file mode outside a transfer job (the console's)
        self._left_stale_file_mode = False  # 0x10 sent once on this link (see leave_stale_file_mode)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._poll_loop, name="session-poller", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()

    def join(self, timeout: float) -> None:
        self._thread.join(timeout)

    # --- fed by the session ----------------------------------------------------------------------
    def link_started(self) -> None:
        """A new link: nothing polled or answered on it yet."""
        with self._lock:
            self._answered = self._missed = 0
            self._poll_outstanding = False
            self._poll_suspended = 0
            self._file_text_sent = False
            self._left_stale_file_mode = False

    def mode_changed(self) -> None:
        with self._lock:
            self._file_text_sent = False

    def written(self, traffic: Traffic) -> None:
        """Bytes the host wrote (any origin)."""
        if (
            self._session.mode is Mode.FILE
            and traffic.origin is not Origin.POLL
            and any(byte not in _CONTROL_BYTES for byte in traffic.data)
            and not self._transfer_running()
        ):
            self._file_text_sent = True  # a file typed by hand may be under way: see _polling_active

    def mode_reported(self) -> bool:
        """A 0x05 answered; True where the health is worth reporting (it recovered, or every fourth)."""
        with self._lock:
            self._poll_outstanding = False
            self._answered += 1
            changed_health = self._missed != 0
            self._missed = 0
            return changed_health or self._answered % 4 == 1

    @property
    def health(self) -> tuple[int, int]:
        return self._answered, self._missed

    # --- asked by the session --------------------------------------------------------------------
    @property
    def polling_positions(self) -> bool:
        with self._lock:
            return self._polling_active() and self._position_polling.should_poll(self._session.mode)

    def suspend(self, job: Job, settle: float) -> None:
        """No more polls; returns once every 0x05 sent is answered (or `settle` s have passed)."""
        session = self._session
        with self._lock:
            self._poll_suspended += 1
        deadline = time.monotonic() + settle
        try:
            while session.log.unanswered(MODE_QUERY) and time.monotonic() < deadline:
                session.wait_for(job, is_mode_report, session.log.mark(), 0.05)
        except BaseException:  # cancelled: polling must not stay suspended for good
            self.resume()
            raise
        with self._lock:
            self._poll_outstanding = False
            session.log.forget(MODE_QUERY)  # a reply lost on the line must not hold up the next wait

    def resume(self) -> None:
        with self._lock:
            self._poll_suspended = max(0, self._poll_suspended - 1)

    def leave_stale_file_mode(self) -> bool:
        """A controller that has not answered one 0x05 on this link may be in file mode, left there by a
        transfer that a lost connection (or a killed application) cut off: 0x05 goes unanswered there and
        only 0x10 takes it out. Sent once a link, and only then; harmless in any other mode (debug mode
        would have answered; run and homing mode ignore 0x10 before a pause). True where 0x10 has gone out on
        this link (now, or earlier by the poller) and nothing has answered since: a question is worth asking
        again."""
        with self._lock:
            link = self._session.link
            if self._answered or link is None or self._session.mode is Mode.FILE:
                return False
            if self._left_stale_file_mode:
                return True
            self._left_stale_file_mode = True
            link.send(protocol.control(ControlByte.IDLE), Origin.SYSTEM)
        return True

    # --- the poller thread -----------------------------------------------------------------------
    def _polling_active(self) -> bool:
        session = self._session
        return (
            session.state.is_open
            and session.link is not None
            and self._poll_suspended == 0
            and (session.mode is not Mode.FILE or self._file_mode_polled())
        )

    def _file_mode_polled(self) -> bool:
        """0x05 goes unanswered in file mode, but an answer shows that the controller has left it (its own
        buttons, the console's 0x10). Not while a transfer runs, nor once text was written there outside
        one (a file typed in the console): a 0x05 must never land inside a file's body."""
        return not self._file_text_sent and not self._transfer_running()

    def _poll_loop(self) -> None:
        mode_period, position_period = self._mode_period, self._position_period
        next_mode = next_position = time.monotonic()
        tick = min(mode_period, position_period, 0.025)
        while not self._stop.wait(tick):
            now = time.monotonic()
            if now >= next_position:
                next_position = now + position_period
                self._poll_guarded(self._poll_positions)
            if now >= next_mode:
                next_mode = now + mode_period
                self._poll_guarded(self._poll_mode)

    def _poll_guarded(self, poll: Callable[[], None]) -> None:
        try:
            poll()
        except Exception as exc:  # a bug in one poll must not end polling (link health would freeze)
            self._session.faults.caught("session poller", exc)

    def _poll_mode(self) -> None:
        session = self._session
        with self._lock:
            if not self._polling_active():
                return
            if session.mode is Mode.FILE:
                # Silence is file mode's answer: neither counted as a query nor missed as a poll.
                link = session.link
                if link is not None:
                    link.send(protocol.control(ControlByte.QUERY), Origin.POLL)
                return
            if self._poll_outstanding:
                self._missed += 1
                missed = self._missed
            else:
                missed = -1
            if missed == conventions.STALE_FILE_MODE_POLLS:
                self.leave_stale_file_mode()  # ahead of this poll's 0x05, which idle mode then answers
            self._poll_outstanding = True
            # Under the lock: a poll never slips out after `suspend`.
            session.send(protocol.control(ControlByte.QUERY), Origin.POLL)
        if missed >= 0:
            self._emit(HealthChanged(self._answered, missed))
            if missed >= conventions.UNANSWERED_POLLS_LIMIT and session.state is SessionState.ONLINE:
                self._set_state(
                    SessionState.NOT_RESPONDING, f"{missed} polls unanswered: is the controller on?"
                )

    def _poll_positions(self) -> None:
        session = self._session
        with self._lock:
            if not (self._polling_active() and self._position_polling.should_poll(session.mode)):
                return
            # Under the lock, as the mode poll: a round checked before `suspend` must not be queued after it
            # (behind a job's 0x11, where it would be file text). `send` only queues (the link's own lock,
            # never the port), and nothing holding the log's or the link's lock waits for this one.
            queries = b"".join(protocol.query(name) for name in POSITION_QUERY_NAMES)
            session.send(queries, Origin.POLL)  # replies are counted off
            self._position_polling.round_sent()
