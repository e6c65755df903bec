"""When the session polls `P=J1` … `P=J6`, and since when the positions it holds are no longer current."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from app.device.messages import Mode

STILL_S = 1.0  # polling stops once the positions have not changed for this long after the last motion
# A position is stale once the arm may have moved this long without a reading: a few poll periods (a reply
# or two may come late), never less than half a second.
STALE_PERIODS = 2.5
MIN_STALE_S = 0.5
DEAF_ROUNDS = 5  # poll rounds without one `J#=` reply after which a run or homing mode is taken as deaf
# Modes in which the arm moves by itself (a program, homing, reset) rather than on the host's commands.
_MOVING_MODES = frozenset({Mode.RUN, Mode.HOMING, Mode.RESET})
_PROGRAM_MODES = frozenset({Mode.RUN, Mode.HOMING})
# Modes that act on motion lines (protocol.md section 2): idle ignores them, file mode takes them for text.
_OBEYING_MODES = frozenset({Mode.DEBUG, Mode.RUN, Mode.HOMING})


def stale_after_s(period_s: float) -> float:
    """How long after the arm may have moved the positions turn stale, at a poll period of `period_s`."""
    return max(MIN_STALE_S, STALE_PERIODS * period_s)


class PositionPolling:
    """Fed the motion commands sent, the readings and the modes seen; thread-safe.

    Debug mode: polls from any motion command, and from a request, until the positions have stood still for
    `STILL_S`. Run and homing mode, where `poll_programs`: polls throughout, unless `DEAF_ROUNDS` rounds
    went unanswered there (teach and echo output are otherwise all there is). Staleness: from the first
    moment the arm may have moved after the newest reading (a motion command in a mode that acts on it, a
    program mode entered, or the reading itself in a program mode, where the arm runs on), once no reading
    has followed for `stale_after_s` of the poll period `period_s`. Times are on `clock` (monotonic);
    `wall` only dates the staleness for display."""

    def __init__(
        self,
        clock: Callable[[], float] = time.monotonic,
        wall: Callable[[], float] = time.time,
        poll_programs: bool = False,
        period_s: float = 0.1,
    ) -> None:
        self._clock = clock
        self._wall = wall
        self._poll_programs = poll_programs
        self._stale_after = stale_after_s(period_s)
        self._lock = threading.Lock()
        self._moving = False  # a motion command or a request since which the positions have not stood still
        self._changed_at = 0.0  # monotonic: the last motion command or change of position
        self._last: tuple[int | None, ...] | None = None
        self._unanswered_rounds = 0
        self._mode: Mode | None = None
        self._updated_at: float | None = None  # the newest reading
        self._moved_at: float | None = None  # the arm may have moved since (None: not since the newest)
        self._moved_wall = 0.0  # the same moment on the wall clock

    # --- fed by the session ----------------------------------------------------------------------
    def motion_sent(self) -> None:
        """A motion line or command written: the arm moves where the mode acts on it, or may (not known)."""
        with self._lock:
            if self._mode is not None and self._mode not in _OBEYING_MODES:
                return  # idle mode ignores it: nothing moves, nothing turns stale
            self._moving = True
            self._changed_at = self._clock()
            self._note_moved()

    def request(self) -> None:
        """Positions wanted now (a panel that needs a current one): polled until they stand still, as after
        a motion command, without taking the arm for moving."""
        with self._lock:
            self._moving = True
            self._changed_at = self._clock()

    def mode_seen(self, mode: Mode | None) -> None:
        with self._lock:
            if mode is self._mode:
                return
            self._mode = mode
            self._unanswered_rounds = 0
            if mode is None or mode in _MOVING_MODES:
                self._note_moved()  # the arm runs on its own, or the link is gone

    def round_sent(self) -> None:
        with self._lock:
            self._unanswered_rounds += 1

    def reading(self, pulses: tuple[int | None, ...], polled: bool) -> None:
        """New positions from a `J#=` reply (`polled`) or teach or echo output."""
        with self._lock:
            if polled:
                self._unanswered_rounds = 0
            now = self._clock()
            if pulses != self._last:
                self._changed_at = now
                self._last = pulses
            self._updated_at = now
            self._moved_at = None
            if self._mode in _MOVING_MODES or self._moving:
                self._note_moved(now)  # the arm runs on from this reading (the same instant: see should_poll)

    def forget(self) -> None:
        """The counters restarted (a soft reset): what was read no longer holds."""
        with self._lock:
            self._last = None
            self._updated_at = None
            self._moved_at = None

    def _note_moved(self, at: float | None = None) -> None:
        """The arm may move from now on (or from `at`; caller holds the lock); the first such moment since a
        reading counts."""
        if self._moved_at is None:
            self._moved_at = self._clock() if at is None else at
            self._moved_wall = self._wall()

    # --- asked by the session ---------------------------------------------------------------------
    def should_poll(self, mode: Mode | None) -> bool:
        with self._lock:
            if mode is Mode.DEBUG:
                if self._moving and self._clock() - self._changed_at >= STILL_S:
                    self._moving = False
                    if self._updated_at is not None and self._updated_at >= (self._moved_at or 0.0):
                        self._moved_at = None  # stood still since the newest reading: that one holds
                return self._moving
            if mode in _PROGRAM_MODES:
                return self._poll_programs and self._unanswered_rounds < DEAF_ROUNDS
            return False

    def stale_since(self) -> float | None:
        """The wall time since which the positions are not known to be current; None while they are."""
        with self._lock:
            moved = self._moved_at
            if moved is None or self._clock() - moved < self._stale_after:
                return None
            return self._moved_wall
